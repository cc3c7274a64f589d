//! One particle's cell: a convex polyhedron built by clipping a cube with
//! one half-space per neighbour and per wall.
//!
//! ## Planes
//!
//! All geometry is computed relative to the particle centre `x_p` and in
//! units of a length `L`, so coordinates are of order one whatever the SI
//! magnitudes (f32 neither overflows nor underflows) and the rounding of a
//! cell is relative to its own size, not to its position in the domain.
//! `L` is the host's `cutoff`; when the cell comes out with every vertex
//! within `L / 16` of `x_p` (a cutoff much larger than the cell), it is
//! built again with `L` twice its largest vertex distance (plus 16
//! tolerances of the previous pass), until it is not, so that the
//! tolerance stays relative to the cell. A cell that cannot be rebuilt so
//! (a rebuilt cell touching its smaller starting cube, or neighbours too
//! near to be resolved in units of the cutoff) is reported incomplete.
//!
//! - Neighbour `q` at centre distance `d = |x_q - x_p|` with unit direction
//!   `n = (x_q - x_p) / d` gives the half-space `n . (x - x_p) <= h` with
//!   - [`Tessellation::Voronoi`]: the perpendicular bisector, `h = d / 2`;
//!   - [`Tessellation::Radical`]: the radical (power) plane, the points of
//!     equal power `|x - x_p|^2 - R_p^2 = |x - x_q|^2 - R_q^2`, at
//!     `h = (d^2 + R_p^2 - R_q^2) / (2 d)` (Persson2015, remark after Eq. 16;
//!     Gellatly and Finney 1982), evaluated as
//!     `h = (d + (R_p - R_q)(R_p + R_q) / d) / 2` so that equal radii give
//!     exactly `d / 2`. `h` may be negative (a large neighbour overlapping a
//!     small particle): the cell then does not contain the particle centre,
//!     and may be empty.
//! - A wall (a [`Wall`](crate::geometry::Wall) of [`crate::geometry`]: a point and a normal
//!   pointing into the particle side) gives the half-space on the side its
//!   normal points into; its plane is the wall plane itself.
//! - The starting cube has half-width `L` (the `cutoff`), centred on the
//!   particle. Its faces survive only when the neighbours and walls do not
//!   close the cell within it; [`Cell::touches_bound`] says so, and such a
//!   cell is never reported complete.
//!
//! ## Representation
//!
//! The cell is stored through its dual: every vertex of the polyhedron is a
//! triangle of three planes (the faces meeting there), with its position
//! and the three triangles across its edges. A vertex where more than three
//! faces meet is several triangles at one position (zero-length edges),
//! which needs no special case anywhere. Clipping by a plane removes the
//! connected set of vertices strictly outside it, walks the boundary of
//! that set once and replaces it by one new vertex per boundary edge (on
//! the old edge, by linear interpolation of the signed distances), all on
//! the new face. Face areas and centroids come from the fan of each face's
//! vertices around the foot of the perpendicular from the particle centre;
//! the volume from the divergence theorem, `V = sum_f h_f A_f / 3`.
//!
//! ## Robustness
//!
//! - A vertex is outside a plane only if its signed distance exceeds
//!   [`Cell::tolerance`] (`32 eps L`; `7.1e-15 L` in f64, `3.8e-6 L` in
//!   f32; `L` at most 16 times the cell's largest vertex distance). A plane that cuts off nothing beyond that (a duplicate
//!   neighbour, a plane through a vertex, edge or face, a plane coplanar
//!   with a wall) leaves the cell unchanged and gets no face. The volume
//!   this ignores is below `tolerance x` (the face area it would have had).
//! - The removed set is grown from the vertex farthest outside, so it is
//!   connected; if rounding leaves kept vertices enclosed by removed ones
//!   (possible only for vertices within rounding of the plane) they are
//!   removed too, so that the boundary is one cycle and the result is
//!   always a closed, consistently oriented polyhedron. A cut that still
//!   cannot be made consistent is skipped and counted
//!   ([`Cell::degenerate_cuts`]); none of the tests, lattices included,
//!   produces one.
//! - Neighbours and walls are processed nearest plane first, in a total
//!   order of the planes themselves (offset, then normal, then input
//!   index), also beyond 256 candidates (they are clipped in batches of
//!   256, each the nearest after the previous one). The result is therefore
//!   the same, bit for bit, for any order and any repetition of the input
//!   lists; of two inputs giving the same plane, the one listed first gets
//!   the face and the other none.
//! - The volume is never negative and nothing is NaN for finite input: an
//!   empty cell has volume 0 and no faces.
//! - A neighbour at the particle's own centre (the host passing the
//!   particle itself) is ignored in [`Tessellation::Voronoi`] and in
//!   [`Tessellation::Radical`] when its radius is not larger; a larger
//!   coincident radical neighbour empties the cell (its power is lower
//!   everywhere).
//!
//! ## Capacities
//!
//! - [`MAX_FACES`] = 128 faces present at once (neighbours, walls and the
//!   surviving faces of the starting cube), hence [`MAX_VERTICES`] = 252
//!   vertices (a polyhedron with `F` faces and simple vertices has
//!   `2 F - 4`). Jammed packings with radius ratio 2 have at most about 22
//!   faces per cell; the large spheres of a bidisperse packing with ratio
//!   4, about 70 (`docs/VORONOI.md`).
//! - [`MAX_INPUTS`] = 65535 neighbours plus walls per call. Of the planes
//!   within reach of the starting cube, the nearest 256 are sorted and
//!   clipped; when there are more (rare: a small cutoff has few), the inputs
//!   are scanned again for the next 256 beyond them that can still reach
//!   the cell, and so on (one more pass over the inputs per batch).
//!
//! Exceeding a capacity gives [`Error::Capacity`](crate::error::Error::Capacity).

