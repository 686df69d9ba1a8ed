/*
 * main.c - ffcore validation dump: the papers' validation cases run through the public C
 * API, every figure printed with %.17g (round-trip exact in double precision).
 *
 * The same file builds as the Cortex-M firmware image (printing over semihosting) and as
 * the host / Linux-target program ff_validation_dump; scripts/compare_dump.py compares two
 * dumps figure by figure (docs/targets.md). Firmware code, not core code: it uses stdio.
 *
 * Output format, one item per line:
 *   fig   <name> <value>    a figure to compare; <name> "group[k]" belongs to vector "group"
 *   scale <group> <value>   magnitude a group's ~0 figures are measured against (optional;
 *                           without it a vector group is measured against its largest entry)
 *   fail  <what> <status>   an API call that did not return the expected status
 *   end   <figures> <failures>
 * The exit status is 0 when every call returned the expected status, 1 otherwise.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ffcore/ffcore.h"

#define DUMP_TWO_PI (6.283185307179586)
#define DUMP_THRUST_SAMPLES (9)
#define DUMP_DV_NODES (4 * FF_DEFAULT_NODES)
#define DUMP_LS_DIM (12)

static int g_figures = 0;
static int g_failures = 0;

static void fig(const char *name, double value)
{
    (void)printf("fig %s %.17g\n", name, value);
    ++g_figures;
}

static void fig_vec(const char *name, const ff_real *v, int n)
{
    char buf[128]; /* names are at most 95 characters, plus "[k]" */
    int i;
    for (i = 0; i < n; ++i) {
        (void)snprintf(buf, sizeof buf, "%s[%d]", name, i);
        fig(buf, (double)v[i]);
    }
}

static void scale(const char *group, double value)
{
    (void)printf("scale %s %.17g\n", group, value);
}

static int expect_ok(const char *what, FfStatus st)
{
    int ok = 1;
    if (st != FF_OK) {
        (void)printf("fail %s %d\n", what, (int)st);
        ++g_failures;
        ok = 0;
    }
    return ok;
}

/* Workspaces and plans are static: the Cortex-M stack stays small. */
static FfEoPlan g_eo_plan;
static FfEoWork g_eo_work;
static FfLinsolveWork g_ls_work;

/* One energy-optimal case (Cho et al. 2008, eqs. 25-32): J, Lambda~0, the thrust at
   DUMP_THRUST_SAMPLES evenly spaced true anomalies (both ends included), the planned
   state at thetaf and the delta-v. */
static void eo_case(const char *tag, double sma_m, double ecc, double theta0_rad,
                    double thetaf_rad, const ff_real xi0_rsw[FF_STATE_DIM],
                    const ff_real xif_rsw[FF_STATE_DIM])
{
    FfOrbit orbit;
    char name[96];
    int k;
    if (expect_ok(tag, ff_orbit_init(&orbit, (ff_real)sma_m, (ff_real)ecc,
                                     (ff_real)FF_MU_EARTH_M3S2)) == 0) {
        return;
    }
    if (expect_ok(tag, ff_eo_plan(&orbit, (ff_real)theta0_rad, (ff_real)thetaf_rad, xi0_rsw,
                                  xif_rsw, FF_DEFAULT_NODES, &g_eo_plan, &g_eo_work)) == 0) {
        return;
    }
    (void)snprintf(name, sizeof name, "%s.J_m2s4", tag);
    fig(name, (double)g_eo_plan.cost_j);
    (void)snprintf(name, sizeof name, "%s.lambda0", tag);
    fig_vec(name, g_eo_plan.lambda0, FF_STATE_DIM);
    for (k = 0; k < DUMP_THRUST_SAMPLES; ++k) {
        ff_real thrust[3];
        ff_real theta = (ff_real)(theta0_rad + (thetaf_rad - theta0_rad) * (double)k /
                                                   (double)(DUMP_THRUST_SAMPLES - 1));
        if (k == DUMP_THRUST_SAMPLES - 1) {
            theta = (ff_real)thetaf_rad; /* exactly the end, not a rounded sum */
        }
        (void)snprintf(name, sizeof name, "%s.thrust_rsw_mps2[%d]", tag, k);
        if (expect_ok(name, ff_eo_thrust(&g_eo_plan, theta, thrust)) != 0) {
            fig_vec(name, thrust, 3);
        }
    }
    {
        ff_real state[FF_STATE_DIM];
        (void)snprintf(name, sizeof name, "%s.state_f_rsw", tag);
        if (expect_ok(name, ff_eo_state(&g_eo_plan, (ff_real)thetaf_rad, state)) != 0) {
            fig_vec(name, state, FF_STATE_DIM);
        }
    }
    {
        ff_real dv = 0;
        (void)snprintf(name, sizeof name, "%s.delta_v_mps", tag);
        if (expect_ok(name, ff_eo_delta_v(&g_eo_plan, DUMP_DV_NODES, &dv)) != 0) {
            fig(name, (double)dv);
        }
    }
}

