/*
 * A sphere pressed onto a wall under a constant normal load and dragged
 * along it at constant speed, through the public header only: the tangential
 * force grows with the spring (k_t v t) until it reaches mu F_n, then stays
 * there; it always opposes the sliding.
 */
#include <string.h>

#include "check.h"
#include "demcontact.h"

int main(void) {
    const double k_n = 1.0e5, k_t = 4.0e4, mu = 0.4, radius = 1.0e-3, mass = 1.0e-3;
    const double overlap = 1.0e-5, speed = 1.0e-2, dt = 1.0e-5;
    dc_model_spec spec;
    dc_model model;
    dc_history history;
    dc_particle p;
    dc_wall floor_wall;
    double f_n = k_n * overlap, cap = mu * f_n, previous = 0.0;
    int step, saturated_steps = 0;

    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = k_n;
    spec.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    spec.coulomb_spring.stiffness = k_t;
    spec.coulomb_spring.friction = mu;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);

    memset(&floor_wall, 0, sizeof floor_wall);
    floor_wall.normal.z = 1.0;
    memset(&p, 0, sizeof p);
    memset(&history, 0, sizeof history);
    p.radius = radius;
    p.mass = mass;
    p.position.z = radius - overlap;
    p.velocity.x = speed;

    for (step = 1; step <= 400; step++) {
        dc_forces f;
        double t = step * dt, f_t, expected;
        CHECK_STATUS(dc_model_evaluate_wall(&model, &p, &floor_wall, dt, &history, &f),
                     DC_STATUS_OK);
        p.position.x += speed * dt;
        CHECK_CLOSE(f.normal_force, f_n, 1e-12);
        CHECK_CLOSE(f.force.z, f_n, 1e-12);
        f_t = -f.tangential_force.x;
        CHECK(f.tangential_force.x <= 0.0); /* opposes sliding along +x */
        CHECK(fabs(f.tangential_force.y) < 1e-15 && fabs(f.tangential_force.z) < 1e-15);
        CHECK(f_t <= cap * (1.0 + 1e-12));
        CHECK(f_t >= previous * (1.0 - 1e-12)); /* never decreases */
        expected = k_t * speed * t < cap ? k_t * speed * t : cap;
        CHECK_CLOSE(f_t, expected, 1e-9);
        /* The stored spring never stretches beyond what the cap allows. */
        CHECK(sqrt(history.tangential.x * history.tangential.x) <= cap / k_t * (1.0 + 1e-12));
        /* Torque from friction at the contact point below the centre. */
        CHECK_CLOSE(f.torque_i.y, (radius - overlap) * f_t, 1e-9);
        if (f_t >= cap * (1.0 - 1e-12)) saturated_steps++;
        previous = f_t;
    }
    /* k_t v t reaches the cap at t = 1 ms, i.e. step 100. */
    printf("tangential force saturated at mu F_n = %.6g N for %d of 400 steps\n", cap,
           saturated_steps);
    CHECK(saturated_steps >= 299 && saturated_steps <= 301);
    TEST_EXIT();
}
