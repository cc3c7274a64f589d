//! C ABI: the parameters of the LAMMPS spring-dashpot-slider twisting law
//! (`dc_model_spec.twisting_sds`, kernel law
//! [`demcontact::twisting::sds::TwistingSds`]; LAMMPS `twisting sds k_twist
//! gamma_twist mu_twist`).

use super::codes::*;
use super::{named, FieldError};
use demcontact::real::Real;
use demcontact::twisting::sds::TwistingSds;

/// Parameters of the LAMMPS `twisting sds` law, given as LAMMPS takes them.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TwistingSdsSpec<T> {
    /// Twisting stiffness k_twist (N m/rad), > 0.
    pub stiffness: T,
    /// Twisting damping gamma_twist (N m s/rad), >= 0.
    pub damping: T,
    /// Twisting friction mu_twist (m), >= 0: spring + dashpot capped at
    /// mu_twist |F_n|.
    pub friction: T,
}

/// Prepares the law: every number checked by the kernel's constructor.
pub(crate) fn prepare<T: Real>(s: &TwistingSdsSpec<T>) -> Result<TwistingSds<T>, FieldError> {
    named(
        TwistingSds::new(s.stiffness, s.damping, s.friction),
        &[
            ("stiffness", DC_FIELD_TWISTING_SDS_STIFFNESS),
            ("damping", DC_FIELD_TWISTING_SDS_DAMPING),
            ("friction", DC_FIELD_TWISTING_SDS_FRICTION),
        ],
    )
}
