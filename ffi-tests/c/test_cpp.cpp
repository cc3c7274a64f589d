// The header from C++17: a prepared model shared read-only by several
// threads gives results identical to the serial run, and every pair obeys
// Newton's third law.
#include <array>
#include <cmath>
#include <cstdio>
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
    std::printf("%zu contacts on 4 threads identical to serial; Newton's third law holds\n", n);
    if (failures) {
        std::fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
