//! Prepared particle parameters of the extended truncated-sphere model
//! (Persson2015, Eqs. 2-5, 12, 14-16): validated once, with every derived
//! value computed once.
//!
//! The derived values are computed in `f64` (whatever `T` is) and rounded
//! to `T` once, so that an `f32` model carries correctly rounded constants.
//! Volumes are kept both in SI (m^3) and relative to the solid volume
//! `V_s`; the hot path uses only the relative form, which stays `O(1)` and
//! so cannot overflow or lose precision in `f32` (the SI constant `K` of
//! Eq. 5 is about 1e59 Pa m^-15 for Persson2015's MCC and does not fit in `f32`).

use crate::error::{finite, in_half_open, positive, Error};
use crate::real::Real;

/// Published value of the pressure-interpolation exponent alpha (Persson2015, sec. 2).
pub const SEED_ALPHA: f64 = 5.0;
/// Published value of the pressure-to-hardness ratio beta at `V2` (Persson2015, sec. 2).
pub const SEED_BETA: f64 = 3.0;
/// Largest accepted alpha. Beyond it `(V1 - V)^alpha` is numerically a step
/// function; the limit keeps every derived value finite in `f64`.
pub const MAX_ALPHA: f64 = 64.0;

/// The physical inputs of one particle type (SI units).
///
/// Plain data; [`Params::new`] validates it. Domain (checked there):
/// `radius > 0`, `0 <= porosity < 1`, `hardness > 0`, `bulk_modulus > 0`,
/// `1 <= alpha <= 64`, `beta > 1`, and `beta * hardness < bulk_modulus`
/// (otherwise `V2 <= 0`, Eq. 3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material<T> {
    /// Initial particle radius `R_p0` (m).
    pub radius: T,
    /// Initial porosity `phi_0` of the particle (-), in `[0, 1)`.
    pub porosity: T,
    /// Effective hardness `H` (Pa); Persson2015 uses 0.6 times the
    /// single-granule hardness.
    pub hardness: T,
    /// Bulk modulus `kappa` of the dense material (Pa).
    pub bulk_modulus: T,
    /// Shape exponent `alpha` of the pressure interpolation, Eq. 2 (Persson2015: 5).
    pub alpha: T,
    /// Pressure-to-hardness ratio `beta` at `V2`, Eq. 3 (Persson2015: 3).
    pub beta: T,
}

impl<T: Real> Material<T> {
    /// A material with Persson2015's `alpha = 5` and `beta = 3`.
    #[must_use]
    pub fn new(radius: T, porosity: T, hardness: T, bulk_modulus: T) -> Self {
        Self {
            radius,
            porosity,
            hardness,
            bulk_modulus,
            alpha: T::c(SEED_ALPHA),
            beta: T::c(SEED_BETA),
        }
    }
}

/// Whether the Voronoi extension is used (Persson2015, sec. 2): a scene option.
///
/// `On` (default): the mean contact pressure follows the cell volume
/// (Eq. 2) and each contact area is capped by its Voronoi face area when
/// the host supplies face areas. `Off`: `P = H` at all volumes and no face
/// cap; the host needs no Voronoi cells. Meant for low relative density,
/// where cells are large and Eq. 2 would give `P = H` anyway.
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum VoronoiExtension {
    /// Eq. 2 pressure from the cell volume, face-area cap.
    #[default]
    On = 0,
    /// `P = H`, no face cap, cell volume ignored.
    Off = 1,
}

/// The truncated-sphere radius when a particle has exactly one contact
/// (a **design choice**; Persson2015 fixes `Initial`).
///
/// `Initial` (default, Persson2015 sec. 2): `R = R_p0`. Simple, but not
/// continuous with Eq. 10 when the second contact arrives: with the first
/// contact at `r_1 = 0.9 R_p0` (MCC (NP)), `R` jumps up by 0.23 % and the
/// first contact's area by 2.4 % when the second plane reaches `R_p0`.
/// `Cubic`: `R` is the positive root of Eq. 7 with `n_c = 1`
/// (`-2 R^3 - A R^2 + B = 0`), which is the same volume balance as for
/// every other `n_c`; then adding a contact whose plane just touches the
/// truncated sphere (`r = R`) leaves `R` unchanged for every `n_c`, so
/// contact onset is continuous everywhere.
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SingleContactRadius {
    /// `R = R_p0` (Persson2015).
    #[default]
    Initial = 0,
    /// Root of Eq. 7 with `n_c = 1`.
    Cubic = 1,
}

