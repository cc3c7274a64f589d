//! The committed header `include/demcontact.h` is what cbindgen generates
//! from the kernel's sources and `cbindgen.toml`.
//!
//! To regenerate it after changing the C ABI:
//! `DC_BLESS=1 cargo test -p ffi-tests --test header`.

use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

#[test]
fn header_is_current() {
    let root = root();
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_crate(&root)
        .with_config(config)
        .generate()
        .expect("cbindgen failed on the kernel sources");
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let generated = String::from_utf8(generated).expect("header is UTF-8");
    let path = root.join("include").join("demcontact.h");
    if std::env::var_os("DC_BLESS").is_some() {
        std::fs::write(&path, &generated).expect("write header");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "include/demcontact.h is stale: regenerate it with \
         `DC_BLESS=1 cargo test -p ffi-tests --test header` and commit it"
    );
}
