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
//!   `calibration::restitution::hertz_tsuji_alpha`.
//!
//! Both damped forms have `c_n` proportional to `delta^(1/4)`, so the
//! coefficient of restitution of a head-on impact does not depend on the
//! impact speed, and the two forms are the same family: the critical
//! fraction `zeta` equals Tsuji's `alpha = sqrt(6) zeta`. They differ in the
//! parameter the user gives and in how it is calibrated. The exact
//! restitution of the family (a closed form of the dimensionless equation
//! of motion) and its inverses are calibration, in
//! `calibration::restitution` (`hertz_from_alpha`, `hertz_alpha`,
//! `hertz`, `hertz_damping_fraction`); the law's impact figures
//! ([`Hertz::restitution`], [`Hertz::max_overlap`],
//! [`Hertz::contact_duration`]) are defined there and in
//! `calibration::timestep`, next to the solvers they call, so that this
//! module depends on the math modules only.
//!
//! **Design choice** (as for the linear law, docs/REFERENCES.md L): near the end of a
//! damped impact the dashpot makes the total force attractive;
//! [`Hertz::clamp`] chooses between keeping that and clamping the total at
//! zero. The restitution maps take the same choice as an argument; Tsuji's
//! polynomial was fitted to the unclamped law.

use crate::contact::{NormalLaw, NormalResponse};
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
    /// ([`Hertz::restitution`]) tells how strongly it is damped.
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
}

impl<T: Real> NormalLaw<T> for Hertz<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, _state: &mut [T; 2]) -> NormalResponse<T> {
        if c.overlap <= T::ZERO {
            return NormalResponse::ZERO;
        }
        // The arithmetic of `Hertz::force`, in the same order (the force is
        // bit-identical), with its intermediate values reported.
        let a = (c.effective_radius * c.overlap).sqrt();
        let elastic = self.stiffness_factor * a * c.overlap;
        let damping = self.damping_factor * (c.effective_mass * a).sqrt();
        let f = elastic + damping * c.approach_rate;
        NormalResponse {
            force: if self.clamp != 0 { f.max(T::ZERO) } else { f },
            damping,
            contact_radius: a,
            stiffness: T::TWO * self.effective_modulus * a,
            // (8/15) E* sqrt(R*) delta^(5/2) = (2/5) F_e delta: the integral
            // of F_e over the overlap (Johnson 1985, Contact Mechanics,
            // ch. 4, the Hertz force-approach relation integrated).
            elastic_energy: T::c(0.4) * elastic * c.overlap,
        }
    }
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
}
