//! Cost per contact of the Hertz, Thornton-Ning, Mindlin, rolling and
//! adhesion laws and their typical combinations, with the kinematics from
//! positions and velocities included:
//!
//! - `rust`: the generic `Model` over the laws, inlined;
//! - `c_call`: through the C descriptor, one `dc_model_evaluate_pair` call
//!   per contact;
//! - `c_batch`: through the C descriptor, one `dc_model_evaluate_pairs`
//!   call for all contacts (structure of arrays);
//!
//! in f64 and f32; and the group `hertz_only`, which sets the descriptor
//! with only a Hertz law against a Hertz-only path written for the purpose
//! (the same checks and outputs as the C entry point, nothing else), single
//! call and batch. The purpose-written functions get `dt` (and `n`) through
//! `black_box`, as the library's entry points get them from their callers:
//! otherwise the compiler specialises them to the benchmark's constants
//! (folding the `dt` checks away), which no library entry point can have.
//!
//! Each iteration evaluates 1024 distinct contacts (with their histories);
//! criterion's time per iteration divided by 1024 is the cost per contact.
//! Run: `cargo bench --bench laws -- --warm-up-time 1 --measurement-time 3`.

// Each case owns its buffers on the heap (it lives in a boxed closure).
#![allow(clippy::useless_vec)]

use criterion::{black_box, Criterion, Throughput};
use demcontact::adhesion::linear::LinearAdhesion;
use demcontact::contact::{
    AdhesionLaw, ContactForces, ContactHistory, Model, NormalLaw, RollingLaw, TangentialLaw,
};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::rolling::constant_torque::{ConstantTorque, RollingFriction};
use demcontact::rolling::epsd::Epsd;
use demcontact::tangential::mindlin::Mindlin;
use demcontact::{Real, Vec3};
use demcontact_ffi::batch::{dc_model_evaluate_pairs, dc_model_evaluate_pairs_f32, Bodies};
use demcontact_ffi::classic_laws::{
    ConstantTorqueSpec, EpsdSpec, HertzSpec, LinearAdhesionSpec, MindlinSpec, ThorntonNingSpec,
    DC_ADHESION_LINEAR, DC_HERTZ_DAMPING_CRITICAL_FRACTION, DC_NORMAL_HERTZ,
    DC_NORMAL_THORNTON_NING, DC_ROLLING_CONSTANT_TORQUE, DC_ROLLING_EPSD, DC_TANGENTIAL_MINDLIN,
};
use demcontact_ffi::model::{
    dc_model_evaluate_pair, dc_model_evaluate_pair_f32, dc_model_prepare, dc_model_prepare_f32,
    ModelF32, ModelF64, ModelSpec,
};
use demcontact_ffi::Status;

const N: usize = 1024;
const DT: f64 = 1e-6;

/// 1024 unequal pairs, overlaps from 0.1% to 1% of the smaller radius,
/// sliding and rolling.
fn pairs<T: Real>() -> Vec<(Particle<T>, Particle<T>)> {
    (0..N)
        .map(|k| {
            let s = k as f64 / N as f64;
            let c = |x: f64| T::c(x);
            let i = Particle {
                position: Vec3::new(c(0.0), c(0.0), c(0.0)),
                velocity: Vec3::new(c(0.1 * s), c(-0.05), c(0.02)),
                angular_velocity: Vec3::new(c(2.0), c(3.0 * s), c(-1.0)),
                radius: c(1e-3),
                mass: c(1e-5),
            };
            let j = Particle {
                position: Vec3::new(c(2.5e-3 - 1e-6 * (1.0 + 9.0 * s)), c(1e-5 * s), c(0.0)),
                velocity: Vec3::new(c(-0.1), c(0.0), c(0.01 * s)),
                angular_velocity: Vec3::new(c(-1.0), c(0.5), c(2.0 * s)),
                radius: c(1.5e-3),
                mass: c(3.4e-5),
            };
            (i, j)
        })
        .collect()
}

