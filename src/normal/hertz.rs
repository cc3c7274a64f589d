//! Hertz normal force with optional viscous damping (Persson2013 Eq. 5;
//! docs/REFERENCES.md H).
//!
//! Elastic part: `F_e = (4/3) E* sqrt(R*) delta^(3/2) = (4/3) E* a delta`,
//! with `a = sqrt(R* delta)` the Hertz contact radius (m). The total force is
//! `F_n = F_e + c_n v_n` for `delta > 0`, zero otherwise, with one of these
//! damping forms ([`HertzDamping`]):
//!
//! - **none**: `c_n = 0`; a head-on impact is perfectly elastic.
//! - **critical fraction** `zeta >= 0` of the critical damping of the local
//!   (tangent) stiffness `k = dF_e / d delta = 2 E* a`:
//!   `c_n = zeta 2 sqrt(m* k) = 2 zeta sqrt(2 E* m* a)`.
//! - **Tsuji** (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71, 239):
//!   `c_n = alpha sqrt(m* F_e / delta) = alpha sqrt((4/3) E* m* a)`, with
//!   `alpha` calibrated from the restitution by Tsuji et al.; the polynomial
//!   fit of that calibration by Marshall (2009, J. Comput. Phys. 228, 1541,
//!   Eq. 53), written for the effective mass, is
//!   [`tsuji_alpha_from_restitution`].
//!
//! Both damped forms have `c_n` proportional to `delta^(1/4)`, so the
//! coefficient of restitution of a head-on impact does not depend on the
//! impact speed, and the two forms are the same family: the critical
//! fraction `zeta` equals Tsuji's `alpha = sqrt(6) zeta`. They differ in the
//! parameter the user gives and in how it is calibrated. The exact
//! restitution of the family (a closed form of the dimensionless equation
//! of motion, derived in the source of `ln_rebound_ratio`) is
//! [`restitution_from_alpha`], with inverses [`alpha_from_restitution`] and
//! [`damping_fraction_from_restitution`].
//!
//! **Design choice** (as for the linear law, docs/REFERENCES.md L): near the end of a
//! damped impact the dashpot makes the total force attractive;
//! [`Hertz::clamp`] chooses between keeping that and clamping the total at
//! zero. The restitution maps take the same choice as an argument; Tsuji's
//! polynomial was fitted to the unclamped law.

use crate::contact::NormalLaw;
use crate::error::{non_negative, param, positive, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// The damping of a Hertz contact, with its parameter. C:
/// `DC_HERTZ_DAMPING_NONE`, `DC_HERTZ_DAMPING_CRITICAL_FRACTION`,
/// `DC_HERTZ_DAMPING_TSUJI`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HertzDamping<T> {
    /// No damping.
    None,
    /// A fraction `zeta >= 0` of the critical damping of the local stiffness
    /// `2 E* sqrt(R* delta)`. `zeta` may exceed 1: the local stiffness
    /// changes during the impact, and only the whole impact's restitution
    /// ([`restitution_from_alpha`]) tells how strongly it is damped.
    CriticalFraction(T),
    /// Tsuji's `alpha >= 0`: `c_n = alpha sqrt(m* F_e / delta)`.
    Tsuji(T),
}

impl<T: Real> HertzDamping<T> {
    /// The stable number of the form: 0 none, 1 critical fraction, 2 Tsuji.
    #[must_use]
    pub fn kind(&self) -> u32 {
        match self {
            HertzDamping::None => 0,
            HertzDamping::CriticalFraction(_) => 1,
            HertzDamping::Tsuji(_) => 2,
        }
    }

    /// Tsuji's `alpha` equivalent to this damping (`sqrt(6) zeta` for the
    /// critical fraction, 0 without damping).
    #[must_use]
    pub fn alpha(&self) -> T {
        match *self {
            HertzDamping::None => T::ZERO,
            HertzDamping::CriticalFraction(zeta) => T::c(6.0).sqrt() * zeta,
            HertzDamping::Tsuji(alpha) => alpha,
        }
    }
}

