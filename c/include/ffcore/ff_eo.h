/**
 * @file ff_eo.h
 * @brief Closed-form energy-optimal reconfiguration of one deputy in an
 *        elliptic orbit (Cho, Park & Choi 2008, eqs. 25-32).
 *
 * Minimises J = 1/2 integral from theta0 to thetaf of T^T T dtheta (eq. 7,
 * T the thrust acceleration [m/s^2], J in m^2/s^4 per radian) subject to the
 * Tschauner-Hempel equations, from xi0 at theta0 to xif at thetaf. States are
 * RSW physical states [x y z vx vy vz] in m and m/s (d/dt in the rotating frame).
 *
 * Use: ff_eo_plan() once (microseconds), then ff_eo_thrust() each guidance
 * cycle (sub-microsecond) and ff_eo_state() when the planned state is needed.
 */
#ifndef FFCORE_FF_EO_H
#define FFCORE_FF_EO_H

#include "ffcore/ff_th.h"
#include "ffcore/ff_linsolve.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Value of FfEoPlan::valid_marker for a plan made by ff_eo_plan(). */
#define FF_EO_PLAN_VALID_MARKER (0x0FFE0A11u)

/**
 * @brief An energy-optimal plan. Filled only by ff_eo_plan(); read its fields
 *        freely, never write them.
 */
typedef struct {
    FfOrbit orbit;                  /**< reference orbit (copy) */
    ff_real theta0_rad;             /**< start true anomaly [rad], origin of Omega */
    ff_real thetaf_rad;             /**< end true anomaly [rad] */
    int nodes;                      /**< quadrature nodes used for S~f */
    ff_real xi0_rsw[FF_STATE_DIM];  /**< initial RSW state [m, m/s] */
    ff_real xif_rsw[FF_STATE_DIM];  /**< target RSW state [m, m/s] */
    ff_real k[FF_STATE_DIM];        /**< K~ = Phi~f^-1 xi~f - Phi~0^-1 xi~0 (eq. 30) */
    ff_real s_f[FF_MAT6_LEN];       /**< S~f = S~(thetaf) (eq. 29), row-major */
    ff_real lambda0[FF_STATE_DIM];  /**< Lambda~0 = -S~f^-1 C~ K~ / Gamma^6 (eq. 28) */
    ff_real a0[FF_STATE_DIM];       /**< Phi~0^-1 xi~0 (homogeneous part of eq. 32) */
    ff_real cost_j;                 /**< J [m^2/s^4] (eq. 31) */
    ff_real cond_estimate;          /**< 1-norm condition estimate of the (equilibrated) S~f solve */
    ff_real sf_inv_ck[FF_STATE_DIM];   /**< S~f^-1 C~ K~ = -Gamma^6 Lambda~0 (bracket of eq. 32) */
    ff_real thrust_coef[FF_STATE_DIM]; /**< -Gamma^3 Lambda~0 [s^(3/2)]: T = Phi~_A thrust_coef / rho^3 (eq. 25) */
    ff_real ecc_anom0_rad;          /**< unwrapped eccentric anomaly at theta0 [rad] */
    ff_real ecc_anomf_rad;          /**< unwrapped eccentric anomaly at thetaf [rad] */
    ff_real mean0_principal_rad;    /**< M(theta0) = mean0_principal_rad + 2 pi mean0_rev [rad] */
    ff_real mean0_rev;              /**< revolution index of M(theta0) (integer-valued) */
    unsigned int valid_marker;      /**< FF_EO_PLAN_VALID_MARKER once planned */
} FfEoPlan;

/** Caller-owned scratch for ff_eo_plan() (sized for the 6x6 solve only). */
typedef struct {
    ff_real lu[FF_MAT6_LEN];        /**< LU factors of the equilibrated S~f */
    ff_real tmp[FF_STATE_DIM];      /**< scratch vector */
    ff_real tmp2[FF_STATE_DIM];     /**< scratch vector */
    int perm[FF_STATE_DIM];         /**< row permutation */
} FfEoWork;

/**
 * @brief Compute the energy-optimal plan (K~, S~f, Lambda~0, J).
 * @param[in]  orbit      initialised orbit
 * @param[in]  theta0_rad start true anomaly [rad] (unwrapped)
 * @param[in]  thetaf_rad end true anomaly [rad], > theta0, span <= FF_MAX_SPAN_REV revolutions
 * @param[in]  xi0_rsw    initial RSW state [m, m/s]
 * @param[in]  xif_rsw    target RSW state [m, m/s]
 * @param[in]  nodes      quadrature nodes per revolution of eccentric anomaly (see
 *                        ff_th_s_matrix()); FF_DEFAULT_NODES is the validated default
 *                        for every span up to FF_MAX_SPAN_REV revolutions
 * @param[out] plan       zeroed (valid_marker 0) on error; with ::FF_ERR_ILL_CONDITIONED
 *                        the refused condition estimate is kept in cond_estimate
 *
 * S~f is solved as D^-1/2 S~f D^-1/2 (D = diag S~f) by ff_lu_solve(); cond_estimate
 * is the 1-norm condition estimate of that equilibrated matrix. Relative errors of
 * J, Lambda~0 and T are bounded by about cond_estimate * machine epsilon (round-off
 * of S~f), which dominates the quadrature error for very short arcs at high e.
 * @param[in,out] work    scratch
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_ANGLE_ORDER; ::FF_ERR_SPAN_RANGE; ::FF_ERR_NODES_RANGE; ::FF_ERR_OUT_OF_RANGE;
 *         ::FF_ERR_SINGULAR or ::FF_ERR_ILL_CONDITIONED when S~f cannot be trusted.
 */
FfStatus ff_eo_plan(const FfOrbit *orbit, ff_real theta0_rad, ff_real thetaf_rad,
                    const ff_real xi0_rsw[FF_STATE_DIM], const ff_real xif_rsw[FF_STATE_DIM],
                    int nodes, FfEoPlan *plan, FfEoWork *work);

/**
 * @brief Optimal thrust acceleration T(theta) (eq. 25), RSW [m/s^2].
 * @param[in]  theta_rad in [theta0, thetaf]
 * @param[out] thrust_rsw 3 components; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_OUT_OF_RANGE (theta outside the plan's interval).
 */
FfStatus ff_eo_thrust(const FfEoPlan *plan, ff_real theta_rad, ff_real thrust_rsw[3]);

/**
 * @brief Planned state xi(theta) (eq. 32), RSW [m, m/s]; integrates S~(theta)
 *        with the plan's node count (per revolution of E, so the cost is at most
 *        that of the plan's S~f and bit-identical to it at thetaf).
 * @param[out] state_rsw zeroed on error
 * @return as ff_eo_thrust().
 */
FfStatus ff_eo_state(const FfEoPlan *plan, ff_real theta_rad, ff_real state_rsw[FF_STATE_DIM]);

/**
 * @brief Delta-v of the plan, integral of |T| dt from theta0 to thetaf [m/s],
 *        by composite Gauss-Legendre in the eccentric anomaly.
 * @param[in]  nodes nodes per revolution of E as for ff_th_s_matrix() (|T| has kinks
 *                   where T = 0: use several times the plan's count for 1e-8 accuracy)
 * @param[out] delta_v_m_s 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NODES_RANGE.
 */
FfStatus ff_eo_delta_v(const FfEoPlan *plan, int nodes, ff_real *delta_v_m_s);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_EO_H */
