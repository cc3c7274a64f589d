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
use super::truncated_sphere::{
    dc_ts_derived, dc_ts_derived_f32, dc_ts_output, dc_ts_output_f32, dc_ts_params,
    dc_ts_params_f32, dc_ts_spec, dc_ts_spec_f32, dc_ts_state, dc_ts_state_f32,
};
use super::voronoi::{
    dc_voronoi_cell, dc_voronoi_cell_f32, dc_voronoi_face, dc_voronoi_face_entry,
    dc_voronoi_face_entry_f32, dc_voronoi_face_f32, CellData, FaceData,
};
use demcontact::truncated_sphere::{Material, Params, ParticleOutput};
use demcontact::Real;

/// A precision of the C ABI (`f64` or `f32`): its C types, and one method
/// per entry point calling that precision's export (`<f32 as
/// CPrecision>::dc_model_range` is `dc_model_range_f32`).
pub trait CPrecision: Real {
    /// The storage of a prepared contact model (`dc_model`, `dc_model_f32`).
    type Model: Copy;
    /// Marks a prepared model of this precision (its first word).
    const MODEL_MAGIC: u32;
    /// Truncated-sphere spec (`dc_ts_spec`, `dc_ts_spec_f32`).
    type TsSpec: Copy;
    /// Prepared truncated-sphere parameters (`dc_ts_params`, ...).
    type TsParams: Copy;
    /// Truncated-sphere particle state (`dc_ts_state`, ...).
    type TsState: Copy;
    /// Derived truncated-sphere values (`dc_ts_derived`, ...).
    type TsDerived;
    /// Output of a particle pass (`dc_ts_output`, ...).
    type TsOutput;
    /// Marks prepared truncated-sphere parameters of this precision.
    const TS_MAGIC: u32;
    /// Marks a truncated-sphere state of this precision.
    const TS_STATE_MAGIC: u32;
    /// A Voronoi cell (`dc_voronoi_cell`, `dc_voronoi_cell_f32`).
    type VoronoiCell: Copy;
    /// A Voronoi face (`dc_voronoi_face`, ...).
    type VoronoiFace: Copy;
    /// A face of the list form (`dc_voronoi_face_entry`, ...).
    type VoronoiFaceEntry: Copy;

    /// The C spec (`dc_ts_spec`, `dc_ts_spec_f32`) of a material and the
    /// options `voronoi` (`DC_TS_VORONOI_*`) and `single_contact`
    /// (`DC_TS_SINGLE_CONTACT_*`): the fields copied, nothing checked
    /// (`dc_ts_prepare` checks them). For Rust code that drives both
    /// precisions of the C ABI (tests, fuzz targets, benches).
    fn ts_spec(m: &Material<Self>, voronoi: u32, single_contact: u32) -> Self::TsSpec;
    /// The kernel's material, `voronoi` and `single_contact` of a spec.
    #[doc(hidden)]
    fn ts_material(s: &Self::TsSpec) -> (Material<Self>, u32, u32);
    /// The derived values of prepared parameters.
    #[doc(hidden)]
    fn ts_derived(p: &Params<Self>) -> Self::TsDerived;
    /// The C form of a particle pass's output.
    #[doc(hidden)]
    fn ts_output(o: &ParticleOutput<Self>) -> Self::TsOutput;
    /// The C cell of the generic data.
    #[doc(hidden)]
    fn voronoi_cell(c: CellData<Self>) -> Self::VoronoiCell;
    /// A face entry of the list form.
    #[doc(hidden)]
    fn voronoi_entry(kind: u32, index: u32, face: Self::VoronoiFace) -> Self::VoronoiFaceEntry;
    /// The C face of the generic data.
    #[doc(hidden)]
    fn voronoi_face(f: FaceData<Self>) -> Self::VoronoiFace;
    /// The generic data of a C cell.
    #[doc(hidden)]
    fn voronoi_read_cell(c: &Self::VoronoiCell) -> CellData<Self>;
    /// The generic data of a C face.
    #[doc(hidden)]
    fn voronoi_read_face(f: &Self::VoronoiFace) -> FaceData<Self>;

    super::exports::entry_points!(declare);
}

impl CPrecision for f64 {
    type Model = ModelF64;
    const MODEL_MAGIC: u32 = 0x6463_6d64;
    type TsSpec = dc_ts_spec;
    type TsParams = dc_ts_params;
    type TsState = dc_ts_state;
    type TsDerived = dc_ts_derived;
    type TsOutput = dc_ts_output;
    const TS_MAGIC: u32 = 0x6463_7464;
    const TS_STATE_MAGIC: u32 = 0x6463_7364;
    type VoronoiCell = dc_voronoi_cell;
    type VoronoiFace = dc_voronoi_face;
    type VoronoiFaceEntry = dc_voronoi_face_entry;
    super::truncated_sphere::ts_conversions!(f64, dc_ts_spec, dc_ts_derived, dc_ts_output);
    super::voronoi::voronoi_conversions!(
        f64,
        dc_voronoi_cell,
        dc_voronoi_face,
        dc_voronoi_face_entry
    );
    super::exports::entry_points!(f64);
}

impl CPrecision for f32 {
    type Model = ModelF32;
    const MODEL_MAGIC: u32 = 0x6463_6d66;
    type TsSpec = dc_ts_spec_f32;
    type TsParams = dc_ts_params_f32;
    type TsState = dc_ts_state_f32;
    type TsDerived = dc_ts_derived_f32;
    type TsOutput = dc_ts_output_f32;
    const TS_MAGIC: u32 = 0x6463_7466;
    const TS_STATE_MAGIC: u32 = 0x6463_7366;
    type VoronoiCell = dc_voronoi_cell_f32;
    type VoronoiFace = dc_voronoi_face_f32;
    type VoronoiFaceEntry = dc_voronoi_face_entry_f32;
    super::truncated_sphere::ts_conversions!(
        f32,
        dc_ts_spec_f32,
        dc_ts_derived_f32,
        dc_ts_output_f32
    );
    super::voronoi::voronoi_conversions!(
        f32,
        dc_voronoi_cell_f32,
        dc_voronoi_face_f32,
        dc_voronoi_face_entry_f32
    );
    super::exports::entry_points!(f32);
}
