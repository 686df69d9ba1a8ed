/**
 * @file ff_check.h
 * @brief Private: the argument checks and output zeroing that ff_orbit.c, ff_th.c, ff_eo*.c
 *        and ff_lvlh.c share, each rule written once. The order of the checks inside each
 *        helper is the order of the callers' documented @return lists.
 */
#ifndef FFCORE_FF_CHECK_H
#define FFCORE_FF_CHECK_H

#include <stddef.h>

#include "ffcore/ff_orbit.h"
#include "ffcore/ff_th.h"
#include "ff_math.h"

/** Set the n reals of v to zero (n <= FF_MAT6_LEN); v may be NULL. */
static inline void ff_int_zero(ff_real *v, int n)
{
    int i;
    if (v != NULL) {
        for (i = 0; (i < FF_MAT6_LEN) && (i < n); ++i) {
            v[i] = FF_R(0.0);
        }
    } else {
        /* nothing to zero */
    }
}

/** Zero every field of an orbit (valid_marker 0: not initialised). */
static inline void ff_int_zero_orbit(FfOrbit *orbit)
{
    orbit->sma_m = FF_R(0.0);
    orbit->ecc = FF_R(0.0);
    orbit->mu_m3s2 = FF_R(0.0);
    orbit->n_rad_s = FF_R(0.0);
    orbit->p_m = FF_R(0.0);
    orbit->h_m2_s = FF_R(0.0);
    orbit->gamma_s05 = FF_R(0.0);
    orbit->eta = FF_R(0.0);
    orbit->valid_marker = 0u;
}

/** Check an unwrapped angle: FF_ERR_NOT_FINITE or FF_ERR_OUT_OF_RANGE or FF_OK. */
static inline FfStatus ff_int_check_angle(ff_real angle_rad)
{
    FfStatus status = FF_OK;
    if (ff_is_finite(angle_rad) == 0) {
        status = FF_ERR_NOT_FINITE;
    } else if (FF_FABS(angle_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD)) {
        status = FF_ERR_OUT_OF_RANGE;
    } else {
        status = FF_OK;
    }
    return status;
}

/** Check an eccentricity: FF_ERR_NOT_FINITE, FF_ERR_ECC_RANGE (e < 0 or e >= 1) or FF_OK. */
static inline FfStatus ff_int_check_ecc(ff_real ecc)
{
    FfStatus status = FF_OK;
    if (ff_is_finite(ecc) == 0) {
        status = FF_ERR_NOT_FINITE;
    } else if ((ecc < FF_R(0.0)) || (ecc >= FF_R(1.0))) {
        status = FF_ERR_ECC_RANGE;
    } else {
        status = FF_OK;
    }
    return status;
}

/** Check a node count: a multiple of FF_GL_ORDER in [FF_GL_ORDER, FF_MAX_NODES]. */
static inline FfStatus ff_int_check_nodes(int nodes)
{
    FfStatus status = FF_OK;
    if ((nodes < FF_GL_ORDER) || (nodes > FF_MAX_NODES) || ((nodes % FF_GL_ORDER) != 0)) {
        status = FF_ERR_NODES_RANGE;
    } else {
        status = FF_OK;
    }
    return status;
}

/**
 * Start of a public function with one real output at one anomaly, in this order: out NULL
 * (FF_ERR_NULL_POINTER; else *out is zeroed), the orbit (ff_orbit_check()), the angle
 * (ff_int_check_angle()); else FF_OK.
 */
static inline FfStatus ff_int_check_orbit_angle(const FfOrbit *orbit, ff_real theta_rad,
                                                ff_real *out)
{
    FfStatus status = FF_OK;
    if (out == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *out = FF_R(0.0);
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_int_check_angle(theta_rad);
    } else {
        /* pointer or orbit error reported */
    }
    return status;
}

/**
 * Check the arguments of a state conversion at one anomaly, in this order: in or out NULL
 * (FF_ERR_NULL_POINTER), the orbit (ff_orbit_check()), the angle (ff_int_check_angle()),
 * a NaN/Inf among the FF_STATE_DIM reals of in (FF_ERR_NOT_FINITE); else FF_OK.
 */
static inline FfStatus ff_int_check_state_args(const FfOrbit *orbit, ff_real theta_rad,
                                               const ff_real *in, const ff_real *out)
{
    FfStatus status = FF_OK;
    if ((in == NULL) || (out == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_int_check_angle(theta_rad);
    } else {
        /* pointer or orbit error reported */
    }
    if (status == FF_OK) {
        if (ff_all_finite(in, FF_STATE_DIM) == 0) {
            status = FF_ERR_NOT_FINITE;
        } else {
            status = FF_OK;
        }
    } else {
        /* earlier error reported */
    }
    return status;
}

/**
 * Check a computed output of n (<= FF_MAT6_LEN) reals from finite inputs: FF_OK if all are
 * finite, else the output is zeroed and FF_ERR_NOT_FINITE returned (a scaling overflowed).
 */
static inline FfStatus ff_int_check_result(ff_real *out, int n)
{
    FfStatus status = FF_OK;
    if (ff_all_finite(out, n) == 0) {
        ff_int_zero(out, n);
        status = FF_ERR_NOT_FINITE;
    } else {
        status = FF_OK;
    }
    return status;
}

#endif /* FFCORE_FF_CHECK_H */
