//! Tests of the LAMMPS rolling and twisting laws through the descriptor:
//! the prepared laws against the kernel's, bit for bit, and every bad field.

use super::*;
use crate::model::{
    dc_model_evaluate_pair, dc_model_evaluate_pair_f32, dc_model_evaluate_wall,
    dc_model_evaluate_wall_f32, dc_model_prepare, dc_model_prepare_f32, ModelF32, ModelF64,
    ModelSpec,
};
use crate::Status;
use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::{sphere_sphere, sphere_wall, Particle, Wall};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::real::Real;
use demcontact::rolling::sds::RollingSds;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::twisting::marshall::TwistingMarshall;
use demcontact::twisting::sds::TwistingSds;
use demcontact::vector::Vec3;

fn spec<T: Real>() -> ModelSpec<T> {
    ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        rolling_law: DC_ROLLING_SDS,
        linear_normal: LinearNormalSpec {
            stiffness: T::c(1e4),
            damping_fraction: T::c(0.2),
            ..Default::default()
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: T::c(8e3),
            friction: T::c(0.3),
            damping_fraction: T::c(0.1),
            ..Default::default()
        },
        rolling_sds: RollingSdsSpec {
            stiffness: T::c(2e3),
            damping: T::c(0.05),
            friction: T::c(0.1),
        },
        ..Default::default()
    }
}

fn particles<T: Real>() -> (Particle<T>, Particle<T>) {
    let a = Particle {
        velocity: Vec3::new(T::c(0.1), T::c(0.2), T::ZERO),
        angular_velocity: Vec3::new(T::c(10.0), T::c(-30.0), T::c(20.0)),
        radius: T::c(1e-3),
        mass: T::c(1e-5),
        ..Default::default()
    };
    let b = Particle {
        position: Vec3::new(T::c(2.49e-3), T::c(1e-4), T::ZERO),
        angular_velocity: Vec3::new(T::c(-5.0), T::c(8.0), T::c(-40.0)),
        radius: T::c(1.5e-3),
        mass: T::c(3e-5),
        ..a
    };
    (a, b)
}

/// Evaluates `steps` contacts of a pair and of a wall through `prepare` +
/// the single entry points and compares them with the generic model `m`.
macro_rules! check_against {
    ($model:ty, $prepare:ident, $pair:ident, $wall:ident, $t:ty, $spec:expr, $direct:expr) => {{
        let spec: ModelSpec<$t> = $spec;
        let mut m = <$model>::default_zeroed();
        // SAFETY: `spec` and `m` are live, aligned locals and `bad_field` is NULL, which
        // `dc_model_prepare` accepts (its `# Safety` section asks only that non-NULL pointers
        // be valid and aligned).
        let s = unsafe { $prepare(&spec, &mut m, core::ptr::null_mut()) };
        assert_eq!(s, Status::Ok);
        let direct = $direct;
        let (a, mut b) = particles::<$t>();
        let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
        let mut out = ContactForces::default();
        let mut touched = false;
        for k in 0..8 {
            b.position.y = <$t>::c(1e-4 + 2e-5 * k as f64);
            // SAFETY: `m` was prepared above; the particles, `h1` and `out` are live, aligned
            // locals (the `# Safety` section of `dc_model_evaluate_pair`).
            let s = unsafe { $pair(&m, &a, &b, <$t>::c(1e-5), &mut h1, &mut out) };
            assert_eq!(s, Status::Ok);
            let expect = direct.evaluate(&sphere_sphere(&a, &b), &mut h2, <$t>::c(1e-5));
            assert_eq!(out, expect, "pair step {k}: {h1:?} {h2:?}");
            assert_eq!(h1, h2);
            touched |= h1.rolling != Vec3::ZERO;
        }
        assert!(touched, "the rolling history must be in use");
        let wall = Wall::new(
            Vec3::ZERO,
            Vec3::new(<$t>::ZERO, <$t>::ZERO, <$t>::ONE),
            Vec3::ZERO,
        )
        .unwrap();
        let (mut p, _) = particles::<$t>();
        let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
        for k in 0..6 {
            p.position.z = <$t>::c(0.97e-3 + 4e-6 * k as f64);
            // SAFETY: `m` was prepared above; `p`, `wall`, `h1` and `out` are live, aligned
            // locals (the `# Safety` section of `dc_model_evaluate_wall`).
            let s = unsafe { $wall(&m, &p, &wall, <$t>::c(1e-5), &mut h1, &mut out) };
            assert_eq!(s, Status::Ok);
            let expect = direct.evaluate(&sphere_wall(&p, &wall), &mut h2, <$t>::c(1e-5));
            assert_eq!(out, expect);
            assert_eq!(h1, h2);
        }
        assert!(h1.rolling != Vec3::ZERO);
    }};
}

trait Zeroed {
    fn default_zeroed() -> Self;
}
impl Zeroed for ModelF64 {
    fn default_zeroed() -> Self {
        ModelF64 {
            opaque: [0; crate::model::DC_MODEL_WORDS],
        }
    }
}
impl Zeroed for ModelF32 {
    fn default_zeroed() -> Self {
        ModelF32 {
            opaque: [0; crate::model::DC_MODEL_WORDS],
        }
    }
}

fn model<T: Real, Tw>(
    twisting: Tw,
) -> Model<LinearSpringDashpot<T>, CoulombSpring<T>, RollingSds<T>, Tw, ()> {
    Model {
        normal: LinearSpringDashpot::new(T::c(1e4), T::c(0.2), false).unwrap(),
        tangential: CoulombSpring::new(T::c(8e3), T::c(0.3), T::c(0.1)).unwrap(),
        rolling: RollingSds::new(T::c(2e3), T::c(0.05), T::c(0.1)).unwrap(),
        twisting,
        adhesion: (),
    }
}

