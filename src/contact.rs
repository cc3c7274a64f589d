//! Composition of laws into a contact model, the per-contact history, and
//! the forces and torques of one contact.
//!
//! A [`Model`] has four slots: normal, tangential, rolling and adhesion. Each
//! slot is a type implementing the slot's trait; `()` is "none" in every
//! slot and compiles to nothing, so a scene pays only for the laws it uses:
//!
//! ```
//! use demcontact::contact::{ContactHistory, Model};
//! use demcontact::geometry::{sphere_sphere, Particle};
//! use demcontact::normal::linear::LinearSpringDashpot;
//! use demcontact::tangential::spring::CoulombSpring;
//! use demcontact::Vec3;
//!
//! let model = Model {
//!     normal: LinearSpringDashpot::new(1.0e4, 0.2, false)?,
//!     tangential: CoulombSpring::new(5.0e3, 0.5, 0.0)?,
//!     rolling: (),
//!     adhesion: (),
//! };
//! let a = Particle { radius: 1e-3, mass: 4e-6, ..Default::default() };
//! let b = Particle { position: Vec3::new(1.99e-3, 0.0, 0.0), ..a };
//! let mut history = ContactHistory::default();
//! let out = model.evaluate(&sphere_sphere(&a, &b), &mut history, 1e-6);
//! assert!(out.force.x < 0.0); // a is pushed away from b
//! # Ok::<(), demcontact::Error>(())
//! ```
//!
//! ## What `evaluate` does
//!
//! 1. If the surfaces are apart by more than the adhesion range
//!    (`overlap <= -range`, range 0 without adhesion), the contact does not
//!    interact: forces and torques are zero and the history is reset to zero
//!    (a later contact of the same pair starts afresh).
//! 2. Otherwise the normal law gives `F_n` (N, positive repulsive) and may
//!    update its state; the adhesion law subtracts its attraction.
//! 3. While the surfaces touch (`overlap > 0`), the tangential and rolling
//!    laws update their histories; when apart (inside the adhesion range)
//!    they act not and their histories are reset.
//!
//!    **The normal force they see** (Coulomb limit `mu |F|`, rolling limit
//!    `mu_r |F|`) is the normal law's contact force `F_contact`, before the
//!    adhesion is subtracted: the compression carried across the interface.
//!    An adhesive pull presses the surfaces together and raises it (the
//!    elastic repulsion balances load plus adhesion), so it is the force
//!    that sets the friction limit, as in the DMT picture; the net force
//!    `F_contact - F_adh` can vanish or turn negative while the surfaces are
//!    firmly stuck.
//! 4. Force on `i` is `-F n + F_t`; `j` receives the opposite. Torques:
//!    `T_i = (l_i n) x F_t + M_r`, `T_j = (l_j n) x F_t - M_r`.
//!
//! When neither the tangential nor the rolling slot holds a law (their
//! `is_active` is `false`, as for `()`), steps 3 and 4 reduce to the force
//! `-F n` with zero tangential force and torques, and the arithmetic of the
//! torques is skipped: a model with a normal law only costs what that law
//! costs.

use crate::geometry::Contact;
use crate::real::Real;
use crate::vector::Vec3;

/// A normal law: the force along the normal.
pub trait NormalLaw<T: Real> {
    /// Normal force (N), positive repulsive, for a contact with
    /// `overlap > -range` of the model. `state` is the law's part of the
    /// history ([`ContactHistory::normal`]), which it may update. Must be
    /// zero for `overlap <= 0` unless the law is itself cohesive.
    fn normal_force(&self, contact: &Contact<T>, state: &mut [T; 2]) -> T;
}

/// A tangential law: the friction force.
pub trait TangentialLaw<T: Real> {
    /// Tangential force on `i` (N) for a touching contact, given the normal
    /// force `normal_force` (N) of the normal law. Updates `history`
    /// ([`ContactHistory::tangential`]) over the step `dt` (s).
    fn tangential_force(
        &self,
        contact: &Contact<T>,
        normal_force: T,
        history: &mut Vec3<T>,
        dt: T,
    ) -> Vec3<T>;

    /// `false` when the law is "none" and its force is always zero: the
    /// model then skips the tangential force, the torques and this slot's
    /// history. `true` by default; a law selected at run time (the C
    /// descriptor) answers for the law it holds.
    #[inline(always)]
    fn is_active(&self) -> bool {
        true
    }
}

