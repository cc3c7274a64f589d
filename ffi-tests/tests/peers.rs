//! The peer switch of `.ci/peers.sh`: with `DC_REQUIRE_PEERS=1` (set by
//! `.ci/run`) a peer that cannot be reached fails the check, and the script
//! that sourced it stops; without the switch the same peer is reported
//! `SKIPPED:` and the script goes on.
//!
//! A peer is made unreachable the way a machine without it would be: its
//! program is left out of `PATH` (every other program of `PATH` is still
//! there, through a directory of links), or, for the voro++ library, the
//! C++ compiler that would build against it does not exist. With the real
//! environment every peer must work under the switch (peers are required:
//! this test fails on a machine without them, as the tests that use them
//! do).

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::{Command, Output};

/// The peers found through `PATH`.
const ON_PATH: [&str; 4] = ["lmp", "valgrind", "gfortran", "cmake"];

fn script() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(".ci")
        .join("peers.sh")
}

/// A `PATH` of one directory holding a link to the first program of each
/// name on the current `PATH`, except `left_out`.
fn path_without(left_out: &str) -> OsString {
    let bin = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("peers")
        .join(format!("without-{left_out}"));
    if bin.exists() {
        std::fs::remove_dir_all(&bin).unwrap();
    }
    std::fs::create_dir_all(&bin).unwrap();
    let path = std::env::var_os("PATH").expect("PATH is set");
    for dir in std::env::split_paths(&path) {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let name = e.file_name();
            let link = bin.join(&name);
            if name == left_out || link.symlink_metadata().is_ok() {
                continue;
            }
            std::os::unix::fs::symlink(e.path(), &link).unwrap();
        }
    }
    assert!(
        !bin.join(left_out).exists() && bin.join("bash").exists(),
        "the reduced PATH is not what the test needs"
    );
    bin.into_os_string()
}

/// Runs `bash -c body` with `.ci/peers.sh` as `$1`, the switch set or
/// removed, and the environment changes `env`.
fn bash(body: &str, require: bool, path: Option<&OsString>, env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new("bash");
    cmd.arg("-c").arg(body).arg("peers-test").arg(script());
    if require {
        cmd.env("DC_REQUIRE_PEERS", "1");
    } else {
        cmd.env_remove("DC_REQUIRE_PEERS");
    }
    if let Some(p) = path {
        // `bash` itself is started from the full PATH; the script and
        // everything it runs see the reduced one.
        cmd.env("PATH", p);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("run bash")
}

fn text(o: &Output) -> String {
    format!(
        "status {:?}\nstdout:\n{}\nstderr:\n{}",
        o.status.code(),
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The script run directly on `peer`, and a script sourcing it that needs
/// `peer` and then prints "after": under the switch both fail with a
/// FAILED line naming the peer and "after" is never printed; without it
/// both succeed, the peer is SKIPPED and "after" is printed.
fn check_unreachable(peer: &str, path: Option<&OsString>, env: &[(&str, &str)]) {
    let direct = format!("bash \"$1\" {peer}");
    let sourced = format!(
        "set -eu; . \"$1\"; if peer {peer}; then echo used; else echo skipped; fi; echo after"
    );
    for body in [&direct, &sourced] {
        let o = bash(body, true, path, env);
        let t = text(&o);
        assert!(
            !o.status.success(),
            "{peer} unreachable, DC_REQUIRE_PEERS=1: passed\n{t}"
        );
        assert!(
            t.contains(&format!("FAILED: required peer {peer} ")),
            "no FAILED line for {peer}\n{t}"
        );
        assert!(!t.contains("after") && !t.contains("used"), "went on\n{t}");

        let o = bash(body, false, path, env);
        let t = text(&o);
        assert!(
            o.status.success(),
            "{peer} unreachable, no switch: failed\n{t}"
        );
        assert!(
            t.contains(&format!("SKIPPED: {peer} ")),
            "no SKIPPED line\n{t}"
        );
        if body == &sourced {
            assert!(
                t.contains("skipped\nafter") && !t.contains("used"),
                "the sourcing script did not skip and go on\n{t}"
            );
        }
    }
}

#[test]
fn a_peer_left_out_of_path_fails_under_the_switch() {
    for peer in ON_PATH {
        let path = path_without(peer);
        check_unreachable(peer, Some(&path), &[]);
    }
}

#[test]
fn voro_without_a_compiler_fails_under_the_switch() {
    check_unreachable("voro++", None, &[("CXX", "/nonexistent/c++")]);
}

#[test]
fn every_peer_works_under_the_switch() {
    let o = bash("bash \"$1\"", true, None, &[]);
    let t = text(&o);
    assert!(o.status.success(), "a required peer is missing\n{t}");
    for peer in ["voro++", "valgrind", "lmp", "gfortran", "cmake"] {
        assert!(
            t.contains(&format!("peer {peer}: ok")),
            "{peer} not checked\n{t}"
        );
    }
}

#[test]
fn an_unknown_peer_name_fails() {
    for require in [true, false] {
        let o = bash("bash \"$1\" voropp", require, None, &[]);
        assert!(!o.status.success(), "{}", text(&o));
    }
}
