/**
 * @file ff_lvlh.c
 * @brief LVLH_D theta-domain model of Dumitriu, Lima & Udrea (2005), eqs. (2)-(5)
 *        (ff_lvlh.h), its closed-form fundamental matrix and the RSW / LVLH_D,
 *        d/dt / d/dtheta conversions.
 *
 * Notation: rho = 1 + e cos(theta), s = rho sin(theta), c = rho cos(theta),
 * c' = -(sin th + e sin 2th), s' = cos th + e cos 2th, d = 1/(1 - e^2).
 */
#include <stddef.h>

#include "ffcore/ff_lvlh.h"
#include "ff_check.h"
#include "ff_lvlh_kernel.h"
#include "ff_math.h"

/* ------------------------------------------------------------------------ */
/* public functions                                                          */
/* ------------------------------------------------------------------------ */

FfStatus ff_lvlh_input_scale(const FfOrbit *orbit, ff_real theta_rad, ff_real *scale_s2)
{
    FfStatus status = FF_OK;
    ff_real rho;
    ff_real eta3;

    status = ff_int_check_orbit_angle(orbit, theta_rad, scale_s2);
    if (status == FF_OK) {
        rho = FF_R(1.0) + (orbit->ecc * FF_COS(theta_rad));
        eta3 = orbit->eta * orbit->eta * orbit->eta;
        /* (1-e^2)^3 / (rho^4 n^2) = (eta^3 / (rho^2 n))^2 */
        *scale_s2 = (eta3 / ((rho * rho) * orbit->n_rad_s)) * (eta3 / ((rho * rho) * orbit->n_rad_s));
        if (ff_is_finite(*scale_s2) == 0) {
            /* 1/n^2 overflows (very slow orbit) */
            *scale_s2 = FF_R(0.0);
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite scale */
        }
    } else {
        /* scale stays 0 */
    }
    return status;
}

/** Checks of (ecc, theta) for the A matrices. */
static FfStatus ff_lvlh_check_ecc_angle(ff_real ecc, ff_real theta_rad)
{
    FfStatus status = ff_int_check_ecc(ecc);
    if (status == FF_OK) {
        status = ff_int_check_angle(theta_rad);
    } else {
        /* eccentricity error reported */
    }
    return status;
}

FfStatus ff_lvlh_a_blocks(ff_real ecc, ff_real theta_rad, ff_real a_xz[FF_MAT4_LEN],
                          ff_real a_y[FF_MAT2_LEN])
{
    FfStatus status = FF_OK;

    if ((a_xz == NULL) || (a_y == NULL)) {
        ff_int_zero(a_xz, FF_MAT4_LEN);
        ff_int_zero(a_y, FF_MAT2_LEN);
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_lvlh_check_ecc_angle(ecc, theta_rad);
        if (status == FF_OK) {
            ff_lvlh_kern_a(ecc, FF_SIN(theta_rad), FF_COS(theta_rad), a_xz, a_y);
        } else {
            ff_int_zero(a_xz, FF_MAT4_LEN);
            ff_int_zero(a_y, FF_MAT2_LEN);
        }
    }
    return status;
}

/** Place 4x4 and 2x2 blocks into a 6x6 block-diagonal matrix in state order. */
static void ff_lvlh_blocks_to_6(const ff_real m_xz[FF_MAT4_LEN], const ff_real m_y[FF_MAT2_LEN],
                                ff_real m[FF_MAT6_LEN])
{
    int i;
    int j;
    for (i = 0; i < FF_MAT6_LEN; ++i) {
        m[i] = FF_R(0.0);
    }
    for (i = 0; i < 4; ++i) {
        for (j = 0; j < 4; ++j) {
            m[(i * FF_STATE_DIM) + j] = m_xz[(i * 4) + j];
        }
    }
    m[(4 * FF_STATE_DIM) + 4] = m_y[0];
    m[(4 * FF_STATE_DIM) + 5] = m_y[1];
    m[(5 * FF_STATE_DIM) + 4] = m_y[2];
    m[(5 * FF_STATE_DIM) + 5] = m_y[3];
}

FfStatus ff_lvlh_a_matrix(ff_real ecc, ff_real theta_rad, ff_real a[FF_MAT6_LEN])
{
    FfStatus status = FF_OK;
    ff_real a_xz[FF_MAT4_LEN];
    ff_real a_y[FF_MAT2_LEN];

    if (a == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_lvlh_a_blocks(ecc, theta_rad, a_xz, a_y);
        if (status == FF_OK) {
            ff_lvlh_blocks_to_6(a_xz, a_y, a);
        } else {
            ff_int_zero(a, FF_MAT6_LEN);
        }
    }
    return status;
}

