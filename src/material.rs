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

use crate::error::{finite, positive, positive_result, Error};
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

/// The effective radius `R* = R_i R_j / (R_i + R_j)` (m) of two spheres of
/// radii `R_i`, `R_j` (m, > 0; docs/REFERENCES.md Notation and H). A flat wall is the limit `R_j -> infinity`:
/// `R* = R_i`, no call needed. Computed as `lo / (1 + lo / hi)` so that no
/// intermediate overflows.
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a radius `<= 0` or
/// a result that underflows to zero.
pub fn effective_radius<T: Real>(r_i: T, r_j: T) -> Result<T, Error> {
    harmonic_half(positive(r_i)?, positive(r_j)?)
}

/// The effective mass `m* = m_i m_j / (m_i + m_j)` (kg) of two bodies of
/// masses `m_i`, `m_j` (kg, > 0), the reduced mass of the two-body problem
/// (docs/REFERENCES.md Notation). A fixed wall is the limit
/// `m_j -> infinity`: `m* = m_i`, no call needed.
///
/// Errors as [`effective_radius`].
pub fn effective_mass<T: Real>(m_i: T, m_j: T) -> Result<T, Error> {
    harmonic_half(positive(m_i)?, positive(m_j)?)
}

/// `a b / (a + b)` for positive finite `a`, `b`, without overflow.
fn harmonic_half<T: Real>(a: T, b: T) -> Result<T, Error> {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    positive_result(lo / (T::ONE + lo / hi))
}

/// `E*` of two materials given by their constants (Pa; Poisson ratios in
/// (-1, 0.5]): [`effective_youngs_modulus`] after [`ElasticMaterial::new`]
/// has checked each. `Err(OutOfDomain)` also when the result overflows.
pub fn effective_youngs_modulus_of<T: Real>(e_i: T, nu_i: T, e_j: T, nu_j: T) -> Result<T, Error> {
    let (i, j) = (
        ElasticMaterial::new(e_i, nu_i)?,
        ElasticMaterial::new(e_j, nu_j)?,
    );
    positive_result(effective_youngs_modulus(&i, &j))
}

/// `G*` of two materials given by their constants: [`effective_shear_modulus`]
/// after [`ElasticMaterial::new`] has checked each. Errors as
/// [`effective_youngs_modulus_of`].
pub fn effective_shear_modulus_of<T: Real>(e_i: T, nu_i: T, e_j: T, nu_j: T) -> Result<T, Error> {
    let (i, j) = (
        ElasticMaterial::new(e_i, nu_i)?,
        ElasticMaterial::new(e_j, nu_j)?,
    );
    positive_result(effective_shear_modulus(&i, &j))
}

/// `E* = E_i / (1 - nu_i^2)` of a body against a rigid wall, from its
/// constants ([`effective_youngs_modulus_rigid`]). Errors as
/// [`effective_youngs_modulus_of`].
pub fn effective_youngs_modulus_rigid_of<T: Real>(e_i: T, nu_i: T) -> Result<T, Error> {
    positive_result(effective_youngs_modulus_rigid(&ElasticMaterial::new(
        e_i, nu_i,
    )?))
}

/// `G* = G_i / (2 - nu_i)` of a body against a rigid wall, from its
/// constants ([`effective_shear_modulus_rigid`]). Errors as
/// [`effective_youngs_modulus_of`].
pub fn effective_shear_modulus_rigid_of<T: Real>(e_i: T, nu_i: T) -> Result<T, Error> {
    positive_result(effective_shear_modulus_rigid(&ElasticMaterial::new(
        e_i, nu_i,
    )?))
}

