//! C ABI: the parameters of the linear spring-dashpot normal law
//! (`dc_model_spec.linear_normal`, kernel law
//! [`demcontact::normal::linear::LinearSpringDashpot`]) and its damping
//! forms (LAMMPS `pair_style granular` `hooke` with its damping models:
//! [`demcontact::normal::damping`]).

use super::codes::*;
use super::{field, flag, named, FieldError};
use crate::Error;
use demcontact::normal::damping::{lammps_restitution_factor, lammps_tsuji_alpha};
use demcontact::normal::linear::{LinearDamping, LinearSpringDashpot};
use demcontact::real::Real;

/// Parameters of the linear spring-dashpot normal law
/// `F = k_n delta + eta_n v_n`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearNormalSpec<T> {
    /// Normal stiffness k_n (N/m), >= 0.
    pub stiffness: T,
    /// Fraction of critical damping zeta, >= 0 (>= 1 is over-damped); read
    /// when `damping_form` is `DC_LINEAR_DAMPING_CRITICAL_FRACTION` (0).
    pub damping_fraction: T,
    /// 1: clamp the total normal force at zero (never attractive; LAMMPS
    /// `limit_damping`); 0: do not.
    pub clamp: u32,
    /// A `DC_LINEAR_DAMPING_*` constant; 0 (the fraction of critical in
    /// `damping_fraction`) when zeroed.
    pub damping_form: u32,
    /// The parameter of the other damping forms (`c`, `alpha` or `e`, as
    /// `damping_form` says); ignored by `DC_LINEAR_DAMPING_CRITICAL_FRACTION`.
    pub damping_parameter: T,
}

