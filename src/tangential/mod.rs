//! Tangential contact laws with a Coulomb limit (TriaxialVoigt Eqs. 8-9; Persson2013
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
/// length (docs/REFERENCES.md C, step 1):
/// `h <- (h - (h.n) n) |h| / |h - (h.n) n|`.
///
/// Zero stays zero. When `h` is parallel to `n` to within rounding (its
/// in-plane part is below `sqrt(epsilon) |h|`), the in-plane direction is
/// noise: the result is then the zero vector, i.e. the history is dropped.
/// Any magnitude of `h` is kept, also one whose square underflows (in f32
/// below 1.1e-19, e.g. a tangential spring displacement in m of a micron
/// particle): such a vector is rotated at unit scale. Never NaN for finite
/// input.
#[inline(always)]
#[must_use]
pub fn rotate_into_tangent_plane<T: Real>(h: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    let len2 = h.norm_squared();
    let p = h.reject(n);
    let p2 = p.norm_squared();
    if p2 >= T::MIN_POSITIVE {
        if p2 > T::EPSILON * len2 {
            p * (len2 / p2).sqrt()
        } else {
            Vec3::ZERO
        }
    } else if h == Vec3::ZERO {
        Vec3::ZERO
    } else {
        rotate_tiny(h, n)
    }
}

/// [`rotate_into_tangent_plane`] for a non-zero `h` whose in-plane part
/// has a square below the smallest normal number: `h` is divided by its
/// largest component, rotated, and scaled back. Rare, but inlined: a
/// call in the middle of the contact loop, even one never taken, slowed the
/// batch loop by up to 30 ns per contact (f32 Hertz + Mindlin + rolling,
/// `perf/`), presumably through the register allocation of the loop around
/// it (every vector register is caller-saved on x86-64).
#[inline(always)]
fn rotate_tiny<T: Real>(h: Vec3<T>, n: Vec3<T>) -> Vec3<T> {
    let s = h.x.abs().max(h.y.abs()).max(h.z.abs());
    // s > 0 (h is not zero), and each |component| / s <= 1: no overflow.
    let u = Vec3::new(h.x / s, h.y / s, h.z / s);
    let len2 = u.norm_squared();
    let p = u.reject(n);
    let p2 = p.norm_squared();
    if p2 >= T::MIN_POSITIVE && p2 > T::EPSILON * len2 {
        p * ((len2 / p2).sqrt() * s)
    } else {
        Vec3::ZERO
    }
}

/// Scales the trial force `f` onto the Coulomb limit `|f| <= limit`
/// (radial return). Returns the capped force and `true` if it was capped.
///
/// Domain: `limit >= 0`. A zero limit gives the zero force. Forces whose
/// square underflows (in f32 below 1.1e-19 N) are capped correctly too,
/// at unit scale.
#[inline(always)]
#[must_use]
pub fn coulomb_cap<T: Real>(f: Vec3<T>, limit: T) -> (Vec3<T>, bool) {
    let f2 = f.norm_squared();
    if f2 > limit * limit {
        if f2 >= T::MIN_POSITIVE {
            // f2 > 0 here, so the division is safe.
            (f * (limit / f2.sqrt()), true)
        } else {
            cap_tiny(f, limit)
        }
    } else if f2 < T::MIN_POSITIVE && f != Vec3::ZERO {
        cap_tiny(f, limit)
    } else {
        (f, false)
    }
}

/// [`coulomb_cap`] for a non-zero `f` whose square is below the smallest
/// normal number: compared and scaled at unit scale. Rare, but inlined
/// (see [`rotate_tiny`]).
#[inline(always)]
fn cap_tiny<T: Real>(f: Vec3<T>, limit: T) -> (Vec3<T>, bool) {
    let s = f.x.abs().max(f.y.abs()).max(f.z.abs());
    // s > 0 (f is not zero); limit / s may be large but not NaN.
    let u = Vec3::new(f.x / s, f.y / s, f.z / s);
    let l = limit / s;
    let u2 = u.norm_squared();
    if u2 > l * l {
        (u * (limit / u2.sqrt()), true)
    } else {
        (f, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_keeps_length_check_value() {
        // docs/REFERENCES.md C: xi = (3,0,4)e-6, n = (0,0,1) -> (5,0,0)e-6.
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
    fn tiny_f32_history_is_not_dropped() {
        // Regression: a displacement whose square underflows in f32 (here
        // 1.6e-20 m: a micron particle at 1e9 N/m) was dropped by the
        // rotation, so the tangential spring of such contacts never built up.
        let n = Vec3::new(0.0f32, 0.0, 1.0);
        let h = Vec3::new(1.6e-20f32, 0.0, 2e-21);
        let r = rotate_into_tangent_plane(h, n);
        assert!(r.z == 0.0 && r.y == 0.0);
        let len = (1.6e-20f64.powi(2) + 2e-21f64.powi(2)).sqrt();
        assert!((r.x as f64 - len).abs() < 1e-6 * len, "{r:?}");
        // Parallel to n at tiny scale is still dropped, not NaN.
        assert_eq!(
            rotate_into_tangent_plane(Vec3::new(0.0f32, 0.0, 1e-30), n),
            Vec3::ZERO
        );
        // Subnormal components stay finite.
        let r = rotate_into_tangent_plane(Vec3::new(1e-44f32, 1e-45, 0.0), n);
        assert!(r.is_finite() && r.x > 0.0);
    }

    #[test]
    fn tiny_f32_force_is_capped() {
        // Regression: |f|^2 underflowed to 0 and the cap was not applied.
        let (f, capped) = coulomb_cap(Vec3::new(3e-23f32, 4e-23, 0.0), 1e-24);
        assert!(capped);
        assert!(
            ((f.x as f64).hypot(f.y as f64) - 1e-24).abs() < 1e-30,
            "{f:?}"
        );
        let (f, capped) = coulomb_cap(Vec3::new(3e-23f32, 4e-23, 0.0), 1e-21);
        assert!(!capped && f == Vec3::new(3e-23, 4e-23, 0.0));
        let (f, capped) = coulomb_cap(Vec3::new(3e-23f32, 4e-23, 0.0), 0.0);
        assert!(capped && f == Vec3::ZERO);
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
