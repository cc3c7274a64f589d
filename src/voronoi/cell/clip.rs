//! Clipping the polyhedron by one half-space: the starting cube, the
//! signed distances of all vertices, the connected removed set and its
//! repair, the walk around its boundary and the replacement of the removed
//! vertices by the new face.

use super::{
    fmax, fmin, next3, prev3, Cell, Plane, Vertex, BOUND, FREE, KEPT, MAX_FACES, MAX_VERTICES,
    PLANE_MASK, REACHED, REMOVED, SLOTS,
};
use crate::error::Error;
use crate::real::Real;
use crate::vector::Vec3;

#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Edge<T> {
    /// Position of the new vertex on this edge.
    pub(super) pos: Vec3<T>,
    /// The edge is `x -> y` in the removed vertex.
    pub(super) x: u8,
    pub(super) y: u8,
    /// The kept vertex across the edge, and its corner facing the edge.
    pub(super) kept: u8,
    pub(super) kept_corner: u8,
    /// Where the new vertex goes.
    pub(super) slot: u8,
}

impl<T: Real> Cell<T> {
    pub(super) fn set_empty(&mut self) {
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
    pub(super) fn init_cube(&mut self) {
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
    pub(super) fn cut(&mut self, pl: &Plane<T>) -> Result<bool, Error> {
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
    pub(super) fn apply(&mut self, pl: &Plane<T>, imax: u8) -> Result<bool, Error> {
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
    pub(super) fn pos(&self, t: usize) -> Vec3<T> {
        let t = t & 0xff;
        Vec3::new(self.px[t], self.py[t], self.pz[t])
    }

    #[inline(always)]
    pub(super) fn set_pos(&mut self, t: usize, p: Vec3<T>) {
        let t = t & 0xff;
        self.px[t] = p.x;
        self.py[t] = p.y;
        self.pz[t] = p.z;
    }

    /// `r2max` and `far`, the farthest vertex: the largest squared
    /// distance in a branch-free pass, then its index.
    pub(super) fn bounds(&mut self) {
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
    pub(super) fn boundary(&self, len: usize) -> Option<(usize, (usize, usize))> {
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
    pub(super) fn walk(&mut self, n: usize, count: usize, start: (usize, usize)) -> Option<usize> {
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
    pub(super) fn fill_holes(&mut self, n: usize, mut len: usize, imin: u8) -> usize {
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
    pub(super) fn replace(
        &mut self,
        n: usize,
        len: usize,
        l: usize,
        pl: &Plane<T>,
    ) -> Result<(), Error> {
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
}
