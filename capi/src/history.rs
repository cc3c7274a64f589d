//! C ABI: the contact history a host keeps per pair (`dc_history`), and
//! `dc_history_swap`, which turns the history of the pair `(i, j)` into
//! the history of `(j, i)`.
//!
//! The contract (docs/C_API.md, "The contact history"): the host stores one
//! `dc_history` per interacting pair, zeroed when the pair is first seen;
//! the kernel updates it on every evaluation and resets it to zero itself
//! when the surfaces are apart beyond the model's range; the host carries
//! it across neighbour-list rebuilds by the pair's identity and, when it
//! evaluates the pair in the other order, swaps it first.
//!
//! Every law stores its part of the history as seen from `i`, with the
//! contact normal `n` pointing from `i` to `j`:
//! - `tangential`: a displacement of `i` relative to `j` or the force on
//!   `i` (m or N), a vector in the tangent plane: under the swap `(j, i)`
//!   sees the opposite, so it changes sign;
//! - `rolling`: for `DC_ROLLING_EPSD` the spring torque on `i` (N m): `j`
//!   receives the opposite, so it changes sign; for `DC_ROLLING_SDS` the
//!   rolling displacement `R* (w_i - w_j) x n` integrated (m), in which the
//!   relative rotation and the normal both change sign: kept (so the swap
//!   needs the model);
//! - `normal`: overlaps (m), the same seen from either body: kept;
//! - `twisting`: a scalar along the normal (a twist angle
//!   `int (w_i - w_j).n dt`, or a torque `M` with `M n` on `i`): both the
//!   relative rotation and the normal change sign, so it is the same for
//!   both orders: kept;
//! - `contact_radius`: a length, kept.
//!
//! Members the swap does not name are copied unchanged.

use super::model::check_history;
use super::{CPrecision, Status};
use crate::Error;
use demcontact::contact::ContactHistory;
use demcontact::real::Real;

/// The exports of this family (generated from the bodies below).
pub use super::exports::history::*;

/// The history of the pair `(j, i)` from the history `h` of `(i, j)` under
/// the rolling law `rolling_law` (a `DC_ROLLING_*` code): the tangential
/// member negated, the rolling member negated unless the law stores a
/// quantity that reads the same from both bodies (`DC_ROLLING_SDS`), every
/// other member kept (see the module docs for why). Exact (sign changes),
/// and its own inverse.
#[inline]
#[must_use]
pub fn swapped<T: Real>(h: &ContactHistory<T>, rolling_law: u32) -> ContactHistory<T> {
    let rolling = if rolling_law == crate::laws::DC_ROLLING_SDS {
        h.rolling
    } else {
        -h.rolling
    };
    ContactHistory {
        tangential: -h.tangential,
        rolling,
        ..*h
    }
}