/// A rolling-resistance law: a torque opposing relative rotation.
pub trait RollingLaw<T: Real> {
    /// Rolling torque on `i` (N m) for a touching contact (`j` receives the
    /// opposite), given the normal force (N). Updates `history`
    /// ([`ContactHistory::rolling`]) over the step `dt` (s).
    fn rolling_torque(
        &self,
        contact: &Contact<T>,
        normal_force: T,
        history: &mut Vec3<T>,
        dt: T,
    ) -> Vec3<T>;

    /// `false` when the law is "none" (see [`TangentialLaw::is_active`]).
    #[inline(always)]
    fn is_active(&self) -> bool {
        true
    }
}

/// An adhesion law: an attraction that may reach beyond contact.
pub trait AdhesionLaw<T: Real> {
    /// The largest surface separation (m, >= 0) at which the law still
    /// attracts: the host's neighbour search must reach pairs whose
    /// overlap exceeds `-range()`.
    fn range(&self) -> T;
    /// The attractive force magnitude (N, >= 0) at this contact.
    fn adhesion_force(&self, contact: &Contact<T>) -> T;
}

impl<T: Real> NormalLaw<T> for () {
    #[inline(always)]
    fn normal_force(&self, _: &Contact<T>, _: &mut [T; 2]) -> T {
        T::ZERO
    }
}

impl<T: Real> TangentialLaw<T> for () {
    #[inline(always)]
    fn tangential_force(&self, _: &Contact<T>, _: T, _: &mut Vec3<T>, _: T) -> Vec3<T> {
        Vec3::ZERO
    }
    #[inline(always)]
    fn is_active(&self) -> bool {
        false
    }
}

impl<T: Real> RollingLaw<T> for () {
    #[inline(always)]
    fn rolling_torque(&self, _: &Contact<T>, _: T, _: &mut Vec3<T>, _: T) -> Vec3<T> {
        Vec3::ZERO
    }
    #[inline(always)]
    fn is_active(&self) -> bool {
        false
    }
}

impl<T: Real> AdhesionLaw<T> for () {
    #[inline(always)]
    fn range(&self) -> T {
        T::ZERO
    }
    #[inline(always)]
    fn adhesion_force(&self, _: &Contact<T>) -> T {
        T::ZERO
    }
}

/// What the host stores per contact pair and passes back each step.
///
/// Start a new contact with the zero value (`Default`, or zeroed memory in
/// C). The layout is `#[repr(C)]`: `dc_history` / `dc_history_f32` in C.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactHistory<T> {
    /// Tangential history: the spring displacement (m) for
    /// the Coulomb-limited spring (`CoulombSpring`), or the stored force (N)
    /// for force-form laws. In the current tangent plane after each step.
    pub tangential: Vec3<T>,
    /// Rolling history: the stored spring torque (N m) of rolling laws that
    /// have one; zero otherwise.
    pub rolling: Vec3<T>,
    /// The normal law's state (e.g. the largest overlap reached, m); zero
    /// for memoryless laws.
    pub normal: [T; 2],
}

/// Forces and torques of one contact.
///
/// Layout: `#[repr(C)]`, `dc_forces` / `dc_forces_f32` in C.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactForces<T> {
    /// Force on `i` (N); `j` (not a wall) receives `-force`.
    pub force: Vec3<T>,
    /// Torque on `i` about its centre (N m).
    pub torque_i: Vec3<T>,
    /// Torque on `j` about its centre (N m). For a wall (lever arm 0) it is
    /// the reaction `-M_r` of the rolling torque, which a wall that does not
    /// rotate can ignore; zero without a rolling law.
    pub torque_j: Vec3<T>,
    /// Tangential part of `force` (N).
    pub tangential_force: Vec3<T>,
    /// Signed normal force (N), positive repulsive: `force . n = -normal_force`
    /// up to the tangential part.
    pub normal_force: T,
}

/// A contact model: one law in each of four slots (`()` for none).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Model<N, Tg, Ro, Ad> {
    /// Normal law.
    pub normal: N,
    /// Tangential law.
    pub tangential: Tg,
    /// Rolling law.
    pub rolling: Ro,
    /// Adhesion law.
    pub adhesion: Ad,
}

