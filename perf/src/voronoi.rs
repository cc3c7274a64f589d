//! The Voronoi cell of the report: a packing, the cost of the exact cell
//! per particle, and the error of the linearised volume against the exact
//! cell as a function of the steps since the last exact computation.

use crate::data::uniform;
use demcontact::geometry::Wall;
use demcontact::voronoi::{Cell, Face, FaceSource, LinearVolume, Tessellation};
use demcontact::{Real, Vec3};

/// A walled packing with every particle's neighbour list (complete for its
/// cell) and cutoff.
#[derive(Clone, Debug)]
pub struct Packing {
    /// Centres (m).
    pub x: Vec<Vec3<f64>>,
    /// Radii (m).
    pub r: Vec<f64>,
    /// The six walls of the box.
    pub walls: [Wall<f64>; 6],
    /// Neighbour ids per particle.
    pub ids: Vec<Vec<u32>>,
    /// Cutoff per particle (m).
    pub cutoff: Vec<f64>,
    /// Largest radius (m).
    pub rmax: f64,
    /// Tessellation: radical for the polydisperse packing.
    pub tessellation: Tessellation,
}

/// Box walls for `[0, l]`.
fn box_walls(l: [f64; 3]) -> [Wall<f64>; 6] {
    let w = |p: [f64; 3], n: [f64; 3]| Wall {
        point: Vec3::new(p[0], p[1], p[2]),
        normal: Vec3::new(n[0], n[1], n[2]),
        velocity: Vec3::ZERO,
    };
    [
        w([0.0; 3], [1.0, 0.0, 0.0]),
        w(l, [-1.0, 0.0, 0.0]),
        w([0.0; 3], [0.0, 1.0, 0.0]),
        w(l, [0.0, -1.0, 0.0]),
        w([0.0; 3], [0.0, 0.0, 1.0]),
        w(l, [0.0, 0.0, -1.0]),
    ]
}

impl Packing {
    /// `m^3` fcc cells (4 m^3 spheres of radius 0.5 at packing fraction
    /// 0.60), every centre moved at random by up to 0.1; polydisperse:
    /// radii uniform in [0.25, 0.5] and radical planes. Each particle gets
    /// the neighbours within `1.6 (R_i + R_max)`, widened until its cell is
    /// complete.
    #[must_use]
    pub fn new(m: usize, poly: bool) -> Self {
        Self::build(m, false, poly)
    }

    /// As [`Packing::new`] with one more layer of `2 m^2` spheres on top
    /// (the `z = 0` sites of the next row of cells) in a box half a cell
    /// taller: for `m = 6`, 936 spheres and 12.8 faces per cell, the
    /// packing of the `voronoi` benchmark (`benches/voronoi.rs`).
    #[must_use]
    pub fn with_top_layer(m: usize, poly: bool) -> Self {
        Self::build(m, true, poly)
    }

