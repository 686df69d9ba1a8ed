/**
 * @file test_guidance.c
 * @brief Guidance object (ff_guidance.h):
 *  - closed loop in the LINEAR model on the GTO window of Dumitriu et al.: three
 *    spacecraft (Table 1's SC2 and two seeded ones) are propagated exactly between
 *    guidance calls (every 2 s) with ff_lvlh_stm plus the held command (input
 *    integral by 8-node Gauss-Legendre, ff_lvlh_input_scale), with a constant
 *    unmodelled differential acceleration and an initial-state error injected; the
 *    final errors must be < 0.1 m and 0.05 mm/s (the paper's figures);
 *  - the schedule fires at the expected instants (400 s grid, then the 70 s grid in
 *    the last 1800 s, none in the last 10 s), 58 replans;
 *  - commands: step look-up, zero after t2, replan step counts scaled;
 *  - the exported rules (ff_guidance_replan_due, ff_guidance_replan_steps): the closed
 *    loop's every decision and step count equals theirs, values at the ends and at an
 *    integer, no tolerance in the ceil, errors;
 *  - bad inputs.
 */
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

static FfGuidance g;

static const double sc2_a_dt[6] = {2996.28, -0.041224, -866.78, -0.040108, 296.12, -0.040155};
static const double sc2_b_dt[6] = {-242.10, 0.000559, 62.35, 0.012858, 0.00, 0.000155};

/** Exact propagation of a LVLH_D d/dtheta state from th_a to th_b with a constant u (x, y, z). */
static void propagate_exact(const FfOrbit *o, double th_a, double th_b, const double u[3], double s[6])
{
    static const double x8[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                 -0.1834346424956498, 0.1834346424956498, 0.5255324099163290,
                                 0.7966664774136267, 0.9602898564975363};
    static const double w8[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                 0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                 0.2223810344533745, 0.1012285362903763};
    double phi[36], out[6] = {0};
    int i, j, q;
    (void)ff_lvlh_stm(o, th_b, th_a, phi);
    for (i = 0; i < 6; ++i)
        for (j = 0; j < 6; ++j) out[i] += phi[i * 6 + j] * s[j];
    for (q = 0; q < 8; ++q) {
        double ph = th_a + 0.5 * (th_b - th_a) * (1.0 + x8[q]), w = 0.5 * (th_b - th_a) * w8[q], sc;
        (void)ff_lvlh_stm(o, th_b, ph, phi);
        (void)ff_lvlh_input_scale(o, ph, &sc);
        for (i = 0; i < 6; ++i)
            out[i] += w * sc *
                      (phi[i * 6 + FF_LVLHD_XP] * u[0] + phi[i * 6 + FF_LVLHD_YP] * u[1] +
                       phi[i * 6 + FF_LVLHD_ZP] * u[2]);
    }
    memcpy(s, out, sizeof out);
}

static void gto_config(FfOrbit *o, FfGuidanceConfig *c)
{
    unsigned long long rng = 0x9e1dULL;
    int i, j;
    (void)ff_orbit_init(o, 2.66241e7, 0.7304, 3.986e14);
    FF_CHECK_STATUS(ff_guidance_config_init(c), FF_OK);
    c->t1_s = 14416.94;
    c->t2_s = 28816.94;
    c->num_spacecraft = 3;
    c->steps = 2000;
    memcpy(&c->target_lvlhd_dt[6], sc2_b_dt, sizeof sc2_b_dt);
    for (i = 0; i < 3; i += 2)
        for (j = 0; j < 6; j += 2) {
            c->target_lvlhd_dt[6 * i + j] = ff_test_uniform(&rng, -250.0, 250.0);
            c->target_lvlhd_dt[6 * i + j + 1] = ff_test_uniform(&rng, -0.01, 0.01);
        }
    for (i = 0; i < 3; ++i) c->mass_kg[i] = 300.0;
    c->u_min_n = 1e-7;  /* the paper's 0.1 uN .. 50 mN */
    c->u_max_n = 0.05;
}

