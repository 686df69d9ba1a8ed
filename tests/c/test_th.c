/**
 * @file test_th.c
 * @brief Unit tests of ff_th.c: Phi~, Psi~, C~, C~^-1, Phi~^-1, STM, the
 *        transforms of eq. (6), the S~ quadrature and its Gauss-Legendre table.
 *
 * Independent sources: A~ of eq. (5) typed here (finite differences of Phi~
 * and an RK4 integration of eq. 4), the Legendre recurrence (GL nodes), a
 * composite Simpson rule in true anomaly (S~), the definition
 * x~ = theta_dot^(1/2) x of eq. (2) with theta_dot from ff_orbit (eq. 6).
 */
#include <math.h>
#include <stddef.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"
#include "ff_internal.h"

static const double tpi = 3.14159265358979323846;

/** A~(theta) of eq. (5), typed from the paper. */
static void a_tilde(double ecc, double theta, double a[36])
{
    int i;
    double rho = 1.0 + ecc * cos(theta);
    for (i = 0; i < 36; ++i) {
        a[i] = 0.0;
    }
    a[0 * 6 + 3] = 1.0;
    a[1 * 6 + 4] = 1.0;
    a[2 * 6 + 5] = 1.0;
    a[3 * 6 + 0] = 3.0 / rho; /* A1 = diag(3/rho, 0, -1) */
    a[5 * 6 + 2] = -1.0;
    a[3 * 6 + 4] = 2.0; /* A2 = [0 2 0; -2 0 0; 0 0 0] */
    a[4 * 6 + 3] = -2.0;
}

static void mul6(const double *a, const double *b, double *c)
{
    int i;
    int j;
    int k;
    for (i = 0; i < 6; ++i) {
        for (j = 0; j < 6; ++j) {
            double s = 0.0;
            for (k = 0; k < 6; ++k) {
                s += a[i * 6 + k] * b[k * 6 + j];
            }
            c[i * 6 + j] = s;
        }
    }
}

static double max_abs(const double *a, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        if (fabs(a[i]) > m) {
            m = fabs(a[i]);
        }
    }
    return m;
}

static double max_diff_identity(const double *a)
{
    double m = 0.0;
    int i;
    for (i = 0; i < 36; ++i) {
        double d = fabs(a[i] - ((i % 7 == 0) ? 1.0 : 0.0));
        if (d > m) {
            m = d;
        }
    }
    return m;
}