/// The laws, once for Rust and once as a descriptor spec.
fn hertz<T: Real>() -> Hertz<T> {
    Hertz::new(T::c(1e8), HertzDamping::CriticalFraction(T::c(0.2)), false).unwrap()
}
fn thornton_ning<T: Real>() -> ThorntonNing<T> {
    ThorntonNing::new(T::c(1e8), T::c(2e6), None).unwrap()
}
fn mindlin<T: Real>() -> Mindlin<T> {
    Mindlin::new(T::c(4e7), T::c(0.4), T::ZERO).unwrap()
}
fn constant_torque<T: Real>() -> ConstantTorque<T> {
    ConstantTorque::new(RollingFriction::Length(T::c(1e-5)), T::ONE, T::c(0.4)).unwrap()
}
fn epsd<T: Real>() -> Epsd<T> {
    Epsd::new(T::c(0.1), T::c(1e4), T::c(0.3), T::c(5.6)).unwrap()
}
fn adhesion<T: Real>() -> LinearAdhesion<T> {
    LinearAdhesion::new(T::c(1e-4), T::c(10.0)).unwrap()
}

fn spec<T: Real>(normal: u32, tangential: u32, rolling: u32, adhesion_law: u32) -> ModelSpec<T> {
    ModelSpec {
        normal_law: normal,
        tangential_law: tangential,
        rolling_law: rolling,
        adhesion_law,
        hertz: HertzSpec {
            effective_modulus: T::c(1e8),
            damping_form: DC_HERTZ_DAMPING_CRITICAL_FRACTION,
            damping_parameter: T::c(0.2),
            clamp: 0,
        },
        thornton_ning: ThorntonNingSpec {
            effective_modulus: T::c(1e8),
            yield_pressure: T::c(2e6),
            max_plastic_overlap: T::ZERO,
        },
        mindlin: MindlinSpec {
            effective_shear_modulus: T::c(4e7),
            friction: T::c(0.4),
            damping_fraction: T::ZERO,
            rescale: 0,
        },
        constant_torque: ConstantTorqueSpec {
            rolling_friction: T::c(1e-5),
            dimensionless: 0,
            regularisation_rate: T::ONE,
            inertia_factor: T::c(0.4),
        },
        epsd: EpsdSpec {
            rolling_friction: T::c(0.1),
            normal_stiffness: T::c(1e4),
            damping_fraction: T::c(0.3),
            inertia_factor: T::c(5.6),
        },
        linear_adhesion: LinearAdhesionSpec {
            max_force: T::c(1e-4),
            stiffness: T::c(10.0),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// Structure-of-arrays copy of one side of the pairs.
#[derive(Clone)]
struct Soa<T> {
    x: Vec<Vec3<T>>,
    v: Vec<Vec3<T>>,
    w: Vec<Vec3<T>>,
    r: Vec<T>,
    m: Vec<T>,
}

impl<T: Real> Soa<T> {
    fn new<'a>(ps: impl Iterator<Item = &'a Particle<T>> + Clone) -> Self {
        Self {
            x: ps.clone().map(|p| p.position).collect(),
            v: ps.clone().map(|p| p.velocity).collect(),
            w: ps.clone().map(|p| p.angular_velocity).collect(),
            r: ps.clone().map(|p| p.radius).collect(),
            m: ps.map(|p| p.mass).collect(),
        }
    }
    fn view(&self) -> Bodies<T> {
        Bodies {
            position: self.x.as_ptr(),
            velocity: self.v.as_ptr(),
            angular_velocity: self.w.as_ptr(),
            radius: self.r.as_ptr(),
            mass: self.m.as_ptr(),
        }
    }
}

/// One benchmark: a pass over the 1024 contacts.
struct Case {
    group: &'static str,
    id: String,
    run: Box<dyn FnMut()>,
}

fn add(cases: &mut Vec<Case>, group: &'static str, id: String, run: impl FnMut() + 'static) {
    cases.push(Case {
        group,
        id,
        run: Box::new(run),
    });
}

fn rust_case<T: Real, No, Tg, Ro, Ad>(
    cases: &mut Vec<Case>,
    group: &'static str,
    precision: &str,
    model: Model<No, Tg, Ro, Ad>,
) where
    No: NormalLaw<T> + 'static,
    Tg: TangentialLaw<T> + 'static,
    Ro: RollingLaw<T> + 'static,
    Ad: AdhesionLaw<T> + 'static,
{
    let pairs = pairs::<T>();
    let mut hist = vec![ContactHistory::<T>::default(); N];
    let mut out = vec![ContactForces::<T>::default(); N];
    add(cases, group, format!("rust/{precision}"), move || {
        for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
            let contact = sphere_sphere(black_box(&p.0), black_box(&p.1));
            *o = model.evaluate(&contact, h, black_box(T::c(DT)));
        }
        black_box(&out);
    });
}

/// The descriptor paths for one precision.
trait Descriptor: Real {
    type M: Copy + 'static;
    fn prepare(spec: &ModelSpec<Self>) -> Self::M;
    unsafe fn call(
        m: &Self::M,
        i: &Particle<Self>,
        j: &Particle<Self>,
        h: &mut ContactHistory<Self>,
        o: &mut ContactForces<Self>,
    ) -> Status;
    #[allow(clippy::too_many_arguments)]
    unsafe fn batch(
        m: &Self::M,
        i: &Bodies<Self>,
        j: &Bodies<Self>,
        h: &mut [ContactHistory<Self>],
        o: &mut [ContactForces<Self>],
    ) -> Status;
}

impl Descriptor for f64 {
    type M = ModelF64;
    fn prepare(spec: &ModelSpec<f64>) -> ModelF64 {
        let mut m = ModelF64 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare(spec, &mut m, std::ptr::null_mut()) },
            Status::Ok
        );
        m
    }
    unsafe fn call(
        m: &ModelF64,
        i: &Particle<f64>,
        j: &Particle<f64>,
        h: &mut ContactHistory<f64>,
        o: &mut ContactForces<f64>,
    ) -> Status {
        unsafe { dc_model_evaluate_pair(m, i, j, DT, h, o) }
    }
    unsafe fn batch(
        m: &ModelF64,
        i: &Bodies<f64>,
        j: &Bodies<f64>,
        h: &mut [ContactHistory<f64>],
        o: &mut [ContactForces<f64>],
    ) -> Status {
        unsafe {
            dc_model_evaluate_pairs(
                m,
                i,
                j,
                h.len(),
                DT,
                h.as_mut_ptr(),
                o.as_mut_ptr(),
                std::ptr::null_mut(),
            )
        }
    }
}

