//! Error of each approximation against the exact path (f64, closed form,
//! exact cell), beside the costs of the report.

use crate::data::{uniform, Set, DT};
use crate::laws::{spec, Law, Precision};
use demcontact::geometry::Particle;
use demcontact::truncated_sphere::{
    hydrostatic_load, radius_closed_form, radius_newton, Material, Options, Params, ParticleState,
};
use demcontact::{Real, Vec3};

/// Overlaps of the sweep, as `delta / R*`.
pub const OVERLAP_RATIOS: [f64; 4] = [1e-5, 1e-4, 1e-3, 1e-2];
/// Steps each contact of the sweep is evaluated for (its history evolving).
pub const SWEEP_STEPS: usize = 50;

/// f32 error of one law over the sweep.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LawError {
    /// Per overlap ratio of [`OVERLAP_RATIOS`]: the largest normwise
    /// relative error of the force on `i` and of the torque on `i`.
    pub by_overlap: Vec<(f64, f64, f64)>,
    /// Largest force error over overlaps from 1e-4 R* up.
    pub max_force: f64,
    /// Largest torque error over overlaps from 1e-4 R* up.
    pub max_torque: f64,
    /// Median force error over overlaps from 1e-4 R* up.
    pub median_force: f64,
    /// Median torque error over overlaps from 1e-4 R* up.
    pub median_torque: f64,
    /// Contact evaluations compared.
    pub samples: usize,
}

fn unit(state: &mut u64) -> Vec3<f64> {
    loop {
        let v = Vec3::new(
            2.0 * uniform(state) - 1.0,
            2.0 * uniform(state) - 1.0,
            2.0 * uniform(state) - 1.0,
        );
        let n2 = v.norm_squared();
        if n2 > 1e-2 && n2 <= 1.0 {
            return v * (1.0 / n2.sqrt());
        }
    }
}

/// The sweep's pairs for one overlap ratio: radii 1 and 1.5 mm, random line
/// of centres, approach rates +-1e-3 to +-0.3 m/s, sliding 1e-3 to 0.3 m/s,
/// rotation up to 300 rad/s; particle `i` centred at `origin` (m).
#[must_use]
pub fn sweep_pairs(
    ratio: f64,
    origin: Vec3<f64>,
    seed: u64,
) -> Vec<(Particle<f64>, Particle<f64>)> {
    let (ri, rj) = (1e-3, 1.5e-3);
    let reff = ri * rj / (ri + rj);
    let mut s = seed;
    let speeds = [1e-3, 1e-2, 0.1, 0.3];
    let mut out = Vec::new();
    for &vn in &speeds {
        for sign in [1.0, -1.0] {
            for &vt in &speeds {
                let n = unit(&mut s);
                let t = unit(&mut s).reject(n);
                let t = t * (1.0 / t.norm());
                let d = ri + rj - ratio * reff;
                let w = unit(&mut s) * (1000.0 * vt * uniform(&mut s));
                let i = Particle {
                    position: origin,
                    velocity: n * (0.5 * sign * vn) + t * (0.5 * vt),
                    angular_velocity: w,
                    radius: ri,
                    mass: 2500.0 * 4.0 / 3.0 * core::f64::consts::PI * ri * ri * ri,
                };
                let j = Particle {
                    position: origin + n * d,
                    velocity: n * (-0.5 * sign * vn) - t * (0.5 * vt),
                    angular_velocity: -w * 0.5,
                    radius: rj,
                    mass: 2500.0 * 4.0 / 3.0 * core::f64::consts::PI * rj * rj * rj,
                };
                out.push((i, j));
            }
        }
    }
    out
}

fn to_f32(p: &Particle<f64>) -> Particle<f32> {
    let v = |a: Vec3<f64>| Vec3::new(a.x as f32, a.y as f32, a.z as f32);
    Particle {
        position: v(p.position),
        velocity: v(p.velocity),
        angular_velocity: v(p.angular_velocity),
        radius: p.radius as f32,
        mass: p.mass as f32,
    }
}

fn to_f64(p: &Particle<f32>) -> Particle<f64> {
    let v = |a: Vec3<f32>| Vec3::new(f64::from(a.x), f64::from(a.y), f64::from(a.z));
    Particle {
        position: v(p.position),
        velocity: v(p.velocity),
        angular_velocity: v(p.angular_velocity),
        radius: f64::from(p.radius),
        mass: f64::from(p.mass),
    }
}