/** GL nodes of order n re-derived by Newton on the Legendre three-term recurrence. */
static void test_gl_table(void)
{
    int i;
    double wsum = 0.0;
    for (i = 0; i < FF_GL_ORDER; ++i) {
        const int n = FF_GL_ORDER;
        /* Chebyshev-like starter for the (n - i)-th root (ascending order) */
        double x = -cos(tpi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        double xl = 0.0;
        double wl = 0.0;
        int it;
        int k;
        for (it = 0; it < 100; ++it) {
            double p0 = 1.0;
            double p1 = x;
            double dx;
            for (k = 2; k <= n; ++k) {
                double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            /* P_n'(x) = n (x P_n - P_{n-1}) / (x^2 - 1) */
            dp = n * (x * p1 - p0) / (x * x - 1.0);
            dx = p1 / dp;
            x -= dx;
            if (fabs(dx) < 1e-17) {
                break;
            }
        }
        ff_quad_gl_node(i, &xl, &wl);
        /* numpy's leggauss values, printed to 17 digits: agree to 1e-15 */
        FF_CHECK_NEAR(xl, x, 1e-15);
        FF_CHECK_NEAR(wl, 2.0 / ((1.0 - x * x) * dp * dp), 1e-15);
        wsum += wl;
    }
    FF_CHECK_NEAR(wsum, 2.0, 1e-14);
}

/** Phi~' = A~ Phi~ by central differences at random (theta, theta0, e). */
static void test_phi_ode(void)
{
    unsigned long long rng = 42ULL;
    FfOrbit o;
    int trial;
    double worst = 0.0;
    for (trial = 0; trial < 200; ++trial) {
        double e = ff_test_uniform(&rng, 0.0, 0.9);
        double th0 = ff_test_uniform(&rng, -10.0, 10.0);
        double th = th0 + ff_test_uniform(&rng, -8.0, 8.0);
        const double d = 1e-4;
        double pp[36];
        double pm[36];
        double p[36];
        double a[36];
        double ap[36];
        double scale;
        double err = 0.0;
        int i;
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
        FF_CHECK_STATUS(ff_th_phi(&o, th + d, th0, pp), FF_OK);
        FF_CHECK_STATUS(ff_th_phi(&o, th - d, th0, pm), FF_OK);
        FF_CHECK_STATUS(ff_th_phi(&o, th, th0, p), FF_OK);
        a_tilde(e, th, a);
        mul6(a, p, ap);
        scale = 1.0 + max_abs(p, 36);
        for (i = 0; i < 36; ++i) {
            double fd = (pp[i] - pm[i]) / (2.0 * d);
            if (fabs(fd - ap[i]) / scale > err) {
                err = fabs(fd - ap[i]) / scale;
            }
        }
        if (err > worst) {
            worst = err;
        }
        /* central difference, d = 1e-4: truncation d^2/6 |Phi'''| with |Phi'''| up to
           ~(e/rho)^3 |Phi| ~ 1e3 |Phi| at e = 0.9 apogee -> ~2e-6 relative at worst */
        FF_CHECK(err <= 1e-6); /* observed worst 2.1e-7 */
    }
    (void)printf("Phi' = A Phi: worst relative FD residual %.2e\n", worst);
}

/** Psi~^T Phi~ = C~, Phi~ Phi~^-1 = I, C~ C~^-1 = I at random (theta, theta0, e). */
static void test_adjoint_identities(void)
{
    unsigned long long rng = 7ULL;
    FfOrbit o;
    int trial;
    double worst_c = 0.0;
    double worst_i = 0.0;
    for (trial = 0; trial < 500; ++trial) {
        double e = ff_test_uniform(&rng, 0.0, 0.95);
        double th0 = ff_test_uniform(&rng, -20.0, 20.0);
        double th = th0 + ff_test_uniform(&rng, -2.0 * tpi, 2.0 * tpi);
        double phi[36];
        double psi[36];
        double c[36];
        double ci[36];
        double pinv[36];
        double prod[36];
        double scale;
        double err = 0.0;
        int i;
        int j;
        int k;
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
        FF_CHECK_STATUS(ff_th_phi(&o, th, th0, phi), FF_OK);
        FF_CHECK_STATUS(ff_th_psi(&o, th, th0, psi), FF_OK);
        FF_CHECK_STATUS(ff_th_c(e, c), FF_OK);
        FF_CHECK_STATUS(ff_th_c_inv(e, ci), FF_OK);
        FF_CHECK_STATUS(ff_th_phi_inv(&o, th, th0, pinv), FF_OK);
        for (i = 0; i < 6; ++i) {
            for (j = 0; j < 6; ++j) {
                double s = 0.0;
                for (k = 0; k < 6; ++k) {
                    s += psi[k * 6 + i] * phi[k * 6 + j];
                }
                prod[i * 6 + j] = s;
            }
        }
        /* round-off of a 6-term dot product of entries up to max|Psi| max|Phi|
           (Omega grows to ~100 over two revolutions at e = 0.95) */
        scale = max_abs(psi, 36) * max_abs(phi, 36);
        for (i = 0; i < 36; ++i) {
            if (fabs(prod[i] - c[i]) / scale > err) {
                err = fabs(prod[i] - c[i]) / scale;
            }
        }
        FF_CHECK(err <= 1e-13);
        if (err > worst_c) {
            worst_c = err;
        }
        mul6(c, ci, prod);
        FF_CHECK(max_diff_identity(prod) <= 1e-15 / ((1.0 - e) * (1.0 + e)));
        mul6(ci, c, prod);
        FF_CHECK(max_diff_identity(prod) <= 1e-15 / ((1.0 - e) * (1.0 + e)));
        mul6(phi, pinv, prod);
        err = max_diff_identity(prod) / (scale / ((1.0 - e) * (1.0 + e)));
        FF_CHECK(err <= 1e-13);
        if (err > worst_i) {
            worst_i = err;
        }
        mul6(pinv, phi, prod);
        FF_CHECK(max_diff_identity(prod) / (scale / ((1.0 - e) * (1.0 + e))) <= 1e-13);
    }
    /* the README's check: Psi~^T Phi~ = C~ to 1e-13 absolute in the paper's range */
    {
        double phi[36];
        double psi[36];
        double c[36];
        int i;
        int k;
        double err = 0.0;
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.1, FF_MU_EARTH_M3S2), FF_OK);
        (void)ff_th_phi(&o, 4.0, 0.0, phi);
        (void)ff_th_psi(&o, 4.0, 0.0, psi);
        (void)ff_th_c(0.1, c);
        for (i = 0; i < 36; ++i) {
            double s = 0.0;
            for (k = 0; k < 6; ++k) {
                s += psi[k * 6 + i / 6] * phi[k * 6 + i % 6];
            }
            if (fabs(s - c[i]) > err) {
                err = fabs(s - c[i]);
            }
        }
        FF_CHECK(err <= 1e-13);
    }
    (void)printf("Psi^T Phi = C: worst scaled residual %.2e; Phi Phi^-1 = I: %.2e\n", worst_c,
                 worst_i);
}

