/**
 * @file test_pontryagin.c
 * @brief Pontryagin planner (ff_pontryagin.h), avoidance off:
 *  - an FF_PMP_EXACT plan, propagated by RK4 with many substeps and its
 *    piecewise-constant controls, meets the target to <= 1e-6 m and 1e-9 m/s
 *    (RSW d/dt velocities), on the GTO case of Dumitriu et al. and on the
 *    worked example of Cho et al.;
 *  - an FF_PMP_EULER plan's miss halves when n doubles (first order);
 *  - the plan converges to the closed-form optimum of ff_eo_plan() after the
 *    frame change (cost and thrust profile within 1e-4 at FF_PMP_DEFAULT_STEPS);
 *  - N = 1..8 random cases against a dense (6N)x(6N) transcription of the
 *    paper's recurrences (15)-(19), in the paper's physical units, built from
 *    ff_th_stm (not from the planner's own LVLH_D kernels), to <= 1e-9;
 *  - clamping (eq. 9) and every bad-input status with the documented outputs.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

#define MU FF_MU_EARTH_M3S2
#define NMAX FF_MAX_SPACECRAFT
#define DMAX (6 * NMAX)

static const double tpi = 3.14159265358979323846;

/* ------------------------------------------------------------------------ */
/* scenario helpers                                                          */
/* ------------------------------------------------------------------------ */

/** GTO of the paper: a = 26624.1 km, e = 0.7304, window from t1 = 14416.94 s to t2 = 28816.94 s. */
static void gto(FfOrbit *o, double *th1, double *th2)
{
    (void)ff_orbit_init(o, 2.66241e7, 0.7304, 3.986e14);
    (void)ff_time_to_true(o, 14416.94, th1);
    (void)ff_time_to_true(o, 28816.94, th2);
}

/** Table 1, SC2, LVLH_D with d/dt velocities, at theta1 and theta2. */
static const double sc2_a_dt[6] = {2996.28, -0.041224, -866.78, -0.040108, 296.12, -0.040155};
static const double sc2_b_dt[6] = {-242.10, 0.000559, 62.35, 0.012858, 0.00, 0.000155};

/** Random LVLH_D d/dt state: positions within +-r m, velocities within +-v m/s. */
static void random_state_dt(unsigned long long *rng, double r, double v, double s[6])
{
    int i;
    for (i = 0; i < 6; i += 2) {
        s[i] = ff_test_uniform(rng, -r, r);
        s[i + 1] = ff_test_uniform(rng, -v, v);
    }
}

/** Set spacecraft i of a problem from LVLH_D d/dt states. */
static void set_sc(const FfOrbit *o, FfPmpProblem *pb, int i, const double a_dt[6],
                   const double b_dt[6])
{
    (void)ff_lvlh_state_dt_to_dth(o, pb->theta1_rad, a_dt, &pb->initial_lvlhd_dth[6 * i]);
    (void)ff_lvlh_state_dt_to_dth(o, pb->theta2_rad, b_dt, &pb->target_lvlhd_dth[6 * i]);
}

/* ------------------------------------------------------------------------ */
/* high-accuracy propagation of a plan (RK4, piecewise-constant controls)    */
/* ------------------------------------------------------------------------ */

static void rhs(const FfOrbit *o, double th, const double s[6], const double u_xyz[3],
                double ds[6])
{
    double a[36], sc = 0.0;
    int i, k;
    (void)ff_lvlh_a_matrix(o->ecc, th, a);
    (void)ff_lvlh_input_scale(o, th, &sc);
    for (i = 0; i < 6; ++i) {
        ds[i] = 0.0;
        for (k = 0; k < 6; ++k) {
            ds[i] += a[i * 6 + k] * s[k];
        }
    }
    ds[FF_LVLHD_XP] += sc * u_xyz[0];
    ds[FF_LVLHD_YP] += sc * u_xyz[1];
    ds[FF_LVLHD_ZP] += sc * u_xyz[2];
}

/** Propagate spacecraft i from theta1 with the plan's controls, sub RK4 substeps per step. */
static void propagate(const FfOrbit *o, const FfPmpProblem *pb, const double *u, int i, int sub,
                      double s[6])
{
    int k, m, j, n = pb->steps, N = pb->num_spacecraft;
    double span = pb->theta2_rad - pb->theta1_rad;
    memcpy(s, &pb->initial_lvlhd_dth[6 * i], 6 * sizeof(double));
    for (k = 0; k < n; ++k) {
        const double *uk = &u[3 * (k * N + i)];
        double t0 = pb->theta1_rad + span * ((double)k / n);
        double t1 = (k + 1 == n) ? pb->theta2_rad : pb->theta1_rad + span * ((double)(k + 1) / n);
        double h = (t1 - t0) / sub;
        for (m = 0; m < sub; ++m) {
            double t = t0 + m * h, k1[6], k2[6], k3[6], k4[6], y[6];
            rhs(o, t, s, uk, k1);
            for (j = 0; j < 6; ++j) y[j] = s[j] + 0.5 * h * k1[j];
            rhs(o, t + 0.5 * h, y, uk, k2);
            for (j = 0; j < 6; ++j) y[j] = s[j] + 0.5 * h * k2[j];
            rhs(o, t + 0.5 * h, y, uk, k3);
            for (j = 0; j < 6; ++j) y[j] = s[j] + h * k3[j];
            rhs(o, t + h, y, uk, k4);
            for (j = 0; j < 6; ++j) s[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

/** Final miss of spacecraft i in RSW d/dt: position [m] and velocity [m/s] norms. */
static void miss_rsw(const FfOrbit *o, const FfPmpProblem *pb, const double s[6], int i,
                     double *dp, double *dv)
{
    double got[6], want[6];
    int j;
    (void)ff_lvlh_state_to_rsw_dt(o, pb->theta2_rad, s, got);
    (void)ff_lvlh_state_to_rsw_dt(o, pb->theta2_rad, &pb->target_lvlhd_dth[6 * i], want);
    *dp = 0.0;
    *dv = 0.0;
    for (j = 0; j < 3; ++j) {
        *dp += (got[j] - want[j]) * (got[j] - want[j]);
        *dv += (got[j + 3] - want[j + 3]) * (got[j + 3] - want[j + 3]);
    }
    *dp = sqrt(*dp);
    *dv = sqrt(*dv);
}

static FfPmpWork work;
static double traj_buf[FF_PMP_TRAJ_MAX_LEN];
static double u_buf[FF_PMP_CONTROL_MAX_LEN];
static double uc_buf[FF_PMP_CONTROL_MAX_LEN];

static FfPmpOutputs all_outputs(void)
{
    FfPmpOutputs out;
    out.traj_lvlhd_dth = traj_buf;
    out.traj_capacity = FF_PMP_TRAJ_MAX_LEN;
    out.u_lvlhd_mps2 = u_buf;
    out.u_capacity = FF_PMP_CONTROL_MAX_LEN;
    out.u_clamped_lvlhd_mps2 = uc_buf;
    out.u_clamped_capacity = FF_PMP_CONTROL_MAX_LEN;
    return out;
}

/* ------------------------------------------------------------------------ */
/* exact plans meet their targets                                            */
/* ------------------------------------------------------------------------ */

static void test_exact_meets_target(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpOutputs out = all_outputs();
    unsigned long long rng = 0x5eedULL;
    double a_dt[6], b_dt[6], s[6], dp, dv, worst_p = 0.0, worst_v = 0.0;
    int i, c;

    for (c = 0; c < 2; ++c) {
        FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
        if (c == 0) {
            gto(&o, &pb.theta1_rad, &pb.theta2_rad);
            pb.num_spacecraft = 3;
            set_sc(&o, &pb, 1, sc2_a_dt, sc2_b_dt);
            for (i = 0; i < 3; i += 2) {
                random_state_dt(&rng, 4000.0, 0.1, a_dt);
                random_state_dt(&rng, 250.0, 0.01, b_dt);
                set_sc(&o, &pb, i, a_dt, b_dt);
            }
        } else {
            /* Cho et al.'s worked example: e = 0.1, one revolution from perigee */
            const double xi0[6] = {250.0, 0.0, 500.0, 0.0, -0.539385, 0.0};
            const double xif[6] = {500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0};
            FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.1, MU), FF_OK);
            pb.theta1_rad = 0.0;
            pb.theta2_rad = 2.0 * tpi;
            pb.num_spacecraft = 1;
            FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, 0.0, xi0, pb.initial_lvlhd_dth), FF_OK);
            FF_CHECK_STATUS(ff_lvlh_state_from_rsw_dt(&o, 2.0 * tpi, xif, pb.target_lvlhd_dth),
                            FF_OK);
        }
        FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, &out), FF_OK);
        FF_CHECK(plan.valid_marker == FF_PMP_PLAN_VALID_MARKER);
        for (i = 0; i < pb.num_spacecraft; ++i) {
            int j;
            propagate(&o, &pb, u_buf, i, 20, s);
            miss_rsw(&o, &pb, s, i, &dp, &dv);
            worst_p = fmax(worst_p, dp);
            worst_v = fmax(worst_v, dv);
            /* the trajectory buffer ends on the target and starts on the initial state */
            for (j = 0; j < 6; ++j) {
                FF_CHECK_NEAR(traj_buf[6 * (pb.steps * pb.num_spacecraft + i) + j],
                              pb.target_lvlhd_dth[6 * i + j], 1e-6);
                FF_CHECK(traj_buf[6 * i + j] == pb.initial_lvlhd_dth[6 * i + j]);
            }
        }
        printf("exact case %d: planned miss %.2e m, %.2e m/rad; cond %.2e / %.2e; J %.6e\n", c,
               plan.miss_pos_m, plan.miss_vel_m_rad, plan.cond_xz, plan.cond_y,
               plan.cost_energy);
        /* the two passes use the same operators (block frame, ff_pmp_steps.c), so the
           planned trajectory ends on the target to round-off: measured 1.7e-11 and 2.4e-11 m;
           a first pass in blocks with the second pass per step gave 7e-9 m
           (benchmarks/experiments/README.md), which this bound rejects */
        FF_CHECK(plan.miss_pos_m <= 1e-9);
    }
    printf("exact plans propagated by RK4 (20 substeps): miss %.2e m, %.2e m/s\n", worst_p,
           worst_v);
    FF_CHECK(worst_p <= 1e-6);
    FF_CHECK(worst_v <= 1e-9);
}

