//! Compiles the hand-written C floors (`c/floor.c`) with `-O3` for the
//! baseline target of the build (no `-march=native`: the same instruction
//! set as the Rust code) into a static library linked into this crate.

fn main() {
    println!("cargo:rerun-if-changed=c");
    cc::Build::new()
        .file("c/floor.c")
        .include("c")
        .flag("-std=c99")
        .opt_level(3)
        // C's sqrt sets errno on a negative argument; Rust's does not. Without
        // this flag every sqrt carries a compare and a cold call.
        .flag_if_supported("-fno-math-errno")
        .warnings(true)
        .extra_warnings(true)
        .compile("demcontact_floor");
}