/** STM(t2,t1) STM(t1,t0) = STM(t2,t0), STM(t,t) = I, and STM against RK4 of eq. (4). */
static void test_stm(void)
{
    unsigned long long rng = 99ULL;
    FfOrbit o;
    int trial;
    for (trial = 0; trial < 100; ++trial) {
        double e = ff_test_uniform(&rng, 0.0, 0.9);
        double t0 = ff_test_uniform(&rng, -10.0, 10.0);
        double t1 = t0 + ff_test_uniform(&rng, -3.0, 3.0);
        double t2 = t1 + ff_test_uniform(&rng, -3.0, 3.0);
        double s10[36];
        double s21[36];
        double s20[36];
        double s00[36];
        double prod[36];
        double err = 0.0;
        int i;
        FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
        FF_CHECK_STATUS(ff_th_stm(&o, t1, t0, s10), FF_OK);
        FF_CHECK_STATUS(ff_th_stm(&o, t2, t1, s21), FF_OK);
        FF_CHECK_STATUS(ff_th_stm(&o, t2, t0, s20), FF_OK);
        FF_CHECK_STATUS(ff_th_stm(&o, t0, t0, s00), FF_OK);
        mul6(s21, s10, prod);
        for (i = 0; i < 36; ++i) {
            if (fabs(prod[i] - s20[i]) > err) {
                err = fabs(prod[i] - s20[i]);
            }
        }
        /* round-off relative to the size of the factors (STMs grow secularly) */
        FF_CHECK(err <= 1e-12 * (1.0 + max_abs(s21, 36) * max_abs(s10, 36)) /
                            ((1.0 - e) * (1.0 + e)));
        FF_CHECK(max_diff_identity(s00) <= 1e-13 / ((1.0 - e) * (1.0 + e)));
    }

    /* RK4 of xi~' = A~ xi~ (eq. 4, u~ = 0) for the six columns of the identity */
    {
        const double es[] = {0.0, 0.1, 0.5, 0.8};
        int ie;
        for (ie = 0; ie < 4; ++ie) {
            const double e = es[ie];
            const double th0 = 0.4;
            const double thf = 0.4 + 7.0; /* more than one revolution */
            const int steps = 20000;
            const double hs = (thf - th0) / steps;
            double x[36];
            double stm[36];
            double err = 0.0;
            int i;
            int n;
            FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
            for (i = 0; i < 36; ++i) {
                x[i] = (i % 7 == 0) ? 1.0 : 0.0;
            }
            for (n = 0; n < steps; ++n) {
                double th = th0 + n * hs;
                double a1[36];
                double a2[36];
                double a3[36];
                double k1[36];
                double k2[36];
                double k3[36];
                double k4[36];
                double tmp[36];
                a_tilde(e, th, a1);
                a_tilde(e, th + 0.5 * hs, a2);
                a_tilde(e, th + hs, a3);
                mul6(a1, x, k1);
                for (i = 0; i < 36; ++i) {
                    tmp[i] = x[i] + 0.5 * hs * k1[i];
                }
                mul6(a2, tmp, k2);
                for (i = 0; i < 36; ++i) {
                    tmp[i] = x[i] + 0.5 * hs * k2[i];
                }
                mul6(a2, tmp, k3);
                for (i = 0; i < 36; ++i) {
                    tmp[i] = x[i] + hs * k3[i];
                }
                mul6(a3, tmp, k4);
                for (i = 0; i < 36; ++i) {
                    x[i] += hs * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
                }
            }
            FF_CHECK_STATUS(ff_th_stm(&o, thf, th0, stm), FF_OK);
            for (i = 0; i < 36; ++i) {
                if (fabs(x[i] - stm[i]) > err) {
                    err = fabs(x[i] - stm[i]);
                }
            }
            /* RK4 with h = 3.5e-4: global error ~ h^4 |derivatives| ~ 1e-13 .. 1e-11 times
               the STM size (tens); 1e-9 absolute leaves margin at e = 0.8 */
            FF_CHECK(err <= 1e-9);
            (void)printf("STM vs RK4 (e = %.1f, 7 rad): max |diff| %.2e\n", e, err);
        }
    }
}

