//! Per-particle state and the two passes of the extended truncated-sphere
//! model (Persson2015, Eqs. 1, 6-13).
//!
//! Pass 1, [`particle_pass`], runs once per particle per step: from the
//! particle's contact distances `r_i`, the host's contact ids, the optional
//! Voronoi face areas and the cell volume, it finds the truncated-sphere
//! radius `R`, the mean contact pressure `P` and, per contact, the force
//! estimate `F_i = P S_i` (Eq. 1). Pass 2, [`pair_force`], runs once per
//! particle pair and combines the two particles' estimates of their common
//! contact into one equal and opposite force. A wall contact appears only
//! in its particle's pass 1, with the distance to the wall plane; its
//! estimate is the force and needs no pair step.

use super::params::{Params, SingleContactRadius, VoronoiExtension};
use super::pressure::{mean_pressure, PressureBranch};
use super::radius::{
    cubic_parameter, radius_closed_form, radius_single, radius_two, Extrapolation,
};
use crate::error::Error;
use crate::real::Real;
use crate::vector::Vec3;

/// Most contacts one particle may have in one call of [`particle_pass`]
/// (and so in the `X_c` record). 32 is well above the 12-16 neighbours of
/// a dense packing of equal spheres and the 15-20 faces of their Voronoi
/// cells. More gives [`Error::Capacity`]. The active-contact set is a
/// 32-bit mask, so the capacity cannot grow without changing that type.
pub const CAPACITY: usize = 32;

/// Smallest accepted contact distance relative to `R_p0`: `r_i >=
/// 0.01 R_p0`. Below it (99 % engineering strain) the model has no
/// meaning, and two planes near the centre would drive Eq. 10 towards
/// infinity; the pass returns [`Error::OutOfDomain`].
pub const MIN_DISTANCE_RATIO: f64 = 0.01;

/// How the radius `R` is currently obtained.
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RadiusRegime {
    /// Before `X_c`: Eq. 7 (`R_p0`, Eq. 10 or Eq. 11 by contact count)
    /// over the contacts whose plane cuts the sphere.
    #[default]
    TruncatedSphere = 0,
    /// From the step at which `X >= X_c` on: Eq. 13 over the recorded
    /// contacts. Kept until [`ParticleState::reset`].
    Extrapolated = 1,
}

/// The per-particle state the host stores, one per particle, and passes to
/// every [`particle_pass`] of that particle.
///
/// Plain `#[repr(C)]` data with a fixed size (the C structs
/// `dc_ts_state` / `dc_ts_state_f32` have this layout). It holds the
/// regime, the last radius (the start of the next step's contact search)
/// and a record of contacts: before `X_c`, the previous pass's contacts
/// (host ids and distances), from which the pass that crosses `X_c`
/// interpolates the crossing; from `X_c` on, the contacts present then,
/// their last distances, and the extrapolation base of Eq. 13. Lengths
/// are in units of `R_p0` of the [`Params`] it is used with; use one
/// state with one parameter set. A new or reset
/// ([`ParticleState::reset`]) state is the undeformed particle.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleState<T> {
    recorded_ids: [u64; CAPACITY],
    recorded_distances: [T; CAPACITY],
    extrapolation: Extrapolation<T>,
    radius: T,
    regime: u32,
    recorded: u32,
}

impl<T: Real> Default for ParticleState<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Real> ParticleState<T> {
    /// The state of an undeformed particle: regime
    /// [`RadiusRegime::TruncatedSphere`], no record, `R = R_p0`.
    #[must_use]
    pub fn new() -> Self {
        Self {
            recorded_ids: [0; CAPACITY],
            recorded_distances: [T::ZERO; CAPACITY],
            extrapolation: Extrapolation {
                a_c: T::ZERO,
                b_c: T::ZERO,
                radius_c: T::ZERO,
                dr_da: T::ZERO,
                dr_db: T::ZERO,
            },
            radius: T::ONE,
            regime: RadiusRegime::TruncatedSphere as u32,
            recorded: 0,
        }
    }

    /// Returns the state to [`ParticleState::new`] (a new particle, or one
    /// the host declares undeformed again, e.g. after full unloading).
    pub fn reset(&mut self) {
        *self = Self::new();
    }

    /// The current regime.
    #[must_use]
    pub fn regime(&self) -> RadiusRegime {
        if self.regime == RadiusRegime::Extrapolated as u32 {
            RadiusRegime::Extrapolated
        } else {
            RadiusRegime::TruncatedSphere
        }
    }