/* ------------------------------------------------------------------------ */
/* euler is first order                                                      */
/* ------------------------------------------------------------------------ */

static void test_euler_first_order(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpOutputs out = all_outputs();
    double miss[5], s[6], dv;
    int r, n = 400;

    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    gto(&o, &pb.theta1_rad, &pb.theta2_rad);
    pb.discretization = FF_PMP_EULER;
    set_sc(&o, &pb, 0, sc2_a_dt, sc2_b_dt);
    for (r = 0; r < 5; ++r, n *= 2) {
        pb.steps = n;
        FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, &out), FF_OK);
        propagate(&o, &pb, u_buf, 0, 8, s);
        miss_rsw(&o, &pb, s, 0, &miss[r], &dv);
        printf("euler n = %5d: miss %.4e m (planned %.1e m)%s", n, miss[r], plan.miss_pos_m,
               r > 0 ? "" : "\n");
        if (r > 0) {
            printf(", ratio %.3f\n", miss[r - 1] / miss[r]);
            FF_CHECK(miss[r - 1] / miss[r] > 1.8 && miss[r - 1] / miss[r] < 2.2);
        }
    }
    /* the paper's scheme misses by metres at these n; exact is 1e6 times better */
    FF_CHECK(miss[4] > 1e-3);
}

/* ------------------------------------------------------------------------ */
/* convergence to the closed-form optimum (Cho et al.)                       */
/* ------------------------------------------------------------------------ */

static void test_closed_form(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpOutputs out = all_outputs();
    FfEoPlan eo;
    FfEoWork eow;
    unsigned long long rng = 0xc0ffeeULL;
    int c, i, k;

    for (c = 0; c < 3; ++c) {
        double xi0[6], xif[6], worst_t = 0.0, tmax = 0.0, j_cho_sum = 0.0;
        FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
        if (c == 0) {
            gto(&o, &pb.theta1_rad, &pb.theta2_rad);
            pb.num_spacecraft = 3;
            set_sc(&o, &pb, 0, sc2_a_dt, sc2_b_dt);
            for (i = 1; i < 3; ++i) {
                double a_dt[6], b_dt[6];
                random_state_dt(&rng, 4000.0, 0.1, a_dt);
                random_state_dt(&rng, 250.0, 0.01, b_dt);
                set_sc(&o, &pb, i, a_dt, b_dt);
            }
        } else {
            /* e = 0.1 (Cho) over one revolution, and e = 0.5 over 1.3 revolutions */
            FF_CHECK_STATUS(ff_orbit_init(&o, c == 1 ? 7.78e6 : 1.5e7, c == 1 ? 0.1 : 0.5, MU),
                            FF_OK);
            pb.theta1_rad = c == 1 ? 0.0 : 1.0;
            pb.theta2_rad = pb.theta1_rad + (c == 1 ? 2.0 * tpi : 2.6 * tpi);
            pb.num_spacecraft = 2;
            for (i = 0; i < 2; ++i) {
                double a_dt[6], b_dt[6];
                random_state_dt(&rng, 1000.0, 0.5, a_dt);
                random_state_dt(&rng, 1000.0, 0.5, b_dt);
                set_sc(&o, &pb, i, a_dt, b_dt);
            }
        }
        FF_CHECK(pb.steps == FF_PMP_DEFAULT_STEPS);
        FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, &out), FF_OK);
        for (i = 0; i < pb.num_spacecraft; ++i) {
            FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, pb.theta1_rad, &pb.initial_lvlhd_dth[6 * i],
                                                    xi0),
                            FF_OK);
            FF_CHECK_STATUS(ff_lvlh_state_to_rsw_dt(&o, pb.theta2_rad, &pb.target_lvlhd_dth[6 * i],
                                                    xif),
                            FF_OK);
            FF_CHECK_STATUS(ff_eo_plan(&o, pb.theta1_rad, pb.theta2_rad, xi0, xif, FF_DEFAULT_NODES,
                                       &eo, &eow),
                            FF_OK);
            j_cho_sum += eo.cost_j;
            /* thrust profile: U(k) (held over the step) against T at the step's midpoint */
            for (k = 0; k < pb.steps; ++k) {
                double th = pb.theta1_rad + (k + 0.5) * plan.dtheta_rad, t[3], u_rsw[3];
                int j;
                FF_CHECK(ff_eo_thrust(&eo, th, t) == FF_OK);
                (void)ff_lvlh_vec_to_rsw(&u_buf[3 * (k * pb.num_spacecraft + i)], u_rsw);
                for (j = 0; j < 3; ++j) {
                    worst_t = fmax(worst_t, fabs(u_rsw[j] - t[j]));
                    tmax = fmax(tmax, fabs(t[j]));
                }
            }
        }
        printf("closed form case %d: J_D = %.9e, 2 J_Cho = %.9e (rel %.2e); thrust rel %.2e\n", c,
               plan.cost_energy, 2.0 * j_cho_sum,
               fabs(plan.cost_energy - 2.0 * j_cho_sum) / (2.0 * j_cho_sum), worst_t / tmax);
        FF_CHECK_REL(plan.cost_energy, 2.0 * j_cho_sum, 1e-4);
        FF_CHECK(worst_t <= 1e-4 * tmax);
    }
}

/* ------------------------------------------------------------------------ */
/* dense oracle: the paper's recurrences on (6N)x(6N) matrices               */
/* ------------------------------------------------------------------------ */

/** LVLH_D d/dtheta STM from th0 to th through ff_th_stm (pseudo) and the conversions. */
static void stm_th(const FfOrbit *o, double th, double th0, double phi[36])
{
    double stm[36];
    int j, i, k;
    (void)ff_th_stm(o, th, th0, stm);
    for (j = 0; j < 6; ++j) {
        double e_j[6] = {0}, rsw[6], ps[6], ps1[6], col[6];
        e_j[j] = 1.0;
        (void)ff_lvlh_state_to_rsw_dt(o, th0, e_j, rsw);
        (void)ff_th_physical_to_pseudo(o, th0, rsw, ps);
        for (i = 0; i < 6; ++i) {
            ps1[i] = 0.0;
            for (k = 0; k < 6; ++k) ps1[i] += stm[i * 6 + k] * ps[k];
        }
        (void)ff_th_pseudo_to_physical(o, th, ps1, rsw);
        (void)ff_lvlh_state_from_rsw_dt(o, th, rsw, col);
        for (i = 0; i < 6; ++i) phi[i * 6 + j] = col[i];
    }
}

typedef struct {
    int d;                /* 6 N */
    double abar[DMAX * DMAX];
    double bbar[DMAX * DMAX];
    double g[DMAX * 3 * NMAX]; /* d x 3N, physical: X(k+1) = Abar X + G U */
    double cbar[DMAX * DMAX];  /* Cbar(k-1) */
} Dense;

/** theta_k as the planner computes it. */
static double th_k(const FfPmpProblem *pb, int k)
{
    return (k >= pb->steps) ? pb->theta2_rad
                            : pb->theta1_rad + (pb->theta2_rad - pb->theta1_rad) * ((double)k / pb->steps);
}

