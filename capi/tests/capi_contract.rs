//! The C ABI's contract at its edges: what a prepared value must be,
//! counts beyond what one C array can hold, the wall count of an empty wall
//! batch, wall normals of any non-zero length, outputs that overlap other
//! arrays, every output byte written, and the truncated-sphere pass's
//! decisions on duplicate ids, radius range and ignored face areas
//! (`docs/C_API.md`, `docs/DOMAIN.md`, `docs/TRUNCATED_SPHERE.md`).

use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{Contact, Particle, Wall};
use demcontact::vector::Vec3;
use demcontact_ffi::batch::*;
use demcontact_ffi::geometry::*;
use demcontact_ffi::laws::*;
use demcontact_ffi::model::*;
use demcontact_ffi::truncated_sphere::*;
use demcontact_ffi::voronoi::*;
use demcontact_ffi::Status;
use std::ptr::{null, null_mut};

fn hertz_spec() -> ModelSpec<f64> {
    ModelSpec {
        normal_law: DC_NORMAL_HERTZ,
        tangential_law: DC_TANGENTIAL_MINDLIN,
        hertz: HertzSpec {
            effective_modulus: 1e8,
            damping_form: DC_HERTZ_DAMPING_CRITICAL_FRACTION,
            damping_parameter: 0.1,
            clamp: 0,
        },
        mindlin: MindlinSpec {
            effective_shear_modulus: 4e7,
            friction: 0.5,
            damping_fraction: 0.0,
            rescale: 0,
            ..Default::default()
        },
        ..Default::default()
    }
}

fn model(spec: &ModelSpec<f64>) -> ModelF64 {
    let mut m = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    assert_eq!(
        unsafe { dc_model_prepare(spec, &mut m, null_mut()) },
        Status::Ok
    );
    m
}

fn particle(x: f64) -> Particle<f64> {
    Particle {
        position: Vec3::new(x, 0.0, 0.0),
        velocity: Vec3::new(0.1, 0.02, 0.0),
        angular_velocity: Vec3::new(0.0, 0.0, 3.0),
        radius: 1e-3,
        mass: 1e-5,
    }
}

/// Status of a range query and of a batch of one pair with `m` (the
/// entry points that check the seal).
fn use_model(m: &ModelF64) -> (Status, Status) {
    evaluate_with(m).0
}

/// The statuses of [`use_model`] and the forces of the batch.
fn evaluate_with(m: &ModelF64) -> ((Status, Status), ContactForces<f64>) {
    let mut r = 0.0;
    let (si, sj) = (Soa::new(1, 0.0), Soa::new(1, 1.99e-3));
    let mut h = ContactHistory::default();
    let mut o = ContactForces::default();
    let s = unsafe {
        (
            dc_model_range(m, &mut r),
            dc_model_evaluate_pairs(
                m,
                &si.view(),
                &sj.view(),
                1,
                1e-6,
                &mut h,
                &mut o,
                null_mut(),
            ),
        )
    };
    (s, o)
}

/// Status of one single-contact evaluation with `m` (the header check).
fn single(m: &ModelF64) -> Status {
    let (a, b) = (particle(0.0), particle(1.99e-3));
    let mut h = ContactHistory::default();
    let mut o = ContactForces::default();
    unsafe { dc_model_evaluate_pair(m, &a, &b, 1e-6, &mut h, &mut o) }
}

#[test]
fn every_byte_of_a_prepared_model_depends_on_the_spec_only() {
    for fill in [0x00u8, 0xff, 0x5a] {
        let mut m = ModelF64 {
            opaque: [u64::from_ne_bytes([fill; 8]); DC_MODEL_WORDS],
        };
        let mut spec = hertz_spec();
        spec.rolling_law = DC_ROLLING_CONSTANT_TORQUE;
        spec.constant_torque.rolling_friction = 0.1;
        spec.constant_torque.dimensionless = 1;
        spec.constant_torque.regularisation_rate = 1.0;
        assert_eq!(
            unsafe { dc_model_prepare(&spec, &mut m, null_mut()) },
            Status::Ok
        );
        let mut z = ModelF64 {
            opaque: [0; DC_MODEL_WORDS],
        };
        assert_eq!(
            unsafe { dc_model_prepare(&spec, &mut z, null_mut()) },
            Status::Ok
        );
        assert_eq!(m.opaque, z.opaque, "fill {fill:#x}");
    }
}

