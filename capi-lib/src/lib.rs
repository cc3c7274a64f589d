//! The C artifacts of the `demcontact` kernel: `libdemcontact.a` and
//! `libdemcontact.so`, with the entry points declared in
//! `include/demcontact.h`.
//!
//! Built as shipped (`cargo build --release -p demcontact-capi`, which the
//! CMake build runs; `panic = "abort"` in the release profile), the
//! libraries link neither `std` nor an unwinder: the kernel is `no_std`, and
//! its feature `panic-handler` supplies the panic handler (C `abort()`).
//! In an unwinding build (the debug profile, used by the C tests) this crate
//! links `std` for its handler instead. Either way no panic can unwind into
//! C: every entry point is an `extern "C"` function, and a panic reaching
//! such a boundary aborts the process. The evaluation paths are written so
//! that they do not panic (`ffi-tests/tests/no_panic.rs`).
//!
//! When the kernel is built with `std` in the same build (features are
//! unified across a workspace build such as `cargo build --workspace`),
//! std's handler is used and the kernel's is not compiled, so the two never
//! clash.
#![no_std]

#[cfg(panic = "unwind")]
extern crate std;

pub use demcontact_ffi::*;
