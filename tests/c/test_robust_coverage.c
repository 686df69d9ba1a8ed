/**
 * @file test_robust_coverage.c
 * @brief Tests for branches of c/src that the rest of the C suite left uncovered
 *        (docs/coverage.md, issue 5), and the reproducer of one finding in ff_lu.c.
 *
 * Each test states where its expected value comes from: a closed form worked out in the
 * comment, the contract of the header, or a property (continuity, equality with another
 * public function) that the code must have whichever branch it takes.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

/* ------------------------------------------------------------------------ */
/* ff_lvlh_stm: principal-angle reduction landing just outside [-pi, pi)     */
/* ------------------------------------------------------------------------ */

/** max |a - b| / max(1, max |a|) over a 6x6 matrix */
static double mat_rel_diff(const ff_real *a, const ff_real *b)
{
    double d = 0.0;
    double m = 1.0;
    int i;
    for (i = 0; i < FF_MAT6_LEN; ++i) {
        d = fmax(d, fabs((double)a[i] - (double)b[i]));
        m = fmax(m, fabs((double)a[i]));
    }
    return d / m;
}

/**
 * The Yamanaka-Ankersen STM depends on theta only through sin theta, cos theta and the elapsed
 * mean anomaly M(theta) - M(theta0); both are unchanged when theta and theta0 are shifted by
 * the same multiple K of 2 pi (to the rounding of K in double: 3e-15 rad for 24 pi, 5e-11 rad
 * for 4e5 pi). So STM(theta; theta - 1) must equal STM(theta - K; theta - 1 - K) at angles where
 * the kernel's principal-angle split has to correct itself, while the shifted angles need no
 * correction. Without the E-across-the-cut correction the elapsed mean anomaly is off by 2 pi,
 * which changes the secular entries by far more than the tolerance 1e-8 (the test fails with it
 * removed: 8 checks). Without the second reduction step (p < -pi) the STM comes out the same, the
 * E correction compensating, so there the test checks the result, not that the step is needed.
 * The angles were found by a search over odd multiples of pi
 * (Python, the same double arithmetic: k = floor((theta + pi) / 2 pi), p = theta - 2 pi k):
 *  - 78.53981633974483 (25 pi rounded): p = pi - 3.6e-15 > 0 but sin(theta) = -4.9e-16 < 0,
 *    so atan2 puts E at -pi: the "theta > 0, E < -pi/2" correction; K = 24 pi;
 *  - -1256633.9198432637: p = -pi - 1.1e-10 < -pi: the second reduction step; K = -4e5 pi;
 *  - 3.141592653589793 (pi rounded): p = -pi < 0 but sin(theta) = +1.2e-16, so atan2 puts E
 *    at +pi: the "theta < 0, E > pi/2" correction (reached before only through the planner's
 *    quadrature nodes, which no longer evaluate the full anomaly); K = 2 pi, theta - K = -pi
 *    rounded, sin < 0, no correction.
 */
static void test_lvlh_stm_reduction(void)
{
    const double thetas[3] = {78.53981633974483, -1256633.9198432637, 3.141592653589793};
    const double shifts[3] = {24.0 * 3.141592653589793, -400000.0 * 3.141592653589793,
                              2.0 * 3.141592653589793};
    const double eccs[2] = {0.0, 0.3};
    FfOrbit o;
    ff_real s0[FF_MAT6_LEN];
    ff_real s1[FF_MAT6_LEN];
    int i;
    int j;
    for (j = 0; j < 2; ++j) {
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, eccs[j], 3.986004418e14), FF_OK);
        for (i = 0; i < 3; ++i) {
            const double th = thetas[i];
            const double th_s = th - shifts[i];
            /* theta at the end of the interval, and at its start */
            FF_CHECK_STATUS(ff_lvlh_stm(&o, th, th - 1.0, s0), FF_OK);
            FF_CHECK_STATUS(ff_lvlh_stm(&o, th_s, th_s - 1.0, s1), FF_OK);
            FF_CHECK(mat_rel_diff(s0, s1) <= 1e-8);
            FF_CHECK_STATUS(ff_lvlh_stm(&o, th + 1.0, th, s0), FF_OK);
            FF_CHECK_STATUS(ff_lvlh_stm(&o, th_s + 1.0, th_s, s1), FF_OK);
            FF_CHECK(mat_rel_diff(s0, s1) <= 1e-8);
        }
    }
}

