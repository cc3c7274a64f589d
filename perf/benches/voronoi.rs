//! Cost of one particle's Voronoi / radical cell, from Rust and through the
//! C ABI, in f64 and f32, and of the linearised volume update.
//!
//! Packing: 936 spheres (radius 0.5) on a face-centred cubic lattice at
//! packing fraction 0.60, every centre moved at random by up to 0.1, in a
//! walled box (12.8 faces per cell); the polydisperse case draws radii uniformly in [0.25, 0.5]
//! (radical planes). Each particle gets the neighbours within
//! `1.6 (R_i + R_max)`, widened until its cell is complete. One iteration
//! computes every cell; criterion's time per element is the cost per cell.
//! The comparison with voro++ on jammed and random packings is timed in
//! `ffi-tests/voro/compare.cpp` (`docs/VORONOI.md`).

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use demcontact::geometry::Wall;
use demcontact::voronoi::{Cell, Face, FaceSource, LinearVolume, Tessellation};
use demcontact::{Real, Vec3};
use demcontact_ffi::voronoi::{
    dc_voronoi_cell, dc_voronoi_cell_compute, dc_voronoi_face, dc_voronoi_workspace,
    DC_VORONOI_ERROR_ESTIMATE, DC_VORONOI_PLAIN, DC_VORONOI_RADICAL,
};

struct Packing {
    x: Vec<Vec3<f64>>,
    r: Vec<f64>,
    walls: [Wall<f64>; 6],
    ids: Vec<Vec<u32>>,
    cutoff: Vec<f64>,
    rmax: f64,
}

/// splitmix64 in [0, 1).
fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

fn packing(poly: bool) -> Packing {
    // fcc with cubic cell a: 4 spheres of radius 0.5 per a^3 at fraction
    // 0.60 gives a^3 = 4 (pi / 6) / 0.6.
    let a = (4.0 * std::f64::consts::PI / 6.0 / 0.6).cbrt();
    let m = 6; // 6^3 cubic cells (864 sites) plus a layer of 72
    let mut s = 7u64;
    let mut x = Vec::new();
    let basis = [
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.5, 0.0, 0.5],
        [0.0, 0.5, 0.5],
    ];
    for i in 0..m {
        for j in 0..m {
            for k in 0..=m {
                for b in basis {
                    if k == m && b[2] > 0.0 {
                        continue;
                    }
                    let mut p = [
                        (i as f64 + b[0] + 0.25) * a,
                        (j as f64 + b[1] + 0.25) * a,
                        (k as f64 + b[2] + 0.25) * a,
                    ];
                    for c in p.iter_mut() {
                        *c += 0.1 * (2.0 * uniform(&mut s) - 1.0);
                    }
                    x.push(Vec3::new(p[0], p[1], p[2]));
                }
            }
        }
    }
    let n = x.len();
    let r: Vec<f64> = (0..n)
        .map(|_| {
            if poly {
                0.25 + 0.25 * uniform(&mut s)
            } else {
                0.5
            }
        })
        .collect();
    let l = [m as f64 * a, m as f64 * a, (m as f64 + 0.5) * a];
    let w = |p: [f64; 3], n: [f64; 3]| Wall {
        point: Vec3::new(p[0], p[1], p[2]),
        normal: Vec3::new(n[0], n[1], n[2]),
        velocity: Vec3::ZERO,
    };
    let walls = [
        w([0.0; 3], [1.0, 0.0, 0.0]),
        w(l, [-1.0, 0.0, 0.0]),
        w([0.0; 3], [0.0, 1.0, 0.0]),
        w(l, [0.0, -1.0, 0.0]),
        w([0.0; 3], [0.0, 0.0, 1.0]),
        w(l, [0.0, 0.0, -1.0]),
    ];
    let rmax = r.iter().cloned().fold(0.0, f64::max);
    let tess = if poly {
        Tessellation::Radical
    } else {
        Tessellation::Voronoi
    };
    let mut cell = Cell::<f64>::new();
    let mut ids = Vec::new();
    let mut cutoff = Vec::new();
    for i in 0..n {
        let mut c = 1.6 * (r[i] + rmax);
        loop {
            let list: Vec<u32> = (0..n)
                .filter(|&j| j != i && (x[j] - x[i]).norm() < c)
                .map(|j| j as u32)
                .collect();
            cell.compute_with(
                tess,
                x[i],
                r[i],
                list.len(),
                |k| Some((x[list[k] as usize], r[list[k] as usize])),
                &walls,
                c,
            )
            .unwrap();
            if cell.is_complete(rmax) {
                ids.push(list);
                cutoff.push(c);
                break;
            }
            c *= 1.3;
        }
    }
    Packing {
        x,
        r,
        walls,
        ids,
        cutoff,
        rmax,
    }
}

fn rust_cells<T: Real>(p: &Packing, tess: Tessellation, cell: &mut Cell<T>) -> f64 {
    let x: Vec<Vec3<T>> =
        p.x.iter()
            .map(|v| Vec3::new(T::c(v.x), T::c(v.y), T::c(v.z)))
            .collect();
    let r: Vec<T> = p.r.iter().map(|&v| T::c(v)).collect();
    let walls: Vec<Wall<T>> = p
        .walls
        .iter()
        .map(|w| Wall {
            point: Vec3::new(T::c(w.point.x), T::c(w.point.y), T::c(w.point.z)),
            normal: Vec3::new(T::c(w.normal.x), T::c(w.normal.y), T::c(w.normal.z)),
            velocity: Vec3::ZERO,
        })
        .collect();
    let mut total = 0.0;
    for (i, list) in p.ids.iter().enumerate() {
        cell.compute_with(
            tess,
            x[i],
            r[i],
            list.len(),
            |k| Some((x[list[k] as usize], r[list[k] as usize])),
            &walls,
            T::c(p.cutoff[i]),
        )
        .unwrap();
        total += cell.volume().to_f64();
    }
    total
}

