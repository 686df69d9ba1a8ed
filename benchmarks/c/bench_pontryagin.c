/**
 * @file bench_pontryagin.c
 * @brief Plan time of ff_pmp_plan() against the step count n (250..8000) and
 *        the spacecraft count N (1..8) on the GTO case of Dumitriu et al.,
 *        exact and euler, and the time of the dense (6N)x(6N) recurrences for
 *        comparison; with collision avoidance (ff_pmp_plan_avoid): iterations and
 *        time, and the gto scenario's avoidance replan (N = 3, n = 2000): cold, warm from its
 *        converged reference, and the worst case (warm start, all FF_PMP_AVOID_MAX_ITER iterations). Prints one line per figure (median of repeats); never
 *        fails on speed. Target: N = 3, n = 2000 in <= 1 ms.
 *
 * Usage: bench_pontryagin [--quick | --loop K]
 *   --loop K: only K plans of the target problem (N = 3, n = 2000, exact, no outputs), one
 *             timing line, for a profiler: perf record bench_pontryagin --loop 1000
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ffcore/ffcore.h"
#include "gto_scenario.h"

#define DMAX (6 * FF_MAX_SPACECRAFT)

static double now_s(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static FfPmpWork work;
static FfPmpAvoidWork avoid_work;
static double traj[FF_PMP_TRAJ_MAX_LEN];
static double last_min_s; /* minimum of the last time_plan / time_dense repeats [s] */
static double u[FF_PMP_CONTROL_MAX_LEN];

/** Problem on the GTO window with N spacecraft spread over a few km. */
static void setup(FfOrbit *o, FfPmpProblem *pb, int n_sc, int steps, FfPmpDiscretization mode)
{
    int i, j;
    (void)ff_orbit_init(o, 2.66241e7, 0.7304, 3.986e14);
    (void)ff_pmp_problem_init(pb);
    (void)ff_time_to_true(o, 14416.94, &pb->theta1_rad);
    (void)ff_time_to_true(o, 28816.94, &pb->theta2_rad);
    pb->num_spacecraft = n_sc;
    pb->steps = steps;
    pb->discretization = mode;
    for (i = 0; i < n_sc; ++i) {
        for (j = 0; j < 6; j += 2) {
            pb->initial_lvlhd_dth[6 * i + j] = 1000.0 * (double)((i * 7 + j * 3) % 9 - 4);
            pb->initial_lvlhd_dth[6 * i + j + 1] = 500.0 * (double)((i * 5 + j) % 5 - 2);
            pb->target_lvlhd_dth[6 * i + j] = 100.0 * (double)((i * 3 + j * 5) % 7 - 3);
            pb->target_lvlhd_dth[6 * i + j + 1] = 20.0 * (double)((i + j) % 3 - 1);
        }
        pb->mass_kg[i] = 300.0;
    }
    pb->u_min_n = 1e-7;
    pb->u_max_n = 0.05;
}

/** Median time [s] of ff_pmp_plan over reps runs (with or without the output buffers). */
static double time_plan(int n_sc, int steps, FfPmpDiscretization mode, int with_outputs, int reps)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpOutputs out;
    double t[64];
    int r;
    setup(&o, &pb, n_sc, steps, mode);
    out.traj_lvlhd_dth = traj;
    out.traj_capacity = FF_PMP_TRAJ_MAX_LEN;
    out.u_lvlhd_mps2 = u;
    out.u_capacity = FF_PMP_CONTROL_MAX_LEN;
    out.u_clamped_lvlhd_mps2 = NULL;
    out.u_clamped_capacity = 0;
    if (reps > 64) {
        reps = 64;
    }
    for (r = 0; r < reps; ++r) {
        double t0 = now_s();
        FfStatus st = ff_pmp_plan(&o, &pb, &work, &plan, with_outputs ? &out : NULL);
        t[r] = now_s() - t0;
        if (st != FF_OK) {
            printf("plan failed: status %d\n", (int)st);
            return -1.0;
        }
    }
    qsort(t, (size_t)reps, sizeof(double), cmp_double);
    last_min_s = t[0];
    return t[reps / 2];
}

