//! The indexed batch (`dc_model_evaluate_indexed`,
//! `dc_model_evaluate_indexed_walls`) against one single call per contact
//! (`dc_model_evaluate_pair` / `_wall`) on the same data: every classic
//! law combination, both precisions, particles stored in a shuffled order
//! with image shifts, extra pairs that share particles, several steps.

use crate::classic::{classic, prepared, Classic};
use crate::gen::*;
use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{Particle, Wall};
use demcontact::{Real, Vec3};
use demcontact_ffi::indexed::ParticleArrays;
use demcontact_ffi::{CPrecision, Status};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// A host's particle arrays.
struct Host<T> {
    x: Vec<T>,
    v: Vec<T>,
    w: Vec<T>,
    r: Vec<T>,
    m: Vec<T>,
}

impl<T: CPrecision> Host<T> {
    fn new(ps: &[Particle<T>]) -> Self {
        let flat = |f: fn(&Particle<T>) -> Vec3<T>| -> Vec<T> {
            ps.iter()
                .flat_map(|p| {
                    let v = f(p);
                    [v.x, v.y, v.z]
                })
                .collect()
        };
        Host {
            x: flat(|p| p.position),
            v: flat(|p| p.velocity),
            w: flat(|p| p.angular_velocity),
            r: ps.iter().map(|p| p.radius).collect(),
            m: ps.iter().map(|p| p.mass).collect(),
        }
    }
    fn arrays(&self) -> ParticleArrays<T> {
        ParticleArrays {
            count: self.r.len(),
            position: self.x.as_ptr(),
            velocity: self.v.as_ptr(),
            angular_velocity: self.w.as_ptr(),
            radius: self.r.as_ptr(),
            mass: self.m.as_ptr(),
        }
    }
    /// Particle `q` as stored, its position plus `shift`.
    fn particle(&self, q: usize, shift: Vec3<T>) -> Particle<T> {
        let at = |a: &[T]| Vec3::new(a[3 * q], a[3 * q + 1], a[3 * q + 2]);
        Particle {
            position: at(&self.x) + shift,
            velocity: at(&self.v),
            angular_velocity: at(&self.w),
            radius: self.r[q],
            mass: self.m[q],
        }
    }
}

/// Adds `v` to row `q` of `a`.
fn add<T: Real>(a: &mut [T], q: usize, v: Vec3<T>) {
    a[3 * q] += v.x;
    a[3 * q + 1] += v.y;
    a[3 * q + 2] += v.z;
}

