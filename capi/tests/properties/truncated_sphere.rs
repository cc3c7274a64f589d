//! The extended truncated-sphere model (`demcontact::truncated_sphere`,
//! Persson2015): the per-particle pass, the pressure law, the pair step and
//! the contact planes.

use crate::common::domain::*;
use crate::eps;
use crate::gen::*;
use demcontact::truncated_sphere::*;
use demcontact::{Real, Vec3};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// A particle type over the documented domain: `R_p0` in the radius
/// range, `0 <= phi_0 <= 0.5`, `H` from 1e5 to 1e9 Pa, `kappa / H` from 4
/// to 1e4 (and `beta H < kappa`), `alpha` in [1, 8], `beta` in [1.1, 3.5],
/// either option of each kind.
#[derive(Clone, Debug)]
pub struct Material64 {
    radius: f64,
    porosity: f64,
    hardness: f64,
    bulk_ratio: f64,
    alpha: f64,
    beta: f64,
    voronoi: bool,
    cubic_single: bool,
}

impl Material64 {
    fn params<T: Real>(&self) -> Params<T> {
        let m = Material {
            radius: T::c(self.radius),
            porosity: T::c(self.porosity),
            hardness: T::c(self.hardness),
            bulk_modulus: T::c(self.hardness * self.bulk_ratio),
            alpha: T::c(self.alpha),
            beta: T::c(self.beta),
        };
        let options = Options {
            voronoi: if self.voronoi {
                VoronoiExtension::On
            } else {
                VoronoiExtension::Off
            },
            single_contact: if self.cubic_single {
                SingleContactRadius::Cubic
            } else {
                SingleContactRadius::Initial
            },
        };
        Params::new(m, options).unwrap()
    }
}

pub fn material() -> impl Strategy<Value = Material64> + Clone {
    (
        in_range(RADIUS),
        prop_oneof![Just(0.0), 0.0..=0.5f64],
        log_uniform(1e5, 1e9),
        (log_uniform(4.0, 1e4), 1.0..=8.0f64, 1.1..=3.5f64),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(
            |(radius, porosity, hardness, (ratio, alpha, beta), voronoi, cubic_single)| {
                Material64 {
                    radius,
                    porosity,
                    hardness,
                    // beta H < kappa (V2 > 0): at least 1.05 beta.
                    bulk_ratio: ratio.max(1.05 * beta),
                    alpha,
                    beta,
                    voronoi,
                    cubic_single,
                }
            },
        )
}

/// One pass: up to 12 contacts at `rho_i R_p0`, optional face areas, the
/// cell volume as a multiple of `V_s`.
#[derive(Clone, Debug)]
struct Pass {
    rho: Vec<f64>,
    faces: Option<Vec<f64>>,
    volume: f64,
}

fn pass() -> impl Strategy<Value = Pass> {
    (1usize..=12)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(0.5..=1.1f64, n),
                prop::option::of(prop::collection::vec(log_uniform(1e-3, 8.0), n)),
                0.5..=3.0f64,
            )
        })
        .prop_map(|(rho, faces, volume)| Pass { rho, faces, volume })
}

fn run_pass<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    radius: f64,
    p: &Pass,
) -> Result<(Vec<f64>, ParticleOutput<T>), TestCaseError> {
    let n = p.rho.len();
    let dist: Vec<T> = p.rho.iter().map(|&r| T::c(r * radius)).collect();
    let ids: Vec<u64> = (0..n as u64).collect();
    let faces: Option<Vec<T>> = p
        .faces
        .as_ref()
        .map(|f| f.iter().map(|&a| T::c(a * radius * radius)).collect());
    let mut forces = vec![T::ZERO; n];
    let volume = T::c(p.volume) * params.solid_volume();
    let out = particle_pass(
        params,
        state,
        Contacts {
            distances: &dist,
            ids: &ids,
            face_areas: faces.as_deref(),
        },
        volume,
        &mut forces,
        None,
    )
    .map_err(|e| TestCaseError::fail(format!("{e:?}")))?;
    Ok((forces.iter().map(|f| f.to_f64()).collect(), out))
}

