//! C ABI: damping maps, time-step estimates, Voigt micro-macro relations,
//! compression analysis and restitution maps (`demcontact::calibration`).
//!
//! Each function returns `dc_status` and writes its result to `*out` only
//! on success: `DC_STATUS_ERR_NULL_POINTER` for a NULL `out` (or another
//! NULL pointer), `DC_STATUS_ERR_NON_FINITE` for NaN/inf input,
//! `DC_STATUS_ERR_OUT_OF_DOMAIN` for input outside the stated domain (and
//! for inputs each in their domain whose result would overflow, become NaN,
//! or underflow to zero where it must be positive), and where a function
//! says so `DC_STATUS_ERR_NO_SOLUTION` or
//! `DC_STATUS_ERR_INCONSISTENT`.
//!
//! Arrays (the compression fits) are passed as a pointer followed by its
//! length; a NULL pointer is accepted with length 0 only.

use super::{output, read, Status};
use crate::Error;
use demcontact::calibration::compression::{self, HeckelFit, KawakitaFit};
use demcontact::calibration::restitution;
use demcontact::calibration::timestep;
use demcontact::calibration::voigt::{
    self, ContactStiffness, DimensionlessGroups, ElasticModuli, Packing,
};

/// The array `ptr[0..len]`: empty for `len == 0` (any `ptr`),
/// `Err(NullPointer)` for a NULL `ptr` with `len > 0`, `Err(OutOfDomain)`
/// for a length no array of `T` can have.
///
/// # Safety
/// A non-NULL `ptr` points to `len` readable, aligned elements that are not
/// written during the call.
#[inline]
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], Error> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Error::NullPointer);
    }
    if len > isize::MAX as usize / core::mem::size_of::<T>().max(1) {
        return Err(Error::OutOfDomain);
    }
    // SAFETY: non-NULL, length within the bound of `from_raw_parts`, and
    // valid by the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts(ptr, len) })
}

/// Coefficient of restitution `e = exp(-pi zeta / sqrt(1 - zeta^2))` of the unclamped linear spring-dashpot (TriaxialVoigt Eq. 7).
///
/// - `damping_fraction`: fraction of critical damping zeta, in [0, 1).
/// - `out`: restitution e, in [0, 1] (0 once it underflows: zeta above
///   about 0.99999, 0.9995 in the f32 twin).
///
/// Accuracy: the closed form to a few eps; non-increasing in zeta.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_restitution_from_damping_fraction(
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || crate::lift(restitution::linear(damping_fraction))) }
}

/// Single-precision twin of `dc_restitution_from_damping_fraction`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_restitution_from_damping_fraction_f32(
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe { output(out, || crate::lift(restitution::linear(damping_fraction))) }
}

/// Damping fraction `zeta = -ln e / sqrt(pi^2 + ln^2 e)` that gives restitution `e` with the unclamped linear spring-dashpot.
///
/// - `restitution`: coefficient of restitution e, in (0, 1].
/// - `out`: damping fraction zeta, in [0, 1).
///
/// Accuracy: inverse of `dc_restitution_from_damping_fraction` to
/// 64 eps / (1 - zeta) (absolute) over e in [1e-6, 1].
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_damping_fraction_from_restitution(
    restitution: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::linear_damping_fraction(restitution))
        })
    }
}

/// Single-precision twin of `dc_damping_fraction_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_damping_fraction_from_restitution_f32(
    restitution: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::linear_damping_fraction(restitution))
        })
    }
}

/// Contact duration `t_c = pi / (omega0 sqrt(1 - zeta^2))`, `omega0 = sqrt(k_n / m*)`, of the unclamped linear spring-dashpot.
///
/// - `stiffness`: normal stiffness k_n (N/m), > 0.
/// - `effective_mass`: effective mass m* (kg), > 0.
/// - `damping_fraction`: zeta, in [0, 1).
/// - `out`: contact duration (s).
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_linear_contact_duration(
    stiffness: f64,
    effective_mass: f64,
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::linear_contact_duration(
                stiffness,
                effective_mass,
                damping_fraction,
            ))
        })
    }
}

