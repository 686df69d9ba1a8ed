/**
 * @file golden_cases.c
 * @brief Long planner cases of the golden replay (tests/golden/README.md), not reached by the
 *        fuzz corpus (whose plans have at most 96 steps): every status and every output of
 *        every public call, printed by the hooks of tests/fuzz/fuzz_emit.h (FZ_GOLDEN).
 *   config      the compile-time configuration and the public constants, and the defaults of
 *               ff_pmp_problem_init, ff_pmp_avoidance_init, ff_guidance_config_init
 *   gto_*       the built-in gto scenario (tests/c/gto_scenario.h; benchmarks/c/bench_pontryagin.c
 *               flies the same problem): N = 3, n = 2000 on the paper's GTO window, exact with
 *               the fixed-weight avoidance (rho_min 100 m, delta0 2.155e-11), its warm-started
 *               replan, the automatic weight, the avoidance-free plan (ff_pmp_plan and
 *               ff_pmp_plan_avoid with the penalty off) and the euler plan
 *   eo_cho2008  ff_eo_plan on Cho, Park and Choi (2008)'s worked example (a = 7780 km, e = 0.1,
 *               one revolution; the states of tests/c/test_eo.c and firmware/main.c): the plan,
 *               T(theta) and xi(theta) at 65 anomalies, delta-v at three node counts
 *   guidance    ff_guidance over the gto window (the schedule of tests/c/test_guidance.c: 58
 *               replans), avoidance on, warm start, guidance called every 2 s on a truth
 *               propagated by ff_lvlh_stm with the held command (midpoint rule)
 * Output: a header line "== <case>" per case, then the hook lines. Exit status 0.
 */
#include <stdio.h>
#include <string.h>

#include "ffcore/ffcore.h"
#include "fuzz_emit.h"
#include "gto_scenario.h"

#define GC_N_SC (3)
#define GC_STEPS (2000)
#define GC_TRAJ_LEN ((GC_STEPS + 1) * GC_N_SC * FF_STATE_DIM)
#define GC_U_LEN (GC_STEPS * GC_N_SC * 3)
#define GC_REF_LEN ((GC_STEPS + 1) * GC_N_SC * 3)
#define GC_EO_SAMPLES (65)
#define GC_GUIDANCE_DT_S (2.0)
#define GC_GUIDANCE_MAX_CALLS (7300) /* (t2 - t1) / 2 s + 1 = 7201 */

static FfPmpWork g_work;
static FfPmpAvoidWork g_avoid_work;
static FfPmpPlan g_plan;
static FfPmpAvoidReport g_report;
static ff_real g_traj[GC_TRAJ_LEN];
static ff_real g_u[GC_U_LEN];
static ff_real g_u_clamped[GC_U_LEN];
static FfEoPlan g_eo_plan;
static FfEoWork g_eo_work;
static FfGuidance g_guidance;
static ff_real g_cmd_log[GC_GUIDANCE_MAX_CALLS * FF_GUIDANCE_CMD_LEN];

static void gc_case(const char *name)
{
    (void)fflush(stdout);
    (void)printf("== %s\n", name);
}

/* ---- config ---- */

