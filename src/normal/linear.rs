//! Linear spring-dashpot normal force (TriaxialVoigt Eqs. 1-7; Persson2013 Eqs. 3-4).
//!
//! `F_n = k_n delta + eta_n v_n` for `delta > 0`; zero otherwise. The
//! dashpot coefficient `eta_n` (kg/s) has one of the forms of
//! [`LinearDamping`]: the default is a fraction `zeta` of the critical
//! damping, `eta_n = zeta 2 sqrt(m* k_n)`; the others are the damping models
//! of LAMMPS's `pair_style granular` (`hooke` with `velocity`,
//! `mass_velocity`, `viscoelastic`, `tsuji`, `coeff_restitution`: see
//! [`super::damping`]).
//!
//! **Design choice** (docs/REFERENCES.md L): near the end of a collision the dashpot
//! can make the total force attractive. [`LinearSpringDashpot::clamp`]
//! chooses between keeping that (unclamped: the closed-form restitution and
//! duration of `calibration::restitution::linear` and
//! `calibration::timestep::linear_contact_duration` hold exactly) and clamping the total force
//! at zero (no attraction between dry grains; restitution then somewhat
//! higher than the closed form, and the contact ends when the force reaches
//! zero, before the overlap does). The clamp is LAMMPS's `limit_damping`.
//!
//! **Over-damped settings**: `zeta >= 1` (and any size of the other forms'
//! coefficients) is allowed, as LAMMPS allows any damping coefficient. The
//! dashpot still only dissipates; an unclamped over-damped head-on impact
//! has no rebound in continuous time (the overlap decays without returning
//! to zero), so the closed-form restitution and duration maps, which assume
//! `zeta < 1`, refuse such a law.

use super::damping::{form, lammps_coefficient};
use crate::contact::{NormalLaw, NormalResponse};
use crate::error::{non_negative, param, Error, ParamError};
use crate::geometry::Contact;
use crate::real::Real;

/// Critical damping coefficient `c_cr = 2 sqrt(m* k)` (N s/m) of a
/// spring `k` (N/m) between bodies of effective mass `m*` (kg)
/// (TriaxialVoigt Eq. 5; Persson2013 Eq. 4).
///
/// Domain: `k, m* >= 0` (not checked; NaN for negative input).
#[inline(always)]
#[must_use]
pub fn critical_damping<T: Real>(stiffness: T, effective_mass: T) -> T {
    T::TWO * (stiffness * effective_mass).sqrt()
}

/// The dashpot of a linear spring-dashpot contact, with its parameter.
/// C: the `DC_LINEAR_DAMPING_*` forms of `dc_linear_normal_spec`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LinearDamping<T> {
    /// A fraction `zeta >= 0` of the critical damping:
    /// `eta_n = zeta 2 sqrt(m* k_n)` (TriaxialVoigt Eq. 5). `zeta >= 1` is
    /// over-damped.
    CriticalFraction(T),
    /// `alpha >= 0`: `eta_n = alpha sqrt(m* k_n)` (LAMMPS `tsuji` and
    /// `coeff_restitution` for `hooke`, whose `alpha` comes from the
    /// restitution: [`super::damping::lammps_tsuji_alpha`],
    /// [`super::damping::lammps_restitution_factor`]).
    Tsuji(T),
    /// An absolute coefficient `c >= 0` (kg/s): `eta_n = c` (LAMMPS
    /// `velocity`).
    Velocity(T),
    /// A rate `c >= 0` (1/s): `eta_n = c m*` (LAMMPS `mass_velocity`).
    MassVelocity(T),
    /// `c >= 0` (1/(m s)): `eta_n = c m* a`, `a = sqrt(R* delta)` (LAMMPS
    /// `viscoelastic`).
    Viscoelastic(T),
}

impl<T: Real> LinearDamping<T> {
    /// The stable number of the form ([`super::damping::form`]).
    #[must_use]
    pub fn kind(&self) -> u32 {
        match self {
            LinearDamping::CriticalFraction(_) => form::CRITICAL_FRACTION,
            LinearDamping::Tsuji(_) => form::TSUJI,
            LinearDamping::Velocity(_) => form::VELOCITY,
            LinearDamping::MassVelocity(_) => form::MASS_VELOCITY,
            LinearDamping::Viscoelastic(_) => form::VISCOELASTIC,
        }
    }

    /// The parameter of the form, as given.
    #[must_use]
    pub fn parameter(&self) -> T {
        match *self {
            LinearDamping::CriticalFraction(p)
            | LinearDamping::Tsuji(p)
            | LinearDamping::Velocity(p)
            | LinearDamping::MassVelocity(p)
            | LinearDamping::Viscoelastic(p) => p,
        }
    }
}

