//! `dc_voronoi_cell_compute`, `dc_voronoi_cell_compute_list`,
//! `dc_voronoi_volume_linear` and their `_f32` twins: arbitrary neighbour lists (random, coincident with the particle,
//! duplicated, on a shell around it so that the face capacity is exceeded,
//! on lattice points so that planes pass through vertices, huge and tiny
//! offsets, non-finite components), gathered or indexed (indices beyond
//! the arrays), radii NULL or of the wrong length, walls (zero, tiny or
//! non-finite normals), counts beyond `DC_VORONOI_MAX_INPUTS`, output
//! arrays NULL or of the wrong length, a workspace with any contents, any
//! option bits; then the linearised volume of the cell just computed (or of
//! a garbage cell and faces) with any displacements and lengths.
//!
//! Checks: a documented status; on error the cell, every face entry and
//! the linear outputs byte for byte as before; never a write past the
//! lengths given; on success, for finite input, no NaN, a volume and face
//! areas >= 0, an empty cell without faces, shared face areas summing to at
//! most the surface area; for in-domain input every output finite; the
//! linear volume with zero displacements equals the cell's volume with an
//! error estimate of its rounding floor alone; a complete cell recomputed
//! with twice its security distance as the cutoff has the same volume;
//! faces of non-negligible area have at least three corners; an empty
//! index list has no neighbour faces. The face list of the same input: the same cell, its
//! entries the per-neighbour faces, summing to the surface area, never
//! written beyond its capacity, and only `DC_STATUS_ERR_CAPACITY` (for a
//! capacity below the face count) where the per-neighbour call succeeded.
#![no_main]

use demcontact::geometry::Wall;
use demcontact::Vec3;
use demcontact_ffi::voronoi::*;
use demcontact_ffi::{CPrecision, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

fn v3<T: CPrecision>(a: [f64; 3]) -> Vec3<T> {
    Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]))
}

/// A number in `[-1, 1]`.
fn unit(inp: &mut Input) -> f64 {
    f64::from(inp.u32()) / f64::from(u32::MAX) * 2.0 - 1.0
}

