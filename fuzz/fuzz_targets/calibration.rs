//! Every calibration entry point (damping maps, time steps, Hertz and
//! Thornton-Ning impact helpers, the Hertz restitution maps, Voigt
//! relations, compression transforms and fits; `_f32` twins),
//! `dc_status_description`, `dc_version` and `dc_version_string`, on any
//! numbers, option values,
//! NULL pointers and array lengths: a documented status, outputs untouched
//! on error, and finite results on success (for any input; non-negative
//! where the quantity is).
#![no_main]

use demcontact::calibration::compression::{HeckelFit, KawakitaFit};
use demcontact::calibration::voigt::{
    ContactStiffness, DimensionlessGroups, ElasticModuli, Packing,
};
use demcontact_ffi::calibration::*;
use demcontact_ffi::truncated_sphere::{dc_ts_pair_force, dc_ts_pair_force_f32};
use demcontact_ffi::{dc_status_description, dc_version, dc_version_string, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

macro_rules! call {
    ($t:ty, $inp:expr, $f:ident($($arg:expr),*)) => {{
        let null = $inp.one_in(16);
        let mut out: $t = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe { $f($($arg as $t,)* mut_or_null(&mut out, null)) };
        before.check(stringify!($f), s, vec![bytes_of(&out)]);
        if s == Status::Ok {
            assert!(out.is_finite() && out >= 0.0, "{}: {out}", stringify!($f));
        }
    }};
}

/// A call with a scalar output of any sign: finite on success.
macro_rules! call_signed {
    ($t:ty, $inp:expr, $f:ident($($arg:expr),*)) => {{
        let null = $inp.one_in(16);
        let mut out: $t = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe { $f($($arg as $t,)* mut_or_null(&mut out, null)) };
        before.check(stringify!($f), s, vec![bytes_of(&out)]);
        if s == Status::Ok {
            assert!(out.is_finite(), "{}: {out}", stringify!($f));
        }
    }};
}

/// A call with a struct output: every listed field finite on success.
macro_rules! call_struct {
    ($ty:ty, $inp:expr, [$($field:ident),*], $f:ident($($arg:expr),*)) => {{
        let null = $inp.one_in(16);
        let mut out: $ty = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe { $f($($arg,)* mut_or_null(&mut out, null)) };
        before.check(stringify!($f), s, vec![bytes_of(&out)]);
        if s == Status::Ok {
            $(assert!(out.$field.is_finite(), "{}: {}", stringify!($f), stringify!($field));)*
        }
    }};
}

/// The Hertz, Thornton-Ning, Voigt and compression helpers of one
/// precision; the names of the entry points are passed in.
macro_rules! run_more {
    ($t:ty, $inp:expr, $lin:ident, $hmax:ident, $hdur:ident, $himp:ident, $hloc:ident,
     $tnv:ident, $tnr:ident, $tnrs:ident, $tnsr:ident, $tnyp:ident, $tnmax:ident, $tnimp:ident,
     $htr:ident, $hden:ident, $deg:ident, $kaw:ident, $hfd:ident, $hfh:ident, $kfh:ident,
     $kfd:ident, $pack:ident, $vmod:ident, $vyp:ident, $vbs:ident, $vgr:ident, $vpred:ident) => {{
        let inp = &mut $inp;
        let e = inp.real(1e5, 1e12);
        let py = e * inp.real(1e-5, 1e-1);
        let r = inp.real(1e-6, 1.0);
        let m = inp.real(1e-15, 1e5);
        let v = inp.real(1e-3, 1e3);
        let zeta = inp.real(0.0, 0.99);
        let k = inp.real(1e2, 1e12);
        let frac = inp.real(1e-3, 1.0);
        let d = inp.real(1e-9, 0.1) * r;
        let rest = inp.real(1e-3, 1.0);
        let ratio = inp.real(1e-3, 10.0);
        call!($t, inp, $lin(m, k, zeta));
        call!($t, inp, $hmax(e, r, m, v));
        call!($t, inp, $hdur(e, r, m, v));
        call!($t, inp, $himp(e, r, m, v, frac));
        call!($t, inp, $hloc(e, r, m, d, zeta));
        call!($t, inp, $tnv(e, py, r, m));
        call!($t, inp, $tnr(e, py, r, m, v));
        call!($t, inp, $tnrs(ratio));
        call!($t, inp, $tnsr(rest));
        call!($t, inp, $tnyp(rest, e, r, m, v));
        call!($t, inp, $tnmax(e, py, r, m, v));
        call!($t, inp, $tnimp(e, py, r, m, v));
        // Compression.
        let dens = inp.real(1e-3, 1.0);
        let (kk, aa, p) = (
            inp.real(1e-12, 1e-6),
            inp.real(0.0, 2.0),
            inp.real(0.0, 1e9),
        );
        call!($t, inp, $htr(dens));
        call_signed!($t, inp, $hden(kk, aa, p));
        let (h0, h) = (inp.real(1e-3, 1.0), inp.real(1e-4, 1.0));
        call_signed!($t, inp, $deg(h0, h));
        call!($t, inp, $kaw(inp.real(0.01, 1.0), inp.real(1e-9, 1e-5), p));
        let n = usize::from(inp.u8() % 16);
        let xs: Vec<$t> = (0..n).map(|_| inp.real(1e3, 1e9) as $t).collect();
        let ys: Vec<$t> = (0..n).map(|_| inp.real(1e-3, 1.0) as $t).collect();
        let (nx, ny) = (inp.len(18, n), inp.len(18, n));
        let xb: Vec<$t> = (0..nx).map(|k| xs.get(k).copied().unwrap_or(1.0)).collect();
        let yb: Vec<$t> = (0..ny).map(|k| ys.get(k).copied().unwrap_or(0.5)).collect();
        let nulls = inp.u8();
        let xp = if nulls & 1 != 0 {
            core::ptr::null()
        } else {
            xb.as_ptr()
        };
        let yp = if nulls & 2 != 0 {
            core::ptr::null()
        } else {
            yb.as_ptr()
        };
        let (lo, hi) = (inp.real(0.0, 1e6) as $t, inp.real(1e6, 1e10) as $t);
        let h_ref = inp.real(1e-3, 1.0) as $t;
        call_struct!(
            HeckelFit<$t>,
            inp,
            [
                slope,
                intercept,
                slope_se,
                intercept_se,
                yield_pressure,
                yield_pressure_se,
                r_squared
            ],
            $hfd(xp, nx, yp, ny, lo, hi)
        );
        call_struct!(
            HeckelFit<$t>,
            inp,
            [
                slope,
                intercept,
                slope_se,
                intercept_se,
                yield_pressure,
                yield_pressure_se,
                r_squared
            ],
            $hfh(xp, nx, yp, ny, h_ref, lo, hi)
        );
        call_struct!(
            KawakitaFit<$t>,
            inp,
            [a, b, a_se, b_se, slope, intercept, slope_se, intercept_se],
            $kfh(xp, nx, yp, ny, h_ref, lo, hi)
        );
        call_struct!(
            KawakitaFit<$t>,
            inp,
            [a, b, a_se, b_se, slope, intercept, slope_se, intercept_se],
            $kfd(xp, nx, yp, ny, h_ref, lo, hi)
        );
        // Voigt.
        let contacts = usize::from(inp.u8()) * 7;
        let particles = usize::from(inp.u8()) + 1;
        let vol = (inp.real(1.0, 1e3) * r * r * r) as $t;
        call_struct!(
            Packing<$t>,
            inp,
            [coordination_number, porosity, radius],
            $pack(contacts, particles, vol, r as $t)
        );
        let packing = Packing::<$t> {
            coordination_number: inp.real(1.0, 14.0) as $t,
            porosity: inp.real(0.0, 0.9) as $t,
            radius: r as $t,
        };
        let pp = if nulls & 4 != 0 {
            core::ptr::null()
        } else {
            &packing as *const Packing<$t>
        };
        call_struct!(
            ElasticModuli<$t>,
            inp,
            [youngs_modulus, poisson_ratio, bulk_modulus, shear_modulus],
            $vmod(pp, k as $t, (k * inp.real(0.0, 1.0)) as $t)
        );
        call_struct!(
            ContactStiffness<$t>,
            inp,
            [normal, tangential],
            $vyp(pp, e as $t, inp.real(-1.0, 0.25) as $t)
        );
        call_struct!(
            ContactStiffness<$t>,
            inp,
            [normal, tangential],
            $vbs(pp, e as $t, (e * inp.real(0.1, 1.0)) as $t)
        );
        let moduli = ElasticModuli::<$t> {
            youngs_modulus: e as $t,
            poisson_ratio: inp.real(-1.0, 0.5) as $t,
            bulk_modulus: inp.real(1e5, 1e12) as $t,
            shear_modulus: inp.real(1e5, 1e12) as $t,
        };
        let mp = if nulls & 8 != 0 {
            core::ptr::null()
        } else {
            &moduli as *const ElasticModuli<$t>
        };
        call_struct!(
            DimensionlessGroups<$t>,
            inp,
            [youngs, poisson, bulk, shear],
            $vgr(pp, k as $t, mp)
        );
        call_struct!(
            DimensionlessGroups<$t>,
            inp,
            [youngs, poisson, bulk, shear],
            $vpred(ratio as $t)
        );
    }};
}

macro_rules! run {
    ($t:ty, $inp:expr, $resto:ident, $damp:ident, $dur:ident, $cs:ident, $ts:ident, $ray:ident) => {{
        let zeta = $inp.real(0.0, 1.0);
        let e = $inp.real(1e-12, 1.0);
        let k = $inp.real(1e2, 1e12);
        let m = $inp.real(1e-15, 1e5);
        let r = $inp.real(1e-6, 1.0);
        let rho = $inp.real(1e2, 2e4);
        let young = $inp.real(1e5, 1e12);
        let nu = $inp.real(-1.0, 0.5);
        call!($t, $inp, $resto(zeta));
        call!($t, $inp, $damp(e));
        call!($t, $inp, $dur(k, m, zeta));
        call!($t, $inp, $cs(m, k));
        call!($t, $inp, $ts(m, k));
        call!($t, $inp, $ray(r, rho, young, nu));
    }};
}

/// The Hertz restitution maps (a clamp flag, any `u32`) of one precision,
/// on damping fractions up to 1e300 and restitutions down to 1e-12:
/// restitution in [0, 1] and non-increasing in the damping fraction
/// (two fractions, up to rounding of `ln e`); unclamped 0 from
/// zeta = sqrt(5/6) on. Inverse: `NO_SOLUTION` exactly below the
/// documented lower end (3e-3 unclamped, 1e-3 clamped), otherwise a
/// fraction the forward map takes back to e (1e-5 relative). Tsuji's fit:
/// `NO_SOLUTION` below 0.1. All finite, outputs untouched on error.
macro_rules! run_hertz_restitution {
    ($t:ty, $inp:expr, $rest:ident, $zeta:ident, $alpha:ident) => {{
        let inp = &mut $inp;
        let clamp = inp.option(2);
        let zetas = [inp.real(1e-6, 1e300) as $t, inp.real(1e-6, 100.0) as $t];
        let e = inp.real(1e-12, 1.0) as $t;
        let mut results = [None; 4];
        for k in 0..4 {
            let null = inp.one_in(16);
            let mut out: $t = filled(0xa5);
            let before = Snapshot::new(vec![bytes_of(&out)]);
            let p = mut_or_null(&mut out, null);
            let s = unsafe {
                match k {
                    0 | 1 => $rest(zetas[k], clamp, p),
                    2 => $zeta(e, clamp, p),
                    _ => $alpha(e, p),
                }
            };
            before.check(stringify!($rest), s, vec![bytes_of(&out)]);
            if s == Status::Ok {
                assert!(out.is_finite() && out >= 0.0, "{k}: {out}");
                if k < 2 {
                    assert!(out <= 1.0, "restitution {out}");
                }
                if !null {
                    results[k] = Some(out);
                }
            }
            let ok_or_null = s == Status::Ok || s == Status::ErrNullPointer;
            let finite_e = e.is_finite() && e > 0.0 && e <= 1.0;
            if k == 2 && finite_e && clamp < 2 {
                let e_min = if clamp == 1 { 1e-3 } else { 3e-3 };
                if f64::from(e) < e_min {
                    assert!(
                        s == Status::ErrNoSolution || s == Status::ErrNullPointer,
                        "{e}: {s:?}"
                    );
                } else {
                    assert!(ok_or_null, "{e}: {s:?}");
                }
            }
            if k == 3 && finite_e && f64::from(e) < 0.1 {
                assert!(
                    s == Status::ErrNoSolution || s == Status::ErrNullPointer,
                    "{e}: {s:?}"
                );
            }
        }
        let (z0, z1) = (f64::from(zetas[0]), f64::from(zetas[1]));
        if let (Some(e0), Some(e1)) = (results[0], results[1]) {
            let (e0, e1) = (f64::from(e0), f64::from(e1));
            // Larger zeta, no more rebound (rounding of ln e aside).
            let (lo, hi) = if z0 <= z1 { (e0, e1) } else { (e1, e0) };
            let slack = 1.0 + 64.0 * f64::from(<$t>::EPSILON) * (1.0 + hi.max(1e-300).ln().abs());
            assert!(hi <= lo * slack, "{z0} -> {e0}, {z1} -> {e1}");
            if clamp == 0 {
                for (z, e) in [(z0, e0), (z1, e1)] {
                    if z >= (5.0f64 / 6.0).sqrt() * (1.0 + 1e-6) {
                        assert_eq!(e, 0.0, "{z}");
                    }
                }
            }
        }
        if let Some(zeta) = results[2] {
            let mut back: $t = 0.0;
            let s = unsafe { $rest(zeta, clamp, &mut back) };
            assert_eq!(s, Status::Ok);
            let (e, back) = (f64::from(e), f64::from(back));
            assert!(((back - e) / e).abs() < 1e-5, "{e}: {zeta} -> {back}");
        }
    }};
}

/// `dc_ts_pair_force` (MEAN, MIN, MAX; any rule) on any two estimates,
/// large finite ones included: finite on success, between the two.
macro_rules! run_pair_force {
    ($t:ty, $inp:expr, $f:ident) => {{
        let inp = &mut $inp;
        let a = if inp.one_in(4) {
            <$t>::MAX
        } else {
            inp.real(0.0, 1e300) as $t
        };
        let b = inp.real(0.0, f64::from(<$t>::MAX)) as $t;
        let rule = inp.option(3);
        let null = inp.one_in(16);
        let mut out: $t = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe { $f(a, b, rule, mut_or_null(&mut out, null)) };
        before.check(stringify!($f), s, vec![bytes_of(&out)]);
        if s == Status::Ok {
            assert!(out.is_finite(), "{a} {b}: {out}");
            assert!(out >= a.min(b) && out <= a.max(b), "{a} {b}: {out}");
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    let p = dc_status_description(inp.u32());
    assert!(!p.is_null());
    // The version: a static string "major.minor.patch" matching the number.
    let v = dc_version_string();
    assert!(!v.is_null());
    let text = unsafe { core::ffi::CStr::from_ptr(v) }.to_str().unwrap();
    let parts: Vec<u32> = text.split('.').map(|x| x.parse().unwrap()).collect();
    assert_eq!(parts.len(), 3, "{text}");
    assert_eq!(
        dc_version(),
        parts[0] * 10000 + parts[1] * 100 + parts[2],
        "{text}"
    );
    run!(
        f64,
        inp,
        dc_restitution_from_damping_fraction,
        dc_damping_fraction_from_restitution,
        dc_linear_contact_duration,
        dc_timestep_cundall_strack,
        dc_timestep_tsuji,
        dc_timestep_rayleigh
    );
    run!(
        f32,
        inp,
        dc_restitution_from_damping_fraction_f32,
        dc_damping_fraction_from_restitution_f32,
        dc_linear_contact_duration_f32,
        dc_timestep_cundall_strack_f32,
        dc_timestep_tsuji_f32,
        dc_timestep_rayleigh_f32
    );
    run_more!(
        f64,
        inp,
        dc_timestep_linear_critical,
        dc_hertz_max_overlap,
        dc_hertz_contact_duration,
        dc_timestep_hertz_impact,
        dc_timestep_hertz_local,
        dc_thornton_ning_yield_velocity,
        dc_thornton_ning_restitution,
        dc_thornton_ning_restitution_from_speed_ratio,
        dc_thornton_ning_speed_ratio_from_restitution,
        dc_thornton_ning_yield_pressure_from_restitution,
        dc_thornton_ning_max_overlap,
        dc_timestep_thornton_ning_impact,
        dc_heckel_transform,
        dc_heckel_density,
        dc_degree_of_compression,
        dc_kawakita_compression,
        dc_heckel_fit_density,
        dc_heckel_fit_height,
        dc_kawakita_fit_height,
        dc_kawakita_fit_density,
        dc_packing_from_counts,
        dc_voigt_moduli,
        dc_voigt_stiffness_from_youngs_poisson,
        dc_voigt_stiffness_from_bulk_shear,
        dc_voigt_dimensionless_groups,
        dc_voigt_predicted_groups
    );
    run_more!(
        f32,
        inp,
        dc_timestep_linear_critical_f32,
        dc_hertz_max_overlap_f32,
        dc_hertz_contact_duration_f32,
        dc_timestep_hertz_impact_f32,
        dc_timestep_hertz_local_f32,
        dc_thornton_ning_yield_velocity_f32,
        dc_thornton_ning_restitution_f32,
        dc_thornton_ning_restitution_from_speed_ratio_f32,
        dc_thornton_ning_speed_ratio_from_restitution_f32,
        dc_thornton_ning_yield_pressure_from_restitution_f32,
        dc_thornton_ning_max_overlap_f32,
        dc_timestep_thornton_ning_impact_f32,
        dc_heckel_transform_f32,
        dc_heckel_density_f32,
        dc_degree_of_compression_f32,
        dc_kawakita_compression_f32,
        dc_heckel_fit_density_f32,
        dc_heckel_fit_height_f32,
        dc_kawakita_fit_height_f32,
        dc_kawakita_fit_density_f32,
        dc_packing_from_counts_f32,
        dc_voigt_moduli_f32,
        dc_voigt_stiffness_from_youngs_poisson_f32,
        dc_voigt_stiffness_from_bulk_shear_f32,
        dc_voigt_dimensionless_groups_f32,
        dc_voigt_predicted_groups_f32
    );
    // Closed forms (microseconds): on every input.
    run_hertz_restitution!(
        f64,
        inp,
        dc_hertz_restitution,
        dc_hertz_damping_fraction_from_restitution,
        dc_hertz_tsuji_alpha_from_restitution
    );
    run_hertz_restitution!(
        f32,
        inp,
        dc_hertz_restitution_f32,
        dc_hertz_damping_fraction_from_restitution_f32,
        dc_hertz_tsuji_alpha_from_restitution_f32
    );
    run_pair_force!(f64, inp, dc_ts_pair_force);
    run_pair_force!(f32, inp, dc_ts_pair_force_f32);
    // Thornton-Ning restitution on parameters from anywhere in the range:
    // never 0 with OK.
    let tn: Vec<f64> = (0..5).map(|_| inp.real(1e-300, 1e300)).collect();
    let mut e = 0.0f64;
    if unsafe { dc_thornton_ning_restitution(tn[0], tn[1], tn[2], tn[3], tn[4], &mut e) }
        == Status::Ok
    {
        assert!(e > 0.0 && e <= 1.0, "{tn:?}: {e}");
    }
    if unsafe { dc_thornton_ning_restitution_from_speed_ratio(tn[0], &mut e) } == Status::Ok {
        assert!(e > 0.0 && e <= 1.0, "{}: {e}", tn[0]);
    }
    let t32: Vec<f32> = tn.iter().map(|&x| x as f32).collect();
    let mut e32 = 0.0f32;
    if unsafe { dc_thornton_ning_restitution_f32(t32[0], t32[1], t32[2], t32[3], t32[4], &mut e32) }
        == Status::Ok
    {
        assert!(e32 > 0.0 && e32 <= 1.0, "{t32:?}: {e32}");
    }
});
