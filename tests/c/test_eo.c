/**
 * @file test_eo.c
 * @brief Unit tests of ff_eo.c: the paper's worked example (Cho, Park & Choi
 *        2008, sec. 3, eq. 34, with the checked digits of
 *        /work/shared/papers/README.md), boundary conditions of the planned
 *        state, J against an independent Simpson rule of 1/2 int T.T dtheta,
 *        the planned thrust flown through an RK4 integration of the physical
 *        Tschauner-Hempel equations (eq. 1, written here from orbital
 *        quantities h, p, mu, in the theta domain), delta-v against a Simpson
 *        rule in theta, and every bad-input status.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

static const double tpi = 3.14159265358979323846;
static const double xi0_paper[6] = {250.0, 0.0, 500.0, 0.0, -0.539385, 0.0};
static const double xif_paper[6] = {500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0};

/** d(state)/dtheta of eq. (1) with thrust t (RSW, m/s^2); state physical, d/dt velocities. */
static void th_rhs(const FfOrbit *o, double th, const double x[6], const double t[3],
                   double dx[6])
{
    double rho = 1.0 + o->ecc * cos(th);
    double r = o->p_m / rho;
    double thd = o->h_m2_s / (r * r);                          /* theta_dot = h / r^2 */
    double rdot = (o->mu_m3s2 / o->h_m2_s) * o->ecc * sin(th); /* r_dot = (mu/h) e sin th */
    double thdd = -2.0 * thd * rdot / r;                       /* d/dt (h / r^2) */
    double k = o->mu_m3s2 / (r * r * r);
    double acc[3];
    int i;
    acc[0] = 2.0 * thd * x[4] + thdd * x[1] + thd * thd * x[0] + 2.0 * k * x[0] + t[0];
    acc[1] = -2.0 * thd * x[3] - thdd * x[0] + thd * thd * x[1] - k * x[1] + t[1];
    acc[2] = -k * x[2] + t[2];
    for (i = 0; i < 3; ++i) {
        dx[i] = x[i + 3] / thd;
        dx[i + 3] = acc[i] / thd;
    }
}

/** RK4 in theta of eq. (1) with the planned thrust, from theta0 to thetaf. */
static void fly_plan(const FfEoPlan *plan, int steps, double out[6])
{
    const double th0 = plan->theta0_rad;
    const double thf = plan->thetaf_rad;
    const double h = (thf - th0) / steps;
    double x[6];
    int n;
    int i;
    for (i = 0; i < 6; ++i) {
        x[i] = plan->xi0_rsw[i];
    }
    for (n = 0; n < steps; ++n) {
        double th = th0 + n * h;
        double tm = fmin(th + 0.5 * h, thf);
        double te = (n == steps - 1) ? thf : fmin(th + h, thf);
        double t1[3];
        double t2[3];
        double t3[3];
        double k1[6];
        double k2[6];
        double k3[6];
        double k4[6];
        double tmp[6];
        (void)ff_eo_thrust(plan, th, t1);
        (void)ff_eo_thrust(plan, tm, t2);
        (void)ff_eo_thrust(plan, te, t3);
        th_rhs(&plan->orbit, th, x, t1, k1);
        for (i = 0; i < 6; ++i) {
            tmp[i] = x[i] + 0.5 * h * k1[i];
        }
        th_rhs(&plan->orbit, tm, tmp, t2, k2);
        for (i = 0; i < 6; ++i) {
            tmp[i] = x[i] + 0.5 * h * k2[i];
        }
        th_rhs(&plan->orbit, tm, tmp, t2, k3);
        for (i = 0; i < 6; ++i) {
            tmp[i] = x[i] + h * k3[i];
        }
        th_rhs(&plan->orbit, te, tmp, t3, k4);
        for (i = 0; i < 6; ++i) {
            x[i] += h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
        }
    }
    for (i = 0; i < 6; ++i) {
        out[i] = x[i];
    }
}

