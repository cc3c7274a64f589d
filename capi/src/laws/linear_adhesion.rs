//! C ABI: the parameters of the linear reversible adhesion with cut-off
//! (`dc_model_spec.linear_adhesion`, kernel law
//! [`demcontact::adhesion::linear::LinearAdhesion`]).

use super::codes::*;
use super::{flag, named, FieldError};
use demcontact::adhesion::linear::LinearAdhesion;
use demcontact::real::Real;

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

/// Prepares the law: the two options first (they decide which fields are
/// read), then the kernel: `f_0` from the Bond number
/// ([`LinearAdhesion::bond_force`]) or `max_force`, then the law from `f_0`
/// and the cut-off or the stiffness. A refused `f_0` is reported on the
/// field it came from.
pub(crate) fn prepare<T: Real>(s: &LinearAdhesionSpec<T>) -> Result<LinearAdhesion<T>, FieldError> {
    let bond = flag(
        s.from_bond_number,
        DC_FIELD_LINEAR_ADHESION_FROM_BOND_NUMBER,
    )?;
    let cut = flag(s.from_cutoff, DC_FIELD_LINEAR_ADHESION_FROM_CUTOFF)?;
    let (f0, f0_field) = if bond {
        let f0 = named(
            LinearAdhesion::bond_force(s.bond_number, s.reference_mass, s.gravity),
            &[
                ("bond_number", DC_FIELD_LINEAR_ADHESION_BOND_NUMBER),
                ("mass", DC_FIELD_LINEAR_ADHESION_REFERENCE_MASS),
                ("gravity", DC_FIELD_LINEAR_ADHESION_GRAVITY),
            ],
        )?;
        (f0, DC_FIELD_LINEAR_ADHESION_BOND_NUMBER)
    } else {
        (s.max_force, DC_FIELD_LINEAR_ADHESION_MAX_FORCE)
    };
    if cut {
        named(
            LinearAdhesion::with_cutoff(f0, s.cutoff),
            &[
                ("max_force", f0_field),
                ("cutoff", DC_FIELD_LINEAR_ADHESION_CUTOFF),
            ],
        )
    } else {
        named(
            LinearAdhesion::new(f0, s.stiffness),
            &[
                ("max_force", f0_field),
                ("stiffness", DC_FIELD_LINEAR_ADHESION_STIFFNESS),
            ],
        )
    }
}