use crate::real::Real;
use crate::vector::Vec3;
use core::mem::MaybeUninit;

mod build;
mod candidates;
mod clip;
mod measure;
#[cfg(test)]
#[allow(clippy::needless_range_loop)] // pairs (i, j) read clearer by index
pub(crate) mod tests;

/// Most faces a cell can have at any stage of its construction.
pub const MAX_FACES: usize = 128;
/// Most vertices a cell can have: `2 MAX_FACES - 4`.
pub const MAX_VERTICES: usize = 2 * MAX_FACES - 4;
/// Most neighbours plus walls accepted in one call.
pub const MAX_INPUTS: usize = u16::MAX as usize;
/// Candidate planes sorted before clipping; see the module docs.
const MAX_SORTED: usize = 256;
/// A cell whose farthest vertex lies within `cutoff / RESCALE` of the
/// centre is computed again in units of its own size.
const RESCALE: f64 = 16.0;
/// Most constructions of one cell (the first, and the rescaled ones; each
/// rescaling shrinks the unit at least eightfold, and by `1e-13` (f64) or
/// `6e-5` (f32) at most).
const MAX_PASSES: usize = 16;
/// Buckets of the counting sort of candidate planes (a power of two).
const BUCKETS: usize = 64;
/// Plane slots are below `MAX_FACES`, a power of two: masking an index
/// with this keeps every access in bounds.
const PLANE_MASK: usize = MAX_FACES - 1;
/// Slots of the index-addressed arrays: every `u8` index is in bounds.
const SLOTS: usize = 256;
/// `source` of the starting cube's planes.
const BOUND: u16 = u16::MAX;

/// Marks of vertices during a cut.
const KEPT: u8 = 0;
const REMOVED: u8 = 1;
const REACHED: u8 = 2;
const FREE: u8 = 3;

/// How the plane between the particle and a neighbour is placed.
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Tessellation {
    /// Plain Voronoi: the perpendicular bisector, `h = d / 2`. Radii are
    /// ignored (they may be anything finite and non-negative).
    #[default]
    Voronoi = 0,
    /// Radical (power, Laguerre) cell: `h = (d^2 + R_p^2 - R_q^2) / (2 d)`.
    /// Equal radii give the plain Voronoi cell.
    Radical = 1,
}

/// What a face of the cell is shared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FaceSource {
    /// The neighbour at this index of the neighbour list.
    Neighbour(usize),
    /// The wall at this index of the wall list.
    Wall(usize),
    /// A face of the starting cube: the cell is not closed by its
    /// neighbours and walls within the cutoff.
    Bound,
}

