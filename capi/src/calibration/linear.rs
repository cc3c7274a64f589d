//! C ABI of the linear spring-dashpot's calibration: restitution and damping
//! fraction maps and contact duration (`demcontact::calibration::restitution`, `timestep`), and the
//! Cundall-Strack, Tsuji and Rayleigh time steps
//! (`demcontact::calibration::timestep`).

use super::super::output;
use super::super::{CPrecision, Status};

/// Coefficient of restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the unclamped linear spring-dashpot (TriaxialVoigt Eq. 7).
///
/// - `damping_fraction`: fraction of critical damping zeta, in [0, 1).
/// - `out`: restitution e, in [0, 1] (0 once it underflows: zeta above
///   about 0.99999, 0.9995 in the f32 twin).
///
/// Accuracy: the closed form to a few eps; non-increasing in zeta.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_restitution_from_damping_fraction")]
pub(crate) unsafe fn restitution_from_damping_fraction<T: CPrecision>(
    damping_fraction: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::restitution::linear(
                damping_fraction,
            ))
        })
    }
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` that gives restitution `e` with the unclamped linear spring-dashpot.
///
/// - `restitution`: coefficient of restitution e, in (0, 1].
/// - `out`: damping fraction zeta, in [0, 1).
///
/// Accuracy: inverse of `dc_restitution_from_damping_fraction` to
/// 64 eps / (1 - zeta) (absolute) over e in [1e-6, 1].
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_damping_fraction_from_restitution")]
pub(crate) unsafe fn damping_fraction_from_restitution<T: CPrecision>(
    restitution: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::restitution::linear_damping_fraction(restitution))
        })
    }
}

/// Contact duration `t_c = pi / (omega0 sqrt(1 - zeta^2))`, `omega0 = sqrt(k_n / m*)`, of the unclamped linear spring-dashpot.
///
/// - `stiffness`: normal stiffness k_n (N/m), > 0.
/// - `effective_mass`: effective mass m* (kg), > 0.
/// - `damping_fraction`: zeta, in [0, 1).
/// - `out`: contact duration (s).
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_linear_contact_duration")]
pub(crate) unsafe fn linear_contact_duration<T: CPrecision>(
    stiffness: T,
    effective_mass: T,
    damping_fraction: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::linear_contact_duration(
                stiffness,
                effective_mass,
                damping_fraction,
            ))
        })
    }
}

/// Cundall-Strack critical step `2 sqrt(m / k)` of an undamped linear spring (Persson2013 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: critical time step (s); apply a safety fraction.
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_cundall_strack")]
pub(crate) unsafe fn timestep_cundall_strack<T: CPrecision>(
    mass: T,
    stiffness: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::cundall_strack(
                mass, stiffness,
            ))
        })
    }
}

/// Tsuji et al.'s step `T / 10`, `T = 2 pi sqrt(m / k)` (Persson2013 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: time step (s).
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_tsuji")]
pub(crate) unsafe fn timestep_tsuji<T: CPrecision>(mass: T, stiffness: T, out: *mut T) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::tsuji(mass, stiffness))
        })
    }
}

/// Rayleigh step `pi R sqrt(rho / G) / (0.1631 nu + 0.8766)`, `G = E / (2 (1 + nu))` (Persson2013 sec. 3.2).
///
/// - `radius`: particle radius R (m), > 0.
/// - `density`: density rho (kg/m^3), > 0.
/// - `youngs_modulus`: Young's modulus E (Pa), > 0.
/// - `poisson_ratio`: Poisson ratio nu, in (-1, 0.5].
/// - `out`: Rayleigh time step (s); apply a safety fraction.
///
/// Accuracy: the closed form to 16 eps (R 1e-6 to 1 m, E 1e5 to 1e12 Pa);
/// a result that would overflow or underflow is
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_rayleigh")]
pub(crate) unsafe fn timestep_rayleigh<T: CPrecision>(
    radius: T,
    density: T,
    youngs_modulus: T,
    poisson_ratio: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::rayleigh(
                radius,
                density,
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}
