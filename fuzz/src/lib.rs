//! Decoding fuzzer bytes into C ABI arguments, and the checks every target
//! makes.
//!
//! Every number is drawn either from the documented domain (so that the
//! interesting, accepted paths are reached) or as a hostile value (any bit
//! pattern, NaN, infinities, zero, negative, subnormal, huge). Pointers are
//! NULL or point to a local. Whenever a call returns a status other than
//! `DC_STATUS_OK`, every output and in/out argument must be byte for byte
//! as it was ([`Snapshot`]); a status must be one of the documented values;
//! an accepted call on in-domain input must give finite outputs.

use demcontact_ffi::Status;

/// Reads the fuzzer's bytes; past the end it yields zeros.
pub struct Input<'a> {
    data: &'a [u8],
    /// Cleared by any hostile draw: outputs of an accepted call are then
    /// not required to be finite.
    pub in_domain: bool,
}

impl<'a> Input<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self {
            data,
            in_domain: true,
        }
    }

    pub fn u8(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    pub fn u64(&mut self) -> u64 {
        u64::from(self.u32()) | (u64::from(self.u32()) << 32)
    }

    /// A byte buffer of `n` bytes.
    pub fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.u8()).collect()
    }

    /// True with probability about `1/k`.
    pub fn one_in(&mut self, k: u8) -> bool {
        self.u8().is_multiple_of(k)
    }

    /// A length in `0..=max`, sometimes the given `preferred` one.
    pub fn len(&mut self, max: usize, preferred: usize) -> usize {
        if self.one_in(4) {
            usize::from(self.u8()) % (max + 1)
        } else {
            preferred
        }
    }

    /// An option constant: mostly one of `0..count`, sometimes any `u32`.
    pub fn option(&mut self, count: u32) -> u32 {
        if self.one_in(8) {
            self.in_domain = false;
            self.u32()
        } else {
            self.u32() % count.max(1)
        }
    }

    /// An `f64`: log-uniform in `[lo, hi]` (`lo > 0`) or exactly `lo` or
    /// `hi`, or one time in eight a hostile value.
    pub fn real(&mut self, lo: f64, hi: f64) -> f64 {
        match self.u8() % 16 {
            0 | 1 => self.hostile(),
            2 => lo,
            3 => hi,
            _ => {
                let t = f64::from(self.u32()) / f64::from(u32::MAX);
                if lo > 0.0 {
                    (lo.ln() + t * (hi.ln() - lo.ln())).exp().clamp(lo, hi)
                } else {
                    lo + t * (hi - lo)
                }
            }
        }
    }

    /// A value no documented domain should silently accept as ordinary.
    pub fn hostile(&mut self) -> f64 {
        self.in_domain = false;
        match self.u8() % 12 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => -1.0,
            6 => f64::MAX,
            7 => -f64::MAX,
            8 => f64::MIN_POSITIVE / 4.0,
            9 => 1e-300,
            10 => 1e300,
            _ => f64::from_bits(self.u64()),
        }
    }

    /// A vector with components in `[-hi, hi]` (zero one time in four).
    pub fn vector(&mut self, hi: f64) -> [f64; 3] {
        let mut v = [0.0; 3];
        for c in &mut v {
            if !self.one_in(4) {
                let s = if self.one_in(2) { -1.0 } else { 1.0 };
                *c = s * self.real(hi * 1e-12, hi);
            }
        }
        v
    }
}

/// The bytes of a value, to compare before and after a call.
pub fn bytes_of<T>(v: &T) -> Vec<u8> {
    // SAFETY: every value compared here is a plain #[repr(C)] struct or
    // number array, initialised by the target (fully, padding included:
    // each starts from zeroed or filled memory).
    unsafe { core::slice::from_raw_parts((v as *const T).cast::<u8>(), size_of::<T>()).to_vec() }
}

/// Byte images of the outputs of one call, taken before it.
pub struct Snapshot(Vec<Vec<u8>>);

impl Snapshot {
    pub fn new(parts: Vec<Vec<u8>>) -> Self {
        Self(parts)
    }

    /// After the call: a documented status, and on error every output as
    /// it was.
    pub fn check(&self, what: &str, status: Status, now: Vec<Vec<u8>>) {
        assert!(
            (status as u32) <= 8,
            "{what}: undocumented status {}",
            status as u32
        );
        if status != Status::Ok {
            for (k, (before, after)) in self.0.iter().zip(&now).enumerate() {
                assert!(
                    before == after,
                    "{what}: output {k} written although status {status:?}"
                );
            }
        }
    }
}

