//! Constant rolling-resistance torque (Zhou, Wright, Yang, Xu & Yu 1999,
//! Physica A 269, 536; Persson2013 Eq. 10; docs/REFERENCES.md RF).
//!
//! `M_r = -mu_r |F_n| w_hat`, `w_hat = w_r / |w_r|` the direction of the
//! rolling rate ([`super::rolling_rate`]), with the rolling friction `mu_r`
//! a length (m), or given dimensionless as `mu_r' = mu_r / R*`
//! ([`RollingFriction`]).
//!
//! ## No chatter, no NaN at zero rolling rate
//!
//! The unit vector `w_hat` has no limit at `w_r = 0`, and a torque of fixed
//! magnitude integrated with a finite step reverses a small rolling rate
//! every step (chatter). Two regularisations, each optional, at least one
//! on (**design choice**):
//!
//! - **smooth**: below a rolling rate `w_0` (rad/s) the torque falls
//!   linearly to zero, `|M_r| = mu_r |F_n| min(1, |w_r| / w_0)`: a viscous
//!   law near rest, continuous everywhere;
//! - **sign-safe**: the torque never exceeds what stops the relative
//!   rolling within the step, `|M_r| <= kappa m* R*^2 |w_r| / dt`, with
//!   `kappa m* R*^2` an estimate of the inertia of the relative rotation.
//!   For two solid spheres the inertia of `w_i - w_j` under opposite
//!   torques is `I_i I_j / (I_i + I_j)`, at least `(2/5) m* R*^2` for any
//!   radii and masses (equal for a sphere on a wall), so `kappa = 2/5`
//!   never reverses the rolling by this torque alone.
//!
//! The torque is exactly zero for a zero rolling rate, and for a rate whose
//! square underflows.

use crate::contact::{NormalResponse, RollingLaw, SlotOutput};
use crate::error::{non_negative, param, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;
use crate::vector::Vec3;

/// How the rolling friction is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RollingFriction<T> {
    /// `mu_r` as a length (m), >= 0: the lever arm of the normal force.
    Length(T),
    /// `mu_r' = mu_r / R*`, >= 0: the lever arm is `mu_r' R*`.
    Dimensionless(T),
}

/// A prepared constant-torque rolling law.
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstantTorque<T> {
    /// `mu_r` (m) if `dimensionless == 0`, else `mu_r'`; >= 0.
    pub rolling_friction: T,
    /// 1: `rolling_friction` is `mu_r'` and the lever arm `mu_r' R*`;
    /// 0: it is the lever arm itself. Any other value is treated as 1.
    pub dimensionless: u32,
    /// Smoothing rate `w_0` (rad/s), >= 0; 0 turns the smooth ramp off.
    pub regularisation_rate: T,
    /// Inertia factor `kappa`, >= 0, of the sign-safe cap; 0 turns it off.
    pub inertia_factor: T,
}

impl<T: Real> ConstantTorque<T> {
    /// Prepares the law from the rolling friction, the smoothing rate `w_0`
    /// (rad/s, >= 0) and the inertia factor `kappa` (>= 0) of the sign-safe
    /// cap (see the module docs; `kappa = 2/5` is safe for solid spheres).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a negative
    /// value, `Err(Inconsistent)` when both `w_0` and `kappa` are zero (the
    /// torque would chatter).
    pub fn new(
        rolling_friction: RollingFriction<T>,
        regularisation_rate: T,
        inertia_factor: T,
    ) -> Result<Self, ParamError> {
        let (mu, dimensionless) = match rolling_friction {
            RollingFriction::Length(mu) => (mu, 0),
            RollingFriction::Dimensionless(mu) => (mu, 1),
        };
        let mu = param(non_negative(mu), "rolling_friction")?;
        let w0 = param(non_negative(regularisation_rate), "regularisation_rate")?;
        let kappa = param(non_negative(inertia_factor), "inertia_factor")?;
        if w0 == T::ZERO && kappa == T::ZERO {
            return Err(ParamError::new(Error::Inconsistent, "inertia_factor"));
        }
        Ok(Self {
            rolling_friction: mu,
            dimensionless,
            regularisation_rate: w0,
            inertia_factor: kappa,
        })
    }

