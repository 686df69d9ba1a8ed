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

/** The report of ff_pmp_plan_avoid() on error (closest_i/j/step then 0). */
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

/** The optional buffers' capacities against the problem's sizes (::FF_ERR_BUFFER_SIZE). */
static FfStatus ff_pmp_check_outputs(const FfPmpProblem *pb, const FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    if (outputs != NULL) {
        const int n_sc = pb->num_spacecraft;
        const int n = pb->steps;
        status = ff_pmp_check_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity,
                                     (n + 1) * n_sc * FF_STATE_DIM);
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity, n * n_sc * 3);
        } else {
            /* reported */
        }
        if (status == FF_OK) {
            status = ff_pmp_check_buffer(outputs->u_clamped_lvlhd_mps2,
                                         outputs->u_clamped_capacity, n * n_sc * 3);
        } else {
            /* reported */
        }
    } else {
        /* no outputs */
    }
    return status;
}

/** On error: every non-NULL output buffer zeroed over its first min(capacity, maximum length) reals. */
static void ff_pmp_zero_outputs(FfPmpOutputs *outputs)
{
    if (outputs != NULL) {
        ff_pmp_zero_buffer(outputs->traj_lvlhd_dth, outputs->traj_capacity, FF_PMP_TRAJ_MAX_LEN);
        ff_pmp_zero_buffer(outputs->u_lvlhd_mps2, outputs->u_capacity, FF_PMP_CONTROL_MAX_LEN);
        ff_pmp_zero_buffer(outputs->u_clamped_lvlhd_mps2, outputs->u_clamped_capacity,
                           FF_PMP_CONTROL_MAX_LEN);
    } else {
        /* no outputs */
    }
}

/**
 * The argument checks of both entry points after their NULL checks, in the order of their
 * @return lists: orbit, problem, avoidance (ff_pmp_plan_avoid() only: avoid not NULL), buffers.
 */
static FfStatus ff_pmp_check_args(const FfOrbit *orbit, const FfPmpProblem *problem,
                                  const FfPmpAvoidance *avoid, const FfPmpAvoidWork *avoid_work,
                                  const FfPmpOutputs *outputs)
{
    FfStatus status = ff_orbit_check(orbit);
    if (status == FF_OK) {
        status = ff_pmp_check_problem(problem);
    } else {
        /* reported */
    }
    if ((status == FF_OK) && (avoid != NULL)) {
        status = ff_pmp_check_avoid(avoid, avoid_work, problem);
    } else {
        /* reported, or no avoidance */
    }
    if (status == FF_OK) {
        status = ff_pmp_check_outputs(problem, outputs);
    } else {
        /* reported */
    }
    return status;
}

/** The plan, the report and the output buffers zeroed (each may be NULL: not touched). */
static void ff_pmp_zero_results(FfPmpPlan *plan, FfPmpAvoidReport *report, FfPmpOutputs *outputs)
{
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
    ff_pmp_zero_outputs(outputs);
}

/** The run of a checked call: its arguments (the stepper and passes are filled by the run). */
static void ff_pmp_run_init(FfPmpRun *run, const FfOrbit *orbit, const FfPmpProblem *problem,
                            FfPmpWork *work, FfPmpPlan *plan, FfPmpOutputs *outputs)
{
    run->orbit = orbit;
    run->pb = problem;
    run->work = work;
    run->plan = plan;
    run->outputs = outputs;
}

/** The plan's fields of a successful run; Lambda(0) to the paper's units. */
static void ff_pmp_finish_plan(const FfPmpRun *run)
{
    const FfPmpProblem *pb = run->pb;
    FfPmpPlan *plan = run->plan;
    int i;
    for (i = 0; (i < (FF_MAX_SPACECRAFT * FF_STATE_DIM)) && (i < (pb->num_spacecraft * FF_STATE_DIM));
         ++i) {
        plan->lambda0[i] = plan->lambda0[i] / run->gamma8;
    }
    plan->num_spacecraft = pb->num_spacecraft;
    plan->steps = pb->steps;
    plan->discretization = pb->discretization;
    plan->theta1_rad = pb->theta1_rad;
    plan->theta2_rad = pb->theta2_rad;
    plan->dtheta_rad = run->st.dtheta;
    plan->cond_xz = run->cond_xz;
    plan->cond_y = run->cond_y;
    plan->valid_marker = FF_PMP_PLAN_VALID_MARKER;
}

