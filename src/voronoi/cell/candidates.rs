//! Candidate planes: each input validated and turned into the half-space
//! it gives (bisector, radical plane or wall), the total order in which
//! they are clipped (nearest plane first, ties broken by normal and input
//! index), and the gathering and bucket sort of the nearest ones.

use super::{Cand, Cell, Key, Plane, Slots, Tessellation, BUCKETS, MAX_SORTED};
use crate::error::{finite_vec, non_negative, Error};
use crate::geometry::Wall;
use crate::real::Real;
use crate::vector::Vec3;

/// The inputs of one computation, and the plane each one gives.
pub(super) struct Inputs<'a, T, F> {
    pub(super) tessellation: Tessellation,
    pub(super) centre: Vec3<T>,
    pub(super) radius: T,
    pub(super) inv: T,
    pub(super) count: usize,
    pub(super) neighbour: F,
    pub(super) walls: &'a [Wall<T>],
    /// Set when a neighbour distinct from the particle was too near to be
    /// resolved in the units of the pass.
    pub(super) unresolved: core::cell::Cell<bool>,
}

impl<T: Real> Cand<T> {
    /// The half-space `n . x <= h`. A coincident neighbour that empties the
    /// cell (`key = -T::MAX`) gets `h = -T::MAX`, which the first cut turns
    /// into an empty cell.
    #[inline]
    pub(super) fn plane(&self) -> Plane<T> {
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
    pub(super) fn normal(&self) -> Vec3<T> {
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

/// [`cand_order`] of the candidates of two keys, by the keys first.
///
/// # Safety
/// The slots `a.slot` and `b.slot` of `cand` are written.
#[inline]
unsafe fn key_order<T: Real>(
    a: &Key<T>,
    b: &Key<T>,
    cand: &Slots<Cand<T>, MAX_SORTED>,
) -> core::cmp::Ordering {
    if a.key < b.key {
        core::cmp::Ordering::Less
    } else if a.key > b.key {
        core::cmp::Ordering::Greater
    } else {
        // SAFETY: both slots are written (the caller's guarantee).
        let (x, y) = unsafe { (cand.get(a.slot as usize), cand.get(b.slot as usize)) };
        cand_order(&x, &y)
    }
}

impl<T: Real, F: Fn(usize) -> Option<(Vec3<T>, T)>> Inputs<'_, T, F> {
    /// Validates input `id` (neighbours first, then walls) and returns its
    /// candidate, or `None` when it cannot cut: beyond reach of the
    /// starting cube, or a coincident neighbour that is ignored.
    #[inline(always)]
    pub(super) fn candidate(&self, id: usize) -> Result<Option<Cand<T>>, Error> {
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
    /// Validates every input and keeps, in `cand` and `order`, the nearest
    /// `MAX_SORTED` candidates that can reach the cell and come after
    /// `after` in the total order of [`cand_order`]. Returns their number
    /// and whether some were left out (then `order` is sorted).
    #[inline(always)]
    pub(super) fn gather<F>(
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
                self.cand.set(len & 0xff, c);
                self.order.set(
                    len & 0xff,
                    Key {
                        key: c.key,
                        slot: len as u8,
                    },
                );
                len += 1;
                continue;
            }
            // More candidates than sorted slots (rare): keep the nearest.
            let cand = &mut self.cand;
            // SAFETY: `len == MAX_SORTED` here, so the branch above wrote
            // every slot of `order` (and of `cand`, which its keys name).
            let order = unsafe { self.order.all_mut() };
            if !overflow {
                overflow = true;
                // Insertion sort written out: the standard library's sorts
                // carry a panic path for inconsistent orders, which the
                // no-panic check (ffi-tests/tests/no_panic.rs) refuses.
                for i in 1..MAX_SORTED {
                    let key = order[i & 0xff];
                    let mut j = i;
                    // SAFETY: every slot of `cand` is written (see `order`).
                    while j > 0 && unsafe { key_order(&key, &order[(j - 1) & 0xff], cand) }.is_lt()
                    {
                        order[j & 0xff] = order[(j - 1) & 0xff];
                        j -= 1;
                    }
                    order[j & 0xff] = key;
                }
            }
            let last = order[MAX_SORTED - 1];
            // SAFETY: every slot of `cand` is written (see `order`).
            if cand_order(&c, &unsafe { cand.get(last.slot as usize) }).is_lt() {
                cand.set(last.slot as usize, c);
                let key = Key {
                    key: c.key,
                    slot: last.slot,
                };
                // SAFETY: every slot of `cand` is written (see `order`).
                let at = order[..MAX_SORTED - 1]
                    .partition_point(|k| unsafe { key_order(k, &key, cand) }.is_lt());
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
    pub(super) fn clip_sorted(&mut self, len: usize) -> Result<bool, Error> {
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
        // SAFETY: `gather` wrote the first `len` keys.
        let order = unsafe { self.order.init(len) };
        let mut start = [0u16; BUCKETS + 1];
        for key in order {
            let b = bucket(key.key);
            start[(b + 1).min(BUCKETS)] += 1;
        }
        for b in 0..BUCKETS {
            start[b + 1] += start[b];
        }
        let mut fill = start;
        // Every key to its own slot below `len`: afterwards `sorted[..len]`
        // is written.
        for &key in order {
            let b = bucket(key.key);
            let at = fill[b & (BUCKETS - 1)] as usize;
            fill[b & (BUCKETS - 1)] += 1;
            self.sorted.set(at & 0xff, key);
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
                // SAFETY: `k < hi <= len`: written by the distribution.
                let key = unsafe { self.sorted.get(k & 0xff) };
                let mut j = k;
                while j > lo {
                    // SAFETY: `j - 1 < len`, as `k`.
                    let prev = unsafe { self.sorted.get((j - 1) & 0xff) };
                    // SAFETY: keys name candidates below `len`, which
                    // `gather` wrote.
                    if unsafe { key_order(&key, &prev, &self.cand) }.is_lt() {
                        self.sorted.set(j & 0xff, prev);
                        j -= 1;
                    } else {
                        break;
                    }
                }
                self.sorted.set(j & 0xff, key);
            }
            for k in lo..hi {
                // SAFETY: `k < hi <= len`: written by the distribution.
                let key = unsafe { self.sorted.get(k & 0xff) };
                if key.key > self.r2max {
                    return Ok(false);
                }
                // SAFETY: `key.slot < len`, written by `gather`.
                let p = unsafe { self.cand.get(key.slot as usize) }.plane();
                if self.cut(&p)? {
                    self.emptied_at = p.h.abs();
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }
}