/// One face of a cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Face<T> {
    /// What the face is shared with.
    pub source: FaceSource,
    /// Area (m^2), >= 0. A face can have zero area when its plane only
    /// touches the cell along an edge beyond the tolerance.
    pub area: T,
    /// Centroid of the face relative to the particle centre (m). For a face
    /// of zero area, the mean of its vertices.
    pub centroid: Vec3<T>,
    /// Unit normal pointing out of the cell.
    pub normal: Vec3<T>,
    /// Signed distance from the particle centre to the face plane along
    /// `normal` (m): `h` above; the `r_i` of Persson2015 (Eq. 6).
    pub distance: T,
    /// Distance between the particle's and the neighbour's centres (m);
    /// 0 for walls and cube faces.
    pub centre_distance: T,
    /// Radius of the neighbour (m); 0 for walls and cube faces.
    pub neighbour_radius: T,
    /// Number of vertices (corners) of the face polygon: its edges longer
    /// than 4 [`Cell::tolerance`], so that a vertex where more than three
    /// faces meet counts once. At least 3 except for a face of (nearly)
    /// zero area.
    pub vertices: usize,
    /// `W = sum over the face's edges of l (1 + |cos theta|) / sin theta`
    /// (m; `theta` the angle between the normals of the two faces of the
    /// edge, `sin theta` at least 0.1): how fast the face's area changes
    /// when the faces move (see [`super::linear`]). 0 unless
    /// [`Cell::compute_error_weights`] was called for this cell.
    pub edge_weight: T,
    /// Largest distance from the centroid to a vertex of the face (m); 0
    /// unless [`Cell::compute_error_weights`] was called.
    pub extent: T,
}

#[derive(Clone, Copy, Debug, Default)]
struct Plane<T> {
    /// Unit outward normal.
    n: Vec3<T>,
    /// Offset: the plane is `n . x = h` (x relative, in units of L).
    h: T,
    /// Centre distance of a neighbour (units of L); 0 otherwise.
    d: T,
    /// Radius of a neighbour (units of L); 0 otherwise.
    r: T,
    /// Input index (neighbours, then walls) or `BOUND`.
    source: u16,
    /// Vertices on this face; 0 for a free slot. A vertex where `k > 3`
    /// faces meet is `k - 2` triangles at one point, so this counts some
    /// corners of the polygon more than once.
    degree: u16,
    /// Corners of the face polygon: its edges longer than the tolerance
    /// (set by `finish`).
    corners: u16,
}

/// The combinatorics of one vertex; its position is in `Cell::px, py, pz`
/// (structure of arrays, so that the signed distances of all vertices from
/// a plane are computed in one vectorised pass).
#[derive(Clone, Copy, Debug, Default)]
struct Vertex {
    /// `p[..3]`: the three planes meeting here, counter-clockwise seen from
    /// outside. `p[3]` packs the back corners: bits `2i, 2i+1` hold the
    /// corner of vertex `a[i]` whose opposite edge is this vertex's edge
    /// opposite `i` (so `a[i]`'s `a[back(i)]` is this vertex). Four entries
    /// also make every corner index masked with `& 3` in bounds.
    p: [u8; 4],
    /// `a[i]`: the vertex across the edge between planes `p[i+1]` and
    /// `p[i+2]` (indices mod 3). Going counter-clockwise around face
    /// `p[i]`, the vertex after this one is `a[i+1]`.
    a: [u8; 4],
}

impl Vertex {
    /// The corner of `a[i]` facing back to this vertex.
    #[inline(always)]
    fn back(&self, i: usize) -> usize {
        ((self.p[3] >> (2 * (i & 3))) & 3) as usize
    }

    /// Sets `a[i] = to`, whose corner `back` faces back to this vertex.
    #[inline(always)]
    fn link(&mut self, i: usize, to: u8, back: usize) {
        let shift = 2 * (i & 3);
        self.a[i & 3] = to;
        self.p[3] = (self.p[3] & !(3u8 << shift)) | (((back & 3) as u8) << shift);
    }
}

