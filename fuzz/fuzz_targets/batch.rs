//! The batch entry points `dc_model_evaluate_pairs`,
//! `dc_model_evaluate_walls` and their `_f32` twins (structure of arrays):
//! any count (0 to 16, and arrays longer than the count), NULL arrays,
//! bodies and outputs, one shared wall or one per contact or a wrong wall
//! count, a garbage or the other precision's model, and one bad contact (a
//! non-finite or non-positive body field, a non-finite history, a zero or
//! non-finite wall) at an arbitrary index `k`; wall normals of any
//! length (down to 1e-30 and up to 1e30 times unit, f64 also 1e±200).
//! Then counts no C array can hold (`DC_STATUS_ERR_CAPACITY` or an earlier
//! whole-call error, nothing read or written), outputs laid over the
//! histories or over an input array (`DC_STATUS_ERR_INCONSISTENT`,
//! nothing written), and a wrong wall count with `n = 0`.
//!
//! Checked against one single call (`dc_model_evaluate_pair` /
//! `_wall`) per contact, on copies: on success contacts `0..n` hold
//! exactly what the single calls give; on a per-contact error at `k`
//! (`*bad_index` written) contacts `0..k` hold the single calls' results,
//! the single call of contact `k` fails with the same status, and every
//! history and output from `k` on is byte for byte as before; on a
//! whole-call error nothing is written, `*bad_index` included. Elements
//! beyond the count are never touched.
#![no_main]

use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{Particle, Wall};
use demcontact::Vec3;
use demcontact_ffi::batch::*;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

/// The canary of `*bad_index`.
const UNSET: usize = 0xa5a5_a5a5;

fn v3<T: CPrecision>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]))
}

