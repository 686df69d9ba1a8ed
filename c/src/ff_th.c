/**
 * @file ff_th.c
 * @brief Tschauner-Hempel dynamics in pseudo coordinates (ff_th.h): the
 *        Yamanaka-Ankersen fundamental matrix Phi~ (Cho, Park & Choi 2008,
 *        eq. 16), its adjoint Psi~ (eq. 22), C~ and C~^-1 (eq. 23), the
 *        inverse-free Phi~^-1 (eq. 24), the STM, the transforms of eq. (6) and
 *        the matrix S~ (eqs. 29, 33) by Gauss-Legendre quadrature in E.
 *
 * Notation: rho = 1 + e cos(theta), s = rho sin(theta), c = rho cos(theta),
 * c' = -(sin th + e sin 2th), s' = cos th + e cos 2th,
 * Omega = (M(theta) - M(theta0)) / (1 - e^2)^(3/2) (unwrapped M).
 */
#include <stddef.h>

#include "ffcore/ff_th.h"
#include "ff_anomaly.h"
#include "ff_check.h"
#include "ff_mat6.h"
#include "ff_math.h"
#include "ff_quad.h"
#include "ff_th_kernel.h"

/** Common checks of (orbit, theta, theta0). */
static FfStatus ff_th_check_two_angles(const FfOrbit *orbit, ff_real theta_rad,
                                       ff_real theta0_rad)
{
    FfStatus status = ff_orbit_check(orbit);
    if (status == FF_OK) {
        if ((ff_is_finite(theta_rad) == 0) || (ff_is_finite(theta0_rad) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else {
            status = ff_int_check_angle(theta_rad);
            if (status == FF_OK) {
                status = ff_int_check_angle(theta0_rad);
            } else {
                /* theta out of range reported */
            }
        }
    } else {
        /* orbit error reported */
    }
    return status;
}

/**
 * Omega(theta; theta0) = (M(theta) - M(theta0)) / (1 - e^2)^(3/2) (eq. 17), unwrapped; also
 * returns sin and cos of theta.
 */
static ff_real ff_th_omega_kernel(ff_real ecc, ff_real eta, ff_real theta_rad,
                                  ff_real theta0_rad, ff_real *sin_th, ff_real *cos_th)
{
    ff_real m_p = FF_R(0.0);
    ff_real k = FF_R(0.0);
    ff_real m0_p = FF_R(0.0);
    ff_real k0 = FF_R(0.0);
    ff_real s0 = FF_R(0.0);
    ff_real c0 = FF_R(0.0);
    ff_int_mean_from_true(ecc, eta, theta_rad, &m_p, &k, sin_th, cos_th);
    ff_int_mean_from_true(ecc, eta, theta0_rad, &m0_p, &k0, &s0, &c0);
    /* principal parts and revolution counts subtracted separately (no large-number cancellation) */
    return ((m_p - m0_p) + ((k - k0) * FF_TWO_PI)) / (eta * eta * eta);
}

/**
 * Common start of the fundamental-family functions: out NULL (FF_ERR_NULL_POINTER), else out
 * (FF_MAT6_LEN reals) zeroed and (orbit, theta, theta0) checked.
 */
static FfStatus ff_th_start(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                            ff_real *out)
{
    FfStatus status = FF_OK;
    if (out == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero(out, FF_MAT6_LEN);
        status = ff_th_check_two_angles(orbit, theta_rad, theta0_rad);
    }
    return status;
}

void ff_th_phi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real phi[FF_MAT6_LEN])
{
    ff_real rho = FF_R(1.0) + (ecc * cos_th);
    ff_real s = rho * sin_th;
    ff_real c = rho * cos_th;
    ff_real inv_rho = FF_R(1.0) / rho;
    /* c' = -(sin th + e sin 2th), s' = cos th + e cos 2th */
    ff_real cp = -sin_th * (FF_R(1.0) + (FF_R(2.0) * ecc * cos_th));
    ff_real sp = cos_th + (ecc * ((cos_th * cos_th) - (sin_th * sin_th)));
    ff_real es_om = ecc * s * omega;

    /* row 1: x~ */
    phi[0] = FF_R(0.0);
    phi[1] = -c;
    phi[2] = FF_R(0.0);
    phi[3] = -s;
    phi[4] = (FF_R(3.0) * es_om) - FF_R(2.0);
    phi[5] = FF_R(0.0);
    /* row 2: y~ */
    phi[6] = FF_R(1.0);
    phi[7] = s * (FF_R(1.0) + inv_rho);
    phi[8] = FF_R(0.0);
    phi[9] = -c * (FF_R(1.0) + inv_rho);
    phi[10] = FF_R(3.0) * rho * rho * omega;
    phi[11] = FF_R(0.0);
    /* row 3: z~ (c/rho = cos th, s/rho = sin th) */
    phi[12] = FF_R(0.0);
    phi[13] = FF_R(0.0);
    phi[14] = cos_th;
    phi[15] = FF_R(0.0);
    phi[16] = FF_R(0.0);
    phi[17] = sin_th;
    /* row 4: x~' */
    phi[18] = FF_R(0.0);
    phi[19] = -cp;
    phi[20] = FF_R(0.0);
    phi[21] = -sp;
    phi[22] = FF_R(3.0) * ecc * ((sp * omega) + (s * inv_rho * inv_rho));
    phi[23] = FF_R(0.0);
    /* row 5: y~' */
    phi[24] = FF_R(0.0);
    phi[25] = (FF_R(2.0) * c) - ecc;
    phi[26] = FF_R(0.0);
    phi[27] = FF_R(2.0) * s;
    phi[28] = FF_R(3.0) * (FF_R(1.0) - (FF_R(2.0) * es_om));
    phi[29] = FF_R(0.0);
    /* row 6: z~' */
    phi[30] = FF_R(0.0);
    phi[31] = FF_R(0.0);
    phi[32] = -sin_th;
    phi[33] = FF_R(0.0);
    phi[34] = FF_R(0.0);
    phi[35] = cos_th;
}

void ff_th_psi_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                      ff_real psi[FF_MAT6_LEN])
{
    ff_real rho = FF_R(1.0) + (ecc * cos_th);
    ff_real phi[FF_MAT6_LEN];
    int i;

    /* rows 4-6 are Phi~_A, rows 1-3 of Phi~ */
    ff_th_phi_kernel(ecc, sin_th, cos_th, omega, phi);
    for (i = 0; i < 18; ++i) {
        psi[18 + i] = phi[i];
    }
    /* row 1 (numeric matrix of eq. 22): 3s/rho = 3 sin th, 3c/rho = 3 cos th, 3es/rho^2 = 3e sin th/rho */
    psi[0] = FF_R(2.0);
    psi[1] = FF_R(3.0) * sin_th;
    psi[2] = FF_R(0.0);
    psi[3] = -ecc - (FF_R(3.0) * cos_th);
    psi[4] = (FF_R(3.0) * omega * ((FF_R(3.0) * rho) + (ecc * ecc) - FF_R(1.0))) -
             ((FF_R(3.0) * ecc * sin_th) / rho);
    psi[5] = FF_R(0.0);
    /* row 2 */
    psi[6] = FF_R(0.0);
    psi[7] = ecc;
    psi[8] = FF_R(0.0);
    psi[9] = FF_R(0.0);
    psi[10] = FF_R(1.0);
    psi[11] = FF_R(0.0);
    /* row 3 */
    psi[12] = FF_R(0.0);
    psi[13] = FF_R(0.0);
    psi[14] = sin_th;
    psi[15] = FF_R(0.0);
    psi[16] = FF_R(0.0);
    psi[17] = -cos_th;
}

