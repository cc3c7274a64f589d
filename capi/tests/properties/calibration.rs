//! Calibration helpers (`demcontact::calibration`: Voigt relations, time
//! steps, restitution maps, compression analysis).

use crate::common::domain::*;
use crate::eps;
use crate::gen::*;
use demcontact::calibration::compression::*;
use demcontact::calibration::restitution;
use demcontact::calibration::timestep::*;
use demcontact::calibration::voigt::*;
use demcontact::{Error, Real};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// `Ok` with every value finite, or an error.
fn total<T: Real>(r: Result<Vec<T>, Error>) -> bool {
    r.map_or(true, |v| v.iter().all(|x| x.is_finite()))
}

fn moduli_fields<T: Real>(m: &ElasticModuli<T>) -> [T; 4] {
    [
        m.youngs_modulus,
        m.poisson_ratio,
        m.bulk_modulus,
        m.shear_modulus,
    ]
}

fn group_fields<T: Real>(g: &DimensionlessGroups<T>) -> [T; 4] {
    [g.youngs, g.poisson, g.bulk, g.shear]
}

/// Any bit patterns: every helper returns finite values or an error, never
/// a panic, an infinity or NaN. (Half the numbers are drawn from the
/// domain, so that the accepted paths are reached too.)
fn helpers_total<T: Real>(x: &[f64]) -> Result<(), TestCaseError> {
    let v: Vec<T> = x.iter().map(|&b| T::c(b)).collect();
    let one = |r: Result<T, Error>| total(r.map(|x| vec![x]));
    prop_assert!(one(restitution::linear(v[0])));
    prop_assert!(one(restitution::linear_damping_fraction(v[0])));
    prop_assert!(one(restitution::thornton_ning_yield_velocity(
        v[0], v[1], v[2], v[3]
    )));
    prop_assert!(one(restitution::thornton_ning_from_speed_ratio(v[0])));
    prop_assert!(one(restitution::thornton_ning(
        v[0], v[1], v[2], v[3], v[4]
    )));
    prop_assert!(one(restitution::thornton_ning_speed_ratio(v[0])));
    prop_assert!(one(restitution::thornton_ning_yield_pressure(
        v[0], v[1], v[2], v[3], v[4]
    )));
    prop_assert!(one(cundall_strack(v[0], v[1])));
    prop_assert!(one(tsuji(v[0], v[1])));
    prop_assert!(one(rayleigh(v[0], v[1], v[2], v[3])));
    prop_assert!(one(linear_critical(v[0], v[1], v[2])));
    prop_assert!(one(hertz_max_overlap(v[0], v[1], v[2], v[3])));
    prop_assert!(one(hertz_contact_duration(v[0], v[1], v[2], v[3])));
    prop_assert!(one(hertz_impact(v[0], v[1], v[2], v[3], v[4])));
    prop_assert!(one(hertz_local(v[0], v[1], v[2], v[3], v[4])));
    prop_assert!(one(thornton_ning_max_overlap(v[0], v[1], v[2], v[3], v[4])));
    prop_assert!(one(thornton_ning_impact(v[0], v[1], v[2], v[3], v[4])));
    prop_assert!(one(heckel_transform(v[0])));
    prop_assert!(one(heckel_density(v[0], v[1], v[2])));
    prop_assert!(one(degree_of_compression(v[0], v[1])));
    prop_assert!(one(kawakita_compression(v[0], v[1], v[2])));
    if let Ok(p) = Packing::new(v[5], v[6], v[7]) {
        let m = moduli(&p, v[0], v[1]);
        prop_assert!(total(m.map(|m| moduli_fields(&m).to_vec())));
        for s in [
            stiffness_from_youngs_poisson(&p, v[0], v[1]),
            stiffness_from_bulk_shear(&p, v[0], v[1]),
        ] {
            prop_assert!(total(s.map(|s| vec![s.normal, s.tangential])));
        }
        let mm = ElasticModuli {
            youngs_modulus: v[1],
            poisson_ratio: v[2],
            bulk_modulus: v[3],
            shear_modulus: v[4],
        };
        let g = dimensionless_groups(&p, v[0], &mm);
        prop_assert!(total(g.map(|g| group_fields(&g).to_vec())));
    }
    let g = predicted_groups(v[0]);
    prop_assert!(total(g.map(|g| group_fields(&g).to_vec())));
    Ok(())
}

