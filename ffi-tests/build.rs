//! Builds what the C/C++ tests need, the way a C user would:
//!
//! 1. `libdemcontact.a` from the `demcontact-capi` package, by a nested
//!    `cargo build` into a target directory of its own under `OUT_DIR` (so it
//!    never waits for the outer build's lock);
//! 2. every `c/*.c` (C99) and `c/*.cpp` (C++17) into an executable linked
//!    against `include/demcontact.h` and that library only, with
//!    `-Wall -Wextra -Werror -pedantic`, once plainly and once under
//!    `-fsanitize=address,undefined`;
//! 3. header self-containment checks: the header alone, included twice, as
//!    C89, C99, C11, C17, C++98, C++11, C++17 and C++20 (all pedantic);
//! 4. two canaries (`canary/*.c`, a heap overflow and a signed overflow)
//!    with the sanitizer flags, which the tests require to be caught;
//! 5. the die-compaction demo host `demo/die_compaction.c` (plain and
//!    sanitized), which `tests/die_compaction.rs` runs on a small case;
//! 6. the pour example `examples/c/pour.c` (plain and sanitized) against a
//!    release build of the library, which `tests/pour.rs` runs.
//!
//! `tests/fortran.rs` compiles its Fortran programs itself (gfortran) and
//! links them against the same library, whose path it gets as
//! `DC_LIBDEMCONTACT_A`.
//!
//! A compile error fails the build, hence the test run. `tests/c_programs.rs`
//! runs the executables; the list is generated into `OUT_DIR/c_tests.rs`.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn main() {
    let manifest = PathBuf::from(env::var_os("CARGO_MANIFEST_DIR").unwrap());
    let root = manifest.parent().unwrap().to_path_buf();
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let include = root.join("include");

    println!("cargo:rerun-if-changed=../src");
    println!("cargo:rerun-if-changed=../capi");
    println!("cargo:rerun-if-changed=../capi-lib");
    println!("cargo:rerun-if-changed=../include");
    println!("cargo:rerun-if-changed=../Cargo.toml");
    println!("cargo:rerun-if-changed=c");
    println!("cargo:rerun-if-changed=canary");
    println!("cargo:rerun-if-changed=../README.md");

    // While the header is being regenerated (`DC_BLESS=1`), the committed
    // one may be stale: compile no C, so the regeneration test can run.
    println!("cargo:rerun-if-env-changed=DC_BLESS");
    if env::var_os("DC_BLESS").is_some() {
        fs::write(out.join("c_tests.rs"), "").unwrap();
        println!("cargo:rustc-env=DC_LIBDEMCONTACT_A=");
        return;
    }

    let lib = build_library(&root, &out);
    // The Fortran tests (tests/fortran.rs) compile and link at run time.
    println!("cargo:rustc-env=DC_LIBDEMCONTACT_A={}", lib.display());

    // Header checks.
    let check = out.join("header_twice.c");
    fs::write(
        &check,
        "#include \"demcontact.h\"\n#include \"demcontact.h\"\nint dc_header_check(void);\n\
         int dc_header_check(void) { return DC_VERSION_MAJOR + (int)sizeof(dc_model); }\n",
    )
    .unwrap();
    let check_cpp = out.join("header_twice.cpp");
    fs::copy(&check, &check_cpp).unwrap();
    for std in ["c89", "c99", "c11", "c17"] {
        compile_only(&check, false, std, &include, &out);
    }
    for std in ["c++98", "c++11", "c++17", "c++20"] {
        compile_only(&check_cpp, true, std, &include, &out);
    }

    // Test programs.
    let mut sources: Vec<PathBuf> = fs::read_dir(manifest.join("c"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("c" | "cpp")))
        .collect();
    sources.sort();
    // The README's C example is a test program too, so it cannot rot.
    sources.push(readme_example(&root, &out));
    let bin = out.join("bin");
    fs::create_dir_all(&bin).unwrap();
    let mut tests = String::new();
    for src in &sources {
        let stem = src.file_stem().unwrap().to_str().unwrap().to_string();
        for sanitize in [false, true] {
            let name = if sanitize {
                format!("{stem}_sanitized")
            } else {
                stem.clone()
            };
            let exe = bin.join(&name);
            link_program(src, &exe, sanitize, &include, &lib);
            tests.push_str(&format!(
                "#[test]\nfn {name}() {{ run_c_program({:?}, {sanitize}); }}\n",
                exe.display().to_string()
            ));
        }
    }
    // Canaries: programs with a deliberate memory error and a deliberate
    // undefined behaviour, built with the sanitizer flags of the test
    // programs; the tests require them to be stopped by the sanitizer.
    for (stem, report) in [
        ("asan_canary", "AddressSanitizer"),
        ("ubsan_canary", "runtime error"),
    ] {
        let src = manifest.join("canary").join(format!("{stem}.c"));
        let exe = bin.join(stem);
        link_program(&src, &exe, true, &include, &lib);
        tests.push_str(&format!(
            "#[test]\nfn {stem}_is_caught() {{ run_canary({:?}, {report:?}); }}\n",
            exe.display().to_string()
        ));
    }
    fs::write(out.join("c_tests.rs"), tests).unwrap();

    // The die-compaction demo host, built the same way (plain and
    // sanitized); tests/die_compaction.rs runs it on a small case.
    println!("cargo:rerun-if-changed=../demo");
    let demo = root.join("demo").join("die_compaction.c");
    for (sanitize, var) in [
        (false, "DC_DIE_COMPACTION"),
        (true, "DC_DIE_COMPACTION_SANITIZED"),
    ] {
        let exe = bin.join(if sanitize {
            "die_compaction_sanitized"
        } else {
            "die_compaction"
        });
        link_program(&demo, &exe, sanitize, &include, &lib);
        println!("cargo:rustc-env={var}={}", exe.display());
    }

    // The pour example `examples/c/pour.c` (plain and sanitized), linked
    // against the release library so that its 1000 spheres settle in a few
    // seconds; tests/pour.rs runs it.
    println!("cargo:rerun-if-changed=../examples/c");
    let release_lib = build_library_profile(&root, &out, true);
    let pour = root.join("examples").join("c").join("pour.c");
    for (sanitize, var) in [(false, "DC_POUR"), (true, "DC_POUR_SANITIZED")] {
        let exe = bin.join(if sanitize { "pour_sanitized" } else { "pour" });
        link_program(&pour, &exe, sanitize, &include, &release_lib);
        println!("cargo:rustc-env={var}={}", exe.display());
    }
}

