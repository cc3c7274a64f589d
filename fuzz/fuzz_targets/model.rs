//! The model descriptor: `dc_model_prepare`, `dc_model_range`,
//! `dc_model_evaluate`, `dc_model_evaluate_pair`, `dc_model_evaluate_wall`
//! and their `_f32` twins, on decoded specs (any law constant, any
//! parameter), on the prepared model or on garbage (random bytes, with or
//! without the right tag, zeroed, the other precision's model, the prepared
//! header on zeroed storage, the prepared model with one changed word),
//! with NULL pointers, any contact, history and time step. A model whose
//! bytes differ from the prepared one in its header or a used law's field
//! must be refused (`DC_STATUS_ERR_NOT_PREPARED`).
#![no_main]

use demcontact_ffi::classic_laws::*;
use demcontact_ffi::model::*;
use demcontact_ffi::Status;
use demcontact::contact::{ContactForces, ContactHistory};
use demcontact::geometry::{Contact, Particle, Wall};
use demcontact::Vec3;
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

/// The tags `Prepared` starts with (first 32 bits of the storage), so that
/// garbage models can get past the tag check.
const MAGIC_F64: u64 = 0x6463_6d64;
const MAGIC_F32: u64 = 0x6463_6d66;

/// A prepared single-precision model's storage (to pass as a `dc_model`).
fn f32_model_words() -> [u64; DC_MODEL_WORDS] {
    let spec = ModelSpec::<f32> {
        normal_law: DC_NORMAL_LINEAR,
        ..Default::default()
    };
    let mut m = ModelF32 {
        opaque: [0; DC_MODEL_WORDS],
    };
    assert_eq!(
        unsafe { dc_model_prepare_f32(&spec, &mut m, core::ptr::null_mut()) },
        Status::Ok
    );
    m.opaque
}

/// A prepared double-precision model's storage (to pass as a `dc_model_f32`).
fn f64_model_words() -> [u64; DC_MODEL_WORDS] {
    let spec = ModelSpec::<f64> {
        normal_law: DC_NORMAL_LINEAR,
        ..Default::default()
    };
    let mut m = ModelF64 {
        opaque: [0; DC_MODEL_WORDS],
    };
    assert_eq!(
        unsafe { dc_model_prepare(&spec, &mut m, core::ptr::null_mut()) },
        Status::Ok
    );
    m.opaque
}

macro_rules! v3 {
    ($t:ty, $a:expr) => {{
        let a = $a;
        Vec3::new(a[0] as $t, a[1] as $t, a[2] as $t)
    }};
}

