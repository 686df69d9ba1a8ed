/**
 * @file ff_guidance.h
 * @brief On-board closed-loop guidance object (Dumitriu, Lima & Udrea 2005,
 *        sec. 3.5 and 4): the Pontryagin planner of ff_pontryagin.h, replanned
 *        from the current estimated relative states on a schedule, and asked for
 *        the clamped command (eq. 9) at any time in between.
 *
 * Life cycle: ff_guidance_config_init() fills a configuration with the paper's
 * schedule; the caller sets the window, spacecraft, targets, limits and
 * avoidance; ff_guidance_init() validates it once. Then, every control cycle,
 * ff_guidance_step_lvlhd_dt() takes the time since perigee t [s] and the
 * estimated states, replans when a scheduled instant has been reached, and
 * returns the command at t. ff_guidance_replan_lvlhd_dt() forces a replan;
 * ff_guidance_command_lvlhd() only reads the stored plan.
 *
 * Frames and units. States in and targets: LVLH_D (ff_lvlh.h: x along-track,
 * y = -angular momentum, z nadir) with **d/dt** velocities, the natural output of
 * a navigation filter, ordered [x, dx/dt, z, dz/dt, y, dy/dt] in m and m/s,
 * spacecraft i at offset 6 i (converted inside with ff_lvlh_state_dt_to_dth()).
 * Commands out: clamped accelerations (u_x, u_y, u_z) in LVLH_D [m/s^2],
 * spacecraft i at offset 3 i (force = mass x acceleration: eq. 9 clamps the
 * force per axis to [u_min, u_max] N, then divides by the mass).
 *
 * Schedule (paper: every 400 s, then every 70 s in the last 30 min). The replan
 * instants are the union of the coarse grid t1 + k replan_every_s (k >= 0) before
 * t_f = t2 - final_window_s and the fine grid t_f + m final_replan_every_s
 * (m >= 0) before t2, minus the instants with less than min_replan_window_s left
 * before t2. A replan is due at a call with t >= the first instant after the
 * last replan (or when there is no plan yet); the next instant is then the first
 * one strictly after t, so a late call never causes a burst of replans
 * (ff_guidance_replan_due() is that rule, exported for other implementations of the loop).
 *
 * Replan window and steps: a replan at t plans over [theta(t), theta2] with
 * n = ceil(steps (theta2 - theta(t)) / (theta2 - theta1)) steps, at least
 * ::FF_GUIDANCE_MIN_STEPS and at most steps: the true-anomaly step stays that of
 * the full-window plan, so late replans are cheap (ff_guidance_replan_steps() is that rule).
 *
 * Warm start (config.warm_start = 1, the default): after a successful replan with a
 * penalty (::FF_PMP_AVOID_FIXED or ::FF_PMP_AVOID_AUTO), the avoidance reference of
 * that plan (positions at its nodes, in avoid_work) is kept; the next replan, if it
 * starts at or after the stored plan's start with no more steps, resamples it onto its
 * own nodes (linear in theta, in place, one pass) and passes it to ff_pmp_plan_avoid()
 * with avoidance.warm_start = 1, so the damped iteration starts next to its fixed point
 * instead of at the avoidance-free plan. In ::FF_PMP_AVOID_AUTO the continuation also
 * resumes at the weight the stored plan ended with (delta0_used) when that is above the
 * configured start, so the weight of later replans never drops below it. Otherwise (first replan, a failed one, an
 * earlier start) the replan starts cold. `warm_replans` counts the warm ones.
 *
 * Bounded work: a replan is one ff_pmp_plan_avoid() (at most 3 +
 * avoidance.max_iterations sweeps of n steps, plus the O(n N) resampling); a command is
 * one Kepler solve (bounded Newton) and a table look-up.
 *
 * Memory: everything lives in the caller-owned ::FfGuidance, sized by
 * FF_MAX_STEPS and FF_MAX_SPACECRAFT: the stored clamped controls
 * (FF_PMP_CONTROL_MAX_LEN reals) and the avoidance reference (FF_PMP_REF_MAX_LEN
 * reals) dominate: about 3.15 MB in double at the default 8192 steps / 8
 * spacecraft (exact figure: sizeof(FfGuidance), printed by tests/c/test_guidance.c
 * and given in docs/pontryagin.md). Not re-entrant on one object; distinct objects
 * are independent (no globals). Plain arrays and enums only (CFFI-friendly).
 */
#ifndef FFCORE_FF_GUIDANCE_H
#define FFCORE_FF_GUIDANCE_H

