//! Robustness: input order and duplicates, degenerate configurations,
//! repaired classifications, extreme radii and cutoffs, repeated inputs
//! beyond the sorted set.

use super::*;

fn order_and_duplicates<T: Real>() {
    let sc = random_scene(11, 60, true);
    let mut a = Cell::<T>::new();
    let mut b = Cell::<T>::new();
    let n = sc.centres.len();
    let mut rng = Rng(5);
    for i in 0..n {
        let ids_a = scene_cell(&mut a, &sc, i, Tessellation::Radical, None);
        // A shuffled list with every neighbour listed twice.
        let mut order: Vec<usize> = (0..n).chain(0..n).collect();
        for k in (1..order.len()).rev() {
            order.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
        }
        let ids_b = scene_cell(&mut b, &sc, i, Tessellation::Radical, Some(&order));
        // Bitwise the same volume and faces.
        assert_eq!(a.volume(), b.volume());
        assert_eq!(a.face_count(), b.face_count());
        let mut fa: Vec<(usize, T)> = a
            .faces()
            .filter_map(|f| match f.source {
                FaceSource::Neighbour(k) => Some((ids_a[k], f.area)),
                _ => None,
            })
            .collect();
        let mut fb: Vec<(usize, T)> = b
            .faces()
            .filter_map(|f| match f.source {
                FaceSource::Neighbour(k) => Some((ids_b[k], f.area)),
                _ => None,
            })
            .collect();
        fa.sort_by_key(|x| x.0);
        fb.sort_by_key(|x| x.0);
        assert_eq!(fa, fb);
        // Of two copies, the one listed first has the face.
        for f in b.faces() {
            if let FaceSource::Neighbour(k) = f.source {
                let first = ids_b.iter().position(|&j| j == ids_b[k]).unwrap();
                assert_eq!(first, k);
            }
        }
    }
}

#[test]
fn order_and_duplicate_independence_f64() {
    order_and_duplicates::<f64>();
}

#[test]
fn order_and_duplicate_independence_f32() {
    order_and_duplicates::<f32>();
}

