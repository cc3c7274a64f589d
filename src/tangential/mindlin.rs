//! Mindlin-Deresiewicz tangential force in the no-slip stiffness form of
//! Di Renzo & Di Maio (2004, Chem. Eng. Sci. 59, 525), integrated in force
//! form with a Coulomb limit (Persson2013 Eqs. 8-9; docs/REFERENCES.md M and C).
//!
//! The tangential stiffness follows the Hertz contact radius
//! `a = sqrt(R* delta)`: `k_t = 8 G* a`. The history is the stored elastic
//! tangential force `F` (N) on `i`, kept by the host per contact
//! ([`crate::contact::ContactHistory::tangential`]). Each step:
//!
//! 1. rotate `F` into the current tangent plane, keeping its length
//!    ([`rotate_into_tangent_plane`]);
//! 2. optionally (**design choice**, [`Mindlin::rescale`]) scale it by
//!    `a / a_prev` when the contact radius shrinks, see below;
//! 3. `F <- F - k_t v_t dt`;
//! 4. trial force `F_t = F - c_t v_t`, with the optional tangential damping
//!    `c_t = zeta_t 2 sqrt(m* k_t)`;
//! 5. radial return ([`coulomb_cap`]): if `|F_t| > mu |F_n|`, scale `F_t` to
//!    `mu |F_n|` and store `F = F_t + c_t v_t`, which reproduces the capped
//!    force.
//!
//! `F_n` is the normal force the model passes (the normal law's contact
//! force, see [`crate::contact`]).
//!
//! ## Rescaling when the contact shrinks
//!
//! In the force form a stored force outlives the contact area that carried
//! it: a contact unloaded in the normal direction keeps its full tangential
//! force down to a vanishing contact radius (only the Coulomb cap then
//! limits it). With `rescale = 1` the stored force is multiplied by
//! `a / a_prev < 1` whenever the contact radius decreases, so that it
//! vanishes with the contact (as LAMMPS's `mindlin_rescale`; Walton's
//! suggestion). The kernel keeps no extra history for this: the previous
//! overlap is `delta_prev = delta - v_n dt` (exact for a constant approach
//! rate over the step), and the factor is
//! `sqrt(delta / delta_prev)` for `v_n < 0`, 1 otherwise. With `rescale = 0`
//! the stored force is kept as it is (the plain force form of docs/REFERENCES.md C).

use crate::contact::TangentialLaw;
use crate::error::{in_half_open, non_negative, positive, Error};
use crate::geometry::Contact;
use crate::real::Real;
use crate::tangential::{coulomb_cap, rotate_into_tangent_plane};
use crate::vector::Vec3;

/// A prepared Mindlin-Deresiewicz tangential law.
///
/// Layout: `#[repr(C)]`, plain numeric fields only.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mindlin<T> {
    /// Effective shear modulus `G*` (Pa), > 0 (see [`crate::material`]).
    pub effective_shear_modulus: T,
    /// Coulomb friction coefficient `mu`, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping `zeta_t`, in [0, 1).
    pub damping_fraction: T,
    /// Precomputed `8 G*` (Pa): `k_t` is this times `a`.
    pub stiffness_factor: T,
    /// Precomputed `2 zeta_t sqrt(8 G*)`: `c_t` is this times `sqrt(m* a)`.
    pub damping_factor: T,
    /// 1: scale the stored force by `a / a_prev` when the contact radius
    /// shrinks; 0: keep it. Any other value is treated as 1.
    pub rescale: u32,
}

impl<T: Real> Mindlin<T> {
    /// Prepares the law from `G*` (Pa, > 0), `mu` (>= 0), `zeta_t` (in
    /// [0, 1); 0 for no tangential damping) and the rescaling choice.
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain.
    pub fn new(
        effective_shear_modulus: T,
        friction: T,
        damping_fraction: T,
        rescale: bool,
    ) -> Result<Self, Error> {
        let g = positive(effective_shear_modulus)?;
        let mu = non_negative(friction)?;
        let zeta = in_half_open(damping_fraction, T::ZERO, T::ONE)?;
        let k = T::c(8.0) * g;
        Ok(Self {
            effective_shear_modulus: g,
            friction: mu,
            damping_fraction: zeta,
            stiffness_factor: k,
            damping_factor: T::TWO * zeta * k.sqrt(),
            rescale: u32::from(rescale),
        })
    }

