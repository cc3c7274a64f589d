//! Cost of the extended truncated-sphere model (Persson2015):
//!
//! - the per-particle pass per contact, f64 and f32, before `X_c` (Eq. 11)
//!   and past it (Eq. 13), for 6 and 12 contacts;
//! - the radius of Eq. 7: the closed form (Eq. 11) against a Newton
//!   iteration warm-started from the previous step's radius, along a
//!   hydrostatic loading path (iterations, error and time).
//!
//! Run: `cargo bench -p demcontact-perf --bench truncated_sphere --
//! --warm-up-time 1 --measurement-time 3`. Results are in
//! `docs/TRUNCATED_SPHERE.md`. The parameters (MCC (P) of Persson2015,
//! Table 1), the particle and the loading path are the report's
//! (`demcontact_perf::errors`).

use criterion::{black_box, criterion_group, BenchmarkId, Criterion, Throughput};
use demcontact::truncated_sphere::{
    particle_pass, radius_closed_form, radius_newton, Contacts, ParticleState,
};
use demcontact_perf::errors::{
    closed_form_f32_error, hydrostatic_path, newton_error, ts_params, ts_particle,
};
use demcontact_perf::laws::Precision;

fn bench_pass<T: Precision>(c: &mut Criterion) {
    let p = ts_params::<T>();
    let mut group = c.benchmark_group(format!("particle_pass_{}", T::NAME));
    for &n in &[6usize, 12] {
        // 0.95: truncated sphere (Eq. 11); 0.78: past X_c (Eq. 13), face cap.
        for &(label, ratio) in &[("cubic", 0.95), ("extrapolated", 0.78)] {
            let (d, ids, faces, volume) = ts_particle::<T>(n, ratio);
            let mut state = ParticleState::<T>::new();
            let mut forces = [T::ZERO; 12];
            let run = |state: &mut ParticleState<T>, forces: &mut [T; 12]| {
                particle_pass(
                    &p,
                    state,
                    Contacts {
                        distances: black_box(&d[..n]),
                        ids: &ids[..n],
                        face_areas: Some(&faces[..n]),
                    },
                    black_box(volume),
                    &mut forces[..n],
                    None,
                )
                .unwrap()
            };
            // Bring the state to the regime once (the record is made then).
            let out = run(&mut state, &mut forces);
            assert_eq!(out.counted as usize, n);
            group.throughput(Throughput::Elements(n as u64));
            group.bench_with_input(BenchmarkId::new(label, n), &n, |b, _| {
                b.iter(|| run(&mut state, &mut forces))
            });
        }
    }
    group.finish();
}

/// Iterations and error of the warm-started Newton solve, printed once.
fn report_newton() {
    let steps = hydrostatic_path().len();
    let cf32 = closed_form_f32_error();
    for &(label, tol64, tol32) in &[("tight", 1e-12, 1e-6f32), ("loose", 1e-8, 1e-4f32)] {
        let (e64, e32) = newton_error(tol64, tol32);
        println!(
            "newton ({label}) over {steps} hydrostatic steps: f64 tol {tol64:e}: iterations mean {:.2} max {}, \
             max rel. error vs closed form {:.1e}; f32 tol {tol32:e}: iterations mean {:.2} max {}, \
             max rel. error vs f64 {:.1e} (f32 closed form: {:.1e})",
            e64.mean_iterations,
            e64.max_iterations,
            e64.max,
            e32.mean_iterations,
            e32.max_iterations,
            e32.max,
            cf32
        );
    }
}

fn bench_radius(c: &mut Criterion) {
    let path = hydrostatic_path();
    let path32: Vec<(f32, f32, f32)> = path
        .iter()
        .map(|&(m, a, b)| (m as f32, a as f32, b as f32))
        .collect();
    let mut group = c.benchmark_group("radius_per_solve");
    group.throughput(Throughput::Elements(path.len() as u64));
    group.bench_function("closed_form_f64", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for &(m, a, bb) in black_box(&path) {
                acc += radius_closed_form(m, a, bb);
            }
            acc
        })
    });
    group.bench_function("newton_warm_f64", |b| {
        b.iter(|| {
            let mut r = 1.0;
            for &(m, a, bb) in black_box(&path) {
                r = radius_newton(m, a, bb, r, 1e-12, 20).radius;
            }
            r
        })
    });
    group.bench_function("closed_form_f32", |b| {
        b.iter(|| {
            let mut acc = 0.0f32;
            for &(m, a, bb) in black_box(&path32) {
                acc += radius_closed_form(m, a, bb);
            }
            acc
        })
    });
    group.bench_function("newton_warm_f32", |b| {
        b.iter(|| {
            let mut r = 1.0f32;
            for &(m, a, bb) in black_box(&path32) {
                r = radius_newton(m, a, bb, r, 1e-6, 20).radius;
            }
            r
        })
    });
    group.finish();
}

fn passes(c: &mut Criterion) {
    bench_pass::<f64>(c);
    bench_pass::<f32>(c);
}

criterion_group!(benches, passes, bench_radius);

fn main() {
    report_newton();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
