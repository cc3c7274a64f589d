//! C ABI: the extended truncated-sphere model (`dc_ts_*`, Persson2015).
//!
//! A C host fills a `dc_ts_spec` per particle type and calls
//! `dc_ts_prepare` once; keeps one `dc_ts_state` per particle (set with
//! `dc_ts_state_reset`); per step calls `dc_ts_particle_pass` for every
//! particle, then `dc_ts_pair_force` for every particle pair (wall
//! contacts need no pair step). The physics, options and edge behaviour are
//! in `docs/TRUNCATED_SPHERE.md` and the Rust docs of
//! `demcontact::truncated_sphere`.
//!
//! `dc_ts_params` and `dc_ts_state` are opaque fixed-size values owned by
//! the host (no allocation): copy them freely. Their contents are plain
//! numbers, so any bytes are safe to pass; the entry points check a tag
//! (kind and precision), the layout version and a seal over the contents
//! (`docs/C_API.md`, "Prepared values") and return
//! `DC_STATUS_ERR_NOT_PREPARED` for a value their prepare or reset function
//! did not make, or that changed since.
//!
//! The structs are written out for each precision (cbindgen does not
//! expand macros), with their C names, and converted to the kernel's
//! generic types here.
#![allow(non_camel_case_types)]

use super::{
    non_null, output, read, seal_words, words_of, write, CPrecision, Status, LAYOUT_VERSION,
};
use crate::Error;
use demcontact::error::{non_negative, positive};
use demcontact::real::Real;
use demcontact::truncated_sphere::{
    contact_distances, pair_force, particle_pass, CombineRule, ContactPlane, Contacts, Options,
    Params, ParticleOutput, ParticleState, SingleContactRadius, VoronoiExtension, CAPACITY,
};

/// The exports of this family (generated from the bodies below).
pub use super::exports::truncated_sphere::*;

/// Most contacts per particle in one `dc_ts_particle_pass` (and in the
/// `X_c` record); more gives `DC_STATUS_ERR_CAPACITY`.
pub const DC_TS_CAPACITY: usize = 32;
const _: () = assert!(DC_TS_CAPACITY == CAPACITY);
/// Published value of `dc_ts_spec.alpha`.
pub const DC_TS_SEED_ALPHA: f64 = 5.0;
/// Published value of `dc_ts_spec.beta`.
pub const DC_TS_SEED_BETA: f64 = 3.0;
/// `dc_ts_spec.voronoi`: Eq. 2 pressure from the cell volume and the
/// face-area cap (default).
pub const DC_TS_VORONOI_ON: u32 = 0;
/// `dc_ts_spec.voronoi`: `P = H`, no face cap, cell volume ignored.
pub const DC_TS_VORONOI_OFF: u32 = 1;
/// `dc_ts_spec.single_contact`: `R = R_p0` for one contact (Persson2015, default).
pub const DC_TS_SINGLE_CONTACT_INITIAL: u32 = 0;
/// `dc_ts_spec.single_contact`: Eq. 7 with `n_c = 1` (continuous onset of
/// the second contact).
pub const DC_TS_SINGLE_CONTACT_CUBIC: u32 = 1;
/// `dc_ts_pair_force` rule: mean of the two estimates (default).
pub const DC_TS_COMBINE_MEAN: u32 = 0;
/// `dc_ts_pair_force` rule: the smaller estimate.
pub const DC_TS_COMBINE_MIN: u32 = 1;
/// `dc_ts_pair_force` rule: the larger estimate.
pub const DC_TS_COMBINE_MAX: u32 = 2;
/// `dc_ts_contact_distances` plane: radical (power) plane (default).
pub const DC_TS_PLANE_RADICAL: u32 = 0;
/// `dc_ts_contact_distances` plane: mid-plane `d / 2`.
pub const DC_TS_PLANE_BISECTOR: u32 = 1;
/// `dc_ts_contact_distances` plane: divides `d` in the ratio of the radii.
pub const DC_TS_PLANE_RADIUS_RATIO: u32 = 2;
/// `dc_ts_output.regime`: before `X_c`, radius from Eq. 7.
pub const DC_TS_REGIME_TRUNCATED_SPHERE: u32 = 0;
/// `dc_ts_output.regime`: past `X_c`, radius extrapolated (Eq. 13).
pub const DC_TS_REGIME_EXTRAPOLATED: u32 = 1;
/// `dc_ts_output.branch`: `V >= V1`, `P = H`.
pub const DC_TS_BRANCH_HARDNESS: u32 = 0;
/// `dc_ts_output.branch`: `V2 < V < V1`, interpolated pressure.
pub const DC_TS_BRANCH_INTERPOLATED: u32 = 1;
/// `dc_ts_output.branch`: `V <= V2`, `P = kappa (1 - V / V_s)`.
pub const DC_TS_BRANCH_BULK: u32 = 2;

/// Size of `dc_ts_params` in 8-byte words (256 bytes).
pub const DC_TS_PARAMS_WORDS: usize = 32;
/// Size of `dc_ts_state` and `dc_ts_state_f32` in 8-byte words (576 bytes).
pub const DC_TS_STATE_WORDS: usize = 72;

/// Inputs of one particle type (SI). Domain: `radius > 0` (and such that
/// `V_s` and the force scale `4 pi kappa radius^2` are representable: in
/// f64 about 2e-103 to 4e102 m, in f32 1.5e-13 to 4.5e12 m),
/// `0 <= porosity < 1`, `hardness > 0`, `bulk_modulus > 0`,
/// `1 <= alpha <= 64` (Persson2015: 5), `beta > 1` (Persson2015: 3),
/// `beta * hardness < bulk_modulus`; `voronoi` a `DC_TS_VORONOI_*`,
/// `single_contact` a `DC_TS_SINGLE_CONTACT_*` constant.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_spec {
    /// Initial radius R_p0 (m).
    pub radius: f64,
    /// Initial porosity phi_0 (-).
    pub porosity: f64,
    /// Effective hardness H (Pa).
    pub hardness: f64,
    /// Bulk modulus kappa of the dense material (Pa).
    pub bulk_modulus: f64,
    /// Pressure-interpolation exponent alpha (-).
    pub alpha: f64,
    /// Pressure-to-hardness ratio beta at V2 (-).
    pub beta: f64,
    /// A `DC_TS_VORONOI_*` constant.
    pub voronoi: u32,
    /// A `DC_TS_SINGLE_CONTACT_*` constant.
    pub single_contact: u32,
}

