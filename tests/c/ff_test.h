/**
 * @file ff_test.h
 * @brief Minimal test harness for the C unit tests (test code only: uses stdio).
 *
 * Each check prints a line on failure; FF_TEST_END prints the closing line
 * "N passed, N failed" and returns non-zero if anything failed.
 */
#ifndef FFCORE_TESTS_FF_TEST_H
#define FFCORE_TESTS_FF_TEST_H

#include <math.h>
#include <stdio.h>

static int ff_test_passed = 0;
static int ff_test_failed = 0;

/** Check a condition. */
#define FF_CHECK(cond)                                                          \
    do {                                                                        \
        if (cond) {                                                             \
            ff_test_passed++;                                                   \
        } else {                                                                \
            ff_test_failed++;                                                   \
            (void)printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);        \
        }                                                                       \
    } while (0)

/** Check |got - want| <= tol. */
#define FF_CHECK_NEAR(got, want, tol)                                           \
    do {                                                                        \
        double ff_g_ = (double)(got), ff_w_ = (double)(want), ff_t_ = (double)(tol); \
        if (fabs(ff_g_ - ff_w_) <= ff_t_) {                                     \
            ff_test_passed++;                                                   \
        } else {                                                                \
            ff_test_failed++;                                                   \
            (void)printf("FAIL %s:%d: %s = %.17g, want %.17g (tol %.3g, diff %.3g)\n", \
                         __FILE__, __LINE__, #got, ff_g_, ff_w_, ff_t_,         \
                         fabs(ff_g_ - ff_w_));                                  \
        }                                                                       \
    } while (0)

/** Check a relative error |got - want| <= rtol |want|. */
#define FF_CHECK_REL(got, want, rtol)                                           \
    FF_CHECK_NEAR((got), (want), (rtol) * fabs((double)(want)))

/** Check a status code. */
#define FF_CHECK_STATUS(expr, want)                                             \
    do {                                                                        \
        int ff_s_ = (int)(expr);                                                \
        if (ff_s_ == (int)(want)) {                                             \
            ff_test_passed++;                                                   \
        } else {                                                                \
            ff_test_failed++;                                                   \
            (void)printf("FAIL %s:%d: %s returned %d, want %s (%d)\n", __FILE__, \
                         __LINE__, #expr, ff_s_, #want, (int)(want));           \
        }                                                                       \
    } while (0)

/** Print the closing line and return the exit status from main(). */
#define FF_TEST_END()                                                           \
    do {                                                                        \
        (void)printf("%d passed, %d failed\n", ff_test_passed, ff_test_failed); \
        return (ff_test_failed == 0 && ff_test_passed > 0) ? 0 : 1;             \
    } while (0)

/** Deterministic pseudo-random numbers for tests (xorshift64*), uniform in [lo, hi). */
static inline double ff_test_uniform(unsigned long long *state, double lo, double hi)
{
    unsigned long long x = *state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *state = x;
    return lo + (hi - lo) * ((double)((x * 2685821657736338717ULL) >> 11) / 9007199254740992.0);
}

#endif /* FFCORE_TESTS_FF_TEST_H */
