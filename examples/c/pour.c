/*
 * pour.c: 1000 polydisperse spheres poured into a box, the C host to copy.
 *
 * What a DEM host does around the contact kernel, in one file:
 *   1. materials -> model specs with the parameter helpers (E*, G*, R*, m*,
 *      Hertz and Mindlin stiffnesses, the EPSD rolling stiffness, dt);
 *   2. a grid (cell list) neighbour search with a skin, rebuilt when a
 *      particle has moved half the skin;
 *   3. one contact history per pair, carried across rebuilds by the pair's
 *      identity and swapped (dc_history_swap) when the rebuilt list sees the
 *      pair as (j, i) instead of (i, j); a new pair starts from zero;
 *   4. the pair and wall forces from the particle arrays in place (the
 *      indexed batch: one call per list, forces and torques accumulated
 *      into the host's arrays), and a semi-implicit Euler step.
 * Laws: Hertz (restitution 0.1) + Mindlin (mu 0.5) + EPSD rolling resistance.
 *
 * Build: cc -std=c99 -O2 pour.c -I include libdemcontact.a -lm -lpthread -ldl
 * Run:   ./pour [steps]    prints key=value lines; exit status 1 when an
 *        invariant fails (a particle outside the box, the wall load at rest
 *        off the weight by more than 1 %, kinetic energy not decayed).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "demcontact.h"

#define N_PARTICLES 1000
#define N_WALLS 5
#define NX 19 /* initial lattice: layers of NX x NX and (NX-1) x (NX-1) sites */

static const double GRAVITY = 9.81;        /* m/s^2, along -z */
static const double DENSITY = 2500.0;      /* kg/m^3 */
static const double YOUNGS = 2e7;          /* Pa */
static const double POISSON = 0.3;
static const double R_MIN = 0.8e-3, R_MAX = 1.2e-3; /* m */
static const double SPACING = 2.45e-3;     /* lattice spacing in a layer (m) */
static const double LAYER = 2.0e-3;        /* distance between layers (m) */
static const double SKIN = 0.3e-3;         /* neighbour-list skin (m) */

/* Stops on any status other than OK, naming the call and the status. */
#define TRY(call)                                                             \
    do {                                                                      \
        enum dc_status s_ = (call);                                           \
        if (s_ != DC_STATUS_OK) {                                             \
            fprintf(stderr, "%s:%d: %s: %s\n", __FILE__, __LINE__, #call,     \
                    dc_status_description((uint32_t)s_));                     \
            exit(2);                                                          \
        }                                                                     \
    } while (0)

/* The particles, as arrays the host owns (the layout of LAMMPS x, v, omega). */
static double x[N_PARTICLES][3], v[N_PARTICLES][3], w[N_PARTICLES][3];
static double f[N_PARTICLES][3], t[N_PARTICLES][3];
static double radius[N_PARTICLES], mass[N_PARTICLES], inertia[N_PARTICLES];
static double x_built[N_PARTICLES][3]; /* positions at the last rebuild */

/* The pair list: pair k is (i, j) = (pairs[k][0], pairs[k][1]), with its
 * history. Two lists: the current one and the previous one (for carrying). */
typedef struct {
    size_t n, cap;
    uint32_t (*pairs)[2];
    dc_history *hist;
} pair_list;

static dc_wall walls[N_WALLS];
static dc_history wall_hist[N_WALLS][N_PARTICLES];
static double box; /* side of the square box (m) */

static uint64_t rng_state = 0x9e3779b97f4a7c15u;
static double uniform(double lo, double hi) { /* xorshift64*, deterministic */
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return lo + (hi - lo) * (double)((rng_state * 2685821657736338717u) >> 11) / 9007199254740992.0;
}

static uint64_t key(uint32_t i, uint32_t j) { /* a pair's identity, either order */
    return i < j ? ((uint64_t)i << 32) | j : ((uint64_t)j << 32) | i;
}

static void push(pair_list *l, uint32_t i, uint32_t j) {
    if (l->n == l->cap) {
        l->cap = l->cap ? 2 * l->cap : 4096;
        l->pairs = realloc(l->pairs, l->cap * sizeof *l->pairs);
        l->hist = realloc(l->hist, l->cap * sizeof *l->hist);
        if (!l->pairs || !l->hist) { fprintf(stderr, "out of memory\n"); exit(2); }
    }
    l->pairs[l->n][0] = i;
    l->pairs[l->n][1] = j;
    memset(&l->hist[l->n], 0, sizeof l->hist[l->n]); /* a new pair starts at zero */
    l->n++;
}

