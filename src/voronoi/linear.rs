//! First-order change of a cell's volume when the particle, its neighbours
//! and the walls move, and when the error of that linearisation calls for
//! an exact recomputation.
//!
//! Seed 000 (Section 4, last paragraph) speeds up its simulations with "a
//! particle-based linear approximation of the Voronoi volume, with
//! intermittent exact volume calculations when needed". This module is
//! that approximation; the derivation is written out here and in
//! `docs/VORONOI.md`.
//!
//! ## Derivation
//!
//! The face shared with neighbour `j` lies on the points of equal power,
//! `phi(x) = |x - x_p|^2 - R_p^2 - |x - x_j|^2 + R_j^2 = 0`, and the cell is
//! `phi <= 0`. `grad_x phi = 2 (x_j - x_p) = 2 d n` (`d` the centre
//! distance, `n` the unit outward normal). When the parameters change by
//! `dx_p, dx_j, dR_p, dR_j`, the face point `x` moves along `n` by
//! `u(x) = -d phi / |grad phi|`:
//!
//! `u(x) = [ (x_j - x) . dx_j + (x - x_p) . dx_p + R_p dR_p - R_j dR_j ] / d`.
//!
//! For the bisector ([`Tessellation::Voronoi`]) drop the radius terms. `u`
//! is affine in `x`, so the volume swept by the face is its area times `u`
//! at its centroid `c_j`: `dV = sum_j A_j u_j(c_j)`, i.e.
//!
//! - `dV/dx_j = (A_j / d_j) (x_j - c_j)`,
//! - `dV/dx_p = sum_j (A_j / d_j) (c_j - x_p)`,
//! - `dV/dR_j = -A_j R_j / d_j`, `dV/dR_p = sum_j A_j R_p / d_j` (radical
//!   only).
//!
//! In words, for the bisector in the frame of `p`: writing
//! `c_j = x_p + (d_j / 2) n_j + t_j`, the face moves by half the relative
//! displacement along the normal, `n_j . dx_j / 2`, and turns about the
//! foot of the perpendicular as the line of centres turns by
//! `dx_j,tangential / d_j`, which moves its centroid by `-t_j . dx_j / d_j`.
//! A wall through the point `w` moves its face by its own displacement
//! along the cell's outward normal `n_out` (the opposite of the wall's
//! normal, which points into the cell): `dV/dw = A_w n_out`. Faces
//! of the starting cube move with the particle and add `A_b n_b` to
//! `dV/dx_p`. Translating everything together changes nothing:
//! `sum_j dV/dx_j + dV/dx_p + sum_w dV/dw = sum_f A_f n_f = 0`.
//!
//! ## Error and when to recompute
//!
//! The error of the linearisation is of second order in the displacements
//! relative to the particle. It has two sources: the edges of each face
//! move within the face plane at `(u_g - u_f cos theta) / sin theta` (faces
//! `f`, `g` meeting at dihedral angle with normals at angle `theta`), so the
//! faces' areas change while they move; and the planes' normals turn, which
//! moves them at second order by `|dx|^2 / d`. With `delta` the largest
//! relative displacement of a face partner (`|dx_j - dx_p| + |dR_j| +
//! |dR_p|`, walls `|dw - dx_p|`), both are bounded by
//!
//! `|V - V_lin| <= K delta^2`, `K = sum_e l_e / max(sin theta_e, 0.1) + S / h_min`
//!
//! where the sum runs over the edges of the cell (length `l_e`), `S` is the
//! surface area and `h_min` the smallest face distance. [`LinearVolume`]
//! stores `K` ([`LinearVolume::curvature`]); the host recomputes the cell
//! exactly when `K delta^2` exceeds its tolerance
//! ([`LinearVolume::recompute_displacement`] gives the `delta` at which it
//! does). The tests check `K delta^2` against the true error of random
//! displacements of packed cells. Faces that appear after the exact
//! computation (a neighbour not sharing a face then) start at a vertex and
//! grow with the cube of the approach; they are not in the estimate.

use super::cell::{Cell, Face, FaceSource, Tessellation};
use crate::real::Real;
use crate::vector::Vec3;

/// Derivatives of a cell's volume with respect to the position and radius
/// of one face partner (a neighbour or a wall).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VolumeGradient<T> {
    /// `dV/dx` of the neighbour's centre or of the wall's point (m^2).
    pub position: Vec3<T>,
    /// `dV/dR` of the neighbour's radius (m^2); 0 for walls and for
    /// [`Tessellation::Voronoi`].
    pub radius: T,
}