/// Scene options of the per-particle pass (all **design choices**, see
/// `docs/TRUNCATED_SPHERE.md`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Options {
    /// Voronoi extension on (default) or off.
    pub voronoi: VoronoiExtension,
    /// Radius rule for a single contact.
    pub single_contact: SingleContactRadius,
}

/// Prepared parameters of one particle type: the inputs, the options and
/// every derived value of Persson2015, computed once.
///
/// Lengths inside the model are relative to `R_p0` and volumes relative to
/// `V_s`; the accessors return SI values unless their name says `_ratio`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params<T> {
    pub(crate) radius: T,
    pub(crate) inv_radius: T,
    pub(crate) radius_sq: T,
    pub(crate) porosity: T,
    pub(crate) hardness: T,
    pub(crate) bulk_modulus: T,
    pub(crate) alpha: T,
    pub(crate) beta: T,
    /// V_s (m^3).
    pub(crate) solid_volume: T,
    pub(crate) inv_solid_volume: T,
    /// V1 / V_s and V2 / V_s.
    pub(crate) v1_ratio: T,
    pub(crate) v2_ratio: T,
    /// 1 / (V1/V_s - V2/V_s).
    pub(crate) inv_interp_width: T,
    /// (beta - 1) H (Pa): the pressure rise over the interpolated branch.
    pub(crate) interp_rise: T,
    pub(crate) lambda: T,
    pub(crate) lambda_eq15: T,
    /// 3 + lambda and 1 + lambda (Eqs. 8, 9).
    pub(crate) a_factor: T,
    pub(crate) b_factor: T,
    pub(crate) x_c: T,
    /// t_c = R_c / Y_c = 4 sqrt(2) / (3 + lambda): the reduced root at X_c.
    pub(crate) t_c: T,
    /// r_c / R_p0 and r_m / R_p0 (hydrostatic loading, Eq. 14).
    pub(crate) r_c_ratio: T,
    pub(crate) r_m_ratio: T,
    pub(crate) xi: T,
    /// The options as their `u32` numbers: every field of `Params` is plain
    /// numeric data, so the C ABI can keep it in opaque storage and check it.
    pub(crate) voronoi: u32,
    pub(crate) single_contact: u32,
}

/// Eq. 15 of Persson2015: `lambda = 1/(1 - phi_0) - (3 - 2 sqrt 2) -
/// (pi/6)(3 - sqrt 2)`, the first-order volume-reduction parameter of a
/// porous particle (dimensionless). Negative for `phi_0` below about
/// 0.19 %; [`Params`] applies the floor `H / kappa`. Domain `0 <= phi_0 < 1`;
/// `phi_0 = 1` gives infinity.
#[must_use]
pub fn lambda_eq15<T: Real>(porosity: T) -> T {
    let sqrt2 = T::TWO.sqrt();
    T::ONE / (T::ONE - porosity)
        - (T::c(3.0) - T::TWO * sqrt2)
        - T::PI / T::c(6.0) * (T::c(3.0) - sqrt2)
}

/// Eq. 12 of Persson2015: the validity limit of the truncated-sphere shape,
/// `X_c = 16 (9 - 4 sqrt 2 + 3 lambda) / (3 + lambda)^3` (dimensionless),
/// for `lambda >= 0`.
#[must_use]
pub fn validity_limit<T: Real>(lambda: T) -> T {
    let s = T::c(3.0) + lambda;
    T::c(16.0) * (T::c(9.0) - T::c(4.0) * T::TWO.sqrt() + T::c(3.0) * lambda) / (s * s * s)
}

/// `r_c / R_p0 = (2 / (15 + 3 lambda - 8 sqrt 2))^(1/3)`: the contact
/// distance at which hydrostatic loading (`n_c = 6`, all `r_i = r`) reaches
/// `X_c`, i.e. where `R = sqrt(2) r` (Persson2015, sec. 2, first term of
/// Eq. 16). Dimensionless, for `lambda >= 0`.
#[must_use]
pub fn hydrostatic_critical_ratio<T: Real>(lambda: T) -> T {
    (T::TWO / (T::c(15.0) + T::c(3.0) * lambda - T::c(8.0) * T::TWO.sqrt())).cbrt()
}

