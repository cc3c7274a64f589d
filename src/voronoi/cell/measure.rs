//! What is read off a built cell: face areas and centroids, the volume,
//! the error weights of the linearisation, the faces, the particle's own
//! volume gradient, the security distance and the completeness check, and
//! the accessors.

use super::{
    fmax, next3, prev3, Cell, Face, FaceSource, Plane, Tessellation, BOUND, MAX_FACES,
    MAX_VERTICES, PLANE_MASK,
};
use crate::real::Real;
use crate::vector::Vec3;

impl<T: Real> Cell<T> {
    /// A vertex, and the corner of the face there, on every face.
    pub(super) fn first_vertices(&self) -> [(u8, u8); MAX_FACES] {
        let mut first = [(0u8, 0u8); MAX_FACES];
        // SAFETY: the vertices below `n_vert` are written.
        for (t, v) in unsafe { self.vert.init(self.n_vert.min(MAX_VERTICES)) }
            .iter()
            .enumerate()
        {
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
    pub(super) fn finish(&mut self) {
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
            // SAFETY: planes below `n_planes` are written (`init_cube`,
            // `replace`).
            let pl = unsafe { self.planes.get(k) };
            if pl.degree == 0 {
                self.area.set(k, T::ZERO);
                self.centroid.set(k, Vec3::ZERO);
                continue;
            }
            let o = pl.n * pl.h;
            let (t0, i0) = first[k];
            let (mut t, mut i) = (t0 as usize, i0 as usize);
            // SAFETY: the walk around a live face (here and in the loop)
            // visits vertices of the cell, below `n_vert`: written.
            let mut wt = unsafe { self.pos(t) } - o;
            let (mut area, mut moment, mut sum) = (T::ZERO, Vec3::ZERO, Vec3::ZERO);
            let mut corners = 0u16;
            for _ in 0..pl.degree {
                // SAFETY: see `wt`.
                let v = unsafe { self.vert.get(t & 0xff) };
                let e = next3(i);
                let u = v.a[e & 3] as usize;
                // SAFETY: see `wt`.
                let wu = unsafe { self.pos(u) } - o;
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
            self.centroid.set(k, (o + w) * l);
            // SAFETY: `k < n_planes`, as `pl`.
            unsafe { self.planes.get_mut(k) }.corners = corners;
            let a = fmax(area, T::ZERO) * l * l;
            self.area.set(k, a);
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
        // SAFETY: `vertex_count` is `n_vert` or 0, and vertices below
        // `n_vert` are written.
        (0..self.vertex_count()).map(move |t| unsafe { self.pos(t) } * l)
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
            // SAFETY: the cell is not empty, so `finish` wrote the areas
            // and centroids of the planes below `n_planes`.
            let (area, centroid) = unsafe { (self.area.get(k), self.centroid.get(k)) };
            if pl.source == BOUND {
                own += pl.n * area;
            } else if pl.d > T::ZERO {
                // area in m^2, d in units of L: A / d in m^2 / L.
                let kd = area / pl.d;
                own += centroid * kd;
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
            // SAFETY: planes below `n_planes` are written.
            let pl = unsafe { self.planes.get(k) };
            self.weight.set(k, T::ZERO);
            self.extent.set(k, T::ZERO);
            if pl.degree == 0 {
                continue;
            }
            let (t0, i0) = first[k];
            let (mut t, mut i) = (t0 as usize, i0 as usize);
            // SAFETY: the cell is not empty, so `finish` wrote the
            // centroids below `n_planes`.
            let c = unsafe { self.centroid.get(k) } * (T::ONE / l);
            let (mut w, mut rho2) = (T::ZERO, T::ZERO);
            // SAFETY: the walk around a live face (here and in the loop)
            // visits vertices of the cell, below `n_vert`, and their
            // planes, below `n_planes`: all written.
            let mut pt = unsafe { self.pos(t) };
            for _ in 0..pl.degree {
                // SAFETY: see `pt`.
                let (v, pu, other) = unsafe {
                    let v = self.vert.get(t & 0xff);
                    let u = v.a[next3(i) & 3] as usize;
                    let other = self.planes.get(v.p[prev3(i) & 3] as usize & PLANE_MASK).n;
                    (v, self.pos(u), other)
                };
                let e = next3(i);
                let u = v.a[e & 3] as usize;
                // The edge t -> u lies between this face and the face at
                // corner prev3(i) of t. l (1 + |c|) / sin = sqrt(l^2 (1 +
                // |c|)^2 / (1 - c^2)).
                let cos = pl.n.dot(other).abs();
                let l2 = (pu - pt).norm_squared();
                let f = T::ONE + cos;
                w += (l2 * f * f / fmax(T::ONE - cos * cos, floor)).sqrt();
                rho2 = fmax(rho2, (pt - c).norm_squared());
                i = next3(v.back(e));
                t = u;
                pt = pu;
            }
            self.weight.set(k, w * l);
            self.extent.set(k, rho2.sqrt() * l);
        }
        self.weights = 1;
    }

    pub(super) fn live_planes(&self) -> impl Iterator<Item = (usize, Plane<T>)> + '_ {
        // SAFETY: the planes below `n_planes` are written (`init_cube`,
        // `replace`; `set_empty` and `Cell::new` set `n_planes = 0`).
        unsafe { self.planes.init(self.n_planes.min(MAX_FACES)) }
            .iter()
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
                // SAFETY: the cell is valid and not empty (`filter` above),
                // so `finish` wrote the areas and centroids of the planes
                // below `n_planes`.
                area: unsafe { self.area.get(k & PLANE_MASK) },
                // SAFETY: as `area`.
                centroid: unsafe { self.centroid.get(k & PLANE_MASK) },
                normal: p.n,
                distance: p.h * l,
                centre_distance: p.d * l,
                neighbour_radius: p.r * l,
                edge_weight: if self.weights == 1 {
                    // SAFETY: `weights == 1`: `compute_error_weights` wrote
                    // the slots below `n_planes`.
                    unsafe { self.weight.get(k & PLANE_MASK) }
                } else {
                    T::ZERO
                },
                extent: if self.weights == 1 {
                    // SAFETY: as `edge_weight`.
                    unsafe { self.extent.get(k & PLANE_MASK) }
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
