//! Thornton-Ning truncated Hertz law for elastic-perfectly plastic spheres,
//! with a maximal plastic overlap (Persson2013 Eqs. 6-7 and 14; docs/REFERENCES.md TN;
//! Thornton & Ning 1998, Powder Technol. 99, 154).
//!
//! With yield pressure `p_y` and effective modulus `E*`:
//!
//! - yield overlap `delta_y = (pi p_y / (2 E*))^2 R*`, yield force
//!   `F_y = (4/3) E* sqrt(R*) delta_y^(3/2)`;
//! - **loading** (the overlap exceeds the largest overlap reached so far):
//!   Hertz below `delta_y`; above it the contact pressure is truncated at
//!   `p_y` and the force grows linearly, `F = F_y + pi p_y R* (delta - delta_y)`;
//! - **unloading and reloading** below the largest overlap `delta_max`
//!   (force `F_p` there) follow the Hertz curve of the deformed contact,
//!   `F = (4/3) E* sqrt(R_p) (delta - delta_p)^(3/2)`, with
//!   `R_p = (4 E* / (3 F_p)) ((2 F_p + F_y) / (2 pi p_y))^(3/2)` and
//!   `delta_p = delta_max - (3 F_p / (4 E* sqrt(R_p)))^(2/3)`; zero force at
//!   and below `delta_p`. Past `delta_max` plastic loading resumes.
//!
//! Written in the form the kernel evaluates: with the plastic contact
//! radius `a_p = sqrt((2 F_p + F_y) / (2 pi p_y))`, the two expressions above
//! reduce to `delta_max - delta_p = 3 F_p / (4 E* a_p)` (one square root),
//! and the unloading curve, which passes through `(delta_p, 0)` and
//! `(delta_max, F_p)`, is
//! `F = F_p ((delta - delta_p) / (delta_max - delta_p))^(3/2)`.
//!
//! ## Maximal plastic overlap (**reconstructed**)
//!
//! Persson2013 (sec. 6.3.1, Eq. 14, whose symbols the extracted text lost)
//! stops plastic deformation at a maximal plastic overlap
//! `delta_pl,max`: once the largest overlap reaches it, the unloading curve
//! is frozen there, and every later state, loading included, follows that
//! curve elastically (the elastic deformation of the compact). The law takes
//! `delta_pl,max` as a parameter; [`max_plastic_overlap_from_packing`] gives
//! Persson2013's relation for a particle against a confining surface,
//! `1 - delta_pl,max / R = phi_s phi_f`, as docs/REFERENCES.md TN reconstructs it.
//!
//! ## History
//!
//! [`crate::contact::ContactHistory::normal`] holds
//! `[delta_max, delta_p]` (m): the largest overlap reached (never beyond
//! `delta_pl,max`) and the zero-force overlap of its unloading curve. A new
//! contact starts from `[0, 0]`. The law is undamped: its dissipation is the
//! plastic work, and the head-on restitution has the closed form
//! [`ThorntonNing::restitution`]. That method and
//! [`ThorntonNing::yield_velocity`] are defined in
//! `calibration::restitution`, next to the closed forms they call, so that
//! this module depends on the math modules only.

use crate::contact::{NormalLaw, NormalResponse};
use crate::error::{param, positive, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// A prepared Thornton-Ning law.
///
/// Layout: `#[repr(C)]` with plain numeric fields only, so that any bit
/// pattern is a valid value (the C ABI stores it inside `dc_model`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThorntonNing<T> {
    /// Effective Young's modulus `E*` (Pa), > 0.
    pub effective_modulus: T,
    /// Yield pressure `p_y` (Pa), > 0.
    pub yield_pressure: T,
    /// Maximal plastic overlap `delta_pl,max` (m), > 0; `T::MAX` when
    /// plastic deformation is unlimited.
    pub max_plastic_overlap: T,
    /// Precomputed `(4/3) E*` (Pa).
    pub stiffness_factor: T,
    /// Precomputed `(pi p_y / (2 E*))^2`: `delta_y = yield_strain R*`.
    pub yield_strain: T,
    /// Precomputed `(4/3) E* yield_strain^(3/2)` (Pa): `F_y` is this times
    /// `R*^2`.
    pub yield_force_factor: T,
    /// Precomputed `pi p_y` (Pa): the plastic stiffness is this times `R*`.
    pub plastic_factor: T,
}

