//! Voronoi and radical cells (`demcontact::voronoi`): random packings in a
//! walled box over the documented domain (docs/VORONOI.md, docs/DOMAIN.md):
//! box edges from 1 um to 1 km, placed within 10 box sizes of the origin,
//! 8 to 27 points on a jittered lattice (every centre inside the box, no
//! two closer than 0.2 of the spacing), radii from 0.05 to 0.5 of the
//! spacing for radical cells, the six box walls; every other particle is
//! listed, with the box diagonal as the cutoff.
//!
//! Tolerances. `eps` is the precision's; `cut` the cutoff, `S` the surface
//! area of the cell, `X` the largest coordinate passed (positions and wall
//! points), `c` the lattice spacing. Two computations of the same cell can
//! differ by
//! - the rounding of the volume sum, `64 eps V`;
//! - the slivers the classification tolerance ignores, at most `32 eps
//!   cut` times the area of the face that would have cut them, in each of
//!   the two: `64 eps cut S`;
//! - when the inputs themselves are rounded differently (a translated
//!   configuration, or the cell of `j` against the cell of `i`): each plane
//!   moves by at most `eps X (1 + |R_p^2 - R_q^2| / d^2) <= 8 eps X`
//!   (radii below half the spacing, centres at least 0.2 of it apart), so
//!   the volume by `8 eps X S`, doubled for the two computations.