impl<N, Tg, Ro, Ad> Model<N, Tg, Ro, Ad> {
    /// The largest surface separation (m) at which the model interacts (the
    /// adhesion law's range; 0 without adhesion).
    #[inline(always)]
    #[must_use]
    pub fn range<T: Real>(&self) -> T
    where
        Ad: AdhesionLaw<T>,
    {
        self.adhesion.range()
    }

    /// Evaluates one contact over one step `dt` (s): see the module docs for
    /// exactly what it does. Domain: the contact from
    /// [`crate::geometry`] with finite values, `dt >= 0`. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn evaluate<T: Real>(
        &self,
        c: &Contact<T>,
        history: &mut ContactHistory<T>,
        dt: T,
    ) -> ContactForces<T>
    where
        N: NormalLaw<T>,
        Tg: TangentialLaw<T>,
        Ro: RollingLaw<T>,
        Ad: AdhesionLaw<T>,
    {
        if c.overlap <= -self.adhesion.range() {
            *history = ContactHistory::default();
            return ContactForces::default();
        }
        let f_contact = self.normal.normal_force(c, &mut history.normal);
        let f_n = f_contact - self.adhesion.adhesion_force(c);
        if !(self.tangential.is_active() || self.rolling.is_active()) {
            // A normal force only: no tangential force, no torques.
            if c.overlap <= T::ZERO {
                history.tangential = Vec3::ZERO;
                history.rolling = Vec3::ZERO;
            }
            return ContactForces {
                force: c.normal * (-f_n),
                normal_force: f_n,
                ..Default::default()
            };
        }
        let (f_t, m_r) = if c.overlap > T::ZERO {
            (
                self.tangential
                    .tangential_force(c, f_contact, &mut history.tangential, dt),
                self.rolling
                    .rolling_torque(c, f_contact, &mut history.rolling, dt),
            )
        } else {
            history.tangential = Vec3::ZERO;
            history.rolling = Vec3::ZERO;
            (Vec3::ZERO, Vec3::ZERO)
        };
        let arm_i = c.normal * c.lever_i;
        let arm_j = c.normal * c.lever_j;
        ContactForces {
            force: f_t - c.normal * f_n,
            torque_i: arm_i.cross(f_t) + m_r,
            torque_j: arm_j.cross(f_t) - m_r,
            tangential_force: f_t,
            normal_force: f_n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{sphere_sphere, sphere_wall, Particle, Wall};
    use crate::normal::linear::LinearSpringDashpot;
    use crate::tangential::spring::CoulombSpring;

    fn model<T: Real>() -> Model<LinearSpringDashpot<T>, CoulombSpring<T>, (), ()> {
        Model {
            normal: LinearSpringDashpot::new(T::c(1e4), T::c(0.2), false).unwrap(),
            tangential: CoulombSpring::new(T::c(5e3), T::c(0.5), T::ZERO).unwrap(),
            rolling: (),
            adhesion: (),
        }
    }

    fn newton_third_law<T: Real>(tol: f64) {
        let m = model::<T>();
        let p = |x: f64, y: f64, vy: f64, wz: f64, r: f64| Particle {
            position: Vec3::new(T::c(x), T::c(y), T::ZERO),
            velocity: Vec3::new(T::ZERO, T::c(vy), T::ZERO),
            angular_velocity: Vec3::new(T::ZERO, T::ZERO, T::c(wz)),
            radius: T::c(r),
            mass: T::c(1e-3 * r / 1e-3),
        };
        let a = p(0.0, 0.0, 0.1, 3.0, 1e-3);
        let b = p(2.4e-3, 1e-4, -0.1, -1.0, 1.5e-3);
        let mut h_ab = ContactHistory::default();
        let mut h_ba = ContactHistory::default();
        for _ in 0..5 {
            let ab = m.evaluate(&sphere_sphere(&a, &b), &mut h_ab, T::c(1e-5));
            let ba = m.evaluate(&sphere_sphere(&b, &a), &mut h_ba, T::c(1e-5));
            let scale = ab.force.norm().to_f64();
            assert!(scale > 0.0);
            assert!((ab.force + ba.force).norm().to_f64() <= tol * scale);
            assert!((ab.torque_i - ba.torque_j).norm().to_f64() <= tol * scale * 1e-3);
            assert!((ab.torque_j - ba.torque_i).norm().to_f64() <= tol * scale * 1e-3);
            // Angular momentum about the origin is conserved: r_a x F + T_a
            // + r_b x (-F) + T_b = 0.
            let l = a.position.cross(ab.force)
                + ab.torque_i
                + b.position.cross(-ab.force)
                + ab.torque_j;
            assert!(l.norm().to_f64() <= tol * scale * 1e-3, "{l:?}");
        }
    }

    #[test]
    fn newton_third_law_f64() {
        newton_third_law::<f64>(1e-12);
    }

    #[test]
    fn newton_third_law_f32() {
        newton_third_law::<f32>(1e-5);
    }

    #[test]
    fn separation_resets_history() {
        let m = model::<f64>();
        let mut h = ContactHistory {
            tangential: Vec3::new(1e-6, 0.0, 0.0),
            ..Default::default()
        };
        let a = Particle {
            radius: 1e-3,
            mass: 1e-3,
            ..Default::default()
        };
        let b = Particle {
            position: Vec3::new(2.1e-3, 0.0, 0.0),
            ..a
        };
        let out = m.evaluate(&sphere_sphere(&a, &b), &mut h, 1e-5);
        assert_eq!(out, ContactForces::default());
        assert_eq!(h, ContactHistory::default());
    }

    #[test]
    fn wall_contact_pushes_particle_off() {
        let m = model::<f64>();
        let wall = Wall::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO).unwrap();
        let p = Particle {
            position: Vec3::new(0.0, 0.0, 0.99e-3),
            velocity: Vec3::new(0.01, 0.0, 0.0),
            radius: 1e-3,
            mass: 1e-3,
            ..Default::default()
        };
        let mut h = ContactHistory::default();
        let out = m.evaluate(&sphere_wall(&p, &wall), &mut h, 1e-5);
        assert!(out.force.z > 0.0);
        assert!(out.force.x < 0.0); // friction opposes sliding
        assert_eq!(out.torque_j, Vec3::ZERO);
        // Torque from friction at the bottom of the sphere: (l n) x F_t
        // with n = -z, F_t along -x gives a torque along +y... sign check:
        assert!(out.torque_i.y > 0.0);
    }

    #[test]
    fn normal_only_shortcut_matches_the_general_path() {
        // A frictionless spring is active but gives no force: the general
        // path, which must agree with the normal-only shortcut.
        let general = Model {
            normal: LinearSpringDashpot::new(1e4, 0.2, false).unwrap(),
            tangential: CoulombSpring::new(5e3, 0.0, 0.0).unwrap(),
            rolling: (),
            adhesion: (),
        };
        let shortcut = Model {
            normal: general.normal,
            tangential: (),
            rolling: (),
            adhesion: (),
        };
        assert!(general.tangential.is_active());
        assert!(!TangentialLaw::<f64>::is_active(&shortcut.tangential));
        let a = Particle {
            velocity: Vec3::new(0.1, 0.3, 0.0),
            angular_velocity: Vec3::new(0.0, 0.0, 5.0),
            radius: 1e-3,
            mass: 1e-3,
            ..Default::default()
        };
        let b = Particle {
            position: Vec3::new(1.98e-3, 1e-4, 0.0),
            ..a
        };
        let c = sphere_sphere(&a, &b);
        let (mut h1, mut h2) = (ContactHistory::default(), ContactHistory::default());
        let f1 = general.evaluate(&c, &mut h1, 1e-5);
        let f2 = shortcut.evaluate(&c, &mut h2, 1e-5);
        assert_eq!(f1.force, f2.force);
        assert_eq!(f1.normal_force, f2.normal_force);
        assert_eq!(f1.torque_i.norm(), 0.0);
        assert_eq!(f2.torque_i, Vec3::ZERO);
        assert_eq!(h2, ContactHistory::default());
    }

    #[test]
    fn none_model_is_free() {
        let m: Model<(), (), (), ()> = Model::default();
        let c = Contact::<f64> {
            overlap: 1e-4,
            ..Default::default()
        };
        let mut h = ContactHistory::default();
        assert_eq!(m.evaluate(&c, &mut h, 1.0), ContactForces::default());
        assert_eq!(core::mem::size_of_val(&m), 0);
    }
}
