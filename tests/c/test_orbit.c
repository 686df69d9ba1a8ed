/**
 * @file test_orbit.c
 * @brief Unit tests of ff_orbit.c: elements, unwrapped anomalies, Kepler's
 *        equation, time <-> true anomaly, true-anomaly rate, bad inputs.
 *
 * Independent sources: closed-form anomalies (e = 0.5, theta = pi/2 gives
 * cos E = e), a bisection solver of Kepler's equation written here, finite
 * differences of t(theta) for the rate, and the defining formulas of n, p, h,
 * Gamma. Tolerances are stated where they are used.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"

static const double tpi = 3.14159265358979323846;
static const double eccs[] = {0.0, 0.01, 0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95};
#define N_ECCS ((int)(sizeof(eccs) / sizeof(eccs[0])))

/** Independent Kepler solver: bisection of E - e sin E - M on [M - 1, M + 1] (200 halvings). */
static double kepler_bisect(double ecc, double m)
{
    double lo = m - 1.0;
    double hi = m + 1.0;
    int i;
    for (i = 0; i < 200; ++i) {
        double mid = 0.5 * (lo + hi);
        if ((mid - ecc * sin(mid)) - m < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/** One unit in the last place of x (double). */
static double ulp(double x)
{
    return nextafter(fabs(x), (double)INFINITY) - fabs(x);
}

static void test_init(void)
{
    FfOrbit o;
    const double a = 7.78e6;
    const double e = 0.1;
    const double mu = 3.986004418e14;
    double p;
    double h;
    FF_CHECK_STATUS(ff_orbit_init(&o, a, e, mu), FF_OK);
    FF_CHECK_STATUS(ff_orbit_check(&o), FF_OK);
    /* defining formulas, relative 1e-15 (a few roundings) */
    p = a * (1.0 - e * e);
    h = sqrt(mu * p);
    FF_CHECK_REL(o.sma_m, a, 0.0);
    FF_CHECK_REL(o.ecc, e, 0.0);
    FF_CHECK_REL(o.mu_m3s2, mu, 0.0);
    FF_CHECK_REL(o.n_rad_s, sqrt(mu / (a * a * a)), 1e-15);
    FF_CHECK_REL(o.p_m, p, 1e-15);
    FF_CHECK_REL(o.h_m2_s, h, 1e-15);
    FF_CHECK_REL(o.gamma_s05, pow(h, 1.5) / mu, 1e-15);
    FF_CHECK_REL(o.eta, sqrt(1.0 - e * e), 1e-15);
    FF_CHECK(o.valid_marker == FF_ORBIT_VALID_MARKER);
    /* Gamma^2 theta_dot = rho^2 (Cho et al. eq. 6 relation theta_dot^(1/2) = rho/Gamma) */
    {
        double rate = 0.0;
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, 0.7, &rate), FF_OK);
        FF_CHECK_REL(rate * o.gamma_s05 * o.gamma_s05, pow(1.0 + e * cos(0.7), 2.0), 1e-14);
    }
}

static void test_closed_forms(void)
{
    double ea = 0.0;
    double th = 0.0;
    double m = 0.0;
    const double e = 0.5;
    /* e = 0.5, theta = pi/2: cos E = (e + cos th)/(1 + e cos th) = e -> E = pi/3 */
    FF_CHECK_STATUS(ff_true_to_eccentric(e, 0.5 * tpi, &ea), FF_OK);
    FF_CHECK_NEAR(ea, tpi / 3.0, 4e-16);
    FF_CHECK_STATUS(ff_true_to_mean(e, 0.5 * tpi, &m), FF_OK);
    FF_CHECK_NEAR(m, tpi / 3.0 - e * sin(tpi / 3.0), 4e-16);
    FF_CHECK_STATUS(ff_eccentric_to_true(e, tpi / 3.0, &th), FF_OK);
    FF_CHECK_NEAR(th, 0.5 * tpi, 4e-16);
    /* same point two revolutions later and three earlier: +-2 pi k exactly (rounding of 2 pi k) */
    FF_CHECK_STATUS(ff_true_to_eccentric(e, 0.5 * tpi + 4.0 * tpi, &ea), FF_OK);
    FF_CHECK_NEAR(ea, tpi / 3.0 + 4.0 * tpi, 1e-14);
    FF_CHECK_STATUS(ff_true_to_eccentric(e, 0.5 * tpi - 6.0 * tpi, &ea), FF_OK);
    FF_CHECK_NEAR(ea, tpi / 3.0 - 6.0 * tpi, 1e-14);
    /* apsides: theta = 0 and pi map to E = M = 0 and pi */
    FF_CHECK_STATUS(ff_true_to_mean(0.9, 0.0, &m), FF_OK);
    FF_CHECK_NEAR(m, 0.0, 0.0);
    FF_CHECK_STATUS(ff_mean_to_true(0.9, 3.0 * tpi, &th), FF_OK);
    FF_CHECK_NEAR(th, 3.0 * tpi, 1e-14);
    /* e = 0: all anomalies equal */
    FF_CHECK_STATUS(ff_true_to_mean(0.0, 1.234, &m), FF_OK);
    FF_CHECK_NEAR(m, 1.234, 4e-16);
}

static void test_kepler(void)
{
    int ie;
    int i;
    int k;
    int max_it = 0;
    double max_err = 0.0;
    double max_ind = 0.0;
    const int revs[] = {0, 1, -1, 5, -7, 10};
    for (ie = 0; ie < N_ECCS; ++ie) {
        double e = eccs[ie];
        for (k = 0; k < (int)(sizeof(revs) / sizeof(revs[0])); ++k) {
            for (i = 0; i <= 400; ++i) {
                double m = -tpi + (2.0 * tpi * i) / 400.0 + 2.0 * tpi * revs[k];
                double ea = 0.0;
                double m2 = 0.0;
                int it = -1;
                FfStatus st = ff_mean_to_eccentric(e, m, &ea, &it);
                FF_CHECK(st == FF_OK);
                if (it > max_it) {
                    max_it = it;
                }
                FF_CHECK(ff_eccentric_to_mean(e, ea, &m2) == FF_OK);
                /* round trip M -> E -> M: 1e-13 rad, plus 4 ulp(M) for the
                   representation of M on far revolutions */
                if (fabs(m2 - m) > max_err) {
                    max_err = fabs(m2 - m);
                }
                FF_CHECK(fabs(m2 - m) <= 1e-13 + 4.0 * ulp(m));
                /* against the independent bisection solver; dE = dM / (1 - e cos E) */
                {
                    double eb = kepler_bisect(e, m);
                    double tol = (1e-13 + 4.0 * ulp(m)) / (1.0 - e * cos(eb));
                    if (fabs(ea - eb) > max_ind) {
                        max_ind = fabs(ea - eb);
                    }
                    FF_CHECK(fabs(ea - eb) <= tol);
                }
            }
        }
    }
    FF_CHECK(max_it <= FF_KEPLER_MAX_ITER);
    FF_CHECK(max_it <= 12); /* observed max 7 (e = 0.95 near M = 0) on this grid; 12 leaves margin */
    (void)printf("kepler: max iterations %d, max |M->E->M| %.2e, max |E - E_bisect| %.2e\n",
                 max_it, max_err, max_ind);
}

static void test_true_time_round_trip(void)
{
    FfOrbit o;
    int ie;
    int i;
    int k;
    double max_err = 0.0;
    const int revs[] = {0, 1, 3, -1, -4, 10};
    for (ie = 0; ie < N_ECCS; ++ie) {
        double e = eccs[ie];
        double eta = sqrt(1.0 - e * e);
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
        for (k = 0; k < (int)(sizeof(revs) / sizeof(revs[0])); ++k) {
            for (i = 0; i < 360; ++i) {
                double th = -tpi + (2.0 * tpi * (i + 0.37)) / 360.0 + 2.0 * tpi * revs[k];
                double t = 0.0;
                double th2 = 0.0;
                double ea = 0.0;
                double th3 = 0.0;
                double rho = 1.0 + e * cos(th);
                /* d theta / d M = rho^2 / eta^3 */
                double dth_dm = rho * rho / (eta * eta * eta);
                double m = 0.0;
                FF_CHECK(ff_true_to_time(&o, th, &t) == FF_OK);
                FF_CHECK(ff_time_to_true(&o, t, &th2) == FF_OK);
                FF_CHECK(ff_true_to_mean(e, th, &m) == FF_OK);
                /* 1e-13 rad, plus the representation error of M = n t (4 ulp) mapped to theta */
                FF_CHECK(fabs(th2 - th) <= 1e-13 + 4.0 * ulp(m) * dth_dm);
                if ((revs[k] == 0) && (fabs(th2 - th) > max_err)) {
                    max_err = fabs(th2 - th);
                }
                /* principal revolution: the plain 1e-13 rad of the requirement */
                if (revs[k] == 0) {
                    FF_CHECK(fabs(th2 - th) <= 1e-13);
                }
                /* theta -> E -> theta */
                FF_CHECK(ff_true_to_eccentric(e, th, &ea) == FF_OK);
                FF_CHECK(ff_eccentric_to_true(e, ea, &th3) == FF_OK);
                FF_CHECK(fabs(th3 - th) <= 1e-13 + 4.0 * ulp(th));
                /* same revolution: E within pi of theta */
                FF_CHECK(fabs(ea - th) < tpi);
            }
        }
    }
    (void)printf("theta->t->theta: max error on the principal revolution %.2e rad\n", max_err);
}

static void test_negative_time_and_period(void)
{
    FfOrbit o;
    double th_p = 0.0;
    double th_m = 0.0;
    double t = 0.0;
    double period;
    FF_CHECK_STATUS(ff_orbit_init(&o, 2.6624e7, 0.73, FF_MU_EARTH_M3S2), FF_OK);
    period = 2.0 * tpi / o.n_rad_s;
    /* symmetry of the orbit about the apse line: theta(-t) = -theta(t) */
    FF_CHECK_STATUS(ff_time_to_true(&o, 1234.5, &th_p), FF_OK);
    FF_CHECK_STATUS(ff_time_to_true(&o, -1234.5, &th_m), FF_OK);
    FF_CHECK(th_p > 0.0);
    FF_CHECK_NEAR(th_m, -th_p, 1e-15);
    /* half a period from perigee is apogee, theta = pi (E = M = pi exactly up to rounding) */
    FF_CHECK_STATUS(ff_time_to_true(&o, 0.5 * period, &th_p), FF_OK);
    FF_CHECK_NEAR(th_p, tpi, 1e-13);
    /* minus 2.5 periods: apogee of revolution -2 or -3 (boundary) = -5 pi */
    FF_CHECK_STATUS(ff_time_to_true(&o, -2.5 * period, &th_m), FF_OK);
    FF_CHECK_NEAR(th_m, -5.0 * tpi, 1e-12);
    /* theta = -4 pi is two periods before perigee */
    FF_CHECK_STATUS(ff_true_to_time(&o, -4.0 * tpi, &t), FF_OK);
    FF_CHECK_REL(t, -2.0 * period, 1e-15);
}

static void test_continuity_monotonicity(void)
{
    int ie;
    int i;
    for (ie = 0; ie < N_ECCS; ++ie) {
        double e = eccs[ie];
        double prev_e = -1e300;
        double prev_m = -1e300;
        double prev_th = -1e300;
        int mono_e = 1;
        int mono_m = 1;
        int mono_th = 1;
        /* dense grid over -3 pi .. 7 pi, crossing revolution boundaries at odd multiples of pi */
        for (i = 0; i <= 20000; ++i) {
            double th = -3.0 * tpi + (10.0 * tpi * i) / 20000.0;
            double ea = 0.0;
            double m = 0.0;
            double th2 = 0.0;
            (void)ff_true_to_eccentric(e, th, &ea);
            (void)ff_true_to_mean(e, th, &m);
            (void)ff_mean_to_true(e, m, &th2);
            if (!(ea > prev_e)) {
                mono_e = 0;
            }
            if (!(m > prev_m)) {
                mono_m = 0;
            }
            if (!(th2 > prev_th)) {
                mono_th = 0;
            }
            prev_e = ea;
            prev_m = m;
            prev_th = th2;
        }
        FF_CHECK(mono_e == 1);
        FF_CHECK(mono_m == 1);
        FF_CHECK(mono_th == 1);
        /* continuity at a revolution boundary: both sides of 3 pi within 1e-9 */
        {
            double a = 0.0;
            double b = 0.0;
            (void)ff_true_to_eccentric(e, 3.0 * tpi - 1e-12, &a);
            (void)ff_true_to_eccentric(e, 3.0 * tpi + 1e-12, &b);
            FF_CHECK(b > a);
            FF_CHECK(b - a < 1e-9);
            (void)ff_mean_to_eccentric(e, -tpi - 1e-12, &a, NULL);
            (void)ff_mean_to_eccentric(e, -tpi + 1e-12, &b, NULL);
            FF_CHECK(b > a);
            FF_CHECK(b - a < 1e-9);
        }
    }
}

/** Random (e, M) samples, e in [0, 0.95], M over +-12 revolutions: Kepler residual <= 1e-13 + 4 ulp. */
static void test_kepler_random(void)
{
    unsigned long long rng = 0x1234567ULL;
    int i;
    for (i = 0; i < 20000; ++i) {
        double e = ff_test_uniform(&rng, 0.0, 0.95);
        double m = ff_test_uniform(&rng, -24.0 * tpi, 24.0 * tpi);
        double ea = 0.0;
        FF_CHECK(ff_mean_to_eccentric(e, m, &ea, NULL) == FF_OK);
        if (fabs((ea - e * sin(ea)) - m) > 1e-13 + 8.0 * ulp(m)) {
            FF_CHECK_NEAR((ea - e * sin(ea)), m, 1e-13 + 8.0 * ulp(m));
        }
    }
    FF_CHECK(1);
}

static void test_rate(void)
{
    FfOrbit o;
    int i;
    FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.6, FF_MU_EARTH_M3S2), FF_OK);
    for (i = 0; i < 7; ++i) {
        double th = -2.0 + 1.3 * i;
        double rate = 0.0;
        double tp = 0.0;
        double tm = 0.0;
        const double d = 1e-5;
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, th, &rate), FF_OK);
        (void)ff_true_to_time(&o, th + d, &tp);
        (void)ff_true_to_time(&o, th - d, &tm);
        /* central difference of t(theta): truncation ~ d^2 (1e-10), round-off ~ ulp(t)/d */
        FF_CHECK_REL(rate, 2.0 * d / (tp - tm), 1e-7);
    }
    /* perigee: theta_dot = h / r_p^2 */
    {
        double rate = 0.0;
        double rp = o.sma_m * (1.0 - o.ecc);
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, 0.0, &rate), FF_OK);
        FF_CHECK_REL(rate, o.h_m2_s / (rp * rp), 1e-15);
    }
}

