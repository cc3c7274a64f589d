//! The ends of the documented domain (docs/DOMAIN.md), as named tests,
//! each in f64 and f32 with SI units: radii 1e-6 m and 1 m, stiffness 1e2
//! and 1e12 N/m, overlaps 1e-15 R and 0.5 R, speeds 0 and 1e3 m/s, Young's
//! moduli 1e5 and 1e12 Pa; exactly zero relative velocity and rotation;
//! coincident centres. Every test checks finiteness and the law's closed
//! form, and f32 against f64 where the precision resolves the input.

mod common;

use common::domain::*;
use common::{particle, wide};
use demcontact::calibration::timestep::{cundall_strack, rayleigh};
use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::{sphere_sphere, sphere_wall, Contact, Particle, Wall};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::truncated_sphere::Material;
use demcontact::{Real, Vec3};
use demcontact_ffi::model::*;
use demcontact_ffi::truncated_sphere::*;
use demcontact_ffi::{CPrecision, Status};

/// `extreme!(name, body)`: tests `name_f64` and `name_f32` calling
/// `body::<T>()`.
macro_rules! extreme {
    ($name:ident, $body:ident) => {
        mod $name {
            #[test]
            fn f64() {
                super::$body::<f64>();
            }
            #[test]
            fn f32() {
                super::$body::<f32>();
            }
        }
    };
}

type Linear<T> = Model<LinearSpringDashpot<T>, CoulombSpring<T>, (), (), ()>;

fn model<T: Real>(kn: f64, zeta: f64, clamp: bool, kt: f64, mu: f64) -> Linear<T> {
    Model {
        normal: LinearSpringDashpot::new(T::c(kn), T::c(zeta), clamp).unwrap(),
        tangential: CoulombSpring::new(T::c(kt), T::c(mu), T::c(zeta)).unwrap(),
        rolling: (),
        twisting: (),
        adhesion: (),
    }
}

fn eps<T: Real>() -> f64 {
    T::EPSILON.to_f64()
}

fn finite<T: Real>(f: &ContactForces<T>, h: &ContactHistory<T>) -> bool {
    f.force.is_finite()
        && f.torque_i.is_finite()
        && f.torque_j.is_finite()
        && f.normal_force.is_finite()
        && f.tangential_force.is_finite()
        && h.tangential.is_finite()
}

/// Two equal spheres of radius `r` (m), density 2500 kg/m^3, overlapping by
/// `fraction` r along x, approaching at `v` (m/s), sliding at `v` along y,
/// spinning at `v / r` about z.
fn pair<T: Real>(r: f64, fraction: f64, v: f64) -> (Particle<T>, Particle<T>) {
    let m = sphere_mass(r, 2500.0);
    let i = particle([0.0; 3], [v, v, 0.0], [0.0, 0.0, v / r], r, m);
    let j = particle([2.0 * r - fraction * r, 0.0, 0.0], [0.0; 3], [0.0; 3], r, m);
    (i, j)
}

/// One step of the linear model on a pair at the stable step: finite, the
/// normal force within `tol` of `k delta + c v_n`, the Coulomb cap and
/// Newton's third law.
fn check_pair<T: Real>(r: f64, fraction: f64, v: f64, kn: f64, zeta: f64, tol: f64) {
    let m = model::<T>(kn, zeta, false, kn, 0.5);
    let (a, b) = pair::<T>(r, fraction, v);
    let c = sphere_sphere(&a, &b);
    let dt = T::c(stable_step(c.effective_mass.to_f64(), kn));
    let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
    let f = m.evaluate(&c, &mut h1, dt);
    let g = m.evaluate(&sphere_sphere(&b, &a), &mut h2, dt);
    assert!(finite(&f, &h1), "{f:?} {h1:?}");
    let delta = c.overlap.to_f64();
    let viscous = (m.normal.damping_coefficient(c.effective_mass) * c.approach_rate).to_f64();
    let expect = kn * delta + viscous;
    let scale = kn * delta + viscous.abs();
    assert!(
        (f.normal_force.to_f64() - expect).abs() <= tol * scale,
        "F_n = {:?}, expected {expect}",
        f.normal_force
    );
    let cap = 0.5 * f.normal_force.to_f64().abs();
    assert!(wide(f.tangential_force).norm() <= cap * (1.0 + 4.0 * eps::<T>()));
    let size = wide(f.force).norm().max(scale);
    assert!(wide(f.force + g.force).norm() <= 8.0 * eps::<T>() * size);
}

