/**
 * @file ff_lvlh.h
 * @brief Theta-domain linear relative dynamics in the LVLH frame of Dumitriu,
 *        Lima & Udrea (2005), eqs. (2)-(5), and conversions to and from RSW.
 *
 * Two frames are used in ffcore; every name here says which one it takes:
 *  - **RSW** (ff_th.h, Cho et al. 2008): x radial (outwards), y along-track,
 *    z along the orbital angular momentum.
 *  - **LVLH_D** (this header, "D" for Dumitriu): x completes the triad
 *    (along-track), y = -angular momentum, z = nadir. Components:
 *    x_D = y_RSW, y_D = -z_RSW, z_D = -x_RSW (a constant rotation, det +1).
 *
 * Two velocity kinds are used; names end in @c _dt (time derivative in the
 * rotating frame, m/s) or @c _dth (derivative with respect to the chief's
 * true anomaly theta, m/rad); d/dtheta = (d/dt) / theta_dot.
 *
 * The LVLH_D state of one spacecraft is ordered as in the paper (sec. 3.1):
 * [x, x', z, z', y, y'] (indices ::FF_LVLHD_X ... ::FF_LVLHD_YP), which splits
 * into the in-plane block [x, x', z, z'] (eq. 2, 4x4 matrix A_xz of eq. 4)
 * and the out-of-plane block [y, y'] (eq. 3, 2x2 matrix A_y of eq. 5 as
 * corrected in the errata: [[0, 1], [-1/rho, 2 e sin(theta)/rho]]).
 * With rho = 1 + e cos(theta) the model is
 *
 *     s' = A(theta) s + (1/theta_dot^2) E u,
 *     1/theta_dot^2 = (1 - e^2)^3 / (rho^4 n^2)  [s^2],
 *
 * u the physical acceleration [m/s^2] in LVLH_D and E the 6x3 matrix that
 * puts u_x, u_z, u_y on x', z', y'. 4x4 and 2x2 matrices are row-major.
 * These are the Tschauner-Hempel equations (ff_th.h) after the change of
 * frame and of independent variable (tests/c/test_lvlh.c checks both).
 */
#ifndef FFCORE_FF_LVLH_H
#define FFCORE_FF_LVLH_H

#include "ffcore/ff_th.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Index of x_D [m] in an LVLH_D state. */
#define FF_LVLHD_X (0)
/** Index of x_D' = dx_D/dtheta [m/rad] (or dx_D/dt [m/s] in a _dt state). */
#define FF_LVLHD_XP (1)
/** Index of z_D [m]. */
#define FF_LVLHD_Z (2)
/** Index of z_D' [m/rad] (or [m/s]). */
#define FF_LVLHD_ZP (3)
/** Index of y_D [m]. */
#define FF_LVLHD_Y (4)
/** Index of y_D' [m/rad] (or [m/s]). */
#define FF_LVLHD_YP (5)
/** Dimension of the in-plane block [x, x', z, z']. */
#define FF_LVLH_XZ_DIM (4)
/** Dimension of the out-of-plane block [y, y']. */
#define FF_LVLH_Y_DIM (2)
/** Reals in a 4x4 matrix. */
#define FF_MAT4_LEN (16)
/** Reals in a 2x2 matrix. */
#define FF_MAT2_LEN (4)

/**
 * @brief Input scale of eqs. (2)-(3): 1/theta_dot^2 = (1-e^2)^3 / ((1+e cos th)^4 n^2).
 * @param[in]  orbit     initialised orbit
 * @param[in]  theta_rad true anomaly of the chief [rad] (unwrapped)
 * @param[out] scale_s2  1/theta_dot^2 [s^2] (multiplies an acceleration in m/s^2
 *                       to give d^2/dtheta^2 in m/rad^2); 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE
 *         (also when 1/theta_dot^2 overflows);
 *         ::FF_ERR_OUT_OF_RANGE (|theta| > FF_MAX_ABS_ANGLE_RAD).
 */
FfStatus ff_lvlh_input_scale(const FfOrbit *orbit, ff_real theta_rad, ff_real *scale_s2);

/**
 * @brief Dynamics blocks A_xz(theta) (eq. 4) and A_y(theta) (eq. 5, errata) in
 *        LVLH_D with d/dtheta velocities.
 * @param[in]  ecc       eccentricity, 0 <= e < 1
 * @param[in]  theta_rad true anomaly [rad]
 * @param[out] a_xz      4x4 row-major, acts on [x, x', z, z']; zeroed on error
 * @param[out] a_y       2x2 row-major, acts on [y, y']; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE; ::FF_ERR_ECC_RANGE;
 *         ::FF_ERR_OUT_OF_RANGE.
 */
FfStatus ff_lvlh_a_blocks(ff_real ecc, ff_real theta_rad, ff_real a_xz[FF_MAT4_LEN],
                          ff_real a_y[FF_MAT2_LEN]);

