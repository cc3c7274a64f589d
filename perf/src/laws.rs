//! The four law combinations of the report, their parameters, and every way
//! of evaluating them: the generic Rust model, the C descriptor (one call
//! per contact, batch), the hand-written C floor.

use crate::floor::{self, FloorFn, FloorParams};
use core::mem::MaybeUninit;
use demcontact::adhesion::linear::LinearAdhesion;
use demcontact::contact::{AdhesionLaw, Model, NormalLaw, RollingLaw, TangentialLaw, TwistingLaw};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::rolling::constant_torque::{ConstantTorque, RollingFriction};
use demcontact::rolling::epsd::Epsd;
use demcontact::tangential::mindlin::Mindlin;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::Real;
use demcontact_ffi::laws::{
    ConstantTorqueSpec, EpsdSpec, HertzSpec, LinearAdhesionSpec, MindlinSpec, ThorntonNingSpec,
    DC_HERTZ_DAMPING_CRITICAL_FRACTION, DC_NORMAL_HERTZ, DC_NORMAL_THORNTON_NING, DC_ROLLING_EPSD,
    DC_TANGENTIAL_MINDLIN,
};
use demcontact_ffi::model::{
    CoulombSpringSpec, LinearNormalSpec, ModelSpec, DC_NORMAL_LINEAR, DC_TANGENTIAL_LINEAR_COULOMB,
};
use demcontact_ffi::{CPrecision, Status};

/// A law combination of the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Law {
    /// Hertz (critical-fraction damping) alone: a normal force, no torques.
    Hertz,
    /// Linear spring-dashpot + incremental Coulomb spring.
    LinearCoulomb,
    /// Hertz (critical-fraction damping) + Mindlin.
    HertzMindlin,
    /// Hertz + Mindlin + EPSD rolling resistance (a history of its own).
    HertzMindlinRolling,
    /// Thornton-Ning (elastic-plastic, history) + Mindlin.
    ThorntonNingMindlin,
}

impl Law {
    /// Every combination, in report order.
    pub const ALL: [Law; 5] = [
        Law::Hertz,
        Law::LinearCoulomb,
        Law::HertzMindlin,
        Law::HertzMindlinRolling,
        Law::ThorntonNingMindlin,
    ];

    /// The benchmark group name.
    #[must_use]
    pub fn id(self) -> &'static str {
        match self {
            Law::Hertz => "hertz",
            Law::LinearCoulomb => "linear_coulomb",
            Law::HertzMindlin => "hertz_mindlin",
            Law::HertzMindlinRolling => "hertz_mindlin_rolling",
            Law::ThorntonNingMindlin => "thornton_ning_mindlin",
        }
    }

    /// The name in the report.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Law::Hertz => "Hertz alone",
            Law::LinearCoulomb => "linear + Coulomb",
            Law::HertzMindlin => "Hertz + Mindlin",
            Law::HertzMindlinRolling => "Hertz + Mindlin + rolling (EPSD)",
            Law::ThorntonNingMindlin => "Thornton-Ning + Mindlin",
        }
    }
}

/// Parameters (SI): glass-like spheres of radius 1 and 1.5 mm.
pub mod params {
    /// Linear normal stiffness (N/m).
    pub const LINEAR_K: f64 = 1e4;
    /// Normal damping fraction (linear and Hertz).
    pub const NORMAL_ZETA: f64 = 0.2;
    /// Coulomb spring stiffness (N/m).
    pub const SPRING_K: f64 = 5e3;
    /// Friction coefficient.
    pub const MU: f64 = 0.4;
    /// Tangential damping fraction.
    pub const TANGENTIAL_ZETA: f64 = 0.2;
    /// Effective Young's modulus (Pa).
    pub const E_STAR: f64 = 1e8;
    /// Effective shear modulus (Pa).
    pub const G_STAR: f64 = 4e7;
    /// Thornton-Ning yield pressure (Pa).
    pub const YIELD_PRESSURE: f64 = 2e6;
    /// EPSD: dimensionless rolling friction, normal stiffness (N/m),
    /// damping fraction, inertia factor.
    pub const EPSD: [f64; 4] = [0.1, 1e4, 0.3, 5.6];
    /// Constant-torque rolling resistance (not in the report's combinations;
    /// `benches/laws.rs`): rolling friction length (m), regularisation rate
    /// (1/s), inertia factor.
    pub const CONSTANT_TORQUE: [f64; 3] = [1e-5, 1.0, 0.4];
    /// Linear adhesion (`benches/laws.rs`): largest pull-off force (N),
    /// stiffness (N/m).
    pub const ADHESION: [f64; 2] = [1e-4, 10.0];
}