fn degenerate<T: Real>(tol: f64) {
    let r = 0.5;
    let mut cell = Cell::<T>::new();
    let nb = cubic::<T>(r, [0.0; 3]);
    // A wall on the plane of the +x face, a wall touching the particle on
    // the other side... the bisectors and the walls coincide.
    let walls = [
        wall::<T>([r, 0.0, 0.0], [-1.0, 0.0, 0.0]),
        wall::<T>([0.0, -r, 0.0], [0.0, 1.0, 0.0]),
    ];
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::c(r),
        &nb,
        &[],
        &walls,
        T::c(2.0),
    )
    .unwrap();
    assert!(close(cell.volume().to_f64(), 1.0, tol));
    assert_eq!(cell.face_count(), 6);
    assert_eq!(cell.degenerate_cuts(), 0);
    // A wall tilted by 1e-12 (f64) / 1e-6 (f32) against a face plane: the
    // volume changes by less than the tilt.
    let eps = if tol < 1e-10 { 1e-12 } else { 1e-6 };
    let tilted = [wall::<T>([r, 0.0, 0.0], [-1.0, eps, 0.0])];
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::c(r),
        &nb,
        &[],
        &tilted,
        T::c(2.0),
    )
    .unwrap();
    assert!((cell.volume().to_f64() - 1.0).abs() <= 4.0 * eps + tol);
    check_structure(&cell, 1e-5);
    // Neighbours whose planes are nearly those of the faces.
    let mut near = nb.clone();
    for k in 0..6 {
        let mut p = [0.0; 3];
        p[k / 2] = if k % 2 == 0 { 2.0 * r } else { -2.0 * r };
        p[(k / 2 + 1) % 3] += eps * (k as f64 + 1.0);
        near.push(v(p[0], p[1], p[2]));
    }
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        T::c(r),
        &near,
        &[],
        &[],
        T::c(2.0),
    )
    .unwrap();
    assert!((cell.volume().to_f64() - 1.0).abs() <= 8.0 * eps + tol);
    check_structure(&cell, 1e-5);
    assert_eq!(cell.degenerate_cuts(), 0);
    // Particle touching a wall, walls through vertices and edges.
    let with_walls = |cell: &mut Cell<T>, walls: &[Wall<T>]| {
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::c(r),
            &nb,
            &[],
            walls,
            T::c(2.0),
        )
        .unwrap();
    };
    with_walls(
        &mut cell,
        &[
            wall::<T>([0.0, 0.0, -r], [0.0, 0.0, 1.0]),
            wall::<T>([r, r, 0.0], [-1.0, -1.0, 0.0]),
            wall::<T>([r, r, r], [-1.0, -1.0, -1.0]),
        ],
    );
    assert!(close(cell.volume().to_f64(), 1.0, tol));
    assert_eq!(cell.face_count(), 6);
    // A wall cutting the cube in half through the centre; the particle's
    // centre on the wall.
    with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])]);
    assert!(close(cell.volume().to_f64(), 0.5, tol));
    // Centre outside the wall: the cell is what lies inside.
    with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.25], [0.0, 0.0, 1.0])]);
    assert!(close(cell.volume().to_f64(), 0.25, tol));
    with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.5], [0.0, 0.0, 1.0])]);
    assert_eq!(cell.volume(), T::ZERO);
    with_walls(&mut cell, &[wall::<T>([0.0, 0.0, 0.7], [0.0, 0.0, 1.0])]);
    assert!(cell.is_empty());
    assert_eq!(cell.volume(), T::ZERO);
    assert_eq!(cell.faces().count(), 0);
    // The particle itself in its neighbour list is ignored; a larger
    // coincident radical neighbour empties the cell, a smaller one is
    // ignored.
    let mut with_self = nb.clone();
    with_self.push(Vec3::ZERO);
    let mut radii = std::vec![T::c(r); with_self.len()];
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        T::c(r),
        &with_self,
        &radii,
        &[],
        T::c(2.0),
    )
    .unwrap();
    assert!(close(cell.volume().to_f64(), 1.0, tol));
    radii[26] = T::c(2.0 * r);
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        T::c(r),
        &with_self,
        &radii,
        &[],
        T::c(2.0),
    )
    .unwrap();
    assert!(cell.is_empty());
    radii[26] = T::c(0.5 * r);
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        T::c(r),
        &with_self,
        &radii,
        &[],
        T::c(2.0),
    )
    .unwrap();
    assert!(close(cell.volume().to_f64(), 1.0, tol));
    // A big neighbour engulfing a small particle: the radical plane lies
    // behind the centre; the cell is empty.
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        T::c(0.1),
        &[v(0.3, 0.0, 0.0)],
        &[T::c(1.0)],
        &box_walls::<T>([-1.0; 3], [1.0; 3]),
        T::c(2.0),
    )
    .unwrap();
    assert!(cell.is_empty());
    // Behind the centre but not engulfing: h = (0.09 + 0.01 - 0.16) / 0.6
    // = -0.1; the cell is the slab [-1, -0.1] of the box.
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        T::c(0.1),
        &[v(0.3, 0.0, 0.0)],
        &[T::c(0.4)],
        &box_walls::<T>([-1.0; 3], [1.0; 3]),
        T::c(2.0),
    )
    .unwrap();
    assert!(close(cell.volume().to_f64(), 4.0 * 0.9, tol));
    for f in cell.faces() {
        assert!(f.area.to_f64().is_finite() && f.centroid.is_finite());
    }
}

#[test]
fn degenerate_f64() {
    degenerate::<f64>(1e-14);
}

#[test]
fn degenerate_f32() {
    degenerate::<f32>(2e-6);
}

