/**
 * @file ff_lvlh_kernel.h
 * @brief Private: unchecked kernels of the LVLH_D theta-domain model shared by
 *        ff_lvlh.c and ff_pontryagin.c (arguments checked by the public callers).
 *
 * Fundamental matrix of the LVLH_D d/dtheta model, without the constant
 * Gamma factors (they cancel in every product F(b) F^-1(a)):
 *
 *     F(theta)    = M T(theta)^-1 Phi~(theta),
 *     F(theta)^-1 = C~^-1 Psi~(theta)^T T(theta) M^T,
 *
 * with Phi~, Psi~, C~^-1 of Cho, Park & Choi (2008) eqs. (16), (22), (23)
 * (errata rows), T the Gamma-free pseudo map r~ = rho r, r~' = -e sin(th) r + rho r'
 * and M the RSW -> LVLH_D permutation. Columns of F are ordered as the
 * constants of Phi~: in-plane (1, 2, 4, 5), out-of-plane (3, 6). Omega is the
 * Omega of eq. (17) measured from any fixed reference anomaly.
 */
#ifndef FFCORE_FF_LVLH_KERNEL_H
#define FFCORE_FF_LVLH_KERNEL_H

#include "ffcore/ff_lvlh.h"

/** Sine, cosine and the mean anomaly split M = mean_p + 2 pi rev (mean_p in [-pi, pi]). */
typedef struct {
    ff_real sin_th;  /**< sin(theta) */
    ff_real cos_th;  /**< cos(theta) */
    ff_real mean_p;  /**< principal mean anomaly [rad] */
    ff_real rev;     /**< revolution index (integer-valued) */
} FfLvlhAnomaly;

/** @brief Anomalies of an unwrapped true anomaly (|theta| checked by the caller). */
void ff_lvlh_kern_anomaly(ff_real ecc, ff_real eta, ff_real theta_rad, FfLvlhAnomaly *an);

/** @brief Same from a precomputed sin/cos of theta (sin_th, cos_th must be those of theta_rad). */
void ff_lvlh_kern_anomaly_sc(ff_real ecc, ff_real eta, ff_real theta_rad, ff_real sin_th,
                             ff_real cos_th, FfLvlhAnomaly *an);

/** @brief Omega(theta; theta_ref) = (M(theta) - M(theta_ref)) / eta^3 (eq. 17). */
ff_real ff_lvlh_kern_omega(ff_real eta, const FfLvlhAnomaly *an, const FfLvlhAnomaly *ref);

/** @brief A_xz (eq. 4) and A_y (eq. 5, errata) from sin and cos of theta. */
void ff_lvlh_kern_a(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real a_xz[FF_MAT4_LEN],
                    ff_real a_y[FF_MAT2_LEN]);

/** @brief Gamma-free fundamental matrix F(theta): 4x4 in-plane and 2x2 out-of-plane blocks. */
void ff_lvlh_kern_fund(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                       ff_real f_xz[FF_MAT4_LEN], ff_real f_y[FF_MAT2_LEN]);

/** @brief Its closed-form inverse F(theta)^-1 (same blocks). */
void ff_lvlh_kern_fund_inv(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                           ff_real fi_xz[FF_MAT4_LEN], ff_real fi_y[FF_MAT2_LEN]);

/**
 * @brief Velocity columns of F(theta)^-1 scaled by rho^-4: F^-1 E / rho^4, where
 *        E puts (u_x, u_z) on (x', z') in-plane and u_y on y' out-of-plane.
 * @param[out] g_xz 4x2 row-major (columns u_x, u_z)
 * @param[out] g_y  2x1 (column u_y)
 */
void ff_lvlh_kern_fund_inv_vel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                               ff_real g_xz[8], ff_real g_y[2]);

/** out = a b, 4x4 row-major (out may not alias a or b). */
static inline void ff_lvlh_mul4(const ff_real a[FF_MAT4_LEN], const ff_real b[FF_MAT4_LEN],
                                ff_real out[FF_MAT4_LEN])
{
    int i;
    int j;
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            out[(i * 4) + j] = (a[i * 4] * b[j]) + (a[(i * 4) + 1] * b[4 + j]) +
                               (a[(i * 4) + 2] * b[8 + j]) + (a[(i * 4) + 3] * b[12 + j]);
        }
    }
}

/** out = a b, 2x2 row-major (out may not alias a or b). */
static inline void ff_lvlh_mul2(const ff_real a[FF_MAT2_LEN], const ff_real b[FF_MAT2_LEN],
                                ff_real out[FF_MAT2_LEN])
{
    out[0] = (a[0] * b[0]) + (a[1] * b[2]);
    out[1] = (a[0] * b[1]) + (a[1] * b[3]);
    out[2] = (a[2] * b[0]) + (a[3] * b[2]);
    out[3] = (a[2] * b[1]) + (a[3] * b[3]);
}

#endif /* FFCORE_FF_LVLH_KERNEL_H */
