//! [`CPrecision`]: the one trait through which Rust code reaches both
//! precisions of the C ABI.
//!
//! Every entry point of `include/demcontact.h` has one generic body, generic
//! over `T: CPrecision`; its two exports (`dc_NAME` for `f64`,
//! `dc_NAME_f32` for `f32`) and the trait's method `T::dc_NAME` that calls
//! the export of `T`'s precision are generated into `super::exports` (see
//! `capi-gen/src/lib.rs`). The associated types below are the C types
//! that differ between the precisions; the generator reads them from the two
//! implementations.

use super::model::{ModelF32, ModelF64};
use crate::Real;

/// A precision of the C ABI (`f64` or `f32`): its C types, and one method
/// per entry point calling that precision's export (`<f32 as
/// CPrecision>::dc_model_range` is `dc_model_range_f32`).
pub trait CPrecision: Real {
    /// The storage of a prepared contact model (`dc_model`, `dc_model_f32`).
    type Model: Copy;
    /// Marks a prepared model of this precision (its first word).
    const MODEL_MAGIC: u32;
    super::exports::entry_points!(declare);
}

impl CPrecision for f64 {
    type Model = ModelF64;
    const MODEL_MAGIC: u32 = 0x6463_6d64;
    super::exports::entry_points!(f64);
}

impl CPrecision for f32 {
    type Model = ModelF32;
    const MODEL_MAGIC: u32 = 0x6463_6d66;
    super::exports::entry_points!(f32);
}
