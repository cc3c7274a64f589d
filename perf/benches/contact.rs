//! Cost of one linear spring-dashpot + Coulomb spring contact evaluation:
//! from Rust (generic model, inlined) and through the C ABI (one
//! `extern "C"` call per contact), in f64 and f32, with the kinematics from
//! positions and velocities included in both.
//!
//! Each iteration evaluates 1024 distinct contacts (with their histories,
//! the equal pairs of `demcontact_perf::data::equal_pairs`); criterion's
//! time per iteration divided by 1024 is the cost per contact. The laws: the
//! report's linear spring-dashpot (`demcontact_perf::laws::linear`) and a
//! Coulomb spring of the same stiffness with friction 0.5 and no damping.
//!
//! Run: `cargo bench -p demcontact-perf --bench contact`.

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::sphere_sphere;
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::tangential::spring::CoulombSpring;
use demcontact_ffi::model::{ModelSpec, DC_NORMAL_LINEAR, DC_TANGENTIAL_LINEAR_COULOMB};
use demcontact_perf::data::{equal_pairs, Set, N};
use demcontact_perf::laws::{linear, params, slots_spec, Precision};

/// Friction of this benchmark's Coulomb spring (the report's is 0.4).
const MU: f64 = 0.5;
/// Time step (s).
const DT: f64 = 1e-6;

fn spec<T: Precision>() -> ModelSpec<T> {
    let mut s = slots_spec::<T>(DC_NORMAL_LINEAR, DC_TANGENTIAL_LINEAR_COULOMB, 0, 0);
    s.coulomb_spring.friction = T::c(MU);
    s.coulomb_spring.damping_fraction = T::ZERO;
    s
}

fn rust_model<T: Precision>() -> Model<LinearSpringDashpot<T>, CoulombSpring<T>, (), (), ()> {
    Model {
        normal: linear::<T>(),
        tangential: CoulombSpring::new(T::c(params::SPRING_K), T::c(MU), T::ZERO).unwrap(),
        rolling: (),
        twisting: (),
        adhesion: (),
    }
}

fn bench_rust<T: Precision>(c: &mut Criterion) {
    let model = rust_model::<T>();
    let pairs = equal_pairs::<T>(N);
    let mut hist = [ContactHistory::<T>::default(); N];
    let mut out = [ContactForces::<T>::default(); N];
    let mut g = c.benchmark_group("linear_coulomb");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function(BenchmarkId::new("rust_inlined", T::NAME), |b| {
        b.iter(|| {
            for ((p, h), o) in pairs.iter().zip(hist.iter_mut()).zip(out.iter_mut()) {
                let contact = sphere_sphere(black_box(&p.0), black_box(&p.1));
                *o = model.evaluate(&contact, h, black_box(T::c(DT)));
            }
            black_box(&out);
        })
    });
    g.finish();
}

fn bench_c<T: Precision>(c: &mut Criterion) {
    let mut g = c.benchmark_group("linear_coulomb");
    g.throughput(Throughput::Elements(N as u64));
    let model = T::prepare(&spec::<T>());
    let mut set = Set::<T>::new(equal_pairs::<T>(N));
    g.bench_function(BenchmarkId::new("c_abi_call", T::NAME), |b| {
        b.iter(|| {
            black_box(set.c_call(black_box(&model), T::c(DT)));
            black_box(&set.out);
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_rust::<f64>(c);
    bench_rust::<f32>(c);
    bench_c::<f64>(c);
    bench_c::<f32>(c);
}

criterion_group!(contact, benches);
criterion_main!(contact);