/// Single-precision twin of `dc_linear_contact_duration`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_linear_contact_duration_f32(
    stiffness: f32,
    effective_mass: f32,
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::linear_contact_duration(
                stiffness,
                effective_mass,
                damping_fraction,
            ))
        })
    }
}

/// Cundall-Strack critical step `2 sqrt(m / k)` of an undamped linear spring (Persson2013 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: critical time step (s); apply a safety fraction.
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_cundall_strack(
    mass: f64,
    stiffness: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::cundall_strack(
                mass, stiffness,
            ))
        })
    }
}

/// Single-precision twin of `dc_timestep_cundall_strack`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_cundall_strack_f32(
    mass: f32,
    stiffness: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::cundall_strack(
                mass, stiffness,
            ))
        })
    }
}

/// Tsuji et al.'s step `T / 10`, `T = 2 pi sqrt(m / k)` (Persson2013 sec. 3.2).
///
/// - `mass`: particle mass m (kg), > 0.
/// - `stiffness`: contact stiffness k (N/m), > 0.
/// - `out`: time step (s).
///
/// Accuracy: the closed form to 8 eps; a result that would overflow or
/// underflow is `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_tsuji(mass: f64, stiffness: f64, out: *mut f64) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::tsuji(mass, stiffness))
        })
    }
}

/// Single-precision twin of `dc_timestep_tsuji`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_tsuji_f32(mass: f32, stiffness: f32, out: *mut f32) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::tsuji(mass, stiffness))
        })
    }
}

/// Rayleigh step `pi R sqrt(rho / G) / (0.1631 nu + 0.8766)`, `G = E / (2 (1 + nu))` (Persson2013 sec. 3.2).
///
/// - `radius`: particle radius R (m), > 0.
/// - `density`: density rho (kg/m^3), > 0.
/// - `youngs_modulus`: Young's modulus E (Pa), > 0.
/// - `poisson_ratio`: Poisson ratio nu, in (-1, 0.5].
/// - `out`: Rayleigh time step (s); apply a safety fraction.
///
/// Accuracy: the closed form to 16 eps (R 1e-6 to 1 m, E 1e5 to 1e12 Pa);
/// a result that would overflow or underflow is
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_rayleigh(
    radius: f64,
    density: f64,
    youngs_modulus: f64,
    poisson_ratio: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::rayleigh(
                radius,
                density,
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}

/// Single-precision twin of `dc_timestep_rayleigh`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_rayleigh_f32(
    radius: f32,
    density: f32,
    youngs_modulus: f32,
    poisson_ratio: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(demcontact::calibration::timestep::rayleigh(
                radius,
                density,
                youngs_modulus,
                poisson_ratio,
            ))
        })
    }
}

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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_packing_from_counts(
    contacts: usize,
    particles: usize,
    volume: f64,
    radius: f64,
    out: *mut Packing<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(Packing::from_counts(contacts, particles, volume, radius))
        })
    }
}