    /// Number of valid record entries: the recorded contacts past `X_c`,
    /// none before (the previous pass's contacts kept then are internal).
    fn record_len(&self) -> usize {
        match self.regime() {
            RadiusRegime::Extrapolated => (self.recorded as usize).min(CAPACITY),
            RadiusRegime::TruncatedSphere => 0,
        }
    }

    /// The host ids of the contacts recorded at `X_c` (empty before).
    #[must_use]
    pub fn recorded_ids(&self) -> &[u64] {
        &self.recorded_ids[..self.record_len()]
    }

    /// The last distances of the recorded contacts, relative to `R_p0`
    /// (same order as [`ParticleState::recorded_ids`]).
    #[must_use]
    pub fn recorded_distance_ratios(&self) -> &[T] {
        &self.recorded_distances[..self.record_len()]
    }

    /// The Eq. 13 base point (units of `R_p0`), once extrapolating.
    #[must_use]
    pub fn extrapolation(&self) -> Option<Extrapolation<T>> {
        match self.regime() {
            RadiusRegime::Extrapolated => Some(self.extrapolation),
            RadiusRegime::TruncatedSphere => None,
        }
    }

    /// The radius of the last pass relative to `R_p0` (1 for a new state).
    #[must_use]
    pub fn radius_ratio(&self) -> T {
        self.radius
    }

    /// Whether this value can be a state made by this module: known regime,
    /// record count within the capacity (at least 3 past `X_c`), finite
    /// numbers. The C entry points check it because C can pass any bytes;
    /// Rust code cannot build an inconsistent state.
    #[must_use]
    pub fn is_consistent(&self) -> bool {
        let e = &self.extrapolation;
        let regime_ok = match self.regime {
            // Before X_c: the previous pass's contacts, any count.
            0 => self.recorded as usize <= CAPACITY,
            1 => self.recorded >= 3 && self.recorded as usize <= CAPACITY,
            _ => false,
        };
        regime_ok
            && self.radius.is_finite()
            && self.radius >= T::ZERO
            && [e.a_c, e.b_c, e.radius_c, e.dr_da, e.dr_db]
                .iter()
                .all(|v| v.is_finite())
            && self.recorded_distances.iter().all(|v| v.is_finite())
    }
}

/// The contacts of one particle, as the host gives them to [`particle_pass`].
#[derive(Clone, Copy, Debug)]
pub struct Contacts<'a, T> {
    /// `r_i` (m): distance from the particle's centre to the contact plane
    /// (for a wall, to the wall plane); see [`contact_distances`]. Each
    /// finite and at least `0.01 R_p0`. A contact whose plane does not cut
    /// the truncated sphere (`r_i >= R`) is allowed: it gets zero force.
    pub distances: &'a [T],
    /// The host's id of each contact (any `u64`, unique within this
    /// particle's list and stable from step to step, e.g. the neighbour's
    /// particle index, or a wall index with the top bit set). Used only to
    /// recognise recorded contacts past `X_c`.
    pub ids: &'a [u64],
    /// The area (m^2) of the Voronoi face of each contact, each finite and
    /// `>= 0`; `None` for no face cap. Ignored when the Voronoi extension
    /// is off.
    pub face_areas: Option<&'a [T]>,
}

/// What [`particle_pass`] found for the particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleOutput<T> {
    /// Truncated-sphere radius `R` (m).
    pub radius: T,
    /// Mean contact pressure `P` (Pa), Eq. 2 (or `H` without the Voronoi
    /// extension).
    pub pressure: T,
    /// `X` of Eq. 11 for the contacts counted in `A` and `B` (0 when fewer
    /// than 3 are counted).
    pub x: T,
    /// The regime after this pass.
    pub regime: RadiusRegime,
    /// The branch of Eq. 2 the cell volume is in.
    pub branch: PressureBranch,
    /// Contacts counted in `A` and `B` (the `n_c` of Eq. 7; past `X_c`, the
    /// number of recorded contacts).
    pub counted: u32,
    /// Contacts with a positive area (`r_i < R`).
    pub loaded: u32,
    /// Contacts whose area is the Voronoi face area (Eq. 6 capped).
    pub face_capped: u32,
}

