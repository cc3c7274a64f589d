/* Hand-written C floors of the kernel's batch paths: the same arithmetic as
 * dc_model_evaluate_pairs[_f32] for four law combinations, written directly
 * for one combination each (no descriptor, no dispatch, no checks), reading
 * the same structure-of-arrays inputs and writing the same histories and
 * outputs. The `_checked` twins add the kernel's per-contact input checks.
 * Compiled with -O3 for the baseline target by perf/build.rs. */
#include <math.h>
#include <float.h>
#include <string.h>
#include "floor.h"

#define R double
#define S _f64
#define SQRT sqrt
#define EPS DBL_EPSILON
#define MINPOS DBL_MIN
#define CHECKED 0
#define C
#include "floor_body.h"
#undef CHECKED
#undef C
#define CHECKED 1
#define C _checked
#include "floor_body.h"
#undef R
#undef S
#undef SQRT
#undef EPS
#undef MINPOS
#undef CHECKED
#undef C

#define R float
#define S _f32
#define SQRT sqrtf
#define EPS FLT_EPSILON
#define MINPOS FLT_MIN
#define CHECKED 0
#define C
#include "floor_body.h"
#undef CHECKED
#undef C
#define CHECKED 1
#define C _checked
#include "floor_body.h"