#[test]
fn a_model_is_prepared_only_with_its_tag_version_and_unchanged_payload() {
    let m = model(&hertz_spec());
    assert_eq!(use_model(&m), (Status::Ok, Status::Ok));
    let not = (Status::ErrNotPrepared, Status::ErrNotPrepared);
    // The header alone, copied onto zeroed storage.
    let mut z = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    z.opaque[..4].copy_from_slice(&m.opaque[..4]);
    assert_eq!(use_model(&z), not, "zeroed storage with the header");
    // Every word in which two prepared models differ, copied from one to
    // the other alone: a changed payload.
    let mut other_spec = hertz_spec();
    other_spec.hertz.effective_modulus = 3e8;
    other_spec.mindlin.friction = 0.3;
    let other = model(&other_spec);
    let differing: Vec<usize> = (0..DC_MODEL_WORDS)
        .filter(|&k| m.opaque[k] != other.opaque[k])
        .collect();
    assert!(differing.len() >= 3, "{differing:?}");
    for &k in &differing {
        let mut c = m;
        c.opaque[k] = other.opaque[k];
        assert_eq!(use_model(&c), not, "word {k} changed");
    }
    // One flipped bit anywhere: refused, or (in padding or in a law not
    // chosen) without any effect on the result.
    let reference = evaluate_with(&m);
    let mut refused = 0;
    for k in 0..DC_MODEL_WORDS {
        for bit in [0, 31, 52, 63] {
            let mut c = m;
            c.opaque[k] ^= 1 << bit;
            let got = evaluate_with(&c);
            if got.0 == not {
                refused += 1;
            } else {
                assert_eq!(got, reference, "word {k} bit {bit}");
            }
            if differing.contains(&k) {
                assert_eq!(got.0, not, "word {k} bit {bit}");
            }
        }
    }
    assert!(refused >= 4 * differing.len(), "{refused}");
    // The f32 model is not an f64 model, and back.
    let mut m32 = ModelF32 {
        opaque: [0; DC_MODEL_WORDS],
    };
    let s32 = ModelSpec::<f32> {
        normal_law: DC_NORMAL_HERTZ,
        hertz: HertzSpec {
            effective_modulus: 1e8,
            damping_form: DC_HERTZ_DAMPING_CRITICAL_FRACTION,
            damping_parameter: 0.1,
            clamp: 0,
        },
        ..Default::default()
    };
    assert_eq!(
        unsafe { dc_model_prepare_f32(&s32, &mut m32, null_mut()) },
        Status::Ok
    );
    let as64 = ModelF64 { opaque: m32.opaque };
    assert_eq!(use_model(&as64), not);
    // The single-contact evaluations check the header: zeroed storage,
    // the other precision, another layout version, an unknown law code.
    assert_eq!(single(&m), Status::Ok);
    assert_eq!(single(&as64), Status::ErrNotPrepared);
    let zero = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    assert_eq!(single(&zero), Status::ErrNotPrepared);
    for (k, bit) in [(0, 0), (0, 33), (0, 40), (1, 3), (2, 36)] {
        let mut c = m;
        c.opaque[k] ^= 1 << bit;
        assert_eq!(single(&c), Status::ErrNotPrepared, "word {k} bit {bit}");
    }
    let as32 = ModelF32 { opaque: m.opaque };
    let mut r = 0.0f32;
    assert_eq!(
        unsafe { dc_model_range_f32(&as32, &mut r) },
        Status::ErrNotPrepared
    );
}

fn ts_spec(radius: f64) -> dc_ts_spec {
    dc_ts_spec {
        radius,
        porosity: 0.105,
        hardness: 97.9e6,
        bulk_modulus: 6.25e9,
        alpha: DC_TS_SEED_ALPHA,
        beta: DC_TS_SEED_BETA,
        voronoi: DC_TS_VORONOI_ON,
        single_contact: DC_TS_SINGLE_CONTACT_INITIAL,
    }
}

fn ts_params(spec: &dc_ts_spec) -> dc_ts_params {
    let mut p = dc_ts_params {
        opaque: [0; DC_TS_PARAMS_WORDS],
    };
    assert_eq!(unsafe { dc_ts_prepare(spec, &mut p) }, Status::Ok);
    p
}

