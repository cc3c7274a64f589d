//! Runs the die-compaction demo host (`demo/die_compaction.c`, built by
//! `build.rs` against `include/demcontact.h` and `libdemcontact.a`) end to
//! end on a reduced case (60 particles in a 4 mm die, settling and
//! compression to 200 MPa) and checks its invariants:
//!
//! - every value of every CSV row is finite, and no particle centre ever
//!   left the die (`escaped=0`, counted by the host at every step);
//! - past jamming (the first row with a mean coordination number >= 4.5),
//!   the punch pressure never decreases from row to row by more than
//!   0.1 % (rows are 10 um of punch travel apart);
//! - the cells' volumes add up to the volume between the punches: exactly
//!   (1e-9) for the circumscribed 96-gon that bounds the cells, and the
//!   cylinder's volume times `96 tan(pi / 96) / pi` (3.57e-4 more) for the
//!   die itself; between exact recomputations the linearised volumes
//!   (every CSV row) add up to the prism within 1e-3;
//! - the pressure reached the stop value and the bed ends below its
//!   settled height.
//!
//! The sanitized build runs a shorter case (to 50 MPa) under
//! AddressSanitizer and UndefinedBehaviorSanitizer.

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;

struct Outcome {
    summary: HashMap<String, String>,
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn run(exe: &str, name: &str, stop_pressure: &str, sanitized: bool) -> Outcome {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let csv = dir.join(format!("{name}.csv"));
    let mut cmd = Command::new(exe);
    cmd.args([
        "--case",
        "mcc-p",
        "--particles",
        "60",
        "--die-diameter",
        "4e-3",
        "--mass-scale",
        "1e8",
        "--stop-pressure",
        stop_pressure,
        "--check",
        "--csv",
    ])
    .arg(&csv);
    if sanitized {
        cmd.env("ASAN_OPTIONS", "abort_on_error=1:detect_leaks=0")
            .env("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1");
    }
    let out = cmd.output().expect("run the demo host");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    print!("{stdout}");
    assert!(
        out.status.success(),
        "{exe} failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let summary = stdout
        .lines()
        .next()
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|w| w.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let text = std::fs::read_to_string(&csv).expect("the CSV");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines
        .next()
        .expect("CSV header")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.trim().parse::<f64>().expect("a number"))
                .collect()
        })
        .collect();
    Outcome {
        summary,
        header,
        rows,
    }
}

impl Outcome {
    fn num(&self, key: &str) -> f64 {
        self.summary
            .get(key)
            .unwrap_or_else(|| panic!("summary has no {key}"))
            .parse()
            .unwrap()
    }
    fn col(&self, name: &str) -> Vec<f64> {
        let k = self
            .header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("CSV has no column {name}"));
        self.rows.iter().map(|r| r[k]).collect()
    }
}

fn check(o: &Outcome, stop_mpa: f64) {
    assert!(o.rows.len() > 50, "too few rows: {}", o.rows.len());
    for (k, r) in o.rows.iter().enumerate() {
        assert_eq!(r.len(), o.header.len(), "row {k} has the wrong length");
        assert!(r.iter().all(|v| v.is_finite()), "row {k} not finite: {r:?}");
    }
    assert_eq!(o.num("escaped"), 0.0, "a particle left the die");

    // Pressure past jamming.
    let z = o.col("coordination");
    let p = o.col("pressure_upper_mpa");
    let h = o.col("height_mm");
    let jam = z.iter().position(|&z| z >= 4.5).expect("the bed jams");
    for k in jam + 1..p.len() {
        assert!(
            p[k] >= p[k - 1] * (1.0 - 1e-3),
            "pressure fell from {} to {} MPa at {} mm (past jamming at {} mm)",
            p[k - 1],
            p[k],
            h[k],
            h[jam]
        );
    }
    assert!(
        p[p.len() - 1] >= stop_mpa,
        "stopped before the stop pressure"
    );
    assert!(h[h.len() - 1] < o.num("settled_height_mm"));

    // Volumes.
    assert_eq!(o.num("cells_complete"), 1.0);
    assert!(o.num("volume_sum_vs_prism").abs() < 1e-9);
    let m = 96.0_f64;
    let excess = m * (std::f64::consts::PI / m).tan() / std::f64::consts::PI - 1.0;
    assert!((o.num("volume_sum_vs_cylinder") - excess).abs() < 1e-9);
    for (k, v) in o.col("volume_sum_rel").iter().enumerate() {
        assert!(v.abs() < 1e-3, "row {k}: linearised volumes off by {v}");
    }
}

// The paths come from build.rs, which compiles no C while the header is
// being regenerated (DC_BLESS).
#[test]
fn die_compaction_small_case() {
    let Some(exe) = option_env!("DC_DIE_COMPACTION") else {
        return;
    };
    let o = run(exe, "die_compaction_small", "200e6", false);
    check(&o, 200.0);
}

#[test]
fn die_compaction_small_case_sanitized() {
    let Some(exe) = option_env!("DC_DIE_COMPACTION_SANITIZED") else {
        return;
    };
    let o = run(exe, "die_compaction_small_sanitized", "50e6", true);
    check(&o, 50.0);
}
