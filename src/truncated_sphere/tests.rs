//! Whole-model tests of the truncated-sphere module: hydrostatic loading of
//! the four rows of Persson2015 Table 1, f32 against f64, and the edges.

extern crate std;
use super::*;
use crate::error::Error;
use crate::real::Real;
use std::vec::Vec;

/// Persson2015, Table 1: (name, R_p0 (m), H (Pa), kappa (Pa), phi_0).
const TABLE1: [(&str, f64, f64, f64, f64); 4] = [
    ("MCC (P)", 0.469e-3, 97.9e6, 6.25e9, 0.105),
    ("MCC (NP)", 0.469e-3, 97.9e6, 6.25e9, 0.0),
    ("MCC/LAC (P)", 0.522e-3, 53.1e6, 4.17e9, 0.179),
    ("MCC/LAC (NP)", 0.522e-3, 53.1e6, 4.17e9, 0.0),
];

fn params<T: Real>(row: usize, options: Options) -> Params<T> {
    let (_, r0, h, k, phi) = TABLE1[row];
    Params::new(
        Material::new(T::c(r0), T::c(phi), T::c(h), T::c(k)),
        options,
    )
    .unwrap()
}

/// One point of a hydrostatic sweep.
#[derive(Clone, Copy, Debug)]
struct Point {
    strain: f64,
    force: f64,
    radius: f64,
    out: ParticleOutput<f64>,
}

/// Hydrostatic loading from strain 0 to `max_strain` in `steps` equal steps.
fn sweep(p: &Params<f64>, max_strain: f64, steps: usize) -> Vec<Point> {
    let r0 = p.radius();
    let mut state = ParticleState::new();
    (0..=steps)
        .map(|i| {
            let strain = max_strain * i as f64 / steps as f64;
            let (out, force) = hydrostatic_load(p, &mut state, r0 * (1.0 - strain)).unwrap();
            Point {
                strain,
                force,
                radius: out.radius,
                out,
            }
        })
        .collect()
}

/// Index of the first point satisfying `f`.
fn first(points: &[Point], f: impl Fn(&Point) -> bool) -> usize {
    points.iter().position(f).expect("switch not reached")
}

/// The step into `k` is not a jump: its change is at most three times the
/// larger change of the neighbouring steps.
fn assert_no_jump(points: &[Point], k: usize, what: &str) {
    let d = |i: usize| (points[i].force - points[i - 1].force).abs();
    let around = d(k - 1).max(d(k + 1));
    assert!(
        d(k) <= 3.0 * around,
        "{what}: jump {:e} N at strain {} against {:e} N per step around",
        d(k),
        points[k].strain,
        around
    );
}

#[test]
fn hydrostatic_switches_fall_where_predicted() {
    let steps = 30_000;
    let h = 0.3 / steps as f64;
    for (row, &(name, r0, ..)) in TABLE1.iter().enumerate() {
        let p = params::<f64>(row, Options::default());
        let pts = sweep(&p, 0.3, steps);

        // Predicted switch strains (cube cell V = 8 r^3).
        let e_v1 = 1.0 - (p.v1() / 8.0).cbrt() / r0;
        let e_c = 1.0 - p.r_c() / r0;
        let e_v2 = 1.0 - (p.v2() / 8.0).cbrt() / r0;

        let k_v1 = first(&pts, |q| q.out.branch != PressureBranch::Hardness);
        let k_c = first(&pts, |q| q.out.regime == RadiusRegime::Extrapolated);
        let k_face = first(&pts, |q| q.out.face_capped > 0);
        let k_v2 = first(&pts, |q| q.out.branch == PressureBranch::Bulk);

        for (k, e, what) in [(k_v1, e_v1, "V1"), (k_c, e_c, "X_c"), (k_v2, e_v2, "V2")] {
            assert!(
                pts[k].strain >= e - 1e-12 && pts[k].strain < e + h + 1e-12,
                "{name}: {what} at strain {} but predicted {e}",
                pts[k].strain
            );
            assert_no_jump(&pts, k, what);
        }
        assert_no_jump(&pts, k_face, "face");
        // Order: V1, X_c, face, V2 (Persson2015, Fig. 2 and Eq. 14).
        assert!(k_v1 < k_c && k_c < k_face && k_face < k_v2, "{name}: order");
        assert_eq!(pts[k_face].out.face_capped, 6);

        // At X_c the truncated sphere has R = sqrt(2) r.
        let r_at_c = r0 * (1.0 - pts[k_c].strain);
        assert!((pts[k_c].radius / r_at_c - core::f64::consts::SQRT_2).abs() < 1e-3);

        // The face switch lies near r_m (Eq. 14): within 3 % of xi where
        // lambda is Eq. 15 (P rows), within xi where the floor H/kappa
        // replaces it (NP rows, phi_0 = 0).
        let r_face = 1.0 - pts[k_face].strain;
        let gap = (r_face - p.r_m() / r0).abs();
        let allowed = if p.lambda() > p.elastic_lambda() {
            0.03
        } else {
            1.0
        } * p.xi();
        assert!(
            gap <= allowed + h,
            "{name}: face switch {r_face} vs r_m {}",
            p.r_m() / r0
        );

        // The radius is smooth across X_c: its slope per step agrees on both sides.
        let dr = |i: usize| pts[i].radius - pts[i - 1].radius;
        assert!(
            (dr(k_c + 1) / dr(k_c - 1) - 1.0).abs() < 1e-2,
            "{name}: dR kink at X_c"
        );

        // Monotone: every step of compression raises the force.
        assert_eq!(pts[0].force, 0.0);
        for w in pts.windows(2) {
            assert!(
                w[1].force > w[0].force,
                "{name}: not monotone at {}",
                w[1].strain
            );
        }
    }
}