void ff_th_c_inv_kernel(ff_real ecc, ff_real c_inv[FF_MAT6_LEN])
{
    ff_real d = FF_R(1.0) / ((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc));
    int i;
    for (i = 0; i < FF_MAT6_LEN; ++i) {
        c_inv[i] = FF_R(0.0);
    }
    /* (1 - e^2) C~^-1, eq. (23) with the errata's rows 3 and 6 */
    c_inv[1] = -ecc * d;
    c_inv[4] = d;
    c_inv[6] = ecc * d;
    c_inv[9] = -d;
    c_inv[17] = FF_R(-1.0);
    c_inv[19] = d;
    c_inv[22] = -ecc * d;
    c_inv[24] = -d;
    c_inv[27] = ecc * d;
    c_inv[32] = FF_R(1.0);
}

/**
 * S~ (eq. 29) by the rule of ff_quad.h from e0_rad to e1_rad (unwrapped eccentric anomalies;
 * Omega measured from e0_rad), nodes a checked count; the 13 distinct entries of eq. (33)
 * are integrated and the result filled symmetrically. e1_rad == e0_rad gives the zero matrix.
 */
static void ff_th_s_kernel(ff_real ecc, ff_real eta, ff_real e0_rad, ff_real e1_rad, int nodes,
                           ff_real s[FF_MAT6_LEN])
{
    FfQuad qd;
    FfQuadNode nd;
    FfQuadSum sum;
    FfThPhiA a;
    ff_real acc[FF_QUAD_SUM_LEN(FF_QUAD_MAX_VALUES)];
    ff_real w;
    ff_real sth;
    ff_real cth;
    int p;
    int i;

    ff_quad_begin(&qd, ecc, eta, e0_rad, e1_rad, e0_rad, nodes);
    ff_quad_sum_init(&sum, FF_QUAD_MAX_VALUES, acc);
    for (p = 0; (p < FF_MAX_QUAD_PANELS) && (p < qd.panels); ++p) {
        for (i = 0; i < FF_GL_ORDER; ++i) {
            ff_quad_node(&qd, p, i, &nd);
            ff_th_phi_a_rows(ecc, &nd, &a);
            w = nd.w_rho6;
            sth = nd.sin_th;
            cth = nd.cos_th;
            ff_quad_add(&sum, 0, w);                                        /* S11 (integrand 1) */
            ff_quad_add(&sum, 1, w * a.a22);                                /* S12 */
            ff_quad_add(&sum, 2, w * a.a24);                                /* S14 */
            ff_quad_add(&sum, 3, w * a.a25);                                /* S15 */
            ff_quad_add(&sum, 4, w * ((a.a12 * a.a12) + (a.a22 * a.a22)));  /* S22 */
            ff_quad_add(&sum, 5, w * ((a.a12 * a.a14) + (a.a22 * a.a24)));  /* S24 */
            ff_quad_add(&sum, 6, w * ((a.a12 * a.a15) + (a.a22 * a.a25)));  /* S25 */
            ff_quad_add(&sum, 7, w * (cth * cth));                          /* S33 */
            ff_quad_add(&sum, 8, w * (cth * sth));                          /* S36 */
            ff_quad_add(&sum, 9, w * ((a.a14 * a.a14) + (a.a24 * a.a24)));  /* S44 */
            ff_quad_add(&sum, 10, w * ((a.a14 * a.a15) + (a.a24 * a.a25))); /* S45 */
            ff_quad_add(&sum, 11, w * ((a.a15 * a.a15) + (a.a25 * a.a25))); /* S55 */
            ff_quad_add(&sum, 12, w * (sth * sth));                         /* S66 */
        }
        ff_quad_fold(&sum);
    }
    ff_quad_end_gramian(&qd, &sum, s);
}

