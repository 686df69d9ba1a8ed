/**
 * @file ff_pontryagin.h
 * @brief Pontryagin energy-optimal planner for N spacecraft (Dumitriu, Lima &
 *        Udrea 2005, eqs. 11-19), with the a-posteriori thrust clamp of eq. (9).
 *
 * Problem (LVLH_D frame, d/dtheta velocities, see ff_lvlh.h): for each
 * spacecraft i = 1..N, from the state a_i at theta1 to the state b_i at theta2,
 * minimise J = integral of sum_j U_j^2 dtheta (eq. 10 without avoidance; U the
 * physical acceleration [m/s^2]) subject to eqs. (2)-(3). J in m^2/s^4 per
 * radian is twice Cho et al.'s 1/2 integral T.T dtheta for the same plan.
 *
 * The horizon is cut into n equal steps dtheta = (theta2 - theta1)/n (errata
 * sign) and the discrete recurrences (15)-(18) are run:
 *
 *     X(k+1) = Abar(k) X(k) + Bbar(k) Lambda(k),   Lambda(k+1) = Cbar(k) Lambda(k) + Dbar(k),
 *     X(k+1) = P(k) X(0) + Q(k) Lambda(0) + S(k),  Lambda(k+1) = N(k) Lambda(0) + V(k),
 *
 * then eq. (19) Q(n-1) Lambda(0) = b - P(n-1) a - S(n-1) is solved by Gaussian
 * elimination and the controls follow from eq. (13). Two discretizations
 * share this code path (::FfPmpDiscretization): the paper's first-order
 * ::FF_PMP_EULER and ::FF_PMP_EXACT (default), whose Abar, Bbar, Cbar come
 * from the closed-form state transition with the control held constant over
 * each step, so that the plan, propagated exactly with its piecewise-constant
 * controls, meets its target to round-off. docs/pontryagin.md derives both.
 *
 * Structure used: A, Abar, Bbar, Cbar are the same for every spacecraft and
 * block-diagonal (in-plane 4x4, out-of-plane 2x2); P, Q, N do not involve the
 * avoidance term. They are therefore computed once per plan on a 4x4 and a
 * 2x2 block, and eq. (19) splits into N independent 4x4 and 2x2 solves. A plan
 * costs O(n) block operations plus O(n N) vector operations; nothing is
 * stored per step except in the optional caller buffers.
 *
 * Layouts: spacecraft i's state is [x, x', z, z', y, y'] at offset 6 i of the
 * problem arrays; the planned trajectory buffer holds (n+1) N states, state
 * (k, i) at offset 6 (k N + i), k = 0..n (k = 0 is theta1, k = n is theta2);
 * the control buffers hold n N vectors (u_x, u_y, u_z) in LVLH_D [m/s^2],
 * vector (k, i) at offset 3 (k N + i), held constant on [theta_k, theta_k+1].
 */
#ifndef FFCORE_FF_PONTRYAGIN_H
#define FFCORE_FF_PONTRYAGIN_H

#include "ffcore/ff_lvlh.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Smallest step count: one step has too few controls to reach a 4-dimensional target. */
#define FF_PMP_MIN_STEPS (2)
/**
 * Largest accepted planned miss, relative part: a plan whose X(n) misses b (position [m] or
 * d/dtheta velocity [m/rad], per spacecraft) by more than FF_PMP_MISS_REL S + FF_PMP_MISS_ABS_M,
 * S = max |a_i|, |b_i| over all initial and target components, is refused with
 * ::FF_ERR_ILL_CONDITIONED (cond_xz does not see the cancellation in b - P a - S).
 * 1e-6 in double; 1e-2 with FF_REAL=float, whose plans miss by about 1e-4 S already on one
 * revolution (firmware validation case: 0.066 m on S = 1000 m, cond_xz 2.1e3).
 */
