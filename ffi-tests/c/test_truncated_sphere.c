/*
 * Hydrostatic loading of one particle with the extended truncated-sphere
 * model (Persson2015), through the public header only, for the four parameter
 * sets of Persson2015's Table 1, in double and single precision.
 *
 * Six contacts at distance r, a cubic Voronoi cell of side 2 r (volume
 * 8 r^3, face area 4 r^2), engineering strain 1 - r / R_p0 from 0 to 30 %.
 * Checks: the docs/REFERENCES.md T check values, equal and finite non-negative forces,
 * a monotone curve, the regime switches where the closed forms put them
 * (V1, X_c at r_c, the face cap near r_m, V2), float within 1e-4 of double
 * (plus the float resolution of r near first contact), the pair step, and
 * the capacity error leaving outputs untouched.
 */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "demcontact.h"

#define STEPS 3000
#define MAX_STRAIN 0.3

typedef struct {
    const char *name;
    double radius, hardness, bulk_modulus, porosity;
} row;

static const row table1[4] = {
    {"MCC (P)", 0.469e-3, 97.9e6, 6.25e9, 0.105},
    {"MCC (NP)", 0.469e-3, 97.9e6, 6.25e9, 0.0},
    {"MCC/LAC (P)", 0.522e-3, 53.1e6, 4.17e9, 0.179},
    {"MCC/LAC (NP)", 0.522e-3, 53.1e6, 4.17e9, 0.0},
};

static void check_row(const row *w) {
    dc_ts_spec spec;
    dc_ts_spec_f32 spec32;
    dc_ts_params params;
    dc_ts_params_f32 params32;
    dc_ts_derived d;
    dc_ts_state state;
    dc_ts_state_f32 state32;
    const uint64_t ids[6] = {10, 11, 12, 13, 14, 15};
    double last_force = -1.0;
    int k_v1 = -1, k_c = -1, k_face = -1, k_v2 = -1, i, c;
    const double h = MAX_STRAIN / STEPS;

    memset(&spec, 0, sizeof spec);
    spec.radius = w->radius;
    spec.porosity = w->porosity;
    spec.hardness = w->hardness;
    spec.bulk_modulus = w->bulk_modulus;
    spec.alpha = DC_TS_SEED_ALPHA;
    spec.beta = DC_TS_SEED_BETA;
    spec.voronoi = DC_TS_VORONOI_ON;
    spec.single_contact = DC_TS_SINGLE_CONTACT_INITIAL;
    spec32.radius = (float)spec.radius;
    spec32.porosity = (float)spec.porosity;
    spec32.hardness = (float)spec.hardness;
    spec32.bulk_modulus = (float)spec.bulk_modulus;
    spec32.alpha = (float)spec.alpha;
    spec32.beta = (float)spec.beta;
    spec32.voronoi = spec.voronoi;
    spec32.single_contact = spec.single_contact;

    CHECK_STATUS(dc_ts_prepare(&spec, &params), DC_STATUS_OK);
    CHECK_STATUS(dc_ts_prepare_f32(&spec32, &params32), DC_STATUS_OK);
    CHECK_STATUS(dc_ts_derived_values(&params, &d), DC_STATUS_OK);
    CHECK_STATUS(dc_ts_state_reset(&state), DC_STATUS_OK);
    CHECK_STATUS(dc_ts_state_reset_f32(&state32), DC_STATUS_OK);

    /* docs/REFERENCES.md T check values (MCC rows). */
    if (w->radius == 0.469e-3) {
        CHECK_CLOSE(d.v1 / d.solid_volume, 1.109648, 5e-7);
        CHECK_CLOSE(d.v2 / d.solid_volume, 0.953008, 5e-7);
        if (w->porosity > 0.0) {
            CHECK_CLOSE(d.lambda, 0.1154297, 5e-7);
            CHECK_CLOSE(d.x_c, 1.952207, 5e-7);
            CHECK(fabs(d.xi - 0.01482) < 5e-6);
        } else {
            CHECK_CLOSE(d.lambda, 0.015664, 1e-6);
            CHECK_CLOSE(d.x_c, 1.977828, 5e-7);
        }
    }
    /* r_c closed form: R_p0 (2 / (15 + 3 lambda - 8 sqrt 2))^(1/3). */
    CHECK_CLOSE(d.r_c, w->radius * cbrt(2.0 / (15.0 + 3.0 * d.lambda - 8.0 * sqrt(2.0))), 1e-14);

    for (i = 0; i <= STEPS; i++) {
        const double strain = MAX_STRAIN * i / STEPS;
        const double r = w->radius * (1.0 - strain);
        double dist[6], faces[6], forces[6];
        float dist32[6], faces32[6], forces32[6];
        dc_ts_output out;
        dc_ts_output_f32 out32;
        double floor32;
        for (c = 0; c < 6; c++) {
            dist[c] = r;
            faces[c] = 4.0 * r * r;
            dist32[c] = (float)r;
            faces32[c] = (float)faces[c];
        }
        CHECK_STATUS(dc_ts_particle_pass(&params, &state, dist, 6, ids, 6, faces, 6, 8.0 * r * r * r,
                                         forces, 6, NULL, 0, &out),
                     DC_STATUS_OK);
        CHECK_STATUS(dc_ts_particle_pass_f32(&params32, &state32, dist32, 6, ids, 6, faces32, 6,
                                             (float)(8.0 * r * r * r), forces32, 6, NULL, 0, &out32),
                     DC_STATUS_OK);
        for (c = 1; c < 6; c++) {
            CHECK(forces[c] == forces[0]);
        }
        CHECK(isfinite(forces[0]) && forces[0] >= 0.0);
        if (i == 0) {
            CHECK(forces[0] == 0.0);
        } else {
            CHECK(forces[0] > last_force);
        }
        last_force = forces[0];
        /* float: 1e-4 relative, plus the force of one rounding of r to float
         * (2^-24 r), which dominates near first contact. */
        floor32 = 1.5 * 2.0 * 3.141592653589793 * w->radius * w->radius * w->hardness * 5.9604645e-8;
        CHECK(fabs((double)forces32[0] - forces[0]) <= 1e-4 * forces[0] + floor32);

        if (k_v1 < 0 && out.branch != DC_TS_BRANCH_HARDNESS) k_v1 = i;
        if (k_c < 0 && out.regime == DC_TS_REGIME_EXTRAPOLATED) k_c = i;
        if (k_face < 0 && out.face_capped == 6) k_face = i;
        if (k_v2 < 0 && out.branch == DC_TS_BRANCH_BULK) k_v2 = i;
    }
    CHECK(k_v1 > 0 && k_c > k_v1 && k_face > k_c && k_v2 > k_face);
    if (k_v1 > 0 && k_c > 0 && k_face > 0 && k_v2 > 0) {
        const double e_v1 = 1.0 - cbrt(d.v1 / 8.0) / w->radius;
        const double e_c = 1.0 - d.r_c / w->radius;
        const double e_v2 = 1.0 - cbrt(d.v2 / 8.0) / w->radius;
        const double r_face = 1.0 - k_face * h;
        CHECK(k_v1 * h >= e_v1 - 1e-12 && k_v1 * h < e_v1 + h + 1e-12);
        CHECK(k_c * h >= e_c - 1e-12 && k_c * h < e_c + h + 1e-12);
        CHECK(k_v2 * h >= e_v2 - 1e-12 && k_v2 * h < e_v2 + h + 1e-12);
        CHECK(fabs(r_face - d.r_m / w->radius) <= d.xi + h);
    }
    if (dc_failures) {
        fprintf(stderr, "failures in %s\n", w->name);
    }
}