/// Single-precision twin of `dc_ts_spec`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_spec_f32 {
    /// Initial radius R_p0 (m).
    pub radius: f32,
    /// Initial porosity phi_0 (-).
    pub porosity: f32,
    /// Effective hardness H (Pa).
    pub hardness: f32,
    /// Bulk modulus kappa of the dense material (Pa).
    pub bulk_modulus: f32,
    /// Pressure-interpolation exponent alpha (-).
    pub alpha: f32,
    /// Pressure-to-hardness ratio beta at V2 (-).
    pub beta: f32,
    /// A `DC_TS_VORONOI_*` constant.
    pub voronoi: u32,
    /// A `DC_TS_SINGLE_CONTACT_*` constant.
    pub single_contact: u32,
}

/// Prepared double-precision parameters, filled by `dc_ts_prepare`.
/// Private contents: do not write them. Checked on every use (tag,
/// precision, layout version, seal over every parameter; any other bytes
/// give `DC_STATUS_ERR_NOT_PREPARED`).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct dc_ts_params {
    /// Private storage.
    pub opaque: [u64; DC_TS_PARAMS_WORDS],
}

/// Prepared single-precision parameters, filled by `dc_ts_prepare_f32`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct dc_ts_params_f32 {
    /// Private storage.
    pub opaque: [u64; DC_TS_PARAMS_WORDS],
}

/// Per-particle state (double precision), set by `dc_ts_state_reset` and
/// updated by `dc_ts_particle_pass`: regime, last radius, and from `X_c`
/// on the record of the contacts present then (the host's ids). Private
/// contents: do not write them. Checked on every pass (tag, precision, a
/// seal over every word with the layout version, consistency); a state
/// never reset, of the other precision or changed since the last pass
/// gives `DC_STATUS_ERR_NOT_PREPARED`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct dc_ts_state {
    /// Private storage.
    pub opaque: [u64; DC_TS_STATE_WORDS],
}

/// Per-particle state (single precision), as `dc_ts_state`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct dc_ts_state_f32 {
    /// Private storage.
    pub opaque: [u64; DC_TS_STATE_WORDS],
}

/// Every derived value of a prepared parameter set (Persson2015).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_derived {
    /// Solid volume V_s = (1 - phi_0) (4/3) pi R_p0^3 (m^3).
    pub solid_volume: f64,
    /// V1 (m^3), Eq. 4.
    pub v1: f64,
    /// V2 (m^3), Eq. 3.
    pub v2: f64,
    /// K of Eq. 5 (Pa m^(-3 alpha)); always double (too large for float).
    pub k_si: f64,
    /// K in the relative volume V/V_s (Pa); always double.
    pub k_relative: f64,
    /// lambda in use (Eq. 15 with the floor H/kappa) (-).
    pub lambda: f64,
    /// Eq. 15 before the floor (-).
    pub lambda_eq15: f64,
    /// X_c, Eq. 12 (-).
    pub x_c: f64,
    /// R/Y at X_c, 4 sqrt(2) / (3 + lambda) (-).
    pub t_c: f64,
    /// r_c (m): contact distance of hydrostatic loading at X_c.
    pub r_c: f64,
    /// r_m = (V_s / 8)^(1/3) (m), Eq. 14.
    pub r_m: f64,
    /// xi = (r_c - r_m) / R_p0 (-), Eq. 16.
    pub xi: f64,
}

/// Single-precision twin of `dc_ts_derived` (`k_si`, `k_relative` stay
/// double).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_derived_f32 {
    /// Solid volume V_s (m^3).
    pub solid_volume: f32,
    /// V1 (m^3).
    pub v1: f32,
    /// V2 (m^3).
    pub v2: f32,
    /// Padding, 0.
    pub reserved: f32,
    /// K of Eq. 5 (Pa m^(-3 alpha)), double.
    pub k_si: f64,
    /// K in the relative volume (Pa), double.
    pub k_relative: f64,
    /// lambda in use (-).
    pub lambda: f32,
    /// Eq. 15 before the floor (-).
    pub lambda_eq15: f32,
    /// X_c (-).
    pub x_c: f32,
    /// R/Y at X_c (-).
    pub t_c: f32,
    /// r_c (m).
    pub r_c: f32,
    /// r_m (m).
    pub r_m: f32,
    /// xi (-).
    pub xi: f32,
    /// Padding, 0.
    pub reserved2: f32,
}

/// What `dc_ts_particle_pass` found for the particle.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_output {
    /// Truncated-sphere radius R (m).
    pub radius: f64,
    /// Mean contact pressure P (Pa).
    pub pressure: f64,
    /// X of Eq. 11 for the counted contacts (0 with fewer than 3).
    pub x: f64,
    /// A `DC_TS_REGIME_*` constant (after this pass).
    pub regime: u32,
    /// A `DC_TS_BRANCH_*` constant.
    pub branch: u32,
    /// Contacts counted in A and B (n_c of Eq. 7).
    pub counted: u32,
    /// Contacts with a positive area.
    pub loaded: u32,
    /// Contacts whose area is their face area.
    pub face_capped: u32,
    /// Padding, 0.
    pub reserved: u32,
}

/// Single-precision twin of `dc_ts_output`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct dc_ts_output_f32 {
    /// Truncated-sphere radius R (m).
    pub radius: f32,
    /// Mean contact pressure P (Pa).
    pub pressure: f32,
    /// X of Eq. 11 for the counted contacts.
    pub x: f32,
    /// A `DC_TS_REGIME_*` constant.
    pub regime: u32,
    /// A `DC_TS_BRANCH_*` constant.
    pub branch: u32,
    /// Contacts counted in A and B.
    pub counted: u32,
    /// Contacts with a positive area.
    pub loaded: u32,
    /// Contacts whose area is their face area.
    pub face_capped: u32,
}

