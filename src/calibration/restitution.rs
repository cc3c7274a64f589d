//! Coefficient of restitution of a head-on impact for the normal laws, and
//! the inverse maps to each law's dissipation parameter.
//!
//! | law | restitution | inverse |
//! |---|---|---|
//! | linear spring-dashpot | [`linear`] (closed form) | [`linear_damping_fraction`] |
//! | Thornton-Ning | [`thornton_ning`] (closed form) | [`thornton_ning_speed_ratio`], [`thornton_ning_yield_pressure`] |
//! | Hertz, damped | [`hertz`] (closed form, exact) | [`hertz_damping_fraction`], [`hertz_tsuji_alpha`] (Tsuji's fit) |
//!
//! The linear entries call [`crate::damping`], the Hertz entries
//! [`crate::normal::hertz`], where those maps live; the Thornton-Ning law
//! calls the closed form written here.
//!
//! Thornton-Ning (docs/REFERENCES.md TN; Thornton 1997, J. Appl. Mech. 64, 383): an
//! elastic-perfectly plastic head-on impact at relative speed `v_i` above
//! the yield speed `v_y = sqrt(pi^5 p_y^5 R*^3 / (30 E*^4 m*))` rebounds
//! with, for `r = v_y / v_i`,
//! `e = sqrt(6 sqrt(3) / 5) sqrt(1 - r^2 / 6) (r / (r + 2 sqrt(6/5 - r^2/5)))^(1/4)`,
//! and with `e = 1` for `v_i <= v_y`. `e` depends on `r` alone and grows
//! monotonically from 0 (`r -> 0`) to 1 (`r = 1`), so the inverse is a
//! one-dimensional root; it is found in `q = r^(1/4)`, in which `e` is close
//! to linear near 0 (`e ~ 1.185 q` there). The closed form holds for the law
//! without a maximal plastic overlap, or with one the impact does not
//! reach; the law is undamped.
//!
//! Hertz: the dimensionless damped impact depends on the damping parameter
//! alone and has a closed form, [`crate::normal::hertz::restitution_from_alpha`].

use crate::error::{non_negative, positive, Error};
use crate::real::Real;

/// Restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the unclamped
/// linear spring-dashpot with damping fraction `zeta` (TriaxialVoigt Eq. 7):
/// [`crate::damping::restitution_from_damping_fraction`], whose domain and
/// errors it shares (`0 <= zeta < 1`).
///
/// Assumes: the unclamped law (the clamped one rebounds somewhat faster),
/// independent of impact speed, stiffness and mass.
pub fn linear<T: Real>(damping_fraction: T) -> Result<T, Error> {
    crate::damping::restitution_from_damping_fraction(damping_fraction)
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` of the unclamped
/// linear spring-dashpot that gives restitution `e`:
/// [`crate::damping::damping_fraction_from_restitution`] (`0 < e <= 1`).
pub fn linear_damping_fraction<T: Real>(restitution: T) -> Result<T, Error> {
    crate::damping::damping_fraction_from_restitution(restitution)
}

/// Restitution of a head-on impact under the Hertz law damped with a
/// fraction `zeta` of critical damping on the local stiffness
/// `2 E* sqrt(R* delta)` (Tsuji's `alpha = sqrt(6) zeta`), clamped (no
/// attractive force) or not: the exact closed form of
/// [`crate::normal::hertz::restitution_from_alpha`], non-increasing in
/// `zeta`. Independent of speed, stiffness and mass.
///
/// Domain: every finite `zeta >= 0` (f32 up to `f32::MAX`);
/// `Err(OutOfDomain)` / `Err(NonFinite)` otherwise. Unclamped 0 from
/// `zeta = sqrt(5/6)` on; clamped positive until it underflows `T`.
pub fn hertz<T: Real>(damping_fraction: T, clamp: bool) -> Result<T, Error> {
    crate::normal::hertz::restitution_from_damping_fraction(damping_fraction, clamp)
}

/// Damping fraction `zeta` of the damped Hertz law that gives restitution
/// `e` (inverse of [`hertz`]): [`crate::normal::hertz::damping_fraction_from_restitution`],
/// whose domain and errors it shares (`0 < e <= 1`; `Err(NoSolution)` below
/// 3e-3 unclamped, 1e-3 clamped, where a prepared model no longer delivers
/// `e` to 1e-5).
pub fn hertz_damping_fraction<T: Real>(restitution: T, clamp: bool) -> Result<T, Error> {
    crate::normal::hertz::damping_fraction_from_restitution(restitution, clamp)
}

/// Tsuji's `alpha` for restitution `e` by Marshall's polynomial fit (the
/// calibration used by many DEM codes; within 0.0011 in `e` for
/// `0.1 <= e <= 1`, unclamped): [`crate::normal::hertz::tsuji_alpha_from_restitution`].
/// Domain: `0 < e <= 1`; `Err(NoSolution)` for `e < 0.1`.
pub fn hertz_tsuji_alpha<T: Real>(restitution: T) -> Result<T, Error> {
    crate::normal::hertz::tsuji_alpha_from_restitution(restitution)
}

/// Yield speed `v_y = sqrt(pi^5 p_y^5 R*^3 / (30 E*^4 m*))` (m/s) of the
/// Thornton-Ning law (docs/REFERENCES.md TN): the head-on impact speed below which
/// the contact stays elastic, for effective modulus `E*` (Pa), yield
/// pressure `p_y` (Pa), effective radius `R*` (m) and mass `m*` (kg).
///
/// Computed as `sqrt(pi^5 / 30) (p_y / E*)^2 R* sqrt(p_y R* / m*)`, whose
/// factors stay in range in f32 for SI inputs.
/// Domain: all > 0; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise, and
/// `Err(OutOfDomain)` when the speed over- or underflows.
pub fn thornton_ning_yield_velocity<T: Real>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
) -> Result<T, Error> {
    let e = positive(effective_modulus)?;
    let p = positive(yield_pressure)?;
    let r = positive(effective_radius)?;
    let m = positive(effective_mass)?;
    let s = p / e;
    // Each input in its domain, the product may still overflow or
    // underflow: OutOfDomain rather than inf or 0.
    crate::error::positive_result(
        (T::PI.powf(T::c(5.0)) / T::c(30.0)).sqrt() * s * s * r * (p * r / m).sqrt(),
    )
}

/// Thornton-Ning restitution as a function of `r = v_y / v_i` alone (see
/// the module docs): the closed form for `0 < r < 1`, 1 for `r >= 1`.
/// Positive for every `r > 0`, subnormal included (`e ~ 1.185 r^(1/4)`).
///
/// Domain: `r > 0`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
pub fn thornton_ning_from_speed_ratio<T: Real>(speed_ratio: T) -> Result<T, Error> {
    let r = positive(speed_ratio)?;
    Ok(tn_closed_form(r))
}

/// The closed form for `r > 0` (1 for `r >= 1`); positive for every
/// positive `r`, subnormal included.
fn tn_closed_form<T: Real>(r: T) -> T {
    if r >= T::ONE {
        return T::ONE;
    }
    tn_closed_form_q(r.sqrt().sqrt(), r)
}

/// The closed form from `q = r^(1/4)` and `r` (`r` may have underflowed to
/// 0 when `q` is tiny): the factor `(r / (r + ...))^(1/4)` is taken as
/// `q / (r + ...)^(1/4)`, so that it does not underflow to 0 for a tiny `r`
/// (`e ~ 1.185 q` there).
fn tn_closed_form_q<T: Real>(q: T, r: T) -> T {
    let r2 = r * r;
    let lead = (T::c(6.0) * T::c(3.0).sqrt() / T::c(5.0)).sqrt();
    let denominator = r + T::TWO * (T::c(1.2) - r2 / T::c(5.0)).sqrt();
    let tail = r / denominator;
    // Where the quotient is a normal number, its fourth root as it always
    // was (bit for bit); below, the root of the quotient from q.
    let root = if tail >= T::MIN_POSITIVE {
        tail.sqrt().sqrt()
    } else {
        q / denominator.sqrt().sqrt()
    };
    (lead * (T::ONE - r2 / T::c(6.0)).sqrt() * root).min(T::ONE)
}

/// Thornton-Ning restitution of a head-on impact at relative normal speed
/// `v_i` (m/s): the closed form of the module docs with `r = v_y / v_i`
/// ([`thornton_ning_yield_velocity`]); 1 for `v_i <= v_y`.
///
/// Assumes: head-on impact, no maximal plastic overlap reached, undamped.
/// Domain: `E*, p_y, R*, m* > 0`, `v_i >= 0`; `Err(OutOfDomain)` /
/// `Err(NonFinite)` otherwise (also `OutOfDomain` when `v_y` over- or
/// underflows). Result in (0, 1]: where `v_y / v_i` underflows, `e` is
/// formed from `v_y^(1/4) / v_i^(1/4)`, so it is never 0.
pub fn thornton_ning<T: Real>(
    effective_modulus: T,
    yield_pressure: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
) -> Result<T, Error> {
    let vy = thornton_ning_yield_velocity(
        effective_modulus,
        yield_pressure,
        effective_radius,
        effective_mass,
    )?;
    let v = non_negative(impact_speed)?;
    if v <= vy {
        return Ok(T::ONE);
    }
    // r = v_y / v may underflow (a tiny v_y, a huge v); its fourth root,
    // which sets e there, does not.
    let r = vy / v;
    if r >= T::MIN_POSITIVE {
        return Ok(tn_closed_form(r));
    }
    Ok(tn_closed_form_q(vy.sqrt().sqrt() / v.sqrt().sqrt(), r))
}

/// The speed ratio `r = v_y / v_i` in `(0, 1]` at which the Thornton-Ning
/// impact has restitution `e` (inverse of [`thornton_ning_from_speed_ratio`]
/// on `(0, 1]`): bisection in `q = r^(1/4)` to the precision of `T`.
/// `e = 1` gives `r = 1` (every `v_i <= v_y` is elastic; this is the
/// fastest such impact).
///
/// Domain: `0 < e <= 1`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise;
/// `Err(NoSolution)` when `e` is so small that `r` is below the smallest
/// normal number of `T` (`e` below about 4e-10 in f32, 1.5e-77 in f64).
pub fn thornton_ning_speed_ratio<T: Real>(restitution: T) -> Result<T, Error> {
    let e = positive(restitution)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    if e == T::ONE {
        return Ok(T::ONE);
    }
    // e(q) increases with q; e(0) = 0 < e < 1 = e(1).
    let (mut lo, mut hi) = (T::ZERO, T::ONE);
    for _ in 0..256 {
        let mid = T::HALF * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let m2 = mid * mid;
        if tn_closed_form(m2 * m2) < e {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let q = T::HALF * (lo + hi);
    let q2 = q * q;
    let r = q2 * q2;
    if r >= T::MIN_POSITIVE && r.is_finite() {
        Ok(r)
    } else {
        Err(Error::NoSolution)
    }
}

/// Yield pressure `p_y` (Pa) for which a head-on Thornton-Ning impact at
/// `v_i` (m/s) has restitution `e`: `r` from [`thornton_ning_speed_ratio`],
/// `v_y = r v_i`, then `p_y / E* = (30 m* v_y^2 / (pi^5 R*^3 E*))^(1/5)`
/// (the inverse of [`thornton_ning_yield_velocity`], written in ratios that
/// stay in range in f32). For `e = 1` it is the smallest `p_y` that keeps
/// the impact elastic.
///
/// Assumes: as [`thornton_ning`]; the restitution of this law depends on
/// the impact speed, so the result holds for `v_i` only.
/// Domain: `0 < e <= 1`, `E*, R*, m*, v_i > 0`; `Err(OutOfDomain)` /
/// `Err(NonFinite)` otherwise; `Err(NoSolution)` as in
/// [`thornton_ning_speed_ratio`].
pub fn thornton_ning_yield_pressure<T: Real>(
    restitution: T,
    effective_modulus: T,
    effective_radius: T,
    effective_mass: T,
    impact_speed: T,
) -> Result<T, Error> {
    let e = positive(effective_modulus)?;
    let r = positive(effective_radius)?;
    let m = positive(effective_mass)?;
    let v = positive(impact_speed)?;
    let ratio = thornton_ning_speed_ratio(restitution)?;
    let vy = ratio * v;
    let group = T::c(30.0) / T::PI.powf(T::c(5.0)) * (m / (r * r * r)) * (vy * vy / e);
    let p = e * group.powf(T::c(0.2));
    if p > T::ZERO && p.is_finite() {
        Ok(p)
    } else {
        Err(Error::NoSolution)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hertz_round_trip_and_limits() {
        for clamp in [false, true] {
            let e1 = hertz(0.0f64, clamp).unwrap();
            assert!((e1 - 1.0).abs() < 1e-4);
            for zeta in [0.05f64, 0.2, 0.5] {
                let e = hertz(zeta, clamp).unwrap();
                assert!(e > 0.0 && e < 1.0);
                let back = hertz_damping_fraction(e, clamp).unwrap();
                assert!((back - zeta).abs() < 1e-4 * zeta.max(0.1), "{zeta} {back}");
            }
        }
        // More damping, less rebound.
        assert!(hertz(0.3f64, false).unwrap() < hertz(0.1, false).unwrap());
        assert_eq!(hertz(-0.1f64, false), Err(Error::OutOfDomain));
        assert_eq!(
            hertz_damping_fraction(1.5f32, false),
            Err(Error::OutOfDomain)
        );
        let alpha = hertz_tsuji_alpha(0.5f64).unwrap();
        let e = hertz(alpha / 6.0f64.sqrt(), false).unwrap();
        assert!((e - 0.5).abs() < 0.002);
    }

    fn rel<T: Real>(a: T, b: f64) -> f64 {
        ((a.to_f64() - b) / b).abs()
    }

    fn checks<T: Real>(tol: f64, round_trip: f64) {
        // docs/REFERENCES.md L through the linear entries.
        assert!(rel(linear(T::c(0.1)).unwrap(), 0.7292476) < tol);
        assert!(rel(linear_damping_fraction(T::c(0.5)).unwrap(), 0.2154538) < tol);
        // docs/REFERENCES.md TN: v_i = 10 v_y gives e = 0.6585583.
        assert!(
            rel(
                thornton_ning_from_speed_ratio(T::c(0.1)).unwrap(),
                0.6585583
            ) < tol
        );
        let (es, py, rs, ms) = (T::c(1e9), T::c(1e8), T::c(1e-3), T::c(1e-3));
        let vy = thornton_ning_yield_velocity(es, py, rs, ms).unwrap();
        // v_y^2 = pi^5 (1e8)^5 (1e-3)^3 / (30 (1e9)^4 1e-3).
        let vy_exact = (core::f64::consts::PI.powi(5) * 1e40 * 1e-9 / (30.0 * 1e36 * 1e-3)).sqrt();
        assert!(rel(vy, vy_exact) < tol, "{vy:?}");
        let e = thornton_ning(es, py, rs, ms, T::c(10.0) * vy).unwrap();
        assert!(rel(e, 0.6585583) < tol, "{e:?}");
        // Continuous at the yield speed, elastic below.
        assert!(
            rel(
                thornton_ning_from_speed_ratio(T::c(1.0 - 1e-4)).unwrap(),
                1.0
            ) < 1e-3
        );
        assert_eq!(
            thornton_ning(es, py, rs, ms, T::c(0.5) * vy).unwrap(),
            T::ONE
        );
        assert_eq!(thornton_ning(es, py, rs, ms, T::ZERO).unwrap(), T::ONE);
        assert_eq!(thornton_ning_from_speed_ratio(T::c(3.0)).unwrap(), T::ONE);

        // Inverse: round trips over six decades of r.
        for &r in &[0.999, 0.5, 0.1, 0.01, 1e-3, 1e-5, 1e-6] {
            let e = thornton_ning_from_speed_ratio(T::c(r)).unwrap();
            let back = thornton_ning_speed_ratio(e).unwrap();
            // de/dr vanishes at r = 1 (1 - e = 0.24 (1 - r)^2 there), so
            // near it r is only as well determined as e allows.
            let allowed = if r > 0.9 {
                1e3 * round_trip
            } else {
                round_trip
            };
            assert!(rel(back, r) < allowed, "{r}: {back:?}");
            let again = thornton_ning_from_speed_ratio(back).unwrap();
            assert!(rel(again, e.to_f64()) < 4.0 * T::EPSILON.to_f64());
        }
        assert_eq!(thornton_ning_speed_ratio(T::ONE).unwrap(), T::ONE);
        // The yield pressure that gives e = 0.6585583 at v_i = 10 v_y is p_y.
        let p = thornton_ning_yield_pressure(T::c(0.6585583), es, rs, ms, T::c(10.0) * vy).unwrap();
        assert!(rel(p, 1e8) < 100.0 * tol, "{p:?}");
        let target = T::c(0.8);
        let v = T::c(3.0);
        let p = thornton_ning_yield_pressure(target, es, rs, ms, v).unwrap();
        let e = thornton_ning(es, p, rs, ms, v).unwrap();
        assert!(rel(e, 0.8) < 10.0 * round_trip, "{e:?}");

        // Domains.
        assert_eq!(thornton_ning_speed_ratio(T::ZERO), Err(Error::OutOfDomain));
        assert_eq!(
            thornton_ning_speed_ratio(T::c(1.01)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            thornton_ning_speed_ratio(T::c(f64::NAN)),
            Err(Error::NonFinite)
        );
        assert_eq!(
            thornton_ning_from_speed_ratio(T::ZERO),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            thornton_ning(es, py, rs, ms, T::c(-1.0)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            thornton_ning(T::ZERO, py, rs, ms, T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            thornton_ning_yield_velocity(es, py, T::c(f64::INFINITY), ms),
            Err(Error::NonFinite)
        );
        assert_eq!(
            thornton_ning_yield_pressure(T::c(0.5), es, rs, ms, T::ZERO),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            thornton_ning_yield_pressure(T::c(1.5), es, rs, ms, T::ONE),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn check_values_and_inverse_f64() {
        checks::<f64>(5e-7, 1e-12);
    }

    #[test]
    fn check_values_and_inverse_f32() {
        checks::<f32>(2e-6, 1e-5);
    }

    #[test]
    fn extreme_speed_ratios_are_positive() {
        // The smallest subnormal ratio: e ~ 1.185 r^(1/4) (was 0 with OK).
        let r = f64::from_bits(1);
        let e = thornton_ning_from_speed_ratio(r).unwrap();
        let expect = (6.0 * 3f64.sqrt() / 5.0).sqrt()
            * (r.sqrt().sqrt() / (2.0 * 1.2f64.sqrt()).sqrt().sqrt());
        assert!(rel(e, expect) < 1e-15, "{e}");
        let e32 = thornton_ning_from_speed_ratio(f32::from_bits(1)).unwrap();
        assert!(e32 > 0.0);
        // A tiny yield speed against a huge impact speed: v_y / v_i
        // underflows, the restitution does not.
        let (es, py, rs, ms) = (1e12, 1e2, 1e-6, 1.0);
        let vy = thornton_ning_yield_velocity(es, py, rs, ms).unwrap();
        assert!(vy / 1e300 == 0.0);
        let e = thornton_ning(es, py, rs, ms, 1e300).unwrap();
        let q = vy.sqrt().sqrt() / 1e75;
        assert!(e > 0.0 && rel(e, 1.185 * q) < 1e-3, "{vy} {e}");
        // f32: the same at the ends of its range.
        let e = thornton_ning(1e12f32, 1e2, 1e-6, 1.0, 3e38).unwrap();
        assert!(e > 0.0, "{e}");
        // Bit-identical to the former evaluation where it did not underflow.
        for &r in &[0.999f64, 0.5, 0.1, 1e-3, 1e-9, 1e-100] {
            let r2 = r * r;
            let lead = (6.0 * 3f64.sqrt() / 5.0).sqrt();
            let tail = r / (r + 2.0 * (1.2 - r2 / 5.0).sqrt());
            let old = (lead * (1.0 - r2 / 6.0).sqrt() * tail.sqrt().sqrt()).min(1.0);
            assert_eq!(thornton_ning_from_speed_ratio(r).unwrap(), old, "{r}");
        }
    }

    #[test]
    fn speed_ratio_limits() {
        // e ~ 1.185 q for small q = r^(1/4): e = 1e-3 needs r ~ 5e-13.
        let r = thornton_ning_speed_ratio(1e-3f64).unwrap();
        assert!(r > 1e-13 && r < 1e-11, "{r}");
        assert!(rel(thornton_ning_from_speed_ratio(r).unwrap(), 1e-3) < 1e-12);
        // f32: below e = 4e-10, r would be subnormal: no solution.
        assert_eq!(thornton_ning_speed_ratio(1e-30f32), Err(Error::NoSolution));
        assert_eq!(thornton_ning_speed_ratio(1e-10f32), Err(Error::NoSolution));
        assert!(thornton_ning_speed_ratio(1e-9f32).is_ok());
        // The closed form is monotone on a fine grid.
        let mut prev = 0.0;
        for i in 1..=10_000 {
            let e = thornton_ning_from_speed_ratio(i as f64 / 10_000.0).unwrap();
            assert!(e > prev);
            prev = e;
        }
        assert_eq!(prev, 1.0);
    }
}
