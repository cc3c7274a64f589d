//! Elastic-plastic spring-dashpot (EPSD) rolling resistance (Ai, Chen,
//! Rotter & Ooi 2011, Powder Technol. 206, 269, their "model type C";
//! Persson2013 Eq. 10; docs/REFERENCES.md RF).
//!
//! A rotational spring with a stored torque `M_k` (N m), kept by the host
//! per contact ([`crate::contact::ContactHistory::rolling`]), and a dashpot:
//!
//! 1. rotate `M_k` into the current tangent plane, keeping its length;
//! 2. `M_k <- M_k - k_r w_r dt`, with the rolling stiffness
//!    `k_r = 2.25 k_n mu_r'^2 R*^2` (N m / rad) and `w_r` the rolling rate
//!    ([`super::rolling_rate`]);
//! 3. cap `|M_k| <= M_m = mu_r' R* |F_n|` by radial return (full
//!    mobilisation: the plastic limit, the constant torque of
//!    [`super::constant_torque`] with the same `mu_r'`);
//! 4. viscous torque `M_d = -c_r w_r` while the spring is below the limit,
//!    zero at it (Ai et al.'s choice `phi = 0`: no damping during full
//!    mobilisation), with `c_r = eta_r 2 sqrt(I_r k_r)`, a fraction `eta_r`
//!    of the critical rolling damping;
//! 5. the torque on `i` is `M_k + M_d`.
//!
//! `k_n` is a parameter of the law (N/m): Ai et al. use the normal spring
//! of the linear law; with a Hertz law pass a representative stiffness.
//!
//! **Design choice**: the rolling inertia `I_r` of the critical damping is
//! estimated from the contact's own data as `I_r = kappa m* R*^2`, with
//! `kappa` a parameter, because the per-particle masses and radii are not
//! part of a contact. Ai et al. define
//! `I_r = 1 / (1 / (I_i + m_i r_i^2) + 1 / (I_j + m_j r_j^2))`; for solid
//! spheres that is `kappa = 28/5` for two equal spheres and `kappa = 7/5`
//! for a sphere on a wall.

