/**
 * @file fuzz_common.h
 * @brief Byte decoder and invariant checks shared by the libFuzzer harnesses (test code).
 *
 * Decoding: every real argument takes one selector byte s, then
 *   s % 4 == 0: a special value from fz_specials[] (NaN, +-Inf, +-0, denormals, DBL_MIN,
 *               +-DBL_MAX, 1e+-300, 1, -1, pi, 2 pi, ...), picked by the next byte;
 *   s % 4 == 1: 8 raw bytes reinterpreted as a double (any bit pattern);
 *   s % 4 >= 2: a plausible value lo + (hi - lo) u, u from the next 2 bytes in [0, 1],
 *               so that the fuzzer reaches the deep (valid-input) paths as well.
 * Integers: a selector byte, then either a value in the plausible range or a raw int32.
 * Input exhausted: bytes read as 0 (plausible value lo), so every input decodes.
 *
 * A failed invariant prints what failed and calls abort(): libFuzzer records the input
 * as a crash (tests/fuzz/crashes/, scripts/fuzz.sh), and the golden replay fails.
 *
 * Golden replay (tests/golden/README.md): built with FZ_GOLDEN, fz_check_status and
 * fz_check_outputs also print the status and the outputs they check, and the harnesses print
 * every other output through the hooks of fuzz_emit.h (which compile to nothing otherwise).
 * A failed invariant aborts the replay too, except in an FF_REAL=float build (see FZ_FAIL).
 */
#ifndef FFCORE_TESTS_FUZZ_COMMON_H
#define FFCORE_TESTS_FUZZ_COMMON_H

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ffcore/ffcore.h"
#include "fuzz_emit.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} FzCursor;

static inline uint8_t fz_byte(FzCursor *c)
{
    uint8_t b = 0u;
    if (c->pos < c->size) {
        b = c->data[c->pos];
        c->pos++;
    }
    return b;
}

static const double fz_specials[] = {
    (double)NAN, (double)INFINITY, -(double)INFINITY, 0.0, -0.0, 4.9406564584124654e-324, -4.9406564584124654e-324,
    DBL_MIN, -DBL_MIN, DBL_MAX, -DBL_MAX, 1e300, -1e300, 1e-300, 1.0, -1.0, 3.141592653589793,
    6.283185307179586, 1e-12, 1e12, 0.5, 0.999999999999, 1.0000000000001, 6.283185307179586e6,
    6.2831853071795866e6, 7e6, 3.986004418e14, 1e-6, 2.2250738585072009e-308, -1e-12, 0.95,
    125.66370614359172 /* 20 revolutions */
};
#define FZ_NSPECIALS (sizeof(fz_specials) / sizeof(fz_specials[0]))

static inline double fz_real(FzCursor *c, double lo, double hi)
{
    const uint8_t s = fz_byte(c);
    double v;
    if ((s % 4u) == 0u) {
        v = fz_specials[fz_byte(c) % FZ_NSPECIALS];
    } else if ((s % 4u) == 1u) {
        uint64_t bits = 0u;
        unsigned int i;
        for (i = 0u; i < 8u; i++) {
            bits = (bits << 8) | (uint64_t)fz_byte(c);
        }
        (void)memcpy(&v, &bits, sizeof v);
    } else {
        const unsigned int u = ((unsigned int)fz_byte(c) << 8) | (unsigned int)fz_byte(c);
        v = lo + ((hi - lo) * ((double)u / 65535.0));
    }
    return v;
}

static inline int fz_int(FzCursor *c, int lo, int hi)
{
    const uint8_t s = fz_byte(c);
    int v;
    if (s < 16u) {
        uint32_t bits = 0u;
        unsigned int i;
        for (i = 0u; i < 4u; i++) {
            bits = (bits << 8) | (uint32_t)fz_byte(c);
        }
        (void)memcpy(&v, &bits, sizeof v);
    } else {
        const unsigned int u = ((unsigned int)fz_byte(c) << 8) | (unsigned int)fz_byte(c);
        v = lo + (int)(u % (unsigned int)(hi - lo + 1));
    }
    return v;
}

