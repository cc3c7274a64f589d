//! C ABI: one particle's Voronoi or radical cell and its linearised volume
//! (`dc_voronoi_*`).
//!
//! A host calls `dc_voronoi_cell_compute` once per particle whenever it
//! wants the exact cell (every step, or only at recomputations), with a
//! workspace it owns (one per thread, any contents, never initialised or
//! freed), the particle, its neighbours as indices into the host's own
//! position and radius arrays (or as gathered arrays), and its walls. It
//! gets the volume and, per neighbour and per wall, the shared face with
//! the derivatives of the volume; between recomputations
//! `dc_voronoi_volume_linear` turns the partners' displacements into the
//! first-order volume and an error estimate. The Rust docs of
//! `demcontact::voronoi` have the equations and tolerances;
//! `docs/VORONOI.md` the validation and costs.
//!
//! The exported structs are written out once per precision (cbindgen sees
//! them by these names); the generic code fills them through `CPrecision`.

use super::{all_finite, count, non_null, read, write, CPrecision, Status};
use crate::Error;
use core::mem::MaybeUninit;
use demcontact::error::{finite_vec, non_negative};
use demcontact::geometry::Wall;
use demcontact::vector::Vec3;
use demcontact::voronoi::{
    Cell, Face, FacePartner, FaceSource, LinearVolume, Tessellation, VolumeGradient, MAX_FACES,
    MAX_INPUTS, MAX_VERTICES,
};

/// The exports of this family (generated from the bodies below).
pub use super::exports::voronoi::*;

/// Option (no bit set): plain Voronoi cells (bisector planes; radii
/// ignored), no error estimate.
pub const DC_VORONOI_PLAIN: u32 = 0;
/// Option bit: radical (power, Laguerre) cells (planes of equal power
/// `|x - x_i|^2 - R_i^2`) instead of plain Voronoi cells.
pub const DC_VORONOI_RADICAL: u32 = 1;
/// Option bit: also compute the faces' `edge_weight` and `extent`, which
/// the error estimate of `dc_voronoi_volume_linear` needs (one more walk
/// around every face, about 6 % of the cost of a cell).
pub const DC_VORONOI_ERROR_ESTIMATE: u32 = 2;
/// Option bit: the neighbours are the host's `positions` (and `radii`)
/// themselves, a list the host gathered for this particle; `neighbours`
/// must then be NULL with `n_neighbours == 0`, and face records and
/// indices refer to entries of `positions`. Without it the neighbours are
/// the index list `neighbours` (an empty list, NULL or not, means no
/// neighbours).
pub const DC_VORONOI_GATHERED: u32 = 4;
/// Most faces a cell can have at any stage of its construction; beyond it
/// `dc_voronoi_cell_compute` returns `DC_STATUS_ERR_CAPACITY`.
pub const DC_VORONOI_MAX_FACES: u32 = 128;
/// Most vertices a cell can have (`2 DC_VORONOI_MAX_FACES - 4`).
pub const DC_VORONOI_MAX_VERTICES: u32 = 252;
/// Most neighbours plus walls per call.
pub const DC_VORONOI_MAX_INPUTS: u32 = 65535;
/// Size of a workspace in 8-byte words (64 KiB).
pub const DC_VORONOI_WORKSPACE_WORDS: usize = 8192;

/// `dc_voronoi_face_entry::kind`: a face shared with the neighbour at
/// `index` of the neighbour list.
pub const DC_VORONOI_SOURCE_NEIGHBOUR: u32 = 0;
/// `dc_voronoi_face_entry::kind`: a face on the wall at `index` of the wall
/// array.
pub const DC_VORONOI_SOURCE_WALL: u32 = 1;
/// `dc_voronoi_face_entry::kind`: a face of the starting cube (`index` 0):
/// the listed neighbours and walls do not close the cell.
pub const DC_VORONOI_SOURCE_BOUND: u32 = 2;

/// Scratch storage of `dc_voronoi_cell_compute`, `dc_voronoi_cell_compute_list`
/// and their `_f32` twins: one
/// per thread, reused for every particle. Its contents are meaningless
/// between calls; it needs no initialisation and holds no resources. Large
/// (64 KiB): allocate it once rather than on a small stack.
#[repr(C)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_workspace {
    /// Private storage.
    pub opaque: [u64; DC_VORONOI_WORKSPACE_WORDS],
}

const _: () = {
    assert!(DC_VORONOI_MAX_FACES as usize == MAX_FACES);
    assert!(DC_VORONOI_MAX_VERTICES as usize == MAX_VERTICES);
    assert!(DC_VORONOI_MAX_INPUTS as usize == MAX_INPUTS);
    assert!(core::mem::size_of::<Cell<f64>>() <= core::mem::size_of::<dc_voronoi_workspace>());
    assert!(core::mem::size_of::<Cell<f32>>() <= core::mem::size_of::<dc_voronoi_workspace>());
    assert!(core::mem::align_of::<Cell<f64>>() <= core::mem::align_of::<dc_voronoi_workspace>());
    assert!(core::mem::align_of::<Cell<f32>>() <= core::mem::align_of::<dc_voronoi_workspace>());
};