FfStatus ff_th_phi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real phi[FF_MAT6_LEN])
{
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real om;
    FfStatus status = ff_th_start(orbit, theta_rad, theta0_rad, phi);

    if (status == FF_OK) {
        om = ff_th_omega_kernel(orbit->ecc, orbit->eta, theta_rad, theta0_rad, &sth, &cth);
        ff_th_phi_kernel(orbit->ecc, sth, cth, om, phi);
    } else {
        /* phi zeroed (when not NULL) */
    }
    return status;
}

FfStatus ff_th_psi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real psi[FF_MAT6_LEN])
{
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real om;
    FfStatus status = ff_th_start(orbit, theta_rad, theta0_rad, psi);

    if (status == FF_OK) {
        om = ff_th_omega_kernel(orbit->ecc, orbit->eta, theta_rad, theta0_rad, &sth, &cth);
        ff_th_psi_kernel(orbit->ecc, sth, cth, om, psi);
    } else {
        /* psi zeroed (when not NULL) */
    }
    return status;
}

FfStatus ff_th_c(ff_real ecc, ff_real c[FF_MAT6_LEN])
{
    FfStatus status = FF_OK;
    if (c == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero(c, FF_MAT6_LEN);
        status = ff_int_check_ecc(ecc);
    }
    if (status == FF_OK) {
        /* eq. (23) */
        c[1] = -ecc;
        c[4] = FF_R(-1.0);
        c[6] = ecc;
        c[9] = FF_R(1.0);
        c[17] = FF_R(1.0);
        c[19] = FF_R(-1.0);
        c[22] = -ecc;
        c[24] = FF_R(1.0);
        c[27] = ecc;
        c[32] = FF_R(-1.0);
    } else {
        /* c zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_th_c_inv(ff_real ecc, ff_real c_inv[FF_MAT6_LEN])
{
    FfStatus status = FF_OK;
    if (c_inv == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero(c_inv, FF_MAT6_LEN);
        status = ff_int_check_ecc(ecc);
    }
    if (status == FF_OK) {
        ff_th_c_inv_kernel(ecc, c_inv);
    } else {
        /* c_inv zeroed above (when not NULL) */
    }
    return status;
}