    fn build(m: usize, top_layer: bool, poly: bool) -> Self {
        let a = (4.0 * core::f64::consts::PI / 6.0 / 0.6).cbrt();
        let mut s = 7u64;
        let basis = [
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.0],
            [0.5, 0.0, 0.5],
            [0.0, 0.5, 0.5],
        ];
        let layers = m + usize::from(top_layer);
        let mut x = Vec::new();
        for i in 0..m {
            for j in 0..m {
                for k in 0..layers {
                    for b in basis {
                        if k == m && b[2] > 0.0 {
                            continue;
                        }
                        let mut p = [
                            (i as f64 + b[0] + 0.25) * a,
                            (j as f64 + b[1] + 0.25) * a,
                            (k as f64 + b[2] + 0.25) * a,
                        ];
                        for c in &mut p {
                            *c += 0.1 * (2.0 * uniform(&mut s) - 1.0);
                        }
                        x.push(Vec3::new(p[0], p[1], p[2]));
                    }
                }
            }
        }
        let n = x.len();
        let r: Vec<f64> = (0..n)
            .map(|_| {
                if poly {
                    0.25 + 0.25 * uniform(&mut s)
                } else {
                    0.5
                }
            })
            .collect();
        let l = m as f64 * a;
        let height = if top_layer { (m as f64 + 0.5) * a } else { l };
        let walls = box_walls([l, l, height]);
        let rmax = r.iter().copied().fold(0.0, f64::max);
        let tessellation = if poly {
            Tessellation::Radical
        } else {
            Tessellation::Voronoi
        };
        let mut p = Self {
            x,
            r,
            walls,
            ids: Vec::new(),
            cutoff: Vec::new(),
            rmax,
            tessellation,
        };
        let mut cell = Box::new(Cell::<f64>::new());
        for i in 0..n {
            let mut c = 1.6 * (p.r[i] + rmax);
            loop {
                let list: Vec<u32> = (0..n)
                    .filter(|&j| j != i && (p.x[j] - p.x[i]).norm() < c)
                    .map(|j| j as u32)
                    .collect();
                p.ids.push(list);
                p.cutoff.push(c);
                p.cell(i, &mut cell).expect("cell");
                if cell.is_complete(rmax) {
                    break;
                }
                p.ids.pop();
                p.cutoff.pop();
                c *= 1.3;
            }
        }
        p
    }

    /// Computes the cell of particle `i` into `cell` (in precision `T`).
    ///
    /// # Errors
    /// As [`Cell::compute_with`].
    pub fn cell_in<T: Real>(
        &self,
        i: usize,
        x: &[Vec3<T>],
        r: &[T],
        walls: &[Wall<T>],
        cell: &mut Cell<T>,
    ) -> Result<(), demcontact::Error> {
        let list = &self.ids[i];
        cell.compute_with(
            self.tessellation,
            x[i],
            r[i],
            list.len(),
            |k| Some((x[list[k] as usize], r[list[k] as usize])),
            walls,
            T::c(self.cutoff[i]),
        )
    }

    /// Computes the cell of particle `i` (f64) into `cell`.
    ///
    /// # Errors
    /// As [`Cell::compute_with`].
    pub fn cell(&self, i: usize, cell: &mut Cell<f64>) -> Result<(), demcontact::Error> {
        self.cell_in(i, &self.x, &self.r, &self.walls, cell)
    }

    /// The packing's arrays in precision `T`.
    #[must_use]
    pub fn arrays<T: Real>(&self) -> (Vec<Vec3<T>>, Vec<T>, Vec<Wall<T>>) {
        let v = |a: Vec3<f64>| Vec3::new(T::c(a.x), T::c(a.y), T::c(a.z));
        (
            self.x.iter().map(|&a| v(a)).collect(),
            self.r.iter().map(|&a| T::c(a)).collect(),
            self.walls
                .iter()
                .map(|w| Wall {
                    point: v(w.point),
                    normal: v(w.normal),
                    velocity: Vec3::ZERO,
                })
                .collect(),
        )
    }
}

/// A cell's linearised volume model with the faces it was made from.
pub type LinearModel = (LinearVolume<f64>, Vec<Face<f64>>);

impl Packing {
    /// The linearised volume model of every cell (f64, with its error
    /// weights) and the faces it was made from.
    ///
    /// # Panics
    /// If a cell of the packing fails (it does not: its lists are complete).
    #[must_use]
    pub fn linear_models(&self) -> Vec<LinearModel> {
        let mut cell = Box::new(Cell::<f64>::new());
        (0..self.x.len())
            .map(|i| {
                self.cell(i, &mut cell).expect("cell");
                cell.compute_error_weights();
                (LinearVolume::new(&cell), cell.faces().collect())
            })
            .collect()
    }

    /// The summed predicted volume and error of every cell of `models`
    /// when each particle `k` has moved by `dx[k]` (walls fixed): the
    /// linearised volume update of one step.
    #[must_use]
    #[inline]
    pub fn predict_all(&self, models: &[LinearModel], dx: &[Vec3<f64>]) -> f64 {
        let mut total = 0.0;
        for (i, (lin, faces)) in models.iter().enumerate() {
            let partners = faces.iter().map(|f| {
                let d = match f.source {
                    FaceSource::Neighbour(k) => dx[self.ids[i][k] as usize],
                    _ => Vec3::ZERO,
                };
                (f.partner(self.tessellation), d, 0.0)
            });
            let q = lin.predict(dx[i], 0.0, partners);
            total += q.volume + q.error;
        }
        total
    }
}

/// Error of the linearised volume as a function of the steps since the last
/// exact computation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VoronoiError {
    /// What was compressed, how.
    pub description: String,
    /// `(steps, max relative error, median relative error)`.
    pub by_steps: Vec<(usize, f64, f64)>,
}

/// Steps of the linearised-volume sweep.
pub const STEPS: [usize; 5] = [1, 10, 100, 300, 1000];
/// Volumetric strain per step of the sweep's compression (isotropic).
pub const STRAIN_PER_STEP: f64 = 1e-5;
/// Random displacement per step, relative to the mean radius.
pub const JITTER_PER_STEP: f64 = 1e-4;