/** Dense step k: Abar(k), G(k), Bbar(k) = -G G^T / (2 dth), Cbar(k-1), block-diagonal over spacecraft. */
static void dense_step(const FfOrbit *o, const FfPmpProblem *pb, int k, Dense *ds)
{
    static const double glx[4] = {-0.861136311594052573, -0.339981043584856257,
                                  0.339981043584856257, 0.861136311594052573};
    static const double glw[4] = {0.347854845137453572, 0.652145154862546428,
                                  0.652145154862546428, 0.347854845137453572};
    const int N = pb->num_spacecraft, d = 6 * N;
    const double t0 = th_k(pb, k), t1 = th_k(pb, k + 1), dth = (pb->theta2_rad - pb->theta1_rad) / pb->steps;
    double a6[36], c6[36], g6[18] = {0};
    int i, r, c, j;
    ds->d = d;
    if (pb->discretization == FF_PMP_EXACT) {
        double ainv[36];
        stm_th(o, t1, t0, a6);
        stm_th(o, t0, t1, ainv); /* Abar(k)^-1, so Cbar(k-1) = Abar(k)^-T */
        for (r = 0; r < 6; ++r)
            for (c = 0; c < 6; ++c) c6[r * 6 + c] = ainv[c * 6 + r];
        for (j = 0; j < 4; ++j) {
            double phi = t0 + 0.5 * (t1 - t0) * (1.0 + glx[j]), w = 0.5 * (t1 - t0) * glw[j], sc;
            double p[36];
            stm_th(o, t1, phi, p);
            (void)ff_lvlh_input_scale(o, phi, &sc);
            for (r = 0; r < 6; ++r) {
                g6[r * 3 + 0] += w * p[r * 6 + FF_LVLHD_XP] * sc;
                g6[r * 3 + 1] += w * p[r * 6 + FF_LVLHD_YP] * sc;
                g6[r * 3 + 2] += w * p[r * 6 + FF_LVLHD_ZP] * sc;
            }
        }
    } else {
        double a[36], ap[36], sc;
        (void)ff_lvlh_a_matrix(o->ecc, t0, a);
        (void)ff_lvlh_a_matrix(o->ecc, th_k(pb, k > 0 ? k - 1 : 0), ap);
        (void)ff_lvlh_input_scale(o, t0, &sc);
        for (r = 0; r < 6; ++r)
            for (c = 0; c < 6; ++c) {
                a6[r * 6 + c] = (r == c) + dth * a[r * 6 + c];
                c6[r * 6 + c] = (r == c) - dth * ap[c * 6 + r];
            }
        g6[FF_LVLHD_XP * 3 + 0] = dth * sc;
        g6[FF_LVLHD_YP * 3 + 1] = dth * sc;
        g6[FF_LVLHD_ZP * 3 + 2] = dth * sc;
    }
    memset(ds->abar, 0, sizeof ds->abar);
    memset(ds->cbar, 0, sizeof ds->cbar);
    memset(ds->g, 0, sizeof ds->g);
    for (i = 0; i < N; ++i) {
        for (r = 0; r < 6; ++r) {
            for (c = 0; c < 6; ++c) {
                ds->abar[(6 * i + r) * d + 6 * i + c] = a6[r * 6 + c];
                ds->cbar[(6 * i + r) * d + 6 * i + c] = c6[r * 6 + c];
            }
            for (c = 0; c < 3; ++c) ds->g[(6 * i + r) * (3 * N) + 3 * i + c] = g6[r * 3 + c];
        }
    }
    /* Bbar = -G G^T / (2 dth), dense */
    for (r = 0; r < d; ++r)
        for (c = 0; c < d; ++c) {
            double s = 0.0;
            for (j = 0; j < 3 * N; ++j) s += ds->g[r * 3 * N + j] * ds->g[c * 3 * N + j];
            ds->bbar[r * d + c] = -s / (2.0 * dth);
        }
}

static void dmul(int d, const double *a, const double *b, double *c)
{
    int i, j, k;
    for (i = 0; i < d; ++i)
        for (j = 0; j < d; ++j) {
            double s = 0.0;
            for (k = 0; k < d; ++k) s += a[i * d + k] * b[k * d + j];
            c[i * d + j] = s;
        }
}

/** Gaussian elimination with partial pivoting in long double, after row/column equilibration. */
static void dense_solve(int d, const double *q, const double *rhs, double *x)
{
    static long double m[DMAX * (DMAX + 1)];
    long double cs[DMAX];
    int i, j, k;
    for (j = 0; j < d; ++j) {
        long double mx = 0.0L;
        for (i = 0; i < d; ++i) mx = fmaxl(mx, fabsl((long double)q[i * d + j]));
        cs[j] = 1.0L / mx;
    }
    for (i = 0; i < d; ++i) {
        long double mx = 0.0L;
        for (j = 0; j < d; ++j) mx = fmaxl(mx, fabsl((long double)q[i * d + j] * cs[j]));
        for (j = 0; j < d; ++j) m[i * (d + 1) + j] = (long double)q[i * d + j] * cs[j] / mx;
        m[i * (d + 1) + d] = (long double)rhs[i] / mx;
    }
    for (k = 0; k < d; ++k) {
        int p = k;
        for (i = k + 1; i < d; ++i)
            if (fabsl(m[i * (d + 1) + k]) > fabsl(m[p * (d + 1) + k])) p = i;
        for (j = 0; j <= d; ++j) {
            long double t = m[k * (d + 1) + j];
            m[k * (d + 1) + j] = m[p * (d + 1) + j];
            m[p * (d + 1) + j] = t;
        }
        for (i = k + 1; i < d; ++i) {
            long double f = m[i * (d + 1) + k] / m[k * (d + 1) + k];
            for (j = k; j <= d; ++j) m[i * (d + 1) + j] -= f * m[k * (d + 1) + j];
        }
    }
    for (i = d - 1; i >= 0; --i) {
        long double s = m[i * (d + 1) + d];
        for (j = i + 1; j < d; ++j) s -= m[i * (d + 1) + j] * (long double)x[j];
        x[i] = (double)(s / m[i * (d + 1) + i]);
    }
    for (j = 0; j < d; ++j) x[j] = (double)((long double)x[j] * cs[j]);
}

static Dense dstep;
static double P[DMAX * DMAX], Q[DMAX * DMAX], Nm[DMAX * DMAX], T1[DMAX * DMAX], T2[DMAX * DMAX];

/**
 * The paper's algorithm verbatim on dense matrices: P(0) = Abar(0), Q(0) = Bbar(0),
 * then P(k) = Abar P, Q(k) = Abar Q + Bbar N(k-1), N(k-1) = Cbar(k-1) N(k-2);
 * eq. (19); then a second sweep giving U(k) = -G^T Lambda(k) / (2 dth) (eq. 13) with
 * Lambda(k) = N(k-1) Lambda(0) (eq. 18) and X(k+1) = P(k) a + Q(k) Lambda(0) (eq. 17).
 * Returns the largest relative differences of Lambda(0), U and X to the planner's.
 */
/**
 * D(k) = -dL/dX of the eq. (10) penalty at a node, paper units, written independently of the
 * planner: for each pair with rho < rho_min, D_i = 2 delta0 (rho_min - rho) (r_i - r_j)/rho on
 * spacecraft i's position costates (x, z, y at 0, 2, 4), D_j the opposite. ref: N (x, y, z).
 */
static void dense_d(int N, const double *ref, double delta0, double rho_min, double *dvec)
{
    int i, j, c;
    memset(dvec, 0, sizeof(double) * (size_t)(6 * N));
    for (i = 0; i < N; ++i)
        for (j = i + 1; j < N; ++j) {
            double e[3], r = 0.0;
            for (c = 0; c < 3; ++c) {
                e[c] = ref[3 * i + c] - ref[3 * j + c];
                r += e[c] * e[c];
            }
            r = sqrt(r);
            if (r < rho_min) {
                double m = 2.0 * delta0 * (rho_min - r) / r;
                static const int slot[3] = {FF_LVLHD_X, FF_LVLHD_Y, FF_LVLHD_Z};
                for (c = 0; c < 3; ++c) {
                    dvec[6 * i + slot[c]] += m * e[c];
                    dvec[6 * j + slot[c]] -= m * e[c];
                }
            }
        }
}

static double Vv[DMAX], Sv[DMAX];

/*
 * With ref != NULL, the same with the avoidance term on the fixed reference ref
 * ((n+1) N (x, y, z)): V(k-1) = Cbar(k-1) V(k-2) + Dbar(k-1), S(k) = Abar S(k-1) + Bbar V(k-1),
 * Lambda(k) = N(k-1) Lambda(0) + V(k-1), X(k+1) = P a + Q Lambda(0) + S(k) (eqs. 16-18), with
 * Dbar(k-1) = dth Cbar(k-1) D(ref(k)) (exact, docs/pontryagin.md) or dth D(ref(k-1)) (euler,
 * the paper's Dbar = dtheta D(k)), and eq. (19) with S(n-1).
 */
