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
//! 2. when the contact radius shrinks, scale `F` by `a / a_prev`, the ratio
//!    of the new stiffness to the old one (see below);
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
//! ## Rescaling when the contact shrinks (no energy is created)
//!
//! The elastic energy a stored force `F` holds in a spring of stiffness
//! `k_t` is `|F|^2 / (2 k_t)`. Keeping `F` while `k_t` falls (the contact
//! unloads in the normal direction) would raise that energy without any
//! work done on the contact: a sticking contact driven around a closed
//! cycle of normal load and tangential displacement would then give back
//! more work than it took (6e-8 J per cycle for `G* = 1e8` Pa,
//! `R* = 1e-3` m, overlap `1e-5 (1 + 0.5 sin wt)` m and a tangential
//! displacement `1e-6 cos wt` m, independent of the step), and its stored
//! force would ratchet up to the Coulomb cap. So the stored force is
//! multiplied by `k_t / k_t,prev = a / a_prev < 1` whenever the contact
//! radius decreases (the rescaling of LAMMPS's `mindlin_rescale/force`,
//! after Walton's suggestion): the energy then falls by the same factor, and never
//! grows without work. While the radius grows the force is kept, which at
//! a stiffer spring holds less energy. Over any closed cycle the work done
//! on the contact is therefore `>= 0` (property test
//! `energy_over_load_cycles`). This is the only form: the plain force form
//! (force kept while unloading) is not offered, because it creates energy.
//!
//! The kernel keeps no extra history for this: the previous overlap is
//! `delta_prev = delta - v_n dt`, exact when `v_n` is the overlap change of
//! the step divided by `dt` (a velocity-Verlet host that evaluates forces
//! with the half-step velocities), and the factor is
//! `sqrt(delta / delta_prev)` for `v_n < 0`, 1 otherwise.

use crate::contact::{
    NormalResponse, SlotOutput, TangentialCoefficients, TangentialHistory, TangentialLaw,
};
use crate::error::{in_half_open, non_negative, param, positive, ParamError};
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
    /// Unused, 0 (keeps the size and layout of the prepared law, 48 bytes
    /// in f64, 24 in f32). The stored force is always rescaled when the
    /// contact radius shrinks (module docs).
    pub reserved: u32,
}