fn fresh_state() -> dc_ts_state {
    let mut s = dc_ts_state {
        opaque: [0; DC_TS_STATE_WORDS],
    };
    assert_eq!(unsafe { dc_ts_state_reset(&mut s) }, Status::Ok);
    s
}

/// One pass of six contacts at `0.8 R_p0` (ids `ids`, face areas `faces`
/// or none), returning the status and the forces.
fn pass(
    p: &dc_ts_params,
    s: &mut dc_ts_state,
    ids: &[u64; 6],
    faces: Option<&[f64; 6]>,
    volume: f64,
) -> (Status, [f64; 6]) {
    let r = [0.8 * 0.469e-3; 6];
    let mut f = [-1.0; 6];
    let (fp, fl) = faces.map_or((null(), 0), |f| (f.as_ptr(), 6));
    let st = unsafe {
        dc_ts_particle_pass(
            p,
            s,
            r.as_ptr(),
            6,
            ids.as_ptr(),
            6,
            fp,
            fl,
            volume,
            f.as_mut_ptr(),
            6,
            null_mut(),
            0,
            null_mut(),
        )
    };
    (st, f)
}

const IDS: [u64; 6] = [1, 2, 3, 4, 5, 6];

#[test]
fn truncated_sphere_values_are_prepared_only_with_tag_and_seal() {
    let p = ts_params(&ts_spec(0.469e-3));
    let mut s = fresh_state();
    assert_eq!(pass(&p, &mut s, &IDS, None, 1e-9).0, Status::Ok);
    // A never-reset state (zeroed or any bytes) is not a state.
    for fill in [0u64, 7, u64::MAX] {
        let mut z = dc_ts_state {
            opaque: [fill; DC_TS_STATE_WORDS],
        };
        let before = z.opaque;
        let (st, f) = pass(&p, &mut z, &IDS, None, 1e-9);
        assert_eq!(st, Status::ErrNotPrepared, "fill {fill:#x}");
        assert_eq!((z.opaque, f), (before, [-1.0; 6]));
    }
    // A state whose words were changed.
    for k in [0, 1, 40, DC_TS_STATE_WORDS - 1] {
        let mut c = s;
        c.opaque[k] ^= 1 << 20;
        assert_eq!(
            pass(&p, &mut c, &IDS, None, 1e-9).0,
            Status::ErrNotPrepared,
            "word {k}"
        );
    }
    // A state of the other precision, both ways.
    let mut s32 = dc_ts_state_f32 {
        opaque: [0; DC_TS_STATE_WORDS],
    };
    assert_eq!(unsafe { dc_ts_state_reset_f32(&mut s32) }, Status::Ok);
    let mut as64 = dc_ts_state { opaque: s32.opaque };
    assert_eq!(
        pass(&p, &mut as64, &IDS, None, 1e-9).0,
        Status::ErrNotPrepared
    );
    let spec32 = dc_ts_spec_f32 {
        radius: 0.469e-3,
        porosity: 0.105,
        hardness: 97.9e6,
        bulk_modulus: 6.25e9,
        alpha: 5.0,
        beta: 3.0,
        voronoi: DC_TS_VORONOI_OFF,
        single_contact: 0,
    };
    let mut p32 = dc_ts_params_f32 {
        opaque: [0; DC_TS_PARAMS_WORDS],
    };
    assert_eq!(unsafe { dc_ts_prepare_f32(&spec32, &mut p32) }, Status::Ok);
    let mut as32 = dc_ts_state_f32 { opaque: s.opaque };
    let r = [0.8 * 0.469e-3f32; 6];
    let mut f = [0.0f32; 6];
    let st = unsafe {
        dc_ts_particle_pass_f32(
            &p32,
            &mut as32,
            r.as_ptr(),
            6,
            IDS.as_ptr(),
            6,
            null(),
            0,
            1e-9,
            f.as_mut_ptr(),
            6,
            null_mut(),
            0,
            null_mut(),
        )
    };
    assert_eq!(st, Status::ErrNotPrepared);
    // Parameters: the header on zeroed storage, and a changed word.
    let mut d = dc_ts_derived::default();
    let mut z = dc_ts_params {
        opaque: [0; DC_TS_PARAMS_WORDS],
    };
    z.opaque[..2].copy_from_slice(&p.opaque[..2]);
    assert_eq!(
        unsafe { dc_ts_derived_values(&z, &mut d) },
        Status::ErrNotPrepared
    );
    let other = ts_params(&ts_spec(0.5e-3));
    for k in (0..DC_TS_PARAMS_WORDS).filter(|&k| p.opaque[k] != other.opaque[k]) {
        let mut c = p;
        c.opaque[k] = other.opaque[k];
        assert_eq!(
            unsafe { dc_ts_derived_values(&c, &mut d) },
            Status::ErrNotPrepared,
            "word {k}"
        );
        let mut s = fresh_state();
        assert_eq!(pass(&c, &mut s, &IDS, None, 1e-9).0, Status::ErrNotPrepared);
    }
}

