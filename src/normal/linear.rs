//! Linear spring-dashpot normal force (TriaxialVoigt Eqs. 1-7; Persson2013 Eqs. 3-4).
//!
//! `F_n = k_n delta + c_n v_n`, `c_n = zeta 2 sqrt(m* k_n)`, for
//! `delta > 0`; zero otherwise. `zeta` is the fraction of critical damping.
//!
//! **Design choice** (docs/REFERENCES.md L): near the end of a collision the dashpot
//! can make the total force attractive. [`LinearSpringDashpot::clamp`]
//! chooses between keeping that (unclamped: the closed-form restitution and
//! duration of `calibration::restitution::linear` and
//! `calibration::timestep::linear_contact_duration` hold exactly) and clamping the total force
//! at zero (no attraction between dry grains; restitution then somewhat
//! higher than the closed form, and the contact ends when the force reaches
//! zero, before the overlap does).

use crate::contact::{NormalLaw, NormalResponse};
use crate::error::{in_half_open, non_negative, param, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// Critical damping coefficient `c_cr = 2 sqrt(m* k)` (N s/m) of a
/// spring `k` (N/m) between bodies of effective mass `m*` (kg)
/// (TriaxialVoigt Eq. 5; Persson2013 Eq. 4).
///
/// Domain: `k, m* >= 0` (not checked; NaN for negative input).
#[inline(always)]
#[must_use]
pub fn critical_damping<T: Real>(stiffness: T, effective_mass: T) -> T {
    T::TWO * (stiffness * effective_mass).sqrt()
}

/// A prepared linear spring-dashpot normal law.
///
/// Layout: `#[repr(C)]` with plain numeric fields only, so that any bit
/// pattern is a valid value (the C ABI stores it inside `dc_model`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearSpringDashpot<T> {
    /// Normal stiffness `k_n` (N/m), >= 0.
    pub stiffness: T,
    /// Fraction of critical damping `zeta`, in [0, 1).
    pub damping_fraction: T,
    /// Precomputed `2 zeta sqrt(k_n)` (N s / (m sqrt(kg))): `c_n` is this
    /// times `sqrt(m*)`.
    pub damping_factor: T,
    /// 1: the total normal force is clamped at zero (never attractive);
    /// 0: unclamped. Any other value is treated as 1.
    pub clamp: u32,
}

impl<T: Real> LinearSpringDashpot<T> {
    /// Prepares the law from the normal stiffness `k_n` (N/m, >= 0), the
    /// damping fraction `zeta` (in [0, 1)) and the clamp choice.
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a negative
    /// stiffness or `zeta` outside [0, 1); the error names the parameter
    /// (`"stiffness"`, `"damping_fraction"`).
    pub fn new(stiffness: T, damping_fraction: T, clamp: bool) -> Result<Self, ParamError> {
        let k = param(non_negative(stiffness), "stiffness")?;
        let zeta = param(
            in_half_open(damping_fraction, T::ZERO, T::ONE),
            "damping_fraction",
        )?;
        Ok(Self {
            stiffness: k,
            damping_fraction: zeta,
            damping_factor: T::TWO * zeta * k.sqrt(),
            clamp: u32::from(clamp),
        })
    }

    /// Damping coefficient `c_n = zeta 2 sqrt(m* k_n)` (N s/m) for effective
    /// mass `m*` (kg).
    #[inline(always)]
    #[must_use]
    pub fn damping_coefficient(&self, effective_mass: T) -> T {
        self.damping_factor * effective_mass.sqrt()
    }

    /// Normal force (N, positive repulsive) at overlap `delta` (m), approach
    /// rate `v_n` (m/s, positive when approaching) and effective mass `m*`
    /// (kg). Zero for `delta <= 0`.
    ///
    /// Domain: finite inputs, `m* > 0`. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn force(&self, overlap: T, approach_rate: T, effective_mass: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        let f = self.stiffness * overlap + self.damping_coefficient(effective_mass) * approach_rate;
        if self.clamp != 0 {
            f.max(T::ZERO)
        } else {
            f
        }
    }

    /// The critical damping `2 sqrt(m* k_n)` (N s/m) of this spring.
    #[inline]
    #[must_use]
    pub fn critical_damping(&self, effective_mass: T) -> T {
        critical_damping(self.stiffness, effective_mass)
    }
}

impl<T: Real> NormalLaw<T> for LinearSpringDashpot<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, _state: &mut [T; 2]) -> NormalResponse<T> {
        let force = self.force(c.overlap, c.approach_rate, c.effective_mass);
        if c.overlap <= T::ZERO {
            return NormalResponse::ZERO;
        }
        NormalResponse {
            force,
            damping: self.damping_coefficient(c.effective_mass),
            // The geometric radius of the overlap, sqrt(R* delta), as
            // LAMMPS's granular models define it for `hooke`.
            contact_radius: (c.effective_radius * c.overlap).sqrt(),
            stiffness: self.stiffness,
            // Energy of a linear spring: k_n delta^2 / 2.
            elastic_energy: T::HALF * self.stiffness * c.overlap * c.overlap,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    fn checks<T: Real>(tol: f64) {
        let law = LinearSpringDashpot::new(T::c(1e4), T::c(0.1), false).unwrap();
        let m = T::c(1e-3);
        // c_n = 0.1 * 2 sqrt(1e-3 * 1e4) = 0.2 sqrt(10)
        let c = law.damping_coefficient(m).to_f64();
        assert!((c - 0.2 * 10.0f64.sqrt()).abs() < tol * c);
        // c_cr = 2 sqrt(1e-3 * 1e4) = 2 sqrt(10), and zeta of it is c_n.
        let cr = critical_damping(T::c(1e4), m).to_f64();
        assert!((cr - 2.0 * 10.0f64.sqrt()).abs() < tol * cr);
        assert_eq!(law.critical_damping(m), critical_damping(T::c(1e4), m));
        let f = law.force(T::c(1e-5), T::c(0.01), m).to_f64();
        let expect = 1e4 * 1e-5 + 0.2 * 10.0f64.sqrt() * 0.01;
        assert!((f - expect).abs() < tol * expect);
        // No contact, no force.
        assert_eq!(law.force(T::ZERO, T::c(1.0), m), T::ZERO);
        assert_eq!(law.force(T::c(-1e-6), T::c(1.0), m), T::ZERO);
        // Separating fast: unclamped is attractive, clamped is zero.
        let fu = law.force(T::c(1e-7), T::c(-1.0), m);
        assert!(fu < T::ZERO);
        let clamped = LinearSpringDashpot::new(T::c(1e4), T::c(0.1), true).unwrap();
        assert_eq!(clamped.force(T::c(1e-7), T::c(-1.0), m), T::ZERO);
        assert_eq!(
            LinearSpringDashpot::new(T::c(-1.0), T::ZERO, false),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        assert_eq!(
            LinearSpringDashpot::new(T::ONE, T::ONE, false),
            Err(ParamError::new(Error::OutOfDomain, "damping_fraction"))
        );
        assert_eq!(
            LinearSpringDashpot::new(T::ONE, T::c(f64::NAN), false),
            Err(ParamError::new(Error::NonFinite, "damping_fraction"))
        );
    }

    #[test]
    fn force_f64() {
        checks::<f64>(1e-14);
    }

    #[test]
    fn force_f32() {
        checks::<f32>(1e-6);
    }
}