static void dense_oracle_d(const FfOrbit *o, const FfPmpProblem *pb, const FfPmpPlan *plan,
                           const double *ref, double delta0, double rho_min,
                           double *e_lam, double *e_u, double *e_x)
{
    const int N = pb->num_spacecraft, d = 6 * N, n = pb->steps;
    const double dth = (pb->theta2_rad - pb->theta1_rad) / n;
    double lam0[DMAX], rhs[DMAX], umax = 0.0, xmax = 0.0, lmax = 0.0, du = 0.0, dx = 0.0, dl = 0.0;
    int k, i, j, pass;
    for (pass = 0; pass < 2; ++pass) {
        memset(Vv, 0, sizeof Vv);
        memset(Sv, 0, sizeof Sv);
        for (k = 0; k < n; ++k) {
            dense_step(o, pb, k, &dstep);
            if (k == 0) {
                memcpy(P, dstep.abar, sizeof(double) * (size_t)(d * d));
                memcpy(Q, dstep.bbar, sizeof(double) * (size_t)(d * d));
                memset(Nm, 0, sizeof(double) * (size_t)(d * d));
                for (i = 0; i < d; ++i) Nm[i * d + i] = 1.0;
            } else {
                dmul(d, dstep.cbar, Nm, T1);
                memcpy(Nm, T1, sizeof(double) * (size_t)(d * d));
                dmul(d, dstep.abar, P, T1);
                memcpy(P, T1, sizeof(double) * (size_t)(d * d));
                dmul(d, dstep.abar, Q, T1);
                dmul(d, dstep.bbar, Nm, T2);
                for (i = 0; i < d * d; ++i) Q[i] = T1[i] + T2[i];
                if (ref != NULL) {
                    double dv[DMAX], dbar[DMAX], t[DMAX];
                    dense_d(N, &ref[3 * N * (pb->discretization == FF_PMP_EXACT ? k : k - 1)],
                            delta0, rho_min, dv);
                    for (i = 0; i < d; ++i) {
                        dbar[i] = 0.0;
                        t[i] = 0.0;
                        for (j = 0; j < d; ++j) {
                            t[i] += dstep.cbar[i * d + j] * Vv[j];
                            if (pb->discretization == FF_PMP_EXACT)
                                dbar[i] += dth * dstep.cbar[i * d + j] * dv[j];
                        }
                        if (pb->discretization != FF_PMP_EXACT) dbar[i] = dth * dv[i];
                    }
                    for (i = 0; i < d; ++i) Vv[i] = t[i] + dbar[i];
                }
            }
            if (ref != NULL) {
                double t[DMAX];
                for (i = 0; i < d; ++i) {
                    t[i] = 0.0;
                    for (j = 0; j < d; ++j) t[i] += dstep.abar[i * d + j] * Sv[j] + dstep.bbar[i * d + j] * Vv[j];
                }
                memcpy(Sv, t, sizeof(double) * (size_t)d);
            }
            if (pass == 1) {
                double lam[DMAX], u[3 * NMAX], x[DMAX];
                for (i = 0; i < d; ++i) {
                    lam[i] = Vv[i];
                    x[i] = Sv[i];
                    for (j = 0; j < d; ++j) {
                        lam[i] += Nm[i * d + j] * lam0[j];
                        x[i] += P[i * d + j] * pb->initial_lvlhd_dth[j] + Q[i * d + j] * lam0[j];
                    }
                }
                for (j = 0; j < 3 * N; ++j) {
                    u[j] = 0.0;
                    for (i = 0; i < d; ++i) u[j] -= dstep.g[i * 3 * N + j] * lam[i] / (2.0 * dth);
                    umax = fmax(umax, fabs(u[j]));
                    du = fmax(du, fabs(u[j] - u_buf[3 * N * k + j]));
                }
                for (i = 0; i < d; ++i) {
                    xmax = fmax(xmax, fabs(x[i]));
                    dx = fmax(dx, fabs(x[i] - traj_buf[d * (k + 1) + i]));
                }
            }
        }
        if (pass == 0) {
            for (i = 0; i < d; ++i) {
                rhs[i] = pb->target_lvlhd_dth[i];
                for (j = 0; j < d; ++j) rhs[i] -= P[i * d + j] * pb->initial_lvlhd_dth[j];
                rhs[i] -= Sv[i];
            }
            dense_solve(d, Q, rhs, lam0);
        }
    }
    /* Lambda(0): position and velocity costates differ in scale: compare per spacecraft */
    for (i = 0; i < N; ++i) {
        double m = 0.0, e = 0.0;
        for (j = 0; j < 6; ++j) {
            m = fmax(m, fabs(lam0[6 * i + j]));
            e = fmax(e, fabs(lam0[6 * i + j] - plan->lambda0[6 * i + j]));
        }
        dl = fmax(dl, e / m);
        lmax = fmax(lmax, m);
    }
    (void)lmax;
    *e_lam = dl;
    *e_u = du / umax;
    *e_x = dx / xmax;
}

static void dense_oracle(const FfOrbit *o, const FfPmpProblem *pb, const FfPmpPlan *plan,
                         double *e_lam, double *e_u, double *e_x)
{
    dense_oracle_d(o, pb, plan, NULL, 0.0, 1.0, e_lam, e_u, e_x);
}

static void test_dense_oracle(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpOutputs out = all_outputs();
    unsigned long long rng = 0xd3a5eULL;
    double worst[2][3] = {{0}};
    int N, mode, i;
    for (mode = 0; mode < 2; ++mode) {
        for (N = 1; N <= NMAX; ++N) {
            double e = ff_test_uniform(&rng, 0.0, 0.8), el, eu, ex;
            FF_CHECK_STATUS(ff_orbit_init(&o, ff_test_uniform(&rng, 7.0e6, 4.0e7), e, MU), FF_OK);
            FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
            pb.discretization = mode == 0 ? FF_PMP_EXACT : FF_PMP_EULER;
            pb.num_spacecraft = N;
            pb.steps = 60 + 20 * N;
            pb.theta1_rad = ff_test_uniform(&rng, -3.0, 3.0);
            pb.theta2_rad = pb.theta1_rad + ff_test_uniform(&rng, 0.5, 5.0);
            for (i = 0; i < N; ++i) {
                double a_dt[6], b_dt[6];
                random_state_dt(&rng, 5000.0, 0.5, a_dt);
                random_state_dt(&rng, 5000.0, 0.5, b_dt);
                set_sc(&o, &pb, i, a_dt, b_dt);
            }
            FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, &out), FF_OK);
            dense_oracle(&o, &pb, &plan, &el, &eu, &ex);
            worst[mode][0] = fmax(worst[mode][0], el);
            worst[mode][1] = fmax(worst[mode][1], eu);
            worst[mode][2] = fmax(worst[mode][2], ex);
        }
        printf("dense oracle (%s, N = 1..%d): Lambda(0) %.2e, U %.2e, X %.2e (relative)\n",
               mode == 0 ? "exact" : "euler", NMAX, worst[mode][0], worst[mode][1],
               worst[mode][2]);
        FF_CHECK(worst[mode][0] <= 1e-9);
        FF_CHECK(worst[mode][1] <= 1e-9);
        FF_CHECK(worst[mode][2] <= 1e-9);
    }
}

/* ------------------------------------------------------------------------ */
/* clamping (eq. 9)                                                          */
/* ------------------------------------------------------------------------ */

static void test_clamp(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan, plan_free;
    FfPmpOutputs out = all_outputs();
    int k, j, count = 0, n3;
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
    gto(&o, &pb.theta1_rad, &pb.theta2_rad);
    set_sc(&o, &pb, 0, sc2_a_dt, sc2_b_dt);
    pb.steps = 500;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan_free, &out), FF_OK);
    FF_CHECK(plan_free.clamped_count == 0);
    FF_CHECK(plan_free.clamped_fraction == 0.0);
    /* a 300 kg spacecraft with the paper's limits (0.1 uN .. 50 mN) */
    pb.mass_kg[0] = 300.0;
    pb.u_min_n = 1e-7;
    pb.u_max_n = 0.3 * 300.0 * plan_free.max_accel_mps2; /* saturates the peaks */
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, &out), FF_OK);
    n3 = 3 * pb.steps;
    for (k = 0; k < n3; ++k) {
        double f = u_buf[k] * 300.0, fc = uc_buf[k] * 300.0, want;
        if (fabs(f) < pb.u_min_n) {
            want = 0.0;
        } else if (fabs(f) > pb.u_max_n) {
            want = f > 0 ? pb.u_max_n : -pb.u_max_n;
        } else {
            want = f;
        }
        FF_CHECK_NEAR(fc, want, 1e-15 * fabs(want) + 1e-18);
        count += (fabs(f) < pb.u_min_n || fabs(f) > pb.u_max_n) ? 1 : 0;
        (void)j;
    }
    printf("clamp: %d of %d axis commands clamped (fraction %.4f); max |U| %.3e m/s^2\n",
           plan.clamped_count, n3, plan.clamped_fraction, plan.max_accel_mps2);
    FF_CHECK(plan.clamped_count == count);
    FF_CHECK(count > 0);
    FF_CHECK_NEAR(plan.clamped_fraction, (double)count / n3, 1e-15);
    /* clamping is a-posteriori: the unclamped plan is unchanged */
    FF_CHECK(plan.cost_energy == plan_free.cost_energy);
}

/* ------------------------------------------------------------------------ */
/* bad input                                                                 */
/* ------------------------------------------------------------------------ */

static int plan_is_zero(const FfPmpPlan *p)
{
    FfPmpPlan z;
    memset(&z, 0, sizeof z);
    return (p->valid_marker == 0u) && (p->num_spacecraft == 0) && (p->steps == 0) &&
           (p->cost_energy == 0.0) && (p->lambda0[0] == 0.0) && (p->clamped_count == 0) &&
           (memcmp(p->lambda0, z.lambda0, sizeof z.lambda0) == 0);
}

