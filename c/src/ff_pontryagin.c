/**
 * @file ff_pontryagin.c
 * @brief Public entry points of the Pontryagin planner of Dumitriu, Lima & Udrea (2005) for
 *        N spacecraft (ff_pontryagin.h): argument checks, the runs, and the finish (plan and
 *        report filled, or everything zeroed on error).
 *
 * The planner's files: ff_pmp_steps.c (step generation, block frames), ff_pmp_passes.c (the
 * passes and the eq. (19) solves), ff_pmp_avoid.c (collision avoidance), with the private
 * headers ff_pmp_block.h (block algebra), ff_pmp_steps.h (stepper, frame) and ff_pmp_run.h
 * (what the files share). docs/pontryagin.md derives the ::FF_PMP_EXACT discretization.
 */
#include <stddef.h>

#include "ffcore/ff_pontryagin.h"
#include "ff_math.h"
#include "ff_pmp_block.h"
#include "ff_pmp_run.h"

/** Argument checks of ff_pmp_plan() after the pointer and orbit checks. */
static FfStatus ff_pmp_check_problem(const FfPmpProblem *pb)
{
    FfStatus status = FF_OK;
    const int n_sc = pb->num_spacecraft;
    int i;

    if ((n_sc < 1) || (n_sc > FF_MAX_SPACECRAFT)) {
        status = FF_ERR_SPACECRAFT_RANGE;
    } else if ((pb->steps < FF_PMP_MIN_STEPS) || (pb->steps > FF_MAX_STEPS)) {
        status = FF_ERR_STEPS_RANGE;
    } else if ((pb->discretization != FF_PMP_EXACT) && (pb->discretization != FF_PMP_EULER)) {
        status = FF_ERR_BAD_MODE;
    } else if ((ff_is_finite(pb->theta1_rad) == 0) || (ff_is_finite(pb->theta2_rad) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((FF_FABS(pb->theta1_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD)) ||
               (FF_FABS(pb->theta2_rad) > FF_R(FF_MAX_ABS_ANGLE_RAD))) {
        status = FF_ERR_OUT_OF_RANGE;
    } else if (pb->theta2_rad <= pb->theta1_rad) {
        status = FF_ERR_ANGLE_ORDER;
    } else if ((pb->theta2_rad - pb->theta1_rad) > (FF_TWO_PI * FF_R(FF_MAX_SPAN_REV))) {
        status = FF_ERR_SPAN_RANGE;
    } else if ((ff_all_finite(pb->initial_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_all_finite(pb->target_lvlhd_dth, n_sc * FF_STATE_DIM) == 0) ||
               (ff_all_finite(pb->mass_kg, n_sc) == 0) ||
               (ff_is_finite(pb->u_min_n) == 0) || (ff_is_finite(pb->u_max_n) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((pb->u_min_n < FF_R(0.0)) || (pb->u_max_n < pb->u_min_n)) {
        status = FF_ERR_THRUST_LIMITS;
    } else {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            if (pb->mass_kg[i] < FF_R(FF_PMP_MIN_MASS_KG)) {
                status = FF_ERR_MASS_RANGE; /* zero, negative or tiny (subnormal) */
            } else {
                /* mass in range */
            }
        }
    }
    return status;
}

/** Check one optional buffer: NULL, or capacity >= need. */
static FfStatus ff_pmp_check_buffer(const ff_real *buf, int capacity, int need)
{
    FfStatus status = FF_OK;
    if ((buf != NULL) && (capacity < need)) {
        status = FF_ERR_BUFFER_SIZE;
    } else {
        status = FF_OK;
    }
    return status;
}

/** Zero the first min(capacity, max_len) reals of a buffer (nothing if NULL or capacity <= 0). */
static void ff_pmp_zero_buffer(ff_real *buf, int capacity, int max_len)
{
    int i;
    if (buf != NULL) {
        for (i = 0; (i < max_len) && (i < capacity); ++i) {
            buf[i] = FF_R(0.0);
        }
    } else {
        /* not requested */
    }
}

static void ff_pmp_zero_plan(FfPmpPlan *plan)
{
    int i;
    plan->num_spacecraft = 0;
    plan->steps = 0;
    plan->discretization = FF_PMP_EXACT;
    plan->theta1_rad = FF_R(0.0);
    plan->theta2_rad = FF_R(0.0);
    plan->dtheta_rad = FF_R(0.0);
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
        plan->lambda0[i] = FF_R(0.0);
    }
    plan->cost_energy = FF_R(0.0);
    plan->miss_pos_m = FF_R(0.0);
    plan->miss_vel_m_rad = FF_R(0.0);
    plan->cond_xz = FF_R(0.0);
    plan->cond_y = FF_R(0.0);
    plan->max_accel_mps2 = FF_R(0.0);
    plan->clamped_fraction = FF_R(0.0);
    plan->clamped_count = 0;
    plan->valid_marker = 0u;
}

FfStatus ff_pmp_problem_init(FfPmpProblem *problem)
{
    FfStatus status = FF_OK;
    int i;
    if (problem == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        problem->num_spacecraft = 1;
        problem->steps = FF_PMP_DEFAULT_STEPS;
        problem->discretization = FF_PMP_EXACT;
        problem->theta1_rad = FF_R(0.0);
        problem->theta2_rad = FF_R(0.0);
        for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
            problem->initial_lvlhd_dth[i] = FF_R(0.0);
            problem->target_lvlhd_dth[i] = FF_R(0.0);
        }
        for (i = 0; i < FF_MAX_SPACECRAFT; ++i) {
            problem->mass_kg[i] = FF_R(1.0);
        }
        problem->u_min_n = FF_R(0.0);
        problem->u_max_n = FF_R(1.0e30);
    }
    return status;
}

FfStatus ff_pmp_plan(const FfOrbit *orbit, const FfPmpProblem *problem, FfPmpWork *work,
                     FfPmpPlan *plan, FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpStepper st;
    FfPmpSweep sw;
    ff_real p_xz[FF_MAT4_LEN];
    ff_real p_y[FF_MAT2_LEN];
    ff_real q_xz[FF_MAT4_LEN];
    ff_real q_y[FF_MAT2_LEN];
    ff_real gamma4 = FF_R(1.0);
    ff_real gamma8 = FF_R(1.0);
    ff_real cond_xz = FF_R(0.0);
    ff_real cond_y = FF_R(0.0);
    int n_sc = 0;
    int i;
    int j;

    if (plan != NULL) {
        ff_pmp_zero_plan(plan);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (problem == NULL) || (work == NULL) || (plan == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_pmp_check_problem(problem);
    } else {
        /* earlier error reported */
    }
    if ((status == FF_OK) && (outputs != NULL)) {
        const int n_sc_chk = problem->num_spacecraft;
        const int n_chk = problem->steps;
        status = ff_pmp_check_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                                     (n_chk + 1) * n_sc_chk * FF_STATE_DIM);
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                                         n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_clamped_lvlhd_mps2,
                                         outputs->u_clamped_capacity, n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
    } else {
        /* earlier error, or no outputs */
    }

    if (status == FF_OK) {
        n_sc = problem->num_spacecraft;
        gamma4 = (orbit->eta * orbit->eta * orbit->eta) / orbit->n_rad_s;
        gamma4 = gamma4 * gamma4; /* Gamma^4 = (1-e^2)^3 / n^2 [s^2] */
        gamma8 = gamma4 * gamma4;
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        ff_pmp_pass_pq(&st, p_xz, p_y, q_xz, q_y);
        /* eq. (19) per spacecraft and block: Q(n-1) Lambda(0) = b - P(n-1) a (S = 0) */
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc) && (status == FF_OK); ++i) {
            const ff_real *a = &problem->initial_lvlhd_dth[i * FF_STATE_DIM];
            const ff_real *b = &problem->target_lvlhd_dth[i * FF_STATE_DIM];
            ff_real rhs[FF_STATE_DIM];
            ff_real c1 = FF_R(0.0);
            ff_real c2 = FF_R(0.0);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs[j] = a[j];
            }
            ff_pmp_apply(p_xz, p_y, rhs);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs[j] = b[j] - rhs[j];
                sw.x[(i * FF_STATE_DIM) + j] = a[j];
            }
            status = ff_pmp_solve(FF_LVLH_XZ_DIM, q_xz, rhs, &sw.lam[i * FF_STATE_DIM], &c1, work);
            if (status == FF_OK) {
                status = ff_pmp_solve(FF_LVLH_Y_DIM, q_y, &rhs[4], &sw.lam[(i * FF_STATE_DIM) + 4],
                                      &c2, work);
            } else {
                /* reported */
            }
            cond_xz = (c1 > cond_xz) ? c1 : cond_xz;
            cond_y = (c2 > cond_y) ? c2 : cond_y;
        }
    } else {
        /* argument error reported */
    }
    if (status == FF_OK) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (n_sc * FF_STATE_DIM)); ++i) {
            plan->lambda0[i] = sw.lam[i] / gamma8;
        }
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, NULL, 1);
    } else {
        /* earlier error reported */
    }

    if (status == FF_OK) {
        plan->num_spacecraft = n_sc;
        plan->steps = problem->steps;
        plan->discretization = problem->discretization;
        plan->theta1_rad = problem->theta1_rad;
        plan->theta2_rad = problem->theta2_rad;
        plan->dtheta_rad = st.dtheta;
        plan->cond_xz = cond_xz;
        plan->cond_y = cond_y;
        plan->valid_marker = FF_PMP_PLAN_VALID_MARKER;
    } else {
        if (plan != NULL) {
            ff_pmp_zero_plan(plan);
        } else {
            /* nothing to zero */
        }
        if (outputs != NULL) {
            ff_pmp_zero_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                               FF_PMP_TRAJ_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_clamped_lvlhd_mps2, outputs->u_clamped_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
        } else {
            /* no outputs */
        }
    }
    return status;
}

