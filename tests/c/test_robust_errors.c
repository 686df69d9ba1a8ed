/**
 * @file test_robust_errors.c
 * @brief The error contract of every public function (issue 5, docs/errors.md), table-driven:
 *        one ROW per table entry calls the function with one bad input class and checks the
 *        status and the state of every output (zeroed, untouched or as documented).
 *
 * Outputs are pre-filled with a sentinel (FF_SENT) before each call, so "zeroed" and
 * "untouched" are told apart. With the argument --markdown the program prints the rows as
 * the Markdown table of docs/errors.md (the document's table is this program's output).
 */
#include <math.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

#define FF_SENT (12345.0)

static int markdown = 0;
static int rows = 0;

static void row(const char *func, const char *input, FfStatus want, const char *outputs, FfStatus got,
                int out_ok, int line)
{
    const char *name = "?";
    rows++;
    (void)ff_status_message(want, &name);
    if ((got != want) || (out_ok == 0)) {
        ff_test_failed++;
        (void)printf("FAIL line %d: %s [%s]: status %d (want %d), outputs %s\n", line, func, input,
                     (int)got, (int)want, (out_ok != 0) ? "ok" : "NOT as documented");
    } else {
        ff_test_passed++;
    }
    if (markdown != 0) {
        const char *want_name = "?";
        (void)ff_status_name(want, &want_name);
        (void)printf("| `%s` | %s | `%s` | %s |\n", func, input, want_name, outputs);
    }
}

/** ROW(function, input class, expected status, outputs (doc text), call, output check). */
#define ROW(func, input, want, outputs, call, check)                                           \
    do {                                                                                         \
        const FfStatus row_st_ = (call);     /* the call first, then the output check */        \
        const int row_ok_ = (check) ? 1 : 0;                                                     \
        row((func), (input), (want), (outputs), row_st_, row_ok_, __LINE__);                     \
    } while (0)

static void fill(ff_real *x, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        x[i] = (ff_real)FF_SENT;
    }
}
static int zero(const ff_real *x, int n)
{
    int i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok &= (x[i] == (ff_real)0) ? 1 : 0;
    }
    return ok;
}
static int sent(const ff_real *x, int n)
{
    int i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok &= (x[i] == (ff_real)FF_SENT) ? 1 : 0;
    }
    return ok;
}

static FfOrbit orb;      /* valid GTO-like orbit */
static FfOrbit bad_orb;  /* never initialised (zeroed) */
static ff_real m36[36];
static ff_real v6[6];
static ff_real st6[6] = {100.0, -50.0, 20.0, 0.01, -0.02, 0.005};
static ff_real nan6[6] = {100.0, -50.0, (double)NAN, 0.01, -0.02, 0.005};
static ff_real inf6[6] = {100.0, -50.0, 20.0, 0.01, (double)INFINITY, 0.005};
static ff_real r1;
static int i1;
static FfLinsolveWork lw;
static ff_real la[16];
static ff_real lb[4];
static ff_real lx[4];
static FfEoPlan ep;
static FfEoPlan ep_ok;
static FfEoWork ew;
static FfPmpProblem pb;
static FfPmpProblem pb_ok;
static FfPmpAvoidance av;
static FfPmpAvoidance av_ok;
static FfPmpWork pw;
static FfPmpAvoidWork aw;
static FfPmpPlan pp;
static FfPmpAvoidReport rep;
static ff_real traj[7 * 2 * 6];
static FfPmpOutputs outs;
static FfGuidance gd;
static FfGuidanceConfig gc;
static FfGuidanceConfig gc_ok;
static ff_real cmd[FF_GUIDANCE_CMD_LEN];
static ff_real gstates[FF_MAX_SPACECRAFT * FF_STATE_DIM];

static int orbit_zero(const FfOrbit *o)
{
    return ((o->sma_m == 0.0) && (o->ecc == 0.0) && (o->mu_m3s2 == 0.0) && (o->n_rad_s == 0.0) &&
            (o->p_m == 0.0) && (o->h_m2_s == 0.0) && (o->gamma_s05 == 0.0) && (o->eta == 0.0) &&
            (o->valid_marker == 0u)) ? 1 : 0;
}
static int eo_zero(const FfEoPlan *p)
{
    return ((p->valid_marker == 0u) && (p->cost_j == 0.0) && (p->cond_estimate == 0.0) &&
            zero(p->lambda0, 6) && zero(p->thrust_coef, 6) && zero(p->s_f, 36)) ? 1 : 0;
}
static int pmp_zero(const FfPmpPlan *p)
{
    return ((p->valid_marker == 0u) && (p->cost_energy == 0.0) && (p->steps == 0) &&
            (p->num_spacecraft == 0) && zero(p->lambda0, FF_MAX_SPACECRAFT * 6)) ? 1 : 0;
}
static int rep_zero(const FfPmpAvoidReport *r)
{
    return ((r->iterations == 0) && (r->closest_m == 0.0) && (r->residual_m == 0.0) && (r->closest_i == 0) &&
            (r->closest_j == 0) && (r->closest_step == 0) && (r->converged == 0)) ? 1 : 0;
}
static void pmp_reset(void)
{
    pb = pb_ok;
    av = av_ok;
    (void)memset(&pp, 0x55, sizeof pp);
    (void)memset(&rep, 0x55, sizeof rep);
    fill(traj, (int)(sizeof traj / sizeof traj[0]));
    outs.traj_lvlhd_dth = traj;
    outs.traj_capacity = (int)(sizeof traj / sizeof traj[0]);
    outs.u_lvlhd_mps2 = NULL;
    outs.u_capacity = 0;
    outs.u_clamped_lvlhd_mps2 = NULL;
    outs.u_clamped_capacity = 0;
}
static FfStatus plan_pb(void)
{
    return ff_pmp_plan(&orb, &pb, &pw, &pp, &outs);
}
static FfStatus plan_av(void)
{
    return ff_pmp_plan_avoid(&orb, &pb, &av, &pw, &aw, &pp, &rep, &outs);
}
static int pmp_out_zero(void)
{
    return pmp_zero(&pp) && zero(traj, (int)(sizeof traj / sizeof traj[0]));
}
static FfStatus gd_init(void)
{
    gd.valid_marker = 0x1234u;
    return ff_guidance_init(&gd, &orb, &gc);
}
static int gd_zero(void)
{
    return ((gd.valid_marker == 0u) && (gd.have_plan == 0) && (gd.replans == 0) && (gd.theta1_rad == 0.0) &&
            (gd.theta2_rad == 0.0)) ? 1 : 0;
}

#define F36 fill(m36, 36)
#define F6 fill(v6, 6)
#define R1 (r1 = (ff_real)FF_SENT)
#define OOR_ANG (7.0e6)
#define TWO_PI (6.283185307179586)