#[derive(Clone, Copy, Debug, Default)]
struct Edge<T> {
    /// Position of the new vertex on this edge.
    pos: Vec3<T>,
    /// The edge is `x -> y` in the removed vertex.
    x: u8,
    y: u8,
    /// The kept vertex across the edge, and its corner facing the edge.
    kept: u8,
    kept_corner: u8,
    /// Where the new vertex goes.
    slot: u8,
}

#[derive(Clone, Copy, Debug, Default)]
struct Key<T> {
    /// The candidate's key, copied for a compact sort.
    key: T,
    /// Index of the plane in `Cell::cand`.
    slot: u8,
}

/// A candidate half-space, as little computed as sorting needs: the
/// plane itself ([`Cand::plane`]) is made only for the candidates that are
/// tried.
#[derive(Clone, Copy, Debug, Default)]
struct Cand<T> {
    /// Neighbour: centre relative to the particle (units of L). Wall: unit
    /// outward normal.
    v: Vec3<T>,
    /// Neighbour: `|v|^2`. Wall: the plane offset h.
    a: T,
    /// Neighbour: `R_p^2 - R_q^2` (radical) or 0, units of L^2.
    shift: T,
    /// Neighbour radius (units of L); 0 for a wall.
    r: T,
    /// Sort key `h |h|`: increasing with the plane offset h, and computed
    /// without a square root.
    key: T,
    /// Input index (neighbours, then walls).
    source: u16,
    /// 1 for a wall.
    wall: u8,
}