// ---- radii ----

fn radius_1e_minus_6_m<T: Real>() {
    // k ~ E R for E ~ 1e9 Pa: 1e3 N/m; overlaps 1e-3 R and 0.1 R, at rest
    // and at 1 m/s.
    for (fraction, v) in [(1e-3, 0.0), (0.1, 1.0)] {
        check_pair::<T>(
            RADIUS.0,
            fraction,
            v,
            1e3,
            0.3,
            64.0 * eps::<T>() / fraction,
        );
    }
    let m = T::c(sphere_mass(RADIUS.0, 2500.0));
    let dt = cundall_strack(m, T::c(1e3)).unwrap().to_f64();
    assert!((dt - 2.0 * (m.to_f64() / 1e3).sqrt()).abs() <= 8.0 * eps::<T>() * dt);
    let dt = rayleigh(T::c(RADIUS.0), T::c(2500.0), T::c(1e9), T::c(0.3)).unwrap();
    assert!(dt.is_finite() && dt > T::ZERO);
}
extreme!(radius_1e_minus_6_m_sphere, radius_1e_minus_6_m);

fn radius_1_m<T: Real>() {
    for (fraction, v) in [(1e-3, 0.0), (0.1, 10.0)] {
        check_pair::<T>(
            RADIUS.1,
            fraction,
            v,
            1e9,
            0.3,
            64.0 * eps::<T>() / fraction,
        );
    }
    let dt = rayleigh(T::c(RADIUS.1), T::c(2500.0), T::c(1e9), T::c(0.3)).unwrap();
    assert!(dt.is_finite() && dt > T::ZERO);
}
extreme!(radius_1_m_sphere, radius_1_m);

// ---- stiffness ----

fn stiffness_1e2<T: Real>() {
    check_pair::<T>(1e-3, 1e-2, 0.1, STIFFNESS.0, 0.5, 1e3 * eps::<T>());
}
extreme!(stiffness_1e2_n_per_m, stiffness_1e2);

fn stiffness_1e12<T: Real>() {
    check_pair::<T>(1e-3, 1e-2, 0.1, STIFFNESS.1, 0.5, 1e3 * eps::<T>());
    // At 1e12 N/m and 1 um the stable step is tiny but finite.
    let m = T::c(sphere_mass(RADIUS.0, DENSITY.0));
    let dt = cundall_strack(m, T::c(STIFFNESS.1)).unwrap();
    assert!(dt.is_finite() && dt > T::ZERO, "{dt:?}");
}
extreme!(stiffness_1e12_n_per_m, stiffness_1e12);

// ---- overlaps ----

/// delta = 1e-15 R, given as a contact (as a host with its own kinematics
/// would): the law resolves it in both precisions. From positions, f32
/// cannot (the overlap is below one ulp of 2 R): the result is then a
/// defined, finite, non-negative force of at most k ulp(2R).
fn overlap_1e_minus_15<T: Real>() {
    let (r, k) = (1e-3, 1e6);
    let law = LinearSpringDashpot::new(T::c(k), T::c(0.3), true).unwrap();
    let delta = OVERLAP_FRACTION.0 * r;
    let f = law.force(T::c(delta), T::ZERO, T::c(1e-6)).to_f64();
    assert!((f - k * delta).abs() <= 4.0 * eps::<T>() * k * delta, "{f}");
    let m = model::<T>(k, 0.3, true, k, 0.5);
    let (a, b) = pair::<T>(r, OVERLAP_FRACTION.0, 0.0);
    let c = sphere_sphere(&a, &b);
    let mut h = ContactHistory::default();
    let out = m.evaluate(&c, &mut h, T::c(1e-6));
    assert!(finite(&out, &h));
    let ulp = 2.0 * r * eps::<T>();
    assert!(out.normal_force >= T::ZERO && out.normal_force.to_f64() <= 4.0 * k * ulp);
    if T::EPSILON.to_f64() < 1e-15 {
        // f64 resolves 1e-15 R from positions to a few ulp of 2R.
        assert!((c.overlap.to_f64() - delta).abs() <= 2.0 * ulp);
    }
}
extreme!(overlap_1e_minus_15_radius, overlap_1e_minus_15);

