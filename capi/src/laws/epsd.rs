//! C ABI: the parameters of the elastic-plastic spring-dashpot rolling law
//! (`dc_model_spec.epsd`, kernel law [`demcontact::rolling::epsd::Epsd`]).

use super::codes::*;
use super::{named, FieldError};
use demcontact::real::Real;
use demcontact::rolling::epsd::Epsd;

/// Parameters of the elastic-plastic spring-dashpot rolling law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EpsdSpec<T> {
    /// Dimensionless rolling friction mu_r / R*, >= 0.
    pub rolling_friction: T,
    /// Normal stiffness k_n (N/m), > 0: k_r = 2.25 k_n mu_r'^2 R*^2.
    pub normal_stiffness: T,
    /// Fraction of critical rolling damping, in [0, 1).
    pub damping_fraction: T,
    /// Inertia factor kappa >= 0: rolling inertia kappa m* R*^2 (5.6 for
    /// two equal solid spheres, 1.4 for a sphere on a wall); > 0 when the
    /// damping fraction is.
    pub inertia_factor: T,
}

/// Prepares the law: every number checked by the kernel's constructor.
pub(crate) fn prepare<T: Real>(s: &EpsdSpec<T>) -> Result<Epsd<T>, FieldError> {
    named(
        Epsd::new(
            s.rolling_friction,
            s.normal_stiffness,
            s.damping_fraction,
            s.inertia_factor,
        ),
        &[
            ("rolling_friction", DC_FIELD_EPSD_ROLLING_FRICTION),
            ("normal_stiffness", DC_FIELD_EPSD_NORMAL_STIFFNESS),
            ("damping_fraction", DC_FIELD_EPSD_DAMPING_FRACTION),
            ("inertia_factor", DC_FIELD_EPSD_INERTIA_FACTOR),
        ],
    )
}