fn c_cells(p: &Packing, options: u32, ws: *mut dc_voronoi_workspace) -> f64 {
    let mut faces = vec![dc_voronoi_face::default(); 512];
    let mut walls = [dc_voronoi_face::default(); 6];
    let mut out = dc_voronoi_cell::default();
    let mut total = 0.0;
    for (i, list) in p.ids.iter().enumerate() {
        // SAFETY: every buffer has the length passed with it.
        unsafe {
            dc_voronoi_cell_compute(
                ws,
                options,
                &p.x[i],
                p.r[i],
                p.x.as_ptr(),
                p.x.len(),
                p.r.as_ptr(),
                p.r.len(),
                list.as_ptr(),
                list.len(),
                p.walls.as_ptr(),
                6,
                p.cutoff[i],
                p.rmax,
                &mut out,
                faces.as_mut_ptr(),
                list.len(),
                walls.as_mut_ptr(),
                6,
            )
        };
        total += out.volume;
    }
    total
}

fn bench(c: &mut Criterion) {
    let mono = packing(false);
    let poly = packing(true);
    let n = mono.x.len() as u64;
    for (name, p, tess) in [
        ("monodisperse", &mono, Tessellation::Voronoi),
        ("polydisperse", &poly, Tessellation::Radical),
    ] {
        let mut cell = Cell::<f64>::new();
        let (mut faces, mut listed) = (0usize, 0usize);
        for (i, list) in p.ids.iter().enumerate() {
            cell.compute_with(
                tess,
                p.x[i],
                p.r[i],
                list.len(),
                |k| Some((p.x[list[k] as usize], p.r[list[k] as usize])),
                &p.walls,
                p.cutoff[i],
            )
            .unwrap();
            faces += cell.face_count();
            listed += list.len();
        }
        eprintln!(
            "{name} packing: {} cells, {:.1} faces and {:.1} listed neighbours per cell",
            p.x.len(),
            faces as f64 / p.x.len() as f64,
            listed as f64 / p.x.len() as f64
        );
    }
    let mut g = c.benchmark_group("voronoi_cell");
    g.throughput(Throughput::Elements(n));
    let mut c64 = Box::new(Cell::<f64>::new());
    let mut c32 = Box::new(Cell::<f32>::new());
    g.bench_function("rust_f64_voronoi", |b| {
        b.iter(|| black_box(rust_cells(&mono, Tessellation::Voronoi, &mut c64)))
    });
    g.bench_function("rust_f64_radical", |b| {
        b.iter(|| black_box(rust_cells(&poly, Tessellation::Radical, &mut c64)))
    });
    g.bench_function("rust_f32_voronoi", |b| {
        b.iter(|| black_box(rust_cells(&mono, Tessellation::Voronoi, &mut c32)))
    });
    let ws = Box::into_raw(Box::new(dc_voronoi_workspace {
        opaque: [0; demcontact_ffi::voronoi::DC_VORONOI_WORKSPACE_WORDS],
    }));
    g.bench_function("c_f64_voronoi_faces", |b| {
        b.iter(|| black_box(c_cells(&mono, DC_VORONOI_PLAIN, ws)))
    });
    g.bench_function("c_f64_radical_faces", |b| {
        b.iter(|| black_box(c_cells(&poly, DC_VORONOI_RADICAL, ws)))
    });
    g.bench_function("c_f64_radical_faces_error_estimate", |b| {
        b.iter(|| {
            black_box(c_cells(
                &poly,
                DC_VORONOI_RADICAL | DC_VORONOI_ERROR_ESTIMATE,
                ws,
            ))
        })
    });
    // The linearised update of every cell, from faces stored once.
    let stored: Vec<(LinearVolume<f64>, Vec<Face<f64>>)> = poly
        .ids
        .iter()
        .enumerate()
        .map(|(i, list)| {
            c64.compute_with(
                Tessellation::Radical,
                poly.x[i],
                poly.r[i],
                list.len(),
                |k| Some((poly.x[list[k] as usize], poly.r[list[k] as usize])),
                &poly.walls,
                poly.cutoff[i],
            )
            .unwrap();
            c64.compute_error_weights();
            (LinearVolume::new(&c64), c64.faces().collect())
        })
        .collect();
    let dx: Vec<Vec3<f64>> = (0..poly.x.len())
        .map(|k| Vec3::new(1e-4 * (k % 7) as f64, -1e-4 * (k % 5) as f64, 2e-5))
        .collect();
    g.bench_function("linear_update_f64", |b| {
        b.iter(|| {
            let mut total = 0.0;
            for (i, (lin, faces)) in stored.iter().enumerate() {
                let partners = faces.iter().map(|f| {
                    let d = match f.source {
                        FaceSource::Neighbour(k) => dx[poly.ids[i][k] as usize],
                        _ => Vec3::ZERO,
                    };
                    (f.partner(Tessellation::Radical), d, 0.0)
                });
                let p = lin.predict(dx[i], 0.0, partners);
                total += p.volume + p.error;
            }
            black_box(total)
        })
    });
    g.finish();
    // SAFETY: made by Box::into_raw above, not used after.
    drop(unsafe { Box::from_raw(ws) });
}

criterion_group!(benches, bench);
criterion_main!(benches);