    /// Tangential stiffness `k_t = 8 G* sqrt(R* delta)` (N/m) at overlap
    /// `delta` (m) and effective radius `R*` (m); zero for `delta <= 0`.
    #[inline(always)]
    #[must_use]
    pub fn stiffness(&self, overlap: T, effective_radius: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        self.stiffness_factor * (effective_radius * overlap).sqrt()
    }

    /// One step (1-5 of the module docs): updates the stored force `force`
    /// (N) and returns the tangential force on `i` (N).
    ///
    /// Inputs: the contact (overlap, normal, approach rate, tangential
    /// velocity, effective radius and mass), the normal force `f_n` (N) and
    /// the step `dt` (s, >= 0). For `delta <= 0` the stiffness is zero and
    /// the stored force is only rotated and capped. Never panics; finite for
    /// finite input.
    #[inline(always)]
    #[must_use]
    pub fn step(&self, c: &Contact<T>, f_n: T, force: &mut Vec3<T>, dt: T) -> Vec3<T> {
        let delta = c.overlap.max(T::ZERO);
        let a = (c.effective_radius * delta).sqrt();
        let mut f = rotate_into_tangent_plane(*force, c.normal);
        if self.rescale != 0 && c.approach_rate < T::ZERO {
            // delta_prev > delta >= 0 here, so the ratio is in [0, 1).
            let previous = delta - c.approach_rate * dt;
            if previous > T::ZERO {
                f = f * (delta / previous).sqrt();
            }
        }
        let f = f - c.tangential_velocity * (self.stiffness_factor * a * dt);
        let viscous = c.tangential_velocity * (self.damping_factor * (c.effective_mass * a).sqrt());
        let (capped, was_capped) = coulomb_cap(f - viscous, self.friction * f_n.abs());
        *force = if was_capped { capped + viscous } else { f };
        capped
    }
}