FfStatus ff_lvlh_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                     ff_real stm[FF_MAT6_LEN])
{
    FfStatus status = FF_OK;
    FfLvlhAnomaly an;
    FfLvlhAnomaly an0;
    ff_real f_xz[FF_MAT4_LEN];
    ff_real f_y[FF_MAT2_LEN];
    ff_real fi_xz[FF_MAT4_LEN];
    ff_real fi_y[FF_MAT2_LEN];
    ff_real s_xz[FF_MAT4_LEN];
    ff_real s_y[FF_MAT2_LEN];
    ff_real om;

    if (stm == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        ff_int_zero(stm, FF_MAT6_LEN);
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_int_check_angle(theta_rad);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        status = ff_int_check_angle(theta0_rad);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        ff_lvlh_kern_anomaly(orbit->ecc, orbit->eta, theta_rad, &an);
        ff_lvlh_kern_anomaly(orbit->ecc, orbit->eta, theta0_rad, &an0);
        om = ff_lvlh_kern_omega(FF_R(1.0) / (orbit->eta * orbit->eta * orbit->eta), &an, &an0);
        ff_lvlh_kern_fund(orbit->ecc, an.sin_th, an.cos_th, om, f_xz, f_y);
        ff_lvlh_kern_fund_inv(orbit->ecc, an0.sin_th, an0.cos_th, FF_R(0.0), fi_xz, fi_y);
        ff_lvlh_mul4(f_xz, fi_xz, s_xz);
        ff_lvlh_mul2(f_y, fi_y, s_y);
        ff_lvlh_blocks_to_6(s_xz, s_y, stm);
    } else {
        /* stm zeroed above (when not NULL) */
    }
    return status;
}

FfStatus ff_lvlh_vec_from_rsw(const ff_real v_rsw[3], ff_real v_lvlhd_xyz[3])
{
    FfStatus status = FF_OK;

    if ((v_rsw == NULL) || (v_lvlhd_xyz == NULL)) {
        ff_int_zero(v_lvlhd_xyz, 3);
        status = FF_ERR_NULL_POINTER;
    } else if ((ff_is_finite(v_rsw[0]) == 0) || (ff_is_finite(v_rsw[1]) == 0) ||
               (ff_is_finite(v_rsw[2]) == 0)) {
        ff_int_zero(v_lvlhd_xyz, 3);
        status = FF_ERR_NOT_FINITE;
    } else {
        v_lvlhd_xyz[0] = v_rsw[1];
        v_lvlhd_xyz[1] = -v_rsw[2];
        v_lvlhd_xyz[2] = -v_rsw[0];
    }
    return status;
}

FfStatus ff_lvlh_vec_to_rsw(const ff_real v_lvlhd_xyz[3], ff_real v_rsw[3])
{
    FfStatus status = FF_OK;

    if ((v_rsw == NULL) || (v_lvlhd_xyz == NULL)) {
        ff_int_zero(v_rsw, 3);
        status = FF_ERR_NULL_POINTER;
    } else if ((ff_is_finite(v_lvlhd_xyz[0]) == 0) || (ff_is_finite(v_lvlhd_xyz[1]) == 0) ||
               (ff_is_finite(v_lvlhd_xyz[2]) == 0)) {
        ff_int_zero(v_rsw, 3);
        status = FF_ERR_NOT_FINITE;
    } else {
        v_rsw[0] = -v_lvlhd_xyz[2];
        v_rsw[1] = v_lvlhd_xyz[0];
        v_rsw[2] = -v_lvlhd_xyz[1];
    }
    return status;
}

/**
 * Common checks of the state conversions; on success theta_dot [rad/s].
 * On error the output (when not NULL) is zeroed.
 */
static FfStatus ff_lvlh_check_state(const FfOrbit *orbit, ff_real theta_rad, const ff_real *in,
                                    ff_real *out, ff_real *theta_dot)
{
    FfStatus status = ff_int_check_state_args(orbit, theta_rad, in, out);
    ff_real rho;

    *theta_dot = FF_R(0.0);
    if (status == FF_OK) {
        rho = FF_R(1.0) + (orbit->ecc * FF_COS(theta_rad));
        /* theta_dot = h rho^2 / p^2 (ordered so that p^2 cannot overflow) */
        *theta_dot = ((orbit->h_m2_s / orbit->p_m) * (rho / orbit->p_m)) * rho;
        if ((ff_is_finite(*theta_dot) == 0) || (*theta_dot <= FF_R(0.0))) {
            /* the rate over- or underflows (extreme orbit) */
            *theta_dot = FF_R(0.0);
            ff_int_zero(out, FF_STATE_DIM);
            status = FF_ERR_NOT_FINITE;
        } else {
            /* usable rate */
        }
    } else {
        ff_int_zero(out, FF_STATE_DIM);
    }
    return status;
}

