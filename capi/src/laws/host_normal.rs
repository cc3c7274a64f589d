//! C ABI: the parameters of the normal slot "force given by the host"
//! (`dc_model_spec.host_normal`, kernel law
//! [`demcontact::normal::host::HostNormal`]).

use super::{flag, named, FieldError};
use demcontact::normal::host::HostNormal;
use demcontact::real::Real;

/// Normal slot: the normal force is given by the host per contact
/// (`dc_model_evaluate_given_normal`, `dc_model_evaluate_pairs_given_normal`,
/// `dc_model_evaluate_walls_given_normal`), with the dashpot
/// `zeta 2 sqrt(m* k)` on the stiffness `k` the host gives
/// (`dc_model_spec.host_normal`). The other entry points refuse such a
/// model (`DC_STATUS_ERR_INCONSISTENT`).
pub const DC_NORMAL_HOST: u32 = 4;

/// Field code: `host_normal.damping_fraction`.
pub const DC_FIELD_HOST_NORMAL_DAMPING_FRACTION: u32 = 110;
/// Field code: `host_normal.clamp`.
pub const DC_FIELD_HOST_NORMAL_CLAMP: u32 = 111;

/// Parameters of the normal slot "force given by the host".
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HostNormalSpec<T> {
    /// Fraction of critical damping zeta, in [0, 1), of the stiffness the
    /// host gives per contact: c_n = zeta 2 sqrt(m* k) (N s/m); 0 for no
    /// dashpot.
    pub damping_fraction: T,
    /// 1: clamp the total normal force (host force plus dashpot) at zero;
    /// 0: do not.
    pub clamp: u32,
}

/// Prepares the law: its number checked by the kernel's constructor, then
/// the `clamp` option.
pub(crate) fn prepare<T: Real>(s: &HostNormalSpec<T>) -> Result<HostNormal<T>, FieldError> {
    let law = named(
        HostNormal::new(s.damping_fraction, s.clamp == 1),
        &[("damping_fraction", DC_FIELD_HOST_NORMAL_DAMPING_FRACTION)],
    )?;
    flag(s.clamp, DC_FIELD_HOST_NORMAL_CLAMP)?;
    Ok(law)
}
