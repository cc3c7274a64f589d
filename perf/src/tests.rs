//! The floors against the kernel: same results to rounding, every law, both
//! precisions, plain and checked; the checked floor stops where the kernel
//! stops.

use crate::data::{bench_pairs, Set, DT};
use crate::errors::sweep_pairs;
use crate::laws::{floor_params, rust_model, spec, Law, Precision, WithModel};
use demcontact::contact::{
    AdhesionLaw, ContactForces, Model, NormalLaw, RollingLaw, TangentialLaw, TwistingLaw,
};
use demcontact::geometry::Particle;
use demcontact::{Real, Vec3};
use demcontact_ffi::Status;

fn close<T: Real>(a: Vec3<T>, b: Vec3<T>, scale: f64, tol: f64) -> bool {
    (a - b).norm().to_f64() <= tol * scale
}

fn same<T: Real>(a: &ContactForces<T>, b: &ContactForces<T>, tol: f64) -> bool {
    let s = a.force.norm().to_f64().max(1e-30);
    let st = a
        .torque_i
        .norm()
        .to_f64()
        .max(a.torque_j.norm().to_f64())
        .max(1e-30);
    close(a.force, b.force, s, tol)
        && close(a.tangential_force, b.tangential_force, s, tol)
        && close(a.torque_i, b.torque_i, st, tol)
        && close(a.torque_j, b.torque_j, st, tol)
        && (a.normal_force - b.normal_force).abs().to_f64() <= tol * s
}

/// Mixed contacts: the benchmark's, the sweep's (stick and slip, approach
/// and separation), and pairs that do not touch.
fn contacts<T: Precision>() -> Vec<(Particle<T>, Particle<T>)> {
    let c = |p: &Particle<f64>| Particle {
        position: Vec3::new(T::c(p.position.x), T::c(p.position.y), T::c(p.position.z)),
        velocity: Vec3::new(T::c(p.velocity.x), T::c(p.velocity.y), T::c(p.velocity.z)),
        angular_velocity: Vec3::new(
            T::c(p.angular_velocity.x),
            T::c(p.angular_velocity.y),
            T::c(p.angular_velocity.z),
        ),
        radius: T::c(p.radius),
        mass: T::c(p.mass),
    };
    let mut v = bench_pairs::<T>(64);
    for ratio in [1e-3, 1e-2, -1e-3] {
        v.extend(
            sweep_pairs(ratio, Vec3::ZERO, 5)
                .iter()
                .map(|(a, b)| (c(a), c(b))),
        );
    }
    v
}

/// Plain Rust (`false`) or Rust with the C ABI's checks (`true`).
struct Rust<'a, T: Precision>(&'a mut Set<T>, bool);

impl<T: Precision> WithModel<T> for Rust<'_, T> {
    type Out = ();
    fn with<No, Tg, Ro, Tw, Ad>(self, model: Model<No, Tg, Ro, Tw, Ad>)
    where
        No: NormalLaw<T> + 'static,
        Tg: TangentialLaw<T> + 'static,
        Ro: RollingLaw<T> + 'static,
        Tw: TwistingLaw<T> + 'static,
        Ad: AdhesionLaw<T> + 'static,
    {
        if self.1 {
            assert_eq!(self.0.rust_checked(&model, T::c(DT)), 0);
        } else {
            self.0.rust(&model, T::c(DT));
        }
    }
}

fn floors_match<T: Precision>(tol: f64) {
    let p = floor_params::<T>();
    for law in Law::ALL {
        let m = T::prepare(&spec::<T>(law));
        let base = Set::<T>::new(contacts::<T>());
        let n = base.len();
        let (mut kernel, mut call, mut rust) = (base.clone(), base.clone(), base.clone());
        let (mut plain, mut checked) = (base.clone(), base.clone());
        let mut rust_checked = base.clone();
        // 30 steps: histories build up, stick turns to slip, TN unloads.
        for step in 0..30 {
            assert_eq!(kernel.c_batch(&m, T::c(DT)), Status::Ok);
            assert_eq!(call.c_call(&m, T::c(DT)), 0);
            rust_model(law, Rust(&mut rust, false));
            rust_model(law, Rust(&mut rust_checked, true));
            assert_eq!(plain.floor(T::floor_fn(law, false), &p, T::c(DT)), n);
            assert_eq!(checked.floor(T::floor_fn(law, true), &p, T::c(DT)), n);
            for k in 0..n {
                let what = format!("{} {} step {step} contact {k}", law.id(), T::NAME);
                assert_eq!(kernel.out[k], call.out[k], "{what}: batch vs call");
                assert_eq!(kernel.out[k], rust.out[k], "{what}: batch vs Rust");
                assert_eq!(
                    kernel.out[k], rust_checked.out[k],
                    "{what}: batch vs Rust with the checks"
                );
                assert!(
                    same(&kernel.out[k], &plain.out[k], tol),
                    "{what}: floor {:?} vs {:?}",
                    plain.out[k],
                    kernel.out[k]
                );
                assert_eq!(plain.out[k], checked.out[k], "{what}: checked floor");
                let (hk, hf) = (kernel.histories[k], plain.histories[k]);
                let s = hk
                    .tangential
                    .norm()
                    .to_f64()
                    .max(hk.rolling.norm().to_f64())
                    .max(1e-30);
                assert!(
                    close(hk.tangential, hf.tangential, s, tol),
                    "{what}: history"
                );
                assert!(
                    close(hk.rolling, hf.rolling, s, tol),
                    "{what}: rolling history"
                );
                for q in 0..2 {
                    let d = (hk.normal[q] - hf.normal[q]).abs().to_f64();
                    assert!(
                        d <= tol * hk.normal[q].abs().to_f64(),
                        "{what}: normal state"
                    );
                }
            }
        }
        // The set exercises both sides of every branch: stick and slip,
        // contacts apart (reset), plastic histories.
        let mu = T::c(crate::laws::params::MU);
        let slipping = kernel
            .out
            .iter()
            .filter(|o| {
                let (ft, fc) = (o.tangential_force.norm(), mu * o.normal_force.abs());
                fc > T::ZERO && (ft - fc).abs() <= T::c(1e-4) * fc
            })
            .count();
        let apart = kernel
            .out
            .iter()
            .filter(|o| o.normal_force == T::ZERO)
            .count();
        if law != Law::Hertz {
            assert!(
                slipping > 0 && slipping + apart < n,
                "{}: {slipping} slipping",
                law.id()
            );
        }
        assert!(apart > 0);
        if law == Law::ThorntonNingMindlin {
            assert!(kernel.histories.iter().any(|h| h.normal[1] > T::ZERO));
        }
        // The checked floor stops at the first bad contact, as the kernel.
        let mut bad = base.clone();
        bad.j.r[7] = -T::ONE;
        assert_eq!(bad.floor(T::floor_fn(law, true), &p, T::c(DT)), 7);
        let mut bad = base.clone();
        bad.histories[3].rolling.y = T::c(f64::NAN);
        assert_eq!(bad.floor(T::floor_fn(law, true), &p, T::c(DT)), 3);
        let mut bad = base.clone();
        bad.i.w[5].x = T::c(f64::INFINITY);
        assert_eq!(bad.floor(T::floor_fn(law, true), &p, T::c(DT)), 5);
    }
}

#[test]
fn floors_match_the_kernel_f64() {
    floors_match::<f64>(1e-13);
}

#[test]
fn floors_match_the_kernel_f32() {
    floors_match::<f32>(1e-5);
}