/// The prepared parameters inside `dc_ts_params`.
#[repr(C)]
#[derive(Clone, Copy)]
struct Prepared<T> {
    /// `CPrecision::TS_MAGIC`: the family and the precision.
    magic: u32,
    /// `LAYOUT_VERSION`.
    version: u32,
    /// [`params_seal`] of the parameters, as two 32-bit halves (low
    /// first), so that the f32 struct has no padding.
    seal: [u32; 2],
    params: Params<T>,
}

/// The state inside `dc_ts_state`: a tag, the seal of the state's words,
/// and the kernel's state.
#[repr(C)]
#[derive(Clone, Copy)]
struct SealedState<T> {
    /// `CPrecision::TS_STATE_MAGIC`: the family and the precision.
    magic: u32,
    /// The low 32 bits of [`state_seal`].
    seal: u32,
    state: ParticleState<T>,
}

/// The seal of prepared parameters: a hash of the tag, the layout version
/// and every word of the parameters.
fn params_seal<T: CPrecision>(p: &Params<T>) -> [u32; 2] {
    let seed = u64::from(T::TS_MAGIC) | (u64::from(LAYOUT_VERSION) << 32);
    // SAFETY: `words_of` needs a `T` without padding, of integer and float
    // fields only, size a multiple of 4 and alignment at least 4.
    // `Params<T>` is 23 reals and two `u32` codes (alignment 4 or 8), and
    // the `const _` block below pins its size to the sum of those fields
    // (23 * 8 + 2 * 4 or 23 * 4 + 2 * 4 bytes), so it has no padding.
    let h = seal_words(seed, unsafe { words_of(p) });
    [h as u32, (h >> 32) as u32]
}

/// The seal of a per-particle state (its tag, the layout version and
/// every word of the state), truncated to 32 bits.
fn state_seal<T: CPrecision>(s: &ParticleState<T>) -> u32 {
    let seed = u64::from(T::TS_STATE_MAGIC) | (u64::from(LAYOUT_VERSION) << 32);
    // SAFETY: `words_of` needs a `T` without padding, of integer and float
    // fields only, size a multiple of 4 and alignment at least 4.
    // `ParticleState<T>` is `u64` ids, reals and two `u32` counts, and the
    // `const _` block below pins its size to the sum of those fields, so it
    // has no padding.
    seal_words(seed, unsafe { words_of(s) }) as u32
}

/// The conversions between the C structs of one precision (written out
/// for each, as cbindgen does not expand macros) and the kernel's generic
/// types: items of `impl CPrecision for f64` / `f32` (`precision.rs`).
macro_rules! ts_conversions {
    ($t:ty, $spec:ident, $derived:ident, $output:ident) => {
        #[allow(clippy::needless_update)] // the same text for both precisions
        fn ts_spec(
            m: &demcontact::truncated_sphere::Material<$t>,
            voronoi: u32,
            single_contact: u32,
        ) -> $spec {
            $spec {
                radius: m.radius,
                porosity: m.porosity,
                hardness: m.hardness,
                bulk_modulus: m.bulk_modulus,
                alpha: m.alpha,
                beta: m.beta,
                voronoi,
                single_contact,
                ..Default::default()
            }
        }
        fn ts_material(s: &$spec) -> (demcontact::truncated_sphere::Material<$t>, u32, u32) {
            use demcontact::truncated_sphere::Material;
            let m = Material {
                radius: s.radius,
                porosity: s.porosity,
                hardness: s.hardness,
                bulk_modulus: s.bulk_modulus,
                alpha: s.alpha,
                beta: s.beta,
            };
            (m, s.voronoi, s.single_contact)
        }
        #[allow(clippy::needless_update)] // the f32 twins have padding fields
        fn ts_derived(p: &demcontact::truncated_sphere::Params<$t>) -> $derived {
            $derived {
                solid_volume: p.solid_volume(),
                v1: p.v1(),
                v2: p.v2(),
                k_si: p.k_si(),
                k_relative: p.k_relative(),
                lambda: p.lambda(),
                lambda_eq15: p.lambda_eq15(),
                x_c: p.x_c(),
                t_c: p.t_c(),
                r_c: p.r_c(),
                r_m: p.r_m(),
                xi: p.xi(),
                ..Default::default()
            }
        }
        #[allow(clippy::needless_update)] // the f32 twins have padding fields
        fn ts_output(o: &demcontact::truncated_sphere::ParticleOutput<$t>) -> $output {
            $output {
                radius: o.radius,
                pressure: o.pressure,
                x: o.x,
                regime: o.regime as u32,
                branch: o.branch as u32,
                counted: o.counted,
                loaded: o.loaded,
                face_capped: o.face_capped,
                ..Default::default()
            }
        }
    };
}
pub(crate) use ts_conversions;

const _: () = {
    use core::mem::{align_of, size_of};
    assert!(size_of::<Prepared<f64>>() <= size_of::<dc_ts_params>());
    assert!(size_of::<Prepared<f32>>() <= size_of::<dc_ts_params_f32>());
    assert!(align_of::<Prepared<f64>>() <= align_of::<dc_ts_params>());
    assert!(align_of::<Prepared<f32>>() <= align_of::<dc_ts_params_f32>());
    assert!(size_of::<SealedState<f64>>() <= size_of::<dc_ts_state>());
    assert!(size_of::<SealedState<f32>>() <= size_of::<dc_ts_state_f32>());
    assert!(align_of::<SealedState<f64>>() <= align_of::<dc_ts_state>());
    assert!(align_of::<SealedState<f32>>() <= align_of::<dc_ts_state_f32>());
    // The seals read `Params` and `ParticleState` as 32-bit words: neither
    // may have padding (23 reals and two codes; 32 ids, 32 distances, 6
    // reals and two counts). A field added there must be added here.
    assert!(size_of::<Params<f64>>() == 23 * 8 + 2 * 4);
    assert!(size_of::<Params<f32>>() == 23 * 4 + 2 * 4);
    assert!(size_of::<ParticleState<f64>>() == CAPACITY * (8 + 8) + 6 * 8 + 2 * 4);
    assert!(size_of::<ParticleState<f32>>() == CAPACITY * (8 + 4) + 6 * 4 + 2 * 4);
    // Nor the stored wrappers (every byte written is a field).
    assert!(size_of::<Prepared<f64>>() == 16 + size_of::<Params<f64>>());
    assert!(size_of::<Prepared<f32>>() == 16 + size_of::<Params<f32>>());
    assert!(size_of::<SealedState<f64>>() == 8 + size_of::<ParticleState<f64>>());
    assert!(size_of::<SealedState<f32>>() == 8 + size_of::<ParticleState<f32>>());
};

