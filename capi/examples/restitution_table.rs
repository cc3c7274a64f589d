//! Restitution measured by integrating a head-on collision through the
//! kernel (velocity Verlet; the dashpot sees a second-order velocity
//! prediction; the moment of separation solved from the last step's
//! quadratic), printed beside the closed forms:
//!
//! 1. the linear spring-dashpot's damping fraction -> restitution and
//!    contact duration (dt = t_c / 200);
//! 2. the Hertz law prepared through the C ABI with the damping form
//!    `DC_HERTZ_DAMPING_RESTITUTION`, clamped and unclamped: the
//!    restitution it delivers against the one requested, at
//!    dt = t_c / 20000 (`t_c` the undamped Hertz duration), over the
//!    accepted range down to its documented lower end, and the refusal
//!    (`DC_STATUS_ERR_NO_SOLUTION`) just below it. The run fails (exit
//!    status 1) if a delivered restitution is off by more than 1e-5
//!    relative, or if a prepare takes longer than the bound in
//!    docs/LAWS.md.
//!
//! Run: `cargo run --release -p demcontact-ffi --example restitution_table`

use demcontact::calibration::restitution::{hertz_restitution_min, linear as linear_restitution};
use demcontact::calibration::timestep::linear_contact_duration;
use demcontact::contact::{ContactForces, ContactHistory, Model, NormalLaw, NormalResponse};
use demcontact::geometry::{sphere_sphere, Contact, Particle};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::{Error, Vec3};
use demcontact_ffi::laws::{DC_HERTZ_DAMPING_RESTITUTION, DC_NORMAL_HERTZ};
use demcontact_ffi::model::{dc_model_evaluate, dc_model_prepare, ModelF64, ModelSpec};
use demcontact_ffi::Status;