#[test]
fn hydrostatic_force_is_continuous_across_each_switch() {
    // Straddle each predicted switch by +-1e-9 R_p0, carrying the state.
    for row in 0..4 {
        let p = params::<f64>(row, Options::default());
        let r0 = p.radius();
        for r_switch in [(p.v1() / 8.0).cbrt(), p.r_c(), (p.v2() / 8.0).cbrt()] {
            let mut state = ParticleState::new();
            for i in 0..=100 {
                // Load to just before the switch.
                let r = r0 + (r_switch + 1e-9 * r0 - r0) * i as f64 / 100.0;
                hydrostatic_load(&p, &mut state, r).unwrap();
            }
            let (_, before) = hydrostatic_load(&p, &mut state, r_switch + 1e-9 * r0).unwrap();
            let (_, after) = hydrostatic_load(&p, &mut state, r_switch - 1e-9 * r0).unwrap();
            assert!(after > before && (after - before) / before < 1e-6);
        }
    }
}

#[test]
fn f32_with_si_inputs_agrees_with_f64_over_the_hydrostatic_curve() {
    // Two comparisons at every 0.01 % of strain from 0 to 30 %:
    // - the same input (f64 evaluated at the f32 value of r): the kernel's
    //   own f32 error, within 1e-4 relative everywhere;
    // - the SI input rounded to f32: near first contact the area is
    //   pi (R^2 - r^2) ~ 2 pi R_p0^2 (strain), so the rounding of r itself
    //   (2^-24 r) moves it by ~6e-8 / strain relative, which no f32
    //   evaluation can undo: allowed as an absolute floor of one rounding.
    for row in 0..4 {
        let p64 = params::<f64>(row, Options::default());
        let p32 = params::<f32>(row, Options::default());
        // f64 with exactly the f32 inputs (material and r).
        let m = p32.material();
        let widen = |x: f32| x as f64;
        let p64_same = Params::new(
            Material {
                radius: widen(m.radius),
                porosity: widen(m.porosity),
                hardness: widen(m.hardness),
                bulk_modulus: widen(m.bulk_modulus),
                alpha: widen(m.alpha),
                beta: widen(m.beta),
            },
            Options::default(),
        )
        .unwrap();
        let r0 = p64.radius();
        let one_rounding = 2.0 * core::f64::consts::PI * r0 * r0 * p64.hardness() * 2f64.powi(-24);
        let mut s64 = ParticleState::<f64>::new();
        let mut same64 = ParticleState::<f64>::new();
        let mut s32 = ParticleState::<f32>::new();
        let (mut worst_same, mut worst_beyond_2_percent) = (0.0f64, 0.0f64);
        for i in 0..=3000 {
            let strain = i as f64 * 1e-4;
            let r = r0 * (1.0 - strain);
            let (o64, f64_) = hydrostatic_load(&p64, &mut s64, r).unwrap();
            let (_, same) = hydrostatic_load(&p64_same, &mut same64, r as f32 as f64).unwrap();
            let (o32, f32_) = hydrostatic_load(&p32, &mut s32, r as f32).unwrap();
            let f32_ = f32_ as f64;
            assert!(f32_.is_finite() && f32_ >= 0.0);
            assert!(
                (f32_ - same).abs() <= 1e-4 * same,
                "row {row}, strain {strain}: {f32_} vs {same} (same input)"
            );
            assert!(
                (f32_ - f64_).abs() <= 1e-4 * f64_ + 1.5 * one_rounding,
                "row {row}, strain {strain}: {f32_} vs {f64_}"
            );
            assert!(((o32.pressure as f64) - o64.pressure).abs() <= 1e-5 * o64.pressure);
            if same > 0.0 {
                worst_same = worst_same.max((f32_ - same).abs() / same);
            }
            if strain >= 2e-2 {
                worst_beyond_2_percent = worst_beyond_2_percent.max((f32_ - f64_).abs() / f64_);
            }
        }
        assert!(worst_same < 2e-5, "row {row}: {worst_same:e}");
        assert!(
            worst_beyond_2_percent < 1e-5,
            "row {row}: {worst_beyond_2_percent:e}"
        );
    }
}

/// A particle's contacts given as arrays (ids 0..n).
fn pass<T: Real>(
    p: &Params<T>,
    state: &mut ParticleState<T>,
    distances: &[T],
    faces: Option<&[T]>,
    volume: T,
) -> Result<(ParticleOutput<T>, [T; CAPACITY]), Error> {
    let n = distances.len();
    let ids: [u64; CAPACITY] = core::array::from_fn(|i| i as u64);
    let mut forces = [T::ZERO; CAPACITY];
    let out = particle_pass(
        p,
        state,
        Contacts {
            distances,
            ids: &ids[..n],
            face_areas: faces,
        },
        volume,
        &mut forces[..n],
        None,
    )?;
    Ok((out, forces))
}

