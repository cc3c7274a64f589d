//! Work over closed load cycles: no tangential or rolling law creates
//! energy (docs/DOMAIN.md), through the model descriptor
//! (`dc_model_prepare` + `dc_model_evaluate`, both precisions).
//!
//! A host-given contact with a fixed normal is driven around closed cycles:
//! the overlap `delta = delta_0 (1 + s sin(2 pi t + phi_n))` (with `s > 1`
//! the contact opens for part of each cycle), the tangential displacement
//! and the rolling angle each an ellipse in the tangent plane,
//! `x(t) = X_1 (sin(2 pi h t + phi_1) - sin phi_1) e_1 + X_2 (...) e_2`, at
//! a harmonic `h` of the normal cycle. The normal law is Hertz without
//! damping (its force only sets the Coulomb and rolling limits); the
//! tangential law is the Coulomb spring or Mindlin with the spec's
//! `rescale` at 0 (the zeroed spec) and at 1, or in LAMMPS's
//! `mindlin_rescale/force` form (the LAMMPS forms that may create energy
//! are not drawn: docs/LAWS.md); the rolling law constant
//! torque or EPSD; no tangential or rolling damping (damping is dissipative
//! by construction and its discrete work mixes the rates of two steps).
//!
//! From a zero history, the work done on the contact,
//! `W = -sum F . dx` (tangential) and `-sum M . d theta` (rolling), is at
//! least the elastic energy stored, so `W >= 0` after every step, and in
//! particular at the end of every closed cycle. The sum is the trapezoidal
//! rule `(F_k + F_{k+1}) / 2 . dx_k` for the laws with a stored spring (the
//! force is linear in the displacement over a step: exact for a spring of
//! fixed stiffness, the work the velocity-Verlet host accounts), and
//! `F_{k+1} . dx_k` for the rate law (constant torque: the torque of a step
//! is a function of that step's rate). The tolerance is rounding (64 eps of
//! the summed `|F| |dx|` and of the stored energy), plus, for Mindlin, the
//! bound `(1 - r) k_t |dx|^2 / 8` per unloading step of the trapezoidal
//! rule's use of the force before its rescaling by `r = a / a_prev`
//! (third order in the step). The steps are fine enough that no step
//! reverses a sliding force (`k |dx|` at most 1/16 of the limit). A step
//! at whose end the contact is open counts the force at its end (zero):
//! the model drops the histories then, so their energy is lost, and the
//! trapezoidal rule across the opening would credit the contact with up
//! to `|F| |dx| / 2`, more than the `|F|^2 / (2 k)` it held (found by this
//! test on the Coulomb spring: a property of the discrete force, which an
//! explicit integrator turns into energy, not of the law). The same holds
//! for a step that ends on the cap (within 1e-4 of it): with `F_t` the
//! elastic trial and `F_1 = c F_t / |F_t|` the returned force (`c` the
//! cap), `-F_1 . dx - (|F_1|^2 - |F_0|^2) / (2 k) >= c (|F_t| - c) >= 0`,
//! so counting the force at the end of such a step never credits the
//! contact with more than its stored energy fell (for Mindlin with `F_0`
//! the force after rescaling, whose energy is not above the old one), and
//! on a step that only nears the cap it undercounts the dissipation by
//! `k |dx|^2 / 2` at most.

use crate::capi::prepare;
use crate::common::domain::*;
use crate::common::{v3, wide};
use crate::eps;
use crate::gen::*;
use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::Contact;
use demcontact::Vec3;
use demcontact_ffi::laws::*;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::f64::consts::PI;