/// The linearised volume of every cell of the polydisperse packing against
/// its exact recomputation, `s` steps after the exact computation, for `s`
/// in [`STEPS`]: each step compresses the packing and its walls
/// isotropically about the box centre by [`STRAIN_PER_STEP`] (linear
/// strain, a third of it) and moves every centre at random by up to
/// [`JITTER_PER_STEP`] times the mean radius in each direction.
#[must_use]
pub fn linearised_error(p: &Packing) -> VoronoiError {
    let mut cell = Box::new(Cell::<f64>::new());
    let n = p.x.len();
    let tess = p.tessellation;
    // The exact state at step 0: linear models and face partners.
    let stored = p.linear_models();
    let centre = {
        let l = p.walls[1].point;
        l * 0.5
    };
    let rmean = p.r.iter().sum::<f64>() / n as f64;
    // A fixed random direction per particle: the jitter of a step.
    let mut s = 11u64;
    let jitter: Vec<Vec3<f64>> = (0..n)
        .map(|_| {
            Vec3::new(
                2.0 * uniform(&mut s) - 1.0,
                2.0 * uniform(&mut s) - 1.0,
                2.0 * uniform(&mut s) - 1.0,
            ) * (JITTER_PER_STEP * rmean)
        })
        .collect();
    let mut out = VoronoiError {
        description: format!(
            "{n} polydisperse spheres, radical cells, packing fraction 0.60 in a walled box; \
             per step an isotropic compression of linear strain {:.1e} of the packing and its walls \
             and a random displacement of up to {:.0e} of the mean radius per particle",
            STRAIN_PER_STEP / 3.0,
            JITTER_PER_STEP
        ),
        by_steps: Vec::new(),
    };
    for &steps in &STEPS {
        let k = steps as f64;
        let scale = 1.0 - k * STRAIN_PER_STEP / 3.0;
        let disp: Vec<Vec3<f64>> = (0..n)
            .map(|i| (p.x[i] - centre) * (scale - 1.0) + jitter[i] * k)
            .collect();
        let mut moved = p.clone();
        for (x, d) in moved.x.iter_mut().zip(&disp) {
            *x += *d;
        }
        let wall_disp: Vec<Vec3<f64>> = p
            .walls
            .iter()
            .map(|w| (w.point - centre) * (scale - 1.0))
            .collect();
        for (w, d) in moved.walls.iter_mut().zip(&wall_disp) {
            w.point += *d;
        }
        let mut errs = Vec::new();
        for (i, (lin, faces)) in stored.iter().enumerate() {
            if moved.cell(i, &mut cell).is_err() || !cell.is_complete(p.rmax) {
                continue;
            }
            let exact = cell.volume();
            let partners = faces.iter().map(|f| {
                let d = match f.source {
                    FaceSource::Neighbour(k) => disp[p.ids[i][k] as usize],
                    FaceSource::Wall(k) => wall_disp[k],
                    _ => Vec3::ZERO,
                };
                (f.partner(tess), d, 0.0)
            });
            let pred = lin.predict(disp[i], 0.0, partners);
            errs.push(((pred.volume - exact) / exact).abs());
        }
        errs.sort_by(f64::total_cmp);
        let max = errs.last().copied().unwrap_or(0.0);
        let med = errs.get(errs.len() / 2).copied().unwrap_or(0.0);
        out.by_steps.push((steps, max, med));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The packing of the `voronoi` benchmark: two more spheres per column
    /// than the plain one, above the plain box; the box as far from the
    /// lattice at the top as on every other side (a quarter of a lattice
    /// cell, less the jitter); its cells tile it exactly.
    #[test]
    fn top_layer_packing_fits_its_box() {
        let (m, plain) = (3, Packing::new(3, true));
        let p = Packing::with_top_layer(m, true);
        assert_eq!(p.x.len(), plain.x.len() + 2 * m * m);
        let a = (4.0 * core::f64::consts::PI / 6.0 / 0.6).cbrt();
        let above = p.x.iter().filter(|x| x.z > m as f64 * a).count();
        assert_eq!(above, 2 * m * m);
        for x in &p.x {
            for w in &p.walls {
                let gap = (*x - w.point).dot(w.normal);
                assert!(gap >= 0.25 * a - 0.1, "{x:?} {gap}");
            }
        }
        let l = p.walls[1].point;
        let mut cell = Box::new(Cell::<f64>::new());
        let mut total = 0.0;
        for i in 0..p.x.len() {
            p.cell(i, &mut cell).unwrap();
            assert!(cell.is_complete(p.rmax));
            total += cell.volume();
        }
        assert!((total / (l.x * l.y * l.z) - 1.0).abs() < 1e-9, "{total}");
    }

    #[test]
    fn linearised_volume_error_grows_with_the_steps() {
        let p = Packing::new(3, true);
        assert_eq!(p.x.len(), 108);
        let e = linearised_error(&p);
        assert_eq!(e.by_steps.len(), STEPS.len());
        // First order: the error of one step is tiny, and it grows.
        assert!(e.by_steps[0].1 < 1e-6, "{:?}", e.by_steps);
        assert!(e.by_steps.windows(2).all(|w| w[1].1 >= w[0].1));
    }
}
