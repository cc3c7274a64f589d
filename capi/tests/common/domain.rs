//! The documented domain (docs/DOMAIN.md) as numbers: the ranges over which
//! the property tests draw their inputs and at whose ends the extreme tests
//! sit. One place, so that the document, the properties and the extremes
//! cannot drift apart.
#![allow(dead_code)] // each test binary uses a subset

/// Particle radius R (m).
pub const RADIUS: (f64, f64) = (1e-6, 1.0);
/// Particle material density (kg/m^3); masses are `4/3 pi R^3 rho`.
pub const DENSITY: (f64, f64) = (1e2, 2e4);
/// Spring stiffness k_n, k_t (N/m).
pub const STIFFNESS: (f64, f64) = (1e2, 1e12);
/// Overlap as a fraction of the smaller radius.
pub const OVERLAP_FRACTION: (f64, f64) = (1e-15, 0.5);
/// Translational speed (m/s); also the bound on `|w| R` for rotations.
pub const SPEED: (f64, f64) = (0.0, 1e3);
/// Young's modulus E (Pa).
pub const YOUNGS_MODULUS: (f64, f64) = (1e5, 1e12);
/// Poisson ratio nu: the domain is (-1, 0.5]; accuracy is promised on this
/// closed sub-range.
pub const POISSON_RATIO: (f64, f64) = (-0.99, 0.5);
/// Fraction of critical damping zeta: domain [0, 1); accurate on this range.
pub const DAMPING_FRACTION: (f64, f64) = (0.0, 0.99);
/// Coefficient of restitution e: domain (0, 1]; accurate on this range.
pub const RESTITUTION: (f64, f64) = (1e-6, 1.0);
/// Coulomb friction coefficient mu.
pub const FRICTION: (f64, f64) = (0.0, 10.0);
/// Positions: centres lie within this many (R_i + R_j) of the origin (f32
/// kinematics resolve overlaps of a few ulp of |x|, see DOMAIN.md).
pub const POSITION_SPAN: f64 = 10.0;

/// Mass (kg) of a sphere of radius `r` (m) and density `rho` (kg/m^3).
pub fn sphere_mass(r: f64, rho: f64) -> f64 {
    4.0 / 3.0 * core::f64::consts::PI * r * r * r * rho
}

/// Cundall-Strack stable step `2 sqrt(m* / k)` (s) of a spring `k` (N/m)
/// between bodies of effective mass `m*` (kg): the time steps of the
/// collision properties are fractions of it.
pub fn stable_step(effective_mass: f64, stiffness: f64) -> f64 {
    2.0 * (effective_mass / stiffness).sqrt()
}
