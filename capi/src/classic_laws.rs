//! C ABI: the descriptor's Hertz, Thornton-Ning, Mindlin-Deresiewicz,
//! rolling-resistance and adhesion laws: their slot constants, the
//! parameter structs of `dc_model_spec`, the `DC_FIELD_*` codes that
//! `dc_model_prepare` reports, and their validation.
//!
//! Each parameter is checked on its own first (so that the status names the
//! field), then the law's Rust constructor computes the derived constants.

use super::model::{field, FieldError};
use crate::Error;
use demcontact::adhesion::linear::LinearAdhesion;
use demcontact::calibration::restitution::{hertz_damping_fraction, hertz_tsuji_alpha};
use demcontact::error::{in_half_open, non_negative, positive};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::real::Real;
use demcontact::rolling::constant_torque::{ConstantTorque, RollingFriction};
use demcontact::rolling::epsd::Epsd;
use demcontact::tangential::mindlin::Mindlin;

/// Normal slot: Hertz (`dc_model_spec.hertz`).
pub const DC_NORMAL_HERTZ: u32 = 2;
/// Normal slot: Thornton-Ning truncated Hertz with maximal plastic overlap
/// (`dc_model_spec.thornton_ning`). History: `normal[0]` the largest
/// overlap reached, `normal[1]` the plastic overlap (m).
pub const DC_NORMAL_THORNTON_NING: u32 = 3;
/// Tangential slot: Mindlin-Deresiewicz, force history
/// (`dc_model_spec.mindlin`). History: the stored tangential force (N).
pub const DC_TANGENTIAL_MINDLIN: u32 = 2;
/// Rolling slot: constant torque (`dc_model_spec.constant_torque`).
pub const DC_ROLLING_CONSTANT_TORQUE: u32 = 1;
/// Rolling slot: elastic-plastic spring-dashpot (`dc_model_spec.epsd`).
/// History: the stored spring torque (N m) in `rolling`.
pub const DC_ROLLING_EPSD: u32 = 2;
/// Adhesion slot: linear reversible adhesion with cut-off
/// (`dc_model_spec.linear_adhesion`).
pub const DC_ADHESION_LINEAR: u32 = 1;

/// Hertz damping form: none (`damping_parameter` ignored).
pub const DC_HERTZ_DAMPING_NONE: u32 = 0;
/// Hertz damping form: `damping_parameter` is the fraction `zeta >= 0` of
/// the critical damping of the local stiffness `2 E* sqrt(R* delta)`.
pub const DC_HERTZ_DAMPING_CRITICAL_FRACTION: u32 = 1;
/// Hertz damping form: `damping_parameter` is Tsuji's `alpha >= 0`,
/// `c_n = alpha sqrt(m* F_e / delta)`.
pub const DC_HERTZ_DAMPING_TSUJI: u32 = 2;
/// Hertz damping form: `damping_parameter` is the restitution `e`; the
/// critical fraction that gives it (for the chosen `clamp`, by the exact
/// closed form of the damped Hertz impact) is computed when the model is
/// prepared, in microseconds. Accepted: `3e-3 <= e <= 1` unclamped,
/// `1e-3 <= e <= 1` clamped; an integrated head-on impact then rebounds
/// with `e` to 1e-5 relative (docs/LAWS.md). Smaller `e` (one interval):
/// `DC_STATUS_ERR_NO_SOLUTION`.
pub const DC_HERTZ_DAMPING_RESTITUTION: u32 = 3;
/// Hertz damping form: `damping_parameter` is the restitution `e` in
/// [0.1, 1], converted to Tsuji's `alpha` by Tsuji's calibration (Marshall's
/// polynomial fit of the unclamped law; the impact then rebounds within
/// 0.0011 of `e`). `e < 0.1` (where the fit fails):
/// `DC_STATUS_ERR_NO_SOLUTION`; with `clamp = 1` (where the fit does not
/// hold: 0.5 would give 0.55): `DC_STATUS_ERR_INCONSISTENT` on
/// `DC_FIELD_HERTZ_CLAMP`. Use `DC_HERTZ_DAMPING_RESTITUTION` there.
pub const DC_HERTZ_DAMPING_TSUJI_RESTITUTION: u32 = 4;

