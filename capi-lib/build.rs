//! Sets the SONAME of `libdemcontact.so` on ELF targets, from the package
//! version (policy: docs/ABI.md):
//! `libdemcontact.so.MAJOR` from 1.0.0 on, `libdemcontact.so.0.MINOR` while
//! the major version is 0 (each 0.x minor release may change the ABI).

use std::env;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let major = env::var("CARGO_PKG_VERSION_MAJOR").unwrap();
    let minor = env::var("CARGO_PKG_VERSION_MINOR").unwrap();
    let os = env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let family = env::var("CARGO_CFG_TARGET_FAMILY").unwrap_or_default();
    let elf = family == "unix" && !matches!(os.as_str(), "macos" | "ios" | "tvos" | "watchos");
    if elf {
        println!(
            "cargo:rustc-cdylib-link-arg=-Wl,-soname,{}",
            soname(&major, &minor)
        );
    }
}

/// The SONAME for a version `major.minor.*`.
fn soname(major: &str, minor: &str) -> String {
    if major == "0" {
        format!("libdemcontact.so.0.{minor}")
    } else {
        format!("libdemcontact.so.{major}")
    }
}
