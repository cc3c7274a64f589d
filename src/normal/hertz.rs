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
//! restitution of the family (found by integrating the dimensionless
//! equation of motion once, when the law is prepared) is
//! [`restitution_from_alpha`], with inverses [`alpha_from_restitution`] and
//! [`damping_fraction_from_restitution`].
//!
//! **Design choice** (as for the linear law, docs/REFERENCES.md L): near the end of a
//! damped impact the dashpot makes the total force attractive;
//! [`Hertz::clamp`] chooses between keeping that and clamping the total at
//! zero. The restitution maps take the same choice as an argument; Tsuji's
//! polynomial was fitted to the unclamped law.

use crate::contact::NormalLaw;
use crate::error::{non_negative, positive, Error};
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
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `E* <= 0` or a
    /// negative damping parameter.
    pub fn new(effective_modulus: T, damping: HertzDamping<T>, clamp: bool) -> Result<Self, Error> {
        let e = positive(effective_modulus)?;
        let (parameter, factor) = match damping {
            HertzDamping::None => (T::ZERO, T::ZERO),
            HertzDamping::CriticalFraction(zeta) => {
                let zeta = non_negative(zeta)?;
                (zeta, T::TWO * zeta * (T::TWO * e).sqrt())
            }
            HertzDamping::Tsuji(alpha) => {
                let alpha = non_negative(alpha)?;
                (alpha, alpha * (T::c(4.0 / 3.0) * e).sqrt())
            }
        };
        Ok(Self {
            effective_modulus: e,
            stiffness_factor: T::c(4.0 / 3.0) * e,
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
    /// for the law as prepared, clamp included; independent of speed, radius
    /// and mass). 1 without damping. See [`restitution_from_alpha`].
    #[must_use]
    pub fn restitution(&self) -> T {
        let alpha = if self.effective_modulus > T::ZERO {
            self.damping_factor / (T::c(4.0 / 3.0) * self.effective_modulus).sqrt()
        } else {
            T::ZERO
        };
        T::c(rebound_ratio(alpha.to_f64(), self.clamp != 0))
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

/// Step of the dimensionless integration (in units of
/// `sqrt(m* / k) delta_s^(-1/4)`, about 1/6400 of an undamped impact).
const REBOUND_STEP: f64 = 5e-4;
/// Longest dimensionless time integrated; an impact not over by then (an
/// unclamped, heavily damped contact that never separates) has restitution 0.
const REBOUND_MAX_TIME: f64 = 40.0;

/// The rebound speed ratio of the dimensionless impact
/// `X'' = -(X^(3/2) + alpha X^(1/4) X')` (clamped at zero force on request),
/// `X(0) = 0`, `X'(0) = 1`, by classical Runge-Kutta with a fixed step; the
/// crossing of `X = 0` is interpolated linearly. In [0, 1]. Computed in f64
/// whatever the law's precision (it runs once, when a law is prepared).
fn rebound_ratio(alpha: f64, clamp: bool) -> f64 {
    let accel = |x: f64, v: f64| -> f64 {
        if x <= 0.0 {
            return 0.0;
        }
        let r = Real::sqrt(x);
        let f = x * r + alpha * Real::sqrt(r) * v;
        if clamp && f < 0.0 {
            0.0
        } else {
            -f
        }
    };
    let h = REBOUND_STEP;
    let (mut x, mut v) = (0.0f64, 1.0f64);
    let steps = (REBOUND_MAX_TIME / h) as usize;
    for _ in 0..steps {
        let (k1x, k1v) = (v, accel(x, v));
        let (k2x, k2v) = (
            v + 0.5 * h * k1v,
            accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v),
        );
        let (k3x, k3v) = (
            v + 0.5 * h * k2v,
            accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v),
        );
        let (k4x, k4v) = (v + h * k3v, accel(x + h * k3x, v + h * k3v));
        let xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if xn <= 0.0 {
            let s = x / (x - xn);
            let out = -(v + s * (vn - v));
            return Real::min(Real::max(out, 0.0), 1.0);
        }
        x = xn;
        v = vn;
    }
    0.0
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
/// clamp) only. It is integrated numerically (fixed-step Runge-Kutta,
/// relative error below 1e-5). Unclamped, a large `alpha` (about 2.1 and
/// more) holds the bodies together: restitution 0.
///
/// Domain: `alpha >= 0`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
/// Result in [0, 1]; exactly 1 for `alpha = 0` up to the integration error.
pub fn restitution_from_alpha<T: Real>(alpha: T, clamp: bool) -> Result<T, Error> {
    let alpha = non_negative(alpha)?;
    Ok(T::c(rebound_ratio(alpha.to_f64(), clamp)))
}

/// Tsuji's `alpha >= 0` that gives the restitution `e` (the inverse of
/// [`restitution_from_alpha`], found by bracketing and the Illinois
/// variant of regula falsi on the integrated restitution).
///
/// Domain: `0 < e <= 1`. `Err(OutOfDomain)` / `Err(NonFinite)` outside;
/// `Err(NoSolution)` if no `alpha <= 1024` gives a restitution as small as
/// `e` (unclamped: below about 1e-3, where the contact stops separating).
pub fn alpha_from_restitution<T: Real>(e: T, clamp: bool) -> Result<T, Error> {
    let e = positive(e)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let target = e.to_f64();
    if target >= 1.0 {
        return Ok(T::ZERO);
    }
    let g = |alpha: f64| rebound_ratio(alpha, clamp) - target;
    let (mut lo, mut g_lo) = (0.0f64, 1.0 - target);
    let mut hi = 1.0f64;
    let mut g_hi = g(hi);
    while g_hi > 0.0 {
        lo = hi;
        g_lo = g_hi;
        hi *= 2.0;
        if hi > 1024.0 {
            return Err(Error::NoSolution);
        }
        g_hi = g(hi);
    }
    // Illinois: regula falsi that halves the weight of a stale end.
    let mut side = 0i8;
    let mut mid = 0.5 * (lo + hi);
    for _ in 0..200 {
        mid = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        let g_mid = g(mid);
        if Real::abs(g_mid) < 1e-13 || (hi - lo) <= 1e-13 * hi {
            break;
        }
        if g_mid > 0.0 {
            lo = mid;
            g_lo = g_mid;
            if side == 1 {
                g_hi *= 0.5;
            }
            side = 1;
        } else {
            hi = mid;
            g_hi = g_mid;
            if side == -1 {
                g_lo *= 0.5;
            }
            side = -1;
        }
    }
    // Unclamped, the restitution drops to 0 where contacts stop separating
    // within the integrated time: a target below that jump has no solution.
    if Real::abs(g(mid)) > 1e-9 {
        return Err(Error::NoSolution);
    }
    Ok(T::c(mid))
}

/// The critical fraction `zeta = alpha / sqrt(6)` that gives restitution `e`
/// with [`HertzDamping::CriticalFraction`] (exact, see
/// [`alpha_from_restitution`], whose domain and errors it shares).
pub fn damping_fraction_from_restitution<T: Real>(e: T, clamp: bool) -> Result<T, Error> {
    Ok(alpha_from_restitution(e, clamp)? / T::c(6.0).sqrt())
}

/// Tsuji's calibration of `alpha` from the restitution `e`, in Marshall's
/// polynomial fit (2009, Eq. 53) times `sqrt(2)` for the effective mass
/// `m*` (Tsuji et al. wrote it with the mass of one of two equal spheres):
/// `alpha = sqrt(2) (1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3
/// + 27.467 e^4 - 18.022 e^5 + 4.8218 e^6)`.
///
/// A fit of the unclamped law: for `0.1 <= e <= 1` the restitution it
/// actually gives ([`restitution_from_alpha`], unclamped) is within 0.002
/// of `e`; below 0.1 the fit degrades (`e -> 0` gives a finite alpha).
/// Domain: `0 < e <= 1`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
pub fn tsuji_alpha_from_restitution<T: Real>(e: T) -> Result<T, Error> {
    let e = positive(e)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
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
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Hertz::new(T::ONE, HertzDamping::Tsuji(T::c(-0.1)), false),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Hertz::new(
                T::ONE,
                HertzDamping::CriticalFraction(T::c(f64::NAN)),
                false
            ),
            Err(Error::NonFinite)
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
