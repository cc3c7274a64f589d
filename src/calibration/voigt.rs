//! Voigt micro-macro relations for an isotropic assembly of equal spheres
//! (TriaxialVoigt Eqs. 16-25, 33-36).
//!
//! Under Voigt's kinematic hypothesis (every contact follows the uniform
//! macroscopic strain, TriaxialVoigt Eq. 10) an isotropic packing of equal
//! spheres of radius `r`, porosity `e` and coordination number
//! `n_c = 2 N_c / N_p` (Eq. 25), with linear contacts of normal stiffness
//! `k_n` and tangential stiffness `k_t`, has the elastic moduli (Eqs. 17,
//! 22-24)
//!
//! ```text
//! K  = n_c (1 - e) k_n / (6 pi r)
//! G  = n_c (1 - e) (2 k_n + 3 k_t) / (20 pi r)
//! E  = n_c (1 - e) k_n (2 k_n + 3 k_t) / (2 pi r (4 k_n + k_t))
//! nu = (k_n - k_t) / (4 k_n + k_t)
//! ```
//!
//! What the relations assume (TriaxialVoigt sec. 3): sticking contacts (no
//! sliding), force interaction only (no rolling or twisting moments),
//! equal radii (for a polydisperse packing TriaxialVoigt uses the arithmetic mean
//! radius), an isotropic contact distribution. Voigt's hypothesis
//! over-constrains the particles, so `E`, `K` and `G` are upper estimates;
//! TriaxialVoigt's simulations come closer to them the higher the coordination
//! number. Use the inverse ([`stiffness_from_youngs_poisson`],
//! [`stiffness_from_bulk_shear`]) as a starting point of a calibration, not
//! as its result.
//!
//! Since `k_t >= 0`, the attainable Poisson ratio is `-1 < nu <= 1/4`
//! (`nu = 1/4` at `k_t = 0`, `nu -> -1` as `k_t / k_n -> inf`), equivalently
//! `G >= 3 K / 5`. Targets outside give `Err(NoSolution)`.

use crate::error::{finite, non_negative, positive, Error};
use crate::real::Real;

/// An isotropic packing of equal spheres: the micro-structural inputs of
/// the Voigt relations.
///
/// Construct it with `Packing::new` or `Packing::from_counts`
/// (`dc_packing_from_counts` in C), which validate, or fill the fields:
/// every Voigt function checks the packing again and refuses an invalid
/// one with the errors of `Packing::new`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Packing<T> {
    /// Coordination number `n_c = 2 N_c / N_p` (contacts per particle,
    /// TriaxialVoigt Eq. 25), > 0.
    pub coordination_number: T,
    /// Porosity `e` (void volume / total volume), in `[0, 1)`.
    pub porosity: T,
    /// Particle radius `r` (m), > 0 (the mean radius for a polydisperse
    /// packing, as in TriaxialVoigt).
    pub radius: T,
}

impl<T: Real> Packing<T> {
    /// A packing from its coordination number `n_c` (> 0), porosity `e`
    /// (in `[0, 1)`) and particle radius `r` (m, > 0).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` outside the domains.
    pub fn new(coordination_number: T, porosity: T, radius: T) -> Result<Self, Error> {
        let coordination_number = positive(coordination_number)?;
        let porosity = crate::error::in_half_open(porosity, T::ZERO, T::ONE)?;
        let radius = positive(radius)?;
        Ok(Self {
            coordination_number,
            porosity,
            radius,
        })
    }

