//! The indexed batch `dc_model_evaluate_indexed`,
//! `dc_model_evaluate_indexed_walls` and their `_f32` twins: particle
//! arrays of 0 to 12 particles, 0 to 16 contacts with indices mostly in
//! range (sometimes out of range, sometimes a particle against itself),
//! image shifts or none, one shared wall or one per contact or a wrong wall
//! count, each output (per-contact results, force rows, torque rows,
//! `bad_index`) NULL or not, NULL inputs, a garbage or the other
//! precision's model, hostile numbers anywhere (a particle, a shift, a
//! history, a wall), and an output laid over an input.
//!
//! Checked against one single call (`dc_model_evaluate_pair` /
//! `_wall`) per contact on copies, with the shifted particle: on success
//! every history and result is the single call's, bit for bit, and the
//! force and torque rows are their starting values plus the results summed
//! in contact order; on any error nothing is written (histories, results,
//! rows, byte for byte), and a per-contact error names in `*bad_index` the
//! first contact whose single call fails (or whose index is out of range,
//! or which is a particle against itself), with that status; a whole-call
//! error leaves `*bad_index` untouched.
#![no_main]

use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{Particle, Wall};
use demcontact::Vec3;
use demcontact_ffi::indexed::*;
use demcontact_ffi::model::*;
use demcontact_ffi::{CPrecision, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

/// The canary of `*bad_index`.
const UNSET: usize = 0xa5a5_a5a5;

fn v3<T: CPrecision>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]))
}

fn at<T: CPrecision>(a: &[T], q: usize) -> Vec3<T> {
    Vec3::new(a[3 * q], a[3 * q + 1], a[3 * q + 2])
}

/// Element by element the same (equal, or NaN for NaN: see `same`).
fn all_same<X: core::fmt::Debug>(a: &[X], b: &[X]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| same(x, y))
}

/// Writes `bad` to element `q` (modulo the length) of `a`.
fn put<T>(a: &mut [T], q: usize, bad: T) {
    let l = a.len();
    a[q % l] = bad;
}

