//! The speed/accuracy report of demcontact (`perf/report.sh`,
//! `docs/PERFORMANCE.md`).
//!
//! - [`floor`]: the hand-written C floors (`c/floor.c`), same arithmetic as
//!   the kernel's batch paths;
//! - [`laws`]: the four law combinations, their parameters and their paths;
//! - [`data`]: the contacts every path evaluates and one loop per path;
//! - [`errors`]: the error sweeps (f32 against f64, Newton against the
//!   closed-form cubic, linearised against exact Voronoi volumes);
//! - [`packing`]: the LAMMPS packing and a host pair loop around the batch;
//! - [`voronoi`]: the Voronoi packing, and the linearised volume against the
//!   exact cell;
//! - [`estimates`]: reading criterion's results.
//!
//! These modules are also the scenes of every criterion benchmark of the
//! project (`perf/benches/`: `paths` for the report; `contact`, `laws`,
//! `truncated_sphere`, `voronoi`), so that no benchmark carries its own
//! copy of a packing, a pair generator or a precision trait.

pub mod data;
pub mod errors;
pub mod estimates;
pub mod floor;
pub mod laws;
pub mod packing;
pub mod voronoi;

#[cfg(test)]
mod tests;