fn rel(a: Vec3<f32>, b: Vec3<f64>) -> Option<f64> {
    let nb = b.norm();
    if nb == 0.0 {
        return None;
    }
    let d = Vec3::new(a.x as f64 - b.x, a.y as f64 - b.y, a.z as f64 - b.z);
    Some(d.norm() / nb)
}

/// f32 against f64 for `law` through the C batch, over the sweep: every
/// contact evaluated [`SWEEP_STEPS`] times with its history, f32 inputs the
/// f64 inputs rounded (as a host storing f32 would have them), `i` centred
/// at `origin` (m).
///
/// With `same_inputs`, the f64 path gets the rounded inputs too, so that
/// the error is the arithmetic's alone.
#[must_use]
pub fn law_f32_error(law: Law, origin: Vec3<f64>, same_inputs: bool) -> LawError {
    let m64 = f64::prepare(&spec::<f64>(law));
    let m32 = f32::prepare(&spec::<f32>(law));
    let mut e = LawError::default();
    let mut realistic = Vec::new();
    let mut realistic_t = Vec::new();
    for (k, &ratio) in OVERLAP_RATIOS.iter().enumerate() {
        let pairs = sweep_pairs(ratio, origin, 17 + k as u64);
        let p32: Vec<_> = pairs.iter().map(|(a, b)| (to_f32(a), to_f32(b))).collect();
        let pairs = if same_inputs {
            p32.iter().map(|(a, b)| (to_f64(a), to_f64(b))).collect()
        } else {
            pairs
        };
        let mut s64 = Set::<f64>::new(pairs);
        let mut s32 = Set::<f32>::new(p32);
        let (mut fmax, mut tmax) = (0.0f64, 0.0f64);
        for _ in 0..SWEEP_STEPS {
            assert_eq!(s64.c_batch(&m64, DT), demcontact_ffi::Status::Ok);
            assert_eq!(s32.c_batch(&m32, DT as f32), demcontact_ffi::Status::Ok);
            for (a, b) in s32.out.iter().zip(&s64.out) {
                e.samples += 1;
                if let Some(x) = rel(a.force, b.force) {
                    fmax = fmax.max(x);
                    if ratio >= 1e-4 {
                        realistic.push(x);
                    }
                }
                if let Some(x) = rel(a.torque_i, b.torque_i) {
                    tmax = tmax.max(x);
                    if ratio >= 1e-4 {
                        realistic_t.push(x);
                    }
                }
            }
        }
        e.by_overlap.push((ratio, fmax, tmax));
        if ratio >= 1e-4 {
            e.max_force = e.max_force.max(fmax);
            e.max_torque = e.max_torque.max(tmax);
        }
    }
    realistic.sort_by(f64::total_cmp);
    e.median_force = realistic.get(realistic.len() / 2).copied().unwrap_or(0.0);
    realistic_t.sort_by(f64::total_cmp);
    e.median_torque = realistic_t
        .get(realistic_t.len() / 2)
        .copied()
        .unwrap_or(0.0);
    e
}

/// The truncated-sphere parameters of the report: MCC (P) of Persson2015,
/// Table 1.
#[must_use]
pub fn ts_params<T: Real>() -> Params<T> {
    Params::new(
        Material::new(T::c(0.469e-3), T::c(0.105), T::c(97.9e6), T::c(6.25e9)),
        Options::default(),
    )
    .unwrap()
}

/// An irregular particle of the truncated-sphere benchmarks: `n <= 12`
/// contacts at about `ratio * R_p0` (`R_p0` of [`ts_params`]; 0.95: before
/// `X_c`, the closed-form cubic of Persson2015 Eq. 11; 0.78: past it,
/// Eq. 13), as `(distances, ids, face areas, cell volume)` (SI), the
/// entries past `n` zero.
#[must_use]
pub fn ts_particle<T: Real>(n: usize, ratio: f64) -> ([T; 12], [u64; 12], [T; 12], T) {
    let r0 = 0.469e-3;
    let mut d = [T::ZERO; 12];
    let mut faces = [T::ZERO; 12];
    let mut ids = [0u64; 12];
    for i in 0..n {
        let r = r0 * ratio * (1.0 + 0.01 * ((i * 7) % 5) as f64 - 0.02);
        d[i] = T::c(r);
        faces[i] = T::c(4.0 * r * r);
        ids[i] = 1000 + i as u64;
    }
    (d, ids, faces, T::c(8.0 * (r0 * ratio).powi(3)))
}

