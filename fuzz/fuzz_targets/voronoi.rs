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
use demcontact_ffi::Status;
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

macro_rules! v3 {
    ($t:ty, $a:expr) => {{
        let a = $a;
        Vec3::new(a[0] as $t, a[1] as $t, a[2] as $t)
    }};
}

/// A number in `[-1, 1]`.
fn unit(inp: &mut Input) -> f64 {
    f64::from(inp.u32()) / f64::from(u32::MAX) * 2.0 - 1.0
}

macro_rules! run {
    ($t:ty, $cell:ty, $face:ty, $entry:ty, $compute:ident, $list:ident, $linear:ident,
     $inp:expr) => {{
        let inp = &mut $inp;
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
        let mut positions: Vec<Vec3<$t>> = Vec::with_capacity(n_points);
        let mut radii: Vec<$t> = Vec::with_capacity(n_points);
        let mut prev = None;
        for _ in 0..n_points {
            let o = offset(inp, prev, &mut finite_input);
            prev = Some(o);
            positions.push(v3!($t, [0, 1, 2].map(|k| centre[k] + o[k] * scale)));
            let r = if inp.one_in(16) {
                let x = inp.hostile();
                finite_input &= x.is_finite();
                x
            } else {
                scale * inp.real(0.0, 1.0)
            };
            radii.push(r as $t);
        }
        let n_walls = usize::from(inp.u8() % 8);
        let mut walls: Vec<Wall<$t>> = Vec::with_capacity(n_walls);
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
                point: v3!($t, [0, 1, 2].map(|k| centre[k] + o[k] * scale)),
                normal: v3!($t, normal),
                velocity: v3!($t, inp.vector(1.0)),
            });
        }
        let radius = (scale * inp.real(0.0, 1.0)) as $t;
        // One time in eight a cutoff far larger than the cell (up to 1e12
        // times the scale): the cell is recomputed in its own units.
        let cutoff = (scale
            * if inp.one_in(8) {
                inp.real(10.0, 1e12)
            } else {
                inp.real(0.5, 10.0)
            }) as $t;
        let max_radius = (scale * inp.real(0.0, 1.0)) as $t;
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
        let c = v3!($t, centre);
        let mut cell: $cell = filled(0xa5);
        let mut nf: Vec<$face> = vec![filled(0x5a); n_nf + 2];
        let mut wf: Vec<$face> = vec![filled(0x3c); n_wf + 2];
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
            $compute(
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
        let what = stringify!($compute);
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
        let eps = <$t>::EPSILON;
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
                assert!(cell.volume >= 0.0, "{what}: volume {}", cell.volume);
                assert!(
                    !cell.surface_area.is_nan() && cell.surface_area >= 0.0,
                    "{what}: surface {}",
                    cell.surface_area
                );
                assert!(
                    !cell.max_vertex_distance.is_nan() && !cell.security_distance.is_nan(),
                    "{what}: {cell:?}"
                );
                if cell.empty != 0 {
                    assert!(
                        cell.volume == 0.0 && cell.faces == 0,
                        "{what}: empty {cell:?}"
                    );
                }
                let mut sum = 0.0f64;
                let mut shared = 0u32;
                let written = if faces_written { &nf[..n_nf] } else { &nf[..0] };
                let written_w = if walls_written { &wf[..n_wf] } else { &wf[..0] };
                let surface = f64::from(cell.surface_area);
                for f in written.iter().chain(written_w) {
                    if f.shared != 0 {
                        assert!(f.area >= 0.0 && !f.area.is_nan(), "{what}: face {f:?}");
                        // A polygon has at least three corners, unless it
                        // has (nearly) no area.
                        assert!(
                            f.vertices >= 3
                                || f64::from(f.area) <= 1024.0 * f64::from(eps) * surface,
                            "{what}: face of {} corners {f:?}",
                            f.vertices
                        );
                        sum += f64::from(f.area);
                        shared += 1;
                    } else {
                        assert!(
                            f.area == 0.0 && f.vertices == 0,
                            "{what}: unshared face {f:?}"
                        );
                    }
                }
                assert!(
                    shared <= cell.faces,
                    "{what}: {shared} shared of {}",
                    cell.faces
                );
                assert!(
                    sum <= surface * (1.0 + 256.0 * f64::from(eps)) + f64::MIN_POSITIVE,
                    "{what}: shared faces {sum} > surface {surface}"
                );
            }
            if in_domain {
                assert!(
                    finite!(
                        cell.volume,
                        cell.surface_area,
                        cell.max_vertex_distance,
                        cell.security_distance,
                        cell.dvolume_dposition,
                        cell.dvolume_dradius
                    ),
                    "{what}: non-finite cell {cell:?}"
                );
                for f in nf[..if faces_written { n_nf } else { 0 }]
                    .iter()
                    .chain(&wf[..if walls_written { n_wf } else { 0 }])
                {
                    assert!(
                        finite!(
                            f.area,
                            f.distance,
                            f.centroid,
                            f.normal,
                            f.dvolume_dposition,
                            f.dvolume_dradius,
                            f.centre_distance,
                            f.edge_weight,
                            f.extent
                        ),
                        "{what}: non-finite face {f:?}"
                    );
                }
                // A complete cell is the cell of its inputs whatever the
                // cutoff: again with the cutoff twice its security distance
                // (much smaller when the cutoff was huge), the same volume
                // to the tolerance of the two (at most 32 eps times 16
                // times the largest vertex distance, on the surface).
                let sec = cell.security_distance;
                if cell.complete == 1 && cell.empty == 0 && sec > 0.0 && 2.0 * sec < cutoff {
                    let mut cell3: $cell = filled(0xa5);
                    let s3 = unsafe {
                        $compute(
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
                            2.0 * sec,
                            max_radius,
                            &mut cell3,
                            core::ptr::null_mut(),
                            0,
                            core::ptr::null_mut(),
                            0,
                        )
                    };
                    assert!(s3 == Status::Ok, "{what}: {s3:?} at a smaller cutoff");
                    let r = f64::from(cell.max_vertex_distance.max(cell3.max_vertex_distance));
                    let area = f64::from(cell.surface_area.max(cell3.surface_area));
                    let v = f64::from(cell.volume.max(cell3.volume));
                    let tol = f64::from(eps) * (64.0 * v + 2048.0 * r * area);
                    assert!(
                        cell3.complete == 0
                            || (f64::from(cell3.volume) - f64::from(cell.volume)).abs() <= tol,
                        "{what}: V {} at cutoff {cutoff}, {} at {} (tol {tol})",
                        cell.volume,
                        cell3.volume,
                        2.0 * sec
                    );
                }
            }
        }

        // The same cell as a compact face list.
        let capacity = match inp.u8() % 4 {
            0 => usize::from(inp.u8() % 8),
            _ => DC_VORONOI_MAX_FACES as usize,
        };
        let mut cell2: $cell = filled(0xa5);
        let mut list: Vec<$entry> = vec![filled(0x5a); capacity + 2];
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
            $list(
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
        let what2 = stringify!($list);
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
                .all(|e| bytes_of(e) == vec![0x5a; core::mem::size_of::<$entry>()]),
            "{what2}: written past the capacity"
        );
        if s2 == Status::Ok {
            let k = n_faces;
            assert!(
                k <= capacity && k == cell2.faces as usize,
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
                assert!(e.kind <= 2 && e.face.shared == 1, "{what2}: entry {e:?}");
                // An empty index list is no neighbour, never every position.
                assert!(
                    e.kind != DC_VORONOI_SOURCE_NEIGHBOUR || (e.index as usize) < count,
                    "{what2}: entry {e:?} of {count} neighbours"
                );
                sum += f64::from(e.face.area);
                if computed && faces_written && e.kind == DC_VORONOI_SOURCE_NEIGHBOUR {
                    let j = e.index as usize;
                    assert!(
                        j < n_nf && same(&e.face, &nf[j]),
                        "{what2}: entry {e:?} vs {:?}",
                        nf.get(j)
                    );
                }
            }
            // (Offsets of 1e30 overflow f32 areas to inf: compared when finite.)
            if finite_input && cell2.surface_area.is_finite() {
                let surface = f64::from(cell2.surface_area);
                assert!(
                    (sum - surface).abs() <= 64.0 * f64::from(eps) * surface + f64::MIN_POSITIVE,
                    "{what2}: entries sum to {sum}, surface {surface}"
                );
            }
        } else if computed && !bit(9) && !bit(10) && !listp.is_null() {
            assert!(
                s2 == Status::ErrCapacity && capacity < cell.faces as usize,
                "{what2}: {s2:?} although the cell was computed ({} faces, capacity {capacity})",
                cell.faces
            );
        }

        // The linearised volume: of the cell and faces just computed, or of
        // garbage (then no promise but the status and untouched outputs).
        let mut garbage = !computed;
        let (lin_cell, lin_nf, lin_wf) = if computed {
            let mut f: Vec<$face> = if faces_written {
                nf[..n_nf].to_vec()
            } else {
                Vec::new()
            };
            if !f.is_empty() && inp.one_in(8) {
                let k = usize::from(inp.u8()) % f.len();
                f[k].area = inp.hostile() as $t;
                garbage = true;
            }
            let w: Vec<$face> = if walls_written {
                wf[..n_wf].to_vec()
            } else {
                Vec::new()
            };
            (cell, f, w)
        } else {
            let mut g: $cell = filled(inp.u8());
            g.volume = inp.real(0.0, 1.0) as $t;
            g.error_weights = inp.u32() % 2;
            let f: Vec<$face> = (0..usize::from(inp.u8() % 8))
                .map(|_| {
                    let mut f: $face = filled(inp.u8());
                    f.area = inp.real(0.0, 1.0) as $t;
                    f.shared = inp.u32() % 2;
                    f
                })
                .collect();
            (g, f, Vec::new())
        };
        let zero = inp.one_in(4);
        let small = scale * 1e-3;
        let disp = |inp: &mut Input| -> Vec3<$t> {
            if zero {
                Vec3::ZERO
            } else {
                v3!($t, inp.vector(small))
            }
        };
        let dp = disp(inp);
        let dr: $t = if zero { 0.0 } else { (small * unit(inp)) as $t };
        let n_nd = inp.len(lin_nf.len() + 2, lin_nf.len());
        let n_nr = match inp.u8() % 4 {
            0 => 0,
            1 => usize::from(inp.u8()) % (lin_nf.len() + 2),
            _ => lin_nf.len(),
        };
        let n_wd = inp.len(lin_wf.len() + 2, lin_wf.len());
        let nd: Vec<Vec3<$t>> = (0..n_nd).map(|_| disp(inp)).collect();
        let nr: Vec<$t> = (0..n_nr)
            .map(|_| if zero { 0.0 } else { (small * unit(inp)) as $t })
            .collect();
        let wd: Vec<Vec3<$t>> = (0..n_wd).map(|_| disp(inp)).collect();
        let lin_in_domain = inp.in_domain && finite_input;
        let lnulls = inp.u32();
        let lbit = |k: u32| lnulls & (1 << k) != 0 && lnulls & (0x7 << 29) == 0;
        let mut volume: $t = filled(0xa5);
        let mut error: $t = filled(0x5a);
        let want_error = !inp.one_in(4);
        let before = Snapshot::new(vec![bytes_of(&volume), bytes_of(&error)]);
        let s = unsafe {
            $linear(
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
        let what = stringify!($linear);
        before.check(what, s, vec![bytes_of(&volume), bytes_of(&error)]);
        if s == Status::Ok {
            if !want_error {
                assert!(
                    bytes_of(&error) == vec![0x5a; core::mem::size_of::<$t>()],
                    "{what}: error written although NULL was passed"
                );
            }
            if lin_in_domain && !garbage {
                assert!(
                    volume.is_finite() && volume >= 0.0,
                    "{what}: volume {volume}"
                );
                if want_error {
                    assert!(error.is_finite() && error >= 0.0, "{what}: error {error}");
                }
                if zero {
                    assert!(
                        volume == lin_cell.volume,
                        "{what}: {volume} != {} at rest",
                        lin_cell.volume
                    );
                    if want_error {
                        // Only the rounding floor: eps (32 sum A (|h| +
                        // rho) + 4 V) over the shared faces.
                        let size: f64 = lin_nf
                            .iter()
                            .chain(&lin_wf)
                            .filter(|f| f.shared != 0)
                            .map(|f| {
                                f64::from(f.area)
                                    * (f64::from(f.distance).abs() + f64::from(f.extent))
                            })
                            .sum();
                        let floor =
                            f64::from(eps) * (32.0 * size + 4.0 * f64::from(lin_cell.volume).abs());
                        assert!(
                            f64::from(error)
                                <= floor * (1.0 + 1e-3) + f64::from(<$t>::MIN_POSITIVE),
                            "{what}: error {error} at rest, floor {floor}"
                        );
                    }
                }
            }
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run!(
            f64,
            dc_voronoi_cell,
            dc_voronoi_face,
            dc_voronoi_face_entry,
            dc_voronoi_cell_compute,
            dc_voronoi_cell_compute_list,
            dc_voronoi_volume_linear,
            inp
        );
    } else {
        run!(
            f32,
            dc_voronoi_cell_f32,
            dc_voronoi_face_f32,
            dc_voronoi_face_entry_f32,
            dc_voronoi_cell_compute_f32,
            dc_voronoi_cell_compute_list_f32,
            dc_voronoi_volume_linear_f32,
            inp
        );
    }
});
