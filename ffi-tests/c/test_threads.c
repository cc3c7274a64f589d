/*
 * Thread safety from C99 with POSIX threads: one prepared model (or
 * parameter set) shared read-only by 4 threads, each evaluating its own
 * slice of contacts (or particles) with its own histories (states), gives
 * results bit for bit identical to the serial run, in both precisions.
 *
 * Families: the linear spring-dashpot + Coulomb spring model descriptor
 * (dc_model_evaluate_pair), and the truncated-sphere per-particle pass
 * (dc_ts_particle_pass). A family is added as one more `run_*` function
 * and its line in main.
 */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "check.h"
#include "demcontact.h"

#define THREADS 4
#define PAIRS 2000
#define PARTICLES 400
#define STEPS 20

/* A slice [begin, end) of the work of one family, run by one thread. */
typedef struct {
    void (*run)(size_t begin, size_t end);
    size_t begin, end;
} slice;

static void *run_slice(void *arg) {
    const slice *s = (const slice *)arg;
    s->run(s->begin, s->end);
    return NULL;
}

/* Runs `run` over [0, n) serially, saving the outputs with `save`, then
 * with THREADS threads after `reset`; `same` compares the two. */
static void serial_vs_threads(const char *what, void (*run)(size_t, size_t), size_t n,
                              void (*reset)(void), void (*save)(void), int (*same)(void)) {
    pthread_t threads[THREADS];
    slice slices[THREADS];
    int t;
    reset();
    run(0, n);
    save();
    reset();
    for (t = 0; t < THREADS; t++) {
        slices[t].run = run;
        slices[t].begin = n * (size_t)t / THREADS;
        slices[t].end = n * (size_t)(t + 1) / THREADS;
        CHECK(pthread_create(&threads[t], NULL, run_slice, &slices[t]) == 0);
    }
    for (t = 0; t < THREADS; t++) {
        CHECK(pthread_join(threads[t], NULL) == 0);
    }
    if (!same()) {
        fprintf(stderr, "%s: %d threads differ from the serial run\n", what, THREADS);
        dc_failures++;
    } else {
        printf("%s: %d threads identical to serial\n", what, THREADS);
    }
}

/* ---- linear spring-dashpot + Coulomb spring, f64 and f32 ---- */

static dc_model model;
static dc_model_f32 model32;
static dc_particle pi_[PAIRS], pj_[PAIRS];
static dc_particle_f32 pi32[PAIRS], pj32[PAIRS];
static dc_history hist[PAIRS];
static dc_history_f32 hist32[PAIRS];
static dc_forces forces[PAIRS], forces_serial[PAIRS];
static dc_forces_f32 forces32[PAIRS], forces32_serial[PAIRS];
static dc_history hist_serial[PAIRS];
static dc_history_f32 hist32_serial[PAIRS];
static int linear_bad[PAIRS]; /* one flag per contact: no shared writes */