/** Median time [s] of the dense (6N)^2 recurrences P, Q, N (eqs. 15-18) over n steps. */
static double time_dense(int n_sc, int steps, int reps)
{
    static double a[DMAX * DMAX], b[DMAX * DMAX], c[DMAX * DMAX];
    static double p[DMAX * DMAX], q[DMAX * DMAX], nn[DMAX * DMAX], t1[DMAX * DMAX], t2[DMAX * DMAX];
    FfOrbit o;
    FfPmpProblem pb;
    double t[16], stm[36];
    int d = 6 * n_sc, r, k, i, j, l, s;
    setup(&o, &pb, n_sc, steps, FF_PMP_EXACT);
    if (reps > 16) {
        reps = 16;
    }
    for (r = 0; r < reps; ++r) {
        double t0 = now_s();
        memset(p, 0, sizeof p);
        memset(q, 0, sizeof q);
        memset(nn, 0, sizeof nn);
        for (i = 0; i < d; ++i) {
            p[i * d + i] = 1.0;
            nn[i * d + i] = 1.0;
        }
        for (k = 0; k < steps; ++k) {
            double th0 = pb.theta1_rad + (pb.theta2_rad - pb.theta1_rad) * k / steps;
            double th1 = pb.theta1_rad + (pb.theta2_rad - pb.theta1_rad) * (k + 1) / steps;
            (void)ff_lvlh_stm(&o, th1, th0, stm);
            memset(a, 0, sizeof(double) * (size_t)(d * d));
            for (s = 0; s < n_sc; ++s) {
                for (i = 0; i < 6; ++i) {
                    for (j = 0; j < 6; ++j) {
                        a[(6 * s + i) * d + 6 * s + j] = stm[i * 6 + j];
                    }
                }
            }
            memcpy(b, a, sizeof(double) * (size_t)(d * d));
            memcpy(c, a, sizeof(double) * (size_t)(d * d));
            /* N = C N ; P = A P ; Q = A Q + B N, dense */
            for (i = 0; i < d; ++i) {
                for (j = 0; j < d; ++j) {
                    double x = 0.0, y = 0.0, z = 0.0, w = 0.0;
                    for (l = 0; l < d; ++l) {
                        x += c[i * d + l] * nn[l * d + j];
                        y += a[i * d + l] * p[l * d + j];
                        z += a[i * d + l] * q[l * d + j];
                        w += b[i * d + l] * nn[l * d + j];
                    }
                    t1[i * d + j] = x;
                    t2[i * d + j] = y;
                    q[i * d + j] = z + w; /* in place: benchmark only, numbers meaningless */
                }
            }
            memcpy(nn, t1, sizeof(double) * (size_t)(d * d));
            memcpy(p, t2, sizeof(double) * (size_t)(d * d));
        }
        t[r] = now_s() - t0;
    }
    qsort(t, (size_t)reps, sizeof(double), cmp_double);
    last_min_s = t[0];
    return t[reps / 2] + 0.0 * q[0];
}

/** Median time [s] of ff_pmp_plan_avoid (N = 3, n = 2000); tol_rel <= 0 forces every iteration. */
static double time_avoid(double rho_min, double weight_units, double tol_rel, int reps,
                         FfPmpAvoidReport *rep)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    double t[64], unit = 0.0;
    int r;
    setup(&o, &pb, 3, 2000, FF_PMP_EXACT);
    (void)ff_pmp_avoidance_init(&av);
    (void)ff_pmp_avoidance_unit_weight(&o, &unit);
    av.mode = FF_PMP_AVOID_FIXED;
    av.rho_min_m = rho_min;
    av.delta0 = weight_units * unit;
    av.tol_rel = (tol_rel > 0.0) ? tol_rel : 1e-300;
    if (reps > 64) {
        reps = 64;
    }
    for (r = 0; r < reps; ++r) {
        double t0 = now_s();
        FfStatus st = ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, rep, NULL);
        t[r] = now_s() - t0;
        if (st != FF_OK) {
            printf("avoid plan failed: status %d\n", (int)st);
            return -1.0;
        }
    }
    qsort(t, (size_t)reps, sizeof(double), cmp_double);
    return t[reps / 2];
}