/// Field code: `hertz.effective_modulus`.
pub const DC_FIELD_HERTZ_EFFECTIVE_MODULUS: u32 = 30;
/// Field code: `hertz.damping_form`.
pub const DC_FIELD_HERTZ_DAMPING_FORM: u32 = 31;
/// Field code: `hertz.damping_parameter`.
pub const DC_FIELD_HERTZ_DAMPING_PARAMETER: u32 = 32;
/// Field code: `hertz.clamp`.
pub const DC_FIELD_HERTZ_CLAMP: u32 = 33;
/// Field code: `thornton_ning.effective_modulus`.
pub const DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS: u32 = 40;
/// Field code: `thornton_ning.yield_pressure`.
pub const DC_FIELD_THORNTON_NING_YIELD_PRESSURE: u32 = 41;
/// Field code: `thornton_ning.max_plastic_overlap`.
pub const DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP: u32 = 42;
/// Field code: `mindlin.effective_shear_modulus`.
pub const DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS: u32 = 50;
/// Field code: `mindlin.friction`.
pub const DC_FIELD_MINDLIN_FRICTION: u32 = 51;
/// Field code: `mindlin.damping_fraction`.
pub const DC_FIELD_MINDLIN_DAMPING_FRACTION: u32 = 52;
/// Field code: `mindlin.rescale`.
pub const DC_FIELD_MINDLIN_RESCALE: u32 = 53;
/// Field code: `constant_torque.rolling_friction`.
pub const DC_FIELD_CONSTANT_TORQUE_ROLLING_FRICTION: u32 = 60;
/// Field code: `constant_torque.dimensionless`.
pub const DC_FIELD_CONSTANT_TORQUE_DIMENSIONLESS: u32 = 61;
/// Field code: `constant_torque.regularisation_rate`.
pub const DC_FIELD_CONSTANT_TORQUE_REGULARISATION_RATE: u32 = 62;
/// Field code: `constant_torque.inertia_factor` (also for
/// `DC_STATUS_ERR_INCONSISTENT`: it and `regularisation_rate` both zero).
pub const DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR: u32 = 63;
/// Field code: `epsd.rolling_friction`.
pub const DC_FIELD_EPSD_ROLLING_FRICTION: u32 = 70;
/// Field code: `epsd.normal_stiffness`.
pub const DC_FIELD_EPSD_NORMAL_STIFFNESS: u32 = 71;
/// Field code: `epsd.damping_fraction`.
pub const DC_FIELD_EPSD_DAMPING_FRACTION: u32 = 72;
/// Field code: `epsd.inertia_factor` (also for
/// `DC_STATUS_ERR_INCONSISTENT`: zero with a non-zero damping fraction).
pub const DC_FIELD_EPSD_INERTIA_FACTOR: u32 = 73;
/// Field code: `linear_adhesion.max_force`.
pub const DC_FIELD_LINEAR_ADHESION_MAX_FORCE: u32 = 80;
/// Field code: `linear_adhesion.stiffness`.
pub const DC_FIELD_LINEAR_ADHESION_STIFFNESS: u32 = 81;
/// Field code: `linear_adhesion.cutoff`.
pub const DC_FIELD_LINEAR_ADHESION_CUTOFF: u32 = 82;
/// Field code: `linear_adhesion.bond_number`.
pub const DC_FIELD_LINEAR_ADHESION_BOND_NUMBER: u32 = 83;
/// Field code: `linear_adhesion.reference_mass`.
pub const DC_FIELD_LINEAR_ADHESION_REFERENCE_MASS: u32 = 84;
/// Field code: `linear_adhesion.gravity`.
pub const DC_FIELD_LINEAR_ADHESION_GRAVITY: u32 = 85;
/// Field code: `linear_adhesion.from_bond_number`.
pub const DC_FIELD_LINEAR_ADHESION_FROM_BOND_NUMBER: u32 = 86;
/// Field code: `linear_adhesion.from_cutoff`.
pub const DC_FIELD_LINEAR_ADHESION_FROM_CUTOFF: u32 = 87;

/// Parameters of the Hertz normal law
/// `F = (4/3) E* sqrt(R*) delta^(3/2) + c_n v_n`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HertzSpec<T> {
    /// Effective Young's modulus E* (Pa), > 0.
    pub effective_modulus: T,
    /// A `DC_HERTZ_DAMPING_*` constant.
    pub damping_form: u32,
    /// zeta, alpha or e, as `damping_form` says.
    pub damping_parameter: T,
    /// 1: clamp the total normal force at zero (never attractive); 0: do not.
    pub clamp: u32,
}

/// Parameters of the Thornton-Ning law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThorntonNingSpec<T> {
    /// Effective Young's modulus E* (Pa), > 0.
    pub effective_modulus: T,
    /// Yield pressure p_y (Pa), > 0.
    pub yield_pressure: T,
    /// Maximal plastic overlap (m), > 0; 0 for unlimited plastic
    /// deformation.
    pub max_plastic_overlap: T,
}

/// Parameters of the Mindlin-Deresiewicz tangential law
/// (`k_t = 8 G* sqrt(R* delta)`, Coulomb limit).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MindlinSpec<T> {
    /// Effective shear modulus G* (Pa), > 0.
    pub effective_shear_modulus: T,
    /// Coulomb friction coefficient mu, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping, in [0, 1); 0 for none.
    pub damping_fraction: T,
    /// 0 or 1, both selecting the one form: the stored tangential force is
    /// scaled by `a / a_prev` (the stiffness ratio) whenever the contact
    /// radius `a` shrinks, so that the law creates no energy (LAMMPS
    /// `mindlin_rescale/force`; docs/LAWS.md). Changed semantics: 0, what
    /// a zeroed spec gives, used to keep the stored force while unloading,
    /// a form that gained energy over load cycles and is no longer
    /// offered. Other values: `DC_STATUS_ERR_UNKNOWN_OPTION`.
    pub rescale: u32,
}

