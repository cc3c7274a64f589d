//! Limits: the starting cube and completeness, errors, capacities, more
//! candidates than the sorted set holds.

use super::*;

#[test]
fn bound_and_completeness() {
    let mut cell = Cell::<f64>::new();
    // Alone: the cube of half-width cutoff, not complete.
    cell.compute(
        Tessellation::Voronoi,
        v(1.0, 2.0, 3.0),
        0.5,
        &[],
        &[],
        &[],
        1.5,
    )
    .unwrap();
    assert!(close(cell.volume(), 27.0, 1e-14));
    assert!(cell.touches_bound());
    assert!(!cell.is_complete(0.5));
    assert!(cell.faces().all(|f| f.source == FaceSource::Bound));
    // The six face neighbours of the cubic lattice only: a cube of side
    // 1, r_max = sqrt(3)/2, security distance sqrt(3) < 2.
    let six: Vec<Vec3<f64>> = cubic::<f64>(0.5, [0.0; 3])
        .into_iter()
        .filter(|p| p.norm() < 1.1)
        .collect();
    assert_eq!(six.len(), 6);
    cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &six, &[], &[], 2.0)
        .unwrap();
    assert!(close(cell.volume(), 1.0, 1e-14));
    assert!(close(cell.security_distance(0.5), 3f64.sqrt(), 1e-14));
    assert!(cell.is_complete(0.5));
    // With a cutoff below the security distance it is not.
    cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &six, &[], &[], 1.5)
        .unwrap();
    assert!(!cell.is_complete(0.5));
    // Radical: larger unlisted particles need a longer list.
    cell.compute(
        Tessellation::Radical,
        Vec3::ZERO,
        0.5,
        &six,
        &[0.5; 6],
        &[],
        2.0,
    )
    .unwrap();
    let r = 3f64.sqrt() / 2.0;
    assert!(close(cell.security_distance(0.5), 2.0 * r, 1e-14));
    let big: f64 = 1.0;
    let expect = r + (r * r + big * big - 0.25).sqrt();
    assert!(close(cell.security_distance(big), expect, 1e-14));
    assert!(!cell.is_complete(big));
}

#[test]
fn errors() {
    let mut cell = Cell::<f64>::new();
    let ok = [v::<f64>(1.0, 0.0, 0.0)];
    assert_eq!(
        cell.compute(
            Tessellation::Voronoi,
            v(f64::NAN, 0.0, 0.0),
            0.5,
            &ok,
            &[],
            &[],
            1.0
        ),
        Err(Error::NonFinite)
    );
    assert!(cell.is_empty());
    assert_eq!(
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            0.5,
            &[v(f64::INFINITY, 0.0, 0.0)],
            &[],
            &[],
            1.0
        ),
        Err(Error::NonFinite)
    );
    assert_eq!(
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            -0.5,
            &ok,
            &[0.5],
            &[],
            1.0
        ),
        Err(Error::OutOfDomain)
    );
    assert_eq!(
        cell.compute(
            Tessellation::Radical,
            Vec3::ZERO,
            0.5,
            &ok,
            &[-0.5],
            &[],
            1.0
        ),
        Err(Error::OutOfDomain)
    );
    assert_eq!(
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &ok, &[], &[], 0.0),
        Err(Error::OutOfDomain)
    );
    // A starting cube whose volume would overflow.
    assert_eq!(
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &ok, &[], &[], 2e102),
        Err(Error::OutOfDomain)
    );
    cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 5e101)
        .unwrap();
    assert!(cell.volume().is_finite() && cell.touches_bound());
    let mut small = Cell::<f32>::new();
    assert_eq!(
        small.compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 1e12),
        Err(Error::OutOfDomain)
    );
    small
        .compute(Tessellation::Voronoi, Vec3::ZERO, 0.5, &[], &[], &[], 8e11)
        .unwrap();
    assert!(small.volume().is_finite() && small.surface_area().is_finite());
    assert_eq!(
        cell.compute(Tessellation::Radical, Vec3::ZERO, 0.5, &ok, &[], &[], 1.0),
        Err(Error::Inconsistent)
    );
    assert_eq!(
        cell.compute(
            Tessellation::Voronoi,
            Vec3::ZERO,
            0.5,
            &ok,
            &[],
            &[wall([0.0; 3], [0.0; 3])],
            1.0
        ),
        Err(Error::OutOfDomain)
    );
    assert_eq!(
        cell.compute_with(
            Tessellation::Voronoi,
            Vec3::ZERO,
            0.5,
            3,
            |_| None,
            &[],
            1.0
        ),
        Err(Error::Inconsistent)
    );
    assert_eq!(cell.volume(), 0.0);
    assert_eq!(cell.faces().count(), 0);
}

#[test]
fn capacity() {
    // 200 neighbours on a sphere: every one would be a face.
    let mut pts = Vec::new();
    let k = 200;
    for i in 0..k {
        let z = 1.0 - 2.0 * (i as f64 + 0.5) / k as f64;
        let t = i as f64 * 2.399_963_229_728_653;
        let s = (1.0 - z * z).sqrt();
        pts.push(v::<f64>(s * t.cos(), s * t.sin(), z));
    }
    let mut cell = Cell::<f64>::new();
    assert_eq!(
        cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &pts, &[], &[], 1.0),
        Err(Error::Capacity)
    );
    assert!(cell.is_empty());
    // 120 fit.
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        0.0,
        &pts[..120],
        &[],
        &[],
        1.0,
    )
    .unwrap();
    assert!(cell.face_count() >= 100, "{}", cell.face_count());
    check_structure(&cell, 1e-9);
}

#[test]
fn many_inputs_beyond_the_sorted_set() {
    // 2000 random neighbours; the nearest 256 are sorted, the rest tried
    // after. The cell must equal the one from the 300 nearest alone.
    let mut rng = Rng(3);
    let mut pts: Vec<Vec3<f64>> = (0..2000)
        .map(|_| {
            v(
                rng.uniform() * 2.0 - 1.0,
                rng.uniform() * 2.0 - 1.0,
                rng.uniform() * 2.0 - 1.0,
            )
        })
        .collect();
    let mut cell = Cell::<f64>::new();
    cell.compute(Tessellation::Voronoi, Vec3::ZERO, 0.0, &pts, &[], &[], 2.0)
        .unwrap();
    let v_all = cell.volume();
    pts.sort_by(|a, b| a.norm().partial_cmp(&b.norm()).unwrap());
    cell.compute(
        Tessellation::Voronoi,
        Vec3::ZERO,
        0.0,
        &pts[..300],
        &[],
        &[],
        2.0,
    )
    .unwrap();
    assert!(close(cell.volume(), v_all, 1e-13));
    assert!(cell.is_complete(0.0));
}