use crate::common::{v3, wide};
use crate::eps;
use crate::gen::*;
use demcontact::geometry::Wall;
use demcontact::voronoi::{Cell, Face, FaceSource, LinearVolume, Tessellation};
use demcontact::{Real, Vec3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// A packing of points in a walled box.
#[derive(Clone, Debug)]
pub struct Packing {
    /// Lattice spacing (m).
    spacing: f64,
    /// Lattice cells along each axis (2 or 3).
    grid: [usize; 3],
    /// The box's lower corner (m).
    origin: [f64; 3],
    /// Per point: the jitter in units of the spacing, in [-0.4, 0.4]^3.
    jitter: Vec<[f64; 3]>,
    /// Per point: the radius in units of the spacing, in [0.05, 0.5].
    radii: Vec<f64>,
    radical: bool,
    /// The particle whose cell a single-cell property looks at.
    target: usize,
    /// A translation in units of the spacing (up to 30 in each component).
    shift: [f64; 3],
    /// Sort keys for a permutation of the neighbours and of the walls.
    keys: Vec<u32>,
    /// Motion amplitude in units of the spacing (1e-5 to 3e-2).
    amp: f64,
    /// Per point and per wall: the direction of its motion, in [-1, 1]^3,
    /// and of its radius change, in [-1, 1].
    motion: Vec<([f64; 3], f64)>,
}

const MAX_POINTS: usize = 27;

pub fn packing() -> impl Strategy<Value = Packing> + Clone {
    let unit3 = || [-1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64];
    (
        log_uniform(1e-6, 1e3),
        [2usize..=3, 2usize..=3, 2usize..=3],
        unit3(),
        prop::collection::vec(unit3(), MAX_POINTS),
        prop::collection::vec(0.05..=0.5f64, MAX_POINTS),
        any::<bool>(),
        0usize..MAX_POINTS,
        (unit3(), prop::collection::vec(any::<u32>(), MAX_POINTS + 6)),
        log_uniform(1e-5, 3e-2),
        prop::collection::vec((unit3(), -1.0..=1.0f64), MAX_POINTS + 6),
    )
        .prop_map(
            |(spacing, grid, o, jitter, radii, radical, target, (shift, keys), amp, motion)| {
                let n = grid[0] * grid[1] * grid[2];
                Packing {
                    spacing,
                    grid,
                    // The box size is at most 3 spacings: within 10 box
                    // sizes of the origin.
                    origin: o.map(|x| x * 30.0 * spacing),
                    jitter: jitter[..n].iter().map(|j| j.map(|x| 0.4 * x)).collect(),
                    radii: radii[..n].to_vec(),
                    radical,
                    target: target % n,
                    shift: shift.map(|x| x * 30.0),
                    keys,
                    amp,
                    motion,
                }
            },
        )
}

/// The inputs of the cells, in f64 (m): centres, radii, the box corners.
struct Scene {
    centres: Vec<[f64; 3]>,
    radii: Vec<f64>,
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Packing {
    fn tessellation(&self) -> Tessellation {
        if self.radical {
            Tessellation::Radical
        } else {
            Tessellation::Voronoi
        }
    }

    fn len(&self) -> usize {
        self.jitter.len()
    }

    /// The scene translated by `shift` spacings.
    fn scene(&self, shift: [f64; 3]) -> Scene {
        let s = self.spacing;
        let lo: [f64; 3] = core::array::from_fn(|k| self.origin[k] + shift[k] * s);
        let hi: [f64; 3] = core::array::from_fn(|k| lo[k] + self.grid[k] as f64 * s);
        let mut centres = Vec::new();
        let g = self.grid;
        for a in 0..g[0] {
            for b in 0..g[1] {
                for c in 0..g[2] {
                    let idx = [a, b, c];
                    let j = self.jitter[centres.len()];
                    centres.push(core::array::from_fn(|k| {
                        lo[k] + (idx[k] as f64 + 0.5 + j[k]) * s
                    }));
                }
            }
        }
        Scene {
            centres,
            radii: self.radii.iter().map(|r| r * s).collect(),
            lo,
            hi,
        }
    }

    /// The box diagonal (m), slightly widened: every particle is listed.
    fn cutoff(&self) -> f64 {
        let g = self.grid.map(|x| x as f64 * self.spacing);
        1.01 * (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt()
    }
}

/// The six walls of the box `[lo, hi]` in `T`.
fn box_walls<T: Real>(lo: [f64; 3], hi: [f64; 3]) -> Vec<Wall<T>> {
    let mut w = Vec::new();
    for k in 0..3 {
        let mut n = [0.0; 3];
        n[k] = 1.0;
        w.push(Wall {
            point: v3(lo),
            normal: v3(n),
            velocity: Vec3::ZERO,
        });
        n[k] = -1.0;
        w.push(Wall {
            point: v3(hi),
            normal: v3(n),
            velocity: Vec3::ZERO,
        });
    }
    w
}

/// A computed cell with its faces, what each face is shared with as a
/// global particle index (or wall index), and the size of the inputs.
struct Computed<T> {
    volume: f64,
    surface: f64,
    faces: Vec<Face<T>>,
    /// Per face: `Some(j)` for particle `j`, `None` otherwise.
    partner: Vec<Option<usize>>,
    /// Per face: `Some(w)` for wall `w` of the given wall order.
    wall: Vec<Option<usize>>,
    /// Largest coordinate passed (m).
    x_max: f64,
    empty: bool,
    touches_bound: bool,
    degenerate: u32,
    cell: Box<Cell<T>>,
}

/// The cell of particle `i` of `sc` against every other particle (in the
/// order `order` of global indices) and the walls (in `wall_order`).
fn compute<T: Real>(
    p: &Packing,
    sc: &Scene,
    i: usize,
    order: &[usize],
    wall_order: &[usize],
    weights: bool,
) -> Computed<T> {
    compute_at(p, sc, i, order, wall_order, weights, p.cutoff())
}

/// As [`compute`], with the cutoff `cutoff` (m).
fn compute_at<T: Real>(
    p: &Packing,
    sc: &Scene,
    i: usize,
    order: &[usize],
    wall_order: &[usize],
    weights: bool,
    cutoff: f64,
) -> Computed<T> {
    let ids: Vec<usize> = order.iter().copied().filter(|&j| j != i).collect();
    let centres: Vec<Vec3<T>> = ids.iter().map(|&j| v3(sc.centres[j])).collect();
    let radii: Vec<T> = ids.iter().map(|&j| T::c(sc.radii[j])).collect();
    let all_walls = box_walls::<T>(sc.lo, sc.hi);
    let walls: Vec<Wall<T>> = wall_order.iter().map(|&w| all_walls[w]).collect();
    let mut cell = Box::new(Cell::<T>::new());
    cell.compute(
        p.tessellation(),
        v3(sc.centres[i]),
        T::c(sc.radii[i]),
        &centres,
        &radii,
        &walls,
        T::c(cutoff),
    )
    .expect("a cell in the documented domain");
    if weights {
        cell.compute_error_weights();
    }
    let faces: Vec<Face<T>> = cell.faces().collect();
    let partner = faces
        .iter()
        .map(|f| match f.source {
            FaceSource::Neighbour(k) => Some(ids[k]),
            _ => None,
        })
        .collect();
    let wall = faces
        .iter()
        .map(|f| match f.source {
            FaceSource::Wall(k) => Some(wall_order[k]),
            _ => None,
        })
        .collect();
    let x_max = sc
        .centres
        .iter()
        .chain([&sc.lo, &sc.hi])
        .flat_map(|x| x.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    Computed {
        volume: cell.volume().to_f64(),
        surface: cell.surface_area().to_f64(),
        faces,
        partner,
        wall,
        x_max,
        empty: cell.is_empty(),
        touches_bound: cell.touches_bound(),
        degenerate: cell.degenerate_cuts(),
        cell,
    }
}

fn natural(n: usize) -> Vec<usize> {
    (0..n).collect()
}

/// The box volume as the rounded walls give it (m^3).
fn box_volume<T: Real>(sc: &Scene) -> f64 {
    (0..3)
        .map(|k| T::c(sc.hi[k]).to_f64() - T::c(sc.lo[k]).to_f64())
        .product()
}

/// One cell: volume finite, > 0 when the particle's centre lies strictly
/// inside every half-space (always for plain Voronoi cells), at most the
/// box; every face area finite and >= 0, summing to the surface area; the
/// faces close (sum of `A n` zero); no face of the starting cube, no
/// skipped cut.
fn cell_is_sound<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let sc = p.scene([0.0; 3]);
    let i = p.target;
    let n = p.len();
    let c = compute::<T>(p, &sc, i, &natural(n), &natural(6), false);
    let e = eps::<T>();
    let cut = p.cutoff();
    prop_assert!(
        c.volume.is_finite() && c.volume >= 0.0,
        "volume {}",
        c.volume
    );
    prop_assert!(c.surface.is_finite() && c.surface >= 0.0);
    prop_assert!(!c.touches_bound, "the box walls close every cell");
    prop_assert_eq!(c.degenerate, 0, "a cut was skipped");
    // The centre is inside the radical cell when d^2 > R_q^2 - R_p^2 for
    // every q (with a margin for rounding); inside the box it always is.
    let xi = sc.centres[i];
    let inside = (0..n).filter(|&j| j != i).all(|j| {
        let d2: f64 = (0..3).map(|k| (sc.centres[j][k] - xi[k]).powi(2)).sum();
        let shift = if p.radical {
            sc.radii[j].powi(2) - sc.radii[i].powi(2)
        } else {
            0.0
        };
        d2 - shift > 1e-3 * p.spacing * p.spacing
    });
    if inside {
        prop_assert!(c.volume > 0.0 && !c.empty, "empty cell around its centre");
    }
    let vbox = box_volume::<T>(&sc);
    let sliver = 64.0 * e * cut * c.surface;
    prop_assert!(
        c.volume <= vbox * (1.0 + 64.0 * e) + sliver,
        "volume {} > box {vbox}",
        c.volume
    );
    let mut sum = 0.0;
    let mut closure = Vec3::<f64>::ZERO;
    for f in &c.faces {
        let a = f.area.to_f64();
        prop_assert!(a.is_finite() && a >= 0.0, "face area {a}");
        prop_assert!(f.normal.is_finite() && f.centroid.is_finite());
        sum += a;
        closure += wide(f.normal) * a;
    }
    prop_assert!(sum.is_finite());
    prop_assert!(
        (sum - c.surface).abs() <= 64.0 * e * c.surface,
        "{sum} vs {}",
        c.surface
    );
    // Vertices are placed to eps cut (internal unit: the cutoff), so each
    // face's A n to eps cut times its perimeter, at most S / spacing.
    prop_assert!(
        closure.norm() <= 256.0 * e * (cut / p.spacing) * c.surface,
        "sum of A n = {closure:?}, S = {}",
        c.surface
    );
    Ok(())
}
property!(voronoi_cell_sound, packing(), cell_is_sound);

/// Translating the whole configuration (particles and walls, by up to 30
/// spacings) changes the volume only by the rounding of the inputs.
fn translation_invariant<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let (s0, s1) = (p.scene([0.0; 3]), p.scene(p.shift));
    let a = compute::<T>(p, &s0, p.target, &natural(n), &natural(6), false);
    let b = compute::<T>(p, &s1, p.target, &natural(n), &natural(6), false);
    let e = eps::<T>();
    let x = a.x_max.max(b.x_max);
    let s = a.surface.max(b.surface);
    let tol = 64.0 * e * a.volume.max(b.volume) + s * e * (64.0 * p.cutoff() + 16.0 * x);
    prop_assert!(
        (a.volume - b.volume).abs() <= tol,
        "volume {} translated {} (tol {tol})",
        a.volume,
        b.volume
    );
    Ok(())
}
property!(
    voronoi_translation_invariant,
    packing(),
    translation_invariant
);

/// Any order of the neighbour list and of the walls gives the same cell,
/// bit for bit (docs/VORONOI.md: candidates are processed in a total order
/// of the planes): the same volume, and every face the same area with the
/// same partner.
fn permutation_invariant<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let sc = p.scene([0.0; 3]);
    let mut order = natural(n);
    order.sort_by_key(|&j| p.keys[j]);
    let mut walls = natural(6);
    walls.sort_by_key(|&w| p.keys[MAX_POINTS + w]);
    let a = compute::<T>(p, &sc, p.target, &natural(n), &natural(6), false);
    let b = compute::<T>(p, &sc, p.target, &order, &walls, false);
    prop_assert_eq!(a.volume, b.volume);
    prop_assert_eq!(a.surface, b.surface);
    let key = |c: &Computed<T>| {
        let mut v: Vec<(Option<usize>, Option<usize>, f64)> = (0..c.faces.len())
            .map(|k| (c.partner[k], c.wall[k], c.faces[k].area.to_f64()))
            .collect();
        v.sort_by_key(|x| (x.0, x.1));
        v
    };
    prop_assert_eq!(key(&a), key(&b));
    Ok(())
}
property!(
    voronoi_permutation_invariant,
    packing(),
    permutation_invariant
);

/// Every cell of the packing: the volumes sum to the box volume, and the
/// neighbour relation is symmetric: the face of `i` shared with `j` has the
/// area of the face of `j` shared with `i` (a face missing on one side
/// counts as area 0). One case computes every cell: a tenth of the cases.
///
/// Tolerances: the sum as in the module docs, over every cell. The area of
/// a face moves with its edges, each by at most `delta / sin theta` when
/// the planes move by `delta`; the edge weight `W` of the error estimate
/// (`sum l (1 + |cos theta|) / sin theta`) bounds the change by `W delta`,
/// with `delta = 32 eps cut + 8 eps X` for each of the two cells.
fn packing_tiles_and_is_symmetric<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let sc = p.scene(p.shift);
    let cells: Vec<Computed<T>> = (0..n)
        .map(|i| compute::<T>(p, &sc, i, &natural(n), &natural(6), true))
        .collect();
    let e = eps::<T>();
    let cut = p.cutoff();
    let x = cells[0].x_max;
    let total: f64 = cells.iter().map(|c| c.volume).sum();
    let surfaces: f64 = cells.iter().map(|c| c.surface).sum();
    let vbox = box_volume::<T>(&sc);
    let tol = 64.0 * e * vbox + surfaces * e * (64.0 * cut + 16.0 * x);
    prop_assert!(
        (total - vbox).abs() <= tol,
        "cells sum to {total}, box {vbox} (tol {tol})"
    );
    let delta = e * (32.0 * cut + 8.0 * x);
    // (area, edge weight) of the face of cell i shared with particle j.
    let face = |i: usize, j: usize| {
        let c = &cells[i];
        (0..c.faces.len())
            .find(|&k| c.partner[k] == Some(j))
            .map(|k| (c.faces[k].area.to_f64(), c.faces[k].edge_weight.to_f64()))
            .unwrap_or((0.0, 0.0))
    };
    for i in 0..n {
        for j in 0..i {
            let (aij, wij) = face(i, j);
            let (aji, wji) = face(j, i);
            // A vertex where three planes meet at a small angle moves by
            // delta over that angle, which W (sin clamped at 0.1) does not
            // see: bounded as part of the larger cell's surface, moved by
            // 8 eps (cut + 8 X) relative to the spacing.
            let s = cells[i].surface.max(cells[j].surface);
            let tol = 64.0 * e * aij.max(aji)
                + 2.0 * (wij + wji) * delta
                + 8.0 * e * (cut + 8.0 * x) / p.spacing * s;
            prop_assert!(
                (aij - aji).abs() <= tol,
                "face {i}-{j}: {aij} vs {aji} (tol {tol})"
            );
        }
    }
    Ok(())
}
property!(
    cases / 10: voronoi_packing_tiles_box_and_faces_symmetric,
    packing(),
    packing_tiles_and_is_symmetric
);

