/**
 * @file bench_eo.c
 * @brief Timing of the energy-optimal planner on the paper's case (Cho, Park &
 *        Choi 2008, eq. 34): one ff_eo_plan() at FF_DEFAULT_NODES, one
 *        ff_eo_thrust() and one ff_eo_state(), medians over repeated batches
 *        (CLOCK_MONOTONIC). Prints one machine-readable line:
 *
 *   bench_eo plan_median_us=... thrust_median_us=... state_median_us=... nodes=... rel_dJ=...
 *
 * rel_dJ is |J(default) - J(FF_MAX_NODES)| / J(FF_MAX_NODES). Never fails on speed.
 */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "ffcore/ffcore.h"

#define BENCH_BATCHES (31)
#define BENCH_PLAN_CALLS (2000)
#define BENCH_EVAL_CALLS (100000)
#define BENCH_STATE_CALLS (2000)

static double bench_now_s(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1.0e-9 * (double)ts.tv_nsec;
}

static void bench_sort(double *v, int n)
{
    int i;
    int j;
    for (i = 1; i < n; ++i) {
        double x = v[i];
        for (j = i - 1; (j >= 0) && (v[j] > x); --j) {
            v[j + 1] = v[j];
        }
        v[j + 1] = x;
    }
}

/* volatile sink so the optimiser keeps every call */
static volatile double bench_sink = 0.0;

int main(void)
{
    const double pi = 3.14159265358979323846;
    const double xi0[6] = {250.0, 0.0, 500.0, 0.0, -0.539385, 0.0};
    const double xif[6] = {500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0};
    FfOrbit orbit;
    FfEoPlan plan;
    FfEoPlan ref;
    FfEoWork work;
    double t_plan[BENCH_BATCHES];
    double t_thrust[BENCH_BATCHES];
    double t_state[BENCH_BATCHES];
    double thrust[3];
    double state[6];
    double rel_dj;
    int b;
    int i;
    int bad = 0;

    if (ff_orbit_init(&orbit, 7.78e6, 0.1, FF_MU_EARTH_M3S2) != FF_OK) {
        (void)printf("bench_eo error: orbit\n");
        return 1;
    }
    if ((ff_eo_plan(&orbit, 0.0, 2.0 * pi, xi0, xif, FF_DEFAULT_NODES, &plan, &work) != FF_OK) ||
        (ff_eo_plan(&orbit, 0.0, 2.0 * pi, xi0, xif, FF_MAX_NODES, &ref, &work) != FF_OK)) {
        (void)printf("bench_eo error: plan\n");
        return 1;
    }
    rel_dj = fabs(plan.cost_j - ref.cost_j) / ref.cost_j;

    for (b = 0; b < BENCH_BATCHES; ++b) {
        double t0 = bench_now_s();
        for (i = 0; i < BENCH_PLAN_CALLS; ++i) {
            /* vary theta0 by 0 (same plan) but read the result so nothing is hoisted */
            bad |= (int)ff_eo_plan(&orbit, 0.0, 2.0 * pi, xi0, xif, FF_DEFAULT_NODES, &plan,
                                   &work);
            bench_sink += plan.cost_j;
        }
        t_plan[b] = (bench_now_s() - t0) / (double)BENCH_PLAN_CALLS;

        t0 = bench_now_s();
        for (i = 0; i < BENCH_EVAL_CALLS; ++i) {
            double th = (2.0 * pi * (double)i) / (double)BENCH_EVAL_CALLS;
            bad |= (int)ff_eo_thrust(&plan, th, thrust);
            bench_sink += thrust[0];
        }
        t_thrust[b] = (bench_now_s() - t0) / (double)BENCH_EVAL_CALLS;

        t0 = bench_now_s();
        for (i = 0; i < BENCH_STATE_CALLS; ++i) {
            double th = (2.0 * pi * (double)i) / (double)BENCH_STATE_CALLS;
            bad |= (int)ff_eo_state(&plan, th, state);
            bench_sink += state[0];
        }
        t_state[b] = (bench_now_s() - t0) / (double)BENCH_STATE_CALLS;
    }
    if (bad != 0) {
        (void)printf("bench_eo error: a timed call failed\n");
        return 1;
    }
    bench_sort(t_plan, BENCH_BATCHES);
    bench_sort(t_thrust, BENCH_BATCHES);
    bench_sort(t_state, BENCH_BATCHES);
    (void)printf("bench_eo plan_median_us=%.4f thrust_median_us=%.5f state_median_us=%.4f "
                 "nodes=%d rel_dJ=%.3e\n",
                 1.0e6 * t_plan[BENCH_BATCHES / 2], 1.0e6 * t_thrust[BENCH_BATCHES / 2],
                 1.0e6 * t_state[BENCH_BATCHES / 2], FF_DEFAULT_NODES, rel_dj);
    return 0;
}
