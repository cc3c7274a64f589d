//! A normal force given by the host, with the kernel's dashpot on a
//! stiffness the host gives (docs/C_API.md, "Normal force given by the
//! host").
//!
//! The host computes the elastic (or any) normal force `F_h` (N, positive
//! repulsive) of a contact with its own model, e.g. the truncated-sphere
//! pair force (Persson & Frenning 2015), and the local stiffness
//! `k = dF_h / d delta` (N/m, >= 0) of that model at the contact. The law
//! adds the linear law's dashpot on that stiffness,
//! `c_n = zeta 2 sqrt(m* k)` (TriaxialVoigt Eq. 5, the critical damping of
//! a spring `k` between bodies of effective mass `m*`), while the surfaces
//! touch:
//!
//! `F_contact = F_h + c_n v_n`, optionally clamped at zero.
//!
//! With `k` and `F_h = k delta` the result is bit-identical to
//! [`super::linear::LinearSpringDashpot`] with the same stiffness,
//! damping fraction and clamp. `k = 0` gives no dashpot. The force is
//! applied as given also when the surfaces do not touch (`overlap <= 0`;
//! the host decided that the pair interacts); the dashpot then acts not.
//! The law reports the contact radius `sqrt(R* delta)` (0 apart), the
//! stiffness `k` as given, and no elastic energy (the kernel does not know
//! the host model's energy).
//!
//! The law takes the host's values through [`HostNormal::response`]; as a
//! [`NormalLaw`] on its own (no host force) it gives the zero response.

use crate::contact::{NormalLaw, NormalResponse};
use crate::error::{in_half_open, param, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// A prepared "normal force given by the host" law.
///
/// Layout: `#[repr(C)]` with plain numeric fields only, so that any bit
/// pattern is a valid value (the C ABI stores it inside `dc_model`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HostNormal<T> {
    /// Fraction of critical damping `zeta`, in [0, 1), of the host's
    /// stiffness.
    pub damping_fraction: T,
    /// Precomputed `2 zeta`: `c_n` is this times `sqrt(k) sqrt(m*)`.
    pub damping_factor: T,
    /// 1: the total normal force is clamped at zero (never attractive);
    /// 0: unclamped. Any other value is treated as 1.
    pub clamp: u32,
}

impl<T: Real> HostNormal<T> {
    /// Prepares the law from the damping fraction `zeta` (in [0, 1)) and
    /// the clamp choice.
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for `zeta` outside
    /// [0, 1); the error names `"damping_fraction"`.
    pub fn new(damping_fraction: T, clamp: bool) -> Result<Self, ParamError> {
        let zeta = param(
            in_half_open(damping_fraction, T::ZERO, T::ONE),
            "damping_fraction",
        )?;
        Ok(Self {
            damping_fraction: zeta,
            damping_factor: T::TWO * zeta,
            clamp: u32::from(clamp),
        })
    }

    /// The normal response of the contact `c` for the host's force `force`
    /// (N, positive repulsive, finite) and stiffness `stiffness` (N/m,
    /// finite, >= 0): see the module docs. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn response(&self, c: &Contact<T>, force: T, stiffness: T) -> NormalResponse<T> {
        if c.overlap <= T::ZERO {
            return NormalResponse {
                force,
                ..NormalResponse::ZERO
            };
        }
        // (2 zeta) sqrt(k) sqrt(m*): the association of the linear law's
        // `damping_factor * sqrt(m*)`, so that the force is bit-identical.
        let damping = self.damping_factor * stiffness.sqrt() * c.effective_mass.sqrt();
        let f = force + damping * c.approach_rate;
        NormalResponse {
            force: if self.clamp != 0 { f.max(T::ZERO) } else { f },
            damping,
            contact_radius: (c.effective_radius * c.overlap).sqrt(),
            stiffness,
            elastic_energy: T::ZERO,
        }
    }
}

impl<T: Real> NormalLaw<T> for HostNormal<T> {
    /// The zero response: the force comes from the host, through
    /// [`HostNormal::response`] and
    /// [`crate::contact::Model::evaluate_given_normal`].
    #[inline(always)]
    fn normal_force(&self, _: &Contact<T>, _: &mut [T; 2]) -> NormalResponse<T> {
        NormalResponse::ZERO
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::normal::linear::LinearSpringDashpot;

    #[test]
    fn equals_the_linear_law_for_a_linear_host_force() {
        for clamp in [false, true] {
            let host = HostNormal::new(0.3, clamp).unwrap();
            let k = 2.5e4;
            let lin = LinearSpringDashpot::new(k, 0.3, clamp).unwrap();
            for (overlap, rate) in [(1e-5, 0.1), (2e-6, -0.7), (3e-5, -0.01)] {
                let c = Contact {
                    overlap,
                    approach_rate: rate,
                    effective_radius: 5e-4,
                    effective_mass: 3e-6,
                    ..Default::default()
                };
                let h = host.response(&c, k * overlap, k);
                let l = lin.normal_force(&c, &mut [0.0; 2]);
                assert_eq!(h.force, l.force);
                assert_eq!(h.damping, l.damping);
                assert_eq!(h.contact_radius, l.contact_radius);
                assert_eq!(h.stiffness, l.stiffness);
            }
        }
        // The unclamped dashpot can pull; the clamped one cannot.
        let c = Contact {
            overlap: 1e-7,
            approach_rate: -1.0,
            effective_radius: 5e-4,
            effective_mass: 3e-6,
            ..Default::default()
        };
        assert!(
            HostNormal::new(0.3, false)
                .unwrap()
                .response(&c, 1e-3, 1e4)
                .force
                < 0.0
        );
        assert_eq!(
            HostNormal::new(0.3, true)
                .unwrap()
                .response(&c, 1e-3, 1e4)
                .force,
            0.0
        );
    }

    #[test]
    fn apart_the_host_force_is_kept_without_dashpot() {
        let host = HostNormal::new(0.5f32, true).unwrap();
        let c = Contact {
            overlap: -1e-6f32,
            approach_rate: 3.0,
            effective_radius: 1e-3,
            effective_mass: 1e-3,
            ..Default::default()
        };
        let r = host.response(&c, 0.25, 1e5);
        assert_eq!(r.force, 0.25);
        assert_eq!((r.damping, r.contact_radius, r.stiffness), (0.0, 0.0, 0.0));
        assert_eq!(
            HostNormal::<f64>::new(1.0, false),
            Err(ParamError::new(Error::OutOfDomain, "damping_fraction"))
        );
        assert_eq!(
            HostNormal::<f64>::new(f64::NAN, false),
            Err(ParamError::new(Error::NonFinite, "damping_fraction"))
        );
    }
}