/// Single-precision twin of `dc_packing_from_counts`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_packing_from_counts_f32(
    contacts: usize,
    particles: usize,
    volume: f32,
    radius: f32,
    out: *mut Packing<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_moduli(
    packing: *const Packing<f64>,
    normal_stiffness: f64,
    tangential_stiffness: f64,
    out: *mut ElasticModuli<f64>,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Single-precision twin of `dc_voigt_moduli`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_moduli_f32(
    packing: *const Packing<f32>,
    normal_stiffness: f32,
    tangential_stiffness: f32,
    out: *mut ElasticModuli<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_stiffness_from_youngs_poisson(
    packing: *const Packing<f64>,
    youngs_modulus: f64,
    poisson_ratio: f64,
    out: *mut ContactStiffness<f64>,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Single-precision twin of `dc_voigt_stiffness_from_youngs_poisson`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_stiffness_from_youngs_poisson_f32(
    packing: *const Packing<f32>,
    youngs_modulus: f32,
    poisson_ratio: f32,
    out: *mut ContactStiffness<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_stiffness_from_bulk_shear(
    packing: *const Packing<f64>,
    bulk_modulus: f64,
    shear_modulus: f64,
    out: *mut ContactStiffness<f64>,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Single-precision twin of `dc_voigt_stiffness_from_bulk_shear`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_stiffness_from_bulk_shear_f32(
    packing: *const Packing<f32>,
    bulk_modulus: f32,
    shear_modulus: f32,
    out: *mut ContactStiffness<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_dimensionless_groups(
    packing: *const Packing<f64>,
    normal_stiffness: f64,
    moduli: *const ElasticModuli<f64>,
    out: *mut DimensionlessGroups<f64>,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Single-precision twin of `dc_voigt_dimensionless_groups`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_dimensionless_groups_f32(
    packing: *const Packing<f32>,
    normal_stiffness: f32,
    moduli: *const ElasticModuli<f32>,
    out: *mut DimensionlessGroups<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_predicted_groups(
    stiffness_ratio: f64,
    out: *mut DimensionlessGroups<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(voigt::predicted_groups(stiffness_ratio))
        })
    }
}

/// Single-precision twin of `dc_voigt_predicted_groups`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_voigt_predicted_groups_f32(
    stiffness_ratio: f32,
    out: *mut DimensionlessGroups<f32>,
) -> Status {
    // SAFETY: forwarded contract.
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_linear_critical(
    effective_mass: f64,
    stiffness: f64,
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Single-precision twin of `dc_timestep_linear_critical`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_linear_critical_f32(
    effective_mass: f32,
    stiffness: f32,
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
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

/// Maximal overlap of a head-on elastic Hertz impact,
/// `delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)`.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: relative normal speed v (m/s), > 0.
/// - `out`: delta_max (m).
///
/// Accuracy: the energy balance (8/15) E* sqrt(R*) delta^(5/2) = m* v^2 / 2
/// to 64 eps over E* 1e5 to 1e12 Pa, R* 1e-6 to 1 m, v 1e-3 to 1e3 m/s.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_max_overlap(
    effective_modulus: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_max_overlap(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_hertz_max_overlap`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_max_overlap_f32(
    effective_modulus: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_max_overlap(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Duration of a head-on elastic Hertz impact, `t_c = 2.9432752 delta_max / v`.
///
/// - Arguments as in `dc_hertz_max_overlap`.
/// - `out`: t_c (s).
///
/// Accuracy: 2.9432752 delta_max / v to 16 eps.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_contact_duration(
    effective_modulus: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_contact_duration(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_hertz_contact_duration`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_contact_duration_f32(
    effective_modulus: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_contact_duration(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Time step for Hertz contacts: `fraction * t_c` at the largest expected
/// impact speed (`t_c` of `dc_hertz_contact_duration`). Common practice:
/// 20 to 50 steps per collision (fraction 0.05 to 0.02).
///
/// - Arguments as in `dc_hertz_max_overlap`, and
/// - `fraction`: in (0, 1].
/// - `out`: time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_hertz_impact(
    effective_modulus: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_impact(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
                fraction,
            ))
        })
    }
}

/// Single-precision twin of `dc_timestep_hertz_impact`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_hertz_impact_f32(
    effective_modulus: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_impact(
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
                fraction,
            ))
        })
    }
}

/// Local critical step of a Hertz contact at an overlap: the step of
/// `dc_timestep_linear_critical` with the tangent stiffness
/// `2 E* sqrt(R* delta)` (frozen coefficients). Evaluate at the largest
/// expected overlap; apply a safety fraction.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `overlap`: delta (m), > 0.
/// - `damping_fraction`: zeta, in [0, 1).
/// - `out`: critical time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_hertz_local(
    effective_modulus: f64,
    effective_radius: f64,
    effective_mass: f64,
    overlap: f64,
    damping_fraction: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_local(
                effective_modulus,
                effective_radius,
                effective_mass,
                overlap,
                damping_fraction,
            ))
        })
    }
}