static int buf_is_zero(const double *b, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (b[i] != 0.0) return 0;
    return 1;
}

#define EXPECT_FAIL(pbx, want)                                                           \
    do {                                                                                 \
        FfPmpPlan p_;                                                                    \
        FfPmpOutputs o_ = all_outputs();                                                 \
        memset(&p_, 0x5a, sizeof p_);                                                    \
        for (i = 0; i < 100; ++i) traj_buf[i] = u_buf[i] = uc_buf[i] = 7.0;             \
        o_.traj_capacity = 100;                                                          \
        o_.u_capacity = 100;                                                             \
        o_.u_clamped_capacity = 100;                                                     \
        if ((want) == FF_ERR_BUFFER_SIZE) o_.u_capacity = 10;                            \
        FF_CHECK_STATUS(ff_pmp_plan(&o, &(pbx), &work, &p_, &o_), want);                 \
        FF_CHECK(plan_is_zero(&p_));                                                     \
        FF_CHECK(buf_is_zero(traj_buf, 100) && buf_is_zero(u_buf, (want) == FF_ERR_BUFFER_SIZE ? 10 : 100) && \
                 buf_is_zero(uc_buf, 100));                                              \
    } while (0)

static void test_bad_input(void)
{
    FfOrbit o, bad_orbit;
    FfPmpProblem good, pb;
    FfPmpPlan plan;
    int i;
    const char *msg = NULL;

    FF_CHECK_STATUS(ff_pmp_problem_init(NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_problem_init(&good), FF_OK);
    gto(&o, &good.theta1_rad, &good.theta2_rad);
    good.steps = 16;
    set_sc(&o, &good, 0, sc2_a_dt, sc2_b_dt);
    memset(&bad_orbit, 0, sizeof bad_orbit);

    /* a good problem with small buffers passes */
    {
        FfPmpOutputs out = all_outputs();
        out.traj_capacity = 6 * 17;
        out.u_capacity = 3 * 16;
        out.u_clamped_capacity = 3 * 16;
        FF_CHECK_STATUS(ff_pmp_plan(&o, &good, &work, &plan, &out), FF_OK);
        FF_CHECK_STATUS(ff_pmp_plan(&o, &good, &work, &plan, NULL), FF_OK);
    }
    memset(&plan, 0x5a, sizeof plan);
    FF_CHECK_STATUS(ff_pmp_plan(NULL, &good, &work, &plan, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK(plan_is_zero(&plan));
    FF_CHECK_STATUS(ff_pmp_plan(&o, NULL, &work, &plan, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &good, NULL, &plan, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &good, &work, NULL, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_plan(&bad_orbit, &good, &work, &plan, NULL), FF_ERR_NOT_INITIALISED);
    FF_CHECK(plan_is_zero(&plan));

    pb = good; pb.num_spacecraft = 0; EXPECT_FAIL(pb, FF_ERR_SPACECRAFT_RANGE);
    pb = good; pb.num_spacecraft = FF_MAX_SPACECRAFT + 1; EXPECT_FAIL(pb, FF_ERR_SPACECRAFT_RANGE);
    pb = good; pb.steps = FF_PMP_MIN_STEPS - 1; EXPECT_FAIL(pb, FF_ERR_STEPS_RANGE);
    pb = good; pb.steps = FF_MAX_STEPS + 1; EXPECT_FAIL(pb, FF_ERR_STEPS_RANGE);
    pb = good; pb.discretization = (FfPmpDiscretization)7; EXPECT_FAIL(pb, FF_ERR_BAD_MODE);
    pb = good; pb.theta1_rad = (double)NAN; EXPECT_FAIL(pb, FF_ERR_NOT_FINITE);
    pb = good; pb.theta2_rad = 1e9; EXPECT_FAIL(pb, FF_ERR_OUT_OF_RANGE);
    pb = good; pb.theta2_rad = pb.theta1_rad; EXPECT_FAIL(pb, FF_ERR_ANGLE_ORDER);
    pb = good; pb.theta2_rad = pb.theta1_rad + 2.0 * tpi * (FF_MAX_SPAN_REV + 0.5);
    EXPECT_FAIL(pb, FF_ERR_SPAN_RANGE);
    pb = good; pb.initial_lvlhd_dth[3] = (double)INFINITY; EXPECT_FAIL(pb, FF_ERR_NOT_FINITE);
    pb = good; pb.target_lvlhd_dth[5] = (double)NAN; EXPECT_FAIL(pb, FF_ERR_NOT_FINITE);
    pb = good; pb.mass_kg[0] = 0.0; EXPECT_FAIL(pb, FF_ERR_MASS_RANGE);
    pb = good; pb.mass_kg[0] = -5.0; EXPECT_FAIL(pb, FF_ERR_MASS_RANGE);
    pb = good; pb.mass_kg[0] = (double)NAN; EXPECT_FAIL(pb, FF_ERR_NOT_FINITE);
    pb = good; pb.u_min_n = -1.0; EXPECT_FAIL(pb, FF_ERR_THRUST_LIMITS);
    pb = good; pb.u_min_n = 2.0; pb.u_max_n = 1.0; EXPECT_FAIL(pb, FF_ERR_THRUST_LIMITS);
    pb = good; pb.u_max_n = (double)INFINITY; EXPECT_FAIL(pb, FF_ERR_NOT_FINITE);
    pb = good; EXPECT_FAIL(pb, FF_ERR_BUFFER_SIZE);
    /* unused spacecraft slots are not checked */
    pb = good; pb.mass_kg[1] = -1.0; pb.initial_lvlhd_dth[6] = (double)NAN;
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &plan, NULL), FF_OK);
    /* every new status has its own message */
    FF_CHECK_STATUS(ff_status_message(FF_ERR_SPACECRAFT_RANGE, &msg), FF_OK);
    FF_CHECK(msg != NULL && strstr(msg, "spacecraft") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_STEPS_RANGE, &msg), FF_OK);
    FF_CHECK(msg != NULL && strstr(msg, "step") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_MASS_RANGE, &msg), FF_OK);
    FF_CHECK(msg != NULL && strstr(msg, "mass") != NULL);
    FF_CHECK_STATUS(ff_status_message(FF_ERR_BUFFER_SIZE, &msg), FF_OK);
    FF_CHECK(msg != NULL && strstr(msg, "buffer") != NULL);
}

/* ------------------------------------------------------------------------ */
/* collision avoidance (eq. 10)                                              */
/* ------------------------------------------------------------------------ */

static FfPmpAvoidWork avoid_work;

/** Closest approach over the nodes of a trajectory buffer, recomputed here. */
static double traj_closest(const FfPmpProblem *pb, int *k_at)
{
    int k, i, j, N = pb->num_spacecraft;
    double best = 1e300;
    for (k = 0; k <= pb->steps; ++k)
        for (i = 0; i < N; ++i)
            for (j = i + 1; j < N; ++j) {
                const double *a = &traj_buf[6 * (k * N + i)], *b = &traj_buf[6 * (k * N + j)];
                double r = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[2] - b[2]) * (a[2] - b[2]) +
                                (a[4] - b[4]) * (a[4] - b[4]));
                if (r < best) {
                    best = r;
                    *k_at = k;
                }
            }
    return best;
}

/**
 * Two spacecraft on the GTO window, SC2 the mirror image of SC1 through the chief: their
 * avoidance-free plans pass 168 m apart (at 4.6 h... theta_k, k = 1630 of 2000); with
 * rho_min = 400 m that is within rho_min / 2.
 */
static void crossing_pair(FfOrbit *o, FfPmpProblem *pb, FfPmpAvoidance *av)
{
    const double a1[6] = {3000, -0.04, -800, -0.04, 300, -0.04};
    const double b1[6] = {-250, 0.0, 60, 0.0, 0, 0.0};
    double a2[6], b2[6], unit = 0.0;
    int i;
    for (i = 0; i < 6; ++i) {
        a2[i] = -a1[i];
        b2[i] = -b1[i];
    }
    (void)ff_pmp_problem_init(pb);
    gto(o, &pb->theta1_rad, &pb->theta2_rad);
    pb->num_spacecraft = 2;
    set_sc(o, pb, 0, a1, b1);
    set_sc(o, pb, 1, a2, b2);
    (void)ff_pmp_avoidance_init(av);
    (void)ff_pmp_avoidance_unit_weight(o, &unit);
    av->mode = FF_PMP_AVOID_FIXED;
    av->rho_min_m = 400.0;
    av->delta0 = 30.0 * unit;
}