/** The built-in gto scenario (tests/c/gto_scenario.h) on the GTO window, N = 3, n = 2000, exact. */
static void setup_gto(FfOrbit *o, FfPmpProblem *pb, FfPmpAvoidance *av)
{
    int i;
    setup(o, pb, 3, 2000, FF_PMP_EXACT);
    for (i = 0; i < 3; ++i) {
        (void)ff_lvlh_state_dt_to_dth(o, pb->theta1_rad, gto_initial_lvlhd_dt[i], &pb->initial_lvlhd_dth[6 * i]);
        (void)ff_lvlh_state_dt_to_dth(o, pb->theta2_rad, gto_target_lvlhd_dt[i], &pb->target_lvlhd_dth[6 * i]);
        pb->mass_kg[i] = GTO_MASS_KG;
    }
    (void)ff_pmp_avoidance_init(av);
    av->mode = FF_PMP_AVOID_FIXED;
    av->rho_min_m = GTO_RHO_MIN_M;
    av->delta0 = GTO_DELTA0;
}

/** Median and minimum time [s] of ff_pmp_plan_avoid on the gto problem; warm: from the
 *  reference the previous call left (the first call runs cold to make one). */
static void time_gto(int warm, double tol_rel, int reps, double *t_med, double *t_min,
                     FfPmpAvoidReport *rep)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    double t[64];
    int r;
    setup_gto(&o, &pb, &av);
    reps = (reps > 64) ? 64 : reps;
    (void)ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, rep, NULL); /* cold: makes r */
    av.warm_start = warm;
    av.tol_rel = (tol_rel > 0.0) ? tol_rel : 1e-300;
    for (r = 0; r < reps; ++r) {
        double t0;
        if (warm == 0) {
            /* nothing to restore: a cold call ignores the reference */
        } else {
            av.tol_rel = 1e-3; /* restore the converged reference before each timed warm call */
            av.warm_start = 0;
            (void)ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, rep, NULL);
            av.warm_start = 1;
            av.tol_rel = (tol_rel > 0.0) ? tol_rel : 1e-300;
        }
        t0 = now_s();
        if (ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, rep, NULL) != FF_OK) {
            printf("gto avoid plan failed\n");
        }
        t[r] = now_s() - t0;
    }
    qsort(t, (size_t)reps, sizeof(double), cmp_double);
    *t_med = t[reps / 2];
    *t_min = t[0];
}

