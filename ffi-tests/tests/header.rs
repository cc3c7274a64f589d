//! The committed header `include/demcontact.h` is what cbindgen generates
//! from the kernel's sources and `cbindgen.toml` (then the C89 enum fix of
//! `ffi_tests::c89_enums`), and the committed Fortran module
//! `fortran/demcontact.f90` is what `ffi_tests::fortran::module` writes from
//! that header. The header is a good citizen of a C or C++ host: every name
//! it declares is `DC_`/`dc_`-prefixed, and its comments carry no Rust
//! documentation syntax (intra-doc links, Markdown links, `crate::` paths).
//! (That it compiles, pedantic, as C89 to C17 and C++98 to C++20 is checked
//! by `build.rs`, which fails the build otherwise.)
//!
//! To regenerate both after changing the C ABI:
//! `DC_BLESS=1 cargo test -p ffi-tests --test header`.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn bless() -> bool {
    std::env::var_os("DC_BLESS").is_some()
}

/// The header as generated now (cbindgen, then the C89 enum fix).
fn generated() -> &'static str {
    static HEADER: OnceLock<String> = OnceLock::new();
    HEADER.get_or_init(|| {
        let root = root();
        let config =
            cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
        let bindings = cbindgen::Builder::new()
            .with_crate(root.join("capi"))
            .with_config(config)
            .generate()
            .expect("cbindgen failed on the C ABI sources");
        let mut out = Vec::new();
        bindings.write(&mut out);
        ffi_tests::c89_enums(&String::from_utf8(out).expect("header is UTF-8"))
    })
}

/// The committed header.
fn committed() -> String {
    std::fs::read_to_string(root().join("include").join("demcontact.h")).expect("read header")
}

#[test]
fn header_is_current() {
    let path = root().join("include").join("demcontact.h");
    if bless() {
        std::fs::write(&path, generated()).expect("write header");
        return;
    }
    assert!(
        committed() == generated(),
        "include/demcontact.h is stale: regenerate it with \
         `DC_BLESS=1 cargo test -p ffi-tests --test header` and commit it"
    );
}

#[test]
fn fortran_module_is_current() {
    let path = root().join("fortran").join("demcontact.f90");
    let module = ffi_tests::fortran::module(generated()).expect("Fortran module from the header");
    if bless() {
        std::fs::create_dir_all(path.parent().unwrap()).expect("create fortran/");
        std::fs::write(&path, module).expect("write Fortran module");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == module,
        "fortran/demcontact.f90 is stale: regenerate it with \
         `DC_BLESS=1 cargo test -p ffi-tests --test header` and commit it"
    );
}

/// `cc -dM -E` of a translation unit: the macros defined at its end.
fn macros(source: &str) -> BTreeSet<String> {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let file = dir.join(format!("macros_{}.c", source.len()));
    std::fs::write(&file, source).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .args(["-std=c89", "-dM", "-E", "-I"])
        .arg(root().join("include"))
        .arg(&file)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(
        out.status.success(),
        "{cc} -dM -E failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.strip_prefix("#define "))
        .map(|l| l.split([' ', '(']).next().unwrap().to_string())
        .collect()
}

#[test]
fn header_macros_are_prefixed() {
    // The macros the header adds to those of the two system headers it
    // includes.
    let base = macros("#include <stddef.h>\n#include <stdint.h>\n");
    let with = macros("#include \"demcontact.h\"\n");
    let added: Vec<&String> = with.difference(&base).collect();
    assert!(
        added.iter().any(|m| *m == "DC_VERSION_MAJOR"),
        "the macro listing misses DC_VERSION_MAJOR: {added:?}"
    );
    let bad: Vec<&&String> = added.iter().filter(|m| !m.starts_with("DC_")).collect();
    assert!(bad.is_empty(), "macros without the DC_ prefix: {bad:?}");
}

#[test]
fn header_file_scope_names_are_prefixed() {
    let names = ffi_tests::file_scope_names(&committed());
    // The scan must see each kind of name, or it proves nothing.
    for known in ["dc_model", "dc_status", "DC_STATUS_OK", "dc_version"] {
        assert!(names.contains(known), "the scan misses {known}");
    }
    let bad: Vec<&String> = names
        .iter()
        .filter(|n| !(n.starts_with("dc_") || n.starts_with("DC_")))
        .collect();
    assert!(
        bad.is_empty(),
        "types, tags, enumerators or functions without the dc_/DC_ prefix: {bad:?}"
    );
}

#[test]
fn header_comments_have_no_rust_doc_syntax() {
    let header = committed();
    let found = ffi_tests::rust_doc_syntax(&header);
    assert!(
        found.is_empty(),
        "Rust documentation syntax in header comments (fix the doc comment \
         of the exported item):\n{}",
        found.join("\n")
    );
}

#[test]
fn rust_doc_syntax_is_detected() {
    // The detector of the previous test, on the forms it must catch and on
    // C text it must leave alone.
    for bad in [
        "/** See [`Error`]. */",
        "/** See [`crate::tangential::Foo`]. */",
        "/** See [the paper](https://example.org). */",
        "/** See [Packing]. */",
        "/** See `crate::contact`. */",
        "/** See `super::mod`. */",
    ] {
        assert_eq!(ffi_tests::rust_doc_syntax(bad).len(), 1, "missed: {bad}");
    }
    for good in [
        "/** `histories[k]` and `out[k]`, in [0, 1), `dc_face::kind`. */",
        "uint64_t opaque[DC_MODEL_WORDS];",
    ] {
        assert!(
            ffi_tests::rust_doc_syntax(good).is_empty(),
            "false alarm: {good}"
        );
    }
}

#[test]
fn c89_enum_fix_drops_only_the_last_comma() {
    let before = "typedef enum dc_e {\n  /**\n   * One, two,\n   */\n  DC_E_A = 0,\n  DC_E_B = 1,\n} dc_e;\n";
    let after =
        "typedef enum dc_e {\n  /**\n   * One, two,\n   */\n  DC_E_A = 0,\n  DC_E_B = 1\n} dc_e;\n";
    assert_eq!(ffi_tests::c89_enums(before), after);
}
