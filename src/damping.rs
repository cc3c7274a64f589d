//! Critical damping and the restitution <-> damping-fraction maps of the
//! linear spring-dashpot (TriaxialVoigt Eqs. 5-7; Persson2013 Eqs. 3-4).
//!
//! For two rigid bodies of effective mass `m*` joined by a spring `k` and a
//! dashpot `c = zeta c_cr`, `c_cr = 2 sqrt(m* k)`, the free oscillation is
//! underdamped for `0 <= zeta < 1`; a half-period of contact gives the
//! coefficient of restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))`. The
//! maps hold for the unclamped law (the total normal force may become
//! attractive near the end of the contact).

use crate::error::{in_half_open, positive, positive_result, Error};
use crate::real::Real;

/// Critical damping coefficient `c_cr = 2 sqrt(m* k)` (N s/m) of a
/// spring `k` (N/m) between bodies of effective mass `m*` (kg).
///
/// Domain: `k, m* >= 0` (not checked; NaN for negative input).
#[inline(always)]
#[must_use]
pub fn critical_damping<T: Real>(stiffness: T, effective_mass: T) -> T {
    T::TWO * (stiffness * effective_mass).sqrt()
}

/// Coefficient of restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the
/// unclamped linear spring-dashpot with damping fraction `zeta`.
///
/// Domain: `0 <= zeta < 1` (`Err(OutOfDomain)` outside, `Err(NonFinite)` for
/// NaN/inf). Result in `[0, 1]`; 1 at `zeta = 0`; it underflows to 0 for
/// `zeta` above about 0.99999 in f64 and 0.9995 in f32 (restitution below
/// 1e-308 resp. 1e-45).
pub fn restitution_from_damping_fraction<T: Real>(zeta: T) -> Result<T, Error> {
    let zeta = in_half_open(zeta, T::ZERO, T::ONE)?;
    Ok((-T::PI * zeta / (T::ONE - zeta * zeta).sqrt()).exp())
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` giving restitution
/// `e` with the unclamped linear spring-dashpot (inverse of
/// [`restitution_from_damping_fraction`]).
///
/// Domain: `0 < e <= 1` (`Err(OutOfDomain)` outside, `Err(NonFinite)` for
/// NaN/inf). Result in `[0, 1)`; 0 at `e = 1`.
pub fn damping_fraction_from_restitution<T: Real>(e: T) -> Result<T, Error> {
    let e = positive(e)?;
    if e > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let l = e.ln();
    Ok(-l / (T::PI * T::PI + l * l).sqrt())
}

/// Contact duration `t_c = pi / (omega0 sqrt(1 - zeta^2))`,
/// `omega0 = sqrt(k / m*)` (s), of the unclamped linear spring-dashpot.
///
/// Domain: `k > 0` (N/m), `m* > 0` (kg), `0 <= zeta < 1`; errors as above,
/// and `Err(OutOfDomain)` when `k / m*` is so large or small that the
/// duration is not a finite positive number.
pub fn linear_contact_duration<T: Real>(
    stiffness: T,
    effective_mass: T,
    zeta: T,
) -> Result<T, Error> {
    let k = positive(stiffness)?;
    let m = positive(effective_mass)?;
    let zeta = in_half_open(zeta, T::ZERO, T::ONE)?;
    let omega0 = (k / m).sqrt();
    positive_result(T::PI / (omega0 * (T::ONE - zeta * zeta).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        let rel = |a: T, b: f64| ((a.to_f64() - b) / b).abs();
        // docs/REFERENCES.md L check values.
        let z = damping_fraction_from_restitution(T::c(0.5)).unwrap();
        assert!(rel(z, 0.2154538) < tol, "{z:?}");
        let e = restitution_from_damping_fraction(T::c(0.1)).unwrap();
        assert!(rel(e, 0.7292476) < tol, "{e:?}");
        let t = linear_contact_duration(T::c(1e4), T::c(1e-3), T::c(0.1)).unwrap();
        assert!(rel(t, 9.98464e-4) < tol, "{t:?}");
        assert!(
            rel(
                critical_damping(T::c(1e4), T::c(1e-3)),
                2.0 * 10.0f64.sqrt()
            ) < tol
        );
        // Limits.
        assert_eq!(restitution_from_damping_fraction(T::ZERO).unwrap(), T::ONE);
        assert_eq!(damping_fraction_from_restitution(T::ONE).unwrap(), T::ZERO);
        // Round trip.
        for &zeta in &[0.01, 0.05, 0.2, 0.5, 0.9] {
            let e = restitution_from_damping_fraction(T::c(zeta)).unwrap();
            let back = damping_fraction_from_restitution(e).unwrap();
            assert!(rel(back, zeta) < 10.0 * tol);
        }
        // Domain.
        assert_eq!(
            restitution_from_damping_fraction(T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            restitution_from_damping_fraction(T::c(-0.1)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            restitution_from_damping_fraction(T::c(f64::NAN)),
            Err(Error::NonFinite)
        );
        assert_eq!(
            damping_fraction_from_restitution(T::ZERO),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            damping_fraction_from_restitution(T::c(1.01)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            linear_contact_duration(T::c(-1.0), T::ONE, T::ZERO),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(5e-7);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(2e-6);
    }
}
