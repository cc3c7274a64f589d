//! First-order change of a cell's volume when the particle, its neighbours
//! and the walls move, and when the error of that linearisation calls for
//! an exact recomputation.
//!
//! Persson2015 (Section 4, last paragraph) speeds up its simulations with "a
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
//! relative to the particle (translating everything together changes
//! nothing, so work in the particle's frame: partner `f` moves by `r_f =
//! dx_f - dx_p`). Write `V(t)` for the volume along the motion; the error
//! is `V''/2` at second order, and `V''` has two parts.
//!
//! - The faces' areas change while they move. An edge between faces `f`
//!   and `g` (normals at angle `theta`) moves within face `f` at
//!   `(u_g - u_f cos theta) / sin theta`, so the boundary part of `V''` is
//!   `sum_e l_e [2 u_f u_g - (u_f^2 + u_g^2) cos theta] / sin theta`. With
//!   `u_bar_f` the largest normal displacement over face `f` and
//!   `2 u_f u_g <= u_f^2 + u_g^2` this is at most `sum_f W_f u_bar_f^2`,
//!   `W_f = sum over the edges of f of l_e (1 + |cos theta_e|) / sin
//!   theta_e` ([`Face::edge_weight`], with `sin theta >= 0.1`).
//!   `u_bar_f = |u_f(c_f)| + |R terms| + |r_perp| rho_f / d_f`: the
//!   displacement at the centroid plus the turn of the plane, `r_perp / d`,
//!   over the face's extent `rho_f` ([`Face::extent`]).
//! - The planes themselves move at second order. The plane between `x_p`
//!   and `x_j + t r` has its normal `n(t)` turn at `n' = r_perp / d` and
//!   `n'' = -(2 r_n r_perp + |r_perp|^2 n) / d^2` (`r_n = r . n`), and its
//!   foot moves along it; a point of the face at in-plane offset `y` from
//!   the foot moves at second order by `zeta'' = (|r_perp|^2 + 2 |y| |r_n|
//!   |r_perp| / d) / d` for the bisector. The radical plane, at
//!   `h = (D + Delta / D) / 2` with `D = |d + t r|` and `Delta = R_p^2 -
//!   R_j^2`, adds `Delta (2 r_n^2 - |r_perp|^2) / (2 D^3)`, bounded with
//!   `kappa = |Delta| / d^2 = |2 h / d - 1|`, and radius changes add
//!   `(dR_p^2 + dR_j^2 + 2 (|dR_p| + |dR_j|) |r_n|) / d`. Integrated over
//!   the face: `P_f = (A_f / d_f) [(1 + kappa) |r_perp|^2 + 2 rho_f |r_n|
//!   |r_perp| / d_f + kappa r_n^2 + (radius terms)]`. A purely radial
//!   motion of a bisector gives 0, as it must. Walls do not turn.
//!
//! So the estimate, exact at second order for a uniformly compressed cube
//! (`3 e^2 V` for a strain `e`), is
//!
//! `|V - V_lin| <~ E = 1/2 sum_f (W_f u_bar_f^2 + P_f) + E_round`
//!
//! with the rounding floor `E_round = eps (32 sum_f A_f (|h_f| + rho_f) + 4
//! (|V0| + sum of |first-order terms|))`: the exact cells themselves are
//! rounded (vertices to a few eps of the cell's size, slivers below the
//! classification tolerance ignored), so for small motions the true
//! difference between an exact recomputation and `V_lin` is rounding, which
//! the second-order terms alone underestimate (in f32 below strains of
//! about 3e-4). `E_round` is about `230 eps V` for a cube (`3e-5 V` in f32, `5e-14
//! V` in f64): a relative tolerance below it recomputes every step.
//!
//! ([`VolumePrediction::error`]; call [`Cell::compute_error_weights`] at
//! the exact computation, otherwise `W_f = rho_f = 0` and only part of the
//! second term remains). The host recomputes the cell exactly when `E`
//! exceeds its tolerance. The tests check `E` against the true error of
//! random and of compressive motions. Faces that appear after the exact
//! computation (a neighbour not sharing a face then) start at a vertex and
//! grow with the cube of the approach; they are not in the estimate.

use super::cell::{Cell, Face, FaceSource, Tessellation};
use crate::real::Real;
use crate::vector::Vec3;

