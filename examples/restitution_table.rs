//! The linear spring-dashpot's damping fraction -> restitution and contact
//! duration, measured by integrating a head-on collision through the kernel
//! (velocity Verlet, dt = t_c / 200), printed beside the closed forms.
//!
//! Run: `cargo run --release --example restitution_table`

use demcontact::contact::{ContactHistory, Model};
use demcontact::damping::{linear_contact_duration, restitution_from_damping_fraction};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::{Error, Vec3};

/// Two equal spheres, each approaching at `v0`; returns (restitution,
/// duration) measured from the integration.
fn collide(stiffness: f64, mass: f64, zeta: f64, dt: f64) -> Result<(f64, f64), Error> {
    let model = Model {
        normal: LinearSpringDashpot::new(stiffness, zeta, false)?,
        tangential: (),
        rolling: (),
        adhesion: (),
    };
    let (radius, v0) = (1e-3, 0.1);
    let mut p = [
        Particle {
            position: Vec3::new(-radius + 0.25e-13, 0.0, 0.0),
            velocity: Vec3::new(v0, 0.0, 0.0),
            radius,
            mass,
            ..Default::default()
        },
        Particle {
            position: Vec3::new(radius - 0.25e-13, 0.0, 0.0),
            velocity: Vec3::new(-v0, 0.0, 0.0),
            radius,
            mass,
            ..Default::default()
        },
    ];
    let mut history = ContactHistory::default();
    // Forces at the moment of touch, as velocity Verlet starts.
    let f0 = model.evaluate(&sphere_sphere(&p[0], &p[1]), &mut history, dt);
    let mut acc = [f0.force.x / mass, -f0.force.x / mass];
    let mut acc_prev = acc;
    let (mut t, mut prev) = (0.0, (0.5e-13, -2.0 * v0, acc[1] - acc[0]));
    for _ in 0..1_000_000 {
        let mut v_half = [0.0; 2];
        for k in 0..2 {
            v_half[k] = p[k].velocity.x + 0.5 * acc[k] * dt;
            p[k].position.x += v_half[k] * dt;
            // The dashpot sees a second-order velocity prediction.
            p[k].velocity.x = v_half[k] + 0.5 * dt * (2.0 * acc[k] - acc_prev[k]);
            acc_prev[k] = acc[k];
        }
        t += dt;
        let f = model.evaluate(&sphere_sphere(&p[0], &p[1]), &mut history, dt);
        acc = [f.force.x / mass, -f.force.x / mass];
        for k in 0..2 {
            p[k].velocity.x = v_half[k] + 0.5 * acc[k] * dt;
        }
        let overlap = 2.0 * radius - (p[1].position.x - p[0].position.x);
        if overlap <= 0.0 {
            // Separation inside this step: solve the last in-contact state's
            // quadratic for the moment, take the velocity then.
            let (d, v_rel, a_rel) = prev;
            let (rate, a) = (-v_rel, -a_rel);
            let disc = rate * rate - 2.0 * a * d;
            let s = if a != 0.0 && disc >= 0.0 {
                let s1 = (-rate - disc.sqrt()) / a;
                if (0.0..=dt).contains(&s1) {
                    s1
                } else {
                    (-rate + disc.sqrt()) / a
                }
            } else {
                -d / rate
            };
            return Ok(((v_rel + a_rel * s) / (2.0 * v0), t - dt + s));
        }
        prev = (overlap, p[1].velocity.x - p[0].velocity.x, acc[1] - acc[0]);
    }
    Err(Error::NoSolution)
}

fn main() -> Result<(), Error> {
    let (stiffness, mass) = (1.0e4, 1.0e-3);
    let m_eff = mass / 2.0;
    println!("linear spring-dashpot, k_n = {stiffness:e} N/m, m* = {m_eff:e} kg, dt = t_c / 200");
    println!(
        "{:>6}  {:>10} {:>10} {:>9}  {:>12} {:>12} {:>9}",
        "zeta", "e (sim)", "e (exact)", "error", "t_c (sim)", "t_c (exact)", "error"
    );
    for zeta in [0.0, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9] {
        let e = restitution_from_damping_fraction(zeta)?;
        let tc = linear_contact_duration(stiffness, m_eff, zeta)?;
        let (e_sim, tc_sim) = collide(stiffness, mass, zeta, tc / 200.0)?;
        println!(
            "{zeta:>6.2}  {e_sim:>10.6} {e:>10.6} {:>+8.3}%  {tc_sim:>12.6e} {tc:>12.6e} {:>+8.3}%",
            100.0 * (e_sim - e) / e,
            100.0 * (tc_sim - tc) / tc
        );
    }
    Ok(())
}