/// A prepared Hertz normal law.
///
/// Layout: `#[repr(C)]` with plain numeric fields only, so that any bit
/// pattern is a valid value (the C ABI stores it inside `dc_model`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Hertz<T> {
    /// Effective Young's modulus `E*` (Pa), > 0.
    pub effective_modulus: T,
    /// Precomputed `(4/3) E*` (Pa): `F_e` is this times `a delta`.
    pub stiffness_factor: T,
    /// The damping parameter as given: `zeta` (critical fraction), `alpha`
    /// (Tsuji), 0 (none).
    pub damping_parameter: T,
    /// Precomputed factor `f` (sqrt(Pa)): `c_n = f sqrt(m* a)`;
    /// `2 zeta sqrt(2 E*)` or `alpha sqrt(4 E* / 3)`.
    pub damping_factor: T,
    /// The damping form, [`HertzDamping::kind`]. Informational: the force
    /// uses `damping_factor` only.
    pub damping_form: u32,
    /// 1: the total normal force is clamped at zero (never attractive);
    /// 0: unclamped. Any other value is treated as 1.
    pub clamp: u32,
}

impl<T: Real> Hertz<T> {
    /// Prepares the law from the effective Young's modulus `E*` (Pa, > 0;
    /// see [`crate::material`]), the damping and the clamp choice.
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `E* <= 0`, a
    /// negative damping parameter, or finite parameters whose precomputed
    /// factors (`(4/3) E*`, the damping factor) overflow `T`. The error
    /// names the parameter: `"effective_modulus"` (also for an overflow of
    /// either factor), `"damping"` (the number inside `damping`).
    pub fn new(
        effective_modulus: T,
        damping: HertzDamping<T>,
        clamp: bool,
    ) -> Result<Self, ParamError> {
        let e = param(positive(effective_modulus), "effective_modulus")?;
        let (parameter, factor) = match damping {
            HertzDamping::None => (T::ZERO, T::ZERO),
            HertzDamping::CriticalFraction(zeta) => {
                let zeta = param(non_negative(zeta), "damping")?;
                (zeta, T::TWO * zeta * (T::TWO * e).sqrt())
            }
            HertzDamping::Tsuji(alpha) => {
                let alpha = param(non_negative(alpha), "damping")?;
                (alpha, alpha * (T::c(4.0 / 3.0) * e).sqrt())
            }
        };
        let stiffness_factor = T::c(4.0 / 3.0) * e;
        if !stiffness_factor.is_finite() || !factor.is_finite() {
            return Err(ParamError::new(Error::OutOfDomain, "effective_modulus"));
        }
        Ok(Self {
            effective_modulus: e,
            stiffness_factor,
            damping_parameter: parameter,
            damping_factor: factor,
            damping_form: damping.kind(),
            clamp: u32::from(clamp),
        })
    }

    /// Elastic force `F_e = (4/3) E* sqrt(R*) delta^(3/2)` (N) at overlap
    /// `delta` (m) and effective radius `R*` (m); zero for `delta <= 0`.
    #[inline(always)]
    #[must_use]
    pub fn elastic_force(&self, overlap: T, effective_radius: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        self.stiffness_factor * (effective_radius * overlap).sqrt() * overlap
    }