/// Extracts the first ```c block of README.md into `OUT_DIR`.
fn readme_example(root: &Path, out: &Path) -> PathBuf {
    let readme = fs::read_to_string(root.join("README.md")).unwrap();
    let start = readme.find("```c\n").expect("README.md has a ```c block") + 5;
    let len = readme[start..].find("```").unwrap();
    let path = out.join("readme_example.c");
    fs::write(&path, &readme[start..start + len]).unwrap();
    path
}

/// Builds `libdemcontact.a` with a nested cargo and returns its path.
fn build_library(root: &Path, out: &Path) -> PathBuf {
    build_library_profile(root, out, false)
}

/// Builds `libdemcontact.a` (`release`: with `--release`) with a nested
/// cargo and returns its path.
fn build_library_profile(root: &Path, out: &Path, release: bool) -> PathBuf {
    let cargo = env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let target_dir = out.join("lib-target");
    let mut cmd = Command::new(cargo);
    cmd.current_dir(root)
        .args(["build", "--quiet", "-p", "demcontact-capi", "--target-dir"])
        .arg(&target_dir);
    if release {
        cmd.arg("--release");
    }
    // Under `cargo clippy`, do not lint the nested build.
    cmd.env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("CLIPPY_ARGS");
    let status = cmd.status().expect("run cargo for libdemcontact.a");
    assert!(status.success(), "building libdemcontact.a failed");
    let lib = target_dir
        .join(if release { "release" } else { "debug" })
        .join("libdemcontact.a");
    assert!(lib.exists(), "missing {}", lib.display());
    lib
}

fn compiler(cpp: bool) -> cc::Tool {
    cc::Build::new()
        .cpp(cpp)
        .cargo_metadata(false)
        .opt_level(1)
        .get_compiler()
}

fn warnings(cmd: &mut Command) {
    cmd.args(["-Wall", "-Wextra", "-Werror", "-pedantic"]);
}

fn compile_only(src: &Path, cpp: bool, std: &str, include: &Path, out: &Path) {
    let mut cmd = compiler(cpp).to_command();
    warnings(&mut cmd);
    cmd.arg(format!("-std={std}"))
        .arg("-I")
        .arg(include)
        .arg("-c")
        .arg(src)
        .arg("-o")
        .arg(out.join(format!("header_{std}.o")));
    run(cmd, &format!("header check ({std})"));
}

fn link_program(src: &Path, exe: &Path, sanitize: bool, include: &Path, lib: &Path) {
    let cpp = src.extension().and_then(|e| e.to_str()) == Some("cpp");
    let mut cmd = compiler(cpp).to_command();
    warnings(&mut cmd);
    cmd.arg(if cpp { "-std=c++17" } else { "-std=c99" })
        .arg("-g")
        .arg("-I")
        .arg(include);
    if sanitize {
        cmd.args([
            "-fsanitize=address,undefined",
            "-fno-sanitize-recover=all",
            "-fno-omit-frame-pointer",
        ]);
    }
    cmd.arg(src)
        .arg(lib)
        .args(["-lpthread", "-ldl", "-lm"])
        .arg("-o")
        .arg(exe);
    run(cmd, &format!("compile {}", src.display()));
}

fn run(mut cmd: Command, what: &str) {
    let output = cmd.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    if !output.status.success() {
        panic!(
            "{what} failed:\n{:?}\n{}{}",
            cmd,
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        );
    }
}