macro_rules! run {
    ($t:ty, $model:ty, $other_words:ident, $magic:expr, $prep:ident, $range:ident, $eval:ident,
     $pair:ident, $wall:ident, $inp:expr) => {{
        let inp = &mut $inp;
        // The spec: every field of every law the descriptor knows.
        let mut spec = ModelSpec::<$t>::default();
        spec.normal_law = inp.option(DC_NORMAL_THORNTON_NING + 1);
        spec.tangential_law = inp.option(DC_TANGENTIAL_MINDLIN + 1);
        spec.rolling_law = inp.option(DC_ROLLING_EPSD + 1);
        spec.adhesion_law = inp.option(DC_ADHESION_LINEAR + 1);
        let modulus = inp.real(1e5, 1e12);
        spec.hertz.effective_modulus = modulus as $t;
        spec.hertz.damping_form = inp.option(DC_HERTZ_DAMPING_TSUJI + 1);
        spec.hertz.damping_parameter = inp.real(0.0, 0.99) as $t;
        spec.hertz.clamp = inp.option(2);
        spec.thornton_ning.effective_modulus = modulus as $t;
        spec.thornton_ning.yield_pressure = (modulus * inp.real(1e-4, 1e-1)) as $t;
        spec.thornton_ning.max_plastic_overlap = inp.real(0.0, 1e-2) as $t;
        spec.mindlin.effective_shear_modulus = (modulus / 2.5) as $t;
        spec.mindlin.friction = inp.real(0.0, 10.0) as $t;
        spec.mindlin.damping_fraction = inp.real(0.0, 0.99) as $t;
        spec.mindlin.rescale = inp.option(2);
        spec.constant_torque.rolling_friction = inp.real(0.0, 0.1) as $t;
        spec.constant_torque.dimensionless = inp.option(2);
        spec.constant_torque.regularisation_rate = inp.real(0.0, 10.0) as $t;
        spec.constant_torque.inertia_factor = inp.real(0.0, 1.0) as $t;
        spec.epsd.rolling_friction = inp.real(0.0, 0.1) as $t;
        spec.epsd.normal_stiffness = inp.real(1e2, 1e12) as $t;
        spec.epsd.damping_fraction = inp.real(0.0, 0.99) as $t;
        spec.epsd.inertia_factor = inp.real(0.0, 6.0) as $t;
        spec.linear_adhesion.max_force = inp.real(0.0, 1.0) as $t;
        spec.linear_adhesion.stiffness = inp.real(1e-3, 1e6) as $t;
        spec.linear_adhesion.cutoff = inp.real(1e-9, 1e-2) as $t;
        spec.linear_adhesion.bond_number = inp.real(0.0, 100.0) as $t;
        spec.linear_adhesion.reference_mass = inp.real(1e-15, 1e5) as $t;
        spec.linear_adhesion.gravity = inp.real(1.0, 10.0) as $t;
        spec.linear_adhesion.from_bond_number = inp.option(2);
        spec.linear_adhesion.from_cutoff = inp.option(2);
        spec.linear_normal.stiffness = inp.real(1e2, 1e12) as $t;
        spec.linear_normal.damping_fraction = inp.real(0.0, 0.99) as $t;
        spec.linear_normal.clamp = inp.option(2);
        spec.coulomb_spring.stiffness = inp.real(1e2, 1e12) as $t;
        spec.coulomb_spring.friction = inp.real(0.0, 10.0) as $t;
        spec.coulomb_spring.damping_fraction = inp.real(0.0, 0.99) as $t;
        let spec_ok = inp.in_domain;

        let nulls = inp.u32();
        let mut prepared: $model = filled(0x3c);
        let mut bad_field: u32 = 0xdead_beef;
        let before = Snapshot::new(vec![bytes_of(&prepared)]);
        let s = unsafe {
            $prep(
                ptr_or_null(&spec, nulls & 1 != 0),
                mut_or_null(&mut prepared, nulls & 2 != 0),
                mut_or_null(&mut bad_field, nulls & 4 != 0),
            )
        };
        before.check(stringify!($prep), s, vec![bytes_of(&prepared)]);
        if s == Status::Ok {
            assert_eq!(bad_field, 0xdead_beef, "bad_field written on success");
        } else if nulls & 4 == 0 {
            assert!(bad_field < 100, "bad_field {bad_field} is no field code");
        }

        // Which model to evaluate with.
        let good = s == Status::Ok;
        // 0: no check; 1: must be refused; 2: refused unless equal to the
        // prepared model.
        let mut must_refuse = 0;
        let model: $model = match inp.u8() % 8 {
            5 if good => {
                // The prepared header (tag, version, law codes, seal) on
                // zeroed storage.
                let mut m: $model = filled(0);
                m.opaque[..4].copy_from_slice(&prepared.opaque[..4]);
                must_refuse = 2;
                m
            }
            6 if good => {
                // One changed bit in the header or in a non-zero word.
                let mut m = prepared;
                let k = usize::from(inp.u8()) % DC_MODEL_WORDS;
                let bit = inp.u8() % 64;
                m.opaque[k] ^= 1 << bit;
                if k < 4 {
                    must_refuse = 1;
                }
                m
            }
            0..=2 if good => prepared,
            3 => {
                let mut m: $model = filled(0);
                for w in m.opaque.iter_mut() {
                    *w = inp.u64();
                }
                if inp.one_in(2) {
                    m.opaque[0] = (m.opaque[0] & !0xffff_ffff) | $magic;
                }
                m
            }
            4 => {
                let mut m: $model = filled(0);
                m.opaque = $other_words();
                m
            }
            _ => filled(0),
        };
        let trusted = good && bytes_of(&model) == bytes_of(&prepared);
        if must_refuse == 1 || (must_refuse == 2 && !trusted) {
            let mut r: $t = 0.0;
            let s = unsafe { $range(&model, &mut r) };
            assert_eq!(s, Status::ErrNotPrepared, "a changed model accepted");
        }

        // range
        let mut range: $t = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&range)]);
        let s = unsafe {
            $range(
                ptr_or_null(&model, nulls & 8 != 0),
                mut_or_null(&mut range, nulls & 16 != 0),
            )
        };
        before.check(stringify!($range), s, vec![bytes_of(&range)]);

        // A contact, two particles, a wall, a history, a time step.
        let radius = inp.real(1e-6, 1.0);
        let pi = Particle::<$t> {
            position: v3!($t, inp.vector(10.0)),
            velocity: v3!($t, inp.vector(1e3)),
            angular_velocity: v3!($t, inp.vector(1e3 / radius.abs().max(1e-6))),
            radius: radius as $t,
            mass: inp.real(1e-15, 1e5) as $t,
        };
        let mut pj = pi;
        let d = inp.vector(2.0 * radius.abs().min(1.0));
        pj.position = pi.position + v3!($t, d);
        pj.radius = inp.real(1e-6, 1.0) as $t;
        pj.velocity = v3!($t, inp.vector(1e3));
        let wall = Wall::<$t> {
            point: pj.position,
            normal: v3!($t, inp.vector(1.0)),
            velocity: v3!($t, inp.vector(1e3)),
        };
        let n = inp.vector(1.0);
        let c = Contact::<$t> {
            overlap: (inp.real(1e-15, 0.5) * radius * if inp.one_in(3) { -1.0 } else { 1.0 }) as $t,
            normal: v3!($t, n),
            approach_rate: inp.real(0.0, 1e3) as $t,
            tangential_velocity: v3!($t, inp.vector(1e3)),
            relative_rotation: v3!($t, inp.vector(1e3)),
            effective_radius: inp.real(1e-6, 1.0) as $t,
            effective_mass: inp.real(1e-15, 1e5) as $t,
            lever_i: inp.real(1e-6, 1.0) as $t,
            lever_j: inp.real(1e-6, 1.0) as $t,
        };
        let h0 = ContactHistory::<$t> {
            tangential: v3!($t, inp.vector(1e-3)),
            rolling: v3!($t, inp.vector(1e-3)),
            normal: [0.0, 0.0],
        };
        // A normal-law state the kernel did not produce (e.g. a Thornton-Ning
        // maximal overlap with no plastic state): accepted if finite, but
        // not required to give finite forces (see docs/DOMAIN.md).
        let mut h0 = h0;
        if inp.one_in(4) {
            h0.normal = [inp.real(0.0, 1e-3) as $t, inp.real(0.0, 1e-3) as $t];
            inp.in_domain = false;
        }
        let dt = inp.real(0.0, 1e-3) as $t;
        let in_domain = inp.in_domain;

        for which in 0..3 {
            let mut h = h0;
            let mut out: ContactForces<$t> = filled(0x5a);
            let before = Snapshot::new(vec![bytes_of(&h), bytes_of(&out)]);
            let m = ptr_or_null(&model, nulls & (32 << which) != 0);
            let hp = mut_or_null(&mut h, nulls & (256 << which) != 0);
            let op = mut_or_null(&mut out, nulls & (2048 << which) != 0);
            let a = ptr_or_null(&pi, nulls & (16384 << which) != 0);
            let s = unsafe {
                match which {
                    0 => $eval(m, ptr_or_null(&c, nulls & (1 << 20) != 0), dt, hp, op),
                    1 => $pair(m, a, ptr_or_null(&pj, nulls & (1 << 21) != 0), dt, hp, op),
                    _ => $wall(m, a, ptr_or_null(&wall, nulls & (1 << 22) != 0), dt, hp, op),
                }
            };
            before.check(stringify!($eval), s, vec![bytes_of(&h), bytes_of(&out)]);
            if s == Status::Ok && trusted && in_domain && spec_ok {
                assert!(
                    finite!(
                        out.force,
                        out.torque_i,
                        out.torque_j,
                        out.normal_force,
                        h.tangential
                    ),
                    "non-finite output {out:?} {h:?} on in-domain input"
                );
            }
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run!(
            f64,
            ModelF64,
            f32_model_words,
            MAGIC_F64,
            dc_model_prepare,
            dc_model_range,
            dc_model_evaluate,
            dc_model_evaluate_pair,
            dc_model_evaluate_wall,
            inp
        );
    } else {
        run!(
            f32,
            ModelF32,
            f64_model_words,
            MAGIC_F32,
            dc_model_prepare_f32,
            dc_model_range_f32,
            dc_model_evaluate_f32,
            dc_model_evaluate_pair_f32,
            dc_model_evaluate_wall_f32,
            inp
        );
    }
});