/** Composite Simpson in theta of 1/2 T.T (which = 0) or |T| / theta_dot (which = 1). */
static double simpson(const FfEoPlan *plan, int intervals, int which)
{
    const double th0 = plan->theta0_rad;
    const double thf = plan->thetaf_rad;
    double sum = 0.0;
    int n;
    for (n = 0; n <= intervals; ++n) {
        double th = (n == intervals) ? thf : th0 + (thf - th0) * n / intervals;
        double w = (n == 0 || n == intervals) ? 1.0 : ((n % 2 == 1) ? 4.0 : 2.0);
        double t[3];
        double tt;
        (void)ff_eo_thrust(plan, th, t);
        tt = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
        if (which == 0) {
            sum += w * 0.5 * tt;
        } else {
            double rate = 0.0;
            (void)ff_true_anomaly_rate(&plan->orbit, th, &rate);
            sum += w * sqrt(tt) / rate;
        }
    }
    return sum * (thf - th0) / (3.0 * intervals);
}

static void test_paper_case(void)
{
    FfOrbit o;
    FfEoPlan plan;
    FfEoWork work;
    double x[6];
    double j_simp;
    int i;

    FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.1, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, 0.0, 2.0 * tpi, xi0_paper, xif_paper, FF_DEFAULT_NODES, &plan,
                               &work),
                    FF_OK);
    FF_CHECK(plan.valid_marker == FF_EO_PLAN_VALID_MARKER);
    /* paper sec. 3 / README: J = 3.61816e-8, lambda1,4,6 to every printed digit (1e-5 rel) */
    FF_CHECK_REL(plan.cost_j, 3.61816e-8, 1e-5);
    FF_CHECK_REL(plan.lambda0[0], 1.13538e-10, 1e-5);
    FF_CHECK_REL(plan.lambda0[3], -3.84234e-10, 1e-5);
    FF_CHECK_REL(plan.lambda0[5], 4.13561e-9, 1e-5);
    /* lambda2, lambda5: sensitive to the rounding of y_dot0 in eq. 34a: 1e-3 rel (README) */
    FF_CHECK_REL(plan.lambda0[1], -5.72925e-14, 1e-3);
    FF_CHECK_REL(plan.lambda0[4], -2.19623e-14, 1e-3);
    /* lambda3 = 0 analytically (~1e-24 in double, README) */
    FF_CHECK(fabs(plan.lambda0[2]) < 1e-20);
    (void)printf("paper: J = %.7e, lambda = [%.6e %.6e %.3e %.6e %.6e %.6e], cond %.2e\n",
                 plan.cost_j, plan.lambda0[0], plan.lambda0[1], plan.lambda0[2], plan.lambda0[3],
                 plan.lambda0[4], plan.lambda0[5], plan.cond_estimate);
    FF_CHECK(plan.cond_estimate >= 1.0);
    FF_CHECK(plan.cond_estimate < 1e6);

    /* planned state at the ends: xi0 and xif (eq. 32; round-off of the Phi~ C~^-1 products) */
    FF_CHECK_STATUS(ff_eo_state(&plan, 0.0, x), FF_OK);
    for (i = 0; i < 6; ++i) {
        FF_CHECK_NEAR(x[i], xi0_paper[i], (i < 3) ? 1e-9 : 1e-12);
    }
    FF_CHECK_STATUS(ff_eo_state(&plan, 2.0 * tpi, x), FF_OK);
    for (i = 0; i < 6; ++i) {
        FF_CHECK_NEAR(x[i], xif_paper[i], (i < 3) ? 1e-9 : 1e-12);
    }

    /* J = 1/2 int T.T dtheta by Simpson in theta, 20000 intervals (h^4 error ~ 1e-14 rel) */
    j_simp = simpson(&plan, 20000, 0);
    FF_CHECK_REL(plan.cost_j, j_simp, 1e-10);

    /* the planned thrust flown through eq. (1): lands on xif (1e-6 m, 1e-9 m/s) */
    fly_plan(&plan, 20000, x);
    for (i = 0; i < 6; ++i) {
        FF_CHECK_NEAR(x[i], xif_paper[i], (i < 3) ? 1e-6 : 1e-9);
    }
    (void)printf("paper: RK4 landing miss [%.1e %.1e %.1e] m [%.1e %.1e %.1e] m/s\n",
                 x[0] - xif_paper[0], x[1] - xif_paper[1], x[2] - xif_paper[2],
                 x[3] - xif_paper[3], x[4] - xif_paper[4], x[5] - xif_paper[5]);

    /* planned state mid-way against the flown trajectory (half the steps, half the arc) */
    {
        FfEoPlan half = plan;
        double xs[6];
        half.thetaf_rad = tpi; /* fly only to pi: same plan, same T(theta) */
        fly_plan(&half, 10000, x);
        FF_CHECK_STATUS(ff_eo_state(&plan, tpi, xs), FF_OK);
        for (i = 0; i < 6; ++i) {
            FF_CHECK_NEAR(x[i], xs[i], (i < 3) ? 1e-6 : 1e-9);
        }
    }

    /* delta-v against Simpson of |T| / theta_dot in theta (|T| is smooth here, T != 0) */
    {
        double dv = 0.0;
        double dv_s = simpson(&plan, 20000, 1);
        FF_CHECK_STATUS(ff_eo_delta_v(&plan, 4 * FF_DEFAULT_NODES, &dv), FF_OK);
        FF_CHECK_REL(dv, dv_s, 1e-9);
        (void)printf("paper: delta-v %.9e m/s (Simpson %.9e)\n", dv, dv_s);
    }
}