/// The Hertz force coefficient `K = (4/3) E* sqrt(R*)` (N/m^1.5) of
/// `F = K delta^(3/2)` (Hertz1882; Persson2013 Eq. 5; docs/REFERENCES.md H; LAMMPS
/// `hertz/material` writes it as `k_n a` with `k_n = (4/3) E*`).
/// `E*` (Pa) and `R*` (m) > 0.
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a value `<= 0` or
/// a result that overflows or underflows to zero.
pub fn hertz_force_coefficient<T: Real>(
    effective_modulus: T,
    effective_radius: T,
) -> Result<T, Error> {
    let e = positive(effective_modulus)?;
    let r = positive(effective_radius)?;
    positive_result(T::c(4.0 / 3.0) * e * r.sqrt())
}

/// The local normal stiffness of a Hertz contact at overlap `delta`,
/// `k_n = dF/d(delta) = 2 E* a` with the contact radius `a = sqrt(R* delta)`
/// (N/m;
/// the derivative of Persson2013 Eq. 5; docs/REFERENCES.md H). `E*` (Pa), `R*` (m), `delta` (m) > 0.
///
/// Errors as [`hertz_force_coefficient`].
pub fn hertz_normal_stiffness<T: Real>(
    effective_modulus: T,
    effective_radius: T,
    overlap: T,
) -> Result<T, Error> {
    let e = positive(effective_modulus)?;
    let a = contact_radius(effective_radius, overlap)?;
    positive_result(T::TWO * e * a)
}

/// The Mindlin tangential stiffness at overlap `delta`, `k_t = 8 G* a` with
/// `a = sqrt(R* delta)` (N/m; MindlinDeresiewicz1953 in the form of
/// DiRenzoDiMaio2004; Persson2013 Eq. 8; docs/REFERENCES.md M; the
/// stiffness of [`crate::tangential::mindlin`]). `G*` (Pa), `R*` (m),
/// `delta` (m) > 0.
///
/// Errors as [`hertz_force_coefficient`].
pub fn mindlin_tangential_stiffness<T: Real>(
    effective_shear_modulus: T,
    effective_radius: T,
    overlap: T,
) -> Result<T, Error> {
    let g = positive(effective_shear_modulus)?;
    let a = contact_radius(effective_radius, overlap)?;
    positive_result(T::c(8.0) * g * a)
}

/// `a = sqrt(R*) sqrt(delta)` (m), each factor checked `> 0`.
fn contact_radius<T: Real>(effective_radius: T, overlap: T) -> Result<T, Error> {
    let r = positive(effective_radius)?;
    let d = positive(overlap)?;
    positive_result(r.sqrt() * d.sqrt())
}