/// A prepared linear spring-dashpot normal law.
///
/// Layout: `#[repr(C)]` with plain numeric fields only, so that any bit
/// pattern is a valid value (the C ABI stores it inside `dc_model`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LinearSpringDashpot<T> {
    /// Normal stiffness `k_n` (N/m), >= 0.
    pub stiffness: T,
    /// The damping parameter as given ([`LinearDamping::parameter`]): `zeta`
    /// for the default form, >= 0.
    pub damping_parameter: T,
    /// Precomputed factor `f` of the dashpot: `eta_n = f sqrt(m*)` for the
    /// critical fraction (`2 zeta sqrt(k_n)`) and Tsuji (`alpha sqrt(k_n)`)
    /// forms, `f`, `f m*`, `f m* a` for the LAMMPS forms `velocity`,
    /// `mass_velocity`, `viscoelastic`.
    pub damping_factor: T,
    /// 1: the total normal force is clamped at zero (never attractive);
    /// 0: unclamped. Any other value is treated as 1.
    pub clamp: u32,
    /// The damping form, [`LinearDamping::kind`]; a number that is none of
    /// the LAMMPS forms (3, 4, 5) is read as `f sqrt(m*)`.
    pub damping_form: u32,
}

impl<T: Real> LinearSpringDashpot<T> {
    /// Prepares the law from the normal stiffness `k_n` (N/m, >= 0), the
    /// damping fraction `zeta` (>= 0; >= 1 is over-damped) and the clamp
    /// choice: [`LinearSpringDashpot::with_damping`] with
    /// [`LinearDamping::CriticalFraction`].
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a negative
    /// stiffness or `zeta`, or when `2 zeta sqrt(k_n)` overflows; the error
    /// names the parameter (`"stiffness"`, `"damping_fraction"`).
    pub fn new(stiffness: T, damping_fraction: T, clamp: bool) -> Result<Self, ParamError> {
        Self::with_damping(
            stiffness,
            LinearDamping::CriticalFraction(damping_fraction),
            clamp,
        )
        .map_err(|e| {
            if e.parameter == "damping" {
                ParamError::new(e.error, "damping_fraction")
            } else {
                e
            }
        })
    }

    /// Prepares the law from `k_n` (N/m, >= 0), the dashpot `damping` (its
    /// parameter >= 0, any size) and the clamp choice (LAMMPS
    /// `limit_damping`).
    ///
    /// `Err(NonFinite)` for NaN/inf, `Err(OutOfDomain)` for a negative
    /// number or a damping factor that overflows `T`; the error names the
    /// parameter (`"stiffness"`, `"damping"`).
    pub fn with_damping(
        stiffness: T,
        damping: LinearDamping<T>,
        clamp: bool,
    ) -> Result<Self, ParamError> {
        let k = param(non_negative(stiffness), "stiffness")?;
        let p = param(non_negative(damping.parameter()), "damping")?;
        let factor = match damping {
            LinearDamping::CriticalFraction(_) => T::TWO * p * k.sqrt(),
            LinearDamping::Tsuji(_) => p * k.sqrt(),
            _ => p,
        };
        if !factor.is_finite() {
            return Err(ParamError::new(Error::OutOfDomain, "damping"));
        }
        Ok(Self {
            stiffness: k,
            damping_parameter: p,
            damping_factor: factor,
            clamp: u32::from(clamp),
            damping_form: damping.kind(),
        })
    }

    /// The damping fraction `zeta` of a law of the critical-fraction form
    /// (`None` for the other forms).
    #[must_use]
    pub fn damping_fraction(&self) -> Option<T> {
        (self.damping_form <= form::CRITICAL_FRACTION).then_some(self.damping_parameter)
    }

    /// Dashpot coefficient `eta_n` (kg/s, >= 0) at overlap `delta` (m),
    /// effective radius `R*` (m, for `viscoelastic` only) and effective mass
    /// `m*` (kg); `2 zeta sqrt(m* k_n)` for the default form.
    #[inline(always)]
    #[must_use]
    pub fn damping_coefficient(&self, overlap: T, effective_radius: T, effective_mass: T) -> T {
        match lammps_coefficient(
            self.damping_form,
            self.damping_factor,
            effective_mass,
            || (effective_radius * overlap).max(T::ZERO).sqrt(),
        ) {
            Some(c) => c,
            None => self.damping_factor * effective_mass.sqrt(),
        }
    }