/// Any sequence of passes (contacts appearing, moving, vanishing; loading
/// and unloading) gives finite, non-negative forces, a finite radius and
/// a pressure between `H` and `kappa`.
fn passes_are_finite<T: Real>(c: &(Material64, Vec<Pass>)) -> Result<(), TestCaseError> {
    let params = c.0.params::<T>();
    let mut state = ParticleState::new();
    let (h, kappa) = (params.hardness().to_f64(), params.bulk_modulus().to_f64());
    for p in &c.1 {
        let (forces, out) = run_pass(&params, &mut state, c.0.radius, p)?;
        for f in &forces {
            prop_assert!(f.is_finite() && *f >= 0.0, "force {f}");
        }
        prop_assert!(out.radius.is_finite() && out.radius >= T::ZERO);
        let pr = out.pressure.to_f64();
        let e = 8.0 * eps::<T>();
        prop_assert!(pr >= h * (1.0 - e) && pr <= kappa * (1.0 + e), "P = {pr}");
        prop_assert!(state.is_consistent());
    }
    Ok(())
}
property!(
    pass_finite_and_non_negative,
    (material(), prop::collection::vec(pass(), 1..6)),
    passes_are_finite
);

/// Eq. 2: `P(V)` does not increase with `V` and is continuous at `V1` and
/// `V2` (its slope is bounded by `kappa` and `alpha (beta - 1) H / (V1 -
/// V2)`, in units of `V_s`).
fn pressure_is_continuous<T: Real>(c: &(Material64, f64, f64)) -> Result<(), TestCaseError> {
    let params = c.0.params::<T>();
    let (v1, v2) = (params.v1_ratio().to_f64(), params.v2_ratio().to_f64());
    let h = (c.2 * (v1 - v2)).max(64.0 * eps::<T>());
    let p = |v: f64| mean_pressure(&params, T::c(v)).0.to_f64();
    let (hard, kappa) = (params.hardness().to_f64(), params.bulk_modulus().to_f64());
    let slope = kappa.max(c.0.alpha * (c.0.beta - 1.0) * hard / (v1 - v2));
    let e = 16.0 * eps::<T>() * kappa;
    for at in [v1, v2] {
        let jump = (p(at - h) - p(at + h)).abs();
        prop_assert!(
            jump <= 2.0 * h * slope * (1.0 + 1e-6) + e,
            "jump {jump} at {at}"
        );
    }
    let (a, b) = (c.1.min(2.0), (c.1 + h).min(3.0));
    prop_assert!(p(a) >= p(b) - e, "P({a}) < P({b})");
    Ok(())
}
property!(
    pressure_continuous_and_monotone,
    (material(), 0.0..=3.0f64, log_uniform(1e-9, 1e-2)),
    pressure_is_continuous
);

/// Hydrostatic loading to a strain `s_max` and unloading along the same
/// strains (6 contacts at r, cell 8 r^3, faces 4 r^2): the work the
/// particle absorbs over the cycle is >= 0 (no energy is created; before
/// `X_c` the curve is retraced exactly, so it is 0), and everything stays
/// finite and non-negative. Without face caps the loading force does not
/// decrease as the strain grows.
///
/// Over porosities up to 0.3: for more porous particles (0.4 and up,
/// lambda of Eq. 15 above about 0.5) the unloading continuation past X_c
/// can give back more work than the loading took (0.7 % at phi_0 = 0.4
/// unloaded just after X_c, 5 % at 0.5, 18 % at 0.48 with kappa = 4 H);
/// reported, see docs/DOMAIN.md.
///
/// (Pointwise the unloading force may exceed the loading force right next
/// to `X_c`: the extrapolation of Eq. 13 is tangent to the Eq. 11 radius
/// there and lies above it to second order; 0.13 % one step before `X_c`
/// in the case that showed it. Over the cycle the extrapolated unloading
/// branch lies far below, so the net work is positive.)
fn hydrostatic_cycle<T: Real>(c: &(Material64, f64, usize, bool)) -> Result<(), TestCaseError> {
    let params = c.0.params::<T>();
    let (s_max, steps, with_faces) = (c.1, c.2, c.3);
    let mut state = ParticleState::new();
    let hydro = |s: f64| {
        let rho = 1.0 - s;
        Pass {
            rho: vec![rho; 6],
            faces: with_faces.then(|| vec![4.0 * rho * rho; 6]),
            volume: 8.0 * rho * rho * rho * c.0.radius.powi(3) / params.solid_volume().to_f64(),
        }
    };
    let strains: Vec<f64> = (0..=steps)
        .map(|k| s_max * k as f64 / steps as f64)
        .collect();
    let mut loading = Vec::new();
    for &s in &strains {
        let (f, _) = run_pass(&params, &mut state, c.0.radius, &hydro(s))?;
        prop_assert!(f.iter().all(|x| x.is_finite() && *x >= 0.0));
        loading.push(f[0]);
    }
    let scale = loading.iter().cloned().fold(0.0, f64::max);
    let tol = 1e3 * eps::<T>() * scale;
    if !with_faces {
        for w in loading.windows(2) {
            prop_assert!(
                w[1] >= w[0] - tol,
                "loading force fell: {} -> {}",
                w[0],
                w[1]
            );
        }
    }
    let mut unloading = vec![0.0; strains.len()];
    for (k, &s) in strains.iter().enumerate().rev() {
        let (f, _) = run_pass(&params, &mut state, c.0.radius, &hydro(s))?;
        prop_assert!(f.iter().all(|x| x.is_finite() && *x >= 0.0));
        unloading[k] = f[0];
    }
    // Work along the strain (trapezoidal rule on the same points both ways).
    let work = |f: &[f64]| -> f64 {
        f.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum::<f64>() * (s_max / steps as f64)
    };
    let absorbed = work(&loading) - work(&unloading);
    let total = work(&loading);
    prop_assert!(
        absorbed >= -1e3 * eps::<T>() * total,
        "created {} of {total}",
        -absorbed
    );
    Ok(())
}
property!(
    hydrostatic_cycle_creates_no_energy,
    (
        material().prop_map(|mut m| {
            m.porosity = m.porosity.min(0.3);
            m
        }),
        0.01..=0.35f64,
        10usize..120,
        any::<bool>()
    ),
    hydrostatic_cycle
);