fn options(voronoi: u32, single_contact: u32) -> Result<Options, Error> {
    let voronoi = match voronoi {
        DC_TS_VORONOI_ON => VoronoiExtension::On,
        DC_TS_VORONOI_OFF => VoronoiExtension::Off,
        _ => return Err(Error::UnknownOption),
    };
    let single_contact = match single_contact {
        DC_TS_SINGLE_CONTACT_INITIAL => SingleContactRadius::Initial,
        DC_TS_SINGLE_CONTACT_CUBIC => SingleContactRadius::Cubic,
        _ => return Err(Error::UnknownOption),
    };
    Ok(Options {
        voronoi,
        single_contact,
    })
}

/// Reads prepared parameters from C storage and checks the tag.
///
/// # Safety
/// `p` is NULL or points to a valid, aligned storage value.
unsafe fn prepared<T: CPrecision>(p: *const T::TsParams) -> Result<Params<T>, Error> {
    non_null(p)?;
    // SAFETY: `p` is non-NULL (`non_null` just above) and, by this
    // function's `# Safety` condition (from the `# Safety` sections of
    // `dc_ts_derived_values` and `dc_ts_particle_pass`: non-NULL pointers
    // valid and aligned), points to a readable, aligned `T::TsParams`, an
    // array of 32 `u64` (alignment 8). The `const _` block above checks that
    // `Prepared<T>` fits in it and (for f64) is no more aligned; `Prepared<f32>`
    // holds only 4-byte fields, so its alignment 4 divides 8. Its fields are
    // integers and floats, for which every bit pattern is valid, and
    // `read` copies without moving out of C memory.
    let p = unsafe { p.cast::<Prepared<T>>().read() };
    if p.magic != T::TS_MAGIC
        || p.version != LAYOUT_VERSION
        || !p.params.options_well_formed()
        || p.seal != params_seal(&p.params)
    {
        return Err(Error::NotPrepared);
    }
    Ok(p.params)
}

/// The body of `dc_ts_prepare`.
///
/// # Safety
/// `spec` is NULL or points to a valid, aligned `T::TsSpec`; `out` is NULL
/// or valid and aligned for a write of one `T::TsParams`.
unsafe fn prepare_c<T: CPrecision>(spec: *const T::TsSpec, out: *mut T::TsParams) -> Status {
    let run = || -> Result<Prepared<T>, Error> {
        // SAFETY: `read` needs `spec` NULL or pointing to a valid, aligned
        // `T::TsSpec`: this function's `# Safety` condition, which
        // `ts_prepare` passes on from the `# Safety` section of
        // `dc_ts_prepare`. `read` refuses NULL itself.
        let spec = unsafe { read(spec) }?;
        non_null(out)?;
        let (material, voronoi, single) = T::ts_material(&spec);
        let params = Params::new(material, options(voronoi, single)?)?;
        crate::lift(params.representable())?;
        Ok(Prepared {
            magic: T::TS_MAGIC,
            version: LAYOUT_VERSION,
            seal: params_seal(&params),
            params,
        })
    };
    match run() {
        Ok(p) => {
            // SAFETY: `run` returned `Ok` only after `non_null(out)`, so `out`
            // is non-NULL, and by this function's `# Safety` condition (the
            // `# Safety` section of `dc_ts_prepare`) it is valid and aligned
            // for writes of `size_of::<T::TsParams>()` bytes. `write_bytes`
            // fills exactly those bytes; `Prepared<T>` fits in them and is
            // no more aligned (the `const _` block above for f64; 4-byte
            // fields for f32 against the `u64` words), so the cast write
            // stays inside `*out`. Zeroing first leaves no byte undefined.
            unsafe {
                core::ptr::write_bytes(out.cast::<u8>(), 0, core::mem::size_of::<T::TsParams>());
                out.cast::<Prepared<T>>().write(p);
            }
            Status::Ok
        }
        Err(e) => e.into(),
    }
}

/// The body of `dc_ts_state_reset`.
///
/// # Safety
/// `state` is NULL or valid and aligned for a write of one `T::TsState`.
unsafe fn reset_c<T: CPrecision>(state: *mut T::TsState) -> Status {
    if state.is_null() {
        return Status::ErrNullPointer;
    }
    // SAFETY: `state` is non-NULL (returned early above) and, by this
    // function's `# Safety` condition (the `# Safety` section of
    // `dc_ts_state_reset`), valid and aligned for writes of
    // `size_of::<T::TsState>()` bytes, exactly what `write_bytes` fills.
    // `SealedState<T>` fits in `T::TsState` and is no more aligned (the
    // `const _` block above, both precisions), so the cast write stays
    // inside `*state`.
    unsafe {
        core::ptr::write_bytes(state.cast::<u8>(), 0, core::mem::size_of::<T::TsState>());
        state
            .cast::<SealedState<T>>()
            .write(seal_state(ParticleState::new()));
    }
    Status::Ok
}

/// A state with its tag and seal, to store.
fn seal_state<T: CPrecision>(state: ParticleState<T>) -> SealedState<T> {
    SealedState {
        magic: T::TS_STATE_MAGIC,
        seal: state_seal(&state),
        state,
    }
}