/// The linearised volume (`LinearVolume::predict`) after every particle,
/// wall and (radical) radius moved by up to `amp` spacings (1e-5 to 3e-2)
/// is finite, and its error against the exact cell of the moved
/// configuration is within the error estimate `E` it returns. `E` is the
/// bound of the second-order term (docs/VORONOI.md, `voronoi::linear`):
/// what it does not cover is added explicitly: the third-order remainder
/// and faces that appear with the motion (both grow with the cube of the
/// relative motion, `<= 2 sqrt(3) amp` spacings: `64 S c amp^3`), and the
/// rounding of the exact and linear volumes (module docs, plus `64 eps`
/// of the sum of the first-order terms).
fn linear_within_estimate<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let sc = p.scene([0.0; 3]);
    let i = p.target;
    let tess = p.tessellation();
    let c0 = compute::<T>(p, &sc, i, &natural(n), &natural(6), true);
    let step = p.amp * p.spacing;
    let mv = |k: usize| p.motion[k].0.map(|x| x * step);
    let dr = |k: usize| {
        if p.radical {
            p.motion[k].1 * step
        } else {
            0.0
        }
    };
    // The moved configuration (walls: their points move).
    let moved = Scene {
        centres: (0..n)
            .map(|j| core::array::from_fn(|k| sc.centres[j][k] + mv(j)[k]))
            .collect(),
        radii: (0..n).map(|j| sc.radii[j] + dr(j)).collect(),
        lo: sc.lo,
        hi: sc.hi,
    };
    // Wall w moves along its normal only (a plane moved in itself is the
    // same plane): lower walls 0, 2, 4 and upper walls 1, 3, 5.
    let wall_shift = |w: usize| mv(MAX_POINTS + w)[w / 2];
    let mut moved = moved;
    for w in 0..6 {
        if w % 2 == 0 {
            moved.lo[w / 2] += wall_shift(w);
        } else {
            moved.hi[w / 2] += wall_shift(w);
        }
    }
    let exact = compute::<T>(p, &moved, i, &natural(n), &natural(6), false);
    let wall_disp = |w: usize| {
        let mut d = [0.0; 3];
        d[w / 2] = wall_shift(w);
        v3::<T>(d)
    };
    let lin = LinearVolume::new(&*c0.cell);
    let mut first_order = 0.0f64;
    let partners: Vec<_> = (0..c0.faces.len())
        .map(|k| {
            let f = &c0.faces[k];
            let fp = f.partner(tess);
            let (d, r) = match (c0.partner[k], c0.wall[k]) {
                (Some(j), _) => (v3::<T>(mv(j)), T::c(dr(j))),
                (_, Some(w)) => (wall_disp(w), T::ZERO),
                _ => (v3::<T>(mv(i)), T::ZERO),
            };
            first_order += (fp.gradient.position.dot(d) + fp.gradient.radius * r)
                .to_f64()
                .abs();
            (fp, d, r)
        })
        .collect();
    let (dp, drp) = (v3::<T>(mv(i)), T::c(dr(i)));
    first_order += (lin.particle.dot(dp) + lin.particle_radius * drp)
        .to_f64()
        .abs();
    let pred = lin.predict(dp, drp, partners);
    let (v, est) = (pred.volume.to_f64(), pred.error.to_f64());
    prop_assert!(v.is_finite() && v >= 0.0, "linear volume {v}");
    prop_assert!(est.is_finite() && est >= 0.0, "estimate {est}");
    let e = eps::<T>();
    let s = c0.surface.max(exact.surface);
    let rounding = 64.0 * e * (c0.volume + exact.volume + first_order)
        + s * e * (64.0 * p.cutoff() + 16.0 * c0.x_max.max(exact.x_max));
    let third = 64.0 * s * p.spacing * p.amp.powi(3);
    let err = (exact.volume - v).abs();
    prop_assert!(
        err <= est + third + rounding,
        "error {err:e} > estimate {est:e} + {third:e} + {rounding:e} (V {}, amp {})",
        exact.volume,
        p.amp
    );
    Ok(())
}
property!(
    voronoi_linear_within_estimate,
    packing(),
    linear_within_estimate
);