    /// Normal force (N, positive repulsive) at overlap `delta` (m), approach
    /// rate `v_n` (m/s, positive when approaching), effective radius `R*`
    /// (m) and effective mass `m*` (kg). Zero for `delta <= 0`.
    ///
    /// Domain: finite inputs, `R*, m* > 0`. Never panics.
    #[inline(always)]
    #[must_use]
    pub fn force(&self, overlap: T, approach_rate: T, effective_radius: T, effective_mass: T) -> T {
        if overlap <= T::ZERO {
            return T::ZERO;
        }
        let f = self.stiffness * overlap
            + self.damping_coefficient(overlap, effective_radius, effective_mass) * approach_rate;
        if self.clamp != 0 {
            f.max(T::ZERO)
        } else {
            f
        }
    }

    /// The critical damping `2 sqrt(m* k_n)` (N s/m) of this spring.
    #[inline]
    #[must_use]
    pub fn critical_damping(&self, effective_mass: T) -> T {
        critical_damping(self.stiffness, effective_mass)
    }
}

impl<T: Real> NormalLaw<T> for LinearSpringDashpot<T> {
    #[inline(always)]
    fn normal_force(&self, c: &Contact<T>, _state: &mut [T; 2]) -> NormalResponse<T> {
        if c.overlap <= T::ZERO {
            return NormalResponse::ZERO;
        }
        let damping = self.damping_coefficient(c.overlap, c.effective_radius, c.effective_mass);
        let f = self.stiffness * c.overlap + damping * c.approach_rate;
        NormalResponse {
            force: if self.clamp != 0 { f.max(T::ZERO) } else { f },
            damping,
            // The geometric radius of the overlap, sqrt(R* delta), as
            // LAMMPS's granular models define it for `hooke`.
            contact_radius: (c.effective_radius * c.overlap).sqrt(),
            stiffness: self.stiffness,
            // Energy of a linear spring: k_n delta^2 / 2.
            elastic_energy: T::HALF * self.stiffness * c.overlap * c.overlap,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    fn checks<T: Real>(tol: f64) {
        let law = LinearSpringDashpot::new(T::c(1e4), T::c(0.1), false).unwrap();
        let m = T::c(1e-3);
        // c_n = 0.1 * 2 sqrt(1e-3 * 1e4) = 0.2 sqrt(10)
        let c = law.damping_coefficient(T::c(1e-5), T::c(1e-3), m).to_f64();
        assert!((c - 0.2 * 10.0f64.sqrt()).abs() < tol * c);
        // c_cr = 2 sqrt(1e-3 * 1e4) = 2 sqrt(10), and zeta of it is c_n.
        let cr = critical_damping(T::c(1e4), m).to_f64();
        assert!((cr - 2.0 * 10.0f64.sqrt()).abs() < tol * cr);
        assert_eq!(law.critical_damping(m), critical_damping(T::c(1e4), m));
        let f = law.force(T::c(1e-5), T::c(0.01), T::c(1e-3), m).to_f64();
        let expect = 1e4 * 1e-5 + 0.2 * 10.0f64.sqrt() * 0.01;
        assert!((f - expect).abs() < tol * expect);
        // No contact, no force.
        assert_eq!(law.force(T::ZERO, T::c(1.0), T::ONE, m), T::ZERO);
        assert_eq!(law.force(T::c(-1e-6), T::c(1.0), T::ONE, m), T::ZERO);
        // Separating fast: unclamped is attractive, clamped is zero.
        let fu = law.force(T::c(1e-7), T::c(-1.0), T::ONE, m);
        assert!(fu < T::ZERO);
        let clamped = LinearSpringDashpot::new(T::c(1e4), T::c(0.1), true).unwrap();
        assert_eq!(clamped.force(T::c(1e-7), T::c(-1.0), T::ONE, m), T::ZERO);
        assert_eq!(
            LinearSpringDashpot::new(T::c(-1.0), T::ZERO, false),
            Err(ParamError::new(Error::OutOfDomain, "stiffness"))
        );
        // Over-damped fractions are allowed (LAMMPS allows any coefficient);
        // negative ones are not.
        assert!(LinearSpringDashpot::new(T::ONE, T::c(3.0), false).is_ok());
        assert_eq!(
            LinearSpringDashpot::new(T::ONE, T::c(-0.1), false),
            Err(ParamError::new(Error::OutOfDomain, "damping_fraction"))
        );
        assert_eq!(
            LinearSpringDashpot::new(T::ONE, T::c(f64::NAN), false),
            Err(ParamError::new(Error::NonFinite, "damping_fraction"))
        );
    }

    /// Each LAMMPS damping model of `hooke` against its formula evaluated by
    /// hand (LAMMPS 2021 `pair_granular.cpp`: `Fdamp = -gamma_n d vnnr`, `d`
    /// 1, `meff`, `a meff`, `sqrt(meff knfac)`).
    fn lammps_models<T: Real>(tol: f64) {
        let (k, r, m, delta, v) = (2e5, 1.5e-3, 2e-3, 4e-6, 0.7);
        let a = (r * delta).sqrt();
        let cases = [
            (LinearDamping::Velocity(T::c(3.0)), 3.0),
            (LinearDamping::MassVelocity(T::c(50.0)), 50.0 * m),
            (LinearDamping::Viscoelastic(T::c(2e5)), 2e5 * m * a),
            (LinearDamping::Tsuji(T::c(0.4)), 0.4 * (m * k).sqrt()),
            (
                LinearDamping::CriticalFraction(T::c(1.5)),
                1.5 * 2.0 * (m * k).sqrt(),
            ),
        ];
        for (damping, eta) in cases {
            let law = LinearSpringDashpot::with_damping(T::c(k), damping, false).unwrap();
            let got = law
                .damping_coefficient(T::c(delta), T::c(r), T::c(m))
                .to_f64();
            assert!((got - eta).abs() <= tol * eta, "{damping:?}: {got} {eta}");
            let f = law.force(T::c(delta), T::c(v), T::c(r), T::c(m)).to_f64();
            let expect = k * delta + eta * v;
            assert!(
                (f - expect).abs() <= tol * expect,
                "{damping:?}: {f} {expect}"
            );
            // limit_damping: a fast separation gives zero, never a pull.
            let clamped = LinearSpringDashpot::with_damping(T::c(k), damping, true).unwrap();
            let pull = law.force(T::c(1e-9), T::c(-1e3), T::c(r), T::c(m));
            assert!(pull < T::ZERO);
            assert_eq!(
                clamped.force(T::c(1e-9), T::c(-1e3), T::c(r), T::c(m)),
                T::ZERO
            );
            assert_eq!(law.damping_form, damping.kind());
        }
        for bad in [
            LinearDamping::Velocity(T::c(-1.0)),
            LinearDamping::MassVelocity(T::c(-1.0)),
            LinearDamping::Viscoelastic(T::c(-1e-9)),
            LinearDamping::Tsuji(T::c(-0.1)),
        ] {
            assert_eq!(
                LinearSpringDashpot::with_damping(T::ONE, bad, false),
                Err(ParamError::new(Error::OutOfDomain, "damping"))
            );
        }
        assert_eq!(
            LinearSpringDashpot::with_damping(
                T::ONE,
                LinearDamping::Velocity(T::c(f64::INFINITY)),
                false
            ),
            Err(ParamError::new(Error::NonFinite, "damping"))
        );
    }

    #[test]
    fn lammps_models_f64() {
        lammps_models::<f64>(1e-14);
    }

    #[test]
    fn lammps_models_f32() {
        lammps_models::<f32>(1e-6);
    }

    /// The dashpot never creates energy: over a full impact of an integrated
    /// head-on collision, for every form and clamp, including over-damped
    /// settings, the rebound energy is at most the impact energy and the
    /// work of the dashpot is never positive in any step.
    #[test]
    fn dashpot_only_dissipates() {
        let (k, r, m) = (1e4, 1e-3, 1e-3);
        let forms = [
            LinearDamping::CriticalFraction(0.0),
            LinearDamping::CriticalFraction(0.3),
            LinearDamping::CriticalFraction(4.0),
            LinearDamping::Tsuji(0.5),
            LinearDamping::Velocity(20.0),
            LinearDamping::MassVelocity(1e4),
            LinearDamping::Viscoelastic(1e6),
        ];
        for damping in forms {
            for clamp in [false, true] {
                let law = LinearSpringDashpot::with_damping(k, damping, clamp).unwrap();
                let (mut x, mut v, dt) = (0.0f64, 1.0f64, 1e-7);
                let e0 = 0.5 * m * v * v;
                let mut steps = 0;
                // Symplectic Euler on the overlap; leave after 1e6 steps.
                loop {
                    let f = law.force(x, v, r, m);
                    let elastic = if x > 0.0 { k * x } else { 0.0 };
                    // The dashpot part of the force (clamp included) opposes the
                    // overlap rate: its power on the pair is -(f - k x) v <= 0.
                    assert!((f - elastic) * v >= 0.0, "{damping:?} {clamp}");
                    v -= f / m * dt;
                    x += v * dt;
                    steps += 1;
                    if x <= 0.0 || steps > 1_000_000 {
                        break;
                    }
                }
                let e1 = 0.5 * m * v * v + if x > 0.0 { 0.5 * k * x * x } else { 0.0 };
                assert!(e1 <= e0 * (1.0 + 1e-6), "{damping:?} {clamp}: {e1} > {e0}");
            }
        }
    }

    #[test]
    fn force_f64() {
        checks::<f64>(1e-14);
    }

    #[test]
    fn force_f32() {
        checks::<f32>(1e-6);
    }
}