/* Grid neighbour search: cells of side >= the interaction distance, each pair
 * found once from the cell of its first particle (a half stencil of 13
 * neighbour cells plus the cell itself). The order (i, j) of a pair depends
 * on the cells its particles are in, so it can flip between rebuilds, as in
 * any cell- or owner-ordered list. */
static void build_pairs(pair_list *l, double reach) {
    static int head[64 * 64 * 64], next[N_PARTICLES];
    double top = 0;
    for (int i = 0; i < N_PARTICLES; i++) top = fmax(top, x[i][2]);
    int nc[3] = {(int)(box / reach), (int)(box / reach), (int)(top / reach)};
    for (int d = 0; d < 3; d++) nc[d] = nc[d] < 1 ? 1 : nc[d] > 64 ? 64 : nc[d];
    double size[3] = {box / nc[0], box / nc[1], fmax(top, reach) / nc[2]};
    int cell[N_PARTICLES][3];
    for (int c = 0; c < nc[0] * nc[1] * nc[2]; c++) head[c] = -1;
    for (int i = N_PARTICLES - 1; i >= 0; i--) { /* lists in increasing index */
        for (int d = 0; d < 3; d++) {
            int k = (int)floor(x[i][d] / size[d]);
            cell[i][d] = k < 0 ? 0 : k >= nc[d] ? nc[d] - 1 : k;
        }
        int c = (cell[i][2] * nc[1] + cell[i][1]) * nc[0] + cell[i][0];
        next[i] = head[c];
        head[c] = i;
    }
    static const int half[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},  {-1, -1, 1},
                                    {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},
                                    {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
    l->n = 0;
    for (int i = 0; i < N_PARTICLES; i++) {
        for (int s = -1; s < 13; s++) { /* s = -1: the particle's own cell */
            int c3[3];
            for (int d = 0; d < 3; d++) c3[d] = cell[i][d] + (s < 0 ? 0 : half[s][d]);
            if (c3[0] < 0 || c3[1] < 0 || c3[2] < 0 || c3[0] >= nc[0] || c3[1] >= nc[1] ||
                c3[2] >= nc[2])
                continue;
            int j = s < 0 ? next[i] : head[(c3[2] * nc[1] + c3[1]) * nc[0] + c3[0]];
            for (; j >= 0; j = next[j]) {
                double d2 = 0;
                for (int d = 0; d < 3; d++) d2 += (x[j][d] - x[i][d]) * (x[j][d] - x[i][d]);
                double cut = radius[i] + radius[j] + SKIN;
                if (d2 < cut * cut) push(l, (uint32_t)i, (uint32_t)j);
            }
        }
    }
    memcpy(x_built, x, sizeof x);
}

/* Sorting the old list by identity, to find a pair's history by bisection. */
static const pair_list *sort_list;
static int by_key(const void *a, const void *b) {
    uint64_t ka = key(sort_list->pairs[*(const size_t *)a][0], sort_list->pairs[*(const size_t *)a][1]);
    uint64_t kb = key(sort_list->pairs[*(const size_t *)b][0], sort_list->pairs[*(const size_t *)b][1]);
    return (ka > kb) - (ka < kb);
}

/* The history contract on a rebuild: every pair of the new list that was in
 * the old one takes its history, swapped if it is now seen as (j, i); a pair
 * that was not listed starts from zero (set by push). A pair dropped from
 * the list is apart by more than the skin: the kernel had already reset its
 * history to zero (it does so whenever the surfaces separate). */
static void carry_histories(const dc_model *model, const pair_list *old, pair_list *now,
                            size_t *carried, size_t *flipped) {
    size_t *order = malloc((old->n + 1) * sizeof *order);
    if (!order) { fprintf(stderr, "out of memory\n"); exit(2); }
    for (size_t k = 0; k < old->n; k++) order[k] = k;
    sort_list = old;
    qsort(order, old->n, sizeof *order, by_key);
    for (size_t k = 0; k < now->n; k++) {
        uint64_t want = key(now->pairs[k][0], now->pairs[k][1]);
        size_t lo = 0, hi = old->n;
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            uint64_t got = key(old->pairs[order[mid]][0], old->pairs[order[mid]][1]);
            if (got < want) lo = mid + 1; else hi = mid;
        }
        if (lo == old->n || key(old->pairs[order[lo]][0], old->pairs[order[lo]][1]) != want)
            continue;
        now->hist[k] = old->hist[order[lo]];
        ++*carried;
        if (old->pairs[order[lo]][0] != now->pairs[k][0]) { /* seen as (j, i) now */
            TRY(dc_history_swap(model, &now->hist[k]));
            ++*flipped;
        }
    }
    free(order);
}

