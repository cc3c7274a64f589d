//! # demcontact
//!
//! A contact-law kernel for discrete element method (DEM) codes. The host
//! code keeps particles, neighbour lists and time integration; it calls this
//! kernel for the force and torque of each contact.
//!
//! ## Overview
//!
//! - [`real`]: the [`Real`] trait, implemented for `f32` and `f64`; the only
//!   source of math functions (`libm`).
//! - [`vector`]: [`Vec3`], a `#[repr(C)]` 3-vector.
//! - [`geometry`]: pair and wall kinematics (overlap, normal, approach rate,
//!   tangential velocity, relative rotation, effective radius and mass).
//! - [`material`]: elastic constants and the effective moduli `E*`, `G*`.
//! - [`normal`], [`tangential`], [`rolling`], [`adhesion`]: the pair laws;
//!   they use the modules above and the law traits of [`contact`] only.
//! - [`contact`]: composition of laws into a model, per-contact history.
//! - [`truncated_sphere`]: the extended truncated-sphere model with Voronoi
//!   extension for confined compression at high relative density (Persson2015):
//!   prepared particle parameters, per-particle state and pass, pair step.
//! - [`voronoi`]: one particle's Voronoi or radical (power) cell by plane
//!   clipping, with walls, and the linearised volume update.
//! - [`calibration`]: time-step estimates, restitution maps for every normal
//!   law and their inverses (with the laws' own impact figures, such as
//!   [`normal::hertz::Hertz::restitution`]), Voigt micro-macro relations,
//!   Heckel and Kawakita fits. It builds on the laws; no law imports it.
//!
//! The C ABI declared in `include/demcontact.h` is not part of this crate:
//! it is the crate `demcontact-ffi` (`capi/`), built into the C libraries by
//! `demcontact-capi` (`capi-lib/`). A Rust program that depends on this
//! crate links no `dc_*` symbol. Layers: `docs/ARCHITECTURE.md`.
//!
//! ## Crate features
//!
//! - `std` (default): implements `std::error::Error` (the same trait as
//!   `core::error::Error`) for [`Error`]. Nothing else: with or without it
//!   the crate links neither `std` nor `alloc`, so the inherent float
//!   methods of `std` (`f64::sqrt`, ...) never shadow the [`Real`] methods
//!   and every result is the same bit for bit in both builds
//!   (`tests/math_source.rs`).
//! - `panic-handler`: a `#[panic_handler]` that calls the C library's
//!   `abort()`, compiled only without `std` and with `panic = "abort"`, so
//!   that the C libraries link neither `std` nor an unwinder. Enabled by
//!   `demcontact-capi`; a `no_std` Rust host brings its own handler instead.
//!
//! ## Units
//!
//! SI throughout: m, kg, s, N, Pa, rad. Every function documents the units
//! and domain of its arguments.
//!
//! ## Domain and accuracy
//!
//! `docs/DOMAIN.md` gives, for every function and C entry point, the input
//! ranges over which results are accurate (radii 1e-6 to 1 m, stiffness
//! 1e2 to 1e12 N/m, overlaps 1e-15 to 0.5 R, speeds 0 to 1e3 m/s, Young's
//! moduli 1e5 to 1e12 Pa, in f64 and f32), what happens outside them, and
//! the accuracy promised, each a property-tested statement.
//!
#![no_std]
#![deny(missing_docs)]
// Every `unsafe` block with a `// SAFETY:` comment, and no implicit unsafe
// block in an `unsafe fn` (the workspace's `[workspace.lints]`, set here for
// the library only: see the root Cargo.toml).
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

// Unit tests only (they use `std::vec!`). Not for the `std` feature: with
// `std` loaded, a math method called on a concrete `f64` would resolve to
// `std`'s inherent one instead of `Real`'s.
#[cfg(test)]
extern crate std;

pub mod adhesion;
pub mod calibration;
pub mod contact;
pub mod error;
pub mod geometry;
pub mod material;
pub mod normal;
/// cbindgen:ignore
#[cfg(all(feature = "panic-handler", not(feature = "std"), panic = "abort"))]
mod panic_handler;
pub mod real;
pub mod rolling;
pub mod tangential;
pub mod truncated_sphere;
pub mod twisting;
pub mod vector;
pub mod voronoi;

// The README's Rust example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub use error::Error;
pub use real::Real;
pub use vector::Vec3;