impl<T: Real> ThorntonNing<T> {
    /// Prepares the law from the effective Young's modulus `E*` (Pa, > 0),
    /// the yield pressure `p_y` (Pa, > 0) and the maximal plastic overlap
    /// `delta_pl,max` (m, > 0; `None` for unlimited plastic deformation).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a non-positive
    /// value.
    pub fn new(
        effective_modulus: T,
        yield_pressure: T,
        max_plastic_overlap: Option<T>,
    ) -> Result<Self, ParamError> {
        let e = param(positive(effective_modulus), "effective_modulus")?;
        let p = param(positive(yield_pressure), "yield_pressure")?;
        let limit = match max_plastic_overlap {
            Some(d) => param(positive(d), "max_plastic_overlap")?,
            None => T::MAX,
        };
        let ys = (T::PI * p / (T::TWO * e)).sq();
        let stiffness = T::c(4.0 / 3.0) * e;
        Ok(Self {
            effective_modulus: e,
            yield_pressure: p,
            max_plastic_overlap: limit,
            stiffness_factor: stiffness,
            yield_strain: ys,
            yield_force_factor: stiffness * ys.pow_3_2(),
            plastic_factor: T::PI * p,
        })
    }

    /// Yield overlap `delta_y = (pi p_y / (2 E*))^2 R*` (m) for effective
    /// radius `R*` (m).
    #[inline(always)]
    #[must_use]
    pub fn yield_overlap(&self, effective_radius: T) -> T {
        self.yield_strain * effective_radius
    }

    /// Yield force `F_y = (4/3) E* sqrt(R*) delta_y^(3/2)` (N).
    #[inline(always)]
    #[must_use]
    pub fn yield_force(&self, effective_radius: T) -> T {
        self.yield_force_factor * effective_radius * effective_radius
    }

    /// The loading curve (N) at overlap `delta` (m): Hertz up to `delta_y`,
    /// `F_y + pi p_y R* (delta - delta_y)` beyond; zero for `delta <= 0`.
    /// (The maximal plastic overlap is a matter of history: see
    /// [`ThorntonNing::force`].)
    #[inline(always)]
    #[must_use]
    pub fn loading_force(&self, overlap: T, effective_radius: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        let dy = self.yield_overlap(effective_radius);
        if overlap <= dy {
            self.stiffness_factor * (effective_radius * overlap).sqrt() * overlap
        } else {
            self.yield_force(effective_radius)
                + self.plastic_factor * effective_radius * (overlap - dy)
        }
    }

    /// Plastic overlap `delta_p` (m) of the unloading curve from the largest
    /// overlap `delta_max` (m): `delta_max - 3 F_p / (4 E* a_p)` with
    /// `a_p = sqrt((2 F_p + F_y) / (2 pi p_y))`, `F_p` the loading force at
    /// `delta_max`; 0 for `delta_max <= delta_y` (elastic history).
    #[inline]
    #[must_use]
    pub fn plastic_overlap(&self, max_overlap: T, effective_radius: T) -> T {
        if max_overlap <= self.yield_overlap(effective_radius) {
            return T::ZERO;
        }
        let fp = self.loading_force(max_overlap, effective_radius);
        let fy = self.yield_force(effective_radius);
        let a_p = ((T::TWO * fp + fy) / (T::TWO * self.plastic_factor)).sqrt();
        // a_p > 0 here (fp >= fy > 0), so the division is safe.
        (max_overlap - T::c(0.75) * fp / (self.effective_modulus * a_p)).max(T::ZERO)
    }

    /// Radius of curvature `R_p = (4 E* / (3 F_p)) ((2 F_p + F_y) /
    /// (2 pi p_y))^(3/2)` (m) of the contact unloaded from the force `F_p`
    /// (N, >= F_y) (docs/REFERENCES.md TN). For reference: the force evaluation uses
    /// the equivalent form of the module docs.
    #[must_use]
    pub fn plastic_radius(&self, plastic_force: T, effective_radius: T) -> T {
        let fy = self.yield_force(effective_radius);
        let a2 = (T::TWO * plastic_force + fy) / (T::TWO * self.plastic_factor);
        self.stiffness_factor / plastic_force * a2.pow_3_2()
    }

