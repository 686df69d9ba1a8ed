/**
 * @file test_linsolve.c
 * @brief Tests of ff_linsolve() / ff_lu_solve().
 *
 * Independent references:
 *  - LAPACKE_dgesv (reference LAPACK, double) for the solutions of random
 *    systems, LAPACKE_dgetrf + dgetri for the explicit inverse from which the
 *    true 1-norm condition kappa_1 = ||A||_1 ||A^-1||_1 is computed;
 *  - the closed-form inverse of the Hilbert matrix (integer entries, e.g.
 *    Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed. §28.1)
 *    for its condition number;
 *  - diagonal matrices, whose inverse and condition are exact.
 * Built without LAPACKE (FF_TEST_WITH_LAPACKE=OFF) only the LAPACKE parts are
 * skipped; everything else still runs.
 */
#include <float.h>
#include <string.h>

#include "ff_test.h"
#include "ffcore/ffcore.h"
#include "ff_lu.h"
#include "ff_math.h"

#if defined(FF_TEST_HAVE_LAPACKE) && FF_TEST_HAVE_LAPACKE
#include <lapacke.h>
#define HAVE_LAPACKE 1
#else
#define HAVE_LAPACKE 0
#endif

#define NMAX FF_MAX_SOLVE_DIM

/* Working precision of the library under test (double or float build). */
#define EPS ((double)FF_EPS)

static FfLinsolveWork g_work;
static ff_real g_a[NMAX * NMAX];
static ff_real g_a_copy[NMAX * NMAX];
static ff_real g_b[NMAX + 1];
static ff_real g_b_copy[NMAX + 1];
static ff_real g_x[NMAX + 1];
#if HAVE_LAPACKE
static double g_ad[NMAX * NMAX];
static double g_bd[NMAX];
static double g_inv[NMAX * NMAX];
static double g_worst_diff_over_bound = 0.0;
static double g_worst_rel_diff = 0.0;
#endif

/* Measured figures, printed at the end (the checks are made where measured). */
static double g_worst_backward = 0.0;
static double g_est_ratio_min = 1.0e300;
static double g_est_ratio_max = 0.0;

#if HAVE_LAPACKE
static double norm1_d(int n, const double *m)
{
    double best = 0.0;
    int i;
    int j;
    for (j = 0; j < n; j++) {
        double s = 0.0;
        for (i = 0; i < n; i++) {
            s += fabs(m[i * n + j]);
        }
        if (s > best) {
            best = s;
        }
    }
    return best;
}

static double norm_inf_vec_d(int n, const double *v)
{
    double best = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        if (fabs(v[i]) > best) {
            best = fabs(v[i]);
        }
    }
    return best;
}

#endif

static int all_zero(int n, const ff_real *v)
{
    int i;
    for (i = 0; i < n; i++) {
        if (v[i] != FF_R(0.0)) {
            return 0;
        }
    }
    return 1;
}

static void fill_x(int n, ff_real value)
{
    int i;
    for (i = 0; i < n; i++) {
        g_x[i] = value;
    }
}

#if HAVE_LAPACKE
/* Copy g_a/g_b into double arrays for the references. */
static void to_double(int n)
{
    int i;
    for (i = 0; i < n * n; i++) {
        g_ad[i] = (double)g_a[i];
    }
    for (i = 0; i < n; i++) {
        g_bd[i] = (double)g_b[i];
    }
}

#endif

/*
 * Backward error of x (normwise, infinity norm):
 *   ||b - A x|| / (||A|| ||x|| + ||b||),
 * which a backward-stable solve keeps at O(n eps) whatever the condition
 * (Higham, Thm. 7.1 / §9.3). Evaluated in double.
 */