#[test]
fn any_contact_count_up_to_capacity() {
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    for n in 1..=CAPACITY {
        for &ratio in &[0.99, 0.9, 0.8] {
            let mut state = ParticleState::new();
            let d = std::vec![ratio * r0; n];
            let (out, forces) = pass(&p, &mut state, &d, None, 10.0 * p.solid_volume()).unwrap();
            assert_eq!(out.counted as usize, n);
            assert!(out.radius.is_finite() && out.radius > 0.0);
            for &f in &forces[..n] {
                assert!(f.is_finite() && f > 0.0, "n = {n}, r = {ratio}: {f}");
            }
            // Equal contacts get equal forces.
            assert!(forces[..n].iter().all(|&f| f == forces[0]));
        }
    }
    // One more than the capacity is refused and changes nothing.
    let mut state = ParticleState::new();
    hydrostatic_load(&p, &mut state, 0.9 * r0).unwrap();
    let before = state;
    let d = [0.9 * r0; CAPACITY + 1];
    let ids = [0u64; CAPACITY + 1];
    let mut forces = [-1.0; CAPACITY + 1];
    let err = particle_pass(
        &p,
        &mut state,
        Contacts {
            distances: &d,
            ids: &ids,
            face_areas: None,
        },
        1.0,
        &mut forces,
        None,
    );
    assert_eq!(err, Err(Error::Capacity));
    assert_eq!(state, before);
    assert!(forces.iter().all(|&f| f == -1.0));
}

#[test]
fn a_third_contact_arrives_without_a_jump() {
    // n_c - 2 = 1 is small against A ~ 9: the cubic term barely matters at
    // onset. Two contacts at 0.85 R_p0; a third plane approaches from
    // outside and crosses R.
    for single in [SingleContactRadius::Initial, SingleContactRadius::Cubic] {
        let p = params::<f64>(
            1,
            Options {
                single_contact: single,
                ..Options::default()
            },
        );
        let r0 = p.radius();
        let mut state = ParticleState::new();
        let mut last: Option<(f64, f64)> = None;
        for i in 0..=2000 {
            let r3 = r0 * (1.2 - 0.3 * i as f64 / 2000.0);
            let (out, f) = pass(
                &p,
                &mut state,
                &[0.85 * r0, 0.85 * r0, r3],
                None,
                p.v1() * 2.0,
            )
            .unwrap();
            assert!(f[0].is_finite() && f[2] >= 0.0);
            if let Some((f0, f2)) = last {
                assert!(
                    (f[0] - f0).abs() < 2e-3 * f0,
                    "first contact jumps at r3 = {}",
                    r3 / r0
                );
                assert!(
                    (f[2] - f2).abs() < 2e-3 * f[0],
                    "third contact jumps at r3 = {}",
                    r3 / r0
                );
            }
            if r3 < 0.9 * r0 {
                assert_eq!(out.counted, 3);
            }
            last = Some((f[0], f[2]));
        }
    }
}

#[test]
fn second_contact_onset_depends_on_the_single_contact_rule() {
    // Persson2015's rule R = R_p0 for one contact: when the second plane crosses
    // r = R_p0, R jumps to Eq. 10 with r_2 = R_p0. The Eq. 7 rule is
    // continuous.
    let p = params::<f64>(1, Options::default());
    let lambda = p.lambda();
    let r_two = radius_two((3.0 + lambda) * 1.9, 4.0 + (1.0 + lambda) * 1.729);
    let predicted = (r_two * r_two - 0.81) / (1.0 - 0.81) - 1.0;
    assert!(
        predicted > 0.02 && predicted < 0.03,
        "documented as 2.4 %: {predicted}"
    );
    for (single, max_jump) in [
        (SingleContactRadius::Initial, predicted * 1.001),
        (SingleContactRadius::Cubic, 1e-6),
    ] {
        let p = params::<f64>(
            1,
            Options {
                single_contact: single,
                ..Options::default()
            },
        );
        let r0 = p.radius();
        let mut state = ParticleState::new();
        let mut worst = 0.0f64;
        let mut last = None;
        for i in 0..=100_000 {
            let r2 = r0 * (1.01 - 0.02 * i as f64 / 100_000.0);
            let (_, f) = pass(&p, &mut state, &[0.9 * r0, r2], None, 1.0).unwrap();
            if let Some(l) = last {
                worst = worst.max((f[0] - l) / l);
                worst = worst.max((l - f[0]) / l);
            }
            last = Some(f[0]);
        }
        assert!(worst < max_jump, "{single:?}: {worst:e}");
        if single == SingleContactRadius::Initial {
            assert!(
                worst > predicted * 0.999,
                "Persson2015 rule's jump: {worst:e}"
            );
        }
    }
}

#[test]
fn x_just_below_two_and_far_past_it() {
    // A fresh state meeting a strongly compressed configuration (X > 2 on
    // the first call) switches at once, with a finite base point.
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    for &ratio in &[0.78, 0.7, 0.5, 0.2] {
        let mut state = ParticleState::new();
        let (out, f) = hydrostatic_load(&p, &mut state, ratio * r0).unwrap();
        assert_eq!(out.regime, RadiusRegime::Extrapolated);
        assert!(f.is_finite() && f > 0.0 && out.x > 1.9);
    }
    // X approaching 2 inside the closed form: R stays finite and tends to
    // the double root A / (3 (n_c - 2)).
    let (m, a) = (4.0, 24.0);
    for &d in &[1e-6, 1e-10, 1e-14, 0.0] {
        let b = (2.0 - d) * a * a * a / (54.0 * m * m);
        let r = radius_closed_form(m, a, b);
        assert!(r.is_finite() && r <= a / (3.0 * m) && r > 0.99 * a / (3.0 * m));
        let r32 = radius_closed_form(m as f32, a as f32, b as f32);
        assert!(r32.is_finite() && r32 <= 2.0 + 1e-6);
    }
}

