//! Every path of docs/PERFORMANCE.md in one run (`perf/report.sh`):
//!
//! - per law combination (`<law>/<path>/<precision>`): Rust inlined (the
//!   generic `Model`), C ABI one call per contact (`c_call`), C ABI batch
//!   (`c_batch`), the hand-written C floor (`c_floor`) and the floor with
//!   the kernel's input checks (`c_floor_checked`), f64 and f32, over the
//!   same 1024 contacts with their histories (kinematics from positions and
//!   velocities, history update, force and torques on both bodies);
//! - `host_loop`: a host's whole pair loop on the LAMMPS packing (gather,
//!   batch, scatter), Hertz + Mindlin + rolling;
//! - `truncated_sphere`: the per-particle pass per contact, and the radius
//!   solve (closed form, warm-started Newton) per solve.
//!
//! Throughput is in contacts (solves), so criterion's time per element is
//! the cost per contact.

use criterion::{black_box, BenchmarkId, Criterion, Throughput};
use demcontact::contact::{AdhesionLaw, Model, NormalLaw, RollingLaw, TangentialLaw};
use demcontact::truncated_sphere::{
    particle_pass, radius_closed_form, radius_newton, Contacts, ParticleState,
};
use demcontact::Real;
use demcontact_perf::data::{bench_pairs, Set, DT, N};
use demcontact_perf::errors::{hydrostatic_path, ts_params};
use demcontact_perf::laws::{floor_params, rust_model, spec, Law, Precision, WithModel};
use demcontact_perf::packing::Packing;

struct RustBench<'a, 'c> {
    c: &'a mut Criterion<criterion::measurement::WallTime>,
    law: Law,
    _p: core::marker::PhantomData<&'c ()>,
}

impl<T: Precision> WithModel<T> for RustBench<'_, '_> {
    type Out = ();
    fn with<No, Tg, Ro, Ad>(self, model: Model<No, Tg, Ro, Ad>)
    where
        No: NormalLaw<T> + 'static,
        Tg: TangentialLaw<T> + 'static,
        Ro: RollingLaw<T> + 'static,
        Ad: AdhesionLaw<T> + 'static,
    {
        let mut set = Set::<T>::new(bench_pairs::<T>(N));
        let mut g = self.c.benchmark_group(self.law.id());
        g.throughput(Throughput::Elements(N as u64));
        g.bench_function(BenchmarkId::new("rust_inlined", T::NAME), |b| {
            b.iter(|| {
                set.rust(black_box(&model), black_box(T::c(DT)));
                black_box(&set.out);
            })
        });
        g.finish();
    }
}

fn law_paths<T: Precision>(c: &mut Criterion, law: Law) {
    rust_model::<T, _>(
        law,
        RustBench {
            c,
            law,
            _p: core::marker::PhantomData,
        },
    );
    let m = T::prepare(&spec::<T>(law));
    let p = floor_params::<T>();
    let mut g = c.benchmark_group(law.id());
    g.throughput(Throughput::Elements(N as u64));
    let mut set = Set::<T>::new(bench_pairs::<T>(N));
    g.bench_function(BenchmarkId::new("c_call", T::NAME), |b| {
        b.iter(|| black_box(set.c_call(black_box(&m), T::c(DT))))
    });
    let mut set = Set::<T>::new(bench_pairs::<T>(N));
    g.bench_function(BenchmarkId::new("c_batch", T::NAME), |b| {
        b.iter(|| black_box(set.c_batch(black_box(&m), T::c(DT))))
    });
    for (name, checked) in [("c_floor", false), ("c_floor_checked", true)] {
        let f = T::floor_fn(law, checked);
        let mut set = Set::<T>::new(bench_pairs::<T>(N));
        g.bench_function(BenchmarkId::new(name, T::NAME), |b| {
            b.iter(|| black_box(set.floor(f, black_box(&p), T::c(DT))))
        });
    }
    g.finish();
}