/// One particle's cell as a whole (double precision).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_cell {
    /// Volume V (m^3), >= 0.
    pub volume: f64,
    /// Total face area (m^2).
    pub surface_area: f64,
    /// Largest distance from the particle centre to a vertex (m).
    pub max_vertex_distance: f64,
    /// Centre distance (m) within which every particle of radius up to
    /// `max_radius` must have been listed for this to be the true cell
    /// (`max_radius` bounds the radii of the particles left out of the
    /// list only).
    pub security_distance: f64,
    /// dV/dx of the particle's own centre (m^2).
    pub dvolume_dposition: Vec3<f64>,
    /// dV/dR of the particle's own radius (m^2); 0 for `DC_VORONOI_PLAIN`.
    pub dvolume_dradius: f64,
    /// Number of faces.
    pub faces: u32,
    /// 1 when this is the true cell: no face of the starting cube survived,
    /// `security_distance <= cutoff`, and the cell was computed in units of
    /// its own size when it is much smaller than `cutoff`; 0 otherwise.
    pub complete: u32,
    /// 1 when the cell is empty (volume 0, no faces).
    pub empty: u32,
    /// 1 when a face of the starting cube (half-width `cutoff`) survived:
    /// the listed neighbours and walls do not close the cell.
    pub touches_bound: u32,
    /// 1 when computed with `DC_VORONOI_ERROR_ESTIMATE` (the faces'
    /// `edge_weight` and `extent` are set).
    pub error_weights: u32,
    /// Padding, 0 (makes every byte of the struct a written field; the
    /// `_f32` twin has no padding and no such field).
    pub reserved: u32,
}

/// Single-precision twin of `dc_voronoi_cell`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_cell_f32 {
    /// Volume V (m^3), >= 0.
    pub volume: f32,
    /// Total face area (m^2).
    pub surface_area: f32,
    /// Largest distance from the particle centre to a vertex (m).
    pub max_vertex_distance: f32,
    /// See `dc_voronoi_cell`.
    pub security_distance: f32,
    /// dV/dx of the particle's own centre (m^2).
    pub dvolume_dposition: Vec3<f32>,
    /// dV/dR of the particle's own radius (m^2).
    pub dvolume_dradius: f32,
    /// Number of faces.
    pub faces: u32,
    /// See `dc_voronoi_cell`.
    pub complete: u32,
    /// 1 when the cell is empty.
    pub empty: u32,
    /// See `dc_voronoi_cell`.
    pub touches_bound: u32,
    /// See `dc_voronoi_cell`.
    pub error_weights: u32,
}

/// The face a cell shares with one neighbour or wall (double precision).
/// All zero (and `centroid` the particle centre) when `shared` is 0.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_face {
    /// Area (m^2), >= 0.
    pub area: f64,
    /// Signed distance from the particle centre to the face plane (m), the
    /// r_i of the truncated-sphere model.
    pub distance: f64,
    /// Centroid of the face (m, global coordinates).
    pub centroid: Vec3<f64>,
    /// Unit normal pointing out of the cell.
    pub normal: Vec3<f64>,
    /// dV/dx of the neighbour's centre, or of the wall's point (m^2).
    pub dvolume_dposition: Vec3<f64>,
    /// dV/dR of the neighbour's radius (m^2); 0 for walls and
    /// `DC_VORONOI_PLAIN`.
    pub dvolume_dradius: f64,
    /// Distance between the particle's and the neighbour's centres (m); 0
    /// for walls.
    pub centre_distance: f64,
    /// Sum over the face's edges of `l (1 + |cos theta|) / sin theta` (m),
    /// for the error estimate; 0 unless `DC_VORONOI_ERROR_ESTIMATE`.
    pub edge_weight: f64,
    /// Largest distance from the centroid to a vertex of the face (m); 0
    /// unless `DC_VORONOI_ERROR_ESTIMATE`.
    pub extent: f64,
    /// 1 when the partner shares a face with the cell, 0 otherwise (also
    /// for a duplicate listed after its first copy).
    pub shared: u32,
    /// Number of vertices (corners) of the face polygon; a vertex where
    /// more than three faces meet counts once.
    pub vertices: u32,
}

/// Single-precision twin of `dc_voronoi_face`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_face_f32 {
    /// Area (m^2), >= 0.
    pub area: f32,
    /// Signed distance from the particle centre to the face plane (m).
    pub distance: f32,
    /// Centroid of the face (m, global coordinates).
    pub centroid: Vec3<f32>,
    /// Unit normal pointing out of the cell.
    pub normal: Vec3<f32>,
    /// dV/dx of the neighbour's centre, or of the wall's point (m^2).
    pub dvolume_dposition: Vec3<f32>,
    /// dV/dR of the neighbour's radius (m^2).
    pub dvolume_dradius: f32,
    /// See `dc_voronoi_face`.
    pub centre_distance: f32,
    /// See `dc_voronoi_face`.
    pub edge_weight: f32,
    /// See `dc_voronoi_face`.
    pub extent: f32,
    /// 1 when the partner shares a face with the cell.
    pub shared: u32,
    /// See `dc_voronoi_face`.
    pub vertices: u32,
}