#if FF_REAL_IS_FLOAT
#define FF_PMP_MISS_REL (1.0e-2)
#else
#define FF_PMP_MISS_REL (1.0e-6)
#endif
/** Largest accepted planned miss, absolute part [m] (see FF_PMP_MISS_REL). */
#define FF_PMP_MISS_ABS_M (1.0e-9)
/**
 * Smallest accepted spacecraft mass [kg] (::FF_ERR_MASS_RANGE below it; also used by
 * ff_guidance_init()). A subnormal mass passes "mass > 0" but 1/mass overflows and the
 * clamped commands become Inf/NaN; 1 mg is far below any spacecraft and keeps
 * u_max / mass finite for every u_max up to 1e300 N.
 */
#define FF_PMP_MIN_MASS_KG (1.0e-6)
/** Default step count (the closed-form agreement of docs/pontryagin.md is measured at it). */
#define FF_PMP_DEFAULT_STEPS (2000)
/** Gauss-Legendre nodes per step of the ::FF_PMP_EXACT input integral Bbar (docs/pontryagin.md). */
#define FF_PMP_GL_NODES (4)
/** Reals of a full trajectory buffer: (FF_MAX_STEPS + 1) FF_MAX_SPACECRAFT states. */
#define FF_PMP_TRAJ_MAX_LEN ((FF_MAX_STEPS + 1) * FF_MAX_SPACECRAFT * FF_STATE_DIM)
/** Reals of a full control buffer: FF_MAX_STEPS FF_MAX_SPACECRAFT 3-vectors. */
#define FF_PMP_CONTROL_MAX_LEN (FF_MAX_STEPS * FF_MAX_SPACECRAFT * 3)
/** Value of FfPmpPlan::valid_marker for a plan made by ff_pmp_plan(). */
#define FF_PMP_PLAN_VALID_MARKER (0x0FF9A7E5u)

/** Compile-time bound on the plans solved by one ff_pmp_plan_avoid() call (all continuation steps together). */
#define FF_PMP_AVOID_MAX_ITER 64
/** Compile-time bound on the weight-continuation steps of ::FF_PMP_AVOID_AUTO. */
#define FF_PMP_AUTO_MAX_STEPS 24
/** ::FF_PMP_AVOID_AUTO raises delta0 once the residual is below this times tol_rel rho_min. */
#define FF_PMP_AUTO_TOL_FACTOR (10.0)
/** Reals of a full reference-trajectory buffer: (FF_MAX_STEPS + 1) FF_MAX_SPACECRAFT positions (x, y, z). */
#define FF_PMP_REF_MAX_LEN ((FF_MAX_STEPS + 1) * FF_MAX_SPACECRAFT * 3)
/**
 * Below rho_ij < FF_PMP_COINCIDENT_REL rho_min the pair is treated as coincident:
 * the separation direction (r_i - r_j)/rho_ij is replaced by +x_D (along-track)
 * for the lower-indexed spacecraft i < j (and -x_D for j), so no division by a
 * vanishing distance happens; the penalty gradient 2 delta0 (rho_ij - rho_min)
 * is bounded by 2 delta0 rho_min anyway.
 */
#define FF_PMP_COINCIDENT_REL (1.0e-9)

/** Discretization of the state and costate equations (sec. 3.5). */
typedef enum {
    /**
     * Abar = Phi(theta_k+1, theta_k) (closed form), Bbar from the exact input
     * integral over the step with the control held constant (Gauss-Legendre,
     * ::FF_PMP_GL_NODES nodes), Cbar = Abar(k+1)^-T (discrete optimality).
     * Lambda(k) is then the costate at theta_k+1. Default.
     */
    FF_PMP_EXACT = 0,
    /** The paper's Abar = I + dtheta A(theta_k), Bbar = dtheta B^Lambda(theta_k), Cbar = I - dtheta A^T (first order). */
    FF_PMP_EULER = 1
} FfPmpDiscretization;