impl<T: Real> Face<T> {
    /// The derivatives of the volume of the cell this face belongs to with
    /// respect to the position and radius of the face's partner (module
    /// docs): `(A / d) (x_j - c)` and `-A R_j / d` for a neighbour,
    /// `A n_out` for a wall, zero for a face of the starting cube.
    #[must_use]
    pub fn volume_gradient(&self, tessellation: Tessellation) -> VolumeGradient<T> {
        match self.source {
            FaceSource::Neighbour(_) => {
                let d = self.centre_distance;
                if d <= T::ZERO {
                    return VolumeGradient::default();
                }
                let k = self.area / d;
                let radius = match tessellation {
                    Tessellation::Voronoi => T::ZERO,
                    Tessellation::Radical => -k * self.neighbour_radius,
                };
                VolumeGradient {
                    position: (self.normal * d - self.centroid) * k,
                    radius,
                }
            }
            FaceSource::Wall(_) => VolumeGradient {
                position: self.normal * self.area,
                radius: T::ZERO,
            },
            FaceSource::Bound => VolumeGradient::default(),
        }
    }
}

/// The first-order model of one cell's volume, taken from an exact cell.
///
/// The per-partner derivatives come from [`Face::volume_gradient`]; the
/// host keeps them (per face partner) with this value until the next exact
/// computation.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearVolume<T> {
    /// Volume at the exact computation (m^3).
    pub volume: T,
    /// `dV/dx_p` of the particle's own centre (m^2).
    pub particle: Vec3<T>,
    /// `dV/dR_p` of the particle's own radius (m^2); 0 for
    /// [`Tessellation::Voronoi`].
    pub particle_radius: T,
    /// `K` of the error estimate `|V - V_lin| <= K delta^2` (m), see the
    /// module docs.
    pub curvature: T,
}

/// A linearised volume and its estimated error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VolumePrediction<T> {
    /// `V0 + sum of gradient . displacement` (m^3), clamped at 0.
    pub volume: T,
    /// Estimated absolute error `K delta^2` (m^3).
    pub error: T,
}

impl<T: Real> LinearVolume<T> {
    /// The linear model of `cell` (which must be a computed cell; an empty
    /// or failed one gives zeros).
    #[must_use]
    pub fn new(cell: &Cell<T>) -> Self {
        let tessellation = cell.tessellation();
        let mut particle = Vec3::ZERO;
        let mut particle_radius = T::ZERO;
        let mut h_min = T::MAX;
        for f in cell.faces() {
            match f.source {
                FaceSource::Neighbour(_) if f.centre_distance > T::ZERO => {
                    let k = f.area / f.centre_distance;
                    particle += f.centroid * k;
                    if tessellation == Tessellation::Radical {
                        particle_radius += k * cell.radius();
                    }
                }
                FaceSource::Bound => particle += f.normal * f.area,
                _ => {}
            }
            if f.area > T::ZERO {
                h_min = h_min.min(f.distance.abs());
            }
        }
        let s = cell.surface_area();
        let curvature = if h_min > T::ZERO && h_min < T::MAX {
            cell.edge_weight() + s / h_min
        } else {
            cell.edge_weight()
        };
        Self {
            volume: cell.volume(),
            particle,
            particle_radius,
            curvature,
        }
    }

    /// The linearised volume after the particle moved by
    /// `particle_displacement` (m) and its radius changed by
    /// `particle_radius_change` (m), and each face partner `k` with
    /// gradient `partners[k].0` moved by `partners[k].1` (m) and changed
    /// its radius by `partners[k].2` (m; 0 for walls), all since the exact
    /// computation. Partners not listed are taken as fixed.
    #[must_use]
    pub fn predict<I>(
        &self,
        particle_displacement: Vec3<T>,
        particle_radius_change: T,
        partners: I,
    ) -> VolumePrediction<T>
    where
        I: IntoIterator<Item = (VolumeGradient<T>, Vec3<T>, T)>,
    {
        let mut v = self.volume
            + self.particle.dot(particle_displacement)
            + self.particle_radius * particle_radius_change;
        let mut delta = T::ZERO;
        for (g, dx, dr) in partners {
            v += g.position.dot(dx) + g.radius * dr;
            delta = delta.max((dx - particle_displacement).norm() + dr.abs());
        }
        delta += particle_radius_change.abs();
        VolumePrediction {
            volume: v.max(T::ZERO),
            error: self.curvature * delta * delta,
        }
    }

    /// The relative displacement `delta` (m) at which the estimated error
    /// `K delta^2` reaches `tolerance` (m^3): recompute exactly once the
    /// partners have moved this far relative to the particle. Infinite
    /// (`T::MAX`) for a cell with `K = 0` (empty).
    #[must_use]
    pub fn recompute_displacement(&self, tolerance: T) -> T {
        if self.curvature > T::ZERO {
            (tolerance.max(T::ZERO) / self.curvature).sqrt()
        } else {
            T::MAX
        }
    }
}