/// The `normal_stiffness` parameter `k_n` (N/m) of the elastic-plastic
/// spring-dashpot rolling law that gives the rolling stiffness `k_r`
/// (N m / rad) at the effective radius `R*`: the inverse of
/// `k_r = 2.25 k_n mu_r'^2 R*^2` (Ai2011 model type C; docs/REFERENCES.md RF;
/// [`crate::rolling::epsd`]), `k_n = k_r / (2.25 (mu_r' R*)^2)`.
/// `k_r` > 0, the dimensionless rolling friction `mu_r'` (= `mu_r / R*`)
/// > 0 (at 0 the law has no stiffness to match), `R*` (m) > 0.
///
/// Errors as [`hertz_force_coefficient`].
pub fn epsd_normal_stiffness<T: Real>(
    rolling_stiffness: T,
    rolling_friction: T,
    effective_radius: T,
) -> Result<T, Error> {
    let kr = positive(rolling_stiffness)?;
    let mu = positive(rolling_friction)?;
    let r = positive(effective_radius)?;
    let lever = mu * r;
    positive_result(kr / (T::c(2.25) * lever) / lever)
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

    fn helpers<T: Real>(tol: f64) {
        let rel = |a: T, b: f64| ((a.to_f64() - b) / b).abs();
        // docs/REFERENCES.md M: E = 1e9, nu = 0.3 for both bodies.
        let (e, nu) = (T::c(1e9), T::c(0.3));
        assert!(
            rel(
                effective_youngs_modulus_of(e, nu, e, nu).unwrap(),
                5.494505e8
            ) < tol
        );
        assert!(
            rel(
                effective_shear_modulus_of(e, nu, e, nu).unwrap(),
                1.1312217e8
            ) < tol
        );
        assert!(
            rel(
                effective_youngs_modulus_rigid_of(e, nu).unwrap(),
                2.0 * 5.494505e8
            ) < tol
        );
        assert!(
            rel(
                effective_shear_modulus_rigid_of(e, nu).unwrap(),
                2.0 * 1.1312217e8
            ) < tol
        );
        // R*, m*: equal bodies halve; unequal ones by the formula; symmetric.
        assert!(rel(effective_radius(T::c(1e-3), T::c(1e-3)).unwrap(), 5e-4) < tol);
        let r = effective_radius(T::c(1e-3), T::c(3e-3)).unwrap();
        assert!(rel(r, 3e-6 / 4e-3) < tol);
        assert_eq!(r, effective_radius(T::c(3e-3), T::c(1e-3)).unwrap());
        assert!(rel(effective_mass(T::c(2.0), T::c(6.0)).unwrap(), 1.5) < tol);
        // No overflow for huge values.
        let big = T::c(1e30);
        assert!(rel(effective_radius(big, big).unwrap(), 5e29) < tol);
        // docs/REFERENCES.md H and M: E* = 1e8, R* = 1e-3, delta = 1e-5:
        // F = K delta^1.5 = 0.1333333 N (0.4 / 3 exactly); k_n = 2 E* a = 1.5 F / delta.
        let k = hertz_force_coefficient(T::c(1e8), T::c(1e-3)).unwrap();
        assert!(rel(k * T::c(1e-5).powf(T::c(1.5)), 0.4 / 3.0) < tol);
        let kn = hertz_normal_stiffness(T::c(1e8), T::c(1e-3), T::c(1e-5)).unwrap();
        assert!(rel(kn, 1.5 * (0.4 / 3.0) / 1e-5) < tol);
        let kt = mindlin_tangential_stiffness(T::c(1.1312217e8), T::c(1e-3), T::c(1e-5)).unwrap();
        assert!(rel(kt, 9.049774e4) < tol);
        // EPSD: the inverse of k_r = 2.25 k_n mu'^2 R*^2 (REFERENCES.md RF:
        // k_n = 1e5, mu' = 0.1, R* = 1e-3 give k_r = 2.25e-3).
        let kn = epsd_normal_stiffness(T::c(2.25e-3), T::c(0.1), T::c(1e-3)).unwrap();
        assert!(rel(kn, 1e5) < tol);
        // Domains: each argument refused, NaN as NonFinite.
        assert_eq!(effective_radius(T::ZERO, T::ONE), Err(Error::OutOfDomain));
        assert_eq!(
            effective_mass(T::ONE, T::c(f64::NAN)),
            Err(Error::NonFinite)
        );
        assert_eq!(
            effective_youngs_modulus_of(e, T::c(0.6), e, nu),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            effective_shear_modulus_of(e, nu, T::c(-1.0), nu),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            hertz_normal_stiffness(e, T::ONE, T::ZERO),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            mindlin_tangential_stiffness(e, T::c(f64::INFINITY), T::ONE),
            Err(Error::NonFinite)
        );
        assert_eq!(
            epsd_normal_stiffness(T::ONE, T::ZERO, T::ONE),
            Err(Error::OutOfDomain)
        );
        // Overflow of a result of valid inputs: OutOfDomain, never inf.
        let huge = if T::c(1e39).is_finite() {
            T::c(1e300)
        } else {
            T::c(3e38)
        };
        assert_eq!(hertz_force_coefficient(huge, huge), Err(Error::OutOfDomain));
        assert_eq!(
            epsd_normal_stiffness(huge, T::c(1e-30), T::c(1e-30)),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn helpers_f64() {
        helpers::<f64>(1e-7);
    }

    #[test]
    fn helpers_f32() {
        helpers::<f32>(1e-6);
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
