//! Mean contact pressure as a function of the Voronoi cell volume
//! (Persson2015, Eqs. 2-5).

use super::params::Params;
use crate::real::Real;

/// Which branch of Eq. 2 a cell volume falls in.
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PressureBranch {
    /// `V >= V1`: `P = H` (also every volume when the Voronoi extension is off).
    #[default]
    Hardness = 0,
    /// `V2 < V < V1`: `P = H + K (V1 - V)^alpha`.
    Interpolated = 1,
    /// `V <= V2`: `P = kappa (1 - V / V_s)`.
    Bulk = 2,
}

/// Mean contact pressure `P` (Pa) of Eq. 2 for the relative cell volume
/// `volume_ratio = V / V_s`, and the branch it falls in.
///
/// The interpolated branch is evaluated as
/// `H + (beta - 1) H ((v1 - v) / (v1 - v2))^alpha`, which equals
/// `H + K (V1 - V)^alpha` with `K` of Eq. 5 (because
/// `K (V1 - V2)^alpha = (beta - 1) H`) but involves only numbers of order
/// one, so it is accurate in `f32`. `P` is continuous everywhere and
/// continuously differentiable at `V2`; at `V1` its slope is zero for
/// `alpha > 1`. The boundaries belong to the outer branches (`V = V1` gives
/// `H`, `V = V2` gives `kappa (1 - V2/V_s) = beta H`; both formulas agree
/// there). Any finite `volume_ratio >= 0` gives a finite `P` with
/// `H <= P <= kappa` (`P = kappa` at `V = 0`); NaN gives NaN (the pass
/// refuses a NaN volume before it gets here).
#[inline]
#[must_use]
pub fn mean_pressure<T: Real>(params: &Params<T>, volume_ratio: T) -> (T, PressureBranch) {
    let v = volume_ratio;
    if v >= params.v1_ratio {
        (params.hardness, PressureBranch::Hardness)
    } else if v > params.v2_ratio {
        let s = (params.v1_ratio - v) * params.inv_interp_width;
        (
            params.hardness + params.interp_rise * s.powf(params.alpha),
            PressureBranch::Interpolated,
        )
    } else {
        (params.bulk_modulus * (T::ONE - v), PressureBranch::Bulk)
    }
}

/// [`mean_pressure`] for a cell volume `V` in m^3.
#[inline]
#[must_use]
pub fn mean_pressure_si<T: Real>(params: &Params<T>, volume: T) -> T {
    mean_pressure(params, volume * params.inv_solid_volume).0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truncated_sphere::params::{Material, Options};

    fn mcc<T: Real>() -> Params<T> {
        let m = Material::new(T::c(0.469e-3), T::c(0.105), T::c(97.9e6), T::c(6.25e9));
        Params::new(m, Options::default()).unwrap()
    }

    fn branches<T: Real>(tol: f64) {
        let p = mcc::<T>();
        let h = p.hardness().to_f64();
        let (at_v1, b1) = mean_pressure(&p, p.v1_ratio());
        assert_eq!(b1, PressureBranch::Hardness);
        assert_eq!(at_v1.to_f64(), h);
        let (at_v2, b2) = mean_pressure(&p, p.v2_ratio());
        assert_eq!(b2, PressureBranch::Bulk);
        assert!((at_v2.to_f64() / (3.0 * h) - 1.0).abs() < tol);
        // Just inside the interpolated branch on either side.
        let eps = T::c(1e-5);
        let (near_v1, b) = mean_pressure(&p, p.v1_ratio() - eps);
        assert_eq!(b, PressureBranch::Interpolated);
        assert!((near_v1.to_f64() - h) / h < 1e-9);
        let (near_v2, _) = mean_pressure(&p, p.v2_ratio() + eps);
        assert!(((near_v2.to_f64() - at_v2.to_f64()) / at_v2.to_f64()).abs() < 1e-3);
        // Above V1, P = H; V / V_s = 1 lies inside the interpolation (V2 < V_s < V1).
        assert_eq!(mean_pressure(&p, T::c(1.5)).0.to_f64(), h);
        assert_eq!(mean_pressure(&p, T::ONE).1, PressureBranch::Interpolated);
        // Below V2 it is the bulk law.
        let v = 0.8;
        let k = p.bulk_modulus().to_f64();
        assert!((mean_pressure(&p, T::c(v)).0.to_f64() / (k * 0.2) - 1.0).abs() < tol);
    }

    #[test]
    fn branches_f64() {
        branches::<f64>(1e-14);
    }

    #[test]
    fn branches_f32() {
        branches::<f32>(1e-6);
    }

    #[test]
    fn interpolation_equals_eq5_form() {
        // H + K (V1 - V)^alpha with K from Eq. 5 in SI (f64) against the pass form.
        let p = mcc::<f64>();
        let k = p.k_si();
        for i in 1..20 {
            let v = p.v2() + (p.v1() - p.v2()) * i as f64 / 20.0;
            let direct = p.hardness() + k * (p.v1() - v).powf(5.0);
            let pass = mean_pressure_si(&p, v);
            assert!((pass / direct - 1.0).abs() < 1e-12);
            let relative =
                p.hardness() + p.k_relative() * (p.v1_ratio() - v / p.solid_volume()).powf(5.0);
            assert!((pass / relative - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn slope_is_continuous_at_v2_and_flat_at_v1() {
        let p = mcc::<f64>();
        let d = 1e-7;
        let slope = |v: f64| (mean_pressure(&p, v + d).0 - mean_pressure(&p, v - d).0) / (2.0 * d);
        let below = slope(p.v2_ratio() - 10.0 * d);
        let above = slope(p.v2_ratio() + 10.0 * d);
        assert!((below / above - 1.0).abs() < 1e-4);
        assert!((below + p.bulk_modulus()).abs() / p.bulk_modulus() < 1e-6);
        assert!(slope(p.v1_ratio() - 10.0 * d).abs() < 1e-6 * p.bulk_modulus());
    }

    #[test]
    fn f32_matches_f64_over_the_range() {
        let p64 = mcc::<f64>();
        let p32 = mcc::<f32>();
        for i in 0..=400 {
            let v = 0.6 + i as f64 * 1e-3;
            let a = mean_pressure(&p64, v).0;
            let b = mean_pressure(&p32, v as f32).0 as f64;
            assert!((a - b).abs() / a < 5e-6, "v = {v}: {a} vs {b}");
        }
    }
}
