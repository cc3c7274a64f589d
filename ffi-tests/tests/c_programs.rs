//! Runs the C99 and C++17 test programs built by `build.rs` (each once
//! plainly and once under AddressSanitizer and UndefinedBehaviorSanitizer).
//! A program passes when it exits with status 0; its output is shown on
//! failure.

use std::process::Command;

fn run_c_program(path: &str, sanitized: bool) {
    let mut cmd = Command::new(path);
    if sanitized {
        cmd.env("ASAN_OPTIONS", "abort_on_error=1:detect_leaks=1")
            .env("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1");
    }
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {path}: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    print!("{stdout}");
    eprint!("{stderr}");
    assert!(out.status.success(), "{path} failed ({})", out.status);
}

include!(concat!(env!("OUT_DIR"), "/c_tests.rs"));