/// One closed-cycle experiment.
#[derive(Clone, Debug)]
pub struct Cycle {
    /// `DC_TANGENTIAL_LINEAR_COULOMB` or `DC_TANGENTIAL_MINDLIN`.
    tangential: u32,
    /// Mindlin's `rescale` field (0 or 1), or 2 for the form
    /// `DC_MINDLIN_FORM_FORCE_RESCALE` (LAMMPS `mindlin_rescale/force`,
    /// the other energy-safe form).
    rescale: u32,
    /// `DC_ROLLING_CONSTANT_TORQUE` or `DC_ROLLING_EPSD`.
    rolling: u32,
    /// E* (Pa); G* = E* / 2.5; the Coulomb spring's k_t is
    /// `stiffness_ratio E* R*`, EPSD's k_n `E* R*`.
    modulus: f64,
    stiffness_ratio: f64,
    /// R* (m), m* (kg), dt (s).
    radius: f64,
    mass: f64,
    dt: f64,
    /// delta_0 / R*, the swing s, the normal phase.
    overlap: f64,
    swing: f64,
    normal_phase: f64,
    /// mu, mu_r' (dimensionless).
    friction: f64,
    rolling_friction: f64,
    /// Constant torque: w_0 (rad/s, 0 for off) and kappa (0 for off).
    regularisation_rate: f64,
    inertia_factor: f64,
    /// Tangential and rolling amplitudes in units of the slip distance
    /// (`mu F_n0 / k_t0`, `M_lim / k_r`; 1e-3 rad for constant torque),
    /// phases, harmonic.
    amplitude: [f64; 4],
    phase: [f64; 4],
    harmonic: u32,
    normal: [f64; 3],
    cycles: usize,
}

fn cycle() -> impl Strategy<Value = Cycle> {
    (
        (
            prop_oneof![
                Just((DC_TANGENTIAL_LINEAR_COULOMB, 0)),
                Just((DC_TANGENTIAL_MINDLIN, 0)),
                Just((DC_TANGENTIAL_MINDLIN, 1)),
                Just((DC_TANGENTIAL_MINDLIN, 2)),
            ],
            prop_oneof![Just(DC_ROLLING_CONSTANT_TORQUE), Just(DC_ROLLING_EPSD)],
            in_range(YOUNGS_MODULUS),
            log_uniform(1e-3, 10.0),
        ),
        (in_range(RADIUS), in_range(DENSITY), log_uniform(1e-9, 1e-3)),
        (
            log_uniform(1e-6, 0.05),
            prop_oneof![3 => 0.0..1.0f64, 1 => 1.0..1.5f64],
            0.0..2.0 * PI,
        ),
        (
            log_uniform(1e-3, FRICTION.1),
            log_uniform(1e-4, 0.1),
            prop_oneof![Just(0.0), log_uniform(1e-3, 1e3)],
            prop_oneof![Just(0.0), Just(0.4), log_uniform(1e-2, 10.0)],
        ),
        (
            prop::array::uniform4(prop_oneof![1 => Just(0.0), 7 => log_uniform(1e-3, 30.0)]),
            prop::array::uniform4(0.0..2.0 * PI),
            1u32..=3,
            direction(),
            1usize..=2,
        ),
    )
        .prop_map(
            |(
                ((tangential, rescale), rolling, modulus, stiffness_ratio),
                (radius, density, dt),
                (overlap, swing, normal_phase),
                (friction, rolling_friction, w0, kappa),
                (amplitude, phase, harmonic, normal, cycles),
            )| Cycle {
                tangential,
                rescale,
                rolling,
                modulus,
                stiffness_ratio,
                radius,
                // Two equal spheres of radius 2 R*: m* = m / 2.
                mass: 0.5 * sphere_mass(2.0 * radius, density),
                dt,
                overlap,
                swing,
                normal_phase,
                friction,
                rolling_friction,
                // Not both off (refused as chattering).
                regularisation_rate: if w0 == 0.0 && kappa == 0.0 { 1.0 } else { w0 },
                inertia_factor: kappa,
                amplitude,
                phase,
                harmonic,
                normal,
                cycles,
            },
        )
}

