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

/** FfEoPlan::basis_kind: columns Phi~_A(theta; theta0) Phi~^-1(theta_m; theta0), the STM from theta_m. */
#define FF_EO_BASIS_MIDPOINT_STM (0)
/** FfEoPlan::basis_kind: columns Phi~_A(theta; theta_m), the paper's basis with Omega from theta_m. */
#define FF_EO_BASIS_MIDPOINT_ELEMENTS (1)
/**
 * The STM basis is kept without trying the other when its equilibrated S' has a
 * condition estimate <= this (every arc under ~1 rad at e <= 0.9); above it the
 * element basis is also solved and the better conditioned of the two is used
 * (docs/quadrature.md, "Conditioning": the STM basis wins on short arcs, the
 * element basis on arcs of a revolution or more).
 */
#define FF_EO_STM_BASIS_COND_OK (1.0e3)

/**
 * Shortest arc ff_eo_plan() accepts [rad]. The local basis keeps S' well
 * conditioned however short the arc (cond_estimate -> 1), but the plan and its state
 * lose accuracy that cond_estimate cannot see: the basis columns (~ theta - theta_m)
 * are formed from O(1) quantities, and the boundary velocities are a vanishing part
 * of a trajectory whose mid-arc velocity grows like 1/span. Measured against the
 * extended reference (docs/envelope.md, relative to the trajectory scale, random
 * states and starts): worst 5.6e-9 at 1e-6 rad (e = 0), 1.6e-7 (e = 0.9), 1.3e-4
 * (e = 0.99); 9e-11 at 1e-2 rad (e <= 0.95); at 1e-6 rad the fuzzer found 2.7e-4 with
 * cond_estimate 1 (docs/errors.md). The same bound holds in double and float. Shorter arcs
 * are refused with ::FF_ERR_SPAN_RANGE.
 */
#define FF_EO_MIN_SPAN_RAD (1.0e-2)

/**
 * Largest eccentricity ff_eo_plan() accepts. As e -> 1 the closed form loses about
 * 50 eps / (1 - e)^2 whatever cond_estimate says (C~^-1 and Phi~^-1 carry 1/(1 - e^2)
 * factors that cancel): measured 2e-10 at e = 0.99, 7e-9 at 0.999, 4e-6 at 0.9999
 * (cond 1), and 5e-4 at e = 1 - 1e-12 (fuzz finding). Larger e gives ::FF_ERR_ECC_RANGE.
 */
#define FF_EO_MAX_ECC (0.99)

/**
 * Largest cond_estimate of the equilibrated S' for which ff_eo_plan() returns a plan;
 * above it ::FF_ERR_ILL_CONDITIONED. The error of J and of the anchored state grows like
 * cond_estimate * eps (0.1..1 times it up to 1.3e10 against the extended reference), but
 * the planned thrust flown over the whole arc misses by up to ~1e4 cond eps (DOP853 and
 * the self-check, docs/envelope.md): a bound of 1e7 would accept e = 0.99 plans over 10
 * revolutions from perigee (cond 7.9e6) whose flown thrust misses xif by 6.7e-7 of the
 * trajectory scale. At 1e6 every FF_OK plan of the sweep is within the bound
 * FF_EO_MISS_REL + 64 cond eps <= 2.4e-8. No case of the sweep at e <= 0.95 reaches it
 * (largest 1.5e5); e = 0.97..0.99 arcs of 1 rad to 10 revolutions do. Float builds keep
 * FF_COND_MAX (1e5).
 */
#if FF_REAL_IS_FLOAT
#define FF_EO_COND_MAX (1.0e5)
#else
#define FF_EO_COND_MAX (1.0e6)
#endif