/// Reads a state from C storage: `Err(NotPrepared)` unless it carries this
/// precision's tag, its seal matches, and its contents are consistent.
///
/// # Safety
/// `state` is non-NULL, valid and aligned.
unsafe fn read_state<T: CPrecision>(state: *const T::TsState) -> Result<ParticleState<T>, Error> {
    // SAFETY: `state` is non-NULL, valid and aligned for reads of a
    // `T::TsState` by this function's `# Safety` condition (its one caller,
    // `pass_c`, tests it with `non_null` and passes on the `# Safety`
    // section of `dc_ts_particle_pass`). `SealedState<T>` fits in it and is
    // no more aligned (the `const _` block above), and holds only integers
    // and floats, for which every bit pattern is valid.
    let s = unsafe { state.cast::<SealedState<T>>().read() };
    if s.magic != T::TS_STATE_MAGIC || s.seal != state_seal(&s.state) || !s.state.is_consistent() {
        return Err(Error::NotPrepared);
    }
    Ok(s.state)
}

/// Copies a C buffer of `len` values into `dst` (`len <= dst.len()`):
/// `None` for a NULL buffer of length 0.
///
/// # Safety
/// `src` is NULL or valid for `len` reads.
unsafe fn copy_in<V: Copy>(src: *const V, len: usize, dst: &mut [V]) -> Result<bool, Error> {
    if src.is_null() {
        return if len == 0 {
            Ok(false)
        } else {
            Err(Error::NullPointer)
        };
    }
    for (i, d) in dst.iter_mut().take(len).enumerate() {
        // SAFETY: `src` is non-NULL (returned early above) and, by this
        // function's `# Safety` condition, valid for `len` aligned reads
        // (the callers in `pass_c` pass on the `# Safety` section of
        // `dc_ts_particle_pass`: pointers valid for their stated lengths);
        // `take(len)` keeps `i < len`, so `src.add(i)` stays in the array.
        *d = unsafe { src.add(i).read() };
    }
    Ok(true)
}

/// The body of `dc_ts_particle_pass`.
///
/// # Safety
/// `params`, `state` and `out` are NULL or valid and aligned for one value
/// of their type (`state` also for writes, `out` for writes); each buffer
/// is NULL or valid and aligned for its stated length (`distances`, `ids`,
/// `face_areas` for reads, `forces`, `areas` for writes).
#[allow(clippy::too_many_arguments)]
unsafe fn pass_c<T: CPrecision>(
    params: *const T::TsParams,
    state: *mut T::TsState,
    distances: *const T,
    distances_len: usize,
    ids: *const u64,
    ids_len: usize,
    face_areas: *const T,
    face_areas_len: usize,
    cell_volume: T,
    forces: *mut T,
    forces_len: usize,
    areas: *mut T,
    areas_len: usize,
    out: *mut T::TsOutput,
) -> Status {
    let n = distances_len;
    let mut r = [T::ZERO; CAPACITY];
    let mut id = [0u64; CAPACITY];
    let mut faces = [T::ZERO; CAPACITY];
    let mut f = [T::ZERO; CAPACITY];
    let mut a = [T::ZERO; CAPACITY];
    let mut run = || -> Result<(ParticleState<T>, ParticleOutput<T>, bool), Error> {
        // Every C buffer is read into a local copy, so C buffers that alias
        // each other are harmless.
        // SAFETY: `prepared` needs `params` NULL or pointing to a valid,
        // aligned `T::TsParams`: this function's `# Safety` condition, from
        // the `# Safety` section of `dc_ts_particle_pass`. `prepared` tests
        // NULL itself.
        let p = unsafe { prepared::<T>(params) }?;
        non_null(state)?;
        // SAFETY: `read_state` needs `state` non-NULL, valid and aligned:
        // non-NULL by `non_null` just above, valid and aligned for one
        // `T::TsState` by this function's `# Safety` condition (the
        // `# Safety` section of `dc_ts_particle_pass`).
        let mut s = unsafe { read_state::<T>(state) }?;
        if n > CAPACITY {
            return Err(Error::Capacity);
        }
        if ids_len != n
            || forces_len != n
            || (face_areas_len != 0 && face_areas_len != n)
            || (areas_len != 0 && areas_len != n)
        {
            return Err(Error::Inconsistent);
        }
        if (forces.is_null() && n > 0) || (areas.is_null() && areas_len > 0) {
            return Err(Error::NullPointer);
        }
        // SAFETY: `copy_in` needs `distances` NULL or valid for
        // `distances_len = n` reads, which is this function's `# Safety`
        // condition (from `dc_ts_particle_pass`); `n <= CAPACITY = r.len()`
        // was checked above.
        unsafe { copy_in(distances, n, &mut r) }?;
        // SAFETY: `copy_in` needs `ids` NULL or valid for `n` reads: by this
        // function's `# Safety` condition it is valid for `ids_len` reads,
        // and `ids_len == n` was checked above (`n <= id.len()` too).
        unsafe { copy_in(ids, n, &mut id) }?;
        // Ids identify contacts past X_c: two contacts with one id would
        // be matched to one record entry. At most 32 * 31 / 2 comparisons.
        let listed = &id[..n];
        for (k, a) in listed.iter().enumerate() {
            if listed.iter().skip(k + 1).any(|b| b == a) {
                return Err(Error::Inconsistent);
            }
        }
        // SAFETY: `copy_in` needs `face_areas` NULL or valid for
        // `face_areas_len` reads, which is this function's `# Safety`
        // condition (from `dc_ts_particle_pass`); `face_areas_len` is 0 or
        // `n <= CAPACITY = faces.len()` (checked above).
        let has_faces = unsafe { copy_in(face_areas, face_areas_len, &mut faces) }? && n > 0;
        let contacts = Contacts {
            distances: &r[..n],
            ids: &id[..n],
            face_areas: if has_faces { Some(&faces[..n]) } else { None },
        };
        let want_areas = !areas.is_null() && areas_len == n && n > 0;
        let o = particle_pass(
            &p,
            &mut s,
            contacts,
            cell_volume,
            &mut f[..n],
            if want_areas { Some(&mut a[..n]) } else { None },
        )?;
        Ok((s, o, want_areas))
    };
    match run() {
        Ok((s, o, want_areas)) => {
            // SAFETY: `run` returned `Ok`, so inside it `state` passed
            // `non_null`, `forces` is non-NULL or `n == 0`, `n <= CAPACITY`,
            // `forces_len == n`, and `want_areas` implies `areas` non-NULL
            // with `areas_len == n`. By this function's `# Safety` condition
            // (the `# Safety` section of `dc_ts_particle_pass`) `state` is
            // valid and aligned for writes of a `T::TsState`, in which
            // `SealedState<T>` fits with no stronger alignment (the `const _`
            // block above), and `forces`/`areas` are valid for writes of
            // their lengths, so `add(i)` for `i < n` stays inside them.
            // `out` is written only when non-NULL, and then it is valid and
            // aligned for a `T::TsOutput` by the same condition, as `write`
            // needs.
            unsafe {
                state.cast::<SealedState<T>>().write(seal_state(s));
                // (Zipped: n <= CAPACITY was checked inside `run`, which
                // the optimiser does not carry out here.)
                for (i, (&force, &area)) in f.iter().zip(&a).enumerate().take(n) {
                    forces.add(i).write(force);
                    if want_areas {
                        areas.add(i).write(area);
                    }
                }
                if !out.is_null() {
                    write(out, T::ts_output(&o));
                }
            }
            Status::Ok
        }
        Err(e) => e.into(),
    }
}