/// Pass 1 for one particle: radius, pressure and the force estimate of
/// each contact (Persson2015, Eqs. 1-13).
///
/// Inputs: the prepared `params`, the particle's `state` (updated), its
/// `contacts`, its Voronoi `cell_volume` V (m^3, finite and `> 0`; ignored
/// when the Voronoi extension is off). Outputs: `forces[i]` (N, `>= 0`),
/// the estimate `F_i = P S_i` for contact i, and, if given, `areas[i]`
/// (m^2), the contact area `S_i`. All slices must have the length of
/// `contacts.distances`.
///
/// What it does:
/// 1. Before `X_c`: a contact counts in `A`, `B` (Eqs. 8, 9) while its
///    plane cuts the sphere, `r_i < R`. Starting from the contacts with
///    `r_i` below the previous step's `R`, contacts are added while the new
///    `R` reaches them; a contact added at `r_i = R` leaves `R` unchanged,
///    so onset is continuous. `R` is `R_p0` (or Eq. 7, by option) for one
///    contact, Eq. 10 for two, Eq. 11 for three or more.
/// 2. The first time `X >= X_c` (Eq. 12) with at least three counted
///    contacts (the set completed as in 1, with the extrapolated radius:
///    the contacts it reaches are counted too), those contacts are
///    recorded (ids and distances) and `R`
///    follows Eq. 13 from then on, with `A` and `B` over the recorded
///    contacts only. The base point of Eq. 13 is the crossing of `X = X_c`
///    itself (the last one within the step), interpolated linearly in the
///    distances between the previous pass and this one
///    (`docs/TRUNCATED_SPHERE.md`, "`X_c`"), so the
///    extrapolated branch does not depend on how far the step overshoots
///    `X_c`. A recorded contact the host no longer lists keeps its
///    last distance; a recorded contact's distance enters `A` and `B`
///    capped at `R_c` (see `docs/TRUNCATED_SPHERE.md`, "Unloading").
///    Contacts that were not recorded get a force (`r_i < R`) but do not
///    enter `A` and `B`. `R` is clamped at 0.
/// 3. `S_i = pi (R^2 - r_i^2)` for `r_i < R`, else 0 (Eq. 6), capped by the
///    face area when face areas are given and the Voronoi extension is on.
/// 4. `P` from Eq. 2 with `V / V_s`, or `H` without the Voronoi extension.
///
/// Errors (nothing is written, `state` unchanged): [`Error::Capacity`] for
/// more than [`CAPACITY`] contacts; [`Error::Inconsistent`] when slice
/// lengths differ; [`Error::NonFinite`] for a NaN or infinite distance,
/// face area or (Voronoi on) cell volume; [`Error::OutOfDomain`] for a
/// distance below [`MIN_DISTANCE_RATIO`] `R_p0`, a negative face area or a
/// cell volume `<= 0`.
pub fn particle_pass<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    contacts: Contacts<'_, T>,
    cell_volume: T,
    forces: &mut [T],
    areas: Option<&mut [T]>,
) -> Result<ParticleOutput<T>, Error> {
    let n = contacts.distances.len();
    if n > CAPACITY {
        return Err(Error::Capacity);
    }
    let faces = match (params.voronoi(), contacts.face_areas) {
        (VoronoiExtension::On, Some(f)) => Some(f),
        _ => None,
    };
    if contacts.ids.len() != n
        || forces.len() != n
        || contacts.face_areas.is_some_and(|f| f.len() != n)
        || areas.as_ref().is_some_and(|a| a.len() != n)
    {
        return Err(Error::Inconsistent);
    }
    let min_rho = T::c(MIN_DISTANCE_RATIO);
    let mut rho = [T::ZERO; CAPACITY];
    // Compression e_i = 1 - rho_i, formed as (R_p0 - r_i) / R_p0 (exact
    // subtraction near R_p0), so that R - r_i = u + e_i (u = R/R_p0 - 1)
    // keeps full relative precision at small strain.
    let mut compression = [T::ZERO; CAPACITY];
    for ((slot, e), &r) in rho
        .iter_mut()
        .zip(compression.iter_mut())
        .zip(contacts.distances)
    {
        if !r.is_finite() {
            return Err(Error::NonFinite);
        }
        *slot = r * params.inv_radius;
        if *slot < min_rho {
            return Err(Error::OutOfDomain);
        }
        *e = (params.radius - r) * params.inv_radius;
    }
    if let Some(f) = faces {
        for &s in f {
            if !s.is_finite() {
                return Err(Error::NonFinite);
            }
            if s < T::ZERO {
                return Err(Error::OutOfDomain);
            }
        }
    }
    let volume_ratio = match params.voronoi() {
        VoronoiExtension::On => {
            if !cell_volume.is_finite() {
                return Err(Error::NonFinite);
            }
            if cell_volume <= T::ZERO {
                return Err(Error::OutOfDomain);
            }
            cell_volume * params.inv_solid_volume
        }
        VoronoiExtension::Off => T::ONE,
    };
    let d = Distances {
        rho: &rho[..n],
        compression: &compression[..n],
    };
    // Validation done: nothing below fails, so `state` may be updated in place.

    let (gap, x, counted) = match state.regime() {
        RadiusRegime::TruncatedSphere => truncated_sphere_radius(params, state, d, contacts.ids),
        RadiusRegime::Extrapolated => extrapolated_radius(params, state, d, contacts.ids),
    };
    let radius = T::ONE + gap;
    state.radius = radius;

    let (pressure, branch) = match params.voronoi() {
        VoronoiExtension::On => mean_pressure(params, volume_ratio),
        VoronoiExtension::Off => (params.hardness, PressureBranch::Hardness),
    };

    let inv_r0_sq = params.inv_radius * params.inv_radius;
    let mut loaded = 0;
    let mut face_capped = 0;
    // Iterators, not indices: the lengths are equal (checked above), and
    // the per-particle path then has no bounds check that could panic.
    let mut faces = faces.map(|f| f.iter());
    let mut areas = areas.map(|a| a.iter_mut());
    for ((force, &e), &rho_i) in forces.iter_mut().zip(d.compression).zip(d.rho) {
        // R - r_i and R + r_i in units of R_p0.
        let depth = gap + e;
        let mut s = if depth > T::ZERO {
            loaded += 1;
            T::PI * depth * (radius + rho_i)
        } else {
            T::ZERO
        };
        if let Some(&f) = faces.as_mut().and_then(|f| f.next()) {
            let cap = f * inv_r0_sq;
            if s > cap {
                s = cap;
                face_capped += 1;
            }
        }
        let area = s * params.radius_sq;
        *force = pressure * area;
        if let Some(a) = areas.as_mut().and_then(|a| a.next()) {
            *a = area;
        }
    }

    Ok(ParticleOutput {
        radius: radius * params.radius,
        pressure,
        x,
        regime: state.regime(),
        branch,
        counted,
        loaded,
        face_capped,
    })
}