/** Harder cases: eccentric, multi-revolution, off-perigee starts, random states. */
static void test_hard_cases(void)
{
    struct {
        double ecc;
        double th0;
        double thf;
        int steps;
    } cases[] = {
        {0.7, 1.0, 1.0 + 3.0 * 3.14159265358979323846, 60000},
        {0.9, -0.5, 2.0, 100000},
        {0.3, 10.0, 10.0 + 6.0 * 3.14159265358979323846, 60000},
        {0.0, -2.0, 1.0, 20000},
    };
    unsigned long long rng = 2024ULL;
    size_t c;
    for (c = 0; c < sizeof(cases) / sizeof(cases[0]); ++c) {
        FfOrbit o;
        FfEoPlan plan;
        FfEoWork work;
        double xi0[6];
        double xif[6];
        double x[6];
        double j_simp;
        int i;
        for (i = 0; i < 6; ++i) {
            xi0[i] = ff_test_uniform(&rng, -500.0, 500.0) * ((i < 3) ? 1.0 : 1e-3);
            xif[i] = ff_test_uniform(&rng, -500.0, 500.0) * ((i < 3) ? 1.0 : 1e-3);
        }
        FF_CHECK_STATUS(ff_orbit_init(&o, 9.0e6, cases[c].ecc, FF_MU_EARTH_M3S2), FF_OK);
        FF_CHECK_STATUS(ff_eo_plan(&o, cases[c].th0, cases[c].thf, xi0, xif, FF_DEFAULT_NODES,
                                   &plan, &work),
                        FF_OK);
        FF_CHECK_STATUS(ff_eo_state(&plan, cases[c].th0, x), FF_OK);
        for (i = 0; i < 6; ++i) {
            FF_CHECK_NEAR(x[i], xi0[i], (i < 3) ? 1e-8 : 1e-11);
        }
        FF_CHECK_STATUS(ff_eo_state(&plan, cases[c].thf, x), FF_OK);
        for (i = 0; i < 6; ++i) {
            FF_CHECK_NEAR(x[i], xif[i], (i < 3) ? 1e-8 : 1e-11);
        }
        /* Simpson in theta is slow at high e (the 1/rho^6 peak): 200000 intervals */
        j_simp = simpson(&plan, 200000, 0);
        FF_CHECK_REL(plan.cost_j, j_simp, 1e-8);
        fly_plan(&plan, cases[c].steps, x);
        for (i = 0; i < 6; ++i) {
            FF_CHECK_NEAR(x[i], xif[i], (i < 3) ? 1e-6 : 1e-9);
        }
        (void)printf("case %d: J %.4e (Simpson rel %.1e), cond %.1e, RK4 miss %.1e m %.1e m/s\n",
                     (int)c, plan.cost_j, fabs(plan.cost_j - j_simp) / j_simp,
                     plan.cond_estimate, fabs(x[0] - xif[0]) + fabs(x[1] - xif[1]) +
                     fabs(x[2] - xif[2]), fabs(x[3] - xif[3]) + fabs(x[4] - xif[4]) +
                     fabs(x[5] - xif[5]));
    }
}