/**
 * @brief A planning problem. Fill with ff_pmp_problem_init(), then set the
 *        fields; plain arrays only (CFFI-friendly).
 */
typedef struct {
    int num_spacecraft;                 /**< N, 1..FF_MAX_SPACECRAFT */
    int steps;                          /**< n, FF_PMP_MIN_STEPS..FF_MAX_STEPS */
    FfPmpDiscretization discretization; /**< ::FF_PMP_EXACT (default) or ::FF_PMP_EULER */
    ff_real theta1_rad;                 /**< start true anomaly theta1 [rad] (unwrapped) */
    ff_real theta2_rad;                 /**< end true anomaly theta2 > theta1 [rad], span <= FF_MAX_SPAN_REV rev */
    /** a: initial states at theta1, LVLH_D, [x, x', z, z', y, y'] in m and m/rad, 6 per spacecraft */
    ff_real initial_lvlhd_dth[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    /** b: target states at theta2, same frame, units and layout */
    ff_real target_lvlhd_dth[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real mass_kg[FF_MAX_SPACECRAFT]; /**< spacecraft masses [kg], >= FF_PMP_MIN_MASS_KG (eq. 9 forces -> accelerations) */
    ff_real u_min_n;                    /**< per-axis dead band of eq. (9) [N], >= 0 */
    ff_real u_max_n;                    /**< per-axis saturation of eq. (9) [N], >= u_min_n */
} FfPmpProblem;

/** @brief Optional outputs of ff_pmp_plan(); any pointer may be NULL (not written). */
typedef struct {
    ff_real *traj_lvlhd_dth;  /**< planned states X(k) (eq. 17), LVLH_D, m and m/rad, (n+1) N x 6 */
    int traj_capacity;        /**< reals available at traj_lvlhd_dth (>= 6 N (n+1) when not NULL) */
    ff_real *u_lvlhd_mps2;    /**< optimal accelerations U(k) (eq. 13), LVLH_D (x, y, z) [m/s^2], n N x 3 */
    int u_capacity;           /**< reals available at u_lvlhd_mps2 (>= 3 N n when not NULL) */
    ff_real *u_clamped_lvlhd_mps2; /**< U(k) clamped per axis by eq. (9) (force limits / mass) [m/s^2], n N x 3 */
    int u_clamped_capacity;   /**< reals available at u_clamped_lvlhd_mps2 (>= 3 N n when not NULL) */
} FfPmpOutputs;

/** @brief A plan. Filled only by ff_pmp_plan(); read its fields, never write them. */
typedef struct {
    int num_spacecraft;                 /**< N */
    int steps;                          /**< n */
    FfPmpDiscretization discretization; /**< discretization used */
    ff_real theta1_rad;                 /**< theta1 [rad] */
    ff_real theta2_rad;                 /**< theta2 [rad] */
    ff_real dtheta_rad;                 /**< step (theta2 - theta1)/n [rad] */
    /** Lambda(0) solving eq. (19), per spacecraft in state order, in the paper's units:
     *  velocity costates [m/s^4] (U_j = -1/2 theta_dot^-2 lambda_2j, eq. 13), position
     *  costates [m/(s^4 rad)]. With ::FF_PMP_EXACT it is the costate at theta1 + dtheta. */
    ff_real lambda0[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real cost_energy;                /**< sum_k dtheta sum_j U_j(k)^2 (J_energy of eq. 10) [m^2/s^4 rad] */
    ff_real miss_pos_m;                 /**< max over spacecraft of |X_pos(n) - b_pos| of the planned trajectory [m] */
    ff_real miss_vel_m_rad;             /**< same for the d/dtheta velocities [m/rad] */
    ff_real cond_xz;                    /**< condition estimate of the equilibrated in-plane Q(n-1) block */
    ff_real cond_y;                     /**< condition estimate of the equilibrated out-of-plane Q(n-1) block */
    ff_real max_accel_mps2;             /**< largest |U_j(k)| of the unclamped plan [m/s^2] */
    ff_real clamped_fraction;           /**< fraction of the 3 N n axis commands changed by eq. (9) */
    int clamped_count;                  /**< number of axis commands changed by eq. (9) */
    unsigned int valid_marker;          /**< FF_PMP_PLAN_VALID_MARKER once planned */
} FfPmpPlan;

/** Collision-avoidance mode of ff_pmp_plan_avoid() (eq. 10). */
typedef enum {
    /** no penalty: the energy-optimal plan of ff_pmp_plan() (bit for bit), plus the closest-approach report */
    FF_PMP_AVOID_OFF = 0,
    /** fixed weight delta0, damped fixed-point iteration on the reference trajectory */
    FF_PMP_AVOID_FIXED = 1,
    /** automatic weight: bounded geometric continuation of delta0 from its start value: the damped
     *  iteration runs at each weight until its residual is below FF_PMP_AUTO_TOL_FACTOR tol_rel
     *  rho_min, then delta0 *= auto_growth; it stops as soon as a plan with a residual below that
     *  looser bound has a closest approach >= auto_fraction rho_min (::FfPmpAvoidReport::auto_reached
     *  = 1; that plan is returned, converged to tol_rel or not), or when the iteration budget, ::FF_PMP_AUTO_MAX_STEPS weights, or an
     *  end-point violation ends it (auto_reached = 0) */
    FF_PMP_AVOID_AUTO = 2,
    /** one plan with D(k) evaluated on the caller's reference in ::FfPmpAvoidWork::ref_pos_lvlhd_m
     *  (no iteration, reference left unchanged): for tests and for callers with their own reference */
    FF_PMP_AVOID_REFERENCE = 3
} FfPmpAvoidMode;

/**
 * @brief Collision-avoidance settings (eq. 10). Fill with ff_pmp_avoidance_init().
 *
 * Penalty: J_avoidance = integral over [theta1, theta2] of sum over pairs i < j of
 * delta_ij (rho_ij - rho_min)^2 dtheta, delta_ij = delta0 when rho_ij < rho_min, else 0
 * (discretised as dtheta sum over the interior nodes k = 1..n-1; the end nodes are fixed).
 * Its gradient gives the affine costate term D(k) = -dL/dX (eq. 11), which depends on the
 * trajectory: it is evaluated on a reference trajectory r_m (positions at the nodes), the
 * plan X_m is solved with that D, and the reference is relaxed,
 *     r_m+1 = r_m + omega_m (X_m - r_m),
 * until max_k,i |X_m(k) - r_m(k)| <= tol_rel rho_min. r_1 is the avoidance-free plan, or
 * with warm_start the caller's reference (a good guess, such as the previous replan's
 * reference, saves most of the iterations: docs/pontryagin.md).
 * With adapt_relaxation, omega is halved (down to relaxation / 1024) after any iteration
 * whose residual did not decrease. omega = 1 without adaptation is the paper's plain
 * update, which falls into a two-plan oscillation for useful weights (errata).
 */
typedef struct {
    FfPmpAvoidMode mode;      /**< ::FF_PMP_AVOID_OFF (default) .. ::FF_PMP_AVOID_REFERENCE */
    ff_real rho_min_m;        /**< rho_min [m], > 0 (distance below which the penalty acts) */
    ff_real delta0;           /**< weight delta0 [1/s^4] (U in m/s^2, rho in m), >= 0; in
                                   ::FF_PMP_AVOID_AUTO the start weight, > 0. A scale-free start
                                   is ff_pmp_avoidance_unit_weight() (delta0 Gamma^8 = 1). */
    ff_real relaxation;       /**< omega_1 of the damped update, in (0, 1]; default 0.5 */
    int adapt_relaxation;     /**< 1: halve omega when the residual does not decrease (default); 0: fixed omega */
    int warm_start;           /**< ::FF_PMP_AVOID_FIXED / ::FF_PMP_AVOID_AUTO: 0 (default): r_1 is the
                                   avoidance-free plan; 1: r_1 is the caller's reference in
                                   ::FfPmpAvoidWork::ref_pos_lvlhd_m (positions at this problem's
                                   nodes, e.g. the previous replan's, resampled), which must be finite.
                                   The free plan is still computed (unprotected_closest_m; with no pair
                                   inside rho_min it is returned as without warm start). Other values:
                                   ::FF_ERR_BAD_MODE */
    int max_iterations;       /**< plans solved after the avoidance-free one, over all continuation
                                   steps, 1..::FF_PMP_AVOID_MAX_ITER; default FF_PMP_AVOID_MAX_ITER */
    ff_real tol_rel;          /**< convergence when the residual <= tol_rel rho_min; > 0, default 1e-3 */
    ff_real auto_growth;      /**< ::FF_PMP_AVOID_AUTO: delta0 multiplied by this per step, > 1; default 4 */
    ff_real auto_fraction;    /**< ::FF_PMP_AVOID_AUTO: success when the closest approach >= this times
                                   rho_min, in (0, 1]; default 0.9 */
} FfPmpAvoidance;

/**
 * @brief Caller-owned reference trajectory of the avoidance iteration, sized by
 *        compile-time constants: FF_PMP_REF_MAX_LEN reals = (FF_MAX_STEPS + 1) x
 *        FF_MAX_SPACECRAFT x 3 (1 573 056 bytes in double at the default 8192 / 8).
 *
 * Position (x, y, z) in LVLH_D [m] of spacecraft i at node k (theta_k) at offset
 * 3 (k N + i), k = 0..n. Input only in ::FF_PMP_AVOID_REFERENCE mode; otherwise
 * scratch that holds, on return, the last relaxed reference (contents meaningless on error).
 */
typedef struct {
    ff_real ref_pos_lvlhd_m[FF_PMP_REF_MAX_LEN]; /**< reference positions, LVLH_D (x, y, z) [m] */
} FfPmpAvoidWork;

/** @brief What ff_pmp_plan_avoid() did, and the closest approach of the returned plan. */
typedef struct {
    FfPmpAvoidMode mode;         /**< mode used */
    int converged;               /**< 1 if the last damped iteration met tol_rel (1 when no penalty was active) */
    int iterations;              /**< plans solved after the avoidance-free one, all continuation steps */
    int auto_steps;              /**< ::FF_PMP_AVOID_AUTO: weights tried (>= 1); else 0 or 1 */
    int auto_reached;            /**< ::FF_PMP_AVOID_AUTO: 1 if the returned plan's closest_m >=
                                      auto_fraction rho_min with a residual <= FF_PMP_AUTO_TOL_FACTOR
                                      tol_rel rho_min, else 0 (other modes: 0) */
    int endpoint_violation;      /**< 1 if a pair is closer than rho_min at theta1 or theta2 (fixed by
                                      the problem: no weight can help) */
    ff_real residual_m;          /**< last max_k,i |X_m(k) - r_m(k)| [m] (0 if no iteration) */
    ff_real relaxation_final;    /**< omega of the last update */
    ff_real delta0_used;         /**< weight of the returned plan [1/s^4] (0 in ::FF_PMP_AVOID_OFF) */
    ff_real cost_avoidance;      /**< dtheta sum_k=1..n-1 sum_pairs delta_ij (rho_ij - rho_min)^2 on the
                                      returned plan [m^2/(s^4 rad)] */
    ff_real closest_m;           /**< closest approach of the returned plan over the nodes k = 0..n [m]
                                      (planned, linear model); 0 with N = 1 */
    int closest_i;               /**< its pair, 0-based, closest_i < closest_j (-1 with N = 1) */
    int closest_j;               /**< second spacecraft of the pair (-1 with N = 1) */
    int closest_step;            /**< node k of the closest approach, 0..n (-1 with N = 1) */
    ff_real closest_theta_rad;   /**< theta_k of the closest approach [rad] */
    ff_real unprotected_closest_m; /**< closest approach of the avoidance-free plan [m] (mode
                                      ::FF_PMP_AVOID_REFERENCE: of the given reference) */
} FfPmpAvoidReport;

/**
 * @brief Caller-owned scratch of ff_pmp_plan(), sized by compile-time
 *        constants; no initialisation needed, contents meaningless between calls.
 */
typedef struct {
    ff_real lu[FF_MAT4_LEN];    /**< LU factors of one equilibrated Q block */
    ff_real q_eq[FF_MAT4_LEN];  /**< equilibrated Q block */
    ff_real rhs[FF_LVLH_XZ_DIM];  /**< equilibrated right-hand side */
    ff_real y[FF_LVLH_XZ_DIM];    /**< solution of the equilibrated system */
    ff_real tmp[FF_LVLH_XZ_DIM];  /**< scratch vector */
    ff_real tmp2[FF_LVLH_XZ_DIM]; /**< scratch vector */
    int perm[FF_LVLH_XZ_DIM];     /**< row permutation */
} FfPmpWork;

/**
 * @brief Fill a problem with defaults: N = 1, n = ::FF_PMP_DEFAULT_STEPS,
 *        ::FF_PMP_EXACT, theta1 = theta2 = 0 (to be set), zero states, masses
 *        1 kg, u_min = 0 N, u_max = 1e30 N (no clamping).
 * @param[out] problem problem to fill
 * @return ::FF_OK or ::FF_ERR_NULL_POINTER.
 */
FfStatus ff_pmp_problem_init(FfPmpProblem *problem);

/**
 * @brief Plan the energy-optimal manoeuvre of every spacecraft (eqs. 13-19).
 *
 * Two passes over the steps, each O(n) on the shared 4x4/2x2 blocks plus
 * O(n N) on the spacecraft vectors: the first accumulates P(n-1), Q(n-1)
 * (eqs. 15-18) and solves eq. (19) per spacecraft and block (row and column
 * equilibration, then ff_lu_solve); the second propagates Lambda(k), the
 * controls of eq. (13) and X(k) (eq. 17), clamps them by eq. (9)
 * (ff_clamp_thrust, per axis, forces / mass) and writes the requested outputs.
 * @param[in]  orbit   initialised reference orbit
 * @param[in]  problem problem (see ::FfPmpProblem for each field's range)
 * @param[in,out] work scratch
 * @param[out] plan    the plan; zeroed (valid_marker 0) on error
 * @param[in,out] outputs optional buffers (may be NULL). On error every non-NULL
 *                 buffer is zeroed over its first min(capacity, maximum length)
 *                 reals (a negative capacity zeroes nothing)
 * @return ::FF_OK;
 *         ::FF_ERR_NULL_POINTER orbit, problem, work or plan NULL;
 *         ::FF_ERR_NOT_INITIALISED orbit not initialised;
 *         ::FF_ERR_SPACECRAFT_RANGE N outside [1, FF_MAX_SPACECRAFT];
 *         ::FF_ERR_STEPS_RANGE n outside [FF_PMP_MIN_STEPS, FF_MAX_STEPS];
 *         ::FF_ERR_BAD_MODE unknown discretization;
 *         ::FF_ERR_NOT_FINITE NaN/Inf in an angle, state, mass or limit, or in the result
 *         (cost, miss, a planned state or a clamped command u_clamped overflows);
 *         ::FF_ERR_OUT_OF_RANGE |theta| > FF_MAX_ABS_ANGLE_RAD;
 *         ::FF_ERR_ANGLE_ORDER theta2 <= theta1;
 *         ::FF_ERR_SPAN_RANGE theta2 - theta1 > FF_MAX_SPAN_REV revolutions;
 *         ::FF_ERR_MASS_RANGE a mass < FF_PMP_MIN_MASS_KG (1e-6 kg; zero, negative or subnormal);
 *         ::FF_ERR_THRUST_LIMITS u_min < 0 or u_min > u_max;
 *         ::FF_ERR_BUFFER_SIZE a non-NULL output buffer with too small a capacity;
 *         ::FF_ERR_SINGULAR / ::FF_ERR_ILL_CONDITIONED Q(n-1) cannot be trusted, or
 *         (::FF_ERR_ILL_CONDITIONED) the planned X(n) misses b by more than
 *         FF_PMP_MISS_REL S + FF_PMP_MISS_ABS_M (plan zeroed).
 */
FfStatus ff_pmp_plan(const FfOrbit *orbit, const FfPmpProblem *problem, FfPmpWork *work,
                     FfPmpPlan *plan, FfPmpOutputs *outputs);

/**
 * @brief Fill avoidance settings with defaults: ::FF_PMP_AVOID_OFF, rho_min 50 m,
 *        delta0 0, relaxation 0.5 adaptive, FF_PMP_AVOID_MAX_ITER iterations, tol_rel 1e-3, auto
 *        growth 4 and fraction 0.9, no warm start.
 * @return ::FF_OK or ::FF_ERR_NULL_POINTER.
 */
FfStatus ff_pmp_avoidance_init(FfPmpAvoidance *avoid);

/**
 * @brief The scale-free weight delta0 = Gamma^-8 = (n^2 / (1 - e^2)^3)^4 [1/s^4] of an
 *        orbit: with it the penalty has unit weight in the planner's internal scaling
 *        (positions and d^2/dtheta^2 accelerations both in metres). A useful start of
 *        ::FF_PMP_AVOID_AUTO for manoeuvres of a fraction of a revolution.
 * @param[out] delta0 the weight [1/s^4]; 0 on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED.
 */
FfStatus ff_pmp_avoidance_unit_weight(const FfOrbit *orbit, ff_real *delta0);

/**
 * @brief Plan with collision avoidance (eqs. 10-19 with D(k)): damped fixed-point
 *        iteration on the reference trajectory, optional weight continuation.
 *
 * Every plan of the iteration solves eq. (19) with its own S(n-1), so each one meets
 * the targets whatever the convergence; the returned plan is the last one solved.
 * Q, P, N (and the eq. 19 matrices) are computed once; each iteration is one O(n N^2)
 * sweep that runs the plan with D from r_m (V, Lambda, U, X), relaxes the reference in
 * place, and accumulates S(n-1) of the next reference (D is evaluated per node on the
 * N(N-1)/2 pairs; S and V themselves are O(n N)). Worst case: 2 + max_iterations sweeps.
 * Non-convergence and an unreached auto target are reported in @p report
 * (converged = 0, auto_reached = 0), not by the status: the plan is still valid
 * (meets its targets) and usable.
 *
 * Exact mode (docs/pontryagin.md): Lambda(k) = Cbar(k-1) (Lambda(k-1) + dtheta D(r(k)));
 * euler mode (the paper's eq. 16): Lambda(k) = Cbar(k-1) Lambda(k-1) + dtheta D(r(k-1)).
 * D(k) for spacecraft i: sum over j with rho_ij < rho_min of
 * 2 delta0 (rho_min - rho_ij) (r_i - r_j)/rho_ij on its position costates (::FF_PMP_COINCIDENT_REL).
 *
 * @param[in]  orbit    initialised reference orbit
 * @param[in]  problem  problem (as ff_pmp_plan())
 * @param[in]  avoid    avoidance settings
 * @param[in,out] work  scratch (as ff_pmp_plan())
 * @param[in,out] avoid_work reference trajectory; may be NULL only with ::FF_PMP_AVOID_OFF
 * @param[out] plan     the plan; zeroed on error
 * @param[out] report   what happened; zeroed on error (closest_i/j/step then 0)
 * @param[in,out] outputs optional buffers, as ff_pmp_plan() (the returned plan's values)
 * The settings are validated in every mode, ::FF_PMP_AVOID_OFF included (it uses none of
 * them); delta0 > 0 and the continuation settings only in ::FF_PMP_AVOID_AUTO.
 * @return the statuses of ff_pmp_plan(), and
 *         ::FF_ERR_NULL_POINTER avoid or report NULL, or avoid_work NULL with a penalty;
 *         ::FF_ERR_BAD_MODE unknown avoidance mode, or warm_start not 0 or 1;
 *         ::FF_ERR_NOT_FINITE NaN/Inf in a setting or in the given reference (mode
 *         ::FF_PMP_AVOID_REFERENCE, or warm_start = 1 in ::FF_PMP_AVOID_FIXED / ::FF_PMP_AVOID_AUTO);
 *         ::FF_ERR_RHO_MIN_RANGE rho_min <= 0;
 *         ::FF_ERR_WEIGHT_RANGE delta0 < 0, or delta0 <= 0 in ::FF_PMP_AVOID_AUTO;
 *         ::FF_ERR_RELAXATION_RANGE relaxation outside (0, 1];
 *         ::FF_ERR_ITERATIONS_RANGE max_iterations outside [1, FF_PMP_AVOID_MAX_ITER];
 *         ::FF_ERR_TOLERANCE_RANGE tol_rel <= 0;
 *         ::FF_ERR_CONTINUATION_RANGE (auto mode) growth <= 1 or fraction outside (0, 1].
 */
FfStatus ff_pmp_plan_avoid(const FfOrbit *orbit, const FfPmpProblem *problem,
                           const FfPmpAvoidance *avoid, FfPmpWork *work,
                           FfPmpAvoidWork *avoid_work, FfPmpPlan *plan, FfPmpAvoidReport *report,
                           FfPmpOutputs *outputs);

/**
 * @brief Resample an avoidance reference onto a later grid with the same end, in place (the
 *        warm start of a replan: ::FfPmpAvoidance::warm_start).
 *
 * The positions (x, y, z) LVLH_D [m] at the nodes theta_k = theta_old + (theta2 - theta_old)
 * k / steps_old, k = 0..steps_old (the grid of ff_pmp_plan_avoid()), become positions at the
 * nodes of [theta_new, theta2] with steps_new steps, by linear interpolation in theta (the last
 * node copied). One forward pass: with theta_new >= theta_old and steps_new <= steps_old, new
 * node k lies at or after old node k, so only unwritten nodes are read.
 * @param[in,out] work reference, (steps_old + 1) N 3 reals in, (steps_new + 1) N 3 out
 * @param[in] num_spacecraft N
 * @param[in] theta_old_rad start of the old grid [rad]
 * @param[in] steps_old     steps of the old grid
 * @param[in] theta_new_rad start of the new grid [rad], theta_old_rad <= theta_new_rad < theta2_rad
 * @param[in] steps_new     steps of the new grid, FF_PMP_MIN_STEPS..steps_old
 * @param[in] theta2_rad    common end [rad]
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_FINITE (an angle, or the old reference);
 *         ::FF_ERR_SPACECRAFT_RANGE; ::FF_ERR_STEPS_RANGE (steps_old outside
 *         [FF_PMP_MIN_STEPS, FF_MAX_STEPS], steps_new outside [FF_PMP_MIN_STEPS, steps_old]);
 *         ::FF_ERR_ANGLE_ORDER (theta_new_rad < theta_old_rad or theta2_rad <= theta_new_rad).
 *         On error the reference is left unchanged.
 */
FfStatus ff_pmp_resample_reference(FfPmpAvoidWork *work, int num_spacecraft, ff_real theta_old_rad,
                                   int steps_old, ff_real theta_new_rad, int steps_new,
                                   ff_real theta2_rad);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_PONTRYAGIN_H */