/// The contact distances of one pass in units of `R_p0`: `rho_i` and the
/// compression `e_i = 1 - rho_i` (computed from `R_p0 - r_i`).
#[derive(Clone, Copy)]
struct Distances<'a, T> {
    rho: &'a [T],
    compression: &'a [T],
}

/// Eqs. 8 and 9 over the contacts of a mask (units of `R_p0`), and the
/// value of Eq. 7 at `R = R_p0`, `F0 = 2 (n_c - 2) - A + B`, computed from
/// the compressions as `-2 lambda E1 + (1 + lambda)(3 E2 - E3)` with
/// `Ek = sum e_i^k` (exact algebra, no cancellation at small strain).
struct Sums<T> {
    count: u32,
    a: T,
    b: T,
    f0: T,
}

#[inline]
fn masked_sums<T: Real>(params: &Params<T>, d: Distances<'_, T>, mask: u32) -> Sums<T> {
    let mut count = 0;
    let (mut s1, mut s3) = (T::ZERO, T::ZERO);
    let (mut e1, mut e2, mut e3) = (T::ZERO, T::ZERO, T::ZERO);
    for (i, (&r, &e)) in d.rho.iter().zip(d.compression).enumerate() {
        if mask & (1 << i) != 0 {
            count += 1;
            s1 += r;
            s3 += r * r * r;
            e1 += e;
            e2 += e * e;
            e3 += e * e * e;
        }
    }
    Sums {
        count,
        a: params.a_factor * s1,
        b: T::c(4.0) + params.b_factor * s3,
        f0: params.b_factor * (T::c(3.0) * e2 - e3) - T::TWO * params.lambda * e1,
    }
}

/// One Newton step on Eq. 7 written in `u = R - 1` (units of `R_p0`):
/// `F(1 + u) = F0 + (6m - 2A) u + (6m - A) u^2 + 2m u^3`, `m = n_c - 2`.
/// With the accurate `F0` of [`Sums`] this gives `u` (and so `R - r_i =
/// u + e_i`) to full relative precision even where `u` and `e_i` are tiny,
/// which the closed form alone cannot in `f32` (`R ~ 1`). Returns the
/// closed-form `u` unchanged if `dF/dR` is not negative (off the branch).
#[inline]
fn polish<T: Real>(sums: &Sums<T>, radius: T) -> T {
    let two_m = T::TWO * (T::from_usize(sums.count as usize) - T::TWO);
    let f1 = T::c(3.0) * two_m - T::TWO * sums.a;
    let f2 = T::c(3.0) * two_m - sums.a;
    let u = radius - T::ONE;
    let f = sums.f0 + u * (f1 + u * (f2 + u * two_m));
    let df = f1 + u * (T::TWO * f2 + T::c(3.0) * two_m * u);
    if df < T::ZERO {
        u - f / df
    } else {
        u
    }
}

