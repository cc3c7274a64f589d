//! One particle's Voronoi or radical (power) cell, with plane walls, and the
//! first-order update of its volume.
//!
//! The truncated-sphere model (Persson2015, Eqs. 2 and 6 and the remark after
//! Eq. 16) needs, per particle, the volume `V` of its Voronoi cell and the
//! areas of the cell's faces. Most DEM hosts have no tessellation, so this
//! module computes one cell at a time from the particle and a list of
//! neighbours the host already has, without allocation and without global
//! state.
//!
//! - [`cell`]: [`Cell`], the cell as a convex polyhedron: a cube around the
//!   particle clipped by one half-space per neighbour (the bisector plane,
//!   or the radical plane for unequal radii) and per wall. Volume, face
//!   areas, face centroids, the security check that tells whether the
//!   neighbour list was long enough. Its parts: the candidate planes and
//!   their order (`cell/candidates.rs`), the cut by one plane
//!   (`cell/clip.rs`), what is read off the built cell
//!   (`cell/measure.rs`), the passes of one computation (`cell/build.rs`).
//! - [`linear`]: the derivatives of the volume with respect to the
//!   positions and radii of the particle, its neighbours and the walls
//!   (from face areas and centroids), the linearised volume between exact
//!   recomputations, and an error estimate that tells the host when to
//!   recompute.
//!
//! `docs/VORONOI.md` has the derivations, the capacities, the robustness
//! tolerances, the validation against voro++ and the measured costs.
//!
//! ## Which input gives the true cell
//!
//! The cell of particle `p` is the intersection of the half-spaces of the
//! neighbours and walls it is given, so it is the true Voronoi (radical)
//! cell when every particle that can cut it is listed. A particle `q` at
//! centre distance `d` with radius `R_q` can cut a cell whose vertices lie
//! within `r_max` of `p`'s centre only if its plane offset
//! `(d^2 + R_p^2 - R_q^2) / (2 d)` is below `r_max`, that is if
//! `d < r_max + sqrt(r_max^2 + R_q^2 - R_p^2)` (for equal radii: `d < 2
//! r_max`). [`Cell::security_distance`] returns this bound for the largest
//! radius among unlisted particles, and [`Cell::is_complete`] compares it
//! with the `cutoff` the host promised: "every particle whose centre is
//! within `cutoff` of `p`'s centre is in the list". The host can start with
//! its contact neighbour list and widen it for the few cells that fail.

pub mod cell;
pub mod linear;

pub use cell::{Cell, Face, FaceSource, Tessellation, MAX_FACES, MAX_INPUTS, MAX_VERTICES};
pub use linear::{FacePartner, LinearVolume, VolumeGradient, VolumePrediction};