    /// A packing from counts (TriaxialVoigt Eqs. 20, 21, 25): `N_c` contacts
    /// between `N_p` particles of radius `r` (m) in a volume `V` (m^3).
    /// `n_c = 2 N_c / N_p`, `e = 1 - N_p (4/3) pi r^3 / V`.
    ///
    /// Domain: `N_c >= 1`, `N_p >= 1`, `V > 0`, `r > 0`. `Err(OutOfDomain)`
    /// for zero counts or non-positive `V`, `r`; `Err(NonFinite)` for
    /// NaN/inf; `Err(Inconsistent)` when the particles' volume is `V` or
    /// more (porosity <= 0 is impossible for non-overlapping spheres; a
    /// packing with `e = 0` exactly is also refused here).
    pub fn from_counts(
        contacts: usize,
        particles: usize,
        volume: T,
        radius: T,
    ) -> Result<Self, Error> {
        if contacts == 0 || particles == 0 {
            return Err(Error::OutOfDomain);
        }
        let volume = positive(volume)?;
        let radius = positive(radius)?;
        let n_p = T::from_usize(particles);
        let coordination_number = T::TWO * T::from_usize(contacts) / n_p;
        // Solid fraction N_p V_p / V, written as N_p (4/3) pi (r^3 / V) so
        // that r^3 (1e-15 m^3 for r = 1e-5 m) does not meet V in f32 alone.
        let q = radius / volume.cbrt();
        let solid = n_p * (T::c(4.0 / 3.0) * T::PI) * (q * q * q);
        if !solid.is_finite() || solid >= T::ONE {
            return Err(Error::Inconsistent);
        }
        Self::new(coordination_number, T::ONE - solid, radius)
    }

    /// The common factor `n_c (1 - e) / (pi r)` (1/m) of TriaxialVoigt Eqs.
    /// 22-24.
    #[inline]
    #[must_use]
    pub fn factor(&self) -> T {
        self.coordination_number * (T::ONE - self.porosity) / (T::PI * self.radius)
    }

    fn check(&self) -> Result<Self, Error> {
        Self::new(self.coordination_number, self.porosity, self.radius)
    }
}

/// Contact stiffnesses of the linear law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactStiffness<T> {
    /// Normal stiffness `k_n` (N/m), > 0.
    pub normal: T,
    /// Tangential stiffness `k_t` (N/m), >= 0.
    pub tangential: T,
}

/// Isotropic elastic moduli of the assembly.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ElasticModuli<T> {
    /// Young's modulus `E` (Pa).
    pub youngs_modulus: T,
    /// Poisson ratio `nu` (dimensionless).
    pub poisson_ratio: T,
    /// Bulk modulus `K` (Pa).
    pub bulk_modulus: T,
    /// Shear modulus `G` (Pa).
    pub shear_modulus: T,
}

/// The dimensionless groups of TriaxialVoigt Eqs. 33-36.
///
/// With `a = n_c (1 - e) k_n / (pi r)` (Pa):
/// `youngs = 2 E / a`, `poisson = nu`, `bulk = 6 K / a`, `shear = 2 G / a`.
/// The Voigt relations predict, with `x = k_t / k_n`:
/// `youngs = (2 + 3x) / (4 + x)`, `poisson = (1 - x) / (4 + x)`,
/// `bulk = 1`, `shear = (2 + 3x) / 10`.
///
/// Source: TriaxialVoigt's text gives Eqs. 33-36 in full (their symbols
/// survived); nothing here is reconstructed. TriaxialVoigt introduces them to put
/// assemblies of different coordination number and porosity on one diagram.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DimensionlessGroups<T> {
    /// `2 pi E r / (n_c (1 - e) k_n)` (Eq. 33).
    pub youngs: T,
    /// `nu` (Eq. 34).
    pub poisson: T,
    /// `6 pi K r / (n_c (1 - e) k_n)` (Eq. 35).
    pub bulk: T,
    /// `2 pi G r / (n_c (1 - e) k_n)` (Eq. 36).
    pub shear: T,
}

/// Voigt moduli `E, nu, K, G` (TriaxialVoigt Eqs. 17, 22-24) of a packing with
/// contact stiffnesses `k_n` (N/m, > 0) and `k_t` (N/m, >= 0).
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `k_n <= 0`,
/// `k_t < 0` or an invalid packing (see [`Packing::new`]).
pub fn moduli<T: Real>(
    packing: &Packing<T>,
    normal_stiffness: T,
    tangential_stiffness: T,
) -> Result<ElasticModuli<T>, Error> {
    let p = packing.check()?;
    let kn = positive(normal_stiffness)?;
    let kt = non_negative(tangential_stiffness)?;
    let a = p.factor();
    let two_three = T::TWO * kn + T::c(3.0) * kt;
    let four_one = T::c(4.0) * kn + kt;
    let m = ElasticModuli {
        youngs_modulus: a * kn / (T::TWO * four_one) * two_three,
        poisson_ratio: (kn - kt) / four_one,
        bulk_modulus: a * kn / T::c(6.0),
        shear_modulus: a * two_three / T::c(20.0),
    };
    finite_fields(
        m,
        &[
            m.youngs_modulus,
            m.poisson_ratio,
            m.bulk_modulus,
            m.shear_modulus,
        ],
    )
}

