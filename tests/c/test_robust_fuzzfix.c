/**
 * @file test_robust_fuzzfix.c
 * @brief Reproducers of the libFuzzer findings of tests/fuzz/crashes/README.md (docs/errors.md,
 *        "Where the code and the headers disagree"), each now checked against its defined
 *        answer: finite extreme inputs whose results overflow return an error status with the
 *        outputs zeroed, never FF_OK with Inf/NaN.
 *
 * The numbers are the decoded inputs printed by `FZ_VERBOSE=1 build/fuzz/<harness> <file>`
 * (17 significant digits, so each call is the fuzzer's call).
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

#define MU_EARTH (398600441800000.0)

static int all_zero(const ff_real *v, int n)
{
    int i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok = (v[i] == (ff_real)0) ? ok : 0;
    }
    return ok;
}

static int all_finite(const ff_real *v, int n)
{
    int i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok = isfinite((double)v[i]) ? ok : 0;
    }
    return ok;
}

static void fill(ff_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        v[i] = (ff_real)12345.0;
    }
}

/* Finding 1: FF_OK with Inf/NaN outputs from finite extreme inputs (orbit, TH, LVLH). */
static void finding1_orbit_th_lvlh(void)
{
    FfOrbit o;
    ff_real r = (ff_real)1.0;
    ff_real out[6];

    /* fuzz_orbit-true_to_time-inf: n subnormal, M / n overflows */
    if (ff_orbit_init(&o, 1.298492691912207e+219, 9.01285756841504e-188, MU_EARTH) == FF_OK) {
        r = (ff_real)1.0;
        FF_CHECK_STATUS(ff_true_to_time(&o, 2261634.8549019606, &r), FF_ERR_NOT_FINITE);
        FF_CHECK(r == 0.0);
    } else {
        FF_CHECK_STATUS(ff_orbit_init(&o, 1.298492691912207e+219, 9.01285756841504e-188, MU_EARTH),
                        FF_ERR_SMA_RANGE);
    }
    /* fuzz_orbit-badf5c700e: n = 1.2e303 rad/s and e = 1 - 1e-12: theta_dot overflows */
    if (ff_orbit_init(&o, 6.6894007628131242e-198, 0.99999999999900002, MU_EARTH) == FF_OK) {
        r = (ff_real)1.0;
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, 0.0, &r), FF_ERR_NOT_FINITE);
        FF_CHECK(r == 0.0);
    } else {
        FF_CHECK_STATUS(ff_orbit_init(&o, 6.6894007628131242e-198, 0.99999999999900002, MU_EARTH),
                        FF_ERR_SMA_RANGE);
    }

    /* fuzz_th-70e0e5fbec / -000b75986f: an ordinary orbit, a velocity of DBL_MAX */
    FF_CHECK_STATUS(ff_orbit_init(&o, 24800277.714198519, 0.12988479438467995, MU_EARTH), FF_OK);
    {
        const ff_real v1[6] = {26707.866025787735, 55764.09552147708, -97653.162432288096,
                               1.7976931348623157e+308, 2.2250738585072014e-308, -60936.903944457161};
        const ff_real v2[6] = {1.7976931348623157e+308, -99505.60769054704, -98724.345769436186,
                               6283185.307179587, 6283185.307179587, 6283185.307179587};
        fill(out, 6);
        FF_CHECK_STATUS(ff_th_physical_to_pseudo(&o, 125.66370614359172, v1, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
        /* pseudo -> physical multiplies a position by Gamma / rho (~ 80 here) */
        fill(out, 6);
        FF_CHECK_STATUS(ff_th_pseudo_to_physical(&o, 20.0, v2, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
        /* the other pairs: finite results (or refused, never FF_OK with Inf) */
        fill(out, 6);
        {
            const FfStatus s = ff_th_physical_to_pseudo(&o, 20.0, v2, out);
            FF_CHECK(((s == FF_OK) && all_finite(out, 6)) || ((s == FF_ERR_NOT_FINITE) && all_zero(out, 6)));
        }
        fill(out, 6);
        {
            const FfStatus s = ff_th_pseudo_to_physical(&o, 125.66370614359172, v1, out);
            FF_CHECK(((s == FF_OK) && all_finite(out, 6)) || ((s == FF_ERR_NOT_FINITE) && all_zero(out, 6)));
        }
        /* aliased output (in = out): same answer */
        (void)memcpy(out, v1, sizeof out);
        FF_CHECK_STATUS(ff_th_physical_to_pseudo(&o, 125.66370614359172, out, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
    }

    /* fuzz_th-698ba27bfb: a = pi m (theta_dot ~ 1e6 rad/s), velocity -5.5e303 m/rad */
    FF_CHECK_STATUS(ff_orbit_init(&o, 3.1415926535897931, 0.0, MU_EARTH), FF_OK);
    {
        const ff_real v[6] = {100000.0, 99368.276493476762, 99938.963912413223, -5.4861252337263246e+303,
                              -56249.332417792022, 0.0};
        fill(out, 6);
        FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, 0.0, v, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
        fill(out, 6);
        FF_CHECK_STATUS(ff_lvlh_state_dth_to_dt(&o, 0.0, v, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
    }
    /* fuzz_th-4a1fd2a1ce: GEO-like orbit, a d/dt velocity of -2.9e304 m/s divided by theta_dot */
    FF_CHECK_STATUS(ff_orbit_init(&o, 42856699.473563746, 2.8992141603723199e-05, MU_EARTH), FF_OK);
    {
        const ff_real v[6] = {9.9138292433946936e-130, -2.9001157822485852e+304, 9.532824124368238e-130,
                              9.5328238248826869e-130, 9.5328238248826869e-130, 9.5328238248826869e-130};
        fill(out, 6);
        FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(&o, 19.981689173723964, v, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
        /* aliased */
        (void)memcpy(out, v, sizeof out);
        FF_CHECK_STATUS(ff_lvlh_state_dt_to_dth(&o, 19.981689173723964, out, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
    }
    /* fuzz_th-e314b2352a: mu = 125.7 m^3/s^2 (theta_dot ~ 4e-13 rad/s), v = -7.2e300 m/s */
    FF_CHECK_STATUS(ff_orbit_init(&o, 996093690.39835203, 0.074117647058823566, 125.66370614359172), FF_OK);
    {
        const ff_real v[6] = {7000000.0, 99465.934233615641, 0.99999999999900002, -7.164401757347115e+300,
                              81960.784313725482, -2.2250738585072014e-308};
        fill(out, 6);
        FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, 20.0, v, out), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(out, 6));
    }
    /* fuzz_th-984dbae588: mu = DBL_MIN: n = 5.6e-172 rad/s, 1/n^2 overflows */
    if (ff_orbit_init(&o, 890196078.54117644, 0.031764705882352945, 2.2250738585072009e-308) == FF_OK) {
        r = (ff_real)1.0;
        FF_CHECK_STATUS(ff_lvlh_input_scale(&o, 2.2250738585072009e-308, &r), FF_ERR_NOT_FINITE);
        FF_CHECK(r == 0.0);
    } else {
        FF_CHECK_STATUS(ff_orbit_init(&o, 890196078.54117644, 0.031764705882352945, 2.2250738585072009e-308),
                        FF_ERR_SMA_RANGE);
    }
    /* ordinary inputs still pass */
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_true_to_time(&o, 1.0e6, &r), FF_OK);
    FF_CHECK(isfinite((double)r) && (r > 0.0));
    FF_CHECK_STATUS(ff_lvlh_input_scale(&o, 1.0, &r), FF_OK);
    FF_CHECK(isfinite((double)r) && (r > 0.0));
}

/* Finding 1: ff_eo_plan FF_OK with cost_j / lambda0 non-finite. */
static void finding1_eo(void)
{
    FfOrbit o;
    static FfEoPlan plan;
    static FfEoWork work;

    /* fuzz_eo-eeae4ebf5a */
    FF_CHECK_STATUS(ff_orbit_init(&o, 883146410.43195236, 0.0031265735866331107, 832150759136339.62), FF_OK);
    {
        const ff_real xi0[6] = {295682634965.37848, 295682634965.37848, 295682634965.37848,
                                295682634.96537846, 329415470.58823532, 329415470.58823532};
        const ff_real xif[6] = {9.7338905409923294e+276, 295682634965.37848, 295682634965.37848,
                                295682634.96537846, 329415470.58823532, 5.0146384232528151e-254};
        (void)memset(&plan, 0x5a, sizeof plan);
        FF_CHECK_STATUS(ff_eo_plan(&o, 2.4705882352941178, 25.97709364333069, xi0, xif, 48, &plan, &work),
                        FF_ERR_NOT_FINITE);
        FF_CHECK((plan.valid_marker == 0u) && (plan.cost_j == 0.0) && all_zero(plan.lambda0, 6) &&
                 all_zero(plan.thrust_coef, 6) && (plan.cond_estimate == 0.0));
    }
    /* fuzz_eo-73e15dc363: e = 0.95, target velocity -5.5e301 m/s */
    FF_CHECK_STATUS(ff_orbit_init(&o, 43000000.0, 0.94999999999999996, MU_EARTH), FF_OK);
    {
        const ff_real xi0[6] = {55079.414648661026, 1.1687650959866542e-309, -35207.625834242142,
                                -35.207625834242144, -35.251329649939564, -28.482280964804659};
        const ff_real xif[6] = {7.6596198451322082e-305, 7.8267175897395632e-301, -35207.625834242142,
                                45.170414897265381, -5.507941464866103e+301, -0.0};
        (void)memset(&plan, 0x5a, sizeof plan);
        FF_CHECK_STATUS(ff_eo_plan(&o, 10.0, 47.699111843077517, xi0, xif, 48, &plan, &work),
                        FF_ERR_NOT_FINITE);
        FF_CHECK((plan.valid_marker == 0u) && (plan.cost_j == 0.0) && all_zero(plan.lambda0, 6));
        /* the same orbit and arc with ordinary states: a finite plan */
        FF_CHECK_STATUS(ff_eo_plan(&o, 10.0, 11.0, xi0, xi0, 48, &plan, &work), FF_OK);
        FF_CHECK(isfinite((double)plan.cost_j) && all_finite(plan.thrust_coef, 6));
    }
}

/* Findings 1 and 3: no FF_OK with a NaN/Inf command; a subnormal mass is FF_ERR_MASS_RANGE. */
static void finding1_pmp_guidance(void)
{
    FfOrbit o;
    static FfPmpProblem pb;
    static FfPmpAvoidance av;
    static FfPmpWork pw;
    static FfPmpAvoidWork aw;
    static FfPmpPlan plan;
    static FfPmpAvoidReport rep;
    static ff_real uc[2 * 6 * 3];
    FfPmpOutputs outs;
    int i;
    FfStatus s;

    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    FF_CHECK_STATUS(ff_pmp_avoidance_init(&av), FF_OK);
    pb.num_spacecraft = 2;
    pb.steps = 6;
    pb.theta1_rad = 0.5;
    pb.theta2_rad = 1.5;
    for (i = 0; i < 12; i++) {
        pb.initial_lvlhd_dth[i] = (ff_real)(10.0 * (double)(i + 1));
        pb.target_lvlhd_dth[i] = (ff_real)(-5.0 * (double)(i + 1));
    }
    pb.u_max_n = 1.0;
    (void)memset(&outs, 0, sizeof outs);
    outs.u_clamped_lvlhd_mps2 = uc;
    outs.u_clamped_capacity = 2 * 6 * 3;
    /* fuzz_pmp-85fc670af8: a subnormal mass (4.9e-324 kg passes "mass > 0") */
    pb.mass_kg[1] = 4.9406564584124654e-324;
    fill(uc, 36);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, &outs), FF_ERR_MASS_RANGE);
    FF_CHECK(all_zero(uc, 36) && (plan.valid_marker == 0u));
    fill(uc, 36);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pw, &aw, &plan, &rep, &outs), FF_ERR_MASS_RANGE);
    FF_CHECK(all_zero(uc, 36) && (plan.valid_marker == 0u));
    /* finding 3: the documented minimum FF_PMP_MIN_MASS_KG is accepted, just below is not */
    pb.mass_kg[1] = FF_PMP_MIN_MASS_KG * (1.0 - 1e-15);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, &outs), FF_ERR_MASS_RANGE);
    pb.mass_kg[1] = 8.0e-310; /* fuzz_pmp-85fc670af8's spacecraft 2 */
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pw, &aw, &plan, &rep, &outs), FF_ERR_MASS_RANGE);
    pb.mass_kg[1] = FF_PMP_MIN_MASS_KG;
    s = ff_pmp_plan(&o, &pb, &pw, &plan, &outs);
    FF_CHECK(((s == FF_OK) && all_finite(uc, 36)) || ((s == FF_ERR_NOT_FINITE) && all_zero(uc, 36)));
    pb.mass_kg[1] = 1.0;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, &outs), FF_OK);
    FF_CHECK(all_finite(uc, 36));

    /* fuzz_guidance-2bce3a86f9 / -0256906101: the same through the guidance object */
    {
        static FfGuidance gd;
        static FfGuidanceConfig gc;
        static ff_real states[FF_MAX_SPACECRAFT * FF_STATE_DIM];
        ff_real cmd[FF_GUIDANCE_CMD_LEN];
        int replanned = 1;
        FF_CHECK_STATUS(ff_guidance_config_init(&gc), FF_OK);
        gc.t1_s = 14416.94;
        gc.t2_s = 28816.94;
        gc.steps = 64;
        gc.num_spacecraft = 1;
        gc.u_max_n = 1.0;
        gc.mass_kg[0] = 5.876838217645854e-310;
        for (i = 0; i < FF_STATE_DIM; i++) {
            states[i] = (ff_real)(100.0 * (double)(i + 1));
        }
        FF_CHECK_STATUS(ff_guidance_init(&gd, &o, &gc), FF_ERR_MASS_RANGE);
        FF_CHECK(gd.valid_marker == 0u);
        gc.mass_kg[0] = 2.793447161586408e-319; /* fuzz_guidance-0256906101 */
        FF_CHECK_STATUS(ff_guidance_init(&gd, &o, &gc), FF_ERR_MASS_RANGE);
        fill(cmd, FF_GUIDANCE_CMD_LEN);
        FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&gd, gc.t1_s, states, cmd, &replanned), FF_ERR_NOT_INITIALISED);
        FF_CHECK(all_zero(cmd, FF_GUIDANCE_CMD_LEN) && (replanned == 0));
        gc.mass_kg[0] = 100.0;
        FF_CHECK_STATUS(ff_guidance_init(&gd, &o, &gc), FF_OK);
        FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&gd, gc.t1_s, states, cmd, &replanned), FF_OK);
        FF_CHECK(all_finite(cmd, FF_GUIDANCE_CMD_LEN) && (replanned == 1));
    }
}