#[test]
fn porosity_towards_zero() {
    // Around the porosity where Eq. 15 meets H/kappa, lambda and the whole
    // curve change continuously.
    let (_, r0, h, k, _) = TABLE1[0];
    let mut last: Option<f64> = None;
    for i in 0..=40 {
        let phi = i as f64 * 1e-4;
        let p = Params::new(Material::new(r0, phi, h, k), Options::default()).unwrap();
        assert!(p.lambda() >= p.elastic_lambda());
        let mut state = ParticleState::new();
        let mut f = 0.0;
        for j in 0..=250 {
            f = hydrostatic_load(&p, &mut state, r0 * (1.0 - 0.25 * j as f64 / 250.0))
                .unwrap()
                .1;
            assert!(f.is_finite() && f >= 0.0);
        }
        if let Some(l) = last {
            assert!((f - l).abs() < 2e-2 * l, "phi = {phi}: {f} after {l}");
        }
        last = Some(f);
    }
}

#[test]
fn volume_exactly_at_v1_and_v2() {
    for row in 0..4 {
        let p = params::<f64>(row, Options::default());
        let r = 0.95 * p.radius();
        let d = [r; 6];
        let mut s = ParticleState::new();
        let (o1, _) = pass(&p, &mut s, &d, None, p.v1()).unwrap();
        assert_eq!(o1.pressure, p.hardness());
        let (o2, _) = pass(&p, &mut s, &d, None, p.v2()).unwrap();
        assert!((o2.pressure / (3.0 * p.hardness()) - 1.0).abs() < 1e-12);
        let p32 = params::<f32>(row, Options::default());
        let mut s32 = ParticleState::new();
        let (o1, _) = pass(&p32, &mut s32, &[r as f32; 6], None, p32.v1()).unwrap();
        assert!((o1.pressure / p32.hardness() - 1.0).abs() < 1e-6);
        let (o2, _) = pass(&p32, &mut s32, &[r as f32; 6], None, p32.v2()).unwrap();
        assert!((o2.pressure / (3.0 * p32.hardness()) - 1.0).abs() < 1e-5);
    }
}

#[test]
fn a_recorded_contact_opens_after_x_c() {
    // Hydrostatic loading past X_c, then contact 5 moves away until its
    // plane leaves the sphere, then the host drops it.
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    let r = 0.785 * r0; // past r_c = 0.7916 R_p0, before the face cap
    let mut state = ParticleState::new();
    for i in 0..=100 {
        hydrostatic_load(&p, &mut state, r0 - (r0 - r) * i as f64 / 100.0).unwrap();
    }
    assert_eq!(state.regime(), RadiusRegime::Extrapolated);
    assert_eq!(state.recorded_ids(), &[0, 1, 2, 3, 4, 5]);
    let volume = 8.0 * r * r * r;
    let ids = [0u64, 1, 2, 3, 4, 5];
    let mut last: Option<[f64; 6]> = None;
    let mut opened = false;
    for i in 0..=4000 {
        let r5 = r + 0.6 * r0 * i as f64 / 4000.0;
        let mut d = [r; 6];
        d[5] = r5;
        let mut f = [0.0; 6];
        let out = particle_pass(
            &p,
            &mut state,
            Contacts {
                distances: &d,
                ids: &ids,
                face_areas: None,
            },
            volume,
            &mut f,
            None,
        )
        .unwrap();
        assert!(f.iter().all(|v| v.is_finite() && *v >= 0.0));
        if let Some(l) = last {
            for c in 0..6 {
                assert!(
                    (f[c] - l[c]).abs() <= 2e-3 * l[0],
                    "contact {c} jumps at r5 = {}",
                    r5 / r0
                );
            }
        }
        if f[5] == 0.0 {
            opened = true;
            assert!(r5 >= out.radius);
        }
        last = Some(f);
    }
    assert!(opened);
    // The host drops contact 5: the others do not change.
    let mut f = [0.0; 5];
    particle_pass(
        &p,
        &mut state,
        Contacts {
            distances: &[r; 5],
            ids: &ids[..5],
            face_areas: None,
        },
        volume,
        &mut f,
        None,
    )
    .unwrap();
    let l = last.unwrap();
    for c in 0..5 {
        assert!((f[c] - l[c]).abs() <= 1e-12 * l[c]);
    }
}

#[test]
fn load_reversal_is_finite_non_negative_and_continuous() {
    for row in 0..4 {
        let p = params::<f64>(row, Options::default());
        let r0 = p.radius();
        let mut state = ParticleState::new();
        let steps = 3000;
        let path = (0..=steps)
            .map(|i| 0.27 * i as f64 / steps as f64)
            .chain((0..=steps).rev().map(|i| 0.27 * i as f64 / steps as f64))
            .chain((0..=steps / 2).map(|i| 0.27 * i as f64 / steps as f64));
        let mut last: Option<(f64, f64)> = None;
        let mut loading_force_at_9 = 0.0;
        let mut unloading_force_at_9 = f64::NAN;
        for (k, strain) in path.enumerate() {
            let (_, f) = hydrostatic_load(&p, &mut state, r0 * (1.0 - strain)).unwrap();
            assert!(f.is_finite() && f >= 0.0);
            if let Some((ls, lf)) = last {
                // The force changes by at most what the local slope allows.
                let slope_bound = 2e4 * lf.max(1.0) * (strain - ls).abs();
                assert!(
                    (f - lf).abs() <= slope_bound,
                    "row {row}: jump at strain {strain}"
                );
            }
            // Strain 0.09 is step 1000 of loading and of unloading.
            if k == 1000 {
                loading_force_at_9 = f;
            } else if k == 2 * steps + 1 - 1000 {
                unloading_force_at_9 = f;
            }
            last = Some((strain, f));
        }
        // Before X_c the model is reversible; past it the extrapolated branch
        // is kept, which lies below the loading curve on the way back.
        assert!(unloading_force_at_9 < loading_force_at_9, "row {row}");
        assert_eq!(state.regime(), RadiusRegime::Extrapolated);
    }
    // Reversal before X_c retraces the loading curve exactly.
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    let mut state = ParticleState::new();
    let (_, up) = hydrostatic_load(&p, &mut state, 0.9 * r0).unwrap();
    hydrostatic_load(&p, &mut state, 0.85 * r0).unwrap();
    let (_, down) = hydrostatic_load(&p, &mut state, 0.9 * r0).unwrap();
    assert_eq!(up, down);
}

