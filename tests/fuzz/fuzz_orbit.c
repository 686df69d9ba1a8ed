/**
 * @file fuzz_orbit.c
 * @brief libFuzzer harness: ff_orbit_init/check, the anomaly conversions, Kepler's
 *        equation, time <-> true anomaly, the true-anomaly rate, ff_status_message.
 * Invariants (besides fuzz_common.h's): Kepler residual |E - e sin E - M| <= 1e-11 + 8 eps |M|
 * (the solver's absolute tolerance, plus the rounding of E and M themselves to doubles, half an
 * ulp <= eps |x| each, carried by |1 - e cos E| <= 2, and of the residual's two subtractions:
 * 4 eps |M|, doubled; 4e-16 |M| = 1.8 eps |M| was a false alarm at M = 5.2e5 rad, e = 1 - 1e-12,
 * residual 2 eps |M|, tests/fuzz/crashes/fuzz_orbit-aa830819ab)
 * (FF_KEPLER_TOL_RAD on the reduced anomaly plus the rounding of the revolution
 * reduction); the theta -> E -> theta round trip to 1e-9 (1 + |theta|) eps-scaled; E on the
 * same revolution as theta (|E - theta| <= pi); theta_dot > 0; t -> theta -> t to
 * 1e-6 (1 + |t|) s plus the time equivalent of an absolute anomaly error of 1e-10 rad,
 * 1e-10 max(dM/dtheta) / n (the Kepler tolerance is absolute: with a tiny mean motion,
 * e.g. mu = DBL_MIN, an angle error of 1e-34 rad is 1e131 s; that input is kept as the seed
 * tests/fuzz/corpus/fuzz_orbit/regression-time-roundtrip).
 */
#include "fuzz_common.h"

