//! The contacts every path evaluates, in the layouts the paths read, and
//! one loop per path over them.

use crate::floor::{FloorFn, FloorParams};
use crate::laws::Precision;
use demcontact::contact::{
    AdhesionLaw, ContactForces, ContactHistory, Model, NormalLaw, RollingLaw, TangentialLaw,
    TwistingLaw,
};
use demcontact::geometry::{sphere_sphere, Particle};
use demcontact::{Real, Vec3};
use demcontact_ffi::batch::Bodies;
use demcontact_ffi::Status;

/// Contacts per benchmark iteration.
pub const N: usize = 1024;
/// Time step (s).
pub const DT: f64 = 1e-6;

/// The next number of a splitmix64 sequence (Steele, Lea and Flood 2014,
/// "Fast splittable pseudorandom number generators", OOPSLA) in [0, 1),
/// 53 random bits: the one random source of the perf scenes, seeded per
/// scene so that every run builds the same one.
pub fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

/// Masses (kg) of the two spheres of [`bench_pairs`]: radii 1 and 1.5 mm at
/// 2500 kg/m^3.
pub const BENCH_MASSES: [f64; 2] = [1.047e-5, 3.534e-5];

/// `n` unequal pairs (radii 1 and 1.5 mm, density 2500 kg/m^3), overlaps
/// from 1e-6 to 1e-5 m (0.17 % to 1.7 % of the effective radius), sliding
/// at up to 0.2 m/s and rolling: every pair touches.
#[must_use]
pub fn bench_pairs<T: Real>(n: usize) -> Vec<(Particle<T>, Particle<T>)> {
    unequal_pairs(n, BENCH_MASSES)
}

/// The pairs of [`bench_pairs`] with the masses `[m_i, m_j]` (kg) instead
/// (the law benchmarks, `benches/laws.rs`, use `[1e-5, 3.4e-5]`).
#[must_use]
pub fn unequal_pairs<T: Real>(n: usize, masses: [f64; 2]) -> Vec<(Particle<T>, Particle<T>)> {
    (0..n)
        .map(|k| {
            let s = k as f64 / n as f64;
            let c = |x: f64| T::c(x);
            let i = Particle {
                position: Vec3::new(c(0.0), c(0.0), c(0.0)),
                velocity: Vec3::new(c(0.1 * s), c(-0.05), c(0.02)),
                angular_velocity: Vec3::new(c(2.0), c(3.0 * s), c(-1.0)),
                radius: c(1e-3),
                mass: c(masses[0]),
            };
            let j = Particle {
                position: Vec3::new(c(2.5e-3 - 1e-6 * (1.0 + 9.0 * s)), c(1e-5 * s), c(0.0)),
                velocity: Vec3::new(c(-0.1), c(0.0), c(0.01 * s)),
                angular_velocity: Vec3::new(c(-1.0), c(0.5), c(2.0 * s)),
                radius: c(1.5e-3),
                mass: c(masses[1]),
            };
            (i, j)
        })
        .collect()
}

/// `n` equal pairs (radius 1 mm, mass 4e-6 kg), centres along `x` with
/// overlaps from 2e-6 to 4e-6 m (0.4 % to 0.8 % of the effective radius),
/// sliding and spinning `i` (`benches/contact.rs`).
#[must_use]
pub fn equal_pairs<T: Real>(n: usize) -> Vec<(Particle<T>, Particle<T>)> {
    (0..n)
        .map(|k| {
            let s = k as f64 / n as f64;
            let c = |x: f64| T::c(x);
            let i = Particle {
                position: Vec3::new(c(0.0), c(0.0), c(0.0)),
                velocity: Vec3::new(c(0.1 * s), c(-0.05), c(0.02)),
                angular_velocity: Vec3::new(c(0.0), c(3.0 * s), c(-1.0)),
                radius: c(1e-3),
                mass: c(4e-6),
            };
            let j = Particle {
                position: Vec3::new(c(2e-3 * (0.999 - 0.001 * s)), c(1e-5 * s), c(0.0)),
                velocity: Vec3::new(c(-0.1), c(0.0), c(0.01 * s)),
                ..i
            };
            (i, j)
        })
        .collect()
}