static void eo_cases(void)
{
    /* Cho, Park and Choi (2008) worked example: xi in RSW [m, m/s] */
    static const ff_real xi0[FF_STATE_DIM] = {(ff_real)250.0, (ff_real)0.0, (ff_real)500.0,
                                                  (ff_real)0.0, (ff_real)-0.539385, (ff_real)0.0};
    static const ff_real xif[FF_STATE_DIM] = {(ff_real)500.0, (ff_real)0.0, (ff_real)1000.0,
                                                  (ff_real)0.0, (ff_real)-1.07876, (ff_real)0.0};
    eo_case("cho2008", 7.78e6, 0.1, 0.0, DUMP_TWO_PI, xi0, xif);
    /* High eccentricity: a 0.5 rad arc centred on perigee at e = 0.9 (a = 7.78e7 m, so
       the perigee radius is the paper's 7.78e6 m), and three revolutions at e = 0.5. */
    eo_case("e09_arc05", 7.78e7, 0.9, -0.25, 0.25, xi0, xif);
    eo_case("e05_3rev", 1.5e7, 0.5, 0.0, 3.0 * DUMP_TWO_PI, xi0, xif);
}

/* ff_linsolve on a fixed, exactly representable 12 x 12 system (integer/8 entries,
   diagonally weighted so that it is well conditioned): the solution vector. */
static void linsolve_case(void)
{
    static ff_real a[DUMP_LS_DIM * DUMP_LS_DIM];
    ff_real b[DUMP_LS_DIM];
    ff_real x[DUMP_LS_DIM];
    ff_real cond = 0;
    int i;
    int j;
    for (i = 0; i < DUMP_LS_DIM; ++i) {
        for (j = 0; j < DUMP_LS_DIM; ++j) {
            const int v = ((i * 7 + j * 13 + 3) % 17) - 8;
            a[i * DUMP_LS_DIM + j] = (ff_real)v / 8;
        }
        a[i * DUMP_LS_DIM + i] += (ff_real)(4 + (i % 3));
        b[i] = (ff_real)((i % 5) - 2);
    }
    if (expect_ok("linsolve12", ff_linsolve(DUMP_LS_DIM, a, b, x, &cond, &g_ls_work)) != 0) {
        fig_vec("linsolve12.x", x, DUMP_LS_DIM);
    }
}

/* Kepler's equation and the time / true-anomaly maps. */
static void kepler_cases(void)
{
    static const double eccs[5] = {0.0, 0.1, 0.5, 0.9, 0.99};
    static const double means[6] = {0.1, 1.0, 2.0, 3.0, -2.5, 10.0};
    char name[96];
    int i;
    int j;
    for (i = 0; i < 5; ++i) {
        for (j = 0; j < 6; ++j) {
            ff_real ecc_anom = 0;
            ff_real theta = 0;
            int iters = 0;
            (void)snprintf(name, sizeof name, "kepler.E_rad.e%d.M%d", i, j);
            if (expect_ok(name, ff_mean_to_eccentric((ff_real)eccs[i], (ff_real)means[j],
                                                     &ecc_anom, &iters)) != 0) {
                fig(name, (double)ecc_anom);
            }
            (void)snprintf(name, sizeof name, "kepler.theta_rad.e%d.M%d", i, j);
            if (expect_ok(name, ff_mean_to_true((ff_real)eccs[i], (ff_real)means[j], &theta))
                != 0) {
                fig(name, (double)theta);
            }
        }
    }
    {
        FfOrbit orbit;
        static const double times_s[4] = {0.0, 1000.0, 5000.0, 30000.0};
        if (expect_ok("kepler.orbit", ff_orbit_init(&orbit, (ff_real)2.66241e7, (ff_real)0.7304,
                                                    (ff_real)FF_MU_EARTH_M3S2)) != 0) {
            for (j = 0; j < 4; ++j) {
                ff_real theta = 0;
                (void)snprintf(name, sizeof name, "kepler.time_to_true_rad.t%d", j);
                if (expect_ok(name, ff_time_to_true(&orbit, (ff_real)times_s[j], &theta))
                    != 0) {
                    fig(name, (double)theta);
                }
            }
        }
    }
}

/* ===================================================================================
 * Pontryagin open-loop plan (c/include/ffcore/ff_pontryagin.h; Cho et al.'s case in the
 * LVLH_D frame, d/dtheta velocities): cost, Lambda(0), the planned final state X(n) and
 * its final errors against the target. The final errors are ~0 (rounding), so they are
 * measured against the target state's magnitude (scale lines).
 * =================================================================================== */
