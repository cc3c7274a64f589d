//! C ABI: the parameters of the LAMMPS spring-dashpot-slider rolling law
//! (`dc_model_spec.rolling_sds`, kernel law
//! [`demcontact::rolling::sds::RollingSds`]; LAMMPS `rolling sds k_roll
//! gamma_roll mu_roll`).

use super::codes::*;
use super::{named, FieldError};
use demcontact::real::Real;
use demcontact::rolling::sds::RollingSds;

/// Parameters of the LAMMPS `rolling sds` law, given as LAMMPS takes them.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RollingSdsSpec<T> {
    /// Rolling stiffness k_roll (N/m), > 0, on the rolling displacement
    /// (m): the torque is R* n x (-k_roll xi - gamma_roll v_r).
    pub stiffness: T,
    /// Rolling damping gamma_roll (kg/s), >= 0, on the rolling velocity
    /// v_r = R* (w_rel x n) (m/s).
    pub damping: T,
    /// Rolling friction mu_roll (dimensionless), >= 0: spring + dashpot
    /// capped at mu_roll |F_n|.
    pub friction: T,
}

/// Prepares the law: every number checked by the kernel's constructor.
pub(crate) fn prepare<T: Real>(s: &RollingSdsSpec<T>) -> Result<RollingSds<T>, FieldError> {
    named(
        RollingSds::new(s.stiffness, s.damping, s.friction),
        &[
            ("stiffness", DC_FIELD_ROLLING_SDS_STIFFNESS),
            ("damping", DC_FIELD_ROLLING_SDS_DAMPING),
            ("friction", DC_FIELD_ROLLING_SDS_FRICTION),
        ],
    )
}
