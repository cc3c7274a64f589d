//! Bulk compression analysis: Heckel and Kawakita (Persson2013 Eqs. 11-13).
//!
//! A compression curve is a series of points `(P_i, h_i)` (punch pressure,
//! bed height) or `(P_i, D_i)` (pressure, relative density = solid volume /
//! bed volume). The caller passes the series as slices; nothing is
//! allocated and nothing is kept.
//!
//! - **Heckel** (Persson2013 Eq. 11): `ln(1 / (1 - D)) = K P + A`. `K` (1/Pa)
//!   is the Heckel parameter, `1 / K` the yield pressure; `A` reflects
//!   densification by particle rearrangement. The fit is ordinary least
//!   squares of `y = ln(1 / (1 - D))` on `P`.
//! - **Kawakita** (Persson2013 Eqs. 12-13): the degree of compression
//!   `C = (h0 - h) / h0 = a b P / (1 + b P)`; `a` is the maximal degree of
//!   compression (related to the initial porosity), `1 / b` (Pa) the
//!   pressure at which `C = a / 2`. The fit is ordinary least squares of
//!   Persson2013's linear form `P / C = P / a + 1 / (a b)` on `P` (slope `1 / a`,
//!   intercept `1 / (a b)`), as Persson2013 and common practice do; this
//!   weights the points unequally (the low-pressure points, where `C` is
//!   small, carry most of the scatter of `P / C`), which is why the range
//!   matters.
//!
//! Both fits use only the points whose pressure lies in a chosen closed
//! range `[p_min, p_max]` (Heckel plots are linear only above the
//! rearrangement stage). Results: the parameters, their standard errors
//! (the usual OLS ones, `sigma^2 = SSR / (n - 2)`; for derived parameters
//! by first-order error propagation, using the slope-intercept
//! covariance), and the coefficient of determination `R^2` of the
//! linearised fit.
//!
//! Errors common to the fits:
//! - `Err(Inconsistent)`: the two slices have different lengths;
//! - `Err(NonFinite)`: a pressure or value is NaN or infinite (every point
//!   is checked, also outside the range), or a bound or parameter is;
//! - `Err(OutOfDomain)`: `p_min < 0`, `p_min > p_max`, a parameter
//!   (solid height, initial height, initial density) outside its domain, or
//!   a point inside the range whose value is outside the domain of the
//!   transform (`D >= 1` or `D <= 0` for Heckel; no compression, `C <= 0`,
//!   or `C >= 1`, for Kawakita);
//! - `Err(NoSolution)`: fewer than 3 usable points in the range (no
//!   standard errors from 2), all of them at one pressure, or a fitted line
//!   whose parameters are not physical (Heckel `K <= 0`: no densification;
//!   Kawakita slope or intercept `<= 0`: `a` or `b` not positive).

use crate::error::{finite, positive, Error};
use crate::real::Real;

/// Heckel transform `ln(1 / (1 - D))` of a relative density `D` (Persson2013
/// Eq. 11).
///
/// Domain: `0 < D < 1`. `Err(OutOfDomain)` outside (`D >= 1` is a fully
/// dense bed, where the transform diverges), `Err(NonFinite)` for NaN/inf.
pub fn heckel_transform<T: Real>(relative_density: T) -> Result<T, Error> {
    let d = positive(relative_density)?;
    if d >= T::ONE {
        return Err(Error::OutOfDomain);
    }
    Ok(-(T::ONE - d).ln())
}

/// Relative density of the Heckel model, `D = 1 - exp(-(K P + A))`, at
/// pressure `P` (Pa, >= 0) for Heckel parameter `K` (1/Pa) and intercept
/// `A` (both finite; a fitted line need not give `K P + A > 0` everywhere,
/// so the result may be <= 0 at low pressure).
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `P < 0` and when
/// `K P + A` is so negative that `D` overflows.
pub fn heckel_density<T: Real>(slope: T, intercept: T, pressure: T) -> Result<T, Error> {
    let k = finite(slope)?;
    let a = finite(intercept)?;
    let p = crate::error::non_negative(pressure)?;
    crate::error::finite_result(T::ONE - (-(k * p + a)).exp())
}