fn overlap_half<T: Real>() {
    check_pair::<T>(1e-3, OVERLAP_FRACTION.1, 1.0, 1e6, 0.3, 64.0 * eps::<T>());
    let (a, b) = pair::<T>(1e-3, OVERLAP_FRACTION.1, 1.0);
    let c = sphere_sphere(&a, &b);
    // Levers R - delta/2 = 0.75 R.
    assert!((c.lever_i.to_f64() - 0.75e-3).abs() <= 8.0 * eps::<T>() * 1e-3);
    assert!((c.lever_j.to_f64() - 0.75e-3).abs() <= 8.0 * eps::<T>() * 1e-3);
}
extreme!(overlap_half_radius, overlap_half);

// ---- speeds and rotation ----

/// Exactly zero relative velocity and rotation: no dashpot force, no
/// tangential force, the history stays zero, no NaN from normalising a
/// zero vector.
fn zero_motion<T: Real>() {
    let m = model::<T>(1e6, 0.5, false, 1e6, 0.5);
    let (a, b) = pair::<T>(1e-3, 1e-2, 0.0);
    let c = sphere_sphere(&a, &b);
    assert_eq!(c.approach_rate, T::ZERO);
    assert_eq!(c.tangential_velocity, Vec3::ZERO);
    assert_eq!(c.relative_rotation, Vec3::ZERO);
    let mut h = ContactHistory::default();
    let out = m.evaluate(&c, &mut h, T::c(1e-7));
    assert_eq!(out.tangential_force, Vec3::ZERO);
    assert_eq!(h.tangential, Vec3::ZERO);
    assert_eq!(out.torque_i, Vec3::ZERO);
    assert_eq!(out.normal_force, m.normal.stiffness * c.overlap);
    // A wall, the same.
    let w = Wall::new(Vec3::ZERO, Vec3::new(T::ZERO, T::ZERO, T::ONE), Vec3::ZERO).unwrap();
    let p = particle::<T>([0.0, 0.0, 0.99e-3], [0.0; 3], [0.0; 3], 1e-3, 1e-5);
    let mut h = ContactHistory::default();
    let out = m.evaluate(&sphere_wall(&p, &w), &mut h, T::c(1e-7));
    assert!(finite(&out, &h) && out.tangential_force == Vec3::ZERO);
}
extreme!(zero_relative_velocity_and_rotation, zero_motion);

fn speed_1e3<T: Real>() {
    check_pair::<T>(1e-3, 1e-2, SPEED.1, 1e6, 0.5, 64.0 * eps::<T>());
    // Clamped at 1e3 m/s separation: never attractive.
    let m = model::<T>(1e6, 0.9, true, 1e6, 0.5);
    let (a, b) = pair::<T>(1e-3, 1e-2, -SPEED.1);
    let mut h = ContactHistory::default();
    let out = m.evaluate(&sphere_sphere(&a, &b), &mut h, T::c(1e-8));
    assert!(finite(&out, &h) && out.normal_force == T::ZERO);
}
extreme!(speed_1e3_m_per_s, speed_1e3);

// ---- material ----

fn youngs_modulus_ends<T: Real>() {
    for e in [YOUNGS_MODULUS.0, YOUNGS_MODULUS.1] {
        for r in [RADIUS.0, RADIUS.1] {
            let dt = rayleigh(T::c(r), T::c(2500.0), T::c(e), T::c(0.3))
                .unwrap()
                .to_f64();
            let g = e / 2.6;
            let exact = std::f64::consts::PI * r * (2500.0 / g).sqrt() / (0.1631 * 0.3 + 0.8766);
            assert!(
                (dt - exact).abs() <= 16.0 * eps::<T>() * exact,
                "E = {e}, R = {r}"
            );
        }
    }
}
extreme!(youngs_modulus_1e5_to_1e12_pa, youngs_modulus_ends);

// ---- degenerate geometry ----

/// Coincident centres: the fallback normal (0, 0, 1), overlap R_i + R_j,
/// finite forces, through Rust and through the C ABI.
fn coincident<T: Real>() {
    let p = particle::<T>(
        [0.1, 0.2, 0.3],
        [1.0, 0.0, 0.0],
        [0.0, 5.0, 0.0],
        1e-3,
        1e-5,
    );
    let q = particle::<T>([0.1, 0.2, 0.3], [0.0; 3], [0.0; 3], 2e-3, 1e-5);
    let c = sphere_sphere(&p, &q);
    assert_eq!(c.normal, Vec3::new(T::ZERO, T::ZERO, T::ONE));
    assert!((c.overlap.to_f64() - 3e-3).abs() <= 4.0 * eps::<T>() * 3e-3);
    assert_eq!(c.lever_i, T::ZERO);
    assert!((c.lever_j.to_f64() - 0.5e-3).abs() <= 8.0 * eps::<T>() * 3e-3);
    let m = model::<T>(1e6, 0.3, false, 1e6, 0.5);
    let mut h = ContactHistory::default();
    let out = m.evaluate(&c, &mut h, T::c(1e-7));
    assert!(finite(&out, &h));
    assert!(out.force.z < T::ZERO, "pushed along -n");
}
extreme!(coincident_centres, coincident);