/// A number: from a domain-like range (positive, a fraction, a ratio) or
/// any bit pattern.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => log_uniform(1e-15, 1e12),
        2 => 0.0..=1.0f64,
        1 => -1.0..=0.5f64,
        1 => any::<u64>().prop_map(f64::from_bits),
        1 => prop::sample::select(vec![0.0, -0.0, 1.0, f64::MAX, f64::MIN_POSITIVE, 1e-300, 1e300]),
    ]
}

property!(
    helpers_never_nan_or_inf,
    prop::collection::vec(number(), 8),
    helpers_total
);

/// The compression fits on any data (lengths 0 to 12, any numbers, any
/// pressure window): finite results or an error.
fn fits_total<T: Real>(c: &(Vec<(f64, f64)>, [f64; 3])) -> Result<(), TestCaseError> {
    let p: Vec<T> = c.0.iter().map(|x| T::c(x.0)).collect();
    let y: Vec<T> = c.0.iter().map(|x| T::c(x.1)).collect();
    let [a, lo, hi] = c.1.map(T::c);
    let heckel = |f: Result<HeckelFit<T>, Error>| {
        total(f.map(|f| {
            vec![
                f.slope,
                f.intercept,
                f.slope_se,
                f.intercept_se,
                f.yield_pressure,
                f.yield_pressure_se,
                f.r_squared,
            ]
        }))
    };
    let kawakita = |f: Result<KawakitaFit<T>, Error>| {
        total(f.map(|f| {
            vec![
                f.a,
                f.b,
                f.a_se,
                f.b_se,
                f.slope,
                f.intercept,
                f.slope_se,
                f.intercept_se,
            ]
        }))
    };
    prop_assert!(heckel(heckel_fit_density(&p, &y, lo, hi)));
    prop_assert!(heckel(heckel_fit_height(&p, &y, a, lo, hi)));
    prop_assert!(kawakita(kawakita_fit_height(&p, &y, a, lo, hi)));
    prop_assert!(kawakita(kawakita_fit_density(&p, &y, a, lo, hi)));
    Ok(())
}
property!(
    compression_fits_never_nan_or_inf,
    (
        prop::collection::vec((number(), number()), 0..12),
        [number(), number(), number()]
    ),
    fits_total
);

#[derive(Clone, Debug)]
struct Assembly {
    coordination: f64,
    porosity: f64,
    radius: f64,
    kn: f64,
    ratio: f64,
}

fn assembly() -> impl Strategy<Value = Assembly> {
    (
        3.0..=14.0f64,
        0.25..=0.6f64,
        in_range(RADIUS),
        in_range(STIFFNESS),
        0.0..=1.0f64,
    )
        .prop_map(|(coordination, porosity, radius, kn, ratio)| Assembly {
            coordination,
            porosity,
            radius,
            kn,
            ratio,
        })
}

/// Voigt relations: the moduli of (k_n, k_t) give back (k_n, k_t) through
/// both inverses (E, nu) and (K, G), and the dimensionless groups equal
/// the predicted ones.
fn voigt_round_trip<T: Real>(a: &Assembly) -> Result<(), TestCaseError> {
    let p = Packing::new(T::c(a.coordination), T::c(a.porosity), T::c(a.radius)).unwrap();
    let (kn, kt) = (T::c(a.kn), T::c(a.kn * a.ratio));
    let m = moduli(&p, kn, kt).unwrap();
    prop_assert!(moduli_fields(&m).iter().all(|x| x.is_finite()));
    let tol = 1e3 * eps::<T>();
    let close = |x: T, y: T| (x - y).abs().to_f64() <= tol * kn.to_f64();
    for s in [
        stiffness_from_youngs_poisson(&p, m.youngs_modulus, m.poisson_ratio).unwrap(),
        stiffness_from_bulk_shear(&p, m.bulk_modulus, m.shear_modulus).unwrap(),
    ] {
        prop_assert!(
            close(s.normal, kn) && close(s.tangential, kt),
            "{s:?} vs {kn:?}, {kt:?}"
        );
    }
    let g = dimensionless_groups(&p, kn, &m).unwrap();
    let pred = predicted_groups(kt / kn).unwrap();
    for (x, y) in group_fields(&g).iter().zip(group_fields(&pred)) {
        prop_assert!((*x - y).abs().to_f64() <= tol, "{g:?} vs {pred:?}");
    }
    Ok(())
}
property!(voigt_inverse, assembly(), voigt_round_trip);

