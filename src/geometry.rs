//! Contact kinematics: from two particles (or a particle and a wall) to the
//! quantities every contact law needs.
//!
//! ## Conventions
//!
//! - The pair is ordered: particle `i` first, then `j` (or the wall). The
//!   unit normal [`Contact::normal`] points from `i` towards `j` (for a wall:
//!   from the particle into the wall).
//! - The overlap is `delta = R_i + R_j - d` (wall: `delta = R_i - s`, `s` the
//!   signed distance from the centre to the wall plane); contact when
//!   `delta > 0`. It is negative, not clamped, for separated pairs, so that
//!   laws with an interaction range (cohesion) can use it.
//! - The contact point lies on the line of centres at the middle of the
//!   overlap: at `R_i - delta/2` from `i` and `R_j - delta/2` from `j` (the
//!   choice of LAMMPS's GRANULAR package). For a wall it lies on the wall
//!   plane, at `s = R_i - delta` from the centre. These lever arms are
//!   [`Contact::lever_i`] and [`Contact::lever_j`], clamped at zero for
//!   overlaps beyond the radius.
//! - The relative velocity at the contact point is that of `i` relative to
//!   `j`, rotations included:
//!   `v_rel = (v_i + w_i x (l_i n)) - (v_j + w_j x (-l_j n))`. Its normal
//!   part gives the approach rate `v_n = v_rel . n` (positive when the
//!   overlap grows, i.e. `v_n = d delta / dt`), its tangential part
//!   `v_t = v_rel - v_n n`.
//! - The relative rotation rate is `w_i - w_j` (wall: `w_i`).
//! - **Peer conventions** ([`kinematics`], [`sphere_sphere_with`],
//!   [`sphere_wall_with`]): LAMMPS's `pair_style granular` computes the
//!   contact-point velocity with the full radii (`R_i w_i`, `R_j w_j`)
//!   while its torque arm is the lever `R_i - delta/2` above; LAMMPS 2021
//!   `fix wall/gran` uses the radius for both. The default stays the
//!   lever for both.
//!
//! ## Degenerate input
//!
//! Coincident centres (or a distance whose square underflows) have no
//! defined line of centres. The normal is then the fixed unit vector
//! `(0, 0, 1)`, the overlap `R_i + R_j`, and everything else follows from
//! that normal: finite, never NaN. A zero wall normal is refused when the
//! wall is built ([`Wall::new`]).

use crate::error::{all_finite, finite_vec, Error};
use crate::real::Real;
use crate::vector::Vec3;

/// The fallback normal for coincident centres: `(0, 0, 1)`.
#[inline(always)]
fn fallback_normal<T: Real>() -> Vec3<T> {
    Vec3::new(T::ZERO, T::ZERO, T::ONE)
}

/// A spherical particle as the host sees it at one instant.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Particle<T> {
    /// Centre position (m).
    pub position: Vec3<T>,
    /// Centre velocity (m/s).
    pub velocity: Vec3<T>,
    /// Angular velocity (rad/s).
    pub angular_velocity: Vec3<T>,
    /// Radius (m), > 0.
    pub radius: T,
    /// Mass (kg), > 0.
    pub mass: T,
}

impl<T: Real> Particle<T> {
    /// Checks that every field is finite and that radius and mass are
    /// positive. `Err(NonFinite)` or `Err(OutOfDomain)` otherwise.
    #[inline(always)]
    pub fn validate(&self) -> Result<(), Error> {
        // One branch-free finiteness test over all eleven numbers, then one
        // domain test: this runs on every C ABI call.
        let (x, v, w) = (self.position, self.velocity, self.angular_velocity);
        all_finite(&[
            x.x,
            x.y,
            x.z,
            v.x,
            v.y,
            v.z,
            w.x,
            w.y,
            w.z,
            self.radius,
            self.mass,
        ])?;
        if (self.radius > T::ZERO) & (self.mass > T::ZERO) {
            Ok(())
        } else {
            Err(Error::OutOfDomain)
        }
    }
}

/// A plane wall: the particle side is the half-space the normal points into.
///
/// The wall may translate with `velocity`; it does not rotate. Its mass and
/// radius are infinite (effective radius and mass of a particle-wall contact
/// are the particle's).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wall<T> {
    /// Any point on the plane (m).
    pub point: Vec3<T>,
    /// Unit normal pointing from the wall into the particle side.
    pub normal: Vec3<T>,
    /// Translational velocity of the wall (m/s).
    pub velocity: Vec3<T>,
}