/// One side of the contacts as a structure of arrays (`dc_bodies`).
#[derive(Clone, Debug)]
pub struct Soa<T> {
    /// Positions (m).
    pub x: Vec<Vec3<T>>,
    /// Velocities (m/s).
    pub v: Vec<Vec3<T>>,
    /// Angular velocities (rad/s).
    pub w: Vec<Vec3<T>>,
    /// Radii (m).
    pub r: Vec<T>,
    /// Masses (kg).
    pub m: Vec<T>,
}

impl<T: Real> Soa<T> {
    /// The arrays of `ps`.
    #[must_use]
    pub fn new<'a>(ps: impl Iterator<Item = &'a Particle<T>> + Clone) -> Self {
        Self {
            x: ps.clone().map(|p| p.position).collect(),
            v: ps.clone().map(|p| p.velocity).collect(),
            w: ps.clone().map(|p| p.angular_velocity).collect(),
            r: ps.clone().map(|p| p.radius).collect(),
            m: ps.map(|p| p.mass).collect(),
        }
    }

    /// The `dc_bodies` view.
    #[must_use]
    pub fn view(&self) -> Bodies<T> {
        Bodies {
            position: self.x.as_ptr(),
            velocity: self.v.as_ptr(),
            angular_velocity: self.w.as_ptr(),
            radius: self.r.as_ptr(),
            mass: self.m.as_ptr(),
        }
    }
}

/// A set of contacts with their histories and outputs.
#[derive(Clone, Debug)]
pub struct Set<T> {
    /// The pairs, as an array of structures (single calls, Rust).
    pub pairs: Vec<(Particle<T>, Particle<T>)>,
    /// Side `i` as arrays (batch, floor).
    pub i: Soa<T>,
    /// Side `j` as arrays.
    pub j: Soa<T>,
    /// One history per contact.
    pub histories: Vec<ContactHistory<T>>,
    /// One output per contact.
    pub out: Vec<ContactForces<T>>,
}

impl<T: Precision> Set<T> {
    /// The set of `pairs`, with zero histories.
    #[must_use]
    pub fn new(pairs: Vec<(Particle<T>, Particle<T>)>) -> Self {
        let n = pairs.len();
        Self {
            i: Soa::new(pairs.iter().map(|p| &p.0)),
            j: Soa::new(pairs.iter().map(|p| &p.1)),
            pairs,
            histories: vec![ContactHistory::default(); n],
            out: vec![ContactForces::default(); n],
        }
    }

    /// Contacts in the set.
    #[must_use]
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// `true` for an empty set.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Rust, generic model, inlined: kinematics and evaluation per pair.
    #[inline]
    pub fn rust<No, Tg, Ro, Tw, Ad>(&mut self, model: &Model<No, Tg, Ro, Tw, Ad>, dt: T)
    where
        No: NormalLaw<T>,
        Tg: TangentialLaw<T>,
        Ro: RollingLaw<T>,
        Tw: TwistingLaw<T>,
        Ad: AdhesionLaw<T>,
    {
        for ((p, h), o) in self
            .pairs
            .iter()
            .zip(self.histories.iter_mut())
            .zip(self.out.iter_mut())
        {
            let c = sphere_sphere(&p.0, &p.1);
            *o = model.evaluate(&c, h, dt);
        }
    }

