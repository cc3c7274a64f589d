/*
 * Head-on collision of two equal spheres with the unclamped linear
 * spring-dashpot, integrated in C with velocity Verlet at dt = t_c / 200,
 * through the public header only. Restitution must be within 0.5% of
 * exp(-pi zeta / sqrt(1 - zeta^2)) and the contact duration within 1% of
 * pi / (omega0 sqrt(1 - zeta^2)). The collision starts at the moment of
 * touch; the moment the overlap returns to zero, and the velocity then, are
 * interpolated within the last step.
 */
#include <string.h>

#include "check.h"
#include "demcontact.h"

typedef struct {
    double restitution;
    double duration;
} outcome;

static outcome collide(double zeta) {
    const double k = 1.0e4, m = 1.0e-3, radius = 1.0e-3, v0 = 0.1;
    dc_model_spec spec;
    dc_model model;
    dc_history history;
    dc_particle p[2];
    double tc = 0.0, dt, t = 0.0, a[2] = {0.0, 0.0}, a_prev[2] = {0.0, 0.0};
    double t_start, prev_overlap, prev_vrel, prev_arel;
    outcome result = {-1.0, -1.0};
    int step, i;

    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = k;
    spec.linear_normal.damping_fraction = zeta;
    spec.linear_normal.clamp = 0;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    CHECK_STATUS(dc_linear_contact_duration(k, m / 2.0, zeta, &tc), DC_STATUS_OK);
    dt = tc / 200.0;

    memset(p, 0, sizeof p);
    memset(&history, 0, sizeof history);
    for (i = 0; i < 2; i++) {
        p[i].radius = radius;
        p[i].mass = m;
    }
    /* Start at the moment of touch (an overlap of 1e-9 of the largest one,
     * so that the dashpot already acts), approaching at v0 each, with the
     * forces of that state: the usual start of velocity Verlet, and no
     * error from a contact that begins part-way through a step. */
    p[0].position.x = -radius + 0.25e-13;
    p[1].position.x = radius - 0.25e-13;
    p[0].velocity.x = v0;
    p[1].velocity.x = -v0;
    {
        dc_forces f0;
        CHECK_STATUS(dc_model_evaluate_pair(&model, &p[0], &p[1], dt, &history, &f0),
                     DC_STATUS_OK);
        a[0] = a_prev[0] = f0.force.x / m;
        a[1] = a_prev[1] = -f0.force.x / m;
    }
    t_start = 0.0;
    prev_overlap = 0.5e-13;
    prev_vrel = -2.0 * v0;
    prev_arel = a[1] - a[0];

    for (step = 0; step < 100000; step++) {
        dc_forces f;
        double vhalf[2], overlap;
        for (i = 0; i < 2; i++) {
            vhalf[i] = p[i].velocity.x + 0.5 * a[i] * dt;
            p[i].position.x += vhalf[i] * dt;
            /* The dashpot sees the velocity predicted at t + dt with the
             * acceleration extrapolated linearly from the last two steps
             * (second order; the half-step velocity alone lags by dt / 2). */
            p[i].velocity.x = vhalf[i] + 0.5 * dt * (2.0 * a[i] - a_prev[i]);
            a_prev[i] = a[i];
        }
        t += dt;
        if (dc_model_evaluate_pair(&model, &p[0], &p[1], dt, &history, &f) != DC_STATUS_OK) {
            CHECK(0);
            return result;
        }
        a[0] = f.force.x / m;
        a[1] = -f.force.x / m;
        for (i = 0; i < 2; i++) {
            p[i].velocity.x = vhalf[i] + 0.5 * a[i] * dt;
        }
        overlap = 2.0 * radius - (p[1].position.x - p[0].position.x);
        if (overlap <= 0.0) {
            /* The overlap crossed zero during this step. After the crossing
             * the force is zero, so this step's end-of-step velocity misses
             * part of the last impulse: take the moment and the velocity of
             * separation from the last state in contact, its rate and its
             * acceleration (overlap rate = -v_rel), solving
             * delta + rate s + acc s^2 / 2 = 0 for the smallest s > 0. */
            double rate = -prev_vrel, acc = -prev_arel, s;
            double disc = rate * rate - 2.0 * acc * prev_overlap;
            if (acc != 0.0 && disc >= 0.0) {
                s = (-rate - sqrt(disc)) / acc;
                if (s < 0.0 || s > dt) s = (-rate + sqrt(disc)) / acc;
            } else {
                s = -prev_overlap / rate;
            }
            double t_end = t - dt + s;
            double v_rel = prev_vrel + prev_arel * s;
            result.duration = t_end - t_start;
            result.restitution = v_rel / (2.0 * v0);
            return result;
        }
        prev_overlap = overlap;
        prev_vrel = p[1].velocity.x - p[0].velocity.x;
        prev_arel = a[1] - a[0];
    }
    CHECK(0); /* never separated */
    return result;
}

int main(void) {
    const double zetas[3] = {0.05, 0.2, 0.5};
    int i;
    for (i = 0; i < 3; i++) {
        double zeta = zetas[i], e = 0.0, tc = 0.0;
        outcome o = collide(zeta);
        CHECK_STATUS(dc_restitution_from_damping_fraction(zeta, &e), DC_STATUS_OK);
        CHECK_STATUS(dc_linear_contact_duration(1.0e4, 0.5e-3, zeta, &tc), DC_STATUS_OK);
        CHECK_CLOSE(e, exp(-3.14159265358979323846 * zeta / sqrt(1.0 - zeta * zeta)), 1e-12);
        printf("zeta %.2f: restitution %.6f (closed form %.6f, error %+.3f%%), "
               "duration %.6e s (closed form %.6e, error %+.3f%%)\n",
               zeta, o.restitution, e, 100.0 * (o.restitution - e) / e, o.duration, tc,
               100.0 * (o.duration - tc) / tc);
        CHECK_CLOSE(o.restitution, e, 0.005);
        CHECK_CLOSE(o.duration, tc, 0.01);
    }
    TEST_EXIT();
}