/// Prepares the law: the options first (`clamp`, then `damping_form`,
/// which says which field holds the damping and converts a restitution),
/// then the kernel's constructor checks the numbers.
pub(crate) fn prepare<T: Real>(
    s: &LinearNormalSpec<T>,
) -> Result<LinearSpringDashpot<T>, FieldError> {
    let clamp = flag(s.clamp, DC_FIELD_LINEAR_NORMAL_CLAMP)?;
    let p = DC_FIELD_LINEAR_NORMAL_DAMPING_PARAMETER;
    let (damping, code) = match s.damping_form {
        DC_LINEAR_DAMPING_CRITICAL_FRACTION => (
            LinearDamping::CriticalFraction(s.damping_fraction),
            DC_FIELD_LINEAR_NORMAL_DAMPING_FRACTION,
        ),
        DC_LINEAR_DAMPING_VELOCITY => (LinearDamping::Velocity(s.damping_parameter), p),
        DC_LINEAR_DAMPING_MASS_VELOCITY => (LinearDamping::MassVelocity(s.damping_parameter), p),
        DC_LINEAR_DAMPING_VISCOELASTIC => (LinearDamping::Viscoelastic(s.damping_parameter), p),
        DC_LINEAR_DAMPING_TSUJI => (LinearDamping::Tsuji(s.damping_parameter), p),
        DC_LINEAR_DAMPING_LAMMPS_TSUJI => (
            LinearDamping::Tsuji(field(lammps_tsuji_alpha(s.damping_parameter), p)?),
            p,
        ),
        DC_LINEAR_DAMPING_COEFF_RESTITUTION => (
            LinearDamping::Tsuji(field(
                lammps_restitution_factor(s.damping_parameter, false),
                p,
            )?),
            p,
        ),
        _ => return Err((Error::UnknownOption, DC_FIELD_LINEAR_NORMAL_DAMPING_FORM)),
    };
    named(
        LinearSpringDashpot::with_damping(s.stiffness, damping, clamp),
        &[
            ("stiffness", DC_FIELD_LINEAR_NORMAL_STIFFNESS),
            ("damping", code),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(form: u32, p: f64) -> LinearNormalSpec<f64> {
        LinearNormalSpec {
            stiffness: 2e5,
            damping_fraction: 0.3,
            clamp: 0,
            damping_form: form,
            damping_parameter: p,
        }
    }

    /// Each form reads its field and gives the kernel law of its LAMMPS
    /// model; a zeroed form is today's fraction of critical, bit for bit.
    #[test]
    fn forms_map_to_the_kernel_law() {
        let k = 2e5;
        let law = prepare(&spec(DC_LINEAR_DAMPING_CRITICAL_FRACTION, 9.0)).unwrap();
        assert_eq!(law, LinearSpringDashpot::new(k, 0.3, false).unwrap());
        let cases = [
            (
                DC_LINEAR_DAMPING_VELOCITY,
                2.0,
                LinearDamping::Velocity(2.0),
            ),
            (
                DC_LINEAR_DAMPING_MASS_VELOCITY,
                2.0,
                LinearDamping::MassVelocity(2.0),
            ),
            (
                DC_LINEAR_DAMPING_VISCOELASTIC,
                2.0,
                LinearDamping::Viscoelastic(2.0),
            ),
            (DC_LINEAR_DAMPING_TSUJI, 0.4, LinearDamping::Tsuji(0.4)),
            (
                DC_LINEAR_DAMPING_LAMMPS_TSUJI,
                0.5,
                LinearDamping::Tsuji(lammps_tsuji_alpha(0.5).unwrap()),
            ),
            (
                DC_LINEAR_DAMPING_COEFF_RESTITUTION,
                0.5,
                LinearDamping::Tsuji(lammps_restitution_factor(0.5, false).unwrap()),
            ),
        ];
        for (form, p, damping) in cases {
            let got = prepare(&spec(form, p)).unwrap();
            assert_eq!(
                got,
                LinearSpringDashpot::with_damping(k, damping, false).unwrap()
            );
        }
        // coeff_restitution is exact for the unclamped linear law:
        // eta_n = 2 zeta sqrt(m* k) with zeta of the closed form.
        let law = prepare(&spec(DC_LINEAR_DAMPING_COEFF_RESTITUTION, 0.5)).unwrap();
        let zeta = demcontact::calibration::restitution::linear_damping_fraction(0.5f64).unwrap();
        let eta = law.damping_coefficient(1e-6, 1e-3, 2e-3);
        let expect = 2.0 * zeta * (2e-3f64 * k).sqrt();
        assert!((eta - expect).abs() < 1e-12 * expect, "{eta} {expect}");
    }

    #[test]
    fn bad_fields_are_named() {
        let cases = [
            (
                spec(7, 0.0),
                Error::UnknownOption,
                DC_FIELD_LINEAR_NORMAL_DAMPING_FORM,
            ),
            (
                spec(DC_LINEAR_DAMPING_VELOCITY, -1.0),
                Error::OutOfDomain,
                DC_FIELD_LINEAR_NORMAL_DAMPING_PARAMETER,
            ),
            (
                spec(DC_LINEAR_DAMPING_MASS_VELOCITY, f64::NAN),
                Error::NonFinite,
                DC_FIELD_LINEAR_NORMAL_DAMPING_PARAMETER,
            ),
            (
                spec(DC_LINEAR_DAMPING_LAMMPS_TSUJI, 1.5),
                Error::OutOfDomain,
                DC_FIELD_LINEAR_NORMAL_DAMPING_PARAMETER,
            ),
            (
                spec(DC_LINEAR_DAMPING_COEFF_RESTITUTION, 0.0),
                Error::OutOfDomain,
                DC_FIELD_LINEAR_NORMAL_DAMPING_PARAMETER,
            ),
            (
                LinearNormalSpec {
                    damping_fraction: -0.5,
                    ..spec(0, 0.0)
                },
                Error::OutOfDomain,
                DC_FIELD_LINEAR_NORMAL_DAMPING_FRACTION,
            ),
            (
                LinearNormalSpec {
                    clamp: 2,
                    ..spec(9, 0.0)
                },
                Error::UnknownOption,
                DC_FIELD_LINEAR_NORMAL_CLAMP,
            ),
        ];
        for (k, (s, e, code)) in cases.into_iter().enumerate() {
            assert_eq!(prepare(&s), Err((e, code)), "case {k}");
        }
        // Over-damped fractions are accepted.
        assert!(prepare(&LinearNormalSpec {
            damping_fraction: 2.5,
            ..spec(0, 0.0)
        })
        .is_ok());
    }
}
