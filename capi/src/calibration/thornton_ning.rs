//! C ABI of the Thornton-Ning impact relations
//! (`demcontact::calibration::restitution`, `demcontact::calibration::timestep`):
//! yield velocity, restitution and its inverses, maximum overlap and the
//! impact time step.

use super::super::output;
use super::super::{CPrecision, Status};
use demcontact::calibration::restitution;
use demcontact::calibration::timestep;

/// Yield speed of the Thornton-Ning law,
/// `v_y = sqrt(pi^5 p_y^5 R*^3 / (30 E*^4 m*))`: head-on impacts slower than
/// this stay elastic.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `out`: v_y (m/s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_yield_velocity")]
pub(crate) unsafe fn thornton_ning_yield_velocity<T: CPrecision>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_yield_velocity(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
            ))
        })
    }
}

/// Restitution of a head-on Thornton-Ning impact (closed form, docs/REFERENCES.md TN):
/// with `r = v_y / v_i`,
/// `e = sqrt(6 sqrt(3) / 5) sqrt(1 - r^2/6) (r / (r + 2 sqrt(6/5 - r^2/5)))^(1/4)`;
/// 1 for `v_i <= v_y`. Assumes no maximal plastic overlap is reached.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v_i (m/s), >= 0.
/// - `out`: e, in (0, 1]; positive also where `v_y / v_i` underflows
///   (formed from the fourth roots).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_restitution")]
pub(crate) unsafe fn thornton_ning_restitution<T: CPrecision>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// The Thornton-Ning closed form as a function of `r = v_y / v_i` alone
/// (1 for `r >= 1`).
///
/// - `speed_ratio`: r, > 0 (subnormal included).
/// - `out`: e, in (0, 1]; about `1.185 r^(1/4)` for small r, never 0.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_restitution_from_speed_ratio")]
pub(crate) unsafe fn thornton_ning_restitution_from_speed_ratio<T: CPrecision>(
    speed_ratio: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_from_speed_ratio(speed_ratio))
        })
    }
}

/// Inverse of `dc_thornton_ning_restitution_from_speed_ratio` on (0, 1]:
/// the ratio `r = v_y / v_i` that gives restitution `e` (1 for `e = 1`).
///
/// - `restitution`: e, in (0, 1].
/// - `out`: r, in (0, 1].
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` when r would be below the
/// smallest normal number (e below about 4e-10 in f32, 1.5e-77 in f64).
///
/// Accuracy: inverts `dc_thornton_ning_restitution_from_speed_ratio` to
/// 1e4 eps relative (speed ratios 1e-3 and up).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_speed_ratio_from_restitution")]
pub(crate) unsafe fn thornton_ning_speed_ratio_from_restitution<T: CPrecision>(
    restitution: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_speed_ratio(restitution))
        })
    }
}

/// Yield pressure p_y for which a head-on Thornton-Ning impact at `v_i` has
/// restitution `e` (valid for that speed only; for `e = 1` the smallest p_y
/// that keeps the impact elastic).
///
/// - `restitution`: e, in (0, 1].
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v_i (m/s), > 0.
/// - `out`: p_y (Pa).
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` as in
/// `dc_thornton_ning_speed_ratio_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_yield_pressure_from_restitution")]
pub(crate) unsafe fn thornton_ning_yield_pressure_from_restitution<T: CPrecision>(
    restitution: T,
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
            crate::lift(restitution::thornton_ning_yield_pressure(
                restitution,
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Maximal overlap of a head-on Thornton-Ning impact, from energy balance on
/// the loading curve (Hertz to delta_y, then linear with slope pi p_y R*).
/// Assumes no maximal plastic overlap is reached.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v (m/s), > 0.
/// - `out`: delta_max (m).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_thornton_ning_max_overlap")]
pub(crate) unsafe fn thornton_ning_max_overlap<T: CPrecision>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_max_overlap(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Critical step of a head-on Thornton-Ning impact at speed v: the undamped
/// linear step with the stiffest tangent of the impact, at the start of
/// unloading, which equals the Hertz tangent `2 E* sqrt(R* delta_max)` at
/// the impact's `delta_max` (`dc_thornton_ning_max_overlap`). Apply a safety
/// fraction.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v (m/s), > 0, the fastest expected impact.
/// - `out`: critical time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_thornton_ning_impact")]
pub(crate) unsafe fn timestep_thornton_ning_impact<T: CPrecision>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_impact(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}