static void gc_config(void)
{
    const long cfg[7] = {(long)sizeof(ff_real), (long)FF_MAX_SOLVE_DIM, (long)FF_MAX_NODES,
                         (long)FF_DEFAULT_NODES, (long)FF_MAX_SPAN_REV, (long)FF_MAX_SPACECRAFT, (long)FF_MAX_STEPS};
    const ff_real consts[14] = {(ff_real)FF_MU_EARTH_M3S2, (ff_real)FF_MAX_ABS_ANGLE_RAD, (ff_real)FF_KEPLER_TOL_RAD,
                                (ff_real)FF_EO_STM_BASIS_COND_OK, (ff_real)FF_EO_MIN_SPAN_RAD, (ff_real)FF_EO_MAX_ECC,
                                (ff_real)FF_EO_COND_MAX, (ff_real)FF_EO_MISS_REL, (ff_real)FF_PIVOT_REL_TOL,
                                (ff_real)FF_COND_MAX, (ff_real)FF_PMP_MISS_REL, (ff_real)FF_PMP_MISS_ABS_M,
                                (ff_real)FF_PMP_MIN_MASS_KG, (ff_real)FF_PMP_COINCIDENT_REL};
    const long iconsts[6] = {(long)FF_KEPLER_MAX_ITER, (long)FF_PMP_DEFAULT_STEPS, (long)FF_PMP_AVOID_MAX_ITER,
                             (long)FF_PMP_AUTO_MAX_STEPS, (long)FF_GUIDANCE_MIN_STEPS, (long)FF_STATUS_COUNT};
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfGuidanceConfig gc;
    gc_case("config");
    fz_emit_field_ints("config", "(sizeof(ff_real) MAX_SOLVE_DIM MAX_NODES DEFAULT_NODES MAX_SPAN_REV MAX_SPACECRAFT MAX_STEPS)",
                       cfg, 7u);
    fz_emit_field_reals("config", "(MU_EARTH MAX_ABS_ANGLE KEPLER_TOL EO_STM_BASIS_COND_OK EO_MIN_SPAN EO_MAX_ECC EO_COND_MAX EO_MISS_REL PIVOT_REL_TOL COND_MAX PMP_MISS_REL PMP_MISS_ABS PMP_MIN_MASS PMP_COINCIDENT_REL)",
                        consts, 14u);
    fz_emit_field_ints("config", "(KEPLER_MAX_ITER PMP_DEFAULT_STEPS PMP_AVOID_MAX_ITER PMP_AUTO_MAX_STEPS GUIDANCE_MIN_STEPS STATUS_COUNT)",
                       iconsts, 6u);
    (void)memset(&pb, 0x55, sizeof pb);
    fz_emit_status("ff_pmp_problem_init", ff_pmp_problem_init(&pb));
    {
        const long iv[3] = {(long)pb.num_spacecraft, (long)pb.steps, (long)pb.discretization};
        const ff_real rv[4] = {pb.theta1_rad, pb.theta2_rad, pb.u_min_n, pb.u_max_n};
        fz_emit_field_ints("ff_pmp_problem_init", "(N steps discretization)", iv, 3u);
        fz_emit_field_reals("ff_pmp_problem_init", "(theta1 theta2 u_min u_max)", rv, 4u);
        fz_emit_field_reals("ff_pmp_problem_init", "initial", pb.initial_lvlhd_dth, (size_t)FF_MAX_SPACECRAFT * 6u);
        fz_emit_field_reals("ff_pmp_problem_init", "target", pb.target_lvlhd_dth, (size_t)FF_MAX_SPACECRAFT * 6u);
        fz_emit_field_reals("ff_pmp_problem_init", "mass", pb.mass_kg, (size_t)FF_MAX_SPACECRAFT);
    }
    (void)memset(&av, 0x55, sizeof av);
    fz_emit_status("ff_pmp_avoidance_init", ff_pmp_avoidance_init(&av));
    {
        const long iv[4] = {(long)av.mode, (long)av.adapt_relaxation, (long)av.warm_start, (long)av.max_iterations};
        const ff_real rv[6] = {av.rho_min_m, av.delta0, av.relaxation, av.tol_rel, av.auto_growth, av.auto_fraction};
        fz_emit_field_ints("ff_pmp_avoidance_init", "(mode adapt_relaxation warm_start max_iterations)", iv, 4u);
        fz_emit_field_reals("ff_pmp_avoidance_init", "(rho_min delta0 relaxation tol_rel auto_growth auto_fraction)",
                            rv, 6u);
    }
    (void)memset(&gc, 0x55, sizeof gc);
    fz_emit_status("ff_guidance_config_init", ff_guidance_config_init(&gc));
    {
        const long iv[5] = {(long)gc.num_spacecraft, (long)gc.steps, (long)gc.discretization, (long)gc.warm_start,
                            (long)gc.avoidance.mode};
        const ff_real rv[8] = {gc.t1_s, gc.t2_s, gc.u_min_n, gc.u_max_n, gc.replan_every_s, gc.final_replan_every_s,
                               gc.final_window_s, gc.min_replan_window_s};
        fz_emit_field_ints("ff_guidance_config_init", "(N steps discretization warm_start avoidance.mode)", iv, 5u);
        fz_emit_field_reals("ff_guidance_config_init", "(t1 t2 u_min u_max replan_every final_replan_every final_window min_replan_window)",
                            rv, 8u);
        fz_emit_field_reals("ff_guidance_config_init", "target", gc.target_lvlhd_dt, (size_t)FF_MAX_SPACECRAFT * 6u);
        fz_emit_field_reals("ff_guidance_config_init", "mass", gc.mass_kg, (size_t)FF_MAX_SPACECRAFT);
    }
}