/** Eq. (6) transforms: round trip, definition x~ = theta_dot^(1/2) x, and x~' by differences. */
static void test_transforms(void)
{
    FfOrbit o;
    const double e = 0.6;
    int trial;
    unsigned long long rng = 5ULL;
    FF_CHECK_STATUS(ff_orbit_init(&o, 8.0e6, e, FF_MU_EARTH_M3S2), FF_OK);
    for (trial = 0; trial < 100; ++trial) {
        double th = ff_test_uniform(&rng, -15.0, 15.0);
        double x[6];
        double p[6];
        double back[6];
        double rate = 0.0;
        int i;
        for (i = 0; i < 6; ++i) {
            x[i] = ff_test_uniform(&rng, -1000.0, 1000.0) * ((i < 3) ? 1.0 : 1e-3);
        }
        FF_CHECK_STATUS(ff_th_physical_to_pseudo(&o, th, x, p), FF_OK);
        FF_CHECK_STATUS(ff_th_pseudo_to_physical(&o, th, p, back), FF_OK);
        FF_CHECK_STATUS(ff_true_anomaly_rate(&o, th, &rate), FF_OK);
        for (i = 0; i < 6; ++i) {
            FF_CHECK_NEAR(back[i], x[i], 1e-14 * fabs(x[i]) + 1e-15 * max_abs(x, 3));
        }
        for (i = 0; i < 3; ++i) {
            /* eq. (2): x~ = theta_dot^(1/2) x */
            FF_CHECK_REL(p[i], sqrt(rate) * x[i], 1e-14);
        }
    }
    /* a trajectory x(theta) = 100 sin(theta) m, y = 50 cos(2 theta) m, z = 10 m:
       physical d/dt = (dx/dtheta) theta_dot; pseudo x~' by central differences of x~ */
    {
        const double th = 2.2;
        const double d = 1e-5;
        double rate = 0.0;
        double x[6];
        double p[6];
        double pp[6];
        double pm[6];
        double xp[6] = {0};
        double xm[6] = {0};
        int i;
        (void)ff_true_anomaly_rate(&o, th, &rate);
        x[0] = 100.0 * sin(th);
        x[1] = 50.0 * cos(2.0 * th);
        x[2] = 10.0;
        x[3] = 100.0 * cos(th) * rate;
        x[4] = -100.0 * sin(2.0 * th) * rate;
        x[5] = 0.0;
        xp[0] = 100.0 * sin(th + d);
        xp[1] = 50.0 * cos(2.0 * (th + d));
        xp[2] = 10.0;
        xm[0] = 100.0 * sin(th - d);
        xm[1] = 50.0 * cos(2.0 * (th - d));
        xm[2] = 10.0;
        (void)ff_th_physical_to_pseudo(&o, th, x, p);
        (void)ff_th_physical_to_pseudo(&o, th + d, xp, pp);
        (void)ff_th_physical_to_pseudo(&o, th - d, xm, pm);
        for (i = 0; i < 3; ++i) {
            /* central difference, d = 1e-5: ~1e-10 relative */
            FF_CHECK_NEAR(p[i + 3], (pp[i] - pm[i]) / (2.0 * d), 1e-8 * (1.0 + fabs(p[i + 3])));
        }
    }
}

