//! Whole collisions through the kernel, integrated with velocity Verlet,
//! against closed forms: Hertz (duration, restitution, damped restitution
//! map), Thornton-Ning (restitution), Mindlin oblique impacts (Coulomb cap,
//! rebound in the sliding and sticking limits).

use demcontact::calibration::restitution::hertz_from_alpha as restitution_from_alpha;
use demcontact::contact::{
    AdhesionLaw, ContactForces, ContactHistory, Model, NormalLaw, RollingLaw, TangentialLaw,
    TwistingLaw,
};
use demcontact::geometry::{sphere_sphere, sphere_wall, Particle, Wall};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::tangential::mindlin::Mindlin;
use demcontact::Vec3;

/// A rigid sphere for the integrator.
#[derive(Clone, Copy, Debug)]
struct Body {
    x: Vec3<f64>,
    v: Vec3<f64>,
    w: Vec3<f64>,
    radius: f64,
    mass: f64,
}

impl Body {
    fn sphere(x: Vec3<f64>, v: Vec3<f64>, radius: f64, density: f64) -> Self {
        Self {
            x,
            v,
            w: Vec3::ZERO,
            radius,
            mass: density * 4.0 / 3.0 * core::f64::consts::PI * radius.powi(3),
        }
    }
    fn inertia(&self) -> f64 {
        0.4 * self.mass * self.radius * self.radius
    }
    fn particle(&self) -> Particle<f64> {
        Particle {
            position: self.x,
            velocity: self.v,
            angular_velocity: self.w,
            radius: self.radius,
            mass: self.mass,
        }
    }
    fn kick(&mut self, force: Vec3<f64>, torque: Vec3<f64>, half_dt: f64) {
        self.v += force * (half_dt / self.mass);
        self.w += torque * (half_dt / self.inertia());
    }
}

/// What a collision produced.
struct Outcome {
    /// Time from touch to separation (s), interpolated at the zero
    /// crossings of the overlap.
    duration: f64,
    /// Bodies after separation.
    a: Body,
    b: Option<Body>,
    /// Largest |F_t| / (mu F_n) seen while touching (mu given by caller).
    max_friction_ratio: f64,
}

