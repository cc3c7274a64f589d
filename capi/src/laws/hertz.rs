//! C ABI: the parameters of the Hertz normal law (`dc_model_spec.hertz`,
//! kernel law [`demcontact::normal::hertz::Hertz`]) and its damping forms.

use super::codes::*;
use super::{field, flag, named, FieldError};
use crate::Error;
use demcontact::calibration::restitution::{hertz_damping_fraction, hertz_tsuji_alpha};
use demcontact::normal::damping::{lammps_restitution_factor, lammps_tsuji_alpha};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::real::Real;

/// Parameters of the Hertz normal law
/// `F = (4/3) E* sqrt(R*) delta^(3/2) + c_n v_n`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HertzSpec<T> {
    /// Effective Young's modulus E* (Pa), > 0.
    pub effective_modulus: T,
    /// A `DC_HERTZ_DAMPING_*` constant.
    pub damping_form: u32,
    /// zeta, alpha, c or e, as `damping_form` says.
    pub damping_parameter: T,
    /// 1: clamp the total normal force at zero (never attractive; LAMMPS
    /// `limit_damping`); 0: do not.
    pub clamp: u32,
}

/// Prepares the law. The options first (`clamp`, then `damping_form`: they
/// decide how `damping_parameter` is read, and the restitution forms
/// convert it with the kernel's calibration maps), then the kernel's
/// constructor checks the numbers.
pub(crate) fn prepare<T: Real>(s: &HertzSpec<T>) -> Result<Hertz<T>, FieldError> {
    let clamp = flag(s.clamp, DC_FIELD_HERTZ_CLAMP)?;
    let p = DC_FIELD_HERTZ_DAMPING_PARAMETER;
    let damping = match s.damping_form {
        DC_HERTZ_DAMPING_NONE => HertzDamping::None,
        DC_HERTZ_DAMPING_CRITICAL_FRACTION => HertzDamping::CriticalFraction(s.damping_parameter),
        DC_HERTZ_DAMPING_TSUJI => HertzDamping::Tsuji(s.damping_parameter),
        DC_HERTZ_DAMPING_RESTITUTION => HertzDamping::CriticalFraction(field(
            hertz_damping_fraction(s.damping_parameter, clamp),
            p,
        )?),
        DC_HERTZ_DAMPING_TSUJI_RESTITUTION => {
            let alpha = field(hertz_tsuji_alpha(s.damping_parameter), p)?;
            // Tsuji's fit is of the unclamped law: clamped it would deliver
            // another restitution.
            if clamp {
                return Err((Error::Inconsistent, DC_FIELD_HERTZ_CLAMP));
            }
            HertzDamping::Tsuji(alpha)
        }
        DC_HERTZ_DAMPING_VELOCITY => HertzDamping::Velocity(s.damping_parameter),
        DC_HERTZ_DAMPING_MASS_VELOCITY => HertzDamping::MassVelocity(s.damping_parameter),
        DC_HERTZ_DAMPING_VISCOELASTIC => HertzDamping::Viscoelastic(s.damping_parameter),
        DC_HERTZ_DAMPING_LAMMPS_TSUJI => {
            HertzDamping::Tsuji(field(lammps_tsuji_alpha(s.damping_parameter), p)?)
        }
        DC_HERTZ_DAMPING_COEFF_RESTITUTION => HertzDamping::Tsuji(field(
            lammps_restitution_factor(s.damping_parameter, true),
            p,
        )?),
        _ => return Err((Error::UnknownOption, DC_FIELD_HERTZ_DAMPING_FORM)),
    };
    named(
        Hertz::new(s.effective_modulus, damping, clamp),
        &[
            ("effective_modulus", DC_FIELD_HERTZ_EFFECTIVE_MODULUS),
            ("damping", p),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(form: u32, p: f64, clamp: u32) -> HertzSpec<f64> {
        HertzSpec {
            effective_modulus: 3e8,
            damping_form: form,
            damping_parameter: p,
            clamp,
        }
    }

    /// The LAMMPS forms give the kernel law of their model.
    #[test]
    fn lammps_forms() {
        let e = 3e8;
        let cases = [
            (DC_HERTZ_DAMPING_VELOCITY, 2.0, HertzDamping::Velocity(2.0)),
            (
                DC_HERTZ_DAMPING_MASS_VELOCITY,
                2.0,
                HertzDamping::MassVelocity(2.0),
            ),
            (
                DC_HERTZ_DAMPING_VISCOELASTIC,
                2.0,
                HertzDamping::Viscoelastic(2.0),
            ),
            (
                DC_HERTZ_DAMPING_LAMMPS_TSUJI,
                0.5,
                HertzDamping::Tsuji(lammps_tsuji_alpha(0.5).unwrap()),
            ),
            (
                DC_HERTZ_DAMPING_COEFF_RESTITUTION,
                0.5,
                HertzDamping::Tsuji(lammps_restitution_factor(0.5, true).unwrap()),
            ),
        ];
        for clamp in [0, 1] {
            for (form, p, damping) in cases {
                assert_eq!(
                    prepare(&spec(form, p, clamp)).unwrap(),
                    Hertz::new(e, damping, clamp == 1).unwrap()
                );
            }
        }
        // LAMMPS's tsuji rebounds with more than e (LAMMPS.md: 0.616 for 0.5).
        let law = prepare(&spec(DC_HERTZ_DAMPING_LAMMPS_TSUJI, 0.5, 0)).unwrap();
        let r = law.restitution().unwrap();
        assert!((r - 0.616).abs() < 1e-3, "{r}");
        // coeff_restitution is the exact unclamped map.
        for e0 in [0.1, 0.5, 0.9] {
            let law = prepare(&spec(DC_HERTZ_DAMPING_COEFF_RESTITUTION, e0, 0)).unwrap();
            let r = law.restitution().unwrap();
            assert!((r - e0).abs() < 1e-12, "{e0}: {r}");
            let clamped = prepare(&spec(DC_HERTZ_DAMPING_COEFF_RESTITUTION, e0, 1)).unwrap();
            assert!(clamped.restitution().unwrap() > e0);
        }
        for (form, p, err) in [
            (DC_HERTZ_DAMPING_VELOCITY, -1.0, Error::OutOfDomain),
            (
                DC_HERTZ_DAMPING_VISCOELASTIC,
                f64::INFINITY,
                Error::NonFinite,
            ),
            (DC_HERTZ_DAMPING_LAMMPS_TSUJI, 1.5, Error::OutOfDomain),
            (DC_HERTZ_DAMPING_COEFF_RESTITUTION, 0.0, Error::OutOfDomain),
        ] {
            assert_eq!(
                prepare(&spec(form, p, 0)),
                Err((err, DC_FIELD_HERTZ_DAMPING_PARAMETER))
            );
        }
    }
}
