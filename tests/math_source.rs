//! One math source: every result of the kernel is the same bit for bit with
//! and without its default features (`std`). This test computes a
//! fixed set of results (`tests/math-bits/src/bits.rs`: truncated-sphere
//! preparation over Table 1 of Persson2015 and a grid of exponents, a
//! hydrostatic load path, the Hertz and Thornton-Ning restitution maps, time
//! steps, Voigt moduli, and Hertz/Thornton-Ning + Mindlin + EPSD contacts in
//! f64 and f32) in this default-feature build, builds the `math-bits`
//! program against the kernel with `--no-default-features`, and compares.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

#[path = "math-bits/src/bits.rs"]
mod bits;

/// The version of `libm` a lockfile pins.
fn libm_version(lock: &str) -> String {
    let at = lock
        .find("name = \"libm\"\nversion = \"")
        .expect("the lockfile pins libm");
    let rest = &lock[at + "name = \"libm\"\nversion = \"".len()..];
    rest[..rest.find('"').unwrap()].to_owned()
}

#[test]
fn results_do_not_depend_on_the_feature_set() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = root.join("tests").join("math-bits");
    // Both builds must use the same libm, or a difference would mean nothing.
    let ours = std::fs::read_to_string(root.join("Cargo.lock")).unwrap();
    let theirs = std::fs::read_to_string(dir.join("Cargo.lock")).unwrap();
    assert_eq!(
        libm_version(&ours),
        libm_version(&theirs),
        "tests/math-bits/Cargo.lock must pin the libm of Cargo.lock"
    );

    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("math-bits");
    let out = Command::new(cargo)
        .current_dir(&dir)
        .args(["run", "--quiet", "--locked", "--target-dir"])
        .arg(&target)
        // Under `cargo clippy`, do not lint the nested build.
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("CLIPPY_ARGS")
        .output()
        .expect("run cargo for tests/math-bits");
    assert!(
        out.status.success(),
        "building or running tests/math-bits failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let no_std: BTreeMap<&str, u64> = text
        .lines()
        .map(|l| {
            let (b, name) = l.split_once(' ').expect("`bits name` lines");
            (name, u64::from_str_radix(b, 16).expect("hex bits"))
        })
        .collect();

    let here = bits::all();
    assert!(here.len() > 1000, "only {} results", here.len());
    let errors = here.iter().filter(|(_, b)| *b == u64::MAX).count();
    assert_eq!(errors, 0, "some inputs were rejected: the set is stale");
    assert_eq!(
        here.len(),
        no_std.len(),
        "the two builds list different results"
    );

    let differ: Vec<String> = here
        .iter()
        .filter(|(name, b)| no_std.get(name.as_str()) != Some(b))
        .map(|(name, b)| {
            format!(
                "{name}: default {b:016x}, no-std {:016x?}",
                no_std.get(name.as_str())
            )
        })
        .collect();
    assert!(
        differ.is_empty(),
        "{} of {} results differ between the builds:\n{}",
        differ.len(),
        here.len(),
        differ.join("\n")
    );
}
