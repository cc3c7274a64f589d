//! C ABI of the Voigt micro-macro relations of a packing of equal spheres
//! (`demcontact::calibration::voigt`): packing from counts, moduli from contact
//! stiffnesses and back, dimensionless groups, and the critical step of a
//! linear contact.

use super::super::output;
use super::super::read;
use super::super::{CPrecision, Status};
use demcontact::calibration::timestep;
use demcontact::calibration::voigt;
use demcontact::calibration::voigt::{
    ContactStiffness, DimensionlessGroups, ElasticModuli, Packing,
};

/// Packing of `contacts` contacts between `particles` equal spheres of
/// radius `radius` in a volume `volume` (TriaxialVoigt Eqs. 20, 21, 25):
/// coordination number `2 contacts / particles`, porosity
/// `1 - particles (4/3) pi radius^3 / volume`.
///
/// - `contacts`, `particles`: counts, >= 1.
/// - `volume`: volume of the assembly (m^3), > 0.
/// - `radius`: particle radius (m), > 0.
/// - `out`: the packing.
///
/// Errors: `DC_STATUS_ERR_OUT_OF_DOMAIN` (a zero count, non-positive
/// volume or radius), `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_INCONSISTENT` (the spheres fill `volume` or more).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_packing_from_counts")]
pub(crate) unsafe fn packing_from_counts<T: CPrecision>(
    contacts: usize,
    particles: usize,
    volume: T,
    radius: T,
    out: *mut Packing<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(Packing::from_counts(contacts, particles, volume, radius))
        })
    }
}

/// Voigt elastic moduli of an isotropic packing of equal spheres with
/// linear contacts (TriaxialVoigt Eqs. 17, 22-24):
/// `K = n_c (1 - e) k_n / (6 pi r)`,
/// `G = n_c (1 - e) (2 k_n + 3 k_t) / (20 pi r)`,
/// `E = n_c (1 - e) k_n (2 k_n + 3 k_t) / (2 pi r (4 k_n + k_t))`,
/// `nu = (k_n - k_t) / (4 k_n + k_t)`. Upper estimates: sticking contacts,
/// no moments, uniform strain.
///
/// - `packing`: coordination number > 0, porosity in [0, 1), radius (m) > 0.
/// - `normal_stiffness`: k_n (N/m), > 0.
/// - `tangential_stiffness`: k_t (N/m), >= 0.
/// - `out`: E (Pa), nu, K (Pa), G (Pa).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[doc(alias = "dc_voigt_moduli")]
pub(crate) unsafe fn voigt_moduli<T: CPrecision>(
    packing: *const Packing<T>,
    normal_stiffness: T,
    tangential_stiffness: T,
    out: *mut ElasticModuli<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `packing` NULL or valid and aligned, as `read` needs.
    unsafe {
        output(out, || {
            crate::lift(voigt::moduli(
                &read(packing)?,
                normal_stiffness,
                tangential_stiffness,
            ))
        })
    }
}

