//! C ABI: the parameters of the incremental tangential spring with Coulomb
//! limit (`dc_model_spec.coulomb_spring`, kernel law
//! [`demcontact::tangential::spring::CoulombSpring`]).

use super::codes::*;
use super::{named, FieldError};
use demcontact::real::Real;
use demcontact::tangential::spring::CoulombSpring;

/// Parameters of the incremental tangential spring with Coulomb limit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CoulombSpringSpec<T> {
    /// Tangential stiffness k_t (N/m), > 0.
    pub stiffness: T,
    /// Coulomb friction coefficient mu, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping, in [0, 1); 0 for none.
    pub damping_fraction: T,
}

/// Prepares the law: every number checked by the kernel's constructor.
pub(crate) fn prepare<T: Real>(s: &CoulombSpringSpec<T>) -> Result<CoulombSpring<T>, FieldError> {
    named(
        CoulombSpring::new(s.stiffness, s.friction, s.damping_fraction),
        &[
            ("stiffness", DC_FIELD_COULOMB_SPRING_STIFFNESS),
            ("friction", DC_FIELD_COULOMB_SPRING_FRICTION),
            ("damping_fraction", DC_FIELD_COULOMB_SPRING_DAMPING_FRACTION),
        ],
    )
}