/* ---- gto: Pontryagin plans ---- */

static void gc_gto_orbit(FfOrbit *o)
{
    fz_emit_status("ff_orbit_init", ff_orbit_init(o, (ff_real)GTO_SMA_M, (ff_real)GTO_ECC, (ff_real)GTO_MU_M3S2));
    fz_emit_orbit("ff_orbit_init", o);
}

/** The gto problem: window from ff_time_to_true, states from LVLH_D d/dt to d/dtheta. */
static void gc_gto_problem(const FfOrbit *o, FfPmpDiscretization disc, FfPmpProblem *pb)
{
    int i;
    int j;
    (void)ff_pmp_problem_init(pb);
    fz_emit_status("ff_time_to_true(t1)", ff_time_to_true(o, (ff_real)GTO_T1_S, &pb->theta1_rad));
    fz_emit_status("ff_time_to_true(t2)", ff_time_to_true(o, (ff_real)GTO_T2_S, &pb->theta2_rad));
    pb->num_spacecraft = GC_N_SC;
    pb->steps = GC_STEPS;
    pb->discretization = disc;
    for (i = 0; i < GC_N_SC; i++) {
        ff_real a[FF_STATE_DIM];
        ff_real b[FF_STATE_DIM];
        for (j = 0; j < FF_STATE_DIM; j++) {
            a[j] = (ff_real)gto_initial_lvlhd_dt[i][j];
            b[j] = (ff_real)gto_target_lvlhd_dt[i][j];
        }
        fz_emit_status("ff_lvlh_state_dt_to_dth(a)",
                       ff_lvlh_state_dt_to_dth(o, pb->theta1_rad, a, &pb->initial_lvlhd_dth[FF_STATE_DIM * i]));
        fz_emit_status("ff_lvlh_state_dt_to_dth(b)",
                       ff_lvlh_state_dt_to_dth(o, pb->theta2_rad, b, &pb->target_lvlhd_dth[FF_STATE_DIM * i]));
        pb->mass_kg[i] = (ff_real)GTO_MASS_KG;
    }
    pb->u_min_n = (ff_real)GTO_U_MIN_N;
    pb->u_max_n = (ff_real)GTO_U_MAX_N;
    {
        const ff_real window[2] = {pb->theta1_rad, pb->theta2_rad};
        fz_emit_reals("problem (theta1 theta2)", window, 2u);
    }
    fz_emit_reals("problem initial_lvlhd_dth", pb->initial_lvlhd_dth, (size_t)GC_N_SC * FF_STATE_DIM);
    fz_emit_reals("problem target_lvlhd_dth", pb->target_lvlhd_dth, (size_t)GC_N_SC * FF_STATE_DIM);
}

/** Every output buffer, zeroed. */
static void gc_outputs(FfPmpOutputs *out)
{
    (void)memset(g_traj, 0, sizeof g_traj);
    (void)memset(g_u, 0, sizeof g_u);
    (void)memset(g_u_clamped, 0, sizeof g_u_clamped);
    {
        const FfPmpOutputs all = {g_traj, GC_TRAJ_LEN, g_u, GC_U_LEN, g_u_clamped, GC_U_LEN};
        *out = all;
    }
}

/** A plan's fields and buffers: hashes, plus the states X(k) at k = 0, n/4, ..., n. */
static void gc_emit_plan_outputs(const char *what)
{
    int q;
    fz_emit_pmp_plan(what, &g_plan);
    fz_emit_field_reals(what, "traj_lvlhd_dth", g_traj, GC_TRAJ_LEN);
    fz_emit_field_reals(what, "u_lvlhd_mps2", g_u, GC_U_LEN);
    fz_emit_field_reals(what, "u_clamped_lvlhd_mps2", g_u_clamped, GC_U_LEN);
    for (q = 0; q <= 4; q++) {
        char name[64];
        (void)snprintf(name, sizeof name, "traj X(%d)", (q * GC_STEPS) / 4);
        fz_emit_field_reals(what, name, &g_traj[((q * GC_STEPS) / 4) * GC_N_SC * FF_STATE_DIM],
                            (size_t)GC_N_SC * FF_STATE_DIM);
    }
}