static void linear_setup(void) {
    dc_model_spec spec;
    dc_model_spec_f32 spec32;
    size_t k;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = 1e5;
    spec.linear_normal.damping_fraction = 0.2;
    spec.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    spec.coulomb_spring.stiffness = 4e4;
    spec.coulomb_spring.friction = 0.4;
    spec.coulomb_spring.damping_fraction = 0.05;
    memset(&spec32, 0, sizeof spec32);
    spec32.normal_law = spec.normal_law;
    spec32.linear_normal.stiffness = (float)spec.linear_normal.stiffness;
    spec32.linear_normal.damping_fraction = (float)spec.linear_normal.damping_fraction;
    spec32.tangential_law = spec.tangential_law;
    spec32.coulomb_spring.stiffness = (float)spec.coulomb_spring.stiffness;
    spec32.coulomb_spring.friction = (float)spec.coulomb_spring.friction;
    spec32.coulomb_spring.damping_fraction = (float)spec.coulomb_spring.damping_fraction;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    CHECK_STATUS(dc_model_prepare_f32(&spec32, &model32, NULL), DC_STATUS_OK);
    for (k = 0; k < PAIRS; k++) {
        double s = (double)k / PAIRS;
        memset(&pi_[k], 0, sizeof pi_[k]);
        pi_[k].radius = 1e-3 * (1.0 + s);
        pi_[k].mass = 4e-6 * (1.0 + s);
        pi_[k].velocity.x = 0.2 * s;
        pi_[k].velocity.y = -0.1;
        pi_[k].angular_velocity.z = 5.0 * s - 2.0;
        pj_[k] = pi_[k];
        pj_[k].radius = 1e-3 * (2.0 - s);
        pj_[k].position.x = (pi_[k].radius + pj_[k].radius) * (0.999 - 0.001 * s);
        pj_[k].position.y = 1e-5 * s;
        pj_[k].velocity.x = -0.1;
        pj_[k].velocity.z = 0.03 * s;
        pi32[k].position.x = (float)pi_[k].position.x;
        pi32[k].position.y = (float)pi_[k].position.y;
        pi32[k].position.z = (float)pi_[k].position.z;
        pi32[k].velocity.x = (float)pi_[k].velocity.x;
        pi32[k].velocity.y = (float)pi_[k].velocity.y;
        pi32[k].velocity.z = (float)pi_[k].velocity.z;
        pi32[k].angular_velocity.x = (float)pi_[k].angular_velocity.x;
        pi32[k].angular_velocity.y = (float)pi_[k].angular_velocity.y;
        pi32[k].angular_velocity.z = (float)pi_[k].angular_velocity.z;
        pi32[k].radius = (float)pi_[k].radius;
        pi32[k].mass = (float)pi_[k].mass;
        pj32[k].position.x = (float)pj_[k].position.x;
        pj32[k].position.y = (float)pj_[k].position.y;
        pj32[k].position.z = (float)pj_[k].position.z;
        pj32[k].velocity.x = (float)pj_[k].velocity.x;
        pj32[k].velocity.y = (float)pj_[k].velocity.y;
        pj32[k].velocity.z = (float)pj_[k].velocity.z;
        pj32[k].angular_velocity.x = (float)pj_[k].angular_velocity.x;
        pj32[k].angular_velocity.y = (float)pj_[k].angular_velocity.y;
        pj32[k].angular_velocity.z = (float)pj_[k].angular_velocity.z;
        pj32[k].radius = (float)pj_[k].radius;
        pj32[k].mass = (float)pj_[k].mass;
    }
}

static void linear_run(size_t begin, size_t end) {
    int step;
    size_t k;
    for (step = 0; step < STEPS; step++) {
        for (k = begin; k < end; k++) {
            if (dc_model_evaluate_pair(&model, &pi_[k], &pj_[k], 1e-6, &hist[k], &forces[k]) !=
                    DC_STATUS_OK ||
                dc_model_evaluate_pair_f32(&model32, &pi32[k], &pj32[k], 1e-6f, &hist32[k],
                                           &forces32[k]) != DC_STATUS_OK) {
                linear_bad[k] = 1;
            }
        }
    }
}

static void linear_reset(void) {
    memset(hist, 0, sizeof hist);
    memset(hist32, 0, sizeof hist32);
    memset(forces, 0, sizeof forces);
    memset(forces32, 0, sizeof forces32);
}

static void linear_save(void) {
    memcpy(forces_serial, forces, sizeof forces);
    memcpy(forces32_serial, forces32, sizeof forces32);
    memcpy(hist_serial, hist, sizeof hist);
    memcpy(hist32_serial, hist32, sizeof hist32);
}

static int linear_same(void) {
    return memcmp(forces_serial, forces, sizeof forces) == 0 &&
           memcmp(forces32_serial, forces32, sizeof forces32) == 0 &&
           memcmp(hist_serial, hist, sizeof hist) == 0 &&
           memcmp(hist32_serial, hist32, sizeof hist32) == 0 && forces[PAIRS / 2].normal_force > 0.0;
}

/* ---- truncated-sphere per-particle pass, f64 and f32 ---- */

static dc_ts_params ts_params;
static dc_ts_params_f32 ts_params32;
static dc_ts_state ts_state[PARTICLES], ts_state_serial[PARTICLES];
static dc_ts_state_f32 ts_state32[PARTICLES], ts_state32_serial[PARTICLES];
static double ts_forces[PARTICLES][6], ts_forces_serial[PARTICLES][6];
static float ts_forces32[PARTICLES][6], ts_forces32_serial[PARTICLES][6];
static int ts_bad[PARTICLES];

