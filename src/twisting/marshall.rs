//! Marshall's twisting resistance, its coefficients taken from the
//! tangential law at the contact (LAMMPS `twisting marshall`;
//! [LAMMPSGranular] "Twisting resistance"; Marshall 2009, J. Comput. Phys.
//! 228, 1541, Eq. 32 for the stiffness and Eq. 44 for the limit):
//!
//! `k_t = k_s a^2 / 2` (N m/rad), `gamma_t = gamma_s a^2 / 2` (N m s/rad),
//! `mu_t = 2 mu_s a / 3` (m),
//!
//! with `a` the contact radius of the normal law (m), `k_s` the tangential
//! stiffness at this contact (N/m; for Mindlin laws the stiffness at the
//! current `a`, as LAMMPS 2021 uses it), `gamma_s` the tangential dashpot
//! coefficient (kg/s) and `mu_s` the sliding friction coefficient. The step
//! is [`super::twisting_step`].
//!
//! LAMMPS 2025 (`gran_sub_mod_twisting.cpp`) takes `k_s` from the
//! tangential model's coefficient instead: the same for `linear_history`,
//! the per-unit-`a` coefficient (not times `a`) for the Mindlin models.
//! This law follows LAMMPS 2021, the version the cross-check runs.

use super::{twisting_rate, twisting_step};
use crate::contact::{
    NormalResponse, SlotOutput, TangentialCoefficients, TangentialLaw, TwistingLaw,
};
use crate::geometry::Contact;
use crate::real::Real;
use crate::vector::Vec3;

/// Marshall's twisting law (LAMMPS `twisting marshall`): no parameters of
/// its own.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TwistingMarshall;

impl TwistingMarshall {
    /// Marshall's `(k_t, gamma_t, mu_t)` (N m/rad, N m s/rad, m) from the
    /// tangential coefficients and the contact radius `a` (m).
    #[inline(always)]
    #[must_use]
    pub fn coefficients<T: Real>(tangential: &TangentialCoefficients<T>, a: T) -> (T, T, T) {
        (
            T::HALF * tangential.stiffness * a * a,
            T::HALF * tangential.damping * a * a,
            T::c(2.0 / 3.0) * a * tangential.friction,
        )
    }

    /// One step: updates the twist angle `theta` (rad) and returns the
    /// torque on `i` (N m, along `n`), the cap flag and the stored energy
    /// `k_t theta^2 / 2` (J). Inputs: unit normal `n`, relative rotation rate
    /// `w_rel` (rad/s), normal force `f_n` (N), contact radius `a` (m), the
    /// tangential law's coefficients at the contact, step `dt` (s, >= 0).
    #[inline(always)]
    #[must_use]
    #[allow(clippy::too_many_arguments)]
    pub fn step<T: Real>(
        &self,
        theta: &mut T,
        normal: Vec3<T>,
        relative_rotation: Vec3<T>,
        f_n: T,
        contact_radius: T,
        tangential: &TangentialCoefficients<T>,
        dt: T,
    ) -> SlotOutput<T> {
        let (k, gamma, mu) = Self::coefficients(tangential, contact_radius);
        let rate = twisting_rate(relative_rotation, normal);
        let (m, capped) = twisting_step(k, gamma, mu, theta, rate, f_n, dt);
        SlotOutput {
            value: normal * m,
            capped,
            elastic_energy: T::HALF * k * *theta * *theta,
        }
    }
}

impl<T: Real> TwistingLaw<T> for TwistingMarshall {
    /// The tangential law's [`TangentialLaw::coefficients`] at this contact
    /// and the normal law's contact radius give `k_t`, `gamma_t`, `mu_t`.
    #[inline(always)]
    fn twisting_torque<Tg: TangentialLaw<T>>(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        tangential: &Tg,
        history: &mut T,
        dt: T,
    ) -> SlotOutput<T> {
        let coefficients = tangential.coefficients(c, normal);
        self.step(
            history,
            c.normal,
            c.relative_rotation,
            normal.force,
            normal.contact_radius,
            &coefficients,
            dt,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    fn hand_values<T: Real>(tol: f64) {
        // k_s = 4e4 N/m, gamma_s = 0.2 kg/s, mu_s = 0.5, a = 1e-4 m:
        // k_t = 0.5 * 4e4 * 1e-8 = 2e-4, gamma_t = 0.5 * 0.2 * 1e-8 = 1e-9,
        // mu_t = 2/3 * 1e-4 * 0.5 = 3.333e-5 m.
        let tc = TangentialCoefficients {
            stiffness: T::c(4e4),
            damping: T::c(0.2),
            friction: T::c(0.5),
        };
        let a = T::c(1e-4);
        let (k, g, mu) = TwistingMarshall::coefficients(&tc, a);
        assert!(close(k.to_f64(), 2e-4, tol));
        assert!(close(g.to_f64(), 1e-9, tol));
        assert!(close(mu.to_f64(), 1e-4 / 3.0, tol));
        let n = Vec3::new(T::ZERO, T::ZERO, -T::ONE);
        let w = Vec3::new(T::ONE, T::ZERO, T::c(-10.0)); // w_t = +10
        let dt = T::c(1e-5);
        // theta = 1e-4, M = -2e-4 * 1e-4 - 1e-9 * 10 = -2e-8 - 1e-8 = -3e-8;
        // limit 3.333e-5 * 1 N: elastic. Torque on i = M n = +3e-8 z.
        let mut theta = T::ZERO;
        let out = TwistingMarshall.step(&mut theta, n, w, T::ONE, a, &tc, dt);
        assert!(!out.capped);
        assert!(close(out.value.z.to_f64(), 3e-8, tol), "{out:?}");
        assert!(close(out.elastic_energy.to_f64(), 0.5 * 2e-4 * 1e-8, tol));
        // Capped with F_n = 6e-4 N: limit 2e-8 < 3e-8: M = -2e-8,
        // theta = (2e-8 - 1e-8) / 2e-4 = 5e-5.
        let mut theta = T::ZERO;
        let out = TwistingMarshall.step(&mut theta, n, w, T::c(6e-4), a, &tc, dt);
        assert!(out.capped);
        assert!(close(out.value.z.to_f64(), 2e-8, tol), "{out:?}");
        assert!(close(theta.to_f64(), 5e-5, tol), "{theta:?}");
        // A vanishing tangential stiffness: no spring, no NaN.
        let soft = TangentialCoefficients {
            stiffness: T::ZERO,
            ..tc
        };
        let mut theta = T::ZERO;
        let out = TwistingMarshall.step(&mut theta, n, w, T::c(1e-6), a, &soft, dt);
        assert!(out.capped);
        assert_eq!(theta, T::ZERO);
        assert!(out.value.is_finite());
    }

    #[test]
    fn hand_values_f64() {
        hand_values::<f64>(1e-12);
    }

    #[test]
    fn hand_values_f32() {
        hand_values::<f32>(1e-5);
    }
}