/* ------------------------------------------------------------------------ */
/* ff_linsolve: exits of the Hager-Higham estimator, overflow of ||A^-1||    */
/* ------------------------------------------------------------------------ */

static FfLinsolveWork lwork;

static void test_lu_estimator(void)
{
    ff_real x[3];
    ff_real cond = (ff_real)-1;

    /* A = diag(1, -1, 1): kappa_1 = ||A||_1 ||A^-1||_1 = 1 exactly, x = (1, -2, 3).
       The estimator (ff_lu.c): v = (1/3, 1/3, 1/3) gives 1; s = (1, -1, 1), A^-T s = (1, 1, 1)
       picks column 0, whose estimate ||A^-1 e_0||_1 = 1 does not exceed 1 while its sign
       vector differs from s: the "did not grow" exit. */
    {
        const ff_real a[9] = {1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0};
        const ff_real b[3] = {1.0, 2.0, 3.0};
        FF_CHECK_STATUS(ff_linsolve(3, a, b, x, &cond, &lwork), FF_OK);
        FF_CHECK(cond == 1.0);
        FF_CHECK(x[0] == 1.0 && x[1] == -2.0 && x[2] == 3.0);
        /* cond_estimate is optional (ff_linsolve.h: may be NULL): same x */
        x[0] = x[1] = x[2] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(3, a, b, x, NULL, &lwork), FF_OK);
        FF_CHECK(x[0] == 1.0 && x[1] == -2.0 && x[2] == 3.0);
    }

    /* Finding (fixed in ff_lu.c): A = 1e-308 I, b = 1e-308 (1, 1): kappa_1 = 1, x = (1, 1).
       The final alternating vector (1, -2) of the estimator was applied unscaled:
       A^-1 (1, -2) = (1e308, -2e308) overflowed, and the solve was refused with
       FF_ERR_ILL_CONDITIONED and cond_estimate = DBL_MAX for a perfectly conditioned A.
       Every estimate is ||A^-1 v||_1 for a unit v (ff_lu.c), so 1e308 here, times
       ||A||_1 = 1e-308: 1 to rounding. */
    {
        const ff_real a[4] = {1e-308, 0.0, 0.0, 1e-308};
        const ff_real b[2] = {1e-308, 1e-308};
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, &cond, &lwork), FF_OK);
        FF_CHECK_REL(cond, 1.0, 4.0 * DBL_EPSILON);
        FF_CHECK(x[0] == 1.0 && x[1] == 1.0);
        /* the same at a normal scale: the estimator is scale-free */
        {
            const ff_real a1[4] = {1.0, 0.0, 0.0, 1.0};
            const ff_real b1[2] = {1.0, 1.0};
            ff_real c1 = (ff_real)-1;
            FF_CHECK_STATUS(ff_linsolve(2, a1, b1, x, &c1, &lwork), FF_OK);
            FF_CHECK(c1 == 1.0);
        }
    }

    /* ||A^-1||_1 itself above DBL_MAX: ff_linsolve.h, "an estimate that overflows is reported
       as the largest finite ff_real", hence FF_ERR_ILL_CONDITIONED, x zeroed.
       A = 4.9e-324 I (the smallest subnormal, C11's DBL_TRUE_MIN): kappa_1 = 1, but
       ||A^-1 (1/2, 1/2)||_1 = 2^1074 is not representable (the first estimate overflows);
       only an all-subnormal A (||A^-1||_1 > DBL_MAX) meets this. */
    {
        const ff_real a[4] = {4.9406564584124654e-324, 0.0, 0.0, 4.9406564584124654e-324};
        const ff_real b[2] = {4.9406564584124654e-324, 4.9406564584124654e-324};
        x[0] = x[1] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, &cond, &lwork), FF_ERR_ILL_CONDITIONED);
        FF_CHECK(cond == DBL_MAX);
        FF_CHECK(x[0] == 0.0 && x[1] == 0.0);
        /* the same without the optional cond_estimate: same status, x zeroed */
        x[0] = x[1] = 7.0;
        FF_CHECK_STATUS(ff_linsolve(2, a, b, x, NULL, &lwork), FF_ERR_ILL_CONDITIONED);
        FF_CHECK(x[0] == 0.0 && x[1] == 0.0);
    }
}