/** The report and, with a penalty mode, the relaxed reference left in the work (scratch with the penalty off). */
static void gc_emit_avoid_outputs(const char *what)
{
    fz_emit_avoid_report(what, &g_report);
    if (g_report.mode != FF_PMP_AVOID_OFF) {
        fz_emit_field_reals(what, "avoid_work ref_pos_lvlhd_m", g_avoid_work.ref_pos_lvlhd_m, GC_REF_LEN);
    }
}

/** ff_pmp_plan_avoid on the gto problem in the given mode (warm: from the reference left in g_avoid_work). */
static void gc_gto_avoid(const char *name, FfPmpDiscretization disc, FfPmpAvoidMode mode, int warm)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfPmpOutputs out;
    gc_case(name);
    gc_gto_orbit(&o);
    gc_gto_problem(&o, disc, &pb);
    fz_emit_status("ff_pmp_avoidance_init", ff_pmp_avoidance_init(&av));
    av.mode = mode;
    av.rho_min_m = (ff_real)GTO_RHO_MIN_M;
    av.delta0 = (ff_real)GTO_DELTA0;
    av.warm_start = warm;
    if (mode == FF_PMP_AVOID_AUTO) {
        /* the automatic weight from the scale-free start (tests/c/test_pontryagin.c) */
        fz_emit_status("ff_pmp_avoidance_unit_weight", ff_pmp_avoidance_unit_weight(&o, &av.delta0));
        fz_emit_real("ff_pmp_avoidance_unit_weight", av.delta0);
    }
    gc_outputs(&out);
    fz_emit_status("ff_pmp_plan_avoid", ff_pmp_plan_avoid(&o, &pb, &av, &g_work, &g_avoid_work, &g_plan, &g_report, &out));
    gc_emit_plan_outputs("ff_pmp_plan_avoid");
    gc_emit_avoid_outputs("ff_pmp_plan_avoid");
}

static void gc_gto_plan(const char *name, FfPmpDiscretization disc)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpOutputs out;
    gc_case(name);
    gc_gto_orbit(&o);
    gc_gto_problem(&o, disc, &pb);
    gc_outputs(&out);
    fz_emit_status("ff_pmp_plan", ff_pmp_plan(&o, &pb, &g_work, &g_plan, &out));
    gc_emit_plan_outputs("ff_pmp_plan");
}

/* ---- eo: Cho, Park and Choi (2008) ---- */

static void gc_eo_cho2008(void)
{
    /* xi in RSW [m, m/s] (tests/c/test_eo.c xi0_paper, xif_paper; firmware/main.c eo_cases) */
    static const ff_real xi0[FF_STATE_DIM] = {(ff_real)250.0, (ff_real)0.0, (ff_real)500.0,
                                              (ff_real)0.0, (ff_real)-0.539385, (ff_real)0.0};
    static const ff_real xif[FF_STATE_DIM] = {(ff_real)500.0, (ff_real)0.0, (ff_real)1000.0,
                                              (ff_real)0.0, (ff_real)-1.07876, (ff_real)0.0};
    static const int dv_nodes[3] = {FF_DEFAULT_NODES, 4 * FF_DEFAULT_NODES, FF_MAX_NODES};
    const double two_pi = 6.283185307179586;
    FfOrbit o;
    int k;
    gc_case("eo_cho2008");
    fz_emit_status("ff_orbit_init", ff_orbit_init(&o, (ff_real)7.78e6, (ff_real)0.1, (ff_real)FF_MU_EARTH_M3S2));
    fz_emit_orbit("ff_orbit_init", &o);
    fz_emit_status("ff_eo_plan", ff_eo_plan(&o, (ff_real)0.0, (ff_real)two_pi, xi0, xif, FF_DEFAULT_NODES,
                                            &g_eo_plan, &g_eo_work));
    fz_emit_eo_plan("ff_eo_plan", &g_eo_plan);
    for (k = 0; k < GC_EO_SAMPLES; k++) {
        const ff_real th = (k == (GC_EO_SAMPLES - 1)) ? g_eo_plan.thetaf_rad
                                                      : (ff_real)((two_pi * (double)k) / (double)(GC_EO_SAMPLES - 1));
        ff_real t3[3];
        ff_real s[FF_STATE_DIM];
        char name[64];
        (void)snprintf(name, sizeof name, "theta[%d]", k);
        fz_emit_real(name, th);
        (void)snprintf(name, sizeof name, "ff_eo_thrust(theta[%d])", k);
        fz_emit_status(name, ff_eo_thrust(&g_eo_plan, th, t3));
        fz_emit_reals(name, t3, 3u);
        (void)snprintf(name, sizeof name, "ff_eo_state(theta[%d])", k);
        fz_emit_status(name, ff_eo_state(&g_eo_plan, th, s));
        fz_emit_reals(name, s, FF_STATE_DIM);
    }
    for (k = 0; k < 3; k++) {
        ff_real dv = (ff_real)0;
        char name[64];
        (void)snprintf(name, sizeof name, "ff_eo_delta_v(nodes %d)", dv_nodes[k]);
        fz_emit_status(name, ff_eo_delta_v(&g_eo_plan, dv_nodes[k], &dv));
        fz_emit_real(name, dv);
    }
}

