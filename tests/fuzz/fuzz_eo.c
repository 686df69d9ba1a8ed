/**
 * @file fuzz_eo.c
 * @brief libFuzzer harness: ff_eo_plan, then ff_eo_thrust, ff_eo_state, ff_eo_delta_v on the plan
 *        (and on a never-planned one).
 * Invariants: plan FF_OK -> cost_j, cond_estimate, lambda0, thrust_coef, miss_rel finite,
 * cost_j >= 0, cond_estimate <= FF_EO_COND_MAX, miss_rel <= FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR
 * cond_estimate eps (ff_eo.h); error -> valid_marker 0 (cond_estimate kept only with
 * FF_ERR_ILL_CONDITIONED). Boundary conditions: ff_eo_state(theta0) = xi0 and
 * ff_eo_state(thetaf) = xif, and the two halves of eq. (32) meet at the split
 * (the states at the last theta of the first half and the next double), to the accuracy
 * ff_eo.h states:
 *  - where ff_eo_state() promises round-off-level accuracy (e <= 0.9, arcs up to 3 revolutions,
 *    at least the validated FF_DEFAULT_NODES nodes per revolution: "within 4e-12 of the
 *    trajectory's position and velocity scales", "the two halves meet at the split to the same
 *    level"; with 16 nodes docs/quadrature.md measures quadrature errors up to 1e-9 at e = 0.9),
 *    the ends and the split each to
 *        tol = 1e4 eps (max(1, cond_estimate) + 1 / span) (1 + revolutions) L
 *              + 16 eps max|theta| ((1 + e) / (1 - e))^2 L,
 *    L = max(|r|, |v| / theta_dot_min) over xi0, xif and the state at the split (the
 *    trajectory's scale) for positions, L theta_dot_max for velocities (theta_dot at apogee
 *    and perigee): the rounding of the plan's coefficients is about cond_estimate eps, plus
 *    eps / span [rad] from the slope columns of the local basis that cond_estimate cannot see,
 *    carried by the free motion of 1 + revs revolutions (1e4: 4e-12 is ~2e4 eps; the factor
 *    leaves a margin over the largest error seen there); the second term is the rounding of
 *    the unwrapped angles themselves (eps |theta|, 3e-11 at theta = 1.3e5 rad, where the
 *    fuzzer met it), amplified up to the perigee/apogee rate ratio;
 *  - elsewhere (0.9 < e <= FF_EO_MAX_ECC, longer arcs, fewer nodes) ff_eo.h bounds only the ends, by
 *    ff_eo_plan()'s self-check (FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR cond eps) times S_r for
 *    positions and S_v for velocities, the scales of ff_eo.h (max |r|, |v| over xi0, xif and
 *    the state at the split, with floors S_r >= S_v / theta_dot_max, S_v >= S_r theta_dot_min):
 *    the ends are checked to that; the split is not (disagreements up to 3.4e-8 S were seen
 *    there with 16 and 48 nodes: quadrature error, tests/fuzz/crashes/README.md).
 * Not checked when L < 1e-200 m (subnormal intermediate products; physically meaningless).
 */
#include "fuzz_common.h"

static FfEoPlan plan;
static FfEoWork work;

/*
 * Open findings (tests/fuzz/crashes/README.md, tests/fuzz/open_findings.txt): on inputs with no
 * physical meaning -- an orbit below 1 km (a = pi m, 125.7 m: fuzz specials) or a state
 * component above 1e100 m -- ff_eo_state and ff_eo_delta_v can return FF_OK with +-Inf, and
 * ff_eo_plan FF_OK with a (tiny) negative cost_j. A failure on such an input is flagged
 * "FUZZ KNOWN OPEN" (the invariants are unchanged), so that
 * `scripts/fuzz.sh --expect-open` can tell it from a failure on any other input.
 */
static int fz_eo_extreme = 0;

static int fz_all_finite(const ff_real *x, int n)
{
    int i;
    int ok = 1;
    for (i = 0; i < n; i++) {
        ok = isfinite((double)x[i]) ? ok : 0;
    }
    return ok;
}

static void fz_eo_flag_open(const char *what)
{
    if (fz_eo_extreme != 0) {
        (void)fprintf(stderr, "FUZZ KNOWN OPEN: %s on an extreme input (a %.3g m < 1e3 m or a state above 1e100 m)\n",
                      what, (double)plan.orbit.sma_m);
    }
}

