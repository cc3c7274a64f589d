// The header from C++17: a prepared model shared read-only by several
// threads gives results identical to the serial run, and every pair obeys
// Newton's third law; the same for the truncated-sphere per-particle pass.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "demcontact.h"

namespace {

int failures = 0;

void check(bool ok, const char* what, int line) {
    if (!ok) {
        std::fprintf(stderr, "test_cpp.cpp:%d: check failed: %s\n", line, what);
        ++failures;
    }
}
#define CHECK(c) check((c), #c, __LINE__)

struct Pair {
    dc_particle i, j;
};

std::vector<Pair> make_pairs(std::size_t n) {
    std::vector<Pair> pairs(n);
    for (std::size_t k = 0; k < n; ++k) {
        Pair& p = pairs[k];
        std::memset(&p, 0, sizeof p);
        double s = static_cast<double>(k) / static_cast<double>(n);
        p.i.radius = 1e-3 * (1.0 + s);
        p.i.mass = 1e-3;
        p.i.velocity = dc_vec3{0.1 * s, -0.05, 0.02};
        p.i.angular_velocity = dc_vec3{0.0, 3.0 * s, -1.0};
        p.j = p.i;
        p.j.radius = 1e-3 * (2.0 - s);
        p.j.position = dc_vec3{(p.i.radius + p.j.radius) * (0.999 - 0.001 * s), 1e-5 * s, 0.0};
        p.j.velocity = dc_vec3{-0.1, 0.0, 0.01 * s};
    }
    return pairs;
}

void evaluate_range(const dc_model* model, const std::vector<Pair>* pairs, std::size_t begin,
                    std::size_t end, std::vector<dc_forces>* out, std::vector<dc_history>* hist) {
    for (int step = 0; step < 20; ++step) {
        for (std::size_t k = begin; k < end; ++k) {
            const Pair& p = (*pairs)[k];
            if (dc_model_evaluate_pair(model, &p.i, &p.j, 1e-6, &(*hist)[k], &(*out)[k]) !=
                DC_STATUS_OK) {
                (*out)[k].normal_force = NAN;
            }
        }
    }
}

// Truncated-sphere per-particle pass: particle p compressed hydrostatically
// to a strain growing with p and the step, with its own state.
void ts_range(const dc_ts_params* params, std::size_t begin, std::size_t end, std::size_t n,
              std::vector<dc_ts_state>* states, std::vector<std::array<double, 6>>* forces) {
    const uint64_t ids[6] = {1, 2, 3, 4, 5, 6};
    for (int step = 1; step <= 20; ++step) {
        for (std::size_t p = begin; p < end; ++p) {
            const double strain = 0.3 * step / 20.0 * static_cast<double>(p + 1) /
                                  static_cast<double>(n);
            const double r = 0.469e-3 * (1.0 - strain);
            std::array<double, 6> dist, faces;
            dist.fill(r);
            faces.fill(4.0 * r * r);
            if (dc_ts_particle_pass(params, &(*states)[p], dist.data(), 6, ids, 6, faces.data(), 6,
                                    8.0 * r * r * r, (*forces)[p].data(), 6, nullptr, 0,
                                    nullptr) != DC_STATUS_OK) {
                (*forces)[p][0] = NAN;
            }
        }
    }
}

}  // namespace

