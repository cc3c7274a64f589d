//! Strategies: inputs drawn over the documented domain
//! (`common::domain`, docs/DOMAIN.md), log-uniform where the range spans
//! decades, with exact zeros mixed in where zero is in the domain.

use crate::common::domain::*;
use crate::common::{particle, unit};
use demcontact::geometry::Particle;
use demcontact::Real;
use proptest::prelude::*;
use std::f64::consts::PI;

/// Log-uniform on `[lo, hi]`, `lo > 0`.
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    (lo.ln()..=hi.ln()).prop_map(move |l| l.exp().clamp(lo, hi))
}

/// Log-uniform on a `(lo, hi)` domain pair.
pub fn in_range(r: (f64, f64)) -> impl Strategy<Value = f64> + Clone {
    log_uniform(r.0, r.1)
}

/// A unit vector, uniform on the sphere, with the axes themselves (exact
/// zeros in two components) one time in eight.
pub fn direction() -> impl Strategy<Value = [f64; 3]> + Clone {
    prop_oneof![
        7 => (-1.0f64..=1.0, 0.0..2.0 * PI).prop_map(|(c, phi)| unit(c.acos(), phi)),
        1 => prop::sample::select(vec![
            [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0],
        ]),
    ]
}

/// A magnitude in `[0, hi]`: exactly 0 one time in eight, otherwise
/// log-uniform over 12 decades below `hi`.
pub fn magnitude(hi: f64) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![1 => Just(0.0), 7 => log_uniform(hi * 1e-12, hi)]
}

/// A vector of magnitude [`magnitude`]`(hi)`.
pub fn vector(hi: f64) -> impl Strategy<Value = [f64; 3]> + Clone {
    (direction(), magnitude(hi)).prop_map(|(d, s)| [d[0] * s, d[1] * s, d[2] * s])
}

/// A fraction of critical damping in the accurate range, exactly 0 one time
/// in four.
pub fn damping_fraction() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![1 => Just(0.0), 3 => DAMPING_FRACTION.0..=DAMPING_FRACTION.1]
}

/// A friction coefficient: 0 one time in eight.
pub fn friction() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![1 => Just(0.0), 7 => FRICTION.0..=FRICTION.1]
}

/// How far apart two particles are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gap {
    /// Overlapping by a fraction of the smaller radius in
    /// [`OVERLAP_FRACTION`].
    Touching,
    /// Apart by a fraction of the smaller radius in the same range.
    Apart,
    /// Touching or apart, with equal odds.
    Any,
    /// Any of the above, or coincident centres one time in sixteen.
    AnyOrCoincident,
}

/// Two spheres in the documented domain: radii, densities, positions,
/// velocities and rotation rates. `overlap` is signed (positive touching).
#[derive(Clone, Debug)]
pub struct Pair {
    pub ri: f64,
    pub rj: f64,
    pub mi: f64,
    pub mj: f64,
    pub xi: [f64; 3],
    pub xj: [f64; 3],
    pub vi: [f64; 3],
    pub vj: [f64; 3],
    pub wi: [f64; 3],
    pub wj: [f64; 3],
    pub overlap: f64,
}

impl Pair {
    /// The two particles in `T`.
    pub fn particles<T: Real>(&self) -> (Particle<T>, Particle<T>) {
        (
            particle(self.xi, self.vi, self.wi, self.ri, self.mi),
            particle(self.xj, self.vj, self.wj, self.rj, self.mj),
        )
    }

    /// Effective mass (kg).
    pub fn effective_mass(&self) -> f64 {
        self.mi * self.mj / (self.mi + self.mj)
    }
}

/// A pair of spheres with the given gap.
pub fn pair(gap: Gap) -> impl Strategy<Value = Pair> + Clone {
    let body = (in_range(RADIUS), in_range(DENSITY));
    let motion = (vector(SPEED.1), vector(SPEED.1), vector(1.0), vector(1.0));
    let sign = match gap {
        Gap::Touching => Just(1.0).boxed(),
        Gap::Apart => Just(-1.0).boxed(),
        Gap::Any => prop_oneof![Just(1.0), Just(-1.0)].boxed(),
        Gap::AnyOrCoincident => {
            prop_oneof![15 => prop_oneof![Just(1.0), Just(-1.0)], 1 => Just(0.0)].boxed()
        }
    };
    (
        body.clone(),
        body,
        direction(),
        direction(),
        0.0..=POSITION_SPAN,
        in_range(OVERLAP_FRACTION),
        sign,
        motion,
    )
        .prop_map(
            |((ri, rhoi), (rj, rhoj), dir_x, n, span, frac, sign, (vi, vj, wi_dir, wj_dir))| {
                let xi = dir_x.map(|c| c * span * (ri + rj));
                let (overlap, distance) = if sign == 0.0 {
                    (ri + rj, 0.0)
                } else {
                    let o = sign * frac * ri.min(rj);
                    (o, ri + rj - o)
                };
                let xj = [
                    xi[0] + n[0] * distance,
                    xi[1] + n[1] * distance,
                    xi[2] + n[2] * distance,
                ];
                // Rotation rates scaled so that the surface speed |w| R is
                // within the speed range.
                let wi = wi_dir.map(|c| c * SPEED.1 / ri);
                let wj = wj_dir.map(|c| c * SPEED.1 / rj);
                Pair {
                    ri,
                    rj,
                    mi: sphere_mass(ri, rhoi),
                    mj: sphere_mass(rj, rhoj),
                    xi,
                    xj,
                    vi,
                    vj,
                    wi,
                    wj,
                    overlap,
                }
            },
        )
}

/// Parameters of the linear spring-dashpot + Coulomb spring model, and the
/// time step as a fraction of the stable one.
#[derive(Clone, Debug)]
pub struct LinearParams {
    pub kn: f64,
    pub zeta: f64,
    pub clamp: bool,
    pub kt: f64,
    pub mu: f64,
    pub zeta_t: f64,
    /// `dt / stable_step(m*, max(k_n, k_t))`, in [0, 1].
    pub dt_fraction: f64,
}

impl LinearParams {
    /// The time step (s) for a contact of effective mass `m` (kg).
    pub fn dt(&self, m: f64) -> f64 {
        self.dt_fraction * stable_step(m, self.kn.max(self.kt))
    }
}

/// Linear model parameters over the documented domain.
pub fn linear_params() -> impl Strategy<Value = LinearParams> + Clone {
    (
        in_range(STIFFNESS),
        damping_fraction(),
        any::<bool>(),
        in_range(STIFFNESS),
        friction(),
        damping_fraction(),
        prop_oneof![1 => Just(0.0), 1 => Just(1.0), 8 => 0.0..=1.0f64],
    )
        .prop_map(
            |(kn, zeta, clamp, kt, mu, zeta_t, dt_fraction)| LinearParams {
                kn,
                zeta,
                clamp,
                kt,
                mu,
                zeta_t,
                dt_fraction,
            },
        )
}