/* Finding 2: degenerate orbits (subnormal constants, overflowing planner powers) refused. */
static void finding2_orbit_range(void)
{
    FfOrbit o;
    /* fuzz_orbit-true_to_time-inf / -1460005bb0: n = 4.2e-322 rad/s (subnormal) */
    FF_CHECK_STATUS(ff_orbit_init(&o, 1.298492691912207e+219, 9.01285756841504e-188, MU_EARTH), FF_ERR_SMA_RANGE);
    FF_CHECK(o.valid_marker == 0u);
    /* fuzz_eo-63de5f3662: Gamma finite but Gamma^3 (and Gamma^8) overflow */
    FF_CHECK_STATUS(ff_orbit_init(&o, 1.6556891152534724e+171, 0.39862745098039215, MU_EARTH), FF_ERR_SMA_RANGE);
    /* fuzz_orbit-badf5c700e: n = 1.2e303 rad/s, e = 1 - 1e-12: the perigee rate overflows */
    FF_CHECK_STATUS(ff_orbit_init(&o, 6.6894007628131242e-198, 0.99999999999900002, MU_EARTH), FF_ERR_SMA_RANGE);
    /* fuzz_th-984dbae588: mu = DBL_MIN: Gamma^8 = p^6/mu^2 overflows */
    FF_CHECK_STATUS(ff_orbit_init(&o, 890196078.54117644, 0.031764705882352945, 2.2250738585072009e-308),
                    FF_ERR_SMA_RANGE);
    /* fuzz_eo-b3f405b7cf: mu = 1.6e202: Gamma^8 underflows */
    FF_CHECK_STATUS(ff_orbit_init(&o, 883146410.43195236, 0.007795834287022213, 1.6029728949126433e+202),
                    FF_ERR_SMA_RANGE);
    /* the documented ends for mu = FF_MU_EARTH_M3S2, e = 0: 3.9e-47 m .. 1.38e56 m (Gamma^8) */
    FF_CHECK_STATUS(ff_orbit_init(&o, 1.3e56, 0.0, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_orbit_init(&o, 1.4e56, 0.0, MU_EARTH), FF_ERR_SMA_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 4.0e-47, 0.0, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_orbit_init(&o, 3.8e-47, 0.0, MU_EARTH), FF_ERR_SMA_RANGE);
    /* ordinary orbits unchanged: GTO, e = 0.95, a = pi m (the fuzzers' small orbit) */
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_orbit_init(&o, 4.3e7, 0.95, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_orbit_init(&o, 3.1415926535897931, 0.0, MU_EARTH), FF_OK);
    /* on the edge orbit every planner constant is finite: an EO plan is finite or refused */
    {
        static FfEoPlan plan;
        static FfEoWork work;
        const ff_real st[6] = {100.0, -50.0, 20.0, 0.01, -0.02, 0.005};
        FfStatus s;
        FF_CHECK_STATUS(ff_orbit_init(&o, 1.3e56, 0.0, MU_EARTH), FF_OK);
        s = ff_eo_plan(&o, 0.0, 1.0, st, st, FF_DEFAULT_NODES, &plan, &work);
        FF_CHECK(((s == FF_OK) && isfinite((double)plan.cost_j) && all_finite(plan.thrust_coef, 6)) ||
                 ((s != FF_OK) && (plan.valid_marker == 0u)));
    }
}

/** |u|_2 in long double, scaled by max|u_i| (independent of ff_clamp.c's double arithmetic). */
/** |u|_2 in double, scaled by max|u_i| (the arithmetic of ff_clamp.c's norm). */
static double norm3_d(const ff_real u[3])
{
    double s = 0.0;
    double sum = 0.0;
    int i;
    for (i = 0; i < 3; i++) {
        s = (fabs(u[i]) > s) ? fabs(u[i]) : s;
    }
    if (s > 0.0) {
        for (i = 0; i < 3; i++) {
            const double q = u[i] / s;
            sum += q * q;
        }
    }
    return s * sqrt(sum);
}

static long double norm3_ld(const ff_real u[3])
{
    long double s = 0.0L;
    long double sum = 0.0L;
    int i;
    for (i = 0; i < 3; i++) {
        s = (fabsl((long double)u[i]) > s) ? fabsl((long double)u[i]) : s;
    }
    if (s > 0.0L) {
        for (i = 0; i < 3; i++) {
            const long double q = (long double)u[i] / s;
            sum += q * q;
        }
    }
    return s * sqrtl(sum);
}

/* Finding 4: ff_clamp_thrust (NORM) never returns |u_out| > u_max. */
static void finding4_clamp_norm(void)
{
    ff_real out[3];
    int clamped = 0;
    int k;
    int bad = 0;
    int dir_bad = 0;
    unsigned long long seed = 0x9e0e06ff2bULL;
    /* fuzz_clamp-9e0e06ff2b: 10 ulp above u_max before */
    {
        const ff_real u[3] = {-1.7976931348623157e+308, -1.8518196383611811, -3.0};
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, 0.18814373998626688, 0.38272678721293962, out, &clamped),
                        FF_OK);
        FF_CHECK(norm3_d(out) <= 0.38272678721293962);
        FF_CHECK(norm3_ld(out) <= (long double)0.38272678721293962 * (1.0L + 2.0L * (long double)DBL_EPSILON));
        FF_CHECK_NEAR(out[0], -0.38272678721293962, 16.0 * DBL_EPSILON * 0.38272678721293962);
        FF_CHECK((clamped == 1) && (out[1] <= 0.0) && (out[2] <= 0.0));
    }
    /* fuzz_clamp-norm-subnormal-factor: u_max/|u| = 5.6e-321 (subnormal) before, 8.9e-5 above */
    {
        const ff_real u[3] = {-1.7976931348623157e+308, 3.1415926535897931, -3.0};
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, 1e-12, 1e-12, out, &clamped), FF_OK);
        FF_CHECK(norm3_d(out) <= 1e-12);
        FF_CHECK(norm3_ld(out) <= (long double)1e-12 * (1.0L + 2.0L * (long double)DBL_EPSILON));
        FF_CHECK(norm3_ld(out) >= (long double)1e-12 * (1.0L - 8.0L * (long double)DBL_EPSILON));
    }
    /* random directions and magnitudes 1e-300..1e308, u_max 1e-300..1e300: the scaled double
       norm of u_out <= u_max, its exact norm (long double) in [u_max (1 - 8 eps), u_max (1 + 2 eps)], and the direction kept to 8 eps per component (relative to |u|) */
    for (k = 0; k < 20000; k++) {
        ff_real u[3];
        const ff_real mag = pow(10.0, ff_test_uniform(&seed, -300.0, 308.0));
        const ff_real umax = pow(10.0, ff_test_uniform(&seed, -300.0, 300.0));
        int i;
        for (i = 0; i < 3; i++) {
            u[i] = ff_test_uniform(&seed, -1.0, 1.0) * mag;
        }
        if ((ff_clamp_thrust(FF_CLAMP_NORM, u, 0.0, umax, out, &clamped) != FF_OK) ||
            (norm3_d(out) > umax) ||
            (norm3_ld(out) > (long double)umax * (1.0L + 2.0L * (long double)DBL_EPSILON))) {
            bad++;
        } else if ((norm3_ld(u) > (long double)umax) &&
                   (norm3_ld(out) < (long double)umax * (1.0L - 8.0L * (long double)DBL_EPSILON))) {
            bad++;
        } else if (norm3_ld(u) > (long double)umax) {
            for (i = 0; i < 3; i++) {
                const long double want = ((long double)u[i] / norm3_ld(u)) * (long double)umax;
                if (fabsl((long double)out[i] - want) > 8.0L * (long double)DBL_EPSILON * (long double)umax) {
                    dir_bad++;
                }
            }
        } else {
            /* inside the limit: unchanged */
            bad += ((out[0] != u[0]) || (out[1] != u[1]) || (out[2] != u[2])) ? 1 : 0;
        }
    }
    FF_CHECK(bad == 0);
    FF_CHECK(dir_bad == 0);
    /* fuzz_clamp after the scaled harness norm: u_max = DBL_TRUE_MIN gave |u_out| one ulp of the
       subnormal grid above u_max; a subnormal u_max is now refused, u_max = 0 still accepted */
    {
        const ff_real u[3] = {1.0, -2.0, 3.0};
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, 0.0, 4.9406564584124654e-324, out, &clamped),
                        FF_ERR_THRUST_LIMITS);
        FF_CHECK((out[0] == 0.0) && (out[1] == 0.0) && (out[2] == 0.0) && (clamped == 0));
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_PER_AXIS, u, 0.0, DBL_MIN / 2.0, out, &clamped),
                        FF_ERR_THRUST_LIMITS);
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, 0.0, DBL_MIN, out, &clamped), FF_OK);
        FF_CHECK_STATUS(ff_clamp_thrust(FF_CLAMP_NORM, u, 0.0, 0.0, out, &clamped), FF_OK);
        FF_CHECK((out[0] == 0.0) && (out[1] == 0.0) && (out[2] == 0.0) && (clamped == 1));
    }
}