#[test]
fn truncated_sphere_duplicate_ids_radius_range_and_ignored_faces() {
    let p = ts_params(&ts_spec(0.469e-3));
    // Duplicate ids in one pass: refused, nothing written.
    let mut s = fresh_state();
    let before = s.opaque;
    let (st, f) = pass(&p, &mut s, &[1, 2, 3, 4, 5, 1], None, 1e-9);
    assert_eq!(st, Status::ErrInconsistent);
    assert_eq!((s.opaque, f), (before, [-1.0; 6]));
    assert_eq!(
        pass(&p, &mut s, &[0, 2, 3, 4, 5, u64::MAX], None, 1e-9).0,
        Status::Ok
    );
    // Radii for which no pass could succeed are refused by prepare.
    for r in [1e-120, 1e-104, 1e104, 1e200] {
        let mut out = dc_ts_params {
            opaque: [9; DC_TS_PARAMS_WORDS],
        };
        assert_eq!(
            unsafe { dc_ts_prepare(&ts_spec(r), &mut out) },
            Status::ErrOutOfDomain,
            "{r:e}"
        );
        assert_eq!(out.opaque, [9; DC_TS_PARAMS_WORDS]);
    }
    for r in [1e-14f32, 1e13] {
        let spec = dc_ts_spec_f32 {
            radius: r,
            porosity: 0.105,
            hardness: 97.9e6,
            bulk_modulus: 6.25e9,
            alpha: 5.0,
            beta: 3.0,
            voronoi: 0,
            single_contact: 0,
        };
        let mut out = dc_ts_params_f32 {
            opaque: [9; DC_TS_PARAMS_WORDS],
        };
        assert_eq!(
            unsafe { dc_ts_prepare_f32(&spec, &mut out) },
            Status::ErrOutOfDomain,
            "{r:e}"
        );
    }
    // Accepted radii far from the usual ones still give passes that work.
    for r in [1e-90, 1e-30, 1e30, 1e90] {
        let p = ts_params(&ts_spec(r));
        let mut s = fresh_state();
        let dist = [0.8 * r; 6];
        let mut f = [0.0; 6];
        let st = unsafe {
            dc_ts_particle_pass(
                &p,
                &mut s,
                dist.as_ptr(),
                6,
                IDS.as_ptr(),
                6,
                null(),
                0,
                2.0 * r * r * r,
                f.as_mut_ptr(),
                6,
                null_mut(),
                0,
                null_mut(),
            )
        };
        assert_eq!(st, Status::Ok, "{r:e}");
        assert!(f.iter().all(|f| f.is_finite() && *f > 0.0), "{r:e}: {f:?}");
    }
    // With the Voronoi extension off, face areas and the cell volume are
    // not read: NaN there gives the result of no face areas.
    let off = ts_params(&dc_ts_spec {
        voronoi: DC_TS_VORONOI_OFF,
        ..ts_spec(0.469e-3)
    });
    let (mut a, mut b) = (fresh_state(), fresh_state());
    let nan = [f64::NAN; 6];
    let with_nan = pass(&off, &mut a, &IDS, Some(&nan), f64::NAN);
    let without = pass(&off, &mut b, &IDS, None, 1e-9);
    assert_eq!(with_nan.0, Status::Ok);
    assert_eq!(with_nan, without);
    assert_eq!(a.opaque, b.opaque);
    // With it on, they are checked.
    let mut s = fresh_state();
    assert_eq!(
        pass(&p, &mut s, &IDS, Some(&nan), 1e-9).0,
        Status::ErrNonFinite
    );
}

