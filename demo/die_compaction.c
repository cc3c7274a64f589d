/*
 * Die compaction of granules with the extended truncated-sphere model
 * (seed 000, sections 4 and 5): a complete DEM host in C99 that uses
 * demcontact through include/demcontact.h only.
 *
 * Scene: monodisperse spheres in a cylindrical die (diameter 11.3 mm), a
 * stationary lower punch (z = 0) and an upper punch (z = h) moving down at
 * constant speed. Two phases: the particles, placed at random with random
 * velocities, settle under gravity below a lid; then the upper punch
 * compresses the bed until the punch pressure reaches a limit.
 *
 * Who does what:
 *   kernel  contact kinematics (dc_contact_sphere_sphere / _wall), the
 *           tangential spring with Coulomb limit and the damping
 *           (dc_model_evaluate), the truncated-sphere normal force
 *           (dc_ts_particle_pass per particle, dc_ts_pair_force per pair),
 *           the Voronoi cells (dc_voronoi_cell_compute) and their
 *           linearised volumes (dc_voronoi_volume_linear);
 *   host    particles, neighbour lists (a cell grid with a Verlet skin),
 *           contact histories, walls, time integration, output.
 *
 * One step (function `step`):
 *   1. neighbour lists: rebuilt when a particle moved by half the skin;
 *      histories are carried over, every cell is recomputed exactly;
 *   2. cells: each particle's volume is the linearised update of its last
 *      exact cell; the cell is recomputed when the kernel's error estimate
 *      exceeds the tolerance, or when a new contact has no face yet;
 *   3. per-particle pass: distances, ids and face areas of the particle's
 *      contacts (neighbours and walls) -> one force estimate per contact;
 *   4. per-pair step: the two estimates -> the normal force; with the
 *      kinematics -> tangential force, damping, torques (dc_model_evaluate);
 *   5. integration (semi-implicit Euler), punch motion, bookkeeping.
 *
 * Units: SI throughout. Usage: die_compaction --help.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "demcontact.h"

/* ------------------------------------------------------------------ */
/* Small helpers                                                        */
/* ------------------------------------------------------------------ */

#define PI 3.14159265358979323846
#define GRAVITY 9.81

static dc_vec3 vec(double x, double y, double z) {
    dc_vec3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}
