//! The `kinematics` option of the model descriptor: every entry point that
//! builds a contact from particles or walls (single pair, single wall, pair
//! batch, wall batch) builds it with the lever arms the model chose, bit for
//! bit as the kernel's `sphere_sphere_with` / `sphere_wall_with`; the
//! default is today's contact lever; an unknown code is refused naming the
//! field.

use demcontact::contact::{ContactForces, ContactHistory, Model};
use demcontact::geometry::{kinematics, sphere_sphere_with, sphere_wall_with, Particle, Wall};
use demcontact::normal::linear::{LinearDamping, LinearSpringDashpot};
use demcontact::tangential::spring::{CoulombSpring, TangentialDamping};
use demcontact::Vec3;
use demcontact_ffi::batch::*;
use demcontact_ffi::model::*;
use demcontact_ffi::Status;

fn spec(kind: u32) -> ModelSpec<f64> {
    ModelSpec {
        normal_law: DC_NORMAL_LINEAR,
        tangential_law: DC_TANGENTIAL_LINEAR_COULOMB,
        linear_normal: LinearNormalSpec {
            stiffness: 1e4,
            damping_form: DC_LINEAR_DAMPING_MASS_VELOCITY,
            damping_parameter: 300.0,
            ..Default::default()
        },
        coulomb_spring: CoulombSpringSpec {
            stiffness: 4e3,
            friction: 0.5,
            damping_form: DC_TANGENTIAL_DAMPING_NORMAL_SCALED,
            damping_scale: 0.5,
            ..Default::default()
        },
        kinematics: kind,
        ..Default::default()
    }
}

fn kernel() -> Model<LinearSpringDashpot<f64>, CoulombSpring<f64>, (), (), ()> {
    Model {
        normal: LinearSpringDashpot::with_damping(1e4, LinearDamping::MassVelocity(300.0), false)
            .unwrap(),
        tangential: CoulombSpring::with_damping(4e3, 0.5, TangentialDamping::NormalScaled(0.5))
            .unwrap(),
        rolling: (),
        twisting: (),
        adhesion: (),
    }
}

fn prepared(kind: u32) -> ModelF64 {
    let mut m = ModelF64 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    // SAFETY: live, aligned locals.
    let s = unsafe { dc_model_prepare(&spec(kind), &mut m, core::ptr::null_mut()) };
    assert_eq!(s, Status::Ok);
    m
}

fn pair() -> (Particle<f64>, Particle<f64>) {
    let a = Particle {
        position: Vec3::new(0.0, 0.0, 0.0),
        velocity: Vec3::new(0.3, 0.1, -0.2),
        angular_velocity: Vec3::new(20.0, -10.0, 35.0),
        radius: 1.2e-3,
        mass: 7e-6,
    };
    let b = Particle {
        position: Vec3::new(1.9e-3, 0.2e-3, 0.1e-3),
        velocity: Vec3::new(-0.2, 0.0, 0.1),
        angular_velocity: Vec3::new(-5.0, 40.0, 0.0),
        radius: 0.8e-3,
        mass: 2e-6,
    };
    (a, b)
}

