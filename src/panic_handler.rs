//! The panic handler of the C libraries built without `std` (feature
//! `panic-handler`, enabled by the package `demcontact-capi`).
//!
//! It is compiled only when the crate links neither `std` (which has its own
//! handler) nor unwinding (`panic = "abort"`, the release profile of the
//! workspace), so it can never clash with another handler in the same
//! program. The exported entry points are written not to panic (checked on
//! the machine code by `ffi-tests/tests/no_panic.rs`); if one did, the
//! process ends through the C library's `abort()` (ISO C99, 7.20.4.1), as a
//! panic reaching an `extern "C"` boundary does with `std`.

#[link(name = "c")]
extern "C" {
    // `abort()` of the C library, which the host links anyway (the link
    // attribute records it as the one native dependency of the libraries).
    fn abort() -> !;
}

/// Ends the process on any panic, without a message (no formatting code is
/// linked).
#[panic_handler]
fn panic(_info: &core::panic::PanicInfo<'_>) -> ! {
    // SAFETY: `abort` is the C library's `void abort(void)` (ISO C99
    // 7.20.4.1), declared above with its C signature: no argument, so no
    // pointer or value to be valid, and it does not return (`-> !`), so no
    // Rust state is observed after it. Callable in any state of the process,
    // including from the handler of a panic.
    unsafe { abort() }
}

// The personality routine that the unwind tables of the precompiled `core`
// (built for unwinding) refer to; without a definition, linking a program
// against the libraries fails with an undefined `rust_eh_personality`. It is
// never called: with `panic = "abort"` no Rust frame unwinds, and no entry
// point calls code that could throw. Defined weak and hidden (ELF), so that
// it is not exported from `libdemcontact.so` and gives way, without a
// duplicate-symbol error, to the real routine of a Rust `std` linked into the
// same program.
#[cfg(not(any(target_vendor = "apple", target_os = "windows")))]
core::arch::global_asm!(
    ".weak rust_eh_personality",
    ".hidden rust_eh_personality",
    ".set rust_eh_personality, {stub}",
    stub = sym personality_stub,
);

/// The body behind `rust_eh_personality`: aborts if ever reached.
#[cfg(not(any(target_vendor = "apple", target_os = "windows")))]
extern "C" fn personality_stub() -> ! {
    // SAFETY: the same `abort` of the C library as in `panic` above: no
    // argument and no return, hence nothing for the caller (an unwinder
    // that never runs with `panic = "abort"`) to keep valid.
    unsafe { abort() }
}