impl<T: Real> Wall<T> {
    /// A wall through `point` with (not necessarily unit) normal `normal`
    /// pointing into the particle side, moving with `velocity`.
    ///
    /// The normal is normalised here. `Err(NonFinite)` for non-finite input,
    /// `Err(OutOfDomain)` for a normal whose length is zero or whose square
    /// underflows.
    pub fn new(point: Vec3<T>, normal: Vec3<T>, velocity: Vec3<T>) -> Result<Self, Error> {
        finite_vec(point)?;
        finite_vec(normal)?;
        finite_vec(velocity)?;
        let n2 = normal.norm_squared();
        if n2 < T::MIN_POSITIVE || !n2.is_finite() {
            return Err(Error::OutOfDomain);
        }
        Ok(Self {
            point,
            normal: normal * (T::ONE / n2.sqrt()),
            velocity,
        })
    }
}

/// Everything a contact law needs about one contact at one instant.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contact<T> {
    /// Overlap `delta` (m): positive in contact, negative when apart.
    pub overlap: T,
    /// Unit normal from `i` towards `j` (or into the wall).
    pub normal: Vec3<T>,
    /// Approach rate `v_n = d delta / dt` (m/s), positive when approaching.
    pub approach_rate: T,
    /// Tangential relative velocity of `i` with respect to `j` at the
    /// contact point (m/s), orthogonal to `normal`.
    pub tangential_velocity: Vec3<T>,
    /// Relative rotation rate `w_i - w_j` (rad/s).
    pub relative_rotation: Vec3<T>,
    /// Effective radius `R* = R_i R_j / (R_i + R_j)` (wall: `R_i`) (m).
    pub effective_radius: T,
    /// Effective mass `m* = m_i m_j / (m_i + m_j)` (wall: `m_i`) (kg).
    pub effective_mass: T,
    /// Distance from the centre of `i` to the contact point (m), >= 0.
    pub lever_i: T,
    /// Distance from the centre of `j` to the contact point (m), >= 0
    /// (0 for a wall).
    pub lever_j: T,
}

impl<T: Real> Contact<T> {
    /// `true` when the surfaces overlap (`overlap > 0`).
    #[inline(always)]
    #[must_use]
    pub fn touching(&self) -> bool {
        self.overlap > T::ZERO
    }
}

/// Effective radius `R* = R_i R_j / (R_i + R_j)` (m) of two spheres.
///
/// Domain: `R_i, R_j > 0`. Written as `lo / (1 + lo / hi)` (`lo <= hi`
/// the two radii), finite for radii of any magnitude and symmetric in its
/// arguments to the last bit.
#[inline(always)]
#[must_use]
pub fn effective_radius<T: Real>(r_i: T, r_j: T) -> T {
    harmonic_half(r_i, r_j)
}

/// Effective mass `m* = m_i m_j / (m_i + m_j)` (kg) of two bodies.
///
/// Domain: `m_i, m_j > 0`. Written as `lo / (1 + lo / hi)` (`lo <= hi`
/// the two masses), which does not overflow and is symmetric in its
/// arguments to the last bit.
#[inline(always)]
#[must_use]
pub fn effective_mass<T: Real>(m_i: T, m_j: T) -> T {
    harmonic_half(m_i, m_j)
}

/// `a b / (a + b)` as `lo / (1 + lo / hi)` with `lo <= hi` the two
/// arguments in order: no intermediate overflows (`lo / hi <= 1`), and the
/// result is the same bits for `(a, b)` and `(b, a)`, so that a pair
/// evaluated as `(j, i)` mirrors `(i, j)` to the last bit of `R*` and `m*`.
#[inline(always)]
fn harmonic_half<T: Real>(a: T, b: T) -> T {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    lo / (T::ONE + lo / hi)
}

/// The lever arms a contact is built with: the stable codes of the
/// `kinematics` option (C: `DC_KINEMATICS_*`).
pub mod kinematics {
    /// The kernel's default: the contact-point velocity and the torque arm
    /// both use the lever `R - delta/2` (wall: the distance to the plane).
    pub const CONTACT_LEVER: u32 = 0;
    /// LAMMPS `pair_style granular` (2021 `pair_granular.cpp`, 2025
    /// `granular_model.cpp`): the contact-point velocity uses the full radii
    /// (`w_i x (R_i n)`, `w_j x (-R_j n)`), the torque arm stays the lever.
    pub const RADIUS_VELOCITY: u32 = 1;
    /// LAMMPS 2021 `fix wall/gran`: the full radius for both the
    /// contact-point velocity and the torque arm (`lever_i = R_i`,
    /// `lever_j = R_j`).
    pub const RADIUS: u32 = 2;
    /// The largest code.
    pub const MAX: u32 = RADIUS;
}

