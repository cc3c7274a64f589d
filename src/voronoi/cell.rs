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

/// The inputs of one computation, and the plane each one gives.
struct Inputs<'a, T, F> {
    tessellation: Tessellation,
    centre: Vec3<T>,
    radius: T,
    inv: T,
    count: usize,
    neighbour: F,
    walls: &'a [Wall<T>],
    /// Set when a neighbour distinct from the particle was too near to be
    /// resolved in the units of the pass.
    unresolved: core::cell::Cell<bool>,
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

impl<T: Real> Cand<T> {
    /// The half-space `n . x <= h`. A coincident neighbour that empties the
    /// cell (`key = -T::MAX`) gets `h = -T::MAX`, which the first cut turns
    /// into an empty cell.
    #[inline]
    fn plane(&self) -> Plane<T> {
        let mut plane = Plane {
            n: self.v,
            h: self.a,
            d: T::ZERO,
            r: T::ZERO,
            source: self.source,
            degree: 0,
            corners: 0,
        };
        if self.wall == 1 {
            return plane;
        }
        if self.key == -T::MAX {
            plane.n = Vec3::new(T::ZERO, T::ZERO, T::ONE);
            plane.h = -T::MAX;
            return plane;
        }
        let d = self.a.sqrt();
        let inv = T::ONE / d;
        plane.n = self.v * inv;
        plane.d = d;
        plane.r = self.r;
        let h = (d + self.shift * inv) * T::HALF;
        plane.h = if h.is_finite() {
            h
        } else if self.shift > T::ZERO {
            T::MAX
        } else {
            -T::MAX
        };
        plane
    }

    /// The unit normal, for breaking ties of the key.
    fn normal(&self) -> Vec3<T> {
        if self.wall == 1 || self.a < T::MIN_POSITIVE {
            self.v
        } else {
            self.v * (T::ONE / self.a.sqrt())
        }
    }
}

/// Total order of candidates: key (the plane offset), then normal, then
/// input index. Inputs are finite (validated) and keys never NaN, so this is
/// a total order and the sorts that use it cannot panic.
#[inline]
fn cand_order<T: Real>(a: &Cand<T>, b: &Cand<T>) -> core::cmp::Ordering {
    use core::cmp::Ordering;
    let f = |x: T, y: T| {
        if x < y {
            Ordering::Less
        } else if x > y {
            Ordering::Greater
        } else {
            Ordering::Equal
        }
    };
    f(a.key, b.key)
        .then_with(|| {
            let (u, v) = (a.normal(), b.normal());
            f(u.x, v.x).then(f(u.y, v.y)).then(f(u.z, v.z))
        })
        .then_with(|| a.source.cmp(&b.source))
}

#[inline]
fn key_order<T: Real>(a: &Key<T>, b: &Key<T>, cand: &[Cand<T>; MAX_SORTED]) -> core::cmp::Ordering {
    if a.key < b.key {
        core::cmp::Ordering::Less
    } else if a.key > b.key {
        core::cmp::Ordering::Greater
    } else {
        cand_order(&cand[a.slot as usize], &cand[b.slot as usize])
    }
}