static void test_closed_loop_linear(void)
{
    FfOrbit o;
    FfGuidanceConfig c;
    unsigned long long rng = 0x1234ULL;
    double x_dth[18], cmd[FF_GUIDANCE_CMD_LEN], est_dt[FF_MAX_SPACECRAFT * 6] = {0};
    double replan_t[128], t, th, th_next, worst_p = 0.0, worst_v = 0.0, dv_total[3] = {0};
    const double dt = 2.0, w_pert[3] = {2e-8, -1e-8, 5e-9}; /* m/s^2, unmodelled, on SC1 */
    int i, j, n_rep = 0, step, n_steps, late_steps = -1, first_steps = -1;
    int due = -1, n_due_mismatch = 0, n_steps_mismatch = 0;
    gto_config(&o, &c);
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), FF_OK);
    FF_CHECK(g.valid_marker == FF_GUIDANCE_VALID_MARKER && g.have_plan == 0);
    printf("sizeof(FfGuidance) = %lu bytes (FF_MAX_STEPS %d, FF_MAX_SPACECRAFT %d)\n",
           (unsigned long)sizeof(FfGuidance), FF_MAX_STEPS, FF_MAX_SPACECRAFT);
    /* initial states at t1: SC2 from Table 1, SC1 and SC3 seeded in the 8 km sphere */
    (void)ff_time_to_true(&o, c.t1_s, &th);
    for (i = 0; i < 3; ++i) {
        double a_dt[6];
        if (i == 1) {
            memcpy(a_dt, sc2_a_dt, sizeof a_dt);
        } else {
            for (j = 0; j < 6; j += 2) {
                a_dt[j] = ff_test_uniform(&rng, -2300.0, 2300.0);
                a_dt[j + 1] = ff_test_uniform(&rng, -0.1, 0.1);
            }
        }
        (void)ff_lvlh_state_dt_to_dth(&o, th, a_dt, &x_dth[6 * i]);
    }
    /* initial-state error: the truth is off the first estimate by 5 m / 1 mm/s on SC3 */
    x_dth[12] += 5.0;
    n_steps = (int)floor((c.t2_s - c.t1_s) / dt + 0.5);
    for (step = 0; step <= n_steps; ++step) {
        int replanned = 0;
        t = c.t1_s + dt * step;
        (void)ff_time_to_true(&o, t, &th);
        for (i = 0; i < 3; ++i) (void)ff_lvlh_state_dth_to_dt(&o, th, &x_dth[6 * i], &est_dt[6 * i]);
        if (step == 0) {
            est_dt[12] -= 5.0;  /* the first estimate has the error */
            est_dt[13] += 1e-3;
        }
        FF_CHECK_STATUS(ff_guidance_replan_due(g.have_plan, t, g.next_replan_s, c.t2_s,
                                               c.min_replan_window_s, &due), FF_OK);
        FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, t, est_dt, cmd, &replanned), FF_OK);
        if (replanned != due) n_due_mismatch++;
        if (replanned) {
            int n_rule = -1;
            FF_CHECK_STATUS(ff_guidance_replan_steps(c.steps, g.theta1_rad, g.theta2_rad,
                                                     g.plan_theta_rad, &n_rule), FF_OK);
            if (n_rule != g.plan.steps) n_steps_mismatch++;
            if (n_rep < 128) replan_t[n_rep] = t;
            if (n_rep == 0) first_steps = g.plan.steps;
            late_steps = g.plan.steps;
            n_rep++;
        }
        if (step == n_steps) break;
        (void)ff_time_to_true(&o, t + dt, &th_next);
        for (i = 0; i < 3; ++i) {
            double u[3];
            for (j = 0; j < 3; ++j) {
                u[j] = cmd[3 * i + j] + (i == 0 ? w_pert[j] : 0.0);
                dv_total[i] += fabs(cmd[3 * i + j]) * dt;
            }
            propagate_exact(&o, th, th_next, u, &x_dth[6 * i]);
        }
    }
    /* final errors at t2, LVLH_D d/dt */
    for (i = 0; i < 3; ++i) {
        double got[6], dp = 0.0, dvv = 0.0;
        (void)ff_lvlh_state_dth_to_dt(&o, g.theta2_rad, &x_dth[6 * i], got);
        for (j = 0; j < 6; j += 2) {
            dp += pow(got[j] - c.target_lvlhd_dt[6 * i + j], 2);
            dvv += pow(got[j + 1] - c.target_lvlhd_dt[6 * i + j + 1], 2);
        }
        printf("closed loop (linear model, dt %.0f s): SC%d final error %.3e m, %.3e m/s; "
               "sum |u| dt %.4f m/s\n", dt, i + 1, sqrt(dp), sqrt(dvv), dv_total[i]);
        worst_p = fmax(worst_p, sqrt(dp));
        worst_v = fmax(worst_v, sqrt(dvv));
    }
    printf("closed loop: %d replans (first n = %d, last n = %d); worst final error %.3e m, %.3e m/s\n",
           n_rep, first_steps, late_steps, worst_p, worst_v);
    FF_CHECK(worst_p < 0.1);
    FF_CHECK(worst_v < 5e-5);
    FF_CHECK(g.failed_replans == 0 && g.replans == n_rep);
    /* the loop decided and sized every replan as the exported rules say */
    printf("closed loop: %d of %d decisions and %d of %d step counts differ from "
           "ff_guidance_replan_due / ff_guidance_replan_steps\n",
           n_due_mismatch, n_steps + 1, n_steps_mismatch, n_rep);
    FF_CHECK(n_due_mismatch == 0 && n_steps_mismatch == 0);
    FF_CHECK(first_steps == 2000);
    FF_CHECK(late_steps >= FF_GUIDANCE_MIN_STEPS && late_steps < 20);
    /* schedule: t1, t1 + 400 k (k = 1..31), t2 - 1800 = t1 + 12600, then + 70 m (m = 1..25) */
    FF_CHECK(n_rep == 58);
    if (n_rep == 58) {
        double worst = 0.0;
        for (i = 0; i < 58; ++i) {
            double want = (i <= 31) ? c.t1_s + 400.0 * i : c.t1_s + 12600.0 + 70.0 * (i - 32);
            worst = fmax(worst, fabs(replan_t[i] - want));
        }
        printf("schedule: 58 replans at the expected instants (max offset %.2e s), last at t2 - %.0f s\n",
               worst, c.t2_s - replan_t[57]);
        FF_CHECK(worst < 1e-6);
    }
    /* after t2 the command is zero */
    FF_CHECK_STATUS(ff_guidance_command_lvlhd(&g, c.t2_s + 5.0, cmd), FF_OK);
    for (i = 0; i < FF_GUIDANCE_CMD_LEN; ++i) FF_CHECK(cmd[i] == 0.0);
}