fn run<T: CPrecision>(inp: &mut Input) {
    let spec = model_spec::<T>(inp);
    let mut prepared: T::Model = filled(0);
    let ok =
        unsafe { T::dc_model_prepare(&spec, &mut prepared, core::ptr::null_mut()) } == Status::Ok;
    let model: T::Model = match inp.u8() % 8 {
        0 => {
            let mut m = [0u64; DC_MODEL_WORDS];
            for w in m.iter_mut() {
                *w = inp.u64();
            }
            from_words(m)
        }
        1 => filled(0),
        _ => prepared,
    };
    let trusted = ok && bytes_of(&model) == bytes_of(&prepared);

    // n contacts in arrays of n + extra elements.
    let n = usize::from(inp.u8() % 17);
    let len = n + usize::from(inp.u8() % 3);
    let scale = inp.real(1e-6, 1.0);
    let mut bi: Vec<Particle<T>> = Vec::with_capacity(len);
    let mut bj: Vec<Particle<T>> = Vec::with_capacity(len);
    let mut hist: Vec<ContactHistory<T>> = Vec::with_capacity(len);
    let mut wl: Vec<Wall<T>> = Vec::with_capacity(len.max(1));
    for _ in 0..len.max(1) {
        let r = scale * inp.real(0.5, 2.0);
        let a = Particle::<T> {
            position: v3::<T>(inp.vector(10.0 * scale)),
            velocity: v3::<T>(inp.vector(1e3)),
            angular_velocity: v3::<T>(inp.vector(1e3 / r)),
            radius: T::c(r),
            mass: T::c(inp.real(1e-15, 1e5)),
        };
        let mut b = a;
        b.position = a.position + v3::<T>(inp.vector(2.0 * r));
        b.velocity = v3::<T>(inp.vector(1e3));
        b.radius = T::c(scale * inp.real(0.5, 2.0));
        bi.push(a);
        bj.push(b);
        hist.push(ContactHistory {
            tangential: v3::<T>(inp.vector(1e-3)),
            rolling: v3::<T>(inp.vector(1e-3)),
            normal: [T::c(0.0), T::c(0.0)],
            ..Default::default()
        });
        let length = match inp.u8() % 16 {
            0 => 1e-30,
            1 => 1e30,
            2 => 1e-200,
            3 => 1e200,
            _ => 1.0,
        };
        let normal = inp.vector(1.0);
        wl.push(Wall {
            point: b.position,
            normal: v3::<T>([normal[0] * length, normal[1] * length, normal[2] * length]),
            velocity: v3::<T>(inp.vector(1e3)),
        });
    }
    // One bad contact at an arbitrary index (possibly beyond n).
    if inp.one_in(2) {
        let k = usize::from(inp.u8()) % len.max(1);
        let bad = T::c(inp.hostile());
        match inp.u8() % 9 {
            0 => bi[k].position.x = bad,
            1 => bj[k].velocity.y = bad,
            2 => bi[k].angular_velocity.z = bad,
            3 => bj[k].radius = if inp.one_in(2) { bad } else { T::c(0.0) },
            4 => bi[k].mass = if inp.one_in(2) { bad } else { T::c(-1.0) },
            5 => hist[k].tangential.x = bad,
            6 => hist[k].normal[1] = bad,
            7 => wl[k].normal = Vec3::ZERO,
            _ => wl[k].point.z = bad,
        }
    }
    let dt = T::c(inp.real(0.0, 1e-3));
    let in_domain = inp.in_domain;

    // The structure of arrays, each array NULL or not.
    let nulls = inp.u32();
    let soa = |p: &Vec<Particle<T>>, shift: u32| {
        let pos: Vec<Vec3<T>> = p.iter().map(|b| b.position).collect();
        let vel: Vec<Vec3<T>> = p.iter().map(|b| b.velocity).collect();
        let ang: Vec<Vec3<T>> = p.iter().map(|b| b.angular_velocity).collect();
        let rad: Vec<T> = p.iter().map(|b| b.radius).collect();
        let mas: Vec<T> = p.iter().map(|b| b.mass).collect();
        (pos, vel, ang, rad, mas, shift)
    };
    let si = soa(&bi, 0);
    let sj = soa(&bj, 5);
    // One array NULL one time in sixteen (bit per array), so that most
    // calls get past the whole-call checks.
    let null = |bit: u32| nulls & (1 << bit) != 0 && nulls & (0xf << 28) == 0;
    let bodies = |s: &(
        Vec<Vec3<T>>,
        Vec<Vec3<T>>,
        Vec<Vec3<T>>,
        Vec<T>,
        Vec<T>,
        u32,
    )| {
        Bodies::<T> {
            position: ptr_or_null(&s.0[0], null(s.5)),
            velocity: ptr_or_null(&s.1[0], null(s.5 + 1)),
            angular_velocity: ptr_or_null(&s.2[0], null(s.5 + 2)),
            radius: ptr_or_null(&s.3[0], null(s.5 + 3)),
            mass: ptr_or_null(&s.4[0], null(s.5 + 4)),
        }
    };
    let (bodies_i, bodies_j) = (bodies(&si), bodies(&sj));
    let walls_case = inp.u8() % 4;
    let n_walls = match walls_case {
        0 => 1,
        1 => usize::from(inp.u8()) % (len.max(1) + 1),
        _ => n,
    };
    // The wall pointer reads at most max(n, n_walls) <= len.max(1) walls.
    let n_walls = n_walls.min(len.max(1));
    // The host's normal forces and stiffnesses (given-normal batches).
    let forces: Vec<T> = (0..len.max(1))
        .map(|_| T::c(inp.real(1e-12, 1e3) * if inp.one_in(4) { -1.0 } else { 1.0 }))
        .collect();
    let stiffnesses: Vec<T> = (0..len.max(1)).map(|_| T::c(inp.real(1e2, 1e12))).collect();
    let null_stiffness = inp.one_in(4);
    let in_domain = in_domain && inp.in_domain;

    // 0: pairs, 1: walls, 2: pairs with the host's normal force, 3: walls
    // with it.
    for which in 0..4 {
        let mut h = hist.clone();
        let mut out: Vec<ContactForces<T>> = vec![filled(0x5a); len.max(1)];
        let mut bad_index: usize = UNSET;
        let before_h: Vec<Vec<u8>> = h.iter().map(bytes_of).collect();
        let before_o: Vec<Vec<u8>> = out.iter().map(bytes_of).collect();
        let null_i = null(10);
        let null_j = null(11);
        let null_h = null(12);
        let null_o = null(13);
        let null_bad = inp.one_in(4);
        let null_walls = null(14);
        let mp = ptr_or_null(&model, null(15));
        let hp = if null_h {
            core::ptr::null_mut()
        } else {
            h.as_mut_ptr()
        };
        let op = if null_o {
            core::ptr::null_mut()
        } else {
            out.as_mut_ptr()
        };
        let bp = mut_or_null(&mut bad_index, null_bad);
        let fp = ptr_or_null(&forces[0], null(16));
        let kp = ptr_or_null(&stiffnesses[0], null_stiffness);
        let s = unsafe {
            match which {
                0 => T::dc_model_evaluate_pairs(
                    mp,
                    ptr_or_null(&bodies_i, null_i),
                    ptr_or_null(&bodies_j, null_j),
                    n,
                    dt,
                    hp,
                    op,
                    bp,
                ),
                1 => T::dc_model_evaluate_walls(
                    mp,
                    ptr_or_null(&bodies_i, null_i),
                    ptr_or_null(&wl[0], null_walls),
                    n_walls,
                    n,
                    dt,
                    hp,
                    op,
                    bp,
                ),
                2 => T::dc_model_evaluate_pairs_given_normal(
                    mp,
                    ptr_or_null(&bodies_i, null_i),
                    ptr_or_null(&bodies_j, null_j),
                    n,
                    fp,
                    kp,
                    dt,
                    hp,
                    op,
                    bp,
                ),
                _ => T::dc_model_evaluate_walls_given_normal(
                    mp,
                    ptr_or_null(&bodies_i, null_i),
                    ptr_or_null(&wl[0], null_walls),
                    n_walls,
                    n,
                    fp,
                    kp,
                    dt,
                    hp,
                    op,
                    bp,
                ),
            }
        };
        let what = [
            "dc_model_evaluate_pairs",
            "dc_model_evaluate_walls",
            "dc_model_evaluate_pairs_given_normal",
            "dc_model_evaluate_walls_given_normal",
        ][which];
        let walls_call = which % 2 == 1;
        assert!((s as u32) <= 8, "{what}: undocumented status {}", s as u32);
        if walls_call && n_walls != 1 && n_walls != n {
            assert!(
                s != Status::Ok,
                "{what}: {n_walls} walls for {n} contacts accepted"
            );
        }
        let untouched = |from: usize| {
            for k in from..len.max(1) {
                assert!(
                    bytes_of(&h[k]) == before_h[k] && bytes_of(&out[k]) == before_o[k],
                    "{what}: contact {k} written (status {s:?}, from {from}, n {n})"
                );
            }
        };
        // Elements beyond the count are never touched.
        untouched(n);
        let whole_call_null = n > 0
            && (null_h
                || null_o
                || null_i
                || (!walls_call && null_j)
                || (walls_call && null_walls)
                || (which >= 2 && null(16))
                || arrays_null_for(which % 2, &null));
        if whole_call_null {
            assert!(s != Status::Ok, "{what}: NULL array accepted with n = {n}");
        }
        let pointers_ok = !whole_call_null && !null(15);
        if s != Status::Ok && bad_index == UNSET && !null_bad {
            // A whole-call error: nothing written.
            untouched(0);
            continue;
        }
        if !pointers_ok {
            // Only a whole-call error (or n == 0) is possible here.
            assert!(n == 0 || s != Status::Ok, "{what}: {s:?}");
            untouched(0);
            continue;
        }
        // The single calls, on copies, up to the first failure.
        let mut written = 0;
        let mut first_bad = None;
        for k in 0..n {
            let mut hk = hist[k];
            let mut ok_out: ContactForces<T> = filled(0x5a);
            let w = if n_walls == 1 { &wl[0] } else { &wl[k] };
            let kk = if null_stiffness {
                T::c(0.0)
            } else {
                stiffnesses[k]
            };
            let sk = unsafe {
                match which {
                    0 => {
                        T::dc_model_evaluate_pair(&model, &bi[k], &bj[k], dt, &mut hk, &mut ok_out)
                    }
                    1 => T::dc_model_evaluate_wall(&model, &bi[k], w, dt, &mut hk, &mut ok_out),
                    2 => T::dc_model_evaluate_pair_given_normal(
                        &model,
                        &bi[k],
                        &bj[k],
                        forces[k],
                        kk,
                        dt,
                        &mut hk,
                        &mut ok_out,
                    ),
                    _ => T::dc_model_evaluate_wall_given_normal(
                        &model,
                        &bi[k],
                        w,
                        forces[k],
                        kk,
                        dt,
                        &mut hk,
                        &mut ok_out,
                    ),
                }
            };
            if sk != Status::Ok {
                first_bad = Some((k, sk));
                break;
            }
            if same(&h[k], &hk) && same(&out[k], &ok_out) {
                written += 1;
            } else if s == Status::Ok || bad_index != UNSET {
                panic!(
                    "{what}: contact {k} differs from the single call ({s:?}): {:?} {:?} vs {:?} {:?}; n_walls {n_walls}, body {:?}, wall {:?}",
                    h[k], out[k], hk, ok_out, bi[k], w
                );
            } else {
                break;
            }
            // In the documented domain (no hostile draw, a prepared
            // model) every output and the history are finite.
            if trusted && in_domain {
                let f = &ok_out;
                assert!(
                    finite!(
                        f.force,
                        f.torque_i,
                        f.torque_j,
                        f.tangential_force,
                        f.normal_force,
                        hk.tangential,
                        hk.rolling,
                        hk.normal[0],
                        hk.normal[1]
                    ),
                    "{what}: non-finite output on in-domain input: {f:?} {hk:?}"
                );
            }
        }
        match s {
            Status::Ok => {
                assert!(
                    bad_index == UNSET || null_bad,
                    "{what}: bad_index written on success"
                );
                assert!(
                    first_bad.is_none(),
                    "{what}: accepted although contact {first_bad:?} fails alone"
                );
                assert_eq!(written, n, "{what}: {written} of {n} as the single calls");
            }
            _ if bad_index != UNSET && !null_bad => {
                let k = bad_index;
                assert!(k < n, "{what}: bad_index {k} of {n}");
                assert_eq!(
                    first_bad.map(|b| b.0),
                    Some(k),
                    "{what}: reported {k}, single calls fail first at {first_bad:?}"
                );
                assert_eq!(first_bad.map(|b| b.1), Some(s), "{what}: status");
                assert!(written == k, "{what}: {written} written before {k}");
                untouched(k);
            }
            _ => {
                // bad_index NULL: either a whole-call error (nothing
                // written) or the first failing contact's prefix.
                assert!(
                    written == 0 || first_bad.map(|b| b.0) == Some(written),
                    "{what}: {written} written, first failure {first_bad:?}"
                );
                untouched(written);
            }
        }
    }

    // Counts no C array can hold, and outputs over other arrays: a
    // whole-call error, nothing written.
    let huge = match inp.u8() % 3 {
        0 => usize::MAX,
        1 => isize::MAX as usize / core::mem::size_of::<ContactForces<T>>() + 1,
        _ => isize::MAX as usize / core::mem::size_of::<Vec3<T>>() + 1,
    };
    let overlap = inp.u8() % 3;
    for which in 0..2 {
        let mut h = hist.clone();
        let mut out: Vec<ContactForces<T>> = vec![filled(0x5a); len.max(1)];
        let before_h: Vec<Vec<u8>> = h.iter().map(bytes_of).collect();
        let before_o: Vec<Vec<u8>> = out.iter().map(bytes_of).collect();
        let mut bad_index: usize = UNSET;
        // Overlapping outputs need n > 0; else the huge count.
        let (count, hp, op) = match overlap {
            0 if n > 0 => (n, h.as_mut_ptr(), h.as_mut_ptr().cast::<ContactForces<T>>()),
            1 if n > 0 => (
                n,
                h.as_mut_ptr(),
                si.0.as_ptr().cast_mut().cast::<ContactForces<T>>(),
            ),
            _ => (huge, h.as_mut_ptr(), out.as_mut_ptr()),
        };
        let pos_before = bytes_of(&si.0[0]);
        let s = unsafe {
            if which == 0 {
                T::dc_model_evaluate_pairs(
                    &model,
                    &bodies_i,
                    &bodies_j,
                    count,
                    dt,
                    hp,
                    op,
                    &mut bad_index,
                )
            } else {
                T::dc_model_evaluate_walls(
                    &model,
                    &bodies_i,
                    wl.as_ptr(),
                    1,
                    count,
                    dt,
                    hp,
                    op,
                    &mut bad_index,
                )
            }
        };
        let what = if which == 0 {
            "dc_model_evaluate_pairs"
        } else {
            "dc_model_evaluate_walls"
        };
        assert!(
            s != Status::Ok,
            "{what}: count {count} / overlapping outputs accepted"
        );
        assert_eq!(bad_index, UNSET, "{what}: {s:?} with bad_index {bad_index}");
        if count == huge && trusted && dt.is_finite() && dt >= T::c(0.0) {
            assert_eq!(s, Status::ErrCapacity, "{what}: count {count}");
        }
        for k in 0..len.max(1) {
            assert!(
                bytes_of(&h[k]) == before_h[k] && bytes_of(&out[k]) == before_o[k],
                "{what}: contact {k} written ({s:?})"
            );
        }
        assert!(bytes_of(&si.0[0]) == pos_before, "{what}: an input written");
    }
}

/// Whether any body array of the bodies used by entry point `which` is
/// NULL (`null(bit)`: bits 0-4 the arrays of `i`, 5-9 those of `j`).
fn arrays_null_for(which: usize, null: &dyn Fn(u32) -> bool) -> bool {
    (0..5).any(null) || (which == 0 && (5..10).any(null))
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run::<f64>(&mut inp);
    } else {
        run::<f32>(&mut inp);
    }
});