/// `max` and `min` for values known not to be NaN: one `maxsd`/`minsd`,
/// which the branch-free scans over all vertices need ([`Real::max`] also
/// handles NaN, at the cost of a second comparison).
#[inline(always)]
fn fmax<T: Real>(a: T, b: T) -> T {
    if a > b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn fmin<T: Real>(a: T, b: T) -> T {
    if a < b {
        a
    } else {
        b
    }
}

#[inline(always)]
fn next3(i: usize) -> usize {
    if i >= 2 {
        0
    } else {
        i + 1
    }
}

#[inline(always)]
fn prev3(i: usize) -> usize {
    if i == 0 {
        2
    } else {
        i - 1
    }
}

/// `N` values of a plain type, each written before it is read: the arrays
/// of a [`Cell`], left uninitialised by [`Cell::new`] and
/// [`Cell::in_workspace`] (so that a cell needs no 55 KB of zeros and host
/// memory of any content can hold one). Writing is safe; reading a slot
/// is `unsafe` and each read says which write came before it.
struct Slots<E, const N: usize>([MaybeUninit<E>; N]);

impl<E: Copy, const N: usize> Clone for Slots<E, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<E: Copy, const N: usize> Copy for Slots<E, N> {}

impl<E: Copy, const N: usize> Slots<E, N> {
    /// Writes slot `i` (`i < N`, which the callers' masks and `u8` indices
    /// make evident to the optimiser).
    #[inline(always)]
    fn set(&mut self, i: usize, value: E) {
        self.0[i] = MaybeUninit::new(value);
    }

    /// Reads slot `i`.
    ///
    /// # Safety
    /// Slot `i` was written (by [`Slots::set`], [`Slots::get_mut`] of a
    /// written slot or [`Slots::uninit_mut`]) since the storage was made.
    #[inline(always)]
    unsafe fn get(&self, i: usize) -> E {
        // SAFETY: the caller guarantees that slot `i` was written, so
        // `self.0[i]` holds an initialised `E`.
        unsafe { self.0[i].assume_init() }
    }

    /// Slot `i`, to change it in place.
    ///
    /// # Safety
    /// As [`Slots::get`].
    #[inline(always)]
    unsafe fn get_mut(&mut self, i: usize) -> &mut E {
        // SAFETY: the caller guarantees that slot `i` was written, so
        // `self.0[i]` holds an initialised `E`; what is written through the
        // result is an `E` too.
        unsafe { self.0[i].assume_init_mut() }
    }

    /// The first `n` slots (at most `N`).
    ///
    /// # Safety
    /// Every slot below `n.min(N)` was written, as for [`Slots::get`].
    #[inline(always)]
    unsafe fn init(&self, n: usize) -> &[E] {
        let head = &self.0[..n.min(N)];
        // SAFETY: `MaybeUninit<E>` has the layout of `E`, so the slice
        // cast keeps length and alignment; every element is initialised
        // (the caller's guarantee), and the borrow of `self` bounds the
        // lifetime.
        unsafe { &*(head as *const [MaybeUninit<E>] as *const [E]) }
    }

    /// Every slot.
    ///
    /// # Safety
    /// Every slot was written, as for [`Slots::get`].
    #[inline(always)]
    unsafe fn all_mut(&mut self) -> &mut [E; N] {
        // SAFETY: `MaybeUninit<E>` has the layout of `E`, so the arrays
        // have one layout; every element is initialised (the caller's
        // guarantee), and values written through the result are
        // initialised too.
        unsafe { &mut *(&mut self.0 as *mut [MaybeUninit<E>; N] as *mut [E; N]) }
    }

    /// Every slot, for writing.
    #[inline(always)]
    fn uninit_mut(&mut self) -> &mut [MaybeUninit<E>; N] {
        &mut self.0
    }
}

/// The cell of one particle, with the storage its construction needs.
///
/// A `Cell` is a plain value of fixed size (57 KB in f64, 30 KB in f32) that the caller owns and reuses for any number of particles: build
/// it once with [`Cell::new`] (per thread), then call [`Cell::compute`] per
/// particle and read the results until the next call. Nothing is
/// allocated.
///
/// The arrays of the polyhedron and of its construction (all but about
/// 1 KB of it) are storage that a computation writes before it
/// reads: [`Cell::new`] leaves them uninitialised, and
/// [`Cell::in_workspace`] makes a `Cell` in storage of any content (the C
/// workspace) by writing only the rest.
pub struct Cell<T> {
    valid: u8,
    empty: u8,
    radical: u32,
    centre: Vec3<T>,
    radius: T,
    /// The length unit and half-width of the starting cube of the last
    /// construction: the cutoff, or a smaller one after a rescaling.
    scale: T,
    /// The host's cutoff.
    cutoff: T,
    /// 1 when the cell could not be computed in units of its own size
    /// (reported incomplete).
    coarse: u8,
    volume: T,
    surface: T,
    r2max: T,
    /// `|h|` of the plane that emptied the cell (units of the pass): an
    /// empty cell is trusted only when that plane is not far nearer to the
    /// centre than the starting cube.
    emptied_at: T,
    /// Set by `finish`: 1 when a face of the starting cube survived.
    bound: u8,
    degenerate: u32,
    n_inputs_neighbours: usize,
    n_vert: usize,
    n_planes: usize,
    n_live: usize,
    n_free: usize,
    /// Vertices `..n_vert` (written by `init_cube` and `replace`).
    vert: Slots<Vertex, SLOTS>,
    px: Slots<T, SLOTS>,
    py: Slots<T, SLOTS>,
    pz: Slots<T, SLOTS>,
    /// The vertex farthest from the centre, at `sqrt(r2max)`.
    far: usize,
    /// Indexed by `u8 & PLANE_MASK` (`n_planes <= MAX_FACES`); slots
    /// `..n_planes` written (by `init_cube` and `replace`).
    planes: Slots<Plane<T>, MAX_FACES>,
    free: [u8; MAX_FACES],
    /// Slots `..n_planes` written by `finish`.
    area: Slots<T, MAX_FACES>,
    centroid: Slots<Vec3<T>, MAX_FACES>,
    /// Error weights of the linearisation ([`Cell::compute_error_weights`]),
    /// valid when `weights == 1`.
    weights: u8,
    /// Slots `..n_planes` written by `compute_error_weights`.
    weight: Slots<T, MAX_FACES>,
    extent: Slots<T, MAX_FACES>,
    // Scratch of one cut.
    /// Signed distances (or squared radii) of vertices `..n_vert`,
    /// written by `cut` (or `bounds`) before they are read.
    s: Slots<T, SLOTS>,
    mark: [u8; SLOTS],
    list: [u8; SLOTS],
    queue: [u8; SLOTS],
    /// New vertices `..l` of a cut, written by `walk`.
    edges: Slots<Edge<T>, SLOTS>,
    /// Candidates `..len` of `gather`, and their keys (`order`; sorted into
    /// `sorted` by `clip_sorted`).
    order: Slots<Key<T>, MAX_SORTED>,
    sorted: Slots<Key<T>, MAX_SORTED>,
    cand: Slots<Cand<T>, MAX_SORTED>,
}

impl<T: Real> Clone for Cell<T> {
    fn clone(&self) -> Self {
        // Every field is `Copy`; the unwritten slots stay unwritten.
        Self { ..*self }
    }
}

impl<T: Real> Default for Cell<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real> core::fmt::Debug for Cell<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Cell")
            .field("volume", &self.volume())
            .field("faces", &self.face_count())
            .field("vertices", &self.vertex_count())
            .finish()
    }
}