fn twisting_sds_spec<T: Real>() -> ModelSpec<T> {
    ModelSpec {
        twisting_law: DC_TWISTING_SDS,
        twisting_sds: TwistingSdsSpec {
            stiffness: T::c(1e-3),
            damping: T::c(1e-8),
            friction: T::c(1e-4),
        },
        ..spec()
    }
}

fn twisting_sds<T: Real>() -> TwistingSds<T> {
    TwistingSds::new(T::c(1e-3), T::c(1e-8), T::c(1e-4)).unwrap()
}

fn marshall_spec<T: Real>() -> ModelSpec<T> {
    ModelSpec {
        twisting_law: DC_TWISTING_MARSHALL,
        ..spec()
    }
}

/// The descriptor's `DC_ROLLING_SDS`, `DC_TWISTING_SDS` and
/// `DC_TWISTING_MARSHALL` give bit for bit what the generic model gives,
/// pairs and walls, f64 and f32.
#[test]
fn rolling_and_twisting_descriptor_match_the_generic_model() {
    check_against!(
        ModelF64,
        dc_model_prepare,
        dc_model_evaluate_pair,
        dc_model_evaluate_wall,
        f64,
        spec(),
        model::<f64, ()>(())
    );
    check_against!(
        ModelF32,
        dc_model_prepare_f32,
        dc_model_evaluate_pair_f32,
        dc_model_evaluate_wall_f32,
        f32,
        spec(),
        model::<f32, ()>(())
    );
    check_against!(
        ModelF64,
        dc_model_prepare,
        dc_model_evaluate_pair,
        dc_model_evaluate_wall,
        f64,
        twisting_sds_spec(),
        model::<f64, _>(twisting_sds::<f64>())
    );
    check_against!(
        ModelF32,
        dc_model_prepare_f32,
        dc_model_evaluate_pair_f32,
        dc_model_evaluate_wall_f32,
        f32,
        twisting_sds_spec(),
        model::<f32, _>(twisting_sds::<f32>())
    );
    check_against!(
        ModelF64,
        dc_model_prepare,
        dc_model_evaluate_pair,
        dc_model_evaluate_wall,
        f64,
        marshall_spec(),
        model::<f64, _>(TwistingMarshall)
    );
    check_against!(
        ModelF32,
        dc_model_prepare_f32,
        dc_model_evaluate_pair_f32,
        dc_model_evaluate_wall_f32,
        f32,
        marshall_spec(),
        model::<f32, _>(TwistingMarshall)
    );
}

#[test]
fn rolling_and_twisting_prepare_names_every_bad_field() {
    type Case = (fn(&mut ModelSpec<f64>), Status, u32);
    let cases: [Case; 11] = [
        (
            |s| {
                *s = twisting_sds_spec();
                s.twisting_sds.stiffness = 0.0
            },
            Status::ErrOutOfDomain,
            DC_FIELD_TWISTING_SDS_STIFFNESS,
        ),
        (
            |s| {
                *s = twisting_sds_spec();
                s.twisting_sds.damping = f64::NAN
            },
            Status::ErrNonFinite,
            DC_FIELD_TWISTING_SDS_DAMPING,
        ),
        (
            |s| {
                *s = twisting_sds_spec();
                s.twisting_sds.friction = -1e-4
            },
            Status::ErrOutOfDomain,
            DC_FIELD_TWISTING_SDS_FRICTION,
        ),
        (
            |s| {
                *s = marshall_spec();
                s.twisting_marshall.reserved = 1
            },
            Status::ErrUnknownOption,
            DC_FIELD_TWISTING_MARSHALL_RESERVED,
        ),
        (
            |s| s.twisting_law = DC_TWISTING_MARSHALL + 1,
            Status::ErrUnknownOption,
            DC_FIELD_TWISTING_LAW,
        ),
        (
            |s| s.rolling_sds.stiffness = 0.0,
            Status::ErrOutOfDomain,
            DC_FIELD_ROLLING_SDS_STIFFNESS,
        ),
        (
            |s| s.rolling_sds.stiffness = f64::NAN,
            Status::ErrNonFinite,
            DC_FIELD_ROLLING_SDS_STIFFNESS,
        ),
        (
            |s| s.rolling_sds.damping = -1.0,
            Status::ErrOutOfDomain,
            DC_FIELD_ROLLING_SDS_DAMPING,
        ),
        (
            |s| s.rolling_sds.damping = f64::INFINITY,
            Status::ErrNonFinite,
            DC_FIELD_ROLLING_SDS_DAMPING,
        ),
        (
            |s| s.rolling_sds.friction = -0.1,
            Status::ErrOutOfDomain,
            DC_FIELD_ROLLING_SDS_FRICTION,
        ),
        (
            |s| s.rolling_sds.friction = f64::NAN,
            Status::ErrNonFinite,
            DC_FIELD_ROLLING_SDS_FRICTION,
        ),
    ];
    for (k, (edit, status, field)) in cases.iter().enumerate() {
        let mut s = spec::<f64>();
        edit(&mut s);
        let mut m = ModelF64::default_zeroed();
        let before = m.opaque;
        let mut bad = u32::MAX;
        // SAFETY: `s`, `m` and `bad` are live, aligned locals (what `dc_model_prepare` requires
        // of non-NULL pointers).
        let got = unsafe { dc_model_prepare(&s, &mut m, &mut bad) };
        assert_eq!((got, bad), (*status, *field), "case {k}");
        assert_eq!(m.opaque, before, "case {k}: output untouched on failure");
    }
}
