/**
 * @file test_robust_coverage.c
 * @brief Tests for branches of c/src that the rest of the C suite left uncovered
 *        (docs/coverage.md, issue 5), and the reproducer of one finding in ff_lu.c.
 *
 * Each test states where its expected value comes from: a closed form worked out in the
 * comment, the contract of the header, or a property (continuity, equality with another
 * public function) that the code must have whichever branch it takes.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

/* ------------------------------------------------------------------------ */
/* ff_linsolve: exits of the Hager-Higham estimator, overflow of ||A^-1||    */
/* ------------------------------------------------------------------------ */

static FfLinsolveWork lwork;

static void test_lu_estimator(void)
{
    ff_real x[3];
    ff_real cond = (ff_real)-1;

    /* A = diag(1, -1, 1): kappa_1 = ||A||_1 ||A^-1||_1 = 1 exactly, x = (1, -2, 3).
       The estimator (ff_lu.c): v = (1/3, 1/3, 1/3) gives 1; s = (1, -1, 1), A^-T s = (1, 1, 1)
       picks column 0, whose estimate ||A^-1 e_0||_1 = 1 does not exceed 1 while its sign
       vector differs from s: the "did not grow" exit. */
    {
        const ff_real a[9] = {1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0};
        const ff_real b[3] = {1.0, 2.0, 3.0};
        FF_CHECK_STATUS(ff_linsolve(3, a, b, x, &cond, &lwork), FF_OK);
        FF_CHECK(cond == 1.0);
        FF_CHECK(x[0] == 1.0 && x[1] == -2.0 && x[2] == 3.0);
        /* cond_estimate is optional (ff_linsolve.h: may be NULL): same x */
        x[0] = x[1] = x[2] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(3, a, b, x, NULL, &lwork), FF_OK);
        FF_CHECK(x[0] == 1.0 && x[1] == -2.0 && x[2] == 3.0);
    }

    /* Finding (fixed in ff_lu.c): A = 1e-308 I, b = 1e-308 (1, 1): kappa_1 = 1, x = (1, 1).
       The final alternating vector (1, -2) of the estimator was applied unscaled:
       A^-1 (1, -2) = (1e308, -2e308) overflowed, and the solve was refused with
       FF_ERR_ILL_CONDITIONED and cond_estimate = DBL_MAX for a perfectly conditioned A.
       Every estimate is ||A^-1 v||_1 for a unit v (ff_lu.c), so 1e308 here, times
       ||A||_1 = 1e-308: 1 to rounding. */
    {
        const ff_real a[4] = {1e-308, 0.0, 0.0, 1e-308};
        const ff_real b[2] = {1e-308, 1e-308};
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, &cond, &lwork), FF_OK);
        FF_CHECK_REL(cond, 1.0, 4.0 * DBL_EPSILON);
        FF_CHECK(x[0] == 1.0 && x[1] == 1.0);
        /* the same at a normal scale: the estimator is scale-free */
        {
            const ff_real a1[4] = {1.0, 0.0, 0.0, 1.0};
            const ff_real b1[2] = {1.0, 1.0};
            ff_real c1 = (ff_real)-1;
            FF_CHECK_STATUS(ff_linsolve(2, a1, b1, x, &c1, &lwork), FF_OK);
            FF_CHECK(c1 == 1.0);
        }
    }

    /* ||A^-1||_1 itself above DBL_MAX: ff_linsolve.h, "an estimate that overflows is reported
       as the largest finite ff_real", hence FF_ERR_ILL_CONDITIONED, x zeroed.
       A = 4.9e-324 I (the smallest subnormal, C11's DBL_TRUE_MIN): kappa_1 = 1, but
       ||A^-1 (1/2, 1/2)||_1 = 2^1074 is not representable (the first estimate overflows);
       only an all-subnormal A (||A^-1||_1 > DBL_MAX) meets this. */
    {
        const ff_real a[4] = {4.9406564584124654e-324, 0.0, 0.0, 4.9406564584124654e-324};
        const ff_real b[2] = {4.9406564584124654e-324, 4.9406564584124654e-324};
        x[0] = x[1] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, &cond, &lwork), FF_ERR_ILL_CONDITIONED);
        FF_CHECK(cond == DBL_MAX);
        FF_CHECK(x[0] == 0.0 && x[1] == 0.0);
        /* the same without the optional cond_estimate: same status, x zeroed */
        x[0] = x[1] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, NULL, &lwork), FF_ERR_ILL_CONDITIONED);
        FF_CHECK(x[0] == 0.0 && x[1] == 0.0);
    }
}

int main(void)
{
    test_lu_estimator();
    FF_TEST_END();
}