/* The particle arrays as the kernel reads them, in place (no copy). */
static dc_particle_arrays arrays(void) {
    dc_particle_arrays a = {N_PARTICLES, x[0], v[0], w[0], radius, mass};
    return a;
}

/* Pair forces of the whole list in one call, added into f and t. */
static void pair_forces(const dc_model *model, pair_list *l, double dt) {
    dc_particle_arrays a = arrays();
    size_t bad = 0;
    enum dc_status s = dc_model_evaluate_indexed(model, &a, (const uint32_t *)l->pairs, NULL, l->n, dt, l->hist,
                                                 NULL, f[0], t[0], &bad);
    if (s != DC_STATUS_OK) {
        fprintf(stderr, "pair %zu: %s\n", bad, dc_status_description((uint32_t)s));
        exit(2);
    }
}

/* Wall contacts: per wall, the particles within the skin of it at the last
 * rebuild (no other can reach it before the next one), their histories
 * kept per (wall, particle) in wall_hist and gathered for the call. */
static uint32_t near_wall[N_WALLS][N_PARTICLES];
static size_t n_near[N_WALLS];

static void build_wall_lists(void) {
    for (int k = 0; k < N_WALLS; k++) {
        const dc_wall *wl = &walls[k];
        n_near[k] = 0;
        for (int i = 0; i < N_PARTICLES; i++) {
            double gap = (x[i][0] - wl->point.x) * wl->normal.x + (x[i][1] - wl->point.y) * wl->normal.y +
                         (x[i][2] - wl->point.z) * wl->normal.z - radius[i];
            if (gap < SKIN) near_wall[k][n_near[k]++] = (uint32_t)i;
            else memset(&wall_hist[k][i], 0, sizeof wall_hist[k][i]); /* apart: zero */
        }
    }
}

/* Wall forces, added into f and t; returns the vertical load the walls
 * carry (N): the sum of the vertical forces they exert on the particles. */
static double wall_forces(const dc_model *model, double dt) {
    static dc_history hist[N_PARTICLES];
    static dc_forces out[N_PARTICLES];
    dc_particle_arrays a = arrays();
    double load = 0;
    for (int k = 0; k < N_WALLS; k++) {
        size_t n = n_near[k], bad = 0;
        for (size_t c = 0; c < n; c++) hist[c] = wall_hist[k][near_wall[k][c]];
        enum dc_status s = dc_model_evaluate_indexed_walls(model, &a, near_wall[k], &walls[k], 1, n, dt,
                                                           hist, out, f[0], t[0], &bad);
        if (s != DC_STATUS_OK) {
            fprintf(stderr, "wall %d, contact %zu: %s\n", k, bad, dc_status_description((uint32_t)s));
            exit(2);
        }
        for (size_t c = 0; c < n; c++) {
            wall_hist[k][near_wall[k][c]] = hist[c];
            load += out[c].force.z;
        }
    }
    return load;
}

/* One material pair -> a model: Hertz + Mindlin + EPSD. `wall`: the second
 * body is a rigid wall (E*, G* of one body; R* = R, m* = m). */
