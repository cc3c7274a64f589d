//! The committed exports of the C ABI (`capi/src/exports/`: every
//! `extern "C"` entry point in both precisions and the methods of
//! `CPrecision`) are what `capi_gen` generates from the generic bodies.
//! Regenerate after changing a body or its docs:
//! `DC_BLESS=1 cargo test -p capi-gen` (then the header:
//! `DC_BLESS=1 cargo test -p ffi-tests --test header`).

use capi_gen::{generate_formatted, Layout};
use std::path::PathBuf;

#[test]
fn exports_are_current() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let layout = Layout::of_workspace(&root);
    let generated = generate_formatted(&layout).unwrap_or_else(|e| panic!("{e}"));
    let dir = layout.exports_dir();
    let bless = std::env::var_os("DC_BLESS").is_some();
    if bless {
        std::fs::create_dir_all(&dir).expect("create the exports directory");
    }
    // No file in the directory that the generator does not write.
    for f in std::fs::read_dir(&dir).expect("read the exports directory") {
        let f = f.expect("directory entry").path();
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        if !generated.iter().any(|(n, _)| *n == name) {
            assert!(bless, "{} is not generated: remove it", f.display());
            std::fs::remove_file(&f).expect("remove a stale file");
        }
    }
    for (name, text) in &generated {
        let path = dir.join(name);
        if bless {
            std::fs::write(&path, text).expect("write an exports file");
            continue;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == *text,
            "{} is stale: regenerate it with `DC_BLESS=1 cargo test -p capi-gen` and commit it",
            path.display()
        );
    }
}
