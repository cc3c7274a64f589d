//! Twisting-resistance laws: a torque along the normal opposing the relative
//! rotation about it, as LAMMPS `pair_style granular` defines them
//! ([LAMMPSGranular] "Twisting resistance"; Marshall 2009, J. Comput. Phys.
//! 228, 1541, Eqs. 29-34 and 44).
//!
//! Both laws are the same spring-dashpot-slider on the twist angle `theta`
//! (rad), kept by the host per contact
//! ([`crate::contact::ContactHistory::twisting`]), with the twist rate
//! `w_t = w_rel . n` (rad/s, `w_rel = w_i - w_j`, [`twisting_rate`]):
//!
//! 1. `theta <- theta + w_t dt`;
//! 2. `M_t = -k_t theta - gamma_t w_t` (N m), spring and dashpot together;
//! 3. if `|M_t| > mu_t |F_n|` (`F_n` the normal law's contact force,
//!    dashpot included), `M_t = -mu_t |F_n| sign(w_t)` and
//!    `theta = (mu_t |F_n| sign(w_t) - gamma_t w_t) / k_t` (the dashpot is
//!    inside the cap). As in LAMMPS the sign is that of the twist *rate*,
//!    not of the trial torque (Marshall's Eq. 34): the capped torque always
//!    opposes the rate, so it dissipates; with `w_t = 0` it is zero and
//!    the spring is emptied;
//! 4. the torque on `i` is `M_t n`; `j` receives `-M_t n`.
//!
//! They differ in where `k_t`, `gamma_t`, `mu_t` come from: given directly
//! ([`sds`], `twisting sds k_t gamma_t mu_t`), or from the tangential law
//! at the contact ([`marshall`], `twisting marshall`).
//!
//! `w_t`, and with it `theta`, is the same seen from either particle (both
//! `w_rel` and `n` change sign): the history is not negated when the pair
//! is evaluated as `(j, i)`. The spring stores `k_t theta^2 / 2` (J), the
//! elastic energy reported.
pub mod marshall;
pub mod sds;

use crate::real::Real;
use crate::vector::Vec3;

/// The twist rate `w_rel . n` (rad/s) of the relative rotation rate
/// `w_rel` about the unit normal `n` (Marshall 2009, Eq. 29).
#[inline(always)]
#[must_use]
pub fn twisting_rate<T: Real>(relative_rotation: Vec3<T>, normal: Vec3<T>) -> T {
    relative_rotation.dot(normal)
}

/// One step of the twisting spring-dashpot-slider (1-3 of the module docs)
/// with stiffness `k` (N m/rad, >= 0), damping `gamma` (N m s/rad, >= 0)
/// and friction `mu` (m, >= 0): updates `theta` (rad) and returns the
/// torque magnitude `M_t` along `n` on `i` (N m) and whether it was capped.
///
/// `k = 0` (a Marshall law at a contact whose tangential stiffness
/// vanishes) keeps `theta` at zero where LAMMPS would divide by it. Never
/// panics; finite for finite input.
#[inline(always)]
#[must_use]
pub fn twisting_step<T: Real>(
    k: T,
    gamma: T,
    mu: T,
    theta: &mut T,
    rate: T,
    f_n: T,
    dt: T,
) -> (T, bool) {
    let angle = *theta + rate * dt;
    let torque = -k * angle - gamma * rate;
    let limit = mu * f_n.abs();
    if torque.abs() > limit {
        let sign = if rate > T::ZERO {
            T::ONE
        } else if rate < T::ZERO {
            -T::ONE
        } else {
            T::ZERO
        };
        *theta = if k > T::ZERO {
            (limit * sign - gamma * rate) / k
        } else {
            T::ZERO
        };
        (-limit * sign, true)
    } else {
        *theta = angle;
        (torque, false)
    }
}
