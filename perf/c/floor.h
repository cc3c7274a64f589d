/* Hand-written floors of the kernel's batch paths (see floor.c).
 *
 * Layouts match the kernel's C ABI: `floor_bodies` is `dc_bodies`, `floor_history`
 * is `dc_history`, `floor_forces` is `dc_forces` (and their f32 twins).
 * Every floor evaluates contacts 0..n-1 and returns n; the `_checked`
 * variants first apply the kernel's per-contact input checks (every number
 * finite, radii and masses > 0, history finite) and return the index of the
 * first failing contact, leaving it and the rest untouched.
 */
#ifndef DEMCONTACT_PERF_FLOOR_H
#define DEMCONTACT_PERF_FLOOR_H
#include <stddef.h>
#include <stdint.h>

#define FLOOR_DECLARE(REAL, S)                                                          \
    typedef struct { REAL x, y, z; } floor_vec3##S;                                    \
    typedef struct {                                                                   \
        const floor_vec3##S *position, *velocity, *angular_velocity;                   \
        const REAL *radius, *mass;                                                     \
    } floor_bodies##S;                                                                 \
    typedef struct {                                                                   \
        floor_vec3##S tangential, rolling;                                             \
        REAL normal[2], twisting, contact_radius;                                      \
    } floor_history##S;                                                                \
    /* The floors write the forces and torques; the host outputs after       */       \
    /* `normal_force` (rolling torque, magnitude, energy, flags) are left 0: */       \
    /* a floor does less than the kernel, never more.                        */       \
    typedef struct {                                                                   \
        floor_vec3##S force, torque_i, torque_j, tangential_force;                     \
        REAL normal_force;                                                             \
        floor_vec3##S rolling_torque;                                                  \
        REAL tangential_magnitude, elastic_energy;                                     \
        uint32_t flags, reserved;                                                      \
    } floor_forces##S;                                                                 \
    /* The prepared constants of every law (the kernel's precomputed fields). */       \
    typedef struct {                                                                   \
        REAL lin_k, lin_df;                     /* linear: k_n, 2 zeta sqrt(k_n) */     \
        REAL cs_k, cs_k_inv, cs_mu, cs_df;      /* Coulomb spring */                    \
        REAL hz_sf, hz_df;                      /* Hertz: 4/3 E*, damping factor */      \
        REAL md_sf, md_df, md_mu;               /* Mindlin: 8 G*, damping, mu */         \
        REAL ep_mu, ep_sf, ep_df;               /* EPSD rolling */                      \
        REAL tn_e, tn_ys, tn_yff, tn_pf, tn_sf, tn_max; /* Thornton-Ning */             \
        uint32_t lin_clamp, hz_clamp, md_rescale, pad;                                 \
    } floor_params##S;                                                                 \
    typedef size_t (*floor_fn##S)(const floor_params##S *, const floor_bodies##S *,    \
                                  const floor_bodies##S *, size_t, REAL,               \
                                  floor_history##S *, floor_forces##S *);

FLOOR_DECLARE(double, _f64)
FLOOR_DECLARE(float, _f32)

#define FLOOR_PROTOS(REAL, S, C)                                                         \
    size_t floor_hertz##S##C(const floor_params##S *, const floor_bodies##S *,           \
        const floor_bodies##S *, size_t, REAL, floor_history##S *, floor_forces##S *);    \
    size_t floor_linear_coulomb##S##C(const floor_params##S *, const floor_bodies##S *,  \
        const floor_bodies##S *, size_t, REAL, floor_history##S *, floor_forces##S *);    \
    size_t floor_hertz_mindlin##S##C(const floor_params##S *, const floor_bodies##S *,   \
        const floor_bodies##S *, size_t, REAL, floor_history##S *, floor_forces##S *);    \
    size_t floor_hertz_mindlin_rolling##S##C(const floor_params##S *,                    \
        const floor_bodies##S *, const floor_bodies##S *, size_t, REAL,                  \
        floor_history##S *, floor_forces##S *);                                          \
    size_t floor_thornton_ning_mindlin##S##C(const floor_params##S *,                    \
        const floor_bodies##S *, const floor_bodies##S *, size_t, REAL,                  \
        floor_history##S *, floor_forces##S *);

FLOOR_PROTOS(double, _f64, )
FLOOR_PROTOS(float, _f32, )
FLOOR_PROTOS(double, _f64, _checked)
FLOOR_PROTOS(float, _f32, _checked)

#endif