/// Single-precision twin of `dc_timestep_hertz_local`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_hertz_local_f32(
    effective_modulus: f32,
    effective_radius: f32,
    effective_mass: f32,
    overlap: f32,
    damping_fraction: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::hertz_local(
                effective_modulus,
                effective_radius,
                effective_mass,
                overlap,
                damping_fraction,
            ))
        })
    }
}

/// Heckel transform `ln(1 / (1 - D))` of a relative density (Persson2013 Eq. 11).
///
/// - `relative_density`: D, in (0, 1).
/// - `out`: the transform.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_transform(relative_density: f64, out: *mut f64) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_transform(relative_density))
        })
    }
}

/// Single-precision twin of `dc_heckel_transform`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_transform_f32(relative_density: f32, out: *mut f32) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_transform(relative_density))
        })
    }
}

/// Relative density of the Heckel model, `D = 1 - exp(-(K P + A))`.
///
/// - `slope`: K (1/Pa), finite.
/// - `intercept`: A, finite.
/// - `pressure`: P (Pa), >= 0.
/// - `out`: D (may be <= 0 where `K P + A <= 0`).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_density(
    slope: f64,
    intercept: f64,
    pressure: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_density(slope, intercept, pressure))
        })
    }
}

/// Single-precision twin of `dc_heckel_density`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_density_f32(
    slope: f32,
    intercept: f32,
    pressure: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_density(slope, intercept, pressure))
        })
    }
}

/// Degree of compression `C = (h0 - h) / h0` (Persson2013 Eq. 12).
///
/// - `initial_height`: h0 (m), > 0.
/// - `height`: h (m), >= 0.
/// - `out`: C (negative if the bed expanded).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_degree_of_compression(
    initial_height: f64,
    height: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::degree_of_compression(initial_height, height))
        })
    }
}

/// Single-precision twin of `dc_degree_of_compression`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_degree_of_compression_f32(
    initial_height: f32,
    height: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::degree_of_compression(initial_height, height))
        })
    }
}

/// Degree of compression of the Kawakita model, `C = a b P / (1 + b P)`
/// (Persson2013 Eq. 12).
///
/// - `a`: in (0, 1].
/// - `b`: (1/Pa), > 0.
/// - `pressure`: P (Pa), >= 0.
/// - `out`: C.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_compression(
    a: f64,
    b: f64,
    pressure: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_compression(a, b, pressure))
        })
    }
}

/// Single-precision twin of `dc_kawakita_compression`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_compression_f32(
    a: f32,
    b: f32,
    pressure: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_compression(a, b, pressure))
        })
    }
}

/// Heckel fit (Persson2013 Eq. 11): least squares of `ln(1 / (1 - D))` on P
/// over the points with `p_min <= P <= p_max`; slope K, intercept A, yield
/// pressure 1/K, standard errors, R^2.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `relative_density`, `relative_density_len`: D_i, in (0, 1) in range.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_fit_density(
    pressure: *const f64,
    pressure_len: usize,
    relative_density: *const f64,
    relative_density_len: usize,
    p_min: f64,
    p_max: f64,
    out: *mut HeckelFit<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                p_min,
                p_max,
            ))
        })
    }
}

/// Single-precision twin of `dc_heckel_fit_density`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_fit_density_f32(
    pressure: *const f32,
    pressure_len: usize,
    relative_density: *const f32,
    relative_density_len: usize,
    p_min: f32,
    p_max: f32,
    out: *mut HeckelFit<f32>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                p_min,
                p_max,
            ))
        })
    }
}

