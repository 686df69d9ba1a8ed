/**
 * @file ff_anomaly.h
 * @brief Private: unwrapped-angle reduction and the unchecked anomaly kernels shared by
 *        ff_orbit.c, ff_th.c and ff_eo*.c (arguments checked by the public callers).
 *
 * Unwrapping: an angle is split into a revolution index k and a principal part in
 * [-pi, pi) (ff_int_reduce()), the principal part is converted, and 2 pi k is added back, so
 * every conversion is continuous and monotone across revolutions.
 */
#ifndef FFCORE_FF_ANOMALY_H
#define FFCORE_FF_ANOMALY_H

#include "ff_math.h"

/**
 * @brief Split an unwrapped angle into a revolution index and a principal part:
 *        angle = principal + 2 pi k, principal in [-pi, pi), k integer-valued.
 *
 * The same FF_TWO_PI is used to split and to rebuild, so split-convert-rebuild
 * is continuous and monotone across revolution boundaries.
 */
static inline void ff_int_reduce(ff_real angle_rad, ff_real *principal_rad, ff_real *rev_k)
{
    ff_real k = FF_FLOOR((angle_rad + FF_PI) / FF_TWO_PI);
    ff_real p = angle_rad - (k * FF_TWO_PI);
    if (p >= FF_PI) {
        p -= FF_TWO_PI;
        k += FF_R(1.0);
    } else if (p < -FF_PI) {
        p += FF_TWO_PI;
        k -= FF_R(1.0);
    } else {
        /* already principal */
    }
    *principal_rad = p;
    *rev_k = k;
}

/**
 * @brief Principal eccentric anomaly from the principal true anomaly (both in [-pi, pi]).
 *
 * sin E = eta sin(theta)/rho and cos E = (e + cos theta)/rho with rho > 0, so
 * E = atan2(eta sin theta, e + cos theta) (same half-plane as theta).
 */
static inline ff_real ff_int_ecc_from_true_principal(ff_real ecc, ff_real eta, ff_real sin_th,
                                                     ff_real cos_th)
{
    return FF_ATAN2(eta * sin_th, ecc + cos_th);
}

/** @brief Unwrapped eccentric anomaly of an unwrapped true anomaly (eta = sqrt(1 - e^2)). */
static inline ff_real ff_int_ecc_from_true(ff_real ecc, ff_real eta, ff_real theta_rad)
{
    ff_real th_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_int_reduce(theta_rad, &th_p, &k);
    return ff_int_ecc_from_true_principal(ecc, eta, FF_SIN(th_p), FF_COS(th_p)) +
           (k * FF_TWO_PI);
}

/**
 * @brief Unwrapped mean anomaly from an unwrapped true anomaly, split as
 *        M = mean_principal + 2 pi k (mean_principal in [-pi, pi]).
 * @param[out] sin_th, cos_th sine and cosine of theta (by-products for callers)
 */
static inline void ff_int_mean_from_true(ff_real ecc, ff_real eta, ff_real theta_rad,
                                         ff_real *mean_principal_rad, ff_real *rev_k,
                                         ff_real *sin_th, ff_real *cos_th)
{
    ff_real th_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real s;
    ff_real c;
    ff_real rho;
    ff_real e_p;
    ff_int_reduce(theta_rad, &th_p, &k);
    s = FF_SIN(th_p);
    c = FF_COS(th_p);
    rho = FF_R(1.0) + (ecc * c);
    e_p = ff_int_ecc_from_true_principal(ecc, eta, s, c);
    /* sin E = eta sin(theta) / rho (no extra trig call) */
    *mean_principal_rad = e_p - (ecc * ((eta * s) / rho));
    *rev_k = k;
    *sin_th = s;
    *cos_th = c;
}

#endif /* FFCORE_FF_ANOMALY_H */
