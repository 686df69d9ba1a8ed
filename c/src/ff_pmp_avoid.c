/**
 * @file ff_pmp_avoid.c
 * @brief Collision avoidance of the Pontryagin planner (eq. 10, ff_pontryagin.h): the penalty
 *        gradient D(k), closest-approach statistics, the settings' checks, the damped
 *        fixed-point iteration with weight continuation, and the reference resampling.
 */
#include <stddef.h>

#include "ff_pmp_internal.h"
#include "ff_pmp_run.h"

/** Position (x, y, z) LVLH_D of a state [x, x', z, z', y, y']. */
static void ff_pmp_pos(const ff_real s[FF_STATE_DIM], ff_real p[3])
{
    p[0] = s[FF_LVLHD_X];
    p[1] = s[FF_LVLHD_Y];
    p[2] = s[FF_LVLHD_Z];
}

/**
 * D = -dL/dX of the avoidance penalty at one node (internal scaling), on the position
 * slots of each state: for each pair i < j with rho_ij < rho_min,
 * D_i += 2 delta (rho_min - rho_ij) e_ij, D_j -= the same, e_ij = (r_i - r_j)/rho_ij, or
 * +x_D when rho_ij < FF_PMP_COINCIDENT_REL rho_min (no division by a vanishing distance).
 * Returns 1 if any pair is active.
 */
static int ff_pmp_avoid_d(const ff_real *pos, int n_sc, ff_real rho_min, ff_real delta,
                          ff_real d[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    const ff_real rho_min2 = rho_min * rho_min;
    const ff_real eps = FF_R(FF_PMP_COINCIDENT_REL) * rho_min;
    int active = 0;
    int i;
    int j;
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
        d[i] = FF_R(0.0);
    }
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        for (j = i + 1; (j < FF_MAX_SPACECRAFT) && (j < n_sc); ++j) {
            ff_real dx = pos[(i * 3) + 0] - pos[(j * 3) + 0];
            ff_real dy = pos[(i * 3) + 1] - pos[(j * 3) + 1];
            ff_real dz = pos[(i * 3) + 2] - pos[(j * 3) + 2];
            ff_real r2 = (dx * dx) + (dy * dy) + (dz * dz);
            if (r2 < rho_min2) {
                ff_real r = FF_SQRT(r2);
                ff_real gx;
                ff_real gy;
                ff_real gz;
                ff_real mag = FF_R(2.0) * delta * (rho_min - r);
                if (r > eps) {
                    gx = mag * (dx / r);
                    gy = mag * (dy / r);
                    gz = mag * (dz / r);
                } else {
                    gx = mag; /* coincident: +x_D for i, -x_D for j */
                    gy = FF_R(0.0);
                    gz = FF_R(0.0);
                }
                d[(i * FF_STATE_DIM) + FF_LVLHD_X] += gx;
                d[(i * FF_STATE_DIM) + FF_LVLHD_Y] += gy;
                d[(i * FF_STATE_DIM) + FF_LVLHD_Z] += gz;
                d[(j * FF_STATE_DIM) + FF_LVLHD_X] -= gx;
                d[(j * FF_STATE_DIM) + FF_LVLHD_Y] -= gy;
                d[(j * FF_STATE_DIM) + FF_LVLHD_Z] -= gz;
                active = 1;
            } else {
                /* pair inactive */
            }
        }
    }
    return active;
}

