//! C ABI: the parameters of the Thornton-Ning normal law
//! (`dc_model_spec.thornton_ning`, kernel law
//! [`demcontact::normal::thornton_ning::ThorntonNing`]).

use super::codes::*;
use super::{named, FieldError};
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::real::Real;

/// Parameters of the Thornton-Ning law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThorntonNingSpec<T> {
    /// Effective Young's modulus E* (Pa), > 0.
    pub effective_modulus: T,
    /// Yield pressure p_y (Pa), > 0.
    pub yield_pressure: T,
    /// Maximal plastic overlap (m), > 0; 0 for unlimited plastic
    /// deformation.
    pub max_plastic_overlap: T,
}

/// Prepares the law: every number checked by the kernel's constructor
/// (`max_plastic_overlap == 0` is "unlimited", `None`).
pub(crate) fn prepare<T: Real>(s: &ThorntonNingSpec<T>) -> Result<ThorntonNing<T>, FieldError> {
    let limit = if s.max_plastic_overlap == T::ZERO {
        None
    } else {
        Some(s.max_plastic_overlap)
    };
    named(
        ThorntonNing::new(s.effective_modulus, s.yield_pressure, limit),
        &[
            (
                "effective_modulus",
                DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS,
            ),
            ("yield_pressure", DC_FIELD_THORNTON_NING_YIELD_PRESSURE),
            (
                "max_plastic_overlap",
                DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP,
            ),
        ],
    )
}
