//! Linear restitution maps and time-step estimates
//! (`demcontact::calibration::restitution`, `demcontact::calibration::timestep`).

use crate::common::domain::*;
use crate::eps;
use crate::gen::*;
use demcontact::calibration::restitution::{
    linear as restitution_from_damping_fraction,
    linear_damping_fraction as damping_fraction_from_restitution,
};
use demcontact::calibration::timestep::{cundall_strack, linear_contact_duration, rayleigh, tsuji};
use demcontact::{Error, Real};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::f64::consts::PI;

/// `e(zeta)` lies in [0, 1] and does not increase with `zeta`; the inverse
/// map returns `zeta` to an absolute error of 64 eps / (1 - zeta) (`e` near
/// 1 is resolved to eps, hence `zeta` to eps / pi; near zeta = 1 the map's
/// condition number grows like 1 / (1 - zeta)).
fn restitution_map<T: Real>(z: &(f64, f64)) -> Result<(), TestCaseError> {
    let (z1, z2) = (T::c(z.0.min(z.1)), T::c(z.0.max(z.1)));
    let e1 = restitution_from_damping_fraction(z1).unwrap();
    let e2 = restitution_from_damping_fraction(z2).unwrap();
    prop_assert!(e1 >= T::ZERO && e1 <= T::ONE && e2 <= e1, "{e1:?} {e2:?}");
    let back = damping_fraction_from_restitution(e1).unwrap().to_f64();
    let z = z1.to_f64();
    prop_assert!((0.0..1.0).contains(&back));
    let tol = 64.0 * eps::<T>() / (1.0 - z);
    prop_assert!((back - z).abs() <= tol, "{z} -> {back}");
    Ok(())
}
property!(
    restitution_monotone_and_inverse,
    (damping_fraction(), damping_fraction()),
    restitution_map
);

/// `zeta(e)` in [0, 1), decreasing in `e`, and `e(zeta(e)) = e` over the
/// accurate restitution range.
fn damping_map<T: Real>(x: &(f64, f64)) -> Result<(), TestCaseError> {
    let (a, b) = (T::c(x.0.min(x.1)), T::c(x.0.max(x.1)));
    let za = damping_fraction_from_restitution(a).unwrap();
    let zb = damping_fraction_from_restitution(b).unwrap();
    prop_assert!(za < T::ONE && zb >= T::ZERO && zb <= za);
    let back = restitution_from_damping_fraction(za).unwrap().to_f64();
    let e = a.to_f64();
    // d ln e / d zeta grows like 1/(1 - zeta)^(3/2): relative error in e is
    // |ln e| times a few eps.
    let tol = 32.0 * eps::<T>() * (1.0 + e.ln().abs());
    prop_assert!((back - e).abs() <= tol * e, "{e} -> {back}");
    Ok(())
}
property!(
    damping_fraction_inverse,
    (in_range(RESTITUTION), in_range(RESTITUTION)),
    damping_map
);

#[derive(Clone, Debug)]
struct Spring {
    k: f64,
    m: f64,
    zeta: f64,
}

fn spring() -> impl Strategy<Value = Spring> {
    (
        in_range(STIFFNESS),
        in_range(RADIUS),
        in_range(DENSITY),
        damping_fraction(),
    )
        .prop_map(|(k, r, rho, zeta)| Spring {
            k,
            m: sphere_mass(r, rho),
            zeta,
        })
}

/// Contact duration and the two linear time steps: positive, finite, and
/// their closed forms `pi / sqrt(k/m (1 - zeta^2))`, `2 sqrt(m/k)`,
/// `2 pi sqrt(m/k) / 10` to 8 eps.
fn linear_times<T: Real>(s: &Spring) -> Result<(), TestCaseError> {
    let (k, m, z) = (T::c(s.k), T::c(s.m), T::c(s.zeta));
    let (kf, mf, zf) = (k.to_f64(), m.to_f64(), z.to_f64());
    let tc = linear_contact_duration(k, m, z).unwrap().to_f64();
    let cs = cundall_strack(m, k).unwrap().to_f64();
    let ts = tsuji(m, k).unwrap().to_f64();
    let e = 8.0 * eps::<T>();
    let exact_tc = PI / ((kf / mf).sqrt() * (1.0 - zf * zf).sqrt());
    prop_assert!((tc - exact_tc).abs() <= e * exact_tc, "{tc} vs {exact_tc}");
    let exact_cs = 2.0 * (mf / kf).sqrt();
    prop_assert!((cs - exact_cs).abs() <= e * exact_cs);
    prop_assert!((ts - PI * exact_cs / 10.0).abs() <= e * ts);
    Ok(())
}
property!(linear_time_scales, spring(), linear_times);

/// The Rayleigh step over the whole elastic domain: positive, finite, and
/// its closed form to 16 eps.
fn rayleigh_step<T: Real>(x: &(f64, f64, f64, f64)) -> Result<(), TestCaseError> {
    let (r, rho, e, nu) = (T::c(x.0), T::c(x.1), T::c(x.2), T::c(x.3));
    let dt = rayleigh(r, rho, e, nu).unwrap().to_f64();
    let (r, rho, e, nu) = (r.to_f64(), rho.to_f64(), e.to_f64(), nu.to_f64());
    let g = e / (2.0 * (1.0 + nu));
    let exact = PI * r * (rho / g).sqrt() / (0.1631 * nu + 0.8766);
    prop_assert!(dt > 0.0 && (dt - exact).abs() <= 16.0 * eps::<T>() * exact);
    Ok(())
}
property!(
    rayleigh_time_step,
    (
        in_range(RADIUS),
        in_range(DENSITY),
        in_range(YOUNGS_MODULUS),
        POISSON_RATIO.0..=POISSON_RATIO.1
    ),
    rayleigh_step
);

/// Any bit pattern, any sign: a helper returns a finite, non-negative value
/// or an error, never a panic, an infinity or NaN (a result that would
/// overflow, e.g. `cundall_strack(1e300, 1e-300)`, is `OutOfDomain`).
fn helpers_total<T: Real>(bits: &[u64; 4]) -> Result<(), TestCaseError> {
    let x: Vec<T> = bits.iter().map(|&b| T::c(f64::from_bits(b))).collect();
    let ok = |r: Result<T, Error>| match r {
        Ok(v) => v.is_finite() && v >= T::ZERO,
        Err(_) => true,
    };
    prop_assert!(ok(restitution_from_damping_fraction(x[0])));
    prop_assert!(ok(damping_fraction_from_restitution(x[0])));
    prop_assert!(ok(linear_contact_duration(x[0], x[1], x[2])));
    prop_assert!(ok(cundall_strack(x[0], x[1])));
    prop_assert!(ok(tsuji(x[0], x[1])));
    prop_assert!(ok(rayleigh(x[0], x[1], x[2], x[3])));
    Ok(())
}
property!(helpers_never_nan, any::<[u64; 4]>(), helpers_total);