impl<T: Real> Params<T> {
    /// Validates `material` and prepares every derived value.
    ///
    /// Errors: [`Error::NonFinite`] for a NaN or infinite input,
    /// [`Error::OutOfDomain`] outside the domain of [`Material`].
    pub fn new(material: Material<T>, options: Options) -> Result<Self, Error> {
        let r0 = positive(material.radius.to_f64())?;
        let phi0 = in_half_open(material.porosity.to_f64(), 0.0, 1.0)?;
        let h = positive(material.hardness.to_f64())?;
        let kappa = positive(material.bulk_modulus.to_f64())?;
        let alpha = finite(material.alpha.to_f64())?;
        let beta = finite(material.beta.to_f64())?;
        if !(1.0..=MAX_ALPHA).contains(&alpha) || beta <= 1.0 {
            return Err(Error::OutOfDomain);
        }
        let ratio = h / kappa; // H / kappa
        if beta * ratio >= 1.0 {
            return Err(Error::OutOfDomain);
        }

        let pi = core::f64::consts::PI;
        let solid_volume = (1.0 - phi0) * 4.0 / 3.0 * pi * r0 * r0 * r0; // V_s
        let v2 = 1.0 - beta * ratio; // Eq. 3
        let v1 = (1.0 - ratio) * alpha - (alpha - 1.0) * v2; // Eq. 4
        let lambda_raw = lambda_eq15(phi0);
        let lambda = if lambda_raw > ratio {
            lambda_raw
        } else {
            ratio
        };
        let x_c = validity_limit(lambda);
        let t_c = 4.0 * core::f64::consts::SQRT_2 / (3.0 + lambda);
        let r_c = hydrostatic_critical_ratio(lambda);
        // `Real::` explicitly: on a concrete f64 an inherent method would win.
        let r_m = Real::cbrt(solid_volume / 8.0) / r0; // Eq. 14, relative to R_p0
        let xi = r_c - r_m; // Eq. 16 (exact form: both terms are closed forms)

        let c = T::c;
        Ok(Self {
            radius: material.radius,
            inv_radius: c(1.0 / r0),
            radius_sq: c(r0 * r0),
            porosity: material.porosity,
            hardness: material.hardness,
            bulk_modulus: material.bulk_modulus,
            alpha: material.alpha,
            beta: material.beta,
            solid_volume: c(solid_volume),
            inv_solid_volume: c(1.0 / solid_volume),
            v1_ratio: c(v1),
            v2_ratio: c(v2),
            inv_interp_width: c(1.0 / (v1 - v2)),
            interp_rise: c((beta - 1.0) * h),
            lambda: c(lambda),
            lambda_eq15: c(lambda_raw),
            a_factor: c(3.0 + lambda),
            b_factor: c(1.0 + lambda),
            x_c: c(x_c),
            t_c: c(t_c),
            r_c_ratio: c(r_c),
            r_m_ratio: c(r_m),
            xi: c(xi),
            voronoi: options.voronoi as u32,
            single_contact: options.single_contact as u32,
        })
    }

    /// The inputs this model was prepared from.
    #[must_use]
    pub fn material(&self) -> Material<T> {
        Material {
            radius: self.radius,
            porosity: self.porosity,
            hardness: self.hardness,
            bulk_modulus: self.bulk_modulus,
            alpha: self.alpha,
            beta: self.beta,
        }
    }

    /// The options this model was prepared with.
    #[must_use]
    pub fn options(&self) -> Options {
        Options {
            voronoi: self.voronoi(),
            single_contact: self.single_contact(),
        }
    }

    /// Whether the option words hold one of their codes (0 or 1 each).
    /// Every value made by [`Params::new`] does; a value copied back from
    /// untyped storage (the prepared parameters of the C ABI,
    /// `dc_ts_params`) is checked with this before use.
    #[inline]
    #[must_use]
    pub fn options_well_formed(&self) -> bool {
        self.voronoi <= 1 && self.single_contact <= 1
    }