/**
 * The one pipeline of ff_pmp_plan() (ar NULL) and ff_pmp_plan_avoid() (ar with its settings,
 * reference workspace and report), entered with the status of the caller's NULL checks:
 * check -> run -> finish. The run is the first pass, then the energy-optimal plan (eq. 19 with
 * S = 0, one sweep) or the plans of the avoidance (off: that same solve and sweep, plus the
 * closest approach). On error the plan, the report and the buffers are zeroed.
 */
static FfStatus ff_pmp_pipeline(FfStatus status_in, const FfOrbit *orbit,
                                const FfPmpProblem *problem, FfPmpWork *work, FfPmpPlan *plan,
                                FfPmpOutputs *outputs, FfPmpAvoidRun *ar)
{
    FfStatus status = status_in;
    FfPmpRun run;
    if ((status == FF_OK) && (ar == NULL)) {
        status = ff_pmp_check_args(orbit, problem, NULL, NULL, outputs);
    } else if (status == FF_OK) {
        status = ff_pmp_check_args(orbit, problem, ar->avoid, ar->avoid_work, outputs);
    } else {
        /* a NULL argument reported */
    }
    if (status == FF_OK) {
        ff_pmp_run_init(&run, orbit, problem, work, plan, outputs);
        ff_pmp_run_start(&run);
        if (ar == NULL) {
            status = ff_pmp_solve_all(&run, NULL);
            if (status == FF_OK) {
                status = ff_pmp_sweep(&run, NULL, FF_PMP_SWEEP_PLAN);
            } else {
                /* reported */
            }
        } else {
            ff_pmp_avoid_start(&run, ar);
            status = ff_pmp_avoid_run(&run, ar);
        }
    } else {
        /* argument error reported */
    }
    if (status == FF_OK) {
        ff_pmp_finish_plan(&run);
        if (ar != NULL) {
            status = ff_pmp_avoid_report(&run, ar);
        } else {
            /* no report */
        }
    } else {
        /* reported */
    }
    if (status != FF_OK) {
        ff_pmp_zero_results(plan, (ar != NULL) ? ar->report : NULL, outputs);
    } else {
        /* success */
    }
    return status;
}

FfStatus ff_pmp_plan(const FfOrbit *orbit, const FfPmpProblem *problem, FfPmpWork *work,
                     FfPmpPlan *plan, FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    ff_pmp_zero_results(plan, NULL, NULL);
    if ((orbit == NULL) || (problem == NULL) || (work == NULL) || (plan == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        /* checked in the pipeline */
    }
    return ff_pmp_pipeline(status, orbit, problem, work, plan, outputs, NULL);
}

FfStatus ff_pmp_plan_avoid(const FfOrbit *orbit, const FfPmpProblem *problem,
                           const FfPmpAvoidance *avoid, FfPmpWork *work,
                           FfPmpAvoidWork *avoid_work, FfPmpPlan *plan, FfPmpAvoidReport *report,
                           FfPmpOutputs *outputs)
{
    FfStatus status = FF_OK;
    FfPmpAvoidRun ar;
    ff_pmp_zero_results(plan, report, NULL);
    if ((orbit == NULL) || (problem == NULL) || (avoid == NULL) || (work == NULL) ||
        (plan == NULL) || (report == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        /* checked in the pipeline */
    }
    ar.avoid = avoid;
    ar.avoid_work = avoid_work;
    ar.report = report;
    return ff_pmp_pipeline(status, orbit, problem, work, plan, outputs, &ar);
}