impl Descriptor for f32 {
    type M = ModelF32;
    fn prepare(spec: &ModelSpec<f32>) -> ModelF32 {
        let mut m = ModelF32 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare_f32(spec, &mut m, std::ptr::null_mut()) },
            Status::Ok
        );
        m
    }
    unsafe fn call(
        m: &ModelF32,
        i: &Particle<f32>,
        j: &Particle<f32>,
        h: &mut ContactHistory<f32>,
        o: &mut ContactForces<f32>,
    ) -> Status {
        unsafe { dc_model_evaluate_pair_f32(m, i, j, DT as f32, h, o) }
    }
    unsafe fn batch(
        m: &ModelF32,
        i: &Bodies<f32>,
        j: &Bodies<f32>,
        h: &mut [ContactHistory<f32>],
        o: &mut [ContactForces<f32>],
    ) -> Status {
        unsafe {
            dc_model_evaluate_pairs_f32(
                m,
                i,
                j,
                h.len(),
                DT as f32,
                h.as_mut_ptr(),
                o.as_mut_ptr(),
                std::ptr::null_mut(),
            )
        }
    }
}

fn c_cases<T: Descriptor>(
    cases: &mut Vec<Case>,
    group: &'static str,
    precision: &str,
    spec: ModelSpec<T>,
) {
    let model = T::prepare(&spec);
    let single = pairs::<T>();
    let mut hist = vec![ContactHistory::<T>::default(); N];
    let mut out = vec![ContactForces::<T>::default(); N];
    add(cases, group, format!("c_call/{precision}"), move || {
        for ((p, h), o) in single.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
            let s = unsafe { T::call(black_box(&model), &p.0, &p.1, h, o) };
            black_box(s);
        }
        black_box(&out);
    });
    let pairs = pairs::<T>();
    let (si, sj) = (
        Soa::new(pairs.iter().map(|p| &p.0)),
        Soa::new(pairs.iter().map(|p| &p.1)),
    );
    let mut hist = vec![ContactHistory::<T>::default(); N];
    let mut out = vec![ContactForces::<T>::default(); N];
    add(cases, group, format!("c_batch/{precision}"), move || {
        let s = unsafe {
            T::batch(
                black_box(&model),
                &si.view(),
                &sj.view(),
                &mut hist,
                &mut out,
            )
        };
        assert_eq!(s, Status::Ok);
        black_box(&out);
    });
}

