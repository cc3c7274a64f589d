// Install test (.ci/install.sh): a C++ program built against the installed
// demcontact through its CMake package (find_package(demcontact CONFIG)).
// A sphere at rest overlapping a wall by 2e-5 m under the linear spring with
// k = 2e4 N/m: the force is k * overlap = 0.4 N along the wall normal
// (Cundall and Strack 1979; no damping at zero approach speed).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "demcontact.h"

int main() {
    if (std::string(dc_version_string()) != DC_EXPECTED_VERSION) {
        std::fprintf(stderr, "library %s, package %s\n", dc_version_string(),
                     DC_EXPECTED_VERSION);
        return 1;
    }
    dc_model_spec spec;
    std::memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = 2e4;
    spec.linear_normal.damping_fraction = 0.1;
    dc_model model;
    uint32_t bad_field = DC_FIELD_NONE;
    if (dc_model_prepare(&spec, &model, &bad_field) != DC_STATUS_OK) {
        std::fprintf(stderr, "prepare failed on field %u\n", static_cast<unsigned>(bad_field));
        return 1;
    }
    dc_particle p;
    std::memset(&p, 0, sizeof p);
    p.radius = 1e-3;
    p.mass = 4e-6;
    p.position.z = 1e-3 - 2e-5;
    dc_wall wall;
    std::memset(&wall, 0, sizeof wall);
    wall.normal.z = 1.0;
    dc_history history;
    std::memset(&history, 0, sizeof history);
    dc_forces f;
    dc_status s = dc_model_evaluate_wall(&model, &p, &wall, 1e-6, &history, &f);
    if (s != DC_STATUS_OK) {
        std::fprintf(stderr, "%s\n", dc_status_description(s));
        return 1;
    }
    const double expected = 2e4 * 2e-5;
    if (std::fabs(f.force.z - expected) > 1e-9 * expected || f.force.x != 0.0 ||
        f.force.y != 0.0) {
        std::fprintf(stderr, "force (%g, %g, %.17g) N, expected (0, 0, %.17g)\n", f.force.x,
                     f.force.y, f.force.z, expected);
        return 1;
    }
    std::printf("demcontact %s: wall force %.6g N (expected %.6g)\n", dc_version_string(),
                f.force.z, expected);
    return 0;
}