static void orbit_rows(void)
{
    static FfOrbit o;
    const char *msg = NULL;
    ROW("ff_status_message", "message NULL", FF_ERR_NULL_POINTER, "-", ff_status_message(FF_OK, NULL), 1);
    ROW("ff_status_message", "status < 0", FF_ERR_BAD_MODE, "message = \"unknown status\"",
        ff_status_message((FfStatus)-1, &msg), (msg != NULL) && (strcmp(msg, "unknown status") == 0));
    ROW("ff_status_message", "status >= FF_STATUS_COUNT", FF_ERR_BAD_MODE, "message = \"unknown status\"",
        (msg = NULL, ff_status_message(FF_STATUS_COUNT, &msg)), (msg != NULL) && (strcmp(msg, "unknown status") == 0));
    ROW("ff_status_name", "name NULL", FF_ERR_NULL_POINTER, "-", ff_status_name(FF_OK, NULL), 1);
    ROW("ff_status_name", "status < 0", FF_ERR_BAD_MODE, "name = \"unknown status\"",
        (msg = NULL, ff_status_name((FfStatus)-1, &msg)), (msg != NULL) && (strcmp(msg, "unknown status") == 0));
    ROW("ff_status_name", "status >= FF_STATUS_COUNT", FF_ERR_BAD_MODE, "name = \"unknown status\"",
        (msg = NULL, ff_status_name(FF_STATUS_COUNT, &msg)), (msg != NULL) && (strcmp(msg, "unknown status") == 0));

    ROW("ff_orbit_init", "orbit NULL", FF_ERR_NULL_POINTER, "-", ff_orbit_init(NULL, 7e6, 0.1, 3.986e14), 1);
#define OI(input, want, a, e, mu)                                                                       \
    ROW("ff_orbit_init", input, want, "orbit zeroed (valid_marker 0)",                               \
        ((void)memset(&o, 0x55, sizeof o), ff_orbit_init(&o, (a), (e), (mu))), orbit_zero(&o))
    OI("a NaN", FF_ERR_NOT_FINITE, (double)NAN, 0.1, 3.986e14);
    OI("e +Inf", FF_ERR_NOT_FINITE, 7e6, (double)INFINITY, 3.986e14);
    OI("mu -Inf", FF_ERR_NOT_FINITE, 7e6, 0.1, -(double)INFINITY);
    OI("a = 0", FF_ERR_SMA_RANGE, 0.0, 0.1, 3.986e14);
    OI("a < 0", FF_ERR_SMA_RANGE, -7e6, 0.1, 3.986e14);
    OI("a = 1e300 (n underflows)", FF_ERR_SMA_RANGE, 1e300, 0.1, 3.986e14);
    OI("a = 1e-300 (n overflows)", FF_ERR_SMA_RANGE, 1e-300, 0.1, 3.986e14);
    OI("a = 1e300, mu = 1e300 (h overflows)", FF_ERR_SMA_RANGE, 1e300, 0.0, 1e300);
    OI("a = 1.7e308, mu = 4.9e-324 (Gamma overflows)", FF_ERR_SMA_RANGE, 1.7e308, 0.0, 4.9406564584124654e-324);
    OI("a = 1e-10, mu = 4.9e-324 (h underflows to 0)", FF_ERR_SMA_RANGE, 1e-10, 0.0, 4.9406564584124654e-324);
    OI("e < 0", FF_ERR_ECC_RANGE, 7e6, -1e-3, 3.986e14);
    OI("e = 1", FF_ERR_ECC_RANGE, 7e6, 1.0, 3.986e14);
    OI("e > 1", FF_ERR_ECC_RANGE, 7e6, 1.5, 3.986e14);
    OI("mu = 0", FF_ERR_MU_RANGE, 7e6, 0.1, 0.0);
    OI("mu < 0", FF_ERR_MU_RANGE, 7e6, 0.1, -1.0);
    ROW("ff_orbit_check", "orbit NULL", FF_ERR_NULL_POINTER, "-", ff_orbit_check(NULL), 1);
    ROW("ff_orbit_check", "never initialised (zeroed)", FF_ERR_NOT_INITIALISED, "-", ff_orbit_check(&bad_orb), 1);
    ROW("ff_orbit_check", "marker set, e = 1.5 (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.ecc = 1.5, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, eta NaN (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.eta = (double)NAN, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, e NaN (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.ecc = (double)NAN, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, e < 0 (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.ecc = -0.1, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, Gamma <= 0 (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.gamma_s05 = 0.0, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, n NaN (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.n_rad_s = (double)NAN, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, n <= 0 (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.n_rad_s = -1.0, ff_orbit_check(&o)), 1);
    ROW("ff_orbit_check", "marker set, eta <= 0 (corrupted)", FF_ERR_NOT_INITIALISED, "-",
        (o = orb, o.eta = 0.0, ff_orbit_check(&o)), 1);

#define AN(fn, input, want, ecc, ang)                                                                 \
    ROW(#fn, input, want, "output 0", (R1, fn((ecc), (ang), &r1)), r1 == 0.0)
    ROW("ff_true_to_eccentric", "output NULL", FF_ERR_NULL_POINTER, "-", ff_true_to_eccentric(0.1, 1.0, NULL), 1);
    AN(ff_true_to_eccentric, "theta NaN", FF_ERR_NOT_FINITE, 0.1, (double)NAN);
    AN(ff_true_to_eccentric, "e NaN", FF_ERR_NOT_FINITE, (double)NAN, 1.0);
    AN(ff_true_to_eccentric, "e < 0", FF_ERR_ECC_RANGE, -0.1, 1.0);
    AN(ff_true_to_eccentric, "e = 1", FF_ERR_ECC_RANGE, 1.0, 1.0);
    AN(ff_true_to_eccentric, "|theta| > FF_MAX_ABS_ANGLE_RAD", FF_ERR_OUT_OF_RANGE, 0.1, OOR_ANG);
    ROW("ff_eccentric_to_true", "output NULL", FF_ERR_NULL_POINTER, "-", ff_eccentric_to_true(0.1, 1.0, NULL), 1);
    AN(ff_eccentric_to_true, "E +Inf", FF_ERR_NOT_FINITE, 0.1, (double)INFINITY);
    AN(ff_eccentric_to_true, "e >= 1", FF_ERR_ECC_RANGE, 1.0, 1.0);
    AN(ff_eccentric_to_true, "|E| too large", FF_ERR_OUT_OF_RANGE, 0.1, -OOR_ANG);
    ROW("ff_eccentric_to_mean", "output NULL", FF_ERR_NULL_POINTER, "-", ff_eccentric_to_mean(0.1, 1.0, NULL), 1);
    AN(ff_eccentric_to_mean, "E NaN", FF_ERR_NOT_FINITE, 0.1, (double)NAN);
    AN(ff_eccentric_to_mean, "e < 0", FF_ERR_ECC_RANGE, -0.5, 1.0);
    AN(ff_eccentric_to_mean, "|E| too large", FF_ERR_OUT_OF_RANGE, 0.1, OOR_ANG);
    ROW("ff_true_to_mean", "output NULL", FF_ERR_NULL_POINTER, "-", ff_true_to_mean(0.1, 1.0, NULL), 1);
    AN(ff_true_to_mean, "theta NaN", FF_ERR_NOT_FINITE, 0.1, (double)NAN);
    AN(ff_true_to_mean, "e = 1", FF_ERR_ECC_RANGE, 1.0, 1.0);
    AN(ff_true_to_mean, "|theta| too large", FF_ERR_OUT_OF_RANGE, 0.1, OOR_ANG);
    ROW("ff_mean_to_true", "output NULL", FF_ERR_NULL_POINTER, "-", ff_mean_to_true(0.1, 1.0, NULL), 1);
    AN(ff_mean_to_true, "M NaN", FF_ERR_NOT_FINITE, 0.1, (double)NAN);
    AN(ff_mean_to_true, "e = 1", FF_ERR_ECC_RANGE, 1.0, 1.0);
    AN(ff_mean_to_true, "|M| too large", FF_ERR_OUT_OF_RANGE, 0.1, OOR_ANG);
#define KP(input, want, ecc, m)                                                                       \
    ROW("ff_mean_to_eccentric", input, want, "E 0, iterations 0",                                    \
        (R1, i1 = 99, ff_mean_to_eccentric((ecc), (m), &r1, &i1)), (r1 == 0.0) && (i1 == 0))
    ROW("ff_mean_to_eccentric", "E output NULL", FF_ERR_NULL_POINTER, "iterations 0",
        (i1 = 99, ff_mean_to_eccentric(0.1, 1.0, NULL, &i1)), i1 == 0);
    KP("M NaN", FF_ERR_NOT_FINITE, 0.1, (double)NAN);
    KP("e -Inf", FF_ERR_NOT_FINITE, -(double)INFINITY, 1.0);
    KP("e = 1", FF_ERR_ECC_RANGE, 1.0, 1.0);
    KP("|M| too large", FF_ERR_OUT_OF_RANGE, 0.1, OOR_ANG);

#define OT(fn, input, want, o_, x)                                                                    \
    ROW(#fn, input, want, "output 0", (R1, fn((o_), (x), &r1)), r1 == 0.0)
    ROW("ff_time_to_true", "output NULL", FF_ERR_NULL_POINTER, "-", ff_time_to_true(&orb, 1.0, NULL), 1);
    OT(ff_time_to_true, "orbit NULL", FF_ERR_NULL_POINTER, NULL, 1.0);
    OT(ff_time_to_true, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0);
    OT(ff_time_to_true, "t NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN);
    OT(ff_time_to_true, "|n t| beyond FF_MAX_ABS_ANGLE_RAD", FF_ERR_OUT_OF_RANGE, &orb, 1e15);
    ROW("ff_true_to_time", "output NULL", FF_ERR_NULL_POINTER, "-", ff_true_to_time(&orb, 1.0, NULL), 1);
    OT(ff_true_to_time, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0);
    OT(ff_true_to_time, "theta -Inf", FF_ERR_NOT_FINITE, &orb, -(double)INFINITY);
    OT(ff_true_to_time, "|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG);
    ROW("ff_true_anomaly_rate", "output NULL", FF_ERR_NULL_POINTER, "-", ff_true_anomaly_rate(&orb, 1.0, NULL), 1);
    OT(ff_true_anomaly_rate, "orbit NULL", FF_ERR_NULL_POINTER, NULL, 1.0);
    OT(ff_true_anomaly_rate, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0);
    OT(ff_true_anomaly_rate, "theta NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN);
    OT(ff_true_anomaly_rate, "|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG);
}

static void th_rows(void)
{
#define TH(fn, input, want, o_, a, b)                                                                 \
    ROW(#fn, input, want, "matrix zeroed", (F36, fn((o_), (a), (b), m36)), zero(m36, 36))
#define TH_ALL(fn)                                                                                    \
    ROW(#fn, "matrix NULL", FF_ERR_NULL_POINTER, "-", fn(&orb, 1.0, 0.0, NULL), 1);                \
    TH(fn, "orbit NULL", FF_ERR_NULL_POINTER, NULL, 1.0, 0.0);                                     \
    TH(fn, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0, 0.0);                   \
    TH(fn, "theta NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN, 0.0);                                \
    TH(fn, "theta0 +Inf", FF_ERR_NOT_FINITE, &orb, 1.0, (double)INFINITY);                         \
    TH(fn, "|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG, 0.0)
    TH_ALL(ff_th_phi);
    TH_ALL(ff_th_psi);
    TH_ALL(ff_th_phi_inv);
    TH_ALL(ff_th_stm);
    TH_ALL(ff_lvlh_stm);
#define TC(fn, input, want, e)                                                                        \
    ROW(#fn, input, want, "matrix zeroed", (F36, fn((e), m36)), zero(m36, 36))
    ROW("ff_th_c", "matrix NULL", FF_ERR_NULL_POINTER, "-", ff_th_c(0.1, NULL), 1);
    TC(ff_th_c, "e NaN", FF_ERR_NOT_FINITE, (double)NAN);
    TC(ff_th_c, "e < 0", FF_ERR_ECC_RANGE, -0.1);
    TC(ff_th_c, "e = 1", FF_ERR_ECC_RANGE, 1.0);
    ROW("ff_th_c_inv", "matrix NULL", FF_ERR_NULL_POINTER, "-", ff_th_c_inv(0.1, NULL), 1);
    TC(ff_th_c_inv, "e +Inf", FF_ERR_NOT_FINITE, (double)INFINITY);
    TC(ff_th_c_inv, "e < 0", FF_ERR_ECC_RANGE, -0.1);
    TC(ff_th_c_inv, "e = 1", FF_ERR_ECC_RANGE, 1.0);
    ROW("ff_lvlh_a_matrix", "e NaN", FF_ERR_NOT_FINITE, "matrix zeroed",
        (F36, ff_lvlh_a_matrix((double)NAN, 1.0, m36)), zero(m36, 36));
    ROW("ff_lvlh_a_matrix", "e = 1", FF_ERR_ECC_RANGE, "matrix zeroed",
        (F36, ff_lvlh_a_matrix(1.0, 1.0, m36)), zero(m36, 36));
    ROW("ff_lvlh_a_matrix", "|theta| too large", FF_ERR_OUT_OF_RANGE, "matrix zeroed",
        (F36, ff_lvlh_a_matrix(0.1, OOR_ANG, m36)), zero(m36, 36));
    ROW("ff_lvlh_a_matrix", "matrix NULL", FF_ERR_NULL_POINTER, "-", ff_lvlh_a_matrix(0.1, 1.0, NULL), 1);
#define AB(input, want, a4, a2, e, th)                                                                \
    ROW("ff_lvlh_a_blocks", input, want, "both blocks zeroed (the non-NULL one if one is NULL)",  \
        (F36, ff_lvlh_a_blocks((e), (th), (a4), (a2))),                                            \
        (((a4) == NULL) || zero(m36, 16)) && (((a2) == NULL) || zero(m36 + 16, 4)))
    AB("a_xz NULL", FF_ERR_NULL_POINTER, NULL, m36 + 16, 0.1, 1.0);
    AB("a_y NULL", FF_ERR_NULL_POINTER, m36, NULL, 0.1, 1.0);
    AB("theta NaN", FF_ERR_NOT_FINITE, m36, m36 + 16, 0.1, (double)NAN);
    AB("e >= 1", FF_ERR_ECC_RANGE, m36, m36 + 16, 1.0, 1.0);
    AB("|theta| too large", FF_ERR_OUT_OF_RANGE, m36, m36 + 16, 0.1, OOR_ANG);

#define TS(fn, input, want, o_, th, in)                                                               \
    ROW(#fn, input, want, "state zeroed", (F6, fn((o_), (th), (in), v6)), zero(v6, 6))
#define TS_ALL(fn)                                                                                    \
    ROW(#fn, "output NULL", FF_ERR_NULL_POINTER, "-", fn(&orb, 1.0, st6, NULL), 1);                \
    TS(fn, "input NULL", FF_ERR_NULL_POINTER, &orb, 1.0, NULL);                                    \
    TS(fn, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0, st6);                   \
    TS(fn, "state element NaN", FF_ERR_NOT_FINITE, &orb, 1.0, nan6);                               \
    TS(fn, "state element +Inf", FF_ERR_NOT_FINITE, &orb, 1.0, inf6);                              \
    TS(fn, "theta NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN, st6);                                \
    TS(fn, "|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG, st6)
    TS_ALL(ff_th_physical_to_pseudo);
    TS_ALL(ff_th_pseudo_to_physical);
    TS_ALL(ff_lvlh_state_from_rsw_dt);
    TS_ALL(ff_lvlh_state_to_rsw_dt);
    TS_ALL(ff_lvlh_state_dt_to_dth);
    TS_ALL(ff_lvlh_state_dth_to_dt);
#define VR(fn, input, want, in)                                                                       \
    ROW(#fn, input, want, "vector zeroed", (F6, fn((in), v6)), zero(v6, 3))
    ROW("ff_lvlh_vec_from_rsw", "output NULL", FF_ERR_NULL_POINTER, "-", ff_lvlh_vec_from_rsw(st6, NULL), 1);
    VR(ff_lvlh_vec_from_rsw, "input NULL", FF_ERR_NULL_POINTER, NULL);
    VR(ff_lvlh_vec_from_rsw, "element NaN", FF_ERR_NOT_FINITE, nan6);
    VR(ff_lvlh_vec_from_rsw, "element 0 NaN", FF_ERR_NOT_FINITE, nan6 + 2);
    VR(ff_lvlh_vec_from_rsw, "element 1 NaN", FF_ERR_NOT_FINITE, nan6 + 1);
    ROW("ff_lvlh_vec_to_rsw", "output NULL", FF_ERR_NULL_POINTER, "-", ff_lvlh_vec_to_rsw(st6, NULL), 1);
    VR(ff_lvlh_vec_to_rsw, "input NULL", FF_ERR_NULL_POINTER, NULL);
    VR(ff_lvlh_vec_to_rsw, "element NaN", FF_ERR_NOT_FINITE, nan6);
    VR(ff_lvlh_vec_to_rsw, "element 0 NaN", FF_ERR_NOT_FINITE, nan6 + 2);
    VR(ff_lvlh_vec_to_rsw, "element 1 NaN", FF_ERR_NOT_FINITE, nan6 + 1);
    ROW("ff_lvlh_input_scale", "output NULL", FF_ERR_NULL_POINTER, "-", ff_lvlh_input_scale(&orb, 1.0, NULL), 1);
    OT(ff_lvlh_input_scale, "orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 1.0);
    OT(ff_lvlh_input_scale, "theta NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN);
    OT(ff_lvlh_input_scale, "|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG);

#define SM(input, want, o_, a, b, nodes)                                                              \
    ROW("ff_th_s_matrix", input, want, "matrix zeroed", (F36, ff_th_s_matrix((o_), (a), (b), (nodes), m36)), zero(m36, 36))
    ROW("ff_th_s_matrix", "matrix NULL", FF_ERR_NULL_POINTER, "-", ff_th_s_matrix(&orb, 0.0, 1.0, 64, NULL), 1);
    SM("orbit NULL", FF_ERR_NULL_POINTER, NULL, 0.0, 1.0, 64);
    SM("orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 0.0, 1.0, 64);
    SM("theta NaN", FF_ERR_NOT_FINITE, &orb, 0.0, (double)NAN, 64);
    SM("theta = theta0", FF_ERR_ANGLE_ORDER, &orb, 1.0, 1.0, 64);
    SM("theta < theta0", FF_ERR_ANGLE_ORDER, &orb, 1.0, 0.5, 64);
    SM("span > FF_MAX_SPAN_REV rev", FF_ERR_SPAN_RANGE, &orb, 0.0, (FF_MAX_SPAN_REV + 0.01) * TWO_PI, 64);
    SM("nodes 0", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, 0);
    SM("nodes not a multiple of FF_GL_ORDER", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, 17);
    SM("nodes > FF_MAX_NODES", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, FF_MAX_NODES + FF_GL_ORDER);
    SM("|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG, OOR_ANG + 1.0, 64);
}

static void linsolve_clamp_rows(void)
{
    static const ff_real eye[4] = {1.0, 0.0, 0.0, 1.0};
    static const ff_real sing[4] = {1.0, 2.0, 2.0, 4.0};
    static const ff_real ill[4] = {1.0, 1.0, 1.0, 1.0 + 1e-13};
    static const ff_real tiny[4] = {1e-300, 0.0, 0.0, 1e-300};
    static const ff_real big_b[2] = {1e300, 1e300};
    static const ff_real b2[2] = {1.0, 2.0};
    static const ff_real nan_a[4] = {1.0, (double)NAN, 0.0, 1.0};
    static const ff_real inf_b[2] = {1.0, (double)INFINITY};
    ff_real cl[3];
    int clamped = 7;
    static const ff_real u3[3] = {0.5, -2.0, 0.001};
    static const ff_real un3[3] = {0.5, (double)NAN, 0.001};
#define LS(input, want, outtxt, n, a, b, x, w, check)                                                \
    ROW("ff_linsolve", input, want, outtxt, (fill(lx, 4), R1, ff_linsolve((n), (a), (b), (x), &r1, (w))), check)
    (void)la;
    (void)lb;
    LS("a NULL", FF_ERR_NULL_POINTER, "x zeroed, cond 0", 2, NULL, b2, lx, &lw, zero(lx, 2) && (r1 == 0.0));
    LS("b NULL", FF_ERR_NULL_POINTER, "x zeroed, cond 0", 2, eye, NULL, lx, &lw, zero(lx, 2) && (r1 == 0.0));
    LS("x NULL", FF_ERR_NULL_POINTER, "cond 0", 2, eye, b2, NULL, &lw, r1 == 0.0);
    LS("work NULL", FF_ERR_NULL_POINTER, "x zeroed, cond 0", 2, eye, b2, lx, NULL, zero(lx, 2) && (r1 == 0.0));
    LS("n = 0", FF_ERR_DIM_RANGE, "x untouched, cond 0", 0, eye, b2, lx, &lw, sent(lx, 4) && (r1 == 0.0));
    LS("n > FF_MAX_SOLVE_DIM", FF_ERR_DIM_RANGE, "x untouched, cond 0", FF_MAX_SOLVE_DIM + 1, eye, b2, lx, &lw,
       sent(lx, 4) && (r1 == 0.0));
    LS("a element NaN", FF_ERR_NOT_FINITE, "x zeroed, cond 0", 2, nan_a, b2, lx, &lw, zero(lx, 2) && (r1 == 0.0));
    LS("b element +Inf", FF_ERR_NOT_FINITE, "x zeroed, cond 0", 2, eye, inf_b, lx, &lw, zero(lx, 2) && (r1 == 0.0));
    LS("x overflows (huge b over tiny A)", FF_ERR_NOT_FINITE, "x zeroed, cond 0", 2, tiny, big_b, lx, &lw,
       zero(lx, 2) && (r1 == 0.0));
    {
        static const ff_real grow[4] = {1e308, 1e308, 1e308, -1e308};
        static const ff_real huge[4] = {1e308, 0.0, 1e308, 1e308};
        LS("elimination overflows (a22 - l a12 = -2e308)", FF_ERR_NOT_FINITE, "x zeroed, cond 0", 2, grow, b2, lx, &lw,
           zero(lx, 2) && (r1 == 0.0));
        LS("||A||_1 overflows (entries 1e308)", FF_ERR_ILL_CONDITIONED,
           "x zeroed, cond = largest finite ff_real (never Inf)", 2, huge, b2, lx, &lw,
           zero(lx, 2) && (r1 == (ff_real)1.7976931348623157e308));
        ROW("ff_linsolve", "A singular, cond_estimate NULL (allowed)", FF_ERR_SINGULAR, "x zeroed",
            (fill(lx, 4), ff_linsolve(2, sing, b2, lx, NULL, &lw)), zero(lx, 2));
        FF_CHECK_STATUS(ff_linsolve(2, eye, b2, lx, NULL, &lw), FF_OK); /* success without an estimate */
        FF_CHECK((lx[0] == 1.0) && (lx[1] == 2.0));
    }
    LS("A singular", FF_ERR_SINGULAR, "x zeroed, cond 0", 2, sing, b2, lx, &lw, zero(lx, 2) && (r1 == 0.0));
    LS("A ill-conditioned (kappa ~ 4e13)", FF_ERR_ILL_CONDITIONED, "x zeroed, cond = the estimate (> FF_COND_MAX)", 2,
       ill, b2, lx, &lw, zero(lx, 2) && (r1 > FF_COND_MAX) && isfinite(r1));

#define CL(input, want, mode, u, lo, hi, out)                                                          \
    ROW("ff_clamp_thrust", input, want, "u_out zeroed, clamped 0",                                  \
        (fill(cl, 3), clamped = 7, ff_clamp_thrust((mode), (u), (lo), (hi), (out), &clamped)),      \
        ((out) == NULL || zero(cl, 3)) && (clamped == 0))
    CL("u_in NULL", FF_ERR_NULL_POINTER, FF_CLAMP_PER_AXIS, NULL, 0.0, 1.0, cl);
    CL("u_out NULL", FF_ERR_NULL_POINTER, FF_CLAMP_PER_AXIS, u3, 0.0, 1.0, NULL);
    CL("u_in element NaN", FF_ERR_NOT_FINITE, FF_CLAMP_PER_AXIS, un3, 0.0, 1.0, cl);
    CL("u_min NaN", FF_ERR_NOT_FINITE, FF_CLAMP_NORM, u3, (double)NAN, 1.0, cl);
    CL("u_max +Inf", FF_ERR_NOT_FINITE, FF_CLAMP_NORM, u3, 0.0, (double)INFINITY, cl);
    CL("u_min < 0", FF_ERR_THRUST_LIMITS, FF_CLAMP_PER_AXIS, u3, -0.1, 1.0, cl);
    CL("u_min > u_max", FF_ERR_THRUST_LIMITS, FF_CLAMP_PER_AXIS, u3, 2.0, 1.0, cl);
    CL("mode not a FfClampMode", FF_ERR_BAD_MODE, (FfClampMode)2, u3, 0.0, 1.0, cl);
}

static void eo_rows(void)
{
    ff_real t3[3];
#define EP(input, want, o_, a, b, x0, xf, nodes)                                                      \
    ROW("ff_eo_plan", input, want, "plan zeroed (valid_marker 0)",                                  \
        ((void)memset(&ep, 0x55, sizeof ep), ff_eo_plan((o_), (a), (b), (x0), (xf), (nodes), &ep, &ew)), eo_zero(&ep))
    ROW("ff_eo_plan", "plan NULL", FF_ERR_NULL_POINTER, "-", ff_eo_plan(&orb, 0.0, 1.0, st6, st6, 64, NULL, &ew), 1);
    ROW("ff_eo_plan", "work NULL", FF_ERR_NULL_POINTER, "plan zeroed",
        ((void)memset(&ep, 0x55, sizeof ep), ff_eo_plan(&orb, 0.0, 1.0, st6, st6, 64, &ep, NULL)), eo_zero(&ep));
    EP("orbit NULL", FF_ERR_NULL_POINTER, NULL, 0.0, 1.0, st6, st6, 64);
    EP("xi0 NULL", FF_ERR_NULL_POINTER, &orb, 0.0, 1.0, NULL, st6, 64);
    EP("xif NULL", FF_ERR_NULL_POINTER, &orb, 0.0, 1.0, st6, NULL, 64);
    EP("orbit not initialised", FF_ERR_NOT_INITIALISED, &bad_orb, 0.0, 1.0, st6, st6, 64);
    EP("theta0 NaN", FF_ERR_NOT_FINITE, &orb, (double)NAN, 1.0, st6, st6, 64);
    EP("thetaf +Inf", FF_ERR_NOT_FINITE, &orb, 0.0, (double)INFINITY, st6, st6, 64);
    EP("xi0 element NaN", FF_ERR_NOT_FINITE, &orb, 0.0, 1.0, nan6, st6, 64);
    EP("xif element +Inf", FF_ERR_NOT_FINITE, &orb, 0.0, 1.0, st6, inf6, 64);
    EP("thetaf = theta0", FF_ERR_ANGLE_ORDER, &orb, 1.0, 1.0, st6, st6, 64);
    EP("thetaf < theta0", FF_ERR_ANGLE_ORDER, &orb, 1.0, 0.0, st6, st6, 64);
    EP("span < FF_EO_MIN_SPAN_RAD", FF_ERR_SPAN_RANGE, &orb, 1.0, 1.0 + (0.5 * FF_EO_MIN_SPAN_RAD), st6, st6, 64);
    EP("span > FF_MAX_SPAN_REV rev", FF_ERR_SPAN_RANGE, &orb, 0.0, (FF_MAX_SPAN_REV + 0.01) * TWO_PI, st6, st6, 64);
    EP("nodes 0", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, st6, st6, 0);
    EP("nodes not a multiple of FF_GL_ORDER", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, st6, st6, 33);
    EP("nodes > FF_MAX_NODES", FF_ERR_NODES_RANGE, &orb, 0.0, 1.0, st6, st6, FF_MAX_NODES + FF_GL_ORDER);
    EP("|theta| too large", FF_ERR_OUT_OF_RANGE, &orb, OOR_ANG, OOR_ANG + 1.0, st6, st6, 64);
    {
        /* limits of the planner's envelope (docs/envelope.md): e above FF_EO_MAX_ECC, and a
           condition estimate above FF_EO_COND_MAX (e = 0.98, one radian after apogee: 1.4e6
           whatever the states, measured by the envelope sweep) */
        static FfOrbit o995;
        static FfOrbit o98;
        (void)ff_orbit_init(&o995, 2.6e7, 0.995, 3.986004418e14);
        (void)ff_orbit_init(&o98, 2.6e7, 0.98, 3.986004418e14);
        EP("e > FF_EO_MAX_ECC (e = 0.995)", FF_ERR_ECC_RANGE, &o995, 0.0, 1.0, st6, st6, 64);
        ROW("ff_eo_plan", "cond_estimate > FF_EO_COND_MAX (e = 0.98, theta pi .. pi + 1)", FF_ERR_ILL_CONDITIONED,
            "plan zeroed but cond_estimate kept",
            ((void)memset(&ep, 0x55, sizeof ep), ff_eo_plan(&o98, TWO_PI / 2.0, (TWO_PI / 2.0) + 1.0, st6, st6, 64, &ep, &ew)),
            (ep.valid_marker == 0u) && (ep.cost_j == 0.0) && (ep.cond_estimate > FF_EO_COND_MAX) &&
                zero(ep.lambda0, 6) && zero(ep.thrust_coef, 6));
    }

#define ET(input, want, p, th)                                                                        \
    ROW("ff_eo_thrust", input, want, "thrust zeroed", (F6, ff_eo_thrust((p), (th), v6)), zero(v6, 3))
#define ES(input, want, p, th)                                                                        \
    ROW("ff_eo_state", input, want, "state zeroed", (F6, ff_eo_state((p), (th), v6)), zero(v6, 6))
    ROW("ff_eo_thrust", "output NULL", FF_ERR_NULL_POINTER, "-", ff_eo_thrust(&ep_ok, 0.5, NULL), 1);
    ET("plan NULL", FF_ERR_NULL_POINTER, NULL, 0.5);
    ET("plan never made (zeroed)", FF_ERR_NOT_INITIALISED, &ep, 0.5);
    ET("theta NaN", FF_ERR_NOT_FINITE, &ep_ok, (double)NAN);
    ET("theta < theta0", FF_ERR_OUT_OF_RANGE, &ep_ok, -0.1);
    ET("theta > thetaf", FF_ERR_OUT_OF_RANGE, &ep_ok, 1.1);
    ROW("ff_eo_state", "output NULL", FF_ERR_NULL_POINTER, "-", ff_eo_state(&ep_ok, 0.5, NULL), 1);
    ES("plan NULL", FF_ERR_NULL_POINTER, NULL, 0.5);
    ES("plan never made (zeroed)", FF_ERR_NOT_INITIALISED, &ep, 0.5);
    ES("theta +Inf", FF_ERR_NOT_FINITE, &ep_ok, (double)INFINITY);
    ES("theta < theta0", FF_ERR_OUT_OF_RANGE, &ep_ok, -0.1);
    ES("theta > thetaf", FF_ERR_OUT_OF_RANGE, &ep_ok, 1.1);
#define ED(input, want, p, nodes)                                                                     \
    ROW("ff_eo_delta_v", input, want, "delta_v 0", (R1, ff_eo_delta_v((p), (nodes), &r1)), r1 == 0.0)
    ROW("ff_eo_delta_v", "output NULL", FF_ERR_NULL_POINTER, "-", ff_eo_delta_v(&ep_ok, 64, NULL), 1);
    ED("plan NULL", FF_ERR_NULL_POINTER, NULL, 64);
    ED("plan never made (zeroed)", FF_ERR_NOT_INITIALISED, &ep, 64);
    ED("nodes 0", FF_ERR_NODES_RANGE, &ep_ok, 0);
    ED("nodes not a multiple of FF_GL_ORDER", FF_ERR_NODES_RANGE, &ep_ok, 20);
    (void)t3;
}

static void pmp_rows(void)
{
#define PP(input, want, setup)                                                                        \
    ROW("ff_pmp_plan", input, want, "plan zeroed, traj buffer zeroed", (pmp_reset(), (setup), plan_pb()), pmp_out_zero())
    ROW("ff_pmp_problem_init", "problem NULL", FF_ERR_NULL_POINTER, "-", ff_pmp_problem_init(NULL), 1);
    ROW("ff_pmp_avoidance_init", "avoid NULL", FF_ERR_NULL_POINTER, "-", ff_pmp_avoidance_init(NULL), 1);
    ROW("ff_pmp_avoidance_unit_weight", "output NULL", FF_ERR_NULL_POINTER, "-", ff_pmp_avoidance_unit_weight(&orb, NULL), 1);
    ROW("ff_pmp_avoidance_unit_weight", "orbit NULL", FF_ERR_NULL_POINTER, "delta0 0",
        (R1, ff_pmp_avoidance_unit_weight(NULL, &r1)), r1 == 0.0);
    ROW("ff_pmp_avoidance_unit_weight", "orbit not initialised", FF_ERR_NOT_INITIALISED, "delta0 0",
        (R1, ff_pmp_avoidance_unit_weight(&bad_orb, &r1)), r1 == 0.0);
    ROW("ff_pmp_plan", "plan NULL", FF_ERR_NULL_POINTER, "traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan(&orb, &pb, &pw, NULL, &outs)), zero(traj, 84));
    ROW("ff_pmp_plan", "orbit NULL", FF_ERR_NULL_POINTER, "plan zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan(NULL, &pb, &pw, &pp, &outs)), pmp_out_zero());
    ROW("ff_pmp_plan", "problem NULL", FF_ERR_NULL_POINTER, "plan zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan(&orb, NULL, &pw, &pp, &outs)), pmp_out_zero());
    ROW("ff_pmp_plan", "work NULL", FF_ERR_NULL_POINTER, "plan zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan(&orb, &pb, NULL, &pp, &outs)), pmp_out_zero());
    ROW("ff_pmp_plan", "orbit not initialised", FF_ERR_NOT_INITIALISED, "plan zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan(&bad_orb, &pb, &pw, &pp, &outs)), pmp_out_zero());
    PP("N = 0", FF_ERR_SPACECRAFT_RANGE, pb.num_spacecraft = 0);
    PP("N > FF_MAX_SPACECRAFT", FF_ERR_SPACECRAFT_RANGE, pb.num_spacecraft = FF_MAX_SPACECRAFT + 1);
    PP("steps < FF_PMP_MIN_STEPS", FF_ERR_STEPS_RANGE, pb.steps = 1);
    PP("steps > FF_MAX_STEPS", FF_ERR_STEPS_RANGE, pb.steps = FF_MAX_STEPS + 1);
    PP("discretization not a FfPmpDiscretization", FF_ERR_BAD_MODE, pb.discretization = (FfPmpDiscretization)2);
    PP("theta1 NaN", FF_ERR_NOT_FINITE, pb.theta1_rad = (double)NAN);
    PP("theta2 +Inf", FF_ERR_NOT_FINITE, pb.theta2_rad = (double)INFINITY);
    PP("initial state element NaN", FF_ERR_NOT_FINITE, pb.initial_lvlhd_dth[7] = (double)NAN);
    PP("target state element -Inf", FF_ERR_NOT_FINITE, pb.target_lvlhd_dth[3] = -(double)INFINITY);
    PP("mass NaN", FF_ERR_NOT_FINITE, pb.mass_kg[1] = (double)NAN);
    PP("u_max NaN", FF_ERR_NOT_FINITE, pb.u_max_n = (double)NAN);
    PP("|theta| too large", FF_ERR_OUT_OF_RANGE, (pb.theta1_rad = OOR_ANG, pb.theta2_rad = OOR_ANG + 1.0));
    PP("theta2 = theta1", FF_ERR_ANGLE_ORDER, pb.theta2_rad = pb.theta1_rad);
    PP("theta2 < theta1", FF_ERR_ANGLE_ORDER, pb.theta2_rad = pb.theta1_rad - 0.1);
    PP("span > FF_MAX_SPAN_REV rev", FF_ERR_SPAN_RANGE, pb.theta2_rad = pb.theta1_rad + ((FF_MAX_SPAN_REV + 0.01) * TWO_PI));
    PP("finite states so large that the result overflows (1e300 m)", FF_ERR_NOT_FINITE,
       (pb.initial_lvlhd_dth[0] = 1e300, pb.target_lvlhd_dth[0] = -1e300));
    PP("mass = 0", FF_ERR_MASS_RANGE, pb.mass_kg[0] = 0.0);
    PP("mass < 0", FF_ERR_MASS_RANGE, pb.mass_kg[1] = -1.0);
    PP("u_min < 0", FF_ERR_THRUST_LIMITS, pb.u_min_n = -1e-3);
    PP("u_min > u_max", FF_ERR_THRUST_LIMITS, (pb.u_min_n = 0.2, pb.u_max_n = 0.1));
#define PB(input, setup, nz)                                                                          \
    ROW("ff_pmp_plan", input, FF_ERR_BUFFER_SIZE,                                                   \
        "plan zeroed; buffer zeroed over its first min(capacity, max length) reals, rest untouched", \
        (pmp_reset(), (setup), plan_pb()), pmp_zero(&pp) && zero(traj, (nz)) && sent(traj + (nz), 84 - (nz)))
    PB("traj capacity < 6 N (n + 1)", outs.traj_capacity = 83, 83);
    PB("u capacity < 3 N n", (outs.u_lvlhd_mps2 = traj, outs.u_capacity = 5, outs.traj_lvlhd_dth = NULL), 5);
    PB("negative capacity", outs.traj_capacity = -1, 0);
    {
        /* a capacity above the largest possible output: zeroed over the maximum length only */
        static ff_real ubig[FF_PMP_CONTROL_MAX_LEN + 8];
        fill(ubig, FF_PMP_CONTROL_MAX_LEN + 8);
        ROW("ff_pmp_plan", "error with u capacity > FF_PMP_CONTROL_MAX_LEN", FF_ERR_SPACECRAFT_RANGE,
            "plan zeroed; u zeroed over FF_PMP_CONTROL_MAX_LEN reals, the rest untouched",
            (pmp_reset(), outs.traj_lvlhd_dth = NULL, outs.u_lvlhd_mps2 = ubig, outs.u_capacity = FF_PMP_CONTROL_MAX_LEN + 8,
             pb.num_spacecraft = 0, plan_pb()),
            pmp_zero(&pp) && zero(ubig, FF_PMP_CONTROL_MAX_LEN) && sent(ubig + FF_PMP_CONTROL_MAX_LEN, 8));
    }
    /* the longest plan (n = FF_MAX_STEPS): loop bounds at their compile-time limit */
    pmp_reset();
    pb.num_spacecraft = 1;
    pb.steps = FF_MAX_STEPS;
    FF_CHECK_STATUS(ff_pmp_plan(&orb, &pb, &pw, &pp, NULL), FF_OK);
    FF_CHECK(pp.miss_pos_m < 1e-6);
    /* and in euler mode, whose first pass has its own loop (first order: the planned miss is
       the linear model's round-off, not the discretization error) */
    pb.discretization = FF_PMP_EULER;
    FF_CHECK_STATUS(ff_pmp_plan(&orb, &pb, &pw, &pp, NULL), FF_OK);
    FF_CHECK(pp.miss_pos_m < 1e-6);
    pb.discretization = FF_PMP_EXACT;

#define PA(input, want, setup)                                                                        \
    ROW("ff_pmp_plan_avoid", input, want, "plan and report zeroed, traj buffer zeroed",             \
        (pmp_reset(), (setup), plan_av()), pmp_out_zero() && rep_zero(&rep))
    PA("(ff_pmp_plan's problem errors, e.g. N = 0)", FF_ERR_SPACECRAFT_RANGE, pb.num_spacecraft = 0);
    ROW("ff_pmp_plan_avoid", "avoid NULL", FF_ERR_NULL_POINTER, "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&orb, &pb, NULL, &pw, &aw, &pp, &rep, &outs)), pmp_out_zero() && rep_zero(&rep));
    ROW("ff_pmp_plan_avoid", "report NULL", FF_ERR_NULL_POINTER, "plan zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&orb, &pb, &av, &pw, &aw, &pp, NULL, &outs)), pmp_out_zero());
    ROW("ff_pmp_plan_avoid", "avoid_work NULL with a penalty mode", FF_ERR_NULL_POINTER,
        "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), av.mode = FF_PMP_AVOID_FIXED, ff_pmp_plan_avoid(&orb, &pb, &av, &pw, NULL, &pp, &rep, &outs)),
        pmp_out_zero() && rep_zero(&rep));
    PA("mode not a FfPmpAvoidMode", FF_ERR_BAD_MODE, av.mode = (FfPmpAvoidMode)4);
    PA("finite states so large that the result overflows (1e300 m, FIXED)", FF_ERR_NOT_FINITE,
       (av.mode = FF_PMP_AVOID_FIXED, av.delta0 = 1e-30, pb.initial_lvlhd_dth[0] = 1e300, pb.target_lvlhd_dth[0] = -1e300));
    ROW("ff_pmp_plan_avoid", "orbit NULL", FF_ERR_NULL_POINTER, "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(NULL, &pb, &av, &pw, &aw, &pp, &rep, &outs)), pmp_out_zero() && rep_zero(&rep));
    ROW("ff_pmp_plan_avoid", "problem NULL", FF_ERR_NULL_POINTER, "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&orb, NULL, &av, &pw, &aw, &pp, &rep, &outs)), pmp_out_zero() && rep_zero(&rep));
    ROW("ff_pmp_plan_avoid", "work NULL", FF_ERR_NULL_POINTER, "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&orb, &pb, &av, NULL, &aw, &pp, &rep, &outs)), pmp_out_zero() && rep_zero(&rep));
    ROW("ff_pmp_plan_avoid", "plan NULL", FF_ERR_NULL_POINTER, "report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&orb, &pb, &av, &pw, &aw, NULL, &rep, &outs)), rep_zero(&rep) && zero(traj, 84));
    ROW("ff_pmp_plan_avoid", "orbit not initialised", FF_ERR_NOT_INITIALISED, "plan and report zeroed, traj buffer zeroed",
        (pmp_reset(), ff_pmp_plan_avoid(&bad_orb, &pb, &av, &pw, &aw, &pp, &rep, &outs)), pmp_out_zero() && rep_zero(&rep));
    PA("relaxation NaN", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_FIXED, av.relaxation = (double)NAN));
    PA("tol_rel +Inf", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_FIXED, av.tol_rel = (double)INFINITY));
    PA("auto_growth NaN", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 1e-30, av.auto_growth = (double)NAN));
    PA("auto_fraction NaN", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 1e-30, av.auto_fraction = (double)NAN));
    PA("rho_min NaN", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_FIXED, av.rho_min_m = (double)NAN));
    PA("delta0 +Inf", FF_ERR_NOT_FINITE, (av.mode = FF_PMP_AVOID_FIXED, av.delta0 = (double)INFINITY));
    PA("rho_min = 0", FF_ERR_RHO_MIN_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.rho_min_m = 0.0));
    PA("delta0 < 0", FF_ERR_WEIGHT_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.delta0 = -1.0));
    PA("delta0 = 0 in AUTO", FF_ERR_WEIGHT_RANGE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 0.0));
    PA("relaxation = 0", FF_ERR_RELAXATION_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.relaxation = 0.0));
    PA("relaxation > 1", FF_ERR_RELAXATION_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.relaxation = 1.5));
    PA("max_iterations = 0", FF_ERR_ITERATIONS_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.max_iterations = 0));
    PA("max_iterations > FF_PMP_AVOID_MAX_ITER", FF_ERR_ITERATIONS_RANGE,
       (av.mode = FF_PMP_AVOID_FIXED, av.max_iterations = FF_PMP_AVOID_MAX_ITER + 1));
    PA("tol_rel = 0", FF_ERR_TOLERANCE_RANGE, (av.mode = FF_PMP_AVOID_FIXED, av.tol_rel = 0.0));
    PA("auto_growth = 1 (AUTO)", FF_ERR_CONTINUATION_RANGE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 1e-30, av.auto_growth = 1.0));
    PA("auto_fraction = 0 (AUTO)", FF_ERR_CONTINUATION_RANGE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 1e-30, av.auto_fraction = 0.0));
    PA("auto_fraction > 1 (AUTO)", FF_ERR_CONTINUATION_RANGE, (av.mode = FF_PMP_AVOID_AUTO, av.delta0 = 1e-30, av.auto_fraction = 1.5));
    PA("reference element NaN (REFERENCE)", FF_ERR_NOT_FINITE,
       (av.mode = FF_PMP_AVOID_REFERENCE, av.delta0 = 1e-30, aw.ref_pos_lvlhd_m[4] = (double)NAN));
    aw.ref_pos_lvlhd_m[4] = 0.0;
    PA("warm_start not 0 or 1", FF_ERR_BAD_MODE, (av.mode = FF_PMP_AVOID_FIXED, av.warm_start = 2));
    PA("reference element NaN (warm_start = 1, FIXED)", FF_ERR_NOT_FINITE,
       (av.mode = FF_PMP_AVOID_FIXED, av.warm_start = 1, aw.ref_pos_lvlhd_m[4] = (double)NAN));
    aw.ref_pos_lvlhd_m[4] = 0.0;
    /* ff_pmp_resample_reference: every error leaves the reference as it was */
#define RS(input, want, call)                                                                              ROW("ff_pmp_resample_reference", input, want, "reference untouched",                                      (fill(aw.ref_pos_lvlhd_m, 60), (call)), sent(aw.ref_pos_lvlhd_m, 60))
    RS("work NULL", FF_ERR_NULL_POINTER, ff_pmp_resample_reference(NULL, 2, 0.0, 16, 0.1, 16, 1.0));
    RS("theta_old NaN", FF_ERR_NOT_FINITE, ff_pmp_resample_reference(&aw, 2, (double)NAN, 16, 0.1, 16, 1.0));
    RS("theta2 +Inf", FF_ERR_NOT_FINITE, ff_pmp_resample_reference(&aw, 2, 0.0, 16, 0.1, 16, (double)INFINITY));
    RS("N = 0", FF_ERR_SPACECRAFT_RANGE, ff_pmp_resample_reference(&aw, 0, 0.0, 16, 0.1, 16, 1.0));
    RS("steps_old > FF_MAX_STEPS", FF_ERR_STEPS_RANGE, ff_pmp_resample_reference(&aw, 2, 0.0, FF_MAX_STEPS + 1, 0.1, 16, 1.0));
    RS("steps_new > steps_old", FF_ERR_STEPS_RANGE, ff_pmp_resample_reference(&aw, 2, 0.0, 16, 0.1, 17, 1.0));
    RS("steps_new < FF_PMP_MIN_STEPS", FF_ERR_STEPS_RANGE, ff_pmp_resample_reference(&aw, 2, 0.0, 16, 0.1, FF_PMP_MIN_STEPS - 1, 1.0));
    RS("theta_new < theta_old", FF_ERR_ANGLE_ORDER, ff_pmp_resample_reference(&aw, 2, 0.2, 16, 0.1, 16, 1.0));
    RS("theta2 <= theta_new", FF_ERR_ANGLE_ORDER, ff_pmp_resample_reference(&aw, 2, 0.0, 16, 1.0, 16, 1.0));
    ROW("ff_pmp_resample_reference", "reference element NaN", FF_ERR_NOT_FINITE, "reference untouched",
        (fill(aw.ref_pos_lvlhd_m, 60), aw.ref_pos_lvlhd_m[50] = (double)NAN,
         ff_pmp_resample_reference(&aw, 2, 0.0, 9, 0.1, 9, 1.0)),
        (aw.ref_pos_lvlhd_m[0] == (ff_real)FF_SENT) && isnan(aw.ref_pos_lvlhd_m[50]));
#undef RS
    (void)memset(aw.ref_pos_lvlhd_m, 0, sizeof(ff_real) * 60u);
    /* two spacecraft at the same position over the whole reference: coincident direction, no division by 0 */
    ROW("ff_pmp_plan_avoid", "two spacecraft coincident (REFERENCE, all nodes)", FF_OK,
        "plan valid and finite (coincident direction +x_D, FF_PMP_COINCIDENT_REL)",
        (pmp_reset(), (void)memset(aw.ref_pos_lvlhd_m, 0, sizeof(ff_real) * 7u * 2u * 3u), av.mode = FF_PMP_AVOID_REFERENCE,
         av.delta0 = 1e-24, av.rho_min_m = 100.0, plan_av()),
        (pp.valid_marker == FF_PMP_PLAN_VALID_MARKER) && isfinite(pp.cost_energy) && isfinite(traj[83]));
}

static void guidance_rows(void)
{
#define GI(input, want, setup)                                                                        \
    ROW("ff_guidance_init", input, want, "valid_marker 0, scalar state zeroed", (gc = gc_ok, (setup), gd_init()), gd_zero())
    ROW("ff_guidance_config_init", "config NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_config_init(NULL), 1);
    ROW("ff_guidance_init", "guidance NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_init(NULL, &orb, &gc_ok), 1);
    ROW("ff_guidance_init", "orbit NULL", FF_ERR_NULL_POINTER, "valid_marker 0, scalar state zeroed",
        (gd.valid_marker = 1u, ff_guidance_init(&gd, NULL, &gc_ok)), gd_zero());
    ROW("ff_guidance_init", "config NULL", FF_ERR_NULL_POINTER, "valid_marker 0, scalar state zeroed",
        (gd.valid_marker = 1u, ff_guidance_init(&gd, &orb, NULL)), gd_zero());
    ROW("ff_guidance_init", "orbit not initialised", FF_ERR_NOT_INITIALISED, "valid_marker 0, scalar state zeroed",
        (gd.valid_marker = 1u, ff_guidance_init(&gd, &bad_orb, &gc_ok)), gd_zero());
    GI("t1 NaN", FF_ERR_NOT_FINITE, gc.t1_s = (double)NAN);
    GI("target element +Inf", FF_ERR_NOT_FINITE, gc.target_lvlhd_dt[2] = (double)INFINITY);
    GI("replan period NaN", FF_ERR_NOT_FINITE, gc.replan_every_s = (double)NAN);
    GI("N = 0", FF_ERR_SPACECRAFT_RANGE, gc.num_spacecraft = 0);
    GI("N > FF_MAX_SPACECRAFT", FF_ERR_SPACECRAFT_RANGE, gc.num_spacecraft = FF_MAX_SPACECRAFT + 1);
    GI("steps < FF_GUIDANCE_MIN_STEPS", FF_ERR_STEPS_RANGE, gc.steps = FF_GUIDANCE_MIN_STEPS - 1);
    GI("steps > FF_MAX_STEPS", FF_ERR_STEPS_RANGE, gc.steps = FF_MAX_STEPS + 1);
    GI("discretization not a FfPmpDiscretization", FF_ERR_BAD_MODE, gc.discretization = (FfPmpDiscretization)3);
    GI("avoidance mode not a FfPmpAvoidMode", FF_ERR_BAD_MODE, gc.avoidance.mode = (FfPmpAvoidMode)9);
    GI("warm_start not 0 or 1", FF_ERR_BAD_MODE, gc.warm_start = 2);
    GI("avoidance.warm_start not 0 or 1", FF_ERR_BAD_MODE, gc.avoidance.warm_start = -1);
    GI("t2 = t1", FF_ERR_ANGLE_ORDER, gc.t2_s = gc.t1_s);
    GI("span > FF_MAX_SPAN_REV rev", FF_ERR_SPAN_RANGE, gc.t2_s = gc.t1_s + 1e9);
    GI("|theta(t)| too large", FF_ERR_OUT_OF_RANGE, (gc.t1_s = 1e13, gc.t2_s = 1e13 + 1000.0));
    GI("mass = 0", FF_ERR_MASS_RANGE, gc.mass_kg[0] = 0.0);
    GI("u_min > u_max", FF_ERR_THRUST_LIMITS, (gc.u_min_n = 1.0, gc.u_max_n = 0.5));
    GI("replan period = 0", FF_ERR_SCHEDULE_RANGE, gc.replan_every_s = 0.0);
    GI("final replan period < 0", FF_ERR_SCHEDULE_RANGE, gc.final_replan_every_s = -1.0);
    GI("final window < 0", FF_ERR_SCHEDULE_RANGE, gc.final_window_s = -1.0);
    GI("min replan window = 0", FF_ERR_SCHEDULE_RANGE, gc.min_replan_window_s = 0.0);
    GI("min replan window >= t2 - t1", FF_ERR_SCHEDULE_RANGE, gc.min_replan_window_s = gc.t2_s - gc.t1_s);
    GI("t2 NaN", FF_ERR_NOT_FINITE, gc.t2_s = (double)NAN);
    GI("mass NaN", FF_ERR_NOT_FINITE, gc.mass_kg[0] = (double)NAN);
    GI("u_min NaN", FF_ERR_NOT_FINITE, gc.u_min_n = (double)NAN);
    GI("u_max -Inf", FF_ERR_NOT_FINITE, gc.u_max_n = -(double)INFINITY);
    GI("final replan period NaN", FF_ERR_NOT_FINITE, gc.final_replan_every_s = (double)NAN);
    GI("final window +Inf", FF_ERR_NOT_FINITE, gc.final_window_s = (double)INFINITY);
    GI("min replan window NaN", FF_ERR_NOT_FINITE, gc.min_replan_window_s = (double)NAN);
    GI("u_min < 0", FF_ERR_THRUST_LIMITS, gc.u_min_n = -0.1);
    GI("mass < 0 (second spacecraft)", FF_ERR_MASS_RANGE, (gc.num_spacecraft = 2, gc.mass_kg[1] = -1.0));
#define GA(input, want, setup) GI(input, want, (gc.avoidance.mode = FF_PMP_AVOID_FIXED, gc.avoidance.delta0 = 1e-30, (setup)))
    GA("avoidance rho_min NaN (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.rho_min_m = (double)NAN);
    GA("avoidance delta0 NaN (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.delta0 = (double)NAN);
    GA("avoidance relaxation NaN (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.relaxation = (double)NAN);
    GA("avoidance tol_rel NaN (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.tol_rel = (double)NAN);
    GA("avoidance auto_growth NaN (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.auto_growth = (double)NAN);
    GA("avoidance auto_fraction Inf (FIXED)", FF_ERR_NOT_FINITE, gc.avoidance.auto_fraction = (double)INFINITY);
    GA("avoidance delta0 < 0 (FIXED)", FF_ERR_WEIGHT_RANGE, gc.avoidance.delta0 = -1.0);
    GA("avoidance delta0 = 0 (AUTO)", FF_ERR_WEIGHT_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_AUTO, gc.avoidance.delta0 = 0.0));
    GA("avoidance relaxation = 0 (FIXED)", FF_ERR_RELAXATION_RANGE, gc.avoidance.relaxation = 0.0);
    GA("avoidance max_iterations = 0 (FIXED)", FF_ERR_ITERATIONS_RANGE, gc.avoidance.max_iterations = 0);
    GA("avoidance max_iterations > FF_PMP_AVOID_MAX_ITER", FF_ERR_ITERATIONS_RANGE,
       gc.avoidance.max_iterations = FF_PMP_AVOID_MAX_ITER + 1);
    GA("avoidance tol_rel = 0 (FIXED)", FF_ERR_TOLERANCE_RANGE, gc.avoidance.tol_rel = 0.0);
    GA("avoidance auto_growth = 1 (AUTO)", FF_ERR_CONTINUATION_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_AUTO, gc.avoidance.auto_growth = 1.0));
    GA("avoidance auto_fraction = 0 (AUTO)", FF_ERR_CONTINUATION_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_AUTO, gc.avoidance.auto_fraction = 0.0));
    GA("avoidance auto_fraction > 1 (AUTO)", FF_ERR_CONTINUATION_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_AUTO, gc.avoidance.auto_fraction = 1.5));
    GI("avoidance rho_min = 0 (FIXED)", FF_ERR_RHO_MIN_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_FIXED, gc.avoidance.rho_min_m = 0.0));
    GI("avoidance relaxation > 1 (FIXED)", FF_ERR_RELAXATION_RANGE, (gc.avoidance.mode = FF_PMP_AVOID_FIXED, gc.avoidance.relaxation = 2.0));

    /* valid variants (not table rows): the branches that accept them */
    gc = gc_ok;
    gc.discretization = FF_PMP_EULER;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &orb, &gc), FF_OK);
    gc = gc_ok;
    gc.avoidance.mode = FF_PMP_AVOID_AUTO;
    gc.avoidance.delta0 = 1e-30;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &orb, &gc), FF_OK);
    gc = gc_ok;
    gc.final_window_s = 2.0 * (gc.t2_s - gc.t1_s); /* the fine grid starts before t1: clipped to t1 */
    FF_CHECK_STATUS(ff_guidance_init(&gd, &orb, &gc), FF_OK);
    FF_CHECK_STATUS(ff_guidance_next_replan_s(&gd, gc.t1_s, &r1), FF_OK);
    FF_CHECK_NEAR(r1, gc.t1_s + gc.final_replan_every_s, 1e-6);

    /* every spacecraft slot used (N = FF_MAX_SPACECRAFT): loop bounds at their compile-time limit */
    gc = gc_ok;
    gc.num_spacecraft = FF_MAX_SPACECRAFT;
    gc.steps = FF_GUIDANCE_MIN_STEPS;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &orb, &gc), FF_OK);
    FF_CHECK_STATUS(ff_guidance_step_lvlhd_dt(&gd, gc.t1_s, gstates, cmd, &i1), FF_OK);
    FF_CHECK(i1 == 1);
    gc.target_lvlhd_dt[(FF_MAX_SPACECRAFT * FF_STATE_DIM) - 1] = (double)NAN;
    ROW("ff_guidance_init", "target element NaN (last slot, N = FF_MAX_SPACECRAFT)", FF_ERR_NOT_FINITE,
        "valid_marker 0, scalar state zeroed", gd_init(), gd_zero());
    gc.target_lvlhd_dt[(FF_MAX_SPACECRAFT * FF_STATE_DIM) - 1] = 0.0;
    gc.mass_kg[FF_MAX_SPACECRAFT - 1] = 0.0;
    ROW("ff_guidance_init", "mass = 0 (last slot, N = FF_MAX_SPACECRAFT)", FF_ERR_MASS_RANGE,
        "valid_marker 0, scalar state zeroed", gd_init(), gd_zero());

    /* a valid object without a plan */
    gc = gc_ok;
    FF_CHECK_STATUS(ff_guidance_init(&gd, &orb, &gc), FF_OK);
#define GC(input, want, g_, t)                                                                        \
    ROW("ff_guidance_command_lvlhd", input, want, "command zeroed",                                 \
        (fill(cmd, FF_GUIDANCE_CMD_LEN), ff_guidance_command_lvlhd((g_), (t), cmd)), zero(cmd, FF_GUIDANCE_CMD_LEN))
    ROW("ff_guidance_command_lvlhd", "command NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_command_lvlhd(&gd, gc.t1_s, NULL), 1);
    GC("guidance NULL", FF_ERR_NULL_POINTER, NULL, gc.t1_s);
    GC("no plan yet", FF_ERR_NOT_INITIALISED, &gd, gc.t1_s);
#define GS(input, want, g_, t, s)                                                                     \
    ROW("ff_guidance_step_lvlhd_dt", input, want, "command zeroed, replanned 0",                    \
        (fill(cmd, FF_GUIDANCE_CMD_LEN), i1 = 7, ff_guidance_step_lvlhd_dt((g_), (t), (s), cmd, &i1)), \
        zero(cmd, FF_GUIDANCE_CMD_LEN) && (i1 == 0))
    ROW("ff_guidance_step_lvlhd_dt", "command NULL", FF_ERR_NULL_POINTER, "replanned 0",
        (i1 = 7, ff_guidance_step_lvlhd_dt(&gd, gc.t1_s, gstates, NULL, &i1)), i1 == 0);
    GS("guidance NULL", FF_ERR_NULL_POINTER, NULL, gc.t1_s, gstates);
    GS("states NULL (replan due)", FF_ERR_NULL_POINTER, &gd, gc.t1_s, NULL);
    GS("t NaN", FF_ERR_NOT_FINITE, &gd, (double)NAN, gstates);
    GS("t < t1", FF_ERR_OUT_OF_RANGE, &gd, gc.t1_s - 1.0, gstates);
    gstates[3] = (double)NAN;
    GS("state element NaN (replan due)", FF_ERR_NOT_FINITE, &gd, gc.t1_s, gstates);
    gstates[3] = 0.0;
#define GR(input, want, g_, t, s)                                                                     \
    ROW("ff_guidance_replan_lvlhd_dt", input, want, "stored plan unchanged (have_plan 0 here), failed_replans + 1", \
        (i1 = gd.failed_replans, ff_guidance_replan_lvlhd_dt((g_), (t), (s))),                      \
        ((g_) == NULL) || ((gd.have_plan == 0) && (gd.failed_replans == i1 + 1)))
    GR("guidance NULL", FF_ERR_NULL_POINTER, NULL, gc.t1_s, gstates);
    GR("states NULL", FF_ERR_NULL_POINTER, &gd, gc.t1_s, NULL);
    GR("t NaN", FF_ERR_NOT_FINITE, &gd, (double)NAN, gstates);
    GR("t < t1", FF_ERR_OUT_OF_RANGE, &gd, gc.t1_s - 1.0, gstates);
    GR("t > t2 - min_replan_window_s", FF_ERR_OUT_OF_RANGE, &gd, gc.t2_s - (0.5 * gc.min_replan_window_s), gstates);
#define GN(input, want, g_, t)                                                                        \
    ROW("ff_guidance_next_replan_s", input, want, "next 0", (R1, ff_guidance_next_replan_s((g_), (t), &r1)), r1 == 0.0)
    ROW("ff_guidance_next_replan_s", "output NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_next_replan_s(&gd, gc.t1_s, NULL), 1);
    GN("guidance NULL", FF_ERR_NULL_POINTER, NULL, gc.t1_s);
    GN("t NaN", FF_ERR_NOT_FINITE, &gd, (double)NAN);
    /* with a plan: the command before the plan's start */
    FF_CHECK_STATUS(ff_guidance_replan_lvlhd_dt(&gd, gc.t1_s + 100.0, gstates), FF_OK);
    GC("t before the stored plan's start", FF_ERR_OUT_OF_RANGE, &gd, gc.t1_s + 50.0);
    GC("t NaN", FF_ERR_NOT_FINITE, &gd, (double)NAN);
    GS("t before the stored plan's start", FF_ERR_OUT_OF_RANGE, &gd, gc.t1_s + 50.0, gstates);
    gstates[0] = 1e300;
    ROW("ff_guidance_replan_lvlhd_dt", "finite states so large that the plan overflows (planner error)", FF_ERR_NOT_FINITE,
        "stored plan discarded (have_plan 0), failed_replans + 1",
        (i1 = gd.failed_replans, ff_guidance_replan_lvlhd_dt(&gd, gc.t1_s + 200.0, gstates)),
        (gd.have_plan == 0) && (gd.failed_replans == i1 + 1));
    gstates[0] = 0.0;
    GC("no plan after a failed replan", FF_ERR_NOT_INITIALISED, &gd, gc.t1_s + 300.0);
    /* a destroyed object */
    gd.valid_marker = 0u;
    GC("guidance not initialised (marker cleared)", FF_ERR_NOT_INITIALISED, &gd, gc.t1_s + 200.0);
    GN("guidance not initialised (marker cleared)", FF_ERR_NOT_INITIALISED, &gd, gc.t1_s);
    GS("guidance not initialised (marker cleared)", FF_ERR_NOT_INITIALISED, &gd, gc.t1_s + 200.0, gstates);
    ROW("ff_guidance_replan_lvlhd_dt", "guidance not initialised (marker cleared)", FF_ERR_NOT_INITIALISED, "-",
        ff_guidance_replan_lvlhd_dt(&gd, gc.t1_s + 200.0, gstates), 1);
}

/** The two exported guidance rules (pure functions: no object). */
static void guidance_rule_rows(void)
{
    const double inf = (double)INFINITY;
    const double nan = (double)NAN;
#define GD(input, want, hp, t, nx, t2, w)                                                          \
    ROW("ff_guidance_replan_due", input, want, "due 0", (i1 = 7, ff_guidance_replan_due((hp), (t), (nx), (t2), (w), &i1)), i1 == 0)
    ROW("ff_guidance_replan_due", "due NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_replan_due(1, 0.0, 0.0, 10.0, 1.0, NULL), 1);
    GD("have_plan not 0 or 1", FF_ERR_BAD_MODE, 2, 0.0, 0.0, 10.0, 1.0);
    GD("t NaN", FF_ERR_NOT_FINITE, 1, nan, 0.0, 10.0, 1.0);
    GD("next_replan +Inf", FF_ERR_NOT_FINITE, 1, 0.0, inf, 10.0, 1.0);
    GD("t2 -Inf", FF_ERR_NOT_FINITE, 1, 0.0, 0.0, -inf, 1.0);
    GD("min_replan_window NaN", FF_ERR_NOT_FINITE, 1, 0.0, 0.0, 10.0, nan);
#define GT(input, want, n, th1, th2, th)                                                           \
    ROW("ff_guidance_replan_steps", input, want, "replan_steps 0", (i1 = 7, ff_guidance_replan_steps((n), (th1), (th2), (th), &i1)), i1 == 0)
    ROW("ff_guidance_replan_steps", "replan_steps NULL", FF_ERR_NULL_POINTER, "-", ff_guidance_replan_steps(64, 0.0, 1.0, 0.5, NULL), 1);
    GT("steps < FF_GUIDANCE_MIN_STEPS", FF_ERR_STEPS_RANGE, FF_GUIDANCE_MIN_STEPS - 1, 0.0, 1.0, 0.5);
    GT("steps > FF_MAX_STEPS", FF_ERR_STEPS_RANGE, FF_MAX_STEPS + 1, 0.0, 1.0, 0.5);
    GT("theta NaN", FF_ERR_NOT_FINITE, 64, 0.0, 1.0, nan);
    GT("theta1 -Inf", FF_ERR_NOT_FINITE, 64, -inf, 1.0, 0.5);
    GT("|theta2| too large", FF_ERR_OUT_OF_RANGE, 64, 0.0, OOR_ANG, 0.5);
    GT("theta2 = theta1", FF_ERR_ANGLE_ORDER, 64, 1.0, 1.0, 1.0);
    GT("theta < theta1", FF_ERR_OUT_OF_RANGE, 64, 0.0, 1.0, -0.1);
    GT("theta > theta2", FF_ERR_OUT_OF_RANGE, 64, 0.0, 1.0, 1.1);
#undef GD
#undef GT
}

int main(int argc, char **argv)
{
    int i;
    markdown = ((argc > 1) && (strcmp(argv[1], "--markdown") == 0)) ? 1 : 0;
    (void)memset(&bad_orb, 0, sizeof bad_orb);
    FF_CHECK_STATUS(ff_orbit_init(&orb, 2.66241e7, 0.7304, 3.986004418e14), FF_OK);
    FF_CHECK_STATUS(ff_eo_plan(&orb, 0.0, 1.0, st6, st6, FF_DEFAULT_NODES, &ep_ok, &ew), FF_OK);
    (void)memset(&ep, 0, sizeof ep);
    FF_CHECK_STATUS(ff_pmp_problem_init(&pb_ok), FF_OK);
    FF_CHECK_STATUS(ff_pmp_avoidance_init(&av_ok), FF_OK);
    pb_ok.num_spacecraft = 2;
    pb_ok.steps = 6;
    pb_ok.theta1_rad = 0.5;
    pb_ok.theta2_rad = 1.5;
    for (i = 0; i < 12; i++) {
        pb_ok.initial_lvlhd_dth[i] = (ff_real)(10.0 * (double)(i + 1));
        pb_ok.target_lvlhd_dth[i] = (ff_real)(-5.0 * (double)(i + 1));
    }
    pb_ok.u_max_n = 1.0;
    FF_CHECK_STATUS(ff_guidance_config_init(&gc_ok), FF_OK);
    gc_ok.t1_s = 14416.94;
    gc_ok.t2_s = 28816.94;
    gc_ok.steps = 64;
    gc_ok.num_spacecraft = 1;
    gc_ok.u_max_n = 1.0;
    if (markdown != 0) {
        (void)printf("| Function | Invalid input | Status | Outputs after the error |\n|---|---|---|---|\n");
    }
    orbit_rows();
    th_rows();
    linsolve_clamp_rows();
    eo_rows();
    pmp_rows();
    guidance_rows();
    guidance_rule_rows();
    if (markdown != 0) {
        (void)printf("\n%d rows\n", rows);
    }
    FF_TEST_END();
}