static double backward_error(int n)
{
    double rmax = 0.0;
    double anorm = 0.0;
    double xn = 0.0;
    double bn = 0.0;
    int i;
    int j;
    for (i = 0; i < n; i++) {
        double r = (double)g_b[i];
        double rs = 0.0;
        for (j = 0; j < n; j++) {
            r -= (double)g_a[i * n + j] * (double)g_x[j];
            rs += fabs((double)g_a[i * n + j]);
        }
        if (fabs(r) > rmax) {
            rmax = fabs(r);
        }
        if (rs > anorm) {
            anorm = rs;
        }
        if (fabs((double)g_x[i]) > xn) {
            xn = fabs((double)g_x[i]);
        }
        if (fabs((double)g_b[i]) > bn) {
            bn = fabs((double)g_b[i]);
        }
    }
    return rmax / (anorm * xn + bn);
}

#if HAVE_LAPACKE
/* True kappa_1 of g_a (n x n) from the LAPACK inverse; -1 if LAPACK fails. */
static double true_cond1(int n)
{
    lapack_int ipiv[NMAX];
    int i;
    for (i = 0; i < n * n; i++) {
        g_inv[i] = (double)g_a[i];
    }
    if (LAPACKE_dgetrf(LAPACK_ROW_MAJOR, n, n, g_inv, n, ipiv) != 0) {
        return -1.0;
    }
    if (LAPACKE_dgetri(LAPACK_ROW_MAJOR, n, g_inv, n, ipiv) != 0) {
        return -1.0;
    }
    to_double(n);
    return norm1_d(n, g_ad) * norm1_d(n, g_inv);
}
#endif

static void record_estimate(double est, double truth)
{
    double ratio = est / truth;
    if (ratio < g_est_ratio_min) {
        g_est_ratio_min = ratio;
    }
    if (ratio > g_est_ratio_max) {
        g_est_ratio_max = ratio;
    }
}

/*
 * Random dense systems, entries uniform in [-1, 1), every n in 1..NMAX,
 * several seeds. Checks against LAPACKE_dgesv:
 *   ||x - x_ref||_inf / ||x_ref||_inf <= 4 n eps kappa_1(A) + 4 eps,
 * the first-order forward-error bound of two backward-stable solves
 * (each within ~n eps kappa of the truth, Higham Thm. 9.4 with the growth
 * factor of random matrices O(1)), and the backward error <= 4 n eps.
 * The condition estimate must be a lower bound of the true kappa_1 (up to
 * rounding) and within a factor 10 of it (Higham 1988 reports it almost
 * always within a factor 3).
 */