/// Fills a value's bytes with a pattern (so that an unwanted write shows).
pub fn filled<T>(byte: u8) -> T {
    let mut v = core::mem::MaybeUninit::<T>::uninit();
    // SAFETY: T is a plain C struct or number: any byte pattern is a value.
    unsafe {
        core::ptr::write_bytes(v.as_mut_ptr(), byte, 1);
        v.assume_init()
    }
}

/// `p` or NULL.
pub fn ptr_or_null<T>(p: &T, null: bool) -> *const T {
    if null {
        core::ptr::null()
    } else {
        p
    }
}

/// `p` or NULL, mutable.
pub fn mut_or_null<T>(p: &mut T, null: bool) -> *mut T {
    if null {
        core::ptr::null_mut()
    } else {
        p
    }
}

/// `finite!(a, b, ...)`: every expression is finite (numbers and `Vec3`s).
#[macro_export]
macro_rules! finite {
    ($($x:expr),* $(,)?) => {
        true $(&& ($x).is_finite())*
    };
}

/// A model spec with every field of every law the descriptor knows drawn
/// by [`Input::real`] / [`Input::option`] over the documented domain (as
/// the `model` target draws it, in one place for the other targets).
pub fn model_spec<T: demcontact::Real>(inp: &mut Input) -> demcontact_ffi::model::ModelSpec<T> {
    use demcontact_ffi::laws::*;
    use demcontact_ffi::model::*;
    let c = T::c;
    let mut spec = ModelSpec::<T> {
        normal_law: inp.option(DC_NORMAL_HOST + 1),
        tangential_law: inp.option(DC_TANGENTIAL_MINDLIN + 1),
        rolling_law: inp.option(DC_ROLLING_SDS + 1),
        twisting_law: inp.option(DC_TWISTING_MARSHALL + 1),
        adhesion_law: inp.option(DC_ADHESION_LINEAR + 1),
        ..Default::default()
    };
    let modulus = inp.real(1e5, 1e12);
    spec.hertz.effective_modulus = c(modulus);
    spec.hertz.clamp = inp.option(2);
    spec.thornton_ning.effective_modulus = c(modulus);
    spec.thornton_ning.yield_pressure = c(modulus * inp.real(1e-4, 1e-1));
    spec.thornton_ning.max_plastic_overlap = c(inp.real(0.0, 1e-2));
    spec.mindlin.effective_shear_modulus = c(modulus / 2.5);
    spec.mindlin.friction = c(inp.real(0.0, 10.0));
    spec.mindlin.damping_fraction = c(inp.real(0.0, 0.99));
    spec.mindlin.rescale = inp.option(2);
    // The forms, LAMMPS's kt given directly, the dashpot scaled from the
    // normal one (docs/LAWS.md); `rescale` only with the kernel's form.
    spec.mindlin.form = inp.option(DC_MINDLIN_FORM_FORCE_RESCALE + 1);
    if spec.mindlin.form != DC_MINDLIN_FORM_KERNEL {
        spec.mindlin.rescale = 0;
    }
    if inp.u8() % 2 == 1 {
        spec.mindlin.stiffness_per_radius = c(8.0 * modulus / 2.5);
        spec.mindlin.effective_shear_modulus = c(0.0);
    }
    if inp.u8() % 2 == 1 {
        spec.mindlin.damping_scale = c(inp.real(0.0, 50.0));
        spec.mindlin.damping_fraction = c(0.0);
    }
    spec.constant_torque.rolling_friction = c(inp.real(0.0, 0.1));
    spec.constant_torque.dimensionless = inp.option(2);
    spec.constant_torque.regularisation_rate = c(inp.real(0.0, 10.0));
    spec.constant_torque.inertia_factor = c(inp.real(0.0, 1.0));
    spec.epsd.rolling_friction = c(inp.real(0.0, 0.1));
    spec.epsd.normal_stiffness = c(inp.real(1e2, 1e12));
    spec.epsd.damping_fraction = c(inp.real(0.0, 0.99));
    spec.epsd.inertia_factor = c(inp.real(0.0, 6.0));
    spec.rolling_sds.stiffness = c(inp.real(1e-3, 1e9));
    spec.rolling_sds.damping = c(inp.real(0.0, 1e3));
    spec.rolling_sds.friction = c(inp.real(0.0, 1.0));
    spec.twisting_sds.stiffness = c(inp.real(1e-9, 1e3));
    spec.twisting_sds.damping = c(inp.real(0.0, 1.0));
    spec.twisting_sds.friction = c(inp.real(0.0, 1e-2));
    spec.twisting_marshall.reserved = inp.option(1);
    spec.linear_adhesion.max_force = c(inp.real(0.0, 1.0));
    spec.linear_adhesion.stiffness = c(inp.real(1e-3, 1e6));
    spec.linear_adhesion.cutoff = c(inp.real(1e-9, 1e-2));
    spec.linear_adhesion.from_cutoff = inp.option(2);
    spec.linear_normal.stiffness = c(inp.real(1e2, 1e12));
    spec.linear_normal.damping_fraction = c(inp.real(0.0, 0.99));
    spec.linear_normal.clamp = inp.option(2);
    spec.coulomb_spring.stiffness = c(inp.real(1e2, 1e12));
    spec.coulomb_spring.friction = c(inp.real(0.0, 10.0));
    spec.coulomb_spring.damping_fraction = c(inp.real(0.0, 0.99));
    // The damping forms (LAMMPS models included) and the kinematics
    // option: each drawn over its codes, the parameter over a domain every
    // form of that code accepts.
    const HERTZ_FORMS: [u32; 8] = [
        DC_HERTZ_DAMPING_NONE,
        DC_HERTZ_DAMPING_CRITICAL_FRACTION,
        DC_HERTZ_DAMPING_TSUJI,
        DC_HERTZ_DAMPING_VELOCITY,
        DC_HERTZ_DAMPING_MASS_VELOCITY,
        DC_HERTZ_DAMPING_VISCOELASTIC,
        DC_HERTZ_DAMPING_LAMMPS_TSUJI,
        DC_HERTZ_DAMPING_COEFF_RESTITUTION,
    ];
    let k = inp.option(HERTZ_FORMS.len() as u32);
    spec.hertz.damping_form = HERTZ_FORMS.get(k as usize).copied().unwrap_or(k);
    spec.hertz.damping_parameter = c(inp.real(1e-3, 0.99));
    spec.linear_normal.damping_form = inp.option(DC_LINEAR_DAMPING_COEFF_RESTITUTION + 1);
    spec.linear_normal.damping_parameter = c(inp.real(1e-3, 0.99));
    spec.coulomb_spring.damping_form = inp.option(DC_TANGENTIAL_DAMPING_NORMAL_SCALED + 1);
    spec.coulomb_spring.damping_scale = c(inp.real(0.0, 10.0));
    spec.kinematics = inp.option(DC_KINEMATICS_RADIUS + 1);
    spec.host_normal.damping_fraction = c(inp.real(0.0, 0.99));
    spec.host_normal.clamp = inp.option(2);
    spec
}