/**
 * Self-check bound of ff_eo_plan(). After solving, the plan flies its own thrust over the
 * whole arc in closed form: the half of eq. (32) anchored at xi0 evaluated at thetaf
 * (against xif) and the half anchored at xif evaluated at theta0 (against xi0), plus
 * ff_eo_state() at both ends. The largest difference, positions relative to S_r = max |r_i|
 * and velocities relative to S_v = max |v_i| over xi0, xif and the state at the split
 * (E = (E0 + Ef)/2), with floors S_r >= S_v / rate_max and S_v >= S_r rate_min (true-anomaly
 * rates at perigee and apogee [rad/s]), is FfEoPlan::miss_rel; the plan is refused with
 * ::FF_ERR_ILL_CONDITIONED when
 *     miss_rel > FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * cond_estimate * eps.
 * So every FF_OK plan carries xi0 to xif within this bound (in exact free motion); the
 * envelope sweep (docs/envelope.md) checks the same bound against the extended reference and
 * DOP853 integration. Cost: about two and a half ff_eo_state() integrals per plan.
 */
#if FF_REAL_IS_FLOAT
#define FF_EO_MISS_REL (1.0e-2)
#else
#define FF_EO_MISS_REL (1.0e-8)
#endif
/** Condition-estimate factor of the self-check bound (see FF_EO_MISS_REL). */
#define FF_EO_MISS_COND_FACTOR (64.0)

/** Value of FfEoPlan::valid_marker for a plan made by ff_eo_plan(). */
#define FF_EO_PLAN_VALID_MARKER (0x0FFE0A11u)

/**
 * @brief An energy-optimal plan. Filled only by ff_eo_plan(); never write its fields.
 *
 * Fields a caller may read (documented outputs, the ones the Python binding exposes, plus
 * basis_kind and sf_inv_ck): orbit, theta0_rad, thetaf_rad, nodes, xi0_rsw, xif_rsw (the
 * inputs); k, s_f, lambda0, a0, sf_inv_ck (the paper's quantities, eqs. 28-32); cost_j,
 * cond_estimate, miss_rel, basis_kind (the result and its diagnostics); valid_marker.
 * Every field marked "(internal)" below is solver state (read by ff_eo_thrust(),
 * ff_eo_state() and ff_eo_delta_v(), or kept as an identity of the solve): its meaning may
 * change between versions (the layout
 * does not: fields are never reordered or removed, for the ABI and the Python cdef).
 *
 * Two bases appear. The PAPER basis (Omega measured from theta0, Phi~(theta;
 * theta0) of eq. 16) gives lambda0, k, s_f, a0, sf_inv_ck, comparable with the
 * paper's printed numbers. The LOCAL basis is the one the plan is solved in:
 * Phi~_A(theta; theta0) M with M = Phi~^-1(theta_m; theta0), theta_m the arc
 * midpoint, i.e. the upper half of the state transition matrix from theta_m,
 * computed as Phi~_A(theta; theta_m) basis_m (Omega from theta_m, same matrix).
 * Over a short arc its columns behave like [1, theta - theta_m] per axis, so
 * its Gramian s_local is well conditioned after diagonal equilibration where
 * S~f is not (docs/quadrature.md, "Conditioning"). Lambda~0 = M mu_local.
 */