#[test]
fn without_voronoi_extension_pressure_is_hardness_and_no_cap() {
    let p = params::<f64>(
        0,
        Options {
            voronoi: VoronoiExtension::Off,
            ..Options::default()
        },
    );
    let mut state = ParticleState::new();
    let r0 = p.radius();
    let mut last = 0.0;
    for i in 0..=300 {
        let r = r0 * (1.0 - 0.3 * i as f64 / 300.0);
        // The cell volume is ignored: even NaN is accepted.
        let (out, f) = pass(&p, &mut state, &[r; 6], Some(&[1e-12; 6]), f64::NAN).unwrap();
        assert_eq!(out.pressure, p.hardness());
        assert_eq!(out.face_capped, 0);
        assert!(f[0] >= last);
        last = f[0];
    }
}

#[test]
fn refuses_bad_inputs_and_leaves_everything_unchanged() {
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    let mut state = ParticleState::new();
    hydrostatic_load(&p, &mut state, 0.9 * r0).unwrap();
    let before = state;
    let ids = [0u64, 1, 2];
    type Case<'a> = (&'a [f64], &'a [u64], Option<&'a [f64]>, f64, Error);
    let cases: [Case; 7] = [
        (
            &[0.9 * r0, f64::NAN, r0],
            &ids,
            None,
            1e-9,
            Error::NonFinite,
        ),
        (
            &[0.9 * r0, 0.001 * r0, r0],
            &ids,
            None,
            1e-9,
            Error::OutOfDomain,
        ),
        (&[0.9 * r0, -r0, r0], &ids, None, 1e-9, Error::OutOfDomain),
        (&[0.9 * r0; 3], &ids[..2], None, 1e-9, Error::Inconsistent),
        (
            &[0.9 * r0; 3],
            &ids,
            Some(&[1e-7, -1e-7, 1e-7]),
            1e-9,
            Error::OutOfDomain,
        ),
        (&[0.9 * r0; 3], &ids, None, 0.0, Error::OutOfDomain),
        (&[0.9 * r0; 3], &ids, None, f64::INFINITY, Error::NonFinite),
    ];
    for (d, i, faces, v, e) in cases {
        let mut f = [-1.0; 3];
        let mut a = [-1.0; 3];
        let r = particle_pass(
            &p,
            &mut state,
            Contacts {
                distances: d,
                ids: i,
                face_areas: faces,
            },
            v,
            &mut f,
            Some(&mut a),
        );
        assert_eq!(r, Err(e));
        assert_eq!(state, before);
        assert!(f.iter().chain(&a).all(|&x| x == -1.0));
    }
}

#[test]
fn areas_output_and_face_cap() {
    let p = params::<f64>(0, Options::default());
    let r0 = p.radius();
    let r = 0.9 * r0;
    let mut state = ParticleState::new();
    let ids = [0u64, 1];
    let mut f = [0.0; 2];
    let mut a = [0.0; 2];
    let cap = 0.1 * r0 * r0;
    let out = particle_pass(
        &p,
        &mut state,
        Contacts {
            distances: &[r, r],
            ids: &ids,
            face_areas: Some(&[cap, 10.0 * r0 * r0]),
        },
        4.0 * p.solid_volume(),
        &mut f,
        Some(&mut a),
    )
    .unwrap();
    let circle = core::f64::consts::PI * (out.radius * out.radius - r * r);
    assert!((a[0] / cap - 1.0).abs() < 1e-15);
    assert!((a[1] / circle - 1.0).abs() < 1e-14);
    assert_eq!(out.face_capped, 1);
    assert!((f[1] / (p.hardness() * circle) - 1.0).abs() < 1e-14);
    // Eq. 10 for two contacts.
    let (aa, bb) = (
        (3.0 + p.lambda()) * 1.8,
        4.0 + (1.0 + p.lambda()) * 2.0 * 0.729,
    );
    assert!((out.radius / r0 / (bb / aa).sqrt() - 1.0).abs() < 1e-14);
}