/* Finding 5: ff_pmp_plan_avoid (and ff_guidance_init) validate the settings in mode OFF too. */
static void finding5_avoid_off(void)
{
    FfOrbit o;
    static FfPmpProblem pb;
    static FfPmpAvoidance av;
    static FfPmpAvoidance av_ok;
    static FfPmpWork pw;
    static FfPmpPlan plan;
    static FfPmpAvoidReport rep;
    static FfGuidance gd;
    static FfGuidanceConfig gc;
    int i;

    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    FF_CHECK_STATUS(ff_pmp_avoidance_init(&av_ok), FF_OK);
    FF_CHECK(av_ok.mode == FF_PMP_AVOID_OFF);
    pb.num_spacecraft = 2;
    pb.steps = 6;
    pb.theta1_rad = 0.5;
    pb.theta2_rad = 1.5;
    for (i = 0; i < 12; i++) {
        pb.initial_lvlhd_dth[i] = (ff_real)(10.0 * (double)(i + 1));
        pb.target_lvlhd_dth[i] = (ff_real)(-5.0 * (double)(i + 1));
    }
    /* OFF with valid defaults and no reference workspace: a plan */
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av_ok, &pw, NULL, &plan, &rep, NULL), FF_OK);
#define OFF_BAD(field, value, want)                                                              \
    do {                                                                                         \
        av = av_ok;                                                                              \
        av.field = (value);                                                                      \
        (void)memset(&rep, 0x5a, sizeof rep);                                                    \
        FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pw, NULL, &plan, &rep, NULL), (want)); \
        FF_CHECK((plan.valid_marker == 0u) && (rep.closest_m == 0.0));                            \
    } while (0)
    /* the three cases of docs/errors.md disagreement 3, then every other range */
    OFF_BAD(rho_min_m, (ff_real)NAN, FF_ERR_NOT_FINITE);
    OFF_BAD(tol_rel, (ff_real)-INFINITY, FF_ERR_NOT_FINITE);
    OFF_BAD(relaxation, 5.0, FF_ERR_RELAXATION_RANGE);
    OFF_BAD(rho_min_m, 0.0, FF_ERR_RHO_MIN_RANGE);
    OFF_BAD(delta0, -1.0, FF_ERR_WEIGHT_RANGE);
    OFF_BAD(max_iterations, 0, FF_ERR_ITERATIONS_RANGE);
    OFF_BAD(tol_rel, 0.0, FF_ERR_TOLERANCE_RANGE);
