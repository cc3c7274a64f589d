//! Calibration of the adhesive elastic laws (JKR, DMT;
//! [`crate::normal::adhesive`]): pull-off force and separation, and the
//! Tabor parameter that tells which of the two limits holds.
//!
//! All take the surface energy `gamma` (J/m^2) as the laws do (LAMMPS's
//! `jkr` / `dmt` parameter); the work of adhesion is `w = 2 gamma`.

use crate::error::{positive, positive_result, Error};
use crate::real::Real;

/// Which limit of adhesive elastic contact a Tabor parameter selects
/// ([`tabor_parameter`]; Johnson & Greenwood 1997, J. Colloid Interface
/// Sci. 192, 326, adhesion map).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AdhesionRegime {
    /// `mu < 0.1`: DMT (small, stiff, weakly adhesive bodies).
    Dmt,
    /// `0.1 <= mu <= 5`: the transition (Maugis-Dugdale), where neither
    /// limit holds: a warning band.
    Transition,
    /// `mu > 5`: JKR (large, soft, strongly adhesive bodies).
    Jkr,
}

/// The Tabor parameter `mu = (R* w^2 / (E*^2 z_0^3))^(1/3)` (Tabor 1977,
/// J. Colloid Interface Sci. 58, 2; Maugis 1992, J. Colloid Interface Sci.
/// 150, 243, who writes it `lambda = 1.157 mu`) for effective radius `R*`
/// (m), surface energy `gamma` (J/m^2, `w = 2 gamma`), effective modulus
/// `E*` (Pa) and equilibrium separation `z_0` (m, typically 3e-10 to
/// 4e-10), with the regime it selects ([`AdhesionRegime`]).
///
/// Domain: every argument finite and > 0 (`Err(OutOfDomain)` /
/// `Err(NonFinite)`); a result that is not finite and positive (an
/// extreme ratio) is `Err(OutOfDomain)`.
pub fn tabor_parameter<T: Real>(
    effective_radius: T,
    surface_energy: T,
    effective_modulus: T,
    equilibrium_separation: T,
) -> Result<(T, AdhesionRegime), Error> {
    let r = positive(effective_radius)?;
    let w = T::TWO * positive(surface_energy)?;
    let e = positive(effective_modulus)?;
    let z = positive(equilibrium_separation)?;
    // (R* w^2 / (E*^2 z0^3))^(1/3) = (R*)^(1/3) (w / E*)^(2/3) / z0,
    // grouped so that f32 neither overflows nor underflows.
    let q = (w / e).cbrt();
    let mu = positive_result(r.cbrt() * q * q / z)?;
    let regime = if mu < T::c(0.1) {
        AdhesionRegime::Dmt
    } else if mu > T::c(5.0) {
        AdhesionRegime::Jkr
    } else {
        AdhesionRegime::Transition
    };
    Ok((mu, regime))
}

/// The pull-off force magnitude (N) of JKR, `(3/2) pi w R*` (Johnson et
/// al. 1971), or of DMT, `2 pi w R*` (Derjaguin et al. 1975), at effective
/// radius `R*` (m) and surface energy `gamma` (J/m^2, `w = 2 gamma`).
/// Domain: finite, > 0.
pub fn pulloff_force<T: Real>(
    effective_radius: T,
    surface_energy: T,
    jkr: bool,
) -> Result<T, Error> {
    let r = positive(effective_radius)?;
    let g = positive(surface_energy)?;
    let factor = if jkr { T::c(3.0) } else { T::c(4.0) };
    positive_result(factor * T::PI * g * r)
}

/// The JKR pull-off overlap `delta_c = -a_c^2 / (3 R*)` (m, < 0) at which
/// the contact breaks, `a_c = (9 pi w R*^2 / (8 E*))^(1/3)`: the host's
/// neighbour search must reach pairs apart by `|delta_c|` (Johnson et al.
/// 1971; [`crate::normal::adhesive::Jkr::pulloff_overlap`]). Domain:
/// finite, > 0.
pub fn jkr_pulloff_overlap<T: Real>(
    effective_radius: T,
    surface_energy: T,
    effective_modulus: T,
) -> Result<T, Error> {
    let r = positive(effective_radius)?;
    let law = crate::normal::adhesive::Jkr::new(
        effective_modulus,
        surface_energy,
        crate::normal::hertz::HertzDamping::None,
    )
    .map_err(|e| e.error)?;
    let d = law.pulloff_overlap(r);
    if d.is_finite() && d < T::ZERO {
        Ok(d)
    } else {
        Err(Error::OutOfDomain)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabor_regimes_and_values() {
        // Glass beads, R* = 10 um, gamma = 0.05, E* = 35 GPa, z0 = 0.4 nm:
        // (1e-5 * 0.01 / (1.225e21 * 6.4e-29))^(1/3) = 1.08: the transition.
        let (mu, regime) = tabor_parameter(1e-5f64, 0.05, 3.5e10, 4e-10).unwrap();
        let expect = (1e-5 * 0.1f64.powi(2) / (3.5e10f64.powi(2) * 4e-10f64.powi(3))).cbrt();
        assert!((mu - expect).abs() < 1e-12 * expect, "{mu} {expect}");
        assert_eq!(regime, AdhesionRegime::Transition);
        assert_eq!(
            tabor_parameter(1e-8f64, 0.01, 1e11, 4e-10).unwrap().1,
            AdhesionRegime::Dmt
        );
        assert_eq!(
            tabor_parameter(1e-3f64, 0.05, 1e7, 4e-10).unwrap().1,
            AdhesionRegime::Jkr
        );
        // f32 agrees, also for tiny radii.
        let (m32, _) = tabor_parameter(1e-9f32, 0.05, 3.5e10, 4e-10).unwrap();
        let (m64, _) = tabor_parameter(1e-9f64, 0.05, 3.5e10, 4e-10).unwrap();
        assert!((f64::from(m32) - m64).abs() < 1e-6 * m64);
        assert_eq!(
            tabor_parameter(0.0f64, 0.05, 1e7, 4e-10),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            tabor_parameter(1.0f64, f64::NAN, 1e7, 4e-10),
            Err(Error::NonFinite)
        );
    }

    #[test]
    fn pulloff_helpers_match_the_laws() {
        let (r, g, e) = (1e-4f64, 0.1, 1e9);
        let f = pulloff_force(r, g, true).unwrap();
        assert!((f - 1.5 * core::f64::consts::PI * 0.2 * r).abs() < 1e-15 * f);
        let f = pulloff_force(r, g, false).unwrap();
        assert!((f - 2.0 * core::f64::consts::PI * 0.2 * r).abs() < 1e-15 * f);
        let d = jkr_pulloff_overlap(r, g, e).unwrap();
        let ac = (9.0 * core::f64::consts::PI * 0.2 * r * r / (8.0 * e)).cbrt();
        assert!((d + ac * ac / (3.0 * r)).abs() < 1e-12 * d.abs());
        assert_eq!(jkr_pulloff_overlap(r, 0.0, e), Err(Error::OutOfDomain));
        assert_eq!(pulloff_force(-1.0, g, true), Err(Error::OutOfDomain));
    }
}