/** Closest pair and penalty sum (interior nodes only) of N positions at node k. */
static void ff_pmp_avoid_stats(const ff_real *pos, int k, int steps, FfPmpAvoidCtx *av)
{
    const ff_real rho_min2 = av->rho_min * av->rho_min;
    int i;
    int j;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
        for (j = i + 1; (j < FF_MAX_SPACECRAFT) && (j < av->n_sc); ++j) {
            ff_real dx = pos[(i * 3) + 0] - pos[(j * 3) + 0];
            ff_real dy = pos[(i * 3) + 1] - pos[(j * 3) + 1];
            ff_real dz = pos[(i * 3) + 2] - pos[(j * 3) + 2];
            ff_real r2 = (dx * dx) + (dy * dy) + (dz * dz);
            if ((av->ci < 0) || (r2 < av->closest2)) {
                av->closest2 = r2;
                av->ci = i;
                av->cj = j;
                av->ck = k;
            } else {
                /* not closer */
            }
            if ((r2 < rho_min2) && (k > 0) && (k < steps)) {
                ff_real e = av->rho_min - FF_SQRT(r2);
                av->pen_sum += e * e;
                av->stats_active = 1;
            } else {
                /* outside the penalty */
            }
        }
    }
}

/**
 * The update of ref(k) towards the plan's positions pos (::FfPmpRefUpdate) and the residual
 * max |X(k) - ref(k)| before it.
 */
static void ff_pmp_ref_update(FfPmpAvoidCtx *av, const ff_real pos[FF_MAX_SPACECRAFT * 3],
                              ff_real *ref)
{
    int i;
    int c;
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
        ff_real e2 = FF_R(0.0);
        ff_real e;
        for (c = 0; c < 3; ++c) {
            ff_real dd = pos[(i * 3) + c] - ref[(i * 3) + c];
            if (av->parts.update == FF_PMP_REF_COPY) {
                ref[(i * 3) + c] = pos[(i * 3) + c]; /* first reference: a copy of the plan */
                dd = FF_R(0.0);
            } else {
                ref[(i * 3) + c] += av->omega * dd;
            }
            e2 += dd * dd;
        }
        e = FF_SQRT(e2);
        av->residual = (e > av->residual) ? e : av->residual;
    }
}

void ff_pmp_avoid_node(FfPmpAvoidCtx *av, const ff_real *x, int k, int steps,
                       ff_real dp[FF_MAX_SPACECRAFT * FF_STATE_DIM],
                       ff_real dn[FF_MAX_SPACECRAFT * FF_STATE_DIM])
{
    ff_real *ref = (av->ref != NULL) ? &av->ref[k * av->n_sc * 3] : NULL;
    ff_real pos[FF_MAX_SPACECRAFT * 3];
    int i;
    for (i = 0; i < (FF_MAX_SPACECRAFT * 3); ++i) {
        pos[i] = FF_R(0.0);
    }
    if (ref == NULL) {
        /* ::FF_PMP_AVOID_OFF: statistics of the plan only (no forcing, update or next S) */
        ref = pos;
    } else {
        /* reference given */
    }
    if (av->parts.forcing != 0) {
        (void)ff_pmp_avoid_d(ref, av->n_sc, av->rho_min, av->delta_int, dp);
    } else {
        /* plan without penalty */
    }
    if (x != NULL) {
        for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < av->n_sc); ++i) {
            ff_pmp_pos(&x[i * FF_STATE_DIM], &pos[i * 3]);
        }
    } else {
        /* no plan */
    }
    if ((av->parts.stats_ref != 0) || (x == NULL)) {
        ff_pmp_avoid_stats(ref, k, steps, av);
    } else {
        ff_pmp_avoid_stats(pos, k, steps, av);
    }
    if ((av->parts.update != FF_PMP_REF_KEEP) && (x != NULL)) {
        ff_pmp_ref_update(av, pos, ref);
    } else {
        /* reference kept */
    }
    if (av->parts.next_s != 0) {
        int act = ff_pmp_avoid_d(ref, av->n_sc, av->rho_min, av->delta_int, dn);
        if ((act != 0) && (k > 0) && (k < steps)) {
            av->next_active = 1;
        } else {
            /* inactive, or an end node */
        }
    } else {
        /* no next S/V */
    }
}