#[derive(Clone, Debug)]
struct Impact {
    modulus: f64,
    radius: f64,
    mass: f64,
    speed: f64,
    yield_ratio: f64,
}

fn impact() -> impl Strategy<Value = Impact> {
    (
        in_range(YOUNGS_MODULUS),
        in_range(RADIUS),
        in_range(DENSITY),
        log_uniform(1e-3, SPEED.1),
        log_uniform(1e-4, 1e-1),
    )
        .prop_map(|(modulus, radius, rho, speed, yield_ratio)| Impact {
            modulus,
            radius,
            mass: sphere_mass(radius, rho) / 2.0,
            speed,
            yield_ratio,
        })
}

/// Hertz impact: `delta_max` satisfies the energy balance
/// `(8/15) E* sqrt(R*) delta^(5/2) = m* v^2 / 2`, the duration is
/// `2.9432752 delta_max / v`, the impact step is its fraction; the
/// Thornton-Ning restitution lies in (0, 1], is 1 below the yield speed and
/// inverts through the speed ratio.
fn impacts<T: Real>(c: &Impact) -> Result<(), TestCaseError> {
    let (e, r, m, v) = (T::c(c.modulus), T::c(c.radius), T::c(c.mass), T::c(c.speed));
    let d = hertz_max_overlap(e, r, m, v).unwrap().to_f64();
    let (ef, rf, mf, vf) = (e.to_f64(), r.to_f64(), m.to_f64(), v.to_f64());
    let lhs = 8.0 / 15.0 * ef * rf.sqrt() * d.powf(2.5);
    let rhs = 0.5 * mf * vf * vf;
    prop_assert!(
        (lhs - rhs).abs() <= 64.0 * eps::<T>() * rhs,
        "{lhs} vs {rhs}"
    );
    let t = hertz_contact_duration(e, r, m, v).unwrap().to_f64();
    prop_assert!((t - 2.9432752 * d / vf).abs() <= 16.0 * eps::<T>() * t);
    let step = hertz_impact(e, r, m, v, T::c(0.02)).unwrap().to_f64();
    prop_assert!((step - 0.02 * t).abs() <= 16.0 * eps::<T>() * step);
    // Thornton-Ning with p_y = yield_ratio E*.
    let py = T::c(c.yield_ratio * c.modulus);
    let vy = restitution::thornton_ning_yield_velocity(e, py, r, m).unwrap();
    let rest = restitution::thornton_ning(e, py, r, m, v).unwrap();
    prop_assert!(rest > T::ZERO && rest <= T::ONE);
    if v <= vy {
        prop_assert_eq!(rest, T::ONE);
    } else {
        let ratio = (vy / v).to_f64();
        let back = restitution::thornton_ning_speed_ratio(rest)
            .unwrap()
            .to_f64();
        // The inverse reproduces the restitution (well conditioned) ...
        let e_back = restitution::thornton_ning_from_speed_ratio(T::c(back))
            .unwrap()
            .to_f64();
        prop_assert!(
            (e_back - rest.to_f64()).abs() <= 64.0 * eps::<T>(),
            "{ratio} -> {back}: e {} vs {e_back}",
            rest.to_f64()
        );
        // ... and the ratio where e(r) is not flat: de/dr vanishes at r = 1,
        // so near it a rounding of e moves r by far more than a rounding.
        if ratio < 0.99 {
            prop_assert!(
                (back - ratio).abs() <= 1e4 * eps::<T>() * ratio.max(1e-3),
                "{ratio} -> {back}"
            );
        }
    }
    Ok(())
}
property!(hertz_and_thornton_ning_impacts, impact(), impacts);

