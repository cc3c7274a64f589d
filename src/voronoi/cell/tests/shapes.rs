//! Known cells: cubic, fcc and bcc lattices, jittered lattices, random
//! packings that tile their box, polygon corner counts.

use super::*;

fn cube_lattice<T: Real>(tol: f64, r: f64, c: [f64; 3]) {
    let mut cell = Cell::<T>::new();
    let nb = cubic::<T>(r, c);
    for tess in [Tessellation::Voronoi, Tessellation::Radical] {
        let radii = std::vec![T::c(r); nb.len()];
        cell.compute(
            tess,
            v(c[0], c[1], c[2]),
            T::c(r),
            &nb,
            &radii,
            &[],
            T::c(4.0 * r),
        )
        .unwrap();
        assert!(
            close(cell.volume().to_f64(), 8.0 * r * r * r, tol),
            "{:?}",
            cell.volume()
        );
        assert_eq!(cell.face_count(), 6);
        assert_eq!(cell.degenerate_cuts(), 0);
        assert!(close(cell.surface_area().to_f64(), 24.0 * r * r, tol));
        for f in cell.faces() {
            let FaceSource::Neighbour(k) = f.source else {
                panic!("{:?}", f.source)
            };
            assert!(close(f.area.to_f64(), 4.0 * r * r, tol));
            // Face-sharing neighbours are the six at distance 2 r.
            let d = (nb[k] - v(c[0], c[1], c[2])).norm().to_f64();
            assert!(close(d, 2.0 * r, tol));
            assert!(close(f.distance.to_f64(), r, tol));
            let expect = f.normal * T::c(r);
            assert!((f.centroid - expect).norm().to_f64() < tol * r);
            assert_eq!(f.vertices, 4);
        }
        check_structure(&cell, 1e-5);
        assert!(close(
            cell.max_vertex_distance().to_f64(),
            3f64.sqrt() * r,
            tol
        ));
        assert!(!cell.touches_bound());
        // Security distance 2 sqrt(3) r < 4 r: complete.
        assert!(cell.is_complete(T::c(r)));
    }
}

// Small particles far from the origin: the coordinates are exactly
// representable, so the differences are exact and the error is the
// kernel's, relative to the cell size, not to the position.
const SMALL: f64 = 1.0 / 8192.0;

#[test]
fn cube_lattice_f64() {
    cube_lattice::<f64>(1e-14, 1.0, [0.0; 3]);
    cube_lattice::<f64>(1e-14, SMALL, [0.25, -2.0, 5.0]);
    cube_lattice::<f64>(1e-14, 1e-9, [0.0; 3]);
}

#[test]
fn cube_lattice_f32() {
    cube_lattice::<f32>(2e-6, 1.0, [0.0; 3]);
    cube_lattice::<f32>(2e-6, SMALL, [1.0 / 128.0, 0.0, -1.0 / 128.0]);
    // SI scale without overflow or underflow: 1 um and 1 km cells.
    cube_lattice::<f32>(2e-6, 1e-6, [0.0; 3]);
    cube_lattice::<f32>(2e-6, 1e3, [0.0; 3]);
}