/**
 * Warm-started avoidance (FfGuidanceConfig::warm_start): the crossing pair of test_pontryagin
 * (SC2 the mirror image of SC1; free plans 168 m apart, rho_min 400 m, delta0 30 Gamma^-8) flown
 * in the linear model with the exact propagation above and no perturbation, once with warm
 * starts and once cold. Expected, from the definitions (no external value): with perfect
 * execution each replan's problem is the stored plan's own tail on a slightly different grid, so
 * a correct resampling puts the warm start next to the fixed point: the warm replans take at
 * most one iteration each on average, the whole run less than half the cold one's, and both keep the pair
 * apart (>= 0.85 rho_min at every 2 s sample) and meet the targets (< 0.1 m).
 */
static void test_warm_start(void)
{
    static const double a1[6] = {3000, -0.04, -800, -0.04, 300, -0.04};
    static const double b1[6] = {-250, 0.0, 60, 0.0, 0, 0.0};
    FfOrbit o;
    FfGuidanceConfig c;
    double cmd[FF_GUIDANCE_CMD_LEN], est_dt[FF_MAX_SPACECRAFT * 6] = {0}, x_dth[12], t, th, th_next;
    double unit = 0.0;
    int run, i, j, step, n_steps, its[3] = {0, 0, 0}, worst_warm = 0, warm_its = 0;
    int conv[3] = {0, 0, 0}, auto_later_steps = 0, auto_first_reached = 0;
    double closest[3] = {1e300, 1e300, 1e300}, miss[3] = {0.0, 0.0, 0.0}, auto_first_w = 0.0;
    double auto_min_w = 1e300;
    const double dt = 2.0;
    for (run = 0; run < 3; ++run) { /* warm fixed, cold fixed, warm auto */
        gto_config(&o, &c);
        c.num_spacecraft = 2;
        for (j = 0; j < 6; ++j) {
            c.target_lvlhd_dt[j] = b1[j];
            c.target_lvlhd_dt[6 + j] = -b1[j];
        }
        c.u_min_n = 0.0;
        c.u_max_n = 1e30;
        (void)ff_pmp_avoidance_unit_weight(&o, &unit);
        c.avoidance.mode = (run == 2) ? FF_PMP_AVOID_AUTO : FF_PMP_AVOID_FIXED;
        c.avoidance.rho_min_m = 400.0;
        c.avoidance.delta0 = (run == 2) ? unit : 30.0 * unit;
        c.warm_start = (run == 1) ? 0 : 1;
        FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), FF_OK);
        (void)ff_time_to_true(&o, c.t1_s, &th);
        {
            double m[6];
            for (i = 0; i < 6; ++i) m[i] = -a1[i];
            (void)ff_lvlh_state_dt_to_dth(&o, th, a1, &x_dth[0]);
            (void)ff_lvlh_state_dt_to_dth(&o, th, m, &x_dth[6]);
        }
        n_steps = (int)floor((c.t2_s - c.t1_s) / dt + 0.5);
        for (step = 0; step <= n_steps; ++step) {
            int replanned = 0;
            double d2 = 0.0;
            t = c.t1_s + dt * step;
            (void)ff_time_to_true(&o, t, &th);
            for (i = 0; i < 2; ++i) (void)ff_lvlh_state_dth_to_dt(&o, th, &x_dth[6 * i], &est_dt[6 * i]);
            for (j = 0; j < 6; j += 2) d2 += pow(x_dth[j] - x_dth[6 + j], 2);
            closest[run] = fmin(closest[run], sqrt(d2));
            FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, t, est_dt, cmd, &replanned), FF_OK);
            if (replanned) {
                its[run] += g.report.iterations;
                conv[run] += g.report.converged;
                if ((run == 2) && (g.replans == 1)) {
                    auto_first_w = g.report.delta0_used;
                    auto_first_reached = g.report.auto_reached;
                } else if (run == 2) {
                    auto_later_steps += g.report.auto_steps;
                    auto_min_w = fmin(auto_min_w, g.report.delta0_used);
                }
                if ((run == 0) && (g.replans > 1)) {
                    warm_its += g.report.iterations;
                    worst_warm = (g.report.iterations > worst_warm) ? g.report.iterations : worst_warm;
                }
            }
            if (step == n_steps) break;
            (void)ff_time_to_true(&o, t + dt, &th_next);
            for (i = 0; i < 2; ++i) propagate_exact(&o, th, th_next, &cmd[3 * i], &x_dth[6 * i]);
        }
        for (i = 0; i < 2; ++i) {
            double got[6], dp = 0.0;
            (void)ff_lvlh_state_dth_to_dt(&o, g.theta2_rad, &x_dth[6 * i], got);
            for (j = 0; j < 6; j += 2) dp += pow(got[j] - c.target_lvlhd_dt[6 * i + j], 2);
            miss[run] = fmax(miss[run], sqrt(dp));
        }
        printf("guidance avoidance (%s): %d replans (%d warm), %d converged, %d iterations in all; "
               "closest %.2f m (rho_min 400 m); final miss %.2e m\n",
               (run == 0) ? "warm start" : ((run == 1) ? "cold" : "auto, warm start"), g.replans, g.warm_replans, conv[run], its[run],
               closest[run], miss[run]);
        FF_CHECK(g.replans == 58 && g.failed_replans == 0);
        FF_CHECK(g.warm_replans == ((run == 1) ? 0 : 57));
        FF_CHECK(closest[run] >= 0.85 * 400.0);
        FF_CHECK(miss[run] < 0.1);
    }
    printf("warm start: the 57 warm replans took %d iterations (worst %d); %d in all against %d "
           "cold\n", warm_its, worst_warm, its[0], its[1]);
    FF_CHECK(conv[0] == 58);
    /* auto: a warm replan resumes the continuation at the weight the last one ended with, so
       once the first replan reached auto_fraction rho_min the weight never drops below it */
    printf("auto with warm start: first replan %s at %.3e /s^4; the 57 others tried %d weights, "
           "lowest %.3e\n", auto_first_reached ? "reached" : "did not reach", auto_first_w,
           auto_later_steps, auto_min_w);
    FF_CHECK(auto_first_reached == 1);
    FF_CHECK(auto_min_w >= auto_first_w);
    /* a forced replan earlier than the stored plan's start cannot reuse its reference: cold
       (ff_guidance.h: "at or after the stored plan's start") */
    {
        double st_dt[FF_MAX_SPACECRAFT * 6] = {0};
        const double t_late = g.config.t1_s + 3000.0, t_early = g.config.t1_s + 1000.0;
        for (i = 0; i < 2; ++i) {
            for (j = 0; j < 6; ++j) st_dt[6 * i + j] = (i == 0 ? 1.0 : -1.0) * a1[j];
        }
        /* the stored plan starts 50 s before t2: t_early is before it (cold), then t_late is
           after t_early's plan (warm) */
        FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&g, t_early, st_dt), FF_OK);
        FF_CHECK(g.last_replan_warm == 0);
        FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&g, t_late, st_dt), FF_OK);
        FF_CHECK(g.last_replan_warm == 1);
    }
    /* at most one iteration per warm replan on average: measured 37 with the linear resampling;
       a nearest-node resampling (first-order error in theta,
       benchmarks/experiments/nearest_node_resampling.patch) took 142 */
    FF_CHECK(warm_its <= 57);
    FF_CHECK(2 * its[0] < its[1]);
    /* the switch is validated */
    gto_config(&o, &c);
    c.warm_start = 2;
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), FF_ERR_BAD_MODE);
}

