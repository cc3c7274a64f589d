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
//! The contacts are `demcontact_perf::data::unequal_pairs` with masses
//! 1e-5 and 3.4e-5 kg; the laws are the report's
//! (`demcontact_perf::laws`), Mindlin without tangential damping.
//! Run: `cargo bench -p demcontact-perf --bench laws -- --warm-up-time 1
//! --measurement-time 3`.

// Each case owns its buffers on the heap (it lives in a boxed closure).
#![allow(clippy::useless_vec)]

use criterion::{black_box, Criterion, Throughput};
use demcontact::contact::{
    AdhesionLaw, ContactForces, ContactHistory, Model, NormalLaw, RollingLaw, TangentialLaw,
    TwistingLaw,
};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::hertz::Hertz;
use demcontact::tangential::mindlin::Mindlin;
use demcontact_ffi::batch::Bodies;
use demcontact_ffi::laws::{
    DC_ADHESION_LINEAR, DC_NORMAL_HERTZ, DC_NORMAL_THORNTON_NING, DC_ROLLING_CONSTANT_TORQUE,
    DC_ROLLING_EPSD, DC_TANGENTIAL_MINDLIN,
};
use demcontact_ffi::model::ModelSpec;
use demcontact_ffi::Status;
use demcontact_perf::data::{unequal_pairs, Set, DT, N};
use demcontact_perf::laws::{
    constant_torque, epsd, hertz, linear_adhesion as adhesion, params, slots_spec, thornton_ning,
    Precision,
};

/// Masses (kg) of the two spheres of every pair.
const MASSES: [f64; 2] = [1e-5, 3.4e-5];

/// 1024 unequal pairs, overlaps from 0.1% to 1% of the smaller radius,
/// sliding and rolling.
fn pairs<T: Precision>() -> Vec<(Particle<T>, Particle<T>)> {
    unequal_pairs(N, MASSES)
}

/// The report's Mindlin law without tangential damping.
fn mindlin<T: Precision>() -> Mindlin<T> {
    Mindlin::new(T::c(params::G_STAR), T::c(params::MU), T::ZERO).unwrap()
}

/// The descriptor spec of the laws `normal`, `tangential`, `rolling`,
/// `adhesion_law`, with the parameters of the Rust laws above.
fn spec<T: Precision>(
    normal: u32,
    tangential: u32,
    rolling: u32,
    adhesion_law: u32,
) -> ModelSpec<T> {
    let mut s = slots_spec::<T>(normal, tangential, rolling, adhesion_law);
    s.mindlin.damping_fraction = T::ZERO;
    s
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

fn rust_case<T: Precision, No, Tg, Ro, Tw, Ad>(
    cases: &mut Vec<Case>,
    group: &'static str,
    model: Model<No, Tg, Ro, Tw, Ad>,
) where
    No: NormalLaw<T> + 'static,
    Tg: TangentialLaw<T> + 'static,
    Ro: RollingLaw<T> + 'static,
    Tw: TwistingLaw<T> + 'static,
    Ad: AdhesionLaw<T> + 'static,
{
    let pairs = pairs::<T>();
    let mut hist = vec![ContactHistory::<T>::default(); N];
    let mut out = vec![ContactForces::<T>::default(); N];
    add(cases, group, format!("rust/{}", T::NAME), move || {
        for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
            let contact = sphere_sphere(black_box(&p.0), black_box(&p.1));
            *o = model.evaluate(&contact, h, black_box(T::c(DT)));
        }
        black_box(&out);
    });
}

fn c_cases<T: Precision>(cases: &mut Vec<Case>, group: &'static str, spec: ModelSpec<T>) {
    let model = T::prepare(&spec);
    let mut single = Set::new(pairs::<T>());
    add(cases, group, format!("c_call/{}", T::NAME), move || {
        black_box(single.c_call(black_box(&model), T::c(DT)));
        black_box(&single.out);
    });
    let mut batch = Set::new(pairs::<T>());
    add(cases, group, format!("c_batch/{}", T::NAME), move || {
        let s = batch.c_batch(black_box(&model), T::c(DT));
        assert_eq!(s, Status::Ok);
        black_box(&batch.out);
    });
}

fn all_paths<T: Precision, No, Tg, Ro, Tw, Ad>(
    c: &mut Vec<Case>,
    group: &'static str,
    model: Model<No, Tg, Ro, Tw, Ad>,
    spec: ModelSpec<T>,
) where
    No: NormalLaw<T> + 'static,
    Tg: TangentialLaw<T> + 'static,
    Ro: RollingLaw<T> + 'static,
    Tw: TwistingLaw<T> + 'static,
    Ad: AdhesionLaw<T> + 'static,
{
    rust_case(c, group, model);
    c_cases(c, group, spec);
}