/** A plausible reference orbit (or, 1 time in 8, arbitrary a, e, mu). */
static inline FfStatus fz_orbit(FzCursor *c, FfOrbit *orbit)
{
    const uint8_t s = fz_byte(c);
    double a;
    double e;
    double mu;
    if ((s % 8u) == 0u) {
        a = fz_real(c, 1.0, 1e9);
        e = fz_real(c, -0.1, 1.1);
        mu = fz_real(c, 1.0, 1e15);
    } else {
        a = fz_real(c, 6.6e6, 4.3e7);
        e = fz_real(c, 0.0, 0.95);
        mu = FF_MU_EARTH_M3S2;
    }
    {
        const FfStatus st = ff_orbit_init(orbit, (ff_real)a, (ff_real)e, (ff_real)mu);
        fz_emit_orbit("ff_orbit_init", orbit);
        return st;
    }
}

/** FZ_VERBOSE=1 in the environment: harnesses print their decoded arguments (reproducer reports). */
static inline int fz_verbose(void)
{
    return (getenv("FZ_VERBOSE") != NULL) ? 1 : 0;
}

static inline void fz_print_reals(const char *name, const ff_real *x, size_t n)
{
    size_t i;
    (void)fprintf(stderr, "%s =", name);
    for (i = 0u; i < n; i++) {
        (void)fprintf(stderr, " %.17g", (double)x[i]);
    }
    (void)fprintf(stderr, "\n");
}

#if defined(FZ_GOLDEN) && FF_REAL_IS_FLOAT
/* Golden replay of an FF_REAL=float build: the invariants' tolerances are double-precision ones
 * (as for the tests of tests/c outside FF_FLOAT_TESTS), so a failure is one more output line of
 * the replay (compared with the baseline like any other) and the harness goes on. */
#define FZ_FAIL(...)                                                            \
    do {                                                                        \
        (void)printf("double-precision invariant not met: ");                  \
        (void)printf(__VA_ARGS__);                                              \
        (void)printf("\n");                                                     \
    } while (0)
#else
#define FZ_FAIL(...)                                                            \
    do {                                                                        \
        (void)fprintf(stderr, "FUZZ INVARIANT FAILED %s:%d: ", __FILE__, __LINE__); \
        (void)fprintf(stderr, __VA_ARGS__);                                     \
        (void)fprintf(stderr, "\n");                                            \
        abort();                                                                \
    } while (0)
#endif

/** Status within [0, FF_STATUS_COUNT) (and emitted). */
static inline void fz_check_status(const char *what, FfStatus st)
{
    fz_emit_status(what, st);
    if (((int)st < 0) || ((int)st >= (int)FF_STATUS_COUNT)) {
        FZ_FAIL("%s returned status %d outside [0, %d)", what, (int)st, (int)FF_STATUS_COUNT);
    }
}

static inline void fz_check_finite(const char *what, const ff_real *x, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        if (!isfinite((double)x[i])) {
            FZ_FAIL("%s: FF_OK with element %zu = %g not finite", what, i, (double)x[i]);
        }
    }
}

static inline void fz_check_zero(const char *what, FfStatus st, const ff_real *x, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        if (x[i] != (ff_real)0) {
            FZ_FAIL("%s: status %d but output element %zu = %g not zeroed", what, (int)st, i,
                    (double)x[i]);
        }
    }
}

/** FF_OK: outputs finite; an error: outputs zeroed (the contract of ff_types.h). Status and outputs emitted. */
static inline void fz_check_outputs(const char *what, FfStatus st, const ff_real *x, size_t n)
{
    fz_check_status(what, st);
    fz_emit_reals(what, x, n);
    if (st == FF_OK) {
        fz_check_finite(what, x, n);
    } else {
        fz_check_zero(what, st, x, n);
    }
}

static inline double fz_max_abs(const ff_real *x, size_t n)
{
    double m = 0.0;
    size_t i;
    for (i = 0u; i < n; i++) {
        m = fmax(m, fabs((double)x[i]));
    }
    return m;
}

#endif /* FFCORE_TESTS_FUZZ_COMMON_H */
