/* Bad-input table for every entry point, in both precisions: see
 * bad_input_template.h. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "demcontact.h"

#define REAL double
#define SUF
#define OSUF _f32
#include "bad_input_template.h"
#undef REAL
#undef SUF
#undef OSUF

#define REAL float
#define SUF _f32
#define OSUF
#include "bad_input_template.h"
#undef REAL
#undef SUF
#undef OSUF

int main(void) {
    int f64_failures = bad_input_suite();
    int f32_failures = bad_input_suite_f32();
    printf("bad-input table: %d failure(s) in f64, %d in f32\n", f64_failures, f32_failures);
    TEST_EXIT();
}
