//! Linear reversible adhesion with a cut-off separation (Persson2013
//! sec. 3.2.1, "granular Bond number"; docs/REFERENCES.md CO).
//!
//! **Reconstructed**: Persson2013 gives only the ingredients (a cohesive
//! stiffness, a cut-off distance, the Bond number `Bo = F_c,max / (m g)`).
//! docs/REFERENCES.md CO rebuilds the law as: an attraction of constant magnitude `f_0`
//! while the surfaces touch (`delta > 0`), falling linearly with the
//! surface separation `s = -delta` as `f_0 - k_c s` up to the cut-off
//! `s_c = f_0 / k_c`, zero beyond:
//!
//! ```text
//! F_adh = f_0                 delta > 0
//!         f_0 - k_c (-delta)  -s_c < delta <= 0
//!         0                   delta <= -s_c
//! ```
//!
//! The force is continuous at contact (`f_0` on both sides) and at the
//! cut-off (zero on both sides), and reversible: approach and separation
//! follow the same curve, no energy is dissipated. `f_0` is given directly
//! or as `Bo m g` ([`LinearAdhesion::from_bond_number`]); the cut-off may be
//! given instead of `k_c` ([`LinearAdhesion::with_cutoff`]).

use crate::contact::AdhesionLaw;
use crate::error::{non_negative, param, positive, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// A prepared linear adhesion law.
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearAdhesion<T> {
    /// Attraction in contact `f_0` (N), >= 0.
    pub max_force: T,
    /// Cohesive stiffness `k_c` (N/m), > 0.
    pub stiffness: T,
    /// Precomputed cut-off separation `s_c = f_0 / k_c` (m): the range.
    pub cutoff: T,
}

impl<T: Real> LinearAdhesion<T> {
    /// Prepares the law from `f_0` (N, >= 0) and `k_c` (N/m, > 0).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain, and for finite inputs whose cut-off `f_0 / k_c` overflows
    /// (a tiny `k_c`: the law would reach infinitely far). The error names
    /// the parameter: `"max_force"`, `"stiffness"` (also for the overflow).
    pub fn new(max_force: T, stiffness: T) -> Result<Self, ParamError> {
        let f0 = param(non_negative(max_force), "max_force")?;
        let k = param(positive(stiffness), "stiffness")?;
        let cutoff = f0 / k;
        if !cutoff.is_finite() {
            return Err(ParamError::new(Error::OutOfDomain, "stiffness"));
        }
        Ok(Self {
            max_force: f0,
            stiffness: k,
            cutoff,
        })
    }

    /// Prepares the law from `f_0` (N, > 0) and the cut-off separation
    /// `s_c` (m, > 0): `k_c = f_0 / s_c`. Errors as [`LinearAdhesion::new`],
    /// named `"max_force"` or `"cutoff"` (also for a slope that overflows or
    /// underflows to zero).
    pub fn with_cutoff(max_force: T, cutoff: T) -> Result<Self, ParamError> {
        let f0 = param(positive(max_force), "max_force")?;
        let s = param(positive(cutoff), "cutoff")?;
        // A slope that overflows (or underflows to 0) is out of domain.
        let slope = param(crate::error::positive_result(f0 / s), "cutoff")?;
        let law = Self::new(f0, slope).map_err(|e| ParamError::new(e.error, "cutoff"))?;
        Ok(Self { cutoff: s, ..law })
    }

    /// The attraction in contact `f_0 = Bo m g` (N) from the granular Bond
    /// number `Bo` (>= 0), the mass `m` (kg, > 0) of the particle it refers
    /// to and the gravitational acceleration `g` (m/s^2, > 0); the Bond
    /// number `Bo = F_c,max / (m g)` of Persson2013 sec. 3.2.1
    /// (docs/REFERENCES.md CO). For unequal particles the caller chooses the reference mass (the law's
    /// `f_0` is the same for every pair).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` out of domain or
    /// for a product that overflows; named `"bond_number"` (also for the
    /// overflow), `"mass"`, `"gravity"`.
    pub fn bond_force(bond_number: T, mass: T, gravity: T) -> Result<T, ParamError> {
        let bo = param(non_negative(bond_number), "bond_number")?;
        let m = param(positive(mass), "mass")?;
        let g = param(positive(gravity), "gravity")?;
        let f0 = bo * m * g;
        if !f0.is_finite() {
            return Err(ParamError::new(Error::OutOfDomain, "bond_number"));
        }
        Ok(f0)
    }

    /// Prepares the law from the granular Bond number (see
    /// [`LinearAdhesion::bond_force`]) and `k_c` (N/m, > 0). Errors as
    /// [`LinearAdhesion::bond_force`] and [`LinearAdhesion::new`].
    pub fn from_bond_number(
        bond_number: T,
        mass: T,
        gravity: T,
        stiffness: T,
    ) -> Result<Self, ParamError> {
        Self::new(Self::bond_force(bond_number, mass, gravity)?, stiffness)
    }

    /// Attraction magnitude (N, >= 0) at overlap `delta` (m; negative is a
    /// gap): see the module docs. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn force(&self, overlap: T) -> T {
        if overlap > T::ZERO {
            self.max_force
        } else {
            (self.max_force + self.stiffness * overlap).max(T::ZERO)
        }
    }
}