/// Arrays of `n` bodies, the first with a negative radius.
struct Soa {
    x: Vec<Vec3<f64>>,
    v: Vec<Vec3<f64>>,
    r: Vec<f64>,
    m: Vec<f64>,
}

impl Soa {
    fn new(n: usize, x0: f64) -> Self {
        Self {
            x: (0..n)
                .map(|k| Vec3::new(x0, 1e-5 * k as f64, 0.0))
                .collect(),
            v: vec![Vec3::new(0.1, 0.0, 0.0); n],
            r: vec![1e-3; n],
            m: vec![1e-5; n],
        }
    }
    fn view(&self) -> Bodies<f64> {
        Bodies {
            position: self.x.as_ptr(),
            velocity: self.v.as_ptr(),
            angular_velocity: self.v.as_ptr(),
            radius: self.r.as_ptr(),
            mass: self.m.as_ptr(),
        }
    }
}

#[test]
fn batch_counts_beyond_one_c_array_are_refused() {
    let m = model(&hertz_spec());
    let (si, mut sj) = (Soa::new(2, 0.0), Soa::new(2, 1.99e-3));
    sj.r[0] = -1.0; // a bad contact 0: before the bound, the batch stopped here
    let mut h = vec![ContactHistory::default(); 2];
    let mut o = vec![ContactForces::default(); 2];
    let too_many = [
        usize::MAX,
        isize::MAX as usize,
        isize::MAX as usize / std::mem::size_of::<ContactForces<f64>>() + 1,
    ];
    for n in too_many {
        let mut bad = 77usize;
        let s = unsafe {
            dc_model_evaluate_pairs(
                &m,
                &si.view(),
                &sj.view(),
                n,
                1e-6,
                h.as_mut_ptr(),
                o.as_mut_ptr(),
                &mut bad,
            )
        };
        assert_eq!((s, bad), (Status::ErrCapacity, 77), "n = {n}");
        let wall = Wall {
            point: Vec3::ZERO,
            normal: Vec3::new(1.0, 0.0, 0.0),
            velocity: Vec3::ZERO,
        };
        let s = unsafe {
            dc_model_evaluate_walls(
                &m,
                &sj.view(),
                &wall,
                1,
                n,
                1e-6,
                h.as_mut_ptr(),
                o.as_mut_ptr(),
                &mut bad,
            )
        };
        assert_eq!((s, bad), (Status::ErrCapacity, 77), "walls, n = {n}");
    }
}

#[test]
fn wall_batch_count_is_checked_for_an_empty_batch() {
    let m = model(&hertz_spec());
    let walls = [Wall {
        point: Vec3::ZERO,
        normal: Vec3::new(0.0, 0.0, 1.0),
        velocity: Vec3::ZERO,
    }; 5];
    let si = Soa::new(0, 0.0);
    let mut bad = 3usize;
    let call = |n_walls: usize, bad: &mut usize| unsafe {
        dc_model_evaluate_walls(
            &m,
            &si.view(),
            walls.as_ptr(),
            n_walls,
            0,
            1e-6,
            null_mut(),
            null_mut(),
            bad,
        )
    };
    assert_eq!(call(5, &mut bad), Status::ErrInconsistent);
    assert_eq!(call(2, &mut bad), Status::ErrInconsistent);
    assert_eq!(call(0, &mut bad), Status::Ok);
    assert_eq!(call(1, &mut bad), Status::Ok);
    assert_eq!(bad, 3);
}