typedef struct {
    FfOrbit orbit;                  /**< reference orbit (copy) */
    ff_real theta0_rad;             /**< start true anomaly [rad], origin of Omega (paper basis) */
    ff_real thetaf_rad;             /**< end true anomaly [rad] */
    int nodes;                      /**< quadrature nodes per revolution of E used for S' */
    ff_real xi0_rsw[FF_STATE_DIM];  /**< initial RSW state [m, m/s] */
    ff_real xif_rsw[FF_STATE_DIM];  /**< target RSW state [m, m/s] */
    ff_real k[FF_STATE_DIM];        /**< K~ = Phi~f^-1 xi~f - Phi~0^-1 xi~0 (eq. 30), paper basis */
    ff_real s_f[FF_MAT6_LEN];       /**< S~f = S~(thetaf) (eq. 29) in the paper basis, row-major,
                                         formed as M^-T S' M^-1 (not used by the solve) */
    ff_real lambda0[FF_STATE_DIM];  /**< Lambda~0 = -S~f^-1 C~ K~ / Gamma^6 (eq. 28) = M mu_local */
    ff_real a0[FF_STATE_DIM];       /**< Phi~0^-1 xi~0 (homogeneous part of eq. 32), paper basis */
    ff_real cost_j;                 /**< J [m^2/s^4] (eq. 31), >= 0 (a negative sum within 64 eps of its terms is 0; beyond, FF_ERR_ILL_CONDITIONED) */
    ff_real cond_estimate;          /**< 1-norm condition estimate of the equilibrated S' solve */
    ff_real sf_inv_ck[FF_STATE_DIM];   /**< S~f^-1 C~ K~ = -Gamma^6 Lambda~0 (bracket of eq. 32) */
    ff_real thrust_coef[FF_STATE_DIM]; /**< (internal) -Gamma^3 basis_m mu_local [s^(3/2)]:
                                            T = Phi~_A(theta; theta_m) thrust_coef / rho^3 (eq. 25,
                                            Omega from theta_m) */
    ff_real ecc_anom0_rad;          /**< (internal) unwrapped eccentric anomaly at theta0 [rad] */
    ff_real ecc_anomf_rad;          /**< (internal) unwrapped eccentric anomaly at thetaf [rad] */
    ff_real mean0_principal_rad;    /**< (internal) M(theta0) = mean0_principal_rad + 2 pi mean0_rev [rad] */
    ff_real mean0_rev;              /**< (internal) revolution index of M(theta0) (integer-valued) */
    ff_real theta_m_rad;            /**< (internal) arc midpoint (theta0 + thetaf)/2 [rad], origin of the local basis */
    ff_real ecc_anomm_rad;          /**< (internal) unwrapped eccentric anomaly at theta_m [rad] */
    ff_real meanm_principal_rad;    /**< (internal) M(theta_m) = meanm_principal_rad + 2 pi meanm_rev [rad] */
    ff_real meanm_rev;              /**< (internal) revolution index of M(theta_m) (integer-valued) */
    int basis_kind;                 /**< FF_EO_BASIS_MIDPOINT_STM or FF_EO_BASIS_MIDPOINT_ELEMENTS */
    ff_real basis_m[FF_MAT6_LEN];   /**< (internal) B: the solve's columns are Phi~_A(theta; theta_m) B (Omega
                                         from theta_m); Phi~^-1(theta_m; theta_m) or the identity */
    ff_real s_local[FF_MAT6_LEN];   /**< (internal) S' = M^T S~f M = integral of (Phi~_A M)^T (Phi~_A M) / rho^6,
                                         M = N^-1 B = Phi~^-1(theta_m; theta0) for the STM basis */
    ff_real mu_local[FF_STATE_DIM]; /**< (internal) mu = -S'^-1 M^T C~ K~ / Gamma^6, Lambda~0 = M mu */
    ff_real a0_mid[FF_STATE_DIM];   /**< (internal) Phi~^-1(theta0; theta_m) xi~0 (a0 with Omega from theta_m) */
    ff_real state_map[FF_MAT6_LEN]; /**< (internal) W = C~^-1 B^-T: xi~ = Phi~(theta; theta_m) [a0_mid - Gamma^6 W S'(theta) mu]
                                         (an identity of the solve; ff_eo_state() does not use it) */
    ff_real af_end[FF_STATE_DIM];   /**< (internal) Phi~^-1(thetaf; thetaf) xi~f: af with Omega measured from thetaf,
                                         the anchor of ff_eo_state() on the second half of the arc */
    ff_real meanf_principal_rad;    /**< (internal) M(thetaf) = meanf_principal_rad + 2 pi meanf_rev [rad] */
    ff_real meanf_rev;              /**< (internal) revolution index of M(thetaf) (integer-valued) */
    ff_real miss_rel;               /**< self-check miss (see FF_EO_MISS_REL), relative; kept on
                                         the FF_ERR_ILL_CONDITIONED refusal of the self-check */
    unsigned int valid_marker;      /**< FF_EO_PLAN_VALID_MARKER once planned */
} FfEoPlan;

/** Caller-owned scratch for ff_eo_plan() (sized for the 6x6 solve only). */
typedef struct {
    ff_real lu[FF_MAT6_LEN];        /**< LU factors of the equilibrated S' */
    ff_real tmp[FF_STATE_DIM];      /**< scratch vector */
    ff_real tmp2[FF_STATE_DIM];     /**< scratch vector */
    int perm[FF_STATE_DIM];         /**< row permutation */
} FfEoWork;

