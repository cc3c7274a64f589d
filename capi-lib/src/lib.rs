//! The C artifacts of the `demcontact` kernel: `libdemcontact.a` and
//! `libdemcontact.so`, with the entry points declared in
//! `include/demcontact.h`.
//!
//! This crate links `std`, which provides the panic handler that a static or
//! shared library needs; the kernel itself stays `#![no_std]`. No panic can
//! unwind into C: every entry point is an `extern "C"` function, and since
//! Rust 1.81 a panic reaching such a boundary aborts the process instead of
//! unwinding. The evaluation paths are written so that they do not panic.

pub use demcontact::capi::*;