static void test_random_against_lapack(void)
{
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    /* row-scaling exponent step: rows scaled by 2^(-3s..3s); kept mild in the
     * float build, whose FF_COND_MAX leaves little room for bad scaling */
    const int scale_step = FF_REAL_IS_FLOAT ? 1 : 3;
    int refused = 0;
    int total = 0;
    int n;
    int trial;
    int i;
    for (n = 1; n <= NMAX; n++) {
        for (trial = 0; trial < 6; trial++) {
            ff_real cond = FF_R(-1.0);
            FfStatus st;
            double bw;
            for (i = 0; i < n * n; i++) {
                g_a[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
            }
            if (trial == 5) {
                /* badly scaled rows: scaling by powers of 2 keeps entries exact */
                for (i = 0; i < n * n; i++) {
                    g_a[i] = g_a[i] * (ff_real)ldexp(1.0, (((i / n) % 7) - 3) * scale_step);
                }
            }
            for (i = 0; i < n; i++) {
                g_b[i] = (ff_real)ff_test_uniform(&seed, -10.0, 10.0);
            }
            memcpy(g_a_copy, g_a, sizeof(g_a));
            memcpy(g_b_copy, g_b, sizeof(g_b));
            fill_x(n, FF_R(7.0));
            total++;
            st = ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work);
            FF_CHECK(memcmp(g_a_copy, g_a, sizeof(g_a)) == 0);
            FF_CHECK(memcmp(g_b_copy, g_b, sizeof(g_b)) == 0);
            if (st != FF_OK) {
                /* Random matrices have a heavy-tailed kappa (P(kappa > n t) ~ 1/t):
                 * a refusal is legitimate only for a genuinely ill-conditioned
                 * one (checked against LAPACK below) and must stay rare. */
                refused++;
                FF_CHECK(st == FF_ERR_ILL_CONDITIONED || st == FF_ERR_SINGULAR);
                FF_CHECK(all_zero(n, g_x));
#if HAVE_LAPACKE
                FF_CHECK(true_cond1(n) > (double)FF_COND_MAX / 10.0);
#endif
                continue;
            }
            bw = backward_error(n);
            if (bw > g_worst_backward) {
                g_worst_backward = bw;
            }
            FF_CHECK(bw <= 4.0 * (double)n * EPS);
            FF_CHECK(cond >= FF_R(1.0) * (ff_real)(1.0 - 1.0e-6));
#if HAVE_LAPACKE
            {
                lapack_int ipiv[NMAX];
                double kappa = true_cond1(n);
                double diff = 0.0;
                double ref_norm;
                double rel;
                double bound;
                to_double(n);
                FF_CHECK(LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, 1, g_ad, n, ipiv, g_bd, 1) == 0);
                for (i = 0; i < n; i++) {
                    double d = fabs((double)g_x[i] - g_bd[i]);
                    if (d > diff) {
                        diff = d;
                    }
                }
                ref_norm = norm_inf_vec_d(n, g_bd);
                rel = diff / ref_norm;
                bound = 4.0 * (double)n * EPS * kappa + 4.0 * EPS;
                FF_CHECK(rel <= bound);
                if (rel > g_worst_rel_diff) {
                    g_worst_rel_diff = rel;
                }
                if (rel / bound > g_worst_diff_over_bound) {
                    g_worst_diff_over_bound = rel / bound;
                }
                FF_CHECK(kappa > 0.0);
                /* lower bound up to the rounding of both computations */
                FF_CHECK((double)cond <= kappa * (1.0 + 1.0e3 * EPS * kappa));
                FF_CHECK((double)cond >= kappa / 10.0);
                record_estimate((double)cond, kappa);
            }
#endif
        }
    }
    /* double build: none expected (kappa of these is < 1e9 << FF_COND_MAX);
     * float build: at most 5% (FF_COND_MAX 1e5 vs kappa ~ 1e3..1e4 at n=48) */
    FF_CHECK(refused <= (FF_REAL_IS_FLOAT ? total / 20 : 0));
    (void)printf("random systems: %d solved, %d refused as ill-conditioned/singular\n",
                 total - refused, refused);
}

/* Closed-form 1-norm condition of the exact n x n Hilbert matrix. */
static double hilbert_exact_cond1(int n)
{
    /* inverse entries (Higham 2nd ed. §28.1):
     * (H^-1)_ij = (-1)^(i+j) (i+j-1) C(n+i-1, n-j) C(n+j-1, n-i) C(i+j-2, i-1)^2,
     * i, j = 1..n; binomials evaluated in double (exact up to 2^53). */
    double colmax_h = 0.0;
    double colmax_inv = 0.0;
    int i;
    int j;
    for (j = 1; j <= n; j++) {
        double sh = 0.0;
        double si = 0.0;
        for (i = 1; i <= n; i++) {
            double c1 = 1.0;
            double c2 = 1.0;
            double c3 = 1.0;
            int k;
            for (k = 1; k <= n - j; k++) {
                c1 = c1 * (double)(n + i - 1 - (n - j) + k) / (double)k;
            }
            for (k = 1; k <= n - i; k++) {
                c2 = c2 * (double)(n + j - 1 - (n - i) + k) / (double)k;
            }
            for (k = 1; k <= i - 1; k++) {
                c3 = c3 * (double)(i + j - 2 - (i - 1) + k) / (double)k;
            }
            sh += 1.0 / (double)(i + j - 1);
            si += (double)(i + j - 1) * c1 * c2 * c3 * c3;
        }
        if (sh > colmax_h) {
            colmax_h = sh;
        }
        if (si > colmax_inv) {
            colmax_inv = si;
        }
    }
    return colmax_h * colmax_inv;
}

