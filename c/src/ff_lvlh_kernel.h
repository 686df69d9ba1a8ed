/**
 * @file ff_lvlh_kernel.h
 * @brief Private: unchecked kernels of the LVLH_D theta-domain model shared by
 *        ff_lvlh.c and the planner (ff_pmp_steps.c; arguments checked by the public callers).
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
#include "ff_math.h"

/** Sine, cosine and the mean anomaly split M = mean_p + 2 pi rev (mean_p in [-pi, pi]). */
typedef struct {
    ff_real sin_th;  /**< sin(theta) */
    ff_real cos_th;  /**< cos(theta) */
    ff_real mean_p;  /**< principal mean anomaly [rad] */
    ff_real rev;     /**< revolution index (integer-valued) */
} FfLvlhAnomaly;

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

/** Anomalies of an unwrapped true anomaly (|theta| checked by the caller) from its sine and cosine. */
static inline void ff_lvlh_kern_anomaly_sc(ff_real ecc, ff_real eta, ff_real theta_rad, ff_real sin_th,
                             ff_real cos_th, FfLvlhAnomaly *an)
{
    ff_real k = FF_FLOOR((theta_rad + FF_PI) / FF_TWO_PI);
    ff_real th_p = theta_rad - (k * FF_TWO_PI);
    ff_real rho = FF_R(1.0) + (ecc * cos_th);
    ff_real e_p;

    if (th_p >= FF_PI) {
        th_p -= FF_TWO_PI;
        k += FF_R(1.0);
    } else if (th_p < -FF_PI) {
        th_p += FF_TWO_PI;
        k -= FF_R(1.0);
    } else {
        /* already principal */
    }
    /* E has the half-plane of theta: sin E = eta sin th / rho, cos E = (e + cos th) / rho */
    e_p = FF_ATAN2(eta * sin_th, ecc + cos_th);
    /* at th_p = -pi the rounded sine may put E on the other side of the cut */
    if ((th_p < FF_R(0.0)) && (e_p > FF_R(0.5) * FF_PI)) {
        e_p -= FF_TWO_PI;
    } else if ((th_p > FF_R(0.0)) && (e_p < -FF_R(0.5) * FF_PI)) {
        e_p += FF_TWO_PI;
    } else {
        /* consistent */
    }
    an->sin_th = sin_th;
    an->cos_th = cos_th;
    an->mean_p = e_p - (ecc * ((eta * sin_th) / rho));
    an->rev = k;
}

/** Anomalies of an unwrapped true anomaly (|theta| checked by the caller). */
static inline void ff_lvlh_kern_anomaly(ff_real ecc, ff_real eta, ff_real theta_rad, FfLvlhAnomaly *an)
{
    ff_lvlh_kern_anomaly_sc(ecc, eta, theta_rad, FF_SIN(theta_rad), FF_COS(theta_rad), an);
}

/** Omega(theta; theta_ref) = (M(theta) - M(theta_ref)) / eta^3 (Cho et al. eq. 17); inv_eta3 = 1/eta^3. */
static inline ff_real ff_lvlh_kern_omega(ff_real inv_eta3, const FfLvlhAnomaly *an, const FfLvlhAnomaly *ref)
{
    /* principal parts and revolutions subtracted separately (no large-number cancellation) */
    return ((an->mean_p - ref->mean_p) + ((an->rev - ref->rev) * FF_TWO_PI)) * inv_eta3;
}

/** A_xz (eq. 4) and A_y (eq. 5, errata) from sin and cos of theta. */
static inline void ff_lvlh_kern_a(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real a_xz[FF_MAT4_LEN],
                    ff_real a_y[FF_MAT2_LEN])
{
    ff_real r = FF_R(1.0) / (FF_R(1.0) + (ecc * cos_th));
    ff_real es2 = FF_R(2.0) * ecc * sin_th * r;
    int i;

    for (i = 0; i < FF_MAT4_LEN; ++i) {
        a_xz[i] = FF_R(0.0);
    }
    /* eq. (4) */
    a_xz[1] = FF_R(1.0);
    a_xz[4] = ecc * cos_th * r;
    a_xz[5] = es2;
    a_xz[6] = -es2;
    a_xz[7] = FF_R(2.0);
    a_xz[11] = FF_R(1.0);
    a_xz[12] = es2;
    a_xz[13] = FF_R(-2.0);
    a_xz[14] = (FF_R(3.0) + (ecc * cos_th)) * r;
    a_xz[15] = es2;
    /* eq. (5) as corrected in the errata */
    a_y[0] = FF_R(0.0);
    a_y[1] = FF_R(1.0);
    a_y[2] = -r;
    a_y[3] = es2;
}