#include "ffcore/ff_pontryagin.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Fewest steps of a replan (>= FF_PMP_MIN_STEPS), whatever the remaining window. */
#define FF_GUIDANCE_MIN_STEPS (16)
/** Value of FfGuidance::valid_marker once ff_guidance_init() succeeded. */
#define FF_GUIDANCE_VALID_MARKER (0x0FF6D1CEu)
/** Reals of a command vector: 3 per spacecraft slot. */
#define FF_GUIDANCE_CMD_LEN (FF_MAX_SPACECRAFT * 3)

/** @brief Guidance configuration: fill with ff_guidance_config_init(), then set the fields. */
typedef struct {
    ff_real t1_s;                       /**< start of the manoeuvre window, time since perigee [s] */
    ff_real t2_s;                       /**< end of the window (targets reached) [s], > t1_s, span <= FF_MAX_SPAN_REV rev */
    int num_spacecraft;                 /**< N, 1..FF_MAX_SPACECRAFT */
    int steps;                          /**< steps of a plan over the full window [t1, t2], FF_GUIDANCE_MIN_STEPS..FF_MAX_STEPS */
    FfPmpDiscretization discretization; /**< ::FF_PMP_EXACT (default) or ::FF_PMP_EULER */
    /** targets at t2: LVLH_D [x, dx/dt, z, dz/dt, y, dy/dt] in m and m/s, 6 per spacecraft */
    ff_real target_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real mass_kg[FF_MAX_SPACECRAFT]; /**< masses [kg], >= FF_PMP_MIN_MASS_KG */
    ff_real u_min_n;                    /**< per-axis dead band of eq. (9) [N], >= 0 */
    ff_real u_max_n;                    /**< per-axis saturation of eq. (9) [N], >= u_min_n */
    FfPmpAvoidance avoidance;           /**< collision avoidance of every replan (ff_pmp_plan_avoid()) */
    ff_real replan_every_s;             /**< coarse replan period [s], > 0 (paper: 400) */
    ff_real final_replan_every_s;       /**< fine replan period in the final window [s], > 0 (paper: 70) */
    ff_real final_window_s;             /**< length of the final window before t2 [s], >= 0 (paper: 1800) */
    ff_real min_replan_window_s;        /**< no replan with less than this left before t2 [s], > 0 (default 10) */
    int warm_start;                     /**< 1 (default): with a penalty, start each replan's avoidance
                                             iteration from the previous replan's reference, resampled
                                             onto the new nodes (see the file comment); 0: from the
                                             replan's avoidance-free plan. Other values: ::FF_ERR_BAD_MODE.
                                             (avoidance.warm_start is set per replan by the guidance.) */
} FfGuidanceConfig;

/**
 * @brief The guidance object. Caller-owned (large: keep it static or in a
 *        dedicated memory section); filled by ff_guidance_init(); read its fields,
 *        never write them.
 */
typedef struct {
    FfGuidanceConfig config;            /**< validated copy of the configuration */
    FfOrbit orbit;                      /**< reference orbit */
    ff_real theta1_rad;                 /**< theta(t1) [rad], unwrapped */
    ff_real theta2_rad;                 /**< theta(t2) [rad], unwrapped */
    ff_real dtheta_nominal_rad;         /**< (theta2 - theta1) / steps: step size kept by replans [rad] */
    int have_plan;                      /**< 1 once a replan succeeded */
    int replans;                        /**< successful replans */
    int failed_replans;                 /**< replans that returned an error: an argument error
                                             (NaN, t out of range) keeps the stored plan; a planner
                                             error discards it (have_plan = 0, zero commands
                                             until a replan succeeds); see
                                             ff_guidance_replan_lvlhd_dt */
    FfStatus last_replan_status;        /**< status of the last replan attempt (::FF_OK before any) */
    int warm_replans;                   /**< successful replans whose avoidance iteration was warm-started */
    int last_replan_warm;               /**< 1 if the last replan attempt was warm-started */
    ff_real plan_t_s;                   /**< time of the stored plan's start [s] */
    ff_real plan_theta_rad;             /**< theta at the stored plan's start [rad] */
    ff_real next_replan_s;              /**< next scheduled replan instant [s] (t2 when none is left) */
    FfPmpProblem problem;               /**< problem of the stored plan (initial states at plan_theta_rad) */
    FfPmpPlan plan;                     /**< the stored plan (grid: plan.theta1_rad, plan.dtheta_rad, plan.steps) */
    FfPmpAvoidReport report;            /**< avoidance report of the stored plan */
    unsigned int valid_marker;          /**< ::FF_GUIDANCE_VALID_MARKER once initialised */
    FfPmpWork work;                     /**< planner scratch */
    FfPmpAvoidWork avoid_work;          /**< avoidance reference trajectory (FF_PMP_REF_MAX_LEN reals) */
    /** clamped accelerations of the stored plan, LVLH_D (x, y, z) [m/s^2], vector (k, i) at 3 (k N + i) */
    ff_real u_clamped_lvlhd_mps2[FF_PMP_CONTROL_MAX_LEN];
} FfGuidance;