#undef OFF_BAD
    /* auto-only settings stay unchecked outside AUTO (documented) */
    av = av_ok;
    av.auto_growth = 0.5;
    av.delta0 = 0.0;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &pw, NULL, &plan, &rep, NULL), FF_OK);
    /* the guidance object checks the same way */
    FF_CHECK_STATUS(ff_guidance_config_init(&gc), FF_OK);
    gc.t1_s = 14416.94;
    gc.t2_s = 28816.94;
    gc.steps = 64;
    gc.num_spacecraft = 1;
    gc.u_max_n = 1.0;
    gc.avoidance.rho_min_m = (ff_real)NAN;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &o, &gc), FF_ERR_NOT_FINITE);
    gc.avoidance.rho_min_m = 50.0;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &o, &gc), FF_OK);
}

/* Finding 6: a Pontryagin plan that misses its own target is refused (FF_ERR_ILL_CONDITIONED). */
static void finding6_pmp_miss(void)
{
    FfOrbit o;
    static FfPmpProblem pb;
    static FfPmpWork pw;
    static FfPmpPlan plan;
    static ff_real traj[(FF_MAX_STEPS + 1) * 6];
    FfPmpOutputs outs;
    const double big = 62831853071.795868;
    /* fuzz_pmp-c13d4aec47: EULER, N = 4, n = 58 over 20 revolutions at e = 0.95 */
    const ff_real a0[24] = {10000, 10000, 10000, big, big, big, big, big, big, big, big, big,
                            big, big, 5486.076142519265, 9939.2690928511493, big, big, big, 5000, 5000, 5000,
                            5000, -5607.8431372549021};
    const ff_real b0[24] = {10000, 10000, 10000, big, big, big, big, big, big, big, big, big,
                            big, -4.9406564584124654e-320, big, big, big, big, big, 5000, 5000, 5000,
                            5000, big};
    int i;
    FfStatus s;

    FF_CHECK_STATUS(ff_orbit_init(&o, 43000000.0, 0.94999999999999996, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    pb.num_spacecraft = 4;
    pb.steps = 58;
    pb.discretization = FF_PMP_EULER;
    pb.theta1_rad = 10.0;
    pb.theta2_rad = 135.66370614359172;
    for (i = 0; i < 24; i++) {
        pb.initial_lvlhd_dth[i] = a0[i];
        pb.target_lvlhd_dth[i] = b0[i];
    }
    for (i = 0; i < 4; i++) {
        pb.mass_kg[i] = 6283185.307179587;
    }
    pb.u_min_n = 6283185.307179587;
    pb.u_max_n = 6283185.307179587;
    (void)memset(&plan, 0x5a, sizeof plan);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, NULL), FF_ERR_ILL_CONDITIONED);
    FF_CHECK((plan.valid_marker == 0u) && (plan.miss_pos_m == 0.0));

    /* docs/errors.md 7: FF_PMP_EXACT, ordinary states, e = 0.95, 20 revolutions, n = 58:
       the plan missed by 12.8 km with FF_OK; now refused (measured: n = 200, 2000, 8192 too) */
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    pb.num_spacecraft = 1;
    pb.theta1_rad = 10.0;
    pb.theta2_rad = 10.0 + 20.0 * 6.283185307179586;
    {
        const ff_real a1[6] = {1.0e4, 1.0, 2.0e4, -2.0, 3.0e4, 0.5};
        const ff_real b1[6] = {6.0e4, -1.0, -4.0e4, 3.0, 5.0e4, -0.5};
        double scale = 0.0;
        for (i = 0; i < 6; i++) {
            pb.initial_lvlhd_dth[i] = a1[i];
            pb.target_lvlhd_dth[i] = b1[i];
            scale = (fabs(a1[i]) > scale) ? fabs(a1[i]) : scale;
            scale = (fabs(b1[i]) > scale) ? fabs(b1[i]) : scale;
        }
        pb.steps = 58;
        FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, NULL), FF_ERR_ILL_CONDITIONED);
        FF_CHECK(plan.valid_marker == 0u);
        /* whatever the status, an FF_OK plan now meets its target: check X(n) from the trajectory */
        pb.steps = 2000;
        (void)memset(&outs, 0, sizeof outs);
        outs.traj_lvlhd_dth = traj;
        outs.traj_capacity = (int)(sizeof traj / sizeof traj[0]);
        s = ff_pmp_plan(&o, &pb, &pw, &plan, &outs);
        if (s == FF_OK) {
            double miss = 0.0;
            for (i = 0; i < 6; i += 2) {
                miss += (traj[2000 * 6 + i] - b1[i]) * (traj[2000 * 6 + i] - b1[i]);
            }
            FF_CHECK(sqrt(miss) <= FF_PMP_MISS_REL * scale + FF_PMP_MISS_ABS_M);
        } else {
            FF_CHECK(s == FF_ERR_ILL_CONDITIONED);
        }
    }
    /* e = 0.7, 20 revolutions, n = 2000 (miss 1.3e-5 m measured) and an ordinary GTO plan
       (1 revolution) are unaffected */
    FF_CHECK_STATUS(ff_orbit_init(&o, 43000000.0, 0.7, MU_EARTH), FF_OK);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, NULL), FF_OK);
    FF_CHECK(plan.miss_pos_m <= FF_PMP_MISS_REL * 6.0e4 + FF_PMP_MISS_ABS_M);
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.66241e7, 0.7304, MU_EARTH), FF_OK);
    pb.theta1_rad = 0.5;
    pb.theta2_rad = 0.5 + 6.283185307179586;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &pw, &plan, NULL), FF_OK);
    FF_CHECK(plan.miss_pos_m <= 1.0e-6 * 6.0e4);
}

int main(void)
{
    finding1_orbit_th_lvlh();
    finding2_orbit_range();
    finding4_clamp_norm();
    finding5_avoid_off();
    finding6_pmp_miss();
    finding1_eo();
    finding1_pmp_guidance();
    FF_TEST_END();
}
