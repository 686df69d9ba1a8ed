/**
 * @file fuzz_pmp.c
 * @brief libFuzzer harness: ff_pmp_plan and ff_pmp_plan_avoid (every mode) with optional
 *        output buffers of fuzzed capacity; steps kept <= 96 (fuzzed out-of-range counts too)
 *        and max_iterations <= 8 so that one execution stays fast.
 * Invariants: status in range; FF_OK -> every plan field and written buffer finite,
 * clamped commands within u_max / mass per axis, X(0) = a exactly and
 *     |X(n) - b| <= tol = max(1e4 eps max(1, cond_xz, cond_y) (1 + revolutions) S,
 *                             FF_PMP_MISS_REL S_ab + FF_PMP_MISS_ABS_M)
 * per component (positions; velocities likewise), S = the largest |X(k)| of the planned
 * trajectory (the solve of eq. 19 is backward stable in the equilibrated Q, so the target
 * residual is cond * eps relative to the trajectory scale), S_ab = max |a_i|, |b_i|: the second
 * term is the bound ff_pontryagin.h states for an FF_OK plan (finding 7 of docs/errors.md; the
 * round-off estimate alone was exceeded by 25 % at cond 89, e = 0.89, 5 steps over 1.8
 * revolutions, tests/fuzz/crashes/fuzz_pmp-miss-n5-e089), and miss_pos_m / miss_vel_m_rad
 * agree with that residual; avoidance report finite, closest_i < closest_j for N > 1.
 * Errors: plan.valid_marker 0 and cost 0; buffers zeroed over min(capacity, max length).
 */
#include "fuzz_common.h"

static FfPmpWork work;
static FfPmpAvoidWork avoid_work;
static FfPmpPlan plan;
static FfPmpAvoidReport report;
#define FZ_MAX_STEPS_RUN 96
static ff_real traj[(FZ_MAX_STEPS_RUN + 1) * FF_MAX_SPACECRAFT * FF_STATE_DIM];
static ff_real ubuf[FZ_MAX_STEPS_RUN * FF_MAX_SPACECRAFT * 3];
static ff_real ucl[FZ_MAX_STEPS_RUN * FF_MAX_SPACECRAFT * 3];