/// The laws as Rust values.
#[must_use]
pub fn linear<T: Real>() -> LinearSpringDashpot<T> {
    LinearSpringDashpot::new(T::c(params::LINEAR_K), T::c(params::NORMAL_ZETA), false).unwrap()
}
/// See [`linear`].
#[must_use]
pub fn spring<T: Real>() -> CoulombSpring<T> {
    CoulombSpring::new(
        T::c(params::SPRING_K),
        T::c(params::MU),
        T::c(params::TANGENTIAL_ZETA),
    )
    .unwrap()
}
/// See [`linear`].
#[must_use]
pub fn hertz<T: Real>() -> Hertz<T> {
    Hertz::new(
        T::c(params::E_STAR),
        HertzDamping::CriticalFraction(T::c(params::NORMAL_ZETA)),
        false,
    )
    .unwrap()
}
/// See [`linear`].
#[must_use]
pub fn mindlin<T: Real>() -> Mindlin<T> {
    Mindlin::new(
        T::c(params::G_STAR),
        T::c(params::MU),
        T::c(params::TANGENTIAL_ZETA),
    )
    .unwrap()
}
/// See [`linear`].
#[must_use]
pub fn epsd<T: Real>() -> Epsd<T> {
    let [mu, k, eta, kappa] = params::EPSD;
    Epsd::new(T::c(mu), T::c(k), T::c(eta), T::c(kappa)).unwrap()
}
/// See [`linear`].
#[must_use]
pub fn thornton_ning<T: Real>() -> ThorntonNing<T> {
    ThorntonNing::new(T::c(params::E_STAR), T::c(params::YIELD_PRESSURE), None).unwrap()
}

/// See [`linear`].
#[must_use]
pub fn constant_torque<T: Real>() -> ConstantTorque<T> {
    let [length, rate, inertia] = params::CONSTANT_TORQUE;
    ConstantTorque::new(
        RollingFriction::Length(T::c(length)),
        T::c(rate),
        T::c(inertia),
    )
    .unwrap()
}
/// See [`linear`].
#[must_use]
pub fn linear_adhesion<T: Real>() -> LinearAdhesion<T> {
    let [max_force, k] = params::ADHESION;
    LinearAdhesion::new(T::c(max_force), T::c(k)).unwrap()
}

/// The descriptor spec of a law combination.
#[must_use]
pub fn spec<T: Real>(law: Law) -> ModelSpec<T> {
    let (n, t, r) = match law {
        Law::Hertz => (DC_NORMAL_HERTZ, 0, 0),
        Law::LinearCoulomb => (DC_NORMAL_LINEAR, DC_TANGENTIAL_LINEAR_COULOMB, 0),
        Law::HertzMindlin => (DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, 0),
        Law::HertzMindlinRolling => (DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, DC_ROLLING_EPSD),
        Law::ThorntonNingMindlin => (DC_NORMAL_THORNTON_NING, DC_TANGENTIAL_MINDLIN, 0),
    };
    slots_spec(n, t, r, 0)
}