fn all_paths<T: Descriptor, No, Tg, Ro, Ad>(
    c: &mut Vec<Case>,
    group: &'static str,
    precision: &str,
    model: Model<No, Tg, Ro, Ad>,
    spec: ModelSpec<T>,
) where
    No: NormalLaw<T> + 'static,
    Tg: TangentialLaw<T> + 'static,
    Ro: RollingLaw<T> + 'static,
    Ad: AdhesionLaw<T> + 'static,
{
    rust_case(c, group, precision, model);
    c_cases(c, group, precision, spec);
}

fn combinations<T: Descriptor>(c: &mut Vec<Case>, p: &str) {
    let none = || ();
    all_paths(
        c,
        "hertz",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: none(),
            rolling: none(),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, 0, 0, 0),
    );
    all_paths(
        c,
        "thornton_ning",
        p,
        Model {
            normal: thornton_ning::<T>(),
            tangential: none(),
            rolling: none(),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_THORNTON_NING, 0, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: none(),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin_constant_torque",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: constant_torque::<T>(),
            adhesion: none(),
        },
        spec::<T>(
            DC_NORMAL_HERTZ,
            DC_TANGENTIAL_MINDLIN,
            DC_ROLLING_CONSTANT_TORQUE,
            0,
        ),
    );
    all_paths(
        c,
        "hertz_mindlin_epsd",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: epsd::<T>(),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, DC_ROLLING_EPSD, 0),
    );
    all_paths(
        c,
        "hertz_adhesion",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: none(),
            rolling: none(),
            adhesion: adhesion::<T>(),
        },
        spec::<T>(DC_NORMAL_HERTZ, 0, 0, DC_ADHESION_LINEAR),
    );
    all_paths(
        c,
        "thornton_ning_mindlin",
        p,
        Model {
            normal: thornton_ning::<T>(),
            tangential: mindlin::<T>(),
            rolling: none(),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_THORNTON_NING, DC_TANGENTIAL_MINDLIN, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin_constant_torque_adhesion",
        p,
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: constant_torque::<T>(),
            adhesion: adhesion::<T>(),
        },
        spec::<T>(
            DC_NORMAL_HERTZ,
            DC_TANGENTIAL_MINDLIN,
            DC_ROLLING_CONSTANT_TORQUE,
            DC_ADHESION_LINEAR,
        ),
    );
}

/// Finite check of a history, as the C entry points do it.
#[inline(always)]
#[allow(clippy::eq_op)] // `x - x` is the finiteness test
fn history_finite(h: &ContactHistory<f64>) -> bool {
    [
        h.tangential.x,
        h.tangential.y,
        h.tangential.z,
        h.rolling.x,
        h.rolling.y,
        h.rolling.z,
        h.normal[0],
        h.normal[1],
    ]
    .iter()
    .fold(true, |ok, &x| ok & ((x - x) == 0.0))
}