/// Bit i set where the plane of contact i cuts the sphere `R = 1 + gap`
/// (`R - rho_i = gap + e_i > 0`).
#[inline]
fn inside<T: Real>(d: Distances<'_, T>, gap: T) -> u32 {
    let mut mask = 0;
    for (i, &e) in d.compression.iter().enumerate() {
        if gap + e > T::ZERO {
            mask |= 1 << i;
        }
    }
    mask
}

/// Step 1 (and the switch of step 2) of [`particle_pass`]; returns
/// `(R / R_p0 - 1, X, counted)`.
fn truncated_sphere_radius<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    d: Distances<'_, T>,
    ids: &[u64],
) -> (T, T, u32) {
    let mut mask = inside(d, state.radius - T::ONE);
    let mut gap = T::ZERO;
    let mut x = T::ZERO;
    let mut counted = 0;
    // The switch to Eq. 13 for the contacts of `mask`: (n_c - 2, A_c).
    let mut switch = None;
    // Each round adds at least one contact, so at most n + 1 rounds. The
    // regime is decided on the complete set: past X_c too, the contacts
    // the extrapolated radius reaches join the set (and the record)
    // before it is recorded.
    for _ in 0..=d.rho.len() {
        let sums = masked_sums(params, d, mask);
        let (a, b) = (sums.a, sums.b);
        counted = sums.count;
        x = T::ZERO;
        switch = None;
        let radius = match sums.count {
            0 => None,
            1 => match params.single_contact() {
                SingleContactRadius::Initial => None,
                SingleContactRadius::Cubic => Some(radius_single(a, b)),
            },
            2 => Some(radius_two(a, b)),
            _ => {
                let excess = T::from_usize(sums.count as usize - 2);
                x = cubic_parameter(excess, a, b);
                if x >= params.x_c {
                    let a_c = crossing(params, state, d.rho, ids, mask, excess);
                    switch = Some((excess, a_c));
                    None
                } else {
                    Some(radius_closed_form(excess, a, b))
                }
            }
        };
        gap = match switch {
            Some((excess, a_c)) => {
                let base = Extrapolation::at_limit(excess, a_c, params.x_c, params.t_c);
                let masked = d
                    .rho
                    .iter()
                    .enumerate()
                    .filter(|&(i, _)| mask & (1 << i) != 0)
                    .map(|(_, &r)| r);
                eq13_radius(params, &base, masked).0 - T::ONE
            }
            // R = R_p0 exactly (gap 0) without contacts or by Persson2015's rule.
            None => radius.map_or(T::ZERO, |r| polish(&sums, r)),
        };
        let added = inside(d, gap) & !mask;
        if added == 0 {
            break;
        }
        mask |= added;
    }
    if let Some((excess, a_c)) = switch {
        record(params, state, d.rho, ids, mask, excess, a_c);
        return extrapolated_radius(params, state, d, ids);
    }
    // Keep this pass's contacts for the interpolation of the crossing.
    // (Zipped copies: at most CAPACITY entries, no index to check.)
    let mut n = 0u32;
    let slots = state
        .recorded_ids
        .iter_mut()
        .zip(state.recorded_distances.iter_mut());
    for ((slot_id, slot_distance), (&id, &r)) in slots.zip(ids.iter().zip(d.rho)) {
        *slot_id = id;
        *slot_distance = r;
        n += 1;
    }
    state.recorded = n;
    (gap, x, counted)
}