/// A cutoff 10 to 1e12 times the ordinary one (from the motion amplitude,
/// log-uniformly): the same cell, complete when the ordinary one is, to the
/// tolerance of both (the rescaled cell's unit is at most 16 times its
/// largest vertex distance `r`: `32 eps 16 r` times a face area, and the
/// vertex rounding), and its polygons of three corners or more.
fn huge_cutoff<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let sc = p.scene([0.0; 3]);
    let i = p.target;
    let t = (p.amp / 1e-5).ln() / 3e3f64.ln();
    let factor = 10f64.powf(1.0 + 11.0 * t);
    let a = compute::<T>(p, &sc, i, &natural(n), &natural(6), false);
    // Within the accepted cutoffs ((8 cutoff)^3 finite) with a margin.
    let limit = (T::MAX.to_f64() / 4096.0).cbrt();
    let huge = (factor * p.cutoff()).min(limit);
    let b = compute_at::<T>(p, &sc, i, &natural(n), &natural(6), false, huge);
    let rmax = T::c(sc.radii.iter().fold(0.0f64, |m, &r| m.max(r)));
    let e = eps::<T>();
    if a.cell.is_complete(rmax) {
        prop_assert!(b.cell.is_complete(rmax), "incomplete at the cutoff {huge}");
    }
    if b.cell.is_complete(rmax) {
        let r = a
            .cell
            .max_vertex_distance()
            .to_f64()
            .max(b.cell.max_vertex_distance().to_f64());
        let s = a.surface.max(b.surface);
        let tol = 64.0 * e * a.volume.max(b.volume) + e * s * (64.0 * p.cutoff() + 1024.0 * r);
        prop_assert!(
            (a.volume - b.volume).abs() <= tol,
            "volume {} at the cutoff, {} at {huge} (tol {tol})",
            a.volume,
            b.volume
        );
        for f in &b.faces {
            prop_assert!(
                f.vertices >= 3 || f.area.to_f64() <= 1e-6 * b.surface,
                "face of {} corners: {f:?}",
                f.vertices
            );
        }
    }
    Ok(())
}
property!(voronoi_huge_cutoff, packing(), huge_cutoff);

