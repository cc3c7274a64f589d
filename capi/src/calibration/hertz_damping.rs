//! C ABI of the damped Hertz law's restitution maps
//! (`demcontact::calibration::restitution`): restitution from the damping
//! fraction (clamped or not) and the damping fraction or Tsuji's alpha that
//! give a restitution.

use super::super::output;
use super::super::{CPrecision, Status};
use demcontact::calibration::restitution;

/// The `clamp` argument: 0 unclamped, 1 clamped, other values
/// `Err(UnknownOption)`.
fn clamp_flag(clamp: u32) -> Result<bool, crate::Error> {
    match clamp {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(crate::Error::UnknownOption),
    }
}

/// Restitution of a head-on impact under the Hertz law damped with a
/// fraction of critical damping on the local stiffness `2 E* sqrt(R* delta)`
/// (exact closed form, docs/LAWS.md; independent of speed, stiffness and
/// mass). Unclamped: `exp(-alpha pi / sqrt(5 - alpha^2))`,
/// `alpha = sqrt(6) zeta`, and 0 from zeta = 0.9129 on (the contact never
/// separates). Clamped: positive, about `5 / (24 zeta^2)` for large zeta.
///
/// - `damping_fraction`: zeta, >= 0 (any finite value; f32 up to FLT_MAX).
/// - `clamp`: 1 if the total normal force is clamped at zero, 0 if not;
///   other values give `DC_STATUS_ERR_UNKNOWN_OPTION`.
/// - `out`: e, in [0, 1]; 0 also where it underflows the type.
///
/// Accuracy: a few ulps of `ln e`; non-increasing in zeta up to that
/// rounding.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_restitution")]
pub(crate) unsafe fn hertz_restitution<T: CPrecision>(
    damping_fraction: T,
    clamp: u32,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz(damping_fraction, clamp_flag(clamp)?))
        })
    }
}

/// Inverse of `dc_hertz_restitution`: the damping fraction that gives
/// restitution `e` (exact; unclamped in closed form, clamped by bisection
/// on the closed form; microseconds).
///
/// - `restitution`: e, in (0, 1].
/// - `clamp`: 1 clamped, 0 unclamped.
/// - `out`: zeta, >= 0.
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` for e below 3e-3 (unclamped)
/// or 1e-3 (clamped): there a prepared model no longer delivers e to 1e-5
/// (docs/LAWS.md). The refused range is that one interval.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_damping_fraction_from_restitution")]
pub(crate) unsafe fn hertz_damping_fraction_from_restitution<T: CPrecision>(
    restitution: T,
    clamp: u32,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_damping_fraction(
                restitution,
                clamp_flag(clamp)?,
            ))
        })
    }
}

/// Tsuji's damping parameter `alpha` for restitution `e`, by Marshall's
/// polynomial fit of the unclamped law (within 0.0011 in e for
/// 0.1 <= e <= 1; not valid for the clamped law, which rebounds more).
///
/// - `restitution`: e, in [0.1, 1].
/// - `out`: alpha, >= 0.
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` for 0 < e < 0.1, where the fit
/// fails (0.05 would give 0.052).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_tsuji_alpha_from_restitution")]
pub(crate) unsafe fn hertz_tsuji_alpha_from_restitution<T: CPrecision>(
    restitution: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_tsuji_alpha(restitution))
        })
    }
}
