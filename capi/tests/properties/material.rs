//! The material and parameter helpers (`dc_effective_*`, `dc_hertz_*`
//! stiffnesses, `dc_mindlin_tangential_stiffness`,
//! `dc_epsd_normal_stiffness`) and `dc_history_swap`, through the C ABI.

use crate::capi::prepare;
use crate::common::domain::*;
use crate::common::v3;
use crate::eps;
use crate::gen::*;
use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::rolling::epsd::Epsd;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// A helper's value, or its status.
fn value<T: CPrecision>(f: impl FnOnce(*mut T) -> Status) -> Result<T, Status> {
    let mut out = T::c(-1.0);
    match f(&mut out) {
        Status::Ok => Ok(out),
        s => Err(s),
    }
}

fn material() -> impl Strategy<Value = (f64, f64)> + Clone {
    (in_range(YOUNGS_MODULUS), POISSON_RATIO.0..=POISSON_RATIO.1)
}

/// `E*` and `G*` are symmetric (bit for bit), and lie between half and all
/// of the smaller rigid-wall value (`1 / (c_i + c_j)` against `1 / c_i`).
fn moduli_bounds<T: CPrecision>(x: &((f64, f64), (f64, f64))) -> Result<(), TestCaseError> {
    let ((ei, ni), (ej, nj)) = *x;
    let c = T::c;
    // SAFETY (every call below): `out` is a live local.
    let e_ij =
        value::<T>(|o| unsafe { T::dc_effective_youngs_modulus(c(ei), c(ni), c(ej), c(nj), o) });
    let e_ji =
        value::<T>(|o| unsafe { T::dc_effective_youngs_modulus(c(ej), c(nj), c(ei), c(ni), o) });
    let ri = value::<T>(|o| unsafe { T::dc_effective_youngs_modulus_rigid(c(ei), c(ni), o) });
    let rj = value::<T>(|o| unsafe { T::dc_effective_youngs_modulus_rigid(c(ej), c(nj), o) });
    let g_ij =
        value::<T>(|o| unsafe { T::dc_effective_shear_modulus(c(ei), c(ni), c(ej), c(nj), o) });
    let g_ji =
        value::<T>(|o| unsafe { T::dc_effective_shear_modulus(c(ej), c(nj), c(ei), c(ni), o) });
    let gi = value::<T>(|o| unsafe { T::dc_effective_shear_modulus_rigid(c(ei), c(ni), o) });
    let gj = value::<T>(|o| unsafe { T::dc_effective_shear_modulus_rigid(c(ej), c(nj), o) });
    let tol = 8.0 * eps::<T>();
    for (ij, ji, a, b) in [(e_ij, e_ji, ri, rj), (g_ij, g_ji, gi, gj)] {
        let (ij, ji) = (ij.unwrap().to_f64(), ji.unwrap().to_f64());
        let lo = a.unwrap().to_f64().min(b.unwrap().to_f64());
        prop_assert_eq!(ij, ji);
        prop_assert!(
            ij <= lo * (1.0 + tol) && ij >= 0.5 * lo * (1.0 - tol),
            "{ij} {lo}"
        );
    }
    Ok(())
}
property!(
    effective_moduli_bounds,
    (material(), material()),
    moduli_bounds
);

/// `R*` and `m*`: symmetric, between half and all of the smaller value,
/// and exactly half of two equal ones (to rounding).
fn reduced_bounds<T: CPrecision>(x: &(f64, f64, f64, f64)) -> Result<(), TestCaseError> {
    let (ri, rj, mi, mj) = *x;
    let c = T::c;
    let tol = 4.0 * eps::<T>();
    // SAFETY (every call): `out` is a live local.
    let cases = [
        (
            value::<T>(|o| unsafe { T::dc_effective_radius(c(ri), c(rj), o) }),
            value::<T>(|o| unsafe { T::dc_effective_radius(c(rj), c(ri), o) }),
            value::<T>(|o| unsafe { T::dc_effective_radius(c(ri), c(ri), o) }),
            c(ri).to_f64(),
            c(rj).to_f64(),
        ),
        (
            value::<T>(|o| unsafe { T::dc_effective_mass(c(mi), c(mj), o) }),
            value::<T>(|o| unsafe { T::dc_effective_mass(c(mj), c(mi), o) }),
            value::<T>(|o| unsafe { T::dc_effective_mass(c(mi), c(mi), o) }),
            c(mi).to_f64(),
            c(mj).to_f64(),
        ),
    ];
    for (ij, ji, same, a, b) in cases {
        let (ij, ji, same) = (
            ij.unwrap().to_f64(),
            ji.unwrap().to_f64(),
            same.unwrap().to_f64(),
        );
        let lo = a.min(b);
        prop_assert_eq!(ij, ji);
        prop_assert!(
            ij <= lo * (1.0 + tol) && ij >= 0.5 * lo * (1.0 - tol),
            "{ij} {lo}"
        );
        prop_assert!((same - 0.5 * a).abs() <= tol * a, "{same} {a}");
    }
    Ok(())
}
property!(
    effective_radius_and_mass_bounds,
    (
        in_range(RADIUS),
        in_range(RADIUS),
        log_uniform(1e-15, 1e5),
        log_uniform(1e-15, 1e5)
    ),
    reduced_bounds
);