/// One face of a cell in the compact list of `dc_voronoi_cell_compute_list`
/// (double precision): which partner it is shared with, and the face.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_face_entry {
    /// `DC_VORONOI_SOURCE_NEIGHBOUR`, `DC_VORONOI_SOURCE_WALL` or
    /// `DC_VORONOI_SOURCE_BOUND`.
    pub kind: u32,
    /// Position of the partner in the neighbour list (the entries of
    /// `neighbours`, or of `positions` with `DC_VORONOI_GATHERED`) or in
    /// the wall array; 0 for a face of the starting cube.
    pub index: u32,
    /// The face, as `dc_voronoi_cell_compute` writes it for its partner
    /// (`shared` is 1; a face of the starting cube has zero derivatives and
    /// `centre_distance`).
    pub face: dc_voronoi_face,
}

/// Single-precision twin of `dc_voronoi_face_entry`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct dc_voronoi_face_entry_f32 {
    /// See `dc_voronoi_face_entry`.
    pub kind: u32,
    /// See `dc_voronoi_face_entry`.
    pub index: u32,
    /// See `dc_voronoi_face_entry`.
    pub face: dc_voronoi_face_f32,
}

/// The fields of `dc_voronoi_cell` for either precision.
#[derive(Clone, Copy, Debug, Default)]
#[doc(hidden)]
pub struct CellData<T> {
    pub(crate) volume: T,
    pub(crate) surface_area: T,
    pub(crate) max_vertex_distance: T,
    pub(crate) security_distance: T,
    pub(crate) dvolume_dposition: Vec3<T>,
    pub(crate) dvolume_dradius: T,
    pub(crate) faces: u32,
    pub(crate) complete: u32,
    pub(crate) empty: u32,
    pub(crate) touches_bound: u32,
    pub(crate) error_weights: u32,
}

/// The fields of `dc_voronoi_face` for either precision.
#[derive(Clone, Copy, Debug, Default)]
#[doc(hidden)]
pub struct FaceData<T> {
    pub(crate) area: T,
    pub(crate) distance: T,
    pub(crate) centroid: Vec3<T>,
    pub(crate) normal: Vec3<T>,
    pub(crate) dvolume_dposition: Vec3<T>,
    pub(crate) dvolume_dradius: T,
    pub(crate) centre_distance: T,
    pub(crate) edge_weight: T,
    pub(crate) extent: T,
    pub(crate) shared: u32,
    pub(crate) vertices: u32,
}

/// The conversions between the C structs of one precision (written out
/// for each, as cbindgen does not expand macros) and the generic data:
/// items of `impl CPrecision for f64` / `f32` (`precision.rs`).
macro_rules! voronoi_conversions {
    ($t:ty, $cell:ident, $face:ident, $entry:ident) => {
        #[inline(always)]
        fn voronoi_entry(kind: u32, index: u32, face: $face) -> $entry {
            $entry { kind, index, face }
        }
        #[inline(always)]
        #[allow(clippy::needless_update)] // only the f64 cell has padding
        fn voronoi_cell(c: $crate::voronoi::CellData<$t>) -> $cell {
            $cell {
                volume: c.volume,
                surface_area: c.surface_area,
                max_vertex_distance: c.max_vertex_distance,
                security_distance: c.security_distance,
                dvolume_dposition: c.dvolume_dposition,
                dvolume_dradius: c.dvolume_dradius,
                faces: c.faces,
                complete: c.complete,
                empty: c.empty,
                touches_bound: c.touches_bound,
                error_weights: c.error_weights,
                ..Default::default()
            }
        }
        #[inline(always)]
        fn voronoi_face(f: $crate::voronoi::FaceData<$t>) -> $face {
            $face {
                area: f.area,
                distance: f.distance,
                centroid: f.centroid,
                normal: f.normal,
                dvolume_dposition: f.dvolume_dposition,
                dvolume_dradius: f.dvolume_dradius,
                centre_distance: f.centre_distance,
                edge_weight: f.edge_weight,
                extent: f.extent,
                shared: f.shared,
                vertices: f.vertices,
            }
        }
        #[inline(always)]
        fn voronoi_read_cell(c: &$cell) -> $crate::voronoi::CellData<$t> {
            $crate::voronoi::CellData {
                volume: c.volume,
                surface_area: c.surface_area,
                max_vertex_distance: c.max_vertex_distance,
                security_distance: c.security_distance,
                dvolume_dposition: c.dvolume_dposition,
                dvolume_dradius: c.dvolume_dradius,
                faces: c.faces,
                complete: c.complete,
                empty: c.empty,
                touches_bound: c.touches_bound,
                error_weights: c.error_weights,
            }
        }
        #[inline(always)]
        fn voronoi_read_face(f: &$face) -> $crate::voronoi::FaceData<$t> {
            $crate::voronoi::FaceData {
                area: f.area,
                distance: f.distance,
                centroid: f.centroid,
                normal: f.normal,
                dvolume_dposition: f.dvolume_dposition,
                dvolume_dradius: f.dvolume_dradius,
                centre_distance: f.centre_distance,
                edge_weight: f.edge_weight,
                extent: f.extent,
                shared: f.shared,
                vertices: f.vertices,
            }
        }
    };
}
pub(crate) use voronoi_conversions;

