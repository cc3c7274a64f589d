//! The host loop on the LAMMPS packing (`demcontact_perf::packing`) for a
//! number of steps, timed like LAMMPS's Pair time: total time divided by
//! contacts and steps. `perf/report.sh` runs it right after each LAMMPS
//! run, so that the two see about the same load on a shared machine.
//!
//! Usage: `perf-host <law> <kernel_batch|kernel_indexed|c_floor> <steps>`; prints
//! `host <law> <path> <ns per contact per step> <contacts> <steps>`.

use demcontact_perf::laws::{floor_params, spec, Law, Precision};
use demcontact_perf::packing::Packing;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    assert!(
        args.len() == 4,
        "usage: perf-host <law> <kernel_batch|kernel_indexed|c_floor> <steps>"
    );
    let law = *Law::ALL
        .iter()
        .find(|l| l.id() == args[1])
        .unwrap_or_else(|| panic!("unknown law {}", args[1]));
    let steps: usize = args[3].parse().expect("steps");
    let mut p = Packing::<f64>::lammps();
    let m = f64::prepare(&spec::<f64>(law));
    let (f, fp) = (f64::floor_fn(law, false), floor_params::<f64>());
    let step = |p: &mut Packing<f64>| match args[2].as_str() {
        "kernel_batch" => p.step_kernel(&m, 1e-8),
        "kernel_indexed" => p.step_indexed(&m, 1e-8),
        "c_floor" => p.step_floor(f, &fp, 1e-8),
        other => panic!("unknown path {other}"),
    };
    for _ in 0..5 {
        assert!(step(&mut p));
    }
    let t = Instant::now();
    for _ in 0..steps {
        assert!(step(&mut p));
    }
    let ns = t.elapsed().as_secs_f64() * 1e9 / (p.pairs.len() * steps) as f64;
    println!(
        "host {} {} {ns:.3} {} {steps}",
        args[1],
        args[2],
        p.pairs.len()
    );
}
