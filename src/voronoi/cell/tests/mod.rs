//! Tests of the cell construction, and the scenes and helpers they share
//! with the tests of the linearisation (`super::super::linear`).

mod limits;
mod robustness;
mod shapes;

use super::*;
use crate::error::Error;
use crate::geometry::Wall;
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
    // SAFETY: the vertices below `n_vert` and the planes below `n_planes`
    // of a computed cell are written.
    let (vert, planes) = unsafe { (cell.vert.init(n), cell.planes.init(cell.n_planes)) };
    for t in 0..n {
        let v = vert[t];
        for i in 0..3 {
            deg[v.p[i] as usize] += 1;
            let u = v.a[i] as usize;
            assert!(u < n, "dangling edge");
            let w = vert[u];
            let (x, y) = (v.p[next3(i)], v.p[prev3(i)]);
            let back = (0..3)
                .filter(|&j| w.a[j] as usize == t && w.p[next3(j)] == y && w.p[prev3(j)] == x);
            assert_eq!(back.count(), 1, "edge {t}.{i} not mirrored");
            let j = v.back(i);
            assert_eq!(w.a[j] as usize, t, "back corner of {t}.{i}");
            assert_eq!(w.back(j), i, "back corner of the back corner");
        }
    }
    for (k, p) in planes.iter().enumerate() {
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
