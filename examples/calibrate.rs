//! From a target bulk response to contact parameters: the Voigt relations
//! (TriaxialVoigt) give k_n and k_t for a target Young's modulus and Poisson
//! ratio of a granular assembly with a given packing; then a stable time
//! step for the linear spring-dashpot, and the restitution and contact
//! duration a chosen damping fraction gives.
//!
//! Run: `cargo run --release --example calibrate`
//! or with your own values (SI units), in this order:
//! `cargo run --release --example calibrate -- E nu n_c porosity radius density zeta`
//! e.g. `... -- 1e8 0.2 6 0.4 1e-3 2650 0.2`.

use demcontact::calibration::restitution::linear as linear_restitution;
use demcontact::calibration::timestep::{cundall_strack, linear_contact_duration, linear_critical};
use demcontact::calibration::voigt::{
    moduli, predicted_groups, stiffness_from_youngs_poisson, Packing,
};
use demcontact::Error;

/// Fraction of the critical step actually used: several contacts per
/// particle stiffen it, so stay well below one contact's limit (0.1 to 0.2
/// is common practice, Persson2013 sec. 3.2).
const SAFETY: f64 = 0.2;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let defaults = [1e8, 0.2, 6.0, 0.4, 1e-3, 2650.0, 0.2];
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse::<f64>())
        .collect::<Result<_, _>>()?;
    if !args.is_empty() && args.len() != defaults.len() {
        return Err("expected 7 numbers: E nu n_c porosity radius density zeta".into());
    }
    let v = if args.is_empty() {
        &defaults[..]
    } else {
        &args[..]
    };
    let (e, nu, n_c, porosity, radius, density, zeta) = (v[0], v[1], v[2], v[3], v[4], v[5], v[6]);

    println!("target assembly: E = {e:.4e} Pa, nu = {nu}");
    println!("packing: n_c = {n_c}, porosity = {porosity}, radius = {radius:e} m, density = {density} kg/m^3");

    // 1. Contact stiffnesses (Voigt: upper estimates of the moduli, so the
    //    simulated assembly will come out somewhat softer; iterate from here).
    let packing = Packing::new(n_c, porosity, radius)?;
    let s = match stiffness_from_youngs_poisson(&packing, e, nu) {
        Ok(s) => s,
        Err(Error::NoSolution) => {
            return Err(format!(
                "nu = {nu} is not attainable with linear contacts under Voigt's hypothesis \
                 (needs -1 < nu <= 1/4)"
            )
            .into())
        }
        Err(err) => return Err(err.into()),
    };
    let back = moduli(&packing, s.normal, s.tangential)?;
    let groups = predicted_groups(s.tangential / s.normal)?;
    println!("\ncontact stiffness (Voigt, TriaxialVoigt Eqs. 17, 22):");
    println!("  k_n = {:.6e} N/m", s.normal);
    println!(
        "  k_t = {:.6e} N/m  (k_t / k_n = {:.4})",
        s.tangential,
        s.tangential / s.normal
    );
    println!(
        "  check: E = {:.6e} Pa, nu = {:.6}, K = {:.4e} Pa, G = {:.4e} Pa",
        back.youngs_modulus, back.poisson_ratio, back.bulk_modulus, back.shear_modulus
    );
    println!(
        "  dimensionless groups (Eqs. 33-36): E {:.4}, nu {:.4}, K {:.4}, G {:.4}",
        groups.youngs, groups.poisson, groups.bulk, groups.shear
    );

    // 2. Time step. Two equal spheres: m* = m / 2 in the normal direction.
    //    The tangential spring acts on the contact points, which also
    //    rotate: for solid spheres (I = 2/5 m r^2) their effective mass is
    //    2/7 of the translational one, so k_t can set the step when
    //    k_t / k_n > 2/7 (nu < 1/6).
    let mass = density * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
    let m_eff = mass / 2.0;
    let dt_normal = linear_critical(m_eff, s.normal, zeta)?;
    let dt_tangential = if s.tangential > 0.0 {
        cundall_strack(m_eff * 2.0 / 7.0, s.tangential)?
    } else {
        f64::INFINITY
    };
    let dt_crit = dt_normal.min(dt_tangential);
    let dt = SAFETY * dt_crit;
    println!("\ntime step (m = {mass:.4e} kg, m* = {m_eff:.4e} kg, zeta = {zeta}):");
    println!("  normal, damped (2/omega0)(sqrt(1 + zeta^2) - zeta): {dt_normal:.4e} s");
    println!("  tangential with rotation, undamped:                 {dt_tangential:.4e} s");
    println!("  use dt = {SAFETY} x {dt_crit:.4e} s = {dt:.4e} s");

    // 3. What the chosen damping gives in a collision (unclamped law).
    let restitution = linear_restitution(zeta)?;
    let t_c = linear_contact_duration(s.normal, m_eff, zeta)?;
    println!("\ncollision of two particles (linear spring-dashpot, unclamped):");
    println!("  restitution e = {restitution:.6}");
    println!(
        "  contact duration t_c = {t_c:.4e} s = {:.1} steps of dt",
        t_c / dt
    );
    Ok(())
}