fn combine_rule(rule: u32) -> Result<CombineRule, Error> {
    match rule {
        DC_TS_COMBINE_MEAN => Ok(CombineRule::Mean),
        DC_TS_COMBINE_MIN => Ok(CombineRule::Min),
        DC_TS_COMBINE_MAX => Ok(CombineRule::Max),
        _ => Err(Error::UnknownOption),
    }
}

fn plane(plane: u32) -> Result<ContactPlane, Error> {
    match plane {
        DC_TS_PLANE_RADICAL => Ok(ContactPlane::Radical),
        DC_TS_PLANE_BISECTOR => Ok(ContactPlane::Bisector),
        DC_TS_PLANE_RADIUS_RATIO => Ok(ContactPlane::RadiusRatio),
        _ => Err(Error::UnknownOption),
    }
}

fn pair_c<T: Real>(p: T, q: T, rule: u32) -> Result<T, Error> {
    Ok(pair_force(
        non_negative(p)?,
        non_negative(q)?,
        combine_rule(rule)?,
    ))
}

/// The body of `dc_ts_contact_distances`.
///
/// # Safety
/// `r_p` and `r_q` are NULL or valid and aligned for a write of one `T`.
unsafe fn distances_c<T: Real>(
    d: T,
    radius_p: T,
    radius_q: T,
    plane_kind: u32,
    r_p: *mut T,
    r_q: *mut T,
) -> Status {
    let run = || -> Result<(T, T), Error> {
        non_null(r_p)?;
        non_null(r_q)?;
        let d = positive(d)?;
        let rp = positive(radius_p)?;
        let rq = positive(radius_q)?;
        let (a, b) = contact_distances(d, rp, rq, plane(plane_kind)?);
        // Inputs each finite and positive can still overflow the radical
        // plane ((R_p - R_q)(R_p + R_q) / 2d): refuse rather than return inf.
        if a.is_finite() && b.is_finite() {
            Ok((a, b))
        } else {
            Err(Error::OutOfDomain)
        }
    };
    match run() {
        Ok((a, b)) => {
            // SAFETY: `run` returned `Ok` only after `non_null(r_p)` and
            // `non_null(r_q)`, and by this function's `# Safety` condition
            // (the `# Safety` section of `dc_ts_contact_distances`) each is
            // then valid and aligned for a write of one `T`, as `write`
            // needs.
            unsafe {
                write(r_p, a);
                write(r_q, b);
            }
            Status::Ok
        }
        Err(e) => e.into(),
    }
}

/// Validates `spec` and prepares the truncated-sphere parameters of one
/// particle type (every derived value of Persson2015 computed once).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (outside the domain of `dc_ts_spec`, also
/// a radius whose volume or force scale the precision cannot hold),
/// `DC_STATUS_ERR_UNKNOWN_OPTION` (`voronoi`, `single_contact`). `*out` is
/// written only on success.
///
/// # Safety
/// Non-NULL pointers valid and aligned.
// f32 twin: Single-precision twin of `dc_ts_prepare` (constants computed in double,
// f32 twin: then rounded).
#[doc(alias = "dc_ts_prepare")]
pub(crate) unsafe fn ts_prepare<T: CPrecision>(
    spec: *const T::TsSpec,
    out: *mut T::TsParams,
) -> Status {
    // SAFETY: `prepare_c` needs `spec` NULL or a valid, aligned
    // `T::TsSpec` and `out` NULL or valid for a write of a `T::TsParams`:
    // the `# Safety` section above (that of `dc_ts_prepare`, which the C
    // caller promises) makes every non-NULL pointer valid and aligned.
    unsafe { prepare_c::<T>(spec, out) }
}

/// Every derived value of prepared parameters (V_s, V1, V2, K, lambda,
/// X_c, r_c, r_m, xi, ...; see `dc_ts_derived`).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NOT_PREPARED`.
///
/// # Safety
/// Non-NULL pointers valid and aligned.
#[doc(alias = "dc_ts_derived_values")]
pub(crate) unsafe fn ts_derived_values<T: CPrecision>(
    params: *const T::TsParams,
    out: *mut T::TsDerived,
) -> Status {
    // SAFETY: `output` needs `out` NULL or valid for a write of a
    // `T::TsDerived`, `prepared` needs `params` NULL or a valid, aligned
    // `T::TsParams`: both given by the `# Safety` section above (that of
    // `dc_ts_derived_values`: non-NULL pointers valid and aligned). `output`
    // and `prepared` test NULL themselves.
    unsafe { output(out, || Ok(T::ts_derived(&prepared::<T>(params)?))) }
}

/// Sets `*state` to an undeformed particle (no record, `R = R_p0`). Use
/// for every new particle, and to forget a particle's history.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`.
///
/// # Safety
/// `state` NULL or valid and aligned.
#[doc(alias = "dc_ts_state_reset")]
pub(crate) unsafe fn ts_state_reset<T: CPrecision>(state: *mut T::TsState) -> Status {
    // SAFETY: `reset_c` needs `state` NULL or valid and aligned for a write
    // of a `T::TsState`: the `# Safety` section above (that of
    // `dc_ts_state_reset`), which the C caller promises.
    unsafe { reset_c::<T>(state) }
}

