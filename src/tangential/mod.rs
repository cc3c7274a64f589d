//! Tangential contact laws with a Coulomb limit (seed 002 Eqs. 8-9; seed 001
//! Eqs. 8-9), and the two steps they share: rotating the stored history into
//! the current tangent plane, and the radial return onto the Coulomb cone.
//!
//! Every law implements [`crate::contact::TangentialLaw`].
//!
//! - [`spring`]: linear incremental spring (displacement history).
//! - [`mindlin`]: Mindlin-Deresiewicz stiffness (force history).
pub mod mindlin;
pub mod spring;

use crate::real::Real;
use crate::vector::Vec3;

/// Rotates a stored tangential vector `h` (a spring displacement or a stored
/// force) into the plane orthogonal to the unit normal `n`, keeping its
/// length (MODEL.md C, step 1):
/// `h <- (h - (h.n) n) |h| / |h - (h.n) n|`.
///
/// Zero stays zero. When `h` is parallel to `n` to within rounding (its
/// in-plane part is below `sqrt(epsilon) |h|`), the in-plane direction is
/// noise: the result is then the zero vector, i.e. the history is dropped.
/// Never NaN for finite input.
#[inline(always)]
#[must_use]
pub fn rotate_into_tangent_plane<T: Real>(h: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    let len2 = h.norm_squared();
    let p = h.reject(n);
    let p2 = p.norm_squared();
    if p2 > T::EPSILON * len2 && p2 >= T::MIN_POSITIVE {
        p * (len2 / p2).sqrt()
    } else {
        Vec3::ZERO
    }
}

/// Scales the trial force `f` onto the Coulomb limit `|f| <= limit`
/// (radial return). Returns the capped force and `true` if it was capped.
///
/// Domain: `limit >= 0`. A zero limit gives the zero force.
#[inline(always)]
#[must_use]
pub fn coulomb_cap<T: Real>(f: Vec3<T>, limit: T) -> (Vec3<T>, bool) {
    let f2 = f.norm_squared();
    if f2 > limit * limit {
        // f2 > 0 here, so the division is safe.
        (f * (limit / f2.sqrt()), true)
    } else {
        (f, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_keeps_length_check_value() {
        // MODEL.md C: xi = (3,0,4)e-6, n = (0,0,1) -> (5,0,0)e-6.
        let r = rotate_into_tangent_plane(Vec3::new(3e-6, 0.0, 4e-6), Vec3::new(0.0, 0.0, 1.0));
        assert!((r.x - 5e-6).abs() < 1e-20 && r.y == 0.0 && r.z == 0.0);
        let r32 =
            rotate_into_tangent_plane(Vec3::new(3e-6f32, 0.0, 4e-6), Vec3::new(0.0, 0.0, 1.0));
        assert!((r32.x - 5e-6).abs() < 1e-12);
        // Zero stays zero; parallel to n is dropped, not NaN.
        let n = Vec3::new(0.0, 1.0, 0.0);
        assert_eq!(rotate_into_tangent_plane(Vec3::ZERO, n), Vec3::ZERO);
        assert_eq!(
            rotate_into_tangent_plane(Vec3::new(0.0, 2.0, 0.0), n),
            Vec3::ZERO
        );
    }

    #[test]
    fn cap() {
        let (f, capped) = coulomb_cap(Vec3::new(3.0, 4.0, 0.0), 1.0);
        assert!(capped && (f.norm() - 1.0).abs() < 1e-15);
        let (f, capped) = coulomb_cap(Vec3::new(0.3, 0.4, 0.0), 1.0);
        assert!(!capped && f == Vec3::new(0.3, 0.4, 0.0));
        let (f, _) = coulomb_cap(Vec3::new(0.3f32, 0.4, 0.0), 0.0);
        assert_eq!(f, Vec3::ZERO);
    }
}
