//! A law that exists only in the unit tests: it proves that a law is added
//! by its law file (this one: the kernel type and its spec side) and one
//! row in its slot's table (`super::law_table!`), and that the row alone
//! makes it reachable through `dc_model_prepare`, the single-contact
//! evaluations, the bounds check of the model and the batch.
//!
//! The law: a constant repulsion `F = f` (N) while the surfaces overlap,
//! zero otherwise (no history, no damping). It reads its one parameter
//! from `dc_model_spec.linear_normal.stiffness` so that the C struct, whose
//! layout the header fixes, need not change for a test.

use super::codes::DC_FIELD_LINEAR_NORMAL_STIFFNESS;
use super::{named, FieldError, LinearNormalSpec};
use demcontact::contact::{NormalLaw, NormalResponse};
use demcontact::error::{Error, ParamError};
use demcontact::geometry::Contact;
use demcontact::real::Real;

/// Normal slot code of the test law (the next free code).
pub(crate) const DC_NORMAL_TEST_CONSTANT: u32 = 7;

/// The prepared test law: the force `f` (N, > 0).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct ConstantForce<T> {
    /// The repulsion while overlapping (N).
    pub force: T,
}

impl<T: Real> ConstantForce<T> {
    /// The law from `force` (N, finite, > 0); the error names `"force"`.
    pub(crate) fn new(force: T) -> Result<Self, ParamError> {
        if !force.is_finite() {
            Err(ParamError::new(Error::NonFinite, "force"))
        } else if force > T::ZERO {
            Ok(Self { force })
        } else {
            Err(ParamError::new(Error::OutOfDomain, "force"))
        }
    }
}

impl<T: Real> NormalLaw<T> for ConstantForce<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, _state: &mut [T; 2]) -> NormalResponse<T> {
        NormalResponse {
            force: if c.overlap > T::ZERO {
                self.force
            } else {
                T::ZERO
            },
            ..NormalResponse::ZERO
        }
    }
}