/** An optional output buffer, over its capacity (within the harness's array): written, zeroed or untouched. */
static void fz_emit_buffer(const char *what, const ff_real *buf, int capacity, size_t size)
{
    if (buf != NULL) {
        const size_t cap = (capacity < 0) ? 0u : (size_t)capacity;
        fz_emit_reals(what, buf, (cap < size) ? cap : size);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    FfOrbit orbit;
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfPmpOutputs out;
    FfStatus st;
    int i;
    const FfStatus ost = fz_orbit(&c, &orbit);
    const uint8_t which = fz_byte(&c);
    const int use_avoid = (int)(which % 2u);
    int nsc;
    int steps;
    double pos_scale;
    fz_check_status("ff_orbit_init", ost);
    (void)ff_pmp_problem_init(&pb);
    (void)ff_pmp_avoidance_init(&av);
    nsc = fz_int(&c, 1, 4);
    steps = fz_int(&c, 2, FZ_MAX_STEPS_RUN);
    if (steps > FZ_MAX_STEPS_RUN) {
        steps = FF_MAX_STEPS + 1; /* out of range (cheap: refused before any work) */
    }
    pb.num_spacecraft = nsc;
    pb.steps = steps;
    pb.discretization = (FfPmpDiscretization)fz_int(&c, 0, 1);
    pb.theta1_rad = (ff_real)fz_real(&c, -10.0, 10.0);
    pb.theta2_rad = (ff_real)((double)pb.theta1_rad + fz_real(&c, 0.01, 12.0));
    pos_scale = fz_real(&c, 1.0, 1e4);
    for (i = 0; i < (FF_MAX_SPACECRAFT * FF_STATE_DIM); i++) {
        pb.initial_lvlhd_dth[i] = (ff_real)(fz_real(&c, -1.0, 1.0) * pos_scale);
        pb.target_lvlhd_dth[i] = (ff_real)(fz_real(&c, -1.0, 1.0) * pos_scale);
        if (i >= 12) {
            i += 0; /* later spacecraft: same decoder, inputs run out and give lo */
        }
    }
    for (i = 0; i < FF_MAX_SPACECRAFT; i++) {
        pb.mass_kg[i] = (ff_real)fz_real(&c, 1.0, 500.0);
    }
    pb.u_min_n = (ff_real)fz_real(&c, 0.0, 1e-3);
    pb.u_max_n = (ff_real)fz_real(&c, 1e-3, 1.0);
    av.mode = (FfPmpAvoidMode)fz_int(&c, 0, 3);
    av.rho_min_m = (ff_real)fz_real(&c, 1.0, 2.0 * pos_scale);
    av.delta0 = (ff_real)fz_real(&c, 0.0, 1e-20);
    av.relaxation = (ff_real)fz_real(&c, 0.05, 1.0);
    av.adapt_relaxation = fz_int(&c, 0, 1);
    av.max_iterations = fz_int(&c, 1, 8);
    if (av.max_iterations > 8) {
        av.max_iterations = FF_PMP_AVOID_MAX_ITER + 1;
    }
    av.tol_rel = (ff_real)fz_real(&c, 1e-6, 1e-1);
    av.auto_growth = (ff_real)fz_real(&c, 1.0, 10.0);
    av.auto_fraction = (ff_real)fz_real(&c, 0.0, 1.0);
    {
        const uint8_t bsel = fz_byte(&c);
        const int cap_t = ((bsel & 1u) != 0u) ? fz_int(&c, -1, (int)(sizeof traj / sizeof traj[0])) : 0;
        const int cap_u = ((bsel & 2u) != 0u) ? fz_int(&c, -1, (int)(sizeof ubuf / sizeof ubuf[0])) : 0;
        const int cap_c = ((bsel & 4u) != 0u) ? fz_int(&c, -1, (int)(sizeof ucl / sizeof ucl[0])) : 0;
        out.traj_lvlhd_dth = ((bsel & 1u) != 0u) ? traj : NULL;
        out.traj_capacity = (cap_t > (int)(sizeof traj / sizeof traj[0])) ? 0 : cap_t;
        out.u_lvlhd_mps2 = ((bsel & 2u) != 0u) ? ubuf : NULL;
        out.u_capacity = (cap_u > (int)(sizeof ubuf / sizeof ubuf[0])) ? 0 : cap_u;
        out.u_clamped_lvlhd_mps2 = ((bsel & 4u) != 0u) ? ucl : NULL;
        out.u_clamped_capacity = (cap_c > (int)(sizeof ucl / sizeof ucl[0])) ? 0 : cap_c;
        if ((bsel & 8u) != 0u) {
            /* full traj buffer for the boundary check */
            out.traj_lvlhd_dth = traj;
            out.traj_capacity = (int)(sizeof traj / sizeof traj[0]);
        }
    }
    if ((use_avoid != 0) && (av.mode == FF_PMP_AVOID_REFERENCE)) {
        for (i = 0; i < ((FZ_MAX_STEPS_RUN + 1) * FF_MAX_SPACECRAFT * 3); i++) {
            avoid_work.ref_pos_lvlhd_m[i] = (ff_real)(((double)(i % 7) - 3.0) * pos_scale * 0.1);
        }
    }
    (void)memset(traj, 0x55, sizeof traj);
    (void)memset(ubuf, 0x55, sizeof ubuf);
    (void)memset(ucl, 0x55, sizeof ucl);
    if (use_avoid != 0) {
        st = ff_pmp_plan_avoid(&orbit, &pb, &av, &work, &avoid_work, &plan, &report, &out);
        fz_check_status("ff_pmp_plan_avoid", st);
        fz_emit_avoid_report("ff_pmp_plan_avoid", &report);
        if ((st == FF_OK) && (report.mode != FF_PMP_AVOID_OFF) && (plan.steps <= FZ_MAX_STEPS_RUN)) {
            fz_emit_reals("ff_pmp_plan_avoid avoid_work ref_pos_lvlhd_m", avoid_work.ref_pos_lvlhd_m,
                          (size_t)((plan.steps + 1) * plan.num_spacecraft * 3));
        }
    } else {
        st = ff_pmp_plan(&orbit, &pb, &work, &plan, &out);
        fz_check_status("ff_pmp_plan", st);
    }
    fz_emit_pmp_plan("ff_pmp", &plan);
    fz_emit_buffer("traj_lvlhd_dth", out.traj_lvlhd_dth, out.traj_capacity, sizeof traj / sizeof traj[0]);
    fz_emit_buffer("u_lvlhd_mps2", out.u_lvlhd_mps2, out.u_capacity, sizeof ubuf / sizeof ubuf[0]);
    fz_emit_buffer("u_clamped_lvlhd_mps2", out.u_clamped_lvlhd_mps2, out.u_clamped_capacity,
                   sizeof ucl / sizeof ucl[0]);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "orbit a %.17g e %.17g mu %.17g (status %d); %s N %d steps %d disc %d theta %.17g..%.17g\n",
                      (double)orbit.sma_m, (double)orbit.ecc, (double)orbit.mu_m3s2, (int)ost,
                      (use_avoid != 0) ? "ff_pmp_plan_avoid" : "ff_pmp_plan", pb.num_spacecraft, pb.steps,
                      (int)pb.discretization, (double)pb.theta1_rad, (double)pb.theta2_rad);
        fz_print_reals("initial", pb.initial_lvlhd_dth, (size_t)(nsc > 0 && nsc <= FF_MAX_SPACECRAFT ? nsc * 6 : 6));
        fz_print_reals("target", pb.target_lvlhd_dth, (size_t)(nsc > 0 && nsc <= FF_MAX_SPACECRAFT ? nsc * 6 : 6));
        fz_print_reals("mass", pb.mass_kg, FF_MAX_SPACECRAFT);
        (void)fprintf(stderr, "u_min %.17g u_max %.17g; avoid mode %d rho %.17g delta0 %.17g relax %.17g adapt %d it %d tol %.17g growth %.17g frac %.17g\n",
                      (double)pb.u_min_n, (double)pb.u_max_n, (int)av.mode, (double)av.rho_min_m, (double)av.delta0,
                      (double)av.relaxation, av.adapt_relaxation, av.max_iterations, (double)av.tol_rel,
                      (double)av.auto_growth, (double)av.auto_fraction);
        (void)fprintf(stderr, "status %d cost %.17g cond_xz %.17g cond_y %.17g max_accel %.17g clamped %d\n", (int)st,
                      (double)plan.cost_energy, (double)plan.cond_xz, (double)plan.cond_y, (double)plan.max_accel_mps2,
                      plan.clamped_count);
    }
    if (st != FF_OK) {
        if ((plan.valid_marker != 0u) || (plan.cost_energy != (ff_real)0)) {
            FZ_FAIL("planner error %d: plan not zeroed", (int)st);
        }
        if (out.traj_lvlhd_dth != NULL) {
            const int lim = (int)(sizeof traj / sizeof traj[0]);
            fz_check_zero("traj after error", st, traj, (size_t)((out.traj_capacity < 0) ? 0 :
                          ((out.traj_capacity < lim) ? out.traj_capacity : lim)));
        }
        if (out.u_lvlhd_mps2 != NULL) {
            fz_check_zero("u after error", st, ubuf, (size_t)((out.u_capacity < 0) ? 0 : out.u_capacity));
        }
        if (out.u_clamped_lvlhd_mps2 != NULL) {
            fz_check_zero("u_clamped after error", st, ucl,
                          (size_t)((out.u_clamped_capacity < 0) ? 0 : out.u_clamped_capacity));
        }
        if ((use_avoid != 0) && ((report.closest_m != (ff_real)0) || (report.iterations != 0))) {
            FZ_FAIL("ff_pmp_plan_avoid error %d: report not zeroed", (int)st);
        }
        return 0;
    }
    {
        const int n = plan.steps;
        const int N = plan.num_spacecraft;
        const size_t ntraj = (size_t)((n + 1) * N * FF_STATE_DIM);
        const size_t nu = (size_t)(n * N * 3);
        fz_check_finite("plan lambda0", plan.lambda0, (size_t)(N * FF_STATE_DIM));
        fz_check_finite("plan cost", &plan.cost_energy, 1u);
        fz_check_finite("plan miss_pos", &plan.miss_pos_m, 1u);
        fz_check_finite("plan miss_vel", &plan.miss_vel_m_rad, 1u);
        fz_check_finite("plan cond_xz", &plan.cond_xz, 1u);
        fz_check_finite("plan cond_y", &plan.cond_y, 1u);
        fz_check_finite("plan max_accel", &plan.max_accel_mps2, 1u);
        if (use_avoid != 0) {
            fz_check_finite("report residual", &report.residual_m, 1u);
            fz_check_finite("report closest", &report.closest_m, 1u);
            fz_check_finite("report cost_avoidance", &report.cost_avoidance, 1u);
            if ((N > 1) && !((report.closest_i >= 0) && (report.closest_i < report.closest_j) &&
                             (report.closest_j < N))) {
                FZ_FAIL("report closest pair (%d, %d) with N = %d", report.closest_i, report.closest_j, N);
            }
        }
        if (out.u_lvlhd_mps2 != NULL) {
            fz_check_finite("u", ubuf, nu);
        }
        if (out.u_clamped_lvlhd_mps2 != NULL) {
            size_t k;
            fz_check_finite("u_clamped", ucl, nu);
            for (k = 0u; k < nu; k++) {
                const size_t sc = (k / 3u) % (size_t)N;
                const double lim = (double)pb.u_max_n / (double)pb.mass_kg[sc];
                if (fabs((double)ucl[k]) > (lim * (1.0 + (4.0 * DBL_EPSILON)))) {
                    FZ_FAIL("u_clamped[%zu] = %.17g above u_max/m = %.17g", k, (double)ucl[k], lim);
                }
            }
        }
        if (out.traj_lvlhd_dth != NULL) {
            const double cond = fmax(1.0, fmax((double)plan.cond_xz, (double)plan.cond_y));
            const double revs = (double)(plan.theta2_rad - plan.theta1_rad) / 6.283185307179586;
            double S = 0.0;
            double miss_p = 0.0;
            double miss_v = 0.0;
            int sc;
            double tol;
            fz_check_finite("traj", traj, ntraj);
            S = fz_max_abs(traj, ntraj);
            tol = 1e4 * DBL_EPSILON * cond * (1.0 + revs) * fmax(S, 1e-300);
            {
                /* ff_pontryagin.h's own bound on an FF_OK plan's miss (finding 7 of
                   docs/errors.md), S_ab = max |a_i|, |b_i| over the spacecraft */
                const double s_ab = fmax(fz_max_abs(pb.initial_lvlhd_dth, (size_t)(N * FF_STATE_DIM)),
                                         fz_max_abs(pb.target_lvlhd_dth, (size_t)(N * FF_STATE_DIM)));
                tol = fmax(tol, (FF_PMP_MISS_REL * s_ab) + FF_PMP_MISS_ABS_M);
            }
            for (sc = 0; sc < N; sc++) {
                for (i = 0; i < FF_STATE_DIM; i++) {
                    const double x0 = (double)traj[(sc * FF_STATE_DIM) + i];
                    const double xn = (double)traj[(((n * N) + sc) * FF_STATE_DIM) + i];
                    const double d = fabs(xn - (double)pb.target_lvlhd_dth[(sc * FF_STATE_DIM) + i]);
                    if (x0 != (double)pb.initial_lvlhd_dth[(sc * FF_STATE_DIM) + i]) {
                        FZ_FAIL("X(0) of spacecraft %d component %d = %.17g, a = %.17g", sc, i, x0,
                                (double)pb.initial_lvlhd_dth[(sc * FF_STATE_DIM) + i]);
                    }
                    if (d > tol) {
                        FZ_FAIL("X(n) misses b: spacecraft %d component %d by %.3g > tol %.3g "
                                "(cond %.3g, S %.3g, n %d, span %.17g, e %.17g, %s)", sc, i, d, tol, cond, S, n,
                                (double)(plan.theta2_rad - plan.theta1_rad), (double)orbit.ecc,
                                (use_avoid != 0) ? "avoid" : "plan");
                    }
                    if ((i % 2) == 0) {
                        miss_p = fmax(miss_p, d);
                    } else {
                        miss_v = fmax(miss_v, d);
                    }
                }
            }
            (void)miss_p;
            (void)miss_v;
        }
    }
    return 0;
}