/// Pass 1 for one particle: truncated-sphere radius, mean pressure and the
/// force estimate of each of its `n = distances_len` contacts (Persson2015,
/// Eqs. 1-13). `n <= DC_TS_CAPACITY`.
///
/// - `distances[i]`: distance r_i (m) from the centre to contact i's plane
///   (`dc_ts_contact_distances`; for a wall, to the wall plane), finite,
///   `>= 0.01 R_p0`.
/// - `ids[i]` (`ids_len == n`): the host's id of contact i, unique within
///   the particle (a repeated id gives `DC_STATUS_ERR_INCONSISTENT`) and
///   stable between steps.
/// - `face_areas` (m^2, finite, `>= 0`): NULL with length 0 for no face
///   cap, else `face_areas_len == n`. With `DC_TS_VORONOI_OFF` the values
///   are not read (any bits, NaN included); the pointer and length are
///   still checked.
/// - `cell_volume`: Voronoi cell volume V (m^3), finite, `> 0` (not read
///   with `DC_TS_VORONOI_OFF`).
/// - `forces` (`forces_len == n`): the estimate F_i (N, `>= 0`).
/// - `areas`: NULL with length 0, or `areas_len == n`: contact areas (m^2).
/// - `out`: may be NULL; else the particle's radius, pressure, regime, ...
///
/// `*state` is updated. Errors: `DC_STATUS_ERR_NULL_POINTER`,
/// `DC_STATUS_ERR_NOT_PREPARED` (params or state), `DC_STATUS_ERR_CAPACITY`,
/// `DC_STATUS_ERR_INCONSISTENT` (lengths, a repeated id),
/// `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`. On error nothing is written. Buffers may
/// alias each other (inputs are copied first).
///
/// Accurate domain (docs/DOMAIN.md): R_p0 1e-6 to 1 m, H 1e5 to 1e9 Pa,
/// kappa / H 4 to 1e4, distances 0.5 to 1.1 R_p0. There: finite,
/// non-negative forces, H <= P <= kappa, continuous across V1, X_c, the
/// face cap and V2;
/// the `_f32` twin within (1e-4 + 64 eps kappa / P) of the double result
/// plus 64 eps 2 pi R_p0^2 P.
///
/// # Safety
/// Non-NULL pointers valid and aligned for their stated lengths.
#[doc(alias = "dc_ts_particle_pass")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn ts_particle_pass<T: CPrecision>(
    params: *const T::TsParams,
    state: *mut T::TsState,
    distances: *const T,
    distances_len: usize,
    ids: *const u64,
    ids_len: usize,
    face_areas: *const T,
    face_areas_len: usize,
    cell_volume: T,
    forces: *mut T,
    forces_len: usize,
    areas: *mut T,
    areas_len: usize,
    out: *mut T::TsOutput,
) -> Status {
    // SAFETY: `pass_c` needs every pointer NULL or valid and aligned for its
    // type and stated length (`params`, `state`, `out` one value, each buffer
    // its `_len`): the `# Safety` section above (that of
    // `dc_ts_particle_pass`), which the C caller promises.
    unsafe {
        pass_c::<T>(
            params,
            state,
            distances,
            distances_len,
            ids,
            ids_len,
            face_areas,
            face_areas_len,
            cell_volume,
            forces,
            forces_len,
            areas,
            areas_len,
            out,
        )
    }
}

/// Pass 2 for one particle pair: the pair force magnitude (N) from the two
/// estimates (N, finite, `>= 0`) by `rule`, a `DC_TS_COMBINE_*` constant.
/// The force on p is `-F n`, on q `+F n`, with n the unit vector from p to
/// q.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (negative estimate),
/// `DC_STATUS_ERR_UNKNOWN_OPTION`.
///
/// Exactly symmetric in p and q; between the two estimates; finite for
/// finite estimates (the mean of two near DBL_MAX is formed from halves).
///
/// # Safety
/// `out` NULL or valid.
#[doc(alias = "dc_ts_pair_force")]
pub(crate) unsafe fn ts_pair_force<T: CPrecision>(
    estimate_p: T,
    estimate_q: T,
    rule: u32,
    out: *mut T,
) -> Status {
    // SAFETY: `output` needs `out` NULL or valid for a write of one `T`:
    // the `# Safety` section above (that of `dc_ts_pair_force`), which the C
    // caller promises. `output` tests NULL before writing.
    unsafe { output(out, || pair_c(estimate_p, estimate_q, rule)) }
}

