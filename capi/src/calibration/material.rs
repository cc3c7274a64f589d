//! C ABI of the material and parameter helpers (`demcontact::material`):
//! effective moduli, radius and mass of a pair, the Hertz and Mindlin
//! stiffnesses, and the EPSD rolling law's `normal_stiffness` from a target
//! rolling stiffness.
//!
//! A typical chain from the materials to a model spec: `E*` from
//! `dc_effective_youngs_modulus` (or `_rigid` for a wall) into
//! `dc_hertz_spec.effective_modulus`, `G*` from `dc_effective_shear_modulus`
//! into `dc_mindlin_spec.effective_shear_modulus`, and `R*`, `m*` with the
//! stiffness helpers for time steps and representative stiffnesses.

use super::super::output;
use super::super::{CPrecision, Status};
use demcontact::material;

/// Effective Young's modulus of two bodies,
/// `E* = 1 / ((1 - nu_i^2) / E_i + (1 - nu_j^2) / E_j)` (Persson2013
/// Eq. 5; docs/REFERENCES.md Notation): the `effective_modulus` of
/// `dc_hertz_spec` and `dc_thornton_ning_spec`.
///
/// - `youngs_modulus_i`, `youngs_modulus_j`: E (Pa), > 0.
/// - `poisson_ratio_i`, `poisson_ratio_j`: nu, in (-1, 0.5].
/// - `out`: E* (Pa).
///
/// A rigid wall: `dc_effective_youngs_modulus_rigid`.
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_youngs_modulus")]
pub(crate) unsafe fn effective_youngs_modulus<T: CPrecision>(
    youngs_modulus_i: T,
    poisson_ratio_i: T,
    youngs_modulus_j: T,
    poisson_ratio_j: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_youngs_modulus` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_youngs_modulus_of(
                youngs_modulus_i,
                poisson_ratio_i,
                youngs_modulus_j,
                poisson_ratio_j,
            ))
        })
    }
}

/// Effective Young's modulus of a body against a rigid wall,
/// `E* = E / (1 - nu^2)` (the limit `E_j -> infinity` of
/// `dc_effective_youngs_modulus`).
///
/// - `youngs_modulus`: E (Pa), > 0.
/// - `poisson_ratio`: nu, in (-1, 0.5].
/// - `out`: E* (Pa).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_youngs_modulus_rigid")]
pub(crate) unsafe fn effective_youngs_modulus_rigid<T: CPrecision>(
    youngs_modulus: T,
    poisson_ratio: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_youngs_modulus_rigid` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_youngs_modulus_rigid_of(
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}

/// Effective shear modulus of two bodies,
/// `G* = 1 / ((2 - nu_i) / G_i + (2 - nu_j) / G_j)` with
/// `G = E / (2 (1 + nu))` (Persson2013 Eq. 8; docs/REFERENCES.md
/// Notation): the `effective_shear_modulus` of `dc_mindlin_spec`.
///
/// - Arguments as in `dc_effective_youngs_modulus`.
/// - `out`: G* (Pa).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_shear_modulus")]
pub(crate) unsafe fn effective_shear_modulus<T: CPrecision>(
    youngs_modulus_i: T,
    poisson_ratio_i: T,
    youngs_modulus_j: T,
    poisson_ratio_j: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_shear_modulus` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_shear_modulus_of(
                youngs_modulus_i,
                poisson_ratio_i,
                youngs_modulus_j,
                poisson_ratio_j,
            ))
        })
    }
}

/// Effective shear modulus of a body against a rigid wall,
/// `G* = G / (2 - nu)` (the limit of `dc_effective_shear_modulus`).
///
/// - Arguments as in `dc_effective_youngs_modulus_rigid`.
/// - `out`: G* (Pa).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_shear_modulus_rigid")]
pub(crate) unsafe fn effective_shear_modulus_rigid<T: CPrecision>(
    youngs_modulus: T,
    poisson_ratio: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_shear_modulus_rigid` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_shear_modulus_rigid_of(
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}

/// Effective radius of two spheres, `R* = R_i R_j / (R_i + R_j)`
/// (docs/REFERENCES.md Notation), computed without intermediate overflow.
/// A sphere on a flat wall: `R* = R_i` (no call needed).
///
/// - `radius_i`, `radius_j`: R (m), > 0.
/// - `out`: R* (m).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_radius")]
pub(crate) unsafe fn effective_radius<T: CPrecision>(
    radius_i: T,
    radius_j: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_radius` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_radius(radius_i, radius_j))
        })
    }
}

/// Effective mass of two bodies, `m* = m_i m_j / (m_i + m_j)`
/// (docs/REFERENCES.md Notation). A body on a fixed wall: `m* = m_i`.
///
/// - `mass_i`, `mass_j`: m (kg), > 0.
/// - `out`: m* (kg).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_effective_mass")]
pub(crate) unsafe fn effective_mass<T: CPrecision>(mass_i: T, mass_j: T, out: *mut T) -> Status {
    // SAFETY: the `# Safety` section of `dc_effective_mass` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::effective_mass(mass_i, mass_j))
        })
    }
}