/*
 * Hilbert matrices H_ij = 1/(i+j-1), n = 1..13: kappa_1 grows like
 * e^(3.5 n) (n=6: 2.9e7, n=8: 3.4e10, n=9: 1.1e12, n=10: 3.5e13). Expected
 * status from the exact condition: FF_OK well below FF_COND_MAX (x checked
 * by backward error), FF_ERR_ILL_CONDITIONED well above it (x zeroed,
 * estimate still returned); within a factor 10 of FF_COND_MAX either
 * outcome is correct. Beyond kappa ~ 1/eps the rounded matrix may come out
 * singular to working precision: FF_ERR_SINGULAR is then accepted too.
 * The estimate must be within a factor 10 of the true kappa_1 of the stored
 * (rounded) matrix, which agrees with the exact one to ~kappa eps, so the
 * comparison is made where kappa eps < 1e-2.
 */
static void test_hilbert(void)
{
    int n;
    int i;
    int j;
    int saw_ill = 0;
    for (n = 1; n <= 13 && n <= NMAX; n++) {
        ff_real cond = FF_R(-1.0);
        FfStatus st;
        double exact = hilbert_exact_cond1(n);
        for (i = 0; i < n; i++) {
            for (j = 0; j < n; j++) {
                g_a[i * n + j] = FF_R(1.0) / (ff_real)(i + j + 1);
            }
            g_b[i] = FF_R(1.0);
        }
        fill_x(n, FF_R(7.0));
        st = ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work);
        if (st == FF_ERR_ILL_CONDITIONED) {
            saw_ill = 1;
        }
        if (exact * EPS < 1.0e-2) {
            double truth = exact;
#if HAVE_LAPACKE
            double lap = true_cond1(n);
            /* LAPACK inverse of the rounded matrix vs closed form: within ~kappa eps */
            FF_CHECK_REL(lap, exact, 100.0 * exact * EPS + 1.0e-12);
            truth = lap;
#endif
            if (st == FF_OK || st == FF_ERR_ILL_CONDITIONED) {
                FF_CHECK((double)cond >= truth / 10.0);
                FF_CHECK((double)cond <= truth * 1.01);
                record_estimate((double)cond, truth);
            } else {
                FF_CHECK_STATUS(st, FF_OK); /* report the unexpected status */
            }
        }
        if (exact < (double)FF_COND_MAX / 10.0) {
            FF_CHECK_STATUS(st, FF_OK);
            FF_CHECK(backward_error(n) <= 4.0 * (double)n * EPS);
        } else if (exact > (double)FF_COND_MAX * 10.0) {
            FF_CHECK(st == FF_ERR_ILL_CONDITIONED || st == FF_ERR_SINGULAR);
            FF_CHECK(all_zero(n, g_x));
            if (st == FF_ERR_ILL_CONDITIONED) {
                FF_CHECK(cond > (ff_real)FF_COND_MAX);
                FF_CHECK(ff_is_finite(cond) == 1);
            } else {
                FF_CHECK(cond == FF_R(0.0));
            }
        } else {
            FF_CHECK(st == FF_OK || st == FF_ERR_ILL_CONDITIONED);
            if (st == FF_ERR_ILL_CONDITIONED) {
                FF_CHECK(all_zero(n, g_x));
            }
        }
    }
    /* the ill-conditioned path must actually have been exercised */
    FF_CHECK(saw_ill == 1);
}

/*
 * Diagonal matrices: kappa_1 = max d / min d exactly and the estimator is
 * exact on them (it finds the largest column of A^-1). Pins the documented
 * thresholds: a pivot at half FF_PIVOT_REL_TOL (relative to max|A_ij|) is
 * singular, at twice it the matrix is accepted by the elimination but
 * rejected as ill-conditioned, and kappa = FF_COND_MAX / 10 passes.
 * All are scaled by 2^-600 to check that the pivot test is relative.
 */