int main(void) {
    int i;
    double f = -1.0;
    float f32 = -1.0f;
    for (i = 0; i < 4; i++) {
        check_row(&table1[i]);
    }

    /* Pair step: equal estimates give that force; the mean otherwise. */
    CHECK_STATUS(dc_ts_pair_force(2.0, 2.0, DC_TS_COMBINE_MEAN, &f), DC_STATUS_OK);
    CHECK(f == 2.0);
    CHECK_STATUS(dc_ts_pair_force_f32(1.0f, 3.0f, DC_TS_COMBINE_MIN, &f32), DC_STATUS_OK);
    CHECK(f32 == 1.0f);
    CHECK_STATUS(dc_ts_pair_force(1.0, 3.0, 7u, &f), DC_STATUS_ERR_UNKNOWN_OPTION);
    CHECK(f == 2.0);

    /* Radical plane of unequal spheres: equal power on both sides. */
    {
        double rp = 0.0, rq = 0.0;
        CHECK_STATUS(dc_ts_contact_distances(0.9e-3, 0.5e-3, 0.45e-3, DC_TS_PLANE_RADICAL, &rp, &rq),
                     DC_STATUS_OK);
        CHECK(fabs(rp + rq - 0.9e-3) < 1e-18);
        CHECK(fabs((rp * rp - 0.25e-6) - (rq * rq - 0.2025e-6)) < 1e-18);
    }

    /* More contacts than the capacity: an error, nothing written. */
    {
        dc_ts_spec spec;
        dc_ts_params params;
        dc_ts_state state, before;
        double dist[DC_TS_CAPACITY + 1], forces[DC_TS_CAPACITY + 1];
        uint64_t ids[DC_TS_CAPACITY + 1];
        memset(&spec, 0, sizeof spec);
        spec.radius = 0.5e-3;
        spec.hardness = 1e8;
        spec.bulk_modulus = 5e9;
        spec.alpha = DC_TS_SEED_ALPHA;
        spec.beta = DC_TS_SEED_BETA;
        CHECK_STATUS(dc_ts_prepare(&spec, &params), DC_STATUS_OK);
        CHECK_STATUS(dc_ts_state_reset(&state), DC_STATUS_OK);
        for (i = 0; i <= DC_TS_CAPACITY; i++) {
            dist[i] = 0.45e-3;
            forces[i] = -1.0;
            ids[i] = (uint64_t)i;
        }
        before = state;
        CHECK_STATUS(dc_ts_particle_pass(&params, &state, dist, DC_TS_CAPACITY + 1, ids,
                                         DC_TS_CAPACITY + 1, NULL, 0, 1e-9, forces,
                                         DC_TS_CAPACITY + 1, NULL, 0, NULL),
                     DC_STATUS_ERR_CAPACITY);
        CHECK(memcmp(&state, &before, sizeof state) == 0);
        CHECK(forces[0] == -1.0);
        /* At the capacity it works. */
        CHECK_STATUS(dc_ts_particle_pass(&params, &state, dist, DC_TS_CAPACITY, ids, DC_TS_CAPACITY,
                                         NULL, 0, 1e-9, forces, DC_TS_CAPACITY, NULL, 0, NULL),
                     DC_STATUS_OK);
        CHECK(forces[0] > 0.0 && forces[DC_TS_CAPACITY] == -1.0);
        /* A state that was never reset is refused. */
        memset(&state, 0xff, sizeof state);
        CHECK_STATUS(dc_ts_particle_pass(&params, &state, dist, 6, ids, 6, NULL, 0, 1e-9, forces, 6,
                                         NULL, 0, NULL),
                     DC_STATUS_ERR_NOT_PREPARED);
    }
    TEST_EXIT();
}
