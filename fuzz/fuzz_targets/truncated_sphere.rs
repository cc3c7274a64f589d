//! The truncated-sphere model: `dc_ts_prepare`, `dc_ts_derived_values`,
//! `dc_ts_state_reset`, `dc_ts_particle_pass`, `dc_ts_pair_force`,
//! `dc_ts_contact_distances` and their `_f32` twins, on decoded specs,
//! garbage parameters and states (random bytes, zeroed, the prepared header
//! on zeroed storage), NULL pointers and buffer lengths that disagree,
//! duplicate contact ids (refused), radii whose volume the precision cannot
//! hold (refused by prepare), NaN face areas and cell volume with the
//! Voronoi extension off (ignored), over sequences of passes.
#![no_main]

use demcontact::truncated_sphere::Material;
use demcontact_ffi::truncated_sphere::*;
use demcontact_ffi::{CPrecision, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

fn run<T: CPrecision>(inp: &mut Input) {
    let radius = inp.real(1e-6, 1.0);
    // Radii no pass could use: refused.
    {
        let extreme = match inp.u8() % 4 {
            0 => 1e-120,
            1 => 1e200,
            2 => 1e-14,
            _ => 1e13,
        };
        let spec = T::ts_spec(
            &Material {
                radius: T::c(extreme),
                porosity: T::c(0.1),
                hardness: T::c(1e8),
                bulk_modulus: T::c(1e10),
                alpha: T::c(5.0),
                beta: T::c(3.0),
            },
            0,
            0,
        );
        let mut p: T::TsParams = filled(0x3c);
        let s = unsafe { T::dc_ts_prepare(&spec, &mut p) };
        let f64_ok = core::mem::size_of::<T>() == 8 && (extreme == 1e-14 || extreme == 1e13);
        if !f64_ok {
            assert!(s != Status::Ok, "radius {extreme:e} accepted");
        }
    }
    let hardness = inp.real(1e5, 1e10);
    let material = Material {
        radius: T::c(radius),
        porosity: T::c(inp.real(0.0, 0.9)),
        hardness: T::c(hardness),
        bulk_modulus: T::c(hardness * inp.real(4.0, 1e4)),
        alpha: T::c(inp.real(1.0, 64.0)),
        beta: T::c(inp.real(1.01, 3.5)),
    };
    let voronoi = inp.option(2);
    let spec = T::ts_spec(&material, voronoi, inp.option(2));
    let nulls = inp.u32();
    let mut params: T::TsParams = filled(0x3c);
    let before = Snapshot::new(vec![bytes_of(&params)]);
    let s = unsafe {
        T::dc_ts_prepare(
            ptr_or_null(&spec, nulls & 1 != 0),
            mut_or_null(&mut params, nulls & 2 != 0),
        )
    };
    before.check("dc_ts_prepare", s, vec![bytes_of(&params)]);
    let good = s == Status::Ok;
    if !good || inp.one_in(8) {
        // Garbage parameters: any bytes, or the header on zeroes.
        let mut opaque: [u64; DC_TS_PARAMS_WORDS] = words(&params);
        let header = [opaque[0], opaque[1]];
        for w in opaque.iter_mut() {
            *w = if inp.one_in(2) { inp.u64() } else { 0 };
        }
        params = from_words(opaque);
        if good && inp.one_in(2) {
            let mut opaque = [0; DC_TS_PARAMS_WORDS];
            opaque[..2].copy_from_slice(&header);
            params = from_words(opaque);
            let mut d: T::TsDerived = filled(0);
            assert_eq!(
                unsafe { T::dc_ts_derived_values(&params, &mut d) },
                Status::ErrNotPrepared,
                "the header on zeroed storage accepted"
            );
        }
    }
    let trusted_params = good && inp.in_domain;

    let mut derived: T::TsDerived = filled(0xa5);
    let before = Snapshot::new(vec![bytes_of(&derived)]);
    let s = unsafe {
        T::dc_ts_derived_values(
            ptr_or_null(&params, nulls & 4 != 0),
            mut_or_null(&mut derived, nulls & 8 != 0),
        )
    };
    before.check("dc_ts_derived_values", s, vec![bytes_of(&derived)]);

    let mut state: T::TsState = filled(0x77);
    if !inp.one_in(8) {
        let s = unsafe { T::dc_ts_state_reset(mut_or_null(&mut state, nulls & 16 != 0)) };
        assert!(s == Status::Ok || nulls & 16 != 0);
    } else {
        let zero = inp.one_in(2);
        let mut opaque = [0u64; DC_TS_STATE_WORDS];
        for w in opaque.iter_mut() {
            *w = if zero { 0 } else { inp.u64() };
        }
        state = from_words(opaque);
    }

    // A few passes over the same particle.
    let passes = 1 + inp.u8() % 4;
    for _ in 0..passes {
        let n = usize::from(inp.u8()) % (DC_TS_CAPACITY + 3);
        let dist: Vec<T> = (0..n)
            .map(|_| T::c(radius * inp.real(0.005, 1.2)))
            .collect();
        let ids: Vec<u64> = (0..n).map(|_| u64::from(inp.u8() % 40)).collect();
        let nan_faces = inp.one_in(16);
        let faces: Vec<T> = (0..n)
            .map(|_| {
                if nan_faces {
                    T::c(f64::NAN)
                } else {
                    T::c(radius * radius * inp.real(1e-6, 8.0))
                }
            })
            .collect();
        let volume = if nan_faces {
            T::c(f64::NAN)
        } else {
            T::c(radius * radius * radius * inp.real(0.5, 20.0))
        };
        let with_faces = if inp.one_in(2) { n } else { 0 };
        let with_areas = if inp.one_in(2) { n } else { 0 };
        let nl = inp.len(DC_TS_CAPACITY + 2, n);
        let il = inp.len(DC_TS_CAPACITY + 2, n);
        let fl = inp.len(DC_TS_CAPACITY + 2, with_faces);
        let ol = inp.len(DC_TS_CAPACITY + 2, n);
        let al = inp.len(DC_TS_CAPACITY + 2, with_areas);
        // Buffers as long as the lengths claim (lying is the caller's
        // undefined behaviour, not the kernel's).
        let pad = |v: &[T], len: usize| -> Vec<T> {
            (0..len)
                .map(|k| v.get(k).copied().unwrap_or(T::c(1.0)))
                .collect()
        };
        let dist_b = pad(&dist, nl);
        let ids_b: Vec<u64> = (0..il).map(|k| ids.get(k).copied().unwrap_or(99)).collect();
        let faces_b = pad(&faces, fl);
        let mut forces: Vec<T> = vec![filled(0x5a); ol];
        let mut areas: Vec<T> = vec![filled(0x6b); al];
        let mut output: T::TsOutput = filled(0x4d);
        let pn = inp.u8();
        let buf = |b: &[T], null: bool| {
            if null || b.is_empty() && pn & 128 != 0 {
                core::ptr::null()
            } else {
                b.as_ptr()
            }
        };
        let before = Snapshot::new(vec![
            bytes_of(&state),
            slice_bytes(&forces),
            slice_bytes(&areas),
            bytes_of(&output),
        ]);
        let s = unsafe {
            T::dc_ts_particle_pass(
                ptr_or_null(&params, pn & 1 != 0),
                mut_or_null(&mut state, pn & 2 != 0),
                buf(&dist_b, pn & 4 != 0),
                nl,
                if pn & 8 != 0 {
                    core::ptr::null()
                } else {
                    ids_b.as_ptr()
                },
                il,
                buf(&faces_b, pn & 16 != 0),
                fl,
                volume,
                if pn & 32 != 0 {
                    core::ptr::null_mut()
                } else {
                    forces.as_mut_ptr()
                },
                ol,
                if pn & 64 != 0 {
                    core::ptr::null_mut()
                } else {
                    areas.as_mut_ptr()
                },
                al,
                if inp.one_in(4) {
                    core::ptr::null_mut()
                } else {
                    &mut output
                },
            )
        };
        before.check(
            "dc_ts_particle_pass",
            s,
            vec![
                bytes_of(&state),
                slice_bytes(&forces),
                slice_bytes(&areas),
                bytes_of(&output),
            ],
        );
        let lengths_ok = nl == n && il == n && ol == n;
        if lengths_ok && (0..n).any(|a| ids[a + 1..].contains(&ids[a])) {
            assert!(s != Status::Ok, "duplicate ids accepted: {ids:?}");
        }
        if s == Status::Ok && trusted_params && inp.in_domain {
            for f in &forces {
                assert!(f.is_finite() && *f >= T::c(0.0), "force {f:?}");
            }
        }
    }

    // Pair step and contact planes.
    let (fp, fq) = (T::c(inp.real(0.0, 1e6)), T::c(inp.real(0.0, 1e6)));
    let mut f: T = filled(0xa5);
    let before = Snapshot::new(vec![bytes_of(&f)]);
    let s =
        unsafe { T::dc_ts_pair_force(fp, fq, inp.option(3), mut_or_null(&mut f, nulls & 32 != 0)) };
    before.check("dc_ts_pair_force", s, vec![bytes_of(&f)]);
    let (mut rp, mut rq): (T, T) = (filled(0xa5), filled(0x5a));
    let before = Snapshot::new(vec![bytes_of(&rp), bytes_of(&rq)]);
    let d = T::c(radius * inp.real(0.01, 3.0));
    let s = unsafe {
        T::dc_ts_contact_distances(
            d,
            T::c(radius),
            T::c(radius * inp.real(0.01, 100.0)),
            inp.option(3),
            mut_or_null(&mut rp, nulls & 64 != 0),
            mut_or_null(&mut rq, nulls & 128 != 0),
        )
    };
    before.check(
        "dc_ts_contact_distances",
        s,
        vec![bytes_of(&rp), bytes_of(&rq)],
    );
    if s == Status::Ok {
        assert!(rp.is_finite() && rq.is_finite());
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run::<f64>(&mut inp);
    } else {
        run::<f32>(&mut inp);
    }
});
