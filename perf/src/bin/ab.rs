//! Interleaved A/B timing of two paths over the same contacts: runs A and B
//! alternately (each pass over all contacts), many times, and reports the
//! median of the per-round ratio `B / A` and of the per-round difference
//! `B - A` (ns per contact). On a shared machine the two halves of a round
//! see the same load, so the ratio is far steadier than a ratio of two
//! medians taken minutes apart (`perf/report.sh`).
//!
//! Usage: `perf-ab <law> <f64|f32> <path A> <path B> <rounds>`; prints
//! `ab <law> <prec> <A> <B> <median ratio> <q25 ratio> <q75 ratio>
//! <median difference ns> <median A ns> <median B ns>`.

use demcontact::contact::{AdhesionLaw, Model, NormalLaw, RollingLaw, TangentialLaw, TwistingLaw};
use demcontact_perf::data::{bench_pairs, Set, DT, N};
use demcontact_perf::laws::{floor_params, rust_model, spec, Law, Precision, WithModel};
use std::hint::black_box;
use std::time::Instant;

/// A path ready to run: one pass over its own copy of the contacts.
type Runner<'a> = Box<dyn FnMut() + 'a>;

/// Rust inlined, without (`false`) or with (`true`) the C ABI's checks.
struct Rust<T: Precision>(Set<T>, bool);

impl<T: Precision> WithModel<T> for Rust<T> {
    type Out = Runner<'static>;
    fn with<No, Tg, Ro, Tw, Ad>(self, model: Model<No, Tg, Ro, Tw, Ad>) -> Runner<'static>
    where
        No: NormalLaw<T> + 'static,
        Tg: TangentialLaw<T> + 'static,
        Ro: RollingLaw<T> + 'static,
        Tw: TwistingLaw<T> + 'static,
        Ad: AdhesionLaw<T> + 'static,
    {
        let mut set = self.0;
        if self.1 {
            Box::new(move || {
                assert_eq!(set.rust_checked(black_box(&model), T::c(DT)), 0);
                black_box(&set.out);
            })
        } else {
            Box::new(move || {
                set.rust(black_box(&model), T::c(DT));
                black_box(&set.out);
            })
        }
    }
}

fn runner<T: Precision + 'static>(law: Law, path: &str) -> Runner<'static> {
    let mut set = Set::<T>::new(bench_pairs::<T>(N));
    let m = T::prepare(&spec::<T>(law));
    let p = floor_params::<T>();
    match path {
        "rust_inlined" => rust_model(law, Rust(set, false)),
        "rust_checked" => rust_model(law, Rust(set, true)),
        "c_call" => Box::new(move || assert_eq!(set.c_call(black_box(&m), T::c(DT)), 0)),
        "c_batch" => Box::new(move || {
            assert_eq!(
                set.c_batch(black_box(&m), T::c(DT)),
                demcontact_ffi::Status::Ok
            );
        }),
        "c_floor" | "c_floor_checked" => {
            let f = T::floor_fn(law, path == "c_floor_checked");
            Box::new(move || assert_eq!(set.floor(f, black_box(&p), T::c(DT)), N))
        }
        _ => panic!("unknown path {path}"),
    }
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn run<T: Precision + 'static>(law: Law, a: &str, b: &str, rounds: usize) -> [f64; 6] {
    let (mut ra, mut rb) = (runner::<T>(law, a), runner::<T>(law, b));
    for _ in 0..50 {
        ra();
        rb();
    }
    let (mut ratio, mut diff, mut ta, mut tb) = (vec![], vec![], vec![], vec![]);
    for r in 0..rounds {
        // Alternate the order so that neither path always runs first.
        let (x, y) = if r % 2 == 0 {
            let t0 = Instant::now();
            ra();
            let t1 = Instant::now();
            rb();
            (t1 - t0, t1.elapsed())
        } else {
            let t0 = Instant::now();
            rb();
            let t1 = Instant::now();
            ra();
            (t1.elapsed(), t1 - t0)
        };
        let (x, y) = (
            x.as_secs_f64() * 1e9 / N as f64,
            y.as_secs_f64() * 1e9 / N as f64,
        );
        ratio.push(y / x);
        diff.push(y - x);
        ta.push(x);
        tb.push(y);
    }
    [
        quantile(&mut ratio, 0.5),
        quantile(&mut ratio, 0.25),
        quantile(&mut ratio, 0.75),
        quantile(&mut diff, 0.5),
        quantile(&mut ta, 0.5),
        quantile(&mut tb, 0.5),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    assert!(
        args.len() == 6,
        "usage: perf-ab <law> <f64|f32> <path A> <path B> <rounds>"
    );
    let law = *Law::ALL
        .iter()
        .find(|l| l.id() == args[1])
        .unwrap_or_else(|| panic!("unknown law {}", args[1]));
    let rounds = args[5].parse().expect("rounds");
    let r = match args[2].as_str() {
        "f64" => run::<f64>(law, &args[3], &args[4], rounds),
        "f32" => run::<f32>(law, &args[3], &args[4], rounds),
        p => panic!("unknown precision {p}"),
    };
    println!(
        "ab {} {} {} {} {:.4} {:.4} {:.4} {:.2} {:.2} {:.2}",
        args[1], args[2], args[3], args[4], r[0], r[1], r[2], r[3], r[4], r[5]
    );
}