    /// `Err(OutOfDomain)` unless the scales every pass computes with are
    /// normal, finite numbers of the precision `T`: the radius `R_p0`, its
    /// inverse and square, the solid volume `V_s` and its inverse, and the
    /// largest force `kappa 4 pi R_p0^2` (the pressure never exceeds
    /// `kappa`, a contact area never exceeds the sphere's surface). Outside
    /// this range (in f64 about `R_p0` below 2e-103 m or above 4e102 m, in
    /// f32 below 1.5e-13 m or above 4.5e12 m, depending on `phi_0` and
    /// `kappa`) every pass would fail or return infinite forces. The C ABI
    /// refuses such parameters in `dc_ts_prepare` (docs/TRUNCATED_SPHERE.md).
    pub fn representable(&self) -> Result<(), Error> {
        let normal = |v: T| v.is_finite() && v >= T::MIN_POSITIVE;
        let force =
            self.bulk_modulus.to_f64() * 4.0 * core::f64::consts::PI * self.radius_sq.to_f64();
        if normal(self.radius)
            && normal(self.inv_radius)
            && normal(self.radius_sq)
            && normal(self.solid_volume)
            && normal(self.inv_solid_volume)
            && force <= T::MAX.to_f64()
        {
            Ok(())
        } else {
            Err(Error::OutOfDomain)
        }
    }

    /// Whether the Voronoi extension is on.
    #[inline]
    #[must_use]
    pub fn voronoi(&self) -> VoronoiExtension {
        if self.voronoi == VoronoiExtension::Off as u32 {
            VoronoiExtension::Off
        } else {
            VoronoiExtension::On
        }
    }

    /// The single-contact radius rule.
    #[inline]
    #[must_use]
    pub fn single_contact(&self) -> SingleContactRadius {
        if self.single_contact == SingleContactRadius::Cubic as u32 {
            SingleContactRadius::Cubic
        } else {
            SingleContactRadius::Initial
        }
    }

    /// Initial radius `R_p0` (m).
    #[must_use]
    pub fn radius(&self) -> T {
        self.radius
    }

    /// Solid volume `V_s = (1 - phi_0) (4/3) pi R_p0^3` (m^3), Persson2015 sec. 2.
    #[must_use]
    pub fn solid_volume(&self) -> T {
        self.solid_volume
    }

    /// `V1 / V_s = 1 + (H/kappa) ((alpha - 1) beta - alpha)` (Eq. 4 divided
    /// by `V_s`): above `V1` the mean contact pressure is `H`.
    #[must_use]
    pub fn v1_ratio(&self) -> T {
        self.v1_ratio
    }

    /// `V2 / V_s = 1 - beta H / kappa` (Eq. 3 divided by `V_s`): below `V2`
    /// the pressure is `kappa (1 - V / V_s)`.
    #[must_use]
    pub fn v2_ratio(&self) -> T {
        self.v2_ratio
    }

    /// `V1` (m^3), Eq. 4.
    #[must_use]
    pub fn v1(&self) -> T {
        self.v1_ratio * self.solid_volume
    }

    /// `V2` (m^3), Eq. 3.
    #[must_use]
    pub fn v2(&self) -> T {
        self.v2_ratio * self.solid_volume
    }

    /// `K = kappa / (alpha V_s (V1 - V2)^(alpha - 1))` of Eq. 5 in SI
    /// (Pa m^(-3 alpha)), computed in `f64` because it does not fit in `f32`
    /// for SI inputs (about 1e59 for Persson2015's MCC). The pass never uses it.
    #[must_use]
    pub fn k_si(&self) -> f64 {
        let vs = self.solid_volume.to_f64();
        let width = (self.v1_ratio.to_f64() - self.v2_ratio.to_f64()) * vs;
        let alpha = self.alpha.to_f64();
        self.bulk_modulus.to_f64() / (alpha * vs * Real::powf(width, alpha - 1.0))
    }

    /// `K` in the relative volume `v = V / V_s`:
    /// `K_v = kappa / (alpha (v1 - v2)^(alpha - 1))` (Pa), so that
    /// `K (V1 - V)^alpha = K_v (v1 - v)^alpha`. Returned in `f64` like
    /// [`Params::k_si`]; the pass evaluates the same term as
    /// `(beta - 1) H ((v1 - v) / (v1 - v2))^alpha`, which is bounded by
    /// `(beta - 1) H` and cannot overflow for any alpha.
    #[must_use]
    pub fn k_relative(&self) -> f64 {
        let width = self.v1_ratio.to_f64() - self.v2_ratio.to_f64();
        let alpha = self.alpha.to_f64();
        self.bulk_modulus.to_f64() / (alpha * Real::powf(width, alpha - 1.0))
    }

    /// The volume-reduction parameter `lambda` used in Eqs. 8, 9 and 12:
    /// Eq. 15 while it exceeds `H / kappa`, else `H / kappa` (Persson2015,
    /// end of sec. 2). Dimensionless.
    #[must_use]
    pub fn lambda(&self) -> T {
        self.lambda
    }

