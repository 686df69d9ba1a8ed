/**
 * @file ff_internal.h
 * @brief Private helpers shared by ff_orbit.c, ff_th.c and ff_eo.c: argument
 *        checks, angle reduction and the unchecked anomaly kernels.
 *
 * Everything here is static inline (no external linkage, no state). The
 * kernels assume their arguments were checked by the public caller.
 */
#ifndef FFCORE_FF_INTERNAL_H
#define FFCORE_FF_INTERNAL_H

#include "ffcore/ff_orbit.h"
#include "ffcore/ff_th.h"
#include "ff_math.h"
#include "ff_quad.h"

/** Tolerance of the Kepler iteration in this build [rad]. */
#if FF_REAL_IS_FLOAT
#define FF_KEPLER_TOL_BUILD_RAD (FF_R(4.0) * FF_EPS * FF_PI)
#else
#define FF_KEPLER_TOL_BUILD_RAD FF_R(FF_KEPLER_TOL_RAD)
#endif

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

/* ---- kernels of ff_th.c shared with ff_eo.c (arguments already checked) ---- */

/**
 * @brief Omega(theta; theta0) = (M(theta) - M(theta0)) / (1 - e^2)^(3/2) (eq. 17),
 *        unwrapped; also returns sin and cos of theta.
 */
ff_real ff_th_omega_kernel(ff_real ecc, ff_real eta, ff_real theta_rad, ff_real theta0_rad,
                           ff_real *sin_th, ff_real *cos_th);

/** @brief Phi~ (eq. 16) from sin theta, cos theta and Omega. */
void ff_th_phi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real phi[FF_MAT6_LEN]);

/** @brief Psi~ (eq. 22) from sin theta, cos theta and Omega. */
void ff_th_psi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real psi[FF_MAT6_LEN]);

/** @brief C~^-1 (eq. 23 with the errata rows 3 and 6). */
void ff_th_c_inv_kernel(ff_real ecc, ff_real c_inv[FF_MAT6_LEN]);

/**
 * @brief S~ by composite Gauss-Legendre in E from e0_rad to e1_rad (unwrapped
 *        eccentric anomalies; Omega measured from e0_rad), nodes a checked count.
 *        e1_rad == e0_rad gives the zero matrix.
 */
void ff_th_s_kernel(ff_real ecc, ff_real eta, ff_real e0_rad, ff_real e1_rad, int nodes,
                    ff_real s[FF_MAT6_LEN]);

/** The entries of Phi~_A (rows 1-2 of eq. 16) that vary: a11 = 0, a21 = 1, a33 = cos th, a36 = sin th. */
typedef struct {
    ff_real a12; /**< -rho cos th */
    ff_real a14; /**< -rho sin th */
    ff_real a15; /**< 3 e rho sin th Omega - 2 */
    ff_real a22; /**< (1 + rho) sin th */
    ff_real a24; /**< -(1 + rho) cos th */
    ff_real a25; /**< 3 rho^2 Omega */
} FfThPhiA;

/** @brief The varying entries of Phi~_A at a quadrature node (Omega from the rule's reference). */
static inline void ff_th_phi_a_rows(ff_real ecc, const FfQuadNode *nd, FfThPhiA *a)
{
    const ff_real rho = nd->rho;
    const ff_real sth = nd->sin_th;
    const ff_real cth = nd->cos_th;
    const ff_real om = nd->omega;
    a->a12 = -rho * cth;
    a->a14 = -rho * sth;
    a->a15 = (FF_R(3.0) * ecc * rho * sth * om) - FF_R(2.0);
    a->a22 = (rho * sth) + sth;
    a->a24 = -((rho * cth) + cth);
    a->a25 = FF_R(3.0) * rho * rho * om;
}

/** @brief Check a node count: a multiple of FF_GL_ORDER in [FF_GL_ORDER, FF_MAX_NODES]. */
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

/** out = a * b for 6x6 row-major matrices (out may not alias a or b). */
static inline void ff_int_mat6_mul(const ff_real a[FF_MAT6_LEN], const ff_real b[FF_MAT6_LEN],
                                   ff_real out[FF_MAT6_LEN])
{
    int i;
    int j;
    int k;
    ff_real acc;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        for (j = 0; j < FF_STATE_DIM; ++j) {
            acc = FF_R(0.0);
            for (k = 0; k < FF_STATE_DIM; ++k) {
                acc += a[(i * FF_STATE_DIM) + k] * b[(k * FF_STATE_DIM) + j];
            }
            out[(i * FF_STATE_DIM) + j] = acc;
        }
    }
}

/** out = m v for a 6x6 row-major m (out may not alias v). */
static inline void ff_int_mat6_vec(const ff_real m[FF_MAT6_LEN], const ff_real v[FF_STATE_DIM],
                                   ff_real out[FF_STATE_DIM])
{
    int i;
    int k;
    ff_real acc;
    for (i = 0; i < FF_STATE_DIM; ++i) {
        acc = FF_R(0.0);
        for (k = 0; k < FF_STATE_DIM; ++k) {
            acc += m[(i * FF_STATE_DIM) + k] * v[k];
        }
        out[i] = acc;
    }
}

#endif /* FFCORE_FF_INTERNAL_H */