/* ------------------------------------------------------------------------ */
/* ff_pmp_plan_avoid: the avoidance modes' early exits                       */
/* ------------------------------------------------------------------------ */

static FfPmpWork pwork;
static FfPmpAvoidWork awork;

/**
 * The crossing pair of test_pontryagin.c (Cho et al. 2009 GTO window, a = 2.66241e7 m,
 * e = 0.7304, t = 14416.94 .. 28816.94 s; SC2 the mirror image of SC1 through the chief):
 * their avoidance-free plans pass 168 m apart (test_pontryagin.c, test_avoid_*).
 */
static void crossing_pair(FfOrbit *o, FfPmpProblem *pb, FfPmpAvoidance *av, int steps)
{
    const ff_real a1[6] = {3000, -0.04, -800, -0.04, 300, -0.04};
    const ff_real b1[6] = {-250, 0.0, 60, 0.0, 0, 0.0};
    ff_real a2[6];
    ff_real b2[6];
    int i;
    for (i = 0; i < 6; ++i) {
        a2[i] = -a1[i];
        b2[i] = -b1[i];
    }
    FF_CHECK_STATUS(ff_orbit_init(o, 2.66241e7, 0.7304, 3.986e14), FF_OK);
    FF_CHECK_STATUS(ff_pmp_problem_init(pb), FF_OK);
    FF_CHECK_STATUS(ff_time_to_true(o, 14416.94, &pb->theta1_rad), FF_OK);
    FF_CHECK_STATUS(ff_time_to_true(o, 28816.94, &pb->theta2_rad), FF_OK);
    pb->num_spacecraft = 2;
    pb->steps = steps;
    FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(o, pb->theta1_rad, a1, &pb->initial_lvlhd_dth[0]), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(o, pb->theta2_rad, b1, &pb->target_lvlhd_dth[0]), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(o, pb->theta1_rad, a2, &pb->initial_lvlhd_dth[6]), FF_OK);
    FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(o, pb->theta2_rad, b2, &pb->target_lvlhd_dth[6]), FF_OK);
    FF_CHECK_STATUS(ff_pmp_avoidance_init(av), FF_OK);
    av->rho_min_m = 400.0;
}

static int same_plan(const FfPmpPlan *p, const FfPmpPlan *q)
{
    return ((memcmp(p->lambda0, q->lambda0, sizeof p->lambda0) == 0) &&
            (p->cost_energy == q->cost_energy) && (p->miss_pos_m == q->miss_pos_m))
               ? 1
               : 0;
}

