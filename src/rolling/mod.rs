//! Rolling-resistance laws: a torque opposing the relative rolling of two
//! bodies in contact (Persson2013 Eq. 10; docs/REFERENCES.md RF).
//!
//! Constant torque and EPSD act on the rolling part of the relative rotation rate, its
//! projection on the tangent plane `w_r = w_rel - (w_rel . n) n`
//! (`w_rel = w_i - w_j`, [`crate::geometry::Contact::relative_rotation`]);
//! the twisting part along the normal is left alone. The torque returned
//! acts on `i`; `j` receives its opposite ([`crate::contact::Model`]).
//!
//! - [`constant_torque`]: Zhou et al.'s constant-magnitude torque
//!   `mu_r |F_n|` against the rolling direction, regularised at zero.
//! - [`epsd`]: the elastic-plastic spring-dashpot with a stored spring
//!   torque, capped at the same limit.
//! - [`sds`]: LAMMPS's spring-dashpot-slider (`rolling sds`), with a stored
//!   rolling displacement, the rolling stiffness given directly and the
//!   spring and dashpot capped together.
//!
//! Every law implements [`crate::contact::RollingLaw`].
pub mod constant_torque;
pub mod epsd;
pub mod sds;

use crate::real::Real;
use crate::vector::Vec3;

/// The rolling part `w_rel - (w_rel . n) n` (rad/s) of the relative
/// rotation rate `w_rel`, for the unit normal `n`.
#[inline(always)]
#[must_use]
pub fn rolling_rate<T: Real>(relative_rotation: Vec3<T>, normal: Vec3<T>) -> Vec3<T> {
    relative_rotation.reject(normal)
}
