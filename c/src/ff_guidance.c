/**
 * @file ff_guidance.c
 * @brief On-board guidance object (ff_guidance.h): replan schedule, replans over
 *        the remaining window with scaled steps (ff_pmp_plan_avoid), clamped
 *        command look-up. No loops over time: the schedule is computed in
 *        closed form (floor), so every call is bounded.
 */
#include <stddef.h>

#include "ffcore/ff_guidance.h"
#include "ff_math.h"
#include "ff_pmp_internal.h"

FfStatus ff_guidance_config_init(FfGuidanceConfig *config)
{
    FfStatus status = FF_OK;
    int i;
    if (config == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        config->t1_s = FF_R(0.0);
        config->t2_s = FF_R(0.0);
        config->num_spacecraft = 1;
        config->steps = FF_PMP_DEFAULT_STEPS;
        config->discretization = FF_PMP_EXACT;
        for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
            config->target_lvlhd_dt[i] = FF_R(0.0);
        }
        for (i = 0; i < FF_MAX_SPACECRAFT; ++i) {
            config->mass_kg[i] = FF_R(1.0);
        }
        config->u_min_n = FF_R(0.0);
        config->u_max_n = FF_R(1.0e30);
        (void)ff_pmp_avoidance_init(&config->avoidance);
        config->replan_every_s = FF_R(400.0);
        config->final_replan_every_s = FF_R(70.0);
        config->final_window_s = FF_R(1800.0);
        config->min_replan_window_s = FF_R(10.0);
        config->warm_start = 1;
    }
    return status;
}

/** Avoidance settings as ff_pmp_plan_avoid() checks them (reference mode not allowed here). */
static FfStatus ff_gd_check_avoid(const FfPmpAvoidance *av)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode m = av->mode;
    if ((m != FF_PMP_AVOID_OFF) && (m != FF_PMP_AVOID_FIXED) && (m != FF_PMP_AVOID_AUTO)) {
        status = FF_ERR_BAD_MODE;
    } else {
        status = ff_pmp_check_avoid_values(av);
    }
    return status;
}