    /// Normal force (N, positive repulsive) at overlap `delta` (m), approach
    /// rate `v_n` (m/s, positive approaching), effective radius `R*` (m) and
    /// effective mass `m*` (kg). Zero for `delta <= 0`.
    ///
    /// Domain: finite inputs, `R*, m* > 0`. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn force(&self, overlap: T, approach_rate: T, effective_radius: T, effective_mass: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        let a = (effective_radius * overlap).sqrt();
        let f = self.stiffness_factor * a * overlap
            + self.damping_factor * (effective_mass * a).sqrt() * approach_rate;
        if self.clamp != 0 {
            f.max(T::ZERO)
        } else {
            f
        }
    }

    /// Local (tangent) stiffness `dF_e / d delta = 2 E* sqrt(R* delta)`
    /// (N/m); zero for `delta <= 0`.
    #[inline]
    #[must_use]
    pub fn local_stiffness(&self, overlap: T, effective_radius: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        T::TWO * self.effective_modulus * (effective_radius * overlap).sqrt()
    }

    /// Coefficient of restitution of a head-on impact with this law (exact
    /// closed form for the law as prepared, clamp included; independent of
    /// speed, radius and mass). 1 without damping. See
    /// [`restitution_from_alpha`].
    #[must_use]
    pub fn restitution(&self) -> T {
        // In f64: the f32 quotient could overflow.
        let e = self.effective_modulus.to_f64();
        let alpha = if e > 0.0 {
            self.damping_factor.to_f64() / Real::sqrt(4.0 / 3.0 * e)
        } else {
            0.0
        };
        T::c(rebound_ratio(alpha, self.clamp != 0))
    }

    /// Largest overlap of an undamped head-on impact at relative speed `v`
    /// (m/s): `delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)` (m)
    /// (docs/REFERENCES.md H), with this law's `E*`:
    /// [`crate::calibration::timestep::hertz_max_overlap`], whose domain
    /// (`R*, m*, v > 0`) and errors it shares.
    pub fn max_overlap(
        &self,
        effective_radius: T,
        effective_mass: T,
        speed: T,
    ) -> Result<T, Error> {
        crate::calibration::timestep::hertz_max_overlap(
            self.effective_modulus,
            effective_radius,
            effective_mass,
            speed,
        )
    }

    /// Duration of an undamped head-on impact at relative speed `v` (m/s):
    /// `t_c = 2.9432752 delta_max / v` (s) (docs/REFERENCES.md H), with this law's
    /// `E*`: [`crate::calibration::timestep::hertz_contact_duration`], whose
    /// domain (`R*, m*, v > 0`) and errors it shares.
    pub fn contact_duration(
        &self,
        effective_radius: T,
        effective_mass: T,
        speed: T,
    ) -> Result<T, Error> {
        crate::calibration::timestep::hertz_contact_duration(
            self.effective_modulus,
            effective_radius,
            effective_mass,
            speed,
        )
    }
}

impl<T: Real> NormalLaw<T> for Hertz<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, _state: &mut [T; 2]) -> T {
        self.force(
            c.overlap,
            c.approach_rate,
            c.effective_radius,
            c.effective_mass,
        )
    }
}

/// Smallest restitution the [`HertzDamping`] restitution calibration
/// ([`alpha_from_restitution`], the C damping form
/// `DC_HERTZ_DAMPING_RESTITUTION`) accepts for the unclamped law. Below it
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

/// The smallest restitution [`alpha_from_restitution`] accepts (measured,
/// docs/LAWS.md): 1e-3 with the clamp, 3e-3 without.
#[must_use]
pub const fn restitution_min(clamp: bool) -> f64 {
    if clamp {
        RESTITUTION_MIN_CLAMPED
    } else {
        RESTITUTION_MIN_UNCLAMPED
    }
}

/// `ln e` of the dimensionless impact `X'' = -(X^(3/2) + alpha X^(1/4) X')`
/// (see [`restitution_from_alpha`]), in closed form, in f64 whatever the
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
pub fn restitution_from_alpha<T: Real>(alpha: T, clamp: bool) -> Result<T, Error> {
    let alpha = non_negative(alpha)?;
    Ok(T::c(rebound_ratio(alpha.to_f64(), clamp)))
}