/// A buffer of `n` elements: NULL only with `n == 0`.
fn buffer<T>(p: *const T, n: usize) -> Result<(), Error> {
    if p.is_null() && n > 0 {
        Err(Error::NullPointer)
    } else {
        Ok(())
    }
}

/// An optional output buffer: NULL with length 0, or exactly `expected`
/// elements.
fn out_buffer<T>(p: *mut T, n: usize, expected: usize) -> Result<bool, Error> {
    match (p.is_null(), n) {
        (true, 0) => Ok(false),
        (true, _) => Err(Error::NullPointer),
        (false, 0) => Ok(false),
        (false, n) if n == expected => Ok(true),
        _ => Err(Error::Inconsistent),
    }
}

/// The inputs of one cell computation, as the C entry points take them.
struct CellInputs<T: CPrecision> {
    workspace: *mut dc_voronoi_workspace,
    options: u32,
    centre: *const Vec3<T>,
    radius: T,
    positions: *const Vec3<T>,
    n_positions: usize,
    radii: *const T,
    n_radii: usize,
    neighbours: *const u32,
    n_neighbours: usize,
    walls: *const Wall<T>,
    n_walls: usize,
    cutoff: T,
    max_radius: T,
}

/// A computed cell, before its outputs are written.
struct Computed<'a, T> {
    cell: &'a mut Cell<T>,
    tessellation: Tessellation,
    centre: Vec3<T>,
    estimate: bool,
    max_radius: T,
}

impl<T: CPrecision> CellInputs<T> {
    /// The checks every cell entry point makes before computing (the
    /// output buffers are checked by the caller, before this).
    ///
    /// # Safety
    /// Every non-NULL pointer is valid for its documented length and
    /// aligned.
    unsafe fn count(&self) -> Result<usize, Error> {
        non_null(self.workspace)?;
        // No C array holds more than PTRDIFF_MAX bytes (the buffers become
        // slices below).
        count::<Vec3<T>>(self.n_positions)?;
        count::<T>(self.n_radii)?;
        count::<u32>(self.n_neighbours)?;
        count::<Wall<T>>(self.n_walls)?;
        buffer(self.positions, self.n_positions)?;
        buffer(self.radii, self.n_radii)?;
        buffer(self.neighbours, self.n_neighbours)?;
        buffer(self.walls, self.n_walls)?;
        if self.options & !(DC_VORONOI_RADICAL | DC_VORONOI_ERROR_ESTIMATE | DC_VORONOI_GATHERED)
            != 0
        {
            return Err(Error::UnknownOption);
        }
        if self.n_radii != self.n_positions
            && !(self.n_radii == 0 && self.options & DC_VORONOI_RADICAL == 0)
        {
            return Err(Error::Inconsistent);
        }
        if self.options & DC_VORONOI_GATHERED == 0 {
            Ok(self.n_neighbours)
        } else if self.neighbours.is_null() && self.n_neighbours == 0 {
            Ok(self.n_positions)
        } else {
            Err(Error::Inconsistent)
        }
    }

    /// Computes the cell in the workspace (after [`CellInputs::count`]).
    ///
    /// # Safety
    /// As [`CellInputs::count`].
    unsafe fn compute<'a>(&self, count: usize) -> Result<Computed<'a, T>, Error> {
        // SAFETY: NULL checked by `read`; valid and aligned by the contract.
        let centre = unsafe { read(self.centre) }?;
        non_negative(self.max_radius)?;
        let tessellation = if self.options & DC_VORONOI_RADICAL != 0 {
            Tessellation::Radical
        } else {
            Tessellation::Voronoi
        };
        let indexed = self.options & DC_VORONOI_GATHERED == 0;
        // SAFETY: the buffers hold the documented number of elements (NULL
        // only when empty, checked in `count`).
        let (positions, radii, ids, walls) = unsafe {
            (
                slice(self.positions, self.n_positions),
                slice(self.radii, self.n_radii),
                slice(self.neighbours, self.n_neighbours),
                slice(self.walls, self.n_walls),
            )
        };
        // SAFETY: `workspace` is non-NULL (checked in `count`), valid for
        // writes of its 64 KiB (the caller's contract), aligned for and at
        // least as large as `Cell<T>` (compile-time checks above), and not
        // aliased during the call; a `MaybeUninit` may hold any content.
        let slot = unsafe { &mut *(self.workspace as *mut MaybeUninit<Cell<T>>) };
        let cell = Cell::in_workspace(slot);
        let neighbour = |k: usize| {
            let j = if indexed { *ids.get(k)? as usize } else { k };
            Some((*positions.get(j)?, radii.get(j).copied().unwrap_or(T::ZERO)))
        };
        cell.compute_with(
            tessellation,
            centre,
            self.radius,
            count,
            neighbour,
            walls,
            self.cutoff,
        )?;
        let estimate = self.options & DC_VORONOI_ERROR_ESTIMATE != 0;
        if estimate {
            cell.compute_error_weights();
        }
        Ok(Computed {
            cell,
            tessellation,
            centre,
            estimate,
            max_radius: self.max_radius,
        })
    }
}