/// Continuity across the regime switches on the hydrostatic path (V1, X_c,
/// the face switch, V2), in f64. Loading through 600 equal strain steps,
/// a step that changes the force by more than 4 times both neighbouring
/// steps is suspect (a jump, or only several kinks close together); it is
/// replayed in 64 sub-steps, and no sub-step may carry more than a quarter
/// of the sub-steps' total variation (a jump keeps its whole size in one
/// sub-step however fine they are; a kink does not).
fn hydrostatic_is_continuous(c: &(Material64, f64)) -> Result<(), TestCaseError> {
    let params = c.0.params::<f64>();
    let radius = c.0.radius;
    let steps = 600;
    let ds = c.1 / steps as f64;
    let at = |state: &mut ParticleState<f64>, s: f64| -> Result<f64, TestCaseError> {
        let rho = 1.0 - s;
        let p = Pass {
            rho: vec![rho; 6],
            faces: Some(vec![4.0 * rho * rho; 6]),
            volume: 8.0 * rho.powi(3) * radius.powi(3) / params.solid_volume(),
        };
        Ok(run_pass(&params, state, radius, &p)?.0[0])
    };
    let mut state = ParticleState::new();
    let mut forces = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        forces.push(at(&mut state, ds * k as f64)?);
    }
    let d: Vec<f64> = forces.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let scale = forces.iter().cloned().fold(0.0, f64::max);
    let suspects = (1..d.len() - 1)
        .filter(|&k| d[k] > 4.0 * d[k - 1].max(d[k + 1]) + 1e-9 * scale)
        .take(4);
    for k in suspects {
        let mut state = ParticleState::new();
        for j in 0..=k {
            at(&mut state, ds * j as f64)?;
        }
        let mut prev = forces[k];
        let (mut biggest, mut variation) = (0.0f64, 0.0);
        for j in 1..=64 {
            let f = at(&mut state, ds * (k as f64 + j as f64 / 64.0))?;
            biggest = biggest.max((f - prev).abs());
            variation += (f - prev).abs();
            prev = f;
        }
        prop_assert!(
            biggest <= 0.25 * variation + 1e-9 * scale,
            "jump in step {k}: one sub-step {biggest} of {variation}"
        );
    }
    Ok(())
}
property!(
    once: hydrostatic_continuous_across_switches,
    (material(), 0.05..=0.45f64),
    hydrostatic_is_continuous
);