/// The rounding floor of the error estimate, in units of `eps sum_f A_f
/// (|h_f| + rho_f)`: see [`LinearVolume::predict`].
const ROUNDING: f64 = 32.0;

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

/// What the linearised volume needs of one face: the derivatives, and the
/// geometry of the error estimate. Made by [`Face::partner`] at the exact
/// computation; a host keeps it (or the C `dc_voronoi_face`) until the
/// next one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FacePartner<T> {
    /// What the face is shared with.
    pub source: FaceSource,
    /// The derivatives of the volume ([`Face::volume_gradient`]).
    pub gradient: VolumeGradient<T>,
    /// Area (m^2).
    pub area: T,
    /// Unit outward normal.
    pub normal: Vec3<T>,
    /// Centre distance of a neighbour (m); 0 for walls and cube faces.
    pub centre_distance: T,
    /// Signed distance from the particle centre to the face plane (m).
    pub distance: T,
    /// [`Face::edge_weight`] (m).
    pub edge_weight: T,
    /// [`Face::extent`] (m).
    pub extent: T,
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

    /// What [`LinearVolume::predict`] needs of this face.
    #[must_use]
    pub fn partner(&self, tessellation: Tessellation) -> FacePartner<T> {
        FacePartner {
            source: self.source,
            gradient: self.volume_gradient(tessellation),
            area: self.area,
            normal: self.normal,
            centre_distance: self.centre_distance,
            distance: self.distance,
            edge_weight: self.edge_weight,
            extent: self.extent,
        }
    }
}

/// The first-order model of one cell's volume, taken from an exact cell.
///
/// The per-partner data come from [`Face::partner`]; the host keeps them
/// with this value until the next exact computation.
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
}

/// A linearised volume and its estimated error.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VolumePrediction<T> {
    /// `V0 + sum of gradient . displacement` (m^3), clamped at 0.
    pub volume: T,
    /// The error estimate `E` of the module docs (m^3), its rounding floor
    /// included.
    pub error: T,
}

impl<T: Real> LinearVolume<T> {
    /// The linear model of `cell` (which must be a computed cell; an empty
    /// or failed one gives zeros).
    #[must_use]
    pub fn new(cell: &Cell<T>) -> Self {
        let (particle, particle_radius) = cell.particle_gradient();
        Self {
            volume: cell.volume(),
            particle,
            particle_radius,
        }
    }