/** Simpson in theta of Phi~_A^T Phi~_A / rho^6 (independent of the E substitution). */
static void s_simpson(const FfOrbit *o, double th0, double th1, int intervals, double s[36])
{
    int n;
    int i;
    int j;
    for (i = 0; i < 36; ++i) {
        s[i] = 0.0;
    }
    for (n = 0; n <= intervals; ++n) {
        double th = th0 + (th1 - th0) * n / intervals;
        double w = (n == 0 || n == intervals) ? 1.0 : ((n % 2 == 1) ? 4.0 : 2.0);
        double phi[36];
        double rho = 1.0 + o->ecc * cos(th);
        double r6 = pow(rho, 6.0);
        (void)ff_th_phi(o, th, th0, phi);
        for (i = 0; i < 6; ++i) {
            for (j = 0; j < 6; ++j) {
                s[i * 6 + j] += w * (phi[i] * phi[j] + phi[6 + i] * phi[6 + j] +
                                     phi[12 + i] * phi[12 + j]) / r6;
            }
        }
    }
    for (i = 0; i < 36; ++i) {
        s[i] *= (th1 - th0) / (3.0 * intervals);
    }
}

static void test_s_matrix(void)
{
    FfOrbit o;
    /* zero pattern of eq. (33): in-plane {1,2,4,5} x out-of-plane {3,6} */
    const int nz[6] = {1, 1, 0, 1, 1, 0};
    double s64[36];
    double s128[36];
    double sref[36];
    double ssimp[36];
    int i;
    int j;
    int k;

    FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.1, FF_MU_EARTH_M3S2), FF_OK);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.3, 0.3 + 5.0, 64, s64), FF_OK);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.3, 0.3 + 5.0, 128, s128), FF_OK);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.3, 0.3 + 5.0, FF_MAX_NODES, sref), FF_OK);
    s_simpson(&o, 0.3, 0.3 + 5.0, 20000, ssimp);
    for (i = 0; i < 6; ++i) {
        for (j = 0; j < 6; ++j) {
            double v = s64[i * 6 + j];
            double scale = sqrt(fabs(sref[i * 7]) * fabs(sref[j * 7]));
            if (nz[i] != nz[j]) {
                FF_CHECK(v == 0.0); /* structural zero, exactly */
            } else {
                FF_CHECK(v != 0.0);
                /* converged: 64, 128 and 2048 nodes agree to round-off (1e-14 of the diagonal scale) */
                FF_CHECK_NEAR(v, sref[i * 6 + j], 1e-14 * scale);
                FF_CHECK_NEAR(s128[i * 6 + j], sref[i * 6 + j], 1e-14 * scale);
                /* Simpson in theta, h = 2.5e-4: error ~ h^4 |f''''| ~ 1e-13 relative */
                FF_CHECK_NEAR(v, ssimp[i * 6 + j], 1e-11 * scale);
            }
            FF_CHECK(v == s64[j * 6 + i]); /* symmetric fill */
        }
    }
    /* positive definite: Cholesky succeeds */
    {
        double l[36] = {0};
        int ok = 1;
        for (j = 0; j < 6; ++j) {
            double d = s64[j * 7];
            for (k = 0; k < j; ++k) {
                d -= l[j * 6 + k] * l[j * 6 + k];
            }
            if (d <= 0.0) {
                ok = 0;
                break;
            }
            l[j * 7] = sqrt(d);
            for (i = j + 1; i < 6; ++i) {
                double t = s64[i * 6 + j];
                for (k = 0; k < j; ++k) {
                    t -= l[i * 6 + k] * l[j * 6 + k];
                }
                l[i * 6 + j] = t / l[j * 7];
            }
        }
        FF_CHECK(ok == 1);
    }
    /* convergence at e = 0.9 over one revolution: successive node counts close in */
    FF_CHECK_STATUS(ff_orbit_init(&o, 7.78e6, 0.9, FF_MU_EARTH_M3S2), FF_OK);
    {
        const int counts[4] = {16, 32, 64, 128};
        double errs[4];
        int c;
        FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 2.0 * tpi, FF_MAX_NODES, sref), FF_OK);
        for (c = 0; c < 4; ++c) {
            double m = 0.0;
            FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 2.0 * tpi, counts[c], s64), FF_OK);
            for (i = 0; i < 36; ++i) {
                double scale = sqrt(fabs(sref[(i / 6) * 7]) * fabs(sref[(i % 6) * 7]));
                if (fabs(s64[i] - sref[i]) / scale > m) {
                    m = fabs(s64[i] - sref[i]) / scale;
                }
            }
            errs[c] = m;
        }
        /* spectral convergence: 16 nodes (one panel) visibly unconverged, 64 at round-off */
        FF_CHECK(errs[0] > 1e-10); /* observed 2.3e-9 with FF_GL_ORDER 16 */
        FF_CHECK(errs[1] < errs[0] * 1e-3);
        FF_CHECK(errs[2] <= 1e-14);
        FF_CHECK(errs[3] <= 1e-14);
        (void)printf("S~ e=0.9 one rev: scaled error at 16/32/64/128 nodes: %.1e %.1e %.1e %.1e\n",
                     errs[0], errs[1], errs[2], errs[3]);
    }
    /* additivity: S(th0, th2) = S(th0, th1) + int_th1^th2 (same Omega origin th0) is checked in
       test_eo through the planned state; here: a longer arc dominates entrywise on the diagonal */
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 1.0, 64, s64), FF_OK);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 2.0, 64, s128), FF_OK);
    for (i = 0; i < 6; ++i) {
        FF_CHECK(s128[i * 7] > s64[i * 7]);
    }
}