/// The stiffnesses agree with each other: `k_n = 1.5 K sqrt(delta)` (the
/// derivative of `K delta^1.5`) and `k_t / k_n = 4 G* / E*`.
fn stiffness_relations<T: CPrecision>(x: &(f64, f64, f64, f64)) -> Result<(), TestCaseError> {
    let (e, g_ratio, r, frac) = *x;
    let c = T::c;
    let (e, g, r) = (c(e), c(e * g_ratio), c(r));
    let d = r * c(frac);
    // SAFETY (every call): `out` is a live local.
    let k = value::<T>(|o| unsafe { T::dc_hertz_force_coefficient(e, r, o) }).unwrap();
    let kn = value::<T>(|o| unsafe { T::dc_hertz_normal_stiffness(e, r, d, o) }).unwrap();
    let kt = value::<T>(|o| unsafe { T::dc_mindlin_tangential_stiffness(g, r, d, o) }).unwrap();
    let tol = 16.0 * eps::<T>();
    let (k, kn, kt) = (k.to_f64(), kn.to_f64(), kt.to_f64());
    let (e, g, d) = (e.to_f64(), g.to_f64(), d.to_f64());
    prop_assert!((kn - 1.5 * k * d.sqrt()).abs() <= tol * kn, "{kn} {k}");
    prop_assert!(
        (kt / kn - 4.0 * g / e).abs() <= tol * 4.0 * g / e,
        "{kt} {kn}"
    );
    Ok(())
}
property!(
    hertz_and_mindlin_stiffnesses_agree,
    (
        in_range(YOUNGS_MODULUS),
        0.2..0.6f64,
        in_range(RADIUS),
        log_uniform(1e-9, 0.5)
    ),
    stiffness_relations
);

/// The EPSD law prepared with the `normal_stiffness` of
/// `dc_epsd_normal_stiffness(k_r, mu_r', R*)` has the rolling stiffness
/// `k_r` at `R*`; where the value does not fit the type the status is
/// `DC_STATUS_ERR_OUT_OF_DOMAIN`, never a wrong number.
fn epsd_round_trip<T: CPrecision>(x: &(f64, f64, f64)) -> Result<(), TestCaseError> {
    let (kr, mu, r) = (T::c(x.0), T::c(x.1), T::c(x.2));
    // SAFETY: `out` is a live local.
    match value::<T>(|o| unsafe { T::dc_epsd_normal_stiffness(kr, mu, r, o) }) {
        Ok(kn) => {
            let law = Epsd::new(mu, kn, T::ZERO, T::ZERO).unwrap();
            let back = law.stiffness(r).to_f64();
            let tol = 16.0 * eps::<T>();
            prop_assert!(
                (back - kr.to_f64()).abs() <= tol * kr.to_f64(),
                "{back} {kr:?}"
            );
        }
        Err(s) => prop_assert_eq!(s, Status::ErrOutOfDomain),
    }
    Ok(())
}
property!(
    epsd_normal_stiffness_round_trip,
    (
        log_uniform(1e-12, 1e3),
        log_uniform(1e-3, 1.0),
        in_range(RADIUS)
    ),
    epsd_round_trip
);