/** Every byte of a plan zero except (optionally) cond_estimate. */
static int plan_is_zero(const FfEoPlan *p, int allow_cond)
{
    FfEoPlan z;
    FfEoPlan q = *p;
    memset(&z, 0, sizeof(z));
    if (allow_cond != 0) {
        q.cond_estimate = 0.0;
    }
    /* compare field by field (padding bytes are not part of the contract) */
    return (q.valid_marker == 0u) && (q.cost_j == 0.0) && (q.cond_estimate == 0.0) &&
           (q.nodes == 0) && (q.theta0_rad == 0.0) && (q.thetaf_rad == 0.0) &&
           (q.orbit.valid_marker == 0u) && (q.orbit.gamma_s05 == 0.0) &&
           (memcmp(q.k, z.k, sizeof(q.k)) == 0) && (memcmp(q.s_f, z.s_f, sizeof(q.s_f)) == 0) &&
           (memcmp(q.lambda0, z.lambda0, sizeof(q.lambda0)) == 0) &&
           (memcmp(q.a0, z.a0, sizeof(q.a0)) == 0) &&
           (memcmp(q.xi0_rsw, z.xi0_rsw, sizeof(q.xi0_rsw)) == 0) &&
           (memcmp(q.xif_rsw, z.xif_rsw, sizeof(q.xif_rsw)) == 0) &&
           (memcmp(q.sf_inv_ck, z.sf_inv_ck, sizeof(q.sf_inv_ck)) == 0) &&
           (memcmp(q.thrust_coef, z.thrust_coef, sizeof(q.thrust_coef)) == 0) &&
           (q.ecc_anom0_rad == 0.0) && (q.ecc_anomf_rad == 0.0) &&
           (q.mean0_principal_rad == 0.0) && (q.mean0_rev == 0.0);
}

static void test_bad_inputs(void)
{
    FfOrbit o;
    FfOrbit bad_orbit;
    FfEoPlan plan;
    FfEoPlan good;
    FfEoPlan unplanned;
    FfEoWork work;
    double xi0[6];
    double xif[6];
    double t3[3];
    double s6[6];
    double dv;
    const double nan = (double)NAN;
    const double inf = (double)INFINITY;
    const double big = 2.0 * FF_MAX_ABS_ANGLE_RAD;
    const int nd = FF_DEFAULT_NODES;
    int i;

    memcpy(xi0, xi0_paper, sizeof(xi0));
    memcpy(xif, xif_paper, sizeof(xif));
    memset(&bad_orbit, 0, sizeof(bad_orbit));
    memset(&unplanned, 0, sizeof(unplanned));
    FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.1, FF_MU_EARTH_M3S2), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&o, 0.0, 2.0 * tpi, xi0, xif, nd, &good, &work), FF_OK);