/// Every neighbour listed so many times (shuffled) that more than 256
/// candidates reach the starting cube: the same cell as the list without
/// repeats, bit for bit, the first copy of each neighbour holding its face,
/// and no face of zero area that the list without repeats does not have.
fn repeated_neighbours<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let n = p.len();
    let sc = p.scene([0.0; 3]);
    let copies = 1 + 300 / (n - 1);
    let mut order: Vec<usize> = (0..copies).flat_map(|_| 0..n).collect();
    // A shuffle driven by the packing's keys.
    let mut state = u64::from(p.keys[0]) | 1;
    for k in (1..order.len()).rev() {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        order.swap(k, ((state >> 33) % (k as u64 + 1)) as usize);
    }
    let a = compute::<T>(p, &sc, p.target, &natural(n), &natural(6), false);
    let b = compute::<T>(p, &sc, p.target, &order, &natural(6), false);
    prop_assert_eq!(a.volume, b.volume);
    prop_assert_eq!(a.surface, b.surface);
    let key = |c: &Computed<T>| {
        let mut v: Vec<(Option<usize>, Option<usize>, f64, usize)> = (0..c.faces.len())
            .map(|k| {
                (
                    c.partner[k],
                    c.wall[k],
                    c.faces[k].area.to_f64(),
                    c.faces[k].vertices,
                )
            })
            .collect();
        v.sort_by_key(|x| (x.0, x.1));
        v
    };
    prop_assert_eq!(key(&a), key(&b));
    let ids: Vec<usize> = order.iter().copied().filter(|&j| j != p.target).collect();
    for f in &b.faces {
        if let FaceSource::Neighbour(k) = f.source {
            let first = ids.iter().position(|&j| j == ids[k]);
            prop_assert_eq!(first, Some(k), "a later copy holds the face");
        }
    }
    Ok(())
}
property!(voronoi_repeated_neighbours, packing(), repeated_neighbours);