static void test_diagonal_thresholds(void)
{
    const ff_real scale = (ff_real)(FF_REAL_IS_FLOAT ? ldexp(1.0, -60) : ldexp(1.0, -600));
    ff_real cond = FF_R(-1.0);
    ff_real d_small;
    int n = 3;
    int i;

    memset(g_a, 0, sizeof(g_a));
    g_a[0] = FF_R(1.0) * scale;
    g_a[4] = FF_R(0.5) * scale;
    d_small = (ff_real)(0.5 * FF_PIVOT_REL_TOL) * scale;
    g_a[8] = d_small;
    for (i = 0; i < n; i++) {
        g_b[i] = FF_R(1.0);
    }
    fill_x(n, FF_R(7.0));
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_SINGULAR);
    FF_CHECK(all_zero(n, g_x));
    FF_CHECK(cond == FF_R(0.0));

    g_a[8] = (ff_real)(2.0 * FF_PIVOT_REL_TOL) * scale;
    fill_x(n, FF_R(7.0));
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_ILL_CONDITIONED);
    FF_CHECK(all_zero(n, g_x));
    FF_CHECK_REL(cond, 1.0 / (2.0 * FF_PIVOT_REL_TOL), 10.0 * EPS);

    g_a[8] = (ff_real)(10.0 / FF_COND_MAX) * scale;
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_OK);
    FF_CHECK_REL(cond, FF_COND_MAX / 10.0, 10.0 * EPS);
    FF_CHECK_REL(g_x[0], 1.0 / (double)scale, 4.0 * EPS);
    FF_CHECK_REL(g_x[1], 2.0 / (double)scale, 4.0 * EPS);
    FF_CHECK_REL(g_x[2], 1.0 / (double)g_a[8], 4.0 * EPS);

    /* n = 1: x = b / a exactly, kappa = 1 */
    g_a[0] = FF_R(4.0);
    g_b[0] = FF_R(2.0);
    FF_CHECK_STATUS(ff_linsolve(1, g_a, g_b, g_x, &cond, &g_work), FF_OK);
    FF_CHECK(g_x[0] == FF_R(0.5));
    FF_CHECK(cond == FF_R(1.0));
    g_a[0] = FF_R(0.0);
    FF_CHECK_STATUS(ff_linsolve(1, g_a, g_b, g_x, &cond, &g_work), FF_ERR_SINGULAR);
    FF_CHECK(g_x[0] == FF_R(0.0));
}

/*
 * Exactly singular matrices (singular also in floating point, so the
 * elimination must meet an exactly zero pivot): zero matrix, a zero column,
 * a duplicated row, a column equal to 2 x another (power-of-2 scaling keeps
 * the elimination exact on it), and the classic [1 2 3; 4 5 6; 7 8 9].
 * Then rank-deficient products U V^T (rank k < n): singular in exact
 * arithmetic but only nearly so once rounded; they must be refused
 * (FF_ERR_SINGULAR or, if rounding leaves a pivot above the threshold,
 * FF_ERR_ILL_CONDITIONED), with x zeroed.
 */