#define PLAN_FAILS(call, want)                                                  \
    do {                                                                        \
        plan = good;                                                            \
        FF_CHECK_STATUS(call, want);                                            \
        FF_CHECK(plan_is_zero(&plan, 0));                                       \
    } while (0)

    FF_CHECK_STATUS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, nd, NULL, &work), FF_ERR_NULL_POINTER);
    PLAN_FAILS(ff_eo_plan(NULL, 0.0, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_NULL_POINTER);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, NULL, xif, nd, &plan, &work), FF_ERR_NULL_POINTER);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, NULL, nd, &plan, &work), FF_ERR_NULL_POINTER);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, nd, &plan, NULL), FF_ERR_NULL_POINTER);
    PLAN_FAILS(ff_eo_plan(&bad_orbit, 0.0, 1.0, xi0, xif, nd, &plan, &work),
               FF_ERR_NOT_INITIALISED);
    PLAN_FAILS(ff_eo_plan(&o, nan, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_NOT_FINITE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, inf, xi0, xif, nd, &plan, &work), FF_ERR_NOT_FINITE);
    for (i = 0; i < 6; ++i) {
        xi0[i] = (i % 2 == 0) ? nan : inf;
        PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_NOT_FINITE);
        xi0[i] = xi0_paper[i];
        xif[i] = (i % 2 == 0) ? -inf : nan;
        PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_NOT_FINITE);
        xif[i] = xif_paper[i];
    }
    PLAN_FAILS(ff_eo_plan(&o, -big, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_OUT_OF_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, big, xi0, xif, nd, &plan, &work), FF_ERR_OUT_OF_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 1.0, 1.0, xi0, xif, nd, &plan, &work), FF_ERR_ANGLE_ORDER);
    PLAN_FAILS(ff_eo_plan(&o, 1.0, -1.0, xi0, xif, nd, &plan, &work), FF_ERR_ANGLE_ORDER);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 2.0 * tpi * FF_MAX_SPAN_REV + 1e-6, xi0, xif, nd, &plan,
                          &work),
               FF_ERR_SPAN_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, 0, &plan, &work), FF_ERR_NODES_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, FF_GL_ORDER - 1, &plan, &work),
               FF_ERR_NODES_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, nd + 1, &plan, &work), FF_ERR_NODES_RANGE);
    PLAN_FAILS(ff_eo_plan(&o, 0.0, 1.0, xi0, xif, FF_MAX_NODES + FF_GL_ORDER, &plan, &work),
               FF_ERR_NODES_RANGE);
    /* the longest span is accepted, and still meets its end state */
    FF_CHECK_STATUS(ff_eo_plan(&o, 0.0, 2.0 * tpi * FF_MAX_SPAN_REV, xi0, xif, nd, &plan, &work),
                    FF_OK);
    FF_CHECK_STATUS(ff_eo_state(&plan, 2.0 * tpi * FF_MAX_SPAN_REV, s6), FF_OK);
    FF_CHECK_NEAR(s6[0], xif[0], 1e-8);

    /* a very short arc: S~f cannot be trusted -> ILL_CONDITIONED (or SINGULAR), plan zeroed,
       the refused condition estimate kept for ILL_CONDITIONED */
    {
        FfStatus st;
        plan = good;
        st = ff_eo_plan(&o, 1.0, 1.0 + 1e-5, xi0, xif, nd, &plan, &work);
        FF_CHECK((st == FF_ERR_ILL_CONDITIONED) || (st == FF_ERR_SINGULAR));
        FF_CHECK(plan_is_zero(&plan, 1));
        if (st == FF_ERR_ILL_CONDITIONED) {
            FF_CHECK(plan.cond_estimate > FF_COND_MAX);
        } else {
            FF_CHECK(plan.cond_estimate == 0.0);
        }
        (void)printf("1e-5 rad arc: status %d, cond %.2e\n", (int)st, plan.cond_estimate);
    }

    /* thrust / state / delta-v */