#[test]
fn wall_normals_of_any_finite_nonzero_length_are_accepted() {
    let m = model(&hertz_spec());
    let a = Particle {
        position: Vec3::new(0.0, 0.0, 0.99e-3),
        ..particle(0.0)
    };
    let wall = |len: f64| Wall {
        point: Vec3::ZERO,
        normal: Vec3::new(0.0, 0.6 * len, 0.8 * len),
        velocity: Vec3::new(0.01, 0.0, 0.0),
    };
    let reference = |w: &Wall<f64>| {
        let mut c = Contact::default();
        assert_eq!(unsafe { dc_contact_sphere_wall(&a, w, &mut c) }, Status::Ok);
        let mut h = ContactHistory::default();
        let mut o = ContactForces::default();
        let s = unsafe { dc_model_evaluate_wall(&m, &a, w, 1e-6, &mut h, &mut o) };
        (s, c, o)
    };
    let unit = reference(&wall(1.0));
    assert_eq!(unit.0, Status::Ok);
    for len in [1e-300, 1e-160, 1e160, 1e300, f64::MAX / 2.0] {
        let w = wall(len);
        let got = reference(&w);
        assert_eq!(got.0, Status::Ok, "|n| = {len:e}");
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs().max(1e-30);
        assert!(close(got.1.overlap, unit.1.overlap), "{len:e}");
        assert!(close(got.2.normal_force, unit.2.normal_force), "{len:e}");
        // Through the batch: shared and per-contact walls.
        let si = Soa {
            x: vec![a.position; 2],
            v: vec![a.velocity; 2],
            r: vec![a.radius; 2],
            m: vec![a.mass; 2],
        };
        for n_walls in [1, 2] {
            let ws = [w; 2];
            let mut h = vec![ContactHistory::default(); 2];
            let mut o = vec![ContactForces::default(); 2];
            let s = unsafe {
                dc_model_evaluate_walls(
                    &m,
                    &si.view(),
                    ws.as_ptr(),
                    n_walls,
                    2,
                    1e-6,
                    h.as_mut_ptr(),
                    o.as_mut_ptr(),
                    null_mut(),
                )
            };
            assert_eq!(s, Status::Ok, "{len:e}, {n_walls} walls");
            assert!(close(o[1].normal_force, unit.2.normal_force));
        }
    }
    // f32: beyond 1.8e19 the square overflows.
    let w32 = Wall::<f32> {
        point: Vec3::ZERO,
        normal: Vec3::new(0.0, 0.0, 1e30),
        velocity: Vec3::ZERO,
    };
    let a32 = Particle::<f32> {
        position: Vec3::new(0.0, 0.0, 0.99e-3),
        velocity: Vec3::ZERO,
        angular_velocity: Vec3::ZERO,
        radius: 1e-3,
        mass: 1e-5,
    };
    let unit32 = Wall::<f32> {
        normal: Vec3::new(0.0, 0.0, 1.0),
        ..w32
    };
    let (mut c, mut c1) = (Contact::default(), Contact::default());
    assert_eq!(
        unsafe { dc_contact_sphere_wall_f32(&a32, &w32, &mut c) },
        Status::Ok
    );
    assert_eq!(
        unsafe { dc_contact_sphere_wall_f32(&a32, &unit32, &mut c1) },
        Status::Ok
    );
    assert_eq!(c, c1);
    // Zero stays refused.
    let zero = wall(0.0);
    let mut c = Contact::default();
    assert_eq!(
        unsafe { dc_contact_sphere_wall(&a, &zero, &mut c) },
        Status::ErrOutOfDomain
    );
    let mut h = ContactHistory::default();
    let mut o = ContactForces::default();
    let s = unsafe { dc_model_evaluate_wall(&m, &a, &zero, 1e-6, &mut h, &mut o) };
    assert_eq!(s, Status::ErrOutOfDomain);
}