static FfPmpProblem g_pmp_problem;
static FfPmpWork g_pmp_work;
static FfPmpPlan g_pmp_plan;
static ff_real g_pmp_traj[(FF_PMP_DEFAULT_STEPS + 1) * FF_STATE_DIM];

static void pontryagin_case(void)
{
    static const ff_real xi0[FF_STATE_DIM] = {(ff_real)250.0, (ff_real)0.0, (ff_real)500.0,
                                                  (ff_real)0.0, (ff_real)-0.539385, (ff_real)0.0};
    static const ff_real xif[FF_STATE_DIM] = {(ff_real)500.0, (ff_real)0.0, (ff_real)1000.0,
                                                  (ff_real)0.0, (ff_real)-1.07876, (ff_real)0.0};
    FfOrbit orbit;
    FfPmpOutputs out;
    ff_real err[FF_STATE_DIM];
    double pos_scale = 0.0;
    double vel_scale = 0.0;
    int j;
    (void)memset(&out, 0, sizeof out);
    if ((expect_ok("pmp.orbit", ff_orbit_init(&orbit, (ff_real)7.78e6, (ff_real)0.1,
                                              (ff_real)FF_MU_EARTH_M3S2)) == 0) ||
        (expect_ok("pmp.init", ff_pmp_problem_init(&g_pmp_problem)) == 0)) {
        return;
    }
    g_pmp_problem.num_spacecraft = 1;
    g_pmp_problem.steps = FF_PMP_DEFAULT_STEPS;
    g_pmp_problem.theta1_rad = 0;
    g_pmp_problem.theta2_rad = (ff_real)DUMP_TWO_PI;
    if ((expect_ok("pmp.a", ff_lvlh_state_from_rsw_dt(&orbit, g_pmp_problem.theta1_rad, xi0,
                                                      g_pmp_problem.initial_lvlhd_dth)) == 0) ||
        (expect_ok("pmp.b", ff_lvlh_state_from_rsw_dt(&orbit, g_pmp_problem.theta2_rad, xif,
                                                      g_pmp_problem.target_lvlhd_dth)) == 0)) {
        return;
    }
    out.traj_lvlhd_dth = g_pmp_traj;
    out.traj_capacity = (int)(sizeof g_pmp_traj / sizeof g_pmp_traj[0]);
    if (expect_ok("pmp.plan", ff_pmp_plan(&orbit, &g_pmp_problem, &g_pmp_work, &g_pmp_plan,
                                          &out)) == 0) {
        return;
    }
    fig("pmp_cho2008.cost_energy", (double)g_pmp_plan.cost_energy);
    fig_vec("pmp_cho2008.lambda0", g_pmp_plan.lambda0, FF_STATE_DIM);
    fig_vec("pmp_cho2008.state_n_lvlhd", &g_pmp_traj[FF_PMP_DEFAULT_STEPS * FF_STATE_DIM],
            FF_STATE_DIM);
    for (j = 0; j < FF_STATE_DIM; ++j) {
        const double b = (double)g_pmp_problem.target_lvlhd_dth[j];
        err[j] = g_pmp_traj[FF_PMP_DEFAULT_STEPS * FF_STATE_DIM + j] -
                 g_pmp_problem.target_lvlhd_dth[j];
        /* state order [x, x', z, z', y, y']: even entries positions, odd velocities */
        if ((j % 2) == 0) {
            pos_scale = fmax(pos_scale, fabs(b));
        } else {
            vel_scale = fmax(vel_scale, fabs(b));
        }
    }
    fig_vec("pmp_cho2008.final_error_lvlhd", err, FF_STATE_DIM);
    scale("pmp_cho2008.final_error_lvlhd", fmax(pos_scale, vel_scale));
    fig("pmp_cho2008.miss_pos_m", (double)g_pmp_plan.miss_pos_m);
    scale("pmp_cho2008.miss_pos_m", pos_scale);
    fig("pmp_cho2008.miss_vel_m_rad", (double)g_pmp_plan.miss_vel_m_rad);
    scale("pmp_cho2008.miss_vel_m_rad", vel_scale);
}
/* ============================ end of the Pontryagin section ============================ */

int main(void)
{
    (void)printf("ffcore validation dump (ff_real is %s)\n",
                 (sizeof(ff_real) == sizeof(double)) ? "double" : "float");
    eo_cases();
    linsolve_case();
    kepler_cases();
    pontryagin_case();
    (void)printf("end %d %d\n", g_figures, g_failures);
    return (g_failures == 0) ? 0 : 1;
}
