//! The normal dashpot models of LAMMPS's `pair_style granular`, shared by the
//! linear ([`super::linear`]) and Hertz ([`super::hertz`]) laws.
//!
//! Every model gives the normal dashpot coefficient `eta_n` (kg/s) of one
//! contact; the dashpot force is `eta_n v_n` (N, `v_n` the approach rate,
//! positive approaching), added to the elastic force. With `m*` the effective
//! mass (kg), `a = sqrt(R* delta)` the contact radius (m) and
//! `k_e = F_e / delta` the secant stiffness of the elastic force (N/m: `k_n`
//! for the linear law, `(4/3) E* a` for Hertz), the models of the LAMMPS
//! manual (`pair_style granular`, "damping" keyword; LAMMPS 29 Sep 2021
//! `pair_granular.cpp` and 22 Jul 2025 `gran_sub_mod_damping.cpp`) are:
//!
//! | LAMMPS keyword | `eta_n` | parameter (units) |
//! |---|---|---|
//! | `velocity` | `c` | `c` (kg/s) |
//! | `mass_velocity` | `c m*` | `c` (1/s) |
//! | `viscoelastic` | `c m* a` | `c` (1/(m s)) |
//! | `tsuji` | `alpha(e) sqrt(m* k_e)` | `e`, [`lammps_tsuji_alpha`] |
//! | `coeff_restitution` | `beta(e) sqrt(m* k_e)` | `e`, [`lammps_restitution_factor`] |
//!
//! The kernel's own forms (a fraction of the critical damping, Tsuji's
//! `alpha` as given) stay in the laws. Every model has `eta_n >= 0` for any
//! contact, so the dashpot only dissipates: its power `-eta_n v_n^2` is never
//! positive, whatever the size of the coefficient (over-damped settings
//! included).

use crate::error::{non_negative, positive, Error};
use crate::real::Real;

/// How a law turns its damping factor `f` into `eta_n` (kg/s) at a contact:
/// the stable numbers stored in the law's `damping_form` field.
///
/// 0 none, 1 critical fraction and 2 Tsuji (`f sqrt(m*)` for the linear law,
/// `f sqrt(m* a)` for Hertz: the kernel's forms), 3 `velocity` (`f`), 4
/// `mass_velocity` (`f m*`), 5 `viscoelastic` (`f m* a`).
pub mod form {
    /// No dashpot.
    pub const NONE: u32 = 0;
    /// A fraction of the critical damping.
    pub const CRITICAL_FRACTION: u32 = 1;
    /// Tsuji's form `alpha sqrt(m* F_e / delta)`.
    pub const TSUJI: u32 = 2;
    /// LAMMPS `velocity`: an absolute coefficient (kg/s).
    pub const VELOCITY: u32 = 3;
    /// LAMMPS `mass_velocity`: a rate (1/s) times the effective mass.
    pub const MASS_VELOCITY: u32 = 4;
    /// LAMMPS `viscoelastic`: a coefficient (1/(m s)) times the effective
    /// mass and the contact radius.
    pub const VISCOELASTIC: u32 = 5;
}

/// The dashpot coefficient of the LAMMPS forms (3, 4, 5 of [`form`]) for
/// factor `f`, effective mass `m` (kg) and contact radius `a` (m); `None`
/// for the kernel's forms (0, 1, 2), which each law computes itself.
#[inline(always)]
pub(crate) fn lammps_coefficient<T: Real>(kind: u32, f: T, m: T, a: impl Fn() -> T) -> Option<T> {
    match kind {
        form::VELOCITY => Some(f),
        form::MASS_VELOCITY => Some(f * m),
        form::VISCOELASTIC => Some(f * m * a()),
        _ => None,
    }
}

/// LAMMPS's `tsuji` coefficient `alpha(e)` from the restitution `e`: the
/// polynomial fit of Tsuji, Tanaka & Ishida's (1992) calibration given by
/// Marshall (2009, J. Comput. Phys. 228, 1541, Eq. 53),
/// `alpha = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4
/// - 18.022 e^5 + 4.8218 e^6`, used by LAMMPS (2021 and 2025) with the
/// effective mass: `eta_n = alpha sqrt(m* k_e)`.
///
/// Marshall wrote the fit for the mass of one particle: written for the
/// effective mass (the kernel's `calibration::restitution::hertz_tsuji_alpha`)
/// it is `sqrt(2)` times this one, so LAMMPS's `tsuji` damps less than Tsuji's
/// calibration and rebounds with more than `e` (0.5 gives 0.616 for Hertz).
///
/// Domain: `0 <= e <= 1` (`Err(OutOfDomain)` / `Err(NonFinite)` otherwise);
/// the polynomial is positive there (0.0003 at `e = 1`).
pub fn lammps_tsuji_alpha<T: Real>(restitution: T) -> Result<T, Error> {
    let e = non_negative(restitution)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    const C: [f64; 7] = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218];
    let mut p = T::ZERO;
    for &c in C.iter().rev() {
        p = p * e + T::c(c);
    }
    Ok(p)
}

