/**
 * @file test_real_type.c
 * @brief The precision asked for is the precision built: FF_REAL=float gives a
 *        4-byte ff_real that computes in single precision, FF_REAL=double an
 *        8-byte one that computes in double (docs/flight-evidence.md).
 *
 * FF_TEST_REAL_BYTES is set by tests/c/CMakeLists.txt from the CMake option
 * string FF_REAL (not from ff_config.h), so a generated header, a typedef or a
 * library that ignored the option fails here: a precision switch that silently
 * does nothing is a known failure of embedded solvers.
 */
#include <float.h>
#include <stdio.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

#ifndef FF_TEST_REAL_BYTES
#error "FF_TEST_REAL_BYTES must be set by the build (4 for FF_REAL=float, 8 for double)"
#endif

int main(void)
{
    /* 1. the type, against the option the build was configured with */
    FF_CHECK(sizeof(ff_real) == (size_t)FF_TEST_REAL_BYTES);
    FF_CHECK(FF_REAL_IS_FLOAT == ((FF_TEST_REAL_BYTES == 4) ? 1 : 0));

    /* 2. its arithmetic: 1 + 2^-30 is 1 in float (24-bit significand), not in
     *    double (53 bits); volatile keeps the compiler from folding in a wider type. */
    {
        volatile ff_real one = (ff_real)1.0;
        volatile ff_real tiny = (ff_real)9.313225746154785e-10; /* 2^-30, exact in both */
        volatile ff_real sum = one + tiny;
        FF_CHECK((sum == one) == (FF_TEST_REAL_BYTES == 4));
    }

    /* 3. the library: ff_linsolve solves 3 x = 1 and returns 1/3 rounded to ff_real,
     *    so |x - 1/3| is about 1e-8 in float and 0 in double (to double's rounding). */
    {
        static FfLinsolveWork work;
        const ff_real a[1] = {(ff_real)3.0};
        const ff_real b[1] = {(ff_real)1.0};
        ff_real x[1] = {(ff_real)0.0};
        double err;
        FF_CHECK_STATUS(ff_linsolve(1, a, b, x, NULL, &work), FF_OK);
        err = fabs((double)x[0] - (1.0 / 3.0));
        if (FF_TEST_REAL_BYTES == 4) {
            FF_CHECK(err > 1.0e-9);                     /* single-precision rounding is there */
            FF_CHECK(err <= 0.5 * (double)FLT_EPSILON); /* and no worse than half an ulp */
        } else {
            FF_CHECK(err <= 0.5 * DBL_EPSILON);
        }
    }
    (void)printf("ff_real is %u bytes (FF_REAL=%s requested)\n", (unsigned)sizeof(ff_real),
                 (FF_TEST_REAL_BYTES == 4) ? "float" : "double");
    FF_TEST_END();
}