static void test_avoid_early_exits(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpPlan free_plan;
    FfPmpPlan plan;
    ff_real unit = 0.0;

    crossing_pair(&o, &pb, &av, 400);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pwork, &free_plan, NULL), FF_OK);
    FF_CHECK_STATUS(ff_pmp_avoidance_unit_weight(&o, &unit), FF_OK);

    /* FIXED with delta0 = 0 (allowed: delta0 >= 0, ff_pontryagin.h) and a pair inside
       rho_min: the penalty delta0 (rho - rho_min)^2 is identically 0, so the plan is the
       avoidance-free one, with no damped iteration */
    av.mode = FF_PMP_AVOID_FIXED;
    av.delta0 = 0.0;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_OK);
    FF_CHECK(same_plan(&plan, &free_plan) != 0);
    FF_CHECK(rep.iterations == 0 && rep.converged == 1);
    FF_CHECK(rep.unprotected_closest_m < av.rho_min_m); /* the pair was inside rho_min */

    /* AUTO with every pair apart (rho_min = 100 m below the 168 m closest approach): the free
       plan is the answer (ff_pontryagin.h), one weight, and the goal auto_fraction rho_min is
       met */
    av.mode = FF_PMP_AVOID_AUTO;
    av.delta0 = unit;
    av.rho_min_m = 100.0;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_OK);
    FF_CHECK(same_plan(&plan, &free_plan) != 0);
    FF_CHECK(rep.iterations == 0 && rep.auto_steps == 1 && rep.auto_reached == 1);
    FF_CHECK(rep.closest_m >= av.auto_fraction * av.rho_min_m);

    /* the same with warm_start = 1 (the reference in awork is the finite one the previous call
       left): ff_pontryagin.h, "with no pair inside rho_min it is returned as without warm
       start" */
    av.warm_start = 1;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_OK);
    FF_CHECK(same_plan(&plan, &free_plan) != 0);
    FF_CHECK(rep.iterations == 0 && rep.auto_steps == 1 && rep.auto_reached == 1);
    av.warm_start = 0;

    /* OFF ignores warm_start = 1: the reference is read (and checked for NaN/Inf, ff_pontryagin.h)
       only in FF_PMP_AVOID_REFERENCE, or with warm_start in FIXED / AUTO; the free plan */
    awork.ref_pos_lvlhd_m[0] = (ff_real)NAN;
    av.mode = FF_PMP_AVOID_OFF;
    av.warm_start = 1;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_OK);
    FF_CHECK(same_plan(&plan, &free_plan) != 0);
    av.mode = FF_PMP_AVOID_AUTO; /* and AUTO refuses that reference */
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL),
                    FF_ERR_NOT_FINITE);
    awork.ref_pos_lvlhd_m[0] = 0.0;
    av.warm_start = 0;

    /* AUTO whose continuation cannot reach the goal in FF_PMP_AUTO_MAX_STEPS weights:
       auto_growth = 1.0001 raises delta0 by 0.23 % over 24 weights, far from the ~1e3-fold
       rise the pair needs (test_pontryagin.c test_avoid_auto); ff_pontryagin.h: the
       continuation stops after FF_PMP_AUTO_MAX_STEPS weights with auto_reached = 0, and the
       weight of the returned plan is delta0 auto_growth^(steps - 1). */
    av.rho_min_m = 400.0;
    av.auto_growth = 1.0001;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_OK);
    (void)printf("AUTO, growth 1.0001: %d weights, reached %d, %d iterations, closest %.2f m, "
                 "delta0_used / start %.6f\n", rep.auto_steps, rep.auto_reached, rep.iterations,
                 (double)rep.closest_m, (double)(rep.delta0_used / unit));
    FF_CHECK(rep.auto_steps == FF_PMP_AUTO_MAX_STEPS);
    FF_CHECK(rep.auto_reached == 0);
    FF_CHECK_REL(rep.delta0_used, unit * pow(1.0001, (double)(FF_PMP_AUTO_MAX_STEPS - 1)), 1e-12);
    FF_CHECK(plan.valid_marker == FF_PMP_PLAN_VALID_MARKER);

    /* FIXED with an absurd weight, delta0 = 4e9 unit weights (test_pontryagin.c uses 30): the
       penalty's forcing term dwarfs the manoeuvre and the first damped plan misses its target
       velocity by more than FF_PMP_MISS_REL S + FF_PMP_MISS_ABS_M; ff_pontryagin.h (finding 7
       of docs/errors.md): such a plan is refused with FF_ERR_ILL_CONDITIONED, plan zeroed.
       Measured: velocity miss 6.4e-3 m/rad against the bound 3e-3 while the position miss,
       1.7e-3 m, is within it, so this is the velocity-only refusal. (Up to 2e9 unit weights
       still return FF_OK here, unconverged after 64 iterations; 1e9 was refused before the exact
       mode's block-frame passes made the plans more accurate.) */
    FF_CHECK_STATUS(ff_pmp_avoidance_init(&av), FF_OK);
    av.mode = FF_PMP_AVOID_FIXED;
    av.rho_min_m = 400.0;
    av.delta0 = 4e9 * unit;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL),
                    FF_ERR_ILL_CONDITIONED);
    FF_CHECK(plan.valid_marker == 0u && plan.cost_energy == 0.0);
}