#[test]
fn every_entry_builds_with_the_models_levers() {
    let (a, b) = pair();
    let wall = Wall::new(
        Vec3::new(0.0, -1.1e-3, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.05, 0.0, 0.0),
    )
    .unwrap();
    let dt = 1e-6;
    let mut lever_forces = None;
    for kind in [
        kinematics::CONTACT_LEVER,
        kinematics::RADIUS_VELOCITY,
        kinematics::RADIUS,
    ] {
        let m = prepared(kind);
        let k = kernel();
        // Two steps, so that the tangential history carries the levers too.
        let (mut hk, mut hc) = (ContactHistory::default(), ContactHistory::default());
        let (mut wk, mut wc) = (ContactHistory::default(), ContactHistory::default());
        let mut out = ContactForces::default();
        let mut wout = ContactForces::default();
        let mut expect = ContactForces::default();
        let mut wexpect = ContactForces::default();
        for _ in 0..2 {
            expect = k.evaluate(&sphere_sphere_with(&a, &b, kind), &mut hk, dt);
            wexpect = k.evaluate(&sphere_wall_with(&a, &wall, kind), &mut wk, dt);
            // SAFETY: live, aligned locals.
            unsafe {
                assert_eq!(
                    dc_model_evaluate_pair(&m, &a, &b, dt, &mut hc, &mut out),
                    Status::Ok
                );
                assert_eq!(
                    dc_model_evaluate_wall(&m, &a, &wall, dt, &mut wc, &mut wout),
                    Status::Ok
                );
            }
        }
        assert_eq!((out, hc), (expect, hk), "pair, kinematics {kind}");
        assert_eq!((wout, wc), (wexpect, wk), "wall, kinematics {kind}");
        // The batches: the same numbers.
        let (pa, va, wa, ra, ma) = (
            [a.position],
            [a.velocity],
            [a.angular_velocity],
            [a.radius],
            [a.mass],
        );
        let (pb, vb, wb, rb, mb) = (
            [b.position],
            [b.velocity],
            [b.angular_velocity],
            [b.radius],
            [b.mass],
        );
        let bi = Bodies {
            position: pa.as_ptr(),
            velocity: va.as_ptr(),
            angular_velocity: wa.as_ptr(),
            radius: ra.as_ptr(),
            mass: ma.as_ptr(),
        };
        let bj = Bodies {
            position: pb.as_ptr(),
            velocity: vb.as_ptr(),
            angular_velocity: wb.as_ptr(),
            radius: rb.as_ptr(),
            mass: mb.as_ptr(),
        };
        let (mut h, mut o) = ([ContactHistory::default()], [ContactForces::default()]);
        let (mut hw, mut ow) = ([ContactHistory::default()], [ContactForces::default()]);
        let mut bad = 0usize;
        for _ in 0..2 {
            // SAFETY: arrays of one element, live and aligned.
            unsafe {
                assert_eq!(
                    dc_model_evaluate_pairs(
                        &m,
                        &bi,
                        &bj,
                        1,
                        dt,
                        h.as_mut_ptr(),
                        o.as_mut_ptr(),
                        &mut bad
                    ),
                    Status::Ok
                );
                assert_eq!(
                    dc_model_evaluate_walls(
                        &m,
                        &bi,
                        &wall,
                        1,
                        1,
                        dt,
                        hw.as_mut_ptr(),
                        ow.as_mut_ptr(),
                        &mut bad
                    ),
                    Status::Ok
                );
            }
        }
        assert_eq!((o[0], h[0]), (expect, hk), "pairs, kinematics {kind}");
        assert_eq!((ow[0], hw[0]), (wexpect, wk), "walls, kinematics {kind}");
        // The options change the result (the spheres spin): each differs
        // from the default.
        match lever_forces {
            None => lever_forces = Some((out, wout)),
            Some((p, w)) => {
                assert_ne!(
                    out.tangential_force, p.tangential_force,
                    "kinematics {kind}"
                );
                assert_ne!(wout.torque_i, w.torque_i, "kinematics {kind}");
            }
        }
    }
}

#[test]
fn unknown_kinematics_is_refused() {
    let mut m = ModelF64 {
        opaque: [0; demcontact_ffi::model::DC_MODEL_WORDS],
    };
    let mut bad = 0;
    // SAFETY: live, aligned locals.
    let s = unsafe { dc_model_prepare(&spec(3), &mut m, &mut bad) };
    assert_eq!(s, Status::ErrUnknownOption);
    assert_eq!(bad, DC_FIELD_KINEMATICS);
    assert_eq!(m.opaque, [0; demcontact_ffi::model::DC_MODEL_WORDS]);
    // A prepared model whose code was changed afterwards fails its check.
    let mut m = prepared(kinematics::RADIUS);
    let (a, b) = pair();
    let (mut h, mut out) = (ContactHistory::default(), ContactForces::default());
    for w in m.opaque.iter_mut().take(4).skip(3) {
        *w ^= 0x7;
    }
    // SAFETY: live, aligned locals.
    let s = unsafe { dc_model_evaluate_pair(&m, &a, &b, 1e-6, &mut h, &mut out) };
    assert_eq!(s, Status::ErrNotPrepared);
    assert_eq!(out, ContactForces::default());
}