/// An empty neighbour list: the box walls and the starting cube alone
/// (the cutoff, the box diagonal, reaches beyond every wall): the box, six
/// wall faces, no neighbour face.
fn empty_list<T: Real>(p: &Packing) -> Result<(), TestCaseError> {
    let sc = p.scene([0.0; 3]);
    let c = compute::<T>(p, &sc, p.target, &[p.target], &natural(6), false);
    let e = eps::<T>();
    let vbox = box_volume::<T>(&sc);
    prop_assert!(c.partner.iter().all(|x| x.is_none()), "a neighbour face");
    prop_assert_eq!(c.faces.len(), 6);
    prop_assert!(!c.touches_bound);
    prop_assert!(
        (c.volume - vbox).abs() <= 64.0 * e * vbox + 64.0 * e * p.cutoff() * c.surface,
        "volume {} of the box {vbox}",
        c.volume
    );
    Ok(())
}
property!(voronoi_empty_list, packing(), empty_list);

/// The C entry points on the same packing: an empty index list (NULL, or
/// a non-NULL pointer with length 0) gives the cell without neighbours,
/// both the same; the gathered form (`DC_VORONOI_GATHERED`, positions and
/// radii gathered in a shuffled order) the indexed cell, bit for bit, with
/// face indices into the gathered arrays.
macro_rules! capi_lists {
    ($name:ident, $t:ty, $compute:ident, $cell:ty, $face:ty) => {
        fn $name(p: &Packing) -> Result<(), TestCaseError> {
            use demcontact_ffi::voronoi::*;
            use demcontact_ffi::Status;
            let sc = p.scene([0.0; 3]);
            let n = p.len();
            let i = p.target;
            let pos: Vec<Vec3<$t>> = sc.centres.iter().map(|&c| v3(c)).collect();
            let radii: Vec<$t> = sc.radii.iter().map(|&r| r as $t).collect();
            let walls = box_walls::<$t>(sc.lo, sc.hi);
            let options = if p.radical {
                DC_VORONOI_RADICAL
            } else {
                DC_VORONOI_PLAIN
            };
            let cutoff = p.cutoff() as $t;
            let rmax = radii.iter().fold(0.0 as $t, |m, &r| m.max(r));
            let mut ws = Box::new(dc_voronoi_workspace {
                opaque: [0; DC_VORONOI_WORKSPACE_WORDS],
            });
            let run = |ws: &mut dc_voronoi_workspace,
                       options: u32,
                       pos: &[Vec3<$t>],
                       radii: &[$t],
                       ids: *const u32,
                       n_ids: usize,
                       count: usize|
             -> (Status, $cell, Vec<$face>, Vec<$face>) {
                let mut cell = <$cell>::default();
                let mut faces = vec![<$face>::default(); count];
                let mut wf = vec![<$face>::default(); 6];
                let s = unsafe {
                    $compute(
                        ws,
                        options,
                        &pos[i],
                        radii[i],
                        pos.as_ptr(),
                        pos.len(),
                        radii.as_ptr(),
                        radii.len(),
                        ids,
                        n_ids,
                        walls.as_ptr(),
                        6,
                        cutoff,
                        rmax,
                        &mut cell,
                        if count == 0 {
                            core::ptr::null_mut()
                        } else {
                            faces.as_mut_ptr()
                        },
                        count,
                        wf.as_mut_ptr(),
                        6,
                    )
                };
                (s, cell, faces, wf)
            };
            let empty: Vec<u32> = Vec::new();
            let a = run(&mut ws, options, &pos, &radii, core::ptr::null(), 0, 0);
            let b = run(&mut ws, options, &pos, &radii, empty.as_ptr(), 0, 0);
            prop_assert!(a.0 == Status::Ok && b.0 == Status::Ok);
            prop_assert_eq!(a.1, b.1);
            prop_assert_eq!(&a.3, &b.3);
            prop_assert_eq!(a.1.faces, 6);
            prop_assert!(a.3.iter().all(|f| f.shared == 1));
            // Indexed against gathered.
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by_key(|&j| p.keys[j]);
            let ids: Vec<u32> = order.iter().map(|&j| j as u32).collect();
            let c = run(&mut ws, options, &pos, &radii, ids.as_ptr(), n, n);
            let mut gp: Vec<Vec3<$t>> = order.iter().map(|&j| pos[j]).collect();
            let mut gr: Vec<$t> = order.iter().map(|&j| radii[j]).collect();
            // The particle itself first, so that `pos[i]` is its centre.
            let at = order.iter().position(|&j| j == i).unwrap();
            gp.swap(0, at);
            gr.swap(0, at);
            let mut gorder = order.clone();
            gorder.swap(0, at);
            let gi = |k: usize| gorder[k];
            let d = {
                let mut cell = <$cell>::default();
                let mut faces = vec![<$face>::default(); n];
                let mut wf = vec![<$face>::default(); 6];
                let s = unsafe {
                    $compute(
                        &mut *ws,
                        options | DC_VORONOI_GATHERED,
                        &gp[0],
                        gr[0],
                        gp.as_ptr(),
                        n,
                        gr.as_ptr(),
                        n,
                        core::ptr::null(),
                        0,
                        walls.as_ptr(),
                        6,
                        cutoff,
                        rmax,
                        &mut cell,
                        faces.as_mut_ptr(),
                        n,
                        wf.as_mut_ptr(),
                        6,
                    )
                };
                (s, cell, faces, wf)
            };
            prop_assert!(c.0 == Status::Ok && d.0 == Status::Ok);
            prop_assert_eq!(c.1.volume, d.1.volume);
            prop_assert_eq!(c.1.faces, d.1.faces);
            prop_assert_eq!(&c.3, &d.3);
            for k in 0..n {
                // Record k of the index list is particle order[k]; record
                // k of the gathered list is particle gorder[k].
                let j = gi(k);
                let kc = order.iter().position(|&x| x == j).unwrap();
                prop_assert_eq!(c.2[kc].area, d.2[k].area, "particle {}", j);
                prop_assert_eq!(c.2[kc].vertices, d.2[k].vertices);
            }
            Ok(())
        }
    };
}
capi_lists!(
    capi_lists_f64,
    f64,
    dc_voronoi_cell_compute,
    dc_voronoi_cell,
    dc_voronoi_face
);
capi_lists!(
    capi_lists_f32,
    f32,
    dc_voronoi_cell_compute_f32,
    dc_voronoi_cell_f32,
    dc_voronoi_face_f32
);
mod voronoi_capi_lists {
    use super::*;
    proptest::proptest! {
        #[test]
        fn in_f64(input in packing()) { capi_lists_f64(&input)?; }
        #[test]
        fn in_f32(input in packing()) { capi_lists_f32(&input)?; }
    }
}