/**
 * @brief Defaults: window 0..0 (to be set), N = 1, steps FF_PMP_DEFAULT_STEPS,
 *        ::FF_PMP_EXACT, zero targets, masses 1 kg, u_min 0 N, u_max 1e30 N,
 *        avoidance as ff_pmp_avoidance_init() (off), the paper's schedule 400 s /
 *        70 s / 1800 s, min_replan_window_s 10 s, warm start on.
 * @return ::FF_OK or ::FF_ERR_NULL_POINTER.
 */
FfStatus ff_guidance_config_init(FfGuidanceConfig *config);

/**
 * @brief Validate a configuration and initialise the object (no plan yet; the first
 *        ff_guidance_step_lvlhd_dt() plans). Work: two Kepler solves.
 * @param[out] guidance object; on error valid_marker is 0 and the scalar state zeroed
 *             (the large buffers are not touched)
 * @param[in]  orbit    initialised reference orbit
 * @param[in]  config   configuration
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED (orbit);
 *         ::FF_ERR_NOT_FINITE (any real field); ::FF_ERR_SPACECRAFT_RANGE;
 *         ::FF_ERR_STEPS_RANGE (steps outside [FF_GUIDANCE_MIN_STEPS, FF_MAX_STEPS]);
 *         ::FF_ERR_BAD_MODE (discretization or avoidance mode, warm_start not 0 or 1);
 *         ::FF_ERR_ANGLE_ORDER (t2 <= t1); ::FF_ERR_SPAN_RANGE; ::FF_ERR_OUT_OF_RANGE
 *         (|theta| too large); ::FF_ERR_MASS_RANGE (a mass < FF_PMP_MIN_MASS_KG); ::FF_ERR_THRUST_LIMITS;
 *         ::FF_ERR_SCHEDULE_RANGE (a period <= 0, final_window_s < 0 or
 *         min_replan_window_s <= 0 or >= t2 - t1); the avoidance statuses of
 *         ff_pmp_plan_avoid() (::FF_ERR_RHO_MIN_RANGE ... ::FF_ERR_CONTINUATION_RANGE).
 */
FfStatus ff_guidance_init(FfGuidance *guidance, const FfOrbit *orbit,
                          const FfGuidanceConfig *config);

/**
 * @brief Replan now from estimated states at t over [theta(t), theta2] (scaled steps,
 *        see the file comment), and set the next scheduled instant to the first one
 *        after t.
 * @param[in,out] guidance initialised object
 * @param[in]  t_s     time since perigee [s], t1 <= t <= t2 - min_replan_window_s
 * @param[in]  states_lvlhd_dt estimated states at t, LVLH_D [x, dx/dt, z, dz/dt, y, dy/dt]
 *                     (m, m/s), 6 per spacecraft (N used)
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_OUT_OF_RANGE (t outside that interval); the statuses of
 *         ff_pmp_plan_avoid() (e.g. ::FF_ERR_ILL_CONDITIONED). An argument error (NULL,
 *         NaN, t out of range) leaves the stored plan unchanged; a planner error discards
 *         it (the stored controls are overwritten, have_plan = 0, commands then zero until
 *         a replan succeeds: no stale plan is flown). failed_replans counts both.
 */
FfStatus ff_guidance_replan_lvlhd_dt(FfGuidance *guidance, ff_real t_s,
                                     const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM]);

/**
 * @brief One guidance cycle: replan from the estimated states if a replan is due
 *        (or there is no plan yet) and at least min_replan_window_s remains, then
 *        return the clamped command at t (as ff_guidance_command_lvlhd()).
 * @param[in,out] guidance initialised object
 * @param[in]  t_s     time since perigee [s], >= t1
 * @param[in]  states_lvlhd_dt estimated states at t (as ff_guidance_replan_lvlhd_dt());
 *                     read only when a replan happens
 * @param[out] cmd_lvlhd_mps2 clamped accelerations (u_x, u_y, u_z) LVLH_D [m/s^2], 3 per
 *                     spacecraft, unused slots 0; zeroed from t2 on and on any error
 *                     (including a failed replan; while no plan exists every call with
 *                     enough window left retries the replan)
 * @param[out] replanned 1 if a replan succeeded in this call, else 0 (may be NULL)
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED (object, or no plan
 *         and none possible); ::FF_ERR_NOT_FINITE; ::FF_ERR_OUT_OF_RANGE (t < t1, or t
 *         before the stored plan's start); a failed replan's status.
 */