static FfStatus ff_gd_check_config(const FfGuidanceConfig *c)
{
    FfStatus status = FF_OK;
    const int n_sc = c->num_spacecraft;
    int i;
    if ((n_sc < 1) || (n_sc > FF_MAX_SPACECRAFT)) {
        status = FF_ERR_SPACECRAFT_RANGE;
    } else if ((c->steps < FF_GUIDANCE_MIN_STEPS) || (c->steps > FF_MAX_STEPS)) {
        status = FF_ERR_STEPS_RANGE;
    } else if (((c->discretization != FF_PMP_EXACT) && (c->discretization != FF_PMP_EULER)) ||
               ((c->warm_start != 0) && (c->warm_start != 1))) {
        status = FF_ERR_BAD_MODE;
    } else if ((ff_is_finite(c->t1_s) == 0) || (ff_is_finite(c->t2_s) == 0) ||
               (ff_all_finite(c->target_lvlhd_dt, n_sc * FF_STATE_DIM) == 0) ||
               (ff_all_finite(c->mass_kg, n_sc) == 0) || (ff_is_finite(c->u_min_n) == 0) ||
               (ff_is_finite(c->u_max_n) == 0) || (ff_is_finite(c->replan_every_s) == 0) ||
               (ff_is_finite(c->final_replan_every_s) == 0) ||
               (ff_is_finite(c->final_window_s) == 0) ||
               (ff_is_finite(c->min_replan_window_s) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if (c->t2_s <= c->t1_s) {
        status = FF_ERR_ANGLE_ORDER;
    } else if ((c->u_min_n < FF_R(0.0)) || (c->u_max_n < c->u_min_n)) {
        status = FF_ERR_THRUST_LIMITS;
    } else if ((c->replan_every_s <= FF_R(0.0)) || (c->final_replan_every_s <= FF_R(0.0)) ||
               (c->final_window_s < FF_R(0.0)) || (c->min_replan_window_s <= FF_R(0.0)) ||
               (c->min_replan_window_s >= (c->t2_s - c->t1_s))) {
        status = FF_ERR_SCHEDULE_RANGE;
    } else {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            if (c->mass_kg[i] < FF_R(FF_PMP_MIN_MASS_KG)) {
                status = FF_ERR_MASS_RANGE; /* zero, negative or tiny (subnormal) */
            } else {
                /* positive */
            }
        }
        if (status == FF_OK) {
            status = ff_gd_check_avoid(&c->avoidance);
        } else {
            /* reported */
        }
    }
    return status;
}

static void ff_gd_zero_state(FfGuidance *g)
{
    g->theta1_rad = FF_R(0.0);
    g->theta2_rad = FF_R(0.0);
    g->dtheta_nominal_rad = FF_R(0.0);
    g->have_plan = 0;
    g->replans = 0;
    g->failed_replans = 0;
    g->last_replan_status = FF_OK;
    g->warm_replans = 0;
    g->last_replan_warm = 0;
    g->plan_t_s = FF_R(0.0);
    g->plan_theta_rad = FF_R(0.0);
    g->next_replan_s = FF_R(0.0);
    g->valid_marker = 0u;
}

static FfStatus ff_gd_check(const FfGuidance *g)
{
    FfStatus status = FF_OK;
    if (g == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else if (g->valid_marker != FF_GUIDANCE_VALID_MARKER) {
        status = FF_ERR_NOT_INITIALISED;
    } else {
        status = FF_OK;
    }
    return status;
}

FfStatus ff_guidance_init(FfGuidance *guidance, const FfOrbit *orbit, const FfGuidanceConfig *config)
{
    FfStatus status = FF_OK;
    int i;
    if (guidance != NULL) {
        ff_gd_zero_state(guidance);
    } else {
        /* reported below */
    }
    if ((guidance == NULL) || (orbit == NULL) || (config == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_gd_check_config(config);
    } else {
        /* reported */
    }
    if (status == FF_OK) {
        status = ff_time_to_true(orbit, config->t1_s, &guidance->theta1_rad);
    } else {
        /* reported */
    }
    if (status == FF_OK) {
        status = ff_time_to_true(orbit, config->t2_s, &guidance->theta2_rad);
    } else {
        /* reported */
    }
    if ((status == FF_OK) &&
        ((guidance->theta2_rad - guidance->theta1_rad) > (FF_TWO_PI * FF_R(FF_MAX_SPAN_REV)))) {
        status = FF_ERR_SPAN_RANGE;
    } else {
        /* in range, or reported */
    }
    if (status == FF_OK) {
        guidance->config = *config;
        guidance->orbit = *orbit;
        (void)ff_pmp_problem_init(&guidance->problem);
        guidance->problem.num_spacecraft = config->num_spacecraft;
        guidance->problem.steps = config->steps;
        guidance->problem.discretization = config->discretization;
        guidance->problem.theta1_rad = guidance->theta1_rad;
        guidance->problem.theta2_rad = guidance->theta2_rad;
        guidance->problem.u_min_n = config->u_min_n;
        guidance->problem.u_max_n = config->u_max_n;
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < config->num_spacecraft) && (status == FF_OK);
             ++i) {
            guidance->problem.mass_kg[i] = config->mass_kg[i];
            status = ff_lvlh_state_dt_to_dth(orbit, guidance->theta2_rad,
                                             &config->target_lvlhd_dt[i * FF_STATE_DIM],
                                             &guidance->problem.target_lvlhd_dth[i * FF_STATE_DIM]);
        }
    } else {
        /* reported */
    }
    if (status == FF_OK) {
        guidance->dtheta_nominal_rad =
            (guidance->theta2_rad - guidance->theta1_rad) / (ff_real)config->steps;
        guidance->next_replan_s = config->t1_s;
        guidance->valid_marker = FF_GUIDANCE_VALID_MARKER;
    } else if (guidance != NULL) {
        ff_gd_zero_state(guidance);
    } else {
        /* nothing to zero */
    }
    return status;
}

/** First schedule instant strictly after t (closed form), t2 when none is left. */
static ff_real ff_gd_next(const FfGuidanceConfig *c, ff_real t)
{
    ff_real tf = c->t2_s - c->final_window_s;
    ff_real next;
    if (tf < c->t1_s) {
        tf = c->t1_s;
    } else {
        /* final window inside [t1, t2] */
    }
    if (t < c->t1_s) {
        next = c->t1_s;
    } else if (t < tf) {
        next = c->t1_s + (c->replan_every_s * (FF_FLOOR((t - c->t1_s) / c->replan_every_s) + FF_R(1.0)));
        if (next <= t) {
            next += c->replan_every_s; /* rounding at a grid point */
        } else {
            /* after t */
        }
        next = (next < tf) ? next : tf;
    } else {
        next = tf + (c->final_replan_every_s *
                     (FF_FLOOR((t - tf) / c->final_replan_every_s) + FF_R(1.0)));
        if (next <= t) {
            next += c->final_replan_every_s; /* rounding at a grid point */
        } else {
            /* after t */
        }
    }
    if (next > (c->t2_s - c->min_replan_window_s)) {
        next = c->t2_s;
    } else {
        /* a replan instant */
    }
    return next;
}

FfStatus ff_guidance_next_replan_s(const FfGuidance *guidance, ff_real t_s, ff_real *next_s)
{
    FfStatus status = ff_gd_check(guidance);
    if (next_s != NULL) {
        *next_s = FF_R(0.0);
    } else {
        status = FF_ERR_NULL_POINTER;
    }
    if ((status == FF_OK) && (ff_is_finite(t_s) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else {
        /* finite, or reported */
    }
    if (status == FF_OK) {
        *next_s = ff_gd_next(&guidance->config, t_s);
    } else {
        /* reported */
    }
    return status;
}

/**
 * The replan-due rule, one copy (ff_guidance_replan_due(), ff_guidance_step_lvlhd_dt()): a
 * replan is due with no plan or once t reaches the next instant, and only while at least
 * min_replan_window_s remains before t2.
 */
static int ff_gd_due_rule(int have_plan, ff_real t_s, ff_real next_replan_s, ff_real t2_s,
                          ff_real min_replan_window_s)
{
    int due = 0;
    if (((have_plan == 0) || (t_s >= next_replan_s)) && (t_s <= (t2_s - min_replan_window_s))) {
        due = 1;
    } else {
        /* not due, or too late */
    }
    return due;
}

/**
 * The replan step-count rule, one copy (ff_guidance_replan_steps(), the replans):
 * n = ceil(steps (theta2 - theta) / (theta2 - theta1)) (as -floor(-x)), at most steps, at
 * least FF_GUIDANCE_MIN_STEPS.
 */
static int ff_gd_steps_rule(int steps, ff_real theta1_rad, ff_real theta2_rad, ff_real theta_rad)
{
    const ff_real frac = (theta2_rad - theta_rad) / (theta2_rad - theta1_rad);
    const ff_real nr = FF_R(0.0) - FF_FLOOR(FF_R(0.0) - (frac * (ff_real)steps));
    int n = steps;
    if (nr < (ff_real)n) {
        n = (int)nr; /* ceil, below steps */
    } else {
        /* full count */
    }
    n = (n < FF_GUIDANCE_MIN_STEPS) ? FF_GUIDANCE_MIN_STEPS : n;
    return n;
}

FfStatus ff_guidance_replan_due(int have_plan, ff_real t_s, ff_real next_replan_s, ff_real t2_s,
                                ff_real min_replan_window_s, int *due)
{
    FfStatus status = FF_OK;
    if (due == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *due = 0;
        if ((have_plan != 0) && (have_plan != 1)) {
            status = FF_ERR_BAD_MODE;
        } else if ((ff_is_finite(t_s) == 0) || (ff_is_finite(next_replan_s) == 0) ||
                   (ff_is_finite(t2_s) == 0) || (ff_is_finite(min_replan_window_s) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else {
            *due = ff_gd_due_rule(have_plan, t_s, next_replan_s, t2_s, min_replan_window_s);
        }
    }
    return status;
}

FfStatus ff_guidance_replan_steps(int steps, ff_real theta1_rad, ff_real theta2_rad,
                                  ff_real theta_rad, int *replan_steps)
{
    FfStatus status = FF_OK;
    if (replan_steps == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        *replan_steps = 0;
        if ((steps < FF_GUIDANCE_MIN_STEPS) || (steps > FF_MAX_STEPS)) {
            status = FF_ERR_STEPS_RANGE;
        } else if ((ff_is_finite(theta1_rad) == 0) || (ff_is_finite(theta2_rad) == 0) ||
                   (ff_is_finite(theta_rad) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else if ((FF_FABS(theta1_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD)) ||
                   (FF_FABS(theta2_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD))) {
            status = FF_ERR_OUT_OF_RANGE;
        } else if (theta2_rad <= theta1_rad) {
            status = FF_ERR_ANGLE_ORDER;
        } else if ((theta_rad < theta1_rad) || (theta_rad > theta2_rad)) {
            status = FF_ERR_OUT_OF_RANGE;
        } else {
            *replan_steps = ff_gd_steps_rule(steps, theta1_rad, theta2_rad, theta_rad);
        }
    }
    return status;
}

/**
 * Replan stage 1, the arguments: an initialised object, finite states, t within
 * [t1, t2 - min_replan_window_s]; theta(t) on success.
 */
static FfStatus ff_gd_replan_args(const FfGuidance *g, ff_real t_s,
                                  const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                                  ff_real *theta)
{
    FfStatus status = ff_gd_check(g);
    if ((status == FF_OK) && (states_lvlhd_dt == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        /* reported, or given */
    }
    if (status == FF_OK) {
        if ((ff_is_finite(t_s) == 0) ||
            (ff_all_finite(states_lvlhd_dt, g->config.num_spacecraft * FF_STATE_DIM) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else if ((t_s < g->config.t1_s) ||
                   (t_s > (g->config.t2_s - g->config.min_replan_window_s))) {
            status = FF_ERR_OUT_OF_RANGE;
        } else {
            status = ff_time_to_true(&g->orbit, t_s, theta);
        }
    } else {
        /* reported */
    }
    return status;
}

/**
 * Replan stage 2, the problem: window [theta, theta2] with the step-count rule, initial states
 * at theta converted to d/dtheta velocities.
 */
static FfStatus ff_gd_replan_problem(FfGuidance *g, ff_real theta,
                                     const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    FfStatus status = FF_OK;
    FfPmpProblem *pb = &g->problem;
    int i;
    pb->steps = ff_gd_steps_rule(g->config.steps, g->theta1_rad, g->theta2_rad, theta);
    pb->theta1_rad = theta;
    pb->theta2_rad = g->theta2_rad;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < g->config.num_spacecraft) && (status == FF_OK);
         ++i) {
        status = ff_lvlh_state_dt_to_dth(&g->orbit, theta, &states_lvlhd_dt[i * FF_STATE_DIM],
                                         &pb->initial_lvlhd_dth[i * FF_STATE_DIM]);
    }
    return status;
}

/**
 * Replan stage 3, the avoidance settings: the configured ones, warm-started from the stored
 * plan's reference (resampled onto the new nodes) when that plan had a penalty in the same
 * mode, starts no later and has no fewer steps; in ::FF_PMP_AVOID_AUTO the continuation then
 * resumes at the weight the stored plan ended with when that is above the configured start.
 */
static void ff_gd_replan_avoidance(FfGuidance *g, ff_real theta, FfPmpAvoidance *avoid)
{
    const int n = g->problem.steps;
    *avoid = g->config.avoidance;
    avoid->warm_start = 0;
    if ((g->config.warm_start == 1) &&
        ((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
        (g->have_plan != 0) && (g->report.mode == avoid->mode) && (theta >= g->plan.theta1_rad) &&
        (n <= g->plan.steps)) {
        if (ff_pmp_resample_reference(&g->avoid_work, g->config.num_spacecraft, g->plan.theta1_rad,
                                      g->plan.steps, theta, n, g->theta2_rad) == FF_OK) {
            avoid->warm_start = 1;
            if ((avoid->mode == FF_PMP_AVOID_AUTO) && (g->report.delta0_used > avoid->delta0)) {
                avoid->delta0 = g->report.delta0_used;
            } else {
                /* fixed weight, or the start weight was enough */
            }
        } else {
            /* cannot happen for a stored plan (same N, later start, fewer steps): cold */
        }
    } else {
        /* cold start: first replan, a failed one, or an earlier start */
    }
}

/** Replan stage 4, the plan: ff_pmp_plan_avoid() into the stored plan, report and controls. */
static FfStatus ff_gd_replan_plan(FfGuidance *g, ff_real theta)
{
    FfPmpAvoidance avoid;
    FfPmpOutputs out;
    ff_gd_replan_avoidance(g, theta, &avoid);
    g->last_replan_warm = avoid.warm_start;
    out.traj_lvlhd_dth = NULL;
    out.traj_capacity = 0;
    out.u_lvlhd_mps2 = NULL;
    out.u_capacity = 0;
    out.u_clamped_lvlhd_mps2 = g->u_clamped_lvlhd_mps2;
    out.u_clamped_capacity = FF_PMP_CONTROL_MAX_LEN;
    return ff_pmp_plan_avoid(&g->orbit, &g->problem, &avoid, &g->work, &g->avoid_work, &g->plan,
                             &g->report, &out);
}

/**
 * Replan stage 5, the record of an attempt that got past the arguments: the counters, the
 * stored plan's start (or no plan after a planner error), and the next scheduled instant.
 */
static void ff_gd_replan_record(FfGuidance *g, FfStatus status, ff_real t_s, ff_real theta)
{
    g->last_replan_status = status;
    if (status == FF_OK) {
        g->have_plan = 1;
        g->replans++;
        g->warm_replans += g->last_replan_warm;
        g->plan_t_s = t_s;
        g->plan_theta_rad = theta;
    } else {
        g->have_plan = 0; /* the stored controls were overwritten: no stale plan */
        g->failed_replans++;
    }
    g->next_replan_s = ff_gd_next(&g->config, t_s);
}

FfStatus ff_guidance_replan_lvlhd_dt(FfGuidance *guidance, ff_real t_s,
                                     const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    ff_real theta = FF_R(0.0);
    FfStatus status = ff_gd_replan_args(guidance, t_s, states_lvlhd_dt, &theta);
    if (status == FF_OK) {
        status = ff_gd_replan_problem(guidance, theta, states_lvlhd_dt);
        if (status == FF_OK) {
            status = ff_gd_replan_plan(guidance, theta);
        } else {
            /* reported */
        }
        ff_gd_replan_record(guidance, status, t_s, theta);
    } else if ((guidance != NULL) && (guidance->valid_marker == FF_GUIDANCE_VALID_MARKER)) {
        guidance->last_replan_status = status;
        guidance->failed_replans++;
    } else {
        /* no object */
    }
    return status;
}

FfStatus ff_guidance_command_lvlhd(const FfGuidance *guidance, ff_real t_s,
                                   ff_real cmd_lvlhd_mps2[FF_GUIDANCE_CMD_LEN])
{
    FfStatus status = ff_gd_check(guidance);
    ff_real theta = FF_R(0.0);
    int i;
    if (cmd_lvlhd_mps2 != NULL) {
        for (i = 0; i < FF_GUIDANCE_CMD_LEN; ++i) {
            cmd_lvlhd_mps2[i] = FF_R(0.0);
        }
    } else {
        status = FF_ERR_NULL_POINTER;
    }
    if ((status == FF_OK) && (ff_is_finite(t_s) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else {
        /* reported, or finite */
    }
    if ((status == FF_OK) && (t_s >= guidance->config.t2_s)) {
        /* after the window: zero command */
    } else if ((status == FF_OK) && (guidance->have_plan == 0)) {
        status = FF_ERR_NOT_INITIALISED;
    } else if ((status == FF_OK) && (t_s < guidance->plan_t_s)) {
        status = FF_ERR_OUT_OF_RANGE;
    } else if (status == FF_OK) {
        status = ff_time_to_true(&guidance->orbit, t_s, &theta);
        if (status == FF_OK) {
            const int n = guidance->plan.steps;
            const int n_sc = guidance->plan.num_spacecraft;
            ff_real kr = FF_FLOOR((theta - guidance->plan.theta1_rad) / guidance->plan.dtheta_rad);
            int k;
            if (kr < FF_R(0.0)) {
                k = 0;
            } else if (kr > ((ff_real)n - FF_R(1.0))) {
                k = n - 1;
            } else {
                k = (int)kr;
            }
            for (i = 0; (i < FF_GUIDANCE_CMD_LEN) && (i < (3 * n_sc)); ++i) {
                cmd_lvlhd_mps2[i] = guidance->u_clamped_lvlhd_mps2[(k * n_sc * 3) + i];
                if (ff_is_finite(cmd_lvlhd_mps2[i]) == 0) {
                    status = FF_ERR_NOT_FINITE;
                } else {
                    /* finite command */
                }
            }
            if (status != FF_OK) {
                /* never fly a non-finite command: all zero */
                for (i = 0; i < FF_GUIDANCE_CMD_LEN; ++i) {
                    cmd_lvlhd_mps2[i] = FF_R(0.0);
                }
            } else {
                /* command kept */
            }
        } else {
            /* reported */
        }
    } else {
        /* reported */
    }
    return status;
}

FfStatus ff_guidance_step_lvlhd_dt(FfGuidance *guidance, ff_real t_s,
                                   const ff_real states_lvlhd_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                                   ff_real cmd_lvlhd_mps2[FF_GUIDANCE_CMD_LEN], int *replanned)
{
    FfStatus status = ff_gd_check(guidance);
    int i;
    if (replanned != NULL) {
        *replanned = 0;
    } else {
        /* optional */
    }
    if (cmd_lvlhd_mps2 != NULL) {
        for (i = 0; i < FF_GUIDANCE_CMD_LEN; ++i) {
            cmd_lvlhd_mps2[i] = FF_R(0.0);
        }
    } else {
        status = FF_ERR_NULL_POINTER;
    }
    if ((status == FF_OK) && (states_lvlhd_dt == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else if ((status == FF_OK) && (ff_is_finite(t_s) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((status == FF_OK) && (t_s < guidance->config.t1_s)) {
        status = FF_ERR_OUT_OF_RANGE;
    } else {
        /* reported, or valid */
    }
    if ((status == FF_OK) &&
        (ff_gd_due_rule(guidance->have_plan, t_s, guidance->next_replan_s, guidance->config.t2_s,
                        guidance->config.min_replan_window_s) != 0)) {
        status = ff_guidance_replan_lvlhd_dt(guidance, t_s, states_lvlhd_dt);
        if ((status == FF_OK) && (replanned != NULL)) {
            *replanned = 1;
        } else {
            /* failed, or flag not wanted */
        }
    } else {
        /* no replan due */
    }
    if (status == FF_OK) {
        status = ff_guidance_command_lvlhd(guidance, t_s, cmd_lvlhd_mps2);
    } else {
        /* reported; command zero */
    }
    return status;
}
