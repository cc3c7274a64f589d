//! Elastic constants of the contacting bodies and the effective moduli of a
//! pair (docs/REFERENCES.md Notation; Persson2013 Eqs. 5 and 8).
//!
//! - shear modulus `G = E / (2 (1 + nu))`;
//! - effective Young's modulus
//!   `E* = 1 / ((1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j)`;
//! - effective shear modulus
//!   `G* = 1 / ((2 - nu_i) / G_i + (2 - nu_j) / G_j)`.
//!
//! A wall is a body like any other: pass the wall's material as `j`. A
//! rigid wall is the limit `E_j -> infinity`, for which
//! [`effective_youngs_modulus_rigid`] and [`effective_shear_modulus_rigid`]
//! give `E* = E_i / (1 - nu_i^2)` and `G* = G_i / (2 - nu_i)`.

use crate::error::{finite, positive, Error};
use crate::real::Real;

/// An isotropic linear-elastic material, validated.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ElasticMaterial<T> {
    /// Young's modulus `E` (Pa), > 0.
    pub youngs_modulus: T,
    /// Poisson ratio `nu`, in (-1, 0.5].
    pub poisson_ratio: T,
}

impl<T: Real> ElasticMaterial<T> {
    /// A material with Young's modulus `E` (Pa, > 0) and Poisson ratio `nu`
    /// (in (-1, 0.5], the range of a stable isotropic solid).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain.
    pub fn new(youngs_modulus: T, poisson_ratio: T) -> Result<Self, Error> {
        let e = positive(youngs_modulus)?;
        let nu = finite(poisson_ratio)?;
        if !(nu > -T::ONE && nu <= T::HALF) {
            return Err(Error::OutOfDomain);
        }
        Ok(Self {
            youngs_modulus: e,
            poisson_ratio: nu,
        })
    }

    /// Shear modulus `G = E / (2 (1 + nu))` (Pa).
    #[inline]
    #[must_use]
    pub fn shear_modulus(&self) -> T {
        self.youngs_modulus / (T::TWO * (T::ONE + self.poisson_ratio))
    }

    /// The plane-strain compliance `(1 - nu^2) / E` (1/Pa).
    #[inline]
    fn normal_compliance(&self) -> T {
        (T::ONE - self.poisson_ratio * self.poisson_ratio) / self.youngs_modulus
    }

    /// The tangential compliance `(2 - nu) / G` (1/Pa).
    #[inline]
    fn tangential_compliance(&self) -> T {
        (T::TWO - self.poisson_ratio) / self.shear_modulus()
    }
}

/// Effective Young's modulus `E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)`
/// (Pa) of two materials (docs/REFERENCES.md Notation). Finite and positive for
/// validated materials.
#[inline]
#[must_use]
pub fn effective_youngs_modulus<T: Real>(i: &ElasticMaterial<T>, j: &ElasticMaterial<T>) -> T {
    T::ONE / (i.normal_compliance() + j.normal_compliance())
}

/// Effective shear modulus `G* = 1 / ((2 - nu_i)/G_i + (2 - nu_j)/G_j)` (Pa)
/// of two materials (docs/REFERENCES.md Notation), the modulus of the
/// Mindlin-Deresiewicz stiffness `k_t = 8 G* sqrt(R* delta)`.
#[inline]
#[must_use]
pub fn effective_shear_modulus<T: Real>(i: &ElasticMaterial<T>, j: &ElasticMaterial<T>) -> T {
    T::ONE / (i.tangential_compliance() + j.tangential_compliance())
}

/// `E* = E_i / (1 - nu_i^2)` (Pa): a body against a rigid wall (the limit
/// `E_j -> infinity` of [`effective_youngs_modulus`]).
#[inline]
#[must_use]
pub fn effective_youngs_modulus_rigid<T: Real>(i: &ElasticMaterial<T>) -> T {
    T::ONE / i.normal_compliance()
}

/// `G* = G_i / (2 - nu_i)` (Pa): a body against a rigid wall (the limit
/// `G_j -> infinity` of [`effective_shear_modulus`]).
#[inline]
#[must_use]
pub fn effective_shear_modulus_rigid<T: Real>(i: &ElasticMaterial<T>) -> T {
    T::ONE / i.tangential_compliance()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        let rel = |a: T, b: f64| ((a.to_f64() - b) / b).abs();
        // docs/REFERENCES.md M: E = 1e9, nu = 0.3 for both bodies.
        let m = ElasticMaterial::new(T::c(1e9), T::c(0.3)).unwrap();
        assert!(rel(m.shear_modulus(), 1e9 / 2.6) < tol);
        assert!(rel(effective_shear_modulus(&m, &m), 1.1312217e8) < tol);
        assert!(rel(effective_youngs_modulus(&m, &m), 5.494505e8) < tol);
        // A rigid wall doubles both effective moduli of identical bodies.
        assert!(rel(effective_youngs_modulus_rigid(&m), 2.0 * 5.494505e8) < tol);
        assert!(rel(effective_shear_modulus_rigid(&m), 2.0 * 1.1312217e8) < tol);
        // A very stiff partner tends to the rigid limit.
        let stiff = ElasticMaterial::new(T::c(1e30), T::c(0.3)).unwrap();
        let e = effective_youngs_modulus(&m, &stiff).to_f64();
        assert!(rel(effective_youngs_modulus_rigid(&m), e) < tol);
        // Unequal materials: symmetric in i and j.
        let soft = ElasticMaterial::new(T::c(5e7), T::c(0.45)).unwrap();
        assert_eq!(
            effective_youngs_modulus(&m, &soft),
            effective_youngs_modulus(&soft, &m)
        );
        let expect = 1.0 / ((1.0 - 0.09) / 1e9 + (1.0 - 0.2025) / 5e7);
        assert!(rel(effective_youngs_modulus(&m, &soft), expect) < tol);
        // Domain.
        assert_eq!(
            ElasticMaterial::new(T::ZERO, T::c(0.3)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            ElasticMaterial::new(T::ONE, T::c(0.51)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            ElasticMaterial::new(T::ONE, T::c(-1.0)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            ElasticMaterial::new(T::c(f64::NAN), T::ZERO),
            Err(Error::NonFinite)
        );
        assert!(ElasticMaterial::new(T::ONE, T::HALF).is_ok());
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-7);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(1e-6);
    }
}