/// Distances r_p, r_q (m) from the centres of particles p and q (centre
/// distance `d` > 0, initial radii > 0, all m) to their contact plane,
/// `r_p + r_q = d`; `plane` a `DC_TS_PLANE_*` constant. The radical plane
/// gives `r_p = (d^2 + R_p0^2 - R_q0^2) / (2 d)`, which is negative for a
/// very deep overlap of unequal spheres (then `dc_ts_particle_pass`
/// refuses it).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (also when the inputs are so far apart in
/// magnitude that the distances overflow), `DC_STATUS_ERR_UNKNOWN_OPTION`.
/// Outputs written only on success.
///
/// Accuracy: r_p + r_q = d to 4 eps; swapping p and q swaps the result.
///
/// # Safety
/// Non-NULL pointers valid.
#[doc(alias = "dc_ts_contact_distances")]
pub(crate) unsafe fn ts_contact_distances<T: CPrecision>(
    d: T,
    radius_p: T,
    radius_q: T,
    plane: u32,
    r_p: *mut T,
    r_q: *mut T,
) -> Status {
    // SAFETY: `distances_c` needs `r_p`, `r_q` NULL or valid and aligned
    // for a write of one `T`: the `# Safety` section above (that of
    // `dc_ts_contact_distances`), which the C caller promises.
    unsafe { distances_c(d, radius_p, radius_q, plane, r_p, r_q) }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> dc_ts_spec {
        dc_ts_spec {
            radius: 0.469e-3,
            porosity: 0.105,
            hardness: 97.9e6,
            bulk_modulus: 6.25e9,
            alpha: DC_TS_SEED_ALPHA,
            beta: DC_TS_SEED_BETA,
            voronoi: DC_TS_VORONOI_ON,
            single_contact: DC_TS_SINGLE_CONTACT_INITIAL,
        }
    }

    #[test]
    fn contact_distances_overflow_is_an_error() {
        // Regression (found by fuzzing): finite positive inputs whose
        // radical plane overflows returned OK with r_p = inf.
        let (mut a, mut b) = (7.0, 7.0);
        let (mut a32, mut b32) = (7.0f32, 7.0f32);
        // SAFETY: every pointer passed is a `&mut` to a local `f64`/`f32`,
        // valid and aligned for the one write the `# Safety` section of
        // `dc_ts_contact_distances` asks for.
        unsafe {
            assert_eq!(
                dc_ts_contact_distances(1e-310, 1.0, 0.5, 0, &mut a, &mut b),
                Status::ErrOutOfDomain
            );
            assert_eq!(
                dc_ts_contact_distances(1.0, 1e300, 1e-3, 0, &mut a, &mut b),
                Status::ErrOutOfDomain
            );
            assert_eq!(
                dc_ts_contact_distances_f32(1e-30, 1e5, 1.0, 0, &mut a32, &mut b32),
                Status::ErrOutOfDomain
            );
        }
        assert_eq!((a, b, a32, b32), (7.0, 7.0, 7.0, 7.0));
    }

    #[test]
    fn prepare_pass_and_errors() {
        let mut params = dc_ts_params {
            opaque: [0; DC_TS_PARAMS_WORDS],
        };
        let mut state = dc_ts_state {
            opaque: [7; DC_TS_STATE_WORDS],
        };
        let zero = params;
        // SAFETY: every pointer passed is NULL (with length 0, or where
        // NULL is the case under test) or comes from a reference to a local
        // value or array of the stated length (`r`, `ids`, `f` hold 6
        // elements), valid and aligned, as the `# Safety` sections of the
        // `dc_ts_*` functions called ask.
        unsafe {
            // Not prepared, not reset.
            let mut d = dc_ts_derived::default();
            assert_eq!(dc_ts_derived_values(&zero, &mut d), Status::ErrNotPrepared);
            let bad = dc_ts_spec {
                voronoi: 2,
                ..spec()
            };
            assert_eq!(dc_ts_prepare(&bad, &mut params), Status::ErrUnknownOption);
            let bad = dc_ts_spec {
                porosity: 1.0,
                ..spec()
            };
            assert_eq!(dc_ts_prepare(&bad, &mut params), Status::ErrOutOfDomain);
            assert_eq!(params.opaque, zero.opaque);
            assert_eq!(dc_ts_prepare(&spec(), &mut params), Status::Ok);
            assert_eq!(dc_ts_derived_values(&params, &mut d), Status::Ok);
            assert!((d.x_c - 1.952207).abs() < 1e-6);

            let r = [0.8 * 0.469e-3; 6];
            let ids = [1u64, 2, 3, 4, 5, 6];
            let mut f = [0.0; 6];
            let mut o = dc_ts_output::default();
            let run = |state: &mut dc_ts_state, f: &mut [f64; 6], o: &mut dc_ts_output| {
                dc_ts_particle_pass(
                    &params,
                    state,
                    r.as_ptr(),
                    6,
                    ids.as_ptr(),
                    6,
                    core::ptr::null(),
                    0,
                    1e-9,
                    f.as_mut_ptr(),
                    6,
                    core::ptr::null_mut(),
                    0,
                    o,
                )
            };
            assert_eq!(run(&mut state, &mut f, &mut o), Status::ErrNotPrepared);
            assert_eq!(f, [0.0; 6]);
            assert_eq!(dc_ts_state_reset(&mut state), Status::Ok);
            assert_eq!(run(&mut state, &mut f, &mut o), Status::Ok);
            assert!(f[0] > 0.0 && o.counted == 6);
            assert_eq!(
                dc_ts_particle_pass(
                    &params,
                    &mut state,
                    r.as_ptr(),
                    6,
                    core::ptr::null(),
                    6,
                    core::ptr::null(),
                    0,
                    1e-9,
                    f.as_mut_ptr(),
                    6,
                    core::ptr::null_mut(),
                    0,
                    core::ptr::null_mut(),
                ),
                Status::ErrNullPointer
            );
            let mut out = 0.0;
            assert_eq!(
                dc_ts_pair_force(1.0, 3.0, DC_TS_COMBINE_MEAN, &mut out),
                Status::Ok
            );
            assert_eq!(out, 2.0);
            assert_eq!(
                dc_ts_pair_force(1.0, -3.0, 0, &mut out),
                Status::ErrOutOfDomain
            );
            assert_eq!(
                dc_ts_pair_force(1.0, 3.0, 9, &mut out),
                Status::ErrUnknownOption
            );
            let (mut a, mut b) = (0.0, 0.0);
            assert_eq!(
                dc_ts_contact_distances(1e-3, 5e-4, 5e-4, 0, &mut a, &mut b),
                Status::Ok
            );
            assert_eq!((a, b), (5e-4, 5e-4));
            assert_eq!(
                dc_ts_contact_distances(0.0, 5e-4, 5e-4, 0, &mut a, &mut b),
                Status::ErrOutOfDomain
            );
            // An f32 model handed to the f64 entry point is not prepared.
            let mut p32 = dc_ts_params_f32 {
                opaque: [0; DC_TS_PARAMS_WORDS],
            };
            let s32 = dc_ts_spec_f32 {
                radius: 0.469e-3,
                porosity: 0.105,
                hardness: 97.9e6,
                bulk_modulus: 6.25e9,
                alpha: 5.0,
                beta: 3.0,
                voronoi: 0,
                single_contact: 0,
            };
            assert_eq!(dc_ts_prepare_f32(&s32, &mut p32), Status::Ok);
            let as64 = dc_ts_params { opaque: p32.opaque };
            assert_eq!(dc_ts_derived_values(&as64, &mut d), Status::ErrNotPrepared);
        }
    }
}