static void test_schedule_and_command(void)
{
    FfOrbit o;
    FfGuidanceConfig c;
    double next = 0.0, cmd[FF_GUIDANCE_CMD_LEN], states[FF_MAX_SPACECRAFT * 6] = {0}, th, tk;
    int k, i;
    gto_config(&o, &c);
    memcpy(&states[6], sc2_a_dt, sizeof sc2_a_dt);
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), FF_OK);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t1_s - 100.0, &next), FF_OK);
    FF_CHECK(next == c.t1_s);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t1_s + 10.0, &next), FF_OK);
    FF_CHECK_NEAR(next, c.t1_s + 400.0, 1e-9);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t1_s + 12500.0, &next), FF_OK);
    FF_CHECK_NEAR(next, c.t2_s - 1800.0, 1e-9); /* the final window starts off the 400 s grid */
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t2_s - 1800.0, &next), FF_OK);
    FF_CHECK_NEAR(next, c.t2_s - 1730.0, 1e-9);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t2_s - 55.0, &next), FF_OK);
    FF_CHECK_NEAR(next, c.t2_s - 50.0, 1e-9);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, c.t2_s - 50.0, &next), FF_OK);
    FF_CHECK(next == c.t2_s); /* t2 - 50 + 70 is past the end: none left */
    /* no plan yet */
    FF_CHECK_STATUS(ff_guidance_command_lvlhd(&g, c.t1_s + 1.0, cmd), FF_ERR_NOT_INITIALISED);
    /* a replan at 2000 s: steps scaled, command = stored control of the step containing theta(t) */
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&g, c.t1_s + 2000.0, states), FF_OK);
    (void)ff_time_to_true(&o, c.t1_s + 2000.0, &th);
    FF_CHECK(g.plan.steps == (int)ceil(2000.0 * (g.theta2_rad - th) / (g.theta2_rad - g.theta1_rad)));
    FF_CHECK_NEAR(g.plan.dtheta_rad, g.dtheta_nominal_rad, 1e-3 * g.dtheta_nominal_rad);
    FF_CHECK_NEAR(g.next_replan_s, c.t1_s + 2400.0, 1e-9);
    for (k = 0; k < g.plan.steps; k += 97) {
        double t_mid;
        (void)ff_true_to_time(&o, g.plan.theta1_rad + (k + 0.5) * g.plan.dtheta_rad, &t_mid);
        FF_CHECK_STATUS(ff_guidance_command_lvlhd(&g, t_mid, cmd), FF_OK);
        for (i = 0; i < 9; ++i) FF_CHECK(cmd[i] == g.u_clamped_lvlhd_mps2[9 * k + i]);
        for (i = 9; i < FF_GUIDANCE_CMD_LEN; ++i) FF_CHECK(cmd[i] == 0.0);
    }
    (void)ff_true_to_time(&o, g.plan.theta1_rad + 5.0 * g.plan.dtheta_rad, &tk);
    FF_CHECK_STATUS(ff_guidance_command_lvlhd(&g, c.t1_s + 1999.0, cmd), FF_ERR_OUT_OF_RANGE);
    /* no replan within the last min_replan_window_s */
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&g, c.t2_s - 5.0, states), FF_ERR_OUT_OF_RANGE);
    FF_CHECK(g.have_plan == 1 && g.failed_replans == 1);
    /* with avoidance on, replans go through ff_pmp_plan_avoid and report it */
    c.avoidance.mode = FF_PMP_AVOID_FIXED;
    c.avoidance.rho_min_m = 50.0;
    (void)ff_pmp_avoidance_unit_weight(&o, &c.avoidance.delta0);
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), FF_OK);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, c.t1_s, states, cmd, NULL), FF_OK);
    /* SC1 and SC3 start at the chief: coincident at theta1, reported, plan still made */
    FF_CHECK(g.report.mode == FF_PMP_AVOID_FIXED && g.report.endpoint_violation == 1 && g.have_plan == 1);
}

