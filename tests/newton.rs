//! Newton's third law for every law, in pairs of unequal spheres and
//! against walls, f64 and f32: the contact seen from `i` and from `j` gives
//! equal and opposite forces, swapped torques and conserved angular
//! momentum; a wall contact is the limit of a contact with a huge sphere,
//! with `R* = R_i` and `m* = m_i`.

use demcontact::adhesion::linear::LinearAdhesion;
use demcontact::contact::{
    AdhesionLaw, ContactHistory, Model, NormalLaw, NormalResponse, RollingLaw, TangentialLaw,
    TwistingLaw,
};
use demcontact::geometry::{sphere_sphere, sphere_wall, Particle, Wall};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::rolling::constant_torque::{ConstantTorque, RollingFriction};
use demcontact::rolling::epsd::Epsd;
use demcontact::tangential::mindlin::Mindlin;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::{Real, Vec3};

fn v<T: Real>(x: f64, y: f64, z: f64) -> Vec3<T> {
    Vec3::new(T::c(x), T::c(y), T::c(z))
}

/// Steps a pair through compression, unloading and (for adhesive models)
/// a gap, with a slowly turning line of centres, evaluating the contact both
/// ways round each step.
fn pair_symmetry<T: Real, N, Tg, Ro, Tw, Ad>(model: &Model<N, Tg, Ro, Tw, Ad>, tol: f64, gap: bool)
where
    N: NormalLaw<T>,
    Tg: TangentialLaw<T>,
    Ro: RollingLaw<T>,
    Tw: TwistingLaw<T>,
    Ad: AdhesionLaw<T>,
{
    let a = Particle {
        position: v(1e-4, -2e-4, 3e-4),
        velocity: v(0.05, 0.02, -0.01),
        angular_velocity: v(3.0, -2.0, 5.0),
        radius: T::c(1e-3),
        mass: T::c(1e-5),
    };
    let mut b = Particle {
        position: Vec3::ZERO,
        velocity: v(-0.05, 0.0, 0.03),
        angular_velocity: v(-1.0, 4.0, 0.5),
        radius: T::c(1.5e-3),
        mass: T::c(3.4e-5),
    };
    let dt = T::c(1e-5);
    let (mut h_ab, mut h_ba) = (ContactHistory::default(), ContactHistory::default());
    let (mut touched, mut attracted) = (0, 0);
    for k in 0..40 {
        let kf = k as f64;
        let dir = v::<T>(1.0, 0.1 + 0.01 * kf, -0.05);
        let dir = dir * (T::ONE / dir.norm());
        let overlap = T::c(5e-5 * (1.0 - kf / 30.0));
        b.position = a.position + dir * (a.radius + b.radius - overlap);
        let ab = model.evaluate(&sphere_sphere(&a, &b), &mut h_ab, dt);
        let ba = model.evaluate(&sphere_sphere(&b, &a), &mut h_ba, dt);
        let scale = ab.force.norm().to_f64();
        if scale == 0.0 {
            continue;
        }
        touched += 1;
        if overlap < T::ZERO {
            attracted += 1;
            assert!(ab.force.dot(dir) > T::ZERO, "i is pulled towards j");
        }
        let torque_scale = scale * 2.5e-3;
        assert!(
            (ab.force + ba.force).norm().to_f64() <= tol * scale,
            "{ab:?} {ba:?}"
        );
        assert!((ab.torque_i - ba.torque_j).norm().to_f64() <= tol * torque_scale);
        assert!((ab.torque_j - ba.torque_i).norm().to_f64() <= tol * torque_scale);
        assert_eq!(ab.normal_force, ba.normal_force);
        let l =
            a.position.cross(ab.force) + ab.torque_i + b.position.cross(-ab.force) + ab.torque_j;
        assert!(l.norm().to_f64() <= tol * torque_scale, "{l:?}");
        assert!(h_ab.tangential.is_finite() && h_ab.rolling.is_finite());
    }
    assert!(touched >= 25, "{touched}");
    assert_eq!(attracted > 0, gap, "{attracted}");
}

/// The wall contact equals the contact with a sphere of radius 1e3 m and
/// mass 1e12 kg lying under the wall plane (f64: the huge sphere needs its
/// precision), for a particle without spin; with spin, the torque on the
/// particle is the friction's moment plus the rolling law's torque at
/// `R* = R_i`, `m* = m_i`, and the wall takes its reaction.
fn wall_limit<N, Tg, Ro, Tw, Ad>(model: &Model<N, Tg, Ro, Tw, Ad>, rolling: &Ro)
where
    N: NormalLaw<f64>,
    Tg: TangentialLaw<f64>,
    Ro: RollingLaw<f64>,
    Tw: TwistingLaw<f64>,
    Ad: AdhesionLaw<f64>,
{
    let wall = Wall::new(Vec3::ZERO, v(0.0, 0.0, 1.0), v(0.01, 0.0, 0.0)).unwrap();
    let mut p = Particle {
        position: v(1e-4, -2e-4, 0.99e-3),
        velocity: v(0.03, -0.02, -0.05),
        angular_velocity: Vec3::ZERO,
        radius: 1e-3,
        mass: 1e-5,
    };
    let big_r = 1e3;
    let mut big = Particle {
        position: v(p.position.x, p.position.y, -big_r),
        velocity: wall.velocity,
        angular_velocity: Vec3::ZERO,
        radius: big_r,
        mass: 1e12,
    };
    let (mut h_w, mut h_s) = (ContactHistory::default(), ContactHistory::default());
    for _ in 0..10 {
        p.position += p.velocity * 1e-6;
        big.position = v(p.position.x, p.position.y, -big_r);
        let cw = sphere_wall(&p, &wall);
        let cs = sphere_sphere(&p, &big);
        assert!((cw.effective_radius, cw.effective_mass) == (p.radius, p.mass));
        let fw = model.evaluate(&cw, &mut h_w, 1e-5);
        let fs = model.evaluate(&cs, &mut h_s, 1e-5);
        let scale = fw.force.norm();
        assert!(scale > 0.0);
        assert!(
            (fw.force - fs.force).norm() <= 1e-4 * scale,
            "{fw:?} {fs:?}"
        );
    }
    // With spin: torque = (l n) x F_t + M_r.
    p.angular_velocity = v(20.0, -10.0, 3.0);
    let c = sphere_wall(&p, &wall);
    let mut h = h_w;
    let mut hr = h_w.rolling;
    let f = model.evaluate(&c, &mut h, 1e-5);
    let n = NormalResponse {
        force: f.normal_force + adhesion_of(model, &c),
        ..NormalResponse::ZERO
    };
    let m_r = rolling.rolling_torque(&c, &n, &mut hr, 1e-5).value;
    // The rolling torque is reported apart from the lever-arm torque.
    assert_eq!(f.rolling_torque, m_r);
    let expect = (c.normal * c.lever_i).cross(f.tangential_force) + m_r;
    assert!((f.torque_i - expect).norm() <= 1e-12 * f.force.norm() * 1e-3);
    // The wall takes the friction at the contact point and the reaction of
    // the rolling torque (lever arm 0).
    assert_eq!(f.torque_j, -m_r);
}