/// The pairs of `pairs` stored at shuffled places (`perm`), `j` of each
/// moved by `-shift` and given the image shift `shift`; `extra` pairs of
/// distinct particles added. Several steps: the indexed batch's histories,
/// results and accumulated rows equal the single calls' bit for bit, and
/// the rows are their starting values plus the results summed in pair
/// order.
#[allow(clippy::type_complexity)]
fn indexed_equals_single<T: CPrecision>(
    k: &(Classic, Vec<Pair>, Vec<[f64; 3]>, u64, Vec<(u8, u8)>),
) -> Result<(), TestCaseError> {
    let (c, pairs, shifts, seed, extra) = k;
    let r = pairs.iter().map(|p| p.ri.min(p.rj)).fold(1.0, f64::min);
    let m = prepared::<T>(c, r)?;
    let dt = T::c(c.dt(
        pairs.iter().map(|p| p.effective_mass()).fold(1e9, f64::min),
        r,
    ));
    let n0 = pairs.len();
    let np = 2 * n0;
    // Storage place of body b (0..np): a permutation from the seed.
    let mut perm: Vec<usize> = (0..np).collect();
    let mut s = *seed | 1;
    for q in (1..np).rev() {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        perm.swap(q, (s % (q as u64 + 1)) as usize);
    }
    let mut stored = vec![Particle::<T>::default(); np];
    let mut ij: Vec<u32> = vec![];
    let mut sh: Vec<T> = vec![];
    for (k, p) in pairs.iter().enumerate() {
        let (a, mut b) = p.particles::<T>();
        let shift = Vec3::new(T::c(shifts[k][0]), T::c(shifts[k][1]), T::c(shifts[k][2]));
        b.position -= shift;
        stored[perm[2 * k]] = a;
        stored[perm[2 * k + 1]] = b;
        ij.extend([perm[2 * k] as u32, perm[2 * k + 1] as u32]);
        sh.extend([shift.x, shift.y, shift.z]);
    }
    for &(a, b) in extra {
        let (a, b) = (usize::from(a) % np, usize::from(b) % np);
        if a != b {
            ij.extend([a as u32, b as u32]);
            sh.extend([T::ZERO; 3]);
        }
    }
    let host = Host::new(&stored);
    let n = ij.len() / 2;
    let shift = |k: usize| Vec3::new(sh[3 * k], sh[3 * k + 1], sh[3 * k + 2]);
    let mut h = vec![ContactHistory::<T>::default(); n];
    let mut h1 = h.clone();
    let mut out = vec![ContactForces::<T>::default(); n];
    let start = |q: usize| T::c(q as f64 * 0.25 - 1.0);
    let mut f: Vec<T> = (0..3 * np).map(start).collect();
    let mut t: Vec<T> = (0..3 * np).map(|q| start(q + 7)).collect();
    for step in 0..3 {
        let (mut fe, mut te) = (f.clone(), t.clone());
        let mut bad = usize::MAX;
        // SAFETY: the arrays hold `3 np`, `np`, `2 n`, `3 n`, `n` elements as
        // documented; the outputs are distinct Vecs.
        let s = unsafe {
            T::dc_model_evaluate_indexed(
                &m,
                &host.arrays(),
                ij.as_ptr(),
                sh.as_ptr(),
                n,
                dt,
                h.as_mut_ptr(),
                out.as_mut_ptr(),
                f.as_mut_ptr(),
                t.as_mut_ptr(),
                &mut bad,
            )
        };
        prop_assert_eq!(s, Status::Ok);
        prop_assert_eq!(bad, usize::MAX);
        for k in 0..n {
            let (i, j) = (ij[2 * k] as usize, ij[2 * k + 1] as usize);
            let (a, b) = (host.particle(i, Vec3::ZERO), host.particle(j, shift(k)));
            let mut o = ContactForces::default();
            // SAFETY: live locals and elements.
            let s = unsafe { T::dc_model_evaluate_pair(&m, &a, &b, dt, &mut h1[k], &mut o) };
            prop_assert_eq!(s, Status::Ok);
            prop_assert!(
                o == out[k],
                "step {} pair {}: {:?} vs {:?}",
                step,
                k,
                out[k],
                o
            );
            prop_assert!(h1[k] == h[k], "step {} pair {}", step, k);
            add(&mut fe, i, o.force);
            add(&mut fe, j, -o.force);
            add(&mut te, i, o.torque_i);
            add(&mut te, j, o.torque_j);
        }
        prop_assert!(fe == f && te == t, "step {}: accumulated rows", step);
    }
    // The same without any output but the histories.
    let mut h2 = h1.clone();
    let mut h3 = h1.clone();
    // SAFETY: as above, with NULL outputs.
    let s = unsafe {
        T::dc_model_evaluate_indexed(
            &m,
            &host.arrays(),
            ij.as_ptr(),
            sh.as_ptr(),
            n,
            dt,
            h2.as_mut_ptr(),
            core::ptr::null_mut(),
            core::ptr::null_mut(),
            core::ptr::null_mut(),
            core::ptr::null_mut(),
        )
    };
    prop_assert_eq!(s, Status::Ok);
    for k in 0..n {
        let (i, j) = (ij[2 * k] as usize, ij[2 * k + 1] as usize);
        let (a, b) = (host.particle(i, Vec3::ZERO), host.particle(j, shift(k)));
        let mut o = ContactForces::default();
        // SAFETY: live locals and elements.
        let s = unsafe { T::dc_model_evaluate_pair(&m, &a, &b, dt, &mut h3[k], &mut o) };
        prop_assert_eq!(s, Status::Ok);
    }
    prop_assert!(h2 == h3);
    Ok(())
}
property!(
    indexed_equals_single_calls,
    (
        classic(),
        prop::collection::vec(pair(Gap::Any), 1..8),
        prop::collection::vec(vector(1.0), 8),
        any::<u64>(),
        prop::collection::vec(any::<(u8, u8)>(), 0..8)
    ),
    indexed_equals_single
);