void ff_th_phi_inv_kernel(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                          ff_real phi_inv[FF_MAT6_LEN])
{
    ff_real psi[FF_MAT6_LEN];
    ff_real c_inv[FF_MAT6_LEN];
    ff_th_psi_kernel(ecc, sin_th, cos_th, omega, psi);
    ff_th_c_inv_kernel(ecc, c_inv);
    /* (Psi~^T)_{kj} = Psi~_{jk} */
    ff_int_mat6_mul_bt(c_inv, psi, phi_inv);
}

FfStatus ff_th_phi_inv(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                       ff_real phi_inv[FF_MAT6_LEN])
{
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real om;
    FfStatus status = ff_th_start(orbit, theta_rad, theta0_rad, phi_inv);

    if (status == FF_OK) {
        om = ff_th_omega_kernel(orbit->ecc, orbit->eta, theta_rad, theta0_rad, &sth, &cth);
        ff_th_phi_inv_kernel(orbit->ecc, sth, cth, om, phi_inv);
    } else {
        /* phi_inv zeroed (when not NULL) */
    }
    return status;
}

FfStatus ff_th_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real stm[FF_MAT6_LEN])
{
    ff_real phi[FF_MAT6_LEN];
    ff_real phi0_inv[FF_MAT6_LEN];
    ff_real sth = FF_R(0.0);
    ff_real cth = FF_R(0.0);
    ff_real om;
    FfStatus status = ff_th_start(orbit, theta_rad, theta0_rad, stm);

    if (status == FF_OK) {
        om = ff_th_omega_kernel(orbit->ecc, orbit->eta, theta_rad, theta0_rad, &sth, &cth);
        /* Phi~(theta; theta0) Phi~^-1(theta0; theta0), Omega(theta0) = 0 */
        ff_th_phi_kernel(orbit->ecc, sth, cth, om, phi);
        ff_th_phi_inv_kernel(orbit->ecc, FF_SIN(theta0_rad), FF_COS(theta0_rad), FF_R(0.0),
                             phi0_inv);
        ff_int_mat6_mul(phi, phi0_inv, stm);
    } else {
        /* stm zeroed (when not NULL) */
    }
    return status;
}