/// The adhesion the model subtracted from the contact force.
fn adhesion_of<N, Tg, Ro, Tw, Ad: AdhesionLaw<f64>>(
    model: &Model<N, Tg, Ro, Tw, Ad>,
    c: &demcontact::geometry::Contact<f64>,
) -> f64 {
    model.adhesion.adhesion_force(c)
}

fn hertz_mindlin_torque_cohesion<T: Real>(
) -> Model<Hertz<T>, Mindlin<T>, ConstantTorque<T>, (), LinearAdhesion<T>> {
    Model {
        normal: Hertz::new(T::c(1e8), HertzDamping::CriticalFraction(T::c(0.2)), false).unwrap(),
        tangential: Mindlin::new(T::c(4e7), T::c(0.4), T::ZERO).unwrap(),
        rolling: ConstantTorque::new(RollingFriction::Length(T::c(2e-5)), T::c(1.0), T::c(0.4))
            .unwrap(),
        twisting: (),
        adhesion: LinearAdhesion::new(T::c(1e-3), T::c(50.0)).unwrap(),
    }
}

fn thornton_ning_mindlin_epsd<T: Real>() -> Model<ThorntonNing<T>, Mindlin<T>, Epsd<T>, (), ()> {
    Model {
        normal: ThorntonNing::new(T::c(1e8), T::c(2e6), Some(T::c(5e-6))).unwrap(),
        tangential: Mindlin::new(T::c(4e7), T::c(0.5), T::c(0.2)).unwrap(),
        rolling: Epsd::new(T::c(0.1), T::c(1e4), T::c(0.3), T::c(5.6)).unwrap(),
        twisting: (),
        adhesion: (),
    }
}

fn tsuji_spring_epsd<T: Real>() -> Model<Hertz<T>, CoulombSpring<T>, Epsd<T>, (), LinearAdhesion<T>>
{
    Model {
        normal: Hertz::new(T::c(1e8), HertzDamping::Tsuji(T::c(0.5)), true).unwrap(),
        tangential: CoulombSpring::new(T::c(2e3), T::c(0.3), T::c(0.1)).unwrap(),
        rolling: Epsd::new(T::c(0.05), T::c(1e4), T::ZERO, T::ZERO).unwrap(),
        twisting: (),
        adhesion: LinearAdhesion::with_cutoff(T::c(5e-4), T::c(1e-5)).unwrap(),
    }
}

fn linear_mindlin_dimensionless<T: Real>(
) -> Model<LinearSpringDashpot<T>, Mindlin<T>, ConstantTorque<T>, (), ()> {
    Model {
        normal: LinearSpringDashpot::new(T::c(1e4), T::c(0.3), false).unwrap(),
        tangential: Mindlin::new(T::c(4e7), T::c(0.5), T::ZERO).unwrap(),
        rolling: ConstantTorque::new(
            RollingFriction::Dimensionless(T::c(0.05)),
            T::ZERO,
            T::c(0.4),
        )
        .unwrap(),
        twisting: (),
        adhesion: (),
    }
}

fn all_pairs<T: Real>(tol: f64) {
    pair_symmetry(&hertz_mindlin_torque_cohesion::<T>(), tol, true);
    pair_symmetry(&thornton_ning_mindlin_epsd::<T>(), tol, false);
    pair_symmetry(&tsuji_spring_epsd::<T>(), tol, true);
    pair_symmetry(&linear_mindlin_dimensionless::<T>(), tol, false);
}

#[test]
fn third_law_pairs_f64() {
    all_pairs::<f64>(1e-12);
}

#[test]
fn third_law_pairs_f32() {
    all_pairs::<f32>(2e-5);
}

#[test]
fn walls_are_huge_spheres() {
    let m = hertz_mindlin_torque_cohesion::<f64>();
    wall_limit(&m, &m.rolling);
    let m = thornton_ning_mindlin_epsd::<f64>();
    wall_limit(&m, &m.rolling);
    let m = tsuji_spring_epsd::<f64>();
    wall_limit(&m, &m.rolling);
    let m = linear_mindlin_dimensionless::<f64>();
    wall_limit(&m, &m.rolling);
}