static void make_model(int wall, double r_ref, dc_model *model) {
    double e_star, g_star, r_star, k_t, k_r, k_n_roll;
    if (wall) {
        TRY(dc_effective_youngs_modulus_rigid(YOUNGS, POISSON, &e_star));
        TRY(dc_effective_shear_modulus_rigid(YOUNGS, POISSON, &g_star));
        r_star = r_ref;
    } else {
        TRY(dc_effective_youngs_modulus(YOUNGS, POISSON, YOUNGS, POISSON, &e_star));
        TRY(dc_effective_shear_modulus(YOUNGS, POISSON, YOUNGS, POISSON, &g_star));
        TRY(dc_effective_radius(r_ref, r_ref, &r_star));
    }
    /* Rolling stiffness k_r = k_t R*^2 at an overlap of 1 % of R* (the choice
     * of Iwashita & Oda 1998, J. Eng. Mech. 124, 285), turned into the
     * normal_stiffness parameter of the EPSD law (Ai et al. 2011). */
    TRY(dc_mindlin_tangential_stiffness(g_star, r_star, 0.01 * r_star, &k_t));
    k_r = k_t * r_star * r_star;
    const double mu_roll = 0.1; /* mu_r / R* */
    TRY(dc_epsd_normal_stiffness(k_r, mu_roll, r_star, &k_n_roll));

    dc_model_spec spec;
    memset(&spec, 0, sizeof spec); /* every law and option not set is "none" / 0 */
    spec.normal_law = DC_NORMAL_HERTZ;
    spec.hertz.effective_modulus = e_star;
    spec.hertz.damping_form = DC_HERTZ_DAMPING_RESTITUTION;
    spec.hertz.damping_parameter = 0.1;
    spec.tangential_law = DC_TANGENTIAL_MINDLIN;
    spec.mindlin.effective_shear_modulus = g_star;
    spec.mindlin.friction = 0.5;
    spec.mindlin.damping_fraction = 0.3;
    spec.rolling_law = DC_ROLLING_EPSD;
    spec.epsd.rolling_friction = mu_roll;
    spec.epsd.normal_stiffness = k_n_roll;
    spec.epsd.damping_fraction = 0.3;
    spec.epsd.inertia_factor = wall ? 1.4 : 5.6; /* solid spheres: wall, equal pair */
    uint32_t field = DC_FIELD_NONE;
    enum dc_status s = dc_model_prepare(&spec, model, &field);
    if (s != DC_STATUS_OK) {
        fprintf(stderr, "model: %s (field %s)\n", dc_status_description((uint32_t)s), dc_field_name(field));
        exit(2);
    }
}

