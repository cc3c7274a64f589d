//! Runs one benchmark path a given number of times, for instruction counts
//! under callgrind (`perf/report.sh`): only `perf_measured_region` is
//! counted (`--toggle-collect=perf_measured_region`), so the count divided
//! by `reps * contacts` is the instructions per contact, free of the noise
//! of a shared machine.
//!
//! Usage: `perf-icount <law id | host_loop> <path> <f64|f32> <reps>`; prints
//! `contacts <n>` (contacts per repetition).

use demcontact::contact::{AdhesionLaw, Model, NormalLaw, RollingLaw, TangentialLaw, TwistingLaw};
use demcontact_perf::data::{bench_pairs, Set, DT, N};
use demcontact_perf::laws::{floor_params, rust_model, spec, Law, Precision, WithModel};
use demcontact_perf::packing::Packing;
use std::hint::black_box;

/// The counted region: `f` run `reps` times.
#[no_mangle]
#[inline(never)]
pub fn perf_measured_region(f: &mut dyn FnMut(), reps: usize) {
    for _ in 0..reps {
        f();
    }
}

/// Rust inlined over `reps` passes, with the C ABI's checks when `.2`.
struct Rust<'a, T: Precision>(&'a mut Set<T>, usize, bool);

impl<T: Precision> WithModel<T> for Rust<'_, T> {
    type Out = ();
    fn with<No, Tg, Ro, Tw, Ad>(self, model: Model<No, Tg, Ro, Tw, Ad>)
    where
        No: NormalLaw<T> + 'static,
        Tg: TangentialLaw<T> + 'static,
        Ro: RollingLaw<T> + 'static,
        Tw: TwistingLaw<T> + 'static,
        Ad: AdhesionLaw<T> + 'static,
    {
        let set = self.0;
        if self.2 {
            perf_measured_region(
                &mut || assert_eq!(set.rust_checked(black_box(&model), T::c(DT)), 0),
                self.1,
            );
        } else {
            perf_measured_region(&mut || set.rust(black_box(&model), T::c(DT)), self.1);
        }
    }
}

fn run<T: Precision>(law: &str, path: &str, reps: usize) -> usize {
    if law == "host_loop" {
        let mut p = Packing::<T>::lammps();
        let l = Law::HertzMindlinRolling;
        let n = p.pairs.len();
        match path {
            "kernel_batch" => {
                let m = T::prepare(&spec::<T>(l));
                perf_measured_region(&mut || assert!(p.step_kernel(&m, T::c(1e-8))), reps);
            }
            "kernel_indexed" => {
                let m = T::prepare(&spec::<T>(l));
                perf_measured_region(&mut || assert!(p.step_indexed(&m, T::c(1e-8))), reps);
            }
            "c_floor" => {
                let (f, fp) = (T::floor_fn(l, false), floor_params::<T>());
                perf_measured_region(&mut || assert!(p.step_floor(f, &fp, T::c(1e-8))), reps);
            }
            _ => panic!("unknown path {path}"),
        }
        return n;
    }
    let law = *Law::ALL
        .iter()
        .find(|l| l.id() == law)
        .unwrap_or_else(|| panic!("unknown law {law}"));
    let mut set = Set::<T>::new(bench_pairs::<T>(N));
    let m = T::prepare(&spec::<T>(law));
    let p = floor_params::<T>();
    match path {
        "rust_inlined" => rust_model(law, Rust(&mut set, reps, false)),
        "rust_checked" => rust_model(law, Rust(&mut set, reps, true)),
        "c_call" => perf_measured_region(&mut || assert_eq!(set.c_call(&m, T::c(DT)), 0), reps),
        "c_batch" => perf_measured_region(
            &mut || assert_eq!(set.c_batch(&m, T::c(DT)), demcontact_ffi::Status::Ok),
            reps,
        ),
        "c_floor" | "c_floor_checked" => {
            let f = T::floor_fn(law, path == "c_floor_checked");
            perf_measured_region(&mut || assert_eq!(set.floor(f, &p, T::c(DT)), N), reps);
        }
        _ => panic!("unknown path {path}"),
    }
    N
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    assert!(
        args.len() == 5,
        "usage: perf-icount <law|host_loop> <path> <f64|f32> <reps>"
    );
    let reps: usize = args[4].parse().expect("reps");
    let n = match args[3].as_str() {
        "f64" => run::<f64>(&args[1], &args[2], reps),
        "f32" => run::<f32>(&args[1], &args[2], reps),
        p => panic!("unknown precision {p}"),
    };
    println!("contacts {n}");
}
