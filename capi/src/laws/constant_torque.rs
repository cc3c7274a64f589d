//! C ABI: the parameters of the constant-torque rolling law
//! (`dc_model_spec.constant_torque`, kernel law
//! [`demcontact::rolling::constant_torque::ConstantTorque`]).

use super::codes::*;
use super::{flag, named, FieldError};
use demcontact::real::Real;
use demcontact::rolling::constant_torque::{ConstantTorque, RollingFriction};

/// Parameters of the constant-torque rolling law
/// `M_r = -mu_r |F_n| w_hat`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstantTorqueSpec<T> {
    /// mu_r (m) if `dimensionless` is 0, mu_r / R* if 1; >= 0.
    pub rolling_friction: T,
    /// 0: `rolling_friction` is a length; 1: it is dimensionless.
    pub dimensionless: u32,
    /// Smoothing rate w_0 (rad/s), >= 0; 0 turns the smooth ramp off.
    pub regularisation_rate: T,
    /// Inertia factor kappa >= 0 of the sign-safe cap
    /// `|M_r| <= kappa m* R*^2 |w_r| / dt` (0.4 is safe for solid spheres);
    /// 0 turns it off. Not both zero.
    pub inertia_factor: T,
}

/// Prepares the law: the `dimensionless` option first (it decides how
/// `rolling_friction` is read), then the kernel's constructor checks the
/// numbers.
pub(crate) fn prepare<T: Real>(s: &ConstantTorqueSpec<T>) -> Result<ConstantTorque<T>, FieldError> {
    let friction = if flag(s.dimensionless, DC_FIELD_CONSTANT_TORQUE_DIMENSIONLESS)? {
        RollingFriction::Dimensionless(s.rolling_friction)
    } else {
        RollingFriction::Length(s.rolling_friction)
    };
    named(
        ConstantTorque::new(friction, s.regularisation_rate, s.inertia_factor),
        &[
            (
                "rolling_friction",
                DC_FIELD_CONSTANT_TORQUE_ROLLING_FRICTION,
            ),
            (
                "regularisation_rate",
                DC_FIELD_CONSTANT_TORQUE_REGULARISATION_RATE,
            ),
            ("inertia_factor", DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR),
        ],
    )
}
