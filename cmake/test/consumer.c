/* Install test (.ci/install.sh): a C program built against the installed
 * demcontact only (header and library found through pkg-config). Two spheres
 * at rest overlapping by 1e-5 m under the linear spring-dashpot law with
 * k = 1e4 N/m: the force on the first is k * overlap = 0.1 N along -x
 * (Cundall and Strack 1979, the linear normal spring; no damping at zero
 * approach speed). Also checks that the linked library is the version of
 * the header and of the package (DC_EXPECTED_VERSION, from pkg-config). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "demcontact.h"

#ifndef DC_EXPECTED_VERSION
#error "compile with -DDC_EXPECTED_VERSION=\"major.minor.patch\""
#endif

int main(void) {
    dc_model_spec spec;
    dc_model model;
    dc_particle a, b;
    dc_history history;
    dc_forces f;
    uint32_t bad_field = DC_FIELD_NONE;
    dc_status s;
    double expected;

    if (strcmp(dc_version_string(), DC_EXPECTED_VERSION) != 0 ||
        dc_version() != DC_VERSION_MAJOR * 10000u + DC_VERSION_MINOR * 100u + DC_VERSION_PATCH) {
        fprintf(stderr, "version mismatch: library %s (%u), package %s\n", dc_version_string(),
                (unsigned)dc_version(), DC_EXPECTED_VERSION);
        return 1;
    }
    memset(&spec, 0, sizeof spec);
    spec.normal_law = DC_NORMAL_LINEAR;
    spec.linear_normal.stiffness = 1e4;
    spec.linear_normal.damping_fraction = 0.2;
    spec.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    spec.coulomb_spring.stiffness = 5e3;
    spec.coulomb_spring.friction = 0.5;
    if (dc_model_prepare(&spec, &model, &bad_field) != DC_STATUS_OK) {
        fprintf(stderr, "prepare failed on field %u\n", (unsigned)bad_field);
        return 1;
    }
    memset(&a, 0, sizeof a);
    a.radius = 1e-3;
    a.mass = 4e-6;
    b = a;
    b.position.x = 1.99e-3;
    memset(&history, 0, sizeof history);
    s = dc_model_evaluate_pair(&model, &a, &b, 1e-6, &history, &f);
    if (s != DC_STATUS_OK) {
        fprintf(stderr, "%s\n", dc_status_description(s));
        return 1;
    }
    expected = -1e4 * (2e-3 - 1.99e-3);
    if (fabs(f.force.x - expected) > 1e-9 * fabs(expected) || f.force.y != 0.0 ||
        f.force.z != 0.0) {
        fprintf(stderr, "force (%.17g, %g, %g) N, expected (%.17g, 0, 0)\n", f.force.x,
                f.force.y, f.force.z, expected);
        return 1;
    }
    printf("demcontact %s: force on a %.6g N (expected %.6g)\n", dc_version_string(),
           f.force.x, expected);
    return 0;
}
