//! The Voronoi cell of the report: a packing, the cost of the exact cell
//! per particle, and the error of the linearised volume against the exact
//! cell as a function of the steps since the last exact computation.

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

fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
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
        let a = (4.0 * core::f64::consts::PI / 6.0 / 0.6).cbrt();
        let mut s = 7u64;
        let basis = [
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.0],
            [0.5, 0.0, 0.5],
            [0.0, 0.5, 0.5],
        ];
        let mut x = Vec::new();
        for i in 0..m {
            for j in 0..m {
                for k in 0..m {
                    for b in basis {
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
        let walls = box_walls([l; 3]);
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
    let stored: Vec<(LinearVolume<f64>, Vec<Face<f64>>)> = (0..n)
        .map(|i| {
            p.cell(i, &mut cell).expect("cell");
            cell.compute_error_weights();
            (LinearVolume::new(&cell), cell.faces().collect())
        })
        .collect();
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