/// `A` (units of `R_p0`) where the pass crosses `X = X_c`, for the
/// contacts of `mask` (at least 3; `excess = n_c - 2`).
///
/// The distances are taken to move linearly over the step, from the
/// previous pass's (kept in the state before `X_c`, found by id) to this
/// pass's: `rho_i(s) = p_i + s (rho_i - p_i)`, `s` in [0, 1]. A contact
/// the previous pass did not list is taken at the previous radius (its
/// plane did not cut the sphere yet), or at its current distance if that
/// is larger; so for a new or reset state (previous radius `R_p0`, no
/// contacts) the path starts at the undeformed sphere.
///
/// The crossing is the **last** one of the step: `s = sup {s : X(s) <
/// X_c}` (0 if `X(s) >= X_c` on the whole path). Along a path whose `X`
/// rises through `X_c` once (monotonic loading) that is the only
/// crossing. When some contacts load and others unload within the step,
/// `X(s)` need not be monotonic: it can start at or above `X_c` (new
/// contacts starting at the previous radius raise `X` at `s = 0` without
/// moving `R`), fall below it and rise again. Taking the first point
/// with `X >= X_c` then made the anchor jump when `X(0)` passed `X_c` (a
/// change of `X(0)` by 1e-7 moved `A_c` by 7 % and the forces by up to
/// 23 %); the last crossing does not depend on the sign of `X(0) - X_c`,
/// and it is the valid point nearest the end of the step, where Eq. 13
/// (a first-order expansion about it) is evaluated. It is found exactly
/// on the monotone pieces of `g(s) = 54 m^2 B(s) - X_c A(s)^3` (same sign
/// as `X - X_c`; `A` is linear and `B` cubic in `s`, so `g'` is a
/// quadratic, with at most two roots in (0, 1)): the last piece end with
/// `X < X_c` starts a bisection on `X(s) - X_c` to the last bit. Exact when
/// the distances do move linearly (a constant strain rate over the step),
/// with an error of second order in the step otherwise; the anchoring at
/// the first step past `X_c` it replaces was off by the overshoot of that
/// step (first order).
fn crossing<T: Real>(
    params: &Params<T>,
    state: &ParticleState<T>,
    rho: &[T],
    ids: &[u64],
    mask: u32,
    excess: T,
) -> T {
    let previous = (state.recorded as usize).min(CAPACITY);
    let mut start = [T::ZERO; CAPACITY];
    let mut end = [T::ZERO; CAPACITY];
    let mut count = 0;
    for (i, (&r, &id)) in rho.iter().zip(ids).enumerate() {
        if mask & (1 << i) == 0 {
            continue;
        }
        let found = if i < previous && state.recorded_ids.get(i) == Some(&id) {
            Some(i)
        } else {
            state.recorded_ids[..previous].iter().position(|&k| k == id)
        };
        let (Some(p), Some(e)) = (start.get_mut(count), end.get_mut(count)) else {
            break; // more than CAPACITY contacts: refused before the pass
        };
        *p = match found.and_then(|k| state.recorded_distances.get(k)) {
            Some(&distance) => distance,
            None => r.max(state.radius),
        };
        *e = r;
        count += 1;
    }
    let (start, end) = (
        start.get(..count).unwrap_or(&[]),
        end.get(..count).unwrap_or(&[]),
    );
    let a_at = |s: T| {
        let mut s1 = T::ZERO;
        for (&p, &r) in start.iter().zip(end) {
            s1 += p + s * (r - p);
        }
        params.a_factor * s1
    };
    // Below X_c: 54 m^2 B < X_c A^3.
    let below = |s: T| {
        let (mut s1, mut s3) = (T::ZERO, T::ZERO);
        for (&p, &r) in start.iter().zip(end) {
            let x = p + s * (r - p);
            s1 += x;
            s3 += x * x * x;
        }
        let a = params.a_factor * s1;
        let b = T::c(4.0) + params.b_factor * s3;
        cubic_parameter(excess, a, b) < params.x_c
    };
    // The last end of a monotone piece of g with X < X_c: g >= 0 on the
    // rest of the path, so every crossing beyond it lies in its piece.
    let last_below = monotone_pieces(params, excess, start, end)
        .into_iter()
        .flatten()
        .rev()
        .find(|&s| below(s));
    let Some(last_below) = last_below else {
        return a_at(T::ZERO);
    };
    // Bisection on [0, 1] for the predicate "s <= last_below or X(s) <
    // X_c": its transitions all lie beyond `last_below`, in the last piece
    // below X_c. Where X rises through X_c once, the predicate is `below`
    // itself and the search is the same as a bisection of `below` on
    // [0, 1].
    let (mut lo, mut hi) = (T::ZERO, T::ONE);
    for _ in 0..128 {
        let mid = T::HALF * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if mid <= last_below || below(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    a_at(hi)
}

/// The ends of the monotone pieces of `g(s) = 54 m^2 B(s) - X_c A(s)^3`
/// on [0, 1] for the linear path from `start` to `end` (units of `R_p0`,
/// `excess = m = n_c - 2`), in increasing order: 0, the roots of `g'` in
/// (0, 1) (at most two), 1; `None` marks an unused slot.
///
/// With `d_i = end_i - start_i`, `A(s) = a_0 + a_1 s`, `a_1 = (3 + lambda)
/// sum d_i`, and `B'(s) = 3 (1 + lambda) sum d_i (start_i + s d_i)^2`:
/// `g'(s) / 3 = c_0 + c_1 s + c_2 s^2` with
/// `c_0 = k S_0 - X_c a_1 a_0^2`, `c_1 = 2 (k S_1 - X_c a_1^2 a_0)`,
/// `c_2 = k S_2 - X_c a_1^3`, `k = 54 m^2 (1 + lambda)`,
/// `S_j = sum d_i^(j+1) start_i^(2-j)`. The roots come from the
/// cancellation-free form of the quadratic formula; a rounding error in
/// them can only hide a dip of `X` below `X_c` that is itself within
/// rounding of `X_c`.
fn monotone_pieces<T: Real>(
    params: &Params<T>,
    excess: T,
    start: &[T],
    end: &[T],
) -> [Option<T>; 4] {
    let (mut sum_p, mut sum_d) = (T::ZERO, T::ZERO);
    let (mut s0, mut s1, mut s2) = (T::ZERO, T::ZERO, T::ZERO);
    for (&p, &r) in start.iter().zip(end) {
        let d = r - p;
        sum_p += p;
        sum_d += d;
        s0 += d * p * p;
        s1 += d * d * p;
        s2 += d * d * d;
    }
    let a0 = params.a_factor * sum_p;
    let a1 = params.a_factor * sum_d;
    let k = T::c(54.0) * excess * excess * (T::ONE + params.lambda);
    let x_c = params.x_c;
    let c0 = k * s0 - x_c * a1 * a0 * a0;
    let c1 = T::TWO * (k * s1 - x_c * a1 * a1 * a0);
    let c2 = k * s2 - x_c * a1 * a1 * a1;
    let mut roots = [None, None];
    if c2 != T::ZERO {
        let disc = c1 * c1 - T::c(4.0) * c2 * c0;
        if disc >= T::ZERO {
            let root = disc.sqrt();
            let q = -T::HALF * if c1 < T::ZERO { c1 - root } else { c1 + root };
            roots = [Some(q / c2), if q != T::ZERO { Some(c0 / q) } else { None }];
        }
    } else if c1 != T::ZERO {
        roots[0] = Some(-c0 / c1);
    }
    let inside = |r: Option<T>| r.filter(|&s| s.is_finite() && s > T::ZERO && s < T::ONE);
    let (mut r1, mut r2) = (inside(roots[0]), inside(roots[1]));
    if let (Some(a), Some(b)) = (r1, r2) {
        if b < a {
            (r1, r2) = (Some(b), Some(a));
        }
    } else if r1.is_none() {
        (r1, r2) = (r2, None);
    }
    [Some(T::ZERO), r1, r2, Some(T::ONE)]
}

/// Writes the `X_c` record: the contacts in `mask` and the Eq. 13 base at
/// `A = a` on `X = X_c` (the crossing, from [`crossing`]).
fn record<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    rho: &[T],
    ids: &[u64],
    mask: u32,
    excess: T,
    a: T,
) {
    let mut k = 0;
    for (i, (&r, &id)) in rho.iter().zip(ids).enumerate() {
        if mask & (1 << i) != 0 && k < CAPACITY {
            state.recorded_ids[k] = id;
            state.recorded_distances[k] = r;
            k += 1;
        }
    }
    state.recorded = k as u32;
    state.extrapolation = Extrapolation::at_limit(excess, a, params.x_c, params.t_c);
    state.regime = RadiusRegime::Extrapolated as u32;
}

/// Step 2 of [`particle_pass`]: updates the recorded distances from the
/// contacts the host still lists and evaluates Eq. 13; returns
/// `(R / R_p0 - 1, X, counted)`.
fn extrapolated_radius<T: Real>(
    params: &Params<T>,
    state: &mut ParticleState<T>,
    d: Distances<'_, T>,
    ids: &[u64],
) -> (T, T, u32) {
    let recorded = (state.recorded as usize).min(CAPACITY);
    for (i, (&r, &id)) in d.rho.iter().zip(ids).enumerate() {
        // Hosts usually keep their order: try the same position first.
        let found = if i < recorded && state.recorded_ids[i] == id {
            Some(i)
        } else {
            state.recorded_ids[..recorded].iter().position(|&k| k == id)
        };
        if let Some(k) = found {
            state.recorded_distances[k] = r;
        }
    }
    let e = state.extrapolation;
    let distances = state.recorded_distances[..recorded].iter().copied();
    let (radius, a, b) = eq13_radius(params, &e, distances);
    let excess = T::from_usize(recorded.max(3) - 2);
    (
        radius - T::ONE,
        cubic_parameter(excess, a, b),
        recorded as u32,
    )
}

/// Eq. 13 from the base `e` over the given contact distances (units of
/// `R_p0`), each entering `A` and `B` capped at `R_c`; `R` clamped at 0.
/// Returns `(R, A, B)`.
#[inline]
fn eq13_radius<T: Real>(
    params: &Params<T>,
    e: &Extrapolation<T>,
    distances: impl Iterator<Item = T>,
) -> (T, T, T) {
    let mut s1 = T::ZERO;
    let mut s3 = T::ZERO;
    for r in distances {
        let r = r.min(e.radius_c);
        s1 += r;
        s3 += r * r * r;
    }
    let a = params.a_factor * s1;
    let b = T::c(4.0) + params.b_factor * s3;
    (e.radius(a, b).max(T::ZERO), a, b)
}

/// How the two estimates of one contact become one pair force (a **design
/// choice**, docs/REFERENCES.md T).
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum CombineRule {
    /// `(F_p + F_q) / 2` (default): symmetric, continuous, and exact when
    /// both estimates agree (equal particles in a symmetric packing).
    #[default]
    Mean = 0,
    /// `min(F_p, F_q)`: the contact carries what the weaker side allows
    /// (zero while one side's sphere does not reach the plane).
    Min = 1,
    /// `max(F_p, F_q)`: the stiffer side decides.
    Max = 2,
}

/// Pass 2 for one contact between particles p and q: one force magnitude
/// (N) from the two estimates of [`particle_pass`] (each `>= 0`, N).
/// Non-negative for non-negative inputs; continuous in both for every rule;
/// finite for finite inputs (the mean of two estimates near `T::MAX` is
/// formed from their halves).
#[inline]
#[must_use]
pub fn pair_force<T: Real>(estimate_p: T, estimate_q: T, rule: CombineRule) -> T {
    match rule {
        CombineRule::Mean => {
            let sum = estimate_p + estimate_q;
            if sum.is_finite() {
                T::HALF * sum
            } else {
                // Two finite estimates whose sum overflows: halve first.
                T::HALF * estimate_p + T::HALF * estimate_q
            }
        }
        CombineRule::Min => estimate_p.min(estimate_q),
        CombineRule::Max => estimate_p.max(estimate_q),
    }
}

/// [`pair_force`] as the two equal and opposite vectors (N): with `normal`
/// the unit vector from p's centre to q's, p gets `-F normal` and q gets
/// `+F normal` (the contact pushes them apart). Returns `(on_p, on_q)`.
#[inline]
#[must_use]
pub fn pair_force_vectors<T: Real>(
    estimate_p: T,
    estimate_q: T,
    normal: Vec3<T>,
    rule: CombineRule,
) -> (Vec3<T>, Vec3<T>) {
    let f = pair_force(estimate_p, estimate_q, rule);
    let on_q = normal * f;
    (-on_q, on_q)
}

/// Where the contact plane between two particles lies (a **design
/// choice**, docs/REFERENCES.md T), for [`contact_distances`].
#[repr(u32)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ContactPlane {
    /// Radical (power) plane (default): `r_p = (d^2 + R_p0^2 - R_q0^2) /
    /// (2 d)`. The plane of the radical Voronoi tessellation, so the
    /// contact plane is the face the cells share; both particles see the
    /// same plane.
    #[default]
    Radical = 0,
    /// Mid-plane `r_p = r_q = d / 2`: the ordinary Voronoi bisector,
    /// ignores the radii (equal to `Radical` for equal radii).
    Bisector = 1,
    /// Plane dividing `d` in the ratio of the radii, `r_p = d R_p0 /
    /// (R_p0 + R_q0)`: both spheres are cut by the same fraction.
    RadiusRatio = 2,
}

