//! Cost of one particle's Voronoi / radical cell, from Rust and through the
//! C ABI, in f64 and f32, and of the linearised volume update.
//!
//! Packing: 936 spheres (radius 0.5) on a face-centred cubic lattice at
//! packing fraction 0.60, every centre moved at random by up to 0.1, in a
//! walled box (12.8 faces per cell); the polydisperse case draws radii
//! uniformly in [0.25, 0.5] (radical planes). Each particle gets the neighbours within
//! `1.6 (R_i + R_max)`, widened until its cell is complete. One iteration
//! computes every cell; criterion's time per element is the cost per cell.
//! The comparison with voro++ on jammed and random packings is timed in
//! `ffi-tests/voro/compare.cpp` (`docs/VORONOI.md`).
//!
//! Run: `cargo bench -p demcontact-perf --bench voronoi`. The packing is
//! `demcontact_perf::voronoi::Packing::with_top_layer(6, _)`.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use demcontact::voronoi::Cell;
use demcontact::{Real, Vec3};
use demcontact_ffi::voronoi::{
    dc_voronoi_cell, dc_voronoi_cell_compute, dc_voronoi_face, dc_voronoi_workspace,
    DC_VORONOI_ERROR_ESTIMATE, DC_VORONOI_PLAIN, DC_VORONOI_RADICAL,
};
use demcontact_perf::voronoi::Packing;

/// Every cell of `p` from Rust in precision `T` (the packing converted to
/// `T` first, inside the timed loop); the summed volume.
fn rust_cells<T: Real>(p: &Packing, cell: &mut Cell<T>) -> f64 {
    let (x, r, walls) = p.arrays::<T>();
    let mut total = 0.0;
    for i in 0..p.x.len() {
        p.cell_in(i, &x, &r, &walls, cell).unwrap();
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
    let mono = Packing::with_top_layer(6, false);
    let poly = Packing::with_top_layer(6, true);
    let n = mono.x.len() as u64;
    for (name, p) in [("monodisperse", &mono), ("polydisperse", &poly)] {
        let mut cell = Cell::<f64>::new();
        let (mut faces, mut listed) = (0usize, 0usize);
        for (i, list) in p.ids.iter().enumerate() {
            p.cell(i, &mut cell).unwrap();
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
        b.iter(|| black_box(rust_cells(&mono, &mut c64)))
    });
    g.bench_function("rust_f64_radical", |b| {
        b.iter(|| black_box(rust_cells(&poly, &mut c64)))
    });
    g.bench_function("rust_f32_voronoi", |b| {
        b.iter(|| black_box(rust_cells(&mono, &mut c32)))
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
    let stored = poly.linear_models();
    let dx: Vec<Vec3<f64>> = (0..poly.x.len())
        .map(|k| Vec3::new(1e-4 * (k % 7) as f64, -1e-4 * (k % 5) as f64, 2e-5))
        .collect();
    g.bench_function("linear_update_f64", |b| {
        b.iter(|| black_box(poly.predict_all(&stored, &dx)))
    });
    g.finish();
    // SAFETY: made by Box::into_raw above, not used after.
    drop(unsafe { Box::from_raw(ws) });
}

criterion_group!(benches, bench);
criterion_main!(benches);