/// f32 against f64 over random passes from the same (f32-rounded) inputs:
/// within 1e-4 relative plus the force of one rounding of a distance
/// (`2 pi R^2 P eps`), as docs/TRUNCATED_SPHERE.md promises, plus the
/// conditioning of the bulk branch: `P = kappa (1 - V/V_s)` loses `eps
/// kappa / P` relative to cancellation (up to `eps kappa / (beta H)`, 1e-3
/// in f32 for kappa = 1e4 H).
fn f32_accuracy(c: &(Material64, Vec<Pass>)) -> Result<(), TestCaseError> {
    let mut m = c.0.clone();
    m.radius = m.radius as f32 as f64;
    let (p32, p64) = (m.params::<f32>(), m.params::<f64>());
    let (mut s32, mut s64) = (ParticleState::new(), ParticleState::new());
    for p in &c.1 {
        // Round the inputs to f32 first, so both see the same numbers.
        let q = Pass {
            rho: p
                .rho
                .iter()
                .map(|&r| (r * m.radius) as f32 as f64 / m.radius)
                .collect(),
            faces: p.faces.clone(),
            volume: p.volume,
        };
        let (f32s, out) = run_pass(&p32, &mut s32, m.radius, &q)?;
        let (f64s, _) = run_pass(&p64, &mut s64, m.radius, &q)?;
        let pressure = out.pressure.to_f64();
        let floor = 2.0
            * std::f64::consts::PI
            * m.radius
            * m.radius
            * pressure
            * f32::EPSILON as f64
            * 64.0;
        let bulk = 64.0 * f32::EPSILON as f64 * p64.bulk_modulus() / pressure;
        for (a, b) in f32s.iter().zip(&f64s) {
            prop_assert!(
                (a - b).abs() <= (1e-4 + bulk) * b + floor,
                "f32 {a} vs f64 {b}"
            );
        }
    }
    Ok(())
}
property!(
    once: f32_matches_f64,
    (material(), prop::collection::vec(pass(), 1..4)),
    f32_accuracy
);

/// The pair step: symmetric in p and q, between the two estimates, never
/// negative; the two force vectors are exactly equal and opposite.
fn pair_step<T: Real>(c: &(f64, f64, [f64; 3], u8)) -> Result<(), TestCaseError> {
    let (p, q) = (T::c(c.0), T::c(c.1));
    let rule = match c.3 % 3 {
        0 => CombineRule::Mean,
        1 => CombineRule::Min,
        _ => CombineRule::Max,
    };
    let f = pair_force(p, q, rule);
    prop_assert_eq!(f, pair_force(q, p, rule));
    prop_assert!(f >= p.min(q) && f <= p.max(q) && f >= T::ZERO);
    let n = Vec3::new(T::c(c.2[0]), T::c(c.2[1]), T::c(c.2[2]));
    let (on_p, on_q) = pair_force_vectors(p, q, n, rule);
    prop_assert_eq!(on_p, -on_q);
    Ok(())
}
property!(
    pair_step_symmetric,
    (magnitude(1e6), magnitude(1e6), direction(), any::<u8>()),
    pair_step
);

/// Contact planes: `r_p + r_q = d`; swapping the particles swaps the
/// distances; the radical plane has equal power `r^2 - R^2` on both sides.
fn planes<T: Real>(c: &(f64, f64, f64, u8)) -> Result<(), TestCaseError> {
    let (rp0, rq0) = (T::c(c.0), T::c(c.1));
    let d = T::c(c.2 * (c.0 + c.1));
    let plane = match c.3 % 3 {
        0 => ContactPlane::Radical,
        1 => ContactPlane::Bisector,
        _ => ContactPlane::RadiusRatio,
    };
    let (a, b) = contact_distances(d, rp0, rq0, plane);
    let (b2, a2) = contact_distances(d, rq0, rp0, plane);
    let e = eps::<T>();
    let size = (c.0 + c.1) * (1.0 + c.2) + (c.0 * c.0 + c.1 * c.1) / d.to_f64();
    prop_assert!(a.is_finite() && b.is_finite());
    prop_assert!((a + b - d).to_f64().abs() <= 4.0 * e * size);
    prop_assert!(
        (a - a2).to_f64().abs() <= 8.0 * e * size && (b - b2).to_f64().abs() <= 8.0 * e * size
    );
    if plane == ContactPlane::Radical {
        let (a, b, rp, rq) = (a.to_f64(), b.to_f64(), rp0.to_f64(), rq0.to_f64());
        let power = (a * a - rp * rp) - (b * b - rq * rq);
        prop_assert!(power.abs() <= 32.0 * e * size * size, "power {power}");
    }
    Ok(())
}
property!(
    contact_planes,
    (
        in_range(RADIUS),
        in_range(RADIUS),
        0.5..=1.0f64,
        any::<u8>()
    ),
    planes
);

/// A proportional loading through `X_c`: contact i at `rho_i(s) = 1 -
/// s c_i` (units of `R_p0`, `s` the load parameter), steps of `h` in `s`,
/// crossing `X_c` at the fraction `phase` of a step, or (`fresh`) a new
/// state whose first pass is already `phase h` past the crossing.
#[derive(Clone, Debug)]
pub struct Switch {
    material: Material64,
    rates: Vec<f64>,
    h: f64,
    phase: f64,
    fresh: bool,
}