/**
 * The four in-plane rows of Phi~ (eq. 16) over constants (1, 2, 4, 5): x~, y~, x~', y~',
 * with r = 1 / (1 + e cos theta) given by the caller.
 */
static inline void ff_lvlh_pseudo_rows_r(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                                         ff_real r, ff_real px[4], ff_real py[4], ff_real pxp[4],
                                         ff_real pyp[4])
{
    ff_real rho = FF_R(1.0) + (ecc * cos_th);
    ff_real s = rho * sin_th;
    ff_real c = rho * cos_th;
    ff_real cp = -sin_th * (FF_R(1.0) + (FF_R(2.0) * ecc * cos_th));
    ff_real sp = cos_th + (ecc * ((cos_th * cos_th) - (sin_th * sin_th)));
    ff_real es_om = ecc * s * omega;

    px[0] = FF_R(0.0);
    px[1] = -c;
    px[2] = -s;
    px[3] = (FF_R(3.0) * es_om) - FF_R(2.0);
    py[0] = FF_R(1.0);
    py[1] = s * (FF_R(1.0) + r);
    py[2] = -c * (FF_R(1.0) + r);
    py[3] = FF_R(3.0) * rho * rho * omega;
    pxp[0] = FF_R(0.0);
    pxp[1] = -cp;
    pxp[2] = -sp;
    pxp[3] = FF_R(3.0) * ecc * ((sp * omega) + (s * r * r));
    pyp[0] = FF_R(0.0);
    pyp[1] = (FF_R(2.0) * c) - ecc;
    pyp[2] = FF_R(2.0) * s;
    pyp[3] = FF_R(3.0) * (FF_R(1.0) - (FF_R(2.0) * es_om));
}

/** The same rows, r computed here. */
static inline void ff_lvlh_pseudo_rows(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                                ff_real px[4], ff_real py[4], ff_real pxp[4], ff_real pyp[4])
{
    ff_lvlh_pseudo_rows_r(ecc, sin_th, cos_th, omega, FF_R(1.0) / (FF_R(1.0) + (ecc * cos_th)), px,
                          py, pxp, pyp);
}

/** Gamma-free fundamental matrix F(theta): 4x4 in-plane and 2x2 out-of-plane blocks. */
static inline void ff_lvlh_kern_fund(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                       ff_real f_xz[FF_MAT4_LEN], ff_real f_y[FF_MAT2_LEN])
{
    ff_real px[4];
    ff_real py[4];
    ff_real pxp[4];
    ff_real pyp[4];
    ff_real r = FF_R(1.0) / (FF_R(1.0) + (ecc * cos_th));
    ff_real es_r = ecc * sin_th * r;
    int j;

    ff_lvlh_pseudo_rows(ecc, sin_th, cos_th, omega, px, py, pxp, pyp);
    for (j = 0; j < 4; ++j) {
        /* physical theta-domain RSW: r = r~/rho, r' = (r~' + e sin th r~ / rho) / rho (eq. 6) */
        ff_real x_r = px[j] * r;
        ff_real xp_r = (pxp[j] + (es_r * px[j])) * r;
        ff_real y_r = py[j] * r;
        ff_real yp_r = (pyp[j] + (es_r * py[j])) * r;
        /* LVLH_D rows [x_D, x_D', z_D, z_D'] = [y_R, y_R', -x_R, -x_R'] */
        f_xz[j] = y_r;
        f_xz[4 + j] = yp_r;
        f_xz[8 + j] = -x_r;
        f_xz[12 + j] = -xp_r;
    }
    /* out of plane: z~ = [cos, sin], z~' = [-sin, cos]; y_D = -z_R */
    f_y[0] = -cos_th * r;
    f_y[1] = -sin_th * r;
    f_y[2] = -((-sin_th) + (es_r * cos_th)) * r;
    f_y[3] = -(cos_th + (es_r * sin_th)) * r;
}

/**
 * Row-combination of C~^-1 (eq. 23, errata) applied to one row psi_b of Psi~
 * over constants (1, 2, 4, 5): out = column b of Phi~^-1 = C~^-1 Psi~^T, in-plane.
 */
static inline void ff_lvlh_cinv_col(ff_real ecc, ff_real d, const ff_real psi_b[4], ff_real out[4])
{
    out[0] = d * (psi_b[3] - (ecc * psi_b[1]));
    out[1] = d * ((ecc * psi_b[0]) - psi_b[2]);
    out[2] = d * (psi_b[1] - (ecc * psi_b[3]));
    out[3] = d * ((ecc * psi_b[2]) - psi_b[0]);
}