/**
 * @brief Compute the energy-optimal plan (K~, S~f, Lambda~0, J; eqs. 28-31),
 *        solved in the local basis of the arc midpoint.
 * @param[in]  orbit      initialised orbit
 * @param[in]  theta0_rad start true anomaly [rad] (unwrapped)
 * @param[in]  thetaf_rad end true anomaly [rad], > theta0, span in
 *                        [FF_EO_MIN_SPAN_RAD, FF_MAX_SPAN_REV revolutions]
 * @param[in]  xi0_rsw    initial RSW state [m, m/s]
 * @param[in]  xif_rsw    target RSW state [m, m/s]
 * @param[in]  nodes      quadrature nodes per revolution of eccentric anomaly (see
 *                        ff_th_s_matrix()); FF_DEFAULT_NODES is the validated default
 *                        for every span up to FF_MAX_SPAN_REV revolutions
 * @param[out] plan       zeroed (valid_marker 0) on error; with ::FF_ERR_ILL_CONDITIONED
 *                        the refused condition estimate is kept in cond_estimate (and the
 *                        self-check's miss in miss_rel when the self-check refused it)
 * @param[in,out] work    scratch
 *
 * Basis choice: the STM basis of the midpoint (FF_EO_BASIS_MIDPOINT_STM) is solved
 * first and kept when its cond_estimate <= FF_EO_STM_BASIS_COND_OK; otherwise (arcs
 * of about a revolution or more) the element basis with Omega from theta_m is also
 * solved (a second quadrature) and the better conditioned one kept. In both,
 * M = N^-1 B with N the constant shift of the Omega origin from theta0 to theta_m
 * (for the STM basis M = Phi~^-1(theta_m; theta0) exactly).
 *
 * With M = Phi~^-1(theta_m; theta0) (closed form C~^-1 Psi~^T, no inversion),
 * theta_m = (theta0 + thetaf)/2: S' = M^T S~f M is integrated directly (Phi~_A M at
 * every Gauss-Legendre node), S' mu = -M^T C~ K~ / Gamma^6 is solved as
 * D^-1/2 S' D^-1/2 (D = diag S') by ff_lu_solve(), Lambda~0 = M mu and
 * J = (M^T C~ K~)^T S'^-1 (M^T C~ K~) / (2 Gamma^6). M^T C~ K~ is formed as
 * G^-1 K' with K' = M^-1 K~ (both boundary states carried to theta_m by the STM)
 * and G = Phi~ C~^-1 Phi~^T, a constant integer matrix (independent of theta and e).
 * cond_estimate is the 1-norm condition estimate of the equilibrated S'; the plan
 * is refused with ::FF_ERR_ILL_CONDITIONED when it exceeds FF_EO_COND_MAX (1e6), or when
 * the self-check (FF_EO_MISS_REL) finds that the planned thrust does not carry xi0 to xif
 * within FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * cond_estimate * eps. Relative errors of
 * J, Lambda~0 and T are about cond_estimate * eps plus a part cond_estimate does not see
 * (short arcs, e -> 1; hence FF_EO_MIN_SPAN_RAD and FF_EO_MAX_ECC): measured against
 * 40-digit mpmath, J to <= 7e-14 and T to <= 7e-13 of max|T| on 0.05-0.2 rad arcs at
 * e = 0.9 (docs/quadrature.md); over the envelope sweep (docs/envelope.md) every FF_OK plan
 * is within the self-check bound against the extended reference and DOP853 integration.
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE
 *         (NaN/Inf in an argument, or finite states so extreme that J, Lambda~0, the thrust
 *         coefficients or a plan matrix overflow: plan zeroed);
 *         ::FF_ERR_ECC_RANGE (e > FF_EO_MAX_ECC); ::FF_ERR_ANGLE_ORDER;
 *         ::FF_ERR_SPAN_RANGE (span too long or below FF_EO_MIN_SPAN_RAD);
 *         ::FF_ERR_NODES_RANGE; ::FF_ERR_OUT_OF_RANGE; ::FF_ERR_SINGULAR (S' cannot be
 *         factored in either basis); ::FF_ERR_ILL_CONDITIONED (cond_estimate above
 *         FF_EO_COND_MAX in the basis used, or the self-check above its bound).
 */