/* ---- guidance over the gto window ---- */

/** Truth model: x(th_b) = Phi(th_b, th_a) x + (th_b - th_a) s(th_m) Phi(th_b, th_m) B u, th_m the midpoint. */
static void gc_propagate(const FfOrbit *o, ff_real th_a, ff_real th_b, const ff_real u[3], ff_real x[FF_STATE_DIM])
{
    ff_real phi[FF_MAT6_LEN];
    ff_real phi_m[FF_MAT6_LEN];
    ff_real next[FF_STATE_DIM];
    ff_real scale = (ff_real)0;
    const ff_real th_m = (ff_real)(0.5 * ((double)th_a + (double)th_b));
    int i;
    int j;
    (void)ff_lvlh_stm(o, th_b, th_a, phi);
    (void)ff_lvlh_stm(o, th_b, th_m, phi_m);
    (void)ff_lvlh_input_scale(o, th_m, &scale);
    for (i = 0; i < FF_STATE_DIM; i++) {
        double acc = 0.0;
        for (j = 0; j < FF_STATE_DIM; j++) {
            acc += (double)phi[(i * FF_STATE_DIM) + j] * (double)x[j];
        }
        acc += ((double)th_b - (double)th_a) * (double)scale *
               (((double)phi_m[(i * FF_STATE_DIM) + FF_LVLHD_XP] * (double)u[0]) +
                ((double)phi_m[(i * FF_STATE_DIM) + FF_LVLHD_YP] * (double)u[1]) +
                ((double)phi_m[(i * FF_STATE_DIM) + FF_LVLHD_ZP] * (double)u[2]));
        next[i] = (ff_real)acc;
    }
    (void)memcpy(x, next, sizeof next);
}

static void gc_guidance_config(FfGuidanceConfig *c)
{
    int i;
    int j;
    (void)ff_guidance_config_init(c);
    c->t1_s = (ff_real)GTO_T1_S;
    c->t2_s = (ff_real)GTO_T2_S;
    c->num_spacecraft = GC_N_SC;
    c->steps = GC_STEPS;
    for (i = 0; i < GC_N_SC; i++) {
        for (j = 0; j < FF_STATE_DIM; j++) {
            c->target_lvlhd_dt[(FF_STATE_DIM * i) + j] = (ff_real)gto_target_lvlhd_dt[i][j];
        }
        c->mass_kg[i] = (ff_real)GTO_MASS_KG;
    }
    c->u_min_n = (ff_real)GTO_U_MIN_N;
    c->u_max_n = (ff_real)GTO_U_MAX_N;
    c->avoidance.mode = FF_PMP_AVOID_FIXED;
    c->avoidance.rho_min_m = (ff_real)GTO_RHO_MIN_M;
    c->avoidance.delta0 = (ff_real)GTO_DELTA0;
}