/**
 * @brief The 6x6 A(theta) of one spacecraft (eqs. 2-5) in state order
 *        [x, x', z, z', y, y'] (block diagonal: A_xz, A_y).
 * @param[out] a 6x6 row-major; zeroed on error
 * @return as ff_lvlh_a_blocks().
 */
FfStatus ff_lvlh_a_matrix(ff_real ecc, ff_real theta_rad, ff_real a[FF_MAT6_LEN]);

/**
 * @brief Closed-form state transition matrix of the LVLH_D d/dtheta model,
 *        Phi_D(theta; theta0), mapping s(theta0) to s(theta) (either order).
 *
 * Built from the Yamanaka-Ankersen fundamental matrix (Cho et al. eq. 16, its
 * inverse-free inverse eq. 24) through the pseudo-to-physical map (eq. 6)
 * and the frame change; no numerical inversion.
 * @param[in]  orbit      initialised orbit
 * @param[in]  theta_rad  final true anomaly [rad]
 * @param[in]  theta0_rad initial true anomaly [rad]
 * @param[out] stm        6x6 row-major in state order [x, x', z, z', y, y'];
 *                        zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_OUT_OF_RANGE.
 */
FfStatus ff_lvlh_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                     ff_real stm[FF_MAT6_LEN]);

/**
 * @brief Rotate a 3-vector (position, velocity, acceleration or force; any
 *        unit) from RSW to LVLH_D: (x_D, y_D, z_D) = (y_R, -z_R, -x_R).
 * @param[in]  v_rsw       (x, y, z) in RSW
 * @param[out] v_lvlhd_xyz (x, y, z) in LVLH_D (may not alias v_rsw); zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE.
 */
FfStatus ff_lvlh_vec_from_rsw(const ff_real v_rsw[3], ff_real v_lvlhd_xyz[3]);

/**
 * @brief Rotate a 3-vector from LVLH_D to RSW: (x_R, y_R, z_R) = (-z_D, x_D, -y_D).
 * @param[in]  v_lvlhd_xyz (x, y, z) in LVLH_D
 * @param[out] v_rsw       (x, y, z) in RSW (may not alias the input); zeroed on error
 * @return as ff_lvlh_vec_from_rsw().
 */
FfStatus ff_lvlh_vec_to_rsw(const ff_real v_lvlhd_xyz[3], ff_real v_rsw[3]);

/**
 * @brief RSW state with d/dt velocities to LVLH_D state with d/dtheta velocities.
 * @param[in]  orbit        initialised orbit
 * @param[in]  theta_rad    true anomaly of the chief [rad]
 * @param[in]  state_rsw_dt [x y z vx vy vz] RSW, m and m/s (rotating-frame d/dt)
 * @param[out] state_lvlhd_dth [x, x', z, z', y, y'] LVLH_D, m and m/rad; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE
 *         (NaN/Inf in the state, or a finite state whose velocity scaled by theta_dot
 *         overflows; the four state conversions alike); ::FF_ERR_OUT_OF_RANGE.
 */
FfStatus ff_lvlh_state_from_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                   const ff_real state_rsw_dt[FF_STATE_DIM],
                                   ff_real state_lvlhd_dth[FF_STATE_DIM]);

/**
 * @brief LVLH_D state with d/dtheta velocities to RSW state with d/dt velocities.
 * @param[in]  state_lvlhd_dth [x, x', z, z', y, y'] LVLH_D, m and m/rad
 * @param[out] state_rsw_dt    [x y z vx vy vz] RSW, m and m/s; zeroed on error
 * @return as ff_lvlh_state_from_rsw_dt().
 */
FfStatus ff_lvlh_state_to_rsw_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dth[FF_STATE_DIM],
                                 ff_real state_rsw_dt[FF_STATE_DIM]);

/**
 * @brief LVLH_D state with d/dt velocities (as in Table 1 of the paper) to the
 *        same state with d/dtheta velocities: v' = v_dt / theta_dot.
 * @param[in]  state_lvlhd_dt  [x, dx/dt, z, dz/dt, y, dy/dt] LVLH_D, m and m/s
 * @param[out] state_lvlhd_dth [x, x', z, z', y, y'] LVLH_D, m and m/rad; zeroed on error
 * @return as ff_lvlh_state_from_rsw_dt().
 */
FfStatus ff_lvlh_state_dt_to_dth(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dt[FF_STATE_DIM],
                                 ff_real state_lvlhd_dth[FF_STATE_DIM]);

/**
 * @brief LVLH_D state with d/dtheta velocities to d/dt velocities: v_dt = theta_dot v'.
 * @return as ff_lvlh_state_from_rsw_dt(); output zeroed on error.
 */
FfStatus ff_lvlh_state_dth_to_dt(const FfOrbit *orbit, ff_real theta_rad,
                                 const ff_real state_lvlhd_dth[FF_STATE_DIM],
                                 ff_real state_lvlhd_dt[FF_STATE_DIM]);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_LVLH_H */