impl<T: Real> LinearAdhesion<T> {
    /// The potential energy (J, <= 0) of the attraction at overlap `delta`
    /// (m), zero at and beyond the cut-off: `U = -int F_adh ds` from the
    /// present separation to the cut-off, so that `F_adh = -dU/d delta`
    /// (the law of the module docs integrated):
    /// `U = -(f_0 - k_c s)^2 / (2 k_c) = -F_adh (s_c + delta) / 2` in the
    /// gap (`s = -delta`), `U = -f_0 (s_c / 2 + delta)` in contact. Never
    /// panics.
    #[inline(always)]
    #[must_use]
    pub fn energy(&self, overlap: T) -> T {
        if overlap > T::ZERO {
            -(self.max_force * (T::HALF * self.cutoff + overlap))
        } else {
            let f = self.force(overlap);
            -(T::HALF * f * (self.cutoff + overlap).max(T::ZERO))
        }
    }
}

impl<T: Real> AdhesionLaw<T> for LinearAdhesion<T> {
    #[inline(always)]
    fn range(&self) -> T {
        self.cutoff
    }
    #[inline(always)]
    fn adhesion_force(&self, c: &Contact<T>) -> T {
        self.force(c.overlap)
    }
    #[inline(always)]
    fn energy(&self, c: &Contact<T>) -> T {
        self.energy(c.overlap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        let rel = |a: T, b: f64| ((a.to_f64() - b) / b).abs();
        // docs/REFERENCES.md CO: Bo = 10, m = 1e-6 kg, g = 9.81, k_c = 1 N/m:
        // f_0 = 9.81e-5 N, s_c = 9.81e-5 m, force at s_c/2 = 4.905e-5 N.
        let law =
            LinearAdhesion::from_bond_number(T::c(10.0), T::c(1e-6), T::c(9.81), T::ONE).unwrap();
        assert!(rel(law.max_force, 9.81e-5) < tol);
        assert!(rel(law.range(), 9.81e-5) < tol);
        assert!(rel(law.force(-law.range() * T::HALF), 4.905e-5) < tol);
        // Continuous at contact and at the cut-off; zero beyond.
        assert_eq!(law.force(T::ZERO), law.max_force);
        assert_eq!(law.force(T::c(1e-6)), law.max_force);
        assert!(law.force(-law.range()).to_f64() <= tol * 9.81e-5);
        assert_eq!(law.force(-law.range() * T::TWO), T::ZERO);
        // The cut-off form is the same law.
        let same = LinearAdhesion::with_cutoff(T::c(9.81e-5), T::c(9.81e-5)).unwrap();
        assert!(rel(same.stiffness, 1.0) < tol);
        assert_eq!(same.range(), T::c(9.81e-5));
        // Domain.
        assert_eq!(
            LinearAdhesion::new(T::ONE, T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        assert_eq!(
            LinearAdhesion::new(T::c(-1.0), T::ONE),
            Err(ParamError::new(Error::OutOfDomain, "max_force"))
        );
        assert_eq!(
            LinearAdhesion::from_bond_number(T::ONE, T::ZERO, T::ONE, T::ONE),
            Err(ParamError::new(Error::OutOfDomain, "mass"))
        );
        assert_eq!(
            LinearAdhesion::with_cutoff(T::ONE, T::c(f64::NAN)),
            Err(ParamError::new(Error::NonFinite, "cutoff"))
        );
        // Finite inputs whose cut-off, slope or f_0 overflows: out of
        // domain, not NonFinite (they are finite).
        assert_eq!(
            LinearAdhesion::new(T::MAX, T::c(1e-3)),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        let tiny = T::c(f64::from_bits(1)).max(T::MIN_POSITIVE * T::EPSILON);
        assert_eq!(
            LinearAdhesion::new(T::ONE, tiny),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        assert_eq!(
            LinearAdhesion::with_cutoff(T::MAX, tiny),
            Err(ParamError::new(Error::OutOfDomain, "cutoff"))
        );
        assert_eq!(
            LinearAdhesion::from_bond_number(T::MAX, T::MAX, T::ONE, T::ONE),
            Err(ParamError::new(Error::OutOfDomain, "bond_number"))
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-12);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(1e-6);
    }
}