/// The indexed wall batch against one `dc_model_evaluate_wall` per
/// contact, with one shared wall and with one wall per contact: results,
/// histories and accumulated rows bit for bit.
fn indexed_walls_equal_single<T: CPrecision>(
    k: &(Classic, Vec<Pair>, [f64; 3], Vec<u8>),
) -> Result<(), TestCaseError> {
    let (c, pairs, normal, order) = k;
    let r = pairs.iter().map(|p| p.ri).fold(1.0, f64::min);
    let m = prepared::<T>(c, r)?;
    let dt = T::c(c.dt(pairs.iter().map(|p| p.mi).fold(1e9, f64::min), r));
    let ps: Vec<Particle<T>> = pairs.iter().map(|p| p.particles::<T>().0).collect();
    let np = ps.len();
    let host = Host::new(&ps);
    // Particle b of each pair gives a wall through its centre, touching i
    // or not as the pair does (normal from j to i).
    let per: Vec<Wall<T>> = pairs
        .iter()
        .map(|p| {
            let (a, b) = p.particles::<T>();
            Wall {
                point: b.position,
                normal: a.position - b.position,
                velocity: b.velocity,
            }
        })
        .collect();
    let shared = Wall {
        point: ps[0].position,
        normal: Vec3::new(T::c(normal[0]), T::c(normal[1]), T::c(normal[2])),
        velocity: Vec3::ZERO,
    };
    let idx: Vec<u32> = order.iter().map(|&q| u32::from(q) % np as u32).collect();
    let n = idx.len();
    for (walls, n_walls) in [
        (vec![shared], 1),
        (idx.iter().map(|&q| per[q as usize]).collect(), n),
    ] {
        let mut h = vec![ContactHistory::<T>::default(); n];
        let mut h1 = h.clone();
        let mut out = vec![ContactForces::<T>::default(); n];
        let mut f: Vec<T> = vec![T::ZERO; 3 * np];
        let mut t: Vec<T> = vec![T::ZERO; 3 * np];
        for _ in 0..2 {
            let (mut fe, mut te) = (f.clone(), t.clone());
            // SAFETY: the arrays hold their documented lengths; `walls`
            // `n_walls`; the outputs are distinct Vecs.
            let s = unsafe {
                T::dc_model_evaluate_indexed_walls(
                    &m,
                    &host.arrays(),
                    idx.as_ptr(),
                    walls.as_ptr(),
                    n_walls,
                    n,
                    dt,
                    h.as_mut_ptr(),
                    out.as_mut_ptr(),
                    f.as_mut_ptr(),
                    t.as_mut_ptr(),
                    core::ptr::null_mut(),
                )
            };
            if n_walls == 1 && n > 0 && walls[0].normal == Vec3::ZERO {
                prop_assert_eq!(s, Status::ErrOutOfDomain);
                break;
            }
            prop_assert_eq!(s, Status::Ok);
            for k in 0..n {
                let i = idx[k] as usize;
                let wall = if n_walls == 1 { &walls[0] } else { &walls[k] };
                let mut o = ContactForces::default();
                // SAFETY: live locals and elements.
                let s = unsafe {
                    T::dc_model_evaluate_wall(
                        &m,
                        &host.particle(i, Vec3::ZERO),
                        wall,
                        dt,
                        &mut h1[k],
                        &mut o,
                    )
                };
                prop_assert_eq!(s, Status::Ok);
                prop_assert!(o == out[k] && h1[k] == h[k], "contact {}", k);
                add(&mut fe, i, o.force);
                add(&mut te, i, o.torque_i);
            }
            prop_assert!(fe == f && te == t, "accumulated rows");
        }
    }
    Ok(())
}
property!(
    indexed_walls_equal_single_calls,
    (
        classic(),
        prop::collection::vec(pair(Gap::Any), 1..6),
        vector(1.0),
        prop::collection::vec(any::<u8>(), 0..10)
    ),
    indexed_walls_equal_single
);