static void test_bad_inputs(void)
{
    FfOrbit o;
    FfOrbit bad = {0};
    double m[36];
    double v[6] = {1, 2, 3, 4, 5, 6};
    double out6[6];
    const double nan = (double)NAN;
    const double inf = (double)INFINITY;
    const double big = 2.0 * FF_MAX_ABS_ANGLE_RAD;
    typedef FfStatus (*MatFn)(const FfOrbit *, ff_real, ff_real, ff_real *);
    const MatFn fns[] = {ff_th_phi, ff_th_psi, ff_th_phi_inv, ff_th_stm};
    size_t f;
    int i;

#define FILL_AND(call, want)                                                    \
    do {                                                                        \
        for (i = 0; i < 36; ++i) {                                              \
            m[i] = 7.0;                                                         \
        }                                                                       \
        FF_CHECK_STATUS(call, want);                                            \
        FF_CHECK(max_abs(m, 36) == 0.0);                                        \
    } while (0)

    FF_CHECK_STATUS(ff_orbit_init(&o, 7.0e6, 0.3, FF_MU_EARTH_M3S2), FF_OK);
    for (f = 0; f < sizeof(fns) / sizeof(fns[0]); ++f) {
        FF_CHECK_STATUS(fns[f](&o, 1.0, 0.0, NULL), FF_ERR_NULL_POINTER);
        FILL_AND(fns[f](NULL, 1.0, 0.0, m), FF_ERR_NULL_POINTER);
        FILL_AND(fns[f](&bad, 1.0, 0.0, m), FF_ERR_NOT_INITIALISED);
        FILL_AND(fns[f](&o, nan, 0.0, m), FF_ERR_NOT_FINITE);
        FILL_AND(fns[f](&o, 1.0, inf, m), FF_ERR_NOT_FINITE);
        FILL_AND(fns[f](&o, big, 0.0, m), FF_ERR_OUT_OF_RANGE);
        FILL_AND(fns[f](&o, 1.0, -big, m), FF_ERR_OUT_OF_RANGE);
    }
    /* C~ and C~^-1 */
    FF_CHECK_STATUS(ff_th_c(0.1, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK_STATUS(ff_th_c_inv(0.1, NULL), FF_ERR_NULL_POINTER);
    FILL_AND(ff_th_c(nan, m), FF_ERR_NOT_FINITE);
    FILL_AND(ff_th_c(-0.1, m), FF_ERR_ECC_RANGE);
    FILL_AND(ff_th_c(1.0, m), FF_ERR_ECC_RANGE);
    FILL_AND(ff_th_c_inv(inf, m), FF_ERR_NOT_FINITE);
    FILL_AND(ff_th_c_inv(-1e-300, m), FF_ERR_ECC_RANGE);
    FILL_AND(ff_th_c_inv(1.0, m), FF_ERR_ECC_RANGE);
    /* transforms */
    {
        typedef FfStatus (*TrFn)(const FfOrbit *, ff_real, const ff_real *, ff_real *);
        const TrFn tr[] = {ff_th_physical_to_pseudo, ff_th_pseudo_to_physical};
        for (f = 0; f < 2; ++f) {
            FF_CHECK_STATUS(tr[f](&o, 1.0, v, NULL), FF_ERR_NULL_POINTER);
            for (i = 0; i < 6; ++i) {
                out6[i] = 7.0;
            }
            FF_CHECK_STATUS(tr[f](&o, 1.0, NULL, out6), FF_ERR_NULL_POINTER);
            FF_CHECK(max_abs(out6, 6) == 0.0);
            out6[0] = 7.0;
            FF_CHECK_STATUS(tr[f](NULL, 1.0, v, out6), FF_ERR_NULL_POINTER);
            FF_CHECK(max_abs(out6, 6) == 0.0);
            out6[0] = 7.0;
            FF_CHECK_STATUS(tr[f](&bad, 1.0, v, out6), FF_ERR_NOT_INITIALISED);
            FF_CHECK(max_abs(out6, 6) == 0.0);
            out6[0] = 7.0;
            FF_CHECK_STATUS(tr[f](&o, nan, v, out6), FF_ERR_NOT_FINITE);
            FF_CHECK(max_abs(out6, 6) == 0.0);
            out6[0] = 7.0;
            FF_CHECK_STATUS(tr[f](&o, big, v, out6), FF_ERR_OUT_OF_RANGE);
            FF_CHECK(max_abs(out6, 6) == 0.0);
            for (i = 0; i < 6; ++i) {
                double keep = v[i];
                v[i] = (i % 2 == 0) ? nan : -inf;
                out6[0] = 7.0;
                FF_CHECK_STATUS(tr[f](&o, 1.0, v, out6), FF_ERR_NOT_FINITE);
                FF_CHECK(max_abs(out6, 6) == 0.0);
                v[i] = keep;
            }
        }
    }
    /* S~ */
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 1.0, 64, NULL), FF_ERR_NULL_POINTER);
    FILL_AND(ff_th_s_matrix(NULL, 0.0, 1.0, 64, m), FF_ERR_NULL_POINTER);
    FILL_AND(ff_th_s_matrix(&bad, 0.0, 1.0, 64, m), FF_ERR_NOT_INITIALISED);
    FILL_AND(ff_th_s_matrix(&o, nan, 1.0, 64, m), FF_ERR_NOT_FINITE);
    FILL_AND(ff_th_s_matrix(&o, 0.0, inf, 64, m), FF_ERR_NOT_FINITE);
    FILL_AND(ff_th_s_matrix(&o, -big, 1.0, 64, m), FF_ERR_OUT_OF_RANGE);
    FILL_AND(ff_th_s_matrix(&o, 0.0, big, 64, m), FF_ERR_OUT_OF_RANGE);
    FILL_AND(ff_th_s_matrix(&o, 1.0, 1.0, 64, m), FF_ERR_ANGLE_ORDER);
    FILL_AND(ff_th_s_matrix(&o, 1.0, 0.5, 64, m), FF_ERR_ANGLE_ORDER);
    FILL_AND(ff_th_s_matrix(&o, 0.0, 2.0 * tpi * FF_MAX_SPAN_REV + 1e-6, 64, m),
             FF_ERR_SPAN_RANGE);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 2.0 * tpi * FF_MAX_SPAN_REV, 64, m), FF_OK);
    FILL_AND(ff_th_s_matrix(&o, 0.0, 1.0, 0, m), FF_ERR_NODES_RANGE);
    FILL_AND(ff_th_s_matrix(&o, 0.0, 1.0, -FF_GL_ORDER, m), FF_ERR_NODES_RANGE);
    FILL_AND(ff_th_s_matrix(&o, 0.0, 1.0, FF_GL_ORDER + 1, m), FF_ERR_NODES_RANGE);
    FILL_AND(ff_th_s_matrix(&o, 0.0, 1.0, FF_MAX_NODES + FF_GL_ORDER, m), FF_ERR_NODES_RANGE);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 1.0, FF_GL_ORDER, m), FF_OK);
    FF_CHECK_STATUS(ff_th_s_matrix(&o, 0.0, 1.0, FF_MAX_NODES, m), FF_OK);
#undef FILL_AND
}

int main(void)
{
    test_gl_table();
    test_phi_ode();
    test_adjoint_identities();
    test_stm();
    test_transforms();
    test_s_matrix();
    test_bad_inputs();
    FF_TEST_END();
}