/// Integrates `a` against `b` (or the wall) with kick-drift-kick velocity
/// Verlet until the surfaces separate. The contact is evaluated with the
/// drifted positions and half-step velocities.
fn collide<N, Tg, Ro, Tw, Ad>(
    model: &Model<N, Tg, Ro, Tw, Ad>,
    mut a: Body,
    mut b: Option<Body>,
    wall: Option<Wall<f64>>,
    dt: f64,
    mu: f64,
) -> Outcome
where
    N: NormalLaw<f64>,
    Tg: TangentialLaw<f64>,
    Ro: RollingLaw<f64>,
    Tw: TwistingLaw<f64>,
    Ad: AdhesionLaw<f64>,
{
    let mut h = ContactHistory::default();
    let contact = |a: &Body, b: &Option<Body>| match (b, wall) {
        (Some(b), _) => sphere_sphere(&a.particle(), &b.particle()),
        (None, Some(w)) => sphere_wall(&a.particle(), &w),
        _ => unreachable!(),
    };
    let mut f = ContactForces::default();
    let (mut t, mut touch, mut ratio) = (0.0, None::<f64>, 0.0f64);
    let mut last_overlap = contact(&a, &b).overlap;
    for _ in 0..10_000_000 {
        a.kick(f.force, f.torque_i, 0.5 * dt);
        a.x += a.v * dt;
        if let Some(b) = b.as_mut() {
            b.kick(-f.force, f.torque_j, 0.5 * dt);
            b.x += b.v * dt;
        }
        t += dt;
        let c = contact(&a, &b);
        f = model.evaluate(&c, &mut h, dt);
        a.kick(f.force, f.torque_i, 0.5 * dt);
        if let Some(b) = b.as_mut() {
            b.kick(-f.force, f.torque_j, 0.5 * dt);
        }
        if c.overlap > 0.0 {
            if touch.is_none() {
                let s = last_overlap / (last_overlap - c.overlap);
                touch = Some(t - dt + s * dt);
            }
            if mu > 0.0 && f.normal_force > 0.0 {
                ratio = ratio.max(f.tangential_force.norm() / (mu * f.normal_force));
            }
        } else if let Some(t0) = touch {
            let s = last_overlap / (last_overlap - c.overlap);
            return Outcome {
                duration: t - dt + s * dt - t0,
                a,
                b,
                max_friction_ratio: ratio,
            };
        }
        last_overlap = c.overlap;
    }
    panic!("the collision did not end");
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// Two unequal spheres touching at t = 0, approaching at `v` along x.
fn head_on(v: f64, r_a: f64, r_b: f64, density: f64) -> (Body, Body) {
    let a = Body::sphere(Vec3::ZERO, Vec3::new(0.5 * v, 0.0, 0.0), r_a, density);
    let b = Body::sphere(
        Vec3::new(r_a + r_b, 0.0, 0.0),
        Vec3::new(-0.5 * v, 0.0, 0.0),
        r_b,
        density,
    );
    (a, b)
}

fn hertz_only(law: Hertz<f64>) -> Model<Hertz<f64>, (), (), (), ()> {
    Model {
        normal: law,
        tangential: (),
        rolling: (),
        twisting: (),
        adhesion: (),
    }
}

#[test]
fn hertz_head_on_duration_and_restitution() {
    let law = Hertz::new(1e8, HertzDamping::None, false).unwrap();
    let v = 1.0;
    let (a, b) = head_on(v, 1e-3, 0.6e-3, 2500.0);
    let (r_star, m_star) = (
        demcontact::geometry::effective_radius(a.radius, b.radius),
        demcontact::geometry::effective_mass(a.mass, b.mass),
    );
    let dmax = law.max_overlap(r_star, m_star, v).unwrap();
    // docs/REFERENCES.md H: t_c = 2.9432752 delta_max / v.
    let tc = 2.9432752 * dmax / v;
    assert!(rel(law.contact_duration(r_star, m_star, v).unwrap(), tc) < 1e-15);
    let out = collide(&hertz_only(law), a, Some(b), None, tc / 4000.0, 0.0);
    let b = out.b.unwrap();
    assert!(
        rel(out.duration, tc) < 5e-3,
        "duration {} vs {tc}",
        out.duration
    );
    let e = (b.v.x - out.a.v.x) / v;
    assert!((e - 1.0).abs() < 1e-4, "restitution {e}");
    // The momentum is conserved exactly (equal and opposite forces).
    let p = out.a.v * out.a.mass + b.v * b.mass;
    assert!((p.x - (a.mass - b.mass) * 0.5 * v).abs() < 1e-12 * a.mass);
}

#[test]
fn hertz_damped_restitution_matches_the_map() {
    for &clamp in &[false, true] {
        for &(damping, label) in &[
            (HertzDamping::CriticalFraction(0.1f64), "zeta 0.1"),
            (HertzDamping::Tsuji(0.8), "alpha 0.8"),
        ] {
            let law = Hertz::new(1e9, damping, clamp).unwrap();
            let expect = restitution_from_alpha(damping.alpha().unwrap(), clamp).unwrap();
            assert!((law.restitution().unwrap() - expect).abs() < 1e-12);
            // Restitution does not depend on the speed: two speeds.
            for &v in &[0.1, 2.0] {
                let (a, b) = head_on(v, 1e-3, 2e-3, 2500.0);
                let r = demcontact::geometry::effective_radius(a.radius, b.radius);
                let m = demcontact::geometry::effective_mass(a.mass, b.mass);
                let tc = law.contact_duration(r, m, v).unwrap();
                let out = collide(&hertz_only(law), a, Some(b), None, tc / 20000.0, 0.0);
                let e = (out.b.unwrap().v.x - out.a.v.x) / v;
                assert!(
                    rel(e, expect) < 5e-3,
                    "{label} clamp {clamp} v {v}: {e} vs {expect}"
                );
            }
        }
    }
}

#[test]
fn thornton_ning_head_on_restitution() {
    let law = ThorntonNing::new(1e9, 1e8, None).unwrap();
    let model = Model {
        normal: law,
        tangential: (),
        rolling: (),
        twisting: (),
        adhesion: (),
    };
    let (r_a, r_b, density) = (1e-3, 0.7e-3, 1500.0);
    let (a0, b0) = head_on(1.0, r_a, r_b, density);
    let r = demcontact::geometry::effective_radius(r_a, r_b);
    let m = demcontact::geometry::effective_mass(a0.mass, b0.mass);
    let vy = law.yield_velocity(r, m).unwrap();
    let elastic = Hertz::new(1e9, HertzDamping::None, false).unwrap();
    for &ratio in &[2.0, 5.0, 10.0, 100.0] {
        let v = ratio * vy;
        let (a, b) = head_on(v, r_a, r_b, density);
        // The elastic duration bounds the step's scale.
        let tc = elastic.contact_duration(r, m, v).unwrap();
        let out = collide(&model, a, Some(b), None, tc / 5000.0, 0.0);
        let e = (out.b.unwrap().v.x - out.a.v.x) / v;
        let closed = law.restitution(v, r, m).unwrap();
        assert!(rel(e, closed) < 5e-3, "v/v_y = {ratio}: {e} vs {closed}");
    }
    // Below the yield speed the impact is elastic.
    let (a, b) = head_on(0.5 * vy, r_a, r_b, density);
    let tc = elastic.contact_duration(r, m, 0.5 * vy).unwrap();
    let out = collide(&model, a, Some(b), None, tc / 4000.0, 0.0);
    let e = (out.b.unwrap().v.x - out.a.v.x) / (0.5 * vy);
    assert!((e - 1.0).abs() < 1e-4, "{e}");
}

/// Quasi-static load-unload-reload-unload on Thornton-Ning: the force is
/// continuous at every switch, unloading reaches zero at delta_p, reloading
/// retraces the unloading curve up to the largest overlap, then plastic
/// loading resumes on the loading line.
#[test]
fn thornton_ning_cycle() {
    for &limit in &[None, Some(6.0)] {
        let law = ThorntonNing::new(1e9, 1e8, None).unwrap();
        let r = 1e-3;
        let dy = law.yield_overlap(r);
        let law = ThorntonNing::new(1e9, 1e8, limit.map(|k| k * dy)).unwrap();
        let mut h = [0.0; 2];
        let n = 4000;
        let step = 4.0 * dy / n as f64;
        // Load to 4 delta_y.
        let mut path = Vec::new();
        for i in 1..=n {
            let d = step * i as f64;
            path.push((d, law.force(d, r, &mut h)));
        }
        let (d1, f1) = *path.last().unwrap();
        assert_eq!(h[0], d1);
        let dp = h[1];
        assert!(dp > 0.0 && dp < d1);
        // Unload to zero overlap, recording the unloading curve.
        let mut unload = Vec::new();
        for i in (0..n).rev() {
            let d = step * i as f64;
            let f = law.force(d, r, &mut h);
            unload.push((d, f));
            path.push((d, f));
            if d <= dp {
                assert_eq!(f, 0.0, "no force below delta_p");
            } else {
                assert!(f > 0.0);
            }
            assert_eq!(h, [d1, dp], "unloading keeps the history");
        }
        // Just above delta_p the force tends to zero as (delta - delta_p)^1.5.
        let eps = 1e-3 * (d1 - dp);
        let f_eps = law.force(dp + eps, r, &mut h);
        assert!(f_eps > 0.0 && f_eps < 1e-4 * f1, "{f_eps}");
        // Reload to 6 delta_y: below d1 the unloading curve exactly.
        for i in 1..=(3 * n / 2) {
            let d = step * i as f64;
            let f = law.force(d, r, &mut h);
            path.push((d, f));
            if i < n {
                let (du, fu) = unload[n - 1 - i];
                assert_eq!(du, d);
                assert_eq!(f, fu, "reloading at {d} retraces unloading");
            } else {
                // At d1 and beyond: the loading line (the limit, if any, is
                // not passed).
                assert!(rel(f, law.loading_force(d, r)) < 1e-9, "{d}");
            }
        }
        assert!(h[0] > d1, "plastic loading resumed");
        // Unload again.
        for i in (0..(3 * n / 2)).rev() {
            let d = step * i as f64;
            path.push((d, law.force(d, r, &mut h)));
        }
        // Continuity along the whole path: no jump larger than the largest
        // local slope (the elastic-unloading stiffness) times the step.
        let slope = 3.0 * law.loading_force(6.0 * dy, r) / (6.0 * dy - h[1]);
        for w in path.windows(2) {
            let ((da, fa), (db, fb)) = (w[0], w[1]);
            let jump = (fb - fa).abs();
            assert!(
                jump <= slope * (db - da).abs() + 1e-12,
                "jump {jump} between {da} and {db}"
            );
        }
    }
}

fn hertz_mindlin(e_star: f64, g_star: f64, mu: f64) -> Model<Hertz<f64>, Mindlin<f64>, (), (), ()> {
    Model {
        normal: Hertz::new(e_star, HertzDamping::None, false).unwrap(),
        tangential: Mindlin::new(g_star, mu, 0.0).unwrap(),
        rolling: (),
        twisting: (),
        adhesion: (),
    }
}

/// A sphere hitting a wall obliquely, sliding throughout: the tangential
/// impulse is mu times the normal impulse 2 m v_n (e = 1), so
/// `v_t' = v_t - 2 mu v_n`, `|w'| R = 5 mu v_n`; the friction force never
/// exceeds the Coulomb limit.
#[test]
fn mindlin_oblique_impact_sliding_limit() {
    let e_star = 1e9;
    let g_star = 0.8 * e_star / 2.0;
    let mu = 0.3;
    let model = hertz_mindlin(e_star, g_star, mu);
    let wall = Wall::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO).unwrap();
    let (vn, vt) = (0.5, 20.0 * mu * 0.5);
    let mut a = Body::sphere(
        Vec3::new(0.0, 0.0, 1e-3),
        Vec3::new(vt, 0.0, -vn),
        1e-3,
        2500.0,
    );
    a.x.z = a.radius;
    let tc = model.normal.contact_duration(a.radius, a.mass, vn).unwrap();
    let out = collide(&model, a, None, Some(wall), tc / 4000.0, mu);
    assert!(
        out.max_friction_ratio <= 1.0 + 1e-12,
        "{}",
        out.max_friction_ratio
    );
    assert!(out.max_friction_ratio > 0.999, "sliding throughout");
    let b = out.a;
    assert!((b.v.z - vn).abs() < 1e-4 * vn, "normal rebound {}", b.v.z);
    let expect = vt - 2.0 * mu * vn;
    assert!(rel(b.v.x, expect) < 1e-3, "{} vs {expect}", b.v.x);
    // The spin comes from the friction's moment about the centre, whose arm
    // is the distance to the wall plane, R - delta: smaller than R by up to
    // delta_max / R.
    let arm = model.normal.max_overlap(a.radius, a.mass, vn).unwrap() / a.radius;
    let spin = b.w.y * a.radius / (5.0 * mu * vn);
    assert!(spin < 1.0 && spin > 1.0 - arm, "spin {:?}", b.w);
    // Rebound angle from the normal: tan = (tan_in - 2 mu).
    let tan_out = b.v.x / b.v.z;
    assert!(rel(tan_out, vt / vn - 2.0 * mu) < 1e-3);
}