    /// The lever arm `mu_r` (m) at effective radius `R*` (m).
    #[inline(always)]
    #[must_use]
    pub fn lever_arm(&self, effective_radius: T) -> T {
        if self.dimensionless != 0 {
            self.rolling_friction * effective_radius
        } else {
            self.rolling_friction
        }
    }

    /// Rolling torque on `i` (N m) for the rolling rate `w_r` (rad/s, in the
    /// tangent plane), normal force `f_n` (N), effective radius `R*` (m) and
    /// mass `m*` (kg), step `dt` (s, >= 0; `dt = 0` or `kappa = 0` disables the
    /// sign-safe cap). Never panics; finite for finite input.
    #[inline(always)]
    #[must_use]
    pub fn torque(
        &self,
        rolling_rate: Vec3<T>,
        f_n: T,
        effective_radius: T,
        effective_mass: T,
        dt: T,
    ) -> Vec3<T> {
        self.torque_capped(rolling_rate, f_n, effective_radius, effective_mass, dt)
            .0
    }

    /// [`ConstantTorque::torque`], also telling whether the torque is the
    /// full `mu_r |F_n|` (neither the smooth ramp nor the sign-safe cap
    /// lowered it, and the rolling rate is not zero): the rolling
    /// resistance is fully mobilised.
    #[inline(always)]
    #[must_use]
    pub fn torque_capped(
        &self,
        rolling_rate: Vec3<T>,
        f_n: T,
        effective_radius: T,
        effective_mass: T,
        dt: T,
    ) -> (Vec3<T>, bool) {
        let w2 = rolling_rate.norm_squared();
        if w2 < T::MIN_POSITIVE {
            return (Vec3::ZERO, false);
        }
        let w = w2.sqrt();
        let full = self.lever_arm(effective_radius) * f_n.abs();
        let mut magnitude = full;
        if w < self.regularisation_rate {
            magnitude *= w / self.regularisation_rate;
        }
        if dt > T::ZERO && self.inertia_factor > T::ZERO {
            let stop =
                self.inertia_factor * effective_mass * effective_radius * effective_radius * w / dt;
            magnitude = magnitude.min(stop);
        }
        // w >= sqrt(MIN_POSITIVE): 1 / w is finite.
        (-(rolling_rate * (magnitude / w)), magnitude >= full)
    }
}