static void check_state(const char *what, const ff_real *got, const ff_real *want, double tol_r,
                        double tol_v)
{
    int i;
    for (i = 0; i < FF_STATE_DIM; i++) {
        const double tol = (i < 3) ? tol_r : tol_v;
        if (fabs((double)got[i] - (double)want[i]) > tol) {
            fz_eo_flag_open(what);
            FZ_FAIL("%s: component %d = %.17g, want %.17g (tol %.3g, cond %.3g, span %.17g, e %.17g)",
                    what, i, (double)got[i], (double)want[i], tol, (double)plan.cond_estimate,
                    (double)(plan.thetaf_rad - plan.theta0_rad), (double)plan.orbit.ecc);
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    FfOrbit orbit;
    ff_real xi0[FF_STATE_DIM];
    ff_real xif[FF_STATE_DIM];
    ff_real s[FF_STATE_DIM];
    ff_real t3[3];
    ff_real dv = (ff_real)1;
    FfStatus st;
    int i;
    const FfStatus ost = fz_orbit(&c, &orbit);
    const double th0 = fz_real(&c, -10.0, 10.0);
    const double span = fz_real(&c, 1e-6, 6.0 * 6.283185307179586);
    const int nodes_sel = (int)(fz_byte(&c) % 4u);
    const int nodes = (nodes_sel == 0) ? fz_int(&c, 0, 200) : (16 * nodes_sel);
    const double pos_scale = fz_real(&c, 1.0, 1e5);
    const double at = fz_real(&c, 0.0, 1.0);
    for (i = 0; i < FF_STATE_DIM; i++) {
        const double sc = (i < 3) ? pos_scale : (pos_scale * 1e-3);
        xi0[i] = (ff_real)(fz_real(&c, -1.0, 1.0) * sc);
        xif[i] = (ff_real)(fz_real(&c, -1.0, 1.0) * sc);
    }
    fz_check_status("ff_orbit_init", ost);
    fz_eo_extreme = (((ost == FF_OK) && ((double)orbit.sma_m < 1e3)) ||
                     (fz_max_abs(xi0, FF_STATE_DIM) > 1e100) || (fz_max_abs(xif, FF_STATE_DIM) > 1e100))
                        ? 1
                        : 0;

    /* never planned (zeroed) plan */
    (void)memset(&plan, 0, sizeof plan);
    st = ff_eo_thrust(&plan, (ff_real)th0, t3);
    fz_emit_status("ff_eo_thrust (zeroed plan)", st);
    fz_emit_reals("ff_eo_thrust (zeroed plan)", t3, 3u);
    if (st != FF_ERR_NOT_INITIALISED) {
        FZ_FAIL("ff_eo_thrust on a zeroed plan returned %d", (int)st);
    }

    st = ff_eo_plan(&orbit, (ff_real)th0, (ff_real)(th0 + span), xi0, xif, nodes, &plan, &work);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "orbit a %.17g e %.17g mu %.17g (status %d); theta0 %.17g thetaf %.17g nodes %d\n",
                      (double)orbit.sma_m, (double)orbit.ecc, (double)orbit.mu_m3s2, (int)ost, th0, th0 + span, nodes);
        fz_print_reals("xi0", xi0, FF_STATE_DIM);
        fz_print_reals("xif", xif, FF_STATE_DIM);
        (void)fprintf(stderr, "ff_eo_plan status %d cost_j %.17g cond %.17g basis %d\n", (int)st, (double)plan.cost_j,
                      (double)plan.cond_estimate, plan.basis_kind);
        fz_print_reals("lambda0", plan.lambda0, FF_STATE_DIM);
        fz_print_reals("mu_local", plan.mu_local, FF_STATE_DIM);
    }
    fz_check_status("ff_eo_plan", st);
    fz_emit_eo_plan("ff_eo_plan", &plan);
    if (st != FF_OK) {
        if (plan.valid_marker != 0u) {
            FZ_FAIL("ff_eo_plan error %d left valid_marker set", (int)st);
        }
        if ((st != FF_ERR_ILL_CONDITIONED) && (plan.cost_j != (ff_real)0)) {
            FZ_FAIL("ff_eo_plan error %d: cost_j not zeroed", (int)st);
        }
        st = ff_eo_state(&plan, (ff_real)th0, s);
        fz_check_outputs("ff_eo_state (failed plan)", st, s, FF_STATE_DIM);
        if (st == FF_OK) {
            FZ_FAIL("ff_eo_state accepted a failed plan");
        }
        return 0;
    }
    fz_check_finite("ff_eo_plan lambda0", plan.lambda0, FF_STATE_DIM);
    fz_check_finite("ff_eo_plan thrust_coef", plan.thrust_coef, FF_STATE_DIM);
    fz_check_finite("ff_eo_plan cost_j", &plan.cost_j, 1u);
    fz_check_finite("ff_eo_plan cond", &plan.cond_estimate, 1u);
    fz_check_finite("ff_eo_plan miss_rel", &plan.miss_rel, 1u);
    if ((plan.cost_j < (ff_real)0) && ((double)plan.cond_estimate <= FF_EO_COND_MAX) &&
        ((double)plan.miss_rel <=
         (FF_EO_MISS_REL + (FF_EO_MISS_COND_FACTOR * (double)plan.cond_estimate * DBL_EPSILON)))) {
        fz_eo_flag_open("ff_eo_plan cost_j < 0");
    }
    if ((plan.cost_j < (ff_real)0) || ((double)plan.cond_estimate > FF_EO_COND_MAX) ||
        ((double)plan.miss_rel >
         (FF_EO_MISS_REL + (FF_EO_MISS_COND_FACTOR * (double)plan.cond_estimate * DBL_EPSILON)))) {
        FZ_FAIL("ff_eo_plan: cost_j %.17g, cond %.17g, miss_rel %.3g", (double)plan.cost_j,
                (double)plan.cond_estimate, (double)plan.miss_rel);
    }
    {
        const double e = (double)plan.orbit.ecc;
        const double n = (double)plan.orbit.n_rad_s;
        const double thd_min = n * (1.0 - e) * (1.0 - e) / pow(1.0 - (e * e), 1.5);
        const double thd_max = n * (1.0 + e) * (1.0 + e) / pow(1.0 - (e * e), 1.5);
        const double revs = (double)(plan.thetaf_rad - plan.theta0_rad) / 6.283185307179586;
        double L = 0.0;
        double tol_r;
        double tol_v;
        double e_split;
        int check_split;
        int have_split;
        ff_real th_lo = (ff_real)0;
        ff_real th_hi = (ff_real)0;
        ff_real e_anom = (ff_real)0;
        ff_real s2[FF_STATE_DIM];
        for (i = 0; i < 3; i++) {
            L = fmax(L, fmax(fabs((double)xi0[i]), fabs((double)xif[i])));
            L = fmax(L, fmax(fabs((double)xi0[i + 3]), fabs((double)xif[i + 3])) / thd_min);
        }
        /* the split of ff_eo_state (E = (E0 + Ef) / 2): th_lo the last theta of the first
           half, th_hi the next double */
        e_split = (double)plan.ecc_anom0_rad + (0.5 * (double)(plan.ecc_anomf_rad - plan.ecc_anom0_rad));
        have_split = (ff_eccentric_to_true(plan.orbit.ecc, (ff_real)e_split, &th_lo) == FF_OK) ? 1 : 0;
        if (have_split != 0) {
            int k;
            th_lo = (ff_real)fmax((double)plan.theta0_rad, fmin((double)plan.thetaf_rad, (double)th_lo));
            for (k = 0; k < 8; k++) {
                if ((ff_true_to_eccentric(plan.orbit.ecc, th_lo, &e_anom) == FF_OK) &&
                    ((double)e_anom > e_split) && (th_lo > plan.theta0_rad)) {
                    th_lo = (ff_real)nextafter((double)th_lo, -(double)INFINITY);
                }
            }
            th_hi = (ff_real)nextafter((double)th_lo, (double)INFINITY);
            for (k = 0; k < 16; k++) {
                if ((ff_true_to_eccentric(plan.orbit.ecc, th_hi, &e_anom) == FF_OK) &&
                    ((double)e_anom <= e_split) && (th_hi < plan.thetaf_rad)) {
                    th_hi = (ff_real)nextafter((double)th_hi, (double)INFINITY);
                }
            }
            fz_emit_real("split theta_lo", th_lo);
            fz_emit_real("split theta_hi", th_hi);
            have_split = ((ff_eo_state(&plan, th_lo, s) == FF_OK) && (ff_eo_state(&plan, th_hi, s2) == FF_OK)) ? 1 : 0;
            fz_emit_int("ff_eo_state at the split: both FF_OK", (long)have_split);
        }
        if (have_split != 0) {
            fz_emit_reals("ff_eo_state(theta_lo)", s, FF_STATE_DIM);
            fz_emit_reals("ff_eo_state(theta_hi)", s2, FF_STATE_DIM);
            fz_check_finite("ff_eo_state split", s, FF_STATE_DIM);
            fz_check_finite("ff_eo_state split", s2, FF_STATE_DIM);
        }
        if (have_split != 0) {
            for (i = 0; i < 3; i++) {
                L = fmax(L, fmax(fabs((double)s[i]), fabs((double)s[i + 3]) / thd_min));
            }
        }
        if ((e <= 0.9) && (revs <= 3.0) && (plan.nodes >= FF_DEFAULT_NODES)) {
            const double th_abs = fmax(fabs((double)plan.theta0_rad), fabs((double)plan.thetaf_rad));
            const double rate_ratio = ((1.0 + e) * (1.0 + e)) / ((1.0 - e) * (1.0 - e));
            tol_r = (1e4 * DBL_EPSILON *
                     (fmax(1.0, (double)plan.cond_estimate) + (1.0 / (double)(plan.thetaf_rad - plan.theta0_rad))) *
                     (1.0 + revs) * L) +
                    (16.0 * DBL_EPSILON * th_abs * rate_ratio * L);
            tol_v = tol_r * thd_max;
            check_split = 1;
        } else {
            const double bound = FF_EO_MISS_REL + (FF_EO_MISS_COND_FACTOR * (double)plan.cond_estimate * DBL_EPSILON);
            double s_r = 0.0;
            double s_v = 0.0;
            for (i = 0; i < 3; i++) {
                s_r = fmax(s_r, fmax(fabs((double)xi0[i]), fabs((double)xif[i])));
                s_v = fmax(s_v, fmax(fabs((double)xi0[i + 3]), fabs((double)xif[i + 3])));
                if (have_split != 0) {
                    s_r = fmax(s_r, fabs((double)s[i]));
                    s_v = fmax(s_v, fabs((double)s[i + 3]));
                }
            }
            s_r = fmax(s_r, s_v / thd_max);
            s_v = fmax(s_v, s_r * thd_min);
            tol_r = bound * s_r;
            tol_v = bound * s_v;
            check_split = 0; /* no documented bound for the split there */
        }
        if (L < 1e-200) {
            /* states below ~1e-200 m: the plan's intermediate products (scaled by Gamma^-3,
               rho^-3, ...) become subnormal and lose relative precision; physically
               meaningless, so the boundary check is skipped (the finiteness checks remain) */
            tol_r = (double)INFINITY;
            tol_v = (double)INFINITY;
        }
        if ((have_split != 0) && (check_split != 0)) {
            check_state("ff_eo_state halves at the split", s, s2, tol_r, tol_v);
        }
        st = ff_eo_state(&plan, plan.theta0_rad, s);
        fz_check_outputs("ff_eo_state(theta0)", st, s, FF_STATE_DIM);
        if (st == FF_OK) {
            check_state("ff_eo_state(theta0) vs xi0", s, xi0, tol_r, tol_v);
        }
        st = ff_eo_state(&plan, plan.thetaf_rad, s);
        fz_check_outputs("ff_eo_state(thetaf)", st, s, FF_STATE_DIM);
        if (st == FF_OK) {
            check_state("ff_eo_state(thetaf) vs xif", s, xif, tol_r, tol_v);
        }
    }
    {
        const ff_real th = (ff_real)((double)plan.theta0_rad + (at * (double)(plan.thetaf_rad - plan.theta0_rad)));
        st = ff_eo_thrust(&plan, th, t3);
        fz_check_outputs("ff_eo_thrust", st, t3, 3u);
        st = ff_eo_state(&plan, th, s);
        if ((st == FF_OK) && (fz_all_finite(s, FF_STATE_DIM) == 0)) {
            fz_eo_flag_open("ff_eo_state non-finite");
        }
        fz_check_outputs("ff_eo_state", st, s, FF_STATE_DIM);
        st = ff_eo_thrust(&plan, (ff_real)fz_real(&c, -10.0, 50.0), t3);
        fz_check_outputs("ff_eo_thrust (any theta)", st, t3, 3u);
        st = ff_eo_delta_v(&plan, fz_int(&c, 0, 80), &dv);
        if ((st == FF_OK) && (fz_all_finite(&dv, 1) == 0)) {
            fz_eo_flag_open("ff_eo_delta_v non-finite");
        }
        fz_check_outputs("ff_eo_delta_v", st, &dv, 1u);
        if ((st == FF_OK) && (dv < (ff_real)0)) {
            FZ_FAIL("ff_eo_delta_v %.17g < 0", (double)dv);
        }
    }
    return 0;
}
