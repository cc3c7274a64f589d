//! C ABI: contact kinematics (`dc_contact_*`).

use super::{output, read, CPrecision, Status};
use crate::Error;
use demcontact::geometry::{sphere_sphere, sphere_wall, Contact, Particle, Wall};
use demcontact::real::Real;
use demcontact::vector::Vec3;

/// The exports of this family (generated from the bodies below).
pub use super::exports::geometry::*;

/// Reads and validates a particle: finite fields, radius and mass > 0.
///
/// # Safety
/// `p` is NULL or valid.
#[inline(always)]
pub(crate) unsafe fn particle<T: Real>(p: *const Particle<T>) -> Result<Particle<T>, Error> {
    // SAFETY: forwarded contract.
    let p = unsafe { read(p) }?;
    p.validate()?;
    Ok(p)
}

/// Reads and validates a wall, normalising its normal (which must be
/// finite and non-zero).
///
/// # Safety
/// `w` is NULL or valid.
#[inline(always)]
pub(crate) unsafe fn wall<T: Real>(w: *const Wall<T>) -> Result<Wall<T>, Error> {
    // SAFETY: forwarded contract.
    let w = unsafe { read(w) }?;
    unit_wall(&w)
}

/// A wall with its normal made unit: any finite non-zero normal, however
/// long or short. `Wall::new` normalises by `1 / sqrt(|n|^2)`, whose square
/// overflows beyond about 1.3e154 (f32: 1.8e19) and underflows below about
/// 1.5e-154 (f32: 1.1e-19); only then (a cold path) is the normal first
/// divided by its largest component, exactly representable in [-1, 1],
/// so normals of ordinary length give the same bits as before.
/// `Err(NonFinite)` for a non-finite field, `Err(OutOfDomain)` for a zero
/// normal.
#[inline(always)]
pub(crate) fn unit_wall<T: Real>(w: &Wall<T>) -> Result<Wall<T>, Error> {
    match Wall::new(w.point, w.normal, w.velocity) {
        Err(demcontact::Error::OutOfDomain) => rescaled_wall(w),
        r => crate::lift(r),
    }
}

#[cold]
#[inline(never)]
fn rescaled_wall<T: Real>(w: &Wall<T>) -> Result<Wall<T>, Error> {
    let n = w.normal;
    let m = n.x.abs().max(n.y.abs()).max(n.z.abs());
    // Finite components (checked by `Wall::new`), so `m` is a number.
    if m == T::ZERO {
        return Err(Error::OutOfDomain);
    }
    crate::lift(Wall::new(
        w.point,
        Vec3::new(n.x / m, n.y / m, n.z / m),
        w.velocity,
    ))
}

/// Checks a contact given by the host: finite fields, unit normal (to
/// `1e-3` in the squared length, i.e. any normal computed in `f32` or
/// better), positive effective radius and mass, non-negative lever arms.
pub(crate) fn check_contact<T: Real>(c: &Contact<T>) -> Result<(), Error> {
    let (n, vt, w) = (c.normal, c.tangential_velocity, c.relative_rotation);
    super::all_finite(&[
        c.overlap,
        c.approach_rate,
        c.effective_radius,
        c.effective_mass,
        c.lever_i,
        c.lever_j,
        n.x,
        n.y,
        n.z,
        vt.x,
        vt.y,
        vt.z,
        w.x,
        w.y,
        w.z,
    ])?;
    if ((n.norm_squared() - T::ONE).abs() <= T::c(1e-3))
        & (c.effective_radius > T::ZERO)
        & (c.effective_mass > T::ZERO)
        & (c.lever_i >= T::ZERO)
        & (c.lever_j >= T::ZERO)
    {
        Ok(())
    } else {
        Err(Error::OutOfDomain)
    }
}

unsafe fn pair<T: Real>(
    i: *const Particle<T>,
    j: *const Particle<T>,
    out: *mut Contact<T>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || Ok(sphere_sphere(&particle(i)?, &particle(j)?))) }
}

unsafe fn with_wall<T: Real>(
    i: *const Particle<T>,
    w: *const Wall<T>,
    out: *mut Contact<T>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || Ok(sphere_wall(&particle(i)?, &wall(w)?))) }
}

/// Kinematics of the contact between spheres `i` and `j` (unequal radii
/// allowed): overlap (m, negative when apart), unit normal from `i` to `j`,
/// approach rate (m/s), tangential relative velocity at the contact point
/// (m/s, rotations included), relative rotation rate (rad/s), effective
/// radius (m) and mass (kg), lever arms (m).
///
/// Coincident centres give the normal (0, 0, 1). Errors:
/// `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE` (any field),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (radius or mass <= 0). `*out` is written
/// only on success.
///
/// Accurate domain (docs/DOMAIN.md): radii 1e-6 to 1 m, centres within
/// 10 (R_i + R_j) of the origin, speeds to 1e3 m/s. There: normal unit
/// to 4 eps, overlap to 8 eps (max |x| + R_i + R_j), `v_t . n` to 8 eps
/// |v| (eps = 2.2e-16; 1.2e-7 in the `_f32` twin, pass positions relative
/// to a local origin).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned.
#[doc(alias = "dc_contact_sphere_sphere")]
pub(crate) unsafe fn contact_sphere_sphere<T: CPrecision>(
    i: *const Particle<T>,
    j: *const Particle<T>,
    out: *mut Contact<T>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { pair(i, j, out) }
}

/// Kinematics of the contact between sphere `i` and a plane wall. The wall
/// normal points into the particle side; it may have any finite non-zero
/// length (it is normalised; a length whose square would over- or underflow
/// is rescaled first). Effective radius and mass are the
/// particle's; `lever_j` is 0.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (radius or mass <= 0, zero wall normal).
/// `*out` is written only on success.
///
/// Accurate domain (docs/DOMAIN.md): radii 1e-6 to 1 m, centres within
/// 10 (R_i + R_j) of the origin, speeds to 1e3 m/s. There: normal unit
/// to 4 eps, overlap to 8 eps (max |x| + R_i + R_j), `v_t . n` to 8 eps
/// |v| (eps = 2.2e-16; 1.2e-7 in the `_f32` twin, pass positions relative
/// to a local origin).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned.
#[doc(alias = "dc_contact_sphere_wall")]
pub(crate) unsafe fn contact_sphere_wall<T: CPrecision>(
    i: *const Particle<T>,
    wall: *const Wall<T>,
    out: *mut Contact<T>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { with_wall(i, wall, out) }
}