/// Parameters of the constant-torque rolling law
/// `M_r = -mu_r |F_n| w_hat`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstantTorqueSpec<T> {
    /// mu_r (m) if `dimensionless` is 0, mu_r / R* if 1; >= 0.
    pub rolling_friction: T,
    /// 0: `rolling_friction` is a length; 1: it is dimensionless.
    pub dimensionless: u32,
    /// Smoothing rate w_0 (rad/s), >= 0; 0 turns the smooth ramp off.
    pub regularisation_rate: T,
    /// Inertia factor kappa >= 0 of the sign-safe cap
    /// `|M_r| <= kappa m* R*^2 |w_r| / dt` (0.4 is safe for solid spheres);
    /// 0 turns it off. Not both zero.
    pub inertia_factor: T,
}

/// Parameters of the elastic-plastic spring-dashpot rolling law.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EpsdSpec<T> {
    /// Dimensionless rolling friction mu_r / R*, >= 0.
    pub rolling_friction: T,
    /// Normal stiffness k_n (N/m), > 0: k_r = 2.25 k_n mu_r'^2 R*^2.
    pub normal_stiffness: T,
    /// Fraction of critical rolling damping, in [0, 1).
    pub damping_fraction: T,
    /// Inertia factor kappa >= 0: rolling inertia kappa m* R*^2 (5.6 for
    /// two equal solid spheres, 1.4 for a sphere on a wall); > 0 when the
    /// damping fraction is.
    pub inertia_factor: T,
}

/// Parameters of the linear reversible adhesion with cut-off.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearAdhesionSpec<T> {
    /// Attraction in contact f_0 (N), >= 0; used when `from_bond_number` is
    /// 0 (> 0 when `from_cutoff` is 1).
    pub max_force: T,
    /// Cohesive stiffness k_c (N/m), > 0; used when `from_cutoff` is 0.
    pub stiffness: T,
    /// Cut-off separation s_c (m), > 0; used when `from_cutoff` is 1.
    pub cutoff: T,
    /// Granular Bond number Bo, >= 0 (> 0 when `from_cutoff` is 1); used
    /// when `from_bond_number` is 1: f_0 = Bo m g.
    pub bond_number: T,
    /// The mass m (kg, > 0) the Bond number refers to.
    pub reference_mass: T,
    /// Gravitational acceleration g (m/s^2, > 0).
    pub gravity: T,
    /// 0: f_0 is `max_force`; 1: f_0 is `bond_number reference_mass gravity`.
    pub from_bond_number: u32,
    /// 0: the slope is `stiffness`; 1: it is `f_0 / cutoff`.
    pub from_cutoff: u32,
}

/// A 0/1 flag, or `UnknownOption` naming `code`.
fn flag(value: u32, code: u32) -> Result<bool, FieldError> {
    match value {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err((Error::UnknownOption, code)),
    }
}

/// Validates and prepares a Hertz law.
pub(crate) fn prepare_hertz<T: Real>(s: &HertzSpec<T>) -> Result<Hertz<T>, FieldError> {
    field(
        crate::lift(positive(s.effective_modulus)),
        DC_FIELD_HERTZ_EFFECTIVE_MODULUS,
    )?;
    let clamp = flag(s.clamp, DC_FIELD_HERTZ_CLAMP)?;
    let p = DC_FIELD_HERTZ_DAMPING_PARAMETER;
    let damping = match s.damping_form {
        DC_HERTZ_DAMPING_NONE => HertzDamping::None,
        DC_HERTZ_DAMPING_CRITICAL_FRACTION => HertzDamping::CriticalFraction(field(
            crate::lift(non_negative(s.damping_parameter)),
            p,
        )?),
        DC_HERTZ_DAMPING_TSUJI => {
            HertzDamping::Tsuji(field(crate::lift(non_negative(s.damping_parameter)), p)?)
        }
        DC_HERTZ_DAMPING_RESTITUTION => HertzDamping::CriticalFraction(field(
            crate::lift(hertz_damping_fraction(s.damping_parameter, clamp)),
            p,
        )?),
        DC_HERTZ_DAMPING_TSUJI_RESTITUTION => {
            let alpha = field(crate::lift(hertz_tsuji_alpha(s.damping_parameter)), p)?;
            // Tsuji's fit is of the unclamped law: clamped it would deliver
            // another restitution.
            if clamp {
                return Err((Error::Inconsistent, DC_FIELD_HERTZ_CLAMP));
            }
            HertzDamping::Tsuji(alpha)
        }
        _ => return Err((Error::UnknownOption, DC_FIELD_HERTZ_DAMPING_FORM)),
    };
    field(
        crate::lift(Hertz::new(s.effective_modulus, damping, clamp)),
        DC_FIELD_HERTZ_EFFECTIVE_MODULUS,
    )
}