static void test_bad_inputs(void)
{
    FfOrbit o;
    FfOrbit zero_orbit;
    double out = 0.0;
    int it = 0;
    const double nan = (double)NAN;
    const double inf = (double)INFINITY;
    const double big = 2.0 * FF_MAX_ABS_ANGLE_RAD;
    size_t i;
    const unsigned char *bytes;
    int all_zero;

    /* ff_orbit_init */
    FF_CHECK_STATUS(ff_orbit_init(NULL, 7e6, 0.1, 4e14), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_orbit_init(&o, nan, 0.1, 4e14), FF_ERR_NOT_FINITE);
    FF_CHECK(o.valid_marker == 0u);
    FF_CHECK_STATUS(ff_orbit_init(&o, inf, 0.1, 4e14), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, nan, 4e14), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, -inf, 4e14), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 0.1, nan), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 0.1, inf), FF_ERR_NOT_FINITE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 0.0, 0.1, 4e14), FF_ERR_SMA_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, -1.0, 0.1, 4e14), FF_ERR_SMA_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, -1e-12, 4e14), FF_ERR_ECC_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 1.0, 4e14), FF_ERR_ECC_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 1.5, 4e14), FF_ERR_ECC_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 0.1, 0.0), FF_ERR_MU_RANGE);
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 0.1, -4e14), FF_ERR_MU_RANGE);
    /* derived constants underflow (n ~ 1e-443): reported as a semi-major axis out of range */
    FF_CHECK_STATUS(ff_orbit_init(&o, 1e300, 0.1, 4e14), FF_ERR_SMA_RANGE);
    /* output zeroed on error: every byte of the struct's fields */
    all_zero = (o.sma_m == 0.0) && (o.ecc == 0.0) && (o.mu_m3s2 == 0.0) && (o.n_rad_s == 0.0) &&
               (o.p_m == 0.0) && (o.h_m2_s == 0.0) && (o.gamma_s05 == 0.0) && (o.eta == 0.0) &&
               (o.valid_marker == 0u);
    FF_CHECK(all_zero);

    /* ff_orbit_check */
    FF_CHECK_STATUS(ff_orbit_check(NULL), FF_ERR_NULL_POINTER);
    bytes = (const unsigned char *)&zero_orbit;
    (void)bytes;
    zero_orbit.sma_m = 7e6;
    zero_orbit.ecc = 0.1;
    zero_orbit.mu_m3s2 = 4e14;
    zero_orbit.n_rad_s = 1e-3;
    zero_orbit.p_m = 7e6;
    zero_orbit.h_m2_s = 5e10;
    zero_orbit.gamma_s05 = 30.0;
    zero_orbit.eta = 0.99;
    zero_orbit.valid_marker = 0u;
    FF_CHECK_STATUS(ff_orbit_check(&zero_orbit), FF_ERR_NOT_INITIALISED);
    zero_orbit.valid_marker = FF_ORBIT_VALID_MARKER;
    FF_CHECK_STATUS(ff_orbit_check(&zero_orbit), FF_OK);
    zero_orbit.ecc = 1.2; /* corrupted contents */
    FF_CHECK_STATUS(ff_orbit_check(&zero_orbit), FF_ERR_NOT_INITIALISED);
    zero_orbit.ecc = 0.1;
    zero_orbit.gamma_s05 = nan;
    FF_CHECK_STATUS(ff_orbit_check(&zero_orbit), FF_ERR_NOT_INITIALISED);
    zero_orbit.valid_marker = 0u;

    /* the four (ecc, angle) conversions share one contract */
    {
        typedef FfStatus (*Conv)(ff_real, ff_real, ff_real *);
        const Conv conv[] = {ff_true_to_eccentric, ff_eccentric_to_true, ff_eccentric_to_mean,
                             ff_true_to_mean, ff_mean_to_true};
        for (i = 0; i < sizeof(conv) / sizeof(conv[0]); ++i) {
            FF_CHECK_STATUS(conv[i](0.1, 1.0, NULL), FF_ERR_NULL_POINTER);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](nan, 1.0, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](inf, 1.0, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](0.1, nan, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](0.1, -inf, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](-0.1, 1.0, &out), FF_ERR_ECC_RANGE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](1.0, 1.0, &out), FF_ERR_ECC_RANGE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](0.1, big, &out), FF_ERR_OUT_OF_RANGE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(conv[i](0.1, -big, &out), FF_ERR_OUT_OF_RANGE);
            FF_CHECK(out == 0.0);
            /* the largest accepted angle is accepted */
            FF_CHECK_STATUS(conv[i](0.1, FF_MAX_ABS_ANGLE_RAD, &out), FF_OK);
        }
    }

    /* ff_mean_to_eccentric: iterations zeroed on argument error, may be NULL */
    FF_CHECK_STATUS(ff_mean_to_eccentric(0.1, 1.0, NULL, &it), FF_ERR_NULL_POINTER);
    FF_CHECK(it == 0);
    it = 5;
    out = 9.0;
    FF_CHECK_STATUS(ff_mean_to_eccentric(2.0, 1.0, &out, &it), FF_ERR_ECC_RANGE);
    FF_CHECK((it == 0) && (out == 0.0));
    FF_CHECK_STATUS(ff_mean_to_eccentric(0.1, 1.0, &out, NULL), FF_OK);

    /* time / rate functions */
    FF_CHECK_STATUS(ff_orbit_init(&o, 7e6, 0.1, FF_MU_EARTH_M3S2), FF_OK);
    {
        typedef FfStatus (*OConv)(const FfOrbit *, ff_real, ff_real *);
        const OConv oconv[] = {ff_time_to_true, ff_true_to_time, ff_true_anomaly_rate};
        for (i = 0; i < sizeof(oconv) / sizeof(oconv[0]); ++i) {
            FF_CHECK_STATUS(oconv[i](&o, 1.0, NULL), FF_ERR_NULL_POINTER);
            out = 9.0;
            FF_CHECK_STATUS(oconv[i](NULL, 1.0, &out), FF_ERR_NULL_POINTER);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(oconv[i](&zero_orbit, 1.0, &out), FF_ERR_NOT_INITIALISED);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(oconv[i](&o, nan, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
            out = 9.0;
            FF_CHECK_STATUS(oconv[i](&o, inf, &out), FF_ERR_NOT_FINITE);
            FF_CHECK(out == 0.0);
        }
        /* out of range: |theta| too large, or n t too large */
        out = 9.0;
        FF_CHECK_STATUS(ff_true_to_time(&o, big, &out), FF_ERR_OUT_OF_RANGE);
        FF_CHECK(out == 0.0);
        out = 9.0;
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, -big, &out), FF_ERR_OUT_OF_RANGE);
        FF_CHECK(out == 0.0);
        out = 9.0;
        FF_CHECK_STATUS(ff_time_to_true(&o, 2.0 * big / o.n_rad_s, &out), FF_ERR_OUT_OF_RANGE);
        FF_CHECK(out == 0.0);
    }
}

int main(void)
{
    test_init();
    test_closed_forms();
    test_kepler();
    test_true_time_round_trip();
    test_negative_time_and_period();
    test_continuity_monotonicity();
    test_kepler_random();
    test_rate();
    test_bad_inputs();
    FF_TEST_END();
}
