//! C ABI: the options of Marshall's twisting law
//! (`dc_model_spec.twisting_marshall`, kernel law
//! [`demcontact::twisting::marshall::TwistingMarshall`]; LAMMPS `twisting
//! marshall`, which takes no coefficients).

use super::codes::*;
use super::FieldError;
use crate::Error;
use demcontact::twisting::marshall::TwistingMarshall;

/// Options of Marshall's twisting law: none yet. Its stiffness, damping and
/// limit come from the tangential law at the contact
/// (`k_t = k_s a^2 / 2`, `gamma_t = gamma_s a^2 / 2`, `mu_t = 2 mu_s a / 3`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TwistingMarshallSpec {
    /// Must be 0 (room for an option without a layout change).
    pub reserved: u32,
}

/// Prepares the law: `reserved` must be 0, else `UnknownOption` on it.
pub(crate) fn prepare(s: &TwistingMarshallSpec) -> Result<TwistingMarshall, FieldError> {
    if s.reserved == 0 {
        Ok(TwistingMarshall)
    } else {
        Err((Error::UnknownOption, DC_FIELD_TWISTING_MARSHALL_RESERVED))
    }
}
