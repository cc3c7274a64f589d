//! A fixed set of kernel results as bit patterns, for the comparison of
//! builds with different feature sets (`tests/math_source.rs`). Shared by
//! that test (default features) and the `math-bits` program (built with
//! `--no-default-features`). Every value goes through the public API.

use demcontact::calibration::{compression, restitution, timestep, voigt};
use demcontact::contact::{ContactHistory, Model};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::normal::hertz::{Hertz, HertzDamping};
use demcontact::normal::thornton_ning::ThorntonNing;
use demcontact::real::Real;
use demcontact::rolling::epsd::Epsd;
use demcontact::tangential::mindlin::Mindlin;
use demcontact::truncated_sphere::{hydrostatic_load, Material, Options, Params, ParticleState};
use demcontact::vector::Vec3;

/// One named result: its name and its bits widened to `u64` (`f32` bits in
/// the low half). An error is recorded as the bit pattern `u64::MAX`.
pub type Entry = (String, u64);

fn bits<T: Real>(x: T) -> u64 {
    let w = x.to_f64();
    if core::mem::size_of::<T>() == 4 {
        u64::from((w as f32).to_bits())
    } else {
        w.to_bits()
    }
}

fn push<T: Real, E>(out: &mut Vec<Entry>, name: String, r: Result<T, E>) {
    out.push((name, r.map(bits).unwrap_or(u64::MAX)));
}

/// The four parameter sets of Persson2015, Table 1: R_p0 (m), phi_0, H (Pa),
/// kappa (Pa).
const TABLE_1: [(&str, f64, f64, f64, f64); 4] = [
    ("mcc-p", 0.469e-3, 0.105, 97.9e6, 6.25e9),
    ("mcc-np", 0.469e-3, 0.0, 97.9e6, 6.25e9),
    ("lac-p", 0.522e-3, 0.179, 53.1e6, 4.17e9),
    ("lac-np", 0.522e-3, 0.0, 53.1e6, 4.17e9),
];

fn truncated_sphere<T: Real>(p: &str, out: &mut Vec<Entry>) {
    for (case, r0, phi, h, kappa) in TABLE_1 {
        let m = Material::new(T::c(r0), T::c(phi), T::c(h), T::c(kappa));
        let params = match Params::new(m, Options::default()) {
            Ok(params) => params,
            Err(_) => {
                out.push((format!("{p} ts {case} prepare"), u64::MAX));
                continue;
            }
        };
        let derived = [
            ("solid_volume", params.solid_volume()),
            ("v1_ratio", params.v1_ratio()),
            ("v2_ratio", params.v2_ratio()),
            ("lambda", params.lambda()),
            ("x_c", params.x_c()),
            ("t_c", params.t_c()),
            ("r_c", params.r_c()),
            ("r_m", params.r_m()),
            ("xi", params.xi()),
        ];
        for (name, v) in derived {
            out.push((format!("{p} ts {case} {name}"), bits(v)));
        }
        out.push((format!("{p} ts {case} k_si"), params.k_si().to_bits()));
        out.push((
            format!("{p} ts {case} k_relative"),
            params.k_relative().to_bits(),
        ));
        // A hydrostatic load path through the three radius regimes.
        let mut state = ParticleState::new();
        for step in 0..40 {
            let r = T::c(r0 * (1.0 - 0.008 * f64::from(step)));
            match hydrostatic_load(&params, &mut state, r) {
                Ok((o, force)) => {
                    out.push((format!("{p} ts {case} step {step} radius"), bits(o.radius)));
                    out.push((
                        format!("{p} ts {case} step {step} pressure"),
                        bits(o.pressure),
                    ));
                    out.push((format!("{p} ts {case} step {step} force"), bits(force)));
                }
                Err(_) => out.push((format!("{p} ts {case} step {step}"), u64::MAX)),
            }
        }
    }
}

/// Prepared parameters over a grid of exponents, porosities and radii (the
/// pressure-law constants use non-integer powers).
fn truncated_sphere_grid<T: Real>(p: &str, out: &mut Vec<Entry>) {
    for alpha in [1.3, 2.25, 3.7, 5.0, 7.9] {
        for phi in [0.0, 0.05, 0.105, 0.2, 0.31] {
            for r0 in [1e-5, 0.469e-3, 0.522e-3, 2.1e-2] {
                let mut m = Material::new(T::c(r0), T::c(phi), T::c(97.9e6), T::c(6.25e9));
                m.alpha = T::c(alpha);
                m.beta = T::c(1.0 + 0.4 * alpha);
                let name = format!("{p} ts grid alpha={alpha} phi={phi} r0={r0}");
                match Params::new(m, Options::default()) {
                    Ok(params) => {
                        out.push((format!("{name} k_si"), params.k_si().to_bits()));
                        out.push((format!("{name} k_relative"), params.k_relative().to_bits()));
                        out.push((format!("{name} r_m"), bits(params.r_m())));
                        out.push((format!("{name} xi"), bits(params.xi())));
                        out.push((format!("{name} v1_ratio"), bits(params.v1_ratio())));
                    }
                    Err(_) => out.push((name, u64::MAX)),
                }
            }
        }
    }
}