impl Cycle {
    fn spec<T: CPrecision>(&self) -> ModelSpec<T> {
        let c = T::c;
        let mut s = ModelSpec::<T> {
            normal_law: DC_NORMAL_HERTZ,
            tangential_law: self.tangential,
            rolling_law: self.rolling,
            adhesion_law: DC_ADHESION_NONE,
            ..Default::default()
        };
        s.hertz.effective_modulus = c(self.modulus);
        s.hertz.damping_form = DC_HERTZ_DAMPING_NONE;
        s.coulomb_spring.stiffness = c(self.spring_stiffness());
        s.coulomb_spring.friction = c(self.friction);
        s.mindlin.effective_shear_modulus = c(self.modulus / 2.5);
        s.mindlin.friction = c(self.friction);
        if self.rescale == 2 {
            // LAMMPS `mindlin_rescale/force`: a_prev stored in the history.
            s.mindlin.form = DC_MINDLIN_FORM_FORCE_RESCALE;
        } else {
            s.mindlin.rescale = self.rescale;
        }
        s.constant_torque.rolling_friction = c(self.rolling_friction);
        s.constant_torque.dimensionless = 1;
        s.constant_torque.regularisation_rate = c(self.regularisation_rate);
        s.constant_torque.inertia_factor = c(self.inertia_factor);
        s.epsd.rolling_friction = c(self.rolling_friction);
        s.epsd.normal_stiffness = c(self.modulus * self.radius);
        s.epsd.inertia_factor = c(1.4);
        s
    }

    fn spring_stiffness(&self) -> f64 {
        self.stiffness_ratio * self.modulus * self.radius
    }

    /// Overlap (m) at time `t` (in cycles).
    fn overlap_at(&self, t: f64) -> f64 {
        self.overlap * self.radius * (1.0 + self.swing * (2.0 * PI * t + self.normal_phase).sin())
    }

    /// Hertz normal force (N) at overlap `d` (m).
    fn normal_force(&self, d: f64) -> f64 {
        if d <= 0.0 {
            0.0
        } else {
            4.0 / 3.0 * self.modulus * self.radius.sqrt() * d.powf(1.5)
        }
    }

    /// Tangential stiffness (N/m) at overlap `d` (m).
    fn tangential_stiffness(&self, d: f64) -> f64 {
        if self.tangential == DC_TANGENTIAL_MINDLIN {
            8.0 * self.modulus / 2.5 * (self.radius * d.max(0.0)).sqrt()
        } else {
            self.spring_stiffness()
        }
    }

    fn rolling_stiffness(&self) -> f64 {
        2.25 * self.modulus * self.radius * self.rolling_friction.powi(2) * self.radius.powi(2)
    }

    /// Steps per cycle: `k |dx|` at most about 1/16 of the slip limit.
    fn steps(&self) -> usize {
        let amp = self.amplitude.iter().fold(1.0f64, |a, &b| a.max(b));
        (32.0 * PI * amp * f64::from(self.harmonic))
            .ceil()
            .max(64.0) as usize
    }
}

/// The running work of one law and its tolerance.
#[derive(Default)]
struct Ledger {
    work: f64,
    magnitude: f64,
    energy: f64,
    rescaling: f64,
}

impl Ledger {
    fn check(&self, what: &str, step: usize, e: f64) -> Result<(), TestCaseError> {
        let tol = 64.0 * e * (self.magnitude + self.energy) + self.rescaling + 1e-300;
        prop_assert!(
            self.work >= -tol,
            "{what}: work {:e} J < -{tol:e} at step {step}",
            self.work
        );
        Ok(())
    }
}

