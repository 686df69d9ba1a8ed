/**
 * @file ff_th_kernel.h
 * @brief Private: the unchecked Tschauner-Hempel kernels of ff_th.c that ff_eo*.c also use
 *        (Cho, Park & Choi 2008; arguments checked by the public callers).
 */
#ifndef FFCORE_FF_TH_KERNEL_H
#define FFCORE_FF_TH_KERNEL_H

#include "ffcore/ff_th.h"
#include "ff_math.h"
#include "ff_quad.h"

/** @brief Phi~ (eq. 16) from sin theta, cos theta and Omega. */
void ff_th_phi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real phi[FF_MAT6_LEN]);

/** @brief Psi~ (eq. 22) from sin theta, cos theta and Omega. */
void ff_th_psi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real psi[FF_MAT6_LEN]);

/** @brief C~^-1 (eq. 23 with the errata rows 3 and 6). */
void ff_th_c_inv_kernel(ff_real ecc, ff_real c_inv[FF_MAT6_LEN]);

/** @brief Phi~^-1 = C~^-1 Psi~^T (eq. 24) from sin theta, cos theta and Omega. */
void ff_th_phi_inv_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                          ff_real phi_inv[FF_MAT6_LEN]);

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

#endif /* FFCORE_FF_TH_KERNEL_H */