/// Two equal spheres of radius 1 mm and mass `mass`, each approaching at
/// `v0`, under the normal law `law`; returns (restitution, duration)
/// measured from the integration.
fn collide<N: NormalLaw<f64>>(law: N, mass: f64, v0: f64, dt: f64) -> Result<(f64, f64), Error> {
    let model = Model {
        normal: law,
        tangential: (),
        rolling: (),
        twisting: (),
        adhesion: (),
    };
    let radius = 1e-3;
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
    for _ in 0..100_000_000 {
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

/// The normal force of a model prepared by `dc_model_prepare`, evaluated
/// by `dc_model_evaluate`: the law a C host gets.
#[derive(Clone, Copy)]
struct Prepared(ModelF64);

impl NormalLaw<f64> for Prepared {
    fn normal_force(&self, c: &Contact<f64>, state: &mut [f64; 2]) -> NormalResponse<f64> {
        let mut h = ContactHistory::<f64> {
            normal: *state,
            ..Default::default()
        };
        let mut out = ContactForces::<f64>::default();
        // SAFETY: valid pointers to live locals.
        let s = unsafe { dc_model_evaluate(&self.0, c, 0.0, &mut h, &mut out) };
        assert_eq!(s, Status::Ok);
        *state = h.normal;
        NormalResponse {
            force: out.normal_force,
            ..NormalResponse::ZERO
        }
    }
}

/// Prepares the Hertz law (E* = `modulus`) with the damping form
/// `DC_HERTZ_DAMPING_RESTITUTION` and restitution `e`: the status, the
/// model and the time the prepare took.
fn prepare_restitution(modulus: f64, e: f64, clamp: bool) -> (Status, Prepared, f64) {
    let mut spec = ModelSpec::<f64> {
        normal_law: DC_NORMAL_HERTZ,
        ..Default::default()
    };
    spec.hertz.effective_modulus = modulus;
    spec.hertz.damping_form = DC_HERTZ_DAMPING_RESTITUTION;
    spec.hertz.damping_parameter = e;
    spec.hertz.clamp = u32::from(clamp);
    let mut m = ModelF64 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    let mut field = 0u32;
    let start = std::time::Instant::now();
    // SAFETY: valid pointers to live locals.
    let s = unsafe { dc_model_prepare(&spec, &mut m, &mut field) };
    (s, Prepared(m), start.elapsed().as_secs_f64())
}

/// Integration steps per undamped Hertz contact duration.
const HERTZ_STEPS: f64 = 400_000.0;
/// The accuracy promised for `DC_HERTZ_DAMPING_RESTITUTION` (docs/LAWS.md).
const HERTZ_TOLERANCE: f64 = 1e-5;
/// The bound on one prepare (s) stated in docs/LAWS.md.
const PREPARE_BOUND: f64 = 1e-3;

/// Part 2: returns the number of failed checks.
fn hertz_restitution_table() -> Result<usize, Error> {
    let (modulus, radius, density, v0) = (1e9, 1e-3, 2500.0, 0.5);
    let mass = density * 4.0 / 3.0 * core::f64::consts::PI * radius * radius * radius;
    let tc = Hertz::new(modulus, HertzDamping::None, false)?.contact_duration(
        0.5 * radius,
        0.5 * mass,
        2.0 * v0,
    )?;
    println!();
    println!(
        "Hertz, DC_HERTZ_DAMPING_RESTITUTION, E* = {modulus:e} Pa, m* = {:e} kg, \
         dt = t_c / {HERTZ_STEPS} (t_c = {tc:.4e} s undamped)",
        0.5 * mass
    );
    println!(
        "{:>7} {:>10}  {:>13} {:>10}  {:>10}",
        "clamp", "e (asked)", "e (delivered)", "error", "prepare"
    );
    let mut failures = 0;
    let mut slowest = 0.0f64;
    for clamp in [false, true] {
        let e_min = hertz_restitution_min(clamp);
        for e in [1.0, 0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.03, 0.01, e_min] {
            if e < e_min {
                continue;
            }
            let (s, law, time) = prepare_restitution(modulus, e, clamp);
            slowest = slowest.max(time);
            if s != Status::Ok {
                println!("{clamp:>7} {e:>10.3e}  refused: {s:?}");
                failures += 1;
                continue;
            }
            let (delivered, _) = collide(law, mass, v0, tc / HERTZ_STEPS)?;
            let error = (delivered - e) / e;
            let ok = error.abs() <= HERTZ_TOLERANCE;
            failures += usize::from(!ok);
            println!(
                "{clamp:>7} {e:>10.3e}  {delivered:>13.7e} {error:>+10.2e}  {:>8.1} us{}",
                1e6 * time,
                if ok { "" } else { "  FAIL" }
            );
        }
        // Just below the lower end: refused.
        let below = e_min * (1.0 - 1e-9);
        let (s, _, time) = prepare_restitution(modulus, below, clamp);
        slowest = slowest.max(time);
        let ok = s == Status::ErrNoSolution;
        failures += usize::from(!ok);
        println!(
            "{clamp:>7} {below:>10.3e}  {s:?}{}",
            if ok {
                ""
            } else {
                "  FAIL (expected ErrNoSolution)"
            }
        );
    }
    let ok = slowest <= PREPARE_BOUND;
    failures += usize::from(!ok);
    println!(
        "slowest prepare: {:.1} us (bound {:.0} us){}",
        1e6 * slowest,
        1e6 * PREPARE_BOUND,
        if ok { "" } else { "  FAIL" }
    );
    Ok(failures)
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
        let e = linear_restitution(zeta)?;
        let tc = linear_contact_duration(stiffness, m_eff, zeta)?;
        let law = LinearSpringDashpot::new(stiffness, zeta, false)?;
        let (e_sim, tc_sim) = collide(law, mass, 0.1, tc / 200.0)?;
        println!(
            "{zeta:>6.2}  {e_sim:>10.6} {e:>10.6} {:>+8.3}%  {tc_sim:>12.6e} {tc:>12.6e} {:>+8.3}%",
            100.0 * (e_sim - e) / e,
            100.0 * (tc_sim - tc) / tc
        );
    }
    let failures = hertz_restitution_table()?;
    if failures > 0 {
        eprintln!("{failures} check(s) failed");
        std::process::exit(1);
    }
    Ok(())
}