/// Validates and prepares a Thornton-Ning law.
pub(crate) fn prepare_thornton_ning<T: Real>(
    s: &ThorntonNingSpec<T>,
) -> Result<ThorntonNing<T>, FieldError> {
    field(
        crate::lift(positive(s.effective_modulus)),
        DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS,
    )?;
    field(
        crate::lift(positive(s.yield_pressure)),
        DC_FIELD_THORNTON_NING_YIELD_PRESSURE,
    )?;
    let limit = field(
        crate::lift(non_negative(s.max_plastic_overlap)),
        DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP,
    )?;
    let limit = if limit == T::ZERO { None } else { Some(limit) };
    field(
        crate::lift(ThorntonNing::new(
            s.effective_modulus,
            s.yield_pressure,
            limit,
        )),
        DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS,
    )
}

/// Validates and prepares a Mindlin-Deresiewicz law.
pub(crate) fn prepare_mindlin<T: Real>(s: &MindlinSpec<T>) -> Result<Mindlin<T>, FieldError> {
    field(
        crate::lift(positive(s.effective_shear_modulus)),
        DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS,
    )?;
    field(
        crate::lift(non_negative(s.friction)),
        DC_FIELD_MINDLIN_FRICTION,
    )?;
    field(
        crate::lift(in_half_open(s.damping_fraction, T::ZERO, T::ONE)),
        DC_FIELD_MINDLIN_DAMPING_FRACTION,
    )?;
    // 0 and 1 both select the one (rescaled) form; see the field's docs.
    flag(s.rescale, DC_FIELD_MINDLIN_RESCALE)?;
    field(
        crate::lift(Mindlin::new(
            s.effective_shear_modulus,
            s.friction,
            s.damping_fraction,
        )),
        DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS,
    )
}

/// Validates and prepares a constant-torque rolling law.
pub(crate) fn prepare_constant_torque<T: Real>(
    s: &ConstantTorqueSpec<T>,
) -> Result<ConstantTorque<T>, FieldError> {
    let mu = field(
        crate::lift(non_negative(s.rolling_friction)),
        DC_FIELD_CONSTANT_TORQUE_ROLLING_FRICTION,
    )?;
    let friction = if flag(s.dimensionless, DC_FIELD_CONSTANT_TORQUE_DIMENSIONLESS)? {
        RollingFriction::Dimensionless(mu)
    } else {
        RollingFriction::Length(mu)
    };
    field(
        crate::lift(non_negative(s.regularisation_rate)),
        DC_FIELD_CONSTANT_TORQUE_REGULARISATION_RATE,
    )?;
    field(
        crate::lift(non_negative(s.inertia_factor)),
        DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR,
    )?;
    field(
        crate::lift(ConstantTorque::new(
            friction,
            s.regularisation_rate,
            s.inertia_factor,
        )),
        DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR,
    )
}

/// Validates and prepares an EPSD rolling law.
pub(crate) fn prepare_epsd<T: Real>(s: &EpsdSpec<T>) -> Result<Epsd<T>, FieldError> {
    field(
        crate::lift(non_negative(s.rolling_friction)),
        DC_FIELD_EPSD_ROLLING_FRICTION,
    )?;
    field(
        crate::lift(positive(s.normal_stiffness)),
        DC_FIELD_EPSD_NORMAL_STIFFNESS,
    )?;
    field(
        crate::lift(in_half_open(s.damping_fraction, T::ZERO, T::ONE)),
        DC_FIELD_EPSD_DAMPING_FRACTION,
    )?;
    field(
        crate::lift(non_negative(s.inertia_factor)),
        DC_FIELD_EPSD_INERTIA_FACTOR,
    )?;
    field(
        crate::lift(Epsd::new(
            s.rolling_friction,
            s.normal_stiffness,
            s.damping_fraction,
            s.inertia_factor,
        )),
        DC_FIELD_EPSD_INERTIA_FACTOR,
    )
}