static void test_bad_input(void)
{
    FfOrbit o, bad_orbit;
    FfGuidanceConfig good, c;
    double cmd[FF_GUIDANCE_CMD_LEN], states[FF_MAX_SPACECRAFT * 6] = {0}, next;
    int rp = 7;
    gto_config(&o, &good);
    memset(&bad_orbit, 0, sizeof bad_orbit);
    FF_CHECK_STATUS(ff_guidance_config_init(NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_init(NULL, &o, &good), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_init(&g, NULL, &good), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_init(&g, &bad_orbit, &good), FF_ERR_NOT_INITIALISED);
#define G_FAIL(stmt, want)                                                  \
    do {                                                                    \
        c = good;                                                           \
        stmt;                                                               \
        FF_CHECK_STATUS(ff_guidance_init(&g, &o, &c), want);                \
        FF_CHECK(g.valid_marker == 0u && g.have_plan == 0 && g.replans == 0); \
    } while (0)
    G_FAIL(c.num_spacecraft = 0, FF_ERR_SPACECRAFT_RANGE);
    G_FAIL(c.num_spacecraft = FF_MAX_SPACECRAFT + 1, FF_ERR_SPACECRAFT_RANGE);
    G_FAIL(c.steps = FF_GUIDANCE_MIN_STEPS - 1, FF_ERR_STEPS_RANGE);
    G_FAIL(c.steps = FF_MAX_STEPS + 1, FF_ERR_STEPS_RANGE);
    G_FAIL(c.discretization = (FfPmpDiscretization)5, FF_ERR_BAD_MODE);
    G_FAIL(c.t2_s = c.t1_s, FF_ERR_ANGLE_ORDER);
    G_FAIL(c.t1_s = (double)NAN, FF_ERR_NOT_FINITE);
    G_FAIL(c.target_lvlhd_dt[7] = (double)INFINITY, FF_ERR_NOT_FINITE);
    G_FAIL(c.t2_s = c.t1_s + 1e9, FF_ERR_SPAN_RANGE);
    G_FAIL(c.mass_kg[2] = 0.0, FF_ERR_MASS_RANGE);
    G_FAIL(c.u_min_n = 1.0, FF_ERR_THRUST_LIMITS);
    G_FAIL(c.replan_every_s = 0.0, FF_ERR_SCHEDULE_RANGE);
    G_FAIL(c.final_replan_every_s = -70.0, FF_ERR_SCHEDULE_RANGE);
    G_FAIL(c.final_window_s = -1.0, FF_ERR_SCHEDULE_RANGE);
    G_FAIL(c.min_replan_window_s = 0.0, FF_ERR_SCHEDULE_RANGE);
    G_FAIL(c.min_replan_window_s = 1e6, FF_ERR_SCHEDULE_RANGE);
    G_FAIL(c.replan_every_s = (double)NAN, FF_ERR_NOT_FINITE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_FIXED, c.avoidance.rho_min_m = 0.0), FF_ERR_RHO_MIN_RANGE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_FIXED, c.avoidance.delta0 = -1.0), FF_ERR_WEIGHT_RANGE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_FIXED, c.avoidance.relaxation = 2.0), FF_ERR_RELAXATION_RANGE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_FIXED, c.avoidance.max_iterations = 0), FF_ERR_ITERATIONS_RANGE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_FIXED, c.avoidance.tol_rel = -1.0), FF_ERR_TOLERANCE_RANGE);
    G_FAIL((c.avoidance.mode = FF_PMP_AVOID_AUTO, c.avoidance.delta0 = 1.0, c.avoidance.auto_growth = 1.0),
           FF_ERR_CONTINUATION_RANGE);
    G_FAIL(c.avoidance.mode = FF_PMP_AVOID_REFERENCE, FF_ERR_BAD_MODE);