/* ff_pmp_resample_reference: the argument rows test_pontryagin.c does not have (header:
   FF_ERR_NOT_FINITE for any non-finite angle, FF_ERR_STEPS_RANGE for steps_old or steps_new
   below FF_PMP_MIN_STEPS; on error the reference is left unchanged) */
static void test_resample_rows(void)
{
    const int n_old = 8;
    const int len = (n_old + 1) * 3;
    int k;
    int same = 1;
    for (k = 0; k < len; ++k) {
        awork.ref_pos_lvlhd_m[k] = (ff_real)(100.0 + k);
    }
    FF_CHECK_STATUS(ff_pmp_resample_reference(&awork, 1, 0.0, n_old, (double)NAN, 4, 1.0),
                    FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_pmp_resample_reference(&awork, 1, 0.0, FF_PMP_MIN_STEPS - 1, 0.5, 4, 1.0),
                    FF_ERR_STEPS_RANGE);
    FF_CHECK_STATUS(ff_pmp_resample_reference(&awork, 1, 0.0, n_old, 0.5, FF_PMP_MIN_STEPS - 1, 1.0),
                    FF_ERR_STEPS_RANGE);
    for (k = 0; k < len; ++k) {
        same = (awork.ref_pos_lvlhd_m[k] == (ff_real)(100.0 + k)) ? same : 0;
    }
    FF_CHECK(same != 0);
}

/* ------------------------------------------------------------------------ */
/* ff_eo_plan: the condition limit FF_EO_COND_MAX                            */
/* ------------------------------------------------------------------------ */

static FfEoPlan eplan;
static FfEoWork ework;

/**
 * ff_eo.h (FF_EO_COND_MAX): a plan whose cond_estimate exceeds FF_EO_COND_MAX is refused with
 * FF_ERR_ILL_CONDITIONED, cond_estimate kept (as with every FF_ERR_ILL_CONDITIONED), plan not
 * valid. A one-radian arc from apogee at e = 0.99 has cond_estimate 1.5e7 (measured; ff_eo.h
 * names e = 0.99 arcs near apogee as the ones that reach the limit), above the limit (1e6 or
 * 1e7 as it was); the same arc at e = 0.9 is far below it and is planned. Orbit: the GTO of
 * Cho et al. 2009 (a).
 */
static void test_eo_cond_limit(void)
{
    const ff_real xi0[6] = {1000.0, -500.0, 200.0, 0.1, -0.2, 0.05};
    const ff_real xif[6] = {-300.0, 800.0, -100.0, -0.05, 0.1, 0.02};
    const double th0 = 3.141592653589793; /* apogee */
    FfOrbit o;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.99, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, th0, th0 + 1.0, xi0, xif, 64, &eplan, &ework), FF_ERR_ILL_CONDITIONED);
    FF_CHECK(eplan.cond_estimate > FF_EO_COND_MAX && eplan.cond_estimate < 1e8);
    FF_CHECK_REL(eplan.cond_estimate, 1.48e7, 0.05); /* the measured value: the estimate is deterministic */
    FF_CHECK(eplan.valid_marker == 0u);
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.9, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, th0, th0 + 1.0, xi0, xif, 64, &eplan, &ework), FF_OK);
    FF_CHECK(eplan.cond_estimate <= FF_EO_COND_MAX);
}

/* ------------------------------------------------------------------------ */
/* ff_guidance: when a replan is warm-started                                */
/* ------------------------------------------------------------------------ */

