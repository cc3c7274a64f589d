//! Coefficient of restitution of a head-on impact for the normal laws, and
//! the inverse maps to each law's dissipation parameter.
//!
//! | law | restitution | inverse |
//! |---|---|---|
//! | linear spring-dashpot | [`linear`] (closed form) | [`linear_damping_fraction`] |
//! | Thornton-Ning | [`thornton_ning`] (closed form) | [`thornton_ning_speed_ratio`], [`thornton_ning_yield_pressure`] |
//! | Hertz, damped | [`hertz`], [`hertz_from_alpha`] (closed form, exact) | [`hertz_damping_fraction`], [`hertz_alpha`] (exact), [`hertz_tsuji_alpha`] (Tsuji's fit) |
//!
//! Every map is written here, and so are the laws' own figures that call
//! them ([`Hertz::restitution`], [`ThorntonNing::yield_velocity`],
//! [`ThorntonNing::restitution`]): calibration builds on the laws, and the
//! law modules depend on the math modules only.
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
//! Hertz (docs/REFERENCES.md H; docs/LAWS.md): the dimensionless damped
//! impact depends on the damping parameter alone and has a closed form,
//! [`hertz_from_alpha`] (derived in the source of `ln_rebound_ratio`).

use crate::error::{in_half_open, non_negative, positive, Error};
use crate::normal::hertz::Hertz;
use crate::normal::thornton_ning::ThorntonNing;
use crate::real::Real;

/// Restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the unclamped
/// linear spring-dashpot with damping fraction `zeta` (TriaxialVoigt Eq. 7;
/// Persson2013 Eqs. 3-4): for bodies of effective mass `m*` on a spring `k`
/// with a dashpot `zeta 2 sqrt(m* k)`, the underdamped free oscillation
/// (`0 <= zeta < 1`) stays in contact for half a period.
///
/// Assumes: the unclamped law (the clamped one rebounds somewhat faster),
/// independent of impact speed, stiffness and mass.
/// Domain: `0 <= zeta < 1` (`Err(OutOfDomain)` outside, `Err(NonFinite)` for
/// NaN/inf). Result in `[0, 1]`; 1 at `zeta = 0`; it underflows to 0 for
/// `zeta` above about 0.99999 in f64 and 0.9995 in f32 (restitution below
/// 1e-308 resp. 1e-45).
pub fn linear<T: Real>(damping_fraction: T) -> Result<T, Error> {
    let zeta = in_half_open(damping_fraction, T::ZERO, T::ONE)?;
    Ok((-T::PI * zeta / (T::ONE - zeta * zeta).sqrt()).exp())
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` of the unclamped
/// linear spring-dashpot that gives restitution `e` (inverse of [`linear`];
/// TriaxialVoigt Eq. 7).
///
/// Domain: `0 < e <= 1` (`Err(OutOfDomain)` outside, `Err(NonFinite)` for
/// NaN/inf). Result in `[0, 1)`; 0 at `e = 1`.
pub fn linear_damping_fraction<T: Real>(restitution: T) -> Result<T, Error> {
    let e = positive(restitution)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let l = e.ln();
    Ok(-l / (T::PI * T::PI + l * l).sqrt())
}

/// Smallest restitution the Hertz restitution calibration ([`hertz_alpha`],
/// the C damping form `DC_HERTZ_DAMPING_RESTITUTION`) accepts for the
/// unclamped law. Below it
/// the exact map still has a solution (every `0 < e <= 1` has one), but the
/// restitution is then so sensitive to the damping parameter
/// (`d ln e / d ln alpha = L (pi^2 + L^2) / pi^2`, `L = -ln e`; 40 at
/// `e = 1e-3`) that the f32 model, whose damping factor is rounded to
/// about 3e-7, no longer delivers it within 1e-5 relative; and an
/// integrated impact must follow the contact down to an overlap
/// `e^(4/5)` times the largest one. The figure is measured
/// (docs/LAWS.md).
const RESTITUTION_MIN_UNCLAMPED: f64 = 3e-3;

/// Smallest restitution the restitution calibration accepts for the
/// clamped law (`alpha` about 35, `zeta` about 14.4). Below it the impact
/// ends in a long, stiff creep (duration `~ alpha^(6/5)`, damping rate
/// `~ alpha^(4/5)` in the units of the dimensionless impact) that an
/// explicit integrator at a step of the usual size no longer follows
/// within 1e-5. Measured (docs/LAWS.md).
const RESTITUTION_MIN_CLAMPED: f64 = 1e-3;

/// The smallest restitution [`hertz_alpha`] accepts (measured,
/// docs/LAWS.md): 1e-3 with the clamp, 3e-3 without.
#[must_use]
pub const fn hertz_restitution_min(clamp: bool) -> f64 {
    if clamp {
        RESTITUTION_MIN_CLAMPED
    } else {
        RESTITUTION_MIN_UNCLAMPED
    }
}

/// `ln e` of the dimensionless impact `X'' = -(X^(3/2) + alpha X^(1/4) X')`
/// (see [`hertz_from_alpha`]), in closed form, in f64 whatever the
/// law's precision. `-inf` where the unclamped contact never separates
/// (`alpha >= sqrt(5)`).
///
/// Derivation (the equation is invariant under `X -> s X`,
/// `X' -> s^(5/4) X'`, `tau -> s^(-1/4) tau`): with `w = X' / X^(5/4)` the
/// trajectory obeys `d ln X / dw = -w / Q(w)` and
/// `d ln |X'| / dw = (1 + alpha w) / (w Q(w))`, `Q = 1 + alpha w + 5 w^2 / 4`,
/// from `w = +inf` (touch) through `w = 0` (largest overlap). Unclamped the
/// impact ends at `w = -inf`, reachable only if `Q` has no root, i.e.
/// `alpha < sqrt(5)`; the integral gives
/// `ln e = -alpha pi / sqrt(5 - alpha^2)`, the same closed form as the one
/// Antypov & Elliott (2011, EPL 94, 50004) derived for this damping law,
/// and the one behind the `sqrt(5/6)` calibration of LAMMPS and EDEM.
/// Clamped, the force vanishes at `w = -1/alpha` (where
/// `1 + alpha w = 0`) and the bodies separate at the speed reached there,
/// which gives, with `c = 2 alpha^2 / 5 - 1`,
/// `ln e = -(alpha / sqrt(5 - alpha^2)) acos(c)` for `alpha < sqrt(5)`,
/// `-2` at `alpha = sqrt(5)` and
/// `-(alpha / sqrt(alpha^2 - 5)) acosh(c)` beyond (`e ~ 5 / (4 alpha^2)`
/// for large `alpha`). Near `alpha = sqrt(5)` the series of
/// `acos(1 - x) / sqrt(2 x)` in `x = 1 - c` is used.
fn ln_rebound_ratio(alpha: f64, clamp: bool) -> f64 {
    use core::f64::consts::PI;
    if alpha <= 0.0 {
        return 0.0;
    }
    if !clamp {
        let t = 5.0 - alpha * alpha;
        if t <= 0.0 {
            return f64::NEG_INFINITY;
        }
        return -alpha * PI / Real::sqrt(t);
    }
    if alpha > 1e8 {
        // acosh(c) = ln(c + sqrt(c^2 - 1)) with c + sqrt(c^2 - 1)
        // = alpha^2 (1 - u/2 + r) / 2.5, u = 5 / alpha^2, r = sqrt(1 - u):
        // alpha^2 is not formed (it overflows from 1.3e154).
        let q = Real::sqrt(5.0) / alpha;
        let u = q * q;
        let r = Real::sqrt(1.0 - u);
        return -(2.0 * Real::ln(alpha) + Real::ln(1.0 - 0.5 * u + r) - Real::ln(2.5)) / r;
    }
    // Every term below is a function of the one rounded a2 = alpha^2, so
    // that rounding it cannot reverse the order of two alphas.
    let a2 = alpha * alpha;
    // x = 1 - c = 2 (5 - alpha^2) / 5.
    let x = 0.4 * (5.0 - a2);
    if Real::abs(x) < 1e-2 {
        // acos(1 - x) / sqrt(5 - alpha^2) = sqrt(0.8) (1 + x/12 + 3x^2/160
        // + 5x^3/896 + 35x^4/18432 + 63x^5/90112 + ...), continued
        // analytically to x < 0 (acosh); truncation below 3e-16.
        let series = 1.0
            + x * (1.0 / 12.0
                + x * (3.0 / 160.0
                    + x * (5.0 / 896.0 + x * (35.0 / 18432.0 + x * (63.0 / 90112.0)))));
        -alpha * Real::sqrt(0.8) * series
    } else if x > 0.0 {
        let s = Real::sqrt(5.0 - a2);
        -(alpha / s) * Real::atan2(alpha * s, a2 - 2.5)
    } else {
        // acosh(1 + y) = log1p(y + sqrt(y (2 + y))), y = -x.
        let t = a2 - 5.0;
        let y = 0.4 * t;
        -(alpha / Real::sqrt(t)) * ln_1p(y + Real::sqrt(y * (2.0 + y)))
    }
}

/// `ln(1 + z)` for `z >= 0`, accurate also for small `z` (the quotient
/// `z / ((1 + z) - 1)` corrects the rounding of `1 + z`; Goldberg 1991,
/// ACM Comput. Surv. 23, 5, Theorem 4).
fn ln_1p(z: f64) -> f64 {
    let w = 1.0 + z;
    if w == 1.0 {
        z
    } else {
        Real::ln(w) * z / (w - 1.0)
    }
}

/// The rebound speed ratio `e = exp(ln_rebound_ratio)`, in [0, 1].
fn rebound_ratio(alpha: f64, clamp: bool) -> f64 {
    Real::min(Real::exp(ln_rebound_ratio(alpha, clamp)), 1.0)
}

/// Coefficient of restitution of a head-on impact under the damped Hertz
/// law with Tsuji's `alpha` (`c_n = alpha sqrt(m* F_e / delta)`; a critical
/// fraction `zeta` is `alpha = sqrt(6) zeta`), clamped or not.
///
/// The equation of motion `m* delta'' = -(k delta^(3/2) + c_n delta')`,
/// `k = (4/3) E* sqrt(R*)`, becomes with `delta = delta_s X`,
/// `t = sqrt(m*/k) delta_s^(-1/4) tau` and `delta_s` set by the impact speed
/// the parameter-free `X'' = -(X^(3/2) + alpha X^(1/4) X')`, `X(0) = 0`,
/// `X'(0) = 1`: the restitution `-X'(end)` depends on `alpha` (and the
/// clamp) only, and has a closed form (exact, evaluated in f64 to a few
/// ulps of `ln e`):
///
/// - unclamped: `e = exp(-alpha pi / sqrt(5 - alpha^2))` for
///   `alpha < sqrt(5)` (Antypov & Elliott 2011, EPL 94, 50004); 0 for
///   `alpha >= sqrt(5)` (`zeta >= 0.9129`), where the contact never
///   separates (the overlap decays without reaching zero);
/// - clamped: `e = exp(-(alpha / sqrt(5 - alpha^2)) acos(2 alpha^2 / 5 - 1))`,
///   continued through `e = exp(-2)` at `alpha = sqrt(5)` to
///   `exp(-(alpha / sqrt(alpha^2 - 5)) acosh(2 alpha^2 / 5 - 1))`; positive
///   for every `alpha`, `e ~ 5 / (4 alpha^2)` for large `alpha`.
///
/// Both are non-increasing in `alpha` (strictly where positive). The
/// derivation is in the source (`ln_rebound_ratio`).
///
/// Domain: `alpha >= 0`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
/// Result in [0, 1]: exactly 1 for `alpha = 0`; 0 where the unclamped
/// contact never separates, and where `e` underflows `T` (unclamped
/// `alpha` within about 2e-5 of `sqrt(5)` in f64; clamped
/// `alpha` above about 1e154 in f64, 1e22 in f32).
pub fn hertz_from_alpha<T: Real>(alpha: T, clamp: bool) -> Result<T, Error> {
    let alpha = non_negative(alpha)?;
    Ok(T::c(rebound_ratio(alpha.to_f64(), clamp)))
}

/// Tsuji's `alpha >= 0` that gives the restitution `e` (the inverse of
/// [`hertz_from_alpha`]): unclamped in closed form,
/// `alpha = sqrt(5) L / sqrt(pi^2 + L^2)`, `L = -ln e`; clamped by
/// bisection on the closed form to the precision of f64.
///
/// Domain: `0 < e <= 1`. `Err(OutOfDomain)` / `Err(NonFinite)` outside;
/// `Err(NoSolution)` below the smallest restitution a prepared model
/// delivers within 1e-5, [`hertz_restitution_min`]: 3e-3 without the clamp, 1e-3
/// with it. The refused range is
/// one interval, `0 < e < e_min`: acceptance is monotone in `e`.
/// Time: constant (at most about 1100 evaluations of the closed form,
/// microseconds).
pub fn hertz_alpha<T: Real>(e: T, clamp: bool) -> Result<T, Error> {
    let e = positive(e)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let target = e.to_f64();
    if target < hertz_restitution_min(clamp) {
        return Err(Error::NoSolution);
    }
    if target >= 1.0 {
        return Ok(T::ZERO);
    }
    let ln_e = Real::ln(target);
    if !clamp {
        let l = -ln_e;
        let pi = core::f64::consts::PI;
        return Ok(T::c(Real::sqrt(5.0) * l / Real::sqrt(pi * pi + l * l)));
    }
    // ln e(alpha) decreases strictly from 0 (alpha = 0) to -inf: bracket by
    // doubling, then bisect until the bracket is two adjacent doubles.
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    while ln_rebound_ratio(hi, true) > ln_e {
        lo = hi;
        hi *= 2.0;
    }
    for _ in 0..1100 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if ln_rebound_ratio(mid, true) > ln_e {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a = if Real::abs(ln_rebound_ratio(lo, true) - ln_e)
        < Real::abs(ln_rebound_ratio(hi, true) - ln_e)
    {
        lo
    } else {
        hi
    };
    Ok(T::c(a))
}

/// Restitution of a head-on impact under the Hertz law damped with a
/// fraction `zeta` of critical damping on the local stiffness
/// `2 E* sqrt(R* delta)`
/// ([`HertzDamping::CriticalFraction`](crate::normal::hertz::HertzDamping::CriticalFraction)),
/// clamped (no attractive force) or not: [`hertz_from_alpha`] at Tsuji's
/// `alpha = sqrt(6) zeta`, with `alpha` formed in f64 (so that an f32
/// `zeta` up to `f32::MAX` is served); exact, non-increasing in `zeta`,
/// independent of speed, stiffness and mass.
///
/// Domain: every finite `zeta >= 0`; `Err(OutOfDomain)` / `Err(NonFinite)`
/// otherwise. Unclamped 0 from `zeta = sqrt(5/6)` on; clamped positive
/// until it underflows `T`.
pub fn hertz<T: Real>(damping_fraction: T, clamp: bool) -> Result<T, Error> {
    let zeta = non_negative(damping_fraction)?;
    Ok(T::c(rebound_ratio(zeta.to_f64() * Real::sqrt(6.0), clamp)))
}

/// The critical fraction `zeta = alpha / sqrt(6)` of the damped Hertz law
/// ([`HertzDamping::CriticalFraction`](crate::normal::hertz::HertzDamping::CriticalFraction))
/// that gives restitution `e` (inverse of [`hertz`]; exact, see
/// [`hertz_alpha`], whose domain and errors it shares: `0 < e <= 1`,
/// `Err(NoSolution)` below 3e-3 unclamped, 1e-3 clamped, where a prepared
/// model no longer delivers `e` to 1e-5).
pub fn hertz_damping_fraction<T: Real>(restitution: T, clamp: bool) -> Result<T, Error> {
    Ok(hertz_alpha(restitution, clamp)? / T::c(6.0).sqrt())
}

/// Smallest restitution Tsuji's calibration ([`hertz_tsuji_alpha`])
/// serves: the lower end of the range Marshall's fit was made for.
const TSUJI_RESTITUTION_MIN: f64 = 0.1;

/// Tsuji's calibration of `alpha` from the restitution `e` (the calibration
/// used by many DEM codes), in Marshall's
/// polynomial fit (2009, Eq. 53) times `sqrt(2)` for the effective mass
/// `m*` (Tsuji et al. wrote it with the mass of one of two equal spheres):
/// `alpha = sqrt(2) (1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
/// + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6)`.
///
/// A fit of the unclamped law: for `0.1 <= e <= 1` the restitution it
/// actually gives ([`hertz_from_alpha`], unclamped) is within 0.0011
/// of `e` (0.52 % relative; measured on a grid of 9e4 points against the
/// closed form). Below 0.1 the fit fails (`e = 0.05` gives 0.052,
/// `e = 0.01` gives 0.020), and clamped it gives more rebound (`e = 0.5`
/// gives 0.550): use [`hertz_alpha`] for those.
/// Domain: `0 < e <= 1`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise;
/// `Err(NoSolution)` for `e` below 0.1.
pub fn hertz_tsuji_alpha<T: Real>(restitution: T) -> Result<T, Error> {
    let e = positive(restitution)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    if e < T::c(TSUJI_RESTITUTION_MIN) {
        return Err(Error::NoSolution);
    }
    const C: [f64; 7] = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218];
    let mut p = T::ZERO;
    for &c in C.iter().rev() {
        p = p * e + T::c(c);
    }
    Ok((p * T::TWO.sqrt()).max(T::ZERO))
}

/// The law's own restitution, next to the closed form it evaluates (the law
/// module depends on the math modules only).
impl<T: Real> Hertz<T> {
    /// Coefficient of restitution of a head-on impact with this law (exact
    /// closed form for the law as prepared, clamp included; independent of
    /// speed, radius and mass). 1 without damping. See
    /// [`hertz_from_alpha`]. `Err(Inconsistent)` for the LAMMPS damping
    /// forms `velocity`, `mass_velocity`, `viscoelastic`, whose restitution
    /// depends on the impact ([`Hertz::speed_independent_damping`]).
    pub fn restitution(&self) -> Result<T, Error> {
        if !self.speed_independent_damping() {
            return Err(Error::Inconsistent);
        }
        // In f64: the f32 quotient could overflow.
        let e = self.effective_modulus.to_f64();
        let alpha = if e > 0.0 {
            self.damping_factor.to_f64() / Real::sqrt(4.0 / 3.0 * e)
        } else {
            0.0
        };
        Ok(T::c(rebound_ratio(alpha, self.clamp != 0)))
    }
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

/// The law's own impact figures, next to the closed forms they evaluate (the
/// law module depends on the math modules only).
impl<T: Real> ThorntonNing<T> {
    /// Impact speed `v_y = sqrt(pi^5 p_y^5 R*^3 / (30 E*^4 m*))` (m/s) below
    /// which a head-on impact stays elastic (docs/REFERENCES.md TN), with this law's
    /// `E*` and `p_y`: [`thornton_ning_yield_velocity`]
    /// (written so that f32 does not overflow), whose domain (`R*, m* > 0`)
    /// and errors it shares.
    pub fn yield_velocity(&self, effective_radius: T, effective_mass: T) -> Result<T, Error> {
        thornton_ning_yield_velocity(
            self.effective_modulus,
            self.yield_pressure,
            effective_radius,
            effective_mass,
        )
    }

    /// Coefficient of restitution of a head-on impact at relative speed
    /// `v_i` (m/s), closed form (Thornton 1997, J. Appl. Mech. 64, 383;
    /// docs/REFERENCES.md TN), with this law's `E*` and `p_y`:
    /// [`thornton_ning`]; 1 for
    /// `v_i <= v_y`. Exact for this law without maximal plastic overlap (or
    /// with one the impact does not reach): a test checks it against the
    /// law's own loading and unloading work.
    ///
    /// Domain: `v_i >= 0`, `R*, m* > 0`; `Err(OutOfDomain)` /
    /// `Err(NonFinite)` otherwise.
    pub fn restitution(
        &self,
        impact_speed: T,
        effective_radius: T,
        effective_mass: T,
    ) -> Result<T, Error> {
        thornton_ning(
            self.effective_modulus,
            self.yield_pressure,
            effective_radius,
            effective_mass,
            impact_speed,
        )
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

    /// The linear spring-dashpot maps (docs/REFERENCES.md L check values).
    fn linear_checks<T: Real>(tol: f64) {
        let z = linear_damping_fraction(T::c(0.5)).unwrap();
        assert!(rel(z, 0.2154538) < tol, "{z:?}");
        let e = linear(T::c(0.1)).unwrap();
        assert!(rel(e, 0.7292476) < tol, "{e:?}");
        // Limits.
        assert_eq!(linear(T::ZERO).unwrap(), T::ONE);
        assert_eq!(linear_damping_fraction(T::ONE).unwrap(), T::ZERO);
        // Round trip.
        for &zeta in &[0.01, 0.05, 0.2, 0.5, 0.9] {
            let e = linear(T::c(zeta)).unwrap();
            let back = linear_damping_fraction(e).unwrap();
            assert!(rel(back, zeta) < 10.0 * tol);
        }
        // Domain.
        assert_eq!(linear(T::ONE), Err(Error::OutOfDomain));
        assert_eq!(linear(T::c(-0.1)), Err(Error::OutOfDomain));
        assert_eq!(linear(T::c(f64::NAN)), Err(Error::NonFinite));
        assert_eq!(linear_damping_fraction(T::ZERO), Err(Error::OutOfDomain));
        assert_eq!(linear_damping_fraction(T::c(1.01)), Err(Error::OutOfDomain));
    }

    #[test]
    fn linear_check_values_f64() {
        linear_checks::<f64>(5e-7);
    }

    #[test]
    fn linear_check_values_f32() {
        linear_checks::<f32>(2e-6);
    }

    /// The Hertz closed form and its inverses (moved with them from the law).
    mod hertz_closed_form {
        use super::*;
        use crate::normal::hertz::HertzDamping;

        fn rel(a: f64, b: f64) -> f64 {
            ((a - b) / b).abs()
        }

        #[test]
        fn undamped_rebound_is_elastic_and_lasts_the_closed_form() {
            // The integrator on its own: alpha = 0 gives e = 1.
            assert!((rebound_ratio(0.0, false) - 1.0).abs() < 1e-9);
            assert!((rebound_ratio(0.0, true) - 1.0).abs() < 1e-9);
            let law = Hertz::new(1e9, HertzDamping::None, false).unwrap();
            assert!((law.restitution().unwrap() - 1.0).abs() < 1e-9);
        }

        #[test]
        fn restitution_map_is_exact_and_monotone_for_every_damping() {
            use core::f64::consts::PI;
            // Check values independent of the implementation's form: unclamped
            // alpha = 1 gives exp(-pi / 2); clamped alpha = 3 gives
            // (c = 2.6, acosh(2.6) = ln 5) 5^(-3/2); clamped alpha = sqrt(5)
            // gives exp(-2). Heavily damped, clamped: alpha = 22.045 (zeta = 9.0)
            // gives 2.50679e-3 (fixed-step RK4 at tau steps 2e-5 and 4e-5,
            // extrapolated), where the integrated map returned 0.
            assert!(rel(hertz_from_alpha(1.0, false).unwrap(), (-PI / 2.0).exp()) < 1e-14);
            assert!(rel(hertz_from_alpha(3.0, true).unwrap(), 5f64.powf(-1.5)) < 1e-14);
            let a5 = 5f64.sqrt();
            assert!(rel(hertz_from_alpha(a5, true).unwrap(), (-2.0f64).exp()) < 1e-14);
            let e9 = hertz_from_alpha(22.045, true).unwrap();
            assert!(rel(e9, 2.506793e-3) < 1e-5, "{e9}");
            // Large alpha: e ~ 5 / (4 alpha^2), where the integrated map gave 0,
            // then 0.034 (zeta = 1.78e4) and 0.62 (3.16e4).
            for zeta in [20.0f64, 1.78e4, 3.16e4, 1e8, 1e100] {
                let alpha = 6f64.sqrt() * zeta;
                let e = hertz(zeta, true).unwrap();
                // Next order: relative 2.5 ln(alpha^2 / 1.25) / alpha^2.
                let a2 = alpha * alpha;
                assert!(
                    rel(e, 1.25 / a2) < 2.5 * (1.0 + a2.ln()) / a2 + 1e-13,
                    "{zeta}: {e}"
                );
            }
            // Unclamped: 0 from sqrt(5) on (the contact never separates), also
            // above 3e4 where the integrated map returned 1.
            assert_eq!(hertz_from_alpha(a5, false).unwrap(), 0.0);
            for zeta in [0.92f64, 9.0, 3.16e4, 1e300] {
                assert_eq!(hertz(zeta, false).unwrap(), 0.0);
            }
            // f32: zeta up to f32::MAX is served (no overflow to NonFinite).
            assert_eq!(hertz(3e38f32, true), Ok(0.0));
            assert!(hertz(3e15f32, true).unwrap() > 0.0);
            // Non-increasing on a log grid of alpha from 1e-6 to 1e200, and
            // across the branch switches of the clamped form (|x| = 1e-3 around
            // alpha^2 = 5 - 2.5e-3 and 5 + 2.5e-3) ulp by ulp up to rounding
            // (adjacent alphas change e by about 2 ulps there: a few ulps of
            // rounding may reverse such a step).
            for clamp in [false, true] {
                let mut last = 1.0f64;
                for k in 0..=20_600 {
                    let alpha = 10f64.powf(-6.0 + 0.01 * k as f64);
                    let e = hertz_from_alpha(alpha, clamp).unwrap();
                    assert!(
                        e <= last && (0.0..=1.0).contains(&e),
                        "{clamp} {alpha}: {e} > {last}"
                    );
                    last = e;
                }
            }
            for centre in [5.0f64 - 2.5e-3, 5.0, 5.0 + 2.5e-3] {
                let mut alpha = centre.sqrt();
                for _ in 0..2000 {
                    alpha = f64::from_bits(alpha.to_bits() - 1);
                }
                let mut last = 1.0f64;
                for _ in 0..4000 {
                    let e = hertz_from_alpha(alpha, true).unwrap();
                    assert!(e <= last * (1.0 + 1e-15), "{alpha}: {e} > {last}");
                    last = e;
                    alpha = f64::from_bits(alpha.to_bits() + 1);
                }
            }
        }

        #[test]
        fn restitution_map_agrees_with_tsuji_calibration() {
            // Marshall's fit of Tsuji's calibration is independent of this
            // crate's integration: they agree to the fit's accuracy.
            for &e0 in &[0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.99] {
                let alpha = hertz_tsuji_alpha(e0).unwrap();
                let e = hertz_from_alpha(alpha, false).unwrap();
                assert!((e - e0).abs() < 2e-3, "e0 {e0} alpha {alpha} e {e}");
            }
            // Clamping makes the rebound more elastic.
            let a = hertz_tsuji_alpha(0.5).unwrap();
            assert!(hertz_from_alpha(a, true).unwrap() > 0.52);
        }

        #[test]
        fn critical_fraction_map_matches_the_published_approximation() {
            // The damping of the Hertz-Mindlin model as LAMMPS
            // (`coeff_restitution`) and EDEM write it, 2 sqrt(5/6) beta
            // sqrt(m* S_n) with beta the linear law's -ln e / sqrt(pi^2 + ln^2 e),
            // is the critical fraction zeta = sqrt(5/6) zeta_linear(e): known to
            // reproduce e closely for the unclamped law, it agrees with the exact
            // map here.
            for &e in &[0.1f64, 0.3, 0.5, 0.7, 0.9, 0.95] {
                let zeta = hertz_damping_fraction(e, false).unwrap();
                let l = e.ln();
                let approx =
                    (5.0f64 / 6.0).sqrt() * -l / (core::f64::consts::PI.powi(2) + l * l).sqrt();
                assert!(rel(zeta, approx) < 2e-3, "{e}: {zeta} {approx}");
            }
        }

        #[test]
        fn restitution_round_trip() {
            for &clamp in &[false, true] {
                for &e in &[0.05, 0.2, 0.5, 0.8, 0.99, 1.0] {
                    let alpha = hertz_alpha(e, clamp).unwrap();
                    let back = hertz_from_alpha(alpha, clamp).unwrap();
                    assert!((back - e).abs() < 1e-9, "{clamp} {e} {alpha} {back}");
                    let zeta = hertz_damping_fraction(e as f32, clamp).unwrap();
                    assert!(rel(zeta as f64 * 6.0f64.sqrt(), alpha.max(1e-30)) < 1e-5 || e == 1.0);
                    let law = Hertz::new(
                        1e9,
                        HertzDamping::CriticalFraction(alpha / 6.0f64.sqrt()),
                        clamp,
                    )
                    .unwrap();
                    assert!((law.restitution().unwrap() - e).abs() < 1e-8);
                }
            }
            // Monotone: more damping, less rebound.
            let mut last = 1.0;
            for i in 1..20 {
                let e = hertz_from_alpha(0.1 * i as f64, false).unwrap();
                assert!(e < last);
                last = e;
            }
            // Domain.
            assert_eq!(hertz_alpha(0.0, false), Err(Error::OutOfDomain));
            assert_eq!(hertz_alpha(1.1, true), Err(Error::OutOfDomain));
            assert_eq!(hertz_alpha(f64::NAN, true), Err(Error::NonFinite));
            assert_eq!(hertz_alpha(1e-6, false), Err(Error::NoSolution));
            assert_eq!(hertz_from_alpha(-1.0, false), Err(Error::OutOfDomain));
            assert_eq!(hertz_tsuji_alpha(0.0), Err(Error::OutOfDomain));
            // Tsuji's polynomial at e = 1 is (nearly) zero damping.
            assert!(hertz_tsuji_alpha(1.0).unwrap() < 1e-3);
        }
    }
}