#undef G_FAIL
    /* uninitialised object */
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s, states, cmd, &rp), FF_ERR_NOT_INITIALISED);
    FF_CHECK(rp == 0 && cmd[0] == 0.0);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, 0.0, &next), FF_ERR_NOT_INITIALISED);
    FF_CHECK_STATUS(ff_guidance_init(&g, &o, &good), FF_OK);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s, NULL, cmd, &rp), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s, states, NULL, &rp), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s - 1.0, states, cmd, &rp), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, (double)NAN, states, cmd, &rp), FF_ERR_NOT_FINITE);
    states[8] = (double)NAN;
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s, states, cmd, &rp), FF_ERR_NOT_FINITE);
    FF_CHECK(rp == 0 && g.have_plan == 0 && g.failed_replans == 1);
    states[8] = 0.0;
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&g, good.t2_s + 1.0, states), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&g, 0.0, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_guidance_command_lvlhd(NULL, 0.0, cmd), FF_ERR_NULL_POINTER);
    /* a good step after the errors works */
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t1_s + 3.0, states, cmd, &rp), FF_OK);
    FF_CHECK(rp == 1 && g.have_plan == 1);
    /* after t2 with no window left: zero command, no replan */
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&g, good.t2_s + 1.0, states, cmd, &rp), FF_OK);
    FF_CHECK(rp == 0 && cmd[0] == 0.0);
}