/// The sticking limit (mu large). With `G* = E* / 14` the tangential
/// compliance matches the normal one for a solid sphere
/// (`4 G*/E* (1 + m R^2 / I) = 1`): in Maw, Barber & Fawcett's theory
/// (1976, Wear 38, 101) in its no-slip limit the contact-point tangential
/// velocity then obeys the same equation as the normal velocity and is
/// reversed exactly, `u' = -u`. The kernel's Mindlin law rescales its
/// stored force by `a / a_prev` while the contact shrinks, so that it never
/// creates energy (the increments `k_t(a) dx` alone, kept while unloading,
/// do over non-proportional load cycles); that removes part of the
/// tangential energy, and the reversal is 0.83 instead of 1, never above
/// it. For a stiffer tangential response it is reversed less.
#[test]
fn mindlin_oblique_impact_sticking_limit() {
    let e_star = 1e10;
    let wall = Wall::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::ZERO).unwrap();
    let (vn, vt) = (0.1, 0.02);
    let mut beta = Vec::new();
    for &g_ratio in &[1.0 / 14.0, 0.4] {
        let mu = 1e3;
        let model = hertz_mindlin(e_star, g_ratio * e_star, mu);
        let a = Body::sphere(
            Vec3::new(0.0, 0.0, 1e-3),
            Vec3::new(vt, 0.0, -vn),
            1e-3,
            2500.0,
        );
        let tc = model.normal.contact_duration(a.radius, a.mass, vn).unwrap();
        let out = collide(&model, a, None, Some(wall), tc / 8000.0, mu);
        // The rescaled stored force falls like a, the limit mu F_n like
        // a^3: at the very end the cap takes over (the final micro-slip).
        assert!(out.max_friction_ratio <= 1.0 + 1e-12);
        let b = out.a;
        // Contact-point tangential velocity after: v + w x (R n), n = -z.
        let u_out = b.v.x + (b.w.cross(Vec3::new(0.0, 0.0, -a.radius))).x;
        beta.push(-u_out / vt);
        assert!((b.v.z - vn).abs() < 1e-3 * vn);
    }
    // No tangential energy created: the reversal is at most complete.
    assert!(beta[0] > 0.5 && beta[0] <= 1.0 + 3e-3, "beta {beta:?}");
    assert!(beta[1].abs() < beta[0], "beta {beta:?}");
}

