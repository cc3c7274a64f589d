//! C ABI of the confined-compression analysis
//! (`demcontact::calibration::compression`): Heckel and Kawakita transforms and
//! their least-squares fits from densities or bed heights.

use super::super::output;
use super::super::{CPrecision, Status};
use crate::Error;
use demcontact::calibration::compression;
use demcontact::calibration::compression::{HeckelFit, KawakitaFit};

/// The array `ptr[0..len]`: empty for `len == 0` (any `ptr`),
/// `Err(NullPointer)` for a NULL `ptr` with `len > 0`, `Err(OutOfDomain)`
/// for a length no array of `T` can have.
///
/// # Safety
/// A non-NULL `ptr` points to `len` readable, aligned elements that are not
/// written during the call.
#[inline]
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], Error> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Error::NullPointer);
    }
    if len > isize::MAX as usize / core::mem::size_of::<T>().max(1) {
        return Err(Error::OutOfDomain);
    }
    // SAFETY: `ptr` is non-NULL (checked) and, by this function's # Safety
    // section, points to `len` readable, aligned elements not written during
    // the call; `len * size_of::<T>()` is at most `isize::MAX` (checked).
    Ok(unsafe { core::slice::from_raw_parts(ptr, len) })
}

/// Heckel transform `ln(1 / (1 - D))` of a relative density (Persson2013 Eq. 11).
///
/// - `relative_density`: D, in (0, 1).
/// - `out`: the transform.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_heckel_transform")]
pub(crate) unsafe fn heckel_transform<T: CPrecision>(relative_density: T, out: *mut T) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_transform(relative_density))
        })
    }
}

/// Relative density of the Heckel model, `D = 1 - exp(-(K P + A))`.
///
/// - `slope`: K (1/Pa), finite.
/// - `intercept`: A, finite.
/// - `pressure`: P (Pa), >= 0.
/// - `out`: D (may be <= 0 where `K P + A <= 0`).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_heckel_density")]
pub(crate) unsafe fn heckel_density<T: CPrecision>(
    slope: T,
    intercept: T,
    pressure: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_density(slope, intercept, pressure))
        })
    }
}

/// Degree of compression `C = (h0 - h) / h0` (Persson2013 Eq. 12).
///
/// - `initial_height`: h0 (m), > 0.
/// - `height`: h (m), >= 0.
/// - `out`: C (negative if the bed expanded).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_degree_of_compression")]
pub(crate) unsafe fn degree_of_compression<T: CPrecision>(
    initial_height: T,
    height: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::degree_of_compression(initial_height, height))
        })
    }
}

/// Degree of compression of the Kawakita model, `C = a b P / (1 + b P)`
/// (Persson2013 Eq. 12).
///
/// - `a`: in (0, 1].
/// - `b`: (1/Pa), > 0.
/// - `pressure`: P (Pa), >= 0.
/// - `out`: C.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_kawakita_compression")]
pub(crate) unsafe fn kawakita_compression<T: CPrecision>(
    a: T,
    b: T,
    pressure: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_compression(a, b, pressure))
        })
    }
}

/// Heckel fit (Persson2013 Eq. 11): least squares of `ln(1 / (1 - D))` on P
/// over the points with `p_min <= P <= p_max`; slope K, intercept A, yield
/// pressure 1/K, standard errors, R^2.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `relative_density`, `relative_density_len`: D_i, in (0, 1) in range.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[doc(alias = "dc_heckel_fit_density")]
pub(crate) unsafe fn heckel_fit_density<T: CPrecision>(
    pressure: *const T,
    pressure_len: usize,
    relative_density: *const T,
    relative_density_len: usize,
    p_min: T,
    p_max: T,
    out: *mut HeckelFit<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `pressure`, `relative_density` NULL (with length 0) or readable for their
    // lengths, as `slice` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                p_min,
                p_max,
            ))
        })
    }
}

/// Heckel fit (Persson2013 Eq. 11) from bed heights, with `D = h_s / h`.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `height`, `height_len`: bed heights h_i (m), > h_s in range.
/// - `solid_height`: h_s (m), > 0: bed height at zero porosity.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[doc(alias = "dc_heckel_fit_height")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn heckel_fit_height<T: CPrecision>(
    pressure: *const T,
    pressure_len: usize,
    height: *const T,
    height_len: usize,
    solid_height: T,
    p_min: T,
    p_max: T,
    out: *mut HeckelFit<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `pressure`, `height` NULL (with length 0) or readable for their lengths,
    // as `slice` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                solid_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Kawakita fit (Persson2013 Eqs. 12-13): least squares of `P / C` on P,
/// `C = (h0 - h) / h0`, over the points with `p_min <= P <= p_max` and
/// `P > 0`; a, b, the line, standard errors, R^2.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `height`, `height_len`: bed heights h_i (m), in (0, h0) in range.
/// - `initial_height`: h0 (m), > 0.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[doc(alias = "dc_kawakita_fit_height")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn kawakita_fit_height<T: CPrecision>(
    pressure: *const T,
    pressure_len: usize,
    height: *const T,
    height_len: usize,
    initial_height: T,
    p_min: T,
    p_max: T,
    out: *mut KawakitaFit<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `pressure`, `height` NULL (with length 0) or readable for their lengths,
    // as `slice` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                initial_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Kawakita fit (Persson2013 Eqs. 12-13) from relative densities, with
/// `C = 1 - D0 / D`.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `relative_density`, `relative_density_len`: D_i, in (D0, 1] in range.
/// - `initial_density`: D0, in (0, 1).
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[doc(alias = "dc_kawakita_fit_density")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn kawakita_fit_density<T: CPrecision>(
    pressure: *const T,
    pressure_len: usize,
    relative_density: *const T,
    relative_density_len: usize,
    initial_density: T,
    p_min: T,
    p_max: T,
    out: *mut KawakitaFit<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `pressure`, `relative_density` NULL (with length 0) or readable for their
    // lengths, as `slice` needs.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                initial_density,
                p_min,
                p_max,
            ))
        })
    }
}