impl<T: CPrecision> Computed<'_, T> {
    /// A face as the C structs give it.
    #[inline]
    fn face(&self, f: &Face<T>) -> T::VoronoiFace {
        let g = f.volume_gradient(self.tessellation);
        T::voronoi_face(FaceData {
            area: f.area,
            distance: f.distance,
            centroid: self.centre + f.centroid,
            normal: f.normal,
            dvolume_dposition: g.position,
            dvolume_dradius: g.radius,
            centre_distance: f.centre_distance,
            edge_weight: f.edge_weight,
            extent: f.extent,
            shared: 1,
            vertices: f.vertices as u32,
        })
    }

    /// The cell as a whole.
    fn info(&self) -> T::VoronoiCell {
        let cell = &*self.cell;
        let (particle, particle_radius) = cell.particle_gradient();
        T::voronoi_cell(CellData {
            volume: cell.volume(),
            surface_area: cell.surface_area(),
            max_vertex_distance: cell.max_vertex_distance(),
            security_distance: cell.security_distance(self.max_radius),
            dvolume_dposition: particle,
            dvolume_dradius: particle_radius,
            faces: cell.face_count() as u32,
            complete: cell.is_complete(self.max_radius) as u32,
            empty: cell.is_empty() as u32,
            touches_bound: cell.touches_bound() as u32,
            error_weights: self.estimate as u32,
        })
    }
}

/// # Safety
/// Every non-NULL pointer is valid for its documented length and aligned.
unsafe fn cell_compute<T: CPrecision>(
    inputs: &CellInputs<T>,
    cell_out: *mut T::VoronoiCell,
    neighbour_faces: *mut T::VoronoiFace,
    n_neighbour_faces: usize,
    wall_faces: *mut T::VoronoiFace,
    n_wall_faces: usize,
) -> Result<(), Error> {
    non_null(cell_out)?;
    // SAFETY: forwarded contract.
    let count = unsafe { inputs.count() }?;
    let write_neighbours = out_buffer(neighbour_faces, n_neighbour_faces, count)?;
    let write_walls = out_buffer(wall_faces, n_wall_faces, inputs.n_walls)?;
    // SAFETY: forwarded contract.
    let c = unsafe { inputs.compute(count) }?;
    // Outputs, now that nothing can fail: the faces, then the cell.
    let none = T::voronoi_face(FaceData {
        centroid: c.centre,
        ..Default::default()
    });
    if write_neighbours {
        for k in 0..count {
            // SAFETY: `count` elements, checked above.
            unsafe { write(neighbour_faces.add(k), none) };
        }
    }
    if write_walls {
        for k in 0..inputs.n_walls {
            // SAFETY: `n_walls` elements, checked above.
            unsafe { write(wall_faces.add(k), none) };
        }
    }
    if write_neighbours || write_walls {
        for f in c.cell.faces() {
            let (out, k) = match f.source {
                FaceSource::Neighbour(k) if write_neighbours && k < count => (neighbour_faces, k),
                FaceSource::Wall(k) if write_walls && k < inputs.n_walls => (wall_faces, k),
                _ => continue,
            };
            // SAFETY: k below the checked length of `out`.
            unsafe { write(out.add(k), c.face(&f)) };
        }
    }
    // SAFETY: checked non-NULL; valid by the contract.
    unsafe { write(cell_out, c.info()) };
    Ok(())
}

/// # Safety
/// Every non-NULL pointer is valid for its documented length and aligned.
unsafe fn cell_compute_list<T: CPrecision>(
    inputs: &CellInputs<T>,
    cell_out: *mut T::VoronoiCell,
    faces: *mut T::VoronoiFaceEntry,
    capacity: usize,
    n_faces: *mut usize,
) -> Result<(), Error> {
    non_null(cell_out)?;
    non_null(n_faces)?;
    buffer(faces, capacity)?;
    count::<T::VoronoiFaceEntry>(capacity)?;
    // SAFETY: forwarded contract.
    let count = unsafe { inputs.count() }?;
    // SAFETY: forwarded contract.
    let c = unsafe { inputs.compute(count) }?;
    let n = c.cell.face_count();
    if n > capacity {
        return Err(Error::Capacity);
    }
    let mut k = 0usize;
    for f in c.cell.faces() {
        let (kind, index) = match f.source {
            FaceSource::Neighbour(i) => (DC_VORONOI_SOURCE_NEIGHBOUR, i),
            FaceSource::Wall(i) => (DC_VORONOI_SOURCE_WALL, i),
            FaceSource::Bound => (DC_VORONOI_SOURCE_BOUND, 0),
        };
        if k < capacity {
            // SAFETY: `k < capacity` elements; indices are below
            // DC_VORONOI_MAX_INPUTS, so they fit in u32.
            unsafe {
                write(
                    faces.add(k),
                    T::voronoi_entry(kind, index as u32, c.face(&f)),
                )
            };
        }
        k += 1;
    }
    // SAFETY: checked non-NULL; valid by the contract.
    unsafe {
        write(n_faces, k.min(capacity));
        write(cell_out, c.info());
    }
    Ok(())
}

