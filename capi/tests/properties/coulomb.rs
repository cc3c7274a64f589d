//! Incremental tangential spring with Coulomb limit
//! (`demcontact::tangential`), alone and inside the model.

use crate::common::domain::*;
use crate::common::{v3, wide};
use crate::eps;
use crate::gen::*;
use crate::linear::{case, model, Case};
use demcontact::contact::ContactHistory;
use demcontact::geometry::sphere_sphere;
use demcontact::tangential::rotate_into_tangent_plane;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::{Real, Vec3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// History invariants after one step of a touching contact: the Coulomb
/// cap holds (`|F_t| <= mu |F_n|`), the stored displacement lies in the
/// tangent plane, and a capped step stores the displacement that
/// reproduces the capped force (radial return).
fn history_invariants<T: Real>(k: &Case) -> Result<(), TestCaseError> {
    let m = model::<T>(&k.params);
    let (a, b) = k.pair.particles::<T>();
    let c = sphere_sphere(&a, &b);
    if c.overlap <= T::ZERO {
        return Ok(());
    }
    let dt = T::c(k.params.dt(k.pair.effective_mass()));
    let mut h = ContactHistory {
        tangential: v3(k.history),
        ..Default::default()
    };
    let before = wide(h.tangential);
    let out = m.evaluate(&c, &mut h, dt);
    let e = eps::<T>();
    let ft = wide(out.tangential_force).norm();
    let cap = (m.tangential.friction * out.normal_force.abs()).to_f64();
    prop_assert!(ft <= cap * (1.0 + 4.0 * e), "|F_t| = {ft} > cap {cap}");
    let xi = wide(h.tangential);
    let n = wide(c.normal);
    // v_t is orthogonal to n to the rounding of v_rel; a capped step stores
    // -(F + c_t v_t) / k_t, so its error carries c_t / k_t.
    let ct = m.tangential.damping_factor * c.effective_mass.sqrt();
    let v_rel = wide(c.tangential_velocity).norm() + c.approach_rate.to_f64().abs();
    let lag = dt.to_f64() + (ct / m.tangential.stiffness).to_f64();
    // The rotation's in-plane direction is exact to eps |h| / |h_plane|
    // (at most sqrt(eps): closer to parallel, the history is dropped).
    let in_plane = before.reject(n).norm();
    let tilt = if in_plane > 0.0 {
        before.norm() / in_plane
    } else {
        1.0
    };
    let size = (before.norm() + xi.norm()) * tilt.min(1.0 / e.sqrt()) + v_rel * lag;
    prop_assert!(xi.dot(n).abs() <= 32.0 * e * size, "xi . n = {}", xi.dot(n));
    // Whatever was stored reproduces the force returned (capped or not).
    let rebuilt = -(h.tangential * m.tangential.stiffness) - c.tangential_velocity * ct;
    let spring = (m.tangential.stiffness * h.tangential.norm()).to_f64();
    let dash = (ct * c.tangential_velocity.norm()).to_f64();
    let err = (wide(rebuilt) - wide(out.tangential_force)).norm();
    prop_assert!(
        err <= 16.0 * e * (spring + dash + ft),
        "rebuilt off by {err}"
    );
    Ok(())
}
property!(
    history_in_plane_and_capped,
    case(Gap::Touching),
    history_invariants
);

#[derive(Clone, Debug)]
struct CapCase {
    kt: f64,
    mu: f64,
    normal_force: f64,
    direction: [f64; 3],
    normal: [f64; 3],
    h: f64,
}

fn cap_case() -> impl Strategy<Value = CapCase> {
    (
        in_range(STIFFNESS),
        log_uniform(1e-3, FRICTION.1),
        log_uniform(1e-12, 1e9),
        direction(),
        direction(),
        log_uniform(1e-6, 1e-1),
    )
        .prop_map(|(kt, mu, normal_force, direction, normal, h)| CapCase {
            kt,
            mu,
            normal_force,
            direction,
            normal,
            h,
        })
}

/// Continuity across the stick/slip switch: at displacements `(1 -/+ h)`
/// times the one where the spring force reaches the cap, the forces differ
/// by at most `2 h mu F_n` (plus rounding), and the capped one is at the cap.
fn cap_is_continuous<T: Real>(k: &CapCase) -> Result<(), TestCaseError> {
    let law = CoulombSpring::new(T::c(k.kt), T::c(k.mu), T::ZERO).unwrap();
    let n = v3::<T>(k.normal);
    let dir = rotate_into_tangent_plane(v3::<T>(k.direction), n);
    if dir == Vec3::ZERO {
        return Ok(());
    }
    let dir = dir * (T::ONE / dir.norm());
    let limit = k.mu * k.normal_force;
    let at_cap = limit / k.kt;
    let force = |s: f64| {
        let mut xi = dir * T::c(at_cap * s);
        law.step(
            &mut xi,
            n,
            Vec3::ZERO,
            T::ZERO,
            T::c(k.normal_force),
            T::ONE,
            T::ZERO,
        )
    };
    let (below, above) = (force(1.0 - k.h), force(1.0 + k.h));
    let e = eps::<T>();
    let jump = (wide(above) - wide(below)).norm();
    prop_assert!(
        jump <= limit * (2.0 * k.h + 16.0 * e),
        "jump {jump} at cap {limit}"
    );
    prop_assert!((wide(above).norm() - limit).abs() <= 8.0 * e * limit);
    Ok(())
}
property!(continuous_across_cap, cap_case(), cap_is_continuous);

/// Rotating the history into a new tangent plane keeps its length and
/// makes it orthogonal to the normal (or drops it when it was parallel).
fn rotation_keeps_length<T: Real>(k: &CapCase) -> Result<(), TestCaseError> {
    let h = v3::<T>(k.direction) * T::c(k.h);
    let n = v3::<T>(k.normal);
    let r = rotate_into_tangent_plane(h, n);
    prop_assert!(r.is_finite());
    let e = eps::<T>();
    let len = wide(h).norm();
    if r != Vec3::ZERO {
        // The in-plane part is computed to eps |h| absolute, so its
        // direction to eps |h| / |p| relative.
        let p = wide(h.reject(n)).norm();
        prop_assert!((wide(r).norm() - len).abs() <= 8.0 * e * len);
        prop_assert!(wide(r).dot(wide(n)).abs() <= 8.0 * e * len * (len / p));
    } else {
        // Dropped only when (nearly) parallel to n.
        let p = wide(h.reject(n)).norm();
        prop_assert!(p <= 2.0 * e.sqrt() * len + 1e-300, "dropped {p} of {len}");
    }
    Ok(())
}
property!(rotation_preserves_length, cap_case(), rotation_keeps_length);