fn host_loop(c: &mut Criterion) {
    let law = Law::HertzMindlinRolling;
    let m = f64::prepare(&spec::<f64>(law));
    let p = floor_params::<f64>();
    let mut packing = Packing::<f64>::lammps();
    let mut g = c.benchmark_group("host_loop");
    g.throughput(Throughput::Elements(packing.pairs.len() as u64));
    g.bench_function(BenchmarkId::new("kernel_batch", "f64"), |b| {
        b.iter(|| assert!(packing.step_kernel(black_box(&m), 1e-8)))
    });
    let f = f64::floor_fn(law, false);
    g.bench_function(BenchmarkId::new("c_floor", "f64"), |b| {
        b.iter(|| assert!(packing.step_floor(f, black_box(&p), 1e-8)))
    });
    g.finish();
}

/// An irregular particle with 12 contacts at about 0.95 R_p0 (before X_c,
/// closed-form cubic), its cell volume and face areas (SI).
fn ts_particle<T: Real>() -> ([T; 12], [u64; 12], [T; 12], T) {
    let (r0, ratio) = (0.469e-3, 0.95);
    let mut d = [T::ZERO; 12];
    let mut faces = [T::ZERO; 12];
    let mut ids = [0u64; 12];
    for i in 0..12 {
        let r = r0 * ratio * (1.0 + 0.01 * ((i * 7) % 5) as f64 - 0.02);
        d[i] = T::c(r);
        faces[i] = T::c(4.0 * r * r);
        ids[i] = 1000 + i as u64;
    }
    (d, ids, faces, T::c(8.0 * (r0 * ratio).powi(3)))
}

fn ts_pass<T: Precision>(c: &mut Criterion) {
    let params = ts_params::<T>();
    let (d, ids, faces, volume) = ts_particle::<T>();
    let mut state = ParticleState::<T>::new();
    let mut forces = [T::ZERO; 12];
    let mut g = c.benchmark_group("truncated_sphere");
    g.throughput(Throughput::Elements(12));
    g.bench_function(BenchmarkId::new("pass_per_contact", T::NAME), |b| {
        b.iter(|| {
            particle_pass(
                &params,
                &mut state,
                Contacts {
                    distances: black_box(&d),
                    ids: &ids,
                    face_areas: Some(&faces),
                },
                black_box(volume),
                &mut forces,
                None,
            )
            .unwrap()
        })
    });
    g.finish();
}

fn ts_radius(c: &mut Criterion) {
    let path = hydrostatic_path();
    let path32: Vec<(f32, f32, f32)> = path
        .iter()
        .map(|&(m, a, b)| (m as f32, a as f32, b as f32))
        .collect();
    let mut g = c.benchmark_group("ts_radius");
    g.throughput(Throughput::Elements(path.len() as u64));
    g.bench_function(BenchmarkId::new("closed_form", "f64"), |b| {
        b.iter(|| {
            black_box(&path)
                .iter()
                .map(|&(m, a, bb)| radius_closed_form(m, a, bb))
                .sum::<f64>()
        })
    });
    for (label, tol) in [("newton_tight", 1e-12), ("newton_loose", 1e-8)] {
        g.bench_function(BenchmarkId::new(label, "f64"), |b| {
            b.iter(|| {
                let mut r = 1.0;
                for &(m, a, bb) in black_box(&path) {
                    r = radius_newton(m, a, bb, r, tol, 20).radius;
                }
                r
            })
        });
    }
    g.bench_function(BenchmarkId::new("closed_form", "f32"), |b| {
        b.iter(|| {
            black_box(&path32)
                .iter()
                .map(|&(m, a, bb)| radius_closed_form(m, a, bb))
                .sum::<f32>()
        })
    });
    g.bench_function(BenchmarkId::new("newton_tight", "f32"), |b| {
        b.iter(|| {
            let mut r = 1.0f32;
            for &(m, a, bb) in black_box(&path32) {
                r = radius_newton(m, a, bb, r, 1e-6, 20).radius;
            }
            r
        })
    });
    g.finish();
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    for law in Law::ALL {
        law_paths::<f64>(&mut c, law);
        law_paths::<f32>(&mut c, law);
    }
    host_loop(&mut c);
    ts_pass::<f64>(&mut c);
    ts_pass::<f32>(&mut c);
    ts_radius(&mut c);
    c.final_summary();
}