/// `(m, A, B)` of the radius equation along hydrostatic loading (six
/// contacts) from strain 0.1 % to just before `X_c`, in steps of 1e-4.
#[must_use]
pub fn hydrostatic_path() -> Vec<(f64, f64, f64)> {
    let p = ts_params::<f64>();
    let lambda = p.lambda();
    let mut path = Vec::new();
    let mut strain = 1e-3;
    loop {
        let rho = 1.0 - strain;
        let a = (3.0 + lambda) * 6.0 * rho;
        let b = 4.0 + (1.0 + lambda) * 6.0 * rho * rho * rho;
        if 54.0 * 16.0 * b / (a * a * a) >= p.x_c() {
            break;
        }
        path.push((4.0, a, b));
        strain += 1e-4;
    }
    path
}

/// Error of a truncated-sphere approximation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TsError {
    /// Largest relative error of the radius (or force) against the f64
    /// closed form.
    pub max: f64,
    /// Mean Newton iterations (0 for the closed form).
    pub mean_iterations: f64,
    /// Most Newton iterations of one solve (0 for the closed form).
    pub max_iterations: u32,
}

/// Warm-started Newton solves of the radius along the hydrostatic path,
/// against the f64 closed form: `(f64, tolerance)`, `(f32, tolerance)`.
#[must_use]
pub fn newton_error(tol64: f64, tol32: f32) -> (TsError, TsError) {
    let path = hydrostatic_path();
    let (mut g64, mut g32) = (1.0f64, 1.0f32);
    let (mut e64, mut e32) = (TsError::default(), TsError::default());
    for &(m, a, b) in &path {
        let exact = radius_closed_form(m, a, b);
        let s = radius_newton(m, a, b, g64, tol64, 20);
        g64 = s.radius;
        e64.max = e64.max.max((s.radius / exact - 1.0).abs());
        e64.mean_iterations += f64::from(s.iterations);
        e64.max_iterations = e64.max_iterations.max(s.iterations);
        let s = radius_newton(m as f32, a as f32, b as f32, g32, tol32, 20);
        g32 = s.radius;
        e32.max = e32.max.max((f64::from(s.radius) / exact - 1.0).abs());
        e32.mean_iterations += f64::from(s.iterations);
        e32.max_iterations = e32.max_iterations.max(s.iterations);
    }
    e64.mean_iterations /= path.len() as f64;
    e32.mean_iterations /= path.len() as f64;
    (e64, e32)
}

/// The f32 closed-form radius against the f64 one along the path.
#[must_use]
pub fn closed_form_f32_error() -> f64 {
    hydrostatic_path()
        .iter()
        .map(|&(m, a, b)| {
            let exact = radius_closed_form(m, a, b);
            (f64::from(radius_closed_form(m as f32, a as f32, b as f32)) / exact - 1.0).abs()
        })
        .fold(0.0, f64::max)
}

/// The f32 per-particle pass against the f64 one: largest relative error of
/// the contact force along hydrostatic loading (strain 0.1 % to 25 %, past
/// `X_c`), SI inputs.
#[must_use]
pub fn ts_pass_f32_error() -> f64 {
    let (p64, p32) = (ts_params::<f64>(), ts_params::<f32>());
    let (mut s64, mut s32) = (ParticleState::<f64>::new(), ParticleState::<f32>::new());
    let r0 = 0.469e-3;
    let mut worst = 0.0f64;
    for k in 1..=250 {
        let r = r0 * (1.0 - 1e-3 * k as f64);
        let (_, f64_) = hydrostatic_load(&p64, &mut s64, r).unwrap();
        let (_, f32_) = hydrostatic_load(&p32, &mut s32, r as f32).unwrap();
        if f64_ > 0.0 {
            worst = worst.max((f64::from(f32_) / f64_ - 1.0).abs());
        }
    }
    worst
}