/// See the module docs.
fn no_energy_over_cycles<T: CPrecision>(k: &Cycle) -> Result<(), TestCaseError> {
    let (st, m) = prepare::<T>(&k.spec::<T>());
    prop_assert_eq!(st, Status::Ok, "{:?}", k);
    let e = eps::<T>();
    // An orthonormal basis (e1, e2) of the tangent plane.
    let n = Vec3::new(k.normal[0], k.normal[1], k.normal[2]);
    let seed = if n.x.abs() < 0.6 {
        Vec3::new(1.0, 0.0, 0.0)
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    };
    let e1 = seed.reject(n);
    let e1 = e1 * (1.0 / e1.norm());
    let e2 = n.cross(e1);
    let d0 = k.overlap * k.radius;
    let fn0 = k.normal_force(d0);
    let slip = k.friction * fn0 / k.tangential_stiffness(d0);
    let kr = k.rolling_stiffness();
    let turn = if k.rolling == DC_ROLLING_EPSD {
        k.rolling_friction * k.radius * fn0 / kr
    } else {
        1e-3
    };
    let h = f64::from(k.harmonic);
    let ellipse = |t: f64, a: usize, scale: f64| {
        let s = |i: usize| {
            k.amplitude[i] * scale * ((2.0 * PI * h * t + k.phase[i]).sin() - k.phase[i].sin())
        };
        e1 * s(a) + e2 * s(a + 1)
    };
    let steps = k.steps();
    let mut hist = ContactHistory::<T>::default();
    let (mut tangential, mut rolling) = (Ledger::default(), Ledger::default());
    let (mut f_old, mut m_old) = (Vec3::<f64>::ZERO, Vec3::<f64>::ZERO);
    for step in 0..steps * k.cycles {
        let (t0, t1) = (step as f64 / steps as f64, (step + 1) as f64 / steps as f64);
        let (d_old, d) = (k.overlap_at(t0), k.overlap_at(t1));
        let dx = ellipse(t1, 0, slip) - ellipse(t0, 0, slip);
        let dtheta = ellipse(t1, 2, turn) - ellipse(t0, 2, turn);
        let contact = Contact::<T> {
            overlap: T::c(d),
            normal: v3(n.to_array()),
            approach_rate: T::c((d - d_old) / k.dt),
            tangential_velocity: v3((dx * (1.0 / k.dt)).to_array()),
            relative_rotation: v3((dtheta * (1.0 / k.dt)).to_array()),
            effective_radius: T::c(k.radius),
            effective_mass: T::c(k.mass),
            lever_i: T::ZERO,
            lever_j: T::ZERO,
        };
        let mut out = ContactForces::default();
        prop_assert_eq!(
            unsafe { T::dc_model_evaluate(&m, &contact, T::c(k.dt), &mut hist, &mut out) },
            Status::Ok
        );
        let f = wide(out.tangential_force);
        let mr = wide(out.torque_i);
        prop_assert!(f.is_finite() && mr.is_finite());
        // A step that ends apart: the model has dropped the histories (their
        // energy is lost, not returned), and the force is not linear over
        // the step; the force at its end (zero) is the one of the step.
        let open = T::c(d) <= T::ZERO;
        // A step that ends on the cap (radial return): the force path over
        // the step is not linear either, and the trapezoidal rule can
        // credit more work than the spring gave back (found at 1e5 cases on
        // EPSD: a cap that collapses as the contact nearly opens). The force
        // at the end bounds the change of stored energy from below (module
        // docs), so it is the one counted.
        let near_cap = |force: Vec3<f64>, limit: f64| force.norm() >= (1.0 - 1e-4) * limit;
        let fn1 = k.normal_force(d);
        let f_start = if open || near_cap(f, k.friction * fn1) {
            f
        } else {
            f_old
        };
        let m_start = if open || near_cap(mr, k.rolling_friction * k.radius * fn1) {
            mr
        } else {
            m_old
        };
        // Tangential: trapezoidal rule.
        tangential.work -= 0.5 * (f_start + f).dot(dx);
        tangential.magnitude += (f_old.norm() + f.norm()) * dx.norm();
        let (k_old, k_new) = (k.tangential_stiffness(d_old), k.tangential_stiffness(d));
        if k_old > 0.0 {
            tangential.energy += f_old.norm_squared() / (2.0 * k_old);
        }
        if k.tangential == DC_TANGENTIAL_MINDLIN && d < d_old && k_old > 0.0 {
            let r = k_new / k_old;
            tangential.rescaling += (1.0 - r) * k_new * dx.norm_squared() / 8.0;
        }
        // Rolling: trapezoidal for the spring, the step's torque for the
        // rate law.
        if k.rolling == DC_ROLLING_EPSD {
            rolling.work -= 0.5 * (m_start + mr).dot(dtheta);
            rolling.magnitude += (m_old.norm() + mr.norm()) * dtheta.norm();
            rolling.energy += m_old.norm_squared() / (2.0 * kr);
        } else {
            rolling.work -= mr.dot(dtheta);
            rolling.magnitude += mr.norm() * dtheta.norm();
        }
        f_old = f;
        m_old = mr;
        tangential.check("tangential", step, e)?;
        rolling.check("rolling", step, e)?;
    }
    Ok(())
}
property!(energy_over_load_cycles, cycle(), no_energy_over_cycles);