/// The damped linear critical step is below the undamped one and equal at
/// zeta = 0; Heckel's density inverts its transform.
fn linear_and_heckel<T: Real>(c: &(f64, f64, f64, f64, f64)) -> Result<(), TestCaseError> {
    let (m, k, z) = (T::c(c.0), T::c(c.1), T::c(c.2));
    let damped = linear_critical(m, k, z).unwrap();
    let undamped = cundall_strack(m, k).unwrap();
    prop_assert!(damped <= undamped * (T::ONE + T::c(4.0) * T::EPSILON));
    prop_assert!(
        (linear_critical(m, k, T::ZERO).unwrap() - undamped).abs()
            <= T::c(4.0) * T::EPSILON * undamped
    );
    // Heckel: D = 1 - exp(-(K P + A)) and back.
    let (slope, intercept, pressure) = (T::c(c.3), T::c(0.1), T::c(c.4));
    let d = heckel_density(slope, intercept, pressure).unwrap();
    let x = (slope * pressure + intercept).to_f64();
    if d > T::ZERO && d < T::ONE && x < 10.0 {
        let back = heckel_transform(d).unwrap().to_f64();
        prop_assert!((back - x).abs() <= 64.0 * eps::<T>() * x.max(1.0) / (1.0 - d.to_f64()));
    }
    Ok(())
}
property!(
    linear_critical_and_heckel,
    (
        log_uniform(1e-15, 1e5),
        in_range(STIFFNESS),
        damping_fraction(),
        log_uniform(1e-10, 1e-6),
        log_uniform(1e3, 1e9)
    ),
    linear_and_heckel
);

/// A damping fraction: domain-like, huge, subnormal or any bit pattern.
fn damping() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => log_uniform(1e-6, 1e3),
        1 => log_uniform(1e3, 1e300),
        1 => any::<u64>().prop_map(|b| f64::from_bits(b >> 12)),
        1 => any::<u64>().prop_map(f64::from_bits),
    ]
}

/// The Hertz restitution map for every accepted damping fraction (huge
/// ones included): in [0, 1], non-increasing in zeta (up to a few ulps of
/// rounding of `ln e`), 0 unclamped from zeta = sqrt(5/6) on, positive
/// clamped until it underflows; refused only for negative or non-finite
/// zeta.
fn hertz_map<T: Real>(x: &(f64, f64, bool)) -> Result<(), TestCaseError> {
    let (z1, z2) = (T::c(x.0.min(x.1)), T::c(x.0.max(x.1)));
    let clamp = x.2;
    let (r1, r2) = (restitution::hertz(z1, clamp), restitution::hertz(z2, clamp));
    for (z, r) in [(z1, r1), (z2, r2)] {
        if z.is_finite() && z >= T::ZERO {
            let e = r.map_err(|err| TestCaseError::fail(format!("{z:?}: {err:?}")))?;
            prop_assert!(e >= T::ZERO && e <= T::ONE, "{:?}: {:?}", z, e);
            let zeta = z.to_f64();
            if !clamp && zeta >= (5.0f64 / 6.0).sqrt() * (1.0 + 1e-15) {
                prop_assert_eq!(e, T::ZERO);
            }
            // Clamped: about 5 / (24 zeta^2) for large zeta, so positive
            // while that is a normal number of T.
            if clamp && 0.2 / (zeta * zeta) > T::MIN_POSITIVE.to_f64() * 4.0 {
                prop_assert!(e > T::ZERO, "{:?}: {:?}", z, e);
            }
        } else {
            prop_assert!(r.is_err());
        }
    }
    if let (Ok(e1), Ok(e2)) = (r1, r2) {
        let slack = 1.0 + 64.0 * eps::<T>() * (1.0 + e2.to_f64().max(1e-300).ln().abs());
        prop_assert!(
            e2.to_f64() <= e1.to_f64() * slack,
            "{:?} -> {:?}, {:?} -> {:?}",
            z1,
            e1,
            z2,
            e2
        );
    }
    Ok(())
}

property!(
    hertz_restitution_map,
    (damping(), damping(), any::<bool>()),
    hertz_map
);

