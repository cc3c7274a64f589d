//! The damping maps and time-step helpers (`dc_restitution_*`,
//! `dc_damping_fraction_*`, `dc_linear_contact_duration`,
//! `dc_timestep_*`, `_f32` twins), and `dc_status_description`, on any
//! numbers and NULL outputs: a documented status, `*out` untouched on
//! error, and a finite, non-negative result on success (for any input).
#![no_main]

use demcontact::capi::calibration::*;
use demcontact::capi::{dc_status_description, Status};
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

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    let p = dc_status_description(inp.u32());
    assert!(!p.is_null());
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
});