/// The normal force of a model prepared through the C ABI
/// (`dc_model_prepare`), evaluated by `dc_model_evaluate`: the law the C
/// host gets, for the integrator above.
#[derive(Clone, Copy)]
struct Prepared(demcontact_ffi::model::ModelF64);

impl NormalLaw<f64> for Prepared {
    fn normal_force(
        &self,
        c: &demcontact::geometry::Contact<f64>,
        state: &mut [f64; 2],
    ) -> demcontact::contact::NormalResponse<f64> {
        let mut h = ContactHistory::<f64> {
            normal: *state,
            ..Default::default()
        };
        let mut out = ContactForces::<f64>::default();
        // SAFETY: valid pointers to live locals.
        let s =
            unsafe { demcontact_ffi::model::dc_model_evaluate(&self.0, c, 0.0, &mut h, &mut out) };
        assert_eq!(s, demcontact_ffi::Status::Ok);
        *state = h.normal;
        demcontact::contact::NormalResponse {
            force: out.normal_force,
            ..demcontact::contact::NormalResponse::ZERO
        }
    }
}

/// A Hertz model (E* = 1e9 Pa) prepared through the C ABI with the damping
/// form `form` and parameter `p`: the status and the model.
fn prepare_hertz_c(form: u32, p: f64, clamp: bool) -> (demcontact_ffi::Status, Prepared) {
    use demcontact_ffi::laws::DC_NORMAL_HERTZ;
    use demcontact_ffi::model::{dc_model_prepare, ModelF64, ModelSpec};
    let mut spec = ModelSpec::<f64> {
        normal_law: DC_NORMAL_HERTZ,
        ..Default::default()
    };
    spec.hertz.effective_modulus = 1e9;
    spec.hertz.damping_form = form;
    spec.hertz.damping_parameter = p;
    spec.hertz.clamp = u32::from(clamp);
    let mut m = ModelF64 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    let mut field = 0u32;
    // SAFETY: valid pointers to live locals.
    let s = unsafe { dc_model_prepare(&spec, &mut m, &mut field) };
    (s, Prepared(m))
}

