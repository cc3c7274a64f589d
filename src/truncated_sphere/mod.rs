//! The extended truncated-sphere model with Voronoi extension (Persson2015,
//! Eqs. 1-16; docs/REFERENCES.md section T).
//!
//! A plastically deforming particle with several simultaneous contacts is
//! approximated as a sphere of radius `R` truncated by one plane per
//! contact, at distance `r_i` from its centre. Volume balance (Eq. 7)
//! gives `R`, each contact's area is the circle `S_i = pi (R^2 - r_i^2)`
//! (Eq. 6), capped by the Voronoi face once it reaches it, and the force is
//! `F_i = P S_i` (Eq. 1) with a mean contact pressure `P` that rises from
//! the effective hardness `H` to the bulk response `kappa (1 - V / V_s)` as
//! the particle's Voronoi cell volume `V` shrinks (Eq. 2).
//!
//! Use:
//! 1. [`Params::new`] once per particle type ([`Material`], [`Options`]);
//!    every derived value of Persson2015 is available from it.
//! 2. One [`ParticleState`] per particle, stored by the host.
//! 3. Per step, [`particle_pass`] per particle, then [`pair_force`] per
//!    particle pair (wall contacts need no pair step).
//!
//! [`contact_distances`] places the contact plane of two particles
//! (radical plane by default). [`hydrostatic_load`] evaluates Persson2015's
//! reference case (six equal contacts on a cube cell).
//!
//! Units are SI at the interface; inside, lengths are relative to `R_p0`
//! and volumes to `V_s`, so `f32` stays accurate with SI inputs. Design
//! choices, domain and edge behaviour: `docs/TRUNCATED_SPHERE.md`.

mod params;
mod particle;
mod pressure;
mod radius;

#[cfg(test)]
mod tests;

pub use params::{
    hydrostatic_critical_ratio, lambda_eq15, validity_limit, Material, Options, Params,
    SingleContactRadius, VoronoiExtension, MAX_ALPHA, SEED_ALPHA, SEED_BETA,
};
pub use particle::{
    contact_distances, pair_force, pair_force_vectors, particle_pass, CombineRule, ContactPlane,
    Contacts, ParticleOutput, ParticleState, RadiusRegime, CAPACITY, MIN_DISTANCE_RATIO,
};
pub use pressure::{mean_pressure, mean_pressure_si, PressureBranch};
pub use radius::{
    cubic_parameter, implicit_derivatives, radius_closed_form, radius_eq11, radius_newton,
    radius_single, radius_two, reduced_root, Extrapolation, NewtonSolve,
};

use crate::error::Error;
use crate::real::Real;

/// Hydrostatic (triaxial, equal) loading of one particle, Persson2015's
/// reference case (Persson2015, Fig. 2): six contacts, all at distance `r`
/// (m), in a cubic Voronoi cell of side `2 r` (volume `8 r^3`, face area
/// `4 r^2`). Runs [`particle_pass`] on `state` and returns its output and
/// the force of one contact (N). Engineering strain is `1 - r / R_p0`.
/// Contact ids are 0..5. Errors as [`particle_pass`].
pub fn hydrostatic_load<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    r: T,
) -> Result<(ParticleOutput<T>, T), Error> {
    let distances = [r; 6];
    let faces = [T::c(4.0) * r * r; 6];
    let ids = [0, 1, 2, 3, 4, 5];
    let mut forces = [T::ZERO; 6];
    let out = particle_pass(
        params,
        state,
        Contacts {
            distances: &distances,
            ids: &ids,
            face_areas: Some(&faces),
        },
        T::c(8.0) * r * r * r,
        &mut forces,
        None,
    )?;
    Ok((out, forces[0]))
}