impl<T: Real> TangentialLaw<T> for Mindlin<T> {
    #[inline(always)]
    fn tangential_force(
        &self,
        c: &Contact<T>,
        normal_force: T,
        history: &mut Vec3<T>,
        dt: T,
    ) -> Vec3<T> {
        self.step(c, normal_force, history, dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::{effective_shear_modulus, ElasticMaterial};

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    fn contact<T: Real>(overlap: f64, v_n: f64, v_t: [f64; 3]) -> Contact<T> {
        Contact {
            overlap: T::c(overlap),
            normal: Vec3::new(T::ZERO, T::ZERO, T::ONE),
            approach_rate: T::c(v_n),
            tangential_velocity: Vec3::new(T::c(v_t[0]), T::c(v_t[1]), T::c(v_t[2])),
            effective_radius: T::c(1e-3),
            effective_mass: T::c(1e-3),
            ..Default::default()
        }
    }

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md M: E = 1e9, nu = 0.3 for both bodies, R* = 1e-3,
        // delta = 1e-5: G* = 1.1312217e8 Pa, k_t = 9.049774e4 N/m.
        let m = ElasticMaterial::new(T::c(1e9), T::c(0.3)).unwrap();
        let g = effective_shear_modulus(&m, &m);
        let law = Mindlin::new(g, T::c(0.5), T::ZERO, false).unwrap();
        let k = law.stiffness(T::c(1e-5), T::c(1e-3));
        assert!(rel(k.to_f64(), 9.049774e4) < tol, "{k:?}");
        assert_eq!(law.stiffness(T::ZERO, T::ONE), T::ZERO);

        // Force form: one step adds -k_t v_t dt.
        let c = contact::<T>(1e-5, 0.0, [1e-3, 0.0, 0.0]);
        let mut h = Vec3::ZERO;
        let f = law.step(&c, T::ONE, &mut h, T::c(1e-3));
        assert!(rel(f.x.to_f64(), -9.049774e4 * 1e-6) < tol, "{f:?}");
        assert_eq!(f, h);
        // docs/REFERENCES.md C in force form: stored force (-2, 0, 0) N, mu = 0.5,
        // F_n = 1 N: capped to (-0.5, 0, 0), history reproduces it.
        let c0 = contact::<T>(1e-5, 0.0, [0.0; 3]);
        let mut h = Vec3::new(T::c(-2.0), T::ZERO, T::ZERO);
        let f = law.step(&c0, T::ONE, &mut h, T::ZERO);
        assert!((f.x.to_f64() + 0.5).abs() < tol && f.y == T::ZERO && f.z == T::ZERO);
        assert_eq!(h, f);
        // The stored force is turned into the tangent plane, keeping its
        // length: (3, 0, 4) with n = z -> (5, 0, 0) (docs/REFERENCES.md C), uncapped.
        let mut h = Vec3::new(T::c(3e-3), T::ZERO, T::c(4e-3));
        let f = law.step(&c0, T::ONE, &mut h, T::ZERO);
        assert!(rel(f.x.to_f64(), 5e-3) < tol && f.z == T::ZERO);
        // Damped and capped: stored force minus the viscous part is the
        // capped force.
        let damped = Mindlin::new(g, T::c(0.5), T::c(0.3), false).unwrap();
        let cv = contact::<T>(1e-5, 0.0, [0.5, 0.0, 0.0]);
        let mut h = Vec3::new(T::c(-0.45), T::ZERO, T::ZERO);
        let f = damped.step(&cv, T::ONE, &mut h, T::c(1e-6));
        assert!((f.norm().to_f64() - 0.5).abs() < tol);
        let a = (1e-3f64 * 1e-5).sqrt();
        let ct = 0.3 * 2.0 * (1e-3 * 8.0 * g.to_f64() * a).sqrt();
        let rebuilt = h.x.to_f64() - ct * 0.5;
        assert!(
            (rebuilt - f.x.to_f64()).abs() < 10.0 * tol,
            "{rebuilt} {f:?}"
        );
        // Domain.
        assert_eq!(
            Mindlin::new(T::ZERO, T::ONE, T::ZERO, false),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Mindlin::new(T::ONE, T::c(-0.1), T::ZERO, false),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Mindlin::new(T::ONE, T::ONE, T::ONE, false),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            Mindlin::new(T::c(f64::NAN), T::ONE, T::ZERO, true),
            Err(Error::NonFinite)
        );
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-6);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(2e-6);
    }

    #[test]
    fn rescaling_follows_the_contact_radius() {
        let law = Mindlin::new(1e8, 10.0, 0.0, true).unwrap();
        let plain = Mindlin::new(1e8, 10.0, 0.0, false).unwrap();
        // Unloading from delta_prev = 4e-6 to delta = 1e-6 in one step
        // (v_n = -3e-3 m/s, dt = 1e-3 s): a / a_prev = 1/2.
        let c = contact::<f64>(1e-6, -3e-3, [0.0; 3]);
        let mut h = Vec3::new(0.2, 0.0, 0.0);
        let f = law.step(&c, 1.0, &mut h, 1e-3);
        assert!((f.x - 0.1).abs() < 1e-15 && h == f);
        let mut h = Vec3::new(0.2, 0.0, 0.0);
        assert_eq!(plain.step(&c, 1.0, &mut h, 1e-3).x, 0.2);
        // Loading: no rescaling.
        let c = contact::<f64>(1e-6, 3e-3, [0.0; 3]);
        let mut h = Vec3::new(0.2, 0.0, 0.0);
        assert_eq!(law.step(&c, 1.0, &mut h, 1e-3).x, 0.2);
        // Unloaded to zero overlap: the stored force vanishes, no NaN.
        let c = contact::<f32>(0.0, -1.0, [1.0, 0.0, 0.0]);
        let mut h = Vec3::new(0.2f32, 0.0, 0.0);
        let f = Mindlin::new(1e8f32, 10.0, 0.0, true)
            .unwrap()
            .step(&c, 1.0, &mut h, 1e-3);
        assert_eq!(f, Vec3::ZERO);
        assert!(h.is_finite());
    }
}