#[test]
fn coincident_centres_through_the_c_abi() {
    let spec = ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        linear_normal: LinearNormalSpec {
            stiffness: 1e6,
            damping_fraction: 0.3,
            clamp: 0,
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: 1e6,
            friction: 0.5,
            damping_fraction: 0.0,
        },
        ..Default::default()
    };
    let mut m = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    assert_eq!(
        unsafe { dc_model_prepare(&spec, &mut m, core::ptr::null_mut()) },
        Status::Ok
    );
    let p = particle::<f64>([0.0; 3], [1.0, 2.0, 0.0], [0.0, 5.0, 0.0], 1e-3, 1e-5);
    let (mut h, mut out) = (ContactHistory::default(), ContactForces::default());
    let s = unsafe { dc_model_evaluate_pair(&m, &p, &p, 1e-7, &mut h, &mut out) };
    assert_eq!(s, Status::Ok);
    assert!(finite(&out, &h));
    // A host-given contact with a zero tangential velocity and normal rate.
    let c = Contact {
        overlap: 1e-6,
        normal: Vec3::new(1.0, 0.0, 0.0),
        effective_radius: 5e-4,
        effective_mass: 5e-6,
        lever_i: 1e-3,
        lever_j: 1e-3,
        ..Default::default()
    };
    let s = unsafe { dc_model_evaluate(&m, &c, 0.0, &mut h, &mut out) };
    assert_eq!(s, Status::Ok);
    assert!(finite(&out, &h) && out.normal_force == 1.0);
}

// ---- truncated-sphere model ----

/// Hydrostatic pass (6 contacts at distance r, cubic cell of side 2r) at
/// strains from 1e-15 to 0.5, for radii 1e-6 m and 1 m, hardness and bulk
/// modulus at the ends of the elastic range: finite, non-negative forces;
/// f32 within 1e-4 of f64 plus the force of one rounding of r. (Not
/// monotone at every strain: with kappa / H = 100, beyond 40 % strain the
/// Voronoi face cap 4 r^2 shrinks faster than the bulk pressure grows.)
fn truncated_sphere_ends<T: CPrecision>() {
    for radius in [RADIUS.0, RADIUS.1] {
        for (hardness, bulk) in [(1e5, 1e7), (1e9, YOUNGS_MODULUS.1)] {
            let params = ts_prepare::<T>(radius, hardness, bulk);
            let mut state = ts_reset::<T>();
            for strain in [0.0, 1e-15, 1e-9, 1e-6, 1e-3, 0.05, 0.15, 0.3, 0.4, 0.5] {
                let r = radius * (1.0 - strain);
                let f = ts_pass::<T>(&params, &mut state, r);
                let f64_ref = ts_pass::<f64>(
                    &ts_prepare::<f64>(radius, hardness, bulk),
                    &mut ts_reset::<f64>(),
                    T::c(r).to_f64(),
                );
                assert!(f.is_finite() && f >= 0.0, "F = {f} at strain {strain}");
                let floor = 10.0 * radius * radius * hardness * eps::<T>();
                assert!(
                    (f - f64_ref).abs() <= 1e-4 * f64_ref + floor,
                    "R = {radius}, strain {strain}: {f} vs {f64_ref}"
                );
            }
        }
    }
}

/// Prepared truncated-sphere parameters of precision `T` (through
/// `CPrecision`): porosity 0.105, the published alpha and beta.
fn ts_prepare<T: CPrecision>(radius: f64, hardness: f64, bulk: f64) -> T::TsParams {
    let material = Material {
        radius: T::c(radius),
        porosity: T::c(0.105),
        hardness: T::c(hardness),
        bulk_modulus: T::c(bulk),
        alpha: T::c(5.0),
        beta: T::c(3.0),
    };
    let spec = T::ts_spec(&material, DC_TS_VORONOI_ON, DC_TS_SINGLE_CONTACT_INITIAL);
    // SAFETY: `TsParams` is an array of integer words, for which all zeros
    // is a valid value (an unprepared one).
    let mut p: T::TsParams = unsafe { core::mem::zeroed() };
    // SAFETY: both pointers come from references.
    assert_eq!(unsafe { T::dc_ts_prepare(&spec, &mut p) }, Status::Ok);
    p
}