/// The data of `v`, or NULL when `null` or when `v` is empty.
pub fn slice_or_null<T>(v: &[T], null: bool) -> *const T {
    if null || v.is_empty() {
        core::ptr::null()
    } else {
        v.as_ptr()
    }
}

/// The same value: equal bytes, or equal but for the payload or sign of
/// NaNs (two code paths may produce different NaN bit patterns; the
/// shortest round-trip formatting tells every other pair apart, `-0.0`
/// from `0.0` included).
pub fn same<T: core::fmt::Debug>(a: &T, b: &T) -> bool {
    bytes_of(a) == bytes_of(b) || format!("{a:?}") == format!("{b:?}")
}

/// The `N` 64-bit words of an opaque C storage (`dc_model`, `dc_ts_params`,
/// `dc_ts_state` and their `_f32` twins: `#[repr(C)]` around `[u64; N]`),
/// for a target generic over the precision, which sees only `T::Model` etc.
pub fn words<S: Copy, const N: usize>(s: &S) -> [u64; N] {
    assert_eq!(core::mem::size_of::<S>(), core::mem::size_of::<[u64; N]>());
    // SAFETY: `S` is `N` words (size checked above); the read is unaligned.
    unsafe { core::ptr::read_unaligned((s as *const S).cast()) }
}

/// The opaque C storage `S` whose words are `w` (see [`words`]).
pub fn from_words<S: Copy, const N: usize>(w: [u64; N]) -> S {
    assert_eq!(core::mem::size_of::<S>(), core::mem::size_of::<[u64; N]>());
    let mut s: S = filled(0);
    // SAFETY: `S` is `N` words (size checked above), any pattern a value.
    unsafe { core::ptr::write_unaligned((&mut s as *mut S).cast(), w) };
    s
}