#[test]
fn pair_combination_rules_and_contact_planes() {
    assert_eq!(pair_force(2.0, 4.0, CombineRule::Mean), 3.0);
    assert_eq!(pair_force(2.0, 4.0, CombineRule::Min), 2.0);
    assert_eq!(pair_force(2.0, 4.0, CombineRule::Max), 4.0);
    assert_eq!(pair_force(0.0f32, 0.0, CombineRule::Mean), 0.0);
    let n = crate::vector::Vec3::new(0.0, 0.6, 0.8);
    let (on_p, on_q) = pair_force_vectors(1.0, 3.0, n, CombineRule::Mean);
    assert_eq!(on_q, n * 2.0);
    assert_eq!(on_p + on_q, crate::vector::Vec3::ZERO);

    let (d, rp, rq) = (0.9e-3, 0.5e-3, 0.45e-3);
    let (a, b) = contact_distances(d, rp, rq, ContactPlane::Radical);
    assert!((a - (d * d + rp * rp - rq * rq) / (2.0 * d)).abs() < 1e-18);
    assert!((a + b - d).abs() < 1e-18);
    // Radical plane: equal power a^2 - R_p^2 = b^2 - R_q^2; swapping swaps.
    assert!((a * a - rp * rp - (b * b - rq * rq)).abs() < 1e-18);
    let (b2, a2) = contact_distances(d, rq, rp, ContactPlane::Radical);
    assert!((a2 - a).abs() < 1e-18 && (b2 - b).abs() < 1e-18);
    assert_eq!(
        contact_distances(d, rp, rq, ContactPlane::Bisector),
        (d / 2.0, d / 2.0)
    );
    let (a, _) = contact_distances(d, rp, rq, ContactPlane::RadiusRatio);
    assert!((a / d - rp / (rp + rq)).abs() < 1e-15);
    // Equal radii: all planes coincide.
    for plane in [
        ContactPlane::Radical,
        ContactPlane::Bisector,
        ContactPlane::RadiusRatio,
    ] {
        let (a, b) = contact_distances(1e-3f32, 5e-4, 5e-4, plane);
        assert_eq!((a, b), (5e-4, 5e-4));
    }
    assert_eq!(
        contact_distances(0.0, rp, rq, ContactPlane::Radical),
        (0.0, 0.0)
    );
    assert_eq!(
        contact_distances(f64::NAN, rp, rq, ContactPlane::Radical),
        (0.0, 0.0)
    );
}

#[test]
fn state_reset_and_consistency() {
    let p = params::<f32>(0, Options::default());
    let mut state = ParticleState::<f32>::new();
    assert!(state.is_consistent());
    hydrostatic_load(&p, &mut state, 0.75 * p.radius()).unwrap();
    assert_eq!(state.regime(), RadiusRegime::Extrapolated);
    assert!(state.is_consistent() && state.extrapolation().is_some());
    state.reset();
    assert_eq!(state, ParticleState::new());
    assert!(state.extrapolation().is_none() && state.recorded_ids().is_empty());
    // The C layout: ids first, no padding surprises.
    assert_eq!(
        core::mem::size_of::<ParticleState<f64>>(),
        32 * 8 + 32 * 8 + 5 * 8 + 8 + 8
    );
    assert_eq!(
        core::mem::size_of::<ParticleState<f32>>(),
        32 * 8 + 32 * 4 + 5 * 4 + 4 + 8
    );
    assert_eq!(core::mem::align_of::<ParticleState<f32>>(), 8);
}

/// Eq. 13 anchored at the exact hydrostatic crossing of `X_c` (units of
/// `R_p0`): `r_c` from its closed form, `R_c = sqrt(2) r_c`, `A`, `B` of six
/// contacts at `rho`, the implicit derivatives of Eq. 7 at the crossing.
fn extrapolated_reference(p: &Params<f64>, rho: f64) -> f64 {
    let lambda = p.lambda();
    let rc = p.r_c() / p.radius();
    let (a_c, b_c) = (
        (3.0 + lambda) * 6.0 * rc,
        4.0 + (1.0 + lambda) * 6.0 * rc.powi(3),
    );
    let r_c = core::f64::consts::SQRT_2 * rc;
    let denom = 6.0 * 4.0 * r_c - 2.0 * a_c;
    let (a, b) = (
        (3.0 + lambda) * 6.0 * rho,
        4.0 + (1.0 + lambda) * 6.0 * rho.powi(3),
    );
    r_c + r_c / denom * (a - a_c) - (b - b_c) / (r_c * denom)
}

/// Hydrostatic loading with strain steps `h` that cross `X_c` at the
/// fraction `phase` of a step (0 < phase <= 1), then ten more steps and a
/// jump to 5 % past the crossing; or, `fresh`, a new state whose first pass
/// is already `h` past the crossing. Returns the largest difference of
/// `R / R_p0` from [`extrapolated_reference`] over the passes past `X_c`.
fn switch_error<T: Real>(row: usize, h: f64, phase: f64, fresh: bool) -> f64 {
    let p64 = params::<f64>(row, Options::default());
    let p = params::<T>(row, Options::default());
    let r0 = p64.radius();
    let e_c = 1.0 - p64.r_c() / r0;
    let mut state = ParticleState::<T>::new();
    let mut strains = std::vec![];
    if !fresh {
        // Two steps before the crossing: the previous pass is a step away.
        strains.push(e_c - (2.0 - phase) * h);
        strains.push(e_c - (1.0 - phase) * h);
    }
    for k in 0..=10 {
        strains.push(e_c + phase * h + k as f64 * h);
    }
    strains.push(e_c + 0.05);
    let mut worst: f64 = 0.0;
    for strain in strains {
        let rho = 1.0 - strain;
        let (out, _) = hydrostatic_load(&p, &mut state, p.radius() * T::c(rho)).unwrap();
        if out.regime == RadiusRegime::Extrapolated {
            // The reference at the distance the pass saw (rounded to T).
            let seen = (p.radius() * T::c(rho) * p.inv_radius).to_f64();
            let got = out.radius.to_f64() / p.radius().to_f64();
            worst = worst.max((got - extrapolated_reference(&p64, seen)).abs());
        } else {
            // The crossing is resolved to the rounding of the distances.
            let slack = 16.0 * T::EPSILON.to_f64();
            assert!(strain < e_c + slack, "no switch at strain {strain}");
        }
    }
    assert_eq!(state.regime(), RadiusRegime::Extrapolated);
    worst
}

