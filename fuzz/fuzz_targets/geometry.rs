//! `dc_contact_sphere_sphere`, `dc_contact_sphere_wall` and their `_f32`
//! twins on decoded particles and walls (any numbers, NULL pointers): one
//! generic body, reaching the exports of each precision through
//! `CPrecision`.
#![no_main]

use demcontact::geometry::{Contact, Particle, Wall};
use demcontact::Vec3;
use demcontact_ffi::{CPrecision, Status};
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

/// A decoded particle (radius 1e-6 to 1 m in the domain).
fn particle<T: CPrecision>(inp: &mut Input) -> Particle<T> {
    let v = |a: [f64; 3]| Vec3::new(T::c(a[0]), T::c(a[1]), T::c(a[2]));
    let radius = inp.real(1e-6, 1.0);
    Particle::<T> {
        position: v(inp.vector(10.0)),
        velocity: v(inp.vector(1e3)),
        angular_velocity: v(inp.vector(1e3 / radius.abs().max(1e-6))),
        radius: T::c(radius),
        mass: T::c(inp.real(1e-15, 1e5)),
    }
}

/// Finite kinematics on success in the domain.
fn check_contact<T: CPrecision>(inp: &Input, s: Status, out: &Contact<T>) {
    if s == Status::Ok && inp.in_domain {
        assert!(finite!(
            out.overlap,
            out.normal,
            out.approach_rate,
            out.tangential_velocity
        ));
    }
}

fn run<T: CPrecision>(inp: &mut Input) {
    let i = particle::<T>(inp);
    let j = particle::<T>(inp);
    let n = inp.vector(1.0);
    let w = Wall::<T> {
        point: Vec3::new(j.position.x, j.position.y, j.position.z),
        normal: Vec3::new(T::c(n[0]), T::c(n[1]), T::c(n[2])),
        velocity: j.velocity,
    };
    let nulls = inp.u8();
    let mut out: Contact<T> = filled(0xa5);
    let before = Snapshot::new(vec![bytes_of(&out)]);
    // SAFETY: each pointer is NULL or comes from a reference.
    let s = unsafe {
        T::dc_contact_sphere_sphere(
            ptr_or_null(&i, nulls & 1 != 0),
            ptr_or_null(&j, nulls & 2 != 0),
            mut_or_null(&mut out, nulls & 4 != 0),
        )
    };
    before.check("dc_contact_sphere_sphere", s, vec![bytes_of(&out)]);
    check_contact(inp, s, &out);
    let mut out: Contact<T> = filled(0x5a);
    let before = Snapshot::new(vec![bytes_of(&out)]);
    // SAFETY: each pointer is NULL or comes from a reference.
    let s = unsafe {
        T::dc_contact_sphere_wall(
            ptr_or_null(&i, nulls & 8 != 0),
            ptr_or_null(&w, nulls & 16 != 0),
            mut_or_null(&mut out, nulls & 32 != 0),
        )
    };
    before.check("dc_contact_sphere_wall", s, vec![bytes_of(&out)]);
    check_contact(inp, s, &out);
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run::<f64>(&mut inp);
    } else {
        run::<f32>(&mut inp);
    }
});