/// The velocity levers and the torque arms of `kinematics` (a
/// [`kinematics`] code; any code above the largest is read as
/// [`kinematics::RADIUS`]) from the levers and the radii.
#[inline(always)]
fn arms<T: Real>(kind: u32, lever: (T, T), radius: (T, T)) -> ((T, T), (T, T)) {
    match kind {
        kinematics::CONTACT_LEVER => (lever, lever),
        kinematics::RADIUS_VELOCITY => (radius, lever),
        _ => (radius, radius),
    }
}

/// Kinematics of the contact between spheres `i` and `j` (unequal radii/// Kinematics of the contact between spheres `i` and `j` (unequal radii
/// allowed). See the module docs for conventions and the coincident-centre
/// fallback.
///
/// Domain: finite fields, positive radii and masses (see
/// [`Particle::validate`]); not checked here.
#[inline(always)]
#[must_use]
pub fn sphere_sphere<T: Real>(i: &Particle<T>, j: &Particle<T>) -> Contact<T> {
    sphere_sphere_with(i, j, kinematics::CONTACT_LEVER)
}

/// [`sphere_sphere`] with the lever arms of `kind` (a [`kinematics`] code):
/// the contact-point velocity with the full radii for
/// [`kinematics::RADIUS_VELOCITY`] (LAMMPS `pair_style granular`), and the
/// torque arms `lever_i`, `lever_j` the radii too for [`kinematics::RADIUS`].
/// Same domain; [`kinematics::CONTACT_LEVER`] is [`sphere_sphere`], bit for
/// bit.
#[inline(always)]
#[must_use]
pub fn sphere_sphere_with<T: Real>(i: &Particle<T>, j: &Particle<T>, kind: u32) -> Contact<T> {
    let dx = j.position - i.position;
    let d2 = dx.norm_squared();
    let (normal, distance) = if d2 >= T::MIN_POSITIVE {
        let d = d2.sqrt();
        (dx * (T::ONE / d), d)
    } else {
        (fallback_normal(), T::ZERO)
    };
    let overlap = i.radius + j.radius - distance;
    let half = overlap * T::HALF;
    let lever = (
        (i.radius - half).max(T::ZERO),
        (j.radius - half).max(T::ZERO),
    );
    let ((vel_i, vel_j), (lever_i, lever_j)) = arms(kind, lever, (i.radius, j.radius));
    let v_rel = (i.velocity + i.angular_velocity.cross(normal * vel_i))
        - (j.velocity + j.angular_velocity.cross(normal * (-vel_j)));
    let approach_rate = v_rel.dot(normal);
    Contact {
        overlap,
        normal,
        approach_rate,
        tangential_velocity: v_rel - normal * approach_rate,
        relative_rotation: i.angular_velocity - j.angular_velocity,
        effective_radius: effective_radius(i.radius, j.radius),
        effective_mass: effective_mass(i.mass, j.mass),
        lever_i,
        lever_j,
    }
}

/// Kinematics of the contact between sphere `i` and a plane wall (built by
/// [`Wall::new`], so its normal is a unit vector).
///
/// The overlap is `R_i - s` with `s = (x_i - p) . n_w` the signed distance
/// from the wall plane; a centre behind the wall (`s < 0`) gives an overlap
/// larger than the radius, still finite. Effective radius and mass are the
/// particle's.
#[inline(always)]
#[must_use]
pub fn sphere_wall<T: Real>(i: &Particle<T>, wall: &Wall<T>) -> Contact<T> {
    sphere_wall_with(i, wall, kinematics::CONTACT_LEVER)
}