    /// Normal force (N, >= 0) at overlap `delta` (m) and effective radius
    /// `R*` (m), updating the history `state = [delta_max, delta_p]` (see the
    /// module docs). Zero for `delta <= 0`, history untouched.
    ///
    /// Domain: finite inputs, `R* > 0`, a history from this law (or zero).
    /// Never panics; finite for finite input.
    #[inline(always)]
    #[must_use]
    pub fn force(&self, overlap: T, effective_radius: T, state: &mut [T; 2]) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        let [mut dm, mut dp] = *state;
        if overlap > dm && dm < self.max_plastic_overlap {
            // Loading past the largest overlap reached.
            dm = overlap.min(self.max_plastic_overlap);
            dp = self.plastic_overlap(dm, effective_radius);
            *state = [dm, dp];
            if overlap <= self.max_plastic_overlap {
                return self.loading_force(overlap, effective_radius);
            }
            // Crossed delta_pl,max in this step: on the frozen curve.
        }
        if overlap <= dp {
            return T::ZERO;
        }
        if dm <= self.yield_overlap(effective_radius) {
            // Elastic history: the unloading curve is Hertz itself.
            return self.stiffness_factor * (effective_radius * overlap).sqrt() * overlap;
        }
        let span = (dm - dp).max(T::MIN_POSITIVE);
        self.loading_force(dm, effective_radius) * ((overlap - dp) / span).pow_3_2()
    }
}

impl<T: Real> ThorntonNing<T> {
    /// The normal response at overlap `delta` (m) and effective radius
    /// `R*` (m) of the force `force` (N) that [`ThorntonNing::force`]
    /// returned with the updated history `state = [delta_max, delta_p]`.
    /// Every state lies on an elastic Hertz curve, the unloading curve
    /// through it (module docs): with `s = delta - delta_p` (`delta_p = 0`
    /// for an elastic history), the response is that curve's contact
    /// radius `a = 3 F / (4 E* s)` (`sqrt(R* delta)` for an elastic
    /// history), its stiffness `2 E* a` and the energy it gives back when
    /// unloaded to zero force, `(2/5) F s` (the integral of
    /// `F (x / s)^(3/2)` over `x` from 0 to `s`; Thornton & Ning 1998). Zero
    /// where the force is zero. Undamped: `damping` is 0.
    #[inline(always)]
    #[must_use]
    pub fn response(
        &self,
        force: T,
        overlap: T,
        effective_radius: T,
        state: &[T; 2],
    ) -> NormalResponse<T> {
        if force <= T::ZERO {
            return NormalResponse::ZERO;
        }
        let [dm, dp] = *state;
        let (a, span) = if dm <= self.yield_overlap(effective_radius) {
            ((effective_radius * overlap).sqrt(), overlap)
        } else {
            let span = (overlap - dp).max(T::MIN_POSITIVE);
            (T::c(0.75) * force / (self.effective_modulus * span), span)
        };
        NormalResponse {
            force,
            damping: T::ZERO,
            contact_radius: a,
            stiffness: T::TWO * self.effective_modulus * a,
            elastic_energy: T::c(0.4) * force * span,
        }
    }
}

impl<T: Real> NormalLaw<T> for ThorntonNing<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, state: &mut [T; 2]) -> NormalResponse<T> {
        let force = self.force(c.overlap, c.effective_radius, state);
        self.response(force, c.overlap, c.effective_radius, state)
    }
}

