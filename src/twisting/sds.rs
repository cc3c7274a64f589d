//! Twisting spring-dashpot-slider with its coefficients given directly
//! (LAMMPS `twisting sds k_twist gamma_twist mu_twist`; [LAMMPSGranular]
//! "Twisting resistance"; the step is [`super::twisting_step`]).

use super::{twisting_rate, twisting_step};
use crate::contact::{NormalResponse, SlotOutput, TangentialLaw, TwistingLaw};
use crate::error::{non_negative, param, positive, ParamError};
use crate::geometry::Contact;
use crate::real::Real;
use crate::vector::Vec3;

/// A prepared SDS twisting law (LAMMPS `twisting sds`).
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TwistingSds<T> {
    /// Twisting stiffness `k_t` (N m/rad), > 0 (LAMMPS `k_twist`).
    pub stiffness: T,
    /// Twisting damping `gamma_t` (N m s/rad), >= 0 (LAMMPS `gamma_twist`).
    pub damping: T,
    /// Twisting friction `mu_t` (m), >= 0 (LAMMPS `mu_twist`): the cap
    /// `|M_t| <= mu_t |F_n|`.
    pub friction: T,
}

impl<T: Real> TwistingSds<T> {
    /// Prepares the law from `k_t` (N m/rad, > 0: the cap divides by it),
    /// `gamma_t` (N m s/rad, >= 0) and `mu_t` (m, >= 0).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain, naming the parameter (`stiffness`, `damping`, `friction`).
    pub fn new(stiffness: T, damping: T, friction: T) -> Result<Self, ParamError> {
        Ok(Self {
            stiffness: param(positive(stiffness), "stiffness")?,
            damping: param(non_negative(damping), "damping")?,
            friction: param(non_negative(friction), "friction")?,
        })
    }

    /// One step: updates the twist angle `theta` (rad) and returns the
    /// torque on `i` (N m, along `n`), the cap flag and the stored energy
    /// `k_t theta^2 / 2` (J). Inputs: unit normal `n`, relative rotation rate
    /// `w_rel` (rad/s), normal force `f_n` (N), step `dt` (s, >= 0).
    #[inline(always)]
    #[must_use]
    pub fn step(
        &self,
        theta: &mut T,
        normal: Vec3<T>,
        relative_rotation: Vec3<T>,
        f_n: T,
        dt: T,
    ) -> SlotOutput<T> {
        let rate = twisting_rate(relative_rotation, normal);
        let (m, capped) = twisting_step(
            self.stiffness,
            self.damping,
            self.friction,
            theta,
            rate,
            f_n,
            dt,
        );
        SlotOutput {
            value: normal * m,
            capped,
            elastic_energy: T::HALF * self.stiffness * *theta * *theta,
        }
    }
}