#[test]
fn inconsistent_classification_is_repaired() {
    // Rounding could classify the cube's six vertices other than two
    // opposite corners as outside: the kept set is then two pieces and
    // the boundary two cycles. The cut keeps the piece with the
    // innermost vertex and removes the other; the result is still a
    // closed polyhedron.
    let mut cell = Cell::<f64>::new();
    cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &[], &[], &[], 1.0)
        .unwrap();
    cell.init_cube();
    let n = Vec3::new(1.0, 1.0, 1.0) * (1.0 / 3f64.sqrt());
    let pl = Plane {
        n,
        h: 0.0,
        d: 0.0,
        r: 0.0,
        source: 0,
        degree: 0,
        corners: 0,
    };
    for t in 0..8 {
        let s = match t {
            0 => -1.0,
            7 => -0.5,
            _ => 1e-3 * (t as f64),
        };
        cell.s.set(t, s);
    }
    cell.apply(&pl, 6).unwrap();
    assert_eq!(cell.degenerate_cuts(), 0);
    cell.finish();
    // Vertex 7 (+,+,+) went with the removed set: what remains is the
    // corner tetrahedron-like piece at (-,-,-) plus the new face.
    assert_eq!(cell.vertex_count(), 2 * cell.face_count() - 4);
    check_topology(&cell);
    assert!(cell.volume() > 0.0 && cell.volume() < 8.0);
    assert!(cell.vertices().all(|p| p.x < 0.9 || p.y < 0.9 || p.z < 0.9));
}

#[test]
fn extreme_radii_stay_ordered() {
    // Radii far beyond the cutoff's scale (their squares overflow f32 in
    // units of the cutoff): equal ones still give the bisector, a larger
    // coincident one still empties the cell; nothing is NaN.
    // 3e38 / 0.5 overflows f32.
    let mut cell = Cell::<f32>::new();
    let nb: Vec<Vec3<f32>> = cubic::<f32>(0.125, [0.0; 3]);
    let big = 3e38f32;
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        big,
        &nb,
        &std::vec![big; 26],
        &[],
        0.5,
    )
    .unwrap();
    assert!((cell.volume() - 0.015625).abs() < 1e-7, "{}", cell.volume());
    assert_eq!(cell.face_count(), 6);
    let mut radii = std::vec![0.125f32; 26];
    radii[0] = big;
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        0.125,
        &nb,
        &radii,
        &[],
        0.5,
    )
    .unwrap();
    assert!(cell.is_empty());
}

