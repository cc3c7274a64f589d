//! Validation of `dc_voronoi_*` against voro++ and the benchmark of both:
//! builds `ffi-tests/voro/compare.cpp` against `include/demcontact.h`, a
//! release `libdemcontact.a` and voro++, and runs it (see the program for
//! what it checks). Its tables are printed (`cargo test -p ffi-tests --test
//! voro -- --nocapture`); `docs/VORONOI.md` quotes them.
//!
//! Fails when voro++ is not installed (Debian/Ubuntu:
//! `apt-get install voro++ voro++-dev`; `.ci/run` installs it). `DC_VORO_N` sets the number of
//! spheres per packing (default 2000), `DC_VORO_REPEATS` the timed passes
//! (default 5).

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn cxx() -> String {
    env::var("CXX").unwrap_or_else(|_| "c++".to_string())
}

/// `true` when a program using voro++ compiles, links and runs.
fn voro_available(dir: &Path) -> bool {
    let src = dir.join("probe.cpp");
    let exe = dir.join("probe");
    fs::write(
        &src,
        "#include <voro++/voro++.hh>\n\
         int main() { voro::voronoicell c; c.init(-1, 1, -1, 1, -1, 1);\n\
         return c.volume() > 7.9 && c.volume() < 8.1 ? 0 : 1; }\n",
    )
    .unwrap();
    let built = Command::new(cxx())
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .arg("-lvoro++")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    built
        && Command::new(&exe)
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
}

/// Builds the release `libdemcontact.a` into a target directory of its own.
fn release_library(root: &Path, dir: &Path) -> PathBuf {
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target = dir.join("lib-target");
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "--quiet",
            "--release",
            "-p",
            "demcontact-capi",
            "--target-dir",
        ])
        .arg(&target)
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("CLIPPY_ARGS")
        .status()
        .expect("run cargo for libdemcontact.a");
    assert!(
        status.success(),
        "building the release libdemcontact.a failed"
    );
    target.join("release").join("libdemcontact.a")
}

#[test]
fn voronoi_cells_match_voro_plus_plus() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("voro");
    fs::create_dir_all(&dir).unwrap();
    assert!(
        voro_available(&dir),
        "voro++ is not installed (Debian/Ubuntu: apt-get install voro++ voro++-dev); \
         this comparison is required and never skipped"
    );
    let lib = release_library(&root, &dir);
    let exe = dir.join("compare");
    let out = Command::new(cxx())
        .args(["-O2", "-std=c++17", "-Wall", "-Wextra", "-Werror", "-I"])
        .arg(root.join("include"))
        .arg(root.join("ffi-tests").join("voro").join("compare.cpp"))
        .arg(&lib)
        .args(["-lvoro++", "-lpthread", "-ldl", "-lm", "-o"])
        .arg(&exe)
        .output()
        .expect("run the C++ compiler");
    assert!(
        out.status.success(),
        "compiling compare.cpp failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let n = env::var("DC_VORO_N").unwrap_or_else(|_| "2000".to_string());
    let repeats = env::var("DC_VORO_REPEATS").unwrap_or_else(|_| "5".to_string());
    let run = Command::new(&exe)
        .args([&n, &repeats])
        .output()
        .expect("run compare");
    print!("{}", String::from_utf8_lossy(&run.stdout));
    eprint!("{}", String::from_utf8_lossy(&run.stderr));
    assert!(run.status.success(), "the comparison with voro++ failed");
}
