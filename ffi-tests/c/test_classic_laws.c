/*
 * Hertz, Thornton-Ning, Mindlin, rolling resistance and adhesion through the
 * public header: whole collisions integrated in C (velocity Verlet,
 * kick-drift-kick, the contact evaluated with the drifted positions and the
 * half-step velocities) against closed forms, a Thornton-Ning
 * load-unload-reload cycle, and (classic_laws_template.h, both precisions)
 * Newton's third law and the bad-input table of the new parameters and the
 * batch entry points.
 */
#include <string.h>

#include "check.h"
#include "demcontact.h"

#define REAL double
#define SUF
#include "classic_laws_template.h"
#undef REAL
#undef SUF

#define REAL float
#define SUF _f32
#include "classic_laws_template.h"
#undef REAL
#undef SUF

static const double PI = 3.14159265358979323846;

static double sphere_mass(double r, double density) {
    return density * 4.0 / 3.0 * PI * r * r * r;
}

/* Hertz, undamped, head on, unequal spheres (single calls): duration within
 * 0.5% of 2.9432752 delta_max / v, restitution 1 within 1e-4. */
static void hertz_head_on(void) {
    const double e_star = 1e8, v = 1.0, ra = 1e-3, rb = 0.6e-3, rho = 2500.0;
    const double ma = sphere_mass(ra, rho), mb = sphere_mass(rb, rho);
    const double r_star = ra * rb / (ra + rb), m_star = ma * mb / (ma + mb);
    const double dmax = pow(15.0 * m_star * v * v / (16.0 * e_star * sqrt(r_star)), 0.4);
    const double tc = 2.9432752 * dmax / v, dt = tc / 4000.0;
    dc_model_spec spec;
    dc_model model;
    dc_particle a, b;
    dc_history h;
    dc_forces f;
    double t = 0.0, touch = -1.0, last = 0.0, duration = -1.0, e;
    int step;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_HERTZ;
    spec.hertz.effective_modulus = e_star;
    spec.hertz.damping_form = DC_HERTZ_DAMPING_NONE;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    memset(&a, 0, sizeof a);
    memset(&h, 0, sizeof h);
    memset(&f, 0, sizeof f);
    a.radius = ra;
    a.mass = ma;
    a.velocity.x = 0.5 * v;
    b = a;
    b.radius = rb;
    b.mass = mb;
    b.position.x = ra + rb;
    b.velocity.x = -0.5 * v;
    for (step = 0; step < 1000000 && duration < 0.0; step++) {
        double overlap;
        a.velocity.x += 0.5 * dt * f.force.x / ma;
        b.velocity.x -= 0.5 * dt * f.force.x / mb;
        a.position.x += dt * a.velocity.x;
        b.position.x += dt * b.velocity.x;
        t += dt;
        CHECK_STATUS(dc_model_evaluate_pair(&model, &a, &b, dt, &h, &f), DC_STATUS_OK);
        a.velocity.x += 0.5 * dt * f.force.x / ma;
        b.velocity.x -= 0.5 * dt * f.force.x / mb;
        overlap = ra + rb - (b.position.x - a.position.x);
        if (overlap > 0.0 && touch < 0.0) touch = t - dt + dt * last / (last - overlap);
        if (overlap <= 0.0 && touch >= 0.0)
            duration = t - dt + dt * last / (last - overlap) - touch;
        last = overlap;
    }
    e = (b.velocity.x - a.velocity.x) / v;
    printf("Hertz head-on: duration %.7e s (closed form %.7e, %+.4f%%), restitution %.7f\n",
           duration, tc, 100.0 * (duration - tc) / tc, e);
    CHECK_CLOSE(duration, tc, 0.005);
    CHECK(fabs(e - 1.0) < 1e-4);
}

/* Thornton-Ning, four head-on collisions at v / v_y = 2, 5, 10, 100 in one
 * batch (each contact its own pair): restitution within 0.5% of the closed
 * form. */