/** Its closed-form inverse F(theta)^-1 = C~^-1 Psi~^T T M^T (same blocks). */
static inline void ff_lvlh_kern_fund_inv(ff_real ecc, ff_real sin_th, ff_real cos_th, ff_real omega,
                           ff_real fi_xz[FF_MAT4_LEN], ff_real fi_y[FF_MAT2_LEN])
{
    ff_real px[4];
    ff_real py[4];
    ff_real pxp[4];
    ff_real pyp[4];
    ff_real psx[4];
    ff_real psy[4];
    ff_real cx[4];
    ff_real cy[4];
    ff_real cxp[4];
    ff_real cyp[4];
    ff_real rho = FF_R(1.0) + (ecc * cos_th);
    ff_real es = ecc * sin_th;
    ff_real d = FF_R(1.0) / ((FF_R(1.0) - ecc) * (FF_R(1.0) + ecc));
    int i;

    ff_lvlh_pseudo_rows(ecc, sin_th, cos_th, omega, px, py, pxp, pyp);
    /* rows x~, y~ of Psi~ (eq. 22 numeric matrix); rows x~', y~' are Phi~ rows x~, y~ */
    psx[0] = FF_R(2.0);
    psx[1] = FF_R(3.0) * sin_th;
    psx[2] = -ecc - (FF_R(3.0) * cos_th);
    psx[3] = (FF_R(3.0) * omega * ((FF_R(3.0) * rho) + (ecc * ecc) - FF_R(1.0))) -
             ((FF_R(3.0) * es) / rho);
    psy[0] = FF_R(0.0);
    psy[1] = ecc;
    psy[2] = FF_R(0.0);
    psy[3] = FF_R(1.0);
    ff_lvlh_cinv_col(ecc, d, psx, cx);
    ff_lvlh_cinv_col(ecc, d, psy, cy);
    ff_lvlh_cinv_col(ecc, d, px, cxp);
    ff_lvlh_cinv_col(ecc, d, py, cyp);
    /* right factor T M^T: LVLH_D column -> pseudo state
     * x_D  -> y~ = rho, y~' = -e sin th ;  x_D' -> y~' = rho
     * z_D  -> x~ = -rho, x~' = e sin th ;  z_D' -> x~' = -rho */
    for (i = 0; i < 4; ++i) {
        fi_xz[(i * 4) + 0] = (rho * cy[i]) - (es * cyp[i]);
        fi_xz[(i * 4) + 1] = rho * cyp[i];
        fi_xz[(i * 4) + 2] = (es * cxp[i]) - (rho * cx[i]);
        fi_xz[(i * 4) + 3] = -rho * cxp[i];
    }
    /* out of plane: Phi~^-1 = [[cos, -sin], [sin, cos]] over (z~, z~');
     * y_D -> z~ = -rho, z~' = e sin th ; y_D' -> z~' = -rho */
    fi_y[0] = (-rho * cos_th) - (es * sin_th);
    fi_y[1] = rho * sin_th;
    fi_y[2] = (-rho * sin_th) + (es * cos_th);
    fi_y[3] = -rho * cos_th;
}

/**
 * Velocity columns of F(theta)^-1 scaled by rho^-4: F^-1 E / rho^4, where E puts
 * (u_x, u_z) on (x', z') in-plane (g_xz 4x2) and u_y on y' (g_y 2x1). The caller gives
 * d = 1 / ((1 - e)(1 + e)) and r = 1 / (1 + e cos theta) (one division per node in a loop).
 */
static inline void ff_lvlh_kern_fund_inv_vel(ff_real ecc, ff_real d, ff_real sin_th, ff_real cos_th,
                               ff_real omega, ff_real r, ff_real g_xz[8], ff_real g_y[2])
{
    ff_real px[4];
    ff_real py[4];
    ff_real pxp[4];
    ff_real pyp[4];
    ff_real cxp[4];
    ff_real cyp[4];
    ff_real r3 = r * r * r;
    int i;

    ff_lvlh_pseudo_rows_r(ecc, sin_th, cos_th, omega, r, px, py, pxp, pyp);
    ff_lvlh_cinv_col(ecc, d, px, cxp);
    ff_lvlh_cinv_col(ecc, d, py, cyp);
    /* columns x_D' and z_D' of F^-1 (rho cyp, -rho cxp) times rho^-4 */
    for (i = 0; i < 4; ++i) {
        g_xz[(i * 2) + 0] = r3 * cyp[i];
        g_xz[(i * 2) + 1] = -r3 * cxp[i];
    }
    g_y[0] = r3 * sin_th;
    g_y[1] = -r3 * cos_th;
}

#endif /* FFCORE_FF_LVLH_KERNEL_H */