/// Contact stiffnesses k_n, k_t whose Voigt moduli (`dc_voigt_moduli`) are
/// the target Young's modulus and Poisson ratio:
/// `k_t / k_n = (1 - 4 nu) / (1 + nu)`,
/// `k_n = 2 pi r E (4 + x) / (n_c (1 - e) (2 + 3 x))`, `x = k_t / k_n`.
///
/// - `packing`: as in `dc_voigt_moduli`.
/// - `youngs_modulus`: E (Pa), > 0.
/// - `poisson_ratio`: nu; attainable range (-1, 1/4] (1/4 gives k_t = 0).
/// - `out`: k_n, k_t (N/m).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (E <= 0, bad packing),
/// `DC_STATUS_ERR_NO_SOLUTION` (nu outside (-1, 1/4]: no k_t >= 0).
///
/// Accuracy: inverts `dc_voigt_moduli` to 1e3 eps of k_n (k_n 1e2 to
/// 1e12 N/m, k_t / k_n 0 to 1, n_c 3 to 14, porosity 0.25 to 0.6).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[doc(alias = "dc_voigt_stiffness_from_youngs_poisson")]
pub(crate) unsafe fn voigt_stiffness_from_youngs_poisson<T: CPrecision>(
    packing: *const Packing<T>,
    youngs_modulus: T,
    poisson_ratio: T,
    out: *mut ContactStiffness<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `packing` NULL or valid and aligned, as `read` needs.
    unsafe {
        output(out, || {
            crate::lift(voigt::stiffness_from_youngs_poisson(
                &read(packing)?,
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}

/// Contact stiffnesses k_n, k_t whose Voigt moduli are the target bulk and
/// shear moduli: `k_n = 6 pi r K / (n_c (1 - e))`,
/// `k_t = 4 pi r (5 G - 3 K) / (3 n_c (1 - e))`.
///
/// - `packing`: as in `dc_voigt_moduli`.
/// - `bulk_modulus`: K (Pa), > 0.
/// - `shear_modulus`: G (Pa), > 0; attainable G >= 3 K / 5.
/// - `out`: k_n, k_t (N/m).
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`, `DC_STATUS_ERR_NO_SOLUTION`
/// (G < 3 K / 5, beyond 8 ulp of rounding).
///
/// Accuracy: inverts `dc_voigt_moduli` to 1e3 eps of k_n (ranges as
/// `dc_voigt_stiffness_from_youngs_poisson`).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[doc(alias = "dc_voigt_stiffness_from_bulk_shear")]
pub(crate) unsafe fn voigt_stiffness_from_bulk_shear<T: CPrecision>(
    packing: *const Packing<T>,
    bulk_modulus: T,
    shear_modulus: T,
    out: *mut ContactStiffness<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `packing` NULL or valid and aligned, as `read` needs.
    unsafe {
        output(out, || {
            crate::lift(voigt::stiffness_from_bulk_shear(
                &read(packing)?,
                bulk_modulus,
                shear_modulus,
            ))
        })
    }
}

/// The dimensionless groups of TriaxialVoigt Eqs. 33-36 of moduli (measured or
/// from `dc_voigt_moduli`) with normal stiffness k_n, `a = n_c (1 - e) k_n /
/// (pi r)`: `youngs = 2 E / a`, `poisson = nu`, `bulk = 6 K / a`,
/// `shear = 2 G / a`. Compare with `dc_voigt_predicted_groups`.
///
/// - `packing`: as in `dc_voigt_moduli`.
/// - `normal_stiffness`: k_n (N/m), > 0.
/// - `moduli`: E, nu, K, G (any finite values).
/// - `out`: the four groups.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`, `DC_STATUS_ERR_NON_FINITE`,
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[doc(alias = "dc_voigt_dimensionless_groups")]
pub(crate) unsafe fn voigt_dimensionless_groups<T: CPrecision>(
    packing: *const Packing<T>,
    normal_stiffness: T,
    moduli: *const ElasticModuli<T>,
    out: *mut DimensionlessGroups<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs; `packing`, `moduli` NULL or valid and aligned, as `read` needs.
    unsafe {
        output(out, || {
            crate::lift(voigt::dimensionless_groups(
                &read(packing)?,
                normal_stiffness,
                &read(moduli)?,
            ))
        })
    }
}

/// Voigt prediction of the groups of `dc_voigt_dimensionless_groups`
/// (right-hand sides of TriaxialVoigt Eqs. 33-36) for `x = k_t / k_n`:
/// `(2 + 3x) / (4 + x)`, `(1 - x) / (4 + x)`, `1`, `(2 + 3x) / 10`.
///
/// - `stiffness_ratio`: x, >= 0.
/// - `out`: the four groups.
///
/// Errors: `DC_STATUS_ERR_NON_FINITE`, `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_voigt_predicted_groups")]
pub(crate) unsafe fn voigt_predicted_groups<T: CPrecision>(
    stiffness_ratio: T,
    out: *mut DimensionlessGroups<T>,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(voigt::predicted_groups(stiffness_ratio))
        })
    }
}

/// Critical step of the explicitly integrated linear spring-dashpot,
/// `(2 / omega0) (sqrt(1 + zeta^2) - zeta)`, `omega0 = sqrt(k / m*)`.
/// Assumes central differences / leapfrog, or velocity Verlet whose force
/// sees the half-step velocity (the dashpot lags half a step); one contact.
/// Apply a safety fraction.
///
/// - `effective_mass`: m* (kg), > 0 (a wall: the particle's mass).
/// - `stiffness`: k (N/m), > 0.
/// - `damping_fraction`: zeta, in [0, 1).
/// - `out`: critical time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[doc(alias = "dc_timestep_linear_critical")]
pub(crate) unsafe fn timestep_linear_critical<T: CPrecision>(
    effective_mass: T,
    stiffness: T,
    damping_fraction: T,
    out: *mut T,
) -> Status {
    // SAFETY: by the # Safety section of this function, `out` is NULL or valid for writes, as
    // `output` needs.
    unsafe {
        output(out, || {
            crate::lift(timestep::linear_critical(
                effective_mass,
                stiffness,
                damping_fraction,
            ))
        })
    }
}
