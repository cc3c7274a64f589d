//! Incremental linear tangential spring with Coulomb friction by radial
//! return (TriaxialVoigt Eqs. 8-9; docs/REFERENCES.md C).
//!
//! The history is the spring's elastic tangential displacement `xi` (m),
//! kept by the host per contact. Each step:
//! 1. rotate `xi` into the current tangent plane, keeping its length;
//! 2. `xi <- xi + v_t dt`;
//! 3. trial force on `i`: `F_t = -k_t xi - c_t v_t`, with
//!    `c_t = zeta_t 2 sqrt(m* k_t)` (optional tangential damping);
//! 4. if `|F_t| > mu |F_n|`: scale `F_t` to length `mu |F_n|` and set
//!    `xi = -(F_t + c_t v_t) / k_t`, the displacement that reproduces the
//!    capped force (radial return).
//!
//! `F_n` is the normal force the normal law returned (its magnitude, so an
//! attractive unclamped dashpot force still limits friction).

use crate::contact::{
    NormalResponse, SlotOutput, TangentialCoefficients, TangentialHistory, TangentialLaw,
};
use crate::error::{in_half_open, non_negative, param, positive, ParamError};
use crate::geometry::Contact;
use crate::real::Real;
use crate::tangential::{coulomb_cap, rotate_into_tangent_plane};
use crate::vector::Vec3;

/// A prepared incremental tangential spring with Coulomb limit.
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CoulombSpring<T> {
    /// Tangential stiffness `k_t` (N/m), > 0.
    pub stiffness: T,
    /// Coulomb friction coefficient `mu`, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping `zeta_t`, in [0, 1).
    pub damping_fraction: T,
    /// Precomputed `2 zeta_t sqrt(k_t)`: `c_t` is this times `sqrt(m*)`.
    pub damping_factor: T,
}

impl<T: Real> CoulombSpring<T> {
    /// Prepares the law from `k_t` (N/m, > 0), `mu` (>= 0) and `zeta_t` (in
    /// [0, 1); 0 for no tangential damping).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain. (`k_t = 0` is refused: the radial return divides by it; use
    /// no tangential law instead.)
    pub fn new(stiffness: T, friction: T, damping_fraction: T) -> Result<Self, ParamError> {
        let k = param(positive(stiffness), "stiffness")?;
        let mu = param(non_negative(friction), "friction")?;
        let zeta = param(
            in_half_open(damping_fraction, T::ZERO, T::ONE),
            "damping_fraction",
        )?;
        Ok(Self {
            stiffness: k,
            friction: mu,
            damping_fraction: zeta,
            damping_factor: T::TWO * zeta * k.sqrt(),
        })
    }

    /// One step of the spring (steps 1-4 of the module docs): updates the
    /// displacement history `xi` (m) and returns the tangential force on `i`
    /// (N).
    ///
    /// Inputs: unit normal `n`, tangential relative velocity `v_t` (m/s, as
    /// in [`Contact::tangential_velocity`]), time step `dt` (s, >= 0),
    /// normal force `f_n` (N), effective mass `m*` (kg, > 0). Never panics;
    /// finite for finite input.
    #[inline(always)]
    #[must_use]
    pub fn step(
        &self,
        xi: &mut Vec3<T>,
        n: Vec3<T>,
        v_t: Vec3<T>,
        dt: T,
        f_n: T,
        effective_mass: T,
    ) -> Vec3<T> {
        self.step_capped(xi, n, v_t, dt, f_n, effective_mass).0
    }

    /// [`CoulombSpring::step`], also telling whether the force was capped
    /// (the contact slides).
    #[inline(always)]
    #[must_use]
    pub fn step_capped(
        &self,
        xi: &mut Vec3<T>,
        n: Vec3<T>,
        v_t: Vec3<T>,
        dt: T,
        f_n: T,
        effective_mass: T,
    ) -> (Vec3<T>, bool) {
        let damping = self.damping_factor * effective_mass.sqrt();
        let x = rotate_into_tangent_plane(*xi, n) + v_t * dt;
        let viscous = v_t * damping;
        let trial = -(x * self.stiffness) - viscous;
        let (f, capped) = coulomb_cap(trial, self.friction * f_n.abs());
        *xi = if capped {
            -(f + viscous) * (T::ONE / self.stiffness)
        } else {
            x
        };
        (f, capped)
    }
}