impl<T: Real, F: Fn(usize) -> Option<(Vec3<T>, T)>> Inputs<'_, T, F> {
    /// Validates input `id` (neighbours first, then walls) and returns its
    /// candidate, or `None` when it cannot cut: beyond reach of the
    /// starting cube, or a coincident neighbour that is ignored.
    #[inline(always)]
    fn candidate(&self, id: usize) -> Result<Option<Cand<T>>, Error> {
        // Twice the cube's corner distance sqrt(3), and its square: a
        // plane beyond it cannot reach the cube.
        let reach2 = T::c(3.0625);
        if id < self.count {
            let (c, r) = (self.neighbour)(id).ok_or(Error::Inconsistent)?;
            finite_vec(c)?;
            non_negative(r)?;
            let rel = (c - self.centre) * self.inv;
            let d2 = rel.norm_squared();
            let rq = r * self.inv;
            let shift = match self.tessellation {
                Tessellation::Voronoi => T::ZERO,
                Tessellation::Radical => {
                    let rp = self.radius * self.inv;
                    let shift = (rp - rq) * (rp + rq);
                    if shift.is_finite() {
                        shift
                    } else if rp > rq {
                        // Radii beyond the range of T in units of the
                        // cutoff: keep the sign, never 0 * inf = NaN, so
                        // that keys stay totally ordered.
                        T::MAX
                    } else if rp < rq {
                        -T::MAX
                    } else {
                        T::ZERO
                    }
                }
            };
            if !d2.is_finite() || (d2 >= T::c(4.0) * reach2 && shift >= T::ZERO) {
                // Farther than twice the reach and no nearer than the
                // bisector (an overflowed distance lands here too).
                return Ok(None);
            }
            if d2 < T::MIN_POSITIVE {
                if c != self.centre {
                    // Nearer than these units resolve (a cutoff some 1e150
                    // (f64) or 1e18 (f32) times the distance): not a
                    // plane; the pass is marked, and its cell incomplete
                    // unless a rescaled pass resolves it.
                    self.unresolved.set(true);
                    return Ok(None);
                }
                // At the particle's own centre.
                if self.tessellation == Tessellation::Radical && r > self.radius {
                    return Ok(Some(Cand {
                        key: -T::MAX,
                        source: id as u16,
                        ..Default::default()
                    }));
                }
                return Ok(None);
            }
            // h = (d^2 + shift) / (2 d), so h |h| = m |m| / (4 d^2); d^2 / 4
            // for the bisector.
            let key = match self.tessellation {
                Tessellation::Voronoi => d2 * T::c(0.25),
                Tessellation::Radical => {
                    let m = d2 + shift;
                    m * m.abs() / (T::c(4.0) * d2)
                }
            };
            if key >= reach2 {
                return Ok(None);
            }
            Ok(Some(Cand {
                v: rel,
                a: d2,
                shift,
                r: rq,
                key,
                source: id as u16,
                wall: 0,
            }))
        } else {
            let w = self.walls.get(id - self.count).ok_or(Error::Inconsistent)?;
            let w = Wall::new(w.point, w.normal, Vec3::ZERO)?;
            // The cell is on the side the wall normal points into; its
            // outward normal is the opposite.
            let n = -w.normal;
            let h = n.dot(w.point - self.centre) * self.inv;
            let h = if h.is_finite() {
                h
            } else if h > T::ZERO {
                T::MAX
            } else {
                // NaN (an overflowed difference) or -inf: the particle is
                // infinitely far on the outside.
                -T::MAX
            };
            let key = h * h.abs();
            if key >= reach2 {
                return Ok(None);
            }
            Ok(Some(Cand {
                v: n,
                a: h,
                shift: T::ZERO,
                r: T::ZERO,
                key,
                source: id as u16,
                wall: 1,
            }))
        }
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

    /// Validates every input and keeps, in `cand` and `order`, the nearest
    /// `MAX_SORTED` candidates that can reach the cell and come after
    /// `after` in the total order of [`cand_order`]. Returns their number
    /// and whether some were left out (then `order` is sorted).
    #[inline(always)]
    fn gather<F>(
        &mut self,
        inputs: &Inputs<'_, T, F>,
        total: usize,
        after: Option<Cand<T>>,
    ) -> Result<(usize, bool), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        let mut len = 0usize;
        let mut overflow = false;
        for id in 0..total {
            let c = match inputs.candidate(id)? {
                Some(c) => c,
                None => continue,
            };
            if let Some(th) = after {
                if !cand_order(&th, &c).is_lt() || c.key > self.r2max {
                    continue;
                }
            }
            if len < MAX_SORTED {
                self.cand[len & 0xff] = c;
                self.order[len & 0xff] = Key {
                    key: c.key,
                    slot: len as u8,
                };
                len += 1;
                continue;
            }
            // More candidates than sorted slots (rare): keep the nearest.
            let (order, cand) = (&mut self.order, &mut self.cand);
            if !overflow {
                overflow = true;
                // Insertion sort written out: the standard library's sorts
                // carry a panic path for inconsistent orders, which the
                // no-panic check (ffi-tests/tests/no_panic.rs) refuses.
                for i in 1..MAX_SORTED {
                    let key = order[i & 0xff];
                    let mut j = i;
                    while j > 0 && key_order(&key, &order[(j - 1) & 0xff], cand).is_lt() {
                        order[j & 0xff] = order[(j - 1) & 0xff];
                        j -= 1;
                    }
                    order[j & 0xff] = key;
                }
            }
            let last = order[MAX_SORTED - 1];
            if cand_order(&c, &cand[last.slot as usize]).is_lt() {
                cand[last.slot as usize] = c;
                let key = Key {
                    key: c.key,
                    slot: last.slot,
                };
                let at =
                    order[..MAX_SORTED - 1].partition_point(|k| key_order(k, &key, cand).is_lt());
                // Shift by hand: `copy_within` carries a panic path.
                for k in (at..MAX_SORTED - 1).rev() {
                    order[(k + 1) & 0xff] = order[k & 0xff];
                }
                if let Some(k) = order.get_mut(at) {
                    *k = key;
                }
            }
        }
        Ok((len.min(MAX_SORTED), overflow))
    }

    /// Clips by the `len` gathered candidates, nearest plane first, until
    /// no plane can reach the cell. A counting sort into buckets of the key
    /// (bucket 0: h <= 0), each bucket sorted by insertion when it is
    /// reached: the same total order as a full sort, at linear cost, and
    /// the buckets beyond the cell are never sorted. Returns `true` when
    /// every candidate was tried (none was beyond the cell, and the cell is
    /// not empty).
    fn clip_sorted(&mut self, len: usize) -> Result<bool, Error> {
        let reach2 = T::c(3.0625);
        let len = len.min(MAX_SORTED);
        let width = reach2 / T::from_usize(BUCKETS - 1);
        let inv_width = T::ONE / width;
        let bucket = |key: T| -> usize {
            if key <= T::ZERO {
                0
            } else {
                // key < reach2, so the quotient is below BUCKETS - 1.
                let b = (key * inv_width).to_f64() as usize + 1;
                if b >= BUCKETS {
                    BUCKETS - 1
                } else {
                    b
                }
            }
        };
        let mut start = [0u16; BUCKETS + 1];
        for key in self.order.iter().take(len) {
            let b = bucket(key.key);
            start[(b + 1).min(BUCKETS)] += 1;
        }
        for b in 0..BUCKETS {
            start[b + 1] += start[b];
        }
        let mut fill = start;
        for k in 0..len {
            let key = self.order[k & 0xff];
            let b = bucket(key.key);
            let at = fill[b & (BUCKETS - 1)] as usize;
            fill[b & (BUCKETS - 1)] += 1;
            self.sorted[at & 0xff] = key;
        }
        for b in 0..BUCKETS {
            let (lo, hi) = (start[b] as usize, start[b + 1] as usize);
            if lo == hi {
                continue;
            }
            if b > 0 && width * T::from_usize(b - 1) > self.r2max {
                return Ok(false);
            }
            // Insertion sort of the bucket.
            for k in lo + 1..hi {
                let key = self.sorted[k & 0xff];
                let mut j = k;
                while j > lo {
                    let prev = self.sorted[(j - 1) & 0xff];
                    if key_order(&key, &prev, &self.cand).is_lt() {
                        self.sorted[j & 0xff] = prev;
                        j -= 1;
                    } else {
                        break;
                    }
                }
                self.sorted[j & 0xff] = key;
            }
            for k in lo..hi {
                let key = self.sorted[k & 0xff];
                if key.key > self.r2max {
                    return Ok(false);
                }
                let p = self.cand[key.slot as usize].plane();
                if self.cut(&p)? {
                    self.emptied_at = p.h.abs();
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }

    fn set_empty(&mut self) {
        self.empty = 1;
        self.n_vert = 0;
        self.n_live = 0;
        self.n_planes = 0;
        self.n_free = 0;
        self.volume = T::ZERO;
        self.surface = T::ZERO;
        self.r2max = T::ZERO;
    }

    /// The starting cube `[-1, 1]^3` (units of the cutoff).
    fn init_cube(&mut self) {
        self.empty = 0;
        self.volume = T::ZERO;
        self.surface = T::ZERO;
        self.n_free = 0;
        self.n_planes = 6;
        self.n_live = 6;
        self.n_vert = 8;
        self.r2max = T::c(3.0);
        for (k, p) in self.planes.iter_mut().take(6).enumerate() {
            let sign = if k % 2 == 0 { T::ONE } else { -T::ONE };
            let mut n = Vec3::ZERO;
            match k / 2 {
                0 => n.x = sign,
                1 => n.y = sign,
                _ => n.z = sign,
            }
            *p = Plane {
                n,
                h: T::ONE,
                d: T::ZERO,
                r: T::ZERO,
                source: BOUND,
                degree: 4,
                corners: 4,
            };
        }
        for (id, v) in self.vert.iter_mut().take(8).enumerate() {
            let b = [id & 1, (id >> 1) & 1, (id >> 2) & 1];
            let coord = |bit: usize| if bit == 1 { T::ONE } else { -T::ONE };
            // Plane of axis k on this vertex's side: 2k for +, 2k+1 for -.
            let pl = |k: usize| (2 * k + 1 - b[k]) as u8;
            let positive = (b[0] + b[1] + b[2]) % 2 == 1;
            let axes = if positive { [0, 1, 2] } else { [0, 2, 1] };
            let mut p = [0u8; 4];
            let mut a = [0u8; 4];
            for (i, &k) in axes.iter().enumerate() {
                p[i] = pl(k);
                // Across the edge opposite the plane of axis k: the vertex
                // on the other side of that axis.
                a[i] = (id ^ (1 << k)) as u8;
            }
            *v = Vertex { p, a };
            self.px[id] = coord(b[0]);
            self.py[id] = coord(b[1]);
            self.pz[id] = coord(b[2]);
        }
        self.far = 0;
        // Back corners: the neighbour across the edge opposite the plane of
        // axis k has its own plane of axis k at the corner facing back.
        for id in 0..8 {
            let v = self.vert[id];
            for i in 0..3 {
                let w = self.vert[v.a[i] as usize];
                let j = (0..3).find(|&j| w.p[j] / 2 == v.p[i] / 2).unwrap_or(0);
                self.vert[id].link(i, v.a[i], j);
            }
        }
        for m in self.mark.iter_mut() {
            *m = KEPT;
        }
    }

    /// Clips the cell by `n . x <= h`. Returns `Ok(true)` when the cell
    /// became empty.
    ///
    /// Every vertex's signed distance is computed in one branch-free pass
    /// (cheaper than climbing towards the farthest vertex, whose branches
    /// are unpredictable, and free of special cases for ties).
    fn cut(&mut self, pl: &Plane<T>) -> Result<bool, Error> {
        let n = self.n_vert.min(MAX_VERTICES);
        if n == 0 {
            return Ok(true);
        }
        let tol = Self::tol();
        let (nx, ny, nz, h) = (pl.n.x, pl.n.y, pl.n.z, pl.h);
        let coords = self.px.iter().zip(self.py.iter()).zip(self.pz.iter());
        for (d, ((&x, &y), &z)) in self.s.iter_mut().zip(coords).take(n) {
            *d = nx * x + ny * y + nz * z - h;
        }
        // Two running maxima halve the dependency chain.
        let (mut m0, mut m1) = (-T::MAX, -T::MAX);
        for d in self.s.chunks_exact(2).take(n / 2) {
            m0 = fmax(m0, d[0]);
            m1 = fmax(m1, d[1]);
        }
        if n % 2 == 1 {
            m0 = fmax(m0, self.s[(n - 1) & 0xff]);
        }
        let smax = fmax(m0, m1);
        if smax <= tol {
            return Ok(false);
        }
        let imax = self.s.iter().take(n).position(|&d| d == smax).unwrap_or(0);
        self.apply(pl, imax as u8)
    }

    /// The second half of [`Cell::cut`]: `imax` is outside the plane.
    fn apply(&mut self, pl: &Plane<T>, imax: u8) -> Result<bool, Error> {
        let n = self.n_vert.min(MAX_VERTICES);
        let tol = Self::tol();
        // The connected set of vertices outside. An edge to a vertex inside
        // (which is never removed) is a boundary edge: counted, and the
        // first one is where the walk starts.
        self.mark[imax as usize] = REMOVED;
        self.list[0] = imax;
        let mut len = 1usize;
        let mut head = 0usize;
        let mut count = 0usize;
        let mut start = (0usize, 0usize);
        while head < len {
            let t = self.list[head & 0xff] as usize;
            head += 1;
            let v = self.vert[t];
            for i in 0..3 {
                // Branch-free: append u unconditionally and advance the
                // length only when it is outside and new.
                let u = v.a[i] as usize;
                let removed = self.mark[u] == REMOVED;
                let outside = self.s[u] > tol;
                let add = !removed & outside;
                self.list[len & 0xff] = u as u8;
                len += add as usize;
                self.mark[u] |= add as u8; // KEPT (0) -> REMOVED (1)
                let boundary = !removed & !outside;
                if boundary && count == 0 {
                    start = (t, i);
                }
                count += boundary as usize;
            }
        }
        if len >= n {
            for k in 0..len.min(SLOTS) {
                let t = self.list[k] as usize;
                self.mark[t] = KEPT;
            }
            self.set_empty();
            return Ok(true);
        }
        let mut boundary = self.walk(n, count, start);
        if boundary.is_none() {
            // Enclosed kept vertices: remove what is not connected to the
            // innermost vertex, then try once more.
            let mut imin = 0usize;
            let mut smin = T::MAX;
            for (t, &st) in self.s.iter().take(n).enumerate() {
                if st < smin {
                    smin = st;
                    imin = t;
                }
            }
            len = self.fill_holes(n, len, imin as u8);
            boundary = self
                .boundary(len)
                .and_then(|(count, start)| self.walk(n, count, start));
        }
        let l = match boundary {
            Some(l) => l,
            None => {
                for k in 0..len {
                    let t = self.list[k & 0xff] as usize;
                    self.mark[t] = KEPT;
                }
                self.degenerate += 1;
                return Ok(false);
            }
        };
        // The cell only shrinks: r_max changes only if its vertex went.
        let far_removed = self.mark[self.far & 0xff] == REMOVED;
        self.replace(n, len, l, pl)?;
        if far_removed {
            self.bounds();
        }
        Ok(false)
    }

    /// Position of vertex `t`.
    #[inline(always)]
    fn pos(&self, t: usize) -> Vec3<T> {
        let t = t & 0xff;
        Vec3::new(self.px[t], self.py[t], self.pz[t])
    }

    #[inline(always)]
    fn set_pos(&mut self, t: usize, p: Vec3<T>) {
        let t = t & 0xff;
        self.px[t] = p.x;
        self.py[t] = p.y;
        self.pz[t] = p.z;
    }

    /// `r2max` and `far`, the farthest vertex: the largest squared
    /// distance in a branch-free pass, then its index.
    fn bounds(&mut self) {
        let n = self.n_vert.min(MAX_VERTICES);
        let mut r2 = T::ZERO;
        for (d, ((&x, &y), &z)) in self
            .s
            .iter_mut()
            .zip(self.px.iter().zip(self.py.iter()).zip(self.pz.iter()))
            .take(n)
        {
            *d = x * x + y * y + z * z;
            r2 = fmax(r2, *d);
        }
        self.far = self.s.iter().take(n).position(|&d| d == r2).unwrap_or(0);
        self.r2max = r2;
    }

    /// The number of boundary edges of the removed set `list[..len]` and
    /// the first of them, or `None` when there is none.
    fn boundary(&self, len: usize) -> Option<(usize, (usize, usize))> {
        let mut count = 0usize;
        let mut start = None;
        for k in 0..len {
            let t = self.list[k & 0xff] as usize;
            let v = self.vert[t];
            for i in 0..3 {
                if self.mark[v.a[i] as usize] != REMOVED {
                    count += 1;
                    if start.is_none() {
                        start = Some((t, i));
                    }
                }
            }
        }
        Some((count, start?))
    }

    /// Walks the boundary of the removed set once from its edge `start`
    /// (vertex, corner), filling `edges` with the new vertices; `Some(number
    /// of edges)` when the boundary is a single cycle of all its `count`
    /// edges, at least three.
    fn walk(&mut self, n: usize, count: usize, start: (usize, usize)) -> Option<usize> {
        if count == 0 {
            return None;
        }
        let (t0, i0) = start;
        let (mut t, mut i) = (t0, i0);
        let mut l = 0usize;
        loop {
            if l >= count || l >= SLOTS {
                return None;
            }
            let v = self.vert[t & 0xff];
            let u = v.a[i & 3] as usize;
            let (st, su) = (self.s[t & 0xff], self.s[u]);
            let pu = self.pos(u);
            let den = st - su;
            let g = if den > T::ZERO {
                fmin(fmax(-su / den, T::ZERO), T::ONE)
            } else {
                T::ZERO
            };
            self.edges[l & 0xff] = Edge {
                pos: pu + (self.pos(t) - pu) * g,
                x: v.p[next3(i) & 3],
                y: v.p[prev3(i) & 3],
                kept: u as u8,
                kept_corner: v.back(i) as u8,
                slot: 0,
            };
            l += 1;
            // Turn around plane y (at corner prev3(i) of t) through removed
            // vertices to the next boundary edge, which leaves y: the edge
            // opposite corner next3(i) here, next3(j) in a vertex entered
            // through its corner j.
            let mut c = t;
            let mut e = next3(i);
            let mut steps = 0usize;
            loop {
                let w = self.vert[c & 0xff];
                let nb = w.a[e & 3] as usize;
                if self.mark[nb] != REMOVED {
                    break;
                }
                e = next3(w.back(e));
                c = nb;
                steps += 1;
                if steps > n {
                    return None;
                }
            }
            if c == t0 && e == i0 {
                break;
            }
            t = c;
            i = e;
        }
        if l == count && l >= 3 {
            Some(l)
        } else {
            None
        }
    }

    /// Adds to the removed set every kept vertex not connected (through
    /// kept vertices) to the innermost one, `imin`. Returns the new length
    /// of the removed list.
    fn fill_holes(&mut self, n: usize, mut len: usize, imin: u8) -> usize {
        self.mark[imin as usize] = REACHED;
        self.queue[0] = imin;
        let (mut head, mut qlen) = (0usize, 1usize);
        while head < qlen {
            let t = self.queue[head & 0xff] as usize;
            head += 1;
            for i in 0..3 {
                let u = self.vert[t].a[i] as usize;
                if self.mark[u] == KEPT {
                    self.mark[u] = REACHED;
                    self.queue[qlen & 0xff] = u as u8;
                    qlen += 1;
                }
            }
        }
        for t in 0..n {
            match self.mark[t & 0xff] {
                KEPT => {
                    self.mark[t & 0xff] = REMOVED;
                    self.list[len & 0xff] = t as u8;
                    len += 1;
                }
                REACHED => self.mark[t & 0xff] = KEPT,
                _ => {}
            }
        }
        len
    }

    /// Replaces the removed vertices `list[..len]` by the `l` new vertices
    /// in `edges`, all on the new plane `pl`.
    fn replace(&mut self, n: usize, len: usize, l: usize, pl: &Plane<T>) -> Result<(), Error> {
        let new_n = n + l - len.min(n + l);
        if new_n > MAX_VERTICES {
            return Err(Error::Capacity);
        }
        // Planes losing all their vertices free their slots.
        for k in 0..len {
            let t = self.list[k & 0xff] as usize;
            for i in 0..3 {
                let p = self.vert[t].p[i] as usize;
                let deg = &mut self.planes[p & PLANE_MASK].degree;
                *deg = deg.saturating_sub(1);
                if *deg == 0 {
                    self.free[self.n_free & PLANE_MASK] = p as u8;
                    self.n_free += 1;
                    self.n_live = self.n_live.saturating_sub(1);
                }
            }
        }
        if self.n_live >= MAX_FACES {
            return Err(Error::Capacity);
        }
        let q = if self.n_free > 0 {
            self.n_free -= 1;
            self.free[self.n_free & PLANE_MASK] as usize
        } else {
            self.n_planes += 1;
            self.n_planes - 1
        } & PLANE_MASK;
        self.n_live += 1;
        self.planes[q] = Plane {
            degree: l as u16,
            ..*pl
        };
        // The slot of new vertex k: a removed one while they last, then
        // new ones at the end.
        for k in 0..l {
            self.edges[k & 0xff].slot = if k < len {
                self.list[k & 0xff]
            } else {
                (n + k - len) as u8
            };
        }
        let slot = |edges: &[Edge<T>; SLOTS], k: usize| edges[k & 0xff].slot as usize;
        // New vertex k is (q, x_k, y_k): across its edge opposite corner 0
        // the kept vertex, opposite corner 1 (edge y_k -> q) the next new
        // vertex, which has that edge opposite its corner 2, and vice versa.
        const NEW_BACKS: u8 = (2 << 2) | (1 << 4);
        for k in 0..l {
            let e = self.edges[k & 0xff];
            let sk = e.slot as usize;
            let next = slot(&self.edges, if k + 1 == l { 0 } else { k + 1 });
            let prev = slot(&self.edges, if k == 0 { l - 1 } else { k - 1 });
            self.vert[sk] = Vertex {
                p: [q as u8, e.x, e.y, NEW_BACKS | (e.kept_corner & 3)],
                a: [e.kept, next as u8, prev as u8, 0],
            };
            self.set_pos(sk, e.pos);
            self.mark[sk] = KEPT;
            self.planes[e.x as usize & PLANE_MASK].degree += 1;
            self.planes[e.y as usize & PLANE_MASK].degree += 1;
            self.vert[e.kept as usize].link(e.kept_corner as usize, sk as u8, 0);
        }
        if l >= len {
            self.n_vert = n + l - len;
            return Ok(());
        }
        // Fewer new vertices than removed ones: move the last vertices into
        // the holes.
        for k in l..len {
            let h = self.list[k & 0xff] as usize;
            self.mark[h] = FREE;
        }
        let mut end = n;
        for k in l..len {
            let h = self.list[k & 0xff] as usize;
            while end > 0 && self.mark[(end - 1) & 0xff] == FREE {
                end -= 1;
            }
            if h >= end {
                continue;
            }
            let m = (end - 1) & 0xff;
            let v = self.vert[m];
            self.vert[h] = v;
            let pm = self.pos(m);
            self.set_pos(h, pm);
            if self.far == m {
                self.far = h;
            }
            self.mark[h] = KEPT;
            self.mark[m] = FREE;
            end -= 1;
            for j in 0..3 {
                let nb = v.a[j] as usize;
                self.vert[nb].a[v.back(j) & 3] = h as u8;
            }
        }
        while end > 0 && self.mark[(end - 1) & 0xff] == FREE {
            end -= 1;
        }
        for m in self.mark.iter_mut().skip(end).take(n - end.min(n)) {
            *m = KEPT;
        }
        self.n_vert = end;
        Ok(())
    }

    /// A vertex, and the corner of the face there, on every face.
    fn first_vertices(&self) -> [(u8, u8); MAX_FACES] {
        let mut first = [(0u8, 0u8); MAX_FACES];
        for t in 0..self.n_vert.min(MAX_VERTICES) {
            let v = self.vert[t & 0xff];
            for i in 0..3 {
                first[v.p[i] as usize & PLANE_MASK] = (t as u8, i as u8);
            }
        }
        first
    }

    /// Face areas, centroids and the volume.
    ///
    /// Each face is walked once around its vertices (from vertex `t` with
    /// the face at corner `i`, the next vertex is `a[i+1]`, where the face
    /// is at the corner after the back corner), summing the fan around the
    /// foot of the perpendicular from the centre, `o = h n`: triangle
    /// `(o, v_t, v_next)` has signed area `n . (w_t x w_next) / 2` with
    /// `w = v - o` and centroid `o + (w_t + w_next) / 3`.
    fn finish(&mut self) {
        let np = self.n_planes.min(MAX_FACES);
        let first = self.first_vertices();
        let third = T::ONE / T::c(3.0);
        let l = self.scale;
        let mut volume = T::ZERO;
        let mut surface = T::ZERO;
        let mut bound = 0u8;
        // Edges shorter than this join vertices at one point (a vertex
        // where more than three faces meet): not corners of the polygon.
        let short = T::c(4.0) * Self::tol();
        let short2 = short * short;
        for k in 0..np {
            let k = k & PLANE_MASK;
            let pl = self.planes[k];
            if pl.degree == 0 {
                self.area[k] = T::ZERO;
                self.centroid[k] = Vec3::ZERO;
                continue;
            }
            let o = pl.n * pl.h;
            let (t0, i0) = first[k];
            let (mut t, mut i) = (t0 as usize, i0 as usize);
            let mut wt = self.pos(t) - o;
            let (mut area, mut moment, mut sum) = (T::ZERO, Vec3::ZERO, Vec3::ZERO);
            let mut corners = 0u16;
            for _ in 0..pl.degree {
                let v = self.vert[t & 0xff];
                let e = next3(i);
                let u = v.a[e & 3] as usize;
                let wu = self.pos(u) - o;
                let a = pl.n.dot(wt.cross(wu)) * T::HALF;
                area += a;
                moment += (wt + wu) * a;
                sum += wt;
                corners += ((wu - wt).norm_squared() > short2) as u16;
                i = next3(v.back(e));
                t = u;
                wt = wu;
            }
            volume += pl.h * area;
            let w = if area > T::ZERO {
                moment * (third / area)
            } else {
                // A face of zero area: the mean of its vertices.
                sum * (T::ONE / T::from_usize(pl.degree as usize))
            };
            self.centroid[k] = (o + w) * l;
            self.planes[k].corners = corners;
            let a = fmax(area, T::ZERO) * l * l;
            self.area[k] = a;
            surface += a;
            if pl.source == BOUND {
                bound = 1;
            }
        }
        self.volume = fmax(volume * third, T::ZERO) * l * l * l;
        self.surface = surface;
        self.bound = bound;
    }

    /// `true` when the last [`Cell::compute`] succeeded.
    #[must_use]
    pub fn is_valid(&self) -> bool {
        self.valid == 1
    }

    /// `true` when the cell is empty (after an error, or when the
    /// particle's power is higher everywhere than some neighbour's, or when
    /// walls exclude it).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.valid != 1 || self.empty != 0
    }

    /// Volume of the cell (m^3), >= 0.
    #[must_use]
    pub fn volume(&self) -> T {
        if self.is_empty() {
            T::ZERO
        } else {
            self.volume
        }
    }

    /// Total area of the cell's faces (m^2).
    #[must_use]
    pub fn surface_area(&self) -> T {
        if self.is_empty() {
            T::ZERO
        } else {
            self.surface
        }
    }

    /// Number of faces (with a bounding-cube face counted as a face).
    #[must_use]
    pub fn face_count(&self) -> usize {
        if self.is_empty() {
            0
        } else {
            self.n_live
        }
    }

    /// Number of vertices (triangles of the dual: a vertex where `k > 3`
    /// faces meet counts `k - 2` times).
    #[must_use]
    pub fn vertex_count(&self) -> usize {
        if self.is_empty() {
            0
        } else {
            self.n_vert
        }
    }

    /// The vertices relative to the particle centre (m).
    pub fn vertices(&self) -> impl Iterator<Item = Vec3<T>> + '_ {
        let l = self.scale;
        (0..self.vertex_count()).map(move |t| self.pos(t) * l)
    }

    /// Largest distance from the particle centre to a vertex (m); 0 for an
    /// empty cell.
    #[must_use]
    pub fn max_vertex_distance(&self) -> T {
        if self.is_empty() {
            T::ZERO
        } else {
            self.r2max.sqrt() * self.scale
        }
    }

    /// `true` when a face of the starting cube survived: the neighbours and
    /// walls within the cutoff do not close the cell.
    #[must_use]
    pub fn touches_bound(&self) -> bool {
        !self.is_empty() && self.bound == 1
    }

    /// The derivatives of the volume with respect to the particle's own
    /// centre (m^2) and radius (m^2; 0 for [`Tessellation::Voronoi`]):
    /// `sum over neighbour faces of (A / d) (c - x_p)` plus `A n` over the
    /// faces of the starting cube, and `sum A R_p / d` (see
    /// [`super::linear`]). Zero for an empty cell.
    #[must_use]
    pub fn particle_gradient(&self) -> (Vec3<T>, T) {
        if self.is_empty() {
            return (Vec3::ZERO, T::ZERO);
        }
        let l = self.scale;
        let (mut own, mut own_radius) = (Vec3::ZERO, T::ZERO);
        for (k, pl) in self.live_planes() {
            let k = k & PLANE_MASK;
            if pl.source == BOUND {
                own += pl.n * self.area[k];
            } else if pl.d > T::ZERO {
                // area in m^2, d in units of L: A / d in m^2 / L.
                let kd = self.area[k] / pl.d;
                own += self.centroid[k] * kd;
                own_radius += kd;
            }
        }
        let own = own * (T::ONE / l);
        if self.radical == 1 {
            (own, own_radius * self.radius / l)
        } else {
            (own, T::ZERO)
        }
    }

    /// Clipping steps skipped because rounding made the cut inconsistent
    /// (see the module docs); 0 in every case the tests know.
    #[must_use]
    pub fn degenerate_cuts(&self) -> u32 {
        self.degenerate
    }

    /// The centre distance (m) within which every particle of radius at
    /// most `max_radius` must have been listed for this to be the true
    /// cell: `r_max + sqrt(r_max^2 + max_radius^2 - R_p^2)` (radical) or
    /// `2 r_max` (Voronoi), `r_max` the [`Cell::max_vertex_distance`].
    /// 0 for an empty cell (more neighbours cannot make it non-empty).
    #[must_use]
    pub fn security_distance(&self, max_radius: T) -> T {
        if self.is_empty() {
            return T::ZERO;
        }
        let r = self.max_vertex_distance();
        match self.tessellation() {
            Tessellation::Voronoi => r * T::TWO,
            Tessellation::Radical => {
                let l = self.scale;
                let (rr, a, b) = (r / l, max_radius / l, self.radius / l);
                (rr + (rr * rr + a * a - b * b).max(T::ZERO).sqrt()) * l
            }
        }
    }

    /// `true` when this is the true cell given that every particle within
    /// the cutoff is listed and none unlisted is larger than `max_radius`
    /// (m; listed particles may be larger: listing the few large particles
    /// of a polydisperse packing explicitly lets `max_radius` be the radius
    /// of the small ones, which shortens the lists): no face of the starting
    /// cube survived, [`Cell::security_distance`] does not exceed the
    /// cutoff, and a cell much smaller than the cutoff could be built in its
    /// own units (module docs).
    #[must_use]
    pub fn is_complete(&self, max_radius: T) -> bool {
        self.is_valid()
            && !self.touches_bound()
            && self.coarse == 0
            && self.security_distance(max_radius) <= self.cutoff
    }

    /// Computes, for every face, the weights of the error estimate of the
    /// linearised volume: [`Face::edge_weight`] and [`Face::extent`]. One
    /// more walk around every face (about 6 % of the cost of the cell);
    /// the faces report zeros until this is called, and again after the
    /// next [`Cell::compute`].
    pub fn compute_error_weights(&mut self) {
        if self.is_empty() {
            return;
        }
        let l = self.scale;
        let floor = T::c(0.01); // sin^2 theta >= 0.01
        let first = self.first_vertices();
        for k in 0..self.n_planes.min(MAX_FACES) {
            let k = k & PLANE_MASK;
            let pl = self.planes[k];
            self.weight[k] = T::ZERO;
            self.extent[k] = T::ZERO;
            if pl.degree == 0 {
                continue;
            }
            let (t0, i0) = first[k];
            let (mut t, mut i) = (t0 as usize, i0 as usize);
            let c = self.centroid[k] * (T::ONE / l);
            let (mut w, mut rho2) = (T::ZERO, T::ZERO);
            let mut pt = self.pos(t);
            for _ in 0..pl.degree {
                let v = self.vert[t & 0xff];
                let e = next3(i);
                let u = v.a[e & 3] as usize;
                let pu = self.pos(u);
                // The edge t -> u lies between this face and the face at
                // corner prev3(i) of t. l (1 + |c|) / sin = sqrt(l^2 (1 +
                // |c|)^2 / (1 - c^2)).
                let other = self.planes[v.p[prev3(i) & 3] as usize & PLANE_MASK].n;
                let cos = pl.n.dot(other).abs();
                let l2 = (pu - pt).norm_squared();
                let f = T::ONE + cos;
                w += (l2 * f * f / fmax(T::ONE - cos * cos, floor)).sqrt();
                rho2 = fmax(rho2, (pt - c).norm_squared());
                i = next3(v.back(e));
                t = u;
                pt = pu;
            }
            self.weight[k] = w * l;
            self.extent[k] = rho2.sqrt() * l;
        }
        self.weights = 1;
    }

    fn live_planes(&self) -> impl Iterator<Item = (usize, Plane<T>)> + '_ {
        self.planes
            .iter()
            .take(self.n_planes.min(MAX_FACES))
            .copied()
            .enumerate()
            .filter(|(_, p)| p.degree > 0)
    }

    /// The faces, in no particular order.
    pub fn faces(&self) -> impl Iterator<Item = Face<T>> + '_ {
        let valid = !self.is_empty();
        let l = self.scale;
        let nn = self.n_inputs_neighbours;
        self.live_planes()
            .filter(move |_| valid)
            .map(move |(k, p)| Face {
                source: if p.source == BOUND {
                    FaceSource::Bound
                } else if (p.source as usize) < nn {
                    FaceSource::Neighbour(p.source as usize)
                } else {
                    FaceSource::Wall(p.source as usize - nn)
                },
                area: self.area[k & PLANE_MASK],
                centroid: self.centroid[k & PLANE_MASK],
                normal: p.n,
                distance: p.h * l,
                centre_distance: p.d * l,
                neighbour_radius: p.r * l,
                edge_weight: if self.weights == 1 {
                    self.weight[k & PLANE_MASK]
                } else {
                    T::ZERO
                },
                extent: if self.weights == 1 {
                    self.extent[k & PLANE_MASK]
                } else {
                    T::ZERO
                },
                vertices: p.corners as usize,
            })
    }

    /// The particle centre of the last computation (m).
    #[must_use]
    pub fn centre(&self) -> Vec3<T> {
        self.centre
    }

    /// The particle radius of the last computation (m).
    #[must_use]
    pub fn radius(&self) -> T {
        self.radius
    }

    /// The cutoff of the last computation (m).
    #[must_use]
    pub fn cutoff(&self) -> T {
        self.cutoff
    }

    /// The tessellation of the last computation.
    #[must_use]
    pub fn tessellation(&self) -> Tessellation {
        if self.radical == 1 {
            Tessellation::Radical
        } else {
            Tessellation::Voronoi
        }
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // pairs (i, j) read clearer by index
pub(crate) mod tests {
    use super::*;
    use std::vec::Vec;

    /// splitmix64: a deterministic generator for test inputs.
    pub(crate) struct Rng(pub u64);
    impl Rng {
        pub(crate) fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        }
        pub(crate) fn uniform(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    pub(crate) fn v<T: Real>(x: f64, y: f64, z: f64) -> Vec3<T> {
        Vec3::new(T::c(x), T::c(y), T::c(z))
    }

    pub(crate) fn wall<T: Real>(p: [f64; 3], n: [f64; 3]) -> Wall<T> {
        Wall {
            point: v(p[0], p[1], p[2]),
            normal: v(n[0], n[1], n[2]),
            velocity: Vec3::ZERO,
        }
    }

    /// The six walls of the box [lo, hi]^3, normals pointing inside.
    pub(crate) fn box_walls<T: Real>(lo: [f64; 3], hi: [f64; 3]) -> [Wall<T>; 6] {
        [
            wall(lo, [1.0, 0.0, 0.0]),
            wall(hi, [-1.0, 0.0, 0.0]),
            wall(lo, [0.0, 1.0, 0.0]),
            wall(hi, [0.0, -1.0, 0.0]),
            wall(lo, [0.0, 0.0, 1.0]),
            wall(hi, [0.0, 0.0, -1.0]),
        ]
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    /// Every edge seen from both ends, with the planes in reverse order, and
    /// plane degrees equal to the number of vertices on each plane.
    fn check_topology<T: Real>(cell: &Cell<T>) {
        let n = cell.n_vert;
        let mut deg = [0u16; SLOTS];
        for t in 0..n {
            let v = cell.vert[t];
            for i in 0..3 {
                deg[v.p[i] as usize] += 1;
                let u = v.a[i] as usize;
                assert!(u < n, "dangling edge");
                let w = cell.vert[u];
                let (x, y) = (v.p[next3(i)], v.p[prev3(i)]);
                let back = (0..3)
                    .filter(|&j| w.a[j] as usize == t && w.p[next3(j)] == y && w.p[prev3(j)] == x);
                assert_eq!(back.count(), 1, "edge {t}.{i} not mirrored");
                let j = v.back(i);
                assert_eq!(w.a[j] as usize, t, "back corner of {t}.{i}");
                assert_eq!(w.back(j), i, "back corner of the back corner");
            }
        }
        for (k, p) in cell.planes.iter().take(cell.n_planes).enumerate() {
            assert_eq!(p.degree, deg[k], "degree of plane {k}");
        }
    }

    /// Every vertex inside every half-space, every face vertex on its plane.
    fn check_structure<T: Real>(cell: &Cell<T>, tol: f64) {
        check_topology(cell);
        let l = cell.cutoff().to_f64();
        for f in cell.faces() {
            for p in cell.vertices() {
                let s = f.normal.dot(p).to_f64() - f.distance.to_f64();
                assert!(s <= tol * l, "vertex outside a face plane by {s}");
            }
        }
        // Euler: triangles of the dual = 2 F - 4.
        assert_eq!(cell.vertex_count(), 2 * cell.face_count() - 4);
    }

    /// The 26 neighbours of a simple cubic lattice of spacing 2 r.
    fn cubic<T: Real>(r: f64, c: [f64; 3]) -> Vec<Vec3<T>> {
        let mut out = Vec::new();
        for i in -1i32..=1 {
            for j in -1i32..=1 {
                for k in -1i32..=1 {
                    if (i, j, k) != (0, 0, 0) {
                        out.push(v(
                            c[0] + 2.0 * r * i as f64,
                            c[1] + 2.0 * r * j as f64,
                            c[2] + 2.0 * r * k as f64,
                        ));
                    }
                }
            }
        }
        out
    }

    fn cube_lattice<T: Real>(tol: f64, r: f64, c: [f64; 3]) {
        let mut cell = Cell::<T>::new();
        let nb = cubic::<T>(r, c);
        for tess in [Tessellation::Voronoi, Tessellation::Radical] {
            let radii = std::vec![T::c(r); nb.len()];
            cell.compute(
                tess,
                v(c[0], c[1], c[2]),
                T::c(r),
                &nb,
                &radii,
                &[],
                T::c(4.0 * r),
            )
            .unwrap();
            assert!(
                close(cell.volume().to_f64(), 8.0 * r * r * r, tol),
                "{:?}",
                cell.volume()
            );
            assert_eq!(cell.face_count(), 6);
            assert_eq!(cell.degenerate_cuts(), 0);
            assert!(close(cell.surface_area().to_f64(), 24.0 * r * r, tol));
            for f in cell.faces() {
                let FaceSource::Neighbour(k) = f.source else {
                    panic!("{:?}", f.source)
                };
                assert!(close(f.area.to_f64(), 4.0 * r * r, tol));
                // Face-sharing neighbours are the six at distance 2 r.
                let d = (nb[k] - v(c[0], c[1], c[2])).norm().to_f64();
                assert!(close(d, 2.0 * r, tol));
                assert!(close(f.distance.to_f64(), r, tol));
                let expect = f.normal * T::c(r);
                assert!((f.centroid - expect).norm().to_f64() < tol * r);
                assert_eq!(f.vertices, 4);
            }
            check_structure(&cell, 1e-5);
            assert!(close(
                cell.max_vertex_distance().to_f64(),
                3f64.sqrt() * r,
                tol
            ));
            assert!(!cell.touches_bound());
            // Security distance 2 sqrt(3) r < 4 r: complete.
            assert!(cell.is_complete(T::c(r)));
        }
    }

    // Small particles far from the origin: the coordinates are exactly
    // representable, so the differences are exact and the error is the
    // kernel's, relative to the cell size, not to the position.
    const SMALL: f64 = 1.0 / 8192.0;

    #[test]
    fn cube_lattice_f64() {
        cube_lattice::<f64>(1e-14, 1.0, [0.0; 3]);
        cube_lattice::<f64>(1e-14, SMALL, [0.25, -2.0, 5.0]);
        cube_lattice::<f64>(1e-14, 1e-9, [0.0; 3]);
    }

    #[test]
    fn cube_lattice_f32() {
        cube_lattice::<f32>(2e-6, 1.0, [0.0; 3]);
        cube_lattice::<f32>(2e-6, SMALL, [1.0 / 128.0, 0.0, -1.0 / 128.0]);
        // SI scale without overflow or underflow: 1 um and 1 km cells.
        cube_lattice::<f32>(2e-6, 1e-6, [0.0; 3]);
        cube_lattice::<f32>(2e-6, 1e3, [0.0; 3]);
    }

    fn fcc_bcc<T: Real>(tol: f64) {
        let a = 1.3;
        let mut cell = Cell::<T>::new();
        // fcc: cubic cell of side a, 4 sites; neighbours up to two shells.
        let mut fcc = Vec::new();
        let mut bcc = Vec::new();
        for i in -2i32..=2 {
            for j in -2i32..=2 {
                for k in -2i32..=2 {
                    let (x, y, z) = (i as f64 * a / 2.0, j as f64 * a / 2.0, k as f64 * a / 2.0);
                    if (i, j, k) != (0, 0, 0) && (i + j + k) % 2 == 0 {
                        fcc.push(v::<T>(x, y, z));
                    }
                    let same = (i % 2 == 0) == (j % 2 == 0) && (j % 2 == 0) == (k % 2 == 0);
                    if (i, j, k) != (0, 0, 0) && same {
                        bcc.push(v::<T>(x, y, z));
                    }
                }
            }
        }
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::ZERO,
            &fcc,
            &[],
            &[],
            T::c(2.0 * a),
        )
        .unwrap();
        // Rhombic dodecahedron: V = a^3 / 4, 12 rhombi of area sqrt(2) a^2 / 8.
        assert!(close(cell.volume().to_f64(), a * a * a / 4.0, tol));
        assert_eq!(cell.face_count(), 12);
        for f in cell.faces() {
            assert!(close(f.area.to_f64(), 2f64.sqrt() * a * a / 8.0, tol));
        }
        check_structure(&cell, 1e-5);
        assert!(cell.is_complete(T::ZERO));
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::ZERO,
            &bcc,
            &[],
            &[],
            T::c(2.0 * a),
        )
        .unwrap();
        // Truncated octahedron: V = a^3 / 2, 6 squares a^2 / 8 and 8
        // hexagons 3 sqrt(3) a^2 / 16.
        assert!(close(cell.volume().to_f64(), a * a * a / 2.0, tol));
        assert_eq!(cell.face_count(), 14);
        let (mut squares, mut hexagons) = (0, 0);
        for f in cell.faces() {
            if f.vertices == 4 {
                squares += 1;
                assert!(close(f.area.to_f64(), a * a / 8.0, tol));
            } else {
                hexagons += 1;
                assert_eq!(f.vertices, 6);
                assert!(close(
                    f.area.to_f64(),
                    3.0 * 3f64.sqrt() * a * a / 16.0,
                    tol
                ));
            }
        }
        assert_eq!((squares, hexagons), (6, 8));
        check_structure(&cell, 1e-5);
        assert_eq!(cell.degenerate_cuts(), 0);
    }

    #[test]
    fn fcc_bcc_f64() {
        fcc_bcc::<f64>(1e-14);
    }

    #[test]
    fn fcc_bcc_f32() {
        fcc_bcc::<f32>(2e-6);
    }

    /// Random spheres in a walled box; every cell computed from all others.
    pub(crate) struct Scene {
        pub(crate) centres: Vec<[f64; 3]>,
        pub(crate) radii: Vec<f64>,
        pub(crate) lo: [f64; 3],
        pub(crate) hi: [f64; 3],
    }

    pub(crate) fn random_scene(seed: u64, n: usize, poly: bool) -> Scene {
        let mut rng = Rng(seed);
        let lo = [0.0, -1.0, 2.0];
        let hi = [3.0, 1.5, 4.0];
        let mut centres = Vec::new();
        let mut radii = Vec::new();
        for _ in 0..n {
            let p = [
                lo[0] + (hi[0] - lo[0]) * rng.uniform(),
                lo[1] + (hi[1] - lo[1]) * rng.uniform(),
                lo[2] + (hi[2] - lo[2]) * rng.uniform(),
            ];
            centres.push(p);
            radii.push(if poly {
                0.05 + 0.2 * rng.uniform()
            } else {
                0.1
            });
        }
        Scene {
            centres,
            radii,
            lo,
            hi,
        }
    }

    pub(crate) fn scene_cell<T: Real>(
        cell: &mut Cell<T>,
        sc: &Scene,
        i: usize,
        tess: Tessellation,
        order: Option<&[usize]>,
    ) -> Vec<usize> {
        let ids: Vec<usize> = match order {
            Some(o) => o.iter().copied().filter(|&j| j != i).collect(),
            None => (0..sc.centres.len()).filter(|&j| j != i).collect(),
        };
        let c: Vec<Vec3<T>> = ids
            .iter()
            .map(|&j| {
                let p = sc.centres[j];
                v(p[0], p[1], p[2])
            })
            .collect();
        let r: Vec<T> = ids.iter().map(|&j| T::c(sc.radii[j])).collect();
        let p = sc.centres[i];
        cell.compute(
            tess,
            v(p[0], p[1], p[2]),
            T::c(sc.radii[i]),
            &c,
            &r,
            &box_walls::<T>(sc.lo, sc.hi),
            T::c(10.0),
        )
        .unwrap();
        ids
    }

    fn tiles_box<T: Real>(tess: Tessellation, poly: bool, tol: f64, area_tol: f64) {
        let sc = random_scene(7, 120, poly);
        let mut cell = Cell::<T>::new();
        let n = sc.centres.len();
        let mut total = 0.0;
        let mut areas = std::vec![std::vec![0.0f64; n]; n];
        for i in 0..n {
            let ids = scene_cell(&mut cell, &sc, i, tess, None);
            assert!(!cell.touches_bound());
            assert_eq!(cell.degenerate_cuts(), 0);
            check_structure(&cell, 1e-5);
            total += cell.volume().to_f64();
            let mut sum = Vec3::<f64>::ZERO;
            for f in cell.faces() {
                let nf = Vec3::new(
                    f.normal.x.to_f64(),
                    f.normal.y.to_f64(),
                    f.normal.z.to_f64(),
                );
                sum += nf * f.area.to_f64();
                if let FaceSource::Neighbour(k) = f.source {
                    areas[i][ids[k]] = f.area.to_f64();
                }
            }
            // A closed surface: sum of A n vanishes.
            assert!(sum.norm() <= area_tol * cell.surface_area().to_f64());
        }
        let vbox = (0..3).map(|k| sc.hi[k] - sc.lo[k]).product::<f64>();
        assert!(close(total, vbox, tol), "sum {total} box {vbox}");
        // The face between i and j has one area seen from both sides.
        for i in 0..n {
            for j in 0..i {
                assert!((areas[i][j] - areas[j][i]).abs() <= area_tol, "{i} {j}");
            }
        }
    }

    #[test]
    fn random_cells_tile_the_box_f64() {
        tiles_box::<f64>(Tessellation::Voronoi, false, 1e-13, 1e-13);
        tiles_box::<f64>(Tessellation::Radical, true, 1e-13, 1e-13);
    }

    #[test]
    fn random_cells_tile_the_box_f32() {
        tiles_box::<f32>(Tessellation::Voronoi, false, 1e-5, 2e-5);
        tiles_box::<f32>(Tessellation::Radical, true, 1e-5, 2e-5);
    }

    fn order_and_duplicates<T: Real>() {
        let sc = random_scene(11, 60, true);
        let mut a = Cell::<T>::new();
        let mut b = Cell::<T>::new();
        let n = sc.centres.len();
        let mut rng = Rng(5);
        for i in 0..n {
            let ids_a = scene_cell(&mut a, &sc, i, Tessellation::Radical, None);
            // A shuffled list with every neighbour listed twice.
            let mut order: Vec<usize> = (0..n).chain(0..n).collect();
            for k in (1..order.len()).rev() {
                order.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
            }
            let ids_b = scene_cell(&mut b, &sc, i, Tessellation::Radical, Some(&order));
            // Bitwise the same volume and faces.
            assert_eq!(a.volume(), b.volume());
            assert_eq!(a.face_count(), b.face_count());
            let mut fa: Vec<(usize, T)> = a
                .faces()
                .filter_map(|f| match f.source {
                    FaceSource::Neighbour(k) => Some((ids_a[k], f.area)),
                    _ => None,
                })
                .collect();
            let mut fb: Vec<(usize, T)> = b
                .faces()
                .filter_map(|f| match f.source {
                    FaceSource::Neighbour(k) => Some((ids_b[k], f.area)),
                    _ => None,
                })
                .collect();
            fa.sort_by_key(|x| x.0);
            fb.sort_by_key(|x| x.0);
            assert_eq!(fa, fb);
            // Of two copies, the one listed first has the face.
            for f in b.faces() {
                if let FaceSource::Neighbour(k) = f.source {
                    let first = ids_b.iter().position(|&j| j == ids_b[k]).unwrap();
                    assert_eq!(first, k);
                }
            }
        }
    }

    #[test]
    fn order_and_duplicate_independence_f64() {
        order_and_duplicates::<f64>();
    }

    #[test]
    fn order_and_duplicate_independence_f32() {
        order_and_duplicates::<f32>();
    }

    fn degenerate<T: Real>(tol: f64) {
        let r = 0.5;
        let mut cell = Cell::<T>::new();
        let nb = cubic::<T>(r, [0.0; 3]);
        // A wall on the plane of the +x face, a wall touching the particle on
        // the other side... the bisectors and the walls coincide.
        let walls = [
            wall::<T>([r, 0.0, 0.0], [-1.0, 0.0, 0.0]),
            wall::<T>([0.0, -r, 0.0], [0.0, 1.0, 0.0]),
        ];
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::c(r),
            &nb,
            &[],
            &walls,
            T::c(2.0),
        )
        .unwrap();
        assert!(close(cell.volume().to_f64(), 1.0, tol));
        assert_eq!(cell.face_count(), 6);
        assert_eq!(cell.degenerate_cuts(), 0);
        // A wall tilted by 1e-12 (f64) / 1e-6 (f32) against a face plane: the
        // volume changes by less than the tilt.
        let eps = if tol < 1e-10 { 1e-12 } else { 1e-6 };
        let tilted = [wall::<T>([r, 0.0, 0.0], [-1.0, eps, 0.0])];
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::c(r),
            &nb,
            &[],
            &tilted,
            T::c(2.0),
        )
        .unwrap();
        assert!((cell.volume().to_f64() - 1.0).abs() <= 4.0 * eps + tol);
        check_structure(&cell, 1e-5);
        // Neighbours whose planes are nearly those of the faces.
        let mut near = nb.clone();
        for k in 0..6 {
            let mut p = [0.0; 3];
            p[k / 2] = if k % 2 == 0 { 2.0 * r } else { -2.0 * r };
            p[(k / 2 + 1) % 3] += eps * (k as f64 + 1.0);
            near.push(v(p[0], p[1], p[2]));
        }
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::c(r),
            &near,
            &[],
            &[],
            T::c(2.0),
        )
        .unwrap();
        assert!((cell.volume().to_f64() - 1.0).abs() <= 8.0 * eps + tol);
        check_structure(&cell, 1e-5);
        assert_eq!(cell.degenerate_cuts(), 0);
        // Particle touching a wall, walls through vertices and edges.
        let with_walls = |cell: &mut Cell<T>, walls: &[Wall<T>]| {
            cell.compute(
                Tessellation::Voronoi,
                Vec3::ZERO,
                T::c(r),
                &nb,
                &[],
                walls,
                T::c(2.0),
            )
            .unwrap();
        };
        with_walls(
            &mut cell,
            &[
                wall::<T>([0.0, 0.0, -r], [0.0, 0.0, 1.0]),
                wall::<T>([r, r, 0.0], [-1.0, -1.0, 0.0]),
                wall::<T>([r, r, r], [-1.0, -1.0, -1.0]),
            ],
        );
        assert!(close(cell.volume().to_f64(), 1.0, tol));
        assert_eq!(cell.face_count(), 6);
        // A wall cutting the cube in half through the centre; the particle's
        // centre on the wall.
        with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])]);
        assert!(close(cell.volume().to_f64(), 0.5, tol));
        // Centre outside the wall: the cell is what lies inside.
        with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.25], [0.0, 0.0, 1.0])]);
        assert!(close(cell.volume().to_f64(), 0.25, tol));
        with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.5], [0.0, 0.0, 1.0])]);
        assert_eq!(cell.volume(), T::ZERO);
        with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.7], [0.0, 0.0, 1.0])]);
        assert!(cell.is_empty());
        assert_eq!(cell.volume(), T::ZERO);
        assert_eq!(cell.faces().count(), 0);
        // The particle itself in its neighbour list is ignored; a larger
        // coincident radical neighbour empties the cell, a smaller one is
        // ignored.
        let mut with_self = nb.clone();
        with_self.push(Vec3::ZERO);
        let mut radii = std::vec![T::c(r); with_self.len()];
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            T::c(r),
            &with_self,
            &radii,
            &[],
            T::c(2.0),
        )
        .unwrap();
        assert!(close(cell.volume().to_f64(), 1.0, tol));
        radii[26] = T::c(2.0 * r);
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            T::c(r),
            &with_self,
            &radii,
            &[],
            T::c(2.0),
        )
        .unwrap();
        assert!(cell.is_empty());
        radii[26] = T::c(0.5 * r);
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            T::c(r),
            &with_self,
            &radii,
            &[],
            T::c(2.0),
        )
        .unwrap();
        assert!(close(cell.volume().to_f64(), 1.0, tol));
        // A big neighbour engulfing a small particle: the radical plane lies
        // behind the centre; the cell is empty.
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            T::c(0.1),
            &[v(0.3, 0.0, 0.0)],
            &[T::c(1.0)],
            &box_walls::<T>([-1.0; 3], [1.0; 3]),
            T::c(2.0),
        )
        .unwrap();
        assert!(cell.is_empty());
        // Behind the centre but not engulfing: h = (0.09 + 0.01 - 0.16) / 0.6
        // = -0.1; the cell is the slab [-1, -0.1] of the box.
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            T::c(0.1),
            &[v(0.3, 0.0, 0.0)],
            &[T::c(0.4)],
            &box_walls::<T>([-1.0; 3], [1.0; 3]),
            T::c(2.0),
        )
        .unwrap();
        assert!(close(cell.volume().to_f64(), 4.0 * 0.9, tol));
        for f in cell.faces() {
            assert!(f.area.to_f64().is_finite() && f.centroid.is_finite());
        }
    }

    #[test]
    fn degenerate_f64() {
        degenerate::<f64>(1e-14);
    }

    #[test]
    fn degenerate_f32() {
        degenerate::<f32>(2e-6);
    }

    /// Jittered lattices: every vertex of the exact lattice is shared by 4
    /// (fcc: 6) or 8 (cubic) cells, so nearly every cut is nearly
    /// degenerate.
    fn jittered_lattices<T: Real>(tol: f64) {
        let mut cell = Cell::<T>::new();
        for (lattice, jitter) in [
            (0, 0.0),
            (0, 1e-15),
            (0, 1e-12),
            (0, 1e-9),
            (1, 0.0),
            (1, 1e-13),
            (1, 1e-7),
        ] {
            let mut rng = Rng(17 + lattice);
            let mut pts = Vec::new();
            let m = 5;
            for i in 0..m {
                for j in 0..m {
                    for k in 0..m {
                        if lattice == 1 && (i + j + k) % 2 == 1 {
                            continue;
                        }
                        let mut p = [i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5];
                        for c in p.iter_mut() {
                            *c += jitter * (rng.uniform() - 0.5);
                        }
                        pts.push(p);
                    }
                }
            }
            let walls = box_walls::<T>([0.0; 3], [m as f64; 3]);
            let all: Vec<Vec3<T>> = pts.iter().map(|p| v(p[0], p[1], p[2])).collect();
            let mut total = 0.0;
            let mut areas = std::vec![std::vec![0.0f64; pts.len()]; pts.len()];
            for (i, p) in all.iter().enumerate() {
                cell.compute(
                    Tessellation::Voronoi,
                    *p,
                    T::ZERO,
                    &all,
                    &[],
                    &walls,
                    T::c(3.0),
                )
                .unwrap();
                assert_eq!(
                    cell.degenerate_cuts(),
                    0,
                    "lattice {lattice} jitter {jitter}"
                );
                check_structure(&cell, 1e-5);
                total += cell.volume().to_f64();
                for f in cell.faces() {
                    if let FaceSource::Neighbour(k) = f.source {
                        areas[i][k] = f.area.to_f64();
                    }
                }
            }
            let vbox = (m * m * m) as f64;
            assert!(
                close(total, vbox, tol),
                "lattice {lattice} jitter {jitter}: {total}"
            );
            for i in 0..pts.len() {
                for j in 0..i {
                    assert!((areas[i][j] - areas[j][i]).abs() <= tol * 10.0, "{i} {j}");
                }
            }
        }
    }

    #[test]
    fn jittered_lattices_f64() {
        jittered_lattices::<f64>(1e-13);
    }

    #[test]
    fn jittered_lattices_f32() {
        jittered_lattices::<f32>(1e-5);
    }

    #[test]
    fn inconsistent_classification_is_repaired() {
        // Rounding could classify the cube's six vertices other than two
        // opposite corners as outside: the kept set is then two pieces and
        // the boundary two cycles. The cut keeps the piece with the
        // innermost vertex and removes the other; the result is still a
        // closed polyhedron.
        let mut cell = Cell::<f64>::new();
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &[], &[], &[], 1.0)
            .unwrap();
        cell.init_cube();
        let n = Vec3::new(1.0, 1.0, 1.0) * (1.0 / 3f64.sqrt());
        let pl = Plane {
            n,
            h: 0.0,
            d: 0.0,
            r: 0.0,
            source: 0,
            degree: 0,
            corners: 0,
        };
        for (t, s) in cell.s.iter_mut().take(8).enumerate() {
            *s = match t {
                0 => -1.0,
                7 => -0.5,
                _ => 1e-3 * (t as f64),
            };
        }
        cell.apply(&pl, 6).unwrap();
        assert_eq!(cell.degenerate_cuts(), 0);
        cell.finish();
        // Vertex 7 (+,+,+) went with the removed set: what remains is the
        // corner tetrahedron-like piece at (-,-,-) plus the new face.
        assert_eq!(cell.vertex_count(), 2 * cell.face_count() - 4);
        check_topology(&cell);
        assert!(cell.volume() > 0.0 && cell.volume() < 8.0);
        assert!(cell.vertices().all(|p| p.x < 0.9 || p.y < 0.9 || p.z < 0.9));
    }

    #[test]
    fn bound_and_completeness() {
        let mut cell = Cell::<f64>::new();
        // Alone: the cube of half-width cutoff, not complete.
        cell.compute(
            Tessellation::Voronoi,
            v(1.0, 2.0, 3.0),
            0.5,
            &[],
            &[],
            &[],
            1.5,
        )
        .unwrap();
        assert!(close(cell.volume(), 27.0, 1e-14));
        assert!(cell.touches_bound());
        assert!(!cell.is_complete(0.5));
        assert!(cell.faces().all(|f| f.source == FaceSource::Bound));
        // The six face neighbours of the cubic lattice only: a cube of side
        // 1, r_max = sqrt(3)/2, security distance sqrt(3) < 2.
        let six: Vec<Vec3<f64>> = cubic::<f64>(0.5, [0.0; 3])
            .into_iter()
            .filter(|p| p.norm() < 1.1)
            .collect();
        assert_eq!(six.len(), 6);
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &six, &[], &[], 2.0)
            .unwrap();
        assert!(close(cell.volume(), 1.0, 1e-14));
        assert!(close(cell.security_distance(0.5), 3f64.sqrt(), 1e-14));
        assert!(cell.is_complete(0.5));
        // With a cutoff below the security distance it is not.
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &six, &[], &[], 1.5)
            .unwrap();
        assert!(!cell.is_complete(0.5));
        // Radical: larger unlisted particles need a longer list.
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            0.5,
            &six,
            &[0.5; 6],
            &[],
            2.0,
        )
        .unwrap();
        let r = 3f64.sqrt() / 2.0;
        assert!(close(cell.security_distance(0.5), 2.0 * r, 1e-14));
        let big: f64 = 1.0;
        let expect = r + (r * r + big * big - 0.25).sqrt();
        assert!(close(cell.security_distance(big), expect, 1e-14));
        assert!(!cell.is_complete(big));
    }

    #[test]
    fn errors() {
        let mut cell = Cell::<f64>::new();
        let ok = [v::<f64>(1.0, 0.0, 0.0)];
        assert_eq!(
            cell.compute(
                Tessellation::Voronoi,
                v(f64::NAN, 0.0, 0.0),
                0.5,
                &ok,
                &[],
                &[],
                1.0
            ),
            Err(Error::NonFinite)
        );
        assert!(cell.is_empty());
        assert_eq!(
            cell.compute(
                Tessellation::Voronoi,
                Vec3::ZERO,
                0.5,
                &[v(f64::INFINITY, 0.0, 0.0)],
                &[],
                &[],
                1.0
            ),
            Err(Error::NonFinite)
        );
        assert_eq!(
            cell.compute(
                Tessellation::Radical,
                Vec3::ZERO,
                -0.5,
                &ok,
                &[0.5],
                &[],
                1.0
            ),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            cell.compute(
                Tessellation::Radical,
                Vec3::ZERO,
                0.5,
                &ok,
                &[-0.5],
                &[],
                1.0
            ),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &ok, &[], &[], 0.0),
            Err(Error::OutOfDomain)
        );
        // A starting cube whose volume would overflow.
        assert_eq!(
            cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &ok, &[], &[], 2e102),
            Err(Error::OutOfDomain)
        );
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 5e101)
            .unwrap();
        assert!(cell.volume().is_finite() && cell.touches_bound());
        let mut small = Cell::<f32>::new();
        assert_eq!(
            small.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 1e12),
            Err(Error::OutOfDomain)
        );
        small
            .compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 8e11)
            .unwrap();
        assert!(small.volume().is_finite() && small.surface_area().is_finite());
        assert_eq!(
            cell.compute(Tessellation::Radical, Vec3::ZERO, 0.5, &ok, &[], &[], 1.0),
            Err(Error::Inconsistent)
        );
        assert_eq!(
            cell.compute(
                Tessellation::Voronoi,
                Vec3::ZERO,
                0.5,
                &ok,
                &[],
                &[wall([0.0; 3], [0.0; 3])],
                1.0
            ),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            cell.compute_with(
                Tessellation::Voronoi,
                Vec3::ZERO,
                0.5,
                3,
                |_| None,
                &[],
                1.0
            ),
            Err(Error::Inconsistent)
        );
        assert_eq!(cell.volume(), 0.0);
        assert_eq!(cell.faces().count(), 0);
    }

    #[test]
    fn extreme_radii_stay_ordered() {
        // Radii far beyond the cutoff's scale (their squares overflow f32 in
        // units of the cutoff): equal ones still give the bisector, a larger
        // coincident one still empties the cell; nothing is NaN.
        // 3e38 / 0.5 overflows f32.
        let mut cell = Cell::<f32>::new();
        let nb: Vec<Vec3<f32>> = cubic::<f32>(0.125, [0.0; 3]);
        let big = 3e38f32;
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            big,
            &nb,
            &std::vec![big; 26],
            &[],
            0.5,
        )
        .unwrap();
        assert!((cell.volume() - 0.015625).abs() < 1e-7, "{}", cell.volume());
        assert_eq!(cell.face_count(), 6);
        let mut radii = std::vec![0.125f32; 26];
        radii[0] = big;
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            0.125,
            &nb,
            &radii,
            &[],
            0.5,
        )
        .unwrap();
        assert!(cell.is_empty());
    }

    #[test]
    fn capacity() {
        // 200 neighbours on a sphere: every one would be a face.
        let mut pts = Vec::new();
        let k = 200;
        for i in 0..k {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / k as f64;
            let t = i as f64 * 2.399_963_229_728_653;
            let s = (1.0 - z * z).sqrt();
            pts.push(v::<f64>(s * t.cos(), s * t.sin(), z));
        }
        let mut cell = Cell::<f64>::new();
        assert_eq!(
            cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &pts, &[], &[], 1.0),
            Err(Error::Capacity)
        );
        assert!(cell.is_empty());
        // 120 fit.
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            0.0,
            &pts[..120],
            &[],
            &[],
            1.0,
        )
        .unwrap();
        assert!(cell.face_count() >= 100, "{}", cell.face_count());
        check_structure(&cell, 1e-9);
    }

    #[test]
    fn many_inputs_beyond_the_sorted_set() {
        // 2000 random neighbours; the nearest 256 are sorted, the rest tried
        // after. The cell must equal the one from the 300 nearest alone.
        let mut rng = Rng(3);
        let mut pts: Vec<Vec3<f64>> = (0..2000)
            .map(|_| {
                v(
                    rng.uniform() * 2.0 - 1.0,
                    rng.uniform() * 2.0 - 1.0,
                    rng.uniform() * 2.0 - 1.0,
                )
            })
            .collect();
        let mut cell = Cell::<f64>::new();
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &pts, &[], &[], 2.0)
            .unwrap();
        let v_all = cell.volume();
        pts.sort_by(|a, b| a.norm().partial_cmp(&b.norm()).unwrap());
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            0.0,
            &pts[..300],
            &[],
            &[],
            2.0,
        )
        .unwrap();
        assert!(close(cell.volume(), v_all, 1e-13));
        assert!(cell.is_complete(0.0));
    }

    /// The polygon vertex counts of lattice cells whose vertices are shared
    /// by more than three faces: the rhombi of the fcc cell have 4 corners
    /// (6 vertices meet 4 faces there), the cube of the cubic lattice with
    /// its 26 neighbours 4, the bcc cell's squares 4 and hexagons 6.
    fn polygon_vertices<T: Real>() {
        let a = 1.3;
        let mut fcc = Vec::new();
        for i in -2i32..=2 {
            for j in -2i32..=2 {
                for k in -2i32..=2 {
                    if (i, j, k) != (0, 0, 0) && (i + j + k) % 2 == 0 {
                        let h = a / 2.0;
                        fcc.push(v::<T>(i as f64 * h, j as f64 * h, k as f64 * h));
                    }
                }
            }
        }
        let mut cell = Cell::<T>::new();
        for cutoff in [2.0 * a, 1.1 * a, 40.0 * a] {
            cell.compute(
                Tessellation::Voronoi,
                Vec3::ZERO,
                T::ZERO,
                &fcc,
                &[],
                &[],
                T::c(cutoff),
            )
            .unwrap();
            assert_eq!(cell.face_count(), 12);
            for f in cell.faces() {
                assert_eq!(f.vertices, 4, "fcc rhombus, cutoff {cutoff}");
            }
        }
        // Cubic lattice with 26 neighbours: the edge and corner neighbours'
        // planes touch the cube along its edges and at its corners.
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::ZERO,
            &cubic::<T>(0.5, [0.0; 3]),
            &[],
            &[],
            T::c(2.0),
        )
        .unwrap();
        assert_eq!(cell.face_count(), 6);
        assert!(cell.faces().all(|f| f.vertices == 4));
    }

    #[test]
    fn polygon_vertex_counts_f64() {
        polygon_vertices::<f64>();
    }

    #[test]
    fn polygon_vertex_counts_f32() {
        polygon_vertices::<f32>();
    }

    /// A cutoff far larger than the cell: the cell must still be the true
    /// one to the precision of an ordinary cutoff, or be reported
    /// incomplete; never a wrong cell reported complete. Up to the cutoffs
    /// `exact` the cell must be complete; beyond (where the squared
    /// distances in units of the cutoff underflow) it may be incomplete.
    fn huge_cutoffs<T: Real>(tol: f64, cutoffs: &[f64], exact: f64) {
        let six: Vec<Vec3<T>> = cubic::<T>(0.5, [0.0; 3])
            .into_iter()
            .filter(|p| p.norm().to_f64() < 1.1)
            .collect();
        // The same cell shifted off the origin and rotated a little, so
        // that no coordinate is exact.
        let sc = random_scene(21, 80, true);
        let mut cell = Cell::<T>::new();
        let mut reference = Cell::<T>::new();
        for &cutoff in cutoffs {
            cell.compute(
                Tessellation::Voronoi,
                Vec3::ZERO,
                T::c(0.5),
                &six,
                &[],
                &[],
                T::c(cutoff),
            )
            .unwrap();
            assert!(
                !cell.is_complete(T::c(0.5)) || close(cell.volume().to_f64(), 1.0, tol),
                "cutoff {cutoff}: complete with V = {}",
                cell.volume().to_f64()
            );
            assert!(
                cell.is_complete(T::c(0.5)) || cutoff > exact,
                "cutoff {cutoff}: incomplete"
            );
            assert!(!cell.is_complete(T::c(0.5)) || cell.faces().all(|f| f.vertices == 4));
            assert_eq!(cell.cutoff().to_f64(), T::c(cutoff).to_f64());
            for i in [3usize, 17, 40] {
                scene_cell(&mut reference, &sc, i, Tessellation::Radical, None);
                let v_ref = reference.volume().to_f64();
                let ids: Vec<usize> = (0..sc.centres.len()).filter(|&j| j != i).collect();
                let c: Vec<Vec3<T>> = ids
                    .iter()
                    .map(|&j| v(sc.centres[j][0], sc.centres[j][1], sc.centres[j][2]))
                    .collect();
                let r: Vec<T> = ids.iter().map(|&j| T::c(sc.radii[j])).collect();
                let p = sc.centres[i];
                cell.compute(
                    Tessellation::Radical,
                    v(p[0], p[1], p[2]),
                    T::c(sc.radii[i]),
                    &c,
                    &r,
                    &box_walls::<T>(sc.lo, sc.hi),
                    T::c(cutoff),
                )
                .unwrap();
                assert!(
                    !cell.is_complete(T::c(0.25)) || close(cell.volume().to_f64(), v_ref, tol),
                    "cutoff {cutoff}, cell {i}: complete with V = {} against {v_ref}",
                    cell.volume().to_f64()
                );
                assert!(
                    cell.is_complete(T::c(0.25)) || cutoff > exact,
                    "cutoff {cutoff}: incomplete"
                );
            }
        }
    }

    #[test]
    fn huge_cutoffs_f64() {
        huge_cutoffs::<f64>(1e-13, &[10.0, 1e3, 1e6, 1e13, 1e30, 1e60, 1e100], 1e100);
    }

    #[test]
    fn huge_cutoffs_f32() {
        huge_cutoffs::<f32>(2e-5, &[10.0, 1e2, 1e4, 1e6, 1e9, 5e11], 5e11);
    }

    /// Every neighbour listed many times, so that more than 256 candidates
    /// reach the starting cube: the same cell and faces as the list without
    /// repeats, and no face of zero area.
    fn repeated<T: Real>() {
        let sc = random_scene(13, 60, true);
        let mut a = Cell::<T>::new();
        let mut b = Cell::<T>::new();
        let n = sc.centres.len();
        let mut rng = Rng(9);
        for i in 0..n {
            let ids_a = scene_cell(&mut a, &sc, i, Tessellation::Radical, None);
            let mut order: Vec<usize> = (0..12).flat_map(|_| 0..n).collect();
            for k in (1..order.len()).rev() {
                order.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
            }
            let ids_b = scene_cell(&mut b, &sc, i, Tessellation::Radical, Some(&order));
            let s = b.surface_area().to_f64();
            for f in b.faces() {
                assert!(
                    f.area.to_f64() > 1e-12 * s,
                    "cell {i}: face {f:?} of S = {s}"
                );
            }
            assert_eq!(a.volume(), b.volume(), "cell {i}");
            assert_eq!(a.face_count(), b.face_count(), "cell {i}");
            let key = |ids: &[usize], f: Face<T>| match f.source {
                FaceSource::Neighbour(k) => (0, ids[k], f.area.to_f64().to_bits()),
                FaceSource::Wall(k) => (1, k, f.area.to_f64().to_bits()),
                FaceSource::Bound => (2, 0, f.area.to_f64().to_bits()),
            };
            let mut fa: Vec<_> = a.faces().map(|f| key(&ids_a, f)).collect();
            let mut fb: Vec<_> = b.faces().map(|f| key(&ids_b, f)).collect();
            fa.sort();
            fb.sort();
            assert_eq!(fa, fb, "cell {i}");
        }
    }

    #[test]
    fn repeated_neighbours_beyond_the_sorted_set_f64() {
        repeated::<f64>();
    }

    #[test]
    fn repeated_neighbours_beyond_the_sorted_set_f32() {
        repeated::<f32>();
    }
}