int main(int argc, char **argv) {
    long steps = argc > 1 ? atol(argv[1]) : 0;
    dc_model pair_model, wall_model;
    double r_mean = 0.5 * (R_MIN + R_MAX), weight = 0;
    make_model(0, r_mean, &pair_model);
    make_model(1, r_mean, &wall_model);

    /* Particles on a loose lattice of square layers, every other layer
     * shifted by half a spacing (so that it falls into the hollows of the
     * one below), random radii and small random velocities. */
    box = NX * SPACING;
    for (int i = 0, layer = 0, site = 0; i < N_PARTICLES; i++, site++) {
        int per_layer = layer % 2 ? (NX - 1) * (NX - 1) : NX * NX, row = layer % 2 ? NX - 1 : NX;
        if (site == per_layer) { layer++; site = 0; i--; continue; }
        double shift = layer % 2 ? 1.0 : 0.5;
        radius[i] = uniform(R_MIN, R_MAX);
        mass[i] = DENSITY * 4.0 / 3.0 * 3.14159265358979323846 * pow(radius[i], 3);
        inertia[i] = 0.4 * mass[i] * radius[i] * radius[i];
        x[i][0] = (site % row + shift) * SPACING;
        x[i][1] = (site / row + shift) * SPACING;
        x[i][2] = R_MAX + 0.2e-3 + layer * LAYER;
        v[i][0] = uniform(-0.05, 0.05);
        v[i][1] = uniform(-0.05, 0.05);
        v[i][2] = uniform(-0.1, 0.0);
        weight += mass[i] * GRAVITY;
    }
    /* Floor z = 0 and four side walls, normals into the box. */
    walls[0] = (dc_wall){{0, 0, 0}, {0, 0, 1}, {0, 0, 0}};
    walls[1] = (dc_wall){{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
    walls[2] = (dc_wall){{box, 0, 0}, {-1, 0, 0}, {0, 0, 0}};
    walls[3] = (dc_wall){{0, 0, 0}, {0, 1, 0}, {0, 0, 0}};
    walls[4] = (dc_wall){{0, box, 0}, {0, -1, 0}, {0, 0, 0}};
    memset(wall_hist, 0, sizeof wall_hist);

    /* Time step: 1/10 of the Hertz impact duration of the lightest pair at the
     * largest expected speed (the fall from the top of the lattice). */
    double m_min = DENSITY * 4.0 / 3.0 * 3.14159265358979323846 * pow(R_MIN, 3), e_star, r_star, m_star, dt;
    double v_max = sqrt(2 * GRAVITY * 3 * LAYER) + 0.1;
    TRY(dc_effective_youngs_modulus(YOUNGS, POISSON, YOUNGS, POISSON, &e_star));
    TRY(dc_effective_radius(R_MIN, R_MIN, &r_star));
    TRY(dc_effective_mass(m_min, m_min, &m_star));
    TRY(dc_timestep_hertz_impact(e_star, r_star, m_star, v_max, 0.1, &dt));
    if (steps <= 0) steps = (long)(0.1 / dt); /* 0.1 s of pour and settling */

    pair_list now = {0, 0, NULL, NULL}, old = {0, 0, NULL, NULL};
    build_pairs(&now, 2 * R_MAX + SKIN);
    build_wall_lists();
    size_t rebuilds = 1, carried = 0, flipped = 0, escaped = 0;
    double ke_max = 0, ke = 0, load = 0, load_sum = 0;
    long load_count = 0;
    for (long step = 0; step < steps; step++) {
        /* Rebuild when a particle has moved half the skin since the last one. */
        double moved2 = 0;
        for (int i = 0; i < N_PARTICLES; i++) {
            double d2 = 0;
            for (int d = 0; d < 3; d++) d2 += (x[i][d] - x_built[i][d]) * (x[i][d] - x_built[i][d]);
            moved2 = fmax(moved2, d2);
        }
        if (moved2 > 0.25 * SKIN * SKIN) {
            pair_list tmp = old; old = now; now = tmp;
            build_pairs(&now, 2 * R_MAX + SKIN);
            carry_histories(&pair_model, &old, &now, &carried, &flipped);
            build_wall_lists();
            rebuilds++;
        }
        memset(f, 0, sizeof f);
        memset(t, 0, sizeof t);
        pair_forces(&pair_model, &now, dt);
        load = wall_forces(&wall_model, dt);
        /* Semi-implicit Euler: velocities from the forces, then positions. */
        ke = 0;
        for (int i = 0; i < N_PARTICLES; i++) {
            f[i][2] -= mass[i] * GRAVITY;
            for (int d = 0; d < 3; d++) {
                v[i][d] += f[i][d] / mass[i] * dt;
                w[i][d] += t[i][d] / inertia[i] * dt;
                x[i][d] += v[i][d] * dt;
                ke += 0.5 * mass[i] * v[i][d] * v[i][d] + 0.5 * inertia[i] * w[i][d] * w[i][d];
            }
            if (x[i][0] < 0 || x[i][0] > box || x[i][1] < 0 || x[i][1] > box || x[i][2] < 0 ||
                x[i][2] > 8 * LAYER)
                escaped++;
        }
        ke_max = fmax(ke_max, ke);
        if ((step + 1) % (steps / 10) == 0)
            fprintf(stderr, "t=%.4f s  kinetic=%.3e J  wall_load/weight=%.4f  pairs=%zu\n",
                    (double)(step + 1) * dt, ke, load / weight, now.n);
        if (step >= steps - steps / 10) { /* the wall load at rest: last tenth */
            load_sum += load;
            load_count++;
        }
    }
    double load_mean = load_sum / (double)load_count, load_error = fabs(load_mean - weight) / weight;
    printf("particles=%d\nsteps=%ld\ndt=%.6e\nrebuilds=%zu\npairs=%zu\ncarried=%zu\nflipped=%zu\n",
           N_PARTICLES, steps, dt, rebuilds, now.n, carried, flipped);
    printf("escaped=%zu\nke_max=%.6e\nke_end=%.6e\nweight=%.6e\nwall_load=%.6e\nload_error=%.3e\n",
           escaped, ke_max, ke, weight, load_mean, load_error);
    free(now.pairs); free(now.hist); free(old.pairs); free(old.hist);
    int ok = escaped == 0 && load_error < 0.01 && ke < 1e-2 * ke_max;
    printf("%s\n", ok ? "OK" : "FAILED");
    return ok ? 0 : 1;
}