static void test_avoid_off_identical(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan p_ref, p_av;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpOutputs out = all_outputs();
    static double t0[FF_PMP_TRAJ_MAX_LEN], u0[FF_PMP_CONTROL_MAX_LEN], uc0[FF_PMP_CONTROL_MAX_LEN];
    int c, k_at = -1;
    size_t nt, nu;
    for (c = 0; c < 3; ++c) {
        crossing_pair(&o, &pb, &av);
        pb.discretization = (c == 1) ? FF_PMP_EULER : FF_PMP_EXACT;
        pb.steps = 500;
        nt = (size_t)(6 * 2 * 501);
        nu = (size_t)(3 * 2 * 500);
        FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &p_ref, &out), FF_OK);
        memcpy(t0, traj_buf, nt * sizeof(double));
        memcpy(u0, u_buf, nu * sizeof(double));
        memcpy(uc0, uc_buf, nu * sizeof(double));
        memset(traj_buf, 0, nt * sizeof(double));
        if (c < 2) {
            av.mode = FF_PMP_AVOID_OFF; /* avoid_work not needed */
            FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, NULL, &p_av, &rep, &out), FF_OK);
        } else {
            /* penalty on but never active (rho_min below the closest approach): same plan */
            av.rho_min_m = 100.0;
            FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &p_av, &rep, &out),
                            FF_OK);
            FF_CHECK(rep.iterations == 0 && rep.converged == 1);
        }
        FF_CHECK(memcmp(t0, traj_buf, nt * sizeof(double)) == 0);
        FF_CHECK(memcmp(u0, u_buf, nu * sizeof(double)) == 0);
        FF_CHECK(memcmp(uc0, uc_buf, nu * sizeof(double)) == 0);
        FF_CHECK(memcmp(p_ref.lambda0, p_av.lambda0, sizeof p_ref.lambda0) == 0);
        FF_CHECK(p_ref.cost_energy == p_av.cost_energy && p_ref.miss_pos_m == p_av.miss_pos_m);
        /* closest approach reported = recomputed from the trajectory */
        FF_CHECK_NEAR(rep.closest_m, traj_closest(&pb, &k_at), 1e-9);
        FF_CHECK(rep.closest_step == k_at && rep.closest_i == 0 && rep.closest_j == 1);
        FF_CHECK(rep.closest_m == rep.unprotected_closest_m);
    }
    printf("avoidance off: plan bit-identical to ff_pmp_plan (exact, euler, inactive penalty); "
           "closest %.2f m at k = %d\n", rep.closest_m, rep.closest_step);
}

static void test_avoid_crossing(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan, free_plan;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpOutputs out = all_outputs();
    double s[6], dp, dv, worst_p = 0.0, worst_v = 0.0;
    int i, k_at = -1;
    crossing_pair(&o, &pb, &av);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &free_plan, NULL), FF_OK);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, &out), FF_OK);
    printf("avoidance (exact, n = %d, rho_min %.0f m, delta0 = 30 Gamma^-8 = %.3e /s^4): closest "
           "%.2f m -> %.2f m (%.3f rho_min) at k = %d; converged %d in %d iterations (residual "
           "%.2e m, omega %.3g); J %.4e -> %.4e, J_avoid %.3e\n",
           pb.steps, av.rho_min_m, av.delta0, rep.unprotected_closest_m, rep.closest_m,
           rep.closest_m / av.rho_min_m, rep.closest_step, rep.converged, rep.iterations,
           rep.residual_m, rep.relaxation_final, free_plan.cost_energy, plan.cost_energy,
           rep.cost_avoidance);
    FF_CHECK(rep.unprotected_closest_m < 0.5 * av.rho_min_m);
    FF_CHECK(rep.closest_m >= 0.85 * av.rho_min_m);
    FF_CHECK(rep.converged == 1);
    FF_CHECK(rep.residual_m <= av.tol_rel * av.rho_min_m);
    FF_CHECK(rep.endpoint_violation == 0);
    FF_CHECK(plan.cost_energy > free_plan.cost_energy);
    FF_CHECK_NEAR(rep.closest_m, traj_closest(&pb, &k_at), 1e-9);
    FF_CHECK(k_at == rep.closest_step);
    FF_CHECK_NEAR(rep.closest_theta_rad, pb.theta1_rad + rep.closest_step * plan.dtheta_rad, 1e-12);
    /* the exact plan still meets its targets: RK4 with its piecewise-constant controls */
    for (i = 0; i < 2; ++i) {
        propagate(&o, &pb, u_buf, i, 20, s);
        miss_rsw(&o, &pb, s, i, &dp, &dv);
        worst_p = fmax(worst_p, dp);
        worst_v = fmax(worst_v, dv);
    }
    printf("avoidance plan propagated by RK4 (20 substeps): miss %.2e m, %.2e m/s\n", worst_p, worst_v);
    FF_CHECK(worst_p <= 1e-6);
    FF_CHECK(worst_v <= 1e-9);
    /* the same with the euler discretization also keeps the distance */
    pb.discretization = FF_PMP_EULER;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, &out), FF_OK);
    printf("avoidance (euler): closest %.2f m, converged %d in %d iterations\n", rep.closest_m,
           rep.converged, rep.iterations);
    FF_CHECK(rep.closest_m >= 0.85 * av.rho_min_m && rep.converged == 1);
}

static void test_avoid_undamped_oscillates(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep, rep2;
    double unit = 0.0;
    int m;
    crossing_pair(&o, &pb, &av);
    (void)ff_pmp_avoidance_unit_weight(&o, &unit);
    av.delta0 = 10.0 * unit;
    /* the paper's plain update: omega = 1, no adaptation */
    av.relaxation = 1.0;
    av.adapt_relaxation = 0;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL), FF_OK);
    /* two-plan oscillation: after an even number of iterations the last plan is the
     * avoidance-free one again (its reference, the over-corrected plan, is outside rho_min) */
    av.max_iterations = 9;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep2, NULL), FF_OK);
    printf("undamped (omega = 1), delta0 = 10 Gamma^-8: converged %d after %d iterations, residual "
           "%.1f m; closest of the last plans %.2f m (64 its) / %.2f m (9 its), free plan %.2f m\n",
           rep.converged, rep.iterations, rep.residual_m, rep.closest_m, rep2.closest_m,
           rep.unprotected_closest_m);
    FF_CHECK(rep.converged == 0 && rep.iterations == FF_PMP_AVOID_MAX_ITER);
    FF_CHECK(rep.residual_m > 0.1 * av.rho_min_m);
    FF_CHECK(fabs(rep.closest_m - rep.unprotected_closest_m) < 1e-6 * av.rho_min_m);
    FF_CHECK(rep2.closest_m > av.rho_min_m); /* the over-correction */
    /* damped: converges on the same case */
    for (m = 0; m < 2; ++m) {
        av.max_iterations = FF_PMP_AVOID_MAX_ITER;
        av.relaxation = 0.5;
        av.adapt_relaxation = m;
        FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL),
                        FF_OK);
        printf("damped (omega = 0.5, %s): converged %d in %d iterations, residual %.2e m, closest "
               "%.2f m\n", m ? "adaptive" : "fixed", rep.converged, rep.iterations, rep.residual_m,
               rep.closest_m);
        FF_CHECK(rep.converged == 1);
        FF_CHECK(rep.closest_m > rep.unprotected_closest_m + 100.0);
    }
}

static void test_avoid_coincident(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpOutputs out = all_outputs();
    int i, k;
    crossing_pair(&o, &pb, &av);
    /* SC2 = SC1: rho = 0 at every node, including the fixed end points */
    for (i = 0; i < 6; ++i) {
        pb.initial_lvlhd_dth[6 + i] = pb.initial_lvlhd_dth[i];
        pb.target_lvlhd_dth[6 + i] = pb.target_lvlhd_dth[i];
    }
    pb.steps = 400;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, &out), FF_OK);
    printf("coincident spacecraft: free closest %.3g m, avoidance closest %.3g m (at k = %d), "
           "max separation mid-window %.1f m, endpoint violation %d, converged %d (%d its)\n",
           rep.unprotected_closest_m, rep.closest_m, rep.closest_step,
           fabs(traj_buf[6 * (200 * 2 + 0)] - traj_buf[6 * (200 * 2 + 1)]), rep.endpoint_violation,
           rep.converged, rep.iterations);
    FF_CHECK(rep.unprotected_closest_m == 0.0);
    FF_CHECK(rep.endpoint_violation == 1);
    for (k = 0; k < 6 * 2 * 401; ++k) FF_CHECK(isfinite(traj_buf[k]) || k < 0);
    /* separated along x_D (the documented direction) in mid-window, SC1 ahead */
    FF_CHECK(traj_buf[6 * (200 * 2 + 0)] - traj_buf[6 * (200 * 2 + 1)] > 10.0);
    /* a given reference with every spacecraft at the same point: finite, D along +-x_D */
    for (k = 0; k < 3 * 2 * 401; ++k) avoid_work.ref_pos_lvlhd_m[k] = 0.0;
    av.mode = FF_PMP_AVOID_REFERENCE;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, &out), FF_OK);
    FF_CHECK(rep.unprotected_closest_m == 0.0 && isfinite(plan.cost_energy));
}

