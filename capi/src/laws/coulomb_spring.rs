//! C ABI: the parameters of the incremental tangential spring with Coulomb
//! limit (`dc_model_spec.coulomb_spring`, kernel law
//! [`demcontact::tangential::spring::CoulombSpring`]).

use super::codes::*;
use super::{named, FieldError};
use crate::Error;
use demcontact::real::Real;
use demcontact::tangential::spring::{CoulombSpring, TangentialDamping};

/// Parameters of the incremental tangential spring with Coulomb limit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CoulombSpringSpec<T> {
    /// Tangential stiffness k_t (N/m), > 0.
    pub stiffness: T,
    /// Coulomb friction coefficient mu, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping, in [0, 1); 0 for none. Read
    /// when `damping_form` is `DC_TANGENTIAL_DAMPING_CRITICAL_FRACTION` (0).
    pub damping_fraction: T,
    /// A `DC_TANGENTIAL_DAMPING_*` constant; 0 (the fraction of critical in
    /// `damping_fraction`) when zeroed.
    pub damping_form: u32,
    /// `x_t >= 0` of `DC_TANGENTIAL_DAMPING_NORMAL_SCALED`: the tangential
    /// dashpot is `x_t` times the normal law's dashpot coefficient at the
    /// contact (LAMMPS `linear_history k_t x_gammat mu`).
    pub damping_scale: T,
}

/// Prepares the law: the damping form, then every number checked by the
/// kernel's constructor.
pub(crate) fn prepare<T: Real>(s: &CoulombSpringSpec<T>) -> Result<CoulombSpring<T>, FieldError> {
    let damping = match s.damping_form {
        DC_TANGENTIAL_DAMPING_CRITICAL_FRACTION => {
            TangentialDamping::CriticalFraction(s.damping_fraction)
        }
        DC_TANGENTIAL_DAMPING_NORMAL_SCALED => TangentialDamping::NormalScaled(s.damping_scale),
        _ => return Err((Error::UnknownOption, DC_FIELD_COULOMB_SPRING_DAMPING_FORM)),
    };
    named(
        CoulombSpring::with_damping(s.stiffness, s.friction, damping),
        &[
            ("stiffness", DC_FIELD_COULOMB_SPRING_STIFFNESS),
            ("friction", DC_FIELD_COULOMB_SPRING_FRICTION),
            ("damping_fraction", DC_FIELD_COULOMB_SPRING_DAMPING_FRACTION),
            ("damping_scale", DC_FIELD_COULOMB_SPRING_DAMPING_SCALE),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forms_and_bad_fields() {
        let base = CoulombSpringSpec {
            stiffness: 4e3,
            friction: 0.4,
            damping_fraction: 0.2,
            damping_form: 0,
            damping_scale: 7.0,
        };
        assert_eq!(
            prepare(&base).unwrap(),
            CoulombSpring::new(4e3, 0.4, 0.2).unwrap()
        );
        let scaled = CoulombSpringSpec {
            damping_form: DC_TANGENTIAL_DAMPING_NORMAL_SCALED,
            ..base
        };
        let law = prepare(&scaled).unwrap();
        assert_eq!(law.damping_coefficient(1e-3, 0.5), 3.5);
        let cases = [
            (
                CoulombSpringSpec {
                    damping_form: 2,
                    ..base
                },
                Error::UnknownOption,
                DC_FIELD_COULOMB_SPRING_DAMPING_FORM,
            ),
            (
                CoulombSpringSpec {
                    damping_scale: -1.0,
                    ..scaled
                },
                Error::OutOfDomain,
                DC_FIELD_COULOMB_SPRING_DAMPING_SCALE,
            ),
            (
                CoulombSpringSpec {
                    damping_fraction: 1.0,
                    ..base
                },
                Error::OutOfDomain,
                DC_FIELD_COULOMB_SPRING_DAMPING_FRACTION,
            ),
        ];
        for (k, (s, e, code)) in cases.into_iter().enumerate() {
            assert_eq!(prepare(&s), Err((e, code)), "case {k}");
        }
    }
}