fn combinations<T: Precision>(c: &mut Vec<Case>) {
    let none = || ();
    all_paths(
        c,
        "hertz",
        Model {
            normal: hertz::<T>(),
            tangential: none(),
            rolling: none(),
            twisting: (),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, 0, 0, 0),
    );
    all_paths(
        c,
        "thornton_ning",
        Model {
            normal: thornton_ning::<T>(),
            tangential: none(),
            rolling: none(),
            twisting: (),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_THORNTON_NING, 0, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin",
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: none(),
            twisting: (),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin_constant_torque",
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: constant_torque::<T>(),
            twisting: (),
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
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: epsd::<T>(),
            twisting: (),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_HERTZ, DC_TANGENTIAL_MINDLIN, DC_ROLLING_EPSD, 0),
    );
    all_paths(
        c,
        "hertz_adhesion",
        Model {
            normal: hertz::<T>(),
            tangential: none(),
            rolling: none(),
            twisting: (),
            adhesion: adhesion::<T>(),
        },
        spec::<T>(DC_NORMAL_HERTZ, 0, 0, DC_ADHESION_LINEAR),
    );
    all_paths(
        c,
        "thornton_ning_mindlin",
        Model {
            normal: thornton_ning::<T>(),
            tangential: mindlin::<T>(),
            rolling: none(),
            twisting: (),
            adhesion: none(),
        },
        spec::<T>(DC_NORMAL_THORNTON_NING, DC_TANGENTIAL_MINDLIN, 0, 0),
    );
    all_paths(
        c,
        "hertz_mindlin_constant_torque_adhesion",
        Model {
            normal: hertz::<T>(),
            tangential: mindlin::<T>(),
            rolling: constant_torque::<T>(),
            twisting: (),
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
///
/// # Safety
/// Each of `i`, `j`, `history` and `out` is NULL or valid and aligned for
/// one value (as for `dc_model_evaluate_pair`); `history` and `out` do not
/// overlap.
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
    // SAFETY: none of `i`, `j`, `history` is NULL (returned above), so by
    // this function's `# Safety` condition each points to a valid, aligned,
    // initialised value; all three are `Copy`, read by value.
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
    // SAFETY: `history` and `out` are not NULL (returned above), hence
    // valid, aligned and writable for one value each by the `# Safety`
    // condition, and do not overlap; both types are plain `Copy` data, so
    // assigning drops nothing.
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
///
/// # Safety
/// The five arrays of `i` and of `j`, `histories` and `out` each hold at
/// least `n` elements (as for `dc_model_evaluate_pairs`); `histories` and
/// `out` overlap neither each other nor an input array.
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
    // SAFETY: the closure is called only with `b` one of `i`, `j` and
    // `k < n` (the loop below), so by the `# Safety` condition each of the
    // five arrays of `b` holds element `k`, valid and aligned; each is read
    // by value (`Copy`).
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
        // SAFETY: `k < n` and `histories` holds `n` elements (`# Safety`),
        // so `histories.add(k)` is in bounds, aligned and initialised;
        // `histories` overlaps nothing else, and this is the only reference
        // to element `k`, dropped at the end of the iteration.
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
        // SAFETY: `k < n` and `out` holds `n` elements overlapping nothing
        // (`# Safety`), so `out.add(k)` is in bounds, aligned and writable;
        // `ContactForces` is `Copy`, so the assignment drops nothing.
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
    // The two paths give the same results.
    let (mut purpose, mut descriptor) = (Set::new(pairs::<f64>()), Set::new(pairs::<f64>()));
    for k in 0..N {
        let (i, j) = purpose.pairs[k];
        // SAFETY: every pointer is a reference to an element of a set.
        let s = unsafe {
            hertz_only_pair(
                &law,
                &i,
                &j,
                DT,
                &mut purpose.histories[k],
                &mut purpose.out[k],
            )
        };
        assert_eq!(s, Status::Ok);
    }
    assert_eq!(descriptor.c_call(&model, DT), 0);
    assert_eq!(purpose.out, descriptor.out);
    let mut d1 = descriptor.clone();
    add(cases, "hertz_only", "descriptor_call".into(), move || {
        black_box(d1.c_call(black_box(&model), DT));
        black_box(&d1.out);
    });
    let mut p2 = purpose.clone();
    add(cases, "hertz_only", "purpose_call".into(), move || {
        for ((p, h), o) in p2
            .pairs
            .iter()
            .zip(p2.histories.iter_mut())
            .zip(p2.out.iter_mut())
        {
            // SAFETY: every pointer is a reference to an element of the set.
            black_box(unsafe { hertz_only_pair(black_box(&law), &p.0, &p.1, black_box(DT), h, o) });
        }
        black_box(&p2.out);
    });
    add(cases, "hertz_only", "descriptor_batch".into(), move || {
        black_box(descriptor.c_batch(black_box(&model), DT));
    });
    add(cases, "hertz_only", "purpose_batch".into(), move || {
        let (i, j) = (purpose.i.view(), purpose.j.view());
        // SAFETY: the arrays of `i`, `j`, the histories and the outputs
        // each hold `N` elements.
        let s = unsafe {
            hertz_only_pairs(
                black_box(&law),
                &i,
                &j,
                black_box(N),
                black_box(DT),
                purpose.histories.as_mut_ptr(),
                purpose.out.as_mut_ptr(),
            )
        };
        black_box(s);
    });
}

fn all_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    hertz_only(&mut cases);
    combinations::<f64>(&mut cases);
    combinations::<f32>(&mut cases);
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
