//! The `rust-version` the workspace declares (Cargo.toml,
//! `[workspace.package]`) is what the committed `Cargo.lock` and the code
//! need, no more and no less:
//!
//! - at least the `rust-version` of every package of the locked graph, as
//!   `cargo metadata --locked` reports it (normal, build and
//!   dev-dependencies, every target platform);
//! - at least the release that stabilised each language feature the
//!   workspace's sources use (a table of markers below);
//! - equal to the largest of these, so the claim is not inflated either;
//! - the version the README names.
//!
//! This is a check on metadata: only the current stable and nightly
//! toolchains are installed, so nothing is built with the declared release
//! itself. Standard-library items newer than the declared release are
//! caught by clippy's `incompatible_msrv` lint (on by default, `-D warnings`
//! in CI), which reads the same `rust-version`.

use std::path::{Path, PathBuf};
use std::process::Command;

type Version = (u32, u32, u32);

fn parse(v: &str) -> Version {
    let mut parts = v
        .split('.')
        .map(|p| p.parse::<u32>().expect("a version number"));
    let major = parts.next().expect("a major version");
    (major, parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

fn show(v: Version) -> String {
    format!("{}.{}", v.0, v.1)
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Language features by a marker in the source and the release that
/// stabilised them (Rust release notes).
const FEATURES: &[(&str, &str, &str)] = &[
    (
        "#[unsafe(",
        "unsafe attributes (#[unsafe(no_mangle)])",
        "1.82",
    ),
    ("&raw const ", "raw borrows", "1.82"),
    ("&raw mut ", "raw borrows", "1.82"),
    ("unsafe extern \"C\" {", "unsafe extern blocks", "1.82"),
    ("+ use<", "precise capturing", "1.82"),
    ("#[expect(", "#[expect] lint attribute", "1.81"),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries {
        let path = e.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if path.is_dir() {
            if !matches!(name.as_str(), "target" | "fuzz" | ".git") {
                rust_files(&path, out);
            }
        } else if name.ends_with(".rs") {
            out.push(path);
        }
    }
}

#[test]
fn rust_version_is_what_the_lock_file_and_the_code_need() {
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(&cargo)
        .current_dir(&root)
        .args(["metadata", "--format-version", "1", "--locked"])
        .output()
        .expect("run cargo metadata");
    assert!(
        out.status.success(),
        "cargo metadata --locked failed (is Cargo.lock current?):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metadata JSON");
    let members: Vec<&str> = meta["workspace_members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap())
        .collect();
    let packages = meta["packages"].as_array().unwrap();

    // The declared version: the same for every workspace member.
    let mut declared: Option<Version> = None;
    let mut needs: Vec<(Version, String)> = Vec::new();
    for p in packages {
        let name = p["name"].as_str().unwrap();
        let rv = p["rust_version"].as_str();
        if members.contains(&p["id"].as_str().unwrap()) {
            let v = parse(rv.unwrap_or_else(|| panic!("{name} declares no rust-version")));
            assert!(
                declared.is_none_or(|d| d == v),
                "workspace members declare different rust-versions"
            );
            declared = Some(v);
            if p["edition"] == "2024" {
                needs.push((parse("1.85"), format!("edition 2024 ({name})")));
            }
        } else if let Some(rv) = rv {
            needs.push((
                parse(rv),
                format!("{name} {} (locked)", p["version"].as_str().unwrap()),
            ));
        }
    }
    let declared = declared.expect("workspace members found");
    assert!(
        needs.iter().any(|(_, w)| w.starts_with("libm ")),
        "the locked graph was not read"
    );

    let mut files = Vec::new();
    rust_files(&root, &mut files);
    assert!(files.len() > 10, "the sources were not found");
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (marker, feature, since) in FEATURES {
            // This file names the markers without using the features.
            if text.contains(marker) && !f.ends_with("toolchain.rs") {
                needs.push((
                    parse(since),
                    format!("{feature} in {}", f.strip_prefix(&root).unwrap().display()),
                ));
            }
        }
    }

    let too_new: Vec<String> = needs
        .iter()
        .filter(|(v, _)| *v > declared)
        .map(|(v, w)| format!("{w} needs {}", show(*v)))
        .collect();
    assert!(
        too_new.is_empty(),
        "rust-version {} is below what is needed:\n{}",
        show(declared),
        too_new.join("\n")
    );
    let (max, why) = needs.iter().max().unwrap();
    assert_eq!(
        *max,
        declared,
        "rust-version {} is above the largest need ({} for {why})",
        show(declared),
        show(*max)
    );
    println!("rust-version {}: set by {why}", show(declared));

    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let claim = format!("Rust ({} or newer)", show(declared));
    assert!(readme.contains(&claim), "README.md does not say {claim:?}");
}
