//! The hand-written C floors (`c/floor.c`), declared for Rust.
//!
//! The types mirror the kernel's C ABI layouts, so the floors read the very
//! arrays the batch entry points read: [`Bodies`] is `dc_bodies`, the
//! histories and outputs are the kernel's `ContactHistory` / `ContactForces`.

use demcontact::contact::{ContactForces, ContactHistory};
use demcontact_ffi::batch::Bodies;

/// The prepared constants of every law, as `floor_params_f64` /
/// `floor_params_f32` in `c/floor.h` (the kernel's precomputed fields).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FloorParams<T> {
    /// Linear spring-dashpot: `k_n` (N/m).
    pub lin_k: T,
    /// Linear: `2 zeta sqrt(k_n)`.
    pub lin_df: T,
    /// Coulomb spring: `k_t` (N/m).
    pub cs_k: T,
    /// Coulomb spring: `1 / k_t`.
    pub cs_k_inv: T,
    /// Coulomb spring: `mu`.
    pub cs_mu: T,
    /// Coulomb spring: `2 zeta_t sqrt(k_t)`.
    pub cs_df: T,
    /// Hertz: `(4/3) E*` (Pa).
    pub hz_sf: T,
    /// Hertz: damping factor.
    pub hz_df: T,
    /// Mindlin: `8 G*` (Pa).
    pub md_sf: T,
    /// Mindlin: damping factor.
    pub md_df: T,
    /// Mindlin: `mu`.
    pub md_mu: T,
    /// EPSD: `mu_r'`.
    pub ep_mu: T,
    /// EPSD: `2.25 k_n mu_r'^2`.
    pub ep_sf: T,
    /// EPSD: damping factor.
    pub ep_df: T,
    /// Thornton-Ning: `E*` (Pa).
    pub tn_e: T,
    /// Thornton-Ning: yield strain.
    pub tn_ys: T,
    /// Thornton-Ning: yield force factor.
    pub tn_yff: T,
    /// Thornton-Ning: `pi p_y`.
    pub tn_pf: T,
    /// Thornton-Ning: `(4/3) E*`.
    pub tn_sf: T,
    /// Thornton-Ning: maximal plastic overlap (m).
    pub tn_max: T,
    /// Linear: clamp flag.
    pub lin_clamp: u32,
    /// Hertz: clamp flag.
    pub hz_clamp: u32,
    /// Mindlin: rescale flag.
    pub md_rescale: u32,
    /// Padding.
    pub pad: u32,
}

/// A floor: `(params, i, j, n, dt, histories, out) -> n` (or, checked, the
/// index of the first contact with a bad input).
pub type FloorFn<T> = unsafe extern "C" fn(
    *const FloorParams<T>,
    *const Bodies<T>,
    *const Bodies<T>,
    usize,
    T,
    *mut ContactHistory<T>,
    *mut ContactForces<T>,
) -> usize;

macro_rules! floors {
    ($t:ty: $($name:ident),* $(,)?) => {
        extern "C" {
            $(
                /// A hand-written floor (see `c/floor.c`).
                pub fn $name(
                    p: *const FloorParams<$t>,
                    i: *const Bodies<$t>,
                    j: *const Bodies<$t>,
                    n: usize,
                    dt: $t,
                    h: *mut ContactHistory<$t>,
                    out: *mut ContactForces<$t>,
                ) -> usize;
            )*
        }
    };
}

floors!(f64: floor_hertz_f64, floor_hertz_f64_checked, floor_linear_coulomb_f64, floor_hertz_mindlin_f64,
    floor_hertz_mindlin_rolling_f64, floor_thornton_ning_mindlin_f64,
    floor_linear_coulomb_f64_checked, floor_hertz_mindlin_f64_checked,
    floor_hertz_mindlin_rolling_f64_checked, floor_thornton_ning_mindlin_f64_checked);
floors!(f32: floor_hertz_f32, floor_hertz_f32_checked, floor_linear_coulomb_f32, floor_hertz_mindlin_f32,
    floor_hertz_mindlin_rolling_f32, floor_thornton_ning_mindlin_f32,
    floor_linear_coulomb_f32_checked, floor_hertz_mindlin_f32_checked,
    floor_hertz_mindlin_rolling_f32_checked, floor_thornton_ning_mindlin_f32_checked);
