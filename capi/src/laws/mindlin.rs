//! C ABI: the parameters of the Mindlin-Deresiewicz tangential law
//! (`dc_model_spec.mindlin`, kernel law
//! [`demcontact::tangential::mindlin::Mindlin`]), its forms and the LAMMPS
//! options (stiffness per unit contact radius, dashpot scaled from the
//! normal one).

use super::codes::*;
use super::{flag, named, FieldError};
use crate::Error;
use demcontact::real::Real;
use demcontact::tangential::mindlin::{Mindlin, MindlinDamping, MindlinForm};

/// Parameters of the Mindlin-Deresiewicz tangential law
/// (`k_t = 8 G* a` or `k_t = kt a`, `a` the contact radius, Coulomb limit).
///
/// The stiffness comes from exactly one of `effective_shear_modulus` and
/// `stiffness_per_radius` (the other 0); the dashpot from at most one of
/// `damping_fraction` and `damping_scale`. A zeroed spec but for
/// `effective_shear_modulus` and `friction` is the kernel's form, as in
/// earlier 0.2.0 headers.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MindlinSpec<T> {
    /// Effective shear modulus G* (Pa), > 0: `k_t = 8 G* a` (LAMMPS
    /// `kt NULL`, from the materials). 0 when `stiffness_per_radius` is
    /// given.
    pub effective_shear_modulus: T,
    /// Coulomb friction coefficient mu, >= 0.
    pub friction: T,
    /// Fraction of critical tangential damping zeta_t, in [0, 1):
    /// `c_t = 2 zeta_t sqrt(m* k_t)`; 0 for none or with `damping_scale`.
    pub damping_fraction: T,
    /// 0 or 1 (other values: `DC_STATUS_ERR_UNKNOWN_OPTION`), both
    /// selecting, with `form = DC_MINDLIN_FORM_KERNEL`, the kernel's form:
    /// the stored tangential force is scaled by `a / a_prev` (the
    /// stiffness ratio) whenever the contact radius `a` shrinks, so that
    /// the law creates no energy (LAMMPS `mindlin_rescale/force`, with
    /// `a_prev` from the approach rate; docs/LAWS.md). Changed semantics:
    /// 0, what a zeroed spec gives, used to keep the stored force while
    /// unloading, a form that gained energy over load cycles. With another
    /// `form` it must be 0 (`DC_STATUS_ERR_INCONSISTENT`).
    pub rescale: u32,
    /// A `DC_MINDLIN_FORM_*` constant: the kernel's form (0) or one of the
    /// LAMMPS `pair_style granular` forms `mindlin`, `mindlin/force`,
    /// `mindlin_rescale`, `mindlin_rescale/force` (1 to 4). Other values:
    /// `DC_STATUS_ERR_UNKNOWN_OPTION`.
    pub form: u32,
    /// LAMMPS `kt` (Pa = N/m per m of contact radius), > 0:
    /// `k_t = kt a`; 0 to take `8 G*` from `effective_shear_modulus`.
    /// Both non-zero: `DC_STATUS_ERR_INCONSISTENT` naming this field.
    pub stiffness_per_radius: T,
    /// LAMMPS `xgammat` (>= 0, overdamped values allowed): the tangential
    /// dashpot `c_t = xgammat eta_n`, with `eta_n` the dashpot coefficient
    /// of the normal law at the same contact; 0 for the fraction of
    /// critical damping. Both non-zero: `DC_STATUS_ERR_INCONSISTENT`
    /// naming this field.
    pub damping_scale: T,
}

/// Prepares the law: the options (`rescale`, `form`), the choice of
/// stiffness and of dashpot (contradictions name the second field), then
/// the kernel's constructor checks the numbers.
pub(crate) fn prepare<T: Real>(s: &MindlinSpec<T>) -> Result<Mindlin<T>, FieldError> {
    flag(s.rescale, DC_FIELD_MINDLIN_RESCALE)?;
    let form =
        MindlinForm::from_code(s.form).ok_or((Error::UnknownOption, DC_FIELD_MINDLIN_FORM))?;
    if form != MindlinForm::Kernel && s.rescale != 0 {
        return Err((Error::Inconsistent, DC_FIELD_MINDLIN_RESCALE));
    }
    let given_k = s.stiffness_per_radius != T::ZERO;
    if given_k && s.effective_shear_modulus != T::ZERO {
        return Err((Error::Inconsistent, DC_FIELD_MINDLIN_STIFFNESS_PER_RADIUS));
    }
    let scaled = s.damping_scale != T::ZERO;
    if scaled && s.damping_fraction != T::ZERO {
        return Err((Error::Inconsistent, DC_FIELD_MINDLIN_DAMPING_SCALE));
    }
    // The kernel names `k` "stiffness_per_radius"; given as 8 G*, an error
    // in it is one of `effective_shear_modulus`.
    let k_field = if given_k {
        DC_FIELD_MINDLIN_STIFFNESS_PER_RADIUS
    } else {
        DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS
    };
    let fields = [
        (
            "effective_shear_modulus",
            DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS,
        ),
        ("stiffness_per_radius", k_field),
        ("friction", DC_FIELD_MINDLIN_FRICTION),
        ("damping_fraction", DC_FIELD_MINDLIN_DAMPING_FRACTION),
        ("damping_scale", DC_FIELD_MINDLIN_DAMPING_SCALE),
    ];
    if !given_k && !scaled && form == MindlinForm::Kernel {
        // The kernel's law as before, bit for bit.
        return named(
            Mindlin::new(s.effective_shear_modulus, s.friction, s.damping_fraction),
            &fields,
        );
    }
    let k = if given_k {
        s.stiffness_per_radius
    } else {
        // 8 G*: an exact scaling by a power of two.
        s.effective_shear_modulus * T::c(8.0)
    };
    let damping = if scaled {
        MindlinDamping::NormalScale(s.damping_scale)
    } else {
        MindlinDamping::Fraction(s.damping_fraction)
    };
    named(Mindlin::with_options(k, s.friction, damping, form), &fields)
}
