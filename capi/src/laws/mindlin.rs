//! C ABI: the parameters of the Mindlin-Deresiewicz tangential law
//! (`dc_model_spec.mindlin`, kernel law
//! [`demcontact::tangential::mindlin::Mindlin`]).

use super::codes::*;
use super::{flag, named, FieldError};
use demcontact::real::Real;
use demcontact::tangential::mindlin::Mindlin;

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

/// Prepares the law: its numbers checked by the kernel's constructor, then
/// the `rescale` option (0 and 1 both select the one rescaled form; see the
/// field's docs).
pub(crate) fn prepare<T: Real>(s: &MindlinSpec<T>) -> Result<Mindlin<T>, FieldError> {
    let law = named(
        Mindlin::new(s.effective_shear_modulus, s.friction, s.damping_fraction),
        &[
            (
                "effective_shear_modulus",
                DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS,
            ),
            ("friction", DC_FIELD_MINDLIN_FRICTION),
            ("damping_fraction", DC_FIELD_MINDLIN_DAMPING_FRACTION),
        ],
    )?;
    flag(s.rescale, DC_FIELD_MINDLIN_RESCALE)?;
    Ok(law)
}