/// A slice from a checked (pointer, length) pair; empty for NULL.
///
/// # Safety
/// `p` is NULL (then `n == 0`) or valid for `n` reads.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> &'a [T] {
    if p.is_null() || n == 0 {
        &[]
    } else {
        // SAFETY: by the caller's contract.
        unsafe { core::slice::from_raw_parts(p, n) }
    }
}

/// # Safety
/// Every non-NULL pointer is valid for its documented length and aligned.
#[allow(clippy::too_many_arguments)]
unsafe fn volume_linear<T: CPrecision>(
    cell: *const T::VoronoiCell,
    particle_displacement: *const Vec3<T>,
    particle_radius_change: T,
    neighbour_faces: *const T::VoronoiFace,
    n_neighbour_faces: usize,
    neighbour_displacements: *const Vec3<T>,
    n_neighbour_displacements: usize,
    neighbour_radius_changes: *const T,
    n_neighbour_radius_changes: usize,
    wall_faces: *const T::VoronoiFace,
    n_wall_faces: usize,
    wall_displacements: *const Vec3<T>,
    n_wall_displacements: usize,
    volume: *mut T,
    error: *mut T,
) -> Result<(), Error> {
    non_null(volume)?;
    // SAFETY: NULL checked by `read`; valid by the contract.
    let c = T::voronoi_read_cell(unsafe { &read(cell)? });
    let dp = unsafe { read(particle_displacement) }?;
    buffer(neighbour_faces, n_neighbour_faces)?;
    buffer(neighbour_displacements, n_neighbour_displacements)?;
    buffer(neighbour_radius_changes, n_neighbour_radius_changes)?;
    buffer(wall_faces, n_wall_faces)?;
    buffer(wall_displacements, n_wall_displacements)?;
    count::<T::VoronoiFace>(n_neighbour_faces)?;
    count::<Vec3<T>>(n_neighbour_displacements)?;
    count::<T>(n_neighbour_radius_changes)?;
    count::<T::VoronoiFace>(n_wall_faces)?;
    count::<Vec3<T>>(n_wall_displacements)?;
    if n_neighbour_displacements != n_neighbour_faces
        || (n_neighbour_radius_changes != 0 && n_neighbour_radius_changes != n_neighbour_faces)
        || n_wall_displacements != n_wall_faces
        || (!error.is_null() && c.error_weights != 1)
    {
        return Err(Error::Inconsistent);
    }
    // SAFETY: lengths checked above.
    let (nf, nd, nr, wf, wd) = unsafe {
        (
            slice(neighbour_faces, n_neighbour_faces),
            slice(neighbour_displacements, n_neighbour_displacements),
            slice(neighbour_radius_changes, n_neighbour_radius_changes),
            slice(wall_faces, n_wall_faces),
            slice(wall_displacements, n_wall_displacements),
        )
    };
    all_finite(&[c.volume, c.dvolume_dradius, particle_radius_change])?;
    finite_vec(c.dvolume_dposition)?;
    finite_vec(dp)?;
    let partner = |f: &T::VoronoiFace, d: Vec3<T>, dr: T, source: FaceSource| -> Result<_, Error> {
        let f = T::voronoi_read_face(f);
        finite_vec(f.dvolume_dposition)?;
        finite_vec(f.normal)?;
        finite_vec(d)?;
        all_finite(&[
            f.dvolume_dradius,
            f.area,
            f.centre_distance,
            f.distance,
            f.edge_weight,
            f.extent,
            dr,
        ])?;
        Ok((f.shared != 0).then_some((
            FacePartner {
                source,
                gradient: VolumeGradient {
                    position: f.dvolume_dposition,
                    radius: f.dvolume_dradius,
                },
                area: f.area,
                normal: f.normal,
                centre_distance: f.centre_distance,
                distance: f.distance,
                edge_weight: f.edge_weight,
                extent: f.extent,
            },
            d,
            dr,
        )))
    };
    let radius_change = |k: usize| nr.get(k).copied().unwrap_or(T::ZERO);
    let lin = LinearVolume {
        volume: c.volume,
        particle: c.dvolume_dposition,
        particle_radius: c.dvolume_dradius,
    };
    // One pass: an invalid entry is remembered and skipped, and the result
    // is then discarded (outputs are written only on success).
    let bad = core::cell::Cell::new(None);
    let check = |r: Result<Option<_>, Error>| match r {
        Ok(x) => x,
        Err(e) => {
            bad.set(Some(e));
            None
        }
    };
    let neighbours = nf.iter().zip(nd).enumerate().filter_map(|(k, (f, d))| {
        check(partner(f, *d, radius_change(k), FaceSource::Neighbour(k)))
    });
    let walls = wf
        .iter()
        .zip(wd)
        .enumerate()
        .filter_map(|(k, (f, d))| check(partner(f, *d, T::ZERO, FaceSource::Wall(k))));
    let p = lin.predict(dp, particle_radius_change, neighbours.chain(walls));
    if let Some(e) = bad.get() {
        return Err(e);
    }
    // SAFETY: checked non-NULL (error: when not NULL); valid by the
    // contract.
    unsafe {
        write(volume, p.volume);
        if !error.is_null() {
            write(error, p.error);
        }
    }
    Ok(())
}