static FfGuidance guid;

/**
 * ff_guidance.h, "Warm start": a replan is warm-started only if it starts at or after the
 * stored plan's start with no more steps; an earlier start is cold. In FF_PMP_AVOID_AUTO the
 * continuation resumes at the stored plan's delta0_used only when that is above the
 * configured start, so the weight never drops below the start. The crossing pair of
 * crossing_pair() as guidance states (LVLH_D, d/dt), on the same GTO window.
 */
static void test_guidance_warm_rules(void)
{
    const ff_real a1[6] = {3000, -0.04, -800, -0.04, 300, -0.04};
    const ff_real b1[6] = {-250, 0.0, 60, 0.0, 0, 0.0};
    FfOrbit o;
    FfGuidanceConfig c;
    ff_real states[FF_MAX_SPACECRAFT * FF_STATE_DIM] = {0};
    ff_real unit = 0.0;
    int i;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, 3.986e14), FF_OK);
    FF_CHECK_STATUS(ff_guidance_config_init(&c), FF_OK);
    FF_CHECK(c.warm_start == 1); /* the default */
    c.t1_s = 14416.94;
    c.t2_s = 28816.94;
    c.num_spacecraft = 2;
    c.steps = 400;
    for (i = 0; i < 6; ++i) {
        c.target_lvlhd_dt[i] = b1[i];
        c.target_lvlhd_dt[6 + i] = -b1[i];
        states[i] = a1[i];
        states[6 + i] = -a1[i];
    }
    c.mass_kg[0] = 300.0;
    c.mass_kg[1] = 300.0;
    c.u_min_n = 0.0;
    c.u_max_n = 1.0;
    FF_CHECK_STATUS(ff_pmp_avoidance_unit_weight(&o, &unit), FF_OK);
    c.avoidance.mode = FF_PMP_AVOID_FIXED;
    c.avoidance.rho_min_m = 400.0;
    c.avoidance.delta0 = 30.0 * unit;
    FF_CHECK_STATUS(ff_guidance_init(&guid, &o, &c), FF_OK);
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&guid, c.t1_s + 2000.0, states), FF_OK);
    FF_CHECK(guid.last_replan_warm == 0); /* first replan */
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&guid, c.t1_s + 1000.0, states), FF_OK);
    FF_CHECK(guid.last_replan_warm == 0); /* earlier start than the stored plan: cold */
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&guid, c.t1_s + 1400.0, states), FF_OK);
    FF_CHECK(guid.last_replan_warm == 1); /* later start, fewer steps: warm */
    FF_CHECK(guid.warm_replans == 1 && guid.replans == 3);

    /* AUTO with a start weight that needs no raising (rho_min = 10 m, far below the pair's
       closest approach): warm replans keep the configured start weight */
    c.avoidance.mode = FF_PMP_AVOID_AUTO;
    c.avoidance.rho_min_m = 10.0;
    c.avoidance.delta0 = unit;
    FF_CHECK_STATUS(ff_guidance_init(&guid, &o, &c), FF_OK);
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&guid, c.t1_s, states), FF_OK);
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&guid, c.t1_s + 400.0, states), FF_OK);
    (void)printf("guidance AUTO warm: warm %d, delta0_used / start %.6g, auto_steps %d, closest %.1f m\n",
                 guid.last_replan_warm, (double)(guid.report.delta0_used / unit), guid.report.auto_steps,
                 (double)guid.report.closest_m);
    FF_CHECK(guid.last_replan_warm == 1);
    FF_CHECK(guid.report.delta0_used >= c.avoidance.delta0);
}

/**
 * ff_guidance.h: the next replan instant is the first point of the grids t1 + k replan_every_s
 * (before t_f = t2 - final_window_s) and t_f + m final_replan_every_s strictly after t. At a t
 * that is itself a rounded grid point, (t - t1) / period can round below k, so the grid formula
 * gives t back: it must step on to the next point. The two t below were found by a search over
 * grid points (Python, the same double arithmetic): t = t1 + 4 * 400.1 and t = t_f + 70.1.
 */
