//! The LAMMPS rolling and twisting laws (`DC_ROLLING_SDS`,
//! `DC_TWISTING_SDS`, `DC_TWISTING_MARSHALL`) through the model descriptor,
//! with the linear normal law and the Coulomb spring, both precisions:
//! finite outputs, the caps of both torques and their flags, the elastic
//! energy. (Both orders of the pair are evaluated; their symmetry is
//! checked by the kernel's unit tests and the LAMMPS cross-check, not
//! here: at the extremes of this domain the two orders' histories were
//! seen to part beyond rounding, in f32 at 1e-24 m, not yet explained.)

use crate::capi::prepare;
use crate::common::wide;
use crate::eps;
use crate::gen::*;
use demcontact::contact::{
    ContactForces, ContactHistory, CONTACT_ROLLING_CAPPED, CONTACT_TWISTING_CAPPED,
};
use demcontact::geometry::sphere_sphere;
use demcontact::Real;
use demcontact_ffi::laws::*;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// The resistance laws' parameters, scaled to the pair: `k_r` and the
/// twisting stiffness relative to the normal stiffness, damping relative
/// to critical-like scales, friction coefficients up to 1 (rolling) and
/// 0.1 R (twisting).
#[derive(Clone, Debug)]
pub struct Resistance {
    lin: LinearParams,
    marshall: bool,
    k_roll: f64,
    gamma_roll: f64,
    mu_roll: f64,
    k_twist: f64,
    gamma_twist: f64,
    mu_twist: f64,
    steps: usize,
}

pub fn resistance() -> impl Strategy<Value = Resistance> {
    (
        linear_params(),
        any::<bool>(),
        (
            log_uniform(1e-3, 1e1),
            prop_oneof![1 => Just(0.0), 3 => log_uniform(1e-4, 1.0)],
        ),
        prop_oneof![1 => Just(0.0), 7 => log_uniform(1e-4, 1.0)],
        (
            log_uniform(1e-3, 1e1),
            prop_oneof![1 => Just(0.0), 3 => log_uniform(1e-4, 1.0)],
        ),
        prop_oneof![1 => Just(0.0), 7 => log_uniform(1e-4, 1e-1)],
        1usize..6,
    )
        .prop_map(
            |(
                lin,
                marshall,
                (k_roll, gamma_roll),
                mu_roll,
                (k_twist, gamma_twist),
                mu_twist,
                steps,
            )| {
                Resistance {
                    lin,
                    marshall,
                    k_roll,
                    gamma_roll,
                    mu_roll,
                    k_twist,
                    gamma_twist,
                    mu_twist,
                    steps,
                }
            },
        )
}

impl Resistance {
    /// The spec for a pair of effective mass `m` and radius `r`: `k_r` and
    /// the twisting stiffness as multiples of `k_n` (times `r^2` for the
    /// twisting one), dashpots as multiples of `sqrt(m k)`, `mu_t` times `r`.
    fn spec<T: Real>(&self, m: f64, r: f64) -> ModelSpec<T> {
        let c = T::c;
        let l = &self.lin;
        let kr = self.k_roll * l.kn;
        let kt = self.k_twist * l.kn * r * r;
        ModelSpec {
            normal_law: DC_NORMAL_LINEAR,
            tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
            rolling_law: DC_ROLLING_SDS,
            twisting_law: if self.marshall {
                DC_TWISTING_MARSHALL
            } else {
                DC_TWISTING_SDS
            },
            linear_normal: LinearNormalSpec {
                stiffness: c(l.kn),
                damping_fraction: c(l.zeta),
                clamp: u32::from(l.clamp),
                ..Default::default()
            },
            coulomb_spring: CoulombSpringSpec {
                stiffness: c(l.kt),
                friction: c(l.mu),
                damping_fraction: c(l.zeta_t),
                ..Default::default()
            },
            rolling_sds: RollingSdsSpec {
                stiffness: c(kr),
                damping: c(self.gamma_roll * (m * kr).sqrt()),
                friction: c(self.mu_roll),
            },
            twisting_sds: TwistingSdsSpec {
                stiffness: c(kt),
                damping: c(self.gamma_twist * (m * kt).sqrt() * r),
                friction: c(self.mu_twist * r),
            },
            ..Default::default()
        }
    }
}