impl<T: Real> Cell<T> {
    /// An empty cell, its arrays left uninitialised (they are written
    /// before they are read). Large: keep it and reuse it.
    #[must_use]
    pub fn new() -> Self {
        let mut slot = MaybeUninit::uninit();
        Self::in_workspace(&mut slot);
        // SAFETY: `in_workspace` wrote every field that is not `Slots`, and
        // `Slots` (arrays of `MaybeUninit`) need no initialisation.
        unsafe { slot.assume_init() }
    }

    /// Makes an empty cell in `slot`, storage of any content (uninitialised
    /// included, e.g. a C host's workspace), and returns it. Only the
    /// fields outside the arrays (about 1 KB) are written, in place;
    /// the cell is then ready for [`Cell::compute`].
    #[inline]
    pub fn in_workspace(slot: &mut MaybeUninit<Self>) -> &mut Self {
        /// Writes the listed fields of `*$p` and checks, by a pattern that
        /// names every field, that the two lists together are all of
        /// `Cell`'s fields: a field added to `Cell` does not compile until
        /// it is listed, written or as `Slots`.
        macro_rules! fields {
            ($p:ident; write { $($f:ident: $v:expr),* $(,)? } slots { $($g:ident),* $(,)? }) => {
                $( (&raw mut (*$p).$f).write($v); )*
                #[allow(dead_code)]
                fn every_field_listed<T>(c: &Cell<T>) {
                    let Cell { $($f: _,)* $($g: _,)* } = c;
                }
            };
        }
        let p = slot.as_mut_ptr();
        // SAFETY: `p` comes from a `&mut MaybeUninit<Self>`: valid for
        // writes, aligned and unaliased. Each write goes to one field
        // through a raw place (no reference to uninitialised memory is
        // made); afterwards every field that is not `Slots` is written
        // (the pattern in `fields!` checks the list against the struct),
        // and `Slots` need no initialisation, so the memory holds a valid
        // `Cell`, to which the returned borrow of `slot` refers.
        unsafe {
            fields! { p;
                write {
                    valid: 0,
                    empty: 1,
                    radical: 0,
                    centre: Vec3::ZERO,
                    radius: T::ZERO,
                    scale: T::ONE,
                    cutoff: T::ONE,
                    coarse: 0,
                    volume: T::ZERO,
                    surface: T::ZERO,
                    r2max: T::ZERO,
                    emptied_at: T::ZERO,
                    bound: 0,
                    degenerate: 0,
                    n_inputs_neighbours: 0,
                    n_vert: 0,
                    n_planes: 0,
                    n_live: 0,
                    n_free: 0,
                    far: 0,
                    free: [0; MAX_FACES],
                    weights: 0,
                    mark: [KEPT; SLOTS],
                    list: [0; SLOTS],
                    queue: [0; SLOTS],
                }
                slots {
                    vert, px, py, pz, planes, area, centroid, weight, extent, s, edges, order,
                    sorted, cand,
                }
            }
            slot.assume_init_mut()
        }
    }

    /// The classification tolerance in units of the cutoff: `32 eps`.
    #[inline(always)]
    fn tol() -> T {
        T::c(32.0) * T::EPSILON
    }

    /// The classification tolerance (m) of the last computed cell:
    /// `32 eps L`, `L` the cutoff or, for a cell much smaller than the
    /// cutoff, about twice its largest vertex distance (module docs).
    /// Vertices within it of a plane count as on the plane.
    #[must_use]
    pub fn tolerance(&self) -> T {
        Self::tol() * self.scale
    }
}