static void ts_setup(void) {
    dc_ts_spec spec;
    dc_ts_spec_f32 spec32;
    memset(&spec, 0, sizeof spec);
    spec.radius = 0.469e-3;
    spec.porosity = 0.105;
    spec.hardness = 97.9e6;
    spec.bulk_modulus = 6.25e9;
    spec.alpha = DC_TS_SEED_ALPHA;
    spec.beta = DC_TS_SEED_BETA;
    spec.voronoi = DC_TS_VORONOI_ON;
    spec.single_contact = DC_TS_SINGLE_CONTACT_INITIAL;
    memset(&spec32, 0, sizeof spec32);
    spec32.radius = (float)spec.radius;
    spec32.porosity = (float)spec.porosity;
    spec32.hardness = (float)spec.hardness;
    spec32.bulk_modulus = (float)spec.bulk_modulus;
    spec32.alpha = (float)spec.alpha;
    spec32.beta = (float)spec.beta;
    spec32.voronoi = spec.voronoi;
    spec32.single_contact = spec.single_contact;
    CHECK_STATUS(dc_ts_prepare(&spec, &ts_params), DC_STATUS_OK);
    CHECK_STATUS(dc_ts_prepare_f32(&spec32, &ts_params32), DC_STATUS_OK);
}

/* Particle p is compressed hydrostatically to a strain that grows with p
 * and the step, through every regime. */
static void ts_run(size_t begin, size_t end) {
    const uint64_t ids[6] = {1, 2, 3, 4, 5, 6};
    int step, c;
    size_t p;
    for (step = 1; step <= STEPS; step++) {
        for (p = begin; p < end; p++) {
            const double strain = 0.3 * (double)step / STEPS * (double)(p + 1) / PARTICLES;
            const double r = 0.469e-3 * (1.0 - strain);
            double dist[6], faces[6];
            float dist32[6], faces32[6];
            dc_ts_output out;
            dc_ts_output_f32 out32;
            for (c = 0; c < 6; c++) {
                dist[c] = r;
                faces[c] = 4.0 * r * r;
                dist32[c] = (float)dist[c];
                faces32[c] = (float)faces[c];
            }
            if (dc_ts_particle_pass(&ts_params, &ts_state[p], dist, 6, ids, 6, faces, 6,
                                    8.0 * r * r * r, ts_forces[p], 6, NULL, 0,
                                    &out) != DC_STATUS_OK ||
                dc_ts_particle_pass_f32(&ts_params32, &ts_state32[p], dist32, 6, ids, 6, faces32,
                                        6, (float)(8.0 * r * r * r), ts_forces32[p], 6, NULL, 0,
                                        &out32) != DC_STATUS_OK) {
                ts_bad[p] = 1;
            }
        }
    }
}

static void ts_reset(void) {
    size_t p;
    for (p = 0; p < PARTICLES; p++) {
        CHECK_STATUS(dc_ts_state_reset(&ts_state[p]), DC_STATUS_OK);
        CHECK_STATUS(dc_ts_state_reset_f32(&ts_state32[p]), DC_STATUS_OK);
    }
    memset(ts_forces, 0, sizeof ts_forces);
    memset(ts_forces32, 0, sizeof ts_forces32);
}

static void ts_save(void) {
    memcpy(ts_state_serial, ts_state, sizeof ts_state);
    memcpy(ts_state32_serial, ts_state32, sizeof ts_state32);
    memcpy(ts_forces_serial, ts_forces, sizeof ts_forces);
    memcpy(ts_forces32_serial, ts_forces32, sizeof ts_forces32);
}

static int ts_same(void) {
    return memcmp(ts_state_serial, ts_state, sizeof ts_state) == 0 &&
           memcmp(ts_state32_serial, ts_state32, sizeof ts_state32) == 0 &&
           memcmp(ts_forces_serial, ts_forces, sizeof ts_forces) == 0 &&
           memcmp(ts_forces32_serial, ts_forces32, sizeof ts_forces32) == 0 &&
           ts_forces[PARTICLES - 1][0] > 0.0;
}

int main(void) {
    linear_setup();
    serial_vs_threads("linear + Coulomb (dc_model_evaluate_pair)", linear_run, PAIRS,
                      linear_reset, linear_save, linear_same);
    {
        size_t k;
        for (k = 0; k < PAIRS; k++) CHECK(!linear_bad[k]);
    }
    ts_setup();
    serial_vs_threads("truncated sphere (dc_ts_particle_pass)", ts_run, PARTICLES, ts_reset,
                      ts_save, ts_same);
    {
        size_t p;
        for (p = 0; p < PARTICLES; p++) CHECK(!ts_bad[p]);
    }
    TEST_EXIT();
}
