/**
 * @file ff_th.h
 * @brief Tschauner-Hempel dynamics: Yamanaka-Ankersen fundamental matrix in
 *        pseudo coordinates, its adjoint, the inverse-free inverse, the STM.
 *
 * Frame: RSW (x radial, y along-track, z along the orbital angular momentum).
 * Physical states are [x y z vx vy vz] in m and m/s with d/dt velocities in the
 * rotating frame. Pseudo states (Cho, Park & Choi 2008, eq. 2) are
 * xi~ = [x~ y~ z~ x~' y~' z~'] with x~ = (rho/Gamma) x and ' = d/dtheta.
 *
 * Matrices are 6x6, row-major, in arrays of FF_STATE_DIM * FF_STATE_DIM reals.
 * Every matrix of the fundamental family is evaluated with
 * Omega(theta) = integral from theta0 to theta of dphi / rho(phi)^2 (paper
 * eq. 17), in closed form Omega = (M(theta) - M(theta0)) / (1 - e^2)^(3/2).
 */
#ifndef FFCORE_FF_TH_H
#define FFCORE_FF_TH_H

#include "ffcore/ff_orbit.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Dimension of a relative state. */
#define FF_STATE_DIM (6)
/** Number of reals in a 6x6 matrix. */
#define FF_MAT6_LEN (36)
/** Gauss-Legendre nodes per panel of the S~ quadrature (see docs/quadrature.md). */
#define FF_GL_ORDER (16)

/**
 * Largest number of quadrature panels of one integral: node counts are per
 * revolution of eccentric anomaly, and a span of at most FF_MAX_SPAN_REV
 * revolutions in true anomaly spans less than FF_MAX_SPAN_REV + 1 in E.
 */
#define FF_MAX_QUAD_PANELS (((FF_MAX_NODES) / FF_GL_ORDER) * ((FF_MAX_SPAN_REV) + 1) + 1)

/**
 * @brief Fundamental matrix Phi~(theta; theta0) (paper eq. 16).
 * @param[in]  orbit      initialised orbit
 * @param[in]  theta_rad  unwrapped true anomaly [rad]
 * @param[in]  theta0_rad unwrapped true anomaly where Omega = 0 [rad]
 * @param[out] phi        6x6 row-major; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED;
 *         ::FF_ERR_NOT_FINITE; ::FF_ERR_OUT_OF_RANGE (|angle| too large).
 */
FfStatus ff_th_phi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real phi[FF_MAT6_LEN]);

/** @brief Adjoint fundamental matrix Psi~(theta; theta0) (eq. 22, rows per the errata). Errors as ff_th_phi(). */
FfStatus ff_th_psi(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real psi[FF_MAT6_LEN]);

/**
 * @brief Constant C~ = Psi~^T Phi~ (eq. 23).
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE; ::FF_ERR_ECC_RANGE.
 */
FfStatus ff_th_c(ff_real ecc, ff_real c[FF_MAT6_LEN]);

/** @brief Closed-form C~^-1 (eq. 23 with the errata's rows 3 and 6). Errors as ff_th_c(). */
FfStatus ff_th_c_inv(ff_real ecc, ff_real c_inv[FF_MAT6_LEN]);

/** @brief Phi~^-1(theta; theta0) = C~^-1 Psi~^T (eq. 24), no numerical inversion. Errors as ff_th_phi(). */
FfStatus ff_th_phi_inv(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                       ff_real phi_inv[FF_MAT6_LEN]);

/**
 * @brief State transition matrix of the pseudo state, Phi~(theta) Phi~^-1(theta0),
 *        from theta0 to theta (either order).
 * @param[out] stm 6x6 row-major, maps xi~(theta0) to xi~(theta); zeroed on error
 * @return as ff_th_phi().
 */
FfStatus ff_th_stm(const FfOrbit *orbit, ff_real theta_rad, ff_real theta0_rad,
                   ff_real stm[FF_MAT6_LEN]);

/**
 * @brief Physical RSW state (m, m/s, d/dt) to pseudo state (eq. 6 inverted).
 * @param[in]  theta_rad true anomaly of the chief [rad]
 * @param[in]  state_rsw [x y z vx vy vz] RSW, m and m/s
 * @param[out] pseudo    [x~ y~ z~ x~' y~' z~'] (x~ in m s^-1/2, ' = d/dtheta); zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE
 *         (NaN/Inf in the state, or a finite state whose scaled result overflows);
 *         ::FF_ERR_OUT_OF_RANGE.
 */
FfStatus ff_th_physical_to_pseudo(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real state_rsw[FF_STATE_DIM],
                                  ff_real pseudo[FF_STATE_DIM]);

/** @brief Pseudo state to physical RSW state (eq. 6). Errors as ff_th_physical_to_pseudo(). */
FfStatus ff_th_pseudo_to_physical(const FfOrbit *orbit, ff_real theta_rad,
                                  const ff_real pseudo[FF_STATE_DIM],
                                  ff_real state_rsw[FF_STATE_DIM]);

/**
 * @brief S~(theta) = integral from theta0 to theta of Phi~_A^T Phi~_A / rho^6 dphi (eq. 29).
 *
 * Composite Gauss-Legendre quadrature in the eccentric anomaly E (where the
 * integrand is a trigonometric polynomial times a polynomial of degree <= 2 in
 * E, smooth and free of the 1/rho^6 peak), with FF_GL_ORDER nodes per panel
 * and equal panels in E; only the 13 distinct non-zero entries of eq. (33) are
 * integrated, and the result is filled symmetrically.
 *
 * Node count is PER REVOLUTION of eccentric anomaly: the integral uses
 * nodes/FF_GL_ORDER panels per 2 pi of E span (rounded up), and never fewer
 * than nodes/FF_GL_ORDER panels for spans under one revolution. So a 10-revolution
 * manoeuvre costs ten times a one-revolution one, and one node count gives
 * the same accuracy for every span (docs/quadrature.md: FF_DEFAULT_NODES
 * gives |dJ|/J <= 1e-12, or the round-off floor kappa*eps where that is larger).
 * @param[in]  orbit      initialised orbit
 * @param[in]  theta0_rad start of the integral, also the origin of Omega [rad]
 * @param[in]  theta_rad  end of the integral [rad], theta > theta0
 * @param[in]  nodes      nodes per revolution of E: a multiple of FF_GL_ORDER in
 *                        [FF_GL_ORDER, FF_MAX_NODES] (FF_DEFAULT_NODES validated)
 * @param[out] s          6x6 symmetric, row-major; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_ANGLE_ORDER; ::FF_ERR_SPAN_RANGE; ::FF_ERR_NODES_RANGE; ::FF_ERR_OUT_OF_RANGE.
 */
FfStatus ff_th_s_matrix(const FfOrbit *orbit, ff_real theta0_rad, ff_real theta_rad,
                        int nodes, ff_real s[FF_MAT6_LEN]);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_TH_H */
