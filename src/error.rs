//! The kernel's error type.
//!
//! Every fallible function in the crate returns `Result<_, Error>`. The
//! discriminants are stable and are the numbers of the C status enum
//! `dc_status` of the C ABI (crate `demcontact-ffi` in `capi/`,
//! `docs/C_API.md`), so a Rust error and a C status always mean the same
//! thing. Numbers are never reused; new errors get new numbers. Numbers 1 (a
//! NULL pointer), 4 (an unknown option code) and 8 (a value not made by its
//! prepare function) are refusals that only the C boundary makes.

use core::fmt;

/// Why an input was refused. Stable numbers, shared with `dc_status` in C.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Error {
    /// An input was NaN or infinite. `DC_STATUS_ERR_NON_FINITE = 2`.
    NonFinite = 2,
    /// A finite input lies outside its documented domain (a negative
    /// stiffness, mass or radius, a damping fraction outside [0, 1), a
    /// restitution outside (0, 1], ...). `DC_STATUS_ERR_OUT_OF_DOMAIN = 3`.
    OutOfDomain = 3,
    /// A fixed capacity (contacts per particle, cell vertices, ...) would be
    /// exceeded. `DC_STATUS_ERR_CAPACITY = 5`.
    Capacity = 5,
    /// Inputs are each valid but contradict each other (e.g. two array
    /// lengths that must agree). `DC_STATUS_ERR_INCONSISTENT = 6`.
    Inconsistent = 6,
    /// The requested quantity has no solution for these inputs (e.g. no
    /// positive tangential stiffness gives the requested Poisson ratio).
    /// `DC_STATUS_ERR_NO_SOLUTION = 7`.
    NoSolution = 7,
}

impl Error {
    /// A short, static, human-readable description.
    #[must_use]
    pub const fn description(self) -> &'static str {
        match self {
            Error::NonFinite => "an input is NaN or infinite",
            Error::OutOfDomain => "an input is outside its documented domain",
            Error::Capacity => "a fixed capacity would be exceeded",
            Error::Inconsistent => "inputs contradict each other",
            Error::NoSolution => "no solution exists for these inputs",
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.description())
    }
}

// `core::error::Error` is `std::error::Error`; implemented through `core` so
// that the crate does not load `std` (see the `std` feature in lib.rs).
#[cfg(feature = "std")]
impl core::error::Error for Error {}

/// A refused law parameter: why it was refused and which parameter it is.
///
/// Returned by the law constructors (`Hertz::new`, `Mindlin::new`, ...),
/// which are the one place where each parameter's domain is checked; a
/// caller that only needs the reason converts it into an [`Error`] (`?`
/// does so through `From`), and the C API maps the parameter to its field
/// code. `parameter` is the name of the constructor's argument (for an
/// argument that bundles several numbers, the name given in the
/// constructor's docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ParamError {
    /// Why the parameter was refused.
    pub error: Error,
    /// The constructor argument that was refused, e.g. `"effective_modulus"`.
    pub parameter: &'static str,
}

impl ParamError {
    /// The error `error` on the parameter `parameter`.
    #[must_use]
    pub const fn new(error: Error, parameter: &'static str) -> Self {
        Self { error, parameter }
    }
}

impl From<ParamError> for Error {
    #[inline]
    fn from(e: ParamError) -> Self {
        e.error
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter, self.error.description())
    }
}

#[cfg(feature = "std")]
impl core::error::Error for ParamError {}

/// Names the parameter `parameter` in the error of a check.
#[inline]
pub(crate) fn param<T>(r: Result<T, Error>, parameter: &'static str) -> Result<T, ParamError> {
    r.map_err(|error| ParamError { error, parameter })
}

/// Checks that `x` is finite and `x > 0`.
#[inline]
pub fn positive<T: crate::Real>(x: T) -> Result<T, Error> {
    if !x.is_finite() {
        Err(Error::NonFinite)
    } else if x > T::ZERO {
        Ok(x)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// Checks that `x` is finite and `x >= 0`.
#[inline]
pub fn non_negative<T: crate::Real>(x: T) -> Result<T, Error> {
    if !x.is_finite() {
        Err(Error::NonFinite)
    } else if x >= T::ZERO {
        Ok(x)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// Checks a computed result that must be finite and positive (a time, a
/// duration): `Err(OutOfDomain)` when inputs that are each valid make it
/// overflow to infinity, underflow to zero or (as `inf * 0`) NaN.
#[inline]
pub fn positive_result<T: crate::Real>(x: T) -> Result<T, Error> {
    if x.is_finite() && x > T::ZERO {
        Ok(x)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// Checks a computed result that must be finite (of any sign):
/// `Err(OutOfDomain)` when inputs that are each valid make it overflow or
/// NaN.
#[inline]
pub fn finite_result<T: crate::Real>(x: T) -> Result<T, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// Checks that `x` is finite.
#[inline]
pub fn finite<T: crate::Real>(x: T) -> Result<T, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NonFinite)
    }
}

/// Checks that `x` is finite and `lo <= x < hi`.
#[inline]
pub fn in_half_open<T: crate::Real>(x: T, lo: T, hi: T) -> Result<T, Error> {
    if !x.is_finite() {
        Err(Error::NonFinite)
    } else if x >= lo && x < hi {
        Ok(x)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// `Ok` when all of `xs` are finite, branch-free: `x - x` is 0 for finite
/// `x` and NaN for NaN or infinity, and the comparisons are combined with a
/// bitwise and (no floating-point dependency chain, one branch at the end).
#[inline(always)]
#[allow(clippy::eq_op)] // `x - x` is the finiteness test, not a mistake
pub fn all_finite<T: crate::Real>(xs: &[T]) -> Result<(), Error> {
    let ok = xs.iter().fold(true, |ok, &x| ok & ((x - x) == T::ZERO));
    if ok {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// Checks that every component of `v` is finite.
#[inline]
pub fn finite_vec<T: crate::Real>(v: crate::Vec3<T>) -> Result<crate::Vec3<T>, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NonFinite)
    }
}