fn fcc_bcc<T: Real>(tol: f64) {
    let a = 1.3;
    let mut cell = Cell::<T>::new();
    // fcc: cubic cell of side a, 4 sites; neighbours up to two shells.
    let mut fcc = Vec::new();
    let mut bcc = Vec::new();
    for i in -2i32..=2 {
        for j in -2i32..=2 {
            for k in -2i32..=2 {
                let (x, y, z) = (i as f64 * a / 2.0, j as f64 * a / 2.0, k as f64 * a / 2.0);
                if (i, j, k) != (0, 0, 0) && (i + j + k) % 2 == 0 {
                    fcc.push(v::<T>(x, y, z));
                }
                let same = (i % 2 == 0) == (j % 2 == 0) && (j % 2 == 0) == (k % 2 == 0);
                if (i, j, k) != (0, 0, 0) && same {
                    bcc.push(v::<T>(x, y, z));
                }
            }
        }
    }
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::ZERO,
        &fcc,
        &[],
        &[],
        T::c(2.0 * a),
    )
    .unwrap();
    // Rhombic dodecahedron: V = a^3 / 4, 12 rhombi of area sqrt(2) a^2 / 8.
    assert!(close(cell.volume().to_f64(), a * a * a / 4.0, tol));
    assert_eq!(cell.face_count(), 12);
    for f in cell.faces() {
        assert!(close(f.area.to_f64(), 2f64.sqrt() * a * a / 8.0, tol));
    }
    check_structure(&cell, 1e-5);
    assert!(cell.is_complete(T::ZERO));
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::ZERO,
        &bcc,
        &[],
        &[],
        T::c(2.0 * a),
    )
    .unwrap();
    // Truncated octahedron: V = a^3 / 2, 6 squares a^2 / 8 and 8
    // hexagons 3 sqrt(3) a^2 / 16.
    assert!(close(cell.volume().to_f64(), a * a * a / 2.0, tol));
    assert_eq!(cell.face_count(), 14);
    let (mut squares, mut hexagons) = (0, 0);
    for f in cell.faces() {
        if f.vertices == 4 {
            squares += 1;
            assert!(close(f.area.to_f64(), a * a / 8.0, tol));
        } else {
            hexagons += 1;
            assert_eq!(f.vertices, 6);
            assert!(close(
                f.area.to_f64(),
                3.0 * 3f64.sqrt() * a * a / 16.0,
                tol
            ));
        }
    }
    assert_eq!((squares, hexagons), (6, 8));
    check_structure(&cell, 1e-5);
    assert_eq!(cell.degenerate_cuts(), 0);
}

#[test]
fn fcc_bcc_f64() {
    fcc_bcc::<f64>(1e-14);
}

#[test]
fn fcc_bcc_f32() {
    fcc_bcc::<f32>(2e-6);
}

fn tiles_box<T: Real>(tess: Tessellation, poly: bool, tol: f64, area_tol: f64) {
    let sc = random_scene(7, 120, poly);
    let mut cell = Cell::<T>::new();
    let n = sc.centres.len();
    let mut total = 0.0;
    let mut areas = std::vec![std::vec![0.0f64; n]; n];
    for i in 0..n {
        let ids = scene_cell(&mut cell, &sc, i, tess, None);
        assert!(!cell.touches_bound());
        assert_eq!(cell.degenerate_cuts(), 0);
        check_structure(&cell, 1e-5);
        total += cell.volume().to_f64();
        let mut sum = Vec3::<f64>::ZERO;
        for f in cell.faces() {
            let nf = Vec3::new(
                f.normal.x.to_f64(),
                f.normal.y.to_f64(),
                f.normal.z.to_f64(),
            );
            sum += nf * f.area.to_f64();
            if let FaceSource::Neighbour(k) = f.source {
                areas[i][ids[k]] = f.area.to_f64();
            }
        }
        // A closed surface: sum of A n vanishes.
        assert!(sum.norm() <= area_tol * cell.surface_area().to_f64());
    }
    let vbox = (0..3).map(|k| sc.hi[k] - sc.lo[k]).product::<f64>();
    assert!(close(total, vbox, tol), "sum {total} box {vbox}");
    // The face between i and j has one area seen from both sides.
    for i in 0..n {
        for j in 0..i {
            assert!((areas[i][j] - areas[j][i]).abs() <= area_tol, "{i} {j}");
        }
    }
}

#[test]
fn random_cells_tile_the_box_f64() {
    tiles_box::<f64>(Tessellation::Voronoi, false, 1e-13, 1e-13);
    tiles_box::<f64>(Tessellation::Radical, true, 1e-13, 1e-13);
}

#[test]
fn random_cells_tile_the_box_f32() {
    tiles_box::<f32>(Tessellation::Voronoi, false, 1e-5, 2e-5);
    tiles_box::<f32>(Tessellation::Radical, true, 1e-5, 2e-5);
}