/// Validates and prepares a linear adhesion law.
pub(crate) fn prepare_linear_adhesion<T: Real>(
    s: &LinearAdhesionSpec<T>,
) -> Result<LinearAdhesion<T>, FieldError> {
    let bond = flag(
        s.from_bond_number,
        DC_FIELD_LINEAR_ADHESION_FROM_BOND_NUMBER,
    )?;
    let cut = flag(s.from_cutoff, DC_FIELD_LINEAR_ADHESION_FROM_CUTOFF)?;
    // With a cut-off, f_0 must be positive (the slope is f_0 / s_c).
    let force_check = if cut { positive } else { non_negative };
    let f0 = if bond {
        field(
            crate::lift(force_check(s.bond_number)),
            DC_FIELD_LINEAR_ADHESION_BOND_NUMBER,
        )?;
        field(
            crate::lift(positive(s.reference_mass)),
            DC_FIELD_LINEAR_ADHESION_REFERENCE_MASS,
        )?;
        field(
            crate::lift(positive(s.gravity)),
            DC_FIELD_LINEAR_ADHESION_GRAVITY,
        )?;
        let f0 = s.bond_number * s.reference_mass * s.gravity;
        // Finite factors whose product overflows: out of domain.
        field(
            force_check(f0).map_err(|_| Error::OutOfDomain),
            DC_FIELD_LINEAR_ADHESION_BOND_NUMBER,
        )?
    } else {
        field(
            crate::lift(force_check(s.max_force)),
            DC_FIELD_LINEAR_ADHESION_MAX_FORCE,
        )?
    };
    if cut {
        field(
            crate::lift(positive(s.cutoff)),
            DC_FIELD_LINEAR_ADHESION_CUTOFF,
        )?;
        field(
            crate::lift(LinearAdhesion::with_cutoff(f0, s.cutoff)),
            DC_FIELD_LINEAR_ADHESION_CUTOFF,
        )
    } else {
        field(
            crate::lift(positive(s.stiffness)),
            DC_FIELD_LINEAR_ADHESION_STIFFNESS,
        )?;
        field(
            crate::lift(LinearAdhesion::new(f0, s.stiffness)),
            DC_FIELD_LINEAR_ADHESION_STIFFNESS,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{
        dc_model_evaluate_pair, dc_model_evaluate_wall, dc_model_prepare, dc_model_prepare_f32,
        dc_model_range, ModelF32, ModelF64, ModelSpec,
    };
    use crate::Status;
    use demcontact::contact::{ContactForces, ContactHistory, Model};
    use demcontact::geometry::{sphere_sphere, sphere_wall, Particle, Wall};
    use demcontact::vector::Vec3;

    fn spec() -> ModelSpec<f64> {
        ModelSpec {
            normal_law: DC_NORMAL_HERTZ,
            tangential_law: DC_TANGENTIAL_MINDLIN,
            rolling_law: DC_ROLLING_CONSTANT_TORQUE,
            adhesion_law: DC_ADHESION_LINEAR,
            hertz: HertzSpec {
                effective_modulus: 1e8,
                damping_form: DC_HERTZ_DAMPING_CRITICAL_FRACTION,
                damping_parameter: 0.2,
                clamp: 0,
            },
            mindlin: MindlinSpec {
                effective_shear_modulus: 4e7,
                friction: 0.4,
                damping_fraction: 0.1,
                rescale: 1,
            },
            constant_torque: ConstantTorqueSpec {
                rolling_friction: 0.02,
                dimensionless: 1,
                regularisation_rate: 1.0,
                inertia_factor: 0.4,
            },
            linear_adhesion: LinearAdhesionSpec {
                bond_number: 10.0,
                reference_mass: 1e-6,
                gravity: 9.81,
                cutoff: 1e-5,
                from_bond_number: 1,
                from_cutoff: 1,
                ..Default::default()
            },
            ..Default::default()
        }
    }

    fn particles() -> (Particle<f64>, Particle<f64>) {
        let a = Particle {
            velocity: Vec3::new(0.1, 0.2, 0.0),
            angular_velocity: Vec3::new(1.0, -3.0, 2.0),
            radius: 1e-3,
            mass: 1e-5,
            ..Default::default()
        };
        let b = Particle {
            position: Vec3::new(2.48e-3, 1e-4, 0.0),
            radius: 1.5e-3,
            mass: 3e-5,
            ..a
        };
        (a, b)
    }

    /// The descriptor gives bit for bit what the generic model gives.
    #[test]
    fn descriptor_matches_generic_models() {
        let mut m = ModelF64 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare(&spec(), &mut m, core::ptr::null_mut()) },
            Status::Ok
        );
        let direct = Model {
            normal: Hertz::new(1e8, HertzDamping::CriticalFraction(0.2), false).unwrap(),
            tangential: Mindlin::new(4e7, 0.4, 0.1).unwrap(),
            rolling: ConstantTorque::new(RollingFriction::Dimensionless(0.02), 1.0, 0.4).unwrap(),
            adhesion: LinearAdhesion::with_cutoff(10.0 * 1e-6 * 9.81, 1e-5).unwrap(),
        };
        let mut range = 0.0;
        assert_eq!(unsafe { dc_model_range(&m, &mut range) }, Status::Ok);
        assert_eq!(range, 1e-5);
        let (a, mut b) = particles();
        let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
        let mut out = ContactForces::default();
        for k in 0..6 {
            b.position.x = 2.48e-3 + 5e-6 * k as f64; // into the adhesion gap
            let s = unsafe { dc_model_evaluate_pair(&m, &a, &b, 1e-5, &mut h1, &mut out) };
            assert_eq!(s, Status::Ok);
            let expect = direct.evaluate(&sphere_sphere(&a, &b), &mut h2, 1e-5);
            assert_eq!(out, expect);
            assert_eq!(h1, h2);
        }
        // Thornton-Ning + Mindlin + EPSD, against a wall.
        let s = ModelSpec {
            normal_law: DC_NORMAL_THORNTON_NING,
            tangential_law: DC_TANGENTIAL_MINDLIN,
            rolling_law: DC_ROLLING_EPSD,
            adhesion_law: 0,
            thornton_ning: ThorntonNingSpec {
                effective_modulus: 1e8,
                yield_pressure: 2e6,
                max_plastic_overlap: 2e-5,
            },
            epsd: EpsdSpec {
                rolling_friction: 0.1,
                normal_stiffness: 1e4,
                damping_fraction: 0.3,
                inertia_factor: 1.4,
            },
            ..spec()
        };
        assert_eq!(
            unsafe { dc_model_prepare(&s, &mut m, core::ptr::null_mut()) },
            Status::Ok
        );
        let direct = Model {
            normal: ThorntonNing::new(1e8, 2e6, Some(2e-5)).unwrap(),
            tangential: Mindlin::new(4e7, 0.4, 0.1).unwrap(),
            rolling: Epsd::new(0.1, 1e4, 0.3, 1.4).unwrap(),
            adhesion: (),
        };
        let wall = Wall::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO).unwrap();
        let (mut p, _) = particles();
        let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
        for k in 0..6 {
            p.position.z = 0.97e-3 + 4e-6 * k as f64;
            let s = unsafe { dc_model_evaluate_wall(&m, &p, &wall, 1e-5, &mut h1, &mut out) };
            assert_eq!(s, Status::Ok);
            let expect = direct.evaluate(&sphere_wall(&p, &wall), &mut h2, 1e-5);
            assert_eq!(out, expect);
            assert_eq!(h1, h2);
        }
        assert!(h1.normal[0] > 0.0 && h1.normal[1] > 0.0, "{h1:?}");
        // f32 prepares too.
        let mut m32 = ModelF32 { opaque: [0; 64] };
        let s32 = ModelSpec::<f32> {
            normal_law: DC_NORMAL_HERTZ,
            hertz: HertzSpec {
                effective_modulus: 1e8,
                damping_form: DC_HERTZ_DAMPING_TSUJI_RESTITUTION,
                damping_parameter: 0.5,
                clamp: 0,
            },
            ..Default::default()
        };
        assert_eq!(
            unsafe { dc_model_prepare_f32(&s32, &mut m32, core::ptr::null_mut()) },
            Status::Ok
        );
    }

    /// The restitution a prepared Hertz law delivers, by the exact map of
    /// its own (rounded) parameters, or the refusal status.
    fn delivered<T: crate::CPrecision>(
        form: u32,
        e: f64,
        clamp: bool,
    ) -> Result<f64, (Status, u32)> {
        let spec = HertzSpec::<T> {
            effective_modulus: T::c(1e8),
            damping_form: form,
            damping_parameter: T::c(e),
            clamp: u32::from(clamp),
        };
        match prepare_hertz(&spec) {
            Ok(law) => Ok(law.restitution().to_f64()),
            Err((err, code)) => Err((Status::from(err), code)),
        }
    }

    #[test]
    fn restitution_form_acceptance_is_one_interval_and_delivers() {
        let no = Err((Status::ErrNoSolution, DC_FIELD_HERTZ_DAMPING_PARAMETER));
        for clamp in [false, true] {
            let e_min = demcontact::calibration::restitution::hertz_restitution_min(clamp);
            // Below the lower end, every e is refused (1e-9 used to be
            // accepted, 1e-8..1e-6 refused).
            for k in 0..=300 {
                let e = e_min * 10f64.powf(-0.03 * k as f64) * (1.0 - 1e-12);
                assert_eq!(
                    delivered::<f64>(DC_HERTZ_DAMPING_RESTITUTION, e, clamp),
                    no,
                    "{e}"
                );
                if ((e as f32) as f64) < e_min {
                    assert_eq!(
                        delivered::<f32>(DC_HERTZ_DAMPING_RESTITUTION, e, clamp),
                        no,
                        "{e}"
                    );
                }
            }
            // From it to 1, every e is delivered: f64 to 1e-12, f32 (whose
            // parameters are rounded) to 1e-5.
            for k in 0..=2000 {
                let e = e_min.powf(k as f64 / 2000.0).max(e_min);
                let d64 = delivered::<f64>(DC_HERTZ_DAMPING_RESTITUTION, e, clamp).unwrap();
                assert!(((d64 - e) / e).abs() < 1e-12, "{clamp} {e}: {d64}");
                let e32 = e as f32 as f64;
                if e32 >= e_min {
                    let d32 = delivered::<f32>(DC_HERTZ_DAMPING_RESTITUTION, e32, clamp).unwrap();
                    assert!(((d32 - e32) / e32).abs() < 1e-5, "{clamp} {e32}: {d32}");
                }
            }
        }
    }

    #[test]
    fn tsuji_restitution_form_refuses_where_the_fit_does_not_hold() {
        let form = DC_HERTZ_DAMPING_TSUJI_RESTITUTION;
        // Clamped: 0.5 used to give 0.55.
        assert_eq!(
            delivered::<f64>(form, 0.5, true),
            Err((Status::ErrInconsistent, DC_FIELD_HERTZ_CLAMP))
        );
        assert_eq!(
            delivered::<f32>(form, 0.5, true),
            Err((Status::ErrInconsistent, DC_FIELD_HERTZ_CLAMP))
        );
        // Below 0.1: 0.05 used to give 0.052, 0.01 gave 0.020.
        for e in [0.099, 0.05, 0.01, 1e-6] {
            assert_eq!(
                delivered::<f64>(form, e, false),
                Err((Status::ErrNoSolution, DC_FIELD_HERTZ_DAMPING_PARAMETER))
            );
        }
        // Where accepted, within 0.0011 of e.
        for k in 0..=900 {
            let e = 0.1 + 0.001 * k as f64;
            let d = delivered::<f64>(form, e, false).unwrap();
            assert!((d - e).abs() < 1.1e-3, "{e}: {d}");
        }
    }

    #[test]
    fn restitution_forms_prepare_the_mapped_law() {
        let mut m = ModelF64 { opaque: [0; 64] };
        let mut s = ModelSpec {
            normal_law: DC_NORMAL_HERTZ,
            hertz: HertzSpec {
                effective_modulus: 1e8,
                damping_form: DC_HERTZ_DAMPING_RESTITUTION,
                damping_parameter: 0.6,
                clamp: 1,
            },
            ..Default::default()
        };
        assert_eq!(
            unsafe { dc_model_prepare(&s, &mut m, core::ptr::null_mut()) },
            Status::Ok
        );
        let zeta = hertz_damping_fraction(0.6, true).unwrap();
        let law = Hertz::new(1e8, HertzDamping::CriticalFraction(zeta), true).unwrap();
        assert!((law.restitution() - 0.6).abs() < 1e-9);
        let (a, b) = particles();
        let mut h = ContactHistory::default();
        let mut out = ContactForces::default();
        let st = unsafe { dc_model_evaluate_pair(&m, &a, &b, 1e-5, &mut h, &mut out) };
        assert_eq!(st, Status::Ok);
        let expect = Model {
            normal: law,
            tangential: (),
            rolling: (),
            adhesion: (),
        }
        .evaluate(&sphere_sphere(&a, &b), &mut ContactHistory::default(), 1e-5);
        assert_eq!(out, expect);
        s.hertz.clamp = 0;
        s.hertz.damping_parameter = 1e-9;
        let mut bad = 0;
        assert_eq!(
            unsafe { dc_model_prepare(&s, &mut m, &mut bad) },
            Status::ErrNoSolution
        );
        assert_eq!(bad, DC_FIELD_HERTZ_DAMPING_PARAMETER);
    }

    #[test]
    fn prepare_names_every_bad_field() {
        type Case = (fn(&mut ModelSpec<f64>), Status, u32);
        fn tn(s: &mut ModelSpec<f64>) {
            s.normal_law = DC_NORMAL_THORNTON_NING;
            s.thornton_ning = ThorntonNingSpec {
                effective_modulus: 1e8,
                yield_pressure: 1e6,
                max_plastic_overlap: 0.0,
            };
        }
        fn epsd(s: &mut ModelSpec<f64>) {
            s.rolling_law = DC_ROLLING_EPSD;
            s.epsd = EpsdSpec {
                rolling_friction: 0.1,
                normal_stiffness: 1e4,
                damping_fraction: 0.0,
                inertia_factor: 0.0,
            };
        }
        fn direct(s: &mut ModelSpec<f64>) {
            s.linear_adhesion = LinearAdhesionSpec {
                max_force: 1e-4,
                stiffness: 1.0,
                ..Default::default()
            };
        }
        let cases: [Case; 30] = [
            (
                |s| s.hertz.effective_modulus = 0.0,
                Status::ErrOutOfDomain,
                DC_FIELD_HERTZ_EFFECTIVE_MODULUS,
            ),
            (
                |s| s.hertz.effective_modulus = f64::NAN,
                Status::ErrNonFinite,
                DC_FIELD_HERTZ_EFFECTIVE_MODULUS,
            ),
            (
                |s| s.hertz.damping_form = 5,
                Status::ErrUnknownOption,
                DC_FIELD_HERTZ_DAMPING_FORM,
            ),
            (
                |s| s.hertz.damping_parameter = -0.1,
                Status::ErrOutOfDomain,
                DC_FIELD_HERTZ_DAMPING_PARAMETER,
            ),
            (
                |s| {
                    s.hertz.damping_form = DC_HERTZ_DAMPING_TSUJI_RESTITUTION;
                    s.hertz.damping_parameter = 1.5
                },
                Status::ErrOutOfDomain,
                DC_FIELD_HERTZ_DAMPING_PARAMETER,
            ),
            (
                |s| {
                    s.hertz.damping_form = DC_HERTZ_DAMPING_RESTITUTION;
                    s.hertz.damping_parameter = 0.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_HERTZ_DAMPING_PARAMETER,
            ),
            (
                |s| s.hertz.clamp = 2,
                Status::ErrUnknownOption,
                DC_FIELD_HERTZ_CLAMP,
            ),
            (
                |s| {
                    tn(s);
                    s.thornton_ning.effective_modulus = -1.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS,
            ),
            (
                |s| {
                    tn(s);
                    s.thornton_ning.yield_pressure = 0.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_THORNTON_NING_YIELD_PRESSURE,
            ),
            (
                |s| {
                    tn(s);
                    s.thornton_ning.max_plastic_overlap = -1e-6
                },
                Status::ErrOutOfDomain,
                DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP,
            ),
            (
                |s| {
                    tn(s);
                    s.thornton_ning.max_plastic_overlap = f64::INFINITY
                },
                Status::ErrNonFinite,
                DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP,
            ),
            (
                |s| s.mindlin.effective_shear_modulus = 0.0,
                Status::ErrOutOfDomain,
                DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS,
            ),
            (
                |s| s.mindlin.friction = -0.5,
                Status::ErrOutOfDomain,
                DC_FIELD_MINDLIN_FRICTION,
            ),
            (
                |s| s.mindlin.damping_fraction = 1.0,
                Status::ErrOutOfDomain,
                DC_FIELD_MINDLIN_DAMPING_FRACTION,
            ),
            (
                |s| s.mindlin.rescale = 7,
                Status::ErrUnknownOption,
                DC_FIELD_MINDLIN_RESCALE,
            ),
            (
                |s| s.constant_torque.rolling_friction = -1.0,
                Status::ErrOutOfDomain,
                DC_FIELD_CONSTANT_TORQUE_ROLLING_FRICTION,
            ),
            (
                |s| s.constant_torque.dimensionless = 2,
                Status::ErrUnknownOption,
                DC_FIELD_CONSTANT_TORQUE_DIMENSIONLESS,
            ),
            (
                |s| s.constant_torque.regularisation_rate = f64::NAN,
                Status::ErrNonFinite,
                DC_FIELD_CONSTANT_TORQUE_REGULARISATION_RATE,
            ),
            (
                |s| {
                    s.constant_torque.regularisation_rate = 0.0;
                    s.constant_torque.inertia_factor = 0.0
                },
                Status::ErrInconsistent,
                DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR,
            ),
            (
                |s| {
                    epsd(s);
                    s.epsd.rolling_friction = -0.1
                },
                Status::ErrOutOfDomain,
                DC_FIELD_EPSD_ROLLING_FRICTION,
            ),
            (
                |s| {
                    epsd(s);
                    s.epsd.normal_stiffness = 0.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_EPSD_NORMAL_STIFFNESS,
            ),
            (
                |s| {
                    epsd(s);
                    s.epsd.damping_fraction = 1.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_EPSD_DAMPING_FRACTION,
            ),
            (
                |s| {
                    epsd(s);
                    s.epsd.damping_fraction = 0.3
                },
                Status::ErrInconsistent,
                DC_FIELD_EPSD_INERTIA_FACTOR,
            ),
            (
                |s| s.linear_adhesion.bond_number = -1.0,
                Status::ErrOutOfDomain,
                DC_FIELD_LINEAR_ADHESION_BOND_NUMBER,
            ),
            (
                |s| s.linear_adhesion.reference_mass = 0.0,
                Status::ErrOutOfDomain,
                DC_FIELD_LINEAR_ADHESION_REFERENCE_MASS,
            ),
            (
                |s| s.linear_adhesion.gravity = f64::NAN,
                Status::ErrNonFinite,
                DC_FIELD_LINEAR_ADHESION_GRAVITY,
            ),
            (
                |s| s.linear_adhesion.cutoff = 0.0,
                Status::ErrOutOfDomain,
                DC_FIELD_LINEAR_ADHESION_CUTOFF,
            ),
            (
                |s| s.linear_adhesion.from_cutoff = 3,
                Status::ErrUnknownOption,
                DC_FIELD_LINEAR_ADHESION_FROM_CUTOFF,
            ),
            (
                |s| {
                    direct(s);
                    s.linear_adhesion.max_force = -1.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_LINEAR_ADHESION_MAX_FORCE,
            ),
            (
                |s| {
                    direct(s);
                    s.linear_adhesion.stiffness = 0.0
                },
                Status::ErrOutOfDomain,
                DC_FIELD_LINEAR_ADHESION_STIFFNESS,
            ),
        ];
        for (k, (edit, status, code)) in cases.into_iter().enumerate() {
            let mut s = spec();
            edit(&mut s);
            let mut m = ModelF64 { opaque: [0; 64] };
            let mut bad = 0;
            assert_eq!(
                unsafe { dc_model_prepare(&s, &mut m, &mut bad) },
                status,
                "case {k}"
            );
            assert_eq!(bad, code, "case {k}");
            assert_eq!(m.opaque, [0; 64], "case {k}");
        }
        // The flag of the Bond number form.
        let mut s = spec();
        s.linear_adhesion.from_bond_number = 9;
        let mut bad = 0;
        let mut m = ModelF64 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare(&s, &mut m, &mut bad) },
            Status::ErrUnknownOption
        );
        assert_eq!(bad, DC_FIELD_LINEAR_ADHESION_FROM_BOND_NUMBER);
    }
}