/// [`sphere_wall`] with the lever arms of `kind` (a [`kinematics`] code):
/// the contact-point velocity with the radius `R_i` for
/// [`kinematics::RADIUS_VELOCITY`], and the torque arm `lever_i = R_i` too
/// for [`kinematics::RADIUS`] (LAMMPS 2021 `fix wall/gran`). `lever_j`
/// stays 0. [`kinematics::CONTACT_LEVER`] is [`sphere_wall`], bit for bit.
#[inline(always)]
#[must_use]
pub fn sphere_wall_with<T: Real>(i: &Particle<T>, wall: &Wall<T>, kind: u32) -> Contact<T> {
    let s = (i.position - wall.point).dot(wall.normal);
    let normal = -wall.normal;
    let overlap = i.radius - s;
    let ((vel_i, _), (lever_i, _)) = arms(kind, (s.max(T::ZERO), T::ZERO), (i.radius, T::ZERO));
    let v_rel = i.velocity + i.angular_velocity.cross(normal * vel_i) - wall.velocity;
    let approach_rate = v_rel.dot(normal);
    Contact {
        overlap,
        normal,
        approach_rate,
        tangential_velocity: v_rel - normal * approach_rate,
        relative_rotation: i.angular_velocity,
        effective_radius: i.radius,
        effective_mass: i.mass,
        lever_i,
        lever_j: T::ZERO,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn particle<T: Real>(x: [f64; 3], v: [f64; 3], w: [f64; 3], r: f64, m: f64) -> Particle<T> {
        let c = |a: [f64; 3]| Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]));
        Particle {
            position: c(x),
            velocity: c(v),
            angular_velocity: c(w),
            radius: T::c(r),
            mass: T::c(m),
        }
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-30)
    }

    fn unequal_pair<T: Real>(tol: f64) {
        // i at origin (R = 2e-3), j on +x at 2.9e-3 (R = 1e-3): overlap 1e-4.
        let i = particle::<T>([0.0; 3], [1.0, 0.5, 0.0], [0.0, 0.0, 10.0], 2e-3, 3e-3);
        let j = particle::<T>(
            [2.9e-3, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, -20.0],
            1e-3,
            1e-3,
        );
        let c = sphere_sphere(&i, &j);
        assert!(close(c.overlap.to_f64(), 1e-4, 100.0 * tol));
        assert!(close(c.normal.x.to_f64(), 1.0, tol));
        assert!(close(c.approach_rate.to_f64(), 2.0, tol));
        assert!(close(c.effective_radius.to_f64(), 2e-3 / 3.0, tol));
        assert!(close(c.effective_mass.to_f64(), 0.75e-3, tol));
        let (li, lj) = (c.lever_i.to_f64(), c.lever_j.to_f64());
        assert!(close(li, 1.95e-3, tol) && close(lj, 0.95e-3, tol));
        // tangential: v_i,y + w_i,z l_i - (w_j x (-l_j n))_y = 0.5 + 10 l_i - 20 l_j
        let vt = 0.5 + 10.0 * li - 20.0 * lj;
        assert!(close(c.tangential_velocity.y.to_f64(), vt, tol));
        assert!(c.tangential_velocity.x.to_f64().abs() <= 2.0 * tol);
        assert!(close(c.relative_rotation.z.to_f64(), 30.0, tol));
    }

    #[test]
    fn unequal_radii_f64() {
        unequal_pair::<f64>(1e-12);
    }

    #[test]
    fn unequal_radii_f32() {
        unequal_pair::<f32>(1e-5);
    }

    #[test]
    fn pure_rolling_has_no_slip() {
        // Equal spheres rolling on each other without slip: w_i = -w_j with
        // tangential velocities cancelling at the contact point.
        let i = particle::<f64>([0.0; 3], [0.0; 3], [0.0, 0.0, 1.0], 1.0, 1.0);
        let j = particle::<f64>([2.0, 0.0, 0.0], [0.0; 3], [0.0, 0.0, -1.0], 1.0, 1.0);
        let c = sphere_sphere(&i, &j);
        assert!(c.tangential_velocity.norm() < 1e-15);
        assert_eq!(c.relative_rotation.z, 2.0);
    }

    #[test]
    fn coincident_centres_are_finite() {
        let i = particle::<f64>([1.0; 3], [1.0, 0.0, 0.0], [0.0, 3.0, 0.0], 1e-3, 1e-3);
        let c = sphere_sphere(&i, &i);
        assert_eq!(c.normal, Vec3::new(0.0, 0.0, 1.0));
        assert_eq!(c.overlap, 2e-3);
        assert!(c.tangential_velocity.is_finite() && c.approach_rate.is_finite());
        let f = particle::<f32>([1.0; 3], [0.0; 3], [0.0; 3], 1e-3, 1e-3);
        let c = sphere_sphere(&f, &f);
        assert!(c.normal.is_finite() && c.overlap == 2e-3);
    }

    #[test]
    fn wall_contact() {
        let wall = Wall::new(
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(0.0, 0.0, 2.0),
            Vec3::new(0.5, 0.0, 0.0),
        )
        .unwrap();
        assert_eq!(wall.normal, Vec3::new(0.0, 0.0, 1.0));
        let p = particle::<f64>(
            [0.0, 0.0, 0.9e-3],
            [0.0, 0.0, -1.0],
            [0.0, 2.0, 0.0],
            1e-3,
            2e-3,
        );
        let c = sphere_wall(&p, &wall);
        assert!(close(c.overlap, 1e-4, 1e-9));
        assert_eq!(c.normal, Vec3::new(0.0, 0.0, -1.0));
        assert!(close(c.approach_rate, 1.0, 1e-12));
        // w x (l n) = (0,2,0) x (0,0,-0.9e-3) = (-1.8e-3, 0, 0); minus wall 0.5
        assert!(close(c.tangential_velocity.x, -1.8e-3 - 0.5, 1e-12));
        assert_eq!((c.effective_radius, c.effective_mass), (1e-3, 2e-3));
        assert!(Wall::new(Vec3::ZERO, Vec3::<f64>::ZERO, Vec3::ZERO).is_err());
        assert_eq!(
            Wall::new(Vec3::ZERO, Vec3::new(f64::NAN, 0.0, 1.0), Vec3::ZERO),
            Err(Error::NonFinite)
        );
    }

    /// The LAMMPS conventions, evaluated by hand: `pair_granular.cpp`
    /// (2021) has `vtr = vt + n_ji x (R_i w_i + R_j w_j)` with `n_ji` from
    /// `j` to `i`, and the torque arm `R_i - delta/2`; `fix wall/gran` has
    /// the radius for both.
    #[test]
    fn lammps_lever_options() {
        let i = particle::<f64>([0.0; 3], [1.0, 0.5, 0.0], [0.0, 0.0, 10.0], 2e-3, 3e-3);
        let j = particle::<f64>(
            [2.9e-3, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, -20.0],
            1e-3,
            1e-3,
        );
        let base = sphere_sphere(&i, &j);
        assert_eq!(sphere_sphere_with(&i, &j, kinematics::CONTACT_LEVER), base);
        let c = sphere_sphere_with(&i, &j, kinematics::RADIUS_VELOCITY);
        // n_ji = -x; R_i w_i + R_j w_j = (0, 0, 2e-2 - 2e-2) = 0: vt = 0.5 y.
        let wr = [0.0, 0.0, 2e-3 * 10.0 + 1e-3 * -20.0];
        let n_ji = [-1.0, 0.0, 0.0];
        let vt_y = 0.5 + (n_ji[2] * wr[0] - n_ji[0] * wr[2]);
        assert!((c.tangential_velocity.y - vt_y).abs() < 1e-15);
        assert_eq!((c.lever_i, c.lever_j), (base.lever_i, base.lever_j));
        assert_eq!(c.approach_rate, base.approach_rate);
        assert_eq!(c.overlap, base.overlap);
        let r = sphere_sphere_with(&i, &j, kinematics::RADIUS);
        assert_eq!((r.lever_i, r.lever_j), (2e-3, 1e-3));
        assert_eq!(r.tangential_velocity, c.tangential_velocity);

        let wall = Wall::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO).unwrap();
        let p = particle::<f64>([0.0, 0.0, 0.9e-3], [0.0; 3], [0.0, 2.0, 0.0], 1e-3, 2e-3);
        assert_eq!(
            sphere_wall_with(&p, &wall, kinematics::CONTACT_LEVER),
            sphere_wall(&p, &wall)
        );
        // w x (R n) = (0,2,0) x (0,0,-1e-3) = (-2e-3, 0, 0).
        let cv = sphere_wall_with(&p, &wall, kinematics::RADIUS_VELOCITY);
        assert!((cv.tangential_velocity.x + 2e-3).abs() < 1e-18);
        assert!((cv.lever_i - 0.9e-3).abs() < 1e-18);
        let cr = sphere_wall_with(&p, &wall, kinematics::RADIUS);
        assert_eq!((cr.lever_i, cr.lever_j), (1e-3, 0.0));
        assert_eq!(cr.tangential_velocity, cv.tangential_velocity);
    }

    #[test]
    fn effective_values_do_not_overflow_in_f32() {
        assert!(close(effective_mass(1e30f32, 1e30).to_f64(), 5e29, 1e-6));
        assert!(close(
            effective_radius(1e-30f32, 1e-30).to_f64(),
            5e-31,
            1e-6
        ));
    }
}