static dc_vec3 add(dc_vec3 a, dc_vec3 b) { return vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static dc_vec3 sub(dc_vec3 a, dc_vec3 b) { return vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static dc_vec3 scale(dc_vec3 a, double s) { return vec(a.x * s, a.y * s, a.z * s); }
static double dot(dc_vec3 a, dc_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double norm(dc_vec3 a) { return sqrt(dot(a, a)); }

/* Every kernel call returns a status; a failure here is a bug in the host
 * (or an input outside the model's domain): report it and stop. */
static void fail(const char *call, int line, dc_status s) {
    fprintf(stderr, "\ndie_compaction.c:%d: %s: %s\n", line, call, dc_status_description((uint32_t)s));
    exit(2);
}
#define DC(call)                                                                                   \
    do {                                                                                           \
        dc_status s_ = (call);                                                                     \
        if (s_ != DC_STATUS_OK) fail(#call, __LINE__, s_);                                         \
    } while (0)

static void *xcalloc(size_t n, size_t size) {
    void *p = calloc(n ? n : 1, size);
    if (!p) {
        fprintf(stderr, "out of memory\n");
        exit(2);
    }
    return p;
}

/* splitmix64: a reproducible random stream. */
static uint64_t rng_state = 1;
static double uniform(void) {
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

/* ------------------------------------------------------------------ */
/* The four cases of seed 000, Table 1 (density: Table 2, effective)    */
/* ------------------------------------------------------------------ */

typedef struct {
    const char *name;
    double radius;       /* R_p0 (m) */
    int particles;       /* N */
    double hardness;     /* effective hardness H (Pa) */
    double bulk_modulus; /* kappa (Pa) */
    double porosity;     /* phi_0: 0 for the (NP) cases */
    double density;      /* effective granule density (kg/m^3) */
} material;

static const material CASES[4] = {
    {"mcc-p", 0.469e-3, 821, 97.9e6, 6.25e9, 0.105, 1410.0},
    {"mcc-np", 0.469e-3, 821, 97.9e6, 6.25e9, 0.0, 1410.0},
    {"lac-p", 0.522e-3, 662, 53.1e6, 4.17e9, 0.179, 1270.0},
    {"lac-np", 0.522e-3, 662, 53.1e6, 4.17e9, 0.0, 1270.0},
};

/* Seed 000, section 4: tangential spring 100 N/mm, friction 0.5
 * (particle-particle) and 0.1 (particle-wall), damping fraction 0.3. */
#define TANGENTIAL_STIFFNESS 1.0e5
#define FRICTION_PP 0.5
#define FRICTION_PW 0.1
#define DAMPING_FRACTION 0.3

/* A contact enters the per-particle pass when its plane lies within
 * REACH * max(R_p0, R) of the centre, R the particle's truncated-sphere
 * radius at the previous step: the truncated sphere grows past R_p0 where
 * it has few contacts (Eq. 10: +0.5 % at 10 % strain with two; the run
 * reports the largest R / R_p0), and the margin covers one step's growth.
 * Planes the sphere does not reach get zero force, so the margin changes
 * nothing but the cost. */
#define REACH 1.02

/* Contact ids given to the pass: the neighbour's index, or a wall index
 * with the top bit set. Walls: 0 lower punch, 1 upper punch, 2 die. */
#define WALL_ID(w) ((UINT64_C(1) << 63) | (uint64_t)(w))
#define N_WALLS 3
#define LOWER 0
#define UPPER 1
#define DIE 2

/* ------------------------------------------------------------------ */
/* Host data                                                            */
/* ------------------------------------------------------------------ */

typedef struct {
    /* options */
    const material *mat;
    int n;
    double die_radius;    /* m */
    double mass_scale;    /* inertia factor of the compression */
    double settle_scale;  /* inertia factor of the settling */
    double punch_speed;   /* m/s */
    double stop_pressure; /* Pa */
    double dt_factor;     /* time step as a fraction of the critical step */
    int die_planes;       /* M: the die wall is a circumscribed M-gon for the cells */
    double vol_tol;       /* relative linearisation error that triggers an exact cell */
    double out_every;     /* m of punch travel between CSV rows */
    unsigned seed;
    const char *csv;
    int check; /* 1: exit non-zero when an invariant fails */
} options;

typedef struct {
    int n;
    double R, m_real, m, inertia, grav_mass; /* grav_mass: the mass gravity acts on */
    dc_vec3 *x, *v, *w, *f, *t;
    double *radii;

    /* Contact model. */
    dc_ts_params ts_cells; /* Voronoi extension on (compression) */
    dc_ts_params ts_plain; /* P = H, no cells (settling) */
    const dc_ts_params *ts;
    dc_ts_derived derived;
    dc_ts_state *state; /* one per particle (the model's per-particle history) */
    dc_ts_output *out;
    dc_model pp, pw;    /* tangential + damping, particle-particle and -wall */
    double k_pp, k_pw;  /* stiffness behind the damping (see make_models) */

    /* Die and punches. */
    double Rd, h, vh; /* die radius, upper punch height and velocity */
    int M;            /* die planes for the cells */
    double poly_area; /* area of the circumscribed M-gon */

    /* Neighbour lists (CSR): particle i's entries are start[i]..start[i+1]-1,
     * sorted by neighbour index. Per entry k (i -> j): */
    int *start;
    uint32_t *nbr;          /* j */
    int *rev;               /* the entry j -> i */
    double *est;            /* i's force estimate for this contact (N), this step */
    dc_history *hist;       /* contact history, kept in the entry with i < j */
    dc_voronoi_face *face;  /* the face of i's cell with j (exact cell; shared or not) */
    unsigned char *seen;    /* j was within reach when i's cell was computed */
    double *farea;          /* area of that face, 0 if not shared (hot copy) */
    /* The shared faces only, packed at the front of i's range (nsh[i] of
     * them): what the linearised volume needs, with x_j at the exact cell. */
    int *nsh;
    dc_voronoi_face *sface;
    uint32_t *sj;
    dc_vec3 *sxref;
    size_t cap;
    double *rad;            /* per particle: list radius wanted at the next build */
    double *built;          /* per particle: list radius of the current build (with skin) */
    double skin, max_disp;  /* skin; largest displacement since the build */
    dc_vec3 *xbuild;        /* positions at the last list build */
    int *bin_start, *bin_list;

    /* Walls in the per-particle pass: distance and estimate per wall. */
    double (*wdist)[N_WALLS], (*west)[N_WALLS];
    dc_history (*whist)[N_WALLS];

    /* Cells. */
    int use_cells;
    dc_voronoi_workspace *ws;
    dc_voronoi_cell *cell;
    double *vol;          /* current (linearised) volume */
    dc_vec3 *xcell;       /* x_i when its cell was computed */
    double *hcell;        /* h when its cell was computed */
    int max_walls, *nvw;  /* per particle: number of planes given to the cell */
    dc_wall *vw;          /* the planes (n * max_walls) */
    dc_voronoi_face *vwf; /* their faces */
    unsigned char *vwkind;
    int *nsw;             /* the shared wall faces, packed as above */
    dc_voronoi_face *swf;
    unsigned char *swkind;
    double *reach;        /* contact reach of the pass: CONTACT_RANGE max(R_p0, R) */

    /* Statistics. */
    long steps, exact_cells, rebuilds;
    double work, max_radius_ratio;
    long escaped, dropped;
} scene;

/* ------------------------------------------------------------------ */
/* Contact model: truncated sphere (normal), linear spring + Coulomb    */
/* ------------------------------------------------------------------ */

static void make_models(scene *s, const options *o) {
    const material *mt = o->mat;
    dc_ts_spec ts;
    dc_model_spec spec;
    uint32_t bad = DC_FIELD_NONE;

    memset(&ts, 0, sizeof ts);
    ts.radius = mt->radius;
    ts.porosity = mt->porosity;
    ts.hardness = mt->hardness;
    ts.bulk_modulus = mt->bulk_modulus;
    ts.alpha = DC_TS_SEED_ALPHA;
    ts.beta = DC_TS_SEED_BETA;
    ts.single_contact = DC_TS_SINGLE_CONTACT_INITIAL;
    ts.voronoi = DC_TS_VORONOI_ON;
    DC(dc_ts_prepare(&ts, &s->ts_cells));
    DC(dc_ts_derived_values(&s->ts_cells, &s->derived));
    /* Settling: P = H, no cells, and the (NP) lambda for both (P) and (NP),
     * so that the two start from the same packing (under gravity lambda
     * only moves R by parts in 1e7). */
    ts.voronoi = DC_TS_VORONOI_OFF;
    ts.porosity = 0.0;
    DC(dc_ts_prepare(&ts, &s->ts_plain));

    /* The kernel's model descriptor gives the tangential spring, its
     * Coulomb limit and the damping. Its normal slot carries the
     * truncated-sphere force: a linear slot of stiffness k fed with the
     * overlap F_ts / k returns F_ts + c v_n (clamped at 0), c = 2 zeta
     * sqrt(m* k). k only sets the damping: the small-strain stiffness of
     * the truncated sphere, pi H R_p0 for a pair (S ~ pi R_p0 delta) and
     * 2 pi H R_p0 for a wall (S ~ 2 pi R_p0 delta). The Coulomb limit and
     * the rolling law see this normal force. */
    s->k_pp = PI * mt->hardness * mt->radius;
    s->k_pw = 2.0 * PI * mt->hardness * mt->radius;
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.damping_fraction = DAMPING_FRACTION;
    spec.linear_normal.clamp = 1;
    spec.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    spec.coulomb_spring.stiffness = TANGENTIAL_STIFFNESS;
    spec.coulomb_spring.damping_fraction = DAMPING_FRACTION;
    spec.linear_normal.stiffness = s->k_pp;
    spec.coulomb_spring.friction = FRICTION_PP;
    if (dc_model_prepare(&spec, &s->pp, &bad) != DC_STATUS_OK) {
        fprintf(stderr, "bad model field %u\n", (unsigned)bad);
        exit(2);
    }
    spec.linear_normal.stiffness = s->k_pw;
    spec.coulomb_spring.friction = FRICTION_PW;
    if (dc_model_prepare(&spec, &s->pw, &bad) != DC_STATUS_OK) {
        fprintf(stderr, "bad model field %u\n", (unsigned)bad);
        exit(2);
    }
}

static dc_particle particle(const scene *s, int i) {
    dc_particle p;
    p.position = s->x[i];
    p.velocity = s->v[i];
    p.angular_velocity = s->w[i];
    p.radius = s->R;
    p.mass = s->m;
    return p;
}

/* The wall planes of the contacts: punches, and for the die the tangent
 * plane of the cylinder at the point nearest to the particle. */
static dc_wall contact_wall(const scene *s, int i, int w) {
    dc_wall wall;
    memset(&wall, 0, sizeof wall);
    if (w == LOWER) {
        wall.normal = vec(0, 0, 1);
    } else if (w == UPPER) {
        wall.point = vec(0, 0, s->h);
        wall.normal = vec(0, 0, -1);
        wall.velocity = vec(0, 0, s->vh);
    } else {
        double rho = hypot(s->x[i].x, s->x[i].y);
        dc_vec3 e = rho > 0 ? vec(s->x[i].x / rho, s->x[i].y / rho, 0) : vec(1, 0, 0);
        wall.point = scale(e, s->Rd);
        wall.normal = scale(e, -1.0);
    }
    return wall;
}

static double wall_distance(const scene *s, int i, int w) {
    if (w == LOWER) return s->x[i].z;
    if (w == UPPER) return s->h - s->x[i].z;
    return s->Rd - hypot(s->x[i].x, s->x[i].y);
}

/* ------------------------------------------------------------------ */
/* Neighbour lists with history transfer                                */
/* ------------------------------------------------------------------ */

static int cmp_u32(const void *a, const void *b) {
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

/* Builds the lists: j is in i's list (and i in j's) when their centre
 * distance is below max(rad_i, rad_j) + skin; a cell grid of bin size
 * max(rad) + skin finds them. Histories of pairs present in both the old
 * and the new list are carried over. */
static void build_lists(scene *s) {
    double b = 0.0;
    size_t used = 0;
    int i, nx, nz, nbins;
    int *bin_of, *count, *order;
    int *old_start = s->start;
    uint32_t *old_nbr = s->nbr;
    dc_history *old_hist = s->hist;

    for (i = 0; i < s->n; i++) {
        s->built[i] = s->rad[i] + s->skin;
        if (s->built[i] > b) b = s->built[i];
    }
    nx = (int)ceil(2.0 * s->Rd / b) > 0 ? (int)ceil(2.0 * s->Rd / b) : 1;
    nz = (int)ceil((s->h + s->R) / b) > 0 ? (int)ceil((s->h + s->R) / b) : 1;
    nbins = nx * nx * nz;
    bin_of = xcalloc((size_t)s->n, sizeof *bin_of);
    count = xcalloc((size_t)nbins + 1, sizeof *count);
    order = xcalloc((size_t)s->n, sizeof *order);

#define BIN(v, lo, nb) ((int)floor(((v) - (lo)) / b) < 0 ? 0 : ((int)floor(((v) - (lo)) / b) >= (nb) ? (nb) - 1 : (int)floor(((v) - (lo)) / b)))
    for (i = 0; i < s->n; i++) {
        int bx = BIN(s->x[i].x, -s->Rd, nx), by = BIN(s->x[i].y, -s->Rd, nx), bz = BIN(s->x[i].z, 0.0, nz);
        bin_of[i] = (bz * nx + by) * nx + bx;
        count[bin_of[i] + 1]++;
    }
    for (i = 0; i < nbins; i++) count[i + 1] += count[i];
    {
        int *fill = xcalloc((size_t)nbins, sizeof *fill);
        for (i = 0; i < s->n; i++) order[count[bin_of[i]] + fill[bin_of[i]]++] = i;
        free(fill);
    }

    s->start = xcalloc((size_t)s->n + 1, sizeof *s->start);
    s->nbr = xcalloc(s->cap, sizeof *s->nbr);
    for (i = 0; i < s->n; i++) {
        int b0 = bin_of[i], bx = b0 % nx, by = (b0 / nx) % nx, bz = b0 / (nx * nx), dx, dy, dz;
        s->start[i] = (int)used;
        for (dz = -1; dz <= 1; dz++)
            for (dy = -1; dy <= 1; dy++)
                for (dx = -1; dx <= 1; dx++) {
                    int cx = bx + dx, cy = by + dy, cz = bz + dz, c, q;
                    if (cx < 0 || cy < 0 || cz < 0 || cx >= nx || cy >= nx || cz >= nz) continue;
                    c = (cz * nx + cy) * nx + cx;
                    for (q = count[c]; q < count[c + 1]; q++) {
                        int j = order[q];
                        double r = s->built[i] > s->built[j] ? s->built[i] : s->built[j];
                        if (j == i || norm(sub(s->x[j], s->x[i])) >= r) continue;
                        if (used == s->cap) {
                            s->cap *= 2;
                            s->nbr = realloc(s->nbr, s->cap * sizeof *s->nbr);
                            if (!s->nbr) exit(2);
                        }
                        s->nbr[used++] = (uint32_t)j;
                    }
                }
        qsort(s->nbr + s->start[i], used - (size_t)s->start[i], sizeof *s->nbr, cmp_u32);
    }
    s->start[s->n] = (int)used;
#undef BIN

    /* Per-entry arrays, sized to the (possibly grown) capacity. */
    s->hist = xcalloc(s->cap, sizeof *s->hist);
    free(s->rev);
    free(s->est);
    free(s->face);
    free(s->seen);
    free(s->farea);
    free(s->sface);
    free(s->sj);
    free(s->sxref);
    s->rev = xcalloc(s->cap, sizeof *s->rev);
    s->est = xcalloc(s->cap, sizeof *s->est);
    s->face = xcalloc(s->cap, sizeof *s->face);
    s->seen = xcalloc(s->cap, sizeof *s->seen);
    s->farea = xcalloc(s->cap, sizeof *s->farea);
    s->sface = xcalloc(s->cap, sizeof *s->sface);
    s->sj = xcalloc(s->cap, sizeof *s->sj);
    s->sxref = xcalloc(s->cap, sizeof *s->sxref);

    for (i = 0; i < s->n; i++) {
        int k;
        for (k = s->start[i]; k < s->start[i + 1]; k++) {
            /* The reverse entry, by bisection in j's sorted list. */
            int j = (int)s->nbr[k], lo = s->start[j], hi = s->start[j + 1] - 1;
            while (lo < hi) {
                int mid = (lo + hi) / 2;
                if (s->nbr[mid] < (uint32_t)i) lo = mid + 1;
                else hi = mid;
            }
            s->rev[k] = lo;
        }
        /* History storage: a contact keeps its tangential spring across
         * rebuilds. Both lists are sorted, so one merge finds the pairs. */
        if (old_start) {
            int a = old_start[i], ae = old_start[i + 1];
            for (k = s->start[i]; k < s->start[i + 1]; k++) {
                while (a < ae && old_nbr[a] < s->nbr[k]) a++;
                if (a < ae && old_nbr[a] == s->nbr[k]) s->hist[k] = old_hist[a];
            }
        }
    }
    free(old_start);
    free(old_nbr);
    free(old_hist);
    free(bin_of);
    free(count);
    free(order);
    for (i = 0; i < s->n; i++) s->xbuild[i] = s->x[i];
    s->max_disp = 0.0;
    s->rebuilds++;
}

/* ------------------------------------------------------------------ */
/* Cells: exact computation and linearised update                       */
/* ------------------------------------------------------------------ */

/* The planes that bound particle i's cell: the punches and the die as a
 * circumscribed M-gon (planes tangent to the cylinder at the angles
 * 2 pi k / M). Every cell sees the same polygon, so the cells tile the
 * prism exactly; the prism is larger than the cylinder by the factor
 * M tan(pi / M) / pi. Only planes closer than `cutoff` can cut a complete
 * cell (its vertices lie within cutoff / 2), so only those are given. */
static void cell_planes(scene *s, int i, double cutoff) {
    dc_wall *vw = s->vw + (size_t)i * s->max_walls;
    unsigned char *kind = s->vwkind + (size_t)i * s->max_walls;
    int n = 0, k;
    memset(vw, 0, sizeof *vw * (size_t)s->max_walls);
    vw[n].normal = vec(0, 0, 1);
    kind[n++] = LOWER;
    vw[n].point = vec(0, 0, s->h);
    vw[n].normal = vec(0, 0, -1);
    kind[n++] = UPPER;
    for (k = 0; k < s->M; k++) {
        double a = 2.0 * PI * k / s->M;
        dc_vec3 e = vec(cos(a), sin(a), 0);
        if (s->Rd - dot(e, s->x[i]) >= cutoff) continue;
        if (n == s->max_walls) {
            fprintf(stderr, "too many die planes near particle %d\n", i);
            exit(2);
        }
        vw[n].point = scale(e, s->Rd);
        vw[n].normal = scale(e, -1.0);
        kind[n++] = DIE;
    }
    s->nvw[i] = n;
}

/* The cutoff the lists guarantee now for particle i: every particle
 * within it of i is listed (i's list radius less twice the largest
 * displacement since the build). */
static double guaranteed_cutoff(const scene *s, int i) { return s->built[i] - 2.0 * s->max_disp; }

/* Exact cell of particle i; returns the kernel's `complete` flag. */
static int compute_cell(scene *s, int i, double cutoff) {
    const int a = s->start[i], cnt = s->start[i + 1] - s->start[i];
    const size_t wo = (size_t)i * s->max_walls;
    const double near2 = 4.0 * s->reach[i] * s->reach[i];
    int k, n = 0;
    cell_planes(s, i, cutoff);
    DC(dc_voronoi_cell_compute(s->ws, DC_VORONOI_RADICAL, &s->x[i], s->R, s->x, (size_t)s->n, s->radii,
                               (size_t)s->n, s->nbr + a, (size_t)cnt, s->vw + wo, (size_t)s->nvw[i], cutoff,
                               s->R, &s->cell[i], s->face + a, (size_t)cnt, s->vwf + wo,
                               (size_t)s->nvw[i]));
    s->vol[i] = s->cell[i].volume;
    s->xcell[i] = s->x[i];
    s->hcell[i] = s->h;
    /* Keep what the linearised volume needs: the shared faces and the
     * partners' positions now. */
    for (k = a; k < a + cnt; k++) {
        dc_vec3 d = sub(s->x[s->nbr[k]], s->x[i]);
        s->farea[k] = s->face[k].shared ? s->face[k].area : 0.0;
        /* A neighbour within reach without a face is known: no recompute
         * for it (seen); one that comes within reach later is new. */
        s->seen[k] = dot(d, d) < near2 || s->face[k].shared;
        if (!s->face[k].shared) continue;
        s->sface[a + n] = s->face[k];
        s->sj[a + n] = s->nbr[k];
        s->sxref[a + n] = s->x[s->nbr[k]];
        n++;
    }
    s->nsh[i] = n;
    for (k = 0, n = 0; k < s->nvw[i]; k++) {
        if (!s->vwf[wo + k].shared) continue;
        s->swf[wo + n] = s->vwf[wo + k];
        s->swkind[wo + n] = s->vwkind[wo + k];
        n++;
    }
    s->nsw[i] = n;
    s->exact_cells++;
    return s->cell[i].complete != 0;
}

/* Linearised volume of particle i's cell from the displacements of the
 * particle, its face partners and the upper punch since the exact cell;
 * returns the kernel's error estimate (m^3). */
static double update_volume(scene *s, int i, dc_vec3 *scratch, dc_vec3 *wscratch) {
    const int a = s->start[i];
    const size_t wo = (size_t)i * s->max_walls;
    dc_vec3 dx = sub(s->x[i], s->xcell[i]);
    double err;
    int k;
    for (k = 0; k < s->nsh[i]; k++) scratch[k] = sub(s->x[s->sj[a + k]], s->sxref[a + k]);
    for (k = 0; k < s->nsw[i]; k++)
        wscratch[k] = s->swkind[wo + k] == UPPER ? vec(0, 0, s->h - s->hcell[i]) : vec(0, 0, 0);
    DC(dc_voronoi_volume_linear(&s->cell[i], &dx, 0.0, s->sface + a, (size_t)s->nsh[i], scratch,
                                (size_t)s->nsh[i], NULL, 0, s->swf + wo, (size_t)s->nsw[i], wscratch,
                                (size_t)s->nsw[i], &s->vol[i], &err));
    return err;
}

/* Wall face area of particle i's cell for contact wall w (for the die:
 * all its faces on the polygon). */
static double wall_face(const scene *s, int i, int w) {
    const size_t wo = (size_t)i * s->max_walls;
    double a = 0.0;
    int k;
    for (k = 0; k < s->nsw[i]; k++)
        if (s->swkind[wo + k] == w) a += s->swf[wo + k].area;
    return a;
}

/* Rebuilds the lists and recomputes every cell exactly. Each particle's
 * list radius follows its cell: 1.1 times the cell's security distance
 * (the centre distance within which every particle must be listed for the
 * cell to be exact), at least twice the contact reach; a cell that comes
 * out incomplete widens its radius and the lists are built again. */
static void rebuild(scene *s) {
    for (;;) {
        int i, complete = 1;
        build_lists(s);
        if (!s->use_cells) return;
        for (i = 0; i < s->n; i++)
            if (!compute_cell(s, i, s->built[i])) {
                s->rad[i] *= 1.25;
                complete = 0;
            }
        if (complete) break;
    }
}

/* The list radius particle i asks for at the next build. */
static void want_radius(scene *s, int i) {
    double want = s->use_cells ? 1.1 * s->cell[i].security_distance : 0.0;
    s->rad[i] = want > 2.0 * s->reach[i] ? want : 2.0 * s->reach[i];
}

/* ------------------------------------------------------------------ */
/* One time step                                                        */
/* ------------------------------------------------------------------ */

/* Per-particle pass for particle i: its contacts (neighbours whose contact
 * plane is within reach, and walls) -> one force estimate each. */
static void particle_pass(scene *s, int i) {
    double dist[DC_TS_CAPACITY], area[DC_TS_CAPACITY], force[DC_TS_CAPACITY];
    uint64_t ids[DC_TS_CAPACITY];
    int slot[DC_TS_CAPACITY], nc = 0, k, w;
    const double reach = s->reach[i], reach2 = 4.0 * reach * reach;
    const int room = DC_TS_CAPACITY - N_WALLS;

    for (k = s->start[i]; k < s->start[i + 1]; k++) {
        dc_vec3 dv = sub(s->x[s->nbr[k]], s->x[i]);
        double d2 = dot(dv, dv), r_i, r_j;
        int q;
        s->est[k] = 0.0;
        if (d2 >= reach2) continue;
        /* The contact plane (radical plane; d/2 for equal radii). */
        DC(dc_ts_contact_distances(sqrt(d2), s->R, s->R, DC_TS_PLANE_RADICAL, &r_i, &r_j));
        /* Keep the `room` nearest planes, sorted (insertion); beyond the
         * kernel's capacity the farthest planes, which the sphere is the
         * least likely to reach, are left out (counted in `dropped`). */
        if (nc == room && r_i >= dist[nc - 1]) {
            s->dropped++;
            continue;
        }
        if (nc == room) {
            s->dropped++;
            nc--;
        }
        for (q = nc; q > 0 && dist[q - 1] > r_i; q--) {
            dist[q] = dist[q - 1];
            ids[q] = ids[q - 1];
            area[q] = area[q - 1];
            slot[q] = slot[q - 1];
        }
        dist[q] = r_i;
        ids[q] = s->nbr[k];
        area[q] = s->farea[k];
        slot[q] = k;
        nc++;
    }
    for (w = 0; w < N_WALLS; w++) {
        double r = wall_distance(s, i, w);
        s->wdist[i][w] = r;
        s->west[i][w] = 0.0;
        if (r >= reach) continue;
        dist[nc] = r > 0.01 * s->R ? r : 0.01 * s->R;
        ids[nc] = WALL_ID(w);
        area[nc] = s->use_cells ? wall_face(s, i, w) : 0.0;
        slot[nc++] = -1 - w;
    }
    DC(dc_ts_particle_pass(s->ts, &s->state[i], dist, (size_t)nc, ids, (size_t)nc, s->use_cells ? area : NULL,
                           s->use_cells ? (size_t)nc : 0, s->use_cells ? s->vol[i] : 1.0, force, (size_t)nc, NULL,
                           0, &s->out[i]));
    for (k = 0; k < nc; k++) {
        if (slot[k] >= 0) s->est[slot[k]] = force[k];
        else s->west[i][-1 - slot[k]] = force[k];
    }
    /* The truncated sphere may grow past R_p0 (Eqs. 10, 13): the next
     * pass must see every plane it can reach. */
    s->reach[i] = REACH * (s->out[i].radius > s->R ? s->out[i].radius : s->R);
    if (s->out[i].radius / s->R > s->max_radius_ratio) s->max_radius_ratio = s->out[i].radius / s->R;
}

typedef struct {
    double upper, lower; /* punch forces (N) */
    int pairs, wall_contacts;
} step_stats;

/* Per-pair step: normal force from the two estimates, then kinematics,
 * tangential force, damping and torques from the kernel's model. */
static void contact_forces(scene *s, double dt, step_stats *st) {
    int i, k, w;
    for (i = 0; i < s->n; i++) {
        dc_particle a = particle(s, i);
        for (k = s->start[i]; k < s->start[i + 1]; k++) {
            int j = (int)s->nbr[k];
            double F;
            dc_particle b;
            dc_contact c;
            dc_forces fo;
            if (j < i) continue; /* each pair once, history in the i < j entry */
            if (s->est[k] <= 0.0 && s->est[s->rev[k]] <= 0.0) {
                memset(&s->hist[k], 0, sizeof s->hist[k]); /* no contact: history restarts */
                continue;
            }
            DC(dc_ts_pair_force(s->est[k], s->est[s->rev[k]], DC_TS_COMBINE_MEAN, &F));
            b = particle(s, j);
            DC(dc_contact_sphere_sphere(&a, &b, &c));
            c.overlap = F / s->k_pp; /* the normal slot returns F (+ damping) */
            DC(dc_model_evaluate(&s->pp, &c, dt, &s->hist[k], &fo));
            s->f[i] = add(s->f[i], fo.force);
            s->f[j] = sub(s->f[j], fo.force);
            s->t[i] = add(s->t[i], fo.torque_i);
            s->t[j] = add(s->t[j], fo.torque_j);
            st->pairs++;
        }
        for (w = 0; w < N_WALLS; w++) {
            dc_wall wall;
            dc_contact c;
            dc_forces fo;
            if (s->west[i][w] <= 0.0) {
                memset(&s->whist[i][w], 0, sizeof s->whist[i][w]);
                continue;
            }
            wall = contact_wall(s, i, w);
            DC(dc_contact_sphere_wall(&a, &wall, &c));
            c.overlap = s->west[i][w] / s->k_pw;
            DC(dc_model_evaluate(&s->pw, &c, dt, &s->whist[i][w], &fo));
            s->f[i] = add(s->f[i], fo.force);
            s->t[i] = add(s->t[i], fo.torque_i);
            if (w == UPPER) st->upper -= fo.force.z;
            if (w == LOWER) st->lower += fo.force.z;
            st->wall_contacts++;
        }
    }
}

static void step(scene *s, const options *o, double dt, step_stats *st, dc_vec3 *scratch, dc_vec3 *wscratch) {
    int i;

    /* 1. Lists (and all cells) when a particle moved by half the skin. */
    if (2.0 * s->max_disp > s->skin) {
        for (i = 0; i < s->n; i++) want_radius(s, i);
        rebuild(s);
    }

    /* 2. Cells: linearised volume; exact when the estimate exceeds the
     *    tolerance or a contact appeared that has no face yet. */
    if (s->use_cells) {
        int wider = 0;
        const double tol = o->vol_tol * s->derived.solid_volume;
        for (i = 0; i < s->n; i++) {
            const double near2 = 4.0 * s->reach[i] * s->reach[i];
            /* The volume matters only below V1 (above it P = H) and, for
             * the face areas, past X_c. */
            const double err = update_volume(s, i, scratch, wscratch);
            int k, exact = err > tol && (s->vol[i] - err < s->derived.v1 ||
                                         s->out[i].regime == DC_TS_REGIME_EXTRAPOLATED);
            for (k = s->start[i]; k < s->start[i + 1] && !exact; k++) {
                dc_vec3 d;
                if (s->seen[k]) continue;
                d = sub(s->x[s->nbr[k]], s->x[i]);
                exact = dot(d, d) < near2;
            }
            if (exact && !compute_cell(s, i, guaranteed_cutoff(s, i))) {
                s->rad[i] = 1.25 * s->built[i];
                wider = 1;
            }
        }
        if (wider) rebuild(s); /* a cell needs a longer list */
    }

    /* 3. Per-particle pass. */
    for (i = 0; i < s->n; i++) particle_pass(s, i);

    /* 4. Per-pair step. */
    memset(s->f, 0, sizeof *s->f * (size_t)s->n);
    memset(s->t, 0, sizeof *s->t * (size_t)s->n);
    memset(st, 0, sizeof *st);
    contact_forces(s, dt, st);

    /* 5. Integration (semi-implicit Euler) and the punch. */
    for (i = 0; i < s->n; i++) {
        s->f[i].z -= s->grav_mass * GRAVITY;
        s->v[i] = add(s->v[i], scale(s->f[i], dt / s->m));
        s->w[i] = add(s->w[i], scale(s->t[i], dt / s->inertia));
        s->x[i] = add(s->x[i], scale(s->v[i], dt));
        {
            dc_vec3 d = sub(s->x[i], s->xbuild[i]);
            if (dot(d, d) > s->max_disp * s->max_disp) s->max_disp = sqrt(dot(d, d));
        }
        if (hypot(s->x[i].x, s->x[i].y) > s->Rd || s->x[i].z < 0.0 || s->x[i].z > s->h) s->escaped++;
    }
    s->work += st->upper * (-s->vh) * dt;
    s->h += s->vh * dt;
    s->steps++;
}

/* ------------------------------------------------------------------ */
/* Output                                                               */
/* ------------------------------------------------------------------ */

typedef struct {
    double height, p_upper, p_lower, z_pp, z_all, rattlers, extrapolated, capped, hardness, interpolated, bulk,
        kinetic, volume_rel, max_radius;
} row;

static double kinetic_energy(const scene *s) {
    double e = 0.0;
    int i;
    for (i = 0; i < s->n; i++) e += 0.5 * s->m * dot(s->v[i], s->v[i]) + 0.5 * s->inertia * dot(s->w[i], s->w[i]);
    return e;
}

static row measure(const scene *s, const step_stats *st, double p_upper, double p_lower) {
    row r;
    int i, loaded = 0;
    double vsum = 0.0;
    memset(&r, 0, sizeof r);
    r.height = s->h;
    r.p_upper = p_upper;
    r.p_lower = p_lower;
    for (i = 0; i < s->n; i++) {
        const dc_ts_output *o = &s->out[i];
        if (o->loaded == 0) r.rattlers += 1;
        if (o->regime == DC_TS_REGIME_EXTRAPOLATED) r.extrapolated += 1;
        if (o->face_capped > 0) r.capped += 1;
        if (o->branch == DC_TS_BRANCH_HARDNESS) r.hardness += 1;
        if (o->branch == DC_TS_BRANCH_INTERPOLATED) r.interpolated += 1;
        if (o->branch == DC_TS_BRANCH_BULK) r.bulk += 1;
        loaded += (int)o->loaded;
        vsum += s->vol[i];
        if (o->radius / s->R > r.max_radius) r.max_radius = o->radius / s->R;
    }
    r.z_pp = 2.0 * st->pairs / s->n;
    r.z_all = (double)(2 * st->pairs + st->wall_contacts) / s->n;
    (void)loaded;
    r.rattlers /= s->n;
    r.extrapolated /= s->n;
    r.capped /= s->n;
    r.hardness /= s->n;
    r.interpolated /= s->n;
    r.bulk /= s->n;
    r.kinetic = kinetic_energy(s);
    r.volume_rel = s->use_cells ? vsum / (s->poly_area * s->h) - 1.0 : 0.0;
    return r;
}

static int row_finite(const row *r) {
    const double *p = &r->height;
    size_t k;
    for (k = 0; k < sizeof *r / sizeof(double); k++)
        if (!isfinite(p[k])) return 0;
    return 1;
}

/* ------------------------------------------------------------------ */
/* Setup: random placement, settling                                    */
/* ------------------------------------------------------------------ */

static void place_particles(scene *s, double column) {
    const double rmax = s->Rd - 1.001 * s->R;
    int i = 0;
    long tries = 0;
    while (i < s->n) {
        double a = 2.0 * PI * uniform(), r = rmax * sqrt(uniform());
        dc_vec3 p = vec(r * cos(a), r * sin(a), s->R * 1.001 + (column - 2.002 * s->R) * uniform());
        int j, ok = 1;
        for (j = 0; j < i && ok; j++) ok = norm(sub(p, s->x[j])) > 2.002 * s->R;
        if (++tries > 1000L * s->n) {
            fprintf(stderr, "cannot place %d particles in the column\n", s->n);
            exit(2);
        }
        if (!ok) continue;
        s->x[i] = p;
        /* Random initial velocities, each component in +-0.05 m/s. */
        s->v[i] = vec(0.1 * (uniform() - 0.5), 0.1 * (uniform() - 0.5), 0.1 * (uniform() - 0.5));
        i++;
    }
}

static double critical_step(double mass, double stiffness) {
    double dt;
    DC(dc_timestep_cundall_strack(mass, stiffness, &dt));
    return dt;
}

/* Time step of the compression: the Cundall-Strack step 2 sqrt(m / k) times
 * dt_factor, for a particle with 14 contacts of stiffness
 *   4 pi H R_p0        truncated sphere: pi H R_p0 at small strain
 *                      (S ~ pi R_p0 delta); the contacts of one particle are
 *                      coupled through R (Eq. 7) and near X_c the stiffest
 *                      mode (all planes moving together) reaches 3.4 times
 *                      that (6 contacts, Eq. 7 differentiated numerically),
 * + k_t                tangential spring,
 * + kappa V_s^(1/3) q  the pressure's response to the cell volume,
 *                      kappa S^2 / V_s with the face area S <= 4 r_m^2 =
 *                      4 (V_s / 8)^(2/3), scaled by q = dP/dV / (kappa / V_s):
 *                      0 above V1, s^(alpha - 1) in the interpolation
 *                      (s = (V1 - V) / (V1 - V2), Eq. 2), 1 below V2,
 * q the largest over the particles. The step only ever shrinks. */
static double stable_step(const scene *s, const options *o) {
    const double v1 = s->derived.v1, v2 = s->derived.v2;
    double q = 0.0, k;
    int i;
    for (i = 0; i < s->n; i++) {
        double v = s->vol[i];
        if (v <= v2) q = 1.0;
        else if (v < v1 && pow((v1 - v) / (v1 - v2), DC_TS_SEED_ALPHA - 1.0) > q)
            q = pow((v1 - v) / (v1 - v2), DC_TS_SEED_ALPHA - 1.0);
    }
    k = 14.0 * (4.0 * PI * o->mat->hardness * s->R + TANGENTIAL_STIFFNESS +
                o->mat->bulk_modulus * cbrt(s->derived.solid_volume) * q);
    return o->dt_factor * critical_step(s->m, k);
}

static void usage(void) {
    printf("die_compaction: seed 000 confined compression through demcontact.h\n"
           "  --case NAME          mcc-p (default), mcc-np, lac-p, lac-np (seed 000 Table 1)\n"
           "  --particles N        number of particles (default: Table 1)\n"
           "  --die-diameter D     m (default 11.3e-3)\n"
           "  --mass-scale S       inertia factor in compression (default 1e7)\n"
           "  --settle-scale S     inertia factor in settling (default 1000)\n"
           "  --punch-speed V      m/s (default 4.17e-4 = 25 mm/min, the experiment's)\n"
           "  --stop-pressure P    Pa (default 300e6)\n"
           "  --dt-factor F        fraction of the critical step (default 0.5)\n"
           "  --die-planes M       polygon of the die for the cells (default 96)\n"
           "  --volume-tolerance T linearisation error / V_s that triggers an exact cell (default 1e-4)\n"
           "  --output-every H     m of punch travel between CSV rows (default 1e-5)\n"
           "  --seed K             random seed (default 1)\n"
           "  --csv FILE           output (default die_compaction_<case>.csv)\n"
           "  --check              exit 1 if an invariant fails\n");
}

static void parse(int argc, char **argv, options *o) {
    int i;
    memset(o, 0, sizeof *o);
    o->mat = &CASES[0];
    o->die_radius = 0.5 * 11.3e-3;
    o->mass_scale = 1e7;
    o->settle_scale = 1000.0;
    o->punch_speed = 25e-3 / 60.0;
    o->stop_pressure = 300e6;
    o->dt_factor = 0.5;
    o->die_planes = 96;
    o->vol_tol = 1e-4;
    o->out_every = 1e-5;
    o->seed = 1;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int k, known = 1;
        if (!strcmp(a, "--help")) {
            usage();
            exit(0);
        } else if (!strcmp(a, "--check")) {
            o->check = 1;
            continue;
        }
        if (!v) {
            fprintf(stderr, "%s needs a value\n", a);
            exit(2);
        }
        i++;
        if (!strcmp(a, "--case")) {
            o->mat = NULL;
            for (k = 0; k < 4; k++)
                if (!strcmp(v, CASES[k].name)) o->mat = &CASES[k];
            if (!o->mat) {
                fprintf(stderr, "unknown case %s\n", v);
                exit(2);
            }
        } else if (!strcmp(a, "--particles")) o->n = atoi(v);
        else if (!strcmp(a, "--die-diameter")) o->die_radius = 0.5 * atof(v);
        else if (!strcmp(a, "--mass-scale")) o->mass_scale = atof(v);
        else if (!strcmp(a, "--settle-scale")) o->settle_scale = atof(v);
        else if (!strcmp(a, "--punch-speed")) o->punch_speed = atof(v);
        else if (!strcmp(a, "--stop-pressure")) o->stop_pressure = atof(v);
        else if (!strcmp(a, "--dt-factor")) o->dt_factor = atof(v);
        else if (!strcmp(a, "--die-planes")) o->die_planes = atoi(v);
        else if (!strcmp(a, "--volume-tolerance")) o->vol_tol = atof(v);
        else if (!strcmp(a, "--output-every")) o->out_every = atof(v);
        else if (!strcmp(a, "--seed")) o->seed = (unsigned)atoi(v);
        else if (!strcmp(a, "--csv")) o->csv = v;
        else known = 0;
        if (!known) {
            fprintf(stderr, "unknown option %s (see --help)\n", a);
            exit(2);
        }
    }
    if (o->n <= 0) o->n = o->mat->particles;
}

static void progress(const options *o, const char *phase, const scene *s, double p, double z, double t0) {
    static double last = -1.0;
    double now = (double)clock() / CLOCKS_PER_SEC;
    if (now - last < 0.5) return;
    last = now;
    fprintf(stderr, "\r[%s] %-8s h = %6.3f mm  P = %7.2f MPa  Z = %5.2f  steps %8ld  exact cells %8ld  %5.0f s ",
            o->mat->name, phase, s->h * 1e3, p * 1e-6, z, s->steps, s->exact_cells, now - t0);
    fflush(stderr);
}

/* ------------------------------------------------------------------ */
/* main                                                                 */
/* ------------------------------------------------------------------ */

int main(int argc, char **argv) {
    options o;
    scene sc, *s = &sc;
    step_stats st;
    dc_vec3 *scratch, *wscratch;
    char csv_name[256];
    FILE *csv;
    double vp, column, dt, t0 = (double)clock() / CLOCKS_PER_SEC, die_area, next_row, p_acc = 0.0, pl_acc = 0.0;
    double h_np, h_p, h_start, voidage, last_p = 0.0, vmin = 1e300;
    long acc = 0, settle_steps;
    double settle_cpu;
    int i, failures = 0;

    parse(argc, argv, &o);
    rng_state = 0x5EED0000u + o.seed;
    memset(s, 0, sizeof *s);
    s->n = o.n;
    s->R = o.mat->radius;
    s->Rd = o.die_radius;
    s->M = o.die_planes;
    s->poly_area = s->M * s->Rd * s->Rd * tan(PI / s->M);
    vp = 4.0 / 3.0 * PI * s->R * s->R * s->R;
    s->m_real = o.mat->density * vp;
    die_area = PI * s->Rd * s->Rd;
    make_models(s, &o);

    s->x = xcalloc((size_t)s->n, sizeof *s->x);
    s->v = xcalloc((size_t)s->n, sizeof *s->v);
    s->w = xcalloc((size_t)s->n, sizeof *s->w);
    s->f = xcalloc((size_t)s->n, sizeof *s->f);
    s->t = xcalloc((size_t)s->n, sizeof *s->t);
    s->radii = xcalloc((size_t)s->n, sizeof *s->radii);
    s->state = xcalloc((size_t)s->n, sizeof *s->state);
    s->out = xcalloc((size_t)s->n, sizeof *s->out);
    s->xbuild = xcalloc((size_t)s->n, sizeof *s->xbuild);
    s->wdist = xcalloc((size_t)s->n, sizeof *s->wdist);
    s->west = xcalloc((size_t)s->n, sizeof *s->west);
    s->whist = xcalloc((size_t)s->n, sizeof *s->whist);
    s->cell = xcalloc((size_t)s->n, sizeof *s->cell);
    s->vol = xcalloc((size_t)s->n, sizeof *s->vol);
    s->xcell = xcalloc((size_t)s->n, sizeof *s->xcell);
    s->hcell = xcalloc((size_t)s->n, sizeof *s->hcell);
    s->nvw = xcalloc((size_t)s->n, sizeof *s->nvw);
    s->max_walls = 2 + s->M;
    s->vw = xcalloc((size_t)s->n * s->max_walls, sizeof *s->vw);
    s->vwf = xcalloc((size_t)s->n * s->max_walls, sizeof *s->vwf);
    s->vwkind = xcalloc((size_t)s->n * s->max_walls, sizeof *s->vwkind);
    s->nsw = xcalloc((size_t)s->n, sizeof *s->nsw);
    s->swf = xcalloc((size_t)s->n * s->max_walls, sizeof *s->swf);
    s->swkind = xcalloc((size_t)s->n * s->max_walls, sizeof *s->swkind);
    s->nsh = xcalloc((size_t)s->n, sizeof *s->nsh);
    s->reach = xcalloc((size_t)s->n, sizeof *s->reach);
    s->rad = xcalloc((size_t)s->n, sizeof *s->rad);
    s->built = xcalloc((size_t)s->n, sizeof *s->built);
    s->ws = xcalloc(1, sizeof *s->ws); /* 64 KiB: one per thread */
    s->cap = (size_t)s->n * 64;
    scratch = xcalloc(4096, sizeof *scratch);
    wscratch = xcalloc((size_t)s->max_walls, sizeof *wscratch);
    for (i = 0; i < s->n; i++) {
        s->radii[i] = s->R;
        s->reach[i] = REACH * s->R;
        DC(dc_ts_state_reset(&s->state[i]));
    }

    /* Zero-porosity heights: all solid volume in the die (Fig. 7's dotted
     * lines): N V_s / A with V_s = (1 - phi_0) V_p0; for (NP) V_s = V_p0. */
    h_p = s->n * s->derived.solid_volume / die_area;
    h_np = s->n * vp / die_area;

    /* ---- Settling: random positions (solid fraction 0.3) and velocities,
     * gravity, a lid above; no cells (P = H: every cell is far above V1 in
     * a loose packing, checked below). Inertia scaled by settle_scale with
     * gravity acting on the scaled mass: free fall is unchanged, contacts
     * ring sqrt(settle_scale) times slower. */
    column = s->n * vp / (0.3 * PI * (s->Rd - s->R) * (s->Rd - s->R));
    s->h = column;
    place_particles(s, column);
    s->m = o.settle_scale * s->m_real;
    s->inertia = 0.4 * s->m * s->R * s->R;
    s->grav_mass = s->m;
    s->ts = &s->ts_plain;
    s->use_cells = 0;
    s->skin = 1.0 * s->R; /* fast particles: a wide skin, few rebuilds */
    for (i = 0; i < s->n; i++) s->rad[i] = 2.0 * REACH * s->R;
    dt = 0.2 * critical_step(s->m, s->k_pw + TANGENTIAL_STIFFNESS);
    rebuild(s);
    for (;;) {
        double vmax = 0.0;
        step(s, &o, dt, &st, scratch, wscratch);
        for (i = 0; i < s->n; i++)
            if (norm(s->v[i]) > vmax) vmax = norm(s->v[i]);
        progress(&o, "settle", s, 0.0, 2.0 * st.pairs / s->n, t0);
        /* Settled: after the free-fall time of the column, once no
         * particle moves faster than 1 mm/s. */
        if (s->steps * dt > sqrt(2.0 * column / GRAVITY) && vmax < 1e-3) break;
        if (s->steps * dt > 2.0) break;
    }
    settle_steps = s->steps;
    settle_cpu = (double)clock() / CLOCKS_PER_SEC - t0;
    {
        double top = 0.0;
        for (i = 0; i < s->n; i++)
            if (s->x[i].z > top) top = s->x[i].z;
        h_start = top + s->R;
        voidage = 1.0 - s->n * vp / (die_area * h_start);
    }
    for (i = 0; i < s->n; i++) {
        if (s->out[i].regime != DC_TS_REGIME_TRUNCATED_SPHERE) {
            fprintf(stderr, "particle %d past X_c after settling\n", i);
            failures++;
        }
        DC(dc_ts_state_reset(&s->state[i])); /* start the compression undeformed */
        s->reach[i] = REACH * s->R;
    }

    /* ---- Compression: cells on, the upper punch from just above the bed
     * down at punch_speed. Inertia scaled by mass_scale; gravity stays the
     * weight the bed settled under (settle_scale times the real weight),
     * so the settled contacts do not spring open when the masses change.
     * Time step: stable_step. */
    s->m = o.mass_scale * s->m_real;
    s->inertia = 0.4 * s->m * s->R * s->R;
    for (i = 0; i < s->n; i++) s->v[i] = s->w[i] = vec(0, 0, 0);
    s->h = h_start;
    s->vh = -o.punch_speed;
    s->ts = &s->ts_cells;
    s->use_cells = 1;
    for (i = 0; i < s->n; i++) s->rad[i] = 3.0 * s->R;
    s->skin = 0.3 * s->R;
    rebuild(s);
    for (i = 0; i < s->n; i++)
        if (s->vol[i] / s->derived.v1 < vmin) vmin = s->vol[i] / s->derived.v1;
    dt = stable_step(s, &o);

    if (o.csv) snprintf(csv_name, sizeof csv_name, "%s", o.csv);
    else snprintf(csv_name, sizeof csv_name, "die_compaction_%s.csv", o.mat->name);
    csv = fopen(csv_name, "w");
    if (!csv) {
        fprintf(stderr, "cannot write %s\n", csv_name);
        return 2;
    }
    /* Header: key=value pairs (read by examples/die_compaction_figures.rs). */
    fprintf(csv, "# die compaction (seed 000) case=%s particles=%d radius_m=%g hardness_pa=%g bulk_modulus_pa=%g "
                 "porosity=%g density_kg_m3=%g\n",
            o.mat->name, s->n, s->R, o.mat->hardness, o.mat->bulk_modulus, o.mat->porosity, o.mat->density);
    fprintf(csv, "# die_diameter_m=%g die_planes=%d mass_scale=%g settle_scale=%g punch_speed_m_s=%g dt_factor=%g volume_tolerance=%g "
                 "settled_height_m=%g voidage=%.4f\n",
            2 * s->Rd, s->M, o.mass_scale, o.settle_scale, o.punch_speed, o.dt_factor, o.vol_tol, h_start, voidage);
    fprintf(csv, "# zero_porosity_height_m=%g (N V_s / A; V_s = (1 - phi_0) V_p0) solid_height_np_m=%g (N V_p0 / A)\n",
            h_p, h_np);
    fprintf(csv, "height_mm,pressure_upper_mpa,pressure_lower_mpa,coordination,coordination_walls,frac_no_contact,"
                 "frac_extrapolated,frac_face_capped,frac_hardness,frac_interpolated,frac_bulk,kinetic_j,work_j,"
                 "volume_sum_rel,max_radius_ratio,dt_s,steps,exact_cells\n");

    next_row = s->h - o.out_every;
    for (;;) {
        double dt_now = stable_step(s, &o);
        if (dt_now < dt) dt = dt_now;
        step(s, &o, dt, &st, scratch, wscratch);
        p_acc += st.upper / die_area;
        pl_acc += st.lower / die_area;
        acc++;
        progress(&o, "compress", s, st.upper / die_area, 2.0 * st.pairs / s->n, t0);
        if (s->h <= next_row) {
            row r = measure(s, &st, p_acc / acc, pl_acc / acc);
            if (!row_finite(&r)) {
                fprintf(stderr, "\nnon-finite value at h = %g\n", s->h);
                failures++;
                break;
            }
            fprintf(csv, "%.5f,%.6g,%.6g,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.6g,%.6g,%.3e,%.4f,%.4g,%ld,%ld\n",
                    r.height * 1e3, r.p_upper * 1e-6, r.p_lower * 1e-6, r.z_pp, r.z_all, r.rattlers, r.extrapolated,
                    r.capped, r.hardness, r.interpolated, r.bulk, r.kinetic, s->work, r.volume_rel, r.max_radius, dt, s->steps,
                    s->exact_cells);
            next_row -= o.out_every;
            last_p = r.p_upper;
            p_acc = pl_acc = 0.0;
            acc = 0;
            if (last_p >= o.stop_pressure || s->h < 0.8 * h_p) break;
        }
    }
    fclose(csv);

    /* Final checks: every cell exact, their volumes against the prism. */
    {
        double vsum = 0.0, max_built = 0.0;
        int complete = 1;
        for (i = 0; i < s->n; i++)
            if (s->built[i] > max_built) max_built = s->built[i];
        for (i = 0; i < s->n; i++) {
            complete &= compute_cell(s, i, guaranteed_cutoff(s, i));
            vsum += s->vol[i];
        }
        fprintf(stderr, "\n");
        printf("case=%s particles=%d settle_steps=%ld compress_steps=%ld dt=%.4g settled_height_mm=%.4f voidage=%.4f "
               "min_V_over_V1_start=%.4f final_height_mm=%.4f final_pressure_mpa=%.2f zero_porosity_mm=%.4f,%.4f "
               "list_radius_R=%.3f list_entries=%.1f escaped=%ld dropped_planes=%ld max_R_ratio=%.5f exact_cells=%ld rebuilds=%ld cells_complete=%d "
               "volume_sum_vs_prism=%.6e volume_sum_vs_cylinder=%.6e kinetic_over_work=%.3e settle_cpu_s=%.1f cpu_s=%.1f\n",
               o.mat->name, s->n, settle_steps, s->steps - settle_steps, dt, h_start * 1e3, voidage, vmin, s->h * 1e3,
               last_p * 1e-6, h_p * 1e3, h_np * 1e3, max_built / s->R, (double)s->start[s->n] / s->n, s->escaped, s->dropped, s->max_radius_ratio, s->exact_cells, s->rebuilds,
               complete, vsum / (s->poly_area * s->h) - 1.0, vsum / (die_area * s->h) - 1.0,
               kinetic_energy(s) / s->work, settle_cpu, (double)clock() / CLOCKS_PER_SEC - t0);
        if (o.check) {
            if (s->escaped) failures++;
            if (!complete || fabs(vsum / (s->poly_area * s->h) - 1.0) > 1e-9) failures++;
        }
    }
    printf("wrote %s\n", csv_name);
    return o.check && failures ? 1 : 0;
}