/**
 * ff_guidance_replan_due and ff_guidance_replan_steps on values fixed by their definitions:
 * the due rule at and around its boundaries; the step count at the window's ends, at an exact
 * fraction (theta1 = 0, theta2 = 4, theta = 1: 3/4 of 2000 = 1500 exactly), just above an
 * integer (theta2 - theta = 0.5 + 2^-42 of a unit window: 1000 + 4.5e-10 is a double, and the
 * C rule has no tolerance, so 1001 — a rule with ceil(x - 1e-9) gives 1000), and the errors
 * (output 0).
 */
static void test_exported_rules(void)
{
    int due = -1, n = -1;
    /* due: no plan -> due while the window allows; a plan -> due from next_replan_s on */
    FF_CHECK_STATUS(ff_guidance_replan_due(0, 100.0, 500.0, 1000.0, 10.0, &due), FF_OK);
    FF_CHECK(due == 1);
    FF_CHECK_STATUS(ff_guidance_replan_due(1, 499.0, 500.0, 1000.0, 10.0, &due), FF_OK);
    FF_CHECK(due == 0);
    FF_CHECK_STATUS(ff_guidance_replan_due(1, 500.0, 500.0, 1000.0, 10.0, &due), FF_OK);
    FF_CHECK(due == 1);
    FF_CHECK_STATUS(ff_guidance_replan_due(1, 990.0, 500.0, 1000.0, 10.0, &due), FF_OK);
    FF_CHECK(due == 1); /* exactly min_replan_window_s left: still a replan */
    FF_CHECK_STATUS(ff_guidance_replan_due(0, 990.5, 500.0, 1000.0, 10.0, &due), FF_OK);
    FF_CHECK(due == 0); /* too late even without a plan */
    FF_CHECK_STATUS(ff_guidance_replan_due(0, 1.0, 2.0, 3.0, 1.0, NULL), FF_ERR_NULL_POINTER);
    due = 7;
    FF_CHECK_STATUS(ff_guidance_replan_due(2, 1.0, 2.0, 3.0, 1.0, &due), FF_ERR_BAD_MODE);
    FF_CHECK(due == 0);
    due = 7;
    FF_CHECK_STATUS(ff_guidance_replan_due(1, (double)NAN, 2.0, 3.0, 1.0, &due), FF_ERR_NOT_FINITE);
    FF_CHECK(due == 0);
    FF_CHECK_STATUS(ff_guidance_replan_due(1, 1.0, 2.0, 3.0, (double)INFINITY, &due), FF_ERR_NOT_FINITE);
    /* steps: the ends, an exact fraction, just above an integer, the floor of 16 */
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 4.0, 0.0, &n), FF_OK);
    FF_CHECK(n == 2000);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 4.0, 4.0, &n), FF_OK);
    FF_CHECK(n == FF_GUIDANCE_MIN_STEPS);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 4.0, 1.0, &n), FF_OK);
    FF_CHECK(n == 1500);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, 0.5 - ldexp(1.0, -42), &n), FF_OK);
    FF_CHECK(n == 1001);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, 0.999, &n), FF_OK);
    FF_CHECK(n == FF_GUIDANCE_MIN_STEPS); /* 2 or 3 steps, raised to the minimum */
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, 0.5, NULL), FF_ERR_NULL_POINTER);
    n = 7;
    FF_CHECK_STATUS(ff_guidance_replan_steps(FF_GUIDANCE_MIN_STEPS - 1, 0.0, 1.0, 0.5, &n),
                    FF_ERR_STEPS_RANGE);
    FF_CHECK(n == 0);
    FF_CHECK_STATUS(ff_guidance_replan_steps(FF_MAX_STEPS + 1, 0.0, 1.0, 0.5, &n),
                    FF_ERR_STEPS_RANGE);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, (double)NAN, 0.5, &n), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, (double)INFINITY, &n), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, -1e7, 1.0, 0.5, &n), FF_ERR_OUT_OF_RANGE);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 1.0, 1.0, 1.0, &n), FF_ERR_ANGLE_ORDER);
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, -0.1, &n), FF_ERR_OUT_OF_RANGE);
    n = 7;
    FF_CHECK_STATUS(ff_guidance_replan_steps(2000, 0.0, 1.0, 1.1, &n), FF_ERR_OUT_OF_RANGE);
    FF_CHECK(n == 0);
    printf("exported rules: due at and around next_replan_s and t2 - min_replan_window_s; "
           "steps 2000 / 16 / 1500 / 1001 (no tolerance) / 16; errors zero the output\n");
}

int main(void)
{
    test_exported_rules();
    (void)ff_test_uniform;
    test_schedule_and_command();
    test_bad_input();
    test_closed_loop_linear();
    test_warm_start();
    FF_TEST_END();
}