impl<T: Real> RollingLaw<T> for ConstantTorque<T> {
    #[inline(always)]
    fn rolling_torque(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        _history: &mut Vec3<T>,
        dt: T,
    ) -> SlotOutput<T> {
        let (value, capped) = self.torque_capped(
            super::rolling_rate(c.relative_rotation, c.normal),
            normal.force,
            c.effective_radius,
            c.effective_mass,
            dt,
        );
        // No spring: no stored energy.
        SlotOutput {
            value,
            capped,
            elastic_energy: T::ZERO,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md RF: mu_r = 1e-5 m, F_n = 10 N, w = (0,0,5):
        // M_r = (0,0,-1e-4) N m (no regularisation reached: w_0 = 1 rad/s).
        let law =
            ConstantTorque::new(RollingFriction::Length(T::c(1e-5)), T::ONE, T::ZERO).unwrap();
        let w = Vec3::new(T::ZERO, T::ZERO, T::c(5.0));
        let m = law.torque(w, T::c(10.0), T::c(1e-3), T::c(1e-3), T::c(1e-6));
        assert!((m.z.to_f64() + 1e-4).abs() < tol * 1e-4 && m.x == T::ZERO && m.y == T::ZERO);
        // Through the contact: the normal component of w_rel is dropped.
        let c = Contact {
            normal: Vec3::new(T::ONE, T::ZERO, T::ZERO),
            relative_rotation: Vec3::new(T::c(7.0), T::ZERO, T::c(5.0)),
            effective_radius: T::c(1e-3),
            effective_mass: T::c(1e-3),
            overlap: T::c(1e-6),
            ..Default::default()
        };
        let mut h = Vec3::ZERO;
        let n = NormalResponse {
            force: T::c(10.0),
            ..NormalResponse::ZERO
        };
        let m2 = law.rolling_torque(&c, &n, &mut h, T::c(1e-6));
        assert_eq!(m2.value, m);
        assert_eq!(m2.elastic_energy, T::ZERO);
        // Dimensionless: mu_r' = 0.01 with R* = 1e-3 is the same arm.
        let dimless =
            ConstantTorque::new(RollingFriction::Dimensionless(T::c(0.01)), T::ONE, T::ZERO)
                .unwrap();
        let m3 = dimless.torque(w, T::c(10.0), T::c(1e-3), T::c(1e-3), T::c(1e-6));
        assert!((m3.z.to_f64() + 1e-4).abs() < tol * 1e-4);
        // Smooth ramp: half the torque at w_0 / 2.
        let half = law.torque(w * T::c(0.1), T::c(10.0), T::c(1e-3), T::c(1e-3), T::ZERO);
        assert!((half.z.to_f64() + 0.5e-4).abs() < tol * 1e-4);
        // Zero rate: exactly zero torque, whatever the options.
        assert_eq!(
            law.torque(Vec3::ZERO, T::c(10.0), T::ONE, T::ONE, T::ONE),
            Vec3::ZERO
        );
        let safe =
            ConstantTorque::new(RollingFriction::Length(T::c(1e-5)), T::ZERO, T::c(0.4)).unwrap();
        assert_eq!(
            safe.torque(Vec3::ZERO, T::c(10.0), T::ONE, T::ONE, T::ZERO),
            Vec3::ZERO
        );
        // Domain.
        assert_eq!(
            ConstantTorque::new(RollingFriction::Length(T::ONE), T::ZERO, T::ZERO),
            Err(ParamError::new(Error::Inconsistent, "inertia_factor"))
        );
        assert_eq!(
            ConstantTorque::new(RollingFriction::Length(T::c(-1.0)), T::ONE, T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "rolling_friction"))
        );
        assert_eq!(
            ConstantTorque::new(
                RollingFriction::Dimensionless(T::c(f64::NAN)),
                T::ONE,
                T::ZERO
            ),
            Err(ParamError::new(Error::NonFinite, "rolling_friction"))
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

    /// A body spinning against a fixed one under the sign-safe torque alone,
    /// explicit steps, inertia above the estimate (as for any pair of solid
    /// spheres): the rate decays monotonically to rest, never changes sign,
    /// never becomes NaN.
    fn no_chatter<T: Real>() {
        let (m, r, dt) = (T::c(1e-3), T::c(1e-3), T::c(1e-5));
        let inertia = T::c(0.5) * m * r * r;
        let law =
            ConstantTorque::new(RollingFriction::Length(T::c(1e-4)), T::ZERO, T::c(0.4)).unwrap();
        let mut w = Vec3::new(T::ZERO, T::c(0.5), T::ZERO);
        let mut last = w.y;
        for _ in 0..2000 {
            let torque = law.torque(w, T::c(0.01), r, m, dt);
            w += torque * (dt / inertia);
            assert!(w.is_finite() && w.y >= T::ZERO && w.y <= last);
            last = w.y;
        }
        assert!(w.y.to_f64() < 1e-12);
        // The smooth ramp alone also settles without reversing, for a step
        // resolving the ramp's time scale I w_0 / (mu_r F_n).
        let smooth =
            ConstantTorque::new(RollingFriction::Length(T::c(1e-4)), T::ONE, T::ZERO).unwrap();
        let mut w = Vec3::new(T::ZERO, T::c(0.5), T::ZERO);
        for _ in 0..20000 {
            let torque = smooth.torque(w, T::c(0.01), r, m, dt);
            w += torque * (dt / inertia);
            assert!(w.is_finite() && w.y >= T::ZERO);
        }
        assert!(w.y.to_f64() < 1e-6);
    }

    #[test]
    fn no_chatter_f64() {
        no_chatter::<f64>();
    }

    #[test]
    fn no_chatter_f32() {
        no_chatter::<f32>();
    }
}
