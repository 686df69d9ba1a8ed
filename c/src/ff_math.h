/**
 * @file ff_math.h
 * @brief Private: libm wrappers and helpers matched to ff_real, so that a
 *        float build calls the float functions (sqrtf, ...) and a double build
 *        the double ones, with no silent promotion.
 */
#ifndef FFCORE_FF_MATH_H
#define FFCORE_FF_MATH_H

#include <float.h>
#include <math.h>
#include "ffcore/ff_types.h"

#if FF_REAL_IS_FLOAT
#define FF_SQRT(x) sqrtf(x)
#define FF_FABS(x) fabsf(x)
#define FF_SIN(x) sinf(x)
#define FF_COS(x) cosf(x)
#define FF_ATAN2(y, x) atan2f((y), (x))
#define FF_FLOOR(x) floorf(x)
#define FF_EPS (1.1920929e-7F)
#else
#define FF_SQRT(x) sqrt(x)
#define FF_FABS(x) fabs(x)
#define FF_SIN(x) sin(x)
#define FF_COS(x) cos(x)
#define FF_ATAN2(y, x) atan2((y), (x))
#define FF_FLOOR(x) floor(x)
#define FF_EPS (2.220446049250313e-16)
#endif

/** Smallest normal ff_real (FLT_MIN or DBL_MIN): the lower end of documented ranges. */
#if FF_REAL_IS_FLOAT
#define FF_REAL_MIN_NORMAL FLT_MIN
#else
#define FF_REAL_MIN_NORMAL DBL_MIN
#endif

/** A real literal in ff_real precision. */
#define FF_R(x) ((ff_real)(x))

/** pi and 2 pi in ff_real. */
#define FF_PI FF_R(3.14159265358979323846)
#define FF_TWO_PI FF_R(6.28318530717958647692)

/**
 * @brief 1 if x is finite (neither NaN nor +-Inf), else 0. Written without
 *        isfinite() so it behaves the same under -ffast-math-free toolchains
 *        whose libm lacks the C99 classification macros.
 */
static inline int ff_is_finite(ff_real x)
{
    return ((x == x) && ((x - x) == FF_R(0.0))) ? 1 : 0;
}

/**
 * Largest array any public function checks for NaN/Inf: the avoidance reference
 * trajectory, (FF_MAX_STEPS + 1) x FF_MAX_SPACECRAFT x 3 positions (ff_pontryagin.h).
 */
#define FF_ALL_FINITE_MAX_LEN ((FF_MAX_STEPS + 1) * FF_MAX_SPACECRAFT * 3)

/** 1 if each of the n reals of v is finite, else 0 (n <= FF_ALL_FINITE_MAX_LEN, the loop bound). */
static inline int ff_all_finite(const ff_real *v, int n)
{
    int ok = 1;
    int i;
    for (i = 0; (i < FF_ALL_FINITE_MAX_LEN) && (i < n); ++i) {
        if (ff_is_finite(v[i]) == 0) {
            ok = 0;
        } else {
            /* element finite */
        }
    }
    return ok;
}

#endif /* FFCORE_FF_MATH_H */