/// A reset truncated-sphere state of precision `T`.
fn ts_reset<T: CPrecision>() -> T::TsState {
    // SAFETY: integer words, all zeros valid (a state not yet reset).
    let mut s: T::TsState = unsafe { core::mem::zeroed() };
    // SAFETY: the pointer comes from a reference.
    assert_eq!(unsafe { T::dc_ts_state_reset(&mut s) }, Status::Ok);
    s
}

/// Force on each of 6 contacts at distance `r` (cubic cell of side 2 r), as
/// f64.
fn ts_pass<T: CPrecision>(p: &T::TsParams, s: &mut T::TsState, r: f64) -> f64 {
    let dist = [T::c(r); 6];
    let faces = [T::c(4.0 * r * r); 6];
    let ids = [1u64, 2, 3, 4, 5, 6];
    let mut forces = [T::ZERO; 6];
    let mut out = core::mem::MaybeUninit::<T::TsOutput>::zeroed();
    // SAFETY: every pointer is a live local array of the stated length (or
    // NULL with length 0) or a reference.
    let st = unsafe {
        T::dc_ts_particle_pass(
            p,
            s,
            dist.as_ptr(),
            6,
            ids.as_ptr(),
            6,
            faces.as_ptr(),
            6,
            T::c(8.0 * r * r * r),
            forces.as_mut_ptr(),
            6,
            core::ptr::null_mut(),
            0,
            out.as_mut_ptr(),
        )
    };
    assert_eq!(st, Status::Ok, "pass at r = {r}");
    assert!(forces.iter().all(|&f| f == forces[0]));
    forces[0].to_f64()
}

mod truncated_sphere {
    #[test]
    fn radius_hardness_bulk_and_strain_ends_f64() {
        super::truncated_sphere_ends::<f64>();
    }
    #[test]
    fn radius_hardness_bulk_and_strain_ends_f32() {
        super::truncated_sphere_ends::<f32>();
    }
}

// ---- calibration helpers ----

/// Young's moduli 1e5 and 1e12 Pa, radii 1e-6 and 1 m, speeds 1e-3 and
/// 1e3 m/s: Hertz impact overlap and duration, Thornton-Ning restitution
/// (exactly 1 at zero speed), Voigt contact stiffness from (E, nu): finite,
/// positive and, for Voigt, inverted back to E.
fn calibration_ends<T: Real>() {
    use demcontact::calibration::restitution::thornton_ning;
    use demcontact::calibration::timestep::{hertz_contact_duration, hertz_max_overlap};
    use demcontact::calibration::voigt::{moduli, stiffness_from_youngs_poisson, Packing};
    for e in [YOUNGS_MODULUS.0, YOUNGS_MODULUS.1] {
        for r in [RADIUS.0, RADIUS.1] {
            let m = sphere_mass(r, 2500.0) / 2.0;
            for v in [1e-3, SPEED.1] {
                let (et, rt, mt, vt) = (T::c(e), T::c(r / 2.0), T::c(m), T::c(v));
                let d = hertz_max_overlap(et, rt, mt, vt).unwrap();
                let t = hertz_contact_duration(et, rt, mt, vt).unwrap();
                assert!(d.is_finite() && d > T::ZERO && t.is_finite() && t > T::ZERO);
                let rest = thornton_ning(et, T::c(1e-3 * e), rt, mt, vt).unwrap();
                assert!(rest > T::ZERO && rest <= T::ONE, "e = {rest:?}");
            }
            let at_rest = thornton_ning(T::c(e), T::c(1e-3 * e), T::c(r), T::c(m), T::ZERO);
            assert_eq!(at_rest, Ok(T::ONE));
            let p = Packing::new(T::c(6.0), T::c(0.4), T::c(r)).unwrap();
            let s = stiffness_from_youngs_poisson(&p, T::c(e), T::c(0.2)).unwrap();
            assert!(s.normal.is_finite() && s.normal > T::ZERO && s.tangential >= T::ZERO);
            let back = moduli(&p, s.normal, s.tangential).unwrap().youngs_modulus;
            assert!(
                (back.to_f64() - e).abs() <= 1e3 * eps::<T>() * e,
                "{back:?} vs {e}"
            );
        }
    }
}
extreme!(
    calibration_youngs_modulus_radius_and_speed_ends,
    calibration_ends
);