/// Degree of compression `C = (h0 - h) / h0` (Persson2013 Eq. 12; engineering
/// strain of the bed) from the initial bed height `h0` (m, > 0) and the bed
/// height `h` (m, >= 0). Negative when the bed has expanded (`h > h0`).
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `h0 <= 0`, `h < 0`,
/// and when `h / h0` overflows.
pub fn degree_of_compression<T: Real>(initial_height: T, height: T) -> Result<T, Error> {
    let h0 = positive(initial_height)?;
    let h = crate::error::non_negative(height)?;
    crate::error::finite_result((h0 - h) / h0)
}

/// Degree of compression of the Kawakita model, `C = a b P / (1 + b P)`
/// (Persson2013 Eq. 12), for `a` in `(0, 1]`, `b` (1/Pa, > 0), `P` (Pa, >= 0).
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` outside the domains.
/// When `b P` overflows the result is its limit `a`.
pub fn kawakita_compression<T: Real>(a: T, b: T, pressure: T) -> Result<T, Error> {
    let a = positive(a)?;
    if a > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let b = positive(b)?;
    let p = crate::error::non_negative(pressure)?;
    let bp = b * p;
    // b P may overflow: then C = a (the limit), not inf / inf.
    if bp.is_finite() {
        Ok(a * bp / (T::ONE + bp))
    } else {
        Ok(a)
    }
}

/// An ordinary least-squares line `y = slope x + intercept`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Line<T> {
    slope: T,
    intercept: T,
    slope_se: T,
    intercept_se: T,
    covariance: T,
    r_squared: T,
    points: usize,
}

/// Fits a line to the points `point(0..n)` yields (`Ok(None)`: skip the
/// index). Three passes (means, centred sums, residuals), so that large
/// offsets (pressures of 1e8 Pa) cost no precision.
fn fit_line<T: Real>(
    n: usize,
    mut point: impl FnMut(usize) -> Result<Option<(T, T)>, Error>,
) -> Result<Line<T>, Error> {
    let (mut count, mut sx, mut sy) = (0usize, T::ZERO, T::ZERO);
    for i in 0..n {
        if let Some((x, y)) = point(i)? {
            count += 1;
            sx += x;
            sy += y;
        }
    }
    if count < 3 {
        return Err(Error::NoSolution);
    }
    let c = T::from_usize(count);
    let (mx, my) = (sx / c, sy / c);
    let (mut sxx, mut sxy, mut syy) = (T::ZERO, T::ZERO, T::ZERO);
    for i in 0..n {
        if let Some((x, y)) = point(i)? {
            let (dx, dy) = (x - mx, y - my);
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
        }
    }
    if sxx <= T::ZERO || !sxx.is_finite() {
        return Err(Error::NoSolution);
    }
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let mut ssr = T::ZERO;
    for i in 0..n {
        if let Some((x, y)) = point(i)? {
            let r = y - (slope * (x - mx) + my);
            ssr += r * r;
        }
    }
    let sigma2 = ssr / T::from_usize(count - 2);
    let var_slope = sigma2 / sxx;
    let var_intercept = sigma2 * (T::ONE / c + mx * mx / sxx);
    let r_squared = if syy > T::ZERO {
        (T::ONE - ssr / syy).max(T::ZERO)
    } else {
        T::ONE
    };
    let line = Line {
        slope,
        intercept,
        slope_se: var_slope.sqrt(),
        intercept_se: var_intercept.sqrt(),
        covariance: -mx * var_slope,
        r_squared,
        points: count,
    };
    if [
        line.slope,
        line.intercept,
        line.slope_se,
        line.intercept_se,
        line.covariance,
    ]
    .iter()
    .all(|v| v.is_finite())
    {
        Ok(line)
    } else {
        // Sums overflowed (values near the type's range).
        Err(Error::NoSolution)
    }
}

/// The result of a Heckel fit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeckelFit<T> {
    /// Heckel parameter `K` (1/Pa): slope of `ln(1 / (1 - D))` on `P`.
    pub slope: T,
    /// Intercept `A` (dimensionless).
    pub intercept: T,
    /// Standard error of `K` (1/Pa).
    pub slope_se: T,
    /// Standard error of `A`.
    pub intercept_se: T,
    /// Yield pressure `P_y = 1 / K` (Pa).
    pub yield_pressure: T,
    /// Standard error of `P_y` (Pa), `se(K) / K^2` (first order).
    pub yield_pressure_se: T,
    /// Coefficient of determination of the Heckel plot, in `[0, 1]` (1 when
    /// all transformed values are equal and fitted exactly).
    pub r_squared: T,
    /// Number of points used (those in the pressure range).
    pub points: usize,
}

/// The result of a Kawakita fit.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KawakitaFit<T> {
    /// `a`: maximal degree of compression (dimensionless), `1 / slope`.
    pub a: T,
    /// `b` (1/Pa), `slope / intercept`; `1 / b` is the pressure at which
    /// `C = a / 2`.
    pub b: T,
    /// Standard error of `a`, `se(slope) / slope^2` (first order).
    pub a_se: T,
    /// Standard error of `b` (1/Pa), first-order propagation from the
    /// slope, the intercept and their covariance.
    pub b_se: T,
    /// Slope `1 / a` of `P / C` on `P` (dimensionless).
    pub slope: T,
    /// Intercept `1 / (a b)` of `P / C` on `P` (Pa).
    pub intercept: T,
    /// Standard error of the slope.
    pub slope_se: T,
    /// Standard error of the intercept (Pa).
    pub intercept_se: T,
    /// Coefficient of determination of the linear form, in `[0, 1]`.
    pub r_squared: T,
    /// Number of points used (those in the pressure range with `P > 0`).
    pub points: usize,
}

/// Validates the range and the lengths; returns `(p_min, p_max)`.
fn range<T: Real>(n_pressure: usize, n_value: usize, p_min: T, p_max: T) -> Result<(T, T), Error> {
    if n_pressure != n_value {
        return Err(Error::Inconsistent);
    }
    let lo = crate::error::non_negative(p_min)?;
    let hi = finite(p_max)?;
    if lo > hi {
        return Err(Error::OutOfDomain);
    }
    Ok((lo, hi))
}

/// The point `i` as `(P, value)` if both are finite and `P` is in range.
#[inline]
fn in_range<T: Real>(
    pressure: &[T],
    value: &[T],
    i: usize,
    lo: T,
    hi: T,
) -> Result<Option<(T, T)>, Error> {
    match (pressure.get(i), value.get(i)) {
        (Some(&p), Some(&v)) => {
            let p = finite(p)?;
            let v = finite(v)?;
            Ok(if p >= lo && p <= hi {
                Some((p, v))
            } else {
                None
            })
        }
        _ => Ok(None),
    }
}

fn heckel_from_line<T: Real>(line: Line<T>) -> Result<HeckelFit<T>, Error> {
    if line.slope <= T::ZERO {
        return Err(Error::NoSolution);
    }
    let yield_pressure = T::ONE / line.slope;
    Ok(HeckelFit {
        slope: line.slope,
        intercept: line.intercept,
        slope_se: line.slope_se,
        intercept_se: line.intercept_se,
        yield_pressure,
        yield_pressure_se: line.slope_se * yield_pressure * yield_pressure,
        r_squared: line.r_squared,
        points: line.points,
    })
}

/// Heckel fit (Persson2013 Eq. 11) of a series of pressures `P_i` (Pa) and
/// relative densities `D_i` over the points with `p_min <= P_i <= p_max`
/// (Pa).
///
/// Domain: equal lengths; `0 <= p_min <= p_max`, finite; `0 < D_i < 1` in
/// the range. Errors: see the [module documentation](self).
pub fn heckel_fit_density<T: Real>(
    pressure: &[T],
    relative_density: &[T],
    p_min: T,
    p_max: T,
) -> Result<HeckelFit<T>, Error> {
    let (lo, hi) = range(pressure.len(), relative_density.len(), p_min, p_max)?;
    let line = fit_line(pressure.len(), |i| {
        match in_range(pressure, relative_density, i, lo, hi)? {
            Some((p, d)) => Ok(Some((p, heckel_transform(d)?))),
            None => Ok(None),
        }
    })?;
    heckel_from_line(line)
}

/// Heckel fit (Persson2013 Eq. 11) of a series of pressures `P_i` (Pa) and
/// bed heights `h_i` (m), with `D_i = h_s / h_i`. The solid height `h_s`
/// (m, > 0) is the height of the bed at zero porosity: powder mass /
/// (true density x die cross-section).
///
/// Domain: as [`heckel_fit_density`], with `h_i > h_s` in the range.
pub fn heckel_fit_height<T: Real>(
    pressure: &[T],
    height: &[T],
    solid_height: T,
    p_min: T,
    p_max: T,
) -> Result<HeckelFit<T>, Error> {
    let (lo, hi) = range(pressure.len(), height.len(), p_min, p_max)?;
    let hs = positive(solid_height)?;
    let line = fit_line(pressure.len(), |i| {
        match in_range(pressure, height, i, lo, hi)? {
            Some((p, h)) => {
                if h <= hs {
                    return Err(Error::OutOfDomain);
                }
                // ln(1 / (1 - h_s / h)) = ln(h / (h - h_s)).
                Ok(Some((p, (h / (h - hs)).ln())))
            }
            None => Ok(None),
        }
    })?;
    heckel_from_line(line)
}

fn kawakita_from_line<T: Real>(line: Line<T>) -> Result<KawakitaFit<T>, Error> {
    let (s, i) = (line.slope, line.intercept);
    if !(s > T::ZERO && i > T::ZERO) {
        return Err(Error::NoSolution);
    }
    let a = T::ONE / s;
    let b = s / i;
    let rs = line.slope_se / s;
    let ri = line.intercept_se / i;
    let rel_var_b = (rs * rs + ri * ri - T::TWO * line.covariance / (s * i)).max(T::ZERO);
    Ok(KawakitaFit {
        a,
        b,
        a_se: rs * a,
        b_se: b * rel_var_b.sqrt(),
        slope: s,
        intercept: i,
        slope_se: line.slope_se,
        intercept_se: line.intercept_se,
        r_squared: line.r_squared,
        points: line.points,
    })
}

/// Kawakita fit (Persson2013 Eqs. 12-13) of a series of pressures `P_i` (Pa)
/// and bed heights `h_i` (m) with initial bed height `h0` (m, > 0), over
/// the points with `p_min <= P_i <= p_max` (Pa) and `P_i > 0` (the linear
/// form is undefined at `P = 0`, where `C = 0`; such points are skipped).
///
/// Domain: equal lengths; `0 <= p_min <= p_max`, finite; `0 < h_i < h0` in
/// the range (`0 < C < 1`). Errors: see the [module documentation](self).
pub fn kawakita_fit_height<T: Real>(
    pressure: &[T],
    height: &[T],
    initial_height: T,
    p_min: T,
    p_max: T,
) -> Result<KawakitaFit<T>, Error> {
    let (lo, hi) = range(pressure.len(), height.len(), p_min, p_max)?;
    let h0 = positive(initial_height)?;
    let line = fit_line(pressure.len(), |i| {
        match in_range(pressure, height, i, lo, hi)? {
            Some((p, h)) if p > T::ZERO => {
                if !(h > T::ZERO && h < h0) {
                    return Err(Error::OutOfDomain);
                }
                // P / C = P h0 / (h0 - h).
                Ok(Some((p, p * (h0 / (h0 - h)))))
            }
            _ => Ok(None),
        }
    })?;
    kawakita_from_line(line)
}

/// Kawakita fit (Persson2013 Eqs. 12-13) of a series of pressures `P_i` (Pa)
/// and relative densities `D_i`, with the initial relative density `D0` (in
/// `(0, 1)`): the bed height is inversely proportional to the relative
/// density, so `C = 1 - D0 / D`. Points as in [`kawakita_fit_height`].
///
/// Domain: equal lengths; `0 <= p_min <= p_max`, finite; `D0 < D_i <= 1`
/// in the range. Errors: see the [module documentation](self).
pub fn kawakita_fit_density<T: Real>(
    pressure: &[T],
    relative_density: &[T],
    initial_density: T,
    p_min: T,
    p_max: T,
) -> Result<KawakitaFit<T>, Error> {
    let (lo, hi) = range(pressure.len(), relative_density.len(), p_min, p_max)?;
    let d0 = positive(initial_density)?;
    if d0 >= T::ONE {
        return Err(Error::OutOfDomain);
    }
    let line = fit_line(pressure.len(), |i| {
        match in_range(pressure, relative_density, i, lo, hi)? {
            Some((p, d)) if p > T::ZERO => {
                if !(d > d0 && d <= T::ONE) {
                    return Err(Error::OutOfDomain);
                }
                // P / C = P D / (D - D0).
                Ok(Some((p, p * (d / (d - d0)))))
            }
            _ => Ok(None),
        }
    })?;
    kawakita_from_line(line)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overflowing_compression_values_are_an_error_not_inf() {
        // Regression (property helpers_never_nan_or_inf): D = 1 - exp(710)
        // came back as -inf, (h0 - h) / h0 as -inf, and a b P / (1 + b P)
        // with b P = inf as NaN.
        assert_eq!(heckel_density(-1.0, 0.0, 1e3), Err(Error::OutOfDomain));
        assert_eq!(
            degree_of_compression(1e-300, 1e300),
            Err(Error::OutOfDomain)
        );
        assert_eq!(kawakita_compression(0.5, 1e300, 1e300), Ok(0.5));
        assert_eq!(kawakita_compression(0.5f32, 1e30, 1e30), Ok(0.5));
    }

    fn rel<T: Real>(a: T, b: f64) -> f64 {
        ((a.to_f64() - b) / b).abs()
    }

    /// Deterministic pseudo-random numbers, uniform in [-1, 1) (a 64-bit
    /// linear congruential generator, Knuth's MMIX constants).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 11) as f64) / ((1u64 << 52) as f64) - 1.0
        }
    }

    const N: usize = 40;

    fn closed_forms<T: Real>(tol: f64) {
        // docs/REFERENCES.md B check values.
        assert!(rel(heckel_transform(T::c(0.8)).unwrap(), 1.6094379) < tol);
        assert!(
            rel(
                kawakita_compression(T::c(0.5), T::c(0.1e-6), T::c(10e6)).unwrap(),
                0.25
            ) < tol
        );
        assert!(
            rel(
                degree_of_compression(T::c(10e-3), T::c(7.5e-3)).unwrap(),
                0.25
            ) < tol
        );
        assert!(
            rel(
                heckel_density(T::ZERO, T::c(1.6094379124341003), T::ZERO).unwrap(),
                0.8
            ) < tol
        );
        assert_eq!(heckel_transform(T::ONE), Err(Error::OutOfDomain));
        assert_eq!(heckel_transform(T::c(1.5)), Err(Error::OutOfDomain));
        assert_eq!(heckel_transform(T::ZERO), Err(Error::OutOfDomain));
        assert_eq!(heckel_transform(T::c(f64::NAN)), Err(Error::NonFinite));
        assert_eq!(
            kawakita_compression(T::c(1.1), T::ONE, T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            kawakita_compression(T::c(0.5), T::ZERO, T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            degree_of_compression(T::ZERO, T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            degree_of_compression(T::ONE, T::c(-1.0)),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn closed_forms_f64() {
        closed_forms::<f64>(5e-8);
    }

    #[test]
    fn closed_forms_f32() {
        closed_forms::<f32>(2e-7);
    }

    #[test]
    fn line_fit_matches_hand_computation() {
        // (1, 1), (2, 2), (3, 4): slope 3/2, intercept -2/3, SSR = 1/6,
        // se(slope) = sqrt(1/12), se(intercept) = sqrt(7/18),
        // cov = -2 * (1/12), R^2 = 1 - (1/6) / (14/3) = 27/28.
        let xs = [1.0, 2.0, 3.0];
        let ys = [1.0, 2.0, 4.0];
        let l = fit_line(3, |i| Ok(Some((xs[i], ys[i])))).unwrap();
        assert!((l.slope - 1.5).abs() < 1e-15);
        assert!((l.intercept + 2.0 / 3.0).abs() < 1e-15);
        assert!((l.slope_se - (1.0f64 / 12.0).sqrt()).abs() < 1e-15);
        assert!((l.intercept_se - (7.0f64 / 18.0).sqrt()).abs() < 1e-15);
        assert!((l.covariance + 1.0 / 6.0).abs() < 1e-15);
        assert!((l.r_squared - 27.0 / 28.0).abs() < 1e-15);
        assert_eq!(l.points, 3);
        // Too few points, or one abscissa only.
        assert_eq!(
            fit_line(2, |i| Ok(Some((xs[i], ys[i])))),
            Err(Error::NoSolution)
        );
        assert_eq!(
            fit_line(3, |i| Ok(Some((1.0, ys[i])))),
            Err(Error::NoSolution)
        );
    }

    /// Pressures 5, 10, ... 200 MPa.
    fn pressures<T: Real>() -> [T; N] {
        core::array::from_fn(|i| T::c(5e6 * (i + 1) as f64))
    }

    fn heckel_recovery<T: Real>(exact_tol: f64) {
        // Yield pressure 80 MPa, A = 0.6 (D = 0.45 at P = 0).
        let (k, a) = (1.0 / 80e6, 0.6);
        let p = pressures::<T>();
        let d_of = |pi: f64| 1.0 - (-(k * pi + a)).exp();
        let d: [T; N] = core::array::from_fn(|i| T::c(d_of(p[i].to_f64())));
        let f = heckel_fit_density(&p, &d, T::ZERO, T::c(1e9)).unwrap();
        assert!(rel(f.slope, k) < exact_tol, "{f:?}");
        assert!(rel(f.intercept, a) < exact_tol, "{f:?}");
        assert!(rel(f.yield_pressure, 80e6) < exact_tol, "{f:?}");
        assert!(f.r_squared.to_f64() > 1.0 - exact_tol);
        assert_eq!(f.points, N);
        // Same data as bed heights: h = h_s / D.
        let hs = 4e-3;
        let h: [T; N] = core::array::from_fn(|i| T::c(hs / d_of(p[i].to_f64())));
        let g = heckel_fit_height(&p, &h, T::c(hs), T::ZERO, T::c(1e9)).unwrap();
        assert!(rel(g.slope, k) < exact_tol, "{g:?}");
        assert!(rel(g.intercept, a) < 2.0 * exact_tol, "{g:?}");

        // Noise of +-0.002 on D: the estimates lie within 4 standard errors
        // of the truth, and the errors are of the size the noise implies.
        let mut rng = Lcg(12345);
        let dn: [T; N] = core::array::from_fn(|i| T::c(d_of(p[i].to_f64()) + 0.002 * rng.next()));
        let f = heckel_fit_density(&p, &dn, T::ZERO, T::c(1e9)).unwrap();
        assert!(
            (f.slope.to_f64() - k).abs() < 4.0 * f.slope_se.to_f64(),
            "{f:?}"
        );
        assert!((f.intercept.to_f64() - a).abs() < 4.0 * f.intercept_se.to_f64());
        assert!((f.yield_pressure.to_f64() - 80e6).abs() < 4.0 * f.yield_pressure_se.to_f64());
        // Expected size: the noise on y = -ln(1 - D) is dD / (1 - D), of
        // standard deviation 0.002 / sqrt(3) / (1 - D) = 0.002 .. 0.026 over
        // the curve; with Sxx = 40 var(P) = 1.33e17 Pa^2 that gives se(K)
        // of order 1e-2 / 3.65e8 = 2.7e-11, 0.2 % of K.
        assert!(
            f.slope_se.to_f64() > 1e-3 * k && f.slope_se.to_f64() < 1e-2 * k,
            "{f:?}"
        );
        assert!(f.r_squared.to_f64() > 0.99 && f.r_squared.to_f64() < 1.0);

        // A range: only 50..100 MPa (11 points).
        let f = heckel_fit_density(&p, &d, T::c(50e6), T::c(100e6)).unwrap();
        assert_eq!(f.points, 11);
        assert!(rel(f.slope, k) < 20.0 * exact_tol, "{f:?}");
    }

    #[test]
    fn heckel_recovers_parameters_f64() {
        heckel_recovery::<f64>(1e-10);
    }

    #[test]
    fn heckel_recovers_parameters_f32() {
        heckel_recovery::<f32>(2e-4);
    }

    fn kawakita_recovery<T: Real>(exact_tol: f64) {
        // a = 0.5, b = 0.1 MPa^-1 (the docs/REFERENCES.md B check), h0 = 10 mm.
        let (a, b, h0) = (0.5, 0.1e-6, 10e-3);
        let p = pressures::<T>();
        let c_of = |pi: f64| a * b * pi / (1.0 + b * pi);
        let h: [T; N] = core::array::from_fn(|i| T::c(h0 * (1.0 - c_of(p[i].to_f64()))));
        let f = kawakita_fit_height(&p, &h, T::c(h0), T::ZERO, T::c(1e9)).unwrap();
        assert!(rel(f.a, a) < exact_tol, "{f:?}");
        assert!(rel(f.b, b) < exact_tol, "{f:?}");
        assert!(rel(f.slope, 1.0 / a) < exact_tol);
        assert!(rel(f.intercept, 1.0 / (a * b)) < exact_tol);
        assert!(f.r_squared.to_f64() > 1.0 - exact_tol);
        // The same bed as relative densities: D = D0 h0 / h.
        let d0 = 0.4;
        let d: [T; N] = core::array::from_fn(|i| T::c(d0 / (1.0 - c_of(p[i].to_f64()))));
        let g = kawakita_fit_density(&p, &d, T::c(d0), T::ZERO, T::c(1e9)).unwrap();
        assert!(rel(g.a, a) < exact_tol, "{g:?}");
        assert!(rel(g.b, b) < 2.0 * exact_tol, "{g:?}");
        // P = 0 points are skipped.
        let mut p0 = p;
        let mut h0s = h;
        p0[0] = T::ZERO;
        h0s[0] = T::c(h0);
        let g = kawakita_fit_height(&p0, &h0s, T::c(h0), T::ZERO, T::c(1e9)).unwrap();
        assert_eq!(g.points, N - 1);
        assert!(rel(g.a, a) < exact_tol);

        // Noise of +-10 um on h (0.1 % of h0).
        let mut rng = Lcg(777);
        let hn: [T; N] =
            core::array::from_fn(|i| T::c(h0 * (1.0 - c_of(p[i].to_f64())) + 10e-6 * rng.next()));
        let f = kawakita_fit_height(&p, &hn, T::c(h0), T::ZERO, T::c(1e9)).unwrap();
        assert!((f.a.to_f64() - a).abs() < 4.0 * f.a_se.to_f64(), "{f:?}");
        assert!((f.b.to_f64() - b).abs() < 4.0 * f.b_se.to_f64(), "{f:?}");
        assert!(f.a_se.to_f64() > 0.0 && f.a_se.to_f64() < 0.05 * a, "{f:?}");
        assert!(f.b_se.to_f64() > 0.0 && f.b_se.to_f64() < 0.2 * b, "{f:?}");
    }

    #[test]
    fn kawakita_recovers_parameters_f64() {
        kawakita_recovery::<f64>(1e-10);
    }

    #[test]
    fn kawakita_recovers_parameters_f32() {
        kawakita_recovery::<f32>(2e-4);
    }

    fn bad_input<T: Real>() {
        let p = pressures::<T>();
        let d: [T; N] = core::array::from_fn(|i| T::c(0.5 + 0.01 * i as f64));
        let big = T::c(1e9);
        assert_eq!(
            heckel_fit_density(&p[..3], &d[..4], T::ZERO, big),
            Err(Error::Inconsistent)
        );
        assert_eq!(
            heckel_fit_density(&p[..2], &d[..2], T::ZERO, big),
            Err(Error::NoSolution)
        );
        assert_eq!(
            heckel_fit_density(&[] as &[T], &[], T::ZERO, big),
            Err(Error::NoSolution)
        );
        // Range leaves 2 points.
        assert_eq!(
            heckel_fit_density(&p, &d, T::c(5e6), T::c(10e6)),
            Err(Error::NoSolution)
        );
        assert_eq!(
            heckel_fit_density(&p, &d, T::c(-1.0), big),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            heckel_fit_density(&p, &d, T::c(2e6), T::c(1e6)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            heckel_fit_density(&p, &d, T::ZERO, T::c(f64::INFINITY)),
            Err(Error::NonFinite)
        );
        let mut bad = d;
        bad[7] = T::ONE;
        assert_eq!(
            heckel_fit_density(&p, &bad, T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        // D >= 1 outside the range is not used, so not an error.
        assert!(heckel_fit_density(&p, &bad, T::c(50e6), big).is_ok());
        bad[7] = T::c(f64::NAN);
        assert_eq!(
            heckel_fit_density(&p, &bad, T::c(50e6), big),
            Err(Error::NonFinite)
        );
        let mut badp = p;
        badp[3] = T::c(f64::INFINITY);
        assert_eq!(
            heckel_fit_density(&badp, &d, T::ZERO, big),
            Err(Error::NonFinite)
        );
        // Decreasing density: K < 0.
        let mut rev = d;
        rev.reverse();
        assert_eq!(
            heckel_fit_density(&p, &rev, T::ZERO, big),
            Err(Error::NoSolution)
        );
        let h: [T; N] = core::array::from_fn(|i| T::c(8e-3 - 1e-4 * i as f64));
        assert_eq!(
            heckel_fit_height(&p, &h, T::c(5e-3), T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            heckel_fit_height(&p, &h, T::ZERO, T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        assert!(heckel_fit_height(&p, &h, T::c(3e-3), T::ZERO, big).is_ok());
        assert_eq!(
            kawakita_fit_height(&p, &h, T::c(7e-3), T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            kawakita_fit_height(&p, &h[..5], T::c(1e-2), T::ZERO, big),
            Err(Error::Inconsistent)
        );
        assert_eq!(
            kawakita_fit_density(&p, &d, T::c(0.6), T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            kawakita_fit_density(&p, &d, T::ONE, T::ZERO, big),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            kawakita_fit_density(&p, &d, T::c(f64::NAN), T::ZERO, big),
            Err(Error::NonFinite)
        );
        // Only P = 0 in range: nothing usable.
        let z = [T::ZERO; 4];
        let hz = [T::c(1e-3); 4];
        assert_eq!(
            kawakita_fit_height(&z, &hz, T::c(2e-3), T::ZERO, T::ZERO),
            Err(Error::NoSolution)
        );
    }

    #[test]
    fn bad_input_f64() {
        bad_input::<f64>();
    }

    #[test]
    fn bad_input_f32() {
        bad_input::<f32>();
    }
}