/// The restitution a normal law delivers in a head-on impact at 1 m/s of
/// spheres of radii 1 mm and 2 mm (density 2500 kg/m^3), integrated by
/// [`collide`] at the step `t_c / steps`, `t_c` the undamped Hertz
/// duration with E* = 1e9 Pa.
fn delivered<N: NormalLaw<f64>>(law: N, steps: f64) -> f64 {
    let v = 1.0;
    let (a, b) = head_on(v, 1e-3, 2e-3, 2500.0);
    let r = demcontact::geometry::effective_radius(a.radius, b.radius);
    let m = demcontact::geometry::effective_mass(a.mass, b.mass);
    let tc = Hertz::new(1e9, HertzDamping::None, false)
        .unwrap()
        .contact_duration(r, m, v)
        .unwrap();
    let model = Model {
        normal: law,
        tangential: (),
        rolling: (),
        twisting: (),
        adhesion: (),
    };
    let out = collide(&model, a, Some(b), None, tc / steps, 0.0);
    (out.b.unwrap().v.x - out.a.v.x) / v
}

/// `DC_HERTZ_DAMPING_RESTITUTION` through the C ABI: the prepared model
/// delivers the requested restitution in an integrated impact, converging
/// with the step (this integrator is first order in the dashpot; the
/// 1e-5 check at a fine step is `capi/examples/restitution_table.rs`), and
/// targets below the documented lower end are refused (1e-9 used to be
/// accepted and then delivered 7.6e-6 unclamped, 2.5e-3 clamped).
#[test]
fn hertz_restitution_form_delivers_the_request() {
    use demcontact_ffi::laws::DC_HERTZ_DAMPING_RESTITUTION;
    use demcontact_ffi::Status;
    for &clamp in &[false, true] {
        for &e in &[0.9, 0.3, 0.01] {
            let (s, law) = prepare_hertz_c(DC_HERTZ_DAMPING_RESTITUTION, e, clamp);
            assert_eq!(s, Status::Ok);
            let coarse = (delivered(law, 2000.0) - e) / e;
            let fine = (delivered(law, 8000.0) - e) / e;
            assert!(fine.abs() < 2e-3, "{clamp} {e}: {fine}");
            // First order: the error shrinks about fourfold.
            assert!(
                fine.abs() < 0.4 * coarse.abs(),
                "{clamp} {e}: {coarse} {fine}"
            );
        }
        for &e in &[1e-9, 1e-7, 1e-4] {
            let (s, _) = prepare_hertz_c(DC_HERTZ_DAMPING_RESTITUTION, e, clamp);
            assert_eq!(s, Status::ErrNoSolution, "{clamp} {e}");
        }
    }
}
