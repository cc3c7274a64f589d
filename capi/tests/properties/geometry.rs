//! Pair and wall kinematics (`demcontact::geometry`).

use crate::common::domain::*;
use crate::common::{v3, wide};
use crate::eps;
use crate::gen::*;
use demcontact::geometry::{effective_mass, effective_radius, sphere_sphere, sphere_wall, Wall};
use demcontact::Real;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Finite fields, unit normal, non-negative lever arms, tangential velocity
/// orthogonal to the normal; for every pair in the domain, coincident
/// centres included.
fn pair_kinematics_are_finite<T: Real>(p: &Pair) -> Result<(), TestCaseError> {
    let (a, b) = p.particles::<T>();
    let c = sphere_sphere(&a, &b);
    let e = eps::<T>();
    prop_assert!(c.overlap.is_finite() && c.approach_rate.is_finite());
    prop_assert!(c.normal.is_finite() && c.tangential_velocity.is_finite());
    prop_assert!(c.relative_rotation.is_finite());
    prop_assert!((c.normal.norm().to_f64() - 1.0).abs() <= 4.0 * e);
    prop_assert!(c.lever_i >= T::ZERO && c.lever_j >= T::ZERO);
    prop_assert!(c.effective_radius > T::ZERO && c.effective_mass > T::ZERO);
    let vt = wide(c.tangential_velocity);
    let n = wide(c.normal);
    let v_scale = vt.norm() + c.approach_rate.to_f64().abs();
    prop_assert!(
        vt.dot(n).abs() <= 8.0 * e * v_scale,
        "v_t . n = {}",
        vt.dot(n)
    );
    Ok(())
}
property!(
    pair_kinematics_finite,
    pair(Gap::AnyOrCoincident),
    pair_kinematics_are_finite
);

/// Swapping `i` and `j` negates the normal and the tangential velocity and
/// keeps the overlap and approach rate: exactly, since every operation is
/// sign-symmetric.
fn pair_kinematics_are_antisymmetric<T: Real>(p: &Pair) -> Result<(), TestCaseError> {
    let (a, b) = p.particles::<T>();
    let ab = sphere_sphere(&a, &b);
    let ba = sphere_sphere(&b, &a);
    prop_assert_eq!(ab.normal, -ba.normal);
    prop_assert_eq!(ab.overlap, ba.overlap);
    prop_assert_eq!(ab.approach_rate, ba.approach_rate);
    prop_assert_eq!(ab.tangential_velocity, -ba.tangential_velocity);
    prop_assert_eq!(ab.relative_rotation, -ba.relative_rotation);
    prop_assert_eq!((ab.lever_i, ab.lever_j), (ba.lever_j, ba.lever_i));
    Ok(())
}
property!(
    pair_antisymmetric,
    pair(Gap::Any),
    pair_kinematics_are_antisymmetric
);

/// The overlap computed from positions equals the one the pair was built
/// with, to the rounding of the positions (f32: a few ulp of |x| + R).
fn pair_overlap_is_accurate<T: Real>(p: &Pair) -> Result<(), TestCaseError> {
    let (a, b) = p.particles::<T>();
    let c = sphere_sphere(&a, &b);
    let size = p.xi.iter().chain(&p.xj).fold(0.0f64, |m, x| m.max(x.abs())) + p.ri + p.rj;
    let err = (c.overlap.to_f64() - p.overlap).abs();
    prop_assert!(
        err <= 8.0 * eps::<T>() * size,
        "overlap error {err} at size {size}"
    );
    Ok(())
}
property!(
    pair_overlap_accuracy,
    pair(Gap::Any),
    pair_overlap_is_accurate
);

#[derive(Clone, Debug)]
struct WallCase {
    p: Pair,
    normal: [f64; 3],
    normal_scale: f64,
    wall_velocity: [f64; 3],
}

fn wall_case() -> impl Strategy<Value = WallCase> {
    (
        pair(Gap::AnyOrCoincident),
        direction(),
        log_uniform(1e-10, 1e10),
        vector(SPEED.1),
    )
        .prop_map(|(p, normal, normal_scale, wall_velocity)| WallCase {
            p,
            normal,
            normal_scale,
            wall_velocity,
        })
}

/// Wall kinematics: any non-zero normal length is normalised; the contact
/// is finite, the normal unit, the lever non-negative, `v_t` orthogonal to
/// the normal; the overlap is `R - s`.
fn wall_kinematics_are_finite<T: Real>(w: &WallCase) -> Result<(), TestCaseError> {
    let (a, b) = w.p.particles::<T>();
    let wall = Wall::new(
        b.position,
        v3::<T>(w.normal.map(|c| c * w.normal_scale)),
        v3(w.wall_velocity),
    )
    .map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
    let c = sphere_wall(&a, &wall);
    let e = eps::<T>();
    prop_assert!(c.overlap.is_finite() && c.approach_rate.is_finite());
    prop_assert!(c.normal.is_finite() && c.tangential_velocity.is_finite());
    prop_assert!((c.normal.norm().to_f64() - 1.0).abs() <= 4.0 * e);
    prop_assert!(c.lever_i >= T::ZERO && c.lever_j == T::ZERO);
    let vt = wide(c.tangential_velocity);
    let v_scale = vt.norm() + c.approach_rate.to_f64().abs();
    prop_assert!(vt.dot(wide(c.normal)).abs() <= 8.0 * e * v_scale);
    // s = (x - p) . n_w
    let d = wide(a.position - wall.point);
    let s = d.dot(wide(wall.normal));
    let size = d.norm() + a.radius.to_f64();
    prop_assert!((c.overlap.to_f64() - (a.radius.to_f64() - s)).abs() <= 8.0 * e * size);
    Ok(())
}
property!(
    wall_kinematics_finite,
    wall_case(),
    wall_kinematics_are_finite
);

/// `min/2 <= R* <= min` and the same for `m*`, for any magnitudes in the
/// domain (no overflow in f32).
fn effective_values_are_bounded<T: Real>(p: &Pair) -> Result<(), TestCaseError> {
    let e = 4.0 * eps::<T>();
    for (x, y) in [(p.ri, p.rj), (p.mi, p.mj)] {
        let (tx, ty) = (T::c(x), T::c(y));
        let lo = tx.min(ty).to_f64();
        let r = effective_radius(tx, ty).to_f64();
        let m = effective_mass(tx, ty).to_f64();
        for v in [r, m] {
            prop_assert!(
                v <= lo * (1.0 + e) && v >= 0.5 * lo * (1.0 - e),
                "{v} vs {lo}"
            );
        }
    }
    Ok(())
}
property!(
    effective_values,
    pair(Gap::Any),
    effective_values_are_bounded
);