/// Computes the cell of one particle and, per neighbour and per wall, the
/// face it shares with the cell.
///
/// - `workspace`: scratch storage, one per thread (any contents).
/// - `options`: `DC_VORONOI_PLAIN` (0), or a bitwise or of
///   `DC_VORONOI_RADICAL`, `DC_VORONOI_ERROR_ESTIMATE` and
///   `DC_VORONOI_GATHERED`.
/// - `centre` (m), `radius` (m, >= 0): the particle.
/// - `positions` (m), `n_positions`; `radii` (m, >= 0), `n_radii`: the
///   host's particle arrays; `radii` may be NULL with `n_radii == 0` for
///   `DC_VORONOI_PLAIN`, else `n_radii == n_positions`.
/// - `neighbours`, `n_neighbours`: indices into `positions` of the
///   neighbours, in any order (duplicates and the particle itself are
///   harmless); NULL only with `n_neighbours == 0`. An empty list (NULL or
///   not) means no neighbours. With `DC_VORONOI_GATHERED`, NULL and 0:
///   every entry of `positions` is a neighbour (a gathered list).
/// - `walls`, `n_walls`: plane walls (`dc_wall`, normal into the particle
///   side, any length but non-zero; `velocity` is ignored).
/// - `cutoff` (m, > 0): every particle whose centre is within `cutoff` of
///   `centre` is listed. It is the half-width of the starting cube and the
///   length unit of the tolerance (`32 eps cutoff`); a cell whose vertices
///   all lie within `cutoff / 16` of `centre` is computed again in units of
///   its own size (tolerance `32 eps` times about twice its largest vertex
///   distance), or reported incomplete when that cannot be done.
/// - `max_radius` (m, >= 0): the largest radius of a particle that may be
///   left out of the list (listed particles do not count, whatever their
///   radius), for `complete` and `security_distance`.
/// - `cell`: the cell as a whole.
/// - `neighbour_faces`, `n_neighbour_faces`: one entry per neighbour (per
///   entry of `neighbours`, or of `positions` with `DC_VORONOI_GATHERED`),
///   or NULL with 0 for none.
/// - `wall_faces`, `n_wall_faces`: one entry per wall, or NULL with 0.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_UNKNOWN_OPTION`
/// (an option bit not listed above),
/// `DC_STATUS_ERR_NON_FINITE` (any number), `DC_STATUS_ERR_OUT_OF_DOMAIN`
/// (a negative radius, `cutoff <= 0` or above 8.7e11 m in single and
/// 7.0e101 m in double precision, a zero wall normal),
/// `DC_STATUS_ERR_INCONSISTENT` (lengths that disagree, an index beyond
/// `n_positions`, an index list with `DC_VORONOI_GATHERED`),
/// `DC_STATUS_ERR_CAPACITY` (more than
/// `DC_VORONOI_MAX_INPUTS` inputs or `DC_VORONOI_MAX_FACES` faces, or a
/// length above `PTRDIFF_MAX / sizeof` of its element). Outputs
/// are written only on success.
///
/// # Safety
/// Non-NULL pointers valid for their lengths and aligned.
// f32 twin: Single-precision twin of `dc_voronoi_cell_compute` (the same workspace
// f32 twin: type).
#[doc(alias = "dc_voronoi_cell_compute")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn voronoi_cell_compute<T: CPrecision>(
    workspace: *mut dc_voronoi_workspace,
    options: u32,
    centre: *const Vec3<T>,
    radius: T,
    positions: *const Vec3<T>,
    n_positions: usize,
    radii: *const T,
    n_radii: usize,
    neighbours: *const u32,
    n_neighbours: usize,
    walls: *const Wall<T>,
    n_walls: usize,
    cutoff: T,
    max_radius: T,
    cell: *mut T::VoronoiCell,
    neighbour_faces: *mut T::VoronoiFace,
    n_neighbour_faces: usize,
    wall_faces: *mut T::VoronoiFace,
    n_wall_faces: usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        cell_compute::<T>(
            &CellInputs {
                workspace,
                options,
                centre,
                radius,
                positions,
                n_positions,
                radii,
                n_radii,
                neighbours,
                n_neighbours,
                walls,
                n_walls,
                cutoff,
                max_radius,
            },
            cell,
            neighbour_faces,
            n_neighbour_faces,
            wall_faces,
            n_wall_faces,
        )
    }
    .into()
}