/// Prepares the test law from `linear_normal.stiffness` (read as `f`).
pub(crate) fn prepare<T: Real>(s: &LinearNormalSpec<T>) -> Result<ConstantForce<T>, FieldError> {
    named(
        ConstantForce::new(s.stiffness),
        &[("force", DC_FIELD_LINEAR_NORMAL_STIFFNESS)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::{dc_model_evaluate_pairs, Bodies};
    use crate::model::{
        dc_model_evaluate_pair, dc_model_prepare, dc_model_range, ModelF64, ModelSpec,
    };
    use crate::Status;
    use demcontact::contact::{ContactForces, ContactHistory, Model};
    use demcontact::geometry::{sphere_sphere, Particle};
    use demcontact::tangential::spring::CoulombSpring;
    use demcontact::vector::Vec3;
    use std::vec;
    use std::vec::Vec;

    fn spec(tangential: bool) -> ModelSpec<f64> {
        let mut s = ModelSpec {
            normal_law: DC_NORMAL_TEST_CONSTANT,
            linear_normal: LinearNormalSpec {
                stiffness: 0.25,
                ..Default::default()
            },
            ..Default::default()
        };
        if tangential {
            s.tangential_law = super::super::DC_TANGENTIAL_LINEAR_COULOMB;
            s.coulomb_spring.stiffness = 5e3;
            s.coulomb_spring.friction = 0.5;
        }
        s
    }

    fn pair(k: usize) -> (Particle<f64>, Particle<f64>) {
        let a = Particle {
            velocity: Vec3::new(0.1, 0.02 * (k + 1) as f64, 0.0),
            radius: 1e-3,
            mass: 1e-5,
            ..Default::default()
        };
        // Overlapping for k < 4, apart beyond.
        let b = Particle {
            position: Vec3::new(1.993e-3 + 2e-6 * k as f64, 0.0, 0.0),
            velocity: Vec3::ZERO,
            ..a
        };
        (a, b)
    }

    /// One table row makes the law reachable: prepare, the full check of
    /// the model (its code passes the bounds, the seal covers its field),
    /// the single-contact evaluation and the batch (both with the law alone
    /// and with a tangential law, the two dispatch paths of the batch), and
    /// its constructor's refusal reported on its field.
    #[test]
    fn a_law_added_by_one_row_is_prepared_evaluated_and_batched() {
        for tangential in [false, true] {
            let mut m = ModelF64 {
                opaque: [0; crate::model::DC_MODEL_WORDS],
            };
            let mut bad = 0;
            assert_eq!(
                // SAFETY: `spec(tangential)` (a temporary), `m` and `bad` are live, aligned locals,
                // as the `# Safety` section of `dc_model_prepare` requires of non-NULL pointers.
                unsafe { dc_model_prepare(&spec(tangential), &mut m, &mut bad) },
                Status::Ok
            );
            let mut range = -1.0;
            // SAFETY: `m` (prepared above) and `range` are live, aligned locals (the `# Safety`
            // section of `dc_model_range`).
            assert_eq!(unsafe { dc_model_range(&m, &mut range) }, Status::Ok);
            assert_eq!(range, 0.0);
            let direct = Model {
                normal: ConstantForce::new(0.25).unwrap(),
                tangential: CoulombSpring::new(5e3, 0.5, 0.0).unwrap(),
                rolling: (),
                twisting: (),
                adhesion: (),
            };
            let n = 6;
            let (pi, pj): (Vec<_>, Vec<_>) = (0..n).map(pair).unzip();
            let mut singles = Vec::new();
            for k in 0..n {
                let (mut h, mut out) = (ContactHistory::default(), ContactForces::default());
                // SAFETY: `m` was prepared above; `pi[k]`, `pj[k]` (`k < n`), `h` and `out` are
                // live, aligned values (the `# Safety` section of `dc_model_evaluate_pair`).
                let s =
                    unsafe { dc_model_evaluate_pair(&m, &pi[k], &pj[k], 1e-5, &mut h, &mut out) };
                assert_eq!(s, Status::Ok);
                let touching = k < 4;
                assert_eq!(out.normal_force, if touching { 0.25 } else { 0.0 }, "{k}");
                if tangential {
                    let mut h2 = ContactHistory::default();
                    let expect = direct.evaluate(&sphere_sphere(&pi[k], &pj[k]), &mut h2, 1e-5);
                    assert_eq!(out, expect, "{k}");
                    assert_eq!(h, h2, "{k}");
                    assert_eq!(out.tangential_force != Vec3::ZERO, touching, "{k}");
                }
                singles.push(out);
            }
            let soa = |ps: &[Particle<f64>]| {
                (
                    ps.iter().map(|p| p.position).collect::<Vec<_>>(),
                    ps.iter().map(|p| p.velocity).collect::<Vec<_>>(),
                    ps.iter().map(|p| p.angular_velocity).collect::<Vec<_>>(),
                    ps.iter().map(|p| p.radius).collect::<Vec<_>>(),
                    ps.iter().map(|p| p.mass).collect::<Vec<_>>(),
                )
            };
            let (a, b) = (soa(&pi), soa(&pj));
            let view = |s: &(Vec<_>, Vec<_>, Vec<_>, Vec<f64>, Vec<f64>)| Bodies {
                position: s.0.as_ptr(),
                velocity: s.1.as_ptr(),
                angular_velocity: s.2.as_ptr(),
                radius: s.3.as_ptr(),
                mass: s.4.as_ptr(),
            };
            let mut hist = vec![ContactHistory::default(); n];
            let mut out = vec![ContactForces::default(); n];
            let mut bad_index = 99;
            // SAFETY: `m` was prepared above; each `view` points to five arrays of `n` elements
            // (`a`, `b`) and `hist`, `out` hold `n` elements, all live for the call and not
            // overlapping; `bad_index` is a live local: the `# Safety` section of
            // `dc_model_evaluate_pairs`.
            let s = unsafe {
                dc_model_evaluate_pairs(
                    &m,
                    &view(&a),
                    &view(&b),
                    n,
                    1e-5,
                    hist.as_mut_ptr(),
                    out.as_mut_ptr(),
                    &mut bad_index,
                )
            };
            assert_eq!(s, Status::Ok);
            assert_eq!(out, singles);
        }
        // The constructor's refusal, on the field it reads.
        for (f, status) in [
            (0.0, Status::ErrOutOfDomain),
            (f64::NAN, Status::ErrNonFinite),
        ] {
            let mut s = spec(false);
            s.linear_normal.stiffness = f;
            let mut m = ModelF64 {
                opaque: [0; crate::model::DC_MODEL_WORDS],
            };
            let mut bad = 0;
            // SAFETY: `s`, `m` and `bad` are live, aligned locals, as the `# Safety` section of
            // `dc_model_prepare` requires of non-NULL pointers.
            assert_eq!(unsafe { dc_model_prepare(&s, &mut m, &mut bad) }, status);
            assert_eq!(bad, DC_FIELD_LINEAR_NORMAL_STIFFNESS);
        }
        // The next code is still no law.
        let mut s = spec(false);
        s.normal_law = DC_NORMAL_TEST_CONSTANT + 1;
        let mut m = ModelF64 {
            opaque: [0; crate::model::DC_MODEL_WORDS],
        };
        let mut bad = 0;
        assert_eq!(
            // SAFETY: `s`, `m` and `bad` are live, aligned locals, as the `# Safety` section of
            // `dc_model_prepare` requires of non-NULL pointers.
            unsafe { dc_model_prepare(&s, &mut m, &mut bad) },
            Status::ErrUnknownOption
        );
        assert_eq!(bad, super::super::DC_FIELD_NORMAL_LAW);
    }
}