fn run<T: VoronoiFields>(inp: &mut Input) {
    // Everything in units of a length scale L around the particle.
    let scale = inp.real(1e-6, 1e3);
    let centre = inp.vector(1e3);
    let mut finite_input = true;
    let offset = |inp: &mut Input, prev: Option<[f64; 3]>, finite: &mut bool| -> [f64; 3] {
        match inp.u8() % 16 {
            0 => [0.0; 3],
            1 => prev.unwrap_or([0.0; 3]),
            2 | 3 => {
                // On a shell: many faces.
                let d = [unit(inp), unit(inp), unit(inp)];
                let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-3);
                d.map(|x| x / l)
            }
            4 => [0, 1, 2].map(|_| f64::from(inp.u8() % 3) - 1.0),
            5 => {
                inp.in_domain = false;
                let s = if inp.one_in(2) { 1e30 } else { 1e-30 };
                [unit(inp) * s, unit(inp) * s, unit(inp) * s]
            }
            6 => {
                let x = inp.hostile();
                *finite &= x.is_finite();
                [x, unit(inp), unit(inp)]
            }
            _ => [unit(inp) * 3.0, unit(inp) * 3.0, unit(inp) * 3.0],
        }
    };
    let n_points = if inp.one_in(4) {
        usize::from(inp.u8())
    } else {
        usize::from(inp.u8() % 40)
    };
    let mut positions: Vec<Vec3<T>> = Vec::with_capacity(n_points);
    let mut radii: Vec<T> = Vec::with_capacity(n_points);
    let mut prev = None;
    for _ in 0..n_points {
        let o = offset(inp, prev, &mut finite_input);
        prev = Some(o);
        positions.push(v3::<T>([0, 1, 2].map(|k| centre[k] + o[k] * scale)));
        let r = if inp.one_in(16) {
            let x = inp.hostile();
            finite_input &= x.is_finite();
            x
        } else {
            scale * inp.real(0.0, 1.0)
        };
        radii.push(T::c(r));
    }
    let n_walls = usize::from(inp.u8() % 8);
    let mut walls: Vec<Wall<T>> = Vec::with_capacity(n_walls);
    for _ in 0..n_walls {
        let o = offset(inp, None, &mut finite_input);
        let normal = match inp.u8() % 8 {
            0 => [0.0; 3],
            1 => {
                let x = inp.hostile();
                finite_input &= x.is_finite();
                [x, 1.0, 0.0]
            }
            2 => [1e-30, 0.0, 0.0],
            _ => [unit(inp), unit(inp), unit(inp)],
        };
        walls.push(Wall {
            point: v3::<T>([0, 1, 2].map(|k| centre[k] + o[k] * scale)),
            normal: v3::<T>(normal),
            velocity: v3::<T>(inp.vector(1.0)),
        });
    }
    let radius = T::c(scale * inp.real(0.0, 1.0));
    // One time in eight a cutoff far larger than the cell (up to 1e12
    // times the scale): the cell is recomputed in its own units.
    let cutoff = T::c(
        scale
            * if inp.one_in(8) {
                inp.real(10.0, 1e12)
            } else {
                inp.real(0.5, 10.0)
            },
    );
    let max_radius = T::c(scale * inp.real(0.0, 1.0));
    finite_input &= radius.is_finite() && cutoff.is_finite() && max_radius.is_finite();
    let options = if inp.one_in(16) {
        inp.in_domain = false;
        inp.u32()
    } else {
        inp.u32() % 8
    };
    let gathered = options & DC_VORONOI_GATHERED != 0;

    // Indexed (possibly beyond the arrays, possibly empty: NULL or not)
    // or gathered (`DC_VORONOI_GATHERED`, one time in eight with an
    // index list as well, which is refused), and one time in 256 beyond
    // DC_VORONOI_MAX_INPUTS.
    let nulls = inp.u32();
    let mut ids: Vec<u32> = Vec::new();
    let indexed = inp.one_in(2);
    // One byte value in 256 (not zero: past the end of the data every
    // byte is 0, and `one_in` is then always true).
    let huge = inp.u8() == 0xa5;
    if huge {
        ids = vec![0; DC_VORONOI_MAX_INPUTS as usize + 1 - n_walls.min(1)];
    } else if indexed {
        let n_ids = usize::from(inp.u8() % 64);
        for _ in 0..n_ids {
            let j = if inp.one_in(32) {
                inp.u32()
            } else {
                u32::from(inp.u8()) % (n_points as u32).max(1)
            };
            ids.push(j);
        }
    }
    let count = if gathered { n_points } else { ids.len() };
    let ids_null = if gathered {
        !inp.one_in(8)
    } else {
        ids.is_empty() && inp.one_in(2)
    };
    let n_ids = if gathered && ids_null { 0 } else { ids.len() };
    let n_radii = match inp.u8() % 8 {
        0 => 0,
        1 => usize::from(inp.u8()) % (n_points + 1),
        _ => n_points,
    };
    // Beyond the input capacity, no per-neighbour outputs (65536 of
    // them would be 8 MiB to fill and compare on every such input).
    let n_nf = match inp.u8() % 8 {
        _ if huge => 0,
        0 => 0,
        1 => usize::from(inp.u8()) % (count + 2),
        _ => count,
    };
    let n_wf = match inp.u8() % 8 {
        0 => 0,
        1 => usize::from(inp.u8()) % (n_walls + 2),
        _ => n_walls,
    };
    let bit = |k: u32| nulls & (1 << k) != 0 && nulls & (0x7 << 29) == 0;

    let mut ws: Box<dc_voronoi_workspace> = unsafe { Box::new_zeroed().assume_init() };
    ws.opaque.fill(inp.u64());
    let c = v3::<T>(centre);
    let mut cell: T::VoronoiCell = filled(0xa5);
    let mut nf: Vec<T::VoronoiFace> = vec![filled(0x5a); n_nf + 2];
    let mut wf: Vec<T::VoronoiFace> = vec![filled(0x3c); n_wf + 2];
    let before = Snapshot::new(vec![
        bytes_of(&cell),
        nf.iter().flat_map(bytes_of).collect(),
        wf.iter().flat_map(bytes_of).collect(),
    ]);
    let nf_tail: Vec<Vec<u8>> = nf[n_nf..].iter().map(bytes_of).collect();
    let wf_tail: Vec<Vec<u8>> = wf[n_wf..].iter().map(bytes_of).collect();
    let nfp = if bit(6) || n_nf == 0 && inp.one_in(2) {
        core::ptr::null_mut()
    } else {
        nf.as_mut_ptr()
    };
    let wfp = if bit(7) || n_wf == 0 && inp.one_in(2) {
        core::ptr::null_mut()
    } else {
        wf.as_mut_ptr()
    };
    let s = unsafe {
        T::dc_voronoi_cell_compute(
            mut_or_null(&mut *ws, bit(0)),
            options,
            ptr_or_null(&c, bit(1)),
            radius,
            slice_or_null(&positions, bit(2)),
            n_points,
            slice_or_null(&radii, bit(3)),
            n_radii,
            if ids_null {
                core::ptr::null()
            } else {
                slice_or_null(&ids, bit(4))
            },
            n_ids,
            slice_or_null(&walls, bit(5)),
            n_walls,
            cutoff,
            max_radius,
            mut_or_null(&mut cell, bit(8)),
            nfp,
            n_nf,
            wfp,
            n_wf,
        )
    };
    let what = "dc_voronoi_cell_compute";
    before.check(
        what,
        s,
        vec![
            bytes_of(&cell),
            nf.iter().flat_map(bytes_of).collect(),
            wf.iter().flat_map(bytes_of).collect(),
        ],
    );
    let nf_tail_now: Vec<Vec<u8>> = nf[n_nf..].iter().map(bytes_of).collect();
    let wf_tail_now: Vec<Vec<u8>> = wf[n_wf..].iter().map(bytes_of).collect();
    assert!(
        nf_tail == nf_tail_now && wf_tail == wf_tail_now,
        "{what}: written past the lengths"
    );
    let computed = s == Status::Ok;
    let faces_written = computed && !nfp.is_null() && n_nf > 0;
    let walls_written = computed && !wfp.is_null() && n_wf > 0;
    let in_domain = inp.in_domain && finite_input;
    let eps = T::EPSILON;
    let cv = T::cell_view(&cell);
    if computed {
        assert!(
            !(n_nf > 0 && !nfp.is_null() && n_nf != count),
            "{what}: wrong length accepted"
        );
        assert!(
            !(n_wf > 0 && !wfp.is_null() && n_wf != n_walls),
            "{what}: wrong length accepted"
        );
        if finite_input {
            assert!(cv.volume >= T::c(0.0), "{what}: volume {:?}", cv.volume);
            assert!(
                !cv.surface_area.to_f64().is_nan() && cv.surface_area >= T::c(0.0),
                "{what}: surface {:?}",
                cv.surface_area
            );
            assert!(
                !cv.max_vertex_distance.to_f64().is_nan()
                    && !cv.security_distance.to_f64().is_nan(),
                "{what}: {cell:?}"
            );
            if cv.empty != 0 {
                assert!(
                    cv.volume == T::c(0.0) && cv.faces == 0,
                    "{what}: empty {cell:?}"
                );
            }
            let mut sum = 0.0f64;
            let mut shared = 0u32;
            let written = if faces_written { &nf[..n_nf] } else { &nf[..0] };
            let written_w = if walls_written { &wf[..n_wf] } else { &wf[..0] };
            let surface = cv.surface_area.to_f64();
            for f in written.iter().chain(written_w) {
                let fv = T::face_view(f);
                if fv.shared != 0 {
                    assert!(
                        fv.area >= T::c(0.0) && !fv.area.to_f64().is_nan(),
                        "{what}: face {f:?}"
                    );
                    // A polygon has at least three corners, unless it
                    // has (nearly) no area.
                    assert!(
                        fv.vertices >= 3 || fv.area.to_f64() <= 1024.0 * eps.to_f64() * surface,
                        "{what}: face of {} corners {f:?}",
                        fv.vertices
                    );
                    sum += fv.area.to_f64();
                    shared += 1;
                } else {
                    assert!(
                        fv.area == T::c(0.0) && fv.vertices == 0,
                        "{what}: unshared face {f:?}"
                    );
                }
            }
            assert!(
                shared <= cv.faces,
                "{what}: {shared} shared of {}",
                cv.faces
            );
            assert!(
                sum <= surface * (1.0 + 256.0 * eps.to_f64()) + f64::MIN_POSITIVE,
                "{what}: shared faces {sum} > surface {surface}"
            );
        }
        if in_domain {
            assert!(
                finite!(
                    cv.volume,
                    cv.surface_area,
                    cv.max_vertex_distance,
                    cv.security_distance,
                    cv.dvolume_dposition,
                    cv.dvolume_dradius
                ),
                "{what}: non-finite cell {cell:?}"
            );
            for f in nf[..if faces_written { n_nf } else { 0 }]
                .iter()
                .chain(&wf[..if walls_written { n_wf } else { 0 }])
            {
                let fv = T::face_view(f);
                assert!(
                    finite!(
                        fv.area,
                        fv.distance,
                        fv.centroid,
                        fv.normal,
                        fv.dvolume_dposition,
                        fv.dvolume_dradius,
                        fv.centre_distance,
                        fv.edge_weight,
                        fv.extent
                    ),
                    "{what}: non-finite face {f:?}"
                );
            }
            // A complete cell is the cell of its inputs whatever the
            // cutoff: again with the cutoff twice its security distance
            // (much smaller when the cutoff was huge), the same volume
            // to the tolerance of the two (at most 32 eps times 16
            // times the largest vertex distance, on the surface).
            let sec = cv.security_distance;
            if cv.complete == 1 && cv.empty == 0 && sec > T::c(0.0) && T::c(2.0) * sec < cutoff {
                let mut cell3: T::VoronoiCell = filled(0xa5);
                let s3 = unsafe {
                    T::dc_voronoi_cell_compute(
                        &mut *ws,
                        options,
                        &c,
                        radius,
                        positions.as_ptr(),
                        n_points,
                        radii.as_ptr(),
                        n_radii,
                        if ids_null {
                            core::ptr::null()
                        } else {
                            ids.as_ptr()
                        },
                        n_ids,
                        walls.as_ptr(),
                        n_walls,
                        T::c(2.0) * sec,
                        max_radius,
                        &mut cell3,
                        core::ptr::null_mut(),
                        0,
                        core::ptr::null_mut(),
                        0,
                    )
                };
                assert!(s3 == Status::Ok, "{what}: {s3:?} at a smaller cutoff");
                let cv3 = T::cell_view(&cell3);
                let r = cv.max_vertex_distance.max(cv3.max_vertex_distance).to_f64();
                let area = cv.surface_area.max(cv3.surface_area).to_f64();
                let v = cv.volume.max(cv3.volume).to_f64();
                let tol = eps.to_f64() * (64.0 * v + 2048.0 * r * area);
                assert!(
                    cv3.complete == 0 || (cv3.volume.to_f64() - cv.volume.to_f64()).abs() <= tol,
                    "{what}: V {:?} at cutoff {cutoff:?}, {:?} at {:?} (tol {tol})",
                    cv.volume,
                    cv3.volume,
                    T::c(2.0) * sec
                );
            }
        }
    }

    // The same cell as a compact face list.
    let capacity = match inp.u8() % 4 {
        0 => usize::from(inp.u8() % 8),
        _ => DC_VORONOI_MAX_FACES as usize,
    };
    let mut cell2: T::VoronoiCell = filled(0xa5);
    let mut list: Vec<T::VoronoiFaceEntry> = vec![filled(0x5a); capacity + 2];
    let mut n_faces: usize = 0xa5a5;
    let before = Snapshot::new(vec![
        bytes_of(&cell2),
        list.iter().flat_map(bytes_of).collect(),
        bytes_of(&n_faces),
    ]);
    let listp = if bit(9) || capacity == 0 && inp.one_in(2) {
        core::ptr::null_mut()
    } else {
        list.as_mut_ptr()
    };
    let s2 = unsafe {
        T::dc_voronoi_cell_compute_list(
            mut_or_null(&mut *ws, bit(0)),
            options,
            ptr_or_null(&c, bit(1)),
            radius,
            slice_or_null(&positions, bit(2)),
            n_points,
            slice_or_null(&radii, bit(3)),
            n_radii,
            if ids_null {
                core::ptr::null()
            } else {
                slice_or_null(&ids, bit(4))
            },
            n_ids,
            slice_or_null(&walls, bit(5)),
            n_walls,
            cutoff,
            max_radius,
            mut_or_null(&mut cell2, bit(8)),
            listp,
            capacity,
            mut_or_null(&mut n_faces, bit(10)),
        )
    };
    let what2 = "dc_voronoi_cell_compute_list";
    before.check(
        what2,
        s2,
        vec![
            bytes_of(&cell2),
            list.iter().flat_map(bytes_of).collect(),
            bytes_of(&n_faces),
        ],
    );
    assert!(
        list[capacity..]
            .iter()
            .all(|e| bytes_of(e) == vec![0x5a; core::mem::size_of::<T::VoronoiFaceEntry>()]),
        "{what2}: written past the capacity"
    );
    if s2 == Status::Ok {
        let k = n_faces;
        let cv2 = T::cell_view(&cell2);
        assert!(
            k <= capacity && k == cv2.faces as usize,
            "{what2}: {k} faces of {capacity}"
        );
        if computed {
            assert!(
                same(&cell2, &cell),
                "{what2}: cell differs: {cell2:?} vs {cell:?}"
            );
        }
        let mut sum = 0.0f64;
        for e in &list[..k] {
            let (kind, index, face) = T::entry_view(e);
            let fv = T::face_view(face);
            assert!(kind <= 2 && fv.shared == 1, "{what2}: entry {e:?}");
            // An empty index list is no neighbour, never every position.
            assert!(
                kind != DC_VORONOI_SOURCE_NEIGHBOUR || (index as usize) < count,
                "{what2}: entry {e:?} of {count} neighbours"
            );
            sum += fv.area.to_f64();
            if computed && faces_written && kind == DC_VORONOI_SOURCE_NEIGHBOUR {
                let j = index as usize;
                assert!(
                    j < n_nf && same(face, &nf[j]),
                    "{what2}: entry {e:?} vs {:?}",
                    nf.get(j)
                );
            }
        }
        // (Offsets of 1e30 overflow f32 areas to inf: compared when finite.)
        if finite_input && cv2.surface_area.is_finite() {
            let surface = cv2.surface_area.to_f64();
            assert!(
                (sum - surface).abs() <= 64.0 * eps.to_f64() * surface + f64::MIN_POSITIVE,
                "{what2}: entries sum to {sum}, surface {surface}"
            );
        }
    } else if computed && !bit(9) && !bit(10) && !listp.is_null() {
        assert!(
            s2 == Status::ErrCapacity && capacity < cv.faces as usize,
            "{what2}: {s2:?} although the cell was computed ({} faces, capacity {capacity})",
            cv.faces
        );
    }

    // The linearised volume: of the cell and faces just computed, or of
    // garbage (then no promise but the status and untouched outputs).
    let mut garbage = !computed;
    let (lin_cell, lin_nf, lin_wf) = if computed {
        let mut f: Vec<T::VoronoiFace> = if faces_written {
            nf[..n_nf].to_vec()
        } else {
            Vec::new()
        };
        if !f.is_empty() && inp.one_in(8) {
            let k = usize::from(inp.u8()) % f.len();
            *T::face_area_mut(&mut f[k]) = T::c(inp.hostile());
            garbage = true;
        }
        let w: Vec<T::VoronoiFace> = if walls_written {
            wf[..n_wf].to_vec()
        } else {
            Vec::new()
        };
        (cell, f, w)
    } else {
        let mut g: T::VoronoiCell = filled(inp.u8());
        *T::cell_volume_mut(&mut g) = T::c(inp.real(0.0, 1.0));
        *T::cell_error_weights_mut(&mut g) = inp.u32() % 2;
        let f: Vec<T::VoronoiFace> = (0..usize::from(inp.u8() % 8))
            .map(|_| {
                let mut f: T::VoronoiFace = filled(inp.u8());
                *T::face_area_mut(&mut f) = T::c(inp.real(0.0, 1.0));
                *T::face_shared_mut(&mut f) = inp.u32() % 2;
                f
            })
            .collect();
        (g, f, Vec::new())
    };
    let zero = inp.one_in(4);
    let small = scale * 1e-3;
    let disp = |inp: &mut Input| -> Vec3<T> {
        if zero {
            Vec3::ZERO
        } else {
            v3::<T>(inp.vector(small))
        }
    };
    let dp = disp(inp);
    let dr: T = if zero {
        T::c(0.0)
    } else {
        T::c(small * unit(inp))
    };
    let n_nd = inp.len(lin_nf.len() + 2, lin_nf.len());
    let n_nr = match inp.u8() % 4 {
        0 => 0,
        1 => usize::from(inp.u8()) % (lin_nf.len() + 2),
        _ => lin_nf.len(),
    };
    let n_wd = inp.len(lin_wf.len() + 2, lin_wf.len());
    let nd: Vec<Vec3<T>> = (0..n_nd).map(|_| disp(inp)).collect();
    let nr: Vec<T> = (0..n_nr)
        .map(|_| {
            if zero {
                T::c(0.0)
            } else {
                T::c(small * unit(inp))
            }
        })
        .collect();
    let wd: Vec<Vec3<T>> = (0..n_wd).map(|_| disp(inp)).collect();
    let lin_in_domain = inp.in_domain && finite_input;
    let lnulls = inp.u32();
    let lbit = |k: u32| lnulls & (1 << k) != 0 && lnulls & (0x7 << 29) == 0;
    let mut volume: T = filled(0xa5);
    let mut error: T = filled(0x5a);
    let want_error = !inp.one_in(4);
    let before = Snapshot::new(vec![bytes_of(&volume), bytes_of(&error)]);
    let s = unsafe {
        T::dc_voronoi_volume_linear(
            ptr_or_null(&lin_cell, lbit(0)),
            ptr_or_null(&dp, lbit(1)),
            dr,
            slice_or_null(&lin_nf, lbit(2)),
            lin_nf.len(),
            slice_or_null(&nd, lbit(3)),
            n_nd,
            slice_or_null(&nr, lbit(4)),
            n_nr,
            slice_or_null(&lin_wf, lbit(5)),
            lin_wf.len(),
            slice_or_null(&wd, lbit(6)),
            n_wd,
            mut_or_null(&mut volume, lbit(7)),
            if want_error {
                &mut error
            } else {
                core::ptr::null_mut()
            },
        )
    };
    let what = "dc_voronoi_volume_linear";
    before.check(what, s, vec![bytes_of(&volume), bytes_of(&error)]);
    if s == Status::Ok {
        if !want_error {
            assert!(
                bytes_of(&error) == vec![0x5a; core::mem::size_of::<T>()],
                "{what}: error written although NULL was passed"
            );
        }
        if lin_in_domain && !garbage {
            assert!(
                volume.is_finite() && volume >= T::c(0.0),
                "{what}: volume {volume:?}"
            );
            if want_error {
                assert!(
                    error.is_finite() && error >= T::c(0.0),
                    "{what}: error {error:?}"
                );
            }
            if zero {
                let lin_volume = T::cell_view(&lin_cell).volume;
                assert!(
                    volume == lin_volume,
                    "{what}: {volume:?} != {lin_volume:?} at rest"
                );
                if want_error {
                    // Only the rounding floor: eps (32 sum A (|h| +
                    // rho) + 4 V) over the shared faces.
                    let size: f64 = lin_nf
                        .iter()
                        .chain(&lin_wf)
                        .map(T::face_view)
                        .filter(|f| f.shared != 0)
                        .map(|f| f.area.to_f64() * (f.distance.to_f64().abs() + f.extent.to_f64()))
                        .sum();
                    let floor = eps.to_f64() * (32.0 * size + 4.0 * lin_volume.to_f64().abs());
                    assert!(
                        error.to_f64() <= floor * (1.0 + 1e-3) + T::MIN_POSITIVE.to_f64(),
                        "{what}: error {error:?} at rest, floor {floor}"
                    );
                }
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