/// Computes the cell of one particle, as `dc_voronoi_cell_compute` does,
/// and writes its faces as a compact list: one `dc_voronoi_face_entry` per
/// face (which partner, and the face as `dc_voronoi_cell_compute` gives it),
/// in no particular order, `*n_faces` of them (`== cell->faces`). For a
/// host that wants the faces rather than one record per listed neighbour:
/// with long neighbour lists (say 50 listed for 14 faces) it writes a
/// quarter of the bytes. Faces of the starting cube are listed too
/// (`DC_VORONOI_SOURCE_BOUND`), so that the areas add up to
/// `cell->surface_area`. The per-neighbour records that
/// `dc_voronoi_volume_linear` reads come from `dc_voronoi_cell_compute`.
///
/// The inputs are those of `dc_voronoi_cell_compute`, with the same
/// checks; `faces` holds `capacity` entries (NULL only with 0;
/// `DC_VORONOI_MAX_FACES` is always enough), `n_faces` is not NULL.
///
/// Errors: those of `dc_voronoi_cell_compute`, and
/// `DC_STATUS_ERR_CAPACITY` when the cell has more than `capacity` faces.
/// Outputs (`cell`, `faces`, `n_faces`) are written only on success.
///
/// # Safety
/// Non-NULL pointers valid for their lengths and aligned.
// f32 twin: Single-precision twin of `dc_voronoi_cell_compute_list` (the same
// f32 twin: workspace type).
#[doc(alias = "dc_voronoi_cell_compute_list")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn voronoi_cell_compute_list<T: CPrecision>(
    workspace: *mut dc_voronoi_workspace,
    options: u32,
    centre: *const Vec3<T>,
    radius: T,
    positions: *const Vec3<T>,
    n_positions: usize,
    radii: *const T,
    n_radii: usize,
    neighbours: *const u32,
    n_neighbours: usize,
    walls: *const Wall<T>,
    n_walls: usize,
    cutoff: T,
    max_radius: T,
    cell: *mut T::VoronoiCell,
    faces: *mut T::VoronoiFaceEntry,
    capacity: usize,
    n_faces: *mut usize,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        cell_compute_list::<T>(
            &CellInputs {
                workspace,
                options,
                centre,
                radius,
                positions,
                n_positions,
                radii,
                n_radii,
                neighbours,
                n_neighbours,
                walls,
                n_walls,
                cutoff,
                max_radius,
            },
            cell,
            faces,
            capacity,
            n_faces,
        )
    }
    .into()
}

/// The linearised volume of a cell computed by `dc_voronoi_cell_compute`,
/// after the particle moved by `particle_displacement` (m) and changed its
/// radius by `particle_radius_change` (m), and its neighbours and walls
/// moved by `neighbour_displacements` and `wall_displacements` (m; radius
/// changes `neighbour_radius_changes`, m, or NULL with 0 for none), all
/// since that computation:
/// `V = V0 + sum of dvolume_dposition . displacement + dvolume_dradius
/// dR`. `*error` (m^3) is the estimate of `|V_exact - V|` (second order in
/// the displacements relative to the particle; equations in the Rust docs
/// of `demcontact::voronoi::linear`): recompute the cell exactly when it
/// exceeds the host's tolerance. `error` may be NULL; when it is not, the
/// cell must have been computed with `DC_VORONOI_ERROR_ESTIMATE`.
///
/// `neighbour_faces` and `wall_faces` are the arrays that computation
/// wrote (entries with `shared == 0` are skipped); the displacement arrays
/// have the same lengths. Pass every face (zero displacement for a fixed
/// partner): one left out is taken as fixed but is missing from the error
/// estimate. Errors: `DC_STATUS_ERR_NULL_POINTER`,
/// `DC_STATUS_ERR_NON_FINITE`, `DC_STATUS_ERR_INCONSISTENT` (lengths, or
/// `error` without `DC_VORONOI_ERROR_ESTIMATE`), `DC_STATUS_ERR_CAPACITY`
/// (a length above `PTRDIFF_MAX / sizeof` of its element).
/// Outputs are written only on success.
///
/// # Safety
/// Non-NULL pointers valid for their lengths and aligned.
#[doc(alias = "dc_voronoi_volume_linear")]
#[allow(clippy::too_many_arguments)] // the C signature
pub(crate) unsafe fn voronoi_volume_linear<T: CPrecision>(
    cell: *const T::VoronoiCell,
    particle_displacement: *const Vec3<T>,
    particle_radius_change: T,
    neighbour_faces: *const T::VoronoiFace,
    n_neighbour_faces: usize,
    neighbour_displacements: *const Vec3<T>,
    n_neighbour_displacements: usize,
    neighbour_radius_changes: *const T,
    n_neighbour_radius_changes: usize,
    wall_faces: *const T::VoronoiFace,
    n_wall_faces: usize,
    wall_displacements: *const Vec3<T>,
    n_wall_displacements: usize,
    volume: *mut T,
    error: *mut T,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        volume_linear::<T>(
            cell,
            particle_displacement,
            particle_radius_change,
            neighbour_faces,
            n_neighbour_faces,
            neighbour_displacements,
            n_neighbour_displacements,
            neighbour_radius_changes,
            n_neighbour_radius_changes,
            wall_faces,
            n_wall_faces,
            wall_displacements,
            n_wall_displacements,
            volume,
            error,
        )
    }
    .into()
}
