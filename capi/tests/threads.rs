//! Thread safety: one prepared model (C descriptor and generic Rust model)
//! or parameter set, shared by reference between threads, each evaluating
//! its own contacts (particles) with its own histories (states), gives
//! results bit for bit identical to the serial run, in both precisions.
//!
//! The kernel has no global state and no interior mutability, so this is
//! what the type system already promises (`&Model` is `Sync`); the test
//! checks that it holds through the C entry points too and that nothing
//! depends on evaluation order. A family is added as one more function
//! using [`serial_vs_threads`].

mod common;

use common::particle;
use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::linear::LinearSpringDashpot;
use demcontact::tangential::spring::CoulombSpring;
use demcontact::Real;
use demcontact_ffi::model::*;
use demcontact_ffi::truncated_sphere::*;
use demcontact_ffi::Status;

const THREADS: usize = 4;
const STEPS: usize = 20;

/// Runs `work` on every item serially, then split over [`THREADS`]
/// scoped threads, each on a fresh copy of `init`; the two must be equal.
fn serial_vs_threads<S: Clone + Send + PartialEq + core::fmt::Debug>(
    init: &[S],
    work: impl Fn(usize, &mut S) + Sync,
) {
    let mut serial = init.to_vec();
    for (k, s) in serial.iter_mut().enumerate() {
        work(k, s);
    }
    let mut parallel = init.to_vec();
    let chunk = parallel.len().div_ceil(THREADS);
    std::thread::scope(|scope| {
        for (t, part) in parallel.chunks_mut(chunk).enumerate() {
            let work = &work;
            scope.spawn(move || {
                for (k, s) in part.iter_mut().enumerate() {
                    work(t * chunk + k, s);
                }
            });
        }
    });
    assert!(serial == parallel, "threads differ from the serial run");
}

fn pairs<T: Real>(n: usize) -> Vec<(Particle<T>, Particle<T>)> {
    (0..n)
        .map(|k| {
            let s = k as f64 / n as f64;
            let (ri, rj) = (1e-3 * (1.0 + s), 1e-3 * (2.0 - s));
            let i = particle(
                [0.0; 3],
                [0.2 * s, -0.1, 0.0],
                [0.0, 0.0, 5.0 * s - 2.0],
                ri,
                4e-6 * (1.0 + s),
            );
            let j = particle(
                [(ri + rj) * (0.999 - 0.001 * s), 1e-5 * s, 0.0],
                [-0.1, 0.0, 0.03 * s],
                [0.0, 0.0, 5.0 * s - 2.0],
                rj,
                4e-6 * (1.0 + s),
            );
            (i, j)
        })
        .collect()
}

type Slot<T> = (ContactHistory<T>, ContactForces<T>);

fn linear<T: Real>() {
    let pairs = pairs::<T>(2000);
    let model = Model {
        normal: LinearSpringDashpot::new(T::c(1e5), T::c(0.2), false).unwrap(),
        tangential: CoulombSpring::new(T::c(4e4), T::c(0.4), T::c(0.05)).unwrap(),
        rolling: (),
        twisting: (),
        adhesion: (),
    };
    let init: Vec<Slot<T>> = vec![Default::default(); pairs.len()];
    serial_vs_threads(&init, |k, (h, f)| {
        for _ in 0..STEPS {
            *f = model.evaluate(&sphere_sphere(&pairs[k].0, &pairs[k].1), h, T::c(1e-6));
        }
        assert!(f.normal_force > T::ZERO);
    });
}

#[test]
fn generic_linear_model_f64() {
    linear::<f64>();
}

#[test]
fn generic_linear_model_f32() {
    linear::<f32>();
}

#[test]
fn c_descriptor_from_threads() {
    let spec = ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        linear_normal: LinearNormalSpec {
            stiffness: 1e5,
            damping_fraction: 0.2,
            clamp: 1,
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: 4e4,
            friction: 0.4,
            damping_fraction: 0.05,
        },
        ..Default::default()
    };
    let mut model = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    let s = unsafe { dc_model_prepare(&spec, &mut model, core::ptr::null_mut()) };
    assert_eq!(s, Status::Ok);
    let pairs = pairs::<f64>(2000);
    let init: Vec<Slot<f64>> = vec![Default::default(); pairs.len()];
    let model = &model;
    serial_vs_threads(&init, |k, (h, f)| {
        for _ in 0..STEPS {
            let s = unsafe { dc_model_evaluate_pair(model, &pairs[k].0, &pairs[k].1, 1e-6, h, f) };
            assert_eq!(s, Status::Ok);
        }
    });
}

#[test]
fn truncated_sphere_pass_from_threads() {
    let spec = dc_ts_spec {
        radius: 0.469e-3,
        porosity: 0.105,
        hardness: 97.9e6,
        bulk_modulus: 6.25e9,
        alpha: DC_TS_SEED_ALPHA,
        beta: DC_TS_SEED_BETA,
        voronoi: DC_TS_VORONOI_ON,
        single_contact: DC_TS_SINGLE_CONTACT_INITIAL,
    };
    let mut params = core::mem::MaybeUninit::<dc_ts_params>::zeroed();
    assert_eq!(
        unsafe { dc_ts_prepare(&spec, params.as_mut_ptr()) },
        Status::Ok
    );
    let params = unsafe { params.assume_init() };
    let n = 400;
    let mut fresh = dc_ts_state {
        opaque: [0; DC_TS_STATE_WORDS],
    };
    assert_eq!(unsafe { dc_ts_state_reset(&mut fresh) }, Status::Ok);
    let init = vec![(fresh.opaque, [0.0f64; 6]); n];
    let params = &params;
    serial_vs_threads(&init, |p, (opaque, forces)| {
        let mut state = dc_ts_state { opaque: *opaque };
        let ids = [1u64, 2, 3, 4, 5, 6];
        for step in 1..=STEPS {
            let strain = 0.3 * step as f64 / STEPS as f64 * (p + 1) as f64 / n as f64;
            let r = 0.469e-3 * (1.0 - strain);
            let dist = [r; 6];
            let faces = [4.0 * r * r; 6];
            let s = unsafe {
                dc_ts_particle_pass(
                    params,
                    &mut state,
                    dist.as_ptr(),
                    6,
                    ids.as_ptr(),
                    6,
                    faces.as_ptr(),
                    6,
                    8.0 * r * r * r,
                    forces.as_mut_ptr(),
                    6,
                    core::ptr::null_mut(),
                    0,
                    core::ptr::null_mut(),
                )
            };
            assert_eq!(s, Status::Ok);
        }
        *opaque = state.opaque;
        assert!(forces[0] > 0.0);
    });
}