static void test_avoid_auto(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    double unit = 0.0;
    crossing_pair(&o, &pb, &av);
    (void)ff_pmp_avoidance_unit_weight(&o, &unit);
    av.mode = FF_PMP_AVOID_AUTO;
    av.delta0 = unit;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL), FF_OK);
    printf("auto weight: start %.3e, reached %d with delta0 = %.3e (%g x start) after %d weights, "
           "%d iterations: closest %.2f m (%.3f rho_min), residual %.2e m\n", unit, rep.auto_reached,
           rep.delta0_used, rep.delta0_used / unit, rep.auto_steps, rep.iterations, rep.closest_m,
           rep.closest_m / av.rho_min_m, rep.residual_m);
    FF_CHECK(rep.auto_reached == 1);
    FF_CHECK(rep.closest_m >= av.auto_fraction * av.rho_min_m);
    FF_CHECK(rep.auto_steps >= 2 && rep.delta0_used > unit);
    /* impossible: the targets are 150 m apart, rho_min 400 m */
    pb.target_lvlhd_dth[6 + FF_LVLHD_X] = pb.target_lvlhd_dth[FF_LVLHD_X] + 150.0;
    pb.target_lvlhd_dth[6 + FF_LVLHD_Y] = pb.target_lvlhd_dth[FF_LVLHD_Y];
    pb.target_lvlhd_dth[6 + FF_LVLHD_Z] = pb.target_lvlhd_dth[FF_LVLHD_Z];
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL), FF_OK);
    printf("auto weight, targets 150 m apart: reached %d, endpoint violation %d, closest %.2f m at "
           "k = %d of %d, %d weights\n", rep.auto_reached, rep.endpoint_violation, rep.closest_m,
           rep.closest_step, pb.steps, rep.auto_steps);
    FF_CHECK(rep.auto_reached == 0 && rep.endpoint_violation == 1);
    FF_CHECK(rep.auto_steps == 1);
    FF_CHECK(plan.valid_marker == FF_PMP_PLAN_VALID_MARKER && plan.miss_pos_m < 1e-6);
}

static void test_avoid_dense_oracle(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance av;
    FfPmpAvoidReport rep;
    FfPmpOutputs out = all_outputs();
    unsigned long long rng = 0xa701dULL;
    double worst[2][3] = {{0}};
    int N, mode, i, k, c;
    for (mode = 0; mode < 2; ++mode) {
        for (N = 2; N <= NMAX; ++N) {
            double el, eu, ex, unit = 0.0;
            FF_CHECK_STATUS(ff_orbit_init(&o, ff_test_uniform(&rng, 7.0e6, 4.0e7),
                                          ff_test_uniform(&rng, 0.0, 0.8), MU), FF_OK);
            FF_CHECK_STATUS(ff_pmp_problem_init(&pb), FF_OK);
            pb.discretization = mode == 0 ? FF_PMP_EXACT : FF_PMP_EULER;
            pb.num_spacecraft = N;
            pb.steps = 60 + 20 * N;
            pb.theta1_rad = ff_test_uniform(&rng, -3.0, 3.0);
            pb.theta2_rad = pb.theta1_rad + ff_test_uniform(&rng, 0.5, 3.0);
            for (i = 0; i < N; ++i) {
                double a_dt[6], b_dt[6];
                random_state_dt(&rng, 2000.0, 0.5, a_dt);
                random_state_dt(&rng, 2000.0, 0.5, b_dt);
                set_sc(&o, &pb, i, a_dt, b_dt);
            }
            /* a fixed reference: random positions in a 1.2 km box, so that many pairs are
             * inside rho_min = 1 km at many nodes */
            for (k = 0; k <= pb.steps; ++k)
                for (i = 0; i < N; ++i)
                    for (c = 0; c < 3; ++c)
                        avoid_work.ref_pos_lvlhd_m[3 * (k * N + i) + c] =
                            ff_test_uniform(&rng, -600.0, 600.0);
            (void)ff_pmp_avoidance_init(&av);
            (void)ff_pmp_avoidance_unit_weight(&o, &unit);
            av.mode = FF_PMP_AVOID_REFERENCE;
            av.rho_min_m = 1000.0;
            av.delta0 = 10.0 * unit;
            FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, &out),
                            FF_OK);
            dense_oracle_d(&o, &pb, &plan, avoid_work.ref_pos_lvlhd_m, av.delta0, av.rho_min_m,
                           &el, &eu, &ex);
            worst[mode][0] = fmax(worst[mode][0], el);
            worst[mode][1] = fmax(worst[mode][1], eu);
            worst[mode][2] = fmax(worst[mode][2], ex);
        }
        printf("dense oracle with D(k) on a fixed reference (%s, N = 2..%d): Lambda(0) %.2e, U "
               "%.2e, X %.2e (relative)\n", mode == 0 ? "exact" : "euler", NMAX, worst[mode][0],
               worst[mode][1], worst[mode][2]);
        FF_CHECK(worst[mode][0] <= 1e-9);
        FF_CHECK(worst[mode][1] <= 1e-9);
        FF_CHECK(worst[mode][2] <= 1e-9);
    }
}

/**
 * Warm start (FfPmpAvoidance::warm_start): the crossing pair solved cold, then again from its own
 * final relaxed reference. Expected, from the definition of the iteration (no external value):
 * the warm start begins at the fixed point within tol_rel rho_min, so it converges in at most
 * 2 iterations to a plan whose closest approach equals the cold plan's within that tolerance; and
 * warm starting from a non-finite reference is refused. A warm start whose free plan has no
 * conflict returns the free plan (0 iterations) as a cold one does.
 */
static void test_avoid_warm_start(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan cold, warm;
    FfPmpAvoidance av;
    FfPmpAvoidReport rc, rw;
    crossing_pair(&o, &pb, &av);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &cold, &rc, NULL), FF_OK);
    FF_CHECK(rc.converged == 1 && rc.iterations > 4);
    av.warm_start = 1;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &warm, &rw, NULL), FF_OK);
    printf("warm start: cold %d iterations (closest %.3f m), warm from its reference %d "
           "(closest %.3f m, residual %.2e m); unprotected %.3f / %.3f m\n", rc.iterations,
           rc.closest_m, rw.iterations, rw.closest_m, rw.residual_m, rc.unprotected_closest_m,
           rw.unprotected_closest_m);
    FF_CHECK(rw.converged == 1 && rw.iterations >= 1 && rw.iterations <= 2);
    FF_CHECK(fabs(rw.closest_m - rc.closest_m) <= 2.0 * av.tol_rel * av.rho_min_m);
    FF_CHECK(rw.unprotected_closest_m == rc.unprotected_closest_m); /* same free plan */
    FF_CHECK(warm.miss_pos_m <= 1e-6 && warm.valid_marker == FF_PMP_PLAN_VALID_MARKER);
    /* a bad warm start (a zero reference: every pair coincident, D at its bound everywhere)
       costs iterations (here the whole budget, reported unconverged) but the plan is still one
       of the iteration's: it meets its targets and keeps the distance */
    memset(avoid_work.ref_pos_lvlhd_m, 0, sizeof avoid_work.ref_pos_lvlhd_m);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &warm, &rw, NULL), FF_OK);
    printf("warm start from a zero reference: %d iterations, converged %d, closest %.3f m\n",
           rw.iterations, rw.converged, rw.closest_m);
    FF_CHECK(rw.closest_m >= 0.85 * av.rho_min_m && warm.miss_pos_m <= 1e-6);
    /* no conflict in the free plan: the free plan, whatever the reference */
    av.rho_min_m = 100.0;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &warm, &rw, NULL), FF_OK);
    FF_CHECK_STATUS(ff_pmp_plan(&o, &pb, &work, &cold, NULL), FF_OK);
    FF_CHECK(rw.iterations == 0 && rw.converged == 1);
    FF_CHECK(memcmp(cold.lambda0, warm.lambda0, sizeof cold.lambda0) == 0);
}

/**
 * ff_pmp_resample_reference: positions affine in theta are reproduced to round-off (linear
 * interpolation is exact for them: expected values from the formula itself), a quadratic one to
 * the interpolation bound h^2/8 max|f''| (h the old step); the last node is copied; errors leave
 * the reference unchanged.
 */
