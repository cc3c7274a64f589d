//! Runs the pour example `examples/c/pour.c` (built by `build.rs` against
//! `include/demcontact.h` and the release `libdemcontact.a`, with
//! `-Wall -Wextra -Werror -pedantic`, plainly and under AddressSanitizer
//! and UndefinedBehaviorSanitizer): 1000 polydisperse spheres (radii 0.8 to
//! 1.2 mm) fall into a 46.55 mm square box and settle over 0.1 s of
//! simulated time (6873 steps of 14.5 us), with Hertz + Mindlin + EPSD
//! rolling resistance, a cell-list neighbour search and the history
//! contract. Checked here, from the program's output:
//!
//! - no particle centre ever left the box (counted at every step);
//! - at rest (the mean over the last tenth of the steps) the vertical load
//!   of the floor and the side walls equals the total weight to 1 %;
//! - the kinetic energy decays: at the end below 1 % of its peak, and
//!   lower at the end than at the half and at the fifth of the run;
//! - the neighbour list was rebuilt, histories were carried across the
//!   rebuilds and some pairs flipped order (so `dc_history_swap` ran).

use std::collections::HashMap;
use std::process::Command;

struct Run {
    values: HashMap<String, f64>,
    kinetic: Vec<f64>,
}

fn run(exe: &str, sanitized: bool) -> Run {
    let mut cmd = Command::new(exe);
    if sanitized {
        cmd.env("ASAN_OPTIONS", "abort_on_error=1:detect_leaks=1")
            .env("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1");
    }
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {exe}: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    print!("{stdout}");
    eprint!("{stderr}");
    assert!(out.status.success(), "{exe} failed ({})", out.status);
    let values = stdout
        .lines()
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.to_string(), v.parse::<f64>().unwrap_or(f64::NAN)))
        .collect();
    let kinetic = stderr
        .lines()
        .filter_map(|l| l.split("kinetic=").nth(1))
        .map(|v| v.split_whitespace().next().unwrap().parse::<f64>().unwrap())
        .collect();
    Run { values, kinetic }
}

fn check(exe: &str, sanitized: bool) {
    let r = run(exe, sanitized);
    let get = |k: &str| {
        *r.values
            .get(k)
            .unwrap_or_else(|| panic!("no {k}= in the output of {exe}"))
    };
    assert_eq!(get("particles"), 1000.0);
    assert_eq!(get("escaped"), 0.0, "particles left the box");
    let weight = get("weight");
    let load = get("wall_load");
    assert!(
        ((load - weight) / weight).abs() < 0.01,
        "wall load {load} N against the weight {weight} N"
    );
    let (ke_max, ke_end) = (get("ke_max"), get("ke_end"));
    assert!(
        ke_max > 0.0 && ke_end < 1e-2 * ke_max,
        "kinetic energy {ke_end} J of {ke_max} J"
    );
    assert_eq!(r.kinetic.len(), 10, "ten progress lines");
    assert!(
        r.kinetic[9] < r.kinetic[4] && r.kinetic[4] < r.kinetic[1],
        "kinetic energy does not decay: {:?}",
        r.kinetic
    );
    assert!(
        get("rebuilds") > 1.0,
        "the neighbour list was never rebuilt"
    );
    assert!(
        get("carried") > 0.0,
        "no history was carried across a rebuild"
    );
    assert!(
        get("flipped") > 0.0,
        "no pair flipped order: dc_history_swap never ran"
    );
}

#[test]
fn pour_settles() {
    check(env!("DC_POUR"), false);
}

#[test]
fn pour_settles_sanitized() {
    check(env!("DC_POUR_SANITIZED"), true);
}