FfStatus ff_th_physical_to_pseudo(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real state_rsw[FF_STATE_DIM],
                                  ff_real pseudo[FF_STATE_DIM])
{
    FfStatus status = ff_int_check_state_args(orbit, theta_rad, state_rsw, pseudo);
    ff_real rho;
    ff_real gam;
    ff_real esin;
    int i;

    if (status == FF_OK) {
        rho = FF_R(1.0) + (orbit->ecc * FF_COS(theta_rad));
        gam = orbit->gamma_s05;
        esin = orbit->ecc * FF_SIN(theta_rad);
        /* r~ = (rho/Gamma) r ; r~' = (Gamma/rho) v - (e sin th / Gamma) r (eq. 6 inverted) */
        for (i = 0; i < 3; ++i) {
            ff_real r = state_rsw[i];
            ff_real v = state_rsw[i + 3];
            pseudo[i] = (rho / gam) * r;
            pseudo[i + 3] = ((gam / rho) * v) - ((esin / gam) * r);
        }
        /* finite input; the scaling may overflow (extreme state or orbit) */
        status = ff_int_check_result(pseudo, FF_STATE_DIM);
    } else {
        ff_int_zero(pseudo, FF_STATE_DIM);
    }
    return status;
}

FfStatus ff_th_pseudo_to_physical(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real pseudo[FF_STATE_DIM],
                                  ff_real state_rsw[FF_STATE_DIM])
{
    FfStatus status = ff_int_check_state_args(orbit, theta_rad, pseudo, state_rsw);
    ff_real rho;
    ff_real gam;
    ff_real esin;
    int i;

    if (status == FF_OK) {
        rho = FF_R(1.0) + (orbit->ecc * FF_COS(theta_rad));
        gam = orbit->gamma_s05;
        esin = orbit->ecc * FF_SIN(theta_rad);
        /* r = (Gamma/rho) r~ ; v = (e sin th / Gamma) r~ + (rho/Gamma) r~' (eq. 6) */
        for (i = 0; i < 3; ++i) {
            ff_real rt = pseudo[i];
            ff_real vt = pseudo[i + 3];
            state_rsw[i] = (gam / rho) * rt;
            state_rsw[i + 3] = ((esin / gam) * rt) + ((rho / gam) * vt);
        }
        /* finite input; the scaling may overflow (extreme state or orbit) */
        status = ff_int_check_result(state_rsw, FF_STATE_DIM);
    } else {
        ff_int_zero(state_rsw, FF_STATE_DIM);
    }
    return status;
}

FfStatus ff_th_s_matrix(const FfOrbit *orbit, ff_real theta0_rad, ff_real theta_rad,
                        int nodes, ff_real s[FF_MAT6_LEN])
{
    FfStatus status = FF_OK;
    ff_real e0 = FF_R(0.0);
    ff_real e1 = FF_R(0.0);

    if (s == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero(s, FF_MAT6_LEN);
        status = ff_th_check_two_angles(orbit, theta_rad, theta0_rad);
    }
    if (status == FF_OK) {
        if (theta_rad <= theta0_rad) {
            status = FF_ERR_ANGLE_ORDER;
        } else if ((theta_rad - theta0_rad) > (FF_TWO_PI * (ff_real)FF_MAX_SPAN_REV)) {
            status = FF_ERR_SPAN_RANGE;
        } else {
            status = ff_int_check_nodes(nodes);
        }
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        status = ff_true_to_eccentric(orbit->ecc, theta0_rad, &e0);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        status = ff_true_to_eccentric(orbit->ecc, theta_rad, &e1);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        ff_th_s_kernel(orbit->ecc, orbit->eta, e0, e1, nodes, s);
    } else {
        ff_int_zero(s, FF_MAT6_LEN);
    }
    return status;
}