static void test_resample_reference(void)
{
    const int n_old = 1000, n_new = 737, N = 3;
    const double th_o = 1.0, th2 = 3.5, th_n = 1.8;
    int k, i, c;
    double worst_lin = 0.0, worst_quad = 0.0, h = (th2 - th_o) / n_old;
    for (c = 0; c < 2; ++c) {
        for (k = 0; k <= n_old; ++k) {
            double th = th_o + (th2 - th_o) * ((double)k / n_old);
            for (i = 0; i < 3 * N; ++i)
                avoid_work.ref_pos_lvlhd_m[k * 3 * N + i] =
                    (c == 0) ? (100.0 * i - 250.0 * th) : (40.0 * (i + 1) * th * th);
        }
        FF_CHECK_STATUS(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, n_new, th2), FF_OK);
        for (k = 0; k <= n_new; ++k) {
            double th = th_n + (th2 - th_n) * ((double)k / n_new);
            for (i = 0; i < 3 * N; ++i) {
                double want = (c == 0) ? (100.0 * i - 250.0 * th) : (40.0 * (i + 1) * th * th);
                double e = fabs(avoid_work.ref_pos_lvlhd_m[k * 3 * N + i] - want);
                if (c == 0) worst_lin = fmax(worst_lin, e); else worst_quad = fmax(worst_quad, e);
            }
        }
    }
    printf("resample reference (1000 -> 737 steps): affine error %.2e m, quadratic %.2e m "
           "(bound h^2/8 max|f''| = %.2e m)\n", worst_lin, worst_quad, h * h / 8.0 * 80.0 * 9.0);
    FF_CHECK(worst_lin <= 1e-12 * 1000.0);
    FF_CHECK(worst_quad <= h * h / 8.0 * 80.0 * 9.0 * (1.0 + 1e-9) + 1e-12);
    /* the same grid is the identity (to round-off) */
    for (i = 0; i < 3 * N * (n_old + 1); ++i) avoid_work.ref_pos_lvlhd_m[i] = sin(0.01 * i);
    FF_CHECK_STATUS(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_o, n_old, th2), FF_OK);
    worst_lin = 0.0;
    for (i = 0; i < 3 * N * (n_old + 1); ++i)
        worst_lin = fmax(worst_lin, fabs(avoid_work.ref_pos_lvlhd_m[i] - sin(0.01 * i)));
    FF_CHECK(worst_lin <= 1e-13);
    /* references near the largest reals (found by tests/fuzz/fuzz_resample.c: b - a overflowed
       to -inf with FF_OK): every value stays finite and between its two nodes */
    for (i = 0; i < 3 * N * (n_old + 1); ++i)
        avoid_work.ref_pos_lvlhd_m[i] = ((i / (3 * N)) % 2 == 0) ? DBL_MAX : -DBL_MAX;
    FF_CHECK_STATUS(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, n_new, th2), FF_OK);
    for (i = 0; i < 3 * N * (n_new + 1); ++i) {
        double v = avoid_work.ref_pos_lvlhd_m[i];
        FF_CHECK(isfinite(v) && v <= DBL_MAX && v >= -DBL_MAX);
    }
    /* errors: the reference is untouched */
    avoid_work.ref_pos_lvlhd_m[0] = 7.0;
#define RS_FAIL(call, want)                                          \
    do {                                                             \
        FF_CHECK_STATUS(call, want);                                 \
        FF_CHECK(avoid_work.ref_pos_lvlhd_m[0] == 7.0);              \
    } while (0)
    RS_FAIL(ff_pmp_resample_reference(NULL, N, th_o, n_old, th_n, n_new, th2), FF_ERR_NULL_POINTER);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, (double)NAN, n_old, th_n, n_new, th2), FF_ERR_NOT_FINITE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, n_new, (double)INFINITY), FF_ERR_NOT_FINITE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, 0, th_o, n_old, th_n, n_new, th2), FF_ERR_SPACECRAFT_RANGE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, FF_MAX_SPACECRAFT + 1, th_o, n_old, th_n, n_new, th2), FF_ERR_SPACECRAFT_RANGE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, n_old + 1, th2), FF_ERR_STEPS_RANGE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, FF_MAX_STEPS + 1, th_n, n_new, th2), FF_ERR_STEPS_RANGE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, FF_PMP_MIN_STEPS - 1, th2), FF_ERR_STEPS_RANGE);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_o - 0.1, n_new, th2), FF_ERR_ANGLE_ORDER);
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th2, n_new, th2), FF_ERR_ANGLE_ORDER);
    avoid_work.ref_pos_lvlhd_m[3 * N * (n_old + 1) - 1] = (double)NAN;
    RS_FAIL(ff_pmp_resample_reference(&avoid_work, N, th_o, n_old, th_n, n_new, th2), FF_ERR_NOT_FINITE);
    avoid_work.ref_pos_lvlhd_m[3 * N * (n_old + 1) - 1] = 0.0;
#undef RS_FAIL
}

static void test_avoid_bad_input(void)
{
    FfOrbit o;
    FfPmpProblem pb;
    FfPmpPlan plan;
    FfPmpAvoidance good, av;
    FfPmpAvoidReport rep;
    crossing_pair(&o, &pb, &good);
    pb.steps = 16;
#define AV_FAIL(field_stmt, want)                                                               \
    do {                                                                                         \
        av = good;                                                                               \
        field_stmt;                                                                              \
        memset(&plan, 0x5a, sizeof plan);                                                        \
        memset(&rep, 0x5a, sizeof rep);                                                          \
        FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL), \
                        want);                                                                   \
        FF_CHECK(plan_is_zero(&plan) && rep.iterations == 0 && rep.closest_m == 0.0 &&           \
                 rep.converged == 0);                                                            \
    } while (0)
    FF_CHECK_STATUS(ff_pmp_avoidance_init(NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_avoidance_unit_weight(&o, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, NULL, &work, &avoid_work, &plan, &rep, NULL),
                    FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &good, &work, &avoid_work, &plan, NULL, NULL),
                    FF_ERR_NULL_POINTER);
    FF_CHECK(plan_is_zero(&plan));
    AV_FAIL(av.mode = (FfPmpAvoidMode)9, FF_ERR_BAD_MODE);
    AV_FAIL(av.rho_min_m = 0.0, FF_ERR_RHO_MIN_RANGE);
    AV_FAIL(av.rho_min_m = -3.0, FF_ERR_RHO_MIN_RANGE);
    AV_FAIL(av.rho_min_m = (double)NAN, FF_ERR_NOT_FINITE);
    AV_FAIL(av.delta0 = -1e-20, FF_ERR_WEIGHT_RANGE);
    AV_FAIL(av.delta0 = (double)INFINITY, FF_ERR_NOT_FINITE);
    AV_FAIL((av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 0.0), FF_ERR_WEIGHT_RANGE);
    AV_FAIL(av.relaxation = 0.0, FF_ERR_RELAXATION_RANGE);
    AV_FAIL(av.relaxation = 1.5, FF_ERR_RELAXATION_RANGE);
    AV_FAIL(av.max_iterations = 0, FF_ERR_ITERATIONS_RANGE);
    AV_FAIL(av.max_iterations = FF_PMP_AVOID_MAX_ITER + 1, FF_ERR_ITERATIONS_RANGE);
    AV_FAIL(av.tol_rel = 0.0, FF_ERR_TOLERANCE_RANGE);
    AV_FAIL(av.tol_rel = (double)NAN, FF_ERR_NOT_FINITE);
    AV_FAIL((av.mode = FF_PMP_AVOID_AUTO, av.auto_growth = 1.0), FF_ERR_CONTINUATION_RANGE);
    AV_FAIL((av.mode = FF_PMP_AVOID_AUTO, av.auto_fraction = 0.0), FF_ERR_CONTINUATION_RANGE);
    AV_FAIL((av.mode = FF_PMP_AVOID_AUTO, av.auto_fraction = 1.01), FF_ERR_CONTINUATION_RANGE);
    /* a bad growth is ignored outside the auto mode */
    av = good;
    av.auto_growth = 0.5;
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &av, &work, &avoid_work, &plan, &rep, NULL), FF_OK);
    /* avoid_work required once a penalty is on; NaN in a given reference */
    FF_CHECK_STATUS(ff_pmp_plan_avoid(&o, &pb, &good, &work, NULL, &plan, &rep, NULL),
                    FF_ERR_NULL_POINTER);
    avoid_work.ref_pos_lvlhd_m[5] = (double)NAN;
    AV_FAIL(av.mode = FF_PMP_AVOID_REFERENCE, FF_ERR_NOT_FINITE);
    /* ... anywhere in it: the last position of the last spacecraft too (the check once read only
       the first FF_MAX_SPACECRAFT x 6 reals of the (n+1) N 3 reference) */
    avoid_work.ref_pos_lvlhd_m[5] = 0.0;
    avoid_work.ref_pos_lvlhd_m[((pb.steps + 1) * pb.num_spacecraft * 3) - 1] = (double)NAN;
    AV_FAIL(av.mode = FF_PMP_AVOID_REFERENCE, FF_ERR_NOT_FINITE);
    /* warm start: 0 or 1 only; the warm reference must be finite (FIXED and AUTO) */
    AV_FAIL(av.warm_start = 2, FF_ERR_BAD_MODE);
    AV_FAIL(av.warm_start = -1, FF_ERR_BAD_MODE);
    AV_FAIL(av.warm_start = 1, FF_ERR_NOT_FINITE);
    AV_FAIL((av.mode = FF_PMP_AVOID_AUTO, av.warm_start = 1), FF_ERR_NOT_FINITE);
    avoid_work.ref_pos_lvlhd_m[((pb.steps + 1) * pb.num_spacecraft * 3) - 1] = 0.0;
    /* problem errors come first, as in ff_pmp_plan */
    pb.num_spacecraft = 0;
    AV_FAIL((void)0, FF_ERR_SPACECRAFT_RANGE);
#undef AV_FAIL
}

int main(void)
{
    test_exact_meets_target();
    test_euler_first_order();
    test_closed_form();
    test_dense_oracle();
    test_clamp();
    test_bad_input();
    test_avoid_off_identical();
    test_avoid_crossing();
    test_avoid_undamped_oscillates();
    test_avoid_coincident();
    test_avoid_auto();
    test_avoid_dense_oracle();
    test_avoid_warm_start();
    test_resample_reference();
    test_avoid_bad_input();
    FF_TEST_END();
}