FfStatus ff_lvlh_state_from_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                   const ff_real state_rsw_dt[FF_STATE_DIM],
                                   ff_real state_lvlhd_dth[FF_STATE_DIM])
{
    ff_real td = FF_R(0.0);
    FfStatus status =
        ff_lvlh_check_state(orbit, theta_rad, state_rsw_dt, state_lvlhd_dth, &td);
    ff_real in[FF_STATE_DIM];
    int i;

    if (status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; ++i) {
            in[i] = state_rsw_dt[i]; /* copy: the output may alias the input */
        }
        state_lvlhd_dth[FF_LVLHD_X] = in[1];
        state_lvlhd_dth[FF_LVLHD_XP] = in[4] / td;
        state_lvlhd_dth[FF_LVLHD_Z] = -in[0];
        state_lvlhd_dth[FF_LVLHD_ZP] = -in[3] / td;
        state_lvlhd_dth[FF_LVLHD_Y] = -in[2];
        state_lvlhd_dth[FF_LVLHD_YP] = -in[5] / td;
        status = ff_int_check_result(state_lvlhd_dth, FF_STATE_DIM);
    } else {
        /* output zeroed by the check */
    }
    return status;
}

FfStatus ff_lvlh_state_to_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dth[FF_STATE_DIM],
                                 ff_real state_rsw_dt[FF_STATE_DIM])
{
    ff_real td = FF_R(0.0);
    FfStatus status =
        ff_lvlh_check_state(orbit, theta_rad, state_lvlhd_dth, state_rsw_dt, &td);
    ff_real in[FF_STATE_DIM];
    int i;

    if (status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; ++i) {
            in[i] = state_lvlhd_dth[i];
        }
        state_rsw_dt[0] = -in[FF_LVLHD_Z];
        state_rsw_dt[1] = in[FF_LVLHD_X];
        state_rsw_dt[2] = -in[FF_LVLHD_Y];
        state_rsw_dt[3] = -in[FF_LVLHD_ZP] * td;
        state_rsw_dt[4] = in[FF_LVLHD_XP] * td;
        state_rsw_dt[5] = -in[FF_LVLHD_YP] * td;
        status = ff_int_check_result(state_rsw_dt, FF_STATE_DIM);
    } else {
        /* output zeroed by the check */
    }
    return status;
}

FfStatus ff_lvlh_state_dt_to_dth(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dt[FF_STATE_DIM],
                                 ff_real state_lvlhd_dth[FF_STATE_DIM])
{
    ff_real td = FF_R(0.0);
    FfStatus status =
        ff_lvlh_check_state(orbit, theta_rad, state_lvlhd_dt, state_lvlhd_dth, &td);
    int i;

    if (status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; i += 2) {
            ff_real pos = state_lvlhd_dt[i];
            ff_real vel = state_lvlhd_dt[i + 1];
            state_lvlhd_dth[i] = pos;
            state_lvlhd_dth[i + 1] = vel / td;
        }
        status = ff_int_check_result(state_lvlhd_dth, FF_STATE_DIM);
    } else {
        /* output zeroed by the check */
    }
    return status;
}

FfStatus ff_lvlh_state_dth_to_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dth[FF_STATE_DIM],
                                 ff_real state_lvlhd_dt[FF_STATE_DIM])
{
    ff_real td = FF_R(0.0);
    FfStatus status =
        ff_lvlh_check_state(orbit, theta_rad, state_lvlhd_dth, state_lvlhd_dt, &td);
    int i;

    if (status == FF_OK) {
        for (i = 0; i < FF_STATE_DIM; i += 2) {
            ff_real pos = state_lvlhd_dth[i];
            ff_real vel = state_lvlhd_dth[i + 1];
            state_lvlhd_dt[i] = pos;
            state_lvlhd_dt[i + 1] = vel * td;
        }
        status = ff_int_check_result(state_lvlhd_dt, FF_STATE_DIM);
    } else {
        /* output zeroed by the check */
    }
    return status;
}
