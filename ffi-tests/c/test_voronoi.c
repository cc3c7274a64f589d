/* dc_voronoi_*: a cubic-lattice cell (closed form), gathered and indexed
 * neighbours, a wall, the linearised volume against an exact recomputation,
 * an empty radical cell, and the bad-input table, in both precisions. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "demcontact.h"

#define REAL double
#define SUF
#include "voronoi_template.h"
#undef REAL
#undef SUF

#define REAL float
#define SUF _f32
#include "voronoi_template.h"
#undef REAL
#undef SUF

int main(void) {
    /* 64 KiB: on the heap, one per thread in a real host. */
    dc_voronoi_workspace *ws = (dc_voronoi_workspace *)malloc(sizeof *ws);
    int f64_failures, f32_failures;
    if (!ws) return 1;
    f64_failures = voronoi_suite(ws, 1e-12);
    f32_failures = voronoi_suite_f32(ws, 2e-5);
    printf("voronoi: %d failure(s) in f64, %d in f32\n", f64_failures, f32_failures);
    free(ws);
    TEST_EXIT();
}