/// Hertz force coefficient `K = (4/3) E* sqrt(R*)` (N/m^1.5) of
/// `F = K delta^(3/2)` (Hertz1882; Persson2013 Eq. 5;
/// docs/REFERENCES.md H).
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `out`: K (N/m^1.5).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_force_coefficient")]
pub(crate) unsafe fn hertz_force_coefficient<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_hertz_force_coefficient` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::hertz_force_coefficient(
                effective_modulus,
                effective_radius,
            ))
        })
    }
}

/// Local normal stiffness of a Hertz contact,
/// `k_n = dF/d(delta) = 2 E* a` with the contact radius
/// `a = sqrt(R* delta)` (N/m; the derivative of Persson2013 Eq. 5;
/// docs/REFERENCES.md H). Use it for a time step
/// (`dc_timestep_linear_critical`) or as the `normal_stiffness` of a law
/// that takes a representative one.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `overlap`: delta (m), > 0.
/// - `out`: k_n (N/m).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_hertz_normal_stiffness")]
pub(crate) unsafe fn hertz_normal_stiffness<T: CPrecision>(
    effective_modulus: T,
    effective_radius: T,
    overlap: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_hertz_normal_stiffness` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::hertz_normal_stiffness(
                effective_modulus,
                effective_radius,
                overlap,
            ))
        })
    }
}

/// Tangential stiffness of the Mindlin law, `k_t = 8 G* a` with
/// `a = sqrt(R* delta)` (N/m; MindlinDeresiewicz1953 in the form of
/// DiRenzoDiMaio2004; Persson2013 Eq. 8; docs/REFERENCES.md M).
///
/// - `effective_shear_modulus`: G* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `overlap`: delta (m), > 0.
/// - `out`: k_t (N/m).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_mindlin_tangential_stiffness")]
pub(crate) unsafe fn mindlin_tangential_stiffness<T: CPrecision>(
    effective_shear_modulus: T,
    effective_radius: T,
    overlap: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_mindlin_tangential_stiffness` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::mindlin_tangential_stiffness(
                effective_shear_modulus,
                effective_radius,
                overlap,
            ))
        })
    }
}

/// The `normal_stiffness` of `dc_epsd_spec` that gives the rolling
/// stiffness `k_r` at the effective radius `R*`: the inverse of
/// `k_r = 2.25 k_n mu_r'^2 R*^2` (Ai2011 model type C;
/// docs/REFERENCES.md RF), `k_n = k_r / (2.25 (mu_r' R*)^2)`.
///
/// - `rolling_stiffness`: the target k_r (N m / rad), > 0.
/// - `rolling_friction`: `dc_epsd_spec.rolling_friction`, mu_r' = mu_r / R*,
///   > 0 (at 0 the law has no stiffness to match).
/// - `effective_radius`: R* (m), > 0; for a polydisperse scene, the R* at
///   which k_r is wanted (k_r scales as R*^2).
/// - `out`: k_n (N/m).
///
/// Accuracy: a few ulps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_epsd_normal_stiffness")]
pub(crate) unsafe fn epsd_normal_stiffness<T: CPrecision>(
    rolling_stiffness: T,
    rolling_friction: T,
    effective_radius: T,
    out: *mut T,
) -> Status {
    // SAFETY: the `# Safety` section of `dc_epsd_normal_stiffness` (this body's, which its C caller promises)
    // makes `out` NULL or valid and aligned for writes, as `output` needs; `output` tests NULL and
    // writes only on success.
    unsafe {
        output(out, || {
            crate::lift(material::epsd_normal_stiffness(
                rolling_stiffness,
                rolling_friction,
                effective_radius,
            ))
        })
    }
}