/// Tsuji's `alpha >= 0` that gives the restitution `e` (the inverse of
/// [`restitution_from_alpha`]): unclamped in closed form,
/// `alpha = sqrt(5) L / sqrt(pi^2 + L^2)`, `L = -ln e`; clamped by
/// bisection on the closed form to the precision of f64.
///
/// Domain: `0 < e <= 1`. `Err(OutOfDomain)` / `Err(NonFinite)` outside;
/// `Err(NoSolution)` below the smallest restitution a prepared model
/// delivers within 1e-5, [`restitution_min`]: 3e-3 without the clamp, 1e-3
/// with it. The refused range is
/// one interval, `0 < e < e_min`: acceptance is monotone in `e`.
/// Time: constant (at most about 1100 evaluations of the closed form,
/// microseconds).
pub fn alpha_from_restitution<T: Real>(e: T, clamp: bool) -> Result<T, Error> {
    let e = positive(e)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let target = e.to_f64();
    if target < restitution_min(clamp) {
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

/// Restitution of a head-on impact with the critical fraction `zeta`
/// ([`HertzDamping::CriticalFraction`]): [`restitution_from_alpha`] at
/// `alpha = sqrt(6) zeta`, with `alpha` formed in f64 (so that an f32
/// `zeta` up to `f32::MAX` is served). Domain and result as there.
pub fn restitution_from_damping_fraction<T: Real>(zeta: T, clamp: bool) -> Result<T, Error> {
    let zeta = non_negative(zeta)?;
    Ok(T::c(rebound_ratio(zeta.to_f64() * Real::sqrt(6.0), clamp)))
}

/// The critical fraction `zeta = alpha / sqrt(6)` that gives restitution `e`
/// with [`HertzDamping::CriticalFraction`] (exact, see
/// [`alpha_from_restitution`], whose domain and errors it shares).
pub fn damping_fraction_from_restitution<T: Real>(e: T, clamp: bool) -> Result<T, Error> {
    Ok(alpha_from_restitution(e, clamp)? / T::c(6.0).sqrt())
}

/// Smallest restitution Tsuji's calibration ([`tsuji_alpha_from_restitution`])
/// serves: the lower end of the range Marshall's fit was made for.
const TSUJI_RESTITUTION_MIN: f64 = 0.1;

/// Tsuji's calibration of `alpha` from the restitution `e`, in Marshall's
/// polynomial fit (2009, Eq. 53) times `sqrt(2)` for the effective mass
/// `m*` (Tsuji et al. wrote it with the mass of one of two equal spheres):
/// `alpha = sqrt(2) (1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
/// + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6)`.
///
/// A fit of the unclamped law: for `0.1 <= e <= 1` the restitution it
/// actually gives ([`restitution_from_alpha`], unclamped) is within 0.0011
/// of `e` (0.52 % relative; measured on a grid of 9e4 points against the
/// closed form). Below 0.1 the fit fails (`e = 0.05` gives 0.052,
/// `e = 0.01` gives 0.020), and clamped it gives more rebound (`e = 0.5`
/// gives 0.550): use [`alpha_from_restitution`] for those.
/// Domain: `0 < e <= 1`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise;
/// `Err(NoSolution)` for `e` below 0.1.
pub fn tsuji_alpha_from_restitution<T: Real>(e: T) -> Result<T, Error> {
    let e = positive(e)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md H: E* = 1e8, R* = 1e-3, delta = 1e-5: F = 0.1333333 N.
        let law = Hertz::new(T::c(1e8), HertzDamping::None, false).unwrap();
        let f = law.force(T::c(1e-5), T::ZERO, T::c(1e-3), T::c(1e-3));
        assert!(rel(f.to_f64(), 0.1333333) < tol, "{f:?}");
        assert_eq!(law.elastic_force(T::c(1e-5), T::c(1e-3)), f);
        // m* = 1e-3, v = 1: delta_max = 1.544502e-4 m, t_c = 4.545895e-4 s.
        let dm = law.max_overlap(T::c(1e-3), T::c(1e-3), T::ONE).unwrap();
        assert!(rel(dm.to_f64(), 1.544502e-4) < tol, "{dm:?}");
        let tc = law
            .contact_duration(T::c(1e-3), T::c(1e-3), T::ONE)
            .unwrap();
        assert!(rel(tc.to_f64(), 4.545895e-4) < tol, "{tc:?}");
        // Local stiffness is dF/d delta: compare with a central difference.
        let (d, h) = (1e-5, 1e-8);
        let fd = (law.elastic_force(T::c(d + h), T::c(1e-3)).to_f64()
            - law.elastic_force(T::c(d - h), T::c(1e-3)).to_f64())
            / (2.0 * h);
        let k = law.local_stiffness(T::c(d), T::c(1e-3)).to_f64();
        assert!(rel(k, fd) < 1e4 * tol, "{k} {fd}");
        // No contact, no force.
        assert_eq!(law.force(T::ZERO, T::ONE, T::ONE, T::ONE), T::ZERO);
        assert_eq!(law.force(T::c(-1e-6), T::ONE, T::ONE, T::ONE), T::ZERO);

        // Damping forms: c_n = zeta 2 sqrt(m* 2 E* a) and
        // alpha sqrt(m* F_e / delta).
        let (e_star, r, m, delta, v) = (1e8, 1e-3, 1e-3, 1e-5, 0.3);
        let a = (r * delta).sqrt();
        let crit = Hertz::new(
            T::c(e_star),
            HertzDamping::CriticalFraction(T::c(0.2)),
            false,
        )
        .unwrap();
        let fc = crit.force(T::c(delta), T::c(v), T::c(r), T::c(m)).to_f64();
        let expect = 4.0 / 3.0 * e_star * a * delta + 0.2 * 2.0 * (m * 2.0 * e_star * a).sqrt() * v;
        assert!(rel(fc, expect) < tol, "{fc} {expect}");
        let tsuji = Hertz::new(T::c(e_star), HertzDamping::Tsuji(T::c(0.5)), false).unwrap();
        let ft = tsuji.force(T::c(delta), T::c(v), T::c(r), T::c(m)).to_f64();
        let fe = 4.0 / 3.0 * e_star * a * delta;
        let expect = fe + 0.5 * (m * fe / delta).sqrt() * v;
        assert!(rel(ft, expect) < tol, "{ft} {expect}");
        // zeta and alpha = sqrt(6) zeta give the same law.
        let same = Hertz::new(
            T::c(e_star),
            HertzDamping::Tsuji(T::c(6.0f64.sqrt() * 0.2)),
            false,
        )
        .unwrap();
        let fs = same.force(T::c(delta), T::c(v), T::c(r), T::c(m)).to_f64();
        assert!(rel(fs, fc) < tol);
        // Separating fast: unclamped attracts, clamped is zero.
        let f = crit.force(T::c(1e-9), T::c(-1.0), T::c(r), T::c(m));
        assert!(f < T::ZERO);
        let clamped = Hertz::new(
            T::c(e_star),
            HertzDamping::CriticalFraction(T::c(0.2)),
            true,
        )
        .unwrap();
        assert_eq!(
            clamped.force(T::c(1e-9), T::c(-1.0), T::c(r), T::c(m)),
            T::ZERO
        );
        // Domain.
        assert_eq!(
            Hertz::new(T::ZERO, HertzDamping::None, false),
            Err(ParamError::new(Error::OutOfDomain, "effective_modulus"))
        );
        assert_eq!(
            Hertz::new(T::ONE, HertzDamping::Tsuji(T::c(-0.1)), false),
            Err(ParamError::new(Error::OutOfDomain, "damping"))
        );
        assert_eq!(
            Hertz::new(
                T::ONE,
                HertzDamping::CriticalFraction(T::c(f64::NAN)),
                false
            ),
            Err(ParamError::new(Error::NonFinite, "damping"))
        );
        assert_eq!(
            law.max_overlap(T::ZERO, T::ONE, T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            law.contact_duration(T::ONE, T::ONE, T::ZERO),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-6);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(2e-6);
    }

    #[test]
    fn f32_max_overlap_with_stiff_small_grains() {
        // E* = 1e11 Pa, R* = 1e-6 m, m* = 1e-15 kg: every raw SI
        // intermediate is far from f32's range limits after scaling.
        let law = Hertz::new(1e11f32, HertzDamping::None, false).unwrap();
        let d32 = law.max_overlap(1e-6, 1e-15, 1.0).unwrap() as f64;
        let law64 = Hertz::new(1e11f64, HertzDamping::None, false).unwrap();
        let d64 = law64.max_overlap(1e-6, 1e-15, 1.0).unwrap();
        assert!(rel(d32, d64) < 1e-6, "{d32} {d64}");
    }

    #[test]
    fn undamped_rebound_is_elastic_and_lasts_the_closed_form() {
        // The integrator on its own: alpha = 0 gives e = 1.
        assert!((rebound_ratio(0.0, false) - 1.0).abs() < 1e-9);
        assert!((rebound_ratio(0.0, true) - 1.0).abs() < 1e-9);
        let law = Hertz::new(1e9, HertzDamping::None, false).unwrap();
        assert!((law.restitution() - 1.0).abs() < 1e-9);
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
        assert!(
            rel(
                restitution_from_alpha(1.0, false).unwrap(),
                (-PI / 2.0).exp()
            ) < 1e-14
        );
        assert!(rel(restitution_from_alpha(3.0, true).unwrap(), 5f64.powf(-1.5)) < 1e-14);
        let a5 = 5f64.sqrt();
        assert!(rel(restitution_from_alpha(a5, true).unwrap(), (-2.0f64).exp()) < 1e-14);
        let e9 = restitution_from_alpha(22.045, true).unwrap();
        assert!(rel(e9, 2.506793e-3) < 1e-5, "{e9}");
        // Large alpha: e ~ 5 / (4 alpha^2), where the integrated map gave 0,
        // then 0.034 (zeta = 1.78e4) and 0.62 (3.16e4).
        for zeta in [20.0f64, 1.78e4, 3.16e4, 1e8, 1e100] {
            let alpha = 6f64.sqrt() * zeta;
            let e = restitution_from_damping_fraction(zeta, true).unwrap();
            // Next order: relative 2.5 ln(alpha^2 / 1.25) / alpha^2.
            let a2 = alpha * alpha;
            assert!(
                rel(e, 1.25 / a2) < 2.5 * (1.0 + a2.ln()) / a2 + 1e-13,
                "{zeta}: {e}"
            );
        }
        // Unclamped: 0 from sqrt(5) on (the contact never separates), also
        // above 3e4 where the integrated map returned 1.
        assert_eq!(restitution_from_alpha(a5, false).unwrap(), 0.0);
        for zeta in [0.92f64, 9.0, 3.16e4, 1e300] {
            assert_eq!(restitution_from_damping_fraction(zeta, false).unwrap(), 0.0);
        }
        // f32: zeta up to f32::MAX is served (no overflow to NonFinite).
        assert_eq!(restitution_from_damping_fraction(3e38f32, true), Ok(0.0));
        assert!(restitution_from_damping_fraction(3e15f32, true).unwrap() > 0.0);
        // Non-increasing on a log grid of alpha from 1e-6 to 1e200, and
        // across the branch switches of the clamped form (|x| = 1e-3 around
        // alpha^2 = 5 - 2.5e-3 and 5 + 2.5e-3) ulp by ulp up to rounding
        // (adjacent alphas change e by about 2 ulps there: a few ulps of
        // rounding may reverse such a step).
        for clamp in [false, true] {
            let mut last = 1.0f64;
            for k in 0..=20_600 {
                let alpha = 10f64.powf(-6.0 + 0.01 * k as f64);
                let e = restitution_from_alpha(alpha, clamp).unwrap();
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
                let e = restitution_from_alpha(alpha, true).unwrap();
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
            let alpha = tsuji_alpha_from_restitution(e0).unwrap();
            let e = restitution_from_alpha(alpha, false).unwrap();
            assert!((e - e0).abs() < 2e-3, "e0 {e0} alpha {alpha} e {e}");
        }
        // Clamping makes the rebound more elastic.
        let a = tsuji_alpha_from_restitution(0.5).unwrap();
        assert!(restitution_from_alpha(a, true).unwrap() > 0.52);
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
            let zeta = damping_fraction_from_restitution(e, false).unwrap();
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
                let alpha = alpha_from_restitution(e, clamp).unwrap();
                let back = restitution_from_alpha(alpha, clamp).unwrap();
                assert!((back - e).abs() < 1e-9, "{clamp} {e} {alpha} {back}");
                let zeta = damping_fraction_from_restitution(e as f32, clamp).unwrap();
                assert!(rel(zeta as f64 * 6.0f64.sqrt(), alpha.max(1e-30)) < 1e-5 || e == 1.0);
                let law = Hertz::new(
                    1e9,
                    HertzDamping::CriticalFraction(alpha / 6.0f64.sqrt()),
                    clamp,
                )
                .unwrap();
                assert!((law.restitution() - e).abs() < 1e-8);
            }
        }
        // Monotone: more damping, less rebound.
        let mut last = 1.0;
        for i in 1..20 {
            let e = restitution_from_alpha(0.1 * i as f64, false).unwrap();
            assert!(e < last);
            last = e;
        }
        // Domain.
        assert_eq!(alpha_from_restitution(0.0, false), Err(Error::OutOfDomain));
        assert_eq!(alpha_from_restitution(1.1, true), Err(Error::OutOfDomain));
        assert_eq!(
            alpha_from_restitution(f64::NAN, true),
            Err(Error::NonFinite)
        );
        assert_eq!(alpha_from_restitution(1e-6, false), Err(Error::NoSolution));
        assert_eq!(restitution_from_alpha(-1.0, false), Err(Error::OutOfDomain));
        assert_eq!(tsuji_alpha_from_restitution(0.0), Err(Error::OutOfDomain));
        // Tsuji's polynomial at e = 1 is (nearly) zero damping.
        assert!(tsuji_alpha_from_restitution(1.0).unwrap() < 1e-3);
    }
}