/// Heckel fit (Persson2013 Eq. 11) from bed heights, with `D = h_s / h`.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `height`, `height_len`: bed heights h_i (m), > h_s in range.
/// - `solid_height`: h_s (m), > 0: bed height at zero porosity.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_fit_height(
    pressure: *const f64,
    pressure_len: usize,
    height: *const f64,
    height_len: usize,
    solid_height: f64,
    p_min: f64,
    p_max: f64,
    out: *mut HeckelFit<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                solid_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Single-precision twin of `dc_heckel_fit_height`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_heckel_fit_height_f32(
    pressure: *const f32,
    pressure_len: usize,
    height: *const f32,
    height_len: usize,
    solid_height: f32,
    p_min: f32,
    p_max: f32,
    out: *mut HeckelFit<f32>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::heckel_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                solid_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Kawakita fit (Persson2013 Eqs. 12-13): least squares of `P / C` on P,
/// `C = (h0 - h) / h0`, over the points with `p_min <= P <= p_max` and
/// `P > 0`; a, b, the line, standard errors, R^2.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `height`, `height_len`: bed heights h_i (m), in (0, h0) in range.
/// - `initial_height`: h0 (m), > 0.
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_fit_height(
    pressure: *const f64,
    pressure_len: usize,
    height: *const f64,
    height_len: usize,
    initial_height: f64,
    p_min: f64,
    p_max: f64,
    out: *mut KawakitaFit<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                initial_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Single-precision twin of `dc_kawakita_fit_height`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_fit_height_f32(
    pressure: *const f32,
    pressure_len: usize,
    height: *const f32,
    height_len: usize,
    initial_height: f32,
    p_min: f32,
    p_max: f32,
    out: *mut KawakitaFit<f32>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_height(
                slice(pressure, pressure_len)?,
                slice(height, height_len)?,
                initial_height,
                p_min,
                p_max,
            ))
        })
    }
}

/// Kawakita fit (Persson2013 Eqs. 12-13) from relative densities, with
/// `C = 1 - D0 / D`.
///
/// - `pressure`, `pressure_len`: P_i (Pa).
/// - `relative_density`, `relative_density_len`: D_i, in (D0, 1] in range.
/// - `initial_density`: D0, in (0, 1).
/// - `p_min`, `p_max`: pressure range (Pa), 0 <= p_min <= p_max, finite.
/// - `out`: the fit.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER` (NULL array with non-zero length,
/// or NULL `out`), `DC_STATUS_ERR_INCONSISTENT` (lengths differ),
/// `DC_STATUS_ERR_NON_FINITE` (any point, bound or parameter),
/// `DC_STATUS_ERR_OUT_OF_DOMAIN` (bounds, parameter, or a point in the
/// range outside the transform's domain), `DC_STATUS_ERR_NO_SOLUTION`
/// (fewer than 3 usable points, one pressure only, or unphysical fitted
/// parameters).
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_fit_density(
    pressure: *const f64,
    pressure_len: usize,
    relative_density: *const f64,
    relative_density_len: usize,
    initial_density: f64,
    p_min: f64,
    p_max: f64,
    out: *mut KawakitaFit<f64>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                initial_density,
                p_min,
                p_max,
            ))
        })
    }
}

/// Single-precision twin of `dc_kawakita_fit_density`.
///
/// # Safety
/// Non-NULL pointers must be valid and aligned; each array pointer is NULL (only with length 0) or points to that many readable elements; `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_kawakita_fit_density_f32(
    pressure: *const f32,
    pressure_len: usize,
    relative_density: *const f32,
    relative_density_len: usize,
    initial_density: f32,
    p_min: f32,
    p_max: f32,
    out: *mut KawakitaFit<f32>,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(compression::kawakita_fit_density(
                slice(pressure, pressure_len)?,
                slice(relative_density, relative_density_len)?,
                initial_density,
                p_min,
                p_max,
            ))
        })
    }
}