#define ZERO3(v) (((v)[0] == 0.0) && ((v)[1] == 0.0) && ((v)[2] == 0.0))
    FF_CHECK_STATUS(ff_eo_thrust(&good, 1.0, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_eo_state(&good, 1.0, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_eo_delta_v(&good, nd, NULL), FF_ERR_NULL_POINTER);
    t3[0] = t3[1] = t3[2] = 7.0;
    FF_CHECK_STATUS(ff_eo_thrust(NULL, 1.0, t3), FF_ERR_NULL_POINTER);
    FF_CHECK(ZERO3(t3));
    t3[0] = 7.0;
    FF_CHECK_STATUS(ff_eo_thrust(&unplanned, 1.0, t3), FF_ERR_NOT_INITIALISED);
    FF_CHECK(ZERO3(t3));
    t3[0] = 7.0;
    FF_CHECK_STATUS(ff_eo_thrust(&good, nan, t3), FF_ERR_NOT_FINITE);
    FF_CHECK(ZERO3(t3));
    t3[0] = 7.0;
    FF_CHECK_STATUS(ff_eo_thrust(&good, -1e-9, t3), FF_ERR_OUT_OF_RANGE);
    FF_CHECK(ZERO3(t3));
    t3[0] = 7.0;
    FF_CHECK_STATUS(ff_eo_thrust(&good, 2.0 * tpi + 1e-9, t3), FF_ERR_OUT_OF_RANGE);
    FF_CHECK(ZERO3(t3));
    FF_CHECK_STATUS(ff_eo_thrust(&good, 2.0 * tpi, t3), FF_OK);

    s6[0] = 7.0;
    FF_CHECK_STATUS(ff_eo_state(NULL, 1.0, s6), FF_ERR_NULL_POINTER);
    FF_CHECK(ZERO3(s6) && ZERO3(s6 + 3));
    s6[3] = 7.0;
    FF_CHECK_STATUS(ff_eo_state(&unplanned, 1.0, s6), FF_ERR_NOT_INITIALISED);
    FF_CHECK(ZERO3(s6) && ZERO3(s6 + 3));
    s6[3] = 7.0;
    FF_CHECK_STATUS(ff_eo_state(&good, inf, s6), FF_ERR_NOT_FINITE);
    FF_CHECK(ZERO3(s6) && ZERO3(s6 + 3));
    s6[3] = 7.0;
    FF_CHECK_STATUS(ff_eo_state(&good, 7.0, s6), FF_ERR_OUT_OF_RANGE);
    FF_CHECK(ZERO3(s6) && ZERO3(s6 + 3));

    dv = 7.0;
    FF_CHECK_STATUS(ff_eo_delta_v(NULL, nd, &dv), FF_ERR_NULL_POINTER);
    FF_CHECK(dv == 0.0);
    dv = 7.0;
    FF_CHECK_STATUS(ff_eo_delta_v(&unplanned, nd, &dv), FF_ERR_NOT_INITIALISED);
    FF_CHECK(dv == 0.0);
    dv = 7.0;
    FF_CHECK_STATUS(ff_eo_delta_v(&good, nd + 1, &dv), FF_ERR_NODES_RANGE);
    FF_CHECK(dv == 0.0);
    dv = 7.0;
    FF_CHECK_STATUS(ff_eo_delta_v(&good, 0, &dv), FF_ERR_NODES_RANGE);
    FF_CHECK(dv == 0.0);
    dv = 7.0;
    FF_CHECK_STATUS(ff_eo_delta_v(&good, FF_MAX_NODES + FF_GL_ORDER, &dv), FF_ERR_NODES_RANGE);
    FF_CHECK(dv == 0.0);
    /* a plan whose copied orbit was corrupted is refused */
    plan = good;
    plan.orbit.valid_marker = 0u;
    FF_CHECK_STATUS(ff_eo_thrust(&plan, 1.0, t3), FF_ERR_NOT_INITIALISED);
#undef ZERO3
#undef PLAN_FAILS
}

int main(void)
{
    test_paper_case();
    test_hard_cases();
    test_bad_inputs();
    FF_TEST_END();
}