/// Distances `(r_p, r_q)` (m) from the centres of particles p and q to
/// their contact plane, with `r_p + r_q = d`. `d` is the centre distance
/// (m), `radius_p`, `radius_q` the initial radii `R_p0`, `R_q0` (m).
///
/// `Radical`: `r_p = d/2 + (R_p0 - R_q0)(R_p0 + R_q0) / (2 d)` (the same as
/// `(d^2 + R_p0^2 - R_q0^2) / (2 d)`, without forming `d^2`). `r_p` can be
/// negative when a small sphere overlaps a big one deeply (`d^2 <
/// R_q0^2 - R_p0^2`); [`particle_pass`] refuses it. `d <= 0` (coincident
/// centres) or NaN returns `(0, 0)`, which the pass refuses too.
#[inline]
#[must_use]
pub fn contact_distances<T: Real>(d: T, radius_p: T, radius_q: T, plane: ContactPlane) -> (T, T) {
    if d.partial_cmp(&T::ZERO) != Some(core::cmp::Ordering::Greater) {
        return (T::ZERO, T::ZERO);
    }
    let r_p = match plane {
        ContactPlane::Radical => {
            T::HALF * d + (radius_p - radius_q) * (radius_p + radius_q) / (T::TWO * d)
        }
        ContactPlane::Bisector => T::HALF * d,
        ContactPlane::RadiusRatio => d * radius_p / (radius_p + radius_q),
    };
    (r_p, d - r_p)
}