/// LAMMPS's `coeff_restitution` factor `beta(e)` (LAMMPS 22 Jul 2025,
/// `gran_sub_mod_damping.cpp`): `eta_n = beta sqrt(m* k_e)` with
/// `beta = -2 ln e / sqrt(pi^2 + ln^2 e)` for the linear law (`hooke`) and
/// `beta = -sqrt(5) ln e / sqrt(pi^2 + ln^2 e)` for the Hertz laws (LAMMPS
/// writes `sqrt(3/2) 2 sqrt(5/6)`).
///
/// Both are exact for the unclamped laws: for the linear law (`hertz =
/// false`) `beta = 2 zeta`, the critical damping of the spring-dashpot with
/// restitution `e`; for Hertz `beta` is the Tsuji `alpha` of the closed form
/// of Antypov & Elliott (2011, EPL 94, 50004), the kernel's
/// `calibration::restitution::hertz_alpha` unclamped. With the clamp
/// (`limit_damping`) the impact rebounds with more than `e`.
///
/// Domain: `0 < e <= 1` (`Err(OutOfDomain)` / `Err(NonFinite)` otherwise).
pub fn lammps_restitution_factor<T: Real>(restitution: T, hertz: bool) -> Result<T, Error> {
    let e = positive(restitution)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let l = e.ln();
    let scale = if hertz { T::c(5.0).sqrt() } else { T::TWO };
    Ok((-scale * l / (T::PI * T::PI + l * l).sqrt()).max(T::ZERO))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lammps_tsuji_polynomial() {
        // Hand-evaluated: e = 0.5: 1.2728 - 2.13915 + 2.77175 - 2.7935
        // + 1.7166875 - 0.5631875 + 0.075340625 = 0.340740625.
        let a = lammps_tsuji_alpha(0.5f64).unwrap();
        assert!((a - 0.340_740_625).abs() < 1e-12, "{a}");
        assert!((lammps_tsuji_alpha(0.0f64).unwrap() - 1.2728).abs() < 1e-15);
        assert!((lammps_tsuji_alpha(1.0f64).unwrap() - 0.0003).abs() < 1e-12);
        // sqrt(2) below the kernel's effective-mass calibration.
        let kernel = crate::calibration::restitution::hertz_tsuji_alpha(0.5f64).unwrap();
        assert!((kernel / a - 2f64.sqrt()).abs() < 1e-12);
        // Positive on the whole domain.
        for k in 0..=1000 {
            assert!(lammps_tsuji_alpha(f64::from(k) / 1000.0).unwrap() > 0.0);
        }
        assert_eq!(lammps_tsuji_alpha(1.01f64), Err(Error::OutOfDomain));
        assert_eq!(lammps_tsuji_alpha(-0.1f64), Err(Error::OutOfDomain));
        assert_eq!(lammps_tsuji_alpha(f64::NAN), Err(Error::NonFinite));
    }

    #[test]
    fn lammps_restitution_factors() {
        // e = 0.5: ln e = -0.6931472, sqrt(pi^2 + ln^2) = 3.2171.
        let l = 0.5f64.ln();
        let d = (core::f64::consts::PI.powi(2) + l * l).sqrt();
        let hooke = lammps_restitution_factor(0.5f64, false).unwrap();
        assert!((hooke - (-2.0 * l / d)).abs() < 1e-15);
        assert!((hooke - 0.430_907_5).abs() < 1e-6, "{hooke}");
        let hertz = lammps_restitution_factor(0.5f64, true).unwrap();
        assert!((hertz / hooke - 5f64.sqrt() / 2.0).abs() < 1e-15);
        // The linear law's exact critical fraction is beta / 2.
        let zeta = crate::calibration::restitution::linear_damping_fraction(0.5f64).unwrap();
        assert!((hooke / 2.0 - zeta).abs() < 1e-12);
        assert_eq!(lammps_restitution_factor(1.0f64, true).unwrap(), 0.0);
        assert_eq!(
            lammps_restitution_factor(0.0f64, false),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            lammps_restitution_factor(1.5f64, false),
            Err(Error::OutOfDomain)
        );
    }
}