fn switch() -> impl Strategy<Value = Switch> {
    (
        material(),
        prop::collection::vec(0.7..=1.3f64, 3..=12),
        log_uniform(1e-6, 1e-2),
        prop_oneof![1 => Just(1.0), 3 => 1e-3..=1.0f64],
        any::<bool>(),
    )
        .prop_map(|(material, rates, h, phase, fresh)| Switch {
            material,
            rates,
            h,
            phase,
            fresh,
        })
}

/// `(A, B)` of Eqs. 8-9 (units of `R_p0`) for the distances `rho`.
fn sums(lambda: f64, rho: impl Iterator<Item = f64>) -> (f64, f64) {
    let (s1, s3) = rho.fold((0.0, 0.0), |(a, b), r| (a + r, b + r * r * r));
    ((3.0 + lambda) * s1, 4.0 + (1.0 + lambda) * s3)
}

/// The extrapolated branch is Eq. 13 anchored at the exact crossing of
/// `X = X_c` on the loading path (found here in f64 by bisection), whatever
/// the step size (1e-6 to 1e-2 in the load parameter) and the overshoot of
/// the step that crosses, and for a fresh state: to 1e-9 `R_p0` in f64, to
/// 32 eps (the rounding of the distances and of Eq. 13) in f32.
fn switch_anchored<T: Real>(c: &Switch) -> Result<(), TestCaseError> {
    let p64 = c.material.params::<f64>();
    let p = c.material.params::<T>();
    let (lambda, x_c) = (p64.lambda(), p64.x_c());
    let m = c.rates.len() as f64 - 2.0;
    let x_at = |s: f64| {
        let (a, b) = sums(lambda, c.rates.iter().map(|k| 1.0 - s * k));
        54.0 * m * m * b / (a * a * a)
    };
    // X grows along the path; the rates keep rho >= 0.01 below s = 0.76.
    let (mut lo, mut hi) = (0.0, 0.75);
    if x_at(hi) < x_c {
        return Ok(());
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if x_at(mid) < x_c {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let s_c = 0.5 * (lo + hi);
    if s_c + 12.0 * c.h > 0.75 || s_c < 2.0 * c.h {
        return Ok(());
    }
    let (a_c, b_c) = sums(lambda, c.rates.iter().map(|k| 1.0 - s_c * k));
    let r_c = p64.t_c() * a_c / (6.0 * m);
    let denom = 6.0 * m * r_c - 2.0 * a_c;
    let reference = |rho: &[f64]| {
        let (a, b) = sums(lambda, rho.iter().copied());
        r_c + r_c / denom * (a - a_c) - (b - b_c) / (r_c * denom)
    };
    let mut loads = vec![];
    if !c.fresh {
        loads.push(s_c - (2.0 - c.phase) * c.h);
        loads.push(s_c - (1.0 - c.phase) * c.h);
    }
    for k in 0..=8 {
        loads.push(s_c + (c.phase + k as f64) * c.h);
    }
    let r0 = p.radius();
    let n = c.rates.len();
    let ids: Vec<u64> = (0..n as u64).map(|i| 1000 + 7 * i).collect();
    let mut state = ParticleState::<T>::new();
    let mut forces = vec![T::ZERO; n];
    let e = eps::<T>();
    let tol = if e < 1e-10 { 1e-9 } else { 32.0 * e };
    for s in loads {
        let distances: Vec<T> = c.rates.iter().map(|k| r0 * T::c(1.0 - s * k)).collect();
        let out = particle_pass(
            &p,
            &mut state,
            Contacts {
                distances: &distances,
                ids: &ids,
                face_areas: None,
            },
            T::c(8.0) * r0 * r0 * r0,
            &mut forces,
            None,
        );
        let Ok(out) = out else {
            prop_assert!(false, "pass failed at s = {s}: {out:?}");
            unreachable!()
        };
        if out.regime == RadiusRegime::Extrapolated {
            let seen: Vec<f64> = distances.iter().map(|&r| (r / r0).to_f64()).collect();
            let got = (out.radius / r0).to_f64();
            let want = reference(&seen);
            prop_assert!(
                (got - want).abs() <= tol,
                "s = {s} (crossing {s_c}): R = {got}, Eq. 13 at the crossing {want}"
            );
        } else {
            // Before the crossing, up to the rounding of the distances.
            prop_assert!(s < s_c + 16.0 * e, "no switch at s = {s} > {s_c}");
        }
    }
    prop_assert_eq!(state.regime(), RadiusRegime::Extrapolated);
    Ok(())
}
property!(
    extrapolation_anchored_at_crossing,
    switch(),
    switch_anchored
);