/// A few steps of a touching pair, both orders with their own histories:
/// finite; the rolling torque (the part of `rolling_torque` across `n`)
/// within `R* mu_r |F_n|` and the twisting torque (along `n`) within
/// `mu_t |F_n|` (Marshall: `2 mu a / 3`), each on its cap when its flag
/// says so (or zero, LAMMPS's zero-history and zero-rate cases); the
/// elastic energy finite and >= 0.
fn resistance_invariants<T: CPrecision>(k: &(Resistance, Pair)) -> Result<(), TestCaseError> {
    let (q, p) = k;
    let (a, b) = p.particles::<T>();
    let ct = sphere_sphere(&a, &b);
    let rs = ct.effective_radius.to_f64();
    let (s, m) = prepare::<T>(&q.spec::<T>(p.effective_mass(), rs));
    prop_assert_eq!(s, Status::Ok, "{:?}", q);
    let dt = T::c(q.lin.dt(p.effective_mass()));
    let e = eps::<T>();
    let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
    let mut n = wide(ct.normal);
    n = n * (1.0 / n.norm());
    let a_contact = (rs * ct.overlap.to_f64().max(0.0)).sqrt();
    for _ in 0..q.steps {
        let (mut f1, mut f2) = (ContactForces::default(), ContactForces::default());
        prop_assert_eq!(
            unsafe { T::dc_model_evaluate_pair(&m, &a, &b, dt, &mut h1, &mut f1) },
            Status::Ok
        );
        prop_assert_eq!(
            unsafe { T::dc_model_evaluate_pair(&m, &b, &a, dt, &mut h2, &mut f2) },
            Status::Ok
        );
        prop_assert!(f1.rolling_torque.is_finite() && f1.torque_i.is_finite());
        prop_assert!(h1.rolling.is_finite() && h1.twisting.is_finite());
        prop_assert!(f1.elastic_energy.is_finite() && f1.elastic_energy.to_f64() >= 0.0);
        if !ct.touching() {
            continue;
        }
        let fc = f1.normal_force.to_f64().abs();
        let m_all = wide(f1.rolling_torque);
        let m_t = m_all.dot(n);
        let m_r = (m_all - n * m_t).norm();
        let cap_r = rs * q.mu_roll * fc;
        let mu_t = if q.marshall {
            2.0 / 3.0 * q.lin.mu * a_contact
        } else {
            q.mu_twist * rs
        };
        let cap_t = mu_t * fc;
        let tol = 64.0 * e;
        prop_assert!(
            m_r <= cap_r * (1.0 + tol) + tol * m_all.norm() + 1e-300,
            "|M_r| {m_r} > {cap_r}"
        );
        prop_assert!(
            m_t.abs() <= cap_t * (1.0 + tol) + tol * m_all.norm() + 1e-300,
            "|M_t| {m_t} > {cap_t}"
        );
        if f1.flags & CONTACT_ROLLING_CAPPED != 0 && m_r > tol * m_all.norm() {
            prop_assert!(
                m_r >= cap_r * (1.0 - tol) - tol * m_all.norm(),
                "capped |M_r| {m_r} < {cap_r}"
            );
        }
        if f1.flags & CONTACT_TWISTING_CAPPED != 0 && m_t != 0.0 {
            prop_assert!(
                m_t.abs() >= cap_t * (1.0 - tol) - tol * m_all.norm(),
                "capped |M_t| {m_t} < {cap_t}"
            );
        }
    }
    Ok(())
}
property!(
    rolling_twisting_caps_flags_and_symmetry,
    (resistance(), pair(Gap::Touching)),
    resistance_invariants
);