/// `Ok(v)` when every one of `fields` (of `v`) is finite; `Err(OutOfDomain)`
/// when inputs each in their domain made one overflow (or `inf / inf`).
fn finite_fields<S, T: Real>(v: S, fields: &[T]) -> Result<S, Error> {
    if fields.iter().all(|x| x.is_finite()) {
        Ok(v)
    } else {
        Err(Error::OutOfDomain)
    }
}

/// Contact stiffnesses `k_n`, `k_t` whose Voigt moduli are the target
/// Young's modulus `E` (Pa, > 0) and Poisson ratio `nu` (inverse of
/// [`moduli`]).
///
/// With `x = k_t / k_n = (1 - 4 nu) / (1 + nu)` (from Eq. 17),
/// `k_n = 2 pi r E (4 + x) / (n_c (1 - e) (2 + 3x))` (from Eq. 22).
///
/// `Err(NonFinite)` for NaN/inf; `Err(OutOfDomain)` for `E <= 0` or an
/// invalid packing; `Err(NoSolution)` for `nu` outside `(-1, 1/4]`, where no
/// `k_t >= 0` exists (`nu = 1/4` gives `k_t = 0`).
pub fn stiffness_from_youngs_poisson<T: Real>(
    packing: &Packing<T>,
    youngs_modulus: T,
    poisson_ratio: T,
) -> Result<ContactStiffness<T>, Error> {
    let p = packing.check()?;
    let e = positive(youngs_modulus)?;
    let nu = finite(poisson_ratio)?;
    if !(nu > -T::ONE && nu <= T::c(0.25)) {
        return Err(Error::NoSolution);
    }
    let x = (T::ONE - T::c(4.0) * nu) / (T::ONE + nu);
    let kn = T::TWO * e * (T::c(4.0) + x) / (p.factor() * (T::TWO + T::c(3.0) * x));
    let kt = x * kn;
    if !(kn.is_finite() && kt.is_finite() && kn > T::ZERO) {
        // Only at the edge of the range (nu within rounding of -1, or a
        // packing factor that under- or overflows).
        return Err(Error::NoSolution);
    }
    Ok(ContactStiffness {
        normal: kn,
        tangential: kt,
    })
}

/// Contact stiffnesses `k_n`, `k_t` whose Voigt moduli are the target bulk
/// modulus `K` (Pa, > 0) and shear modulus `G` (Pa, > 0).
///
/// `k_n = 6 pi r K / (n_c (1 - e))` (Eq. 23),
/// `k_t = 4 pi r (5 G - 3 K) / (3 n_c (1 - e))` (Eq. 24).
///
/// `Err(NonFinite)` for NaN/inf; `Err(OutOfDomain)` for `K <= 0`, `G <= 0`
/// or an invalid packing; `Err(NoSolution)` for `G < 3 K / 5` (that is
/// `nu > 1/4`), where no `k_t >= 0` exists. Within 8 ulp of `G = 3 K / 5`
/// (moduli computed from `k_t = 0` and rounded) the result is `k_t = 0`.
pub fn stiffness_from_bulk_shear<T: Real>(
    packing: &Packing<T>,
    bulk_modulus: T,
    shear_modulus: T,
) -> Result<ContactStiffness<T>, Error> {
    let p = packing.check()?;
    let k = positive(bulk_modulus)?;
    let g = positive(shear_modulus)?;
    let mut excess = T::c(5.0) * g - T::c(3.0) * k;
    if !excess.is_finite() {
        return Err(Error::NoSolution);
    }
    if excess < T::ZERO {
        // Moduli computed for k_t = 0 round to either side of the limit:
        // within 8 ulp of it, k_t = 0.
        if excess >= -T::c(8.0) * T::EPSILON * T::c(5.0) * g {
            excess = T::ZERO;
        } else {
            return Err(Error::NoSolution);
        }
    }
    let a = p.factor();
    let kn = T::c(6.0) * k / a;
    let kt = T::c(4.0) * excess / (T::c(3.0) * a);
    if !(kn.is_finite() && kt.is_finite() && kn > T::ZERO) {
        return Err(Error::NoSolution);
    }
    Ok(ContactStiffness {
        normal: kn,
        tangential: kt,
    })
}