static void test_guidance_grid_rounding(void)
{
    FfOrbit o;
    FfGuidanceConfig c;
    ff_real next = 0.0;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, 3.986e14), FF_OK);
    FF_CHECK_STATUS(ff_guidance_config_init(&c), FF_OK);
    c.t1_s = 14416.94;
    c.t2_s = 28816.94;
    c.num_spacecraft = 1;
    c.mass_kg[0] = 300.0;
    c.replan_every_s = 400.1;
    c.final_replan_every_s = 70.1;
    c.final_window_s = 1800.0;
    FF_CHECK_STATUS(ff_guidance_init(&guid, &o, &c), FF_OK);
    {
        const double t = c.t1_s + (4.0 * c.replan_every_s); /* 16017.34 */
        FF_CHECK_STATUS(ff_guidance_next_replan_s(&guid, t, &next), FF_OK);
        FF_CHECK(next > t);
        FF_CHECK_NEAR(next, c.t1_s + (5.0 * c.replan_every_s), 1e-9); /* the grid point, to rounding */
    }
    {
        const double tf = c.t2_s - c.final_window_s;
        const double t = tf + c.final_replan_every_s; /* 27087.04 */
        FF_CHECK_STATUS(ff_guidance_next_replan_s(&guid, t, &next), FF_OK);
        FF_CHECK(next > t);
        FF_CHECK_NEAR(next, tf + (2.0 * c.final_replan_every_s), 1e-9);
    }
}

/**
 * ff_eo.h (FF_EO_MISS_REL): a plan whose own thrust, flown over the arc, misses by more than
 * FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR cond eps is refused with FF_ERR_ILL_CONDITIONED,
 * miss_rel kept. Here the quadrature is too coarse for the arc: 16 nodes per revolution over
 * 1.13 revolutions at e = 0.984 (found by a random search of ff_eo_plan inputs: cond 2.3e5 is
 * below FF_EO_COND_MAX, miss_rel 3.4e-6, so only the self-check refuses it; 256 nodes give the
 * same refusal, so it is the conditioning of the arc, not the quadrature).
 */
static void test_eo_self_check_refusal(void)
{
    const ff_real xi0[6] = {38.838059578284707, -15.619836940316954, -14.612715228573405,
                            1.2967281259329808, 0.91669333479327553, -0.75919972680631687};
    const ff_real xif[6] = {-35.327467077066046, 10.760514592167356, -35.412671640653016,
                            -0.37658393226190434, 1.9858540638025577, 2.5913932982181929};
    const double th0 = 5.5964800788073248;
    const double th1 = th0 + 7.1094427556888151;
    FfOrbit o;
    FF_CHECK_STATUS(ff_orbit_init(&o, 11861707.571445026, 0.98389297288092459, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, th0, th1, xi0, xif, 16, &eplan, &ework), FF_ERR_ILL_CONDITIONED);
    FF_CHECK(eplan.cond_estimate <= FF_EO_COND_MAX);
    FF_CHECK(eplan.miss_rel > FF_EO_MISS_REL + (FF_EO_MISS_COND_FACTOR * eplan.cond_estimate * DBL_EPSILON));
    FF_CHECK(eplan.valid_marker == 0u);
}

/* ff_eo_plan from rest to rest: the energy-optimal transfer between two zero states is no
   thrust at all (eq. 31: J = 0 and Lambda~0 = 0 for K~ = 0), and its self-check measures the
   miss on a zero scale as 0 (ff_eo.h) */
static void test_eo_rest_to_rest(void)
{
    const ff_real zero[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    ff_real t3[3] = {1.0, 1.0, 1.0};
    FfOrbit o;
    int i;
    int ok = 1;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, 3.986e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, 0.5, 2.0, zero, zero, 64, &eplan, &ework), FF_OK);
    FF_CHECK(eplan.cost_j == 0.0 && eplan.miss_rel == 0.0);
    for (i = 0; i < 6; ++i) {
        ok = (eplan.lambda0[i] == 0.0) ? ok : 0;
    }
    FF_CHECK(ok != 0);
    FF_CHECK_STATUS(ff_eo_thrust(&eplan, 1.0, t3), FF_OK);
    FF_CHECK(t3[0] == 0.0 && t3[1] == 0.0 && t3[2] == 0.0);
}

