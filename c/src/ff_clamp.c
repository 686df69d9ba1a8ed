/**
 * @file ff_clamp.c
 * @brief ff_clamp_thrust(): per-axis dead band and saturation (Dumitriu et
 *        al. eq. 9) or the same on the Euclidean norm, keeping the direction.
 */
#include <float.h>
#include <stddef.h>

#include "ffcore/ff_clamp.h"
#include "ff_math.h"

/** Component count of a thrust command. */
#define FF_CLAMP_DIM 3

/** Machine epsilon of ff_real (the shrink step of the norm limit). */
#if FF_REAL_IS_FLOAT
#define FF_CLAMP_EPS FLT_EPSILON
#else
#define FF_CLAMP_EPS DBL_EPSILON
#endif

/** Bound on the shrink steps that take a rounded |u| = u_max (1 + few eps) to <= u_max. */
#define FF_CLAMP_SHRINK_MAX 4

/**
 * |u|_2 computed as s |u/s|_2 with s = max|u_i|, so that finite components
 * near the overflow threshold do not make the norm +Inf (which would zero
 * the command) and tiny ones do not underflow to 0.
 */
static ff_real ff_clamp_norm3(const ff_real u[FF_CLAMP_DIM])
{
    ff_real s = FF_R(0.0);
    ff_real sum = FF_R(0.0);
    ff_real result = FF_R(0.0);
    int i;

    for (i = 0; i < FF_CLAMP_DIM; i++) {
        if (FF_FABS(u[i]) > s) {
            s = FF_FABS(u[i]);
        } else {
            /* not larger */
        }
    }
    if (s > FF_R(0.0)) {
        for (i = 0; i < FF_CLAMP_DIM; i++) {
            ff_real q = u[i] / s;
            sum += q * q;
        }
        result = s * FF_SQRT(sum);
    } else {
        /* zero vector */
    }
    return result;
}

/** The argument checks of ff_clamp_thrust(), in the order of ff_clamp.h's @return list. */
static FfStatus ff_clamp_check(FfClampMode mode, const ff_real u_in[3], ff_real u_min, ff_real u_max,
                               const ff_real u_out[3])
{
    FfStatus status = FF_OK;
    if ((u_in == NULL) || (u_out == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else if ((mode != FF_CLAMP_PER_AXIS) && (mode != FF_CLAMP_NORM)) {
        status = FF_ERR_BAD_MODE;
    } else if ((ff_is_finite(u_in[0]) == 0) || (ff_is_finite(u_in[1]) == 0) ||
               (ff_is_finite(u_in[2]) == 0) || (ff_is_finite(u_min) == 0) ||
               (ff_is_finite(u_max) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((u_min < FF_R(0.0)) || (u_max < FF_R(0.0)) || (u_min > u_max) ||
               ((u_max > FF_R(0.0)) && (u_max < FF_REAL_MIN_NORMAL))) {
        status = FF_ERR_THRUST_LIMITS;
    } else {
        /* valid arguments */
    }
    return status;
}

/** Per axis: a component below u_min in magnitude is zeroed, one above u_max saturated. */
static void ff_clamp_per_axis(ff_real v[FF_CLAMP_DIM], ff_real u_min, ff_real u_max)
{
    int i;
    for (i = 0; i < FF_CLAMP_DIM; i++) {
        ff_real a = FF_FABS(v[i]);
        if (a < u_min) {
            v[i] = FF_R(0.0);
        } else if (a > u_max) {
            v[i] = (v[i] > FF_R(0.0)) ? u_max : -u_max;
        } else {
            /* inside [u_min, u_max]: unchanged */
        }
    }
}

/**
 * Norm above u_max: scaled onto the sphere |v| = u_max, direction kept. Scale first by
 * s = max|u_i| (w = u/s, 1 <= |w| <= sqrt 3), then by u_max/|w| in [u_max/sqrt 3, u_max]: a
 * factor u_max/|u| itself would be subnormal (imprecise) for |u| near DBL_MAX or a tiny u_max.
 */
static void ff_clamp_to_norm(ff_real v[FF_CLAMP_DIM], ff_real u_max)
{
    ff_real s = FF_R(0.0);
    ff_real wnorm;
    ff_real scale;
    int it;
    int i;
    for (i = 0; i < FF_CLAMP_DIM; i++) {
        s = (FF_FABS(v[i]) > s) ? FF_FABS(v[i]) : s;
    }
    for (i = 0; i < FF_CLAMP_DIM; i++) {
        v[i] = v[i] / s; /* s > 0 since norm > u_max >= 0 */
    }
    wnorm = ff_clamp_norm3(v);
    scale = u_max / wnorm;
    for (i = 0; i < FF_CLAMP_DIM; i++) {
        v[i] = v[i] * scale;
    }
    /* rounding may leave the computed |v| an ulp or two above u_max: shrink by
       one eps (bounded) until it is <= u_max; 1 - eps is exact in ff_real */
    for (it = 0; it < FF_CLAMP_SHRINK_MAX; it++) {
        if (ff_clamp_norm3(v) > u_max) {
            for (i = 0; i < FF_CLAMP_DIM; i++) {
                v[i] = v[i] * (FF_R(1.0) - FF_CLAMP_EPS);
            }
        } else {
            /* within the limit: nothing more to shrink */
        }
    }
}

/** Norm mode: zero below u_min, onto the sphere above u_max, unchanged in between. */
static void ff_clamp_norm_mode(ff_real v[FF_CLAMP_DIM], ff_real u_min, ff_real u_max)
{
    ff_real norm = ff_clamp_norm3(v);
    int i;
    if (norm < u_min) {
        for (i = 0; i < FF_CLAMP_DIM; i++) {
            v[i] = FF_R(0.0);
        }
    } else if (norm > u_max) {
        ff_clamp_to_norm(v, u_max);
    } else {
        /* inside [u_min, u_max]: unchanged */
    }
}

FfStatus ff_clamp_thrust(FfClampMode mode, const ff_real u_in[3], ff_real u_min, ff_real u_max,
                         ff_real u_out[3], int *clamped)
{
    const FfStatus status = ff_clamp_check(mode, u_in, u_min, u_max, u_out);
    ff_real v[FF_CLAMP_DIM] = {FF_R(0.0), FF_R(0.0), FF_R(0.0)};
    int changed = 0;
    int i;

    if (status == FF_OK) {
        /* work on a copy: u_out may alias u_in */
        for (i = 0; i < FF_CLAMP_DIM; i++) {
            v[i] = u_in[i];
        }
        if (mode == FF_CLAMP_PER_AXIS) {
            ff_clamp_per_axis(v, u_min, u_max);
        } else {
            ff_clamp_norm_mode(v, u_min, u_max);
        }
        for (i = 0; i < FF_CLAMP_DIM; i++) {
            /* compare before writing: u_in may be u_out */
            if (v[i] != u_in[i]) {
                changed = 1;
            } else {
                /* component kept (including a zero inside the dead band) */
            }
        }
    } else {
        /* error: v stays zero, changed stays 0 */
    }

    if (u_out != NULL) {
        for (i = 0; i < FF_CLAMP_DIM; i++) {
            u_out[i] = v[i];
        }
    } else {
        /* nowhere to write */
    }
    if (clamped != NULL) {
        *clamped = changed;
    } else {
        /* optional output not requested */
    }
    return status;
}
