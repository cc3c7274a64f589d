//! Energy: no law creates energy.
//!
//! Two statements, because an explicit integrator itself creates energy at
//! the onset and end of a contact (the spring acts from the first step
//! point inside, not from the instant of touch). For velocity Verlet on a
//! linear spring the ratio of kinetic energies after and before an elastic
//! collision ranges, over the phase of the touch within a step, from
//! 0.99997-1.00003 at 1% of the stable step to 0.93-1.08 at 70% and
//! 0.11-8.95 at 99.9% (docs/DOMAIN.md). No force law can prevent that, so:
//!
//! 1. Law level, at any step: over a closed loading-unloading cycle the
//!    work the normal law absorbs is >= 0 (= 0 for an elastic law).
//! 2. Integrated, oblique collisions with friction, rotation and damping at
//!    steps up to 5% of the stable one: the kinetic energy (translation
//!    and rotation) after separation exceeds the one before by at most the
//!    integrator's own error bound, `(2 dt / dt_stable)^2`.

use crate::common::domain::*;
use crate::common::{unit, v3, wide};
use crate::gen::*;
use crate::linear::model;
use demcontact::contact::ContactHistory;
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::{Real, Vec3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

#[derive(Clone, Debug)]
struct Cycle {
    params: LinearParams,
    radius: f64,
    mass: f64,
    max_fraction: f64,
    speed: f64,
    steps: usize,
}

fn cycle() -> impl Strategy<Value = Cycle> {
    (
        linear_params(),
        in_range(RADIUS),
        in_range(DENSITY),
        in_range(OVERLAP_FRACTION),
        magnitude(SPEED.1),
        1usize..200,
    )
        .prop_map(|(params, radius, rho, max_fraction, speed, steps)| Cycle {
            params,
            radius,
            mass: sphere_mass(radius, rho),
            max_fraction,
            speed,
            steps,
        })
}

/// Work absorbed by the normal law over 0 -> delta_max -> 0 (approaching
/// at `v`, then separating at `v`), by the trapezoidal rule on the same
/// points both ways: exact for a force linear in the overlap, so the
/// elastic parts cancel to rounding and what remains is the dashpot's.
fn cycle_absorbs_energy<T: Real>(c: &Cycle) -> Result<(), TestCaseError> {
    let law = model::<T>(&c.params).normal;
    let (m, v, r) = (T::c(c.mass), T::c(c.speed), T::c(c.radius));
    let d_max = c.max_fraction * c.radius;
    let at = |s: usize| T::c(d_max * s as f64 / c.steps as f64);
    let (mut load, mut unload, mut elastic) = (0.0, 0.0, 0.0);
    for s in 0..c.steps {
        let (a, b) = (at(s), at(s + 1));
        let dd = (b - a).to_f64();
        load += 0.5 * (law.force(a, v, r, m) + law.force(b, v, r, m)).to_f64() * dd;
        unload += 0.5 * (law.force(a, -v, r, m) + law.force(b, -v, r, m)).to_f64() * dd;
        elastic += 0.5 * (law.force(a, T::ZERO, r, m) + law.force(b, T::ZERO, r, m)).to_f64() * dd;
    }
    let absorbed = load - unload;
    let tol = 16.0 * T::EPSILON.to_f64() * (load.abs() + unload.abs() + elastic.abs());
    prop_assert!(absorbed >= -tol, "created {} (tol {tol})", -absorbed);
    Ok(())
}
property!(normal_cycle_absorbs, cycle(), cycle_absorbs_energy);

#[derive(Clone, Debug)]
struct Collision {
    params: LinearParams,
    ri: f64,
    rj: f64,
    mi: f64,
    mj: f64,
    normal: [f64; 3],
    /// log10 of delta_max / R_min mapped from [0, 1] to the range the
    /// precision resolves.
    depth: f64,
    /// Impact angle from the normal (rad).
    angle: f64,
    tangent_angle: f64,
    spins: ([f64; 3], [f64; 3]),
    phase: f64,
}

fn collision() -> impl Strategy<Value = Collision> {
    (
        linear_params(),
        (0.0..=1.0f64, 2.0 / 7.0..=1.0f64, 0.005..=0.05f64),
        (in_range(RADIUS), in_range(DENSITY)),
        (in_range(RADIUS), in_range(DENSITY)),
        direction(),
        0.0..=1.0f64,
        (0.0..=1.5f64, 0.0..=std::f64::consts::TAU),
        (vector(1.0), vector(1.0)),
        0.0..1.0f64,
    )
        .prop_map(
            |(
                mut params,
                (depth, kt_ratio, f),
                (ri, rhoi),
                (rj, rhoj),
                normal,
                _,
                (angle, ta),
                spins,
                phase,
            )| {
                params.kt = params.kn * kt_ratio;
                params.dt_fraction = f;
                Collision {
                    params,
                    ri,
                    rj,
                    mi: sphere_mass(ri, rhoi),
                    mj: sphere_mass(rj, rhoj),
                    normal,
                    depth,
                    angle,
                    tangent_angle: ta,
                    spins,
                    phase,
                }
            },
        )
}

fn kinetic(p: &[Particle<f64>; 2]) -> f64 {
    p.iter()
        .map(|q| {
            let (m, r) = (q.mass, q.radius);
            0.5 * m * q.velocity.norm_squared()
                + 0.5 * 0.4 * m * r * r * q.angular_velocity.norm_squared()
        })
        .sum()
}

/// An oblique collision integrated with velocity Verlet (translation and
/// rotation, solid spheres): at every step and after separation, the
/// kinetic energy stays below the initial one, up to the integrator's own
/// error.
fn no_energy_created<T: Real>(c: &Collision) -> Result<(), TestCaseError> {
    let m = model::<T>(&c.params);
    let m_eff = c.mi * c.mj / (c.mi + c.mj);
    // Tangential effective mass of two solid spheres: m* / 3.5.
    let dt = c.params.dt_fraction * stable_step(m_eff / 3.5, c.params.kn);
    // Overlap depth the precision resolves: 1e3 ulp of the pair's size and
    // up, to a tenth of the smaller radius. (f32 cannot resolve a collision
    // of a 1 m and a 1 um sphere: outside the accurate domain, skipped.)
    let r_min = c.ri.min(c.rj);
    let floor = (1e3 * T::EPSILON.to_f64() * (c.ri + c.rj) / r_min).max(1e-6);
    if floor > 1e-2 {
        return Ok(());
    }
    let lo = floor.log10();
    let depth = 10f64.powf(lo + c.depth * (-1.0 - lo));
    let vn = (depth * r_min * (c.params.kn / m_eff).sqrt()).min(SPEED.1);
    let n = c.normal;
    let nv = Vec3::from_array(n);
    // Two tangents: n x (the axis least aligned with n), and n x that.
    let axis = if n[0].abs() <= n[1].abs() && n[0].abs() <= n[2].abs() {
        Vec3::new(1.0, 0.0, 0.0)
    } else if n[1].abs() <= n[2].abs() {
        Vec3::new(0.0, 1.0, 0.0)
    } else {
        Vec3::new(0.0, 0.0, 1.0)
    };
    let t = nv.cross(axis);
    let t = t * (1.0 / t.norm());
    let bn = nv.cross(t);
    let dir = unit(c.tangent_angle, 0.0);
    let tangent = t * dir[0] + bn * dir[2];
    let vt = vn * c.angle.tan().min(10.0);
    let v_rel = nv * vn + tangent * vt;
    let speed = v_rel.norm();
    let gap = c.phase * vn * dt;
    let dist = c.ri + c.rj + gap;
    // The host's state is f64 (positions, velocities); the kernel sees it
    // in T relative to particle a, as a host with a local origin would pass
    // it.
    let a = Particle {
        position: Vec3::ZERO,
        velocity: Vec3::ZERO,
        angular_velocity: Vec3::from_array(c.spins.0.map(|w| w * speed / c.ri)),
        radius: c.ri,
        mass: c.mi,
    };
    let b = Particle {
        position: Vec3::from_array(n.map(|x| x * dist)),
        velocity: -v_rel,
        angular_velocity: Vec3::from_array(c.spins.1.map(|w| w * speed / c.rj)),
        radius: c.rj,
        mass: c.mj,
    };
    let local = |q: &Particle<f64>, origin: Vec3<f64>| Particle {
        position: v3::<T>((q.position - origin).to_array()),
        velocity: v3(q.velocity.to_array()),
        angular_velocity: v3(q.angular_velocity.to_array()),
        radius: T::c(q.radius),
        mass: T::c(q.mass),
    };
    let mut p = [a, b];
    let before = kinetic(&p);
    let dt_t = T::c(dt);
    let half = 0.5 * dt;
    let inertia = |q: &Particle<f64>| 0.4 * q.mass * q.radius * q.radius;
    let mut h = ContactHistory::default();
    let mut acc = [(Vec3::ZERO, Vec3::ZERO); 2];
    let mut touched = false;
    // The integrator's error, plus the rounding of the kernel's inputs
    // (positions to eps (R_i + R_j), against the deepest overlap, which the
    // speed limit may have made shallower than `depth`). Beyond 1% the
    // precision does not resolve the collision: outside the accurate domain.
    let deepest = vn * (m_eff / c.params.kn).sqrt();
    let rounding = 8.0 * T::EPSILON.to_f64() * (c.ri + c.rj) / deepest;
    if rounding > 1e-2 {
        return Ok(());
    }
    let bound = (2.0 * c.params.dt_fraction).powi(2) + rounding;
    for step in 0..20_000 {
        for (q, (a, al)) in p.iter_mut().zip(&acc) {
            q.velocity += *a * half;
            q.angular_velocity += *al * half;
            q.position += q.velocity * dt;
        }
        let origin = p[0].position;
        let contact = sphere_sphere(&local(&p[0], origin), &local(&p[1], origin));
        let f = m.evaluate(&contact, &mut h, dt_t);
        prop_assert!(f.force.is_finite() && f.torque_i.is_finite() && f.torque_j.is_finite());
        let (force, ti, tj) = (wide(f.force), wide(f.torque_i), wide(f.torque_j));
        acc = [
            (force * (1.0 / p[0].mass), ti * (1.0 / inertia(&p[0]))),
            (-force * (1.0 / p[1].mass), tj * (1.0 / inertia(&p[1]))),
        ];
        for (q, (a, al)) in p.iter_mut().zip(&acc) {
            q.velocity += *a * half;
            q.angular_velocity += *al * half;
        }
        // Kinetic energy alone at every step (what the springs store is
        // >= 0, so this is implied by the total), and the total at the end.
        let now = kinetic(&p);
        prop_assert!(
            now <= before * (1.0 + bound),
            "energy ratio {} > 1 + {bound} at step {step}",
            now / before
        );
        touched |= contact.touching();
        if touched && !contact.touching() {
            return Ok(());
        }
    }
    // Ends within the steps (a separation too slow for the positions to
    // resolve counts as ended: the energy was checked at every step).
    Ok(())
}
property!(
    oblique_collision_creates_no_energy,
    collision(),
    no_energy_created
);