impl<T: Real> Mindlin<T> {
    /// Prepares the law from `G*` (Pa, > 0), `mu` (>= 0) and `zeta_t` (in
    /// [0, 1); 0 for no tangential damping).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` otherwise out of
    /// domain.
    pub fn new(
        effective_shear_modulus: T,
        friction: T,
        damping_fraction: T,
    ) -> Result<Self, ParamError> {
        let g = param(positive(effective_shear_modulus), "effective_shear_modulus")?;
        let mu = param(non_negative(friction), "friction")?;
        let zeta = param(
            in_half_open(damping_fraction, T::ZERO, T::ONE),
            "damping_fraction",
        )?;
        let k = T::c(8.0) * g;
        Ok(Self {
            effective_shear_modulus: g,
            friction: mu,
            damping_fraction: zeta,
            stiffness_factor: k,
            damping_factor: T::TWO * zeta * k.sqrt(),
            reserved: 0,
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
        self.step_capped(c, f_n, force, dt).0
    }

    /// [`Mindlin::step`], also telling whether the force was capped (the
    /// contact slides).
    #[inline(always)]
    #[must_use]
    pub fn step_capped(
        &self,
        c: &Contact<T>,
        f_n: T,
        force: &mut Vec3<T>,
        dt: T,
    ) -> (Vec3<T>, bool) {
        let delta = c.overlap.max(T::ZERO);
        let a = (c.effective_radius * delta).sqrt();
        let mut f = rotate_into_tangent_plane(*force, c.normal);
        if c.approach_rate < T::ZERO {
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
        (capped, was_capped)
    }
}

impl<T: Real> TangentialLaw<T> for Mindlin<T> {
    #[inline(always)]
    fn tangential_force(
        &self,
        c: &Contact<T>,
        normal: &NormalResponse<T>,
        history: &mut TangentialHistory<T>,
        dt: T,
    ) -> SlotOutput<T> {
        let (value, capped) = self.step_capped(c, normal.force, &mut history.displacement, dt);
        // Energy of the stored elastic force F in the spring k_t:
        // |F|^2 / (2 k_t) (0 where k_t underflows to 0).
        let k = self.stiffness(c.overlap, c.effective_radius);
        let energy = if k > T::ZERO {
            history.displacement.norm_squared() / (T::TWO * k)
        } else {
            T::ZERO
        };
        SlotOutput {
            value,
            capped,
            elastic_energy: energy,
        }
    }

    #[inline(always)]
    fn coefficients(&self, c: &Contact<T>, _: &NormalResponse<T>) -> TangentialCoefficients<T> {
        let a = (c.effective_radius * c.overlap.max(T::ZERO)).sqrt();
        TangentialCoefficients {
            stiffness: self.stiffness_factor * a,
            damping: self.damping_factor * (c.effective_mass * a).sqrt(),
            friction: self.friction,
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::error::Error;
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
        let law = Mindlin::new(g, T::c(0.5), T::ZERO).unwrap();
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
        let damped = Mindlin::new(g, T::c(0.5), T::c(0.3)).unwrap();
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
            Mindlin::new(T::ZERO, T::ONE, T::ZERO),
            Err(ParamError::new(
                Error::OutOfDomain,
                "effective_shear_modulus"
            ))
        );
        assert_eq!(
            Mindlin::new(T::ONE, T::c(-0.1), T::ZERO),
            Err(ParamError::new(Error::OutOfDomain, "friction"))
        );
        assert_eq!(
            Mindlin::new(T::ONE, T::ONE, T::ONE),
            Err(ParamError::new(Error::OutOfDomain, "damping_fraction"))
        );
        assert_eq!(
            Mindlin::new(T::c(f64::NAN), T::ONE, T::ZERO),
            Err(ParamError::new(Error::NonFinite, "effective_shear_modulus"))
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
        let law = Mindlin::new(1e8, 10.0, 0.0).unwrap();
        // Unloading from delta_prev = 4e-6 to delta = 1e-6 in one step
        // (v_n = -3e-3 m/s, dt = 1e-3 s): a / a_prev = 1/2.
        let c = contact::<f64>(1e-6, -3e-3, [0.0; 3]);
        let mut h = Vec3::new(0.2, 0.0, 0.0);
        let f = law.step(&c, 1.0, &mut h, 1e-3);
        assert!((f.x - 0.1).abs() < 1e-15 && h == f);
        // Loading: no rescaling.
        let c = contact::<f64>(1e-6, 3e-3, [0.0; 3]);
        let mut h = Vec3::new(0.2, 0.0, 0.0);
        assert_eq!(law.step(&c, 1.0, &mut h, 1e-3).x, 0.2);
        // Unloaded to zero overlap: the stored force vanishes, no NaN.
        let c = contact::<f32>(0.0, -1.0, [1.0, 0.0, 0.0]);
        let mut h = Vec3::new(0.2f32, 0.0, 0.0);
        let f = Mindlin::new(1e8f32, 10.0, 0.0)
            .unwrap()
            .step(&c, 1.0, &mut h, 1e-3);
        assert_eq!(f, Vec3::ZERO);
        assert!(h.is_finite());
    }

    /// Drives a sticking contact (`G* = 1e8` Pa, `R* = 1e-3` m, `mu = 10`,
    /// `F_n = 1` N) through `cycles` closed cycles of overlap
    /// `delta = 1e-5 (1 + 0.5 sin wt)` m and tangential displacement
    /// `x = 1e-6 sin(wt + phase)` m, `steps` steps of 1 us per cycle,
    /// starting from a zero history at `x = 0`. Returns the work done on
    /// the contact (J, trapezoidal rule: the force is linear in the
    /// displacement over a step) at the end of each cycle, and the largest
    /// stored force (N) of each cycle.
    fn load_cycles<T: Real>(steps: usize, cycles: usize, phase: f64) -> ([f64; 64], [f64; 64]) {
        let law = Mindlin::new(T::c(1e8), T::c(10.0), T::ZERO).unwrap();
        let dt = 1e-6;
        let w = 2.0 * core::f64::consts::PI / (steps as f64);
        let delta = |k: usize| 1e-5 * (1.0 + 0.5 * (w * k as f64).sin());
        let x = |k: usize| 1e-6 * ((w * k as f64 + phase).sin() - phase.sin());
        let (mut work, mut biggest) = ([0.0; 64], [0.0; 64]);
        let (mut total, mut f_old) = (0.0, 0.0);
        let mut h = Vec3::ZERO;
        for k in 0..steps * cycles {
            let dx = x(k + 1) - x(k);
            let c = Contact {
                overlap: T::c(delta(k + 1)),
                normal: Vec3::new(T::ZERO, T::ZERO, T::ONE),
                approach_rate: T::c((delta(k + 1) - delta(k)) / dt),
                tangential_velocity: Vec3::new(T::c(dx / dt), T::ZERO, T::ZERO),
                effective_radius: T::c(1e-3),
                effective_mass: T::c(1e-3),
                ..Default::default()
            };
            let f = law.step(&c, T::ONE, &mut h, T::c(dt)).x.to_f64();
            total -= 0.5 * (f_old + f) * dx;
            f_old = f;
            let cycle = k / steps;
            biggest[cycle] = biggest[cycle].max(h.norm().to_f64());
            work[cycle] = total;
        }
        (work, biggest)
    }

    #[test]
    fn sticking_contact_under_cyclic_normal_load_creates_no_energy() {
        // Regression: with the stored force kept while the contact unloads
        // (the zeroed spec's form before), the phase pi/2 gained 6.4e-8 J
        // per cycle at any step (100 to 10000 steps per cycle) and the
        // stored force grew every cycle (0.15 N to 1.3 N in 20 cycles).
        for phase in [0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 4.7, 5.5] {
            for steps in [100, 1000] {
                let (work, biggest) = load_cycles::<f64>(steps, 40, phase);
                let (w32, _) = load_cycles::<f32>(steps, 40, phase);
                for (c, (w, w32)) in work.iter().zip(&w32).take(40).enumerate() {
                    // Rounding: the work terms are about 1e-8 J per cycle.
                    assert!(
                        *w >= -1e-20,
                        "phase {phase}, {steps} steps, cycle {c}: {w:e} J"
                    );
                    assert!(*w32 >= -1e-13, "f32, phase {phase}, cycle {c}: {w32:e} J");
                }
                // No ratchet: the largest stored force settles to a
                // periodic value instead of growing every cycle.
                let growth = biggest[39] - biggest[38];
                assert!(
                    growth <= 1e-6 * biggest[39],
                    "phase {phase}: {} N then {} N",
                    biggest[38],
                    biggest[39]
                );
            }
        }
    }
}