static void gc_guidance(void)
{
    FfOrbit o;
    FfGuidanceConfig c;
    ff_real x_dth[GC_N_SC * FF_STATE_DIM];
    ff_real est_dt[FF_MAX_SPACECRAFT * FF_STATE_DIM];
    ff_real th = (ff_real)0;
    ff_real th_next = (ff_real)0;
    ff_real next = (ff_real)0;
    ff_real cmd[FF_GUIDANCE_CMD_LEN];
    const int calls = (int)(((GTO_T2_S - GTO_T1_S) / GC_GUIDANCE_DT_S) + 1.5);
    int step;
    int i;
    gc_case("guidance");
    gc_gto_orbit(&o);
    gc_guidance_config(&c);
    fz_emit_status("ff_guidance_init", ff_guidance_init(&g_guidance, &o, &c));
    fz_emit_guidance("guidance after init", &g_guidance);
    (void)memset(est_dt, 0, sizeof est_dt);
    (void)ff_time_to_true(&o, c.t1_s, &th);
    for (i = 0; i < GC_N_SC; i++) {
        ff_real a[FF_STATE_DIM];
        int j;
        for (j = 0; j < FF_STATE_DIM; j++) {
            a[j] = (ff_real)gto_initial_lvlhd_dt[i][j];
        }
        (void)ff_lvlh_state_dt_to_dth(&o, th, a, &x_dth[FF_STATE_DIM * i]);
    }
    for (step = 0; (step < calls) && (step < GC_GUIDANCE_MAX_CALLS); step++) {
        const ff_real t = (ff_real)(GTO_T1_S + (GC_GUIDANCE_DT_S * (double)step));
        int replanned = 0;
        FfStatus st;
        (void)ff_time_to_true(&o, t, &th);
        for (i = 0; i < GC_N_SC; i++) {
            (void)ff_lvlh_state_dth_to_dt(&o, th, &x_dth[FF_STATE_DIM * i], &est_dt[FF_STATE_DIM * i]);
        }
        st = ff_guidance_step_lvlhd_dt(&g_guidance, t, est_dt, cmd, &replanned);
        (void)memcpy(&g_cmd_log[step * FF_GUIDANCE_CMD_LEN], cmd, sizeof cmd);
        if ((st != FF_OK) || (replanned != 0)) {
            char name[64];
            (void)snprintf(name, sizeof name, "step %d", step);
            fz_emit_status(name, st);
            fz_emit_int(name, (long)replanned);
            fz_emit_real(name, t);
            fz_emit_reals(name, cmd, FF_GUIDANCE_CMD_LEN);
            if (replanned != 0) {
                fz_emit_guidance("  guidance", &g_guidance);
            }
        }
        (void)ff_time_to_true(&o, (ff_real)((double)t + GC_GUIDANCE_DT_S), &th_next);
        for (i = 0; i < GC_N_SC; i++) {
            gc_propagate(&o, th, th_next, &cmd[3 * i], &x_dth[FF_STATE_DIM * i]);
        }
    }
    fz_emit_int("guidance calls", (long)step);
    fz_emit_reals("commands of every call", g_cmd_log, (size_t)step * FF_GUIDANCE_CMD_LEN);
    fz_emit_reals("truth at the end (d/dtheta)", x_dth, (size_t)GC_N_SC * FF_STATE_DIM);
    fz_emit_guidance("guidance at the end", &g_guidance);
    fz_emit_status("ff_guidance_next_replan_s(t1 + 1000 s)",
                   ff_guidance_next_replan_s(&g_guidance, (ff_real)(GTO_T1_S + 1000.0), &next));
    fz_emit_real("ff_guidance_next_replan_s(t1 + 1000 s)", next);
    fz_emit_status("ff_guidance_command_lvlhd(t2 - 30 s)",
                   ff_guidance_command_lvlhd(&g_guidance, (ff_real)(GTO_T2_S - 30.0), cmd));
    fz_emit_reals("ff_guidance_command_lvlhd(t2 - 30 s)", cmd, FF_GUIDANCE_CMD_LEN);
    fz_emit_status("ff_guidance_command_lvlhd(t2 + 5 s)", ff_guidance_command_lvlhd(&g_guidance, (ff_real)(GTO_T2_S + 5.0), cmd));
    fz_emit_reals("ff_guidance_command_lvlhd(t2 + 5 s)", cmd, FF_GUIDANCE_CMD_LEN);
}

int main(void)
{
    gc_config();
    gc_gto_avoid("gto_avoid_fixed", FF_PMP_EXACT, FF_PMP_AVOID_FIXED, 0);
    gc_gto_avoid("gto_avoid_fixed_warm", FF_PMP_EXACT, FF_PMP_AVOID_FIXED, 1);
    gc_gto_avoid("gto_avoid_auto", FF_PMP_EXACT, FF_PMP_AVOID_AUTO, 0);
    gc_gto_avoid("gto_avoid_off", FF_PMP_EXACT, FF_PMP_AVOID_OFF, 0);
    gc_gto_plan("gto_free", FF_PMP_EXACT);
    gc_gto_plan("gto_euler", FF_PMP_EULER);
    gc_gto_avoid("gto_euler_avoid_fixed", FF_PMP_EULER, FF_PMP_AVOID_FIXED, 0);
    gc_eo_cho2008();
    gc_guidance();
    (void)fflush(stdout);
    return 0;
}