/// Turns, in place, the history of the pair `(i, j)` into the history of
/// the same contact evaluated as `(j, i)`, for a host that meets a pair in
/// the other order than the one its history was written in (a rebuilt
/// neighbour list, a parallel decomposition that orders pairs by owner).
/// Evaluating `(j, i)` with the swapped history gives the mirrored forces
/// and torques of evaluating `(i, j)` with the original one (force
/// `-force`, `torque_i` and `torque_j` exchanged), to rounding, and leaves
/// the swap of the history that `(i, j)` would have left.
///
/// What changes depends on the laws of `model` (the model the pair is
/// evaluated with): `tangential` changes sign (a displacement of `i`
/// relative to `j`, or a force on `i`); `rolling` changes sign under
/// `DC_ROLLING_EPSD` (a torque on `i`) and is kept under `DC_ROLLING_SDS`
/// (a rolling displacement, the same from both bodies); `normal` (overlaps),
/// `twisting` (a scalar along the normal, which flips with the relative
/// rotation) and `contact_radius` are kept. Exact, and its own inverse:
/// swapping twice gives back the same bytes.
///
/// Errors: `DC_STATUS_ERR_NULL_POINTER`; `DC_STATUS_ERR_NOT_PREPARED` for a
/// model that `dc_model_prepare` did not write; `DC_STATUS_ERR_NON_FINITE`
/// if a member is NaN or infinite (what every evaluation refuses).
/// `*history` is untouched on error.
///
/// # Safety
/// `model` is NULL or points to a valid, aligned `dc_model`; `history` is
/// NULL or valid for reads and writes.
#[doc(alias = "dc_history_swap")]
pub(crate) unsafe fn history_swap<T: CPrecision>(
    model: *const T::Model,
    history: *mut ContactHistory<T>,
) -> Status {
    let run = || -> Result<(), Error> {
        // SAFETY: `model` is NULL or valid (this body's `# Safety`).
        let m = unsafe { super::model::prepared::<T>(model) }?;
        if history.is_null() {
            return Err(Error::NullPointer);
        }
        // SAFETY: `history` is non-NULL (tested above) and then valid and
        // aligned for reads and writes of a `ContactHistory<T>` by the
        // `# Safety` section of `dc_history_swap` (this body's, which its C
        // caller promises); no other reference to it lives here.
        let h = unsafe { &mut *history };
        check_history(h)?;
        *h = swapped(h, m.rolling_law());
        Ok(())
    };
    run().into()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::*;
    use demcontact::contact::ContactForces;
    use demcontact::geometry::Particle;
    use demcontact::vector::Vec3;
    use std::vec::Vec;

    /// Every combination of the registry's normal, tangential and rolling
    /// laws, with parameters that keep the test contact below its Coulomb
    /// and rolling limits for a few steps (so the histories matter).
    fn specs<T: Real>() -> Vec<ModelSpec<T>> {
        let c = T::c;
        let mut out = Vec::new();
        for normal in [DC_NORMAL_LINEAR, DC_NORMAL_HERTZ, DC_NORMAL_THORNTON_NING] {
            for tangential in [DC_TANGENTIAL_LINEAR_COULOMB, DC_TANGENTIAL_MINDLIN] {
                for rolling in [
                    DC_ROLLING_NONE,
                    DC_ROLLING_CONSTANT_TORQUE,
                    DC_ROLLING_EPSD,
                    DC_ROLLING_SDS,
                ] {
                    let mut s = ModelSpec::<T> {
                        normal_law: normal,
                        tangential_law: tangential,
                        rolling_law: rolling,
                        ..Default::default()
                    };
                    s.linear_normal = LinearNormalSpec {
                        stiffness: c(1e5),
                        damping_fraction: c(0.1),
                        ..Default::default()
                    };
                    s.hertz.effective_modulus = c(1e8);
                    s.hertz.damping_form = DC_HERTZ_DAMPING_CRITICAL_FRACTION;
                    s.hertz.damping_parameter = c(0.1);
                    s.thornton_ning.effective_modulus = c(1e8);
                    s.thornton_ning.yield_pressure = c(2e6);
                    s.coulomb_spring = CoulombSpringSpec {
                        stiffness: c(5e4),
                        friction: c(0.5),
                        damping_fraction: c(0.1),
                        ..Default::default()
                    };
                    s.mindlin.effective_shear_modulus = c(4e7);
                    s.mindlin.friction = c(0.5);
                    s.mindlin.damping_fraction = c(0.1);
                    s.constant_torque.rolling_friction = c(0.05);
                    s.constant_torque.dimensionless = 1;
                    s.constant_torque.regularisation_rate = c(50.0);
                    s.epsd = EpsdSpec {
                        rolling_friction: c(0.3),
                        normal_stiffness: c(1e5),
                        damping_fraction: c(0.2),
                        inertia_factor: c(5.6),
                    };
                    s.rolling_sds = RollingSdsSpec {
                        stiffness: c(2e-3),
                        damping: c(1e-6),
                        friction: c(0.3),
                    };
                    out.push(s);
                }
            }
        }
        out
    }

    fn particle<T: Real>(x: [f64; 3], v: [f64; 3], w: [f64; 3], r: f64, m: f64) -> Particle<T> {
        let v3 = |a: [f64; 3]| Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]));
        Particle {
            position: v3(x),
            velocity: v3(v),
            angular_velocity: v3(w),
            radius: T::c(r),
            mass: T::c(m),
        }
    }

    fn evaluate<T: CPrecision>(
        m: &T::Model,
        i: &Particle<T>,
        j: &Particle<T>,
        h: &mut ContactHistory<T>,
    ) -> ContactForces<T> {
        let mut out = ContactForces::default();
        // SAFETY: every pointer is a live, aligned local or reference (the `# Safety` section of
        // `dc_model_evaluate_pair`).
        let s = unsafe { T::dc_model_evaluate_pair(m, i, j, T::c(1e-5), h, &mut out) };
        assert_eq!(s, Status::Ok);
        out
    }

    /// The largest difference between the (i, j) evaluation and the mirror
    /// of the (j, i) one over 8 steps of a sticking, rolling, twisting
    /// contact whose order flips after step 3, relative to the force and
    /// torque scales: with the swap (`swap = true`) and without.
    fn flip_error<T: CPrecision>(spec: &ModelSpec<T>, swap: bool) -> f64 {
        // SAFETY: the model storage is an array of integer words, for which all zeros is a valid
        // (unprepared) value.
        let mut m: T::Model = unsafe { core::mem::zeroed() };
        // SAFETY: `spec` and `m` are live, aligned; `bad_field` may be NULL.
        let s = unsafe { T::dc_model_prepare(spec, &mut m, core::ptr::null_mut()) };
        assert_eq!(s, Status::Ok, "{spec:?}");
        let mut a = particle::<T>(
            [0.0; 3],
            [0.0, 0.005, 0.002],
            [30.0, 10.0, 20.0],
            1e-3,
            4e-6,
        );
        let mut b = particle::<T>(
            [1.0e-3 + 1.5e-3 - 2e-5, 2e-4, -1e-4],
            [-1e-3, -0.005, 0.0],
            [-10.0, 20.0, -40.0],
            1.5e-3,
            1.4e-5,
        );
        let (mut h_ref, mut h) = (ContactHistory::default(), ContactHistory::default());
        let mut worst = 0.0f64;
        for step in 0..8 {
            let r = evaluate::<T>(&m, &a, &b, &mut h_ref);
            let f_scale = r.force.norm().to_f64();
            let t_scale = r.torque_i.norm().to_f64().max(r.torque_j.norm().to_f64());
            assert!(
                r.tangential_force.norm().to_f64() > 1e-3 * f_scale,
                "no friction at step {step}: {:?}",
                r
            );
            if step < 3 {
                let o = evaluate::<T>(&m, &a, &b, &mut h);
                assert_eq!(o, r);
            } else {
                if step == 3 && swap {
                    // SAFETY: `h` is a live, aligned local.
                    assert_eq!(unsafe { T::dc_history_swap(&m, &mut h) }, Status::Ok);
                }
                let o = evaluate::<T>(&m, &b, &a, &mut h);
                let d = |x: Vec3<T>, y: Vec3<T>| (x - y).norm().to_f64();
                worst = worst
                    .max(d(o.force, -r.force) / f_scale)
                    .max(d(o.torque_i, r.torque_j) / t_scale)
                    .max(d(o.torque_j, r.torque_i) / t_scale);
                // The history (j, i) left is the swap of the one (i, j) left.
                let back = swapped(&h, spec.rolling_law);
                let hs = (h_ref.tangential.norm().to_f64()).max(1e-300);
                worst = worst.max(d(back.tangential, h_ref.tangential) / hs);
                let hr = h_ref.rolling.norm().to_f64();
                if hr > 0.0 {
                    worst = worst.max(d(back.rolling, h_ref.rolling) / hr);
                }
                for k in 0..2 {
                    let n = h_ref.normal[k].to_f64().abs().max(1e-300);
                    worst = worst.max((back.normal[k] - h_ref.normal[k]).to_f64().abs() / n);
                }
            }
            // Move the bodies one step (the contact stays closed).
            let dt = T::c(1e-5);
            a.position += a.velocity * dt;
            b.position += b.velocity * dt;
        }
        worst
    }

    fn mirrored<T: CPrecision>(tol: f64) {
        for spec in specs::<T>() {
            let with = flip_error::<T>(&spec, true);
            assert!(with <= tol, "swapped: {with:e} for {spec:?}");
            // Without the swap the mirror fails: the test can fail.
            let without = flip_error::<T>(&spec, false);
            assert!(without > 1e-3, "unswapped: {without:e} for {spec:?}");
        }
    }

    #[test]
    fn swapped_history_mirrors_the_pair_f64() {
        mirrored::<f64>(1e-12);
    }

    #[test]
    fn swapped_history_mirrors_the_pair_f32() {
        mirrored::<f32>(1e-4);
    }

    // The members not set here keep their zeros, whatever members the history has.
    #[allow(clippy::field_reassign_with_default)]
    fn swap_contract<T: CPrecision>() {
        let c = T::c;
        let mut h0 = ContactHistory::<T>::default();
        h0.tangential = Vec3::new(c(1e-6), c(-2e-6), c(0.5e-6));
        h0.rolling = Vec3::new(c(-3e-9), c(0.0), c(1e-9));
        h0.normal = [c(2e-5), c(1e-6)];
        h0.twisting = c(1e-3);
        h0.contact_radius = c(1e-4);
        for rolling in [DC_ROLLING_EPSD, DC_ROLLING_SDS] {
            let spec = specs::<T>()
                .into_iter()
                .find(|s| s.rolling_law == rolling)
                .unwrap();
            // SAFETY: the model storage is an array of integer words, for
            // which all zeros is a valid (unprepared) value.
            let mut m: T::Model = unsafe { core::mem::zeroed() };
            // SAFETY: `spec` and `m` are live, aligned; `bad_field` may be NULL.
            let s = unsafe { T::dc_model_prepare(&spec, &mut m, core::ptr::null_mut()) };
            assert_eq!(s, Status::Ok);
            let mut h = h0;
            // SAFETY: `m` and `h` are live, aligned locals.
            assert_eq!(unsafe { T::dc_history_swap(&m, &mut h) }, Status::Ok);
            assert_eq!(h.tangential, -h0.tangential);
            if rolling == DC_ROLLING_SDS {
                assert_eq!(h.rolling, h0.rolling, "a rolling displacement is kept");
            } else {
                assert_eq!(h.rolling, -h0.rolling, "a rolling torque changes sign");
            }
            assert_eq!(h.normal, h0.normal);
            assert_eq!(h.twisting, h0.twisting);
            assert_eq!(h.contact_radius, h0.contact_radius);
            assert_eq!(h, swapped(&h0, rolling));
            // SAFETY: as above.
            assert_eq!(unsafe { T::dc_history_swap(&m, &mut h) }, Status::Ok);
            assert_eq!(h, h0, "the swap is its own inverse");
            // Errors leave the history untouched.
            // SAFETY: NULL is refused before any access.
            let s = unsafe { T::dc_history_swap(&m, core::ptr::null_mut()) };
            assert_eq!(s, Status::ErrNullPointer);
            let mut h = h0;
            // SAFETY: a NULL model is refused before any access.
            let s = unsafe { T::dc_history_swap(core::ptr::null(), &mut h) };
            assert_eq!(s, Status::ErrNullPointer);
            assert_eq!(h, h0);
            // SAFETY: an all-zero storage is a valid, unprepared model.
            let blank: T::Model = unsafe { core::mem::zeroed() };
            // SAFETY: `blank` and `h` are live, aligned locals.
            let s = unsafe { T::dc_history_swap(&blank, &mut h) };
            assert_eq!(s, Status::ErrNotPrepared);
            assert_eq!(h, h0);
            let mut bad = h0;
            bad.normal[1] = c(f64::NAN);
            let before = bad;
            assert_eq!(
                // SAFETY: `m` and `bad` are live, aligned locals.
                unsafe { T::dc_history_swap(&m, &mut bad) },
                Status::ErrNonFinite
            );
            assert_eq!(bad.tangential, before.tangential);
            assert!(!bad.normal[1].is_finite());
        }
    }

    #[test]
    fn swap_contract_f64() {
        swap_contract::<f64>();
    }

    #[test]
    fn swap_contract_f32() {
        swap_contract::<f32>();
    }
}