/// The dimensionless groups of TriaxialVoigt Eqs. 33-36 (left-hand sides) of
/// moduli `E, nu, K, G` (measured in a simulation, or from [`moduli`]) of a
/// packing with normal stiffness `k_n` (N/m, > 0).
///
/// Compare them with [`predicted_groups`] of the same `k_t / k_n`.
/// `Err(NonFinite)` for NaN/inf in any input, `Err(OutOfDomain)` for
/// `k_n <= 0` or an invalid packing. The moduli are not checked for sign
/// (measured values may be anything finite).
pub fn dimensionless_groups<T: Real>(
    packing: &Packing<T>,
    normal_stiffness: T,
    moduli: &ElasticModuli<T>,
) -> Result<DimensionlessGroups<T>, Error> {
    let p = packing.check()?;
    let kn = positive(normal_stiffness)?;
    let e = finite(moduli.youngs_modulus)?;
    let nu = finite(moduli.poisson_ratio)?;
    let k = finite(moduli.bulk_modulus)?;
    let g = finite(moduli.shear_modulus)?;
    let a = p.factor() * kn;
    let d = DimensionlessGroups {
        youngs: T::TWO * e / a,
        poisson: nu,
        bulk: T::c(6.0) * k / a,
        shear: T::TWO * g / a,
    };
    finite_fields(d, &[d.youngs, d.poisson, d.bulk, d.shear])
}

