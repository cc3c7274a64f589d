// Validation of dc_voronoi_* against voro++, and the benchmarks of both, in
// one run. Uses demcontact through include/demcontact.h only.
//
// Four packings of N spheres (default 2000, argument 1) in a box with walls:
// random (random sequential addition, packing fraction 0.30) and jammed
// (soft spheres compressed to 0.66 / 0.68 and relaxed to mechanical
// equilibrium with FIRE), monodisperse (plain Voronoi, voro++ `container`)
// and polydisperse (radical, voro++ `container_poly`, radii uniform in
// [0.5, 1] x R). For every cell: volume to 1e-10 relative, every face area
// to 1e-10 of the cell's surface area, the same face-sharing neighbours
// (faces below that tolerance aside); the volumes sum to the box volume to
// 1e-12 relative. Then the time per cell of both (median of repetitions,
// thread CPU time), and the linearised volume update on a compression of
// the jammed polydisperse packing: error against exact recomputation and
// cost, as a function of steps since the exact computation.
//
// Exit status 0 when every check passes. Built and run by
// ffi-tests/tests/voro.rs (which fails when voro++ is not installed).

#include <voro++/voro++.hh>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "demcontact.h"

namespace {

int failures = 0;

#define REQUIRE(cond, ...)                                 \
    do {                                                   \
        if (!(cond)) {                                     \
            std::fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
            std::fprintf(stderr, __VA_ARGS__);             \
            std::fprintf(stderr, "\n");                    \
            failures++;                                    \
        }                                                  \
    } while (0)

// splitmix64
struct Rng {
    uint64_t s;
    explicit Rng(uint64_t seed) : s(seed) {}
    uint64_t next() {
        s += 0x9e3779b97f4a7c15ULL;
        uint64_t z = s;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return (double)(next() >> 11) / 9007199254740992.0; }
};

double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Packing {
    const char* name;
    bool radical;
    double L;  // box [0, L]^3
    std::vector<dc_vec3> x;
    std::vector<double> r;
    double rmax() const { return *std::max_element(r.begin(), r.end()); }
    double fraction() const {
        double v = 0;
        for (double ri : r) v += 4.0 / 3.0 * M_PI * ri * ri * ri;
        return v / (L * L * L);
    }
};

// A uniform grid over [0, L]^3 with cells of at least `h`, for neighbour
// queries within distance h.
struct Grid {
    double L, h;
    int n;
    std::vector<std::vector<uint32_t>> cells;
    Grid(double L_, double h_, const std::vector<dc_vec3>& x) : L(L_) {
        n = std::max(1, (int)std::floor(L / h_));
        h = L / n;
        cells.assign((size_t)n * n * n, {});
        for (size_t i = 0; i < x.size(); i++) cells[index(x[i])].push_back((uint32_t)i);
    }
    int coord(double v) const { return std::min(n - 1, std::max(0, (int)std::floor(v / h))); }
    size_t index(const dc_vec3& p) const {
        return ((size_t)coord(p.x) * n + coord(p.y)) * n + coord(p.z);
    }
    // Indices j != i with |x_j - p| < d, d <= reach * h.
    template <class F>
    void around(const dc_vec3& p, double d, F f) const {
        int k = (int)std::ceil(d / h);
        int cx = coord(p.x), cy = coord(p.y), cz = coord(p.z);
        for (int a = std::max(0, cx - k); a <= std::min(n - 1, cx + k); a++)
            for (int b = std::max(0, cy - k); b <= std::min(n - 1, cy + k); b++)
                for (int c = std::max(0, cz - k); c <= std::min(n - 1, cz + k); c++)
                    for (uint32_t j : cells[((size_t)a * n + b) * n + c]) f(j);
    }
};

double dist2(const dc_vec3& a, const dc_vec3& b) {
    double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return dx * dx + dy * dy + dz * dz;
}

std::vector<double> radii(int n, bool poly, Rng& rng) {
    std::vector<double> r(n);
    for (int i = 0; i < n; i++) r[i] = poly ? 0.5 * (0.5 + 0.5 * rng.uniform()) : 0.5;
    return r;
}

double box_for(const std::vector<double>& r, double phi) {
    double v = 0;
    for (double ri : r) v += 4.0 / 3.0 * M_PI * ri * ri * ri;
    return std::cbrt(v / phi);
}

// Random sequential addition: spheres placed one by one at random positions
// that overlap neither the walls nor earlier spheres.
Packing random_packing(const char* name, int n, bool poly, uint64_t seed) {
    Rng rng(seed);
    Packing p{name, poly, 0, {}, radii(n, poly, rng)};
    // Largest first, as such packings are usually made.
    std::sort(p.r.begin(), p.r.end(), [](double a, double b) { return a > b; });
    p.L = box_for(p.r, 0.30);
    double rm = p.rmax();
    std::vector<dc_vec3> placed;
    Grid grid(p.L, 2 * rm, {});
    for (int i = 0; i < n; i++) {
        for (;;) {
            dc_vec3 c;
            c.x = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
            c.y = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
            c.z = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
            bool ok = true;
            grid.around(c, 2 * rm, [&](uint32_t j) {
                double s = p.r[i] + p.r[j];
                if (dist2(c, placed[j]) < s * s) ok = false;
            });
            if (ok) {
                placed.push_back(c);
                grid.cells[grid.index(c)].push_back((uint32_t)i);
                break;
            }
        }
    }
    p.x = placed;
    return p;
}

// Soft spheres (harmonic overlaps with each other and with the walls) at
// packing fraction `phi`, relaxed from random positions to mechanical
// equilibrium with FIRE (Bitzek et al. 2006). Above the jamming fraction the
// relaxed packing keeps small overlaps: a jammed packing.
Packing jammed_packing(const char* name, int n, bool poly, double phi, uint64_t seed,
                       double* contacts, int* iterations) {
    Rng rng(seed);
    Packing p{name, poly, 0, {}, radii(n, poly, rng)};
    p.L = box_for(p.r, phi);
    p.x.resize(n);
    for (int i = 0; i < n; i++) {
        p.x[i].x = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
        p.x[i].y = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
        p.x[i].z = p.r[i] + (p.L - 2 * p.r[i]) * rng.uniform();
    }
    const double rm = p.rmax(), skin = 0.3 * rm;
    std::vector<dc_vec3> v(n), f(n), ref(n);
    std::vector<std::vector<uint32_t>> nb(n);
    auto rebuild = [&]() {
        Grid g(p.L, 2 * rm + skin, p.x);
        for (int i = 0; i < n; i++) {
            nb[i].clear();
            g.around(p.x[i], 2 * rm + skin, [&](uint32_t j) {
                double s = p.r[i] + p.r[j] + skin;
                if ((int)j > i && dist2(p.x[i], p.x[j]) < s * s) nb[i].push_back(j);
            });
            ref[i] = p.x[i];
        }
    };
    auto forces = [&]() {
        double fmax = 0;
        for (int i = 0; i < n; i++) f[i] = dc_vec3{0, 0, 0};
        for (int i = 0; i < n; i++) {
            for (uint32_t j : nb[i]) {
                double dx = p.x[j].x - p.x[i].x, dy = p.x[j].y - p.x[i].y, dz = p.x[j].z - p.x[i].z;
                double d = std::sqrt(dx * dx + dy * dy + dz * dz), o = p.r[i] + p.r[j] - d;
                if (o > 0 && d > 0) {
                    double k = o / d;
                    f[i].x -= k * dx; f[i].y -= k * dy; f[i].z -= k * dz;
                    f[j].x += k * dx; f[j].y += k * dy; f[j].z += k * dz;
                }
            }
            double* c[3] = {&p.x[i].x, &p.x[i].y, &p.x[i].z};
            double* fc[3] = {&f[i].x, &f[i].y, &f[i].z};
            for (int a = 0; a < 3; a++) {
                if (*c[a] < p.r[i]) *fc[a] += p.r[i] - *c[a];
                if (*c[a] > p.L - p.r[i]) *fc[a] -= *c[a] - (p.L - p.r[i]);
            }
        }
        for (int i = 0; i < n; i++)
            fmax = std::max(fmax, std::sqrt(f[i].x * f[i].x + f[i].y * f[i].y + f[i].z * f[i].z));
        return fmax;
    };
    rebuild();
    double dt = 0.02, alpha = 0.1;
    int since_negative = 0, it = 0;
    for (; it < 200000; it++) {
        double fmax = forces();
        if (fmax < 1e-11) break;
        double power = 0, vn = 0, fn = 0;
        for (int i = 0; i < n; i++) {
            power += f[i].x * v[i].x + f[i].y * v[i].y + f[i].z * v[i].z;
            vn += v[i].x * v[i].x + v[i].y * v[i].y + v[i].z * v[i].z;
            fn += f[i].x * f[i].x + f[i].y * f[i].y + f[i].z * f[i].z;
        }
        vn = std::sqrt(vn);
        fn = std::sqrt(fn);
        if (power > 0) {
            for (int i = 0; i < n; i++) {
                v[i].x = (1 - alpha) * v[i].x + alpha * vn * f[i].x / fn;
                v[i].y = (1 - alpha) * v[i].y + alpha * vn * f[i].y / fn;
                v[i].z = (1 - alpha) * v[i].z + alpha * vn * f[i].z / fn;
            }
            if (++since_negative > 5) {
                dt = std::min(1.1 * dt, 0.2);
                alpha *= 0.99;
            }
        } else {
            since_negative = 0;
            dt *= 0.5;
            alpha = 0.1;
            for (int i = 0; i < n; i++) v[i] = dc_vec3{0, 0, 0};
        }
        double moved = 0;
        for (int i = 0; i < n; i++) {
            v[i].x += dt * f[i].x; v[i].y += dt * f[i].y; v[i].z += dt * f[i].z;
            p.x[i].x += dt * v[i].x; p.x[i].y += dt * v[i].y; p.x[i].z += dt * v[i].z;
            p.x[i].x = std::min(p.L, std::max(0.0, p.x[i].x));
            p.x[i].y = std::min(p.L, std::max(0.0, p.x[i].y));
            p.x[i].z = std::min(p.L, std::max(0.0, p.x[i].z));
            moved = std::max(moved, dist2(p.x[i], ref[i]));
        }
        if (moved > 0.25 * skin * skin) rebuild();
    }
    rebuild();
    forces();
    int c = 0;
    for (int i = 0; i < n; i++)
        for (uint32_t j : nb[i]) {
            double s = p.r[i] + p.r[j];
            if (dist2(p.x[i], p.x[j]) < s * s) c++;
        }
    *contacts = 2.0 * c / n;
    *iterations = it;
    return p;
}

// The six box walls, normals into the box, in voro++'s wall order
// (-1: x = 0, -2: x = L, -3: y = 0, -4: y = L, -5: z = 0, -6: z = L).
std::vector<dc_wall> box_walls(double L) {
    std::vector<dc_wall> w(6);
    std::memset(w.data(), 0, sizeof(dc_wall) * 6);
    w[0].normal.x = 1;
    w[1].point.x = L; w[1].normal.x = -1;
    w[2].normal.y = 1;
    w[3].point.y = L; w[3].normal.y = -1;
    w[4].normal.z = 1;
    w[5].point.z = L; w[5].normal.z = -1;
    return w;
}

void put(voro::container& c, int i, const dc_vec3& x, double) { c.put(i, x.x, x.y, x.z); }
void put(voro::container_poly& c, int i, const dc_vec3& x, double r) {
    c.put(i, x.x, x.y, x.z, r);
}

struct VoroCell {
    double volume = 0, surface = 0;
    std::vector<int> neighbours;
    std::vector<double> areas;
};

// voro++: every cell with its neighbours and face areas, and the time per
// cell of that loop. `between(rep)` runs after each timed pass, so that the
// kernel's passes interleave with voro++'s and a change of the machine's
// load affects both alike.
template <class F>
std::vector<VoroCell> run_voro(const Packing& p, int repeats, double* us_per_cell, F between) {
    const int n = (int)p.x.size();
    int blocks = std::max(1, (int)std::round(std::cbrt(n / 5.0)));
    std::vector<VoroCell> out(n);
    std::vector<double> times;
    auto loop = [&](auto& con) {
        for (int i = 0; i < n; i++) put(con, i, p.x[i], p.r[i]);
        voro::voronoicell_neighbor c;
        voro::c_loop_all vl(con);
        std::vector<int> nbr;
        std::vector<double> fa;
        for (int rep = 0; rep < repeats; rep++) {
            double t0 = cpu_seconds();
            if (vl.start()) do {
                    if (con.compute_cell(c, vl)) {
                        c.neighbors(nbr);
                        c.face_areas(fa);
                        if (rep == 0) {
                            VoroCell& v = out[vl.pid()];
                            v.volume = c.volume();
                            v.neighbours = nbr;
                            v.areas = fa;
                            for (double a : fa) v.surface += a;
                        }
                    }
                } while (vl.inc());
            times.push_back((cpu_seconds() - t0) / n);
            between(rep);
        }
    };
    if (p.radical) {
        voro::container_poly con(0, p.L, 0, p.L, 0, p.L, blocks, blocks, blocks, false, false,
                                 false, 8);
        loop(con);
    } else {
        voro::container con(0, p.L, 0, p.L, 0, p.L, blocks, blocks, blocks, false, false, false,
                            8);
        loop(con);
    }
    *us_per_cell = 1e6 * median(times);
    return out;
}

// The host side of dc_voronoi_cell_compute: neighbour index lists from a
// grid, with a cutoff widened for the few cells that are not complete.
struct Kernel {
    const Packing& p;
    double rmax;
    uint32_t options;
    std::vector<dc_wall> walls;
    std::vector<std::vector<uint32_t>> lists;
    std::vector<double> cutoff;
    int widened = 0;
    dc_voronoi_workspace* ws;
    Kernel(const Packing& p_, double factor, dc_voronoi_workspace* ws_)
        : p(p_), rmax(p_.rmax()), options(p_.radical ? DC_VORONOI_RADICAL : DC_VORONOI_PLAIN),
          walls(box_walls(p_.L)), ws(ws_) {
        const int n = (int)p.x.size();
        lists.resize(n);
        cutoff.resize(n);
        for (int i = 0; i < n; i++) cutoff[i] = factor * (p.r[i] + rmax);
        gather_all();
    }
    void gather(int i) {
        Grid g(p.L, cutoff[i], p.x);
        gather_with(g, i);
    }
    void gather_with(const Grid& g, int i) {
        lists[i].clear();
        const double c2 = cutoff[i] * cutoff[i];
        g.around(p.x[i], cutoff[i], [&](uint32_t j) {
            if ((int)j != i && dist2(p.x[i], p.x[j]) < c2) lists[i].push_back(j);
        });
    }
    void gather_all() {
        double cmax = *std::max_element(cutoff.begin(), cutoff.end());
        Grid g(p.L, cmax, p.x);
        for (size_t i = 0; i < p.x.size(); i++) gather_with(g, (int)i);
    }
    dc_status cell(int i, dc_voronoi_cell* cell, dc_voronoi_face* faces, dc_voronoi_face* wf) {
        return dc_voronoi_cell_compute(ws, options, &p.x[i], p.r[i], p.x.data(), p.x.size(),
                                       p.r.data(), p.r.size(), lists[i].data(),
                                       lists[i].size(), walls.data(), 6, cutoff[i], rmax, cell,
                                       faces, faces ? lists[i].size() : 0, wf, wf ? 6 : 0);
    }
    // The same cell with its faces as a compact list.
    dc_status cell_list(int i, dc_voronoi_cell* cell, dc_voronoi_face_entry* list, size_t* n) {
        return dc_voronoi_cell_compute_list(ws, options, &p.x[i], p.r[i], p.x.data(), p.x.size(),
                                            p.r.data(), p.r.size(), lists[i].data(),
                                            lists[i].size(), walls.data(), 6, cutoff[i], rmax,
                                            cell, list, DC_VORONOI_MAX_FACES, n);
    }
    // Makes every list long enough for a complete cell.
    void complete_all() {
        std::vector<dc_voronoi_face> faces;
        for (size_t i = 0; i < p.x.size(); i++) {
            for (;;) {
                dc_voronoi_cell c;
                dc_status s = cell((int)i, &c, nullptr, nullptr);
                REQUIRE(s == DC_STATUS_OK, "%s cell %zu: status %d", p.name, i, (int)s);
                if (s != DC_STATUS_OK || c.complete) break;
                cutoff[i] *= 1.3;
                gather((int)i);
                widened++;
            }
        }
    }
};

struct Stats {
    double max_volume = 0, max_area = 0, sum_error = 0, faces = 0, listed = 0;
    int set_mismatch = 0, list_mismatch = 0;
    unsigned max_faces = 0;
};

Stats compare(const Packing& p, Kernel& k, const std::vector<VoroCell>& vc) {
    Stats st;
    const int n = (int)p.x.size();
    double total = 0;
    std::vector<dc_voronoi_face> faces;
    dc_voronoi_face wf[6];
    for (int i = 0; i < n; i++) {
        faces.resize(k.lists[i].size());
        dc_voronoi_cell c;
        dc_status s = k.cell(i, &c, faces.data(), wf);
        REQUIRE(s == DC_STATUS_OK && c.complete, "%s cell %d: status %d complete %u", p.name, i,
                (int)s, c.complete);
        total += c.volume;
        st.faces += c.faces;
        st.max_faces = std::max(st.max_faces, c.faces);
        st.listed += (double)k.lists[i].size();
        const VoroCell& v = vc[i];
        double dv = std::fabs(c.volume - v.volume) / v.volume;
        st.max_volume = std::max(st.max_volume, dv);
        const double tol = 1e-10 * v.surface;
        // Every voro++ face against ours.
        std::vector<char> seen(faces.size(), 0), seen_wall(6, 0);
        for (size_t f = 0; f < v.neighbours.size(); f++) {
            int id = v.neighbours[f];
            double mine = 0;
            if (id < 0) {
                mine = wf[-id - 1].area;
                seen_wall[-id - 1] = 1;
            } else {
                auto it = std::find(k.lists[i].begin(), k.lists[i].end(), (uint32_t)id);
                if (it != k.lists[i].end()) {
                    size_t slot = (size_t)(it - k.lists[i].begin());
                    mine = faces[slot].area;
                    seen[slot] = 1;
                }
            }
            double d = std::fabs(mine - v.areas[f]);
            st.max_area = std::max(st.max_area, d / v.surface);
            if (v.areas[f] > tol && mine <= tol) st.set_mismatch++;
        }
        // Faces we found that voro++ did not report.
        for (size_t f = 0; f < faces.size(); f++)
            if (!seen[f] && faces[f].shared) {
                st.max_area = std::max(st.max_area, faces[f].area / v.surface);
                if (faces[f].area > tol) st.set_mismatch++;
            }
        for (int w = 0; w < 6; w++)
            if (!seen_wall[w] && wf[w].shared) {
                st.max_area = std::max(st.max_area, wf[w].area / v.surface);
                if (wf[w].area > tol) st.set_mismatch++;
            }
        // The compact face list: the same cell, and every entry bit for bit
        // the record of its partner.
        dc_voronoi_cell cl;
        dc_voronoi_face_entry list[DC_VORONOI_MAX_FACES];
        size_t nl = 0;
        if (k.cell_list(i, &cl, list, &nl) != DC_STATUS_OK || nl != c.faces ||
            std::memcmp(&cl, &c, sizeof c) != 0)
            st.list_mismatch++;
        else
            for (size_t f = 0; f < nl; f++) {
                const dc_voronoi_face* rec =
                    list[f].kind == DC_VORONOI_SOURCE_NEIGHBOUR && list[f].index < faces.size()
                        ? &faces[list[f].index]
                    : list[f].kind == DC_VORONOI_SOURCE_WALL && list[f].index < 6
                        ? &wf[list[f].index]
                        : nullptr;
                if (!rec || std::memcmp(rec, &list[f].face, sizeof *rec) != 0) st.list_mismatch++;
            }
    }
    st.sum_error = std::fabs(total - p.L * p.L * p.L) / (p.L * p.L * p.L);
    st.faces /= n;
    st.listed /= n;
    return st;
}

// Time per cell of one pass of the kernel over every cell, on prepared lists:
// f64, f64 with the error estimate, f32, and f64 with the neighbour
// gathering from a grid included (built once per pass, as a host would per
// step).
struct KernelTimer {
    const Packing& p;
    Kernel& k;
    std::vector<dc_voronoi_face> faces;
    dc_voronoi_face wf[6];
    std::vector<dc_vec3_f32> x32;
    std::vector<float> r32;
    std::vector<dc_wall_f32> w32;
    std::vector<double> tl, t64, te, t32, tg;
    dc_voronoi_face_entry list[DC_VORONOI_MAX_FACES];
    dc_voronoi_face_entry_f32 list32[DC_VORONOI_MAX_FACES];
    double f32_volume_error = 0;
    KernelTimer(const Packing& p_, Kernel& k_) : p(p_), k(k_) {
        const int n = (int)p.x.size();
        size_t longest = 0;
        for (const auto& l : k.lists) longest = std::max(longest, l.size());
        faces.resize(longest);
        x32.resize(n);
        r32.resize(n);
        w32.resize(6);
        for (int i = 0; i < n; i++) {
            x32[i] = dc_vec3_f32{(float)p.x[i].x, (float)p.x[i].y, (float)p.x[i].z};
            r32[i] = (float)p.r[i];
        }
        for (int w = 0; w < 6; w++) {
            w32[w].point = dc_vec3_f32{(float)k.walls[w].point.x, (float)k.walls[w].point.y,
                                       (float)k.walls[w].point.z};
            w32[w].normal = dc_vec3_f32{(float)k.walls[w].normal.x, (float)k.walls[w].normal.y,
                                        (float)k.walls[w].normal.z};
            w32[w].velocity = dc_vec3_f32{0, 0, 0};
        }
    }
    double pass64(uint32_t extra) {
        const int n = (int)p.x.size();
        uint32_t o = k.options;
        k.options |= extra;
        double t0 = cpu_seconds();
        for (int i = 0; i < n; i++) {
            dc_voronoi_cell c;
            k.cell(i, &c, faces.data(), wf);
        }
        double t = (cpu_seconds() - t0) / n;
        k.options = o;
        return t;
    }
    // The compact face list (volume, every face's area and partner): what
    // voro++'s compute_cell + neighbors + face_areas give.
    double pass_list() {
        const int n = (int)p.x.size();
        double t0 = cpu_seconds();
        for (int i = 0; i < n; i++) {
            dc_voronoi_cell c;
            size_t nf;
            k.cell_list(i, &c, list, &nf);
        }
        return (cpu_seconds() - t0) / n;
    }
    double pass32(bool check) {
        const int n = (int)p.x.size();
        double t0 = cpu_seconds();
        for (int i = 0; i < n; i++) {
            dc_voronoi_cell_f32 c;
            size_t nf;
            dc_voronoi_cell_compute_list_f32(k.ws, k.options, &x32[i], r32[i], x32.data(), n,
                                             r32.data(), n, k.lists[i].data(), k.lists[i].size(),
                                             w32.data(), 6, (float)k.cutoff[i], (float)k.rmax,
                                             &c, list32, DC_VORONOI_MAX_FACES, &nf);
            if (check) {
                dc_voronoi_cell c64;
                k.cell(i, &c64, nullptr, nullptr);
                f32_volume_error =
                    std::max(f32_volume_error, std::fabs(c.volume - c64.volume) / c64.volume);
            }
        }
        return (cpu_seconds() - t0) / n;
    }
    double pass_gather() {
        const int n = (int)p.x.size();
        double t0 = cpu_seconds();
        double cmax = *std::max_element(k.cutoff.begin(), k.cutoff.end());
        Grid g(p.L, cmax, p.x);
        for (int i = 0; i < n; i++) {
            k.gather_with(g, i);
            dc_voronoi_cell c;
            size_t nf;
            k.cell_list(i, &c, list, &nf);
        }
        return (cpu_seconds() - t0) / n;
    }
    void all(int rep) {
        tl.push_back(pass_list());
        t64.push_back(pass64(0));
        te.push_back(pass64(DC_VORONOI_ERROR_ESTIMATE));
        t32.push_back(pass32(rep == 0));
        tg.push_back(pass_gather());
    }
};

// The linearised volume on a compression of `p`: every step, positions and
// walls move affinely towards the centre by a strain of 2e-4 plus a random
// displacement of 2e-4 R per step; the cells are computed exactly at step 0
// and linearised after.
void linear_benchmark(const Packing& p0, dc_voronoi_workspace* ws) {
    const int n = (int)p0.x.size(), steps = 50;
    const double strain = 2e-4, jitter = 2e-4 * 0.5;
    Packing p = p0;
    Kernel k(p, 1.5, ws);
    k.complete_all();
    k.options |= DC_VORONOI_ERROR_ESTIMATE;
    std::vector<std::vector<dc_voronoi_face>> faces(n);
    std::vector<dc_voronoi_cell> cells(n);
    std::vector<dc_voronoi_face> wf(6 * (size_t)n);
    for (int i = 0; i < n; i++) {
        faces[i].resize(k.lists[i].size());
        k.cell(i, &cells[i], faces[i].data(), &wf[6 * (size_t)i]);
    }
    Rng rng(99);
    std::vector<dc_vec3> x0 = p.x, disp(n);
    std::vector<dc_vec3> wdisp(6);
    std::printf("\nlinearised volume on a compression of %s (N = %d), exact at step 0\n", p.name,
                n);
    std::printf("| steps | strain | median err/V | max err/V | median est/V | max est/V | "
                "cells est > 1e-6 V |\n|---|---|---|---|---|---|---|\n");
    std::vector<dc_vec3> nd;
    double t_lin = 0, t_exact = 0;
    int lin_calls = 0, exact_calls = 0;
    bool bounded = true;
    const double c = p0.L / 2;
    for (int s = 1; s <= steps; s++) {
        double e = strain * s;
        for (int i = 0; i < n; i++) {
            disp[i].x += jitter * (2 * rng.uniform() - 1);
            disp[i].y += jitter * (2 * rng.uniform() - 1);
            disp[i].z += jitter * (2 * rng.uniform() - 1);
            dc_vec3 total{(c - x0[i].x) * e + disp[i].x, (c - x0[i].y) * e + disp[i].y,
                          (c - x0[i].z) * e + disp[i].z};
            p.x[i] = dc_vec3{x0[i].x + total.x, x0[i].y + total.y, x0[i].z + total.z};
        }
        // Walls: the lower ones move by +c e, the upper ones by -c e.
        for (int w = 0; w < 6; w++) {
            double sign = (w % 2 == 0) ? 1 : -1;
            wdisp[w] = dc_vec3{0, 0, 0};
            double* comp[3] = {&wdisp[w].x, &wdisp[w].y, &wdisp[w].z};
            *comp[w / 2] = sign * c * e;
            k.walls[w].point = dc_vec3{(w % 2 ? p0.L : 0.0) + wdisp[w].x,
                                       (w % 2 ? p0.L : 0.0) + wdisp[w].y,
                                       (w % 2 ? p0.L : 0.0) + wdisp[w].z};
        }
        std::vector<double> err, est;
        int over = 0;
        for (int i = 0; i < n; i++) {
            nd.resize(k.lists[i].size());
            dc_vec3 di{p.x[i].x - x0[i].x, p.x[i].y - x0[i].y, p.x[i].z - x0[i].z};
            for (size_t q = 0; q < k.lists[i].size(); q++) {
                uint32_t j = k.lists[i][q];
                nd[q] = dc_vec3{p.x[j].x - x0[j].x, p.x[j].y - x0[j].y, p.x[j].z - x0[j].z};
            }
            double v_lin, v_est;
            double t0 = cpu_seconds();
            dc_status st = dc_voronoi_volume_linear(&cells[i], &di, 0, faces[i].data(),
                                                    faces[i].size(), nd.data(), nd.size(),
                                                    nullptr, 0, &wf[6 * (size_t)i], 6,
                                                    wdisp.data(), 6, &v_lin, &v_est);
            t_lin += cpu_seconds() - t0;
            lin_calls++;
            REQUIRE(st == DC_STATUS_OK, "linear status %d", (int)st);
            dc_voronoi_cell exact;
            t0 = cpu_seconds();
            st = k.cell(i, &exact, nullptr, nullptr);
            t_exact += cpu_seconds() - t0;
            exact_calls++;
            REQUIRE(st == DC_STATUS_OK, "exact status %d", (int)st);
            double er = std::fabs(v_lin - exact.volume) / exact.volume;
            err.push_back(er);
            est.push_back(v_est / exact.volume);
            if (v_est > 1e-6 * exact.volume) over++;
            if (std::fabs(v_lin - exact.volume) > v_est) bounded = false;
        }
        if (s == 1 || s == 2 || s == 5 || s == 10 || s == 20 || s == 50)
            std::printf("| %d | %.1e | %.2e | %.2e | %.2e | %.2e | %.1f %% |\n", s, e, median(err),
                        *std::max_element(err.begin(), err.end()), median(est),
                        *std::max_element(est.begin(), est.end()), 100.0 * over / n);
    }
    std::printf("linear update: %.3f us per cell; exact recomputation: %.3f us per cell\n",
                1e6 * t_lin / lin_calls, 1e6 * t_exact / exact_calls);
    std::printf("error estimate >= error in every cell and step: %s\n", bounded ? "yes" : "no");
    REQUIRE(bounded, "the error estimate was below the error");
}

}  // namespace