#[test]
fn batch_outputs_that_overlap_other_arrays_are_refused() {
    let m = model(&hertz_spec());
    let n = 4;
    let (si, sj) = (Soa::new(n, 0.0), Soa::new(n, 1.99e-3));
    // `out` laid over the histories (same bytes, shifted by one record).
    let mut buf = vec![0.0f64; 64];
    let h = buf.as_mut_ptr().cast::<ContactHistory<f64>>();
    let o = unsafe { buf.as_mut_ptr().add(8) }.cast::<ContactForces<f64>>();
    let before = buf.clone();
    let mut bad = 5usize;
    let s = unsafe { dc_model_evaluate_pairs(&m, &si.view(), &sj.view(), n, 1e-6, h, o, &mut bad) };
    assert_eq!((s, bad), (Status::ErrInconsistent, 5));
    assert_eq!(buf, before);
    // An output over an input array.
    let mut hist = vec![ContactHistory::default(); n];
    let mut sk = Soa::new(n, 1.99e-3);
    sk.m = vec![1e-5; 64];
    let mut view = sk.view();
    let out = sk.m.as_mut_ptr().cast::<ContactForces<f64>>();
    view.mass = sk.m.as_ptr();
    let s = unsafe {
        dc_model_evaluate_pairs(
            &m,
            &si.view(),
            &view,
            n,
            1e-6,
            hist.as_mut_ptr(),
            out,
            &mut bad,
        )
    };
    assert_eq!(s, Status::ErrInconsistent);
    assert!(sk.m.iter().all(|&x| x == 1e-5));
    // Disjoint arrays are fine.
    let mut out = vec![ContactForces::default(); n];
    let s = unsafe {
        dc_model_evaluate_pairs(
            &m,
            &si.view(),
            &sj.view(),
            n,
            1e-6,
            hist.as_mut_ptr(),
            out.as_mut_ptr(),
            &mut bad,
        )
    };
    assert_eq!(s, Status::Ok);
}

/// A cell computed into storage first filled with `fill`, as bytes.
fn cell_bytes(fill: u8, n_positions: usize) -> (Status, Vec<u8>) {
    let mut ws: Vec<u64> = vec![0; DC_VORONOI_WORKSPACE_WORDS];
    let positions: Vec<Vec3<f64>> = [
        (1.0, 0.0, 0.0),
        (-1.0, 0.0, 0.0),
        (0.0, 1.0, 0.0),
        (0.0, -1.0, 0.0),
        (0.0, 0.0, 1.0),
        (0.0, 0.0, -1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Vec3::new(x, y, z))
    .collect();
    let neighbours: Vec<u32> = (0..6).collect();
    let mut cell = std::mem::MaybeUninit::<dc_voronoi_cell>::uninit();
    unsafe {
        std::ptr::write_bytes(
            cell.as_mut_ptr().cast::<u8>(),
            fill,
            std::mem::size_of::<dc_voronoi_cell>(),
        );
    }
    let s = unsafe {
        dc_voronoi_cell_compute(
            ws.as_mut_ptr().cast(),
            DC_VORONOI_PLAIN,
            &Vec3::ZERO,
            0.5,
            positions.as_ptr(),
            n_positions,
            null(),
            0,
            neighbours.as_ptr(),
            6,
            null(),
            0,
            3.0,
            0.5,
            cell.as_mut_ptr(),
            null_mut(),
            0,
            null_mut(),
            0,
        )
    };
    let bytes = unsafe {
        std::slice::from_raw_parts(
            cell.as_ptr().cast::<u8>(),
            std::mem::size_of::<dc_voronoi_cell>(),
        )
    }
    .to_vec();
    (s, bytes)
}

/// Leaves `fill` in the stack below the caller, where the next call's
/// locals will be.
#[inline(never)]
fn dirty_stack(fill: u8) {
    let junk = [fill; 1 << 16];
    std::hint::black_box(&junk);
}

#[test]
fn every_byte_of_a_voronoi_cell_is_written() {
    let mut results = Vec::new();
    for (fill, stack) in [(0x00, 0xa5), (0xff, 0x3c), (0x5a, 0x00)] {
        dirty_stack(stack);
        let (s, b) = cell_bytes(fill, 6);
        assert_eq!(s, Status::Ok);
        results.push(b);
    }
    assert_eq!(
        results[0], results[1],
        "bytes that depend on what was there before"
    );
    assert_eq!(
        results[0], results[2],
        "bytes that depend on what was there before"
    );
    // Past `error_weights` (the last field with a meaning; the padding
    // after it is now the explicit `reserved`) every byte is zero.
    let end = std::mem::offset_of!(dc_voronoi_cell, error_weights) + 4;
    assert!(
        results[0][end..].iter().all(|&b| b == 0),
        "{:?}",
        &results[0][end..]
    );
}

#[test]
fn voronoi_counts_beyond_one_c_array_are_refused() {
    for n in [usize::MAX, isize::MAX as usize / 24 + 1] {
        let (s, b) = cell_bytes(0x5a, n);
        assert_eq!(s, Status::ErrCapacity, "n_positions = {n}");
        assert!(b.iter().all(|&x| x == 0x5a));
    }
}