/// Yield speed of the Thornton-Ning law,
/// `v_y = sqrt(pi^5 p_y^5 R*^3 / (30 E*^4 m*))`: head-on impacts slower than
/// this stay elastic.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `out`: v_y (m/s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_yield_velocity(
    effective_modulus: f64,
    yield_pressure: f64,
    effective_radius: f64,
    effective_mass: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_yield_velocity(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
            ))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_yield_velocity`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_yield_velocity_f32(
    effective_modulus: f32,
    yield_pressure: f32,
    effective_radius: f32,
    effective_mass: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_yield_velocity(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
            ))
        })
    }
}

/// Restitution of a head-on Thornton-Ning impact (closed form, docs/REFERENCES.md TN):
/// with `r = v_y / v_i`,
/// `e = sqrt(6 sqrt(3) / 5) sqrt(1 - r^2/6) (r / (r + 2 sqrt(6/5 - r^2/5)))^(1/4)`;
/// 1 for `v_i <= v_y`. Assumes no maximal plastic overlap is reached.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v_i (m/s), >= 0.
/// - `out`: e, in (0, 1]; positive also where `v_y / v_i` underflows
///   (formed from the fourth roots).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_restitution(
    effective_modulus: f64,
    yield_pressure: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_restitution_f32(
    effective_modulus: f32,
    yield_pressure: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// The Thornton-Ning closed form as a function of `r = v_y / v_i` alone
/// (1 for `r >= 1`).
///
/// - `speed_ratio`: r, > 0 (subnormal included).
/// - `out`: e, in (0, 1]; about `1.185 r^(1/4)` for small r, never 0.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_restitution_from_speed_ratio(
    speed_ratio: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_from_speed_ratio(speed_ratio))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_restitution_from_speed_ratio`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_restitution_from_speed_ratio_f32(
    speed_ratio: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_from_speed_ratio(speed_ratio))
        })
    }
}

/// Inverse of `dc_thornton_ning_restitution_from_speed_ratio` on (0, 1]:
/// the ratio `r = v_y / v_i` that gives restitution `e` (1 for `e = 1`).
///
/// - `restitution`: e, in (0, 1].
/// - `out`: r, in (0, 1].
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` when r would be below the
/// smallest normal number (e below about 4e-10 in f32, 1.5e-77 in f64).
///
/// Accuracy: inverts `dc_thornton_ning_restitution_from_speed_ratio` to
/// 1e4 eps relative (speed ratios 1e-3 and up).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_speed_ratio_from_restitution(
    restitution: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_speed_ratio(restitution))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_speed_ratio_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_speed_ratio_from_restitution_f32(
    restitution: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_speed_ratio(restitution))
        })
    }
}

/// Yield pressure p_y for which a head-on Thornton-Ning impact at `v_i` has
/// restitution `e` (valid for that speed only; for `e = 1` the smallest p_y
/// that keeps the impact elastic).
///
/// - `restitution`: e, in (0, 1].
/// - `effective_modulus`: E* (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v_i (m/s), > 0.
/// - `out`: p_y (Pa).
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` as in
/// `dc_thornton_ning_speed_ratio_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_yield_pressure_from_restitution(
    restitution: f64,
    effective_modulus: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_yield_pressure(
                restitution,
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_yield_pressure_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_yield_pressure_from_restitution_f32(
    restitution: f32,
    effective_modulus: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::thornton_ning_yield_pressure(
                restitution,
                effective_modulus,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Maximal overlap of a head-on Thornton-Ning impact, from energy balance on
/// the loading curve (Hertz to delta_y, then linear with slope pi p_y R*).
/// Assumes no maximal plastic overlap is reached.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v (m/s), > 0.
/// - `out`: delta_max (m).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_max_overlap(
    effective_modulus: f64,
    yield_pressure: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_max_overlap(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_thornton_ning_max_overlap`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_thornton_ning_max_overlap_f32(
    effective_modulus: f32,
    yield_pressure: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_max_overlap(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Critical step of a head-on Thornton-Ning impact at speed v: the undamped
/// linear step with the stiffest tangent of the impact, at the start of
/// unloading, which equals the Hertz tangent `2 E* sqrt(R* delta_max)` at
/// the impact's `delta_max` (`dc_thornton_ning_max_overlap`). Apply a safety
/// fraction.
///
/// - `effective_modulus`: E* (Pa), > 0.
/// - `yield_pressure`: p_y (Pa), > 0.
/// - `effective_radius`: R* (m), > 0.
/// - `effective_mass`: m* (kg), > 0.
/// - `impact_speed`: v (m/s), > 0, the fastest expected impact.
/// - `out`: critical time step (s).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_thornton_ning_impact(
    effective_modulus: f64,
    yield_pressure: f64,
    effective_radius: f64,
    effective_mass: f64,
    impact_speed: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_impact(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

/// Single-precision twin of `dc_timestep_thornton_ning_impact`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_timestep_thornton_ning_impact_f32(
    effective_modulus: f32,
    yield_pressure: f32,
    effective_radius: f32,
    effective_mass: f32,
    impact_speed: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(timestep::thornton_ning_impact(
                effective_modulus,
                yield_pressure,
                effective_radius,
                effective_mass,
                impact_speed,
            ))
        })
    }
}

fn clamp_flag(clamp: u32) -> Result<bool, crate::Error> {
    match clamp {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(crate::Error::UnknownOption),
    }
}

/// Restitution of a head-on impact under the Hertz law damped with a
/// fraction of critical damping on the local stiffness `2 E* sqrt(R* delta)`
/// (exact closed form, docs/LAWS.md; independent of speed, stiffness and
/// mass). Unclamped: `exp(-alpha pi / sqrt(5 - alpha^2))`,
/// `alpha = sqrt(6) zeta`, and 0 from zeta = 0.9129 on (the contact never
/// separates). Clamped: positive, about `5 / (24 zeta^2)` for large zeta.
///
/// - `damping_fraction`: zeta, >= 0 (any finite value; f32 up to FLT_MAX).
/// - `clamp`: 1 if the total normal force is clamped at zero, 0 if not;
///   other values give `DC_STATUS_ERR_UNKNOWN_OPTION`.
/// - `out`: e, in [0, 1]; 0 also where it underflows the type.
///
/// Accuracy: a few ulps of `ln e`; non-increasing in zeta up to that
/// rounding.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_restitution(
    damping_fraction: f64,
    clamp: u32,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz(damping_fraction, clamp_flag(clamp)?))
        })
    }
}

/// Single-precision twin of `dc_hertz_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_restitution_f32(
    damping_fraction: f32,
    clamp: u32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz(damping_fraction, clamp_flag(clamp)?))
        })
    }
}