static void ff_pmp_zero_report(FfPmpAvoidReport *r)
{
    r->mode = FF_PMP_AVOID_OFF;
    r->converged = 0;
    r->iterations = 0;
    r->auto_steps = 0;
    r->auto_reached = 0;
    r->endpoint_violation = 0;
    r->residual_m = FF_R(0.0);
    r->relaxation_final = FF_R(0.0);
    r->delta0_used = FF_R(0.0);
    r->cost_avoidance = FF_R(0.0);
    r->closest_m = FF_R(0.0);
    r->closest_i = 0;
    r->closest_j = 0;
    r->closest_step = 0;
    r->closest_theta_rad = FF_R(0.0);
    r->unprotected_closest_m = FF_R(0.0);
}

FfStatus ff_pmp_plan_avoid(const FfOrbit *orbit, const FfPmpProblem *problem,
                           const FfPmpAvoidance *avoid, FfPmpWork *work,
                           FfPmpAvoidWork *avoid_work, FfPmpPlan *plan, FfPmpAvoidReport *report,
                           FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpStepper st;
    FfPmpSweep sw;
    FfPmpAvoidCtx av;
    ff_real p_xz[FF_MAT4_LEN];
    ff_real p_y[FF_MAT2_LEN];
    ff_real q_xz[FF_MAT4_LEN];
    ff_real q_y[FF_MAT2_LEN];
    ff_real rhs0[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real lam0[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real gamma4 = FF_R(1.0);
    ff_real gamma8 = FF_R(1.0);
    ff_real cond_xz = FF_R(0.0);
    ff_real cond_y = FF_R(0.0);
    ff_real delta0 = FF_R(0.0);
    int n_sc = 0;
    int warm = 0;
    int iterate = 0;
    int i;
    int j;

    if (plan != NULL) {
        ff_pmp_zero_plan(plan);
    } else {
        /* reported below */
    }
    if (report != NULL) {
        ff_pmp_zero_report(report);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (problem == NULL) || (avoid == NULL) || (work == NULL) ||
        (plan == NULL) || (report == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        status = ff_pmp_check_problem(problem);
    } else {
        /* earlier error reported */
    }
    if (status == FF_OK) {
        status = ff_pmp_check_avoid(avoid, avoid_work, problem);
    } else {
        /* earlier error reported */
    }
    if ((status == FF_OK) && (outputs != NULL)) {
        const int n_sc_chk = problem->num_spacecraft;
        const int n_chk = problem->steps;
        status = ff_pmp_check_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                                     (n_chk + 1) * n_sc_chk * FF_STATE_DIM);
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                                         n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_clamped_lvlhd_mps2,
                                         outputs->u_clamped_capacity, n_chk * n_sc_chk * 3);
        } else {
            /* reported */
        }
    } else {
        /* earlier error, or no outputs */
    }

    if (status == FF_OK) {
        n_sc = problem->num_spacecraft;
        gamma4 = ff_pmp_gamma4(orbit);
        gamma8 = gamma4 * gamma4;
        delta0 = (avoid->mode == FF_PMP_AVOID_OFF) ? FF_R(0.0) : avoid->delta0;
        av.n_sc = n_sc;
        av.mode = problem->discretization;
        av.omega = FF_R(1.0);
        av.delta_int = gamma8 * delta0;
        av.rho_min = avoid->rho_min_m;
        av.ref = (avoid->mode == FF_PMP_AVOID_OFF) ? NULL : avoid_work->ref_pos_lvlhd_m;
        av.forcing = 0;
        av.update = 0;
        av.next_sv = 0;
        av.stats_ref = 0;
        if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
            (avoid->warm_start == 1)) {
            warm = 1; /* r_1 = the caller's reference */
        } else {
            /* r_1 = the free plan (or no iteration) */
        }
        report->mode = avoid->mode;
        if (avoid->mode != FF_PMP_AVOID_OFF) {
            report->endpoint_violation =
                ((ff_pmp_states_violate(problem->initial_lvlhd_dth, n_sc, avoid->rho_min_m) != 0) ||
                 (ff_pmp_states_violate(problem->target_lvlhd_dth, n_sc, avoid->rho_min_m) != 0))
                    ? 1
                    : 0;
        } else {
            report->endpoint_violation = 0;
        }
        ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                            problem->theta2_rad, problem->steps);
        ff_pmp_pass_pq(&st, p_xz, p_y, q_xz, q_y);
        /* rhs0 = b - P(n-1) a per spacecraft (eq. 19 without S) */
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
            ff_real t[FF_STATE_DIM];
            for (j = 0; j < FF_STATE_DIM; ++j) {
                t[j] = problem->initial_lvlhd_dth[(i * FF_STATE_DIM) + j];
            }
            ff_pmp_apply(p_xz, p_y, t);
            for (j = 0; j < FF_STATE_DIM; ++j) {
                rhs0[(i * FF_STATE_DIM) + j] = problem->target_lvlhd_dth[(i * FF_STATE_DIM) + j] - t[j];
            }
        }
        ff_pmp_reset_x(problem, &sw);
        if (avoid->mode == FF_PMP_AVOID_REFERENCE) {
            /* S(n-1) of the given reference, then one plan with its D */
            av.next_sv = 1;
            av.stats_ref = 1;
            ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                problem->theta2_rad, problem->steps);
            status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 0);
            report->unprotected_closest_m = FF_SQRT(av.closest2);
            av.next_sv = 0;
            av.stats_ref = 0;
            av.forcing = 1;
        } else {
            /* the avoidance-free plan first (OFF: the only one); it becomes r_1 unless the
             * caller's reference is the warm start */
            av.update = ((avoid->mode == FF_PMP_AVOID_OFF) || (warm != 0)) ? 0 : 2;
            av.next_sv = ((avoid->mode == FF_PMP_AVOID_OFF) || (warm != 0)) ? 0 : 1;
        }
        if (status == FF_OK) {
            status = ff_pmp_solve_all(n_sc, q_xz, q_y, rhs0,
                                      (avoid->mode == FF_PMP_AVOID_REFERENCE) ? av.s : NULL,
                                      sw.lam, lam0, &cond_xz, &cond_y, work);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                problem->theta2_rad, problem->steps);
            status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 1);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            if (avoid->mode != FF_PMP_AVOID_REFERENCE) {
                report->unprotected_closest_m = FF_SQRT(av.closest2);
            } else {
                /* closest of the given reference kept */
            }
            const int free_active = (warm != 0) ? av.stats_active : av.next_active;
            report->converged = 1;
            if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
                (free_active != 0) && (delta0 > FF_R(0.0))) {
                iterate = 1;
                if (warm != 0) {
                    /* S(n-1) of the caller's reference r_1 (no plan swept) */
                    av.update = 0;
                    av.next_sv = 1;
                    av.stats_ref = 1;
                    ff_pmp_stepper_init(&st, orbit, problem->discretization, problem->theta1_rad,
                                        problem->theta2_rad, problem->steps);
                    status = ff_pmp_pass_controls(&st, problem, gamma4, &sw, plan, outputs, &av, 0);
                    av.stats_ref = 0;
                } else {
                    /* r_1 = the free plan, its S(n-1) accumulated by the free sweep */
                }
            } else {
                /* nothing to iterate */
            }
            if ((status == FF_OK) && (iterate != 0)) {
                status = ff_pmp_avoid_iterate(&st, orbit, problem, avoid, q_xz, q_y, rhs0, gamma4,
                                              work, &sw, &av, plan, report, outputs, lam0,
                                              &cond_xz, &cond_y, &delta0);
            } else if (avoid->mode == FF_PMP_AVOID_AUTO) {
                /* no pair inside rho_min at an interior node: the free plan is the answer */
                report->auto_steps = 1;
                report->auto_reached =
                    (av.closest2 >= ((avoid->auto_fraction * avoid->rho_min_m) *
                                     (avoid->auto_fraction * avoid->rho_min_m)))
                        ? 1
                        : 0;
            } else {
                /* OFF, REFERENCE, or nothing to avoid */
            }
        } else {
            /* reported */
        }
    } else {
        /* argument error reported */
    }

    if (status == FF_OK) {
        for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (n_sc * FF_STATE_DIM)); ++i) {
            plan->lambda0[i] = lam0[i] / gamma8;
        }
        plan->num_spacecraft = n_sc;
        plan->steps = problem->steps;
        plan->discretization = problem->discretization;
        plan->theta1_rad = problem->theta1_rad;
        plan->theta2_rad = problem->theta2_rad;
        plan->dtheta_rad = st.dtheta;
        plan->cond_xz = cond_xz;
        plan->cond_y = cond_y;
        plan->valid_marker = FF_PMP_PLAN_VALID_MARKER;
        report->delta0_used = delta0;
        report->cost_avoidance = (avoid->mode == FF_PMP_AVOID_OFF)
                                     ? FF_R(0.0)
                                     : (st.dtheta * delta0 * av.pen_sum);
        if (n_sc > 1) {
            report->closest_m = FF_SQRT(av.closest2);
            report->closest_i = av.ci;
            report->closest_j = av.cj;
            report->closest_step = av.ck;
            report->closest_theta_rad = ff_pmp_theta(&st, av.ck);
        } else {
            report->closest_m = FF_R(0.0);
            report->unprotected_closest_m = FF_R(0.0);
            report->closest_i = -1;
            report->closest_j = -1;
            report->closest_step = -1;
            report->closest_theta_rad = FF_R(0.0);
        }
        if ((ff_is_finite(report->closest_m) == 0) || (ff_is_finite(report->cost_avoidance) == 0)) {
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite */
        }
    } else {
        /* reported */
    }
    if (status != FF_OK) {
        if (plan != NULL) {
            ff_pmp_zero_plan(plan);
        } else {
            /* nothing to zero */
        }
        if (report != NULL) {
            ff_pmp_zero_report(report);
        } else {
            /* nothing to zero */
        }
        if (outputs != NULL) {
            ff_pmp_zero_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                               FF_PMP_TRAJ_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
            ff_pmp_zero_buffer(outputs->u_clamped_lvlhd_mps2, outputs->u_clamped_capacity,
                               FF_PMP_CONTROL_MAX_LEN);
        } else {
            /* no outputs */
        }
    } else {
        /* success */
    }
    return status;
}