/* ff_pmp_plan: NaN / Inf in u_min_n alone (ff_pontryagin.h: FF_ERR_NOT_FINITE for NaN/Inf in
   any real of the problem; plan zeroed); test_robust_errors.c has the other fields */
static void test_pmp_umin_not_finite(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfPmpPlan plan;
    FfPmpAvoidReport rep;
    crossing_pair(&o, &pb, &av, 50);
    pb.u_min_n = (ff_real)NAN;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pwork, &plan, NULL), FF_ERR_NOT_FINITE);
    FF_CHECK(plan.valid_marker == 0u);
    pb.u_min_n = (ff_real)INFINITY;
    av.mode = FF_PMP_AVOID_OFF;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL),
                    FF_ERR_NOT_FINITE);
    FF_CHECK(plan.valid_marker == 0u);
}

/**
 * A Pontryagin problem whose Gramian Q(n-1) cannot be factored: the Euler recurrence over 20
 * revolutions at e = 0.95 (a = 4.3e7 m, 200 steps, states 1e4..1e5 m). docs/errors.md (finding
 * 7, measurements) reports FF_ERR_SINGULAR for Euler from n = 200 on at e = 0.95 over 20
 * revolutions; ff_pontryagin.h: FF_ERR_SINGULAR, plan zeroed. The same through
 * ff_pmp_plan_avoid (mode OFF), whose per-spacecraft solve loop is separate.
 */
static void test_pmp_singular_gramian(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpPlan plan;
    int i;
    FF_CHECK_STATUS(ff_orbit_init(&o, 4.3e7, 0.95, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    pb.theta1_rad = 10.0;
    pb.theta2_rad = 10.0 + (20.0 * 6.283185307179586);
    pb.num_spacecraft = 2; /* the first spacecraft's failure ends the loop over both */
    pb.steps = 200;
    pb.discretization = FF_PMP_EULER;
    for (i = 0; i < 6; i += 2) {
        pb.initial_lvlhd_dth[i] = 1e4 * (double)(i + 1);
        pb.target_lvlhd_dth[i] = -2e4 * (double)(i + 1);
        pb.initial_lvlhd_dth[i + 1] = 1e3;
        pb.target_lvlhd_dth[i + 1] = -1e3;
        pb.initial_lvlhd_dth[6 + i] = -pb.initial_lvlhd_dth[i];
        pb.target_lvlhd_dth[6 + i] = -pb.target_lvlhd_dth[i];
        pb.initial_lvlhd_dth[6 + i + 1] = -1e3;
        pb.target_lvlhd_dth[6 + i + 1] = 1e3;
    }
    pb.mass_kg[0] = 300.0;
    pb.mass_kg[1] = 300.0;
    pb.u_min_n = 0.0;
    pb.u_max_n = 1.0;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pwork, &plan, NULL), FF_ERR_SINGULAR);
    FF_CHECK(plan.valid_marker == 0u);
    FF_CHECK_STATUS(ff_pmp_avoidance_init(&av), FF_OK);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pwork, &awork, &plan, &rep, NULL), FF_ERR_SINGULAR);
    FF_CHECK(plan.valid_marker == 0u);
}

int main(void)
{
    test_lvlh_stm_reduction();
    test_lu_estimator();
    test_avoid_early_exits();
    test_resample_rows();
    test_guidance_warm_rules();
    test_eo_cond_limit();
    test_guidance_grid_rounding();
    test_eo_rest_to_rest();
    test_eo_self_check_refusal();
    test_pmp_umin_not_finite();
    test_pmp_singular_gramian();
    FF_TEST_END();
}