static void check_angle_fn(const char *what, FfStatus st, ff_real out)
{
    fz_check_outputs(what, st, &out, 1u);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FzCursor c = {data, size, 0u};
    FfOrbit orbit;
    const char *msg = NULL;
    FfStatus st;
    const double ecc = fz_real(&c, 0.0, 0.99);
    const double ang = fz_real(&c, -40.0, 40.0);
    const double t = fz_real(&c, -1e6, 1e6);
    ff_real e_anom = (ff_real)1;
    ff_real out = (ff_real)1;
    int iters = -1;

    st = ff_status_message((FfStatus)fz_int(&c, -2, (int)FF_STATUS_COUNT + 2), &msg);
    fz_check_status("ff_status_message", st);
    fz_emit_text("ff_status_message", msg);
    if (msg == NULL) {
        FZ_FAIL("ff_status_message left message NULL");
    }

    st = fz_orbit(&c, &orbit);
    fz_check_status("ff_orbit_init", st);
    if (st == FF_OK) {
        fz_check_finite("ff_orbit_init", &orbit.sma_m, 8u);
        if (ff_orbit_check(&orbit) != FF_OK) {
            FZ_FAIL("ff_orbit_check rejects an orbit ff_orbit_init accepted");
        }
    } else {
        /* fields, not bytes: the struct has padding after valid_marker */
        fz_check_zero("ff_orbit_init", st, &orbit.sma_m, 8u);
        if (orbit.valid_marker != 0u) {
            FZ_FAIL("ff_orbit_init status %d: valid_marker not zeroed", (int)st);
        }
        if (ff_orbit_check(&orbit) != FF_ERR_NOT_INITIALISED) {
            FZ_FAIL("ff_orbit_check accepts a zeroed orbit");
        }
    }

    st = ff_true_to_eccentric((ff_real)ecc, (ff_real)ang, &e_anom);
    check_angle_fn("ff_true_to_eccentric", st, e_anom);
    if (st == FF_OK) {
        ff_real back = (ff_real)0;
        if (fabs((double)e_anom - ang) > 3.2) {
            FZ_FAIL("ff_true_to_eccentric: E = %.17g not on the revolution of theta = %.17g",
                    (double)e_anom, ang);
        }
        st = ff_eccentric_to_true((ff_real)ecc, e_anom, &back);
        check_angle_fn("ff_eccentric_to_true", st, back);
        if ((st == FF_OK) && (ecc < 0.99) &&
            (fabs((double)back - ang) > (1e-9 * (1.0 + fabs(ang))))) {
            FZ_FAIL("theta -> E -> theta: %.17g -> %.17g -> %.17g (e = %.17g)", ang,
                    (double)e_anom, (double)back, ecc);
        }
    }
    st = ff_eccentric_to_true((ff_real)ecc, (ff_real)ang, &out);
    check_angle_fn("ff_eccentric_to_true", st, out);
    st = ff_eccentric_to_mean((ff_real)ecc, (ff_real)ang, &out);
    check_angle_fn("ff_eccentric_to_mean", st, out);
    st = ff_true_to_mean((ff_real)ecc, (ff_real)ang, &out);
    check_angle_fn("ff_true_to_mean", st, out);
    st = ff_mean_to_true((ff_real)ecc, (ff_real)ang, &out);
    fz_check_status("ff_mean_to_true", st);
    fz_emit_real("ff_mean_to_true", out);
    if (st == FF_OK) {
        fz_check_finite("ff_mean_to_true", &out, 1u);
    }

    st = ff_mean_to_eccentric((ff_real)ecc, (ff_real)ang, &e_anom, &iters);
    fz_check_status("ff_mean_to_eccentric", st);
    fz_emit_real("ff_mean_to_eccentric", e_anom);
    fz_emit_int("ff_mean_to_eccentric iterations", (long)iters);
    if (st == FF_OK) {
        const double res = fabs(((double)e_anom - (ecc * sin((double)e_anom))) - ang);
        fz_check_finite("ff_mean_to_eccentric", &e_anom, 1u);
        if (res > (1e-11 + (8.0 * DBL_EPSILON * fabs(ang)))) {
            FZ_FAIL("Kepler residual %.3g for M = %.17g, e = %.17g, E = %.17g", res, ang, ecc,
                    (double)e_anom);
        }
        if ((iters < 0) || (iters > FF_KEPLER_MAX_ITER)) {
            FZ_FAIL("ff_mean_to_eccentric: iterations %d", iters);
        }
    } else if (st != FF_ERR_NO_CONVERGENCE) {
        fz_check_zero("ff_mean_to_eccentric", st, &e_anom, 1u);
    } else {
        /* E holds the last iterate: documented */
    }

    st = ff_time_to_true(&orbit, (ff_real)t, &out);
    fz_check_status("ff_time_to_true", st);
    fz_emit_real("ff_time_to_true", out);
    if (st == FF_OK) {
        ff_real t_back = (ff_real)0;
        fz_check_finite("ff_time_to_true", &out, 1u);
        st = ff_true_to_time(&orbit, out, &t_back);
        check_angle_fn("ff_true_to_time", st, t_back);
        if ((st == FF_OK) && (orbit.ecc < (ff_real)0.99) &&
            (fabs((double)t_back - t) >
             ((1e-6 * (1.0 + fabs(t))) +
              (1e-10 * 2.0 / (sqrt(1.0 - (double)orbit.ecc) * (double)orbit.n_rad_s))))) {
            FZ_FAIL("t -> theta -> t: %.17g -> %.17g -> %.17g (a %.17g e %.17g mu %.17g n %.17g)", t,
                    (double)out, (double)t_back, (double)orbit.sma_m, (double)orbit.ecc,
                    (double)orbit.mu_m3s2, (double)orbit.n_rad_s);
        }
    } else if (st != FF_ERR_NO_CONVERGENCE) {
        fz_check_zero("ff_time_to_true", st, &out, 1u);
    } else {
        /* documented: last iterate */
    }
    st = ff_true_to_time(&orbit, (ff_real)ang, &out);
    if (fz_verbose() != 0) {
        (void)fprintf(stderr, "orbit a %.17g e %.17g mu %.17g n %.17g; ecc %.17g ang %.17g t %.17g; true_to_time %d -> %.17g\n",
                      (double)orbit.sma_m, (double)orbit.ecc, (double)orbit.mu_m3s2, (double)orbit.n_rad_s, ecc, ang, t,
                      (int)st, (double)out);
    }
    check_angle_fn("ff_true_to_time", st, out);
    st = ff_true_anomaly_rate(&orbit, (ff_real)ang, &out);
    check_angle_fn("ff_true_anomaly_rate", st, out);
    if ((st == FF_OK) && !(out > (ff_real)0)) {
        FZ_FAIL("ff_true_anomaly_rate %.17g not > 0", (double)out);
    }
    return 0;
}