/// A cutoff far larger than the cell: the cell must still be the true
/// one to the precision of an ordinary cutoff, or be reported
/// incomplete; never a wrong cell reported complete. Up to the cutoffs
/// `exact` the cell must be complete; beyond (where the squared
/// distances in units of the cutoff underflow) it may be incomplete.
fn huge_cutoffs<T: Real>(tol: f64, cutoffs: &[f64], exact: f64) {
    let six: Vec<Vec3<T>> = cubic::<T>(0.5, [0.0; 3])
        .into_iter()
        .filter(|p| p.norm().to_f64() < 1.1)
        .collect();
    // The same cell shifted off the origin and rotated a little, so
    // that no coordinate is exact.
    let sc = random_scene(21, 80, true);
    let mut cell = Cell::<T>::new();
    let mut reference = Cell::<T>::new();
    for &cutoff in cutoffs {
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            T::c(0.5),
            &six,
            &[],
            &[],
            T::c(cutoff),
        )
        .unwrap();
        assert!(
            !cell.is_complete(T::c(0.5)) || close(cell.volume().to_f64(), 1.0, tol),
            "cutoff {cutoff}: complete with V = {}",
            cell.volume().to_f64()
        );
        assert!(
            cell.is_complete(T::c(0.5)) || cutoff > exact,
            "cutoff {cutoff}: incomplete"
        );
        assert!(!cell.is_complete(T::c(0.5)) || cell.faces().all(|f| f.vertices == 4));
        assert_eq!(cell.cutoff().to_f64(), T::c(cutoff).to_f64());
        for i in [3usize, 17, 40] {
            scene_cell(&mut reference, &sc, i, Tessellation::Radical, None);
            let v_ref = reference.volume().to_f64();
            let ids: Vec<usize> = (0..sc.centres.len()).filter(|&j| j != i).collect();
            let c: Vec<Vec3<T>> = ids
                .iter()
                .map(|&j| v(sc.centres[j][0], sc.centres[j][1], sc.centres[j][2]))
                .collect();
            let r: Vec<T> = ids.iter().map(|&j| T::c(sc.radii[j])).collect();
            let p = sc.centres[i];
            cell.compute(
                Tessellation::Radical,
                v(p[0], p[1], p[2]),
                T::c(sc.radii[i]),
                &c,
                &r,
                &box_walls::<T>(sc.lo, sc.hi),
                T::c(cutoff),
            )
            .unwrap();
            assert!(
                !cell.is_complete(T::c(0.25)) || close(cell.volume().to_f64(), v_ref, tol),
                "cutoff {cutoff}, cell {i}: complete with V = {} against {v_ref}",
                cell.volume().to_f64()
            );
            assert!(
                cell.is_complete(T::c(0.25)) || cutoff > exact,
                "cutoff {cutoff}: incomplete"
            );
        }
    }
}

#[test]
fn huge_cutoffs_f64() {
    huge_cutoffs::<f64>(1e-13, &[10.0, 1e3, 1e6, 1e13, 1e30, 1e60, 1e100], 1e100);
}

#[test]
fn huge_cutoffs_f32() {
    huge_cutoffs::<f32>(2e-5, &[10.0, 1e2, 1e4, 1e6, 1e9, 5e11], 5e11);
}

/// Every neighbour listed many times, so that more than 256 candidates
/// reach the starting cube: the same cell and faces as the list without
/// repeats, and no face of zero area.
fn repeated<T: Real>() {
    let sc = random_scene(13, 60, true);
    let mut a = Cell::<T>::new();
    let mut b = Cell::<T>::new();
    let n = sc.centres.len();
    let mut rng = Rng(9);
    for i in 0..n {
        let ids_a = scene_cell(&mut a, &sc, i, Tessellation::Radical, None);
        let mut order: Vec<usize> = (0..12).flat_map(|_| 0..n).collect();
        for k in (1..order.len()).rev() {
            order.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
        }
        let ids_b = scene_cell(&mut b, &sc, i, Tessellation::Radical, Some(&order));
        let s = b.surface_area().to_f64();
        for f in b.faces() {
            assert!(
                f.area.to_f64() > 1e-12 * s,
                "cell {i}: face {f:?} of S = {s}"
            );
        }
        assert_eq!(a.volume(), b.volume(), "cell {i}");
        assert_eq!(a.face_count(), b.face_count(), "cell {i}");
        let key = |ids: &[usize], f: Face<T>| match f.source {
            FaceSource::Neighbour(k) => (0, ids[k], f.area.to_f64().to_bits()),
            FaceSource::Wall(k) => (1, k, f.area.to_f64().to_bits()),
            FaceSource::Bound => (2, 0, f.area.to_f64().to_bits()),
        };
        let mut fa: Vec<_> = a.faces().map(|f| key(&ids_a, f)).collect();
        let mut fb: Vec<_> = b.faces().map(|f| key(&ids_b, f)).collect();
        fa.sort();
        fb.sort();
        assert_eq!(fa, fb, "cell {i}");
    }
}

#[test]
fn repeated_neighbours_beyond_the_sorted_set_f64() {
    repeated::<f64>();
}

#[test]
fn repeated_neighbours_beyond_the_sorted_set_f32() {
    repeated::<f32>();
}