/// `dc_history_swap` mirrors a touching pair: evaluating `(j, i)` with the
/// swapped history gives `-force` and the exchanged torques of `(i, j)`
/// with the original one (Hertz + Mindlin + EPSD), and the history it
/// leaves is the swap of the one `(i, j)` leaves; two swaps are the
/// identity (bit for bit).
// The members not set keep their zeros, whatever members the history has.
#[allow(clippy::field_reassign_with_default)]
fn swap_mirrors<T: CPrecision>(x: &(Pair, [f64; 3], [f64; 3])) -> Result<(), TestCaseError> {
    let (p, ht, hr) = x;
    let c = T::c;
    let mut spec = ModelSpec::<T> {
        normal_law: DC_NORMAL_HERTZ,
        tangential_law: DC_TANGENTIAL_MINDLIN,
        rolling_law: DC_ROLLING_EPSD,
        ..Default::default()
    };
    spec.hertz.effective_modulus = c(1e8);
    spec.hertz.damping_form = DC_HERTZ_DAMPING_CRITICAL_FRACTION;
    spec.hertz.damping_parameter = c(0.2);
    spec.mindlin.effective_shear_modulus = c(4e7);
    spec.mindlin.friction = c(0.5);
    spec.mindlin.damping_fraction = c(0.1);
    spec.epsd = EpsdSpec {
        rolling_friction: c(0.2),
        normal_stiffness: c(1e5),
        damping_fraction: c(0.2),
        inertia_factor: c(5.6),
    };
    let (s, m) = prepare::<T>(&spec);
    prop_assert_eq!(s, Status::Ok);
    let (a, b) = p.particles::<T>();
    let scale = p.ri.min(p.rj);
    let mut h = ContactHistory::<T>::default();
    h.tangential = v3::<T>(ht.map(|v| v * 1e-3 * scale));
    h.rolling = v3::<T>(hr.map(|v| v * 1e-6 * scale));
    let h0 = h;
    let dt = c(1e-7 * scale);
    let (mut f_ij, mut f_ji) = (ContactForces::<T>::default(), ContactForces::<T>::default());
    let mut h_ij = h0;
    // SAFETY: every pointer is a live local.
    let s1 = unsafe { T::dc_model_evaluate_pair(&m, &a, &b, dt, &mut h_ij, &mut f_ij) };
    let mut h_ji = h0;
    // SAFETY: as above.
    prop_assert_eq!(unsafe { T::dc_history_swap(&m, &mut h_ji) }, Status::Ok);
    // SAFETY: as above.
    let s2 = unsafe { T::dc_model_evaluate_pair(&m, &b, &a, dt, &mut h_ji, &mut f_ji) };
    prop_assert_eq!(s1, Status::Ok);
    prop_assert_eq!(s2, Status::Ok);
    let fs = f_ij.force.norm().to_f64().max(f64::MIN_POSITIVE);
    let ts = f_ij
        .torque_i
        .norm()
        .to_f64()
        .max(f_ij.torque_j.norm().to_f64())
        .max(fs * scale);
    let tol = 1e3 * eps::<T>();
    let d = |u: demcontact::Vec3<T>, w: demcontact::Vec3<T>| (u - w).norm().to_f64();
    prop_assert!(d(f_ji.force, -f_ij.force) <= tol * fs, "{f_ij:?} {f_ji:?}");
    prop_assert!(
        d(f_ji.torque_i, f_ij.torque_j) <= tol * ts,
        "{f_ij:?} {f_ji:?}"
    );
    prop_assert!(
        d(f_ji.torque_j, f_ij.torque_i) <= tol * ts,
        "{f_ij:?} {f_ji:?}"
    );
    let back = demcontact_ffi::history::swapped(&h_ji, spec.rolling_law);
    // The stored spring force is a small remainder of the total tangential
    // force at high speed (the dashpot dominates): compared on that scale.
    let hs = h_ij
        .tangential
        .norm()
        .to_f64()
        .max(f_ij.tangential_force.norm().to_f64())
        .max(f64::MIN_POSITIVE);
    prop_assert!(
        d(back.tangential, h_ij.tangential) <= tol * hs,
        "{h_ij:?} {back:?} {f_ij:?} {f_ji:?}"
    );
    // Two swaps: the same history.
    let mut twice = h0;
    // SAFETY: as above.
    unsafe {
        T::dc_history_swap(&m, &mut twice);
        T::dc_history_swap(&m, &mut twice);
    }
    prop_assert_eq!(twice, h0);
    Ok(())
}
property!(
    history_swap_mirrors_the_pair,
    (pair(Gap::Touching), direction(), direction()),
    swap_mirrors
);