#[test]
fn extrapolation_is_anchored_at_the_crossing_for_any_step() {
    // Regression: the base point of Eq. 13 was taken at A of the first
    // step past X_c, so the extrapolated R was off by 3e-6 R_p0 at strain
    // steps of 1e-5, 2.6e-5 at 1e-4, 2.3e-4 at 1e-3, up to 5e-4 for a
    // fresh state. Now it is the crossing interpolated from the previous
    // pass (for a fresh state, from the undeformed sphere).
    for row in 0..TABLE1.len() {
        for h in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
            for phase in [0.05, 0.5, 0.95, 1.0] {
                let e = switch_error::<f64>(row, h, phase, false);
                assert!(e <= 1e-9, "row {row}, step {h}, phase {phase}: {e:e}");
                let e = switch_error::<f32>(row, h, phase, false);
                assert!(e <= 4e-6, "f32 row {row}, step {h}, phase {phase}: {e:e}");
            }
            let e = switch_error::<f64>(row, h, 1.0, true);
            assert!(e <= 1e-9, "fresh row {row}, jump {h}: {e:e}");
            let e = switch_error::<f32>(row, h, 1.0, true);
            assert!(e <= 4e-6, "f32 fresh row {row}, jump {h}: {e:e}");
        }
    }
}

/// Contact distances (units of `R_p0`, ids 0, 1, ...) of two passes of one
/// particle: the second lists five new contacts and moves some old ones
/// outwards, so that along its path (docs/TRUNCATED_SPHERE.md, "`X_c`")
/// `X` starts near `X_c` for `lambda` near 1.048e-3 (the new contacts
/// start at the previous radius, which raises `X` without moving `R`),
/// falls below it and rises through it again about half-way.
const MIXED_FIRST: [f64; 6] = [
    1.0954905, 0.7649635, 0.9681387, 0.5232966, 0.7871518, 1.0997335,
];
const MIXED_SECOND: [f64; 11] = [
    1.0285922, 1.0752054, 0.8802949, 0.9034292, 1.0973935, 0.6068887, 0.6382988, 0.6702952,
    0.9873436, 0.7160899, 0.8419446,
];

/// `(A, X)` at the fraction `s` of the second pass's path of
/// [`MIXED_SECOND`], computed here independently of the pass: the six old
/// contacts from their first-pass distances, the new ones from the
/// first-pass radius `r1` (units of `R_p0`).
fn mixed_path(lambda: f64, r1: f64, s: f64) -> (f64, f64) {
    let start = MIXED_FIRST
        .iter()
        .copied()
        .chain(MIXED_SECOND[6..].iter().map(|&r| r.max(r1)));
    let (s1, s3) = start
        .zip(MIXED_SECOND)
        .map(|(p, r)| p + s * (r - p))
        .fold((0.0, 0.0), |(a, b), r| (a + r, b + r * r * r));
    let (a, b) = ((3.0 + lambda) * s1, 4.0 + (1.0 + lambda) * s3);
    (a, 54.0 * 81.0 * b / (a * a * a))
}

/// `R_p0 = 1`, no porosity, `H = 1e5`, `kappa = H / lambda`, the Voronoi
/// extension off (`P = H`): the material of the two mixed-step tests.
fn dense_params<T: Real>(lambda: f64) -> Params<T> {
    let h = 1e5;
    let material = Material::new(T::ONE, T::ZERO, T::c(h), T::c(h / lambda));
    let options = Options {
        voronoi: VoronoiExtension::Off,
        ..Options::default()
    };
    Params::new(material, options).unwrap()
}

/// Runs the two passes of [`MIXED_FIRST`], [`MIXED_SECOND`] for `R_p0 =
/// 1`, no porosity, `lambda = H / kappa`, the Voronoi extension off (`P =
/// H`). Returns the first-pass radius (units of `R_p0`), the second-pass
/// forces and the state after it.
fn mixed_step<T: Real>(lambda: f64) -> (f64, Vec<f64>, ParticleState<T>) {
    let p = dense_params::<T>(lambda);
    let mut state = ParticleState::<T>::new();
    let mut pass = |rho: &[f64]| {
        let r: Vec<T> = rho.iter().map(|&x| T::c(x)).collect();
        let ids: Vec<u64> = (0..r.len() as u64).collect();
        let mut forces = std::vec![T::ZERO; r.len()];
        let contacts = Contacts {
            distances: &r,
            ids: &ids,
            face_areas: None,
        };
        let out = particle_pass(&p, &mut state, contacts, T::ONE, &mut forces, None).unwrap();
        (out, forces.iter().map(|f| f.to_f64()).collect::<Vec<_>>())
    };
    let (first, _) = pass(&MIXED_FIRST);
    assert_eq!(first.counted, 6);
    assert_eq!(first.regime, RadiusRegime::TruncatedSphere);
    let (second, forces) = pass(&MIXED_SECOND);
    assert_eq!(second.regime, RadiusRegime::Extrapolated);
    (first.radius.to_f64(), forces, state)
}