static double tn_closed_form(double r) {
    return sqrt(6.0 * sqrt(3.0) / 5.0) * sqrt(1.0 - r * r / 6.0) *
           pow(r / (r + 2.0 * sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
}

static void thornton_ning_batch(void) {
    enum { N = 4 };
    const double ratios[N] = {2.0, 5.0, 10.0, 100.0};
    const double e_star = 1e9, py = 1e8, ra = 1e-3, rb = 0.7e-3, rho = 1500.0;
    const double ma = sphere_mass(ra, rho), mb = sphere_mass(rb, rho);
    const double r_star = ra * rb / (ra + rb), m_star = ma * mb / (ma + mb);
    const double vy = sqrt(pow(PI * py, 5) * pow(r_star, 3) / (30.0 * pow(e_star, 4) * m_star));
    dc_model_spec spec;
    dc_model model;
    dc_vec3 xa[N], xb[N], va[N], vb[N], wz[N];
    double rad_a[N], rad_b[N], mass_a[N], mass_b[N], v0[N], e[N];
    dc_bodies ba, bb;
    dc_history h[N];
    dc_forces f[N];
    int done[N], touched[N], k, step, remaining = N;
    double dt;
    size_t bad = 0;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_THORNTON_NING;
    spec.thornton_ning.effective_modulus = e_star;
    spec.thornton_ning.yield_pressure = py;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    memset(xa, 0, sizeof xa);
    memset(xb, 0, sizeof xb);
    memset(va, 0, sizeof va);
    memset(vb, 0, sizeof vb);
    memset(wz, 0, sizeof wz);
    memset(h, 0, sizeof h);
    memset(f, 0, sizeof f);
    for (k = 0; k < N; k++) {
        v0[k] = ratios[k] * vy;
        xb[k].x = ra + rb;
        va[k].x = 0.5 * v0[k];
        vb[k].x = -0.5 * v0[k];
        rad_a[k] = ra;
        rad_b[k] = rb;
        mass_a[k] = ma;
        mass_b[k] = mb;
        done[k] = touched[k] = 0;
        e[k] = -1.0;
    }
    ba.position = xa;
    ba.velocity = va;
    ba.angular_velocity = wz;
    ba.radius = rad_a;
    ba.mass = mass_a;
    bb.position = xb;
    bb.velocity = vb;
    bb.angular_velocity = wz;
    bb.radius = rad_b;
    bb.mass = mass_b;
    /* The elastic duration at the fastest impact sets the step. */
    dt = 2.9432752 * pow(15.0 * m_star * v0[N - 1] * v0[N - 1] / (16.0 * e_star * sqrt(r_star)),
                         0.4) /
         v0[N - 1] / 5000.0;
    for (step = 0; step < 10000000 && remaining > 0; step++) {
        for (k = 0; k < N; k++) {
            va[k].x += 0.5 * dt * f[k].force.x / ma;
            vb[k].x -= 0.5 * dt * f[k].force.x / mb;
            xa[k].x += dt * va[k].x;
            xb[k].x += dt * vb[k].x;
        }
        CHECK_STATUS(dc_model_evaluate_pairs(&model, &ba, &bb, N, dt, h, f, &bad), DC_STATUS_OK);
        for (k = 0; k < N; k++) {
            double overlap;
            va[k].x += 0.5 * dt * f[k].force.x / ma;
            vb[k].x -= 0.5 * dt * f[k].force.x / mb;
            overlap = ra + rb - (xb[k].x - xa[k].x);
            if (overlap > 0.0) touched[k] = 1;
            if (!done[k] && touched[k] && overlap <= 0.0) {
                done[k] = 1;
                remaining--;
                e[k] = (vb[k].x - va[k].x) / v0[k];
            }
        }
    }
    for (k = 0; k < N; k++) {
        double closed = tn_closed_form(1.0 / ratios[k]);
        printf("Thornton-Ning v/v_y = %5.1f: restitution %.6f (closed form %.6f, %+.4f%%)\n",
               ratios[k], e[k], closed, 100.0 * (e[k] - closed) / closed);
        CHECK_CLOSE(e[k], closed, 0.005);
    }
}

/* Thornton-Ning load-unload-reload through dc_model_evaluate with contacts
 * built by hand: continuous force, zero at delta_p, reloading retraces
 * unloading. */
static void thornton_ning_cycle(void) {
    enum { N = 2000 };
    const double e_star = 1e9, py = 1e8, r = 1e-3;
    const double dy = pow(PI * py / (2.0 * e_star), 2) * r;
    static double unload[N + 1];
    dc_model_spec spec;
    dc_model model;
    dc_contact c;
    dc_history h;
    dc_forces f;
    double step = 4.0 * dy / N, prev = 0.0, max_jump = 0.0, dp;
    int i;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_THORNTON_NING;
    spec.thornton_ning.effective_modulus = e_star;
    spec.thornton_ning.yield_pressure = py;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    memset(&c, 0, sizeof c);
    c.normal.x = 1.0;
    c.effective_radius = r;
    c.effective_mass = 1e-3;
    c.lever_i = c.lever_j = r;
    memset(&h, 0, sizeof h);
#define AT(d)                                                                \
    do {                                                                     \
        c.overlap = (d);                                                     \
        CHECK_STATUS(dc_model_evaluate(&model, &c, 1e-6, &h, &f), DC_STATUS_OK); \
        if (fabs(f.normal_force - prev) > max_jump) max_jump = fabs(f.normal_force - prev); \
        prev = f.normal_force;                                               \
    } while (0)
    for (i = 1; i <= N; i++) AT(step * i);
    dp = h.normal[1];
    CHECK(h.normal[0] == step * N && dp > 0.0);
    for (i = N; i >= 1; i--) {
        AT(step * i);
        unload[i] = f.normal_force;
        if (step * i <= dp) CHECK(f.normal_force == 0.0);
    }
    CHECK(h.normal[1] == dp);
    for (i = 1; i <= N; i++) {
        AT(step * i);
        CHECK(f.normal_force == unload[i]);
    }
    for (i = N + 1; i <= 3 * N / 2; i++) AT(step * i);
    CHECK(h.normal[0] == step * (3 * N / 2) && h.normal[1] > dp);
#undef AT
    /* The largest step in force stays below the steepest (unloading) slope
     * 2 E* a_p times the overlap step. */
    CHECK(max_jump < 1.5 * 2.0 * e_star * sqrt(r * 6.0 * dy) * step);
    printf("Thornton-Ning cycle: delta_p = %.6e m, largest force step %.3e N\n", dp, max_jump);
}

/* Oblique impacts on a wall with Hertz + Mindlin (walls batch, one shared
 * wall): sliding throughout gives v_t' = v_t - 2 mu v_n and never exceeds
 * the Coulomb limit; sticking with G* = E* / 14 reverses the contact-point
 * velocity. Returns the rebound of the contact-point tangential velocity
 * over the incoming one. */
static double oblique(double g_ratio, double mu, double vn, double vt, double *vt_out,
                      double *max_ratio) {
    const double e_star = 1e10, radius = 1e-3, mass = sphere_mass(radius, 2500.0);
    const double inertia = 0.4 * mass * radius * radius;
    const double dmax = pow(15.0 * mass * vn * vn / (16.0 * e_star * sqrt(radius)), 0.4);
    const double dt = 2.9432752 * dmax / vn / 8000.0;
    dc_model_spec spec;
    dc_model model;
    dc_wall wall;
    dc_vec3 x, v, w;
    double r = radius, m = mass;
    dc_bodies b;
    dc_history h;
    dc_forces f;
    int step, touched = 0;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_HERTZ;
    spec.hertz.effective_modulus = e_star;
    spec.tangential_law = DC_TANGENTIAL_MINDLIN;
    spec.mindlin.effective_shear_modulus = g_ratio * e_star;
    spec.mindlin.friction = mu;
    CHECK_STATUS(dc_model_prepare(&spec, &model, NULL), DC_STATUS_OK);
    memset(&wall, 0, sizeof wall);
    wall.normal.z = 1.0;
    memset(&x, 0, sizeof x);
    memset(&w, 0, sizeof w);
    x.z = radius;
    v = x;
    v.x = vt;
    v.z = -vn;
    b.position = &x;
    b.velocity = &v;
    b.angular_velocity = &w;
    b.radius = &r;
    b.mass = &m;
    memset(&h, 0, sizeof h);
    memset(&f, 0, sizeof f);
    *max_ratio = 0.0;
    for (step = 0; step < 10000000; step++) {
        double overlap, ft;
        v.x += 0.5 * dt * f.force.x / mass;
        v.z += 0.5 * dt * f.force.z / mass;
        w.y += 0.5 * dt * f.torque_i.y / inertia;
        x.x += dt * v.x;
        x.z += dt * v.z;
        CHECK_STATUS(dc_model_evaluate_walls(&model, &b, &wall, 1, 1, dt, &h, &f, NULL),
                     DC_STATUS_OK);
        v.x += 0.5 * dt * f.force.x / mass;
        v.z += 0.5 * dt * f.force.z / mass;
        w.y += 0.5 * dt * f.torque_i.y / inertia;
        overlap = radius - x.z;
        ft = sqrt(f.tangential_force.x * f.tangential_force.x +
                  f.tangential_force.y * f.tangential_force.y);
        if (overlap > 0.0) {
            touched = 1;
            if (f.normal_force > 0.0 && ft / (mu * f.normal_force) > *max_ratio)
                *max_ratio = ft / (mu * f.normal_force);
        } else if (touched) {
            break;
        }
    }
    *vt_out = v.x;
    /* contact-point velocity: v + w x (R n), n = -z: v_x - R w_y */
    return -(v.x - radius * w.y) / vt;
}

static void oblique_impacts(void) {
    double vt_out, ratio, beta;
    const double mu = 0.3, vn = 0.5, vt = 20.0 * mu * vn;
    oblique(0.4, mu, vn, vt, &vt_out, &ratio);
    printf("oblique sliding: v_t' = %.6f (expected %.6f), max |F_t| / (mu F_n) = %.12f\n",
           vt_out, vt - 2.0 * mu * vn, ratio);
    CHECK_CLOSE(vt_out, vt - 2.0 * mu * vn, 1e-3);
    CHECK(ratio <= 1.0 + 1e-12 && ratio > 0.999);
    beta = oblique(1.0 / 14.0, 1e3, 0.1, 0.02, &vt_out, &ratio);
    printf("oblique sticking (G* = E*/14): contact-point velocity reversal %.6f (at most 1)\n",
           beta);
    /* Matched tangential and normal frequencies (k_t / k_n = 2/7 and the
       tangential mass 2m/7 of a solid sphere): a tangential spring of fixed
       stiffness would reverse the contact-point velocity completely.
       Mindlin's stored force is rescaled by a / a_prev while the contact
       shrinks, so that no energy is created; that removes part of the
       tangential energy, and the reversal stays below 1 (0.834 here).
       The contact sticks but for its last instants: the rescaled force
       falls like a, the limit mu F_n like a^3, so the cap is reached just
       before separation, and holds. */
    CHECK(beta > 0.0 && beta <= 1.0 + 3e-3);
    CHECK(ratio <= 1.0 + 1e-12);
}

int main(void) {
    int f64_failures, f32_failures;
    hertz_head_on();
    thornton_ning_batch();
    thornton_ning_cycle();
    oblique_impacts();
    f64_failures = cl_suite(1e-12);
    f32_failures = cl_suite_f32(2e-5);
    printf("third law and bad-input table: %d failure(s) in f64, %d in f32\n", f64_failures,
           f32_failures);
    TEST_EXIT();
}