/// The descriptor spec selecting the laws `normal`, `tangential`, `rolling`
/// and `adhesion` (`DC_*` codes, 0 for none), every law's parameters from
/// [`params`].
#[must_use]
pub fn slots_spec<T: Real>(
    normal: u32,
    tangential: u32,
    rolling: u32,
    adhesion: u32,
) -> ModelSpec<T> {
    let [mu_r, k_r, eta, kappa] = params::EPSD;
    let [length, rate, inertia] = params::CONSTANT_TORQUE;
    let [max_force, k_a] = params::ADHESION;
    // Every field is set today; the update keeps this compiling when the
    // descriptor gains a slot (a twisting law), which then stays unused.
    #[allow(clippy::needless_update)]
    ModelSpec::<T> {
        normal_law: normal,
        tangential_law: tangential,
        rolling_law: rolling,
        adhesion_law: adhesion,
        linear_normal: LinearNormalSpec {
            stiffness: T::c(params::LINEAR_K),
            damping_fraction: T::c(params::NORMAL_ZETA),
            clamp: 0,
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: T::c(params::SPRING_K),
            friction: T::c(params::MU),
            damping_fraction: T::c(params::TANGENTIAL_ZETA),
        },
        hertz: HertzSpec {
            effective_modulus: T::c(params::E_STAR),
            damping_form: DC_HERTZ_DAMPING_CRITICAL_FRACTION,
            damping_parameter: T::c(params::NORMAL_ZETA),
            clamp: 0,
        },
        thornton_ning: ThorntonNingSpec {
            effective_modulus: T::c(params::E_STAR),
            yield_pressure: T::c(params::YIELD_PRESSURE),
            max_plastic_overlap: T::ZERO,
        },
        mindlin: MindlinSpec {
            effective_shear_modulus: T::c(params::G_STAR),
            friction: T::c(params::MU),
            damping_fraction: T::c(params::TANGENTIAL_ZETA),
            rescale: 0,
        },
        epsd: EpsdSpec {
            rolling_friction: T::c(mu_r),
            normal_stiffness: T::c(k_r),
            damping_fraction: T::c(eta),
            inertia_factor: T::c(kappa),
        },
        constant_torque: ConstantTorqueSpec {
            rolling_friction: T::c(length),
            dimensionless: 0,
            regularisation_rate: T::c(rate),
            inertia_factor: T::c(inertia),
        },
        linear_adhesion: LinearAdhesionSpec {
            max_force: T::c(max_force),
            stiffness: T::c(k_a),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// The floor's constants, taken from the prepared Rust laws.
#[must_use]
pub fn floor_params<T: Real>() -> FloorParams<T> {
    let (l, s, h, m, e, tn) = (
        linear::<T>(),
        spring::<T>(),
        hertz::<T>(),
        mindlin::<T>(),
        epsd::<T>(),
        thornton_ning::<T>(),
    );
    FloorParams {
        lin_k: l.stiffness,
        lin_df: l.damping_factor,
        cs_k: s.stiffness,
        cs_k_inv: T::ONE / s.stiffness,
        cs_mu: s.friction,
        cs_df: s.damping_factor,
        hz_sf: h.stiffness_factor,
        hz_df: h.damping_factor,
        md_sf: m.stiffness_factor,
        md_df: m.damping_factor,
        md_mu: m.friction,
        ep_mu: e.rolling_friction,
        ep_sf: e.stiffness_factor,
        ep_df: e.damping_factor,
        tn_e: tn.effective_modulus,
        tn_ys: tn.yield_strain,
        tn_yff: tn.yield_force_factor,
        tn_pf: tn.plastic_factor,
        tn_sf: tn.stiffness_factor,
        tn_max: tn.max_plastic_overlap,
        lin_clamp: l.clamp,
        hz_clamp: h.clamp,
        md_rescale: 1,
        pad: 0,
    }
}

/// Something done with the generic Rust model of a law combination (the
/// models have different types).
pub trait WithModel<T: Real> {
    /// The result.
    type Out;
    /// Uses the model.
    fn with<No, Tg, Ro, Tw, Ad>(self, model: Model<No, Tg, Ro, Tw, Ad>) -> Self::Out
    where
        No: NormalLaw<T> + 'static,
        Tg: TangentialLaw<T> + 'static,
        Ro: RollingLaw<T> + 'static,
        Tw: TwistingLaw<T> + 'static,
        Ad: AdhesionLaw<T> + 'static;
}

/// Calls `f` with the generic Rust model of `law`.
pub fn rust_model<T: Real, F: WithModel<T>>(law: Law, f: F) -> F::Out {
    match law {
        Law::Hertz => f.with(Model {
            normal: hertz::<T>(),
            tangential: (),
            rolling: (),
            twisting: (),
            adhesion: (),
        }),
        Law::LinearCoulomb => f.with(Model {
            normal: linear::<T>(),
            tangential: spring::<T>(),
            rolling: (),
            twisting: (),
            adhesion: (),
        }),
        Law::HertzMindlin => f.with(Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: (),
            twisting: (),
            adhesion: (),
        }),
        Law::HertzMindlinRolling => f.with(Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: epsd::<T>(),
            twisting: (),
            adhesion: (),
        }),
        Law::ThorntonNingMindlin => f.with(Model {
            normal: thornton_ning::<T>(),
            tangential: mindlin::<T>(),
            rolling: (),
            twisting: (),
            adhesion: (),
        }),
    }
}

/// What the report needs of a precision beyond the C ABI's own
/// [`CPrecision`] (whose methods `T::dc_model_prepare`,
/// `T::dc_model_evaluate_pair`, `T::dc_model_evaluate_pairs` and type
/// `T::Model` the benchmarks call): its name and its hand-written C floors.
pub trait Precision: CPrecision {
    /// "f64" or "f32".
    const NAME: &'static str;
    /// The floor of a law, plain or with the kernel's checks.
    fn floor_fn(law: Law, checked: bool) -> FloorFn<Self>;

    /// `dc_model_prepare[_f32]` of `spec` (`Self::dc_model_prepare`);
    /// panics on a bad spec (the report's specs are fixed and valid).
    #[must_use]
    fn prepare(spec: &ModelSpec<Self>) -> Self::Model {
        let mut m = MaybeUninit::<Self::Model>::zeroed();
        // SAFETY: `spec` is a reference (a valid, aligned `dc_model_spec`),
        // `m.as_mut_ptr()` local model storage the call may overwrite, and
        // `bad_field` NULL, which `dc_model_prepare` accepts (written only
        // "if `bad_field` is not NULL", include/demcontact.h).
        let s = unsafe { Self::dc_model_prepare(spec, m.as_mut_ptr(), core::ptr::null_mut()) };
        assert_eq!(s, Status::Ok);
        // SAFETY: on `DC_STATUS_OK`, `dc_model_prepare` has written the
        // whole model (every byte defined: `dc_model` in
        // include/demcontact.h), and the storage was zeroed before the call.
        unsafe { m.assume_init() }
    }
}

impl Precision for f64 {
    const NAME: &'static str = "f64";
    fn floor_fn(law: Law, checked: bool) -> FloorFn<f64> {
        match (law, checked) {
            (Law::Hertz, false) => floor::floor_hertz_f64,
            (Law::Hertz, true) => floor::floor_hertz_f64_checked,
            (Law::LinearCoulomb, false) => floor::floor_linear_coulomb_f64,
            (Law::HertzMindlin, false) => floor::floor_hertz_mindlin_f64,
            (Law::HertzMindlinRolling, false) => floor::floor_hertz_mindlin_rolling_f64,
            (Law::ThorntonNingMindlin, false) => floor::floor_thornton_ning_mindlin_f64,
            (Law::LinearCoulomb, true) => floor::floor_linear_coulomb_f64_checked,
            (Law::HertzMindlin, true) => floor::floor_hertz_mindlin_f64_checked,
            (Law::HertzMindlinRolling, true) => floor::floor_hertz_mindlin_rolling_f64_checked,
            (Law::ThorntonNingMindlin, true) => floor::floor_thornton_ning_mindlin_f64_checked,
        }
    }
}

impl Precision for f32 {
    const NAME: &'static str = "f32";
    fn floor_fn(law: Law, checked: bool) -> FloorFn<f32> {
        match (law, checked) {
            (Law::Hertz, false) => floor::floor_hertz_f32,
            (Law::Hertz, true) => floor::floor_hertz_f32_checked,
            (Law::LinearCoulomb, false) => floor::floor_linear_coulomb_f32,
            (Law::HertzMindlin, false) => floor::floor_hertz_mindlin_f32,
            (Law::HertzMindlinRolling, false) => floor::floor_hertz_mindlin_rolling_f32,
            (Law::ThorntonNingMindlin, false) => floor::floor_thornton_ning_mindlin_f32,
            (Law::LinearCoulomb, true) => floor::floor_linear_coulomb_f32_checked,
            (Law::HertzMindlin, true) => floor::floor_hertz_mindlin_f32_checked,
            (Law::HertzMindlinRolling, true) => floor::floor_hertz_mindlin_rolling_f32_checked,
            (Law::ThorntonNingMindlin, true) => floor::floor_thornton_ning_mindlin_f32_checked,
        }
    }
}