/// The bytes of a slice's elements, in order (for [`Snapshot`]).
pub fn slice_bytes<T>(v: &[T]) -> Vec<u8> {
    v.iter().flat_map(bytes_of).collect()
}

/// The fields of a Voronoi cell (`dc_voronoi_cell`, `dc_voronoi_cell_f32`)
/// in a target generic over the precision (a copy; see [`VoronoiFields`]).
#[derive(Clone, Copy, Debug)]
pub struct CellView<T> {
    pub volume: T,
    pub surface_area: T,
    pub max_vertex_distance: T,
    pub security_distance: T,
    pub dvolume_dposition: demcontact::Vec3<T>,
    pub dvolume_dradius: T,
    pub faces: u32,
    pub complete: u32,
    pub empty: u32,
    pub error_weights: u32,
}

/// The fields of a Voronoi face (`dc_voronoi_face`, `dc_voronoi_face_f32`),
/// a copy.
#[derive(Clone, Copy, Debug)]
pub struct FaceView<T> {
    pub area: T,
    pub distance: T,
    pub centroid: demcontact::Vec3<T>,
    pub normal: demcontact::Vec3<T>,
    pub dvolume_dposition: demcontact::Vec3<T>,
    pub dvolume_dradius: T,
    pub centre_distance: T,
    pub edge_weight: T,
    pub extent: T,
    pub shared: u32,
    pub vertices: u32,
}

/// Field access to the Voronoi C structs of a precision, which
/// `CPrecision` leaves opaque to generic code: views of cells, faces and
/// face entries, and the fields the Voronoi target overwrites.
pub trait VoronoiFields:
    demcontact_ffi::CPrecision<
    VoronoiCell: core::fmt::Debug,
    VoronoiFace: core::fmt::Debug,
    VoronoiFaceEntry: core::fmt::Debug,
>
{
    fn cell_view(c: &Self::VoronoiCell) -> CellView<Self>;
    fn face_view(f: &Self::VoronoiFace) -> FaceView<Self>;
    /// The kind, index and face of a face-list entry.
    fn entry_view(e: &Self::VoronoiFaceEntry) -> (u32, u32, &Self::VoronoiFace);
    fn cell_volume_mut(c: &mut Self::VoronoiCell) -> &mut Self;
    fn cell_error_weights_mut(c: &mut Self::VoronoiCell) -> &mut u32;
    fn face_area_mut(f: &mut Self::VoronoiFace) -> &mut Self;
    fn face_shared_mut(f: &mut Self::VoronoiFace) -> &mut u32;
}

macro_rules! voronoi_fields {
    ($t:ty) => {
        impl VoronoiFields for $t {
            fn cell_view(c: &Self::VoronoiCell) -> CellView<Self> {
                CellView {
                    volume: c.volume,
                    surface_area: c.surface_area,
                    max_vertex_distance: c.max_vertex_distance,
                    security_distance: c.security_distance,
                    dvolume_dposition: c.dvolume_dposition,
                    dvolume_dradius: c.dvolume_dradius,
                    faces: c.faces,
                    complete: c.complete,
                    empty: c.empty,
                    error_weights: c.error_weights,
                }
            }
            fn face_view(f: &Self::VoronoiFace) -> FaceView<Self> {
                FaceView {
                    area: f.area,
                    distance: f.distance,
                    centroid: f.centroid,
                    normal: f.normal,
                    dvolume_dposition: f.dvolume_dposition,
                    dvolume_dradius: f.dvolume_dradius,
                    centre_distance: f.centre_distance,
                    edge_weight: f.edge_weight,
                    extent: f.extent,
                    shared: f.shared,
                    vertices: f.vertices,
                }
            }
            fn entry_view(e: &Self::VoronoiFaceEntry) -> (u32, u32, &Self::VoronoiFace) {
                (e.kind, e.index, &e.face)
            }
            fn cell_volume_mut(c: &mut Self::VoronoiCell) -> &mut Self {
                &mut c.volume
            }
            fn cell_error_weights_mut(c: &mut Self::VoronoiCell) -> &mut u32 {
                &mut c.error_weights
            }
            fn face_area_mut(f: &mut Self::VoronoiFace) -> &mut Self {
                &mut f.area
            }
            fn face_shared_mut(f: &mut Self::VoronoiFace) -> &mut u32 {
                &mut f.shared
            }
        }
    };
}
voronoi_fields!(f64);
voronoi_fields!(f32);