/// The Voigt prediction of the dimensionless groups (right-hand sides of
/// TriaxialVoigt Eqs. 33-36) for a stiffness ratio `x = k_t / k_n` (>= 0):
/// `((2 + 3x) / (4 + x), (1 - x) / (4 + x), 1, (2 + 3x) / 10)`.
///
/// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `x < 0`.
pub fn predicted_groups<T: Real>(stiffness_ratio: T) -> Result<DimensionlessGroups<T>, Error> {
    let x = non_negative(stiffness_ratio)?;
    let four_x = T::c(4.0) + x;
    let two_three = T::TWO + T::c(3.0) * x;
    let d = DimensionlessGroups {
        youngs: two_three / four_x,
        poisson: (T::ONE - x) / four_x,
        bulk: T::ONE,
        shear: two_three / T::c(10.0),
    };
    finite_fields(d, &[d.youngs, d.poisson, d.bulk, d.shear])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overflowing_moduli_are_an_error_not_inf() {
        // Regression (property helpers_never_nan_or_inf): valid inputs far
        // apart in magnitude returned infinite moduli or groups as Ok.
        let p = Packing::new(6.0, 0.4, 1e-300).unwrap();
        assert_eq!(moduli(&p, 1e300, 1e300), Err(Error::OutOfDomain));
        let m = ElasticModuli {
            youngs_modulus: 1e300,
            poisson_ratio: 0.1,
            bulk_modulus: 1.0,
            shear_modulus: 1.0,
        };
        let q = Packing::new(6.0, 0.4, 1.0).unwrap();
        assert_eq!(
            dimensionless_groups(&q, 1e-300, &m),
            Err(Error::OutOfDomain)
        );
        assert_eq!(predicted_groups(f64::MAX), Err(Error::OutOfDomain));
        assert_eq!(predicted_groups(f32::MAX), Err(Error::OutOfDomain));
    }

    fn rel<T: Real>(a: T, b: f64) -> f64 {
        ((a.to_f64() - b) / b).abs()
    }

    fn checks<T: Real>(tol: f64, round_trip: f64) {
        // docs/REFERENCES.md V check values.
        let p = Packing::new(T::c(6.0), T::c(0.4), T::c(1e-3)).unwrap();
        let m = moduli(&p, T::c(1e5), T::c(5e4)).unwrap();
        assert!(rel(m.bulk_modulus, 1.909859e7) < tol, "{m:?}");
        assert!(rel(m.shear_modulus, 2.005352e7) < tol, "{m:?}");
        assert!(rel(m.youngs_modulus, 4.456338e7) < tol, "{m:?}");
        assert!(rel(m.poisson_ratio, 0.1111111) < tol, "{m:?}");
        // Isotropic elasticity ties the four together: E = 9KG / (3K + G),
        // nu = (3K - 2G) / (2 (3K + G)).
        let (k, g) = (m.bulk_modulus.to_f64(), m.shear_modulus.to_f64());
        assert!(rel(m.youngs_modulus, 9.0 * k * g / (3.0 * k + g)) < round_trip);
        assert!(rel(m.poisson_ratio, (3.0 * k - 2.0 * g) / (2.0 * (3.0 * k + g))) < round_trip);

        // Round trips over a spread of packings and ratios, both inverses.
        for &(nc, e, r) in &[(6.0, 0.4, 1e-3), (4.5, 0.45, 2e-5), (11.0, 0.25, 0.05)] {
            let p = Packing::new(T::c(nc), T::c(e), T::c(r)).unwrap();
            for &kn in &[1e2, 1e5, 3e7] {
                for &ratio in &[0.0, 0.04, 0.35, 1.0, 7.5] {
                    let (kn, kt) = (T::c(kn), T::c(kn * ratio));
                    let m = moduli(&p, kn, kt).unwrap();
                    let s = stiffness_from_youngs_poisson(&p, m.youngs_modulus, m.poisson_ratio)
                        .unwrap();
                    assert!(rel(s.normal, kn.to_f64()) < round_trip, "{s:?} {kn:?}");
                    if ratio > 0.0 {
                        assert!(rel(s.tangential, kt.to_f64()) < round_trip, "{s:?} {kt:?}");
                    } else {
                        assert!(s.tangential.abs().to_f64() < round_trip * kn.to_f64());
                    }
                    let s = stiffness_from_bulk_shear(&p, m.bulk_modulus, m.shear_modulus).unwrap();
                    assert!(rel(s.normal, kn.to_f64()) < round_trip);
                    if ratio > 0.0 {
                        assert!(rel(s.tangential, kt.to_f64()) < round_trip, "{s:?} {kt:?}");
                    } else {
                        assert!(s.tangential.abs().to_f64() < round_trip * kn.to_f64());
                    }
                    // Eqs. 33-36: the groups of Voigt moduli are the prediction.
                    let d = dimensionless_groups(&p, kn, &m).unwrap();
                    let q = predicted_groups(kt / kn).unwrap();
                    for (a, b) in [
                        (d.youngs, q.youngs),
                        (d.poisson, q.poisson),
                        (d.bulk, q.bulk),
                        (d.shear, q.shear),
                    ] {
                        assert!((a - b).abs().to_f64() <= round_trip * b.abs().to_f64().max(1.0));
                    }
                }
            }
        }

        // Attainable range of nu: (-1, 1/4].
        let s = stiffness_from_youngs_poisson(&p, T::c(1e7), T::c(0.25)).unwrap();
        assert_eq!(s.tangential, T::ZERO);
        assert!(s.normal > T::ZERO);
        assert!(stiffness_from_youngs_poisson(&p, T::c(1e7), T::c(-0.99)).is_ok());
        for nu in [0.2500001, 0.3, 0.5, -1.0, -1.5] {
            assert_eq!(
                stiffness_from_youngs_poisson(&p, T::c(1e7), T::c(nu)),
                Err(Error::NoSolution),
                "{nu}"
            );
        }
        // G >= 3K/5 is the same limit.
        assert!(stiffness_from_bulk_shear(&p, T::c(1e7), T::c(6e6)).is_ok());
        assert_eq!(
            stiffness_from_bulk_shear(&p, T::c(1e7), T::c(5.9e6)),
            Err(Error::NoSolution)
        );
        // Domains.
        assert_eq!(
            stiffness_from_youngs_poisson(&p, T::ZERO, T::c(0.1)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            stiffness_from_youngs_poisson(&p, T::c(1e7), T::c(f64::NAN)),
            Err(Error::NonFinite)
        );
        assert_eq!(
            stiffness_from_bulk_shear(&p, T::c(-1.0), T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            stiffness_from_bulk_shear(&p, T::ONE, T::c(f64::INFINITY)),
            Err(Error::NonFinite)
        );
        assert_eq!(moduli(&p, T::ZERO, T::ONE), Err(Error::OutOfDomain));
        assert_eq!(moduli(&p, T::ONE, T::c(-1.0)), Err(Error::OutOfDomain));
        assert_eq!(moduli(&p, T::ONE, T::c(f64::NAN)), Err(Error::NonFinite));
        assert_eq!(predicted_groups(T::c(-0.1)), Err(Error::OutOfDomain));
        let bad = Packing {
            coordination_number: T::c(6.0),
            porosity: T::ONE,
            radius: T::c(1e-3),
        };
        assert_eq!(moduli(&bad, T::ONE, T::ONE), Err(Error::OutOfDomain));
        assert_eq!(
            Packing::new(T::ZERO, T::c(0.4), T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Packing::new(T::ONE, T::c(-0.1), T::ONE),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Packing::new(T::ONE, T::c(0.4), T::c(f64::NAN)),
            Err(Error::NonFinite)
        );
    }

    #[test]
    fn check_values_and_round_trips_f64() {
        checks::<f64>(5e-7, 1e-12);
    }

    #[test]
    fn check_values_and_round_trips_f32() {
        // Round trips in f32: 1 - 4 nu cancels for small k_t / k_n (to 0.05 at
        // k_t / k_n = 0.04), which costs a factor of about 20 on 6e-8.
        checks::<f32>(2e-6, 1e-5);
    }

    fn counts<T: Real>(tol: f64) {
        // 1000 spheres of r = 1 mm in a box with solid fraction 0.6, 3000
        // contacts: n_c = 6, e = 0.4.
        let r = 1e-3;
        let v = 1000.0 * 4.0 / 3.0 * core::f64::consts::PI * r * r * r / 0.6;
        let p = Packing::from_counts(3000, 1000, T::c(v), T::c(r)).unwrap();
        assert!(rel(p.coordination_number, 6.0) < tol);
        assert!(rel(p.porosity, 0.4) < 10.0 * tol, "{p:?}");
        assert_eq!(p.radius, T::c(r));
        // TriaxialVoigt Eqs. 16, 18, 19 in N_c, V form agree with Eqs. 22-24.
        let m = moduli(&p, T::c(1e5), T::c(5e4)).unwrap();
        let (kn, kt) = (1e5, 5e4);
        let c = 4.0 * 3000.0 * r * r / (3.0 * v);
        assert!(
            rel(
                m.youngs_modulus,
                c * kn * (2.0 * kn + 3.0 * kt) / (4.0 * kn + kt)
            ) < tol
        );
        assert!(rel(m.bulk_modulus, c / 3.0 * kn) < tol);
        assert!(rel(m.shear_modulus, c * (2.0 * kn + 3.0 * kt) / 10.0) < tol);
        assert_eq!(
            Packing::from_counts(3000, 1000, T::c(v * 0.5), T::c(r)),
            Err(Error::Inconsistent)
        );
        assert_eq!(
            Packing::from_counts(0, 1000, T::c(v), T::c(r)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Packing::from_counts(10, 0, T::c(v), T::c(r)),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Packing::from_counts(10, 10, T::ZERO, T::c(r)),
            Err(Error::OutOfDomain)
        );
    }

    #[test]
    fn packing_from_counts_f64() {
        counts::<f64>(1e-12);
    }

    #[test]
    fn packing_from_counts_f32() {
        counts::<f32>(2e-6);
    }
}