/// A Hertz-only single-contact entry point written for the purpose: the
/// checks and outputs of `dc_model_evaluate_pair` (pointers, particles,
/// history, `dt`; history reset when apart, forces on both bodies), and
/// nothing but the Hertz force. Not inlined, like a call into the library.
#[inline(never)]
unsafe fn hertz_only_pair(
    law: &Hertz<f64>,
    i: *const Particle<f64>,
    j: *const Particle<f64>,
    dt: f64,
    history: *mut ContactHistory<f64>,
    out: *mut ContactForces<f64>,
) -> Status {
    if i.is_null() || j.is_null() || history.is_null() || out.is_null() {
        return Status::ErrNullPointer;
    }
    let (a, b, h) = unsafe { (*i, *j, *history) };
    if let Err(e) = a.validate().and(b.validate()) {
        return e.into();
    }
    if !history_finite(&h) || !dt.is_finite() {
        return Status::ErrNonFinite;
    }
    if dt < 0.0 {
        return Status::ErrOutOfDomain;
    }
    let c = sphere_sphere(&a, &b);
    let f_n = law.force(
        c.overlap,
        c.approach_rate,
        c.effective_radius,
        c.effective_mass,
    );
    unsafe {
        if c.overlap <= 0.0 {
            *history = ContactHistory::default();
        }
        *out = ContactForces {
            force: c.normal * (-f_n),
            normal_force: f_n,
            ..Default::default()
        };
    }
    Status::Ok
}

/// The batch twin of [`hertz_only_pair`] over the same structure of arrays.
#[inline(never)]
unsafe fn hertz_only_pairs(
    law: &Hertz<f64>,
    i: &Bodies<f64>,
    j: &Bodies<f64>,
    n: usize,
    dt: f64,
    histories: *mut ContactHistory<f64>,
    out: *mut ContactForces<f64>,
) -> Status {
    if !dt.is_finite() || dt < 0.0 {
        return Status::ErrOutOfDomain;
    }
    let particle = |b: &Bodies<f64>, k: usize| unsafe {
        Particle {
            position: *b.position.add(k),
            velocity: *b.velocity.add(k),
            angular_velocity: *b.angular_velocity.add(k),
            radius: *b.radius.add(k),
            mass: *b.mass.add(k),
        }
    };
    for k in 0..n {
        let (a, b) = (particle(i, k), particle(j, k));
        if let Err(e) = a.validate().and(b.validate()) {
            return e.into();
        }
        let h = unsafe { &mut *histories.add(k) };
        if !history_finite(h) {
            return Status::ErrNonFinite;
        }
        let c = sphere_sphere(&a, &b);
        let f_n = law.force(
            c.overlap,
            c.approach_rate,
            c.effective_radius,
            c.effective_mass,
        );
        if c.overlap <= 0.0 {
            *h = ContactHistory::default();
        }
        unsafe {
            *out.add(k) = ContactForces {
                force: c.normal * (-f_n),
                normal_force: f_n,
                ..Default::default()
            };
        }
    }
    Status::Ok
}