#[test]
fn crossing_anchor_is_continuous_when_x_dips_within_the_step() {
    // Regression (property f32_matches_f64): the anchor was the first
    // point of the step's path with X >= X_c, so as X(0) passed X_c the
    // anchor jumped from s = 0 to the crossing half-way: A_c by 7 %, the
    // forces by up to 23 % (f32 318699.66 N against f64 412033.89 N for the
    // first contact, the f64 X(0) being 6.5e-8 above X_c and the f32 one
    // below). Now it is the last crossing of the step on both sides.
    let lambdas = [1.048e-3 - 1e-5, 1.048e-3 + 1e-5];
    let mut forces = std::vec![];
    for lambda in lambdas {
        let (r1, f, state) = mixed_step::<f64>(lambda);
        let x_c = validity_limit(lambda);
        // The anchor is the last crossing of the path, found here by
        // bisection over the second half of the step.
        assert!(mixed_path(lambda, r1, 0.25).1 < x_c && mixed_path(lambda, r1, 1.0).1 > x_c);
        let (mut lo, mut hi) = (0.25, 1.0);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if mixed_path(lambda, r1, mid).1 < x_c {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        assert!(hi > 0.4 && hi < 0.6, "crossing at s = {hi}");
        let (a_c, want) = (
            state.extrapolation().unwrap().a_c,
            mixed_path(lambda, r1, hi).0,
        );
        assert!((a_c - want).abs() < 1e-9, "A_c {a_c} vs {want}");
        forces.push((mixed_path(lambda, r1, 0.0).1 - x_c, f));
    }
    // The two materials put X(0) on either side of X_c ...
    let (above, below) = (forces[0].0, forces[1].0);
    assert!(
        above > 1e-7 && below < -1e-7,
        "X(0) - X_c: {above:e}, {below:e}"
    );
    // ... and the forces stay close (lambda changes by 2 %).
    for (a, b) in forces[0].1.iter().zip(&forces[1].1) {
        assert!((a - b).abs() <= 1e-3 * b, "{a} vs {b}");
    }
    // f32 on the same case, at the lambda of the property case.
    let (_, f64s, _) = mixed_step::<f64>(1.048e-3);
    let (_, f32s, _) = mixed_step::<f32>(1.048e-3);
    for (a, b) in f32s.iter().zip(&f64s) {
        assert!((a - b).abs() <= 1e-4 * b, "f32 {a} vs f64 {b}");
    }
}

/// One pass of a new particle (`R_p0 = 1`, no porosity, `lambda = H /
/// kappa`, the Voronoi extension off) with five contacts inside the
/// undeformed sphere and a sixth at 1.067, which the radius of the five
/// reaches. Returns `X - X_c` of the five alone, the output and forces.
fn late_contact<T: Real>(lambda: f64) -> (f64, ParticleOutput<T>, Vec<f64>, ParticleState<T>) {
    const RHO: [f64; 6] = [
        0.6565502, 0.9185447, 0.8258554, 0.636414, 0.8321989, 1.0673288,
    ];
    let p = dense_params::<T>(lambda);
    let mut state = ParticleState::<T>::new();
    let r: Vec<T> = RHO.iter().map(|&x| T::c(x)).collect();
    let mut forces = [T::ZERO; 6];
    let contacts = Contacts {
        distances: &r,
        ids: &[10, 11, 12, 13, 14, 15],
        face_areas: None,
    };
    let out = particle_pass(&p, &mut state, contacts, T::ONE, &mut forces, None).unwrap();
    let (s1, s3) = RHO[..5]
        .iter()
        .fold((0.0, 0.0), |(a, b), r| (a + r, b + r * r * r));
    let (a, b) = ((3.0 + lambda) * s1, 4.0 + (1.0 + lambda) * s3);
    let x5 = 54.0 * 9.0 * b / (a * a * a) - validity_limit(lambda);
    (x5, out, forces.iter().map(|f| f.to_f64()).collect(), state)
}

#[test]
fn switch_pass_counts_the_contacts_its_radius_reaches() {
    // Regression (property f32_matches_f64): when the contacts inside the
    // previous sphere alone reached X_c, the pass switched to Eq. 13 with
    // them only, and a contact the new radius reached in the same pass
    // never entered A and B. Just below X_c that contact was added first,
    // so the record and the forces jumped (3 %; f32 0.18832 N against f64
    // 0.19442 N for the first contact, lambda = 0.02395, X of the five 1.3e-7
    // below X_c in f64 and above in f32). Now the set is completed first.
    let mut results = std::vec![];
    for lambda in [0.02393, 0.02397] {
        let (x5, out, forces, state) = late_contact::<f64>(lambda);
        assert_eq!(out.regime, RadiusRegime::Extrapolated);
        assert_eq!(out.counted, 6, "lambda {lambda}: {out:?}");
        assert_eq!(state.recorded_ids(), &[10, 11, 12, 13, 14, 15]);
        // Every recorded contact is inside the final sphere.
        assert!(out.radius > 1.0673288);
        results.push((x5, forces));
    }
    // X of the five alone is on either side of X_c ...
    assert!(results[0].0 > 1e-5 && results[1].0 < -1e-5, "{results:?}");
    // ... and the forces stay close (lambda changes by 0.17 %).
    for (a, b) in results[0].1.iter().zip(&results[1].1) {
        assert!((a - b).abs() <= 1e-3 * b, "{a} vs {b}");
    }
    // f32 at the lambda of the property case.
    let (_, _, f64s, _) = late_contact::<f64>(0.02395216);
    let (_, out, f32s, _) = late_contact::<f32>(0.02395216);
    assert_eq!(out.counted, 6);
    for (a, b) in f32s.iter().zip(&f64s) {
        assert!((a - b).abs() <= 1e-4 * b, "f32 {a} vs f64 {b}");
    }
}