use crate::contact::{NormalResponse, RollingLaw, SlotOutput};
use crate::error::{in_half_open, non_negative, param, positive, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;
use crate::tangential::{coulomb_cap, rotate_into_tangent_plane};
use crate::vector::Vec3;

/// A prepared EPSD rolling law.
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Epsd<T> {
    /// Dimensionless rolling friction `mu_r' = mu_r / R*`, >= 0.
    pub rolling_friction: T,
    /// Normal stiffness `k_n` (N/m), > 0, of the rolling stiffness.
    pub normal_stiffness: T,
    /// Fraction of critical rolling damping `eta_r`, in [0, 1).
    pub damping_fraction: T,
    /// Inertia factor `kappa`, >= 0: `I_r = kappa m* R*^2`.
    pub inertia_factor: T,
    /// Precomputed `2.25 k_n mu_r'^2` (N/m): `k_r` is this times `R*^2`.
    pub stiffness_factor: T,
    /// Precomputed `2 eta_r sqrt(kappa 2.25 k_n mu_r'^2)`: `c_r` is this
    /// times `sqrt(m*) R*^2`.
    pub damping_factor: T,
}

impl<T: Real> Epsd<T> {
    /// Prepares the law from `mu_r'` (>= 0), `k_n` (N/m, > 0), `eta_r` (in
    /// [0, 1)) and `kappa` (>= 0; see the module docs).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain, `Err(Inconsistent)` for `eta_r > 0` with `kappa = 0` (a
    /// damping that would silently be zero).
    pub fn new(
        rolling_friction: T,
        normal_stiffness: T,
        damping_fraction: T,
        inertia_factor: T,
    ) -> Result<Self, ParamError> {
        let mu = param(non_negative(rolling_friction), "rolling_friction")?;
        let kn = param(positive(normal_stiffness), "normal_stiffness")?;
        let eta = param(
            in_half_open(damping_fraction, T::ZERO, T::ONE),
            "damping_fraction",
        )?;
        let kappa = param(non_negative(inertia_factor), "inertia_factor")?;
        if eta > T::ZERO && kappa == T::ZERO {
            return Err(ParamError::new(Error::Inconsistent, "inertia_factor"));
        }
        let sf = T::c(2.25) * kn * mu * mu;
        Ok(Self {
            rolling_friction: mu,
            normal_stiffness: kn,
            damping_fraction: eta,
            inertia_factor: kappa,
            stiffness_factor: sf,
            damping_factor: T::TWO * eta * (kappa * sf).sqrt(),
        })
    }

    /// Rolling stiffness `k_r = 2.25 k_n mu_r'^2 R*^2` (N m / rad) at
    /// effective radius `R*` (m).
    #[inline(always)]
    #[must_use]
    pub fn stiffness(&self, effective_radius: T) -> T {
        self.stiffness_factor * effective_radius * effective_radius
    }

    /// One step (1-5 of the module docs): updates the stored spring torque
    /// `spring` (N m) and returns the rolling torque on `i` (N m).
    ///
    /// Inputs: unit normal `n`, relative rotation rate `w_rel` (rad/s),
    /// normal force `f_n` (N), effective radius `R*` (m) and mass `m*` (kg),
    /// step `dt` (s, >= 0). Never panics; finite for finite input.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    #[must_use]
    pub fn step(
        &self,
        spring: &mut Vec3<T>,
        normal: Vec3<T>,
        relative_rotation: Vec3<T>,
        f_n: T,
        effective_radius: T,
        effective_mass: T,
        dt: T,
    ) -> Vec3<T> {
        self.step_capped(
            spring,
            normal,
            relative_rotation,
            f_n,
            effective_radius,
            effective_mass,
            dt,
        )
        .0
    }

    /// [`Epsd::step`], also telling whether the spring torque was capped
    /// (full mobilisation).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    #[must_use]
    pub fn step_capped(
        &self,
        spring: &mut Vec3<T>,
        normal: Vec3<T>,
        relative_rotation: Vec3<T>,
        f_n: T,
        effective_radius: T,
        effective_mass: T,
        dt: T,
    ) -> (Vec3<T>, bool) {
        let w = super::rolling_rate(relative_rotation, normal);
        let r2 = effective_radius * effective_radius;
        let trial =
            rotate_into_tangent_plane(*spring, normal) - w * (self.stiffness_factor * r2 * dt);
        let limit = self.rolling_friction * effective_radius * f_n.abs();
        let (mk, capped) = coulomb_cap(trial, limit);
        *spring = mk;
        if capped {
            (mk, true)
        } else {
            (
                mk - w * (self.damping_factor * effective_mass.sqrt() * r2),
                false,
            )
        }
    }
}

impl<T: Real> RollingLaw<T> for Epsd<T> {
    #[inline(always)]
    fn rolling_torque(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        history: &mut Vec3<T>,
        dt: T,
    ) -> SlotOutput<T> {
        let (value, capped) = self.step_capped(
            history,
            c.normal,
            c.relative_rotation,
            normal.force,
            c.effective_radius,
            c.effective_mass,
            dt,
        );
        // Energy of the rotational spring: k_r theta^2 / 2 = |M_k|^2 /
        // (2 k_r) for the stored torque M_k = k_r theta (Ai et al. 2011);
        // 0 for k_r = 0 (then M_k = 0).
        let k = self.stiffness(c.effective_radius);
        let energy = if k > T::ZERO {
            history.norm_squared() / (T::TWO * k)
        } else {
            T::ZERO
        };
        SlotOutput {
            value,
            capped,
            elastic_energy: energy,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md RF: k_n = 1e5, mu_r' = 0.1, R* = 1e-3: k_r = 2.25e-3.
        let law = Epsd::new(T::c(0.1), T::c(1e5), T::ZERO, T::ZERO).unwrap();
        let r = T::c(1e-3);
        let kr = law.stiffness(r);
        assert!(((kr.to_f64() - 2.25e-3) / 2.25e-3).abs() < tol, "{kr:?}");
        let n = Vec3::new(T::ONE, T::ZERO, T::ZERO);
        // Elastic: after a rotation w dt = 1e-3 rad about z, M = -k_r 1e-3.
        let w = Vec3::new(T::c(3.0), T::ZERO, T::ONE);
        let mut h = Vec3::ZERO;
        let m = law.step(&mut h, n, w, T::c(10.0), r, T::c(1e-3), T::c(1e-3));
        assert!((m.z.to_f64() + 2.25e-6).abs() < tol * 2.25e-6, "{m:?}");
        assert_eq!(m.x, T::ZERO); // twisting ignored
        assert_eq!(h, m);
        // Plastic: capped at mu_r' R* |F_n| = 0.1 * 1e-3 * 10 = 1e-3 N m.
        let mut h = Vec3::new(T::ZERO, T::ZERO, T::c(-0.9e-3));
        let m = law.step(
            &mut h,
            n,
            w * T::c(100.0),
            T::c(10.0),
            r,
            T::c(1e-3),
            T::c(1e-3),
        );
        assert!((m.norm().to_f64() - 1e-3).abs() < tol * 1e-3, "{m:?}");
        // Reversal unloads elastically from the cap.
        let m2 = law.step(&mut h, n, -w, T::c(10.0), r, T::c(1e-3), T::c(1e-3));
        assert!((m2.z.to_f64() - (-1e-3 + 2.25e-6)).abs() < tol * 1e-3);
        // Damping below the limit, none at it.
        let damped = Epsd::new(T::c(0.1), T::c(1e5), T::c(0.3), T::c(1.4)).unwrap();
        let mut h = Vec3::ZERO;
        let m = damped.step(&mut h, n, w, T::c(10.0), r, T::c(1e-3), T::c(1e-3));
        let cr = 0.3 * 2.0 * (1.4 * 1e-3 * 1e-6 * 2.25e-3f64).sqrt();
        assert!((m.z.to_f64() - (-2.25e-6 - cr)).abs() < 10.0 * tol * 2.25e-6);
        let mut h = Vec3::new(T::ZERO, T::ZERO, T::c(-1e-3));
        let m = damped.step(&mut h, n, w, T::c(10.0), r, T::c(1e-3), T::c(1e-3));
        assert_eq!(m, h);
        // Zero rate keeps the spring; no NaN.
        let mut h = Vec3::new(T::ZERO, T::ZERO, T::c(1e-4));
        let m = damped.step(&mut h, n, Vec3::ZERO, T::c(10.0), r, T::c(1e-3), T::c(1e-3));
        assert_eq!(m.z, T::c(1e-4));
        // Domain.
        assert_eq!(
            Epsd::new(T::c(0.1), T::ZERO, T::ZERO, T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "normal_stiffness"))
        );
        assert_eq!(
            Epsd::new(T::c(0.1), T::ONE, T::c(0.3), T::ZERO),
            Err(ParamError::new(Error::Inconsistent, "inertia_factor"))
        );
        assert_eq!(
            Epsd::new(T::c(0.1), T::ONE, T::ONE, T::ONE),
            Err(ParamError::new(Error::OutOfDomain, "damping_fraction"))
        );
        assert_eq!(
            Epsd::new(T::c(f64::NAN), T::ONE, T::ZERO, T::ZERO),
            Err(ParamError::new(Error::NonFinite, "rolling_friction"))
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-12);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(2e-6);
    }
}
