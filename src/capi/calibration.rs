//! C ABI: damping maps and time-step estimates.
//!
//! Each function returns `dc_status` and writes its result to `*out` only
//! on success: `DC_STATUS_ERR_NULL_POINTER` for a NULL `out`,
//! `DC_STATUS_ERR_NON_FINITE` for NaN/inf input, `DC_STATUS_ERR_OUT_OF_DOMAIN`
//! for input outside the stated domain.

use super::{output, Status};

/// Coefficient of restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the unclamped linear spring-dashpot (seed 002 Eq. 7).
///
/// - `damping_fraction`: fraction of critical damping zeta, in [0, 1).
/// - `out`: restitution e, in (0, 1].
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_restitution_from_damping_fraction(
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::restitution_from_damping_fraction(damping_fraction)
        })
    }
}

/// Single-precision twin of `dc_restitution_from_damping_fraction`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_restitution_from_damping_fraction_f32(
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::restitution_from_damping_fraction(damping_fraction)
        })
    }
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` that gives restitution `e` with the unclamped linear spring-dashpot.
///
/// - `restitution`: coefficient of restitution e, in (0, 1].
/// - `out`: damping fraction zeta, in [0, 1).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_damping_fraction_from_restitution(
    restitution: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::damping_fraction_from_restitution(restitution)
        })
    }
}

/// Single-precision twin of `dc_damping_fraction_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_damping_fraction_from_restitution_f32(
    restitution: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::damping_fraction_from_restitution(restitution)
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
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_linear_contact_duration(
    stiffness: f64,
    effective_mass: f64,
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::linear_contact_duration(stiffness, effective_mass, damping_fraction)
        })
    }
}

/// Single-precision twin of `dc_linear_contact_duration`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_linear_contact_duration_f32(
    stiffness: f32,
    effective_mass: f32,
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::damping::linear_contact_duration(stiffness, effective_mass, damping_fraction)
        })
    }
}

/// Cundall-Strack critical step `2 sqrt(m / k)` of an undamped linear spring (seed 001 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: critical time step (s); apply a safety fraction.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_cundall_strack(
    mass: f64,
    stiffness: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::calibration::timestep::cundall_strack(mass, stiffness)
        })
    }
}

/// Single-precision twin of `dc_timestep_cundall_strack`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_cundall_strack_f32(
    mass: f32,
    stiffness: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::calibration::timestep::cundall_strack(mass, stiffness)
        })
    }
}

/// Tsuji et al.'s step `T / 10`, `T = 2 pi sqrt(m / k)` (seed 001 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_tsuji(mass: f64, stiffness: f64, out: *mut f64) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || crate::calibration::timestep::tsuji(mass, stiffness)) }
}

/// Single-precision twin of `dc_timestep_tsuji`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_tsuji_f32(mass: f32, stiffness: f32, out: *mut f32) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || crate::calibration::timestep::tsuji(mass, stiffness)) }
}

/// Rayleigh step `pi R sqrt(rho / G) / (0.1631 nu + 0.8766)`, `G = E / (2 (1 + nu))` (seed 001 sec. 3.2).
///
/// - `radius`: particle radius R (m), > 0.
/// - `density`: density rho (kg/m^3), > 0.
/// - `youngs_modulus`: Young's modulus E (Pa), > 0.
/// - `poisson_ratio`: Poisson ratio nu, in (-1, 0.5].
/// - `out`: Rayleigh time step (s); apply a safety fraction.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_rayleigh(
    radius: f64,
    density: f64,
    youngs_modulus: f64,
    poisson_ratio: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::calibration::timestep::rayleigh(radius, density, youngs_modulus, poisson_ratio)
        })
    }
}

/// Single-precision twin of `dc_timestep_rayleigh`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_rayleigh_f32(
    radius: f32,
    density: f32,
    youngs_modulus: f32,
    poisson_ratio: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::calibration::timestep::rayleigh(radius, density, youngs_modulus, poisson_ratio)
        })
    }
}
