//! Time-step estimates (seed 001 sec. 3.2).
//!
//! Each returns a characteristic time; the host multiplies it by a safety
//! fraction of its choosing (seed 001 and common practice: 0.1 to 0.2 of the
//! Rayleigh or Cundall-Strack step).

use crate::error::{positive, Error};
use crate::real::Real;

/// Cundall-Strack critical step `dt_crit = 2 sqrt(m / k)` (s) of an undamped
/// linear spring `k` (N/m) on a mass `m` (kg) integrated with central
/// differences (velocity Verlet is stable for `dt < dt_crit`).
///
/// Assumes: a linear spring, no damping, one contact per particle. Apply a
/// safety fraction for several contacts and damping.
/// Domain: `m, k > 0`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
pub fn cundall_strack<T: Real>(mass: T, stiffness: T) -> Result<T, Error> {
    let m = positive(mass)?;
    let k = positive(stiffness)?;
    Ok(T::TWO * (m / k).sqrt())
}

/// Tsuji et al.'s step `T / 10` with `T = 2 pi sqrt(m / k)` (s), the
/// undamped oscillation period of a mass `m` (kg) on a spring `k` (N/m).
///
/// Assumes: a linear spring; ten steps resolve one period.
/// Domain: `m, k > 0`; `Err(OutOfDomain)` / `Err(NonFinite)` otherwise.
pub fn tsuji<T: Real>(mass: T, stiffness: T) -> Result<T, Error> {
    let m = positive(mass)?;
    let k = positive(stiffness)?;
    Ok(T::TWO * T::PI * (m / k).sqrt() / T::c(10.0))
}

/// Rayleigh step `dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)` (s),
/// the time a Rayleigh surface wave takes to cross a particle of radius `R`
/// (m), density `rho` (kg/m^3), Young's modulus `E` (Pa) and Poisson ratio
/// `nu`, with `G = E / (2 (1 + nu))`.
///
/// Assumes: elastic (Hertzian) contacts; the smallest particle sets the step.
/// Domain: `R, rho, E > 0`, `-1 < nu <= 0.5`; `Err(OutOfDomain)` /
/// `Err(NonFinite)` otherwise.
pub fn rayleigh<T: Real>(
    radius: T,
    density: T,
    youngs_modulus: T,
    poisson_ratio: T,
) -> Result<T, Error> {
    let r = positive(radius)?;
    let rho = positive(density)?;
    let e = positive(youngs_modulus)?;
    let nu = crate::error::finite(poisson_ratio)?;
    if !(nu > -T::ONE && nu <= T::HALF) {
        return Err(Error::OutOfDomain);
    }
    let g = e / (T::TWO * (T::ONE + nu));
    Ok(T::PI * r * (rho / g).sqrt() / (T::c(0.1631) * nu + T::c(0.8766)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        let rel = |a: T, b: f64| ((a.to_f64() - b) / b).abs();
        // MODEL.md TS check values.
        let cs = cundall_strack(T::c(1e-3), T::c(1e4)).unwrap();
        assert!(rel(cs, 6.324555e-4) < tol, "{cs:?}");
        let ts = tsuji(T::c(1e-3), T::c(1e4)).unwrap();
        assert!(rel(ts, 2.0 * core::f64::consts::PI * 3.162278e-4 / 10.0) < tol);
        let r = rayleigh(T::c(1e-3), T::c(2500.0), T::c(1e9), T::c(0.3)).unwrap();
        assert!(rel(r, 8.653983e-6) < tol, "{r:?}");
        assert_eq!(cundall_strack(T::ZERO, T::ONE), Err(Error::OutOfDomain));
        assert_eq!(tsuji(T::ONE, T::c(f64::INFINITY)), Err(Error::NonFinite));
        assert_eq!(
            rayleigh(T::ONE, T::ONE, T::ONE, T::c(0.6)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            rayleigh(T::ONE, T::ONE, T::ONE, T::c(-1.0)),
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
}