/// The restitution calibration: every e from the documented lower end to
/// 1 is solved and the law so prepared restitutes e (f64 to 1e-12, f32 to
/// 1e-5: its parameters are rounded); below it, NoSolution.
fn hertz_inverse<T: Real>(x: &(f64, bool)) -> Result<(), TestCaseError> {
    use demcontact::calibration::restitution::hertz_restitution_min as restitution_min;
    use demcontact::normal::hertz::{Hertz, HertzDamping};
    let (e, clamp) = (T::c(x.0), x.1);
    let e_min = restitution_min(clamp);
    let r = restitution::hertz_damping_fraction(e, clamp);
    if e.to_f64() < e_min {
        prop_assert_eq!(r, Err(Error::NoSolution));
        return Ok(());
    }
    let zeta = r.map_err(|err| TestCaseError::fail(format!("{e:?}: {err:?}")))?;
    let law = Hertz::new(T::c(1e9), HertzDamping::CriticalFraction(zeta), clamp).unwrap();
    let d = law.restitution().unwrap().to_f64();
    let tol = if eps::<T>() > 1e-10 { 1e-5 } else { 1e-12 };
    prop_assert!(
        ((d - e.to_f64()) / e.to_f64()).abs() < tol,
        "{:?}: {} ({:?})",
        e,
        d,
        zeta
    );
    Ok(())
}

property!(
    hertz_restitution_inverse,
    (
        prop_oneof![3 => log_uniform(1e-3, 1.0), 1 => log_uniform(1e-12, 1e-2), 1 => Just(1.0)],
        any::<bool>()
    ),
    hertz_inverse
);

/// Thornton-Ning restitution is positive for every accepted input (tiny
/// speed ratios, extreme parameter sets), never 0 with Ok.
fn tn_positive<T: Real>(x: &[f64]) -> Result<(), TestCaseError> {
    let v: Vec<T> = x.iter().map(|&b| T::c(b)).collect();
    if let Ok(e) = restitution::thornton_ning_from_speed_ratio(v[0]) {
        prop_assert!(e > T::ZERO && e <= T::ONE, "{:?}: {:?}", v[0], e);
    }
    if let Ok(e) = restitution::thornton_ning(v[0], v[1], v[2], v[3], v[4]) {
        prop_assert!(e > T::ZERO && e <= T::ONE, "{:?}: {:?}", v, e);
    }
    Ok(())
}

/// A positive number from anywhere in the range (subnormals included).
fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => log_uniform(1e-15, 1e12),
        1 => any::<u64>().prop_map(|b| f64::from_bits(b & 0x7fff_ffff_ffff_ffff)),
        1 => (0u64..1 << 20).prop_map(f64::from_bits),
        1 => prop::sample::select(vec![f64::MIN_POSITIVE, 1e-300, 1e300, f64::MAX, 1e-38, 3e38]),
    ]
}

property!(
    thornton_ning_restitution_positive,
    prop::collection::vec(extreme(), 5),
    tn_positive
);

/// Finite inputs anywhere in the range: the truncated-sphere pair force is
/// finite and between the two estimates for every rule (MEAN of two
/// estimates near the maximum included), and the adhesion law's finite
/// parameters are accepted or `OutOfDomain`, never `NonFinite`.
fn finite_extremes<T: Real>(x: &[f64]) -> Result<(), TestCaseError> {
    use demcontact::adhesion::linear::LinearAdhesion;
    use demcontact::truncated_sphere::{pair_force, CombineRule};
    let v: Vec<T> = x.iter().map(|&b| T::c(b)).collect();
    if !v.iter().all(|x| x.is_finite()) {
        return Ok(());
    }
    let (a, b) = (v[0], v[1]);
    for rule in [CombineRule::Mean, CombineRule::Min, CombineRule::Max] {
        let f = pair_force(a, b, rule);
        prop_assert!(
            f.is_finite() && f >= a.min(b) && f <= a.max(b),
            "{:?} {:?}: {:?}",
            a,
            b,
            f
        );
        prop_assert_eq!(f, pair_force(b, a, rule));
    }
    for r in [
        LinearAdhesion::new(v[2], v[3]),
        LinearAdhesion::with_cutoff(v[2], v[3]),
        LinearAdhesion::from_bond_number(v[2], v[3], v[4], v[1]),
    ] {
        match r {
            Ok(law) => prop_assert!(law.cutoff.is_finite() && law.stiffness.is_finite()),
            Err(e) => prop_assert_eq!(e.error, Error::OutOfDomain),
        }
    }
    Ok(())
}

property!(
    finite_extremes_never_non_finite,
    prop::collection::vec(extreme(), 5),
    finite_extremes
);
