//! Cost of one linear spring-dashpot + Coulomb spring contact evaluation:
//! from Rust (generic model, inlined) and through the C ABI (one
//! `extern "C"` call per contact), in f64 and f32, with the kinematics from
//! positions and velocities included in both.
//!
//! Each iteration evaluates 1024 distinct contacts (with their histories);
//! criterion's time per iteration divided by 1024 is the cost per contact.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::{Real, Vec3};
use demcontact_ffi::model::{
    dc_model_evaluate_pair, dc_model_evaluate_pair_f32, dc_model_prepare, dc_model_prepare_f32,
    CoulombSpringSpec, LinearNormalSpec, ModelF32, ModelF64, ModelSpec, DC_NORMAL_LINEAR,
    DC_TANGENTIAL_LINEAR_COULOMB,
};

const N: usize = 1024;

fn pairs<T: Real>() -> Vec<(Particle<T>, Particle<T>)> {
    (0..N)
        .map(|k| {
            let s = k as f64 / N as f64;
            let c = |x: f64| T::c(x);
            let i = Particle {
                position: Vec3::new(c(0.0), c(0.0), c(0.0)),
                velocity: Vec3::new(c(0.1 * s), c(-0.05), c(0.02)),
                angular_velocity: Vec3::new(c(0.0), c(3.0 * s), c(-1.0)),
                radius: c(1e-3),
                mass: c(4e-6),
            };
            let j = Particle {
                position: Vec3::new(c(2e-3 * (0.999 - 0.001 * s)), c(1e-5 * s), c(0.0)),
                velocity: Vec3::new(c(-0.1), c(0.0), c(0.01 * s)),
                ..i
            };
            (i, j)
        })
        .collect()
}

fn spec<T: Real>() -> ModelSpec<T> {
    ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        linear_normal: LinearNormalSpec {
            stiffness: T::c(1e4),
            damping_fraction: T::c(0.2),
            clamp: 0,
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: T::c(5e3),
            friction: T::c(0.5),
            damping_fraction: T::ZERO,
        },
        ..Default::default()
    }
}

fn rust_model<T: Real>() -> Model<LinearSpringDashpot<T>, CoulombSpring<T>, (), ()> {
    Model {
        normal: LinearSpringDashpot::new(T::c(1e4), T::c(0.2), false).unwrap(),
        tangential: CoulombSpring::new(T::c(5e3), T::c(0.5), T::ZERO).unwrap(),
        rolling: (),
        adhesion: (),
    }
}

fn bench_rust<T: Real>(c: &mut Criterion, name: &str) {
    let model = rust_model::<T>();
    let pairs = pairs::<T>();
    let mut hist = [ContactHistory::<T>::default(); N];
    let mut out = [ContactForces::<T>::default(); N];
    let mut g = c.benchmark_group("linear_coulomb");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function(BenchmarkId::new("rust_inlined", name), |b| {
        b.iter(|| {
            for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
                let contact = sphere_sphere(black_box(&p.0), black_box(&p.1));
                *o = model.evaluate(&contact, h, black_box(T::c(1e-6)));
            }
            black_box(&out);
        })
    });
    g.finish();
}

fn bench_c(c: &mut Criterion) {
    let mut g = c.benchmark_group("linear_coulomb");
    g.throughput(Throughput::Elements(N as u64));
    {
        let mut model = ModelF64 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare(&spec::<f64>(), &mut model, std::ptr::null_mut()) } as u32,
            0
        );
        let pairs = pairs::<f64>();
        let mut hist = [ContactHistory::<f64>::default(); N];
        let mut out = [ContactForces::<f64>::default(); N];
        g.bench_function(BenchmarkId::new("c_abi_call", "f64"), |b| {
            b.iter(|| {
                for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
                    let s = unsafe {
                        dc_model_evaluate_pair(black_box(&model), &p.0, &p.1, 1e-6, h, o)
                    };
                    black_box(s);
                }
                black_box(&out);
            })
        });
    }
    {
        let mut model = ModelF32 { opaque: [0; 64] };
        assert_eq!(
            unsafe { dc_model_prepare_f32(&spec::<f32>(), &mut model, std::ptr::null_mut()) }
                as u32,
            0
        );
        let pairs = pairs::<f32>();
        let mut hist = [ContactHistory::<f32>::default(); N];
        let mut out = [ContactForces::<f32>::default(); N];
        g.bench_function(BenchmarkId::new("c_abi_call", "f32"), |b| {
            b.iter(|| {
                for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
                    let s = unsafe {
                        dc_model_evaluate_pair_f32(black_box(&model), &p.0, &p.1, 1e-6, h, o)
                    };
                    black_box(s);
                }
                black_box(&out);
            })
        });
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_rust::<f64>(c, "f64");
    bench_rust::<f32>(c, "f32");
    bench_c(c);
}

criterion_group!(contact, benches);
criterion_main!(contact);