int main() {
    dc_model_spec spec;
    std::memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = 1e4;
    spec.linear_normal.damping_fraction = 0.3;
    spec.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    spec.coulomb_spring.stiffness = 5e3;
    spec.coulomb_spring.friction = 0.5;
    spec.coulomb_spring.damping_fraction = 0.1;
    dc_model model;
    CHECK(dc_model_prepare(&spec, &model, nullptr) == DC_STATUS_OK);

    const std::size_t n = 4000;
    std::vector<Pair> pairs = make_pairs(n);
    std::vector<dc_forces> serial(n), parallel(n);
    std::vector<dc_history> h_serial(n), h_parallel(n);
    std::memset(h_serial.data(), 0, n * sizeof(dc_history));
    std::memset(h_parallel.data(), 0, n * sizeof(dc_history));
    evaluate_range(&model, &pairs, 0, n, &serial, &h_serial);

    std::array<std::thread, 4> threads;
    for (std::size_t t = 0; t < threads.size(); ++t) {
        threads[t] = std::thread(evaluate_range, &model, &pairs, t * n / 4, (t + 1) * n / 4,
                                 &parallel, &h_parallel);
    }
    for (auto& t : threads) t.join();
    CHECK(std::memcmp(serial.data(), parallel.data(), n * sizeof(dc_forces)) == 0);
    CHECK(std::memcmp(h_serial.data(), h_parallel.data(), n * sizeof(dc_history)) == 0);

    // Newton's third law: (i, j) and (j, i) give opposite forces and swapped
    // torques (first step of a fresh contact).
    int touching = 0;
    for (const Pair& p : pairs) {
        dc_history h1{}, h2{};
        dc_forces f1{}, f2{};
        CHECK(dc_model_evaluate_pair(&model, &p.i, &p.j, 1e-6, &h1, &f1) == DC_STATUS_OK);
        CHECK(dc_model_evaluate_pair(&model, &p.j, &p.i, 1e-6, &h2, &f2) == DC_STATUS_OK);
        double scale = std::sqrt(f1.force.x * f1.force.x + f1.force.y * f1.force.y +
                                 f1.force.z * f1.force.z);
        if (scale > 0.0) ++touching;
        CHECK(std::fabs(f1.force.x + f2.force.x) <= 1e-12 * scale);
        CHECK(std::fabs(f1.force.y + f2.force.y) <= 1e-12 * scale);
        CHECK(std::fabs(f1.force.z + f2.force.z) <= 1e-12 * scale);
        CHECK(std::fabs(f1.torque_i.y - f2.torque_j.y) <= 1e-15 * scale);
        CHECK(std::fabs(f1.torque_j.z - f2.torque_i.z) <= 1e-15 * scale);
    }
    CHECK(touching == static_cast<int>(n));

    // Truncated sphere: 400 particles, 4 threads sharing the parameters.
    {
        dc_ts_spec ts;
        std::memset(&ts, 0, sizeof ts);
        ts.radius = 0.469e-3;
        ts.porosity = 0.105;
        ts.hardness = 97.9e6;
        ts.bulk_modulus = 6.25e9;
        ts.alpha = DC_TS_SEED_ALPHA;
        ts.beta = DC_TS_SEED_BETA;
        ts.voronoi = DC_TS_VORONOI_ON;
        ts.single_contact = DC_TS_SINGLE_CONTACT_INITIAL;
        dc_ts_params params;
        CHECK(dc_ts_prepare(&ts, &params) == DC_STATUS_OK);
        const std::size_t np = 400;
        dc_ts_state fresh;
        CHECK(dc_ts_state_reset(&fresh) == DC_STATUS_OK);
        std::vector<dc_ts_state> s_serial(np, fresh), s_parallel(np, fresh);
        std::vector<std::array<double, 6>> f_serial(np), f_parallel(np);
        ts_range(&params, 0, np, np, &s_serial, &f_serial);
        std::array<std::thread, 4> ts_threads;
        for (std::size_t t = 0; t < ts_threads.size(); ++t) {
            ts_threads[t] = std::thread(ts_range, &params, t * np / 4, (t + 1) * np / 4, np,
                                        &s_parallel, &f_parallel);
        }
        for (auto& t : ts_threads) t.join();
        CHECK(std::memcmp(s_serial.data(), s_parallel.data(), np * sizeof(dc_ts_state)) == 0);
        CHECK(std::memcmp(f_serial.data(), f_parallel.data(), np * sizeof(f_serial[0])) == 0);
        CHECK(f_serial[np - 1][0] > 0.0);
        std::printf("%zu truncated-sphere particles on 4 threads identical to serial\n", np);
    }
    std::printf("%zu contacts on 4 threads identical to serial; Newton's third law holds\n", n);
    if (failures) {
        std::fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
