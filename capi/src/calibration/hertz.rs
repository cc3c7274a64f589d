//! C ABI of the Hertz impact estimates (`demcontact::calibration::timestep`):
//! maximum overlap, contact duration and the impact and local time steps.

use super::super::output;
use super::super::{CPrecision, Status};
use demcontact::calibration::timestep;

/// Maximal overlap of a head-on elastic Hertz impact,
/// `delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)`.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: relative normal speed v (m/s), > 0.
/// - `out`: delta_max (m).
///
/// Accuracy: the energy balance (8/15) E* sqrt(R*) delta^(5/2) = m* v^2 / 2
/// to 64 eps over E* 1e5 to 1e12 Pa, R* 1e-6 to 1 m, v 1e-3 to 1e3 m/s.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_max_overlap")]
pub(crate) unsafe fn hertz_max_overlap<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_max_overlap(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Duration of a head-on elastic Hertz impact, `t_c = 2.9432752 delta_max / v`.
///
/// - Arguments as in `dc_hertz_max_overlap`.
/// - `out`: t_c (s).
///
/// Accuracy: 2.9432752 delta_max / v to 16 eps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_contact_duration")]
pub(crate) unsafe fn hertz_contact_duration<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_contact_duration(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Time step for Hertz contacts: `fraction * t_c` at the largest expected
/// impact speed (`t_c` of `dc_hertz_contact_duration`). Common practice:
/// 20 to 50 steps per collision (fraction 0.05 to 0.02).
///
/// - Arguments as in `dc_hertz_max_overlap`, and
/// - `fraction`: in (0, 1].
/// - `out`: time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_hertz_impact")]
pub(crate) unsafe fn timestep_hertz_impact<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    fraction: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_impact(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
                fraction,
            ))
        })
    }
}

/// Local critical step of a Hertz contact at an overlap: the step of
/// `dc_timestep_linear_critical` with the tangent stiffness
/// `2 E* sqrt(R* delta)` (frozen coefficients). Evaluate at the largest
/// expected overlap; apply a safety fraction.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `overlap`: delta (m), > 0.
/// - `damping_fraction`: zeta, in [0, 1).
/// - `out`: critical time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_hertz_local")]
pub(crate) unsafe fn timestep_hertz_local<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    effective_mass: T,
    overlap: T,
    damping_fraction: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_local(
                effective_modulus,
                effective_radius,
                effective_mass,
                overlap,
                damping_fraction,
            ))
        })
    }
}