/// Inverse of `dc_hertz_restitution`: the damping fraction that gives
/// restitution `e` (exact; unclamped in closed form, clamped by bisection
/// on the closed form; microseconds).
///
/// - `restitution`: e, in (0, 1].
/// - `clamp`: 1 clamped, 0 unclamped.
/// - `out`: zeta, >= 0.
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` for e below 3e-3 (unclamped)
/// or 1e-3 (clamped): there a prepared model no longer delivers e to 1e-5
/// (docs/LAWS.md). The refused range is that one interval.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_damping_fraction_from_restitution(
    restitution: f64,
    clamp: u32,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_damping_fraction(
                restitution,
                clamp_flag(clamp)?,
            ))
        })
    }
}

/// Single-precision twin of `dc_hertz_damping_fraction_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_damping_fraction_from_restitution_f32(
    restitution: f32,
    clamp: u32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_damping_fraction(
                restitution,
                clamp_flag(clamp)?,
            ))
        })
    }
}

/// Tsuji's damping parameter `alpha` for restitution `e`, by Marshall's
/// polynomial fit of the unclamped law (within 0.0011 in e for
/// 0.1 <= e <= 1; not valid for the clamped law, which rebounds more).
///
/// - `restitution`: e, in [0.1, 1].
/// - `out`: alpha, >= 0.
///
/// Errors: also `DC_STATUS_ERR_NO_SOLUTION` for 0 < e < 0.1, where the fit
/// fails (0.05 would give 0.052).
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_tsuji_alpha_from_restitution(
    restitution: f64,
    out: *mut f64,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_tsuji_alpha(restitution))
        })
    }
}

/// Single-precision twin of `dc_hertz_tsuji_alpha_from_restitution`.
///
/// # Safety
/// `out` is NULL or valid for writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dc_hertz_tsuji_alpha_from_restitution_f32(
    restitution: f32,
    out: *mut f32,
) -> Status {
    // SAFETY: forwarded contract.
    unsafe {
        output(out, || {
            crate::lift(restitution::hertz_tsuji_alpha(restitution))
        })
    }
}