static void test_singular(void)
{
    static const ff_real classic[9] = {FF_R(1.0), FF_R(2.0), FF_R(3.0), FF_R(4.0), FF_R(5.0),
                                       FF_R(6.0), FF_R(7.0), FF_R(8.0), FF_R(9.0)};
    static ff_real u[NMAX * NMAX];
    static ff_real v[NMAX * NMAX];
    unsigned long long seed = 12345ULL;
    ff_real cond = FF_R(-1.0);
    int n;
    int kind;
    int i;
    int j;
    int singular_count = 0;
    int lowrank_count = 0;

    for (n = 2; n <= NMAX; n += (n < 8) ? 1 : 7) {
        for (kind = 0; kind < 4; kind++) {
            for (i = 0; i < n * n; i++) {
                g_a[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
            }
            for (i = 0; i < n; i++) {
                g_b[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
            }
            if (kind == 0) {
                memset(g_a, 0, sizeof(g_a));
            } else if (kind == 1) {
                for (i = 0; i < n; i++) {
                    g_a[i * n + (n / 2)] = FF_R(0.0);
                }
            } else if (kind == 2) {
                for (j = 0; j < n; j++) {
                    g_a[(n - 1) * n + j] = g_a[j];
                }
            } else {
                for (i = 0; i < n; i++) {
                    g_a[i * n + (n - 1)] = FF_R(2.0) * g_a[i * n];
                }
            }
            fill_x(n, FF_R(7.0));
            cond = FF_R(-1.0);
            FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_SINGULAR);
            FF_CHECK(all_zero(n, g_x));
            FF_CHECK(cond == FF_R(0.0));
        }
    }
    memcpy(g_a, classic, sizeof(classic));
    g_b[0] = FF_R(1.0);
    g_b[1] = FF_R(2.0);
    g_b[2] = FF_R(3.0);
    fill_x(3, FF_R(7.0));
    FF_CHECK_STATUS(ff_linsolve(3, g_a, g_b, g_x, &cond, &g_work), FF_ERR_SINGULAR);
    FF_CHECK(all_zero(3, g_x));

    for (n = 3; n <= NMAX; n += 5) {
        int k;
        for (k = 1; k < n; k += (n / 3) + 1) {
            FfStatus st;
            for (i = 0; i < n * k; i++) {
                u[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
                v[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
            }
            for (i = 0; i < n; i++) {
                for (j = 0; j < n; j++) {
                    ff_real s = FF_R(0.0);
                    int l;
                    for (l = 0; l < k; l++) {
                        s += u[i * k + l] * v[j * k + l];
                    }
                    g_a[i * n + j] = s;
                }
                g_b[i] = FF_R(1.0);
            }
            fill_x(n, FF_R(7.0));
            st = ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work);
            FF_CHECK(st == FF_ERR_SINGULAR || st == FF_ERR_ILL_CONDITIONED);
            FF_CHECK(all_zero(n, g_x));
            lowrank_count++;
            if (st == FF_ERR_SINGULAR) {
                singular_count++;
            }
        }
    }
    (void)printf("rank-deficient products: %d of %d refused as singular, rest as ill-conditioned\n",
                 singular_count, lowrank_count);
}

/* Every bad-input status, outputs in their documented state. */
static void test_bad_inputs(void)
{
    static ff_real big_x[NMAX + 2];
    ff_real cond = FF_R(-1.0);
    int n = 4;
    int i;

    memset(g_a, 0, sizeof(g_a));
    for (i = 0; i < n; i++) {
        g_a[i * n + i] = FF_R(2.0);
        g_b[i] = FF_R(1.0);
    }

    fill_x(n, FF_R(7.0));
    FF_CHECK_STATUS(ff_linsolve(n, NULL, g_b, g_x, &cond, &g_work), FF_ERR_NULL_POINTER);
    FF_CHECK(all_zero(n, g_x));
    FF_CHECK(cond == FF_R(0.0));
    fill_x(n, FF_R(7.0));
    cond = FF_R(-1.0);
    FF_CHECK_STATUS(ff_linsolve(n, g_a, NULL, g_x, &cond, &g_work), FF_ERR_NULL_POINTER);
    FF_CHECK(all_zero(n, g_x));
    FF_CHECK(cond == FF_R(0.0));
    cond = FF_R(-1.0);
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, NULL, &cond, &g_work), FF_ERR_NULL_POINTER);
    FF_CHECK(cond == FF_R(0.0));
    fill_x(n, FF_R(7.0));
    cond = FF_R(-1.0);
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, NULL), FF_ERR_NULL_POINTER);
    FF_CHECK(all_zero(n, g_x));
    FF_CHECK(cond == FF_R(0.0));
    /* cond_estimate is optional */
    FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, NULL, &g_work), FF_OK);
    FF_CHECK(g_x[0] == FF_R(0.5) && g_x[3] == FF_R(0.5));

    /* dimension out of range: x untouched (its length is not known) */
    for (i = 0; i < NMAX + 2; i++) {
        big_x[i] = FF_R(7.0);
    }
    cond = FF_R(-1.0);
    FF_CHECK_STATUS(ff_linsolve(0, g_a, g_b, big_x, &cond, &g_work), FF_ERR_DIM_RANGE);
    FF_CHECK(cond == FF_R(0.0));
    FF_CHECK_STATUS(ff_linsolve(-3, g_a, g_b, big_x, &cond, &g_work), FF_ERR_DIM_RANGE);
    FF_CHECK_STATUS(ff_linsolve(NMAX + 1, g_a, g_b, big_x, &cond, &g_work), FF_ERR_DIM_RANGE);
    FF_CHECK(big_x[0] == FF_R(7.0) && big_x[NMAX] == FF_R(7.0));
    /* NULL is reported before the dimension */
    FF_CHECK_STATUS(ff_linsolve(0, NULL, g_b, big_x, &cond, &g_work), FF_ERR_NULL_POINTER);

    /* NaN / Inf anywhere in A or b */
    {
        ff_real zero = FF_R(0.0);
        ff_real nan_v = zero / zero;
        ff_real inf_v = FF_R(1.0) / zero;
        int where;
        for (where = 0; where < 4; where++) {
            ff_real saved;
            ff_real *p = (where < 2) ? &g_a[(where == 0) ? 0 : (n * n - 2)] : &g_b[(where == 2) ? 0 : n - 1];
            saved = *p;
            *p = (where % 2 == 0) ? nan_v : inf_v;
            fill_x(n, FF_R(7.0));
            cond = FF_R(-1.0);
            FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_NOT_FINITE);
            FF_CHECK(all_zero(n, g_x));
            FF_CHECK(cond == FF_R(0.0));
            *p = saved;
        }
        *(&g_a[1]) = -inf_v;
        FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_NOT_FINITE);
        g_a[1] = FF_R(0.0);
    }

    /* solution overflowing ff_real: finite inputs, refused rather than returning Inf */
    {
        ff_real big = (ff_real)(FF_REAL_IS_FLOAT ? 1.0e38 : 1.0e308);
        for (i = 0; i < n; i++) {
            g_a[i * n + i] = FF_R(0.25);
            g_b[i] = big;
        }
        fill_x(n, FF_R(7.0));
        FF_CHECK_STATUS(ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work), FF_ERR_NOT_FINITE);
        FF_CHECK(all_zero(n, g_x));
    }
}

