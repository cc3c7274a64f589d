/* One precision of the floors: included by floor.c with
 * R (the float type), S (name suffix), SQRT, EPS, MINPOS, CHECKED, C (name
 * suffix of the variant). Every expression follows the kernel's order of
 * operations (src/geometry.rs, src/contact.rs and the laws), so that the
 * results agree to the last bit where the compilers round alike. */

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define CAT3(a, b, c) CAT(CAT(a, b), c)
#define V CAT(floor_vec3, S)
#define P CAT(floor_params, S)
#define B CAT(floor_bodies, S)
#define H CAT(floor_history, S)
#define F CAT(floor_forces, S)
#define FN(name) CAT3(name, S, C)
#define H_(name) CAT3(name, S, C)


static inline V H_(v_new)(R x, R y, R z) { V v; v.x = x; v.y = y; v.z = z; return v; }
static inline V H_(v_add)(V a, V b) { return H_(v_new)(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline V H_(v_sub)(V a, V b) { return H_(v_new)(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline V H_(v_mul)(V a, R s) { return H_(v_new)(a.x * s, a.y * s, a.z * s); }
static inline V H_(v_neg)(V a) { return H_(v_new)(-a.x, -a.y, -a.z); }
static inline R H_(v_dot)(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline V H_(v_cross)(V a, V b) {
    return H_(v_new)(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline V H_(v_reject)(V a, V n) { return H_(v_sub)(a, H_(v_mul)(n, H_(v_dot)(a, n))); }
/* The kernel's max/min (src/real.rs): NaN-safe, plain compares here. */
static inline R H_(r_max)(R a, R b) { return (a != a || a < b) ? b : a; }
static inline R H_(r_min)(R a, R b) { return (a != a || a > b) ? b : a; }
static inline R H_(r_abs)(R a) { return a < (R)0 ? -a : a; }

typedef struct {
    R overlap;
    V normal;
    R vn;
    V vt;
    V wrel;
    R reff, meff, li, lj;
} H_(kin);

/* src/geometry.rs sphere_sphere */
static inline H_(kin) H_(kinematics)(const B *bi, const B *bj, size_t k) {
    H_(kin) c;
    V xi = bi->position[k], xj = bj->position[k];
    V vi = bi->velocity[k], vj = bj->velocity[k];
    V wi = bi->angular_velocity[k], wj = bj->angular_velocity[k];
    R ri = bi->radius[k], rj = bj->radius[k];
    R mi = bi->mass[k], mj = bj->mass[k];
    V dx = H_(v_sub)(xj, xi);
    R d2 = H_(v_dot)(dx, dx);
    R dist;
    if (d2 >= MINPOS) {
        R d = SQRT(d2);
        c.normal = H_(v_mul)(dx, (R)1 / d);
        dist = d;
    } else {
        c.normal = H_(v_new)(0, 0, 1);
        dist = 0;
    }
    c.overlap = ri + rj - dist;
    R half = c.overlap * (R)0.5;
    c.li = H_(r_max)(ri - half, (R)0);
    c.lj = H_(r_max)(rj - half, (R)0);
    V n = c.normal;
    V vrel = H_(v_sub)(H_(v_add)(vi, H_(v_cross)(wi, H_(v_mul)(n, c.li))),
                       H_(v_add)(vj, H_(v_cross)(wj, H_(v_mul)(n, -c.lj))));
    c.vn = H_(v_dot)(vrel, n);
    c.vt = H_(v_sub)(vrel, H_(v_mul)(n, c.vn));
    c.wrel = H_(v_sub)(wi, wj);
    {
        /* src/geometry.rs harmonic_half: lo / (1 + lo / hi). */
        R rlo = ri <= rj ? ri : rj, rhi = ri <= rj ? rj : ri;
        R mlo = mi <= mj ? mi : mj, mhi = mi <= mj ? mj : mi;
        c.reff = rlo / ((R)1 + rlo / rhi);
        c.meff = mlo / ((R)1 + mlo / mhi);
    }
    return c;
}

/* src/tangential/mod.rs: rotation into the tangent plane and radial return,
 * with the kernel's unit-scale branches for vectors whose square underflows
 * (cold, out of line). */

static V H_(rotate_tiny)(V h, V n) __attribute__((cold, noinline));
static V H_(rotate_tiny)(V h, V n) {
    R s = H_(r_max)(H_(r_max)(H_(r_abs)(h.x), H_(r_abs)(h.y)), H_(r_abs)(h.z));
    V u = H_(v_new)(h.x / s, h.y / s, h.z / s);
    R len2 = H_(v_dot)(u, u);
    V p = H_(v_reject)(u, n);
    R p2 = H_(v_dot)(p, p);
    if (p2 >= MINPOS && p2 > EPS * len2) return H_(v_mul)(p, SQRT(len2 / p2) * s);
    return H_(v_new)(0, 0, 0);
}

static inline V H_(rotate)(V h, V n) {
    R len2 = H_(v_dot)(h, h);
    V p = H_(v_reject)(h, n);
    R p2 = H_(v_dot)(p, p);
    if (p2 >= MINPOS) {
        if (p2 > EPS * len2) return H_(v_mul)(p, SQRT(len2 / p2));
        return H_(v_new)(0, 0, 0);
    }
    if (h.x == (R)0 && h.y == (R)0 && h.z == (R)0) return H_(v_new)(0, 0, 0);
    return H_(rotate_tiny)(h, n);
}

static int H_(cap_tiny)(V *f, R limit) __attribute__((cold, noinline));
static int H_(cap_tiny)(V *f, R limit) {
    R s = H_(r_max)(H_(r_max)(H_(r_abs)(f->x), H_(r_abs)(f->y)), H_(r_abs)(f->z));
    V u = H_(v_new)(f->x / s, f->y / s, f->z / s);
    R l = limit / s;
    R u2 = H_(v_dot)(u, u);
    if (u2 > l * l) {
        *f = H_(v_mul)(u, limit / SQRT(u2));
        return 1;
    }
    return 0;
}

static inline int H_(cap)(V *f, R limit) {
    R f2 = H_(v_dot)(*f, *f);
    if (f2 > limit * limit) {
        if (f2 >= MINPOS) {
            *f = H_(v_mul)(*f, limit / SQRT(f2));
            return 1;
        }
        return H_(cap_tiny)(f, limit);
    }
    if (f2 < MINPOS && !(f->x == (R)0 && f->y == (R)0 && f->z == (R)0))
        return H_(cap_tiny)(f, limit);
    return 0;
}

/* src/tangential/mindlin.rs Mindlin::step */
static inline V H_(mindlin)(const P *p, const H_(kin) *c, R fn, V *force, R dt) {
    R delta = H_(r_max)(c->overlap, (R)0);
    R a = SQRT(c->reff * delta);
    V f = H_(rotate)(*force, c->normal);
    if (p->md_rescale != 0 && c->vn < (R)0) {
        R prev = delta - c->vn * dt;
        if (prev > (R)0) f = H_(v_mul)(f, SQRT(delta / prev));
    }
    f = H_(v_sub)(f, H_(v_mul)(c->vt, p->md_sf * a * dt));
    V visc = H_(v_mul)(c->vt, p->md_df * SQRT(c->meff * a));
    V t = H_(v_sub)(f, visc);
    int capped = H_(cap)(&t, p->md_mu * H_(r_abs)(fn));
    *force = capped ? H_(v_add)(t, visc) : f;
    return t;
}

/* src/normal/hertz.rs Hertz::force (overlap > 0 here) */
static inline R H_(hertz)(const P *p, const H_(kin) *c) {
    R a = SQRT(c->reff * c->overlap);
    R f = p->hz_sf * a * c->overlap + p->hz_df * SQRT(c->meff * a) * c->vn;
    return p->hz_clamp != 0 ? H_(r_max)(f, (R)0) : f;
}

/* src/rolling/epsd.rs Epsd::step */
static inline V H_(epsd)(const P *p, const H_(kin) *c, R fn, V *spring, R dt) {
    V w = H_(v_reject)(c->wrel, c->normal);
    R r2 = c->reff * c->reff;
    V mk = H_(v_sub)(H_(rotate)(*spring, c->normal), H_(v_mul)(w, p->ep_sf * r2 * dt));
    R limit = p->ep_mu * c->reff * H_(r_abs)(fn);
    int capped = H_(cap)(&mk, limit);
    *spring = mk;
    if (capped) return mk;
    return H_(v_sub)(mk, H_(v_mul)(w, p->ep_df * SQRT(c->meff) * r2));
}

/* src/normal/thornton_ning.rs */
static inline R H_(tn_loading)(const P *p, R overlap, R reff) {
    if (overlap <= (R)0) return 0;
    R dy = p->tn_ys * reff;
    if (overlap <= dy) return p->tn_sf * SQRT(reff * overlap) * overlap;
    return p->tn_yff * reff * reff + p->tn_pf * reff * (overlap - dy);
}

static inline R H_(tn_plastic)(const P *p, R dmax, R reff) {
    if (dmax <= p->tn_ys * reff) return 0;
    R fp = H_(tn_loading)(p, dmax, reff);
    R fy = p->tn_yff * reff * reff;
    R ap = SQRT(((R)2 * fp + fy) / ((R)2 * p->tn_pf));
    return H_(r_max)(dmax - (R)0.75 * fp / (p->tn_e * ap), (R)0);
}

static inline R H_(thornton_ning)(const P *p, const H_(kin) *c, R state[2]) {
    R overlap = c->overlap, reff = c->reff;
    R dm = state[0], dp = state[1];
    if (overlap > dm && dm < p->tn_max) {
        dm = H_(r_min)(overlap, p->tn_max);
        dp = H_(tn_plastic)(p, dm, reff);
        state[0] = dm;
        state[1] = dp;
        if (overlap <= p->tn_max) return H_(tn_loading)(p, overlap, reff);
    }
    if (overlap <= dp) return 0;
    if (dm <= p->tn_ys * reff) return p->tn_sf * SQRT(reff * overlap) * overlap;
    R span = H_(r_max)(dm - dp, MINPOS);
    R x = (overlap - dp) / span;
    return H_(tn_loading)(p, dm, reff) * (x * SQRT(x));
}

/* src/normal/linear.rs, src/tangential/spring.rs */
static inline R H_(linear)(const P *p, const H_(kin) *c) {
    R f = p->lin_k * c->overlap + p->lin_df * SQRT(c->meff) * c->vn;
    return p->lin_clamp != 0 ? H_(r_max)(f, (R)0) : f;
}

static inline V H_(coulomb)(const P *p, const H_(kin) *c, R fn, V *xi, R dt) {
    R damping = p->cs_df * SQRT(c->meff);
    V x = H_(v_add)(H_(rotate)(*xi, c->normal), H_(v_mul)(c->vt, dt));
    V visc = H_(v_mul)(c->vt, damping);
    V t = H_(v_sub)(H_(v_neg)(H_(v_mul)(x, p->cs_k)), visc);
    int capped = H_(cap)(&t, p->cs_mu * H_(r_abs)(fn));
    *xi = capped ? H_(v_mul)(H_(v_neg)(H_(v_add)(t, visc)), p->cs_k_inv) : x;
    return t;
}

#if CHECKED
static inline int H_(finite)(R x) { return (x - x) == (R)0; }
/* The kernel's per-contact checks (src/geometry.rs Particle::validate,
 * capi/src/model.rs check_history), folded without branches. */
static inline int H_(ok)(const B *bi, const B *bj, const H *h, size_t k) {
    const B *b[2] = {bi, bj};
    int ok = 1;
    for (int s = 0; s < 2; s++) {
        V x = b[s]->position[k], v = b[s]->velocity[k], w = b[s]->angular_velocity[k];
        R r = b[s]->radius[k], m = b[s]->mass[k];
        ok &= H_(finite)(x.x) & H_(finite)(x.y) & H_(finite)(x.z) & H_(finite)(v.x) &
              H_(finite)(v.y) & H_(finite)(v.z) & H_(finite)(w.x) & H_(finite)(w.y) &
              H_(finite)(w.z) & H_(finite)(r) & H_(finite)(m) & (r > (R)0) & (m > (R)0);
    }
    ok &= H_(finite)(h->tangential.x) & H_(finite)(h->tangential.y) &
          H_(finite)(h->tangential.z) & H_(finite)(h->rolling.x) & H_(finite)(h->rolling.y) &
          H_(finite)(h->rolling.z) & H_(finite)(h->normal[0]) & H_(finite)(h->normal[1]);
    return ok;
}
#define CHECK_CONTACT(k) if (!H_(ok)(bi, bj, &h[k], k)) return k;
#else
#define CHECK_CONTACT(k)
#endif

/* src/contact.rs Model::evaluate, no adhesion (range 0): apart -> zero and
 * a reset history; in contact: normal, tangential, rolling, torques. */
#define FLOOR_LOOP(NORMAL, TANGENTIAL, ROLLING)                                        \
    for (size_t k = 0; k < n; k++) {                                                   \
        CHECK_CONTACT(k)                                                               \
        H_(kin) c = H_(kinematics)(bi, bj, k);                                         \
        H *hk = &h[k];                                                                 \
        F o;                                                                           \
        memset(&o, 0, sizeof o);                                                       \
        if (c.overlap <= (R)0) {                                                       \
            memset(hk, 0, sizeof *hk);                                                 \
            out[k] = o;                                                                \
            continue;                                                                  \
        }                                                                              \
        R fc = NORMAL;                                                                 \
        R fn = fc;                                                                     \
        V ft = TANGENTIAL;                                                             \
        V mr = ROLLING;                                                                \
        V ai = H_(v_mul)(c.normal, c.li), aj = H_(v_mul)(c.normal, c.lj);              \
        o.force = H_(v_sub)(ft, H_(v_mul)(c.normal, fn));                              \
        o.torque_i = H_(v_add)(H_(v_cross)(ai, ft), mr);                               \
        o.torque_j = H_(v_sub)(H_(v_cross)(aj, ft), mr);                               \
        o.tangential_force = ft;                                                       \
        o.normal_force = fn;                                                           \
        out[k] = o;                                                                    \
    }                                                                                  \
    return n;

#define FLOOR_ARGS const P *restrict p, const B *restrict bi, const B *restrict bj, size_t n, R dt, \
    H *restrict h, F *restrict out

/* A normal force only (no tangential or rolling law): the kernel skips the
 * torques. */
size_t FN(floor_hertz)(FLOOR_ARGS) {
    (void)dt;
    for (size_t k = 0; k < n; k++) {
        CHECK_CONTACT(k)
        H_(kin) c = H_(kinematics)(bi, bj, k);
        F o;
        memset(&o, 0, sizeof o);
        if (c.overlap <= (R)0) {
            memset(&h[k], 0, sizeof h[k]);
            out[k] = o;
            continue;
        }
        R fn = H_(hertz)(p, &c);
        o.force = H_(v_mul)(c.normal, -fn);
        o.normal_force = fn;
        out[k] = o;
    }
    return n;
}

size_t FN(floor_linear_coulomb)(FLOOR_ARGS) {
    FLOOR_LOOP(H_(linear)(p, &c), H_(coulomb)(p, &c, fc, &hk->tangential, dt),
               H_(v_new)(0, 0, 0))
}

size_t FN(floor_hertz_mindlin)(FLOOR_ARGS) {
    FLOOR_LOOP(H_(hertz)(p, &c), H_(mindlin)(p, &c, fc, &hk->tangential, dt),
               H_(v_new)(0, 0, 0))
}

size_t FN(floor_hertz_mindlin_rolling)(FLOOR_ARGS) {
    FLOOR_LOOP(H_(hertz)(p, &c), H_(mindlin)(p, &c, fc, &hk->tangential, dt),
               H_(epsd)(p, &c, fc, &hk->rolling, dt))
}

size_t FN(floor_thornton_ning_mindlin)(FLOOR_ARGS) {
    FLOOR_LOOP(H_(thornton_ning)(p, &c, hk->normal),
               H_(mindlin)(p, &c, fc, &hk->tangential, dt), H_(v_new)(0, 0, 0))
}

#undef CHECK_CONTACT
#undef FLOOR_LOOP
#undef FLOOR_ARGS
#undef V
#undef P
#undef B
#undef H
#undef F
#undef FN
#undef H_