fn run<T: CPrecision>(inp: &mut Input) {
    let spec = model_spec::<T>(inp);
    let mut prepared: T::Model = filled(0);
    let _ = unsafe { T::dc_model_prepare(&spec, &mut prepared, core::ptr::null_mut()) };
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

    // The particles, as a host keeps them.
    let np = usize::from(inp.u8() % 13);
    let scale = inp.real(1e-6, 1.0);
    let (mut x, mut v, mut w, mut r, mut m) = (vec![], vec![], vec![], vec![], vec![]);
    for _ in 0..np.max(1) {
        let rad = scale * inp.real(0.5, 2.0);
        x.extend(inp.vector(3.0 * scale).map(T::c));
        v.extend(inp.vector(1e3).map(T::c));
        w.extend(inp.vector(1e3 / rad).map(T::c));
        r.push(T::c(rad));
        m.push(T::c(inp.real(1e-15, 1e5)));
    }
    // The contacts.
    let n = usize::from(inp.u8() % 17);
    let mut pairs: Vec<u32> = vec![];
    let mut shifts: Vec<T> = vec![];
    let mut hist: Vec<ContactHistory<T>> = vec![];
    let mut walls: Vec<Wall<T>> = vec![];
    let index = |inp: &mut Input| -> u32 {
        if inp.one_in(16) {
            inp.u32() % (np as u32 + 3)
        } else {
            u32::from(inp.u8()) % (np.max(1) as u32)
        }
    };
    for _ in 0..n.max(1) {
        pairs.push(index(inp));
        pairs.push(index(inp));
        shifts.extend(if inp.one_in(2) {
            [0.0; 3].map(T::c)
        } else {
            inp.vector(6.0 * scale).map(T::c)
        });
        hist.push(ContactHistory {
            tangential: v3::<T>(inp.vector(1e-3)),
            rolling: v3::<T>(inp.vector(1e-3)),
            ..Default::default()
        });
        let normal = inp.vector(1.0);
        walls.push(Wall {
            point: v3::<T>(inp.vector(3.0 * scale)),
            normal: v3::<T>(normal),
            velocity: v3::<T>(inp.vector(1e3)),
        });
    }
    // Hostile numbers.
    for _ in 0..usize::from(inp.u8() % 3) {
        let bad = T::c(inp.hostile());
        let q = usize::from(inp.u8());
        match inp.u8() % 8 {
            0 => put(&mut x, q, bad),
            1 => put(&mut v, q, bad),
            2 => put(&mut w, q, bad),
            3 => put(&mut r, q, bad),
            4 => put(&mut m, q, bad),
            5 => put(&mut shifts, q, bad),
            6 => {
                let l = hist.len();
                hist[q % l].tangential.y = bad;
            }
            _ => {
                let l = walls.len();
                walls[q % l].normal = Vec3::ZERO;
            }
        }
    }
    let dt = T::c(inp.real(0.0, 1e-3));
    let nulls = inp.u32();
    // Each pointer NULL with a small probability.
    let null = |bit: u32| nulls & (1 << bit) != 0 && nulls & (0xf << 28) == 0;
    let arrays = ParticleArrays::<T> {
        count: np,
        position: slice_or_null(&x, null(0)),
        velocity: slice_or_null(&v, null(1)),
        angular_velocity: slice_or_null(&w, null(2)),
        radius: slice_or_null(&r, null(3)),
        mass: slice_or_null(&m, null(4)),
    };
    let with_shifts = inp.one_in(2);
    let n_walls = match inp.u8() % 4 {
        0 => 1,
        1 => usize::from(inp.u8()) % (n.max(1) + 1),
        _ => n,
    };
    let overlap = inp.one_in(16);

    for which in 0..2 {
        let mut h = hist.clone();
        let mut out: Vec<ContactForces<T>> = vec![filled(0x5a); n.max(1)];
        let mut f: Vec<T> = (0..3 * np.max(1)).map(|k| T::c(k as f64 * 0.5)).collect();
        let mut t: Vec<T> = (0..3 * np.max(1)).map(|k| T::c(-(k as f64))).collect();
        let mut bad_index = UNSET;
        let before = (
            slice_bytes(&h),
            slice_bytes(&out),
            slice_bytes(&f),
            slice_bytes(&t),
        );
        let (null_o, null_f, null_t, null_bad) = (null(5), null(6), null(7), inp.one_in(4));
        let (null_h, null_pairs, null_p, null_m) = (null(8), null(9), null(10), null(11));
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
        // An output over an input array: the force rows over the positions.
        let fp = if overlap && np > 0 {
            x.as_ptr().cast_mut()
        } else if null_f {
            core::ptr::null_mut()
        } else {
            f.as_mut_ptr()
        };
        let tp = if null_t {
            core::ptr::null_mut()
        } else {
            t.as_mut_ptr()
        };
        let bp = mut_or_null(&mut bad_index, null_bad);
        let mp = ptr_or_null(&model, null_m);
        let ap = ptr_or_null(&arrays, null_p);
        let x_before = slice_bytes(&x);
        let s = unsafe {
            if which == 0 {
                T::dc_model_evaluate_indexed(
                    mp,
                    ap,
                    slice_or_null(&pairs, null_pairs),
                    if with_shifts {
                        shifts.as_ptr()
                    } else {
                        core::ptr::null()
                    },
                    n,
                    dt,
                    hp,
                    op,
                    fp,
                    tp,
                    bp,
                )
            } else {
                T::dc_model_evaluate_indexed_walls(
                    mp,
                    ap,
                    slice_or_null(&pairs, null_pairs),
                    walls.as_ptr(),
                    n_walls,
                    n,
                    dt,
                    hp,
                    op,
                    fp,
                    tp,
                    bp,
                )
            }
        };
        let what = if which == 0 {
            "dc_model_evaluate_indexed"
        } else {
            "dc_model_evaluate_indexed_walls"
        };
        assert!((s as u32) <= 8, "{what}: undocumented status {}", s as u32);
        assert!(slice_bytes(&x) == x_before, "{what}: an input written");
        let now = (
            slice_bytes(&h),
            slice_bytes(&out),
            slice_bytes(&f),
            slice_bytes(&t),
        );
        if s != Status::Ok {
            assert!(now == before, "{what}: {s:?} but something was written");
        }
        if which == 1 && n_walls != 1 && n_walls != n {
            assert!(s != Status::Ok, "{what}: {n_walls} walls for {n} contacts");
        }
        if overlap && np > 0 && n > 0 {
            assert!(s != Status::Ok, "{what}: force rows over the positions");
        }
        let pointers_null =
            null_m || (n > 0 && (null_h || null_pairs || null_p || (np > 0 && (0..5).any(null))));
        if pointers_null {
            assert!(s != Status::Ok || n == 0, "{what}: a NULL pointer accepted");
            continue;
        }
        if s != Status::Ok && (null_bad || bad_index == UNSET) {
            continue;
        }
        // The single calls on copies, in order.
        let mut hk = hist.clone();
        // The starting rows, as before the call.
        let mut fe: Vec<T> = (0..3 * np.max(1)).map(|k| T::c(k as f64 * 0.5)).collect();
        let mut te: Vec<T> = (0..3 * np.max(1)).map(|k| T::c(-(k as f64))).collect();
        let mut first_bad = None;
        for k in 0..n {
            let i = pairs[if which == 0 { 2 * k } else { k }] as usize;
            let j = pairs[2 * k + 1] as usize;
            let sh = if with_shifts {
                at(&shifts, k)
            } else {
                Vec3::ZERO
            };
            let idx_bad = i >= np || (which == 0 && j >= np);
            if idx_bad {
                first_bad = Some((k, Status::ErrOutOfDomain));
                break;
            }
            if which == 0 && i == j && sh == Vec3::ZERO {
                first_bad = Some((k, Status::ErrInconsistent));
                break;
            }
            let particle = |q: usize, s: Vec3<T>| Particle {
                position: at(&x, q) + s,
                velocity: at(&v, q),
                angular_velocity: at(&w, q),
                radius: r[q],
                mass: m[q],
            };
            let mut o: ContactForces<T> = filled(0x5a);
            let sk = unsafe {
                if which == 0 {
                    T::dc_model_evaluate_pair(
                        &model,
                        &particle(i, Vec3::ZERO),
                        &particle(j, sh),
                        dt,
                        &mut hk[k],
                        &mut o,
                    )
                } else {
                    let wall = if n_walls == 1 { &walls[0] } else { &walls[k] };
                    T::dc_model_evaluate_wall(
                        &model,
                        &particle(i, Vec3::ZERO),
                        wall,
                        dt,
                        &mut hk[k],
                        &mut o,
                    )
                }
            };
            if sk != Status::Ok {
                first_bad = Some((k, sk));
                break;
            }
            if s == Status::Ok && !null_o {
                assert!(
                    same(&out[k], &o),
                    "{what}: contact {k}: {:?} vs {o:?}",
                    out[k]
                );
            }
            for d in 0..3 {
                let g = |u: Vec3<T>| [u.x, u.y, u.z][d];
                fe[3 * i + d] += g(o.force);
                te[3 * i + d] += g(o.torque_i);
                if which == 0 {
                    fe[3 * j + d] += g(-o.force);
                    te[3 * j + d] += g(o.torque_j);
                }
            }
        }
        match s {
            Status::Ok => {
                assert!(
                    null_bad || bad_index == UNSET,
                    "{what}: bad_index on success"
                );
                assert!(first_bad.is_none(), "{what}: accepted, but {first_bad:?}");
                assert!(all_same(&h[..n], &hk[..n]), "{what}: histories");
                if !null_f {
                    assert!(all_same(&f, &fe), "{what}: force rows");
                }
                if !null_t {
                    assert!(all_same(&t, &te), "{what}: torque rows");
                }
            }
            _ => {
                // A per-contact error (bad_index written).
                assert!(bad_index < n, "{what}: bad_index {bad_index} of {n}");
                assert_eq!(
                    first_bad,
                    Some((bad_index, s)),
                    "{what}: reported {bad_index} {s:?}"
                );
            }
        }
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