    /// As [`Set::rust`], with the per-contact checks of the C ABI written in
    /// Rust before each evaluation (both particles finite with positive
    /// radius and mass, the history and `dt` finite): the part of the C
    /// call's cost that is its checks. Returns the number of contacts that
    /// failed them (0).
    pub fn rust_checked<No, Tg, Ro, Tw, Ad>(
        &mut self,
        model: &Model<No, Tg, Ro, Tw, Ad>,
        dt: T,
    ) -> usize
    where
        No: NormalLaw<T>,
        Tg: TangentialLaw<T>,
        Ro: RollingLaw<T>,
        Tw: TwistingLaw<T>,
        Ad: AdhesionLaw<T>,
    {
        let mut failed = 0;
        for ((p, h), o) in self
            .pairs
            .iter()
            .zip(self.histories.iter_mut())
            .zip(self.out.iter_mut())
        {
            let (t, r) = (h.tangential, h.rolling);
            let finite = [t.x, t.y, t.z, r.x, r.y, r.z, h.normal[0], h.normal[1], dt]
                .iter()
                .fold(true, |ok, x| ok & x.is_finite());
            let ok = p.0.validate().is_ok() & p.1.validate().is_ok() & finite & (dt >= T::ZERO);
            if !ok {
                failed += 1;
                continue;
            }
            let c = sphere_sphere(&p.0, &p.1);
            *o = model.evaluate(&c, h, dt);
        }
        failed
    }

    /// C ABI, one `dc_model_evaluate_pair` call per contact. Returns the
    /// number of failed calls (0).
    #[inline]
    pub fn c_call(&mut self, m: &T::Model, dt: T) -> usize {
        let mut failed = 0;
        for ((p, h), o) in self
            .pairs
            .iter()
            .zip(self.histories.iter_mut())
            .zip(self.out.iter_mut())
        {
            // SAFETY: every pointer comes from a reference: `m` the prepared
            // model, `&p.0` and `&p.1` the two particles of this pair, `h`
            // and `o` this contact's elements of `self.histories` and
            // `self.out` (from `iter_mut`, so distinct and exclusive); each
            // is non-NULL, aligned and valid for one value, the condition of
            // `dc_model_evaluate_pair` (include/demcontact.h), which
            // `T::dc_model_evaluate_pair` calls unchanged.
            let s = unsafe { T::dc_model_evaluate_pair(m, &p.0, &p.1, dt, h, o) };
            failed += usize::from(s != Status::Ok);
        }
        failed
    }

    /// C ABI batch, `dc_model_evaluate_pairs` over the whole set.
    #[inline]
    pub fn c_batch(&mut self, m: &T::Model, dt: T) -> Status {
        let (i, j) = (self.i.view(), self.j.view());
        let mut bad = usize::MAX;
        // SAFETY: `m` and `&mut bad` are references. `i` and `j` are views
        // of `self.i` and `self.j`, whose five `Vec`s each hold `len()`
        // elements (`Soa::new` maps the `len()` pairs), borrowed by `self`
        // for the call; `self.histories` and `self.out` hold `len()`
        // elements too (`Set::new`), are separate allocations, so they
        // overlap nothing, and are borrowed mutably through `&mut self`:
        // the condition of `dc_model_evaluate_pairs` (include/demcontact.h,
        // called unchanged by `T::dc_model_evaluate_pairs`) with `n = len()`.
        unsafe {
            T::dc_model_evaluate_pairs(
                m,
                &i,
                &j,
                self.len(),
                dt,
                self.histories.as_mut_ptr(),
                self.out.as_mut_ptr(),
                &mut bad,
            )
        }
    }

    /// A hand-written C floor over the whole set; returns its count.
    #[inline]
    pub fn floor(&mut self, f: FloorFn<T>, p: &FloorParams<T>, dt: T) -> usize {
        let (i, j) = (self.i.view(), self.j.view());
        // SAFETY: a floor (perf/c/floor.h) reads `*p`, elements `0..n` of
        // the five arrays of `*i` and `*j` and of the histories, and writes
        // elements `0..n` of the histories and `out`. `p` is a reference;
        // the arrays of `self.i`, `self.j`, `self.histories` and `self.out`
        // each hold `len()` elements (`Set::new`), the last two separate
        // allocations borrowed mutably through `&mut self`; `n = len()`.
        unsafe {
            f(
                p,
                &i,
                &j,
                self.len(),
                dt,
                self.histories.as_mut_ptr(),
                self.out.as_mut_ptr(),
            )
        }
    }
}
