//! `dc_contact_sphere_sphere`, `dc_contact_sphere_wall` and their `_f32`
//! twins on decoded particles and walls (any numbers, NULL pointers).
#![no_main]

use demcontact_ffi::geometry::*;
use demcontact::geometry::{Contact, Particle, Wall};
use demcontact::Vec3;
use demcontact_fuzz::*;
use libfuzzer_sys::fuzz_target;

macro_rules! particle {
    ($t:ty, $inp:expr) => {{
        let v = |a: [f64; 3]| Vec3::new(a[0] as $t, a[1] as $t, a[2] as $t);
        let radius = $inp.real(1e-6, 1.0);
        Particle::<$t> {
            position: v($inp.vector(10.0)),
            velocity: v($inp.vector(1e3)),
            angular_velocity: v($inp.vector(1e3 / radius.abs().max(1e-6))),
            radius: radius as $t,
            mass: $inp.real(1e-15, 1e5) as $t,
        }
    }};
}

macro_rules! run {
    ($t:ty, $pair:ident, $wall:ident, $inp:expr) => {{
        let i = particle!($t, $inp);
        let j = particle!($t, $inp);
        let n = $inp.vector(1.0);
        let w = Wall::<$t> {
            point: Vec3::new(j.position.x, j.position.y, j.position.z),
            normal: Vec3::new(n[0] as $t, n[1] as $t, n[2] as $t),
            velocity: j.velocity,
        };
        let nulls = $inp.u8();
        let mut out: Contact<$t> = filled(0xa5);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe {
            $pair(
                ptr_or_null(&i, nulls & 1 != 0),
                ptr_or_null(&j, nulls & 2 != 0),
                mut_or_null(&mut out, nulls & 4 != 0),
            )
        };
        before.check(stringify!($pair), s, vec![bytes_of(&out)]);
        if s == demcontact_ffi::Status::Ok && $inp.in_domain {
            assert!(finite!(
                out.overlap,
                out.normal,
                out.approach_rate,
                out.tangential_velocity
            ));
        }
        let mut out: Contact<$t> = filled(0x5a);
        let before = Snapshot::new(vec![bytes_of(&out)]);
        let s = unsafe {
            $wall(
                ptr_or_null(&i, nulls & 8 != 0),
                ptr_or_null(&w, nulls & 16 != 0),
                mut_or_null(&mut out, nulls & 32 != 0),
            )
        };
        before.check(stringify!($wall), s, vec![bytes_of(&out)]);
        if s == demcontact_ffi::Status::Ok && $inp.in_domain {
            assert!(finite!(
                out.overlap,
                out.normal,
                out.approach_rate,
                out.tangential_velocity
            ));
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    if inp.one_in(2) {
        run!(f64, dc_contact_sphere_sphere, dc_contact_sphere_wall, inp);
    } else {
        run!(
            f32,
            dc_contact_sphere_sphere_f32,
            dc_contact_sphere_wall_f32,
            inp
        );
    }
});
