//! The C ABI against the generic Rust model: the descriptor path
//! (`dc_model_prepare` + `dc_model_evaluate*`) gives bit for bit what the
//! composed Rust model gives, for every input in the domain.

use crate::common::v3;
use crate::gen::*;
use crate::linear::{case, model, Case};
use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{sphere_sphere, sphere_wall, Contact, Wall};
use demcontact::Real;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// `dc_model_prepare` of precision `T` (through `CPrecision`) into zeroed
/// storage: the status and the model.
pub fn prepare<T: CPrecision>(spec: &ModelSpec<T>) -> (Status, T::Model) {
    // SAFETY: the model storage is an array of integer words, for which all
    // zeros is a valid (unprepared) value.
    let mut m: T::Model = unsafe { core::mem::zeroed() };
    // SAFETY: `spec` and `m` are references; `bad_field` may be NULL.
    let s = unsafe { T::dc_model_prepare(spec, &mut m, core::ptr::null_mut()) };
    (s, m)
}

/// The spec of a linear case.
pub fn linear_spec<T: Real>(k: &Case) -> ModelSpec<T> {
    ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        linear_normal: LinearNormalSpec {
            stiffness: T::c(k.params.kn),
            damping_fraction: T::c(k.params.zeta),
            clamp: u32::from(k.params.clamp),
            ..Default::default()
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: T::c(k.params.kt),
            friction: T::c(k.params.mu),
            damping_fraction: T::c(k.params.zeta_t),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// `dc_model_evaluate_pair`, `dc_model_evaluate` (on the kinematics from
/// `dc_contact_sphere_sphere`) and `dc_model_evaluate_wall` equal the
/// generic model bit for bit, histories included.
fn descriptor_is_generic_model<T: CPrecision>(k: &Case) -> Result<(), TestCaseError> {
    let (status, cm) = prepare::<T>(&linear_spec::<T>(k));
    prop_assert_eq!(status, Status::Ok);
    let rust = model::<T>(&k.params);
    let (a, b) = k.pair.particles::<T>();
    let dt = T::c(k.params.dt(k.pair.effective_mass()));
    let h0 = ContactHistory {
        tangential: v3::<T>(k.history),
        ..Default::default()
    };
    let expect_h = &mut h0.clone();
    let expect = rust.evaluate(&sphere_sphere(&a, &b), expect_h, dt);

    let (mut h, mut out) = (h0, ContactForces::default());
    prop_assert_eq!(
        unsafe { T::dc_model_evaluate_pair(&cm, &a, &b, dt, &mut h, &mut out) },
        Status::Ok
    );
    prop_assert_eq!((out, h), (expect, *expect_h));

    // dc_model_evaluate takes the host's contact, makes its normal exactly
    // unit and v_t orthogonal to it (documented), then evaluates.
    let mut c = Contact::default();
    prop_assert_eq!(
        unsafe { T::dc_contact_sphere_sphere(&a, &b, &mut c) },
        Status::Ok
    );
    prop_assert_eq!(c, sphere_sphere(&a, &b));
    let (mut h, mut out) = (h0, ContactForces::default());
    prop_assert_eq!(
        unsafe { T::dc_model_evaluate(&cm, &c, dt, &mut h, &mut out) },
        Status::Ok
    );
    let mut unit = c;
    unit.normal = c.normal * (T::ONE / c.normal.norm());
    unit.tangential_velocity = c.tangential_velocity.reject(unit.normal);
    let expect_h = &mut h0.clone();
    let expect = rust.evaluate(&unit, expect_h, dt);
    prop_assert_eq!((out, h), (expect, *expect_h));

    // A wall through b's centre, facing a.
    let normal = a.position - b.position;
    if let Ok(w) = Wall::new(b.position, normal, b.velocity) {
        let expect_h = &mut h0.clone();
        let expect = rust.evaluate(&sphere_wall(&a, &w), expect_h, dt);
        let (mut h, mut out) = (h0, ContactForces::default());
        let raw = Wall { normal, ..w };
        prop_assert_eq!(
            unsafe { T::dc_model_evaluate_wall(&cm, &a, &raw, dt, &mut h, &mut out) },
            Status::Ok
        );
        prop_assert_eq!((out, h), (expect, *expect_h));
    }
    Ok(())
}
property!(
    descriptor_equals_generic,
    case(Gap::AnyOrCoincident),
    descriptor_is_generic_model
);
