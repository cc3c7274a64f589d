//! C ABI: the parameters of the linear spring-dashpot normal law
//! (`dc_model_spec.linear_normal`, kernel law
//! [`demcontact::normal::linear::LinearSpringDashpot`]).

use super::codes::*;
use super::{flag, named, FieldError};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::real::Real;

/// Parameters of the linear spring-dashpot normal law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearNormalSpec<T> {
    /// Normal stiffness k_n (N/m), >= 0.
    pub stiffness: T,
    /// Fraction of critical damping zeta, in [0, 1).
    pub damping_fraction: T,
    /// 1: clamp the total normal force at zero (never attractive); 0: do not.
    pub clamp: u32,
}

/// Prepares the law: its numbers checked by the kernel's constructor, then
/// the `clamp` option (which does not change how a number is read).
pub(crate) fn prepare<T: Real>(
    s: &LinearNormalSpec<T>,
) -> Result<LinearSpringDashpot<T>, FieldError> {
    let law = named(
        LinearSpringDashpot::new(s.stiffness, s.damping_fraction, s.clamp == 1),
        &[
            ("stiffness", DC_FIELD_LINEAR_NORMAL_STIFFNESS),
            ("damping_fraction", DC_FIELD_LINEAR_NORMAL_DAMPING_FRACTION),
        ],
    )?;
    flag(s.clamp, DC_FIELD_LINEAR_NORMAL_CLAMP)?;
    Ok(law)
}