fn laws<T: Real>(p: &str, out: &mut Vec<Entry>) {
    for e in [0.1, 0.3, 0.5, 0.7, 0.9, 0.99] {
        for clamp in [false, true] {
            push(
                out,
                format!("{p} hertz alpha e={e} clamp={clamp}"),
                restitution::hertz_alpha(T::c(e), clamp),
            );
            push(
                out,
                format!("{p} hertz zeta e={e} clamp={clamp}"),
                restitution::hertz_damping_fraction(T::c(e), clamp),
            );
        }
        push(
            out,
            format!("{p} hertz tsuji e={e}"),
            restitution::hertz_tsuji_alpha(T::c(e)),
        );
        push(
            out,
            format!("{p} linear zeta e={e}"),
            restitution::linear_damping_fraction(T::c(e)),
        );
        push(
            out,
            format!("{p} tn ratio e={e}"),
            restitution::thornton_ning_speed_ratio(T::c(e)),
        );
    }
    for alpha in [0.05, 0.3, 1.0] {
        push(
            out,
            format!("{p} hertz e alpha={alpha}"),
            restitution::hertz_from_alpha(T::c(alpha), false),
        );
    }
    push(
        out,
        format!("{p} tn e ratio=0.1"),
        restitution::thornton_ning_from_speed_ratio(T::c(0.1)),
    );
    push(
        out,
        format!("{p} rayleigh"),
        timestep::rayleigh(T::c(1e-3), T::c(2500.0), T::c(1e9), T::c(0.3)),
    );
    push(
        out,
        format!("{p} cundall"),
        timestep::cundall_strack(T::c(1e-3), T::c(1e4)),
    );
    push(
        out,
        format!("{p} heckel D=0.8"),
        compression::heckel_transform(T::c(0.8)),
    );
    let moduli = voigt::Packing::new(T::c(6.0), T::c(0.4), T::c(1e-3))
        .and_then(|pk| voigt::moduli(&pk, T::c(1e5), T::c(5e4)));
    if let Ok(m) = moduli {
        for (name, v) in [
            ("E", m.youngs_modulus),
            ("nu", m.poisson_ratio),
            ("K", m.bulk_modulus),
            ("G", m.shear_modulus),
        ] {
            out.push((format!("{p} voigt {name}"), bits(v)));
        }
    } else {
        out.push((format!("{p} voigt"), u64::MAX));
    }
}

fn grain<T: Real>(x: f64, v: f64, w: f64) -> Particle<T> {
    Particle {
        position: Vec3::new(T::c(x), T::c(0.3 * x), T::ZERO),
        velocity: Vec3::new(T::c(v), T::c(0.2 * v), T::c(-0.1 * v)),
        angular_velocity: Vec3::new(T::c(w), T::c(-w), T::c(0.5 * w)),
        radius: T::c(1e-3),
        mass: T::c(4e-6),
    }
}

fn contacts<T: Real>(p: &str, out: &mut Vec<Entry>) {
    let hertz = Hertz::new(T::c(5e8), HertzDamping::CriticalFraction(T::c(0.2)), true);
    let tn = ThorntonNing::new(T::c(5e8), T::c(1e8), Some(T::c(5e-5)));
    let mindlin = Mindlin::new(T::c(2e8), T::c(0.5), T::c(0.1));
    let epsd = Epsd::new(T::c(0.1), T::c(1e5), T::c(0.3), T::c(0.4));
    let (Ok(hertz), Ok(tn), Ok(mindlin), Ok(epsd)) = (hertz, tn, mindlin, epsd) else {
        out.push((format!("{p} contacts prepare"), u64::MAX));
        return;
    };
    let a = Model {
        normal: hertz,
        tangential: mindlin,
        rolling: epsd,
        twisting: (),
        adhesion: (),
    };
    let b = Model {
        normal: tn,
        tangential: mindlin,
        rolling: epsd,
        twisting: (),
        adhesion: (),
    };
    let (mut ha, mut hb) = (ContactHistory::default(), ContactHistory::default());
    // An approach, a loading and an unloading, with sliding and rolling.
    for step in 0..60 {
        let s = f64::from(step);
        let u = (s - 30.0) / 30.0;
        let gap = 2e-3 - 4e-5 * (1.0 - u * u);
        let c = sphere_sphere(
            &grain::<T>(0.0, 0.3, 20.0),
            &grain::<T>(gap, -0.3, -10.0 + s),
        );
        let fa = a.evaluate(&c, &mut ha, T::c(1e-6));
        let fb = b.evaluate(&c, &mut hb, T::c(1e-6));
        for (law, f) in [("hertz", fa), ("tn", fb)] {
            let vals = [
                f.force.x,
                f.force.y,
                f.force.z,
                f.torque_i.x,
                f.torque_i.y,
                f.torque_j.z,
                f.normal_force,
            ];
            for (k, v) in vals.into_iter().enumerate() {
                out.push((format!("{p} contact {law} step {step} {k}"), bits(v)));
            }
        }
    }
}

/// Every result, for `f64` and `f32`.
pub fn all() -> Vec<Entry> {
    let mut out = Vec::new();
    truncated_sphere::<f64>("f64", &mut out);
    truncated_sphere::<f32>("f32", &mut out);
    truncated_sphere_grid::<f64>("f64", &mut out);
    truncated_sphere_grid::<f32>("f32", &mut out);
    laws::<f64>("f64", &mut out);
    laws::<f32>("f32", &mut out);
    contacts::<f64>("f64", &mut out);
    contacts::<f32>("f32", &mut out);
    out
}
