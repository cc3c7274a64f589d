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
//! - A wall (a [`Wall`] of [`crate::geometry`]: a point and a normal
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
//! Exceeding a capacity gives [`Error::Capacity`].

use crate::error::{finite_vec, non_negative, positive, Error};
use crate::geometry::Wall;
use crate::real::Real;
use crate::vector::Vec3;

mod candidates;
mod clip;
mod measure;
#[cfg(test)]
#[allow(clippy::needless_range_loop)] // pairs (i, j) read clearer by index
pub(crate) mod tests;

use candidates::{Cand, Inputs, Key};
use clip::Edge;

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

/// The cell of one particle, with the storage its construction needs.
///
/// A `Cell` is a plain value of fixed size (57 KB in f64, 30 KB in f32) that the caller owns and reuses for any number of particles: build
/// it once with [`Cell::new`] (per thread), then call [`Cell::compute`] per
/// particle and read the results until the next call. Nothing is
/// allocated.
///
/// Every field is an integer or a float (flags are `u8`, the tessellation
/// a `u32`), so any bit pattern is a valid `Cell`, and a computation writes
/// every field it later reads: the C ABI uses host memory of any content
/// as a `Cell` without initialising it.
#[derive(Clone)]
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
    vert: [Vertex; SLOTS],
    px: [T; SLOTS],
    py: [T; SLOTS],
    pz: [T; SLOTS],
    /// The vertex farthest from the centre, at `sqrt(r2max)`.
    far: usize,
    /// Indexed by `u8 & PLANE_MASK` (`n_planes <= MAX_FACES`).
    planes: [Plane<T>; MAX_FACES],
    free: [u8; MAX_FACES],
    area: [T; MAX_FACES],
    centroid: [Vec3<T>; MAX_FACES],
    /// Error weights of the linearisation ([`Cell::compute_error_weights`]),
    /// valid when `weights == 1`.
    weights: u8,
    weight: [T; MAX_FACES],
    extent: [T; MAX_FACES],
    // Scratch of one cut.
    s: [T; SLOTS],
    mark: [u8; SLOTS],
    list: [u8; SLOTS],
    queue: [u8; SLOTS],
    edges: [Edge<T>; SLOTS],
    order: [Key<T>; MAX_SORTED],
    sorted: [Key<T>; MAX_SORTED],
    cand: [Cand<T>; MAX_SORTED],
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
    /// An empty cell with all storage zeroed. Large: keep it and reuse it.
    #[must_use]
    pub fn new() -> Self {
        Self {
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
            vert: [Vertex::default(); SLOTS],
            px: [T::ZERO; SLOTS],
            py: [T::ZERO; SLOTS],
            pz: [T::ZERO; SLOTS],
            far: 0,
            planes: [Plane::default(); MAX_FACES],
            free: [0; MAX_FACES],
            area: [T::ZERO; MAX_FACES],
            centroid: [Vec3::ZERO; MAX_FACES],
            weights: 0,
            weight: [T::ZERO; MAX_FACES],
            extent: [T::ZERO; MAX_FACES],
            s: [T::ZERO; SLOTS],
            mark: [KEPT; SLOTS],
            list: [0; SLOTS],
            queue: [0; SLOTS],
            edges: [Edge::default(); SLOTS],
            order: [Key::default(); MAX_SORTED],
            sorted: [Key::default(); MAX_SORTED],
            cand: [Cand::default(); MAX_SORTED],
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

    /// Computes the cell of the particle at `centre` with radius `radius`
    /// from its neighbours (centres `centres[k]`, radii `radii[k]`) and
    /// `walls`.
    ///
    /// - `tessellation`: bisector or radical planes (see the module docs).
    /// - `centre` (m), `radius` (m, >= 0; used only by
    ///   [`Tessellation::Radical`]).
    /// - `centres`, `radii`: the neighbours, in any order, duplicates and
    ///   the particle itself allowed. `radii` must have the length of
    ///   `centres`, or be empty in [`Tessellation::Voronoi`].
    /// - `walls`: plane walls; the cell lies on the side their normals
    ///   point into. The normals need not be unit vectors.
    /// - `cutoff` (m, > 0): the host's promise that every particle whose
    ///   centre lies within `cutoff` of `centre` is listed. It sets the
    ///   starting cube (half-width `cutoff`), the unit of the internal
    ///   coordinates and the tolerance, and is what [`Cell::is_complete`]
    ///   compares with. Choose it near the security distance (about
    ///   `3 R` in a dense monodisperse packing): with a cutoff more than 16
    ///   times the cell's largest vertex distance the cell is built again in
    ///   its own units (about twice the work).
    ///
    /// Errors: [`Error::NonFinite`] for any non-finite input,
    /// [`Error::OutOfDomain`] for a negative radius, a cutoff <= 0 or so
    /// large that the starting cube's volume could overflow (`(8 cutoff)^3`
    /// beyond the range of `T`: above 8.7e11 m in f32, 7.0e101 m in f64),
    /// a zero wall normal, [`Error::Inconsistent`] for mismatched lengths,
    /// [`Error::Capacity`] beyond [`MAX_INPUTS`] inputs or [`MAX_FACES`]
    /// faces. After an error the cell is empty (volume 0, no faces).
    #[allow(clippy::too_many_arguments)]
    pub fn compute(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        centres: &[Vec3<T>],
        radii: &[T],
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error> {
        let n = centres.len();
        if radii.len() != n && !(radii.is_empty() && tessellation == Tessellation::Voronoi) {
            self.valid = 0;
            return Err(Error::Inconsistent);
        }
        self.compute_with(
            tessellation,
            centre,
            radius,
            n,
            |k| {
                let c = *centres.get(k)?;
                Some((c, radii.get(k).copied().unwrap_or(T::ZERO)))
            },
            walls,
            cutoff,
        )
    }

    /// As [`Cell::compute`], with the neighbours read through
    /// `neighbour(k)` for `k < count`, which returns the centre and radius
    /// of neighbour `k`, or `None` (giving [`Error::Inconsistent`]), e.g. to
    /// read the host's global arrays through an index list. It is called
    /// once or twice per neighbour and pass (more passes: beyond 256
    /// candidates, and for a cell rebuilt in its own units).
    #[allow(clippy::too_many_arguments)]
    pub fn compute_with<F>(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        count: usize,
        neighbour: F,
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        self.valid = 0;
        let r = self.build(
            tessellation,
            centre,
            radius,
            count,
            neighbour,
            walls,
            cutoff,
        );
        match r {
            Ok(()) => {
                self.valid = 1;
                Ok(())
            }
            Err(e) => Err(e),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn build<F>(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        count: usize,
        neighbour: F,
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        finite_vec(centre)?;
        non_negative(radius)?;
        positive(cutoff)?;
        // A cutoff whose starting cube's volume (or the error floor of the
        // linearised volume, below 60 cutoff^3) would overflow: (8
        // cutoff)^3 finite, up to 8.7e11 m in f32, 7.0e101 m in f64.
        let cube = cutoff * cutoff * cutoff * T::c(512.0);
        if cutoff < T::MIN_POSITIVE || !cube.is_finite() {
            return Err(Error::OutOfDomain);
        }
        let total = count.checked_add(walls.len()).ok_or(Error::Capacity)?;
        if total > MAX_INPUTS {
            return Err(Error::Capacity);
        }
        let mut inputs = Inputs {
            tessellation,
            centre,
            radius,
            inv: T::ONE / cutoff,
            count,
            neighbour,
            walls,
            unresolved: core::cell::Cell::new(false),
        };
        self.radical = (tessellation == Tessellation::Radical) as u32;
        self.centre = centre;
        self.radius = radius;
        self.cutoff = cutoff;
        self.coarse = 0;
        self.n_inputs_neighbours = count;
        // The cell in units of the cutoff; when it comes out much smaller
        // than the cutoff, again in units of its own size (so that the
        // tolerance is relative to the cell), until it is not. A rescaled
        // cell whose starting cube survives means that the coarser pass was
        // wrong by more than its margin: the coarser cell is kept and
        // reported incomplete.
        let mut unit = cutoff;
        let mut coarser = cutoff;
        let mut coarse = true;
        for pass in 0..MAX_PASSES {
            self.clip(&mut inputs, unit, total)?;
            if self.empty == 0 && self.bound != 0 && pass > 0 {
                self.clip(&mut inputs, coarser, total)?;
                break;
            }
            if self.empty == 0 && self.bound != 0 {
                coarse = false;
                break;
            }
            // An empty cell is trusted unless the plane that emptied it lies
            // far nearer to the centre than the starting cube (in these
            // units the emptiness is then rounding): then it is computed
            // again in units of that distance.
            let r = if self.empty != 0 {
                self.emptied_at
            } else {
                self.r2max.sqrt()
            };
            if r * T::c(RESCALE) >= T::ONE {
                coarse = false;
                break;
            }
            // The cell lies within r of the centre up to the rounding of
            // this pass (a few eps in these units): a cube of half-width
            // 2 r plus 16 tolerances holds it.
            let next = unit * (r * T::TWO + T::c(16.0) * Self::tol());
            if next < T::MIN_POSITIVE || !next.is_finite() {
                break;
            }
            coarser = unit;
            unit = next;
        }
        self.coarse = (coarse || inputs.unresolved.get()) as u8;
        Ok(())
    }

    /// One construction of the cell with the starting cube of half-width
    /// `unit`, which is also the length unit: every input validated, the
    /// candidates that can reach the cube clipped nearest first.
    fn clip<F>(&mut self, inputs: &mut Inputs<'_, T, F>, unit: T, total: usize) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        inputs.inv = T::ONE / unit;
        inputs.unresolved.set(false);
        self.scale = unit;
        self.degenerate = 0;
        self.weights = 0;
        self.init_cube();
        // The nearest MAX_SORTED candidates, clipped in order; when there
        // were more, the next MAX_SORTED beyond the farthest clipped, and
        // so on, until no plane can reach the cell: every plane is tried in
        // the same total order whatever the length and order of the lists.
        let (mut len, mut overflow) = self.gather(inputs, total, None)?;
        loop {
            let exhausted = self.clip_sorted(len)?;
            if !(exhausted && overflow) || self.empty != 0 {
                break;
            }
            let after = self.cand[self.order[MAX_SORTED - 1].slot as usize];
            (len, overflow) = self.gather(inputs, total, Some(after))?;
            if len == 0 {
                break;
            }
        }
        if self.empty == 0 {
            self.finish();
        }
        Ok(())
    }
}
