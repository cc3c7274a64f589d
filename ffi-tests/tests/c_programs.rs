//! Runs the C99 and C++17 test programs built by `build.rs` (each once
//! plainly and once under AddressSanitizer and UndefinedBehaviorSanitizer).
//! A program passes when it exits with status 0; its output is shown on
//! failure. Each sanitized program must contain both sanitizer runtimes,
//! and two canaries with a deliberate heap overflow and signed overflow
//! must be stopped by them, so "sanitized" cannot silently mean "plain".

use std::process::Command;

/// The sanitizer runtime options of every sanitized run.
fn sanitizer_env(cmd: &mut Command) {
    cmd.env("ASAN_OPTIONS", "abort_on_error=1:detect_leaks=1")
        .env("UBSAN_OPTIONS", "print_stacktrace=1:halt_on_error=1");
}

/// A sanitized program must carry both runtimes (a build that silently
/// dropped the flags would pass every test unsanitized).
fn assert_instrumented(path: &str) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
    let has = |s: &[u8]| bytes.windows(s.len()).any(|w| w == s);
    assert!(
        has(b"__asan_init"),
        "{path} is not built with AddressSanitizer"
    );
    assert!(
        has(b"__ubsan_handle_"),
        "{path} is not built with UndefinedBehaviorSanitizer"
    );
}

/// A canary must be stopped by its sanitizer, with its report.
fn run_canary(path: &str, report: &str) {
    assert_instrumented(path);
    let mut cmd = Command::new(path);
    sanitizer_env(&mut cmd);
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {path}: {e}"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "{path}: the sanitizer did not stop a deliberate error"
    );
    assert!(
        stderr.contains(report),
        "{path}: no \"{report}\" report in:\n{stderr}"
    );
}

fn run_c_program(path: &str, sanitized: bool) {
    let mut cmd = Command::new(path);
    if sanitized {
        assert_instrumented(path);
        sanitizer_env(&mut cmd);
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
