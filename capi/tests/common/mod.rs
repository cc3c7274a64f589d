//! Shared by the integration tests: the documented domain and helpers to
//! build inputs in either precision.
#![allow(dead_code)] // each test binary uses a subset

pub mod domain;

use demcontact::geometry::Particle;
use demcontact::{Real, Vec3};

/// `Vec3<T>` from `f64` components (rounded to nearest for `f32`).
pub fn v3<T: Real>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]))
}

/// `Vec3<f64>` of a `Vec3<T>` (exact).
pub fn wide<T: Real>(v: Vec3<T>) -> Vec3<f64> {
    Vec3::new(v.x.to_f64(), v.y.to_f64(), v.z.to_f64())
}

/// A particle in `T` from `f64` values.
pub fn particle<T: Real>(x: [f64; 3], v: [f64; 3], w: [f64; 3], r: f64, m: f64) -> Particle<T> {
    Particle {
        position: v3(x),
        velocity: v3(v),
        angular_velocity: v3(w),
        radius: T::c(r),
        mass: T::c(m),
    }
}

/// The unit vector of spherical angles `theta` (polar, 0..pi) and `phi`.
pub fn unit(theta: f64, phi: f64) -> [f64; 3] {
    [
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    ]
}

/// Relative difference `|a - b| / scale` with `scale > 0` the magnitude that
/// sets the rounding error (not necessarily `|b|`: sums that cancel are
/// compared at the size of their terms).
pub fn rel(a: f64, b: f64, scale: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / scale.max(f64::MIN_POSITIVE)
    }
}