/// Jittered lattices: every vertex of the exact lattice is shared by 4
/// (fcc: 6) or 8 (cubic) cells, so nearly every cut is nearly
/// degenerate.
fn jittered_lattices<T: Real>(tol: f64) {
    let mut cell = Cell::<T>::new();
    for (lattice, jitter) in [
        (0, 0.0),
        (0, 1e-15),
        (0, 1e-12),
        (0, 1e-9),
        (1, 0.0),
        (1, 1e-13),
        (1, 1e-7),
    ] {
        let mut rng = Rng(17 + lattice);
        let mut pts = Vec::new();
        let m = 5;
        for i in 0..m {
            for j in 0..m {
                for k in 0..m {
                    if lattice == 1 && (i + j + k) % 2 == 1 {
                        continue;
                    }
                    let mut p = [i as f64 + 0.5, j as f64 + 0.5, k as f64 + 0.5];
                    for c in p.iter_mut() {
                        *c += jitter * (rng.uniform() - 0.5);
                    }
                    pts.push(p);
                }
            }
        }
        let walls = box_walls::<T>([0.0; 3], [m as f64; 3]);
        let all: Vec<Vec3<T>> = pts.iter().map(|p| v(p[0], p[1], p[2])).collect();
        let mut total = 0.0;
        let mut areas = std::vec![std::vec![0.0f64; pts.len()]; pts.len()];
        for (i, p) in all.iter().enumerate() {
            cell.compute(
                Tessellation::Voronoi,
                *p,
                T::ZERO,
                &all,
                &[],
                &walls,
                T::c(3.0),
            )
            .unwrap();
            assert_eq!(
                cell.degenerate_cuts(),
                0,
                "lattice {lattice} jitter {jitter}"
            );
            check_structure(&cell, 1e-5);
            total += cell.volume().to_f64();
            for f in cell.faces() {
                if let FaceSource::Neighbour(k) = f.source {
                    areas[i][k] = f.area.to_f64();
                }
            }
        }
        let vbox = (m * m * m) as f64;
        assert!(
            close(total, vbox, tol),
            "lattice {lattice} jitter {jitter}: {total}"
        );
        for i in 0..pts.len() {
            for j in 0..i {
                assert!((areas[i][j] - areas[j][i]).abs() <= tol * 10.0, "{i} {j}");
            }
        }
    }
}

#[test]
fn jittered_lattices_f64() {
    jittered_lattices::<f64>(1e-13);
}

#[test]
fn jittered_lattices_f32() {
    jittered_lattices::<f32>(1e-5);
}

/// The polygon vertex counts of lattice cells whose vertices are shared
/// by more than three faces: the rhombi of the fcc cell have 4 corners
/// (6 vertices meet 4 faces there), the cube of the cubic lattice with
/// its 26 neighbours 4, the bcc cell's squares 4 and hexagons 6.
fn polygon_vertices<T: Real>() {
    let a = 1.3;
    let mut fcc = Vec::new();
    for i in -2i32..=2 {
        for j in -2i32..=2 {
            for k in -2i32..=2 {
                if (i, j, k) != (0, 0, 0) && (i + j + k) % 2 == 0 {
                    let h = a / 2.0;
                    fcc.push(v::<T>(i as f64 * h, j as f64 * h, k as f64 * h));
                }
            }
        }
    }
    let mut cell = Cell::<T>::new();
    for cutoff in [2.0 * a, 1.1 * a, 40.0 * a] {
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::ZERO,
            &fcc,
            &[],
            &[],
            T::c(cutoff),
        )
        .unwrap();
        assert_eq!(cell.face_count(), 12);
        for f in cell.faces() {
            assert_eq!(f.vertices, 4, "fcc rhombus, cutoff {cutoff}");
        }
    }
    // Cubic lattice with 26 neighbours: the edge and corner neighbours'
    // planes touch the cube along its edges and at its corners.
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::ZERO,
        &cubic::<T>(0.5, [0.0; 3]),
        &[],
        &[],
        T::c(2.0),
    )
    .unwrap();
    assert_eq!(cell.face_count(), 6);
    assert!(cell.faces().all(|f| f.vertices == 4));
}

#[test]
fn polygon_vertex_counts_f64() {
    polygon_vertices::<f64>();
}

#[test]
fn polygon_vertex_counts_f32() {
    polygon_vertices::<f32>();
}