FfStatus ff_pmp_avoidance_init(FfPmpAvoidance *avoid)
{
    FfStatus status = FF_OK;
    if (avoid == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else {
        avoid->mode = FF_PMP_AVOID_OFF;
        avoid->rho_min_m = FF_R(50.0);
        avoid->delta0 = FF_R(0.0);
        avoid->relaxation = FF_R(0.5);
        avoid->adapt_relaxation = 1;
        avoid->warm_start = 0;
        avoid->max_iterations = FF_PMP_AVOID_MAX_ITER;
        avoid->tol_rel = FF_R(1.0e-3);
        avoid->auto_growth = FF_R(4.0);
        avoid->auto_fraction = FF_R(0.9);
    }
    return status;
}

FfStatus ff_pmp_avoidance_unit_weight(const FfOrbit *orbit, ff_real *delta0)
{
    FfStatus status = FF_OK;
    if (delta0 != NULL) {
        *delta0 = FF_R(0.0);
    } else {
        /* reported below */
    }
    if ((orbit == NULL) || (delta0 == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else {
        status = ff_orbit_check(orbit);
    }
    if (status == FF_OK) {
        ff_real g4 = ff_pmp_gamma4(orbit);
        *delta0 = FF_R(1.0) / (g4 * g4);
    } else {
        /* error reported */
    }
    return status;
}

/**
 * Argument checks of the avoidance settings (after the problem checks). The settings are
 * validated in every mode, ::FF_PMP_AVOID_OFF included (it uses none of them, but a NaN or
 * out-of-range setting is a bad input all the same); only the auto-specific ones (delta0 > 0,
 * continuation) and the reference are checked in their modes alone.
 */
FfStatus ff_pmp_check_avoid_values(const FfPmpAvoidance *av)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode m = av->mode;
    if ((ff_is_finite(av->rho_min_m) == 0) || (ff_is_finite(av->delta0) == 0) ||
        (ff_is_finite(av->relaxation) == 0) || (ff_is_finite(av->tol_rel) == 0) ||
        (ff_is_finite(av->auto_growth) == 0) || (ff_is_finite(av->auto_fraction) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if (av->rho_min_m <= FF_R(0.0)) {
        status = FF_ERR_RHO_MIN_RANGE;
    } else if ((av->delta0 < FF_R(0.0)) ||
               ((m == FF_PMP_AVOID_AUTO) && (av->delta0 <= FF_R(0.0)))) {
        status = FF_ERR_WEIGHT_RANGE;
    } else if ((av->relaxation <= FF_R(0.0)) || (av->relaxation > FF_R(1.0))) {
        status = FF_ERR_RELAXATION_RANGE;
    } else if ((av->max_iterations < 1) || (av->max_iterations > FF_PMP_AVOID_MAX_ITER)) {
        status = FF_ERR_ITERATIONS_RANGE;
    } else if (av->tol_rel <= FF_R(0.0)) {
        status = FF_ERR_TOLERANCE_RANGE;
    } else if ((m == FF_PMP_AVOID_AUTO) &&
               ((av->auto_growth <= FF_R(1.0)) || (av->auto_fraction <= FF_R(0.0)) ||
                (av->auto_fraction > FF_R(1.0)))) {
        status = FF_ERR_CONTINUATION_RANGE;
    } else if ((av->warm_start != 0) && (av->warm_start != 1)) {
        status = FF_ERR_BAD_MODE;
    } else {
        status = FF_OK;
    }
    return status;
}

FfStatus ff_pmp_check_avoid(const FfPmpAvoidance *av, const FfPmpAvoidWork *aw,
                            const FfPmpProblem *pb)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode m = av->mode;
    if ((m != FF_PMP_AVOID_OFF) && (m != FF_PMP_AVOID_FIXED) && (m != FF_PMP_AVOID_AUTO) &&
        (m != FF_PMP_AVOID_REFERENCE)) {
        status = FF_ERR_BAD_MODE;
    } else if ((m != FF_PMP_AVOID_OFF) && (aw == NULL)) {
        status = FF_ERR_NULL_POINTER; /* only OFF runs without a reference workspace */
    } else {
        status = ff_pmp_check_avoid_values(av);
    }
    if ((status == FF_OK) &&
        ((m == FF_PMP_AVOID_REFERENCE) ||
         ((av->warm_start == 1) && ((m == FF_PMP_AVOID_FIXED) || (m == FF_PMP_AVOID_AUTO)))) &&
        (ff_all_finite(aw->ref_pos_lvlhd_m, (pb->steps + 1) * pb->num_spacecraft * 3) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else {
        /* checked, or no reference read */
    }
    return status;
}

/** 1 if a pair of the states (6 per spacecraft) is closer than rho_min. */
static int ff_pmp_states_violate(const ff_real *states, int n_sc, ff_real rho_min)
{
    ff_real pos[FF_MAX_SPACECRAFT * 3];
    ff_real d[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    int i;
    for (i = 0; i < (FF_MAX_SPACECRAFT * 3); ++i) {
        pos[i] = FF_R(0.0);
    }
    for (i = 0; (i < FF_MAX_SPACECRAFT) && (i < n_sc); ++i) {
        ff_pmp_pos(&states[i * FF_STATE_DIM], &pos[i * 3]);
    }
    return ff_pmp_avoid_d(pos, n_sc, rho_min, FF_R(1.0), d);
}

/** (auto_fraction rho_min)^2 [m^2]: the squared closest approach ::FF_PMP_AVOID_AUTO aims at. */
static ff_real ff_pmp_auto_target2(const FfPmpAvoidance *avoid)
{
    return (avoid->auto_fraction * avoid->rho_min_m) * (avoid->auto_fraction * avoid->rho_min_m);
}

/**
 * With adapt_relaxation, omega after an iteration (res_prev < 0: the first at this weight):
 * halved (down to relaxation / 1024) when the residual did not decrease, grown back by 1.25
 * towards the caller's omega when it more than halved (keeps omega near the largest stable
 * relaxation, which the slowest error modes need).
 */
static void ff_pmp_adapt_relaxation(FfPmpAvoidRun *ar, ff_real res_prev)
{
    const FfPmpAvoidance *avoid = ar->avoid;
    FfPmpAvoidCtx *av = &ar->av;
    const ff_real omega_min = avoid->relaxation / FF_R(1024.0);
    if ((avoid->adapt_relaxation != 0) && (res_prev >= FF_R(0.0)) && (av->residual >= res_prev)) {
        av->omega = ((FF_R(0.5) * av->omega) > omega_min) ? (FF_R(0.5) * av->omega) : omega_min;
    } else if ((avoid->adapt_relaxation != 0) && (res_prev >= FF_R(0.0)) &&
               (av->residual < (FF_R(0.5) * res_prev))) {
        av->omega = ((FF_R(1.25) * av->omega) < avoid->relaxation) ? (FF_R(1.25) * av->omega)
                                                                    : avoid->relaxation;
    } else {
        /* omega kept */
    }
}

/**
 * After an iteration whose residual is within tol: the end of the iteration (the auto mode's
 * goal, or convergence: returns 1), or in ::FF_PMP_AVOID_AUTO the next weight of the
 * continuation (res_prev reset). D is linear in delta0, so the S(n-1) of the relaxed
 * reference just scales with it.
 */
static int ff_pmp_avoid_next(FfPmpAvoidRun *ar, ff_real tol, ff_real *res_prev)
{
    const FfPmpAvoidance *avoid = ar->avoid;
    FfPmpAvoidCtx *av = &ar->av;
    FfPmpAvoidReport *report = ar->report;
    const ff_real settled = FF_R(FF_PMP_AUTO_TOL_FACTOR) * tol;
    int done = 0;
    int i;
    if ((avoid->mode == FF_PMP_AVOID_AUTO) && (av->closest2 >= ff_pmp_auto_target2(avoid)) &&
        (av->residual <= settled)) {
        done = 1; /* a settled plan keeps the distance: the goal of the auto mode */
        report->auto_reached = 1;
    } else if ((avoid->mode == FF_PMP_AVOID_AUTO) && (report->endpoint_violation == 0) &&
               (av->residual <= settled) && (report->auto_steps < FF_PMP_AUTO_MAX_STEPS)) {
        ar->delta0 *= avoid->auto_growth;
        av->delta_int *= avoid->auto_growth;
        for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); ++i) {
            av->s[i] *= avoid->auto_growth;
        }
        report->auto_steps++;
        report->converged = 0;
        *res_prev = FF_R(-1.0);
    } else if (report->converged != 0) {
        done = 1;
    } else {
        /* iterate on */
    }
    return done;
}

/**
 * The damped iteration (modes FIXED and AUTO) from r_1 with its S(n-1) in av.s: each
 * iteration solves eq. (19) with that S and runs one ::FF_PMP_SWEEP_ITERATE sweep.
 */
static FfStatus ff_pmp_avoid_iterate(FfPmpRun *run, FfPmpAvoidRun *ar)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidance *avoid = ar->avoid;
    FfPmpAvoidCtx *av = &ar->av;
    FfPmpAvoidReport *report = ar->report;
    const ff_real tol = avoid->tol_rel * avoid->rho_min_m;
    ff_real res_prev = FF_R(-1.0);
    int done = 0;
    int it;

    av->omega = avoid->relaxation;
    report->converged = 0;
    report->auto_steps = 1;
    for (it = 0; (it < FF_PMP_AVOID_MAX_ITER) && (it < avoid->max_iterations) && (done == 0) &&
                 (status == FF_OK);
         ++it) {
        status = ff_pmp_solve_all(run, av->s);
        if (status == FF_OK) {
            report->relaxation_final = av->omega;
            status = ff_pmp_sweep(run, av, FF_PMP_SWEEP_ITERATE);
        } else {
            /* solve failed */
        }
        if (status == FF_OK) {
            report->iterations = it + 1;
            report->residual_m = av->residual;
            report->converged = (av->residual <= tol) ? 1 : 0;
            ff_pmp_adapt_relaxation(ar, res_prev);
            res_prev = av->residual;
            done = ff_pmp_avoid_next(ar, tol, &res_prev);
        } else {
            /* error reported */
        }
    }
    if (avoid->mode == FF_PMP_AVOID_AUTO) {
        /* auto_reached set when the goal was met */
    } else {
        report->auto_steps = 0;
    }
    return status;
}

void ff_pmp_avoid_start(const FfPmpRun *run, FfPmpAvoidRun *ar)
{
    const FfPmpAvoidance *avoid = ar->avoid;
    const FfPmpProblem *pb = run->pb;
    FfPmpAvoidCtx *av = &ar->av;
    ar->delta0 = (avoid->mode == FF_PMP_AVOID_OFF) ? FF_R(0.0) : avoid->delta0;
    ar->warm = 0;
    if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
        (avoid->warm_start == 1)) {
        ar->warm = 1; /* r_1 = the caller's reference */
    } else {
        /* r_1 = the free plan (or no iteration) */
    }
    av->parts.plan = 1; /* set by each sweep from its role */
    av->parts.forcing = 0;
    av->parts.update = FF_PMP_REF_KEEP;
    av->parts.next_s = 0;
    av->parts.stats_ref = 0;
    av->n_sc = pb->num_spacecraft;
    av->omega = FF_R(1.0);
    av->delta_int = run->gamma8 * ar->delta0;
    av->rho_min = avoid->rho_min_m;
    av->ref = (avoid->mode == FF_PMP_AVOID_OFF) ? NULL : ar->avoid_work->ref_pos_lvlhd_m;
    ar->report->mode = avoid->mode;
    if (avoid->mode != FF_PMP_AVOID_OFF) {
        ar->report->endpoint_violation =
            ((ff_pmp_states_violate(pb->initial_lvlhd_dth, av->n_sc, avoid->rho_min_m) != 0) ||
             (ff_pmp_states_violate(pb->target_lvlhd_dth, av->n_sc, avoid->rho_min_m) != 0))
                ? 1
                : 0;
    } else {
        ar->report->endpoint_violation = 0;
    }
}

/**
 * The first plan: in ::FF_PMP_AVOID_REFERENCE the plan with D from the caller's reference
 * (after the S(n-1) of that reference); else the avoidance-free plan (avoidance off: the only
 * one), which becomes r_1 unless the caller's reference is the warm start.
 */
static FfStatus ff_pmp_avoid_first(FfPmpRun *run, FfPmpAvoidRun *ar)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidMode mode = ar->avoid->mode;
    FfPmpAvoidCtx *av = &ar->av;
    FfPmpSweepRole role;
    if (mode == FF_PMP_AVOID_REFERENCE) {
        status = ff_pmp_sweep(run, av, FF_PMP_SWEEP_REF_S);
        ar->report->unprotected_closest_m = FF_SQRT(av->closest2);
        role = FF_PMP_SWEEP_FORCED;
    } else if ((mode == FF_PMP_AVOID_OFF) || (ar->warm != 0)) {
        role = FF_PMP_SWEEP_PLAN_STATS;
    } else {
        role = FF_PMP_SWEEP_FREE_TO_REF;
    }
    if (status == FF_OK) {
        status = ff_pmp_solve_all(run, (mode == FF_PMP_AVOID_REFERENCE) ? av->s : NULL);
    } else {
        /* reported */
    }
    if (status == FF_OK) {
        status = ff_pmp_sweep(run, av, role);
    } else {
        /* reported */
    }
    if ((status == FF_OK) && (mode != FF_PMP_AVOID_REFERENCE)) {
        ar->report->unprotected_closest_m = FF_SQRT(av->closest2);
    } else {
        /* closest of the given reference kept, or an error */
    }
    return status;
}

FfStatus ff_pmp_avoid_run(FfPmpRun *run, FfPmpAvoidRun *ar)
{
    FfStatus status = FF_OK;
    const FfPmpAvoidance *avoid = ar->avoid;
    FfPmpAvoidCtx *av = &ar->av;
    int iterate = 0;
    status = ff_pmp_avoid_first(run, ar);
    if (status == FF_OK) {
        const int free_active = (ar->warm != 0) ? av->stats_active : av->next_active;
        ar->report->converged = 1;
        if (((avoid->mode == FF_PMP_AVOID_FIXED) || (avoid->mode == FF_PMP_AVOID_AUTO)) &&
            (free_active != 0) && (ar->delta0 > FF_R(0.0))) {
            iterate = 1;
            if (ar->warm != 0) {
                /* S(n-1) of the caller's reference r_1 (no plan swept) */
                status = ff_pmp_sweep(run, av, FF_PMP_SWEEP_REF_S);
            } else {
                /* r_1 = the free plan, its S(n-1) accumulated by the free sweep */
            }
        } else {
            /* nothing to iterate */
        }
        if ((status == FF_OK) && (iterate != 0)) {
            status = ff_pmp_avoid_iterate(run, ar);
        } else if (avoid->mode == FF_PMP_AVOID_AUTO) {
            /* no pair inside rho_min at an interior node: the free plan is the answer */
            ar->report->auto_steps = 1;
            ar->report->auto_reached = (av->closest2 >= ff_pmp_auto_target2(avoid)) ? 1 : 0;
        } else {
            /* OFF, REFERENCE, or nothing to avoid */
        }
    } else {
        /* reported */
    }
    return status;
}

FfStatus ff_pmp_avoid_report(const FfPmpRun *run, FfPmpAvoidRun *ar)
{
    FfStatus status = FF_OK;
    FfPmpAvoidReport *report = ar->report;
    const FfPmpAvoidCtx *av = &ar->av;
    report->delta0_used = ar->delta0;
    report->cost_avoidance = (ar->avoid->mode == FF_PMP_AVOID_OFF)
                                 ? FF_R(0.0)
                                 : (run->st.dtheta * ar->delta0 * av->pen_sum);
    if (run->pb->num_spacecraft > 1) {
        report->closest_m = FF_SQRT(av->closest2);
        report->closest_i = av->ci;
        report->closest_j = av->cj;
        report->closest_step = av->ck;
        report->closest_theta_rad = ff_pmp_theta(&run->st, av->ck);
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
    return status;
}

FfStatus ff_pmp_resample_reference(FfPmpAvoidWork *work, int num_spacecraft, ff_real theta_old_rad,
                                   int steps_old, ff_real theta_new_rad, int steps_new,
                                   ff_real theta2_rad)
{
    FfStatus status = FF_OK;
    if (work == NULL) {
        status = FF_ERR_NULL_POINTER;
    } else if ((ff_is_finite(theta_old_rad) == 0) || (ff_is_finite(theta_new_rad) == 0) ||
               (ff_is_finite(theta2_rad) == 0)) {
        status = FF_ERR_NOT_FINITE;
    } else if ((num_spacecraft < 1) || (num_spacecraft > FF_MAX_SPACECRAFT)) {
        status = FF_ERR_SPACECRAFT_RANGE;
    } else if ((steps_old < FF_PMP_MIN_STEPS) || (steps_old > FF_MAX_STEPS) ||
               (steps_new < FF_PMP_MIN_STEPS) || (steps_new > steps_old)) {
        status = FF_ERR_STEPS_RANGE;
    } else if ((theta_new_rad < theta_old_rad) || (theta2_rad <= theta_new_rad)) {
        status = FF_ERR_ANGLE_ORDER;
    } else if (ff_all_finite(work->ref_pos_lvlhd_m, (steps_old + 1) * num_spacecraft * 3) == 0) {
        status = FF_ERR_NOT_FINITE;
    } else {
        ff_real *ref = work->ref_pos_lvlhd_m;
        const int len = num_spacecraft * 3;
        const ff_real span_old = theta2_rad - theta_old_rad;
        const ff_real span_new = theta2_rad - theta_new_rad;
        const ff_real last_step = (ff_real)steps_old - FF_R(1.0); /* index of the last old step */
        int k;
        int i;
        for (k = 0; (k <= FF_MAX_STEPS) && (k <= steps_new); ++k) {
            /* old-grid coordinate of new node k (ff_pmp_theta's node formula on both grids) */
            const ff_real th = theta_new_rad + (span_new * ((ff_real)k / (ff_real)steps_new));
            const ff_real s = ((th - theta_old_rad) / span_old) * (ff_real)steps_old;
            const ff_real jr = FF_FLOOR(s);
            ff_real w;
            int j;
            if (k == steps_new) {
                j = steps_old - 1; /* theta2: old node steps_old itself (w = 1) */
                w = FF_R(1.0);
            } else {
                if (jr >= last_step) {
                    j = steps_old - 1; /* last old step (rounding near theta2) */
                } else if (jr < (ff_real)k) {
                    j = k; /* rounding below node k; s >= k exactly (see the header) */
                } else {
                    j = (int)jr;
                }
                w = s - (ff_real)j;
                w = (w < FF_R(0.0)) ? FF_R(0.0) : ((w > FF_R(1.0)) ? FF_R(1.0) : w);
            }
            for (i = 0; (i < (FF_MAX_SPACECRAFT * 3)) && (i < len); ++i) {
                const ff_real a = ref[(j * len) + i];
                const ff_real b = ref[((j + 1) * len) + i];
                const ff_real lo = (a < b) ? a : b;
                const ff_real hi = (a < b) ? b : a;
                /* convex combination, clamped to [lo, hi]: no overflow near the largest reals
                   (b - a could overflow), and the result never leaves its two nodes' hull */
                ff_real v = ((FF_R(1.0) - w) * a) + (w * b);
                v = (v < lo) ? lo : ((v > hi) ? hi : v);
                ref[(k * len) + i] = (w >= FF_R(1.0)) ? b : v;
            }
        }
    }
    return status;
}
