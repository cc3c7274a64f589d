//! Cost of the extended truncated-sphere model (Persson2015):
//!
//! - the per-particle pass per contact, f64 and f32, before `X_c` (Eq. 11)
//!   and past it (Eq. 13), for 6 and 12 contacts;
//! - the radius of Eq. 7: the closed form (Eq. 11) against a Newton
//!   iteration warm-started from the previous step's radius, along a
//!   hydrostatic loading path (iterations, error and time).
//!
//! Run: `cargo bench --bench truncated_sphere -- --warm-up-time 1
//! --measurement-time 3`. Results are in `docs/TRUNCATED_SPHERE.md`.

use criterion::{black_box, criterion_group, BenchmarkId, Criterion, Throughput};
use demcontact::truncated_sphere::{
    particle_pass, radius_closed_form, radius_newton, Contacts, Material, Options, Params,
    ParticleState,
};
use demcontact::Real;

/// MCC (P) of Persson2015, Table 1.
fn params<T: Real>() -> Params<T> {
    Params::new(
        Material::new(T::c(0.469e-3), T::c(0.105), T::c(97.9e6), T::c(6.25e9)),
        Options::default(),
    )
    .unwrap()
}

/// An irregular particle with `n` contacts around `ratio * R_p0`, its cell
/// volume and face areas (SI).
fn particle<T: Real>(n: usize, ratio: f64) -> ([T; 12], [u64; 12], [T; 12], T) {
    let r0 = 0.469e-3;
    let mut d = [T::ZERO; 12];
    let mut faces = [T::ZERO; 12];
    let mut ids = [0u64; 12];
    for i in 0..n {
        let r = r0 * ratio * (1.0 + 0.01 * ((i * 7) % 5) as f64 - 0.02);
        d[i] = T::c(r);
        faces[i] = T::c(4.0 * r * r);
        ids[i] = 1000 + i as u64;
    }
    let volume = T::c(8.0 * (r0 * ratio).powi(3));
    (d, ids, faces, volume)
}

fn bench_pass<T: Real>(c: &mut Criterion, precision: &str) {
    let p = params::<T>();
    let mut group = c.benchmark_group(format!("particle_pass_{precision}"));
    for &n in &[6usize, 12] {
        // 0.95: truncated sphere (Eq. 11); 0.78: past X_c (Eq. 13), face cap.
        for &(label, ratio) in &[("cubic", 0.95), ("extrapolated", 0.78)] {
            let (d, ids, faces, volume) = particle::<T>(n, ratio);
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

/// (m, A, B) along hydrostatic loading (6 contacts) from strain 0.1 % to
/// just before X_c, in steps of 1e-4 (about a DEM step at moderate rates).
fn hydrostatic_path() -> Vec<(f64, f64, f64)> {
    let p = params::<f64>();
    let lambda = p.lambda();
    let mut path = Vec::new();
    let mut strain = 1e-3;
    loop {
        let rho = 1.0 - strain;
        let a = (3.0 + lambda) * 6.0 * rho;
        let b = 4.0 + (1.0 + lambda) * 6.0 * rho * rho * rho;
        if 54.0 * 16.0 * b / (a * a * a) >= p.x_c() {
            break;
        }
        path.push((4.0, a, b));
        strain += 1e-4;
    }
    path
}

/// Iterations and error of the warm-started Newton solve, printed once.
fn report_newton() {
    let path = hydrostatic_path();
    for &(label, tol64, tol32) in &[("tight", 1e-12, 1e-6f32), ("loose", 1e-8, 1e-4f32)] {
        let mut guess = 1.0f64;
        let mut guess32 = 1.0f32;
        let (mut it_max, mut it_sum, mut err_max) = (0u32, 0u64, 0.0f64);
        let (mut it32_max, mut it32_sum, mut err32_max, mut cf32_err_max) =
            (0u32, 0u64, 0.0f64, 0.0f64);
        for &(m, a, b) in &path {
            let exact = radius_closed_form(m, a, b);
            let s = radius_newton(m, a, b, guess, tol64, 20);
            assert!(s.converged);
            it_max = it_max.max(s.iterations);
            it_sum += s.iterations as u64;
            err_max = err_max.max((s.radius / exact - 1.0).abs());
            guess = s.radius;
            let s32 = radius_newton(m as f32, a as f32, b as f32, guess32, tol32, 20);
            it32_max = it32_max.max(s32.iterations);
            it32_sum += s32.iterations as u64;
            err32_max = err32_max.max((s32.radius as f64 / exact - 1.0).abs());
            let cf32 = radius_closed_form(m as f32, a as f32, b as f32) as f64;
            cf32_err_max = cf32_err_max.max((cf32 / exact - 1.0).abs());
            guess32 = s32.radius;
        }
        let n = path.len() as f64;
        println!(
            "newton ({label}) over {} hydrostatic steps: f64 tol {tol64:e}: iterations mean {:.2} max {}, \
             max rel. error vs closed form {:.1e}; f32 tol {tol32:e}: iterations mean {:.2} max {}, \
             max rel. error vs f64 {:.1e} (f32 closed form: {:.1e})",
            path.len(),
            it_sum as f64 / n,
            it_max,
            err_max,
            it32_sum as f64 / n,
            it32_max,
            err32_max,
            cf32_err_max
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
    bench_pass::<f64>(c, "f64");
    bench_pass::<f32>(c, "f32");
}

criterion_group!(benches, passes, bench_radius);

fn main() {
    report_newton();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
