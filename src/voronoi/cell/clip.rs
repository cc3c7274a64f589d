//! Clipping the polyhedron by one half-space: the starting cube, the
//! signed distances of all vertices, the connected removed set and its
//! repair, the walk around its boundary and the replacement of the removed
//! vertices by the new face.

use super::{
    fmax, fmin, next3, prev3, Cell, Edge, Plane, Slots, Vertex, BOUND, FREE, KEPT, MAX_FACES,
    MAX_VERTICES, PLANE_MASK, REACHED, REMOVED, SLOTS,
};
use crate::error::Error;
use crate::real::Real;
use crate::vector::Vec3;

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
        for (k, p) in self.planes.uninit_mut().iter_mut().take(6).enumerate() {
            let sign = if k % 2 == 0 { T::ONE } else { -T::ONE };
            let mut n = Vec3::ZERO;
            match k / 2 {
                0 => n.x = sign,
                1 => n.y = sign,
                _ => n.z = sign,
            }
            p.write(Plane {
                n,
                h: T::ONE,
                d: T::ZERO,
                r: T::ZERO,
                source: BOUND,
                degree: 4,
                corners: 4,
            });
        }
        for id in 0..8 {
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
            self.vert.set(id, Vertex { p, a });
            self.px.set(id, coord(b[0]));
            self.py.set(id, coord(b[1]));
            self.pz.set(id, coord(b[2]));
        }
        self.far = 0;
        // Back corners: the neighbour across the edge opposite the plane of
        // axis k has its own plane of axis k at the corner facing back.
        for id in 0..8 {
            // SAFETY: vertices 0 to 7 were written just above, and every
            // `a[i]` is one of them.
            unsafe {
                let v = self.vert.get(id);
                for i in 0..3 {
                    let w = self.vert.get(v.a[i] as usize);
                    let j = (0..3).find(|&j| w.p[j] / 2 == v.p[i] / 2).unwrap_or(0);
                    self.vert.get_mut(id).link(i, v.a[i], j);
                }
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
        // SAFETY: the vertices below `n_vert` are written (`init_cube`,
        // `replace`).
        let (px, py, pz) = unsafe { (self.px.init(n), self.py.init(n), self.pz.init(n)) };
        let coords = px.iter().zip(py.iter()).zip(pz.iter());
        for (d, ((&x, &y), &z)) in self.s.uninit_mut().iter_mut().zip(coords) {
            d.write(nx * x + ny * y + nz * z - h);
        }
        // SAFETY: the first `n` distances were written just above.
        let s = unsafe { self.s.init(n) };
        // Two running maxima halve the dependency chain.
        let (mut m0, mut m1) = (-T::MAX, -T::MAX);
        for d in s.chunks_exact(2) {
            m0 = fmax(m0, d[0]);
            m1 = fmax(m1, d[1]);
        }
        if let [d] = s.chunks_exact(2).remainder() {
            m0 = fmax(m0, *d);
        }
        let smax = fmax(m0, m1);
        if smax <= tol {
            return Ok(false);
        }
        let imax = s.iter().position(|&d| d == smax).unwrap_or(0);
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
            // SAFETY: the removed set holds vertices below `n_vert`, which
            // are written.
            let v = unsafe { self.vert.get(t) };
            for i in 0..3 {
                // Branch-free: append u unconditionally and advance the
                // length only when it is outside and new.
                let u = v.a[i] as usize;
                let removed = self.mark[u] == REMOVED;
                // SAFETY: `u`, a neighbour of a vertex, is below `n_vert`,
                // whose distances `cut` wrote.
                let outside = unsafe { self.s.get(u) } > tol;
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
            // SAFETY: `cut` wrote the first `n` distances.
            for (t, &st) in unsafe { self.s.init(n) }.iter().enumerate() {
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
    ///
    /// # Safety
    /// Vertex `t & 0xff` was written ([`Cell::set_pos`]; every vertex
    /// below `n_vert` is).
    #[inline(always)]
    pub(super) unsafe fn pos(&self, t: usize) -> Vec3<T> {
        let t = t & 0xff;
        // SAFETY: the slot is written (the caller's guarantee).
        unsafe { Vec3::new(self.px.get(t), self.py.get(t), self.pz.get(t)) }
    }

    #[inline(always)]
    pub(super) fn set_pos(&mut self, t: usize, p: Vec3<T>) {
        let t = t & 0xff;
        self.px.set(t, p.x);
        self.py.set(t, p.y);
        self.pz.set(t, p.z);
    }

    /// `r2max` and `far`, the farthest vertex: the largest squared
    /// distance in a branch-free pass, then its index.
    pub(super) fn bounds(&mut self) {
        let n = self.n_vert.min(MAX_VERTICES);
        let mut r2 = T::ZERO;
        // SAFETY: the vertices below `n_vert` are written.
        let (px, py, pz) = unsafe { (self.px.init(n), self.py.init(n), self.pz.init(n)) };
        for (d, ((&x, &y), &z)) in self
            .s
            .uninit_mut()
            .iter_mut()
            .zip(px.iter().zip(py.iter()).zip(pz.iter()))
        {
            let d = *d.write(x * x + y * y + z * z);
            r2 = fmax(r2, d);
        }
        // SAFETY: the first `n` squared distances were written just above.
        let s = unsafe { self.s.init(n) };
        self.far = s.iter().position(|&d| d == r2).unwrap_or(0);
        self.r2max = r2;
    }

    /// The number of boundary edges of the removed set `list[..len]` and
    /// the first of them, or `None` when there is none.
    pub(super) fn boundary(&self, len: usize) -> Option<(usize, (usize, usize))> {
        let mut count = 0usize;
        let mut start = None;
        for k in 0..len {
            let t = self.list[k & 0xff] as usize;
            // SAFETY: the removed set holds written vertices.
            let v = unsafe { self.vert.get(t) };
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
            // SAFETY: `t` (removed) and `u` (its neighbour) are vertices
            // below `n_vert`: written, with the distances `cut` wrote.
            let (v, st, su, pt, pu) = unsafe {
                let v = self.vert.get(t & 0xff);
                let u = v.a[i & 3] as usize;
                (
                    v,
                    self.s.get(t & 0xff),
                    self.s.get(u),
                    self.pos(t),
                    self.pos(u),
                )
            };
            let u = v.a[i & 3] as usize;
            let den = st - su;
            let g = if den > T::ZERO {
                fmin(fmax(-su / den, T::ZERO), T::ONE)
            } else {
                T::ZERO
            };
            self.edges.set(
                l & 0xff,
                Edge {
                    pos: pu + (pt - pu) * g,
                    x: v.p[next3(i) & 3],
                    y: v.p[prev3(i) & 3],
                    kept: u as u8,
                    kept_corner: v.back(i) as u8,
                    slot: 0,
                },
            );
            l += 1;
            // Turn around plane y (at corner prev3(i) of t) through removed
            // vertices to the next boundary edge, which leaves y: the edge
            // opposite corner next3(i) here, next3(j) in a vertex entered
            // through its corner j.
            let mut c = t;
            let mut e = next3(i);
            let mut steps = 0usize;
            loop {
                // SAFETY: `c` is a removed vertex, below `n_vert`.
                let w = unsafe { self.vert.get(c & 0xff) };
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
                // SAFETY: `t` is a vertex below `n_vert` (reached through
                // edges from `imin`).
                let u = unsafe { self.vert.get(t) }.a[i] as usize;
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
                // SAFETY: removed vertices are below `n_vert`, and their
                // planes are live slots below `n_planes`: both written.
                let deg = unsafe {
                    let p = self.vert.get(t).p[i] as usize;
                    &mut self.planes.get_mut(p & PLANE_MASK).degree
                };
                *deg = deg.saturating_sub(1);
                if *deg == 0 {
                    // SAFETY: as above.
                    let p = unsafe { self.vert.get(t) }.p[i];
                    self.free[self.n_free & PLANE_MASK] = p;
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
        self.planes.set(
            q,
            Plane {
                degree: l as u16,
                ..*pl
            },
        );
        // The slot of new vertex k: a removed one while they last, then
        // new ones at the end.
        for k in 0..l {
            // SAFETY: `walk` wrote the first `l` edges.
            unsafe { self.edges.get_mut(k & 0xff) }.slot = if k < len {
                self.list[k & 0xff]
            } else {
                (n + k - len) as u8
            };
        }
        let slot = |edges: &Slots<Edge<T>, SLOTS>, k: usize| {
            // SAFETY: called with `k < l`, an edge `walk` wrote.
            unsafe { edges.get(k & 0xff) }.slot as usize
        };
        // New vertex k is (q, x_k, y_k): across its edge opposite corner 0
        // the kept vertex, opposite corner 1 (edge y_k -> q) the next new
        // vertex, which has that edge opposite its corner 2, and vice versa.
        const NEW_BACKS: u8 = (2 << 2) | (1 << 4);
        for k in 0..l {
            // SAFETY: `k < l`, an edge `walk` wrote.
            let e = unsafe { self.edges.get(k & 0xff) };
            let sk = e.slot as usize;
            let next = slot(&self.edges, if k + 1 == l { 0 } else { k + 1 });
            let prev = slot(&self.edges, if k == 0 { l - 1 } else { k - 1 });
            self.vert.set(
                sk,
                Vertex {
                    p: [q as u8, e.x, e.y, NEW_BACKS | (e.kept_corner & 3)],
                    a: [e.kept, next as u8, prev as u8, 0],
                },
            );
            self.set_pos(sk, e.pos);
            self.mark[sk] = KEPT;
            // SAFETY: `x` and `y` are live planes (below `n_planes`) and
            // `kept` a kept vertex (below `n_vert`) of the cell before the
            // cut: all written.
            unsafe {
                self.planes.get_mut(e.x as usize & PLANE_MASK).degree += 1;
                self.planes.get_mut(e.y as usize & PLANE_MASK).degree += 1;
                self.vert
                    .get_mut(e.kept as usize)
                    .link(e.kept_corner as usize, sk as u8, 0);
            }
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
            // SAFETY: `m < end <= n`: a vertex of the cell (kept or new),
            // written.
            let (v, pm) = unsafe { (self.vert.get(m), self.pos(m)) };
            self.vert.set(h, v);
            self.set_pos(h, pm);
            if self.far == m {
                self.far = h;
            }
            self.mark[h] = KEPT;
            self.mark[m] = FREE;
            end -= 1;
            for j in 0..3 {
                let nb = v.a[j] as usize;
                // SAFETY: a neighbour of a vertex of the cell is one too,
                // written.
                unsafe { self.vert.get_mut(nb) }.a[v.back(j) & 3] = h as u8;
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
