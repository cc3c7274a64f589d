//! C ABI: the parameters of the Hertz normal law (`dc_model_spec.hertz`,
//! kernel law [`demcontact::normal::hertz::Hertz`]) and its damping forms.

use super::codes::*;
use super::{field, flag, named, FieldError};
use crate::Error;
use demcontact::calibration::restitution::{hertz_damping_fraction, hertz_tsuji_alpha};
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
    /// zeta, alpha or e, as `damping_form` says.
    pub damping_parameter: T,
    /// 1: clamp the total normal force at zero (never attractive); 0: do not.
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