int main(int argc, char **argv)
{
    static const int ns[] = {250, 500, 1000, 2000, 4000, 8000};
    int quick = (argc > 1) && (strcmp(argv[1], "--quick") == 0);
    int reps = quick ? 5 : 31;
    int i, n_sc;
    double t_target;

    if ((argc > 2) && (strcmp(argv[1], "--loop") == 0)) {
        FfOrbit o;
        FfPmpProblem pb;
        FfPmpPlan plan;
        int k, loops = atoi(argv[2]);
        double t0;
        setup(&o, &pb, 3, 2000, FF_PMP_EXACT);
        t0 = now_s();
        for (k = 0; k < loops; ++k) {
            if (ff_pmp_plan(&o, &pb, &work, &plan, NULL) != FF_OK) {
                printf("plan failed\n");
                return 1;
            }
        }
        printf("%d plans (N = 3, n = 2000, exact): %.3f ms each\n", loops,
               1e3 * (now_s() - t0) / (loops > 0 ? loops : 1));
        return 0;
    }

    printf("# ff_pmp_plan on the GTO window (e = 0.7304), median of %d runs\n", reps);
    printf("# plan = both passes (Lambda(0) solve, controls, clamp, cost); +out = also writing trajectory and controls\n");
    for (i = 0; i < 6; ++i) {
        double te = time_plan(3, ns[i], FF_PMP_EXACT, 0, reps);
        double to = time_plan(3, ns[i], FF_PMP_EXACT, 1, reps);
        double tu = time_plan(3, ns[i], FF_PMP_EULER, 0, reps);
        printf("N = 3  n = %4d  exact %8.3f ms  exact+out %8.3f ms  euler %8.3f ms  exact per step %6.1f ns\n",
               ns[i], 1e3 * te, 1e3 * to, 1e3 * tu, 1e9 * te / ns[i]);
    }
    for (n_sc = 1; n_sc <= FF_MAX_SPACECRAFT; ++n_sc) {
        double te = time_plan(n_sc, 2000, FF_PMP_EXACT, 0, reps);
        double to = time_plan(n_sc, 2000, FF_PMP_EXACT, 1, reps);
        double tu = time_plan(n_sc, 2000, FF_PMP_EULER, 0, reps);
        printf("N = %d  n = 2000  exact %8.3f ms  exact+out %8.3f ms  euler %8.3f ms\n", n_sc, 1e3 * te,
               1e3 * to, 1e3 * tu);
    }
    for (n_sc = 1; n_sc <= FF_MAX_SPACECRAFT; n_sc += (n_sc < 3) ? 2 : 5) {
        double td = time_dense(n_sc, 2000, quick ? 3 : 7);
        double td_min = last_min_s;
        double te = time_plan(n_sc, 2000, FF_PMP_EXACT, 0, reps);
        double te_min = last_min_s;
        /* the ratio of the minima is the more robust to a burst of load on a shared machine */
        printf("N = %d  n = 2000  dense (6N)^3 recurrences only %9.3f ms  structured plan %7.3f ms  ratio %6.1f"
               "  (minima %.3f / %.3f ms, ratio %.1f)\n",
               n_sc, 1e3 * td, 1e3 * te, td / te, 1e3 * td_min, 1e3 * te_min, td_min / te_min);
    }
    {
        FfPmpAvoidReport rep;
        double t_off = time_avoid(1.0, 0.0, 1e-3, reps, &rep);
        printf("avoidance off (ff_pmp_plan_avoid, N = 3, n = 2000): %.3f ms, closest approach %.1f m\n",
               1e3 * t_off, rep.unprotected_closest_m);
    }
    {
        FfPmpAvoidReport rep;
        double med, mn;
        int r2 = quick ? 3 : 11;
        time_gto(0, 1e-3, r2, &med, &mn, &rep);
        printf("gto replan at t1, cold (N = 3, n = 2000, rho_min 100 m, delta0 2.155e-11): median %.3f ms, "
               "min %.3f ms, %d iterations, converged %d, closest %.2f m (free plan %.2f m)\n",
               1e3 * med, 1e3 * mn, rep.iterations, rep.converged, rep.closest_m, rep.unprotected_closest_m);
        time_gto(1, 1e-3, r2, &med, &mn, &rep);
        printf("gto replan at t1, warm from its converged reference: median %.3f ms, min %.3f ms, "
               "%d iterations, converged %d, closest %.2f m\n", 1e3 * med, 1e3 * mn, rep.iterations,
               rep.converged, rep.closest_m);
        time_gto(1, 0.0, quick ? 3 : 5, &med, &mn, &rep);
        printf("worst-case gto replan (warm start, all %d iterations: 3 + %d sweeps): median %.3f ms, min %.3f ms\n",
               rep.iterations, rep.iterations, 1e3 * med, 1e3 * mn);
    }
    t_target = time_plan(3, 2000, FF_PMP_EXACT, 0, reps);
    printf("target N = 3, n = 2000, exact: %.3f ms (target <= 1 ms: %s)\n", 1e3 * t_target,
           t_target <= 1e-3 ? "met" : "missed");
    return 0;
}