FfStatus ff_eo_plan(const FfOrbit *orbit, ff_real theta0_rad, ff_real thetaf_rad,
                    const ff_real xi0_rsw[FF_STATE_DIM], const ff_real xif_rsw[FF_STATE_DIM],
                    int nodes, FfEoPlan *plan, FfEoWork *work);

/**
 * @brief Optimal thrust acceleration T(theta) (eq. 25), RSW [m/s^2]:
 *        T = -(Gamma^3/rho^3) Phi~_A(theta) Lambda~0, evaluated in the local basis as
 *        Phi~_A(theta; theta_m) thrust_coef / rho^3 (Omega from theta_m).
 * @param[in]  theta_rad in [theta0, thetaf]
 * @param[out] thrust_rsw 3 components; zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_OUT_OF_RANGE (theta outside the plan's interval).
 */
FfStatus ff_eo_thrust(const FfEoPlan *plan, ff_real theta_rad, ff_real thrust_rsw[3]);

/**
 * @brief Planned state xi(theta) (eq. 32), RSW [m, m/s], integrated from the nearer end
 *        of the arc (split at the midpoint of the eccentric anomaly, E = (E0 + Ef)/2):
 *        for E <= (E0 + Ef)/2, xi~(theta) = Phi~(theta; theta0) [a0 + Gamma^3 N0 C~^-1 v],
 *        v = integral from theta0 to theta of Phi~_A^T (Phi~_A thrust_coef) / rho^6 dtheta;
 *        otherwise xi~(theta) = Phi~(theta; thetaf) [af_end - Gamma^3 Nf C~^-1 v],
 *        v = integral from theta to thetaf (eq. 32 run back from xif).
 *
 * The integrand is the thrust of ff_eo_thrust() (Omega from theta_m), integrated as a
 * vector by the plan's Gauss-Legendre rule in E (nodes per revolution, at least one
 * revolution's count); N0, Nf shift the Omega origin of the element change from theta_m to
 * theta0 or thetaf (Phi~(.; theta_m) = Phi~(.; theta_ref) N). Both forms equal eq. (32) in
 * exact arithmetic; anchoring each half at its own boundary keeps the plan's rounding of
 * the thrust coefficients (about cond_estimate * eps) from being carried through the free
 * motion of the whole arc, so xi0 and xif are met to round-off (<= 3e-14 of the trajectory
 * scale) and, against 40-digit mpmath and the extended-precision reference, the state is
 * within 4e-12 of the trajectory's position and velocity scales on arcs to 3 revolutions
 * at e <= 0.9 (docs/quadrature.md, "Accuracy of the planned state"). The two halves meet at
 * the split to the same level (not bit-continuous) from FF_DEFAULT_NODES nodes per
 * revolution on; with fewer the quadrature error dominates (up to ~4e-8 of the scale at 16
 * nodes).
 * @param[in]  theta_rad in [theta0, thetaf]
 * @param[out] state_rsw zeroed on error
 * @return as ff_eo_thrust(), and ::FF_ERR_NOT_FINITE also when the state overflows at theta
 *         (finite ends, extreme states: docs/errors.md finding 9).
 */
FfStatus ff_eo_state(const FfEoPlan *plan, ff_real theta_rad, ff_real state_rsw[FF_STATE_DIM]);

/**
 * @brief Delta-v of the plan, integral of |T| dt from theta0 to thetaf [m/s],
 *        by composite Gauss-Legendre in the eccentric anomaly (the rule of S~, with
 *        compensated summation over panels).
 * @param[in]  nodes nodes per revolution of E as for ff_th_s_matrix() (|T| has kinks
 *                   where T = 0: use several times the plan's count for 1e-8 accuracy)
 * @param[out] delta_v_m_s 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NODES_RANGE;
 *         ::FF_ERR_NOT_FINITE (the integral overflows: finite plan, extreme states).
 */
FfStatus ff_eo_delta_v(const FfEoPlan *plan, int nodes, ff_real *delta_v_m_s);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_EO_H */
