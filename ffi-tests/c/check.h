/* Minimal assertion helpers shared by the C and C++ test programs. */
#ifndef DC_TEST_CHECK_H
#define DC_TEST_CHECK_H

#include <math.h>
#include <stdio.h>

static int dc_failures = 0;

#define CHECK(cond)                                                         \
    do {                                                                    \
        if (!(cond)) {                                                      \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                 \
            dc_failures++;                                                  \
        }                                                                   \
    } while (0)

#define CHECK_STATUS(call, expected)                                          \
    do {                                                                      \
        int got_ = (int)(call);                                               \
        if (got_ != (int)(expected)) {                                        \
            fprintf(stderr, "%s:%d: %s returned %d, expected %d (%s)\n",      \
                    __FILE__, __LINE__, #call, got_, (int)(expected),         \
                    #expected);                                               \
            dc_failures++;                                                    \
        }                                                                     \
    } while (0)

#define CHECK_CLOSE(a, b, rel)                                                \
    do {                                                                      \
        double a_ = (double)(a), b_ = (double)(b);                            \
        if (!(fabs(a_ - b_) <= (rel) * fabs(b_))) {                           \
            fprintf(stderr, "%s:%d: %s = %.9g, expected %.9g (rel. tol %g)\n", \
                    __FILE__, __LINE__, #a, a_, b_, (double)(rel));           \
            dc_failures++;                                                    \
        }                                                                     \
    } while (0)

#define TEST_EXIT()                                                           \
    do {                                                                      \
        if (dc_failures) {                                                    \
            fprintf(stderr, "%d check(s) failed\n", dc_failures);             \
            return 1;                                                         \
        }                                                                     \
        return 0;                                                             \
    } while (0)

#endif