    /// The linearised volume after the particle moved by
    /// `particle_displacement` (m) and its radius changed by
    /// `particle_radius_change` (m), and each face partner moved by
    /// `displacement` (m) and changed its radius by `radius_change` (m; 0
    /// for walls), all since the exact computation, given as `(partner,
    /// displacement, radius_change)`. Pass every face of the cell (a fixed
    /// partner with zero displacement): a face left out is taken as fixed
    /// in the volume but is missing from the error estimate.
    #[must_use]
    pub fn predict<I>(
        &self,
        particle_displacement: Vec3<T>,
        particle_radius_change: T,
        partners: I,
    ) -> VolumePrediction<T>
    where
        I: IntoIterator<Item = (FacePartner<T>, Vec3<T>, T)>,
    {
        let mut v = self.volume
            + self.particle.dot(particle_displacement)
            + self.particle_radius * particle_radius_change;
        let mut twice_error = T::ZERO;
        // The rounding floor: sum of A (|h| + rho), and of the first-order
        // terms' magnitudes.
        let mut size = T::ZERO;
        let mut first = v.abs();
        let drp = particle_radius_change.abs();
        for (f, dx, dr) in partners {
            let dv = f.gradient.position.dot(dx) + f.gradient.radius * dr;
            v += dv;
            first += dv.abs();
            size += f.area * (f.distance.abs() + f.extent);
            if f.source == FaceSource::Bound || f.area <= T::ZERO {
                continue;
            }
            // In the particle's frame.
            let r = dx - particle_displacement;
            let u_c = f.gradient.position.dot(r) / f.area;
            let mut u_bar = u_c.abs();
            if f.centre_distance > T::ZERO {
                let d = f.centre_distance;
                let r_n = r.dot(f.normal).abs();
                let r_perp2 = (r.norm_squared() - r_n * r_n).max(T::ZERO);
                let r_perp = r_perp2.sqrt();
                let drj = dr.abs();
                u_bar += (f.gradient.radius * dr).abs() / f.area + drp + r_perp * f.extent / d;
                let kappa = (T::TWO * f.distance / d - T::ONE).abs();
                twice_error += f.area / d
                    * ((T::ONE + kappa) * r_perp2
                        + T::TWO * f.extent * r_n * r_perp / d
                        + kappa * r_n * r_n
                        + drp * drp
                        + drj * drj
                        + T::TWO * (drp + drj) * r_n);
            }
            twice_error += f.edge_weight * u_bar * u_bar;
        }
        VolumePrediction {
            volume: if v > T::ZERO { v } else { T::ZERO },
            error: twice_error * T::HALF
                + T::EPSILON * T::c(ROUNDING) * size
                + T::EPSILON * T::c(4.0) * first,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Wall;
    use crate::voronoi::cell::tests::{box_walls, random_scene, v, Rng, Scene};
    use std::vec::Vec;

    /// Cell of particle `i` of a scene from explicit positions and radii.
    fn cell_of<T: Real>(
        cell: &mut Cell<T>,
        tess: Tessellation,
        pos: &[Vec3<T>],
        radii: &[T],
        walls: &[Wall<T>],
        i: usize,
    ) {
        cell.compute(tess, pos[i], radii[i], pos, radii, walls, T::c(10.0))
            .unwrap();
    }

    fn scene_t<T: Real>(sc: &Scene) -> (Vec<Vec3<T>>, Vec<T>, [Wall<T>; 6]) {
        (
            sc.centres.iter().map(|p| v(p[0], p[1], p[2])).collect(),
            sc.radii.iter().map(|&r| T::c(r)).collect(),
            box_walls(sc.lo, sc.hi),
        )
    }

    #[test]
    fn cube_closed_form() {
        // Cubic lattice, spacing 2 r: moving the +x neighbour by dx moves
        // the +x face by dx / 2 (dV/dx_j = A/2 = 2 r^2 along x); moving it
        // sideways turns the face about its centre (no first-order change).
        let r = 0.3;
        let mut pos = std::vec![v::<f64>(0.0, 0.0, 0.0)];
        for k in 0..3 {
            for s in [-1.0, 1.0] {
                let mut p = [0.0; 3];
                p[k] = 2.0 * r * s;
                pos.push(v(p[0], p[1], p[2]));
            }
        }
        let radii = std::vec![r; pos.len()];
        let mut cell = Cell::<f64>::new();
        cell_of(&mut cell, Tessellation::Voronoi, &pos, &radii, &[], 0);
        let lin = LinearVolume::new(&cell);
        assert!((lin.volume - 8.0 * r * r * r).abs() < 1e-14);
        assert!(lin.particle.norm() < 1e-14);
        for f in cell.faces() {
            let g = f.volume_gradient(Tessellation::Voronoi);
            assert!((g.position - f.normal * (2.0 * r * r)).norm() < 1e-14);
            assert_eq!(g.radius, 0.0);
        }
        // Radical with equal radii: growing R_p by dR moves every face out
        // by R_p dR / d = dR / 2, so dV/dR_p = 6 A / 2 = 12 r^2, and
        // dV/dR_j = -A R_j / d = -2 r^2 per face.
        cell_of(&mut cell, Tessellation::Radical, &pos, &radii, &[], 0);
        let lin = LinearVolume::new(&cell);
        assert!((lin.particle_radius - 12.0 * r * r).abs() < 1e-14);
        for f in cell.faces() {
            let g = f.volume_gradient(Tessellation::Radical);
            assert!((g.radius + 2.0 * r * r).abs() < 1e-14);
        }
    }

    /// Central differences of the exact volume against the gradients, for
    /// the particle, every face neighbour and every wall of several cells.
    fn finite_differences<T: Real>(step: f64, tol: f64) {
        let sc = random_scene(31, 60, true);
        let (pos, radii, walls) = scene_t::<T>(&sc);
        let mut cell = Cell::<T>::new();
        let mut probe = Cell::<T>::new();
        let h = T::c(step);
        for tess in [Tessellation::Voronoi, Tessellation::Radical] {
            for i in (0..pos.len()).step_by(7) {
                cell_of(&mut cell, tess, &pos, &radii, &walls, i);
                let lin = LinearVolume::new(&cell);
                let scale = cell.surface_area().to_f64();
                let mut fd = |moved: &[Vec3<T>], rr: &[T], ww: &[Wall<T>]| {
                    cell_of(&mut probe, tess, moved, rr, ww, i);
                    probe.volume().to_f64()
                };
                let axis = |k: usize| match k {
                    0 => v::<T>(1.0, 0.0, 0.0),
                    1 => v::<T>(0.0, 1.0, 0.0),
                    _ => v::<T>(0.0, 0.0, 1.0),
                };
                let check = |what: &str, fd: f64, g: f64| {
                    assert!(
                        (fd - g).abs() <= tol * scale,
                        "{what}: fd {fd} gradient {g}"
                    );
                };
                for k in 0..3 {
                    let mut p = pos.clone();
                    p[i] += axis(k) * h;
                    let up = fd(&p, &radii, &walls);
                    p[i] = pos[i] - axis(k) * h;
                    let down = fd(&p, &radii, &walls);
                    let g = [lin.particle.x, lin.particle.y, lin.particle.z][k].to_f64();
                    check("particle", (up - down) / (2.0 * step), g);
                }
                if tess == Tessellation::Radical {
                    let mut rr = radii.clone();
                    rr[i] += h;
                    let up = fd(&pos, &rr, &walls);
                    rr[i] = radii[i] - h;
                    let down = fd(&pos, &rr, &walls);
                    check(
                        "particle radius",
                        (up - down) / (2.0 * step),
                        lin.particle_radius.to_f64(),
                    );
                }
                let faces: Vec<Face<T>> = cell.faces().collect();
                for f in &faces {
                    let g = f.volume_gradient(tess);
                    match f.source {
                        FaceSource::Neighbour(j) => {
                            for k in 0..3 {
                                let mut p = pos.clone();
                                p[j] += axis(k) * h;
                                let up = fd(&p, &radii, &walls);
                                p[j] = pos[j] - axis(k) * h;
                                let down = fd(&p, &radii, &walls);
                                let gk = [g.position.x, g.position.y, g.position.z][k].to_f64();
                                check("neighbour", (up - down) / (2.0 * step), gk);
                            }
                            let mut rr = radii.clone();
                            rr[j] += h;
                            let up = fd(&pos, &rr, &walls);
                            rr[j] = radii[j] - h;
                            let down = fd(&pos, &rr, &walls);
                            check(
                                "neighbour radius",
                                (up - down) / (2.0 * step),
                                g.radius.to_f64(),
                            );
                        }
                        FaceSource::Wall(w) => {
                            for k in 0..3 {
                                let mut ww = walls;
                                ww[w].point += axis(k) * h;
                                let up = fd(&pos, &radii, &ww);
                                ww[w].point = walls[w].point - axis(k) * h;
                                let down = fd(&pos, &radii, &ww);
                                let gk = [g.position.x, g.position.y, g.position.z][k].to_f64();
                                check("wall", (up - down) / (2.0 * step), gk);
                            }
                        }
                        FaceSource::Bound => panic!("bounded cell"),
                    }
                }
                // Translating everything changes nothing.
                let mut sum = lin.particle;
                for f in &faces {
                    sum += f.volume_gradient(tess).position;
                }
                assert!(sum.norm().to_f64() <= tol * scale);
            }
        }
    }

    #[test]
    fn gradients_match_finite_differences_f64() {
        finite_differences::<f64>(1e-6, 1e-8);
    }

    #[test]
    fn gradients_match_finite_differences_f32() {
        finite_differences::<f32>(2e-3, 2e-3);
    }

    /// The error estimate bounds the true error of the linearised volume
    /// when every particle and wall moves at random by up to `amp`, and
    /// when the whole packing is compressed.
    #[test]
    fn error_estimate_bounds_the_error() {
        let sc = random_scene(21, 120, true);
        let (pos, radii, walls) = scene_t::<f64>(&sc);
        let mut cell = Cell::<f64>::new();
        let mut exact = Cell::<f64>::new();
        let mut rng = Rng(9);
        let mut ratios = Vec::new();
        let (mut err_small, mut change_small) = (0.0, 0.0);
        let centre = v::<f64>(1.5, 0.25, 3.0);
        for tess in [Tessellation::Voronoi, Tessellation::Radical] {
            for i in 0..pos.len() {
                cell_of(&mut cell, tess, &pos, &radii, &walls, i);
                cell.compute_error_weights();
                let lin = LinearVolume::new(&cell);
                let faces: Vec<Face<f64>> = cell.faces().collect();
                // Random motions, then a compression by `amp` towards the
                // box centre with 10 % of it at random on top.
                for (case, &amp) in [1e-4, 1e-3, 1e-2, 3e-2, 1e-3, 1e-2].iter().enumerate() {
                    let compress = case >= 4;
                    let noise = if compress { 0.1 * amp } else { amp };
                    let mut jitter = || {
                        v::<f64>(
                            rng.uniform() - 0.5,
                            rng.uniform() - 0.5,
                            rng.uniform() - 0.5,
                        ) * (2.0 * noise)
                    };
                    let dx: Vec<Vec3<f64>> = pos
                        .iter()
                        .map(|p| {
                            let j = jitter();
                            if compress {
                                (centre - *p) * amp + j
                            } else {
                                j
                            }
                        })
                        .collect();
                    let dw: Vec<Vec3<f64>> = walls
                        .iter()
                        .map(|w| {
                            let j = jitter();
                            if compress {
                                (centre - w.point).reject(w.normal * -1.0) * 0.0
                                    + w.normal * (w.normal.dot(centre - w.point) * amp)
                                    + j
                            } else {
                                j
                            }
                        })
                        .collect();
                    let dr: Vec<f64> = pos.iter().map(|_| (rng.uniform() - 0.5) * noise).collect();
                    let moved: Vec<Vec3<f64>> = pos.iter().zip(&dx).map(|(p, d)| *p + *d).collect();
                    let grown: Vec<f64> = radii.iter().zip(&dr).map(|(r, d)| r + d).collect();
                    let mut w2 = walls;
                    for (w, d) in w2.iter_mut().zip(&dw) {
                        w.point += *d;
                    }
                    let partners = faces.iter().map(|f| {
                        let p = f.partner(tess);
                        match f.source {
                            FaceSource::Neighbour(k) => (p, dx[k], dr[k]),
                            FaceSource::Wall(k) => (p, dw[k], 0.0),
                            FaceSource::Bound => (p, dx[i], 0.0),
                        }
                    });
                    let pred = lin.predict(dx[i], dr[i], partners);
                    cell_of(&mut exact, tess, &moved, &grown, &w2, i);
                    let err = (exact.volume() - pred.volume).abs();
                    assert!(
                        err <= pred.error,
                        "cell {i}, case {case}: error {err:e} > estimate {:e}",
                        pred.error
                    );
                    ratios.push(err / pred.error);
                    if amp <= 1e-3 && !compress {
                        err_small += err;
                        change_small += (exact.volume() - lin.volume).abs();
                    }
                }
            }
        }
        // For small motions the first-order model removes nearly all of the
        // change.
        assert!(
            err_small < 0.01 * change_small,
            "{err_small:e} vs {change_small:e}"
        );
        ratios.sort_by(|a, b| a.partial_cmp(b).unwrap());
        // Not uselessly loose either.
        let median = ratios[ratios.len() / 2];
        assert!(median > 0.02, "median error / estimate {median}");
    }

    #[test]
    fn compressed_cube_estimate_is_exact_at_second_order() {
        // Cubic lattice compressed by a strain e: V = V0 (1 - e)^3, so the
        // error of the linear model is 3 e^2 V0 - e^3 V0, and the estimate
        // is 3 e^2 V0.
        let r = 0.5;
        let e = 1e-3;
        let mut pos = std::vec![v::<f64>(0.0, 0.0, 0.0)];
        for i in -1i32..=1 {
            for j in -1i32..=1 {
                for k in -1i32..=1 {
                    if (i, j, k) != (0, 0, 0) {
                        pos.push(v(
                            2.0 * r * i as f64,
                            2.0 * r * j as f64,
                            2.0 * r * k as f64,
                        ));
                    }
                }
            }
        }
        let radii = std::vec![r; pos.len()];
        let mut cell = Cell::<f64>::new();
        cell_of(&mut cell, Tessellation::Voronoi, &pos, &radii, &[], 0);
        cell.compute_error_weights();
        let lin = LinearVolume::new(&cell);
        let partners = cell.faces().map(|f| {
            let FaceSource::Neighbour(k) = f.source else {
                panic!()
            };
            (f.partner(Tessellation::Voronoi), pos[k] * -e, 0.0)
        });
        let pred = lin.predict(Vec3::ZERO, 0.0, partners);
        let v0 = 8.0 * r * r * r;
        assert!((pred.volume - v0 * (1.0 - 3.0 * e)).abs() < 1e-14);
        // The second-order term, and the rounding floor: six faces of area
        // 4 r^2 at h = r with corners sqrt(2) r from their centroids; first-
        // order terms V0 and 6 A e r.
        let size = 6.0 * 4.0 * r * r * (r + 2f64.sqrt() * r);
        let floor = f64::EPSILON * (ROUNDING * size + 4.0 * (v0 + 6.0 * 4.0 * r * r * e * r));
        assert!(
            (pred.error - 3.0 * e * e * v0 - floor).abs() < 1e-12 * e * e * v0,
            "{}",
            pred.error
        );
        let actual = v0 * (1.0 - e).powi(3);
        assert!((actual - pred.volume).abs() <= pred.error);
    }

    /// Small compressions in both precisions: the true error of the
    /// linearised volume is then the rounding of the two exact cells, which
    /// the estimate covers with its rounding floor (without it, in f32 the
    /// estimate is below the error for strains under about 3e-4).
    fn rounding_floor<T: Real>() -> f64 {
        let sc = random_scene(23, 120, true);
        let (pos, radii, walls) = scene_t::<T>(&sc);
        let mut cell = Cell::<T>::new();
        let mut exact = Cell::<T>::new();
        let centre = v::<T>(1.5, 0.25, 3.0);
        let mut worst = 0.0f64;
        for tess in [Tessellation::Voronoi, Tessellation::Radical] {
            for i in 0..pos.len() {
                cell_of(&mut cell, tess, &pos, &radii, &walls, i);
                cell.compute_error_weights();
                let lin = LinearVolume::new(&cell);
                let faces: Vec<Face<T>> = cell.faces().collect();
                for strain in [0.0, 1e-7, 1e-6, 1e-5, 1e-4, 3e-4] {
                    let e = T::c(strain);
                    let dx: Vec<Vec3<T>> = pos.iter().map(|p| (centre - *p) * e).collect();
                    let dw: Vec<Vec3<T>> = walls
                        .iter()
                        .map(|w| w.normal * (w.normal.dot(centre - w.point) * e))
                        .collect();
                    let moved: Vec<Vec3<T>> = pos.iter().zip(&dx).map(|(p, d)| *p + *d).collect();
                    let mut w2 = walls;
                    for (w, d) in w2.iter_mut().zip(&dw) {
                        w.point += *d;
                    }
                    let partners = faces.iter().map(|f| {
                        let p = f.partner(tess);
                        match f.source {
                            FaceSource::Neighbour(k) => (p, dx[k], T::ZERO),
                            FaceSource::Wall(k) => (p, dw[k], T::ZERO),
                            FaceSource::Bound => (p, dx[i], T::ZERO),
                        }
                    });
                    let pred = lin.predict(dx[i], T::ZERO, partners);
                    cell_of(&mut exact, tess, &moved, &radii, &w2, i);
                    let err = (exact.volume() - pred.volume).abs().to_f64();
                    let est = pred.error.to_f64();
                    assert!(
                        err <= est,
                        "cell {i}, strain {strain}: error {err:e} > estimate {est:e} (V {})",
                        exact.volume().to_f64()
                    );
                    worst = worst.max(err / est);
                }
            }
        }
        worst
    }

    #[test]
    fn rounding_floor_f64() {
        let worst = rounding_floor::<f64>();
        assert!(worst > 1e-3, "floor far above the rounding: {worst}");
    }

    #[test]
    fn rounding_floor_f32() {
        let worst = rounding_floor::<f32>();
        assert!(worst > 1e-2, "floor far above the rounding: {worst}");
    }
}