int main(int argc, char** argv) {
    const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
    dc_voronoi_workspace* ws = (dc_voronoi_workspace*)std::malloc(sizeof(dc_voronoi_workspace));
    if (!ws) return 1;
    std::printf("demcontact %s against voro++, N = %d spheres per packing in a walled box\n",
                dc_version_string(), n);

    std::vector<Packing> packings;
    packings.push_back(random_packing("random mono", n, false, 1));
    packings.push_back(random_packing("random poly", n, true, 2));
    double z1, z2;
    int it1, it2;
    packings.push_back(jammed_packing("jammed mono", n, false, 0.66, 3, &z1, &it1));
    packings.push_back(jammed_packing("jammed poly", n, true, 0.68, 4, &z2, &it2));
    std::printf("jammed packings: contacts per particle %.2f (mono, %d FIRE iterations), %.2f "
                "(poly, %d)\n",
                z1, it1, z2, it2);

    std::printf("\n| packing | phi | faces/cell | most faces | listed/cell | widened | max dV/V | "
                "max dA/S | set mismatches | sum V/box - 1 (kernel) | sum V/box - 1 (voro++) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n");
    struct Timing {
        double voro, list, f64, f32, gather, estimate, f32err, faces;
    };
    std::vector<Timing> timing;
    for (const Packing& p : packings) {
        Kernel k(p, p.name[0] == 'r' ? 2.5 : 1.5, ws);
        k.complete_all();
        KernelTimer kt(p, k);
        double voro_us;
        std::vector<VoroCell> vc =
            run_voro(p, repeats, &voro_us, [&](int rep) { kt.all(rep); });
        double vsum = 0;
        for (const VoroCell& v : vc) vsum += v.volume;
        Stats st = compare(p, k, vc);
        double vbox = p.L * p.L * p.L;
        std::printf("| %s | %.3f | %.2f | %u | %.1f | %d | %.1e | %.1e | %d | %.1e | %.1e |\n",
                    p.name, p.fraction(), st.faces, st.max_faces, st.listed, k.widened,
                    st.max_volume, st.max_area, st.set_mismatch, st.sum_error,
                    std::fabs(vsum - vbox) / vbox);
        REQUIRE(st.max_volume <= 1e-10, "%s: volume differs by %.3e", p.name, st.max_volume);
        REQUIRE(st.max_area <= 1e-10, "%s: face area differs by %.3e S", p.name, st.max_area);
        REQUIRE(st.set_mismatch == 0, "%s: %d face-sharing neighbours differ", p.name,
                st.set_mismatch);
        REQUIRE(st.list_mismatch == 0, "%s: %d compact-list entries differ from the records",
                p.name, st.list_mismatch);
        REQUIRE(st.sum_error <= 1e-12, "%s: volumes sum to the box to %.3e", p.name,
                st.sum_error);
        Timing t;
        t.voro = voro_us;
        t.faces = st.faces;
        t.list = 1e6 * median(kt.tl);
        t.f64 = 1e6 * median(kt.t64);
        t.estimate = 1e6 * median(kt.te);
        t.f32 = 1e6 * median(kt.t32);
        t.gather = 1e6 * median(kt.tg);
        t.f32err = kt.f32_volume_error;
        timing.push_back(t);
    }
    std::printf("\ntime per full cell (volume, every face area and neighbour), median of %d "
                "interleaved passes, thread CPU time\n",
                repeats);
    std::printf("| packing | voro++ (us) | kernel f64, face list (us) | ratio | kernel f64, "
                "per-neighbour records (us) | ratio | records with error estimate (us) | face "
                "list with neighbour search (us) | ratio | kernel f32, face list (us) | f32 max "
                "dV/V |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (size_t q = 0; q < packings.size(); q++) {
        const Timing& t = timing[q];
        std::printf("| %s | %.2f | %.2f | %.3f | %.2f | %.3f | %.2f | %.2f | %.2f | %.2f | "
                    "%.1e |\n",
                    packings[q].name, t.voro, t.list, t.list / t.voro, t.f64, t.f64 / t.voro,
                    t.estimate, t.gather, t.gather / t.voro, t.f32, t.f32err);
    }

    linear_benchmark(packings[3], ws);

    std::free(ws);
    if (failures) {
        std::fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    std::printf("\nall checks passed\n");
    return 0;
}
