//! Linearised against exact Voronoi volumes (filled in once the Voronoi
//! module is part of the kernel).

/// Error of the linearised volume as a function of the steps since the last
/// exact computation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct VoronoiError {
    /// What was compressed, how.
    pub description: String,
    /// `(steps, max relative error, median relative error)`.
    pub by_steps: Vec<(usize, f64, f64)>,
}

/// The sweep; `None` without a Voronoi module.
#[must_use]
pub fn linearised_error() -> Option<VoronoiError> {
    None
}