/*
 * ff_lu_solve() on small exact-size buffers, as the planner calls it (6x6),
 * compared with ff_linsolve() on the full workspace: must agree bit for bit.
 */
static void test_lu_small_buffers(void)
{
    ff_real a[36];
    ff_real b[6];
    ff_real x[6];
    ff_real lu[36];
    ff_real t1[6];
    ff_real t2[6];
    int perm[6];
    ff_real c1 = FF_R(0.0);
    ff_real c2 = FF_R(0.0);
    unsigned long long seed = 777ULL;
    int i;
    for (i = 0; i < 36; i++) {
        a[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
    }
    for (i = 0; i < 6; i++) {
        b[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
    }
    FF_CHECK_STATUS(ff_lu_solve(6, a, b, x, &c1, lu, perm, t1, t2), FF_OK);
    FF_CHECK_STATUS(ff_linsolve(6, a, b, g_x, &c2, &g_work), FF_OK);
    FF_CHECK(memcmp(x, g_x, sizeof(x)) == 0);
    FF_CHECK(c1 == c2);
    FF_CHECK_STATUS(ff_lu_solve(6, a, b, x, &c1, lu, NULL, t1, t2), FF_ERR_NULL_POINTER);
    FF_CHECK(all_zero(6, x));
}

/*
 * A tiny leading entry: kappa_1 ~ 4, but elimination without row exchanges
 * meets the pivot 1e-20 (refused as singular) or, if accepted, loses x_1
 * entirely. Exact solution of [d 1; 1 1] x = [1; 2]: x_1 = 1/(1-d),
 * x_2 = (1-2d)/(1-d), both 1 to within d = 1e-20 << eps.
 */
static void test_needs_pivoting(void)
{
    ff_real cond = FF_R(0.0);
    g_a[0] = (ff_real)1.0e-20;
    g_a[1] = FF_R(1.0);
    g_a[2] = FF_R(1.0);
    g_a[3] = FF_R(1.0);
    g_b[0] = FF_R(1.0);
    g_b[1] = FF_R(2.0);
    FF_CHECK_STATUS(ff_linsolve(2, g_a, g_b, g_x, &cond, &g_work), FF_OK);
    FF_CHECK_NEAR(g_x[0], 1.0, 2.0 * EPS);
    FF_CHECK_NEAR(g_x[1], 1.0, 2.0 * EPS);
    FF_CHECK_NEAR(cond, 4.0, 1.0e-6);
}

/*
 * Componentwise backward error max_i |b - A x|_i / (|A| |x| + |b|)_i on
 * badly row- and column-scaled systems (entries spanning 2^-30..2^30). One
 * step of fixed-precision refinement makes GEPP componentwise backward
 * stable (Skeel 1980; Higham 2nd ed. Thm. 12.3). The bound 4 eps is
 * empirical: on this fixed family the solver measures ~1.1 eps, while the
 * same code without the refinement step measured ~13 eps (checked when
 * this test was written), so the test detects a missing refinement.
 */
static void test_refinement_componentwise(void)
{
    unsigned long long seed = 99ULL;
    double worst = 0.0;
    int solved = 0;
    int t;
    for (t = 0; t < 200; t++) {
        int n = 2 + (t % (NMAX - 1));
        ff_real cond = FF_R(0.0);
        int i;
        int j;
        for (i = 0; i < n * n; i++) {
            g_a[i] = (ff_real)ff_test_uniform(&seed, -1.0, 1.0);
        }
        for (i = 0; i < n; i++) {
            for (j = 0; j < n; j++) {
                g_a[i * n + j] *= (ff_real)ldexp(1.0, ((i * 7 + j * 13) % 11) * 6 - 30);
            }
        }
        for (i = 0; i < n; i++) {
            g_b[i] = (ff_real)(ff_test_uniform(&seed, -1.0, 1.0) * ldexp(1.0, (i % 5) * 8 - 16));
        }
        if (ff_linsolve(n, g_a, g_b, g_x, &cond, &g_work) == FF_OK) {
            solved++;
            for (i = 0; i < n; i++) {
                double r = (double)g_b[i];
                double d = fabs((double)g_b[i]);
                double e;
                for (j = 0; j < n; j++) {
                    r -= (double)g_a[i * n + j] * (double)g_x[j];
                    d += fabs((double)g_a[i * n + j] * (double)g_x[j]);
                }
                e = fabs(r) / d;
                if (e > worst) {
                    worst = e;
                }
            }
        }
    }
    FF_CHECK(solved >= 50);
    FF_CHECK(worst <= 4.0 * EPS);
    (void)printf("componentwise backward error after refinement: %.3g eps (%d systems)\n",
                 worst / EPS, solved);
}

int main(void)
{
    test_random_against_lapack();
    test_hilbert();
    test_diagonal_thresholds();
    test_singular();
    test_bad_inputs();
    test_lu_small_buffers();
    test_needs_pivoting();
    test_refinement_componentwise();
#if HAVE_LAPACKE
    (void)printf("vs LAPACKE_dgesv: worst relative difference %.3g, worst ratio to bound %.3g\n",
                 g_worst_rel_diff, g_worst_diff_over_bound);
#else
    (void)printf("LAPACKE comparison skipped (built without LAPACKE)\n");
#endif
    (void)printf("worst backward error %.3g (n eps at n=%d: %.3g)\n", g_worst_backward, NMAX,
                 (double)NMAX * EPS);
    (void)printf("cond estimate / true kappa_1: min %.3g, max %.3g\n", g_est_ratio_min,
                 g_est_ratio_max);
    FF_TEST_END();
}