impl<T: Real> TangentialLaw<T> for CoulombSpring<T> {
    #[inline(always)]
    fn tangential_force(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        history: &mut TangentialHistory<T>,
        dt: T,
    ) -> SlotOutput<T> {
        let xi = &mut history.displacement;
        let (value, capped) = self.step_capped(
            xi,
            c.normal,
            c.tangential_velocity,
            dt,
            normal.force,
            c.effective_mass,
        );
        SlotOutput {
            value,
            capped,
            // Energy of the linear spring at its stored displacement:
            // k_t |xi|^2 / 2.
            elastic_energy: T::HALF * self.stiffness * xi.norm_squared(),
        }
    }

    #[inline(always)]
    fn coefficients(&self, c: &Contact<T>, _: &NormalResponse<T>) -> TangentialCoefficients<T> {
        TangentialCoefficients {
            stiffness: self.stiffness,
            damping: self.damping_factor * c.effective_mass.sqrt(),
            friction: self.friction,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md C: k_t = 1e4, xi = (1e-4,0,0), mu = 0.5, F_n = 1 N, no
        // damping: F_t = (-0.5,0,0) N and stored xi = (5e-5,0,0).
        let law = CoulombSpring::new(T::c(1e4), T::c(0.5), T::ZERO).unwrap();
        let n = Vec3::new(T::ZERO, T::ZERO, T::ONE);
        let mut xi = Vec3::new(T::c(1e-4), T::ZERO, T::ZERO);
        let f = law.step(&mut xi, n, Vec3::ZERO, T::ZERO, T::ONE, T::c(1e-3));
        assert!((f.x.to_f64() + 0.5).abs() < tol && f.y == T::ZERO && f.z == T::ZERO);
        assert!((xi.x.to_f64() - 5e-5).abs() < tol * 5e-5);
        // Below the cap: pure spring, history accumulates v_t dt.
        let mut xi = Vec3::ZERO;
        let v = Vec3::new(T::ZERO, T::c(1e-3), T::ZERO);
        for _ in 0..10 {
            let _ = law.step(&mut xi, n, v, T::c(1e-3), T::ONE, T::c(1e-3));
        }
        assert!((xi.y.to_f64() - 1e-5).abs() < 1e3 * tol * 1e-5);
        // With damping and a cap, the stored xi reproduces the capped force.
        let damped = CoulombSpring::new(T::c(1e4), T::c(0.5), T::c(0.3)).unwrap();
        let mut xi = Vec3::new(T::c(2e-4), T::ZERO, T::ZERO);
        let v = Vec3::new(T::c(0.1), T::ZERO, T::ZERO);
        let f = damped.step(&mut xi, n, v, T::c(1e-6), T::ONE, T::c(1e-3));
        assert!((f.norm().to_f64() - 0.5).abs() < tol);
        let c = damped.damping_factor * T::c(1e-3).sqrt();
        let rebuilt = -(xi * damped.stiffness) - v * c;
        assert!((rebuilt - f).norm().to_f64() < 10.0 * tol);
        // Zero friction: no force, history collapses to the damping term.
        let free = CoulombSpring::new(T::c(1e4), T::ZERO, T::ZERO).unwrap();
        let mut xi = Vec3::new(T::c(1e-4), T::ZERO, T::ZERO);
        assert_eq!(
            free.step(&mut xi, n, v, T::c(1e-6), T::ONE, T::ONE),
            Vec3::ZERO
        );
        assert!(xi.is_finite());
        assert_eq!(
            CoulombSpring::new(T::ZERO, T::ONE, T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        assert_eq!(
            CoulombSpring::new(T::ONE, T::c(-0.1), T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "friction"))
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-12);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(1e-5);
    }
}