    /// Eq. 15 before the floor (may be negative for `phi_0` below about
    /// 0.19 %).
    #[must_use]
    pub fn lambda_eq15(&self) -> T {
        self.lambda_eq15
    }

    /// `H / kappa`, the elastic value of `lambda` and its floor.
    #[must_use]
    pub fn elastic_lambda(&self) -> T {
        self.hardness / self.bulk_modulus
    }

    /// Validity limit `X_c` of the closed-form radius, Eq. 12.
    #[must_use]
    pub fn x_c(&self) -> T {
        self.x_c
    }

    /// `R / Y` at `X = X_c`: `t_c = 4 sqrt(2) / (3 + lambda)`, the root of
    /// `t^3 - 3 t^2 + 2 X_c = 0` (Eq. 7 in reduced form) that Eq. 11 selects.
    #[must_use]
    pub fn t_c(&self) -> T {
        self.t_c
    }

    /// `r_c` (m): the contact distance at which hydrostatic loading reaches
    /// `X_c` ([`hydrostatic_critical_ratio`] times `R_p0`).
    #[must_use]
    pub fn r_c(&self) -> T {
        self.r_c_ratio * self.radius
    }

    /// `r_m = (V_s / 8)^(1/3)` (m), Eq. 14: the contact distance at which a
    /// hydrostatically loaded cube cell has the solid volume.
    #[must_use]
    pub fn r_m(&self) -> T {
        self.r_m_ratio * self.radius
    }

    /// `xi = (r_c - r_m) / R_p0` (dimensionless), Eq. 16. Both terms of
    /// Eq. 16 are exact closed forms, so the value is exact for the
    /// `lambda` in use.
    #[must_use]
    pub fn xi(&self) -> T {
        self.xi
    }

    /// Effective hardness `H` (Pa).
    #[must_use]
    pub fn hardness(&self) -> T {
        self.hardness
    }