FfStatus ff_guidance_step_lvlhd_dt(FfGuidance *guidance, ff_real t_s,
                                   const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                                   ff_real cmd_lvlhd_mps2[FF_GUIDANCE_CMD_LEN], int *replanned);

/**
 * @brief The stored plan's clamped command at t: the control of the step
 *        [theta_k, theta_k+1) that contains theta(t), zero from t2 on. No replan.
 * @param[in]  guidance initialised object with a plan
 * @param[in]  t_s      time since perigee [s], >= the stored plan's start
 * @param[out] cmd_lvlhd_mps2 as ff_guidance_step_lvlhd_dt(); zeroed on error
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED (object or no plan);
 *         ::FF_ERR_NOT_FINITE (t NaN/Inf, or a stored command not finite: command zeroed,
 *         never flown); ::FF_ERR_OUT_OF_RANGE (t before the plan's start).
 */
FfStatus ff_guidance_command_lvlhd(const FfGuidance *guidance, ff_real t_s,
                                   ff_real cmd_lvlhd_mps2[FF_GUIDANCE_CMD_LEN]);

/**
 * @brief First scheduled replan instant strictly after t (pure: the schedule only).
 * @param[in]  guidance initialised object
 * @param[in]  t_s      time since perigee [s]
 * @param[out] next_s   the instant [s]; t2 when none is left (0 on error)
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_NOT_INITIALISED; ::FF_ERR_NOT_FINITE.
 */
FfStatus ff_guidance_next_replan_s(const FfGuidance *guidance, ff_real t_s, ff_real *next_s);

/**
 * @brief The replan-due rule of ff_guidance_step_lvlhd_dt() (pure: no object): a replan is
 *        due when there is no plan or t >= the next scheduled instant, and t <= t2 -
 *        min_replan_window_s. The guidance calls the same code with its own have_plan and
 *        next_replan_s; another loop (a test oracle, a campaign with jittered instants) passes
 *        its own.
 * @param[in]  have_plan     1 if a plan is stored, 0 if not
 * @param[in]  t_s           time since perigee [s]
 * @param[in]  next_replan_s next scheduled instant [s] (FfGuidance::next_replan_s, or the
 *                           caller's own)
 * @param[in]  t2_s          end of the window [s]
 * @param[in]  min_replan_window_s no replan with less than this left before t2 [s]
 * @param[out] due           1 if a replan is due, else 0 (0 on error)
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER (due); ::FF_ERR_BAD_MODE (have_plan not 0 or 1);
 *         ::FF_ERR_NOT_FINITE (a time NaN or Inf).
 */
FfStatus ff_guidance_replan_due(int have_plan, ff_real t_s, ff_real next_replan_s, ff_real t2_s,
                                ff_real min_replan_window_s, int *due);

/**
 * @brief The step count of a replan (pure: no object): a replan starting at theta plans over
 *        [theta, theta2] with n = ceil(steps (theta2 - theta) / (theta2 - theta1)) steps,
 *        computed as -floor(-x) in ff_real with no tolerance, then limited to
 *        [::FF_GUIDANCE_MIN_STEPS, steps]. ff_guidance_replan_lvlhd_dt() uses the same code.
 * @param[in]  steps      steps of a plan over the full window (FfGuidanceConfig::steps),
 *                        FF_GUIDANCE_MIN_STEPS..FF_MAX_STEPS
 * @param[in]  theta1_rad theta(t1) [rad] (FfGuidance::theta1_rad), |theta1| <= FF_MAX_ABS_ANGLE_RAD
 * @param[in]  theta2_rad theta(t2) [rad] (FfGuidance::theta2_rad), > theta1, same bound
 * @param[in]  theta_rad  start of the replan [rad], theta1 <= theta <= theta2
 * @param[out] replan_steps the step count (0 on error)
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER (replan_steps); ::FF_ERR_STEPS_RANGE;
 *         ::FF_ERR_NOT_FINITE; ::FF_ERR_OUT_OF_RANGE (|theta1| or |theta2| too large, or theta
 *         outside [theta1, theta2]); ::FF_ERR_ANGLE_ORDER (theta2 <= theta1).
 */
FfStatus ff_guidance_replan_steps(int steps, ff_real theta1_rad, ff_real theta2_rad,
                                  ff_real theta_rad, int *replan_steps);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_GUIDANCE_H */
