//! Edges of the calibration helpers through the C ABI: finite inputs at
//! the ends of the floating-point range get a correct number or a refusal
//! that names the cause (never 0 with OK, never NON_FINITE for finite
//! input), and the Hertz restitution map is exact and monotone for every
//! damping fraction.

use demcontact_ffi::calibration::*;
use demcontact_ffi::laws::{DC_ADHESION_LINEAR, DC_NORMAL_HERTZ};
use demcontact_ffi::model::{
    dc_model_prepare, dc_model_prepare_f32, ModelF32, ModelF64, ModelSpec,
};
use demcontact_ffi::truncated_sphere::{
    dc_ts_pair_force, dc_ts_pair_force_f32, DC_TS_COMBINE_MEAN,
};
use demcontact_ffi::Status;

#[test]
fn hertz_restitution_is_right_for_heavy_damping() {
    let mut e = 0.0;
    // Clamped, zeta = 9: about 2.5e-3 (the integrated map returned 0);
    // 20: about 5.2e-4; non-increasing further up (was 0.034 at 1.78e4,
    // 0.62 at 3.16e4).
    let mut last = 1.0;
    for zeta in [1.0, 9.0, 20.0, 1.78e4, 3.16e4, 1e10, 1e300] {
        assert_eq!(unsafe { dc_hertz_restitution(zeta, 1, &mut e) }, Status::Ok);
        let alpha: f64 = 6f64.sqrt() * zeta;
        if (9.0..1e100).contains(&zeta) {
            let a2 = alpha * alpha;
            // e ~ 5 / (4 alpha^2), next order 2.5 ln(alpha^2) / alpha^2.
            let tol = 2.5 * (1.0 + a2.ln()) / a2 + 1e-13;
            assert!(((e - 1.25 / a2) / (1.25 / a2)).abs() < tol, "{zeta}: {e}");
        }
        assert!(e <= last, "{zeta}: {e} > {last}");
        last = e;
    }
    // Unclamped: 0 (the contact never separates), not 1, above 3e4.
    for zeta in [0.95, 9.0, 3.16e4, 1e300] {
        assert_eq!(unsafe { dc_hertz_restitution(zeta, 0, &mut e) }, Status::Ok);
        assert_eq!(e, 0.0, "{zeta}");
    }
    // f32 damping 3e38 is finite: served (the true value, 2e-78,
    // underflows to 0), not NON_FINITE.
    let mut e32 = 1.0f32;
    assert_eq!(
        unsafe { dc_hertz_restitution_f32(3e38, 1, &mut e32) },
        Status::Ok
    );
    assert_eq!(e32, 0.0);
    assert_eq!(
        unsafe { dc_hertz_restitution_f32(1e10, 1, &mut e32) },
        Status::Ok
    );
    assert!(e32 > 0.0);
}

#[test]
fn thornton_ning_helpers_never_return_zero() {
    let mut e = 0.0;
    let r = f64::from_bits(1);
    assert_eq!(
        unsafe { dc_thornton_ning_restitution_from_speed_ratio(r, &mut e) },
        Status::Ok
    );
    assert!(e > 0.0);
    let mut e32 = 0.0f32;
    assert_eq!(
        unsafe { dc_thornton_ning_restitution_from_speed_ratio_f32(f32::from_bits(1), &mut e32) },
        Status::Ok
    );
    assert!(e32 > 0.0);
    // Parameter sets at the ends of the range: a positive restitution or
    // an error, never 0 with OK.
    let values = [
        f64::from_bits(1),
        1e-300,
        1e-100,
        1e-10,
        1.0,
        1e10,
        1e100,
        1e300,
        f64::MAX,
    ];
    let mut accepted = 0;
    for &a in &values {
        for &b in &values {
            for &c in &values {
                for &d in &values {
                    for &v in &values {
                        let s = unsafe { dc_thornton_ning_restitution(a, b, c, d, v, &mut e) };
                        if s == Status::Ok {
                            accepted += 1;
                            assert!(e > 0.0 && e <= 1.0, "{a} {b} {c} {d} {v}: {e}");
                        }
                        let (a, b, c, d, v) = (a as f32, b as f32, c as f32, d as f32, v as f32);
                        if a > 0.0 && b > 0.0 && c > 0.0 && d > 0.0 && v > 0.0 {
                            let s = unsafe {
                                dc_thornton_ning_restitution_f32(a, b, c, d, v, &mut e32)
                            };
                            if s == Status::Ok {
                                assert!(e32 > 0.0 && e32 <= 1.0, "{a} {b} {c} {d} {v}: {e32}");
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(accepted > 1000, "{accepted}");
}

#[test]
fn ts_pair_force_mean_of_large_estimates_is_finite() {
    let mut out = 0.0;
    assert_eq!(
        unsafe { dc_ts_pair_force(f64::MAX, f64::MAX, DC_TS_COMBINE_MEAN, &mut out) },
        Status::Ok
    );
    assert_eq!(out, f64::MAX);
    assert_eq!(
        unsafe { dc_ts_pair_force(1e308, 1.6e308, DC_TS_COMBINE_MEAN, &mut out) },
        Status::Ok
    );
    assert_eq!(out, 1.3e308);
    let mut o32 = 0.0f32;
    assert_eq!(
        unsafe { dc_ts_pair_force_f32(3e38, 3e38, DC_TS_COMBINE_MEAN, &mut o32) },
        Status::Ok
    );
    assert_eq!(o32, 3e38);
    // Unchanged elsewhere.
    assert_eq!(
        unsafe { dc_ts_pair_force(1.0, 3.0, DC_TS_COMBINE_MEAN, &mut out) },
        Status::Ok
    );
    assert_eq!(out, 2.0);
}

#[test]
fn tiny_or_huge_finite_parameters_are_out_of_domain_not_non_finite() {
    // Adhesion stiffness 4.9e-324: the cut-off overflows.
    let mut spec = ModelSpec::<f64> {
        adhesion_law: DC_ADHESION_LINEAR,
        ..Default::default()
    };
    spec.linear_adhesion.max_force = 1e-3;
    spec.linear_adhesion.stiffness = f64::from_bits(1);
    let mut m = ModelF64 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    let mut field = 0;
    assert_eq!(
        unsafe { dc_model_prepare(&spec, &mut m, &mut field) },
        Status::ErrOutOfDomain
    );
    // f32 Hertz damping fraction 3e38: the damping factor overflows f32.
    let mut spec = ModelSpec::<f32> {
        normal_law: DC_NORMAL_HERTZ,
        ..Default::default()
    };
    spec.hertz.effective_modulus = 1e9;
    spec.hertz.damping_form = 1;
    spec.hertz.damping_parameter = 3e38;
    let mut m = ModelF32 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    assert_eq!(
        unsafe { dc_model_prepare_f32(&spec, &mut m, &mut field) },
        Status::ErrOutOfDomain
    );
    spec.hertz.damping_parameter = 1e10;
    assert_eq!(
        unsafe { dc_model_prepare_f32(&spec, &mut m, &mut field) },
        Status::Ok
    );
}