/// Maximal plastic overlap `delta_pl,max = R (1 - phi_s phi_f)` (m) of a
/// particle of radius `R` (m) against a confining surface, from the solid
/// fraction `phi_s` of the particle and the filling fraction `phi_f` of the
/// bed (about 0.52 for a simple cubic arrangement).
///
/// **Reconstructed**: Persson2013 Eq. 14 lost its symbols in extraction;
/// docs/REFERENCES.md TN rebuilds it as `1 - delta_pl,max / R = phi_s phi_f`. For a pair
/// of particles the caller decides how the two particles' limits combine
/// (e.g. their sum, each particle flattening by its own limit).
///
/// Domain: `R > 0`, `0 < phi_s, phi_f <= 1`; `Err(OutOfDomain)` /
/// `Err(NonFinite)` otherwise. Returns `Err(OutOfDomain)` when
/// `phi_s phi_f = 1` (a zero limit: no plastic deformation at all, which
/// [`ThorntonNing`] expresses by a Hertz law instead).
pub fn max_plastic_overlap_from_packing<T: Real>(
    radius: T,
    solid_fraction: T,
    filling_fraction: T,
) -> Result<T, Error> {
    let r = positive(radius)?;
    let s = positive(solid_fraction)?;
    let f = positive(filling_fraction)?;
    if s > T::ONE || f > T::ONE {
        return Err(Error::OutOfDomain);
    }
    let d = r * (T::ONE - s * f);
    if d > T::ZERO {
        Ok(d)
    } else {
        Err(Error::OutOfDomain)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    fn checks<T: Real>(tol: f64) {
        // docs/REFERENCES.md TN: E* = 1e9, p_y = 1e8, R* = 1e-3.
        let law = ThorntonNing::new(T::c(1e9), T::c(1e8), None).unwrap();
        let r = T::c(1e-3);
        let dy = law.yield_overlap(r);
        assert!(rel(dy.to_f64(), 2.467401e-5) < tol, "{dy:?}");
        assert!(rel(law.yield_force(r).to_f64(), 5.167713) < tol);
        // Loading to 2 delta_y: F_p = 12.919282 N, R_p = 1.131371e-3 m,
        // delta_p = 5.730121e-6 m.
        let mut h = [T::ZERO; 2];
        let fp = law.force(dy * T::TWO, r, &mut h);
        assert!(rel(fp.to_f64(), 12.919282) < tol, "{fp:?}");
        assert!(rel(law.plastic_radius(fp, r).to_f64(), 1.131371e-3) < tol);
        assert!(rel(h[1].to_f64(), 5.730121e-6) < 20.0 * tol, "{h:?}");
        assert_eq!(h[0], dy * T::TWO);
        // Hertz below yield, the yield force at yield.
        let mut e = [T::ZERO; 2];
        let f = law.force(dy * T::HALF, r, &mut e).to_f64();
        let hertz = 4.0 / 3.0 * 1e9 * (1e-3f64).sqrt() * (dy.to_f64() * 0.5).powf(1.5);
        assert!(rel(f, hertz) < 10.0 * tol);
        assert_eq!(e[1], T::ZERO);
        assert!(rel(law.loading_force(dy, r).to_f64(), 5.167713) < tol);
        // The unloading curve in the kernel's form equals the docs/REFERENCES.md TN form
        // (4/3) E* sqrt(R_p) (delta - delta_p)^(3/2).
        let d = (dy * T::c(1.3)).to_f64();
        let f = law.force(T::c(d), r, &mut h).to_f64();
        let model = 4.0 / 3.0 * 1e9 * 1.131371e-3f64.sqrt() * (d - 5.730121e-6).powf(1.5);
        assert!(rel(f, model) < 50.0 * tol, "{f} {model}");
        // Restitution: v_i = 10 v_y gives e = 0.6585583; elastic below v_y.
        let (rs, m) = (T::c(1e-3), T::c(1e-3));
        let vy = law.yield_velocity(rs, m).unwrap();
        let vy64 = (core::f64::consts::PI.powi(5) * 1e40 * 1e-9 / (30.0 * 1e36 * 1e-3)).sqrt();
        assert!(rel(vy.to_f64(), vy64) < tol, "{vy:?} {vy64}");
        let e10 = law.restitution(vy * T::c(10.0), rs, m).unwrap();
        assert!(rel(e10.to_f64(), 0.6585583) < tol, "{e10:?}");
        assert_eq!(law.restitution(vy * T::HALF, rs, m).unwrap(), T::ONE);
        // Domain.
        assert_eq!(
            ThorntonNing::new(T::ZERO, T::ONE, None),
            Err(ParamError::new(Error::OutOfDomain, "effective_modulus"))
        );
        assert_eq!(
            ThorntonNing::new(T::ONE, T::ONE, Some(T::ZERO)),
            Err(ParamError::new(Error::OutOfDomain, "max_plastic_overlap"))
        );
        assert_eq!(
            ThorntonNing::new(T::ONE, T::c(f64::INFINITY), None),
            Err(ParamError::new(Error::NonFinite, "yield_pressure"))
        );
        assert_eq!(law.restitution(T::c(-1.0), rs, m), Err(Error::OutOfDomain));
    }

    #[test]
    fn check_values_f64() {
        checks::<f64>(1e-6);
    }

    #[test]
    fn check_values_f32() {
        checks::<f32>(3e-6);
    }

    /// Restitution from the law itself by energy: loading work
    /// (2/5) F_y delta_y + (F_p^2 - F_y^2) / (2 pi p_y R*), unloading work
    /// (2/5) F_p (delta_max - delta_p); e^2 is their ratio. It matches the
    /// closed form at every speed.
    #[test]
    fn closed_form_restitution_is_the_energy_balance() {
        let law = ThorntonNing::new(1e9, 1e8, None).unwrap();
        let (r, m) = (1e-3, 1e-3);
        let vy = law.yield_velocity(r, m).unwrap();
        let (fy, dy) = (law.yield_force(r), law.yield_overlap(r));
        for &ratio in &[1.5, 2.0, 5.0, 10.0, 100.0] {
            let v = ratio * vy;
            let ke = 0.5 * m * v * v;
            let fp = ((ke - 0.4 * fy * dy) * 2.0 * law.plastic_factor * r + fy * fy).sqrt();
            let dm = dy + (fp - fy) / (law.plastic_factor * r);
            let dp = law.plastic_overlap(dm, r);
            let e = (0.4 * fp * (dm - dp) / ke).sqrt();
            let closed = law.restitution(v, r, m).unwrap();
            assert!(rel(e, closed) < 1e-9, "{ratio}: {e} {closed}");
        }
    }

    #[test]
    fn max_plastic_overlap_freezes_the_curve() {
        let r = 1e-3;
        let free = ThorntonNing::new(1e9, 1e8, None).unwrap();
        let dy = free.yield_overlap(r);
        let limit = 3.0 * dy;
        let law = ThorntonNing::new(1e9, 1e8, Some(limit)).unwrap();
        let mut h = [0.0; 2];
        // Below the limit: the law is the unlimited one.
        for i in 1..30 {
            let d = 0.1 * dy * i as f64;
            let mut hf = h;
            let a = law.force(d, r, &mut h);
            let b = free.force(d, r, &mut hf);
            assert_eq!(a, b);
        }
        // Past it: the unloading curve frozen at the limit, also on loading.
        let frozen_dp = free.plastic_overlap(limit, r);
        let fp = free.loading_force(limit, r);
        for &d in &[3.5 * dy, 5.0 * dy, 4.0 * dy, 2.0 * dy, 6.0 * dy] {
            let f = law.force(d, r, &mut h);
            let expect = fp * ((d - frozen_dp) / (limit - frozen_dp)).powf(1.5);
            assert!(rel(f, expect) < 1e-12, "{d}: {f} {expect}");
            assert_eq!(h, [limit, frozen_dp]);
            // Stiffer than plastic loading: elastic compaction.
            if d > limit {
                assert!(f > free.loading_force(d, r));
            }
        }
        // A limit below yield: the law is Hertz throughout.
        let elastic = ThorntonNing::new(1e9, 1e8, Some(0.5 * dy)).unwrap();
        let mut h = [0.0; 2];
        let f = elastic.force(4.0 * dy, r, &mut h);
        let hertz = 4.0 / 3.0 * 1e9 * (r * 4.0 * dy).sqrt() * 4.0 * dy;
        assert!(rel(f, hertz) < 1e-12);
        assert_eq!(h[1], 0.0);
    }

    #[test]
    fn packing_helper() {
        // 1 - delta/R = phi_s phi_f: R = 1e-3, phi_s = 0.9, phi_f = 0.52.
        let d = max_plastic_overlap_from_packing(1e-3, 0.9, 0.52).unwrap();
        assert!(rel(d, 1e-3 * (1.0 - 0.468)) < 1e-12);
        let d32 = max_plastic_overlap_from_packing(1e-3f32, 0.9, 0.52).unwrap();
        assert!(rel(d32 as f64, 1e-3 * (1.0 - 0.468)) < 1e-6);
        assert_eq!(
            max_plastic_overlap_from_packing(1e-3, 1.0, 1.0),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            max_plastic_overlap_from_packing(1e-3, 1.1, 0.5),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            max_plastic_overlap_from_packing(0.0, 0.5, 0.5),
            Err(Error::OutOfDomain)
        );
        assert_eq!(
            max_plastic_overlap_from_packing(f64::NAN, 0.5, 0.5),
            Err(Error::NonFinite)
        );
    }
}