impl<T: Real> TwistingLaw<T> for TwistingSds<T> {
    #[inline(always)]
    fn twisting_torque<Tg: TangentialLaw<T>>(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        _tangential: &Tg,
        history: &mut T,
        dt: T,
    ) -> SlotOutput<T> {
        self.step(history, c.normal, c.relative_rotation, normal.force, dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    fn hand_values<T: Real>(tol: f64) {
        // k = 2e-3 N m/rad, gamma = 1e-6 N m s/rad, mu = 1e-4 m.
        let law = TwistingSds::new(T::c(2e-3), T::c(1e-6), T::c(1e-4)).unwrap();
        let n = Vec3::new(T::ZERO, T::ONE, T::ZERO);
        let w = Vec3::new(T::c(5.0), T::c(3.0), T::ZERO); // w_t = 3
        let dt = T::c(1e-4);
        // theta = 3e-4; M = -2e-3 * 3e-4 - 1e-6 * 3 = -6e-7 - 3e-6 = -3.6e-6.
        // Limit 1e-4 * 0.1 = 1e-5: elastic.
        let mut theta = T::ZERO;
        let out = law.step(&mut theta, n, w, T::c(0.1), dt);
        assert!(!out.capped);
        assert!(close(theta.to_f64(), 3e-4, tol));
        assert!(close(out.value.y.to_f64(), -3.6e-6, tol), "{out:?}");
        assert_eq!((out.value.x, out.value.z), (T::ZERO, T::ZERO));
        assert!(close(out.elastic_energy.to_f64(), 0.5 * 2e-3 * 9e-8, tol));
        // Capped: limit 1e-4 * 0.01 = 1e-6 < 3.6e-6: M = -1e-6,
        // theta = (1e-6 - 3e-6) / 2e-3 = -1e-3.
        let mut theta = T::ZERO;
        let out = law.step(&mut theta, n, w, T::c(-0.01), dt);
        assert!(out.capped);
        assert!(close(out.value.y.to_f64(), -1e-6, tol), "{out:?}");
        assert!(close(theta.to_f64(), -1e-3, tol), "{theta:?}");
        // The sign is the rate's (LAMMPS): a spring wound to +1e-2 rad,
        // unwinding at w_t = -1 with a limit below its torque: M = +limit.
        let mut theta = T::c(1e-2);
        let w = Vec3::new(T::ZERO, -T::ONE, T::ZERO);
        let out = law.step(&mut theta, n, w, T::c(0.1), dt);
        assert!(out.capped);
        assert!(close(out.value.y.to_f64(), 1e-5, tol), "{out:?}");
        // theta = (1e-5 * -1 - 1e-6 * -1) / 2e-3 = -4.5e-3.
        assert!(close(theta.to_f64(), -4.5e-3, tol), "{theta:?}");
        // Zero rate at the cap: zero torque, spring emptied.
        let mut theta = T::c(1e-2);
        let out = law.step(&mut theta, n, Vec3::ZERO, T::c(0.1), dt);
        assert!(out.capped);
        assert_eq!(out.value, Vec3::ZERO);
        assert_eq!(theta, T::ZERO);
    }

    #[test]
    fn hand_values_f64() {
        hand_values::<f64>(1e-12);
    }

    #[test]
    fn hand_values_f32() {
        hand_values::<f32>(1e-5);
    }

    #[test]
    fn domain() {
        assert_eq!(
            TwistingSds::new(0.0, 0.0, 0.0),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        assert_eq!(
            TwistingSds::new(1.0, f64::INFINITY, 0.0),
            Err(ParamError::new(Error::NonFinite, "damping"))
        );
        assert_eq!(
            TwistingSds::new(1.0f32, 0.0, -1.0),
            Err(ParamError::new(Error::OutOfDomain, "friction"))
        );
    }

    /// Out and back through the cap without damping: the work done on the
    /// bodies plus the energy left in the spring is never positive.
    fn closed_cycle<T: Real>(tol: f64) {
        let law = TwistingSds::new(T::c(1e-2), T::ZERO, T::c(1e-3)).unwrap();
        let n = Vec3::new(T::ZERO, T::ZERO, T::ONE);
        let dt = T::c(1e-5);
        let mut theta = T::ZERO;
        let mut work = 0.0f64;
        let mut capped = false;
        for step in 0..4000 {
            let rate = if (1000..3000).contains(&step) {
                -20.0
            } else {
                20.0
            };
            let w = Vec3::new(T::c(0.3), T::ZERO, T::c(rate));
            let out = law.step(&mut theta, n, w, T::c(1.0), dt);
            capped |= out.capped;
            work += out.value.dot(w).to_f64() * dt.to_f64();
            assert!(
                work <= -out.elastic_energy.to_f64() * (1.0 - tol),
                "step {step}: work {work} energy {:?}",
                out.elastic_energy
            );
        }
        assert!(capped);
    }

    #[test]
    fn no_energy_created_over_a_closed_cycle_f64() {
        closed_cycle::<f64>(1e-9);
    }

    #[test]
    fn no_energy_created_over_a_closed_cycle_f32() {
        closed_cycle::<f32>(1e-4);
    }
}
