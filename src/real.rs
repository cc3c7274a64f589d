//! The floating-point abstraction: one generic implementation of every law
//! for `f32` and `f64`.
//!
//! This module is the only place in the crate where math functions come
//! from. Every transcendental goes through [`Real`], which forwards to
//! [`libm`] (a pure-Rust port of musl's libm). Nothing else in the crate calls
//! `libm` or an inherent float method such as `f64::sqrt` (those need `std`).
//! The crate never loads `std` outside its unit tests (not even with the
//! `std` feature), so a math method on a concrete `f64` or `f32` cannot
//! resolve to `std`'s inherent one; code on concrete types still writes
//! `Real::cbrt(x)` so that its unit tests use the same functions.
//! `tests/math_source.rs` checks that default and `--no-default-features`
//! builds give the same bits.
//! Swapping the math backend (for instance for a faster approximate `sqrt`)
//! therefore touches this file only.
//!
//! Constants are written once in `f64` and converted with [`Real::c`], which
//! rounds to nearest for `f32`.

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A floating-point type the kernel computes in: implemented for `f32` and
/// `f64`.
///
/// All methods are total: they return a value (possibly NaN or infinite, by
/// IEEE 754 rules) and never panic. The kernel's entry points check their
/// inputs so that non-finite values do not reach the laws.
pub trait Real:
    Copy
    + Debug
    + Default
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 2.
    const TWO: Self;
    /// 1/2.
    const HALF: Self;
    /// pi.
    const PI: Self;
    /// Machine epsilon (difference between 1 and the next representable value).
    const EPSILON: Self;
    /// Smallest positive normal value.
    const MIN_POSITIVE: Self;
    /// Largest finite value.
    const MAX: Self;

    /// Converts an `f64` constant to `Self` (round to nearest for `f32`).
    fn c(x: f64) -> Self;
    /// Widens to `f64` (exact for both implementations).
    fn to_f64(self) -> f64;
    /// Converts a count to `Self` (exact up to 2^24 for `f32`).
    fn from_usize(n: usize) -> Self;

    /// Square root; NaN for negative input.
    fn sqrt(self) -> Self;
    /// Cube root, defined for negative input.
    fn cbrt(self) -> Self;
    /// `self` raised to `y`; NaN for negative `self` and non-integer `y`.
    fn powf(self, y: Self) -> Self;
    /// e^self.
    fn exp(self) -> Self;
    /// Natural logarithm; -inf at 0, NaN below.
    fn ln(self) -> Self;
    /// Cosine (radians).
    fn cos(self) -> Self;
    /// Sine (radians).
    fn sin(self) -> Self;
    /// Arc cosine in [0, pi]; NaN outside [-1, 1].
    fn acos(self) -> Self;
    /// Four-quadrant arc tangent of `self / x`, in (-pi, pi].
    fn atan2(self, x: Self) -> Self;
    /// sqrt(self^2 + y^2) without undue overflow or underflow.
    fn hypot(self, y: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `self * a + b` with one rounding.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// `true` unless NaN or infinite.
    fn is_finite(self) -> bool;
    /// The larger of the two; if one is NaN, the other.
    fn max(self, other: Self) -> Self;
    /// The smaller of the two; if one is NaN, the other.
    fn min(self, other: Self) -> Self;
    /// `self^(3/2)` for `self >= 0`: `self * sqrt(self)`, cheaper than `powf`.
    #[inline(always)]
    fn pow_3_2(self) -> Self {
        self * self.sqrt()
    }
    /// `self` squared.
    #[inline(always)]
    fn sq(self) -> Self {
        self * self
    }
}

macro_rules! impl_real {
    ($t:ty, $sqrt:ident, $cbrt:ident, $pow:ident, $exp:ident, $log:ident, $cos:ident,
     $sin:ident, $acos:ident, $atan2:ident, $hypot:ident, $fabs:ident, $fma:ident) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::f64::consts::PI as $t;
            const EPSILON: Self = <$t>::EPSILON;
            const MIN_POSITIVE: Self = <$t>::MIN_POSITIVE;
            const MAX: Self = <$t>::MAX;

            #[inline(always)]
            fn c(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn from_usize(n: usize) -> Self {
                n as $t
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                libm::$sqrt(self)
            }
            #[inline(always)]
            fn cbrt(self) -> Self {
                libm::$cbrt(self)
            }
            #[inline(always)]
            fn powf(self, y: Self) -> Self {
                libm::$pow(self, y)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                libm::$exp(self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                libm::$log(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                libm::$cos(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                libm::$sin(self)
            }
            #[inline(always)]
            fn acos(self) -> Self {
                libm::$acos(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                libm::$atan2(self, x)
            }
            #[inline(always)]
            fn hypot(self, y: Self) -> Self {
                libm::$hypot(self, y)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                libm::$fabs(self)
            }
            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                libm::$fma(self, a, b)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            // max and min are written here rather than taken from libm:
            // libm's are out-of-line calls, and these are the same IEEE
            // `maxNum` / `minNum` semantics (a NaN operand yields the other).
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                if self.is_nan() || self < other {
                    other
                } else {
                    self
                }
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                if self.is_nan() || self > other {
                    other
                } else {
                    self
                }
            }
        }
    };
}

impl_real!(f64, sqrt, cbrt, pow, exp, log, cos, sin, acos, atan2, hypot, fabs, fma);
impl_real!(f32, sqrtf, cbrtf, powf, expf, logf, cosf, sinf, acosf, atan2f, hypotf, fabsf, fmaf);

#[cfg(test)]
mod tests {
    use super::Real;

    fn check<T: Real>(tol: f64) {
        let two = T::c(2.0);
        assert!((two.sqrt().to_f64() - core::f64::consts::SQRT_2).abs() < tol);
        assert!((T::c(-27.0).cbrt().to_f64() + 3.0).abs() < tol);
        assert!((T::c(4.0).powf(T::c(1.5)).to_f64() - 8.0).abs() < 8.0 * tol);
        assert!((T::c(4.0).pow_3_2().to_f64() - 8.0).abs() < 8.0 * tol);
        assert!((T::ONE.exp().ln().to_f64() - 1.0).abs() < tol);
        assert!((T::c(-1.0).acos().to_f64() - core::f64::consts::PI).abs() < 4.0 * tol);
        assert!(T::c(-1.0).sqrt().to_f64().is_nan());
        assert!(!(T::ONE / T::ZERO).is_finite());
        assert_eq!(T::c(f64::NAN).max(T::ONE).to_f64(), 1.0);
        assert_eq!(T::ONE.max(T::c(f64::NAN)).to_f64(), 1.0);
        assert_eq!(T::c(f64::NAN).min(T::ONE).to_f64(), 1.0);
        assert_eq!(T::ONE.min(T::c(f64::NAN)).to_f64(), 1.0);
        assert_eq!(T::ONE.max(T::TWO).to_f64(), 2.0);
        assert_eq!(T::ONE.min(T::TWO).to_f64(), 1.0);
    }

    #[test]
    fn f64_backend() {
        check::<f64>(1e-15);
    }

    #[test]
    fn f32_backend() {
        check::<f32>(1e-6);
    }
}