    /// Bulk modulus `kappa` (Pa).
    #[must_use]
    pub fn bulk_modulus(&self) -> T {
        self.bulk_modulus
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Persson2015, Table 1.
    pub(crate) fn mcc<T: Real>(porous: bool) -> Material<T> {
        let phi = if porous { 0.105 } else { 0.0 };
        Material::new(T::c(0.469e-3), T::c(phi), T::c(97.9e6), T::c(6.25e9))
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    fn check_values<T: Real>(tol: f64) {
        let p = Params::new(mcc::<T>(true), Options::default()).unwrap();
        // docs/REFERENCES.md T checks (7 digits given).
        assert!(rel(p.lambda().to_f64(), 0.1154297) < 5e-7.max(tol));
        assert!(rel(p.x_c().to_f64(), 1.952207) < 5e-7.max(tol));
        assert!((p.xi().to_f64() - 0.01482).abs() < 5e-6);
        assert!(rel(p.v1_ratio().to_f64(), 1.109648) < 5e-7.max(tol));
        assert!(rel(p.v2_ratio().to_f64(), 0.953008) < 5e-7.max(tol));

        let np = Params::new(mcc::<T>(false), Options::default()).unwrap();
        // Eq. 15 gives a negative value at phi_0 = 0: the floor H/kappa applies.
        assert!(np.lambda_eq15().to_f64() < 0.0);
        assert!(rel(np.lambda().to_f64(), 0.015664) < 1e-6.max(tol));
        assert_eq!(np.lambda(), np.elastic_lambda());
        assert!(rel(np.x_c().to_f64(), 1.977828) < 5e-7.max(tol));
        // V1, V2 do not depend on lambda.
        assert!(rel(np.v1_ratio().to_f64(), 1.109648) < 5e-7.max(tol));
        assert!(rel(np.v2_ratio().to_f64(), 0.953008) < 5e-7.max(tol));
    }

    #[test]
    fn model_check_values_f64() {
        check_values::<f64>(1e-15);
    }

    #[test]
    fn model_check_values_f32() {
        check_values::<f32>(2e-7);
    }

    #[test]
    fn generic_formulas_in_f32_match_f64() {
        for &phi in &[0.0, 0.105, 0.179, 0.4] {
            let l64 = lambda_eq15(phi);
            let l32 = lambda_eq15(phi as f32) as f64;
            assert!((l64 - l32).abs() < 1e-6);
            let lam = l64.max(0.01);
            assert!(rel(validity_limit(lam as f32) as f64, validity_limit(lam)) < 1e-6);
            assert!(
                rel(
                    hydrostatic_critical_ratio(lam as f32) as f64,
                    hydrostatic_critical_ratio(lam)
                ) < 1e-6
            );
        }
    }

    #[test]
    fn pressure_constants_are_consistent() {
        // Eq. 5 against the relative form, and P(V2) = beta H in both branches.
        let p = Params::new(mcc::<f64>(true), Options::default()).unwrap();
        let vs = p.solid_volume();
        let k = p.k_si();
        let kv = p.k_relative();
        let width = p.v1() - p.v2();
        assert!(
            rel(
                k * width.powf(5.0),
                kv * (p.v1_ratio() - p.v2_ratio()).powf(5.0)
            ) < 1e-12
        );
        let at_v2 = p.hardness() + k * width.powi(5);
        assert!(rel(at_v2, 3.0 * p.hardness()) < 1e-12);
        assert!(rel(p.bulk_modulus() * (1.0 - p.v2() / vs), 3.0 * p.hardness()) < 1e-12);
        // K of Persson2015's MCC does not fit in f32: the reason for the relative form.
        assert!(k > f32::MAX as f64);
    }

    #[test]
    fn critical_point_is_a_root_of_the_reduced_cubic() {
        for &lam in &[0.015664, 0.1154297, 0.3] {
            let p = Params::new(
                Material::new(1e-3, 0.0, 1e8, 1e8 / lam.min(0.3)),
                Options::default(),
            )
            .unwrap();
            let t = p.t_c();
            let x = p.x_c();
            assert!((t * t * t - 3.0 * t * t + 2.0 * x).abs() < 1e-14);
            assert!(t < 2.0 && t > 0.0);
        }
    }

    #[test]
    fn porous_lambda_table1_mcc_lac() {
        // MCC/LAC (P), phi_0 = 0.179: Eq. 15 exceeds H/kappa and is used.
        let m = Material::new(0.522e-3, 0.179, 53.1e6, 4.17e9);
        let p = Params::new(m, Options::default()).unwrap();
        let expected = 1.0 / 0.821
            - (3.0 - 2.0 * 2f64.sqrt())
            - core::f64::consts::PI / 6.0 * (3.0 - 2f64.sqrt());
        assert!(rel(p.lambda(), expected) < 1e-14);
        assert!(
            p.xi() > 0.0 && p.xi() < 0.03,
            "Persson2015: xi below about 3 %"
        );
    }

    #[test]
    fn refuses_out_of_domain() {
        let ok = mcc::<f64>(true);
        let o = Options::default();
        let bad = |m: Material<f64>| Params::new(m, o).unwrap_err();
        assert_eq!(bad(Material { radius: 0.0, ..ok }), Error::OutOfDomain);
        assert_eq!(
            bad(Material {
                radius: f64::NAN,
                ..ok
            }),
            Error::NonFinite
        );
        assert_eq!(
            bad(Material {
                porosity: 1.0,
                ..ok
            }),
            Error::OutOfDomain
        );
        assert_eq!(
            bad(Material {
                porosity: -0.1,
                ..ok
            }),
            Error::OutOfDomain
        );
        assert_eq!(
            bad(Material {
                hardness: -1.0,
                ..ok
            }),
            Error::OutOfDomain
        );
        assert_eq!(
            bad(Material {
                bulk_modulus: f64::INFINITY,
                ..ok
            }),
            Error::NonFinite
        );
        assert_eq!(bad(Material { alpha: 0.5, ..ok }), Error::OutOfDomain);
        assert_eq!(bad(Material { alpha: 65.0, ..ok }), Error::OutOfDomain);
        assert_eq!(bad(Material { beta: 1.0, ..ok }), Error::OutOfDomain);
        // beta H >= kappa: V2 <= 0.
        assert_eq!(
            bad(Material {
                hardness: 3e9,
                ..ok
            }),
            Error::OutOfDomain
        );
    }

    #[test]
    fn porosity_towards_zero_falls_back_continuously() {
        // lambda = max(Eq. 15, H/kappa) is continuous in phi_0.
        let mut last = f64::NAN;
        for i in 0..=200 {
            let phi = i as f64 * 1e-4;
            let p = Params::new(
                Material {
                    porosity: phi,
                    ..mcc::<f64>(true)
                },
                Options::default(),
            )
            .unwrap();
            let l = p.lambda();
            assert!(l >= p.elastic_lambda());
            if last.is_finite() {
                assert!((l - last).abs() < 2e-4);
            }
            last = l;
        }
    }
}