fn hertz_only(cases: &mut Vec<Case>) {
    let law = hertz::<f64>();
    let model = f64::prepare(&spec::<f64>(DC_NORMAL_HERTZ, 0, 0, 0));
    let pairs = pairs::<f64>();
    let (si, sj) = (
        Soa::new(pairs.iter().map(|p| &p.0)),
        Soa::new(pairs.iter().map(|p| &p.1)),
    );
    let mut hist = vec![ContactHistory::<f64>::default(); N];
    let mut out = vec![ContactForces::<f64>::default(); N];
    // The two paths give the same results.
    let mut out2 = out.clone();
    for k in 0..N {
        unsafe {
            assert_eq!(
                hertz_only_pair(
                    &law,
                    &pairs[k].0,
                    &pairs[k].1,
                    DT,
                    &mut hist[k],
                    &mut out[k]
                ),
                Status::Ok
            );
            assert_eq!(
                f64::call(&model, &pairs[k].0, &pairs[k].1, &mut hist[k], &mut out2[k]),
                Status::Ok
            );
        }
    }
    assert_eq!(out, out2);
    let (p1, mut h1, mut o1) = (pairs.clone(), hist.clone(), out.clone());
    add(cases, "hertz_only", "descriptor_call".into(), move || {
        for ((p, h), o) in p1.iter().zip(h1.iter_mut()).zip(o1.iter_mut()) {
            black_box(unsafe { f64::call(black_box(&model), &p.0, &p.1, h, o) });
        }
        black_box(&o1);
    });
    let (p2, mut h2, mut o2) = (pairs, hist.clone(), out.clone());
    add(cases, "hertz_only", "purpose_call".into(), move || {
        for ((p, h), o) in p2.iter().zip(h2.iter_mut()).zip(o2.iter_mut()) {
            black_box(unsafe { hertz_only_pair(black_box(&law), &p.0, &p.1, black_box(DT), h, o) });
        }
        black_box(&o2);
    });
    let (si3, sj3) = (si.clone(), sj.clone());
    let (mut h3, mut o3) = (hist.clone(), out.clone());
    add(cases, "hertz_only", "descriptor_batch".into(), move || {
        let s = unsafe {
            f64::batch(
                black_box(&model),
                &si3.view(),
                &sj3.view(),
                &mut h3,
                &mut o3,
            )
        };
        black_box(s);
    });
    add(cases, "hertz_only", "purpose_batch".into(), move || {
        let s = unsafe {
            hertz_only_pairs(
                black_box(&law),
                &si.view(),
                &sj.view(),
                black_box(N),
                black_box(DT),
                hist.as_mut_ptr(),
                out.as_mut_ptr(),
            )
        };
        black_box(s);
    });
}

fn all_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    hertz_only(&mut cases);
    combinations::<f64>(&mut cases, "f64");
    combinations::<f32>(&mut cases, "f32");
    cases
}

/// `DC_BENCH_MIN_ROUNDS=r`: instead of criterion, time every case once
/// per round, interleaved, for `r` rounds, and print the least time per
/// contact of each (ns) as a Markdown table. The minimum over interleaved
/// rounds is the estimate that survives a shared, loaded machine, where
/// criterion's medians mostly measure the other jobs.
fn min_table(cases: &mut [Case], rounds: usize) {
    const PASSES: u32 = 8;
    let mut best = vec![f64::MAX; cases.len()];
    for _ in 0..rounds {
        for (case, b) in cases.iter_mut().zip(best.iter_mut()) {
            let t = std::time::Instant::now();
            for _ in 0..PASSES {
                (case.run)();
            }
            let ns = t.elapsed().as_secs_f64() * 1e9 / (f64::from(PASSES) * N as f64);
            *b = b.min(ns);
        }
    }
    println!("| group | case | ns per contact (least of {rounds} rounds) |");
    println!("|---|---|---|");
    for (case, b) in cases.iter().zip(best) {
        println!("| {} | {} | {:.1} |", case.group, case.id, b);
    }
}

fn main() {
    let mut cases = all_cases();
    if let Some(rounds) = std::env::var("DC_BENCH_MIN_ROUNDS")
        .ok()
        .and_then(|r| r.parse().ok())
    {
        min_table(&mut cases, rounds);
        return;
    }
    let mut c = Criterion::default().configure_from_args();
    for case in &mut cases {
        let mut g = c.benchmark_group(case.group);
        g.throughput(Throughput::Elements(N as u64));
        g.bench_function(case.id.as_str(), |b| b.iter(|| (case.run)()));
        g.finish();
    }
    c.final_summary();
}
