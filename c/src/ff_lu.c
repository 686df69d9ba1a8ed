/**
 * @file ff_lu.c
 * @brief Gaussian elimination with partial pivoting, 1-norm condition
 *        estimate and one step of iterative refinement, on caller buffers.
 *
 * Storage: every matrix is row-major with leading dimension n, element (i, j)
 * at index i*n + j. The factorisation is P A = L U with L unit lower
 * triangular (multipliers stored below the diagonal of @c lu) and U upper
 * triangular (on and above the diagonal); perm[k] is the row of A that ended
 * up in row k.
 *
 * Order of work (chosen so that three n-vectors of scratch suffice, x being
 * one of them until the solution is computed):
 *  1. argument checks, max|A_ij| and ||A||_1, finiteness of A and b;
 *  2. elimination with the relative pivot test (FF_PIVOT_REL_TOL);
 *  3. ||A^-1||_1 estimate (Hager 1984, Higham 1988 Alg. 4.1, i.e. LAPACK
 *     dlacn2 as called by dgecon), using x, tmp and tmp2 as scratch;
 *  4. solve, then one step of refinement r = b - A x, x += A^-1 r.
 */
#include <float.h>
#include <stddef.h>

#include "ff_lu.h"
#include "ff_math.h"
#include "ffcore/ff_linsolve.h"

/** Iteration limit of the norm estimator (LAPACK dlacn2 uses ITMAX = 5). */
#define FF_LU_EST_ITMAX 5

/** Largest finite ff_real: reported as the estimate when the true one overflows. */
#if FF_REAL_IS_FLOAT
#define FF_LU_REAL_MAX FLT_MAX
#else
#define FF_LU_REAL_MAX DBL_MAX
#endif

/**
 * Solve A out = in with the factors (P A = L U): out = U^-1 L^-1 P in.
 * @p in and @p out must not alias; @p in is not modified.
 */
static void ff_lu_apply_inverse(int n, const ff_real *lu, const int *perm, const ff_real *in,
                                ff_real *out)
{
    int i;
    int j;

    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        out[i] = in[perm[i]];
    }
    /* forward substitution with unit lower triangular L */
    for (i = 1; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        ff_real s = out[i];
        for (j = 0; (j < FF_MAX_SOLVE_DIM) && (j < i); j++) {
            s -= lu[(i * n) + j] * out[j];
        }
        out[i] = s;
    }
    /* back substitution with U (pivots checked non-zero by the caller) */
    for (i = n - 1; (i >= 0) && (i < FF_MAX_SOLVE_DIM); i--) {
        ff_real s = out[i];
        for (j = i + 1; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
            s -= lu[(i * n) + j] * out[j];
        }
        out[i] = s / lu[(i * n) + i];
    }
}

/**
 * Solve A^T out = in with the factors: A^T = U^T L^T P, so
 * out = P^T L^-T U^-T in. @p in is overwritten (used as the work vector);
 * @p in and @p out must not alias.
 */
static void ff_lu_apply_inverse_transpose(int n, const ff_real *lu, const int *perm, ff_real *in,
                                          ff_real *out)
{
    int i;
    int j;

    /* forward substitution with U^T (lower triangular, diagonal of U) */
    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        ff_real s = in[i];
        for (j = 0; (j < FF_MAX_SOLVE_DIM) && (j < i); j++) {
            s -= lu[(j * n) + i] * in[j];
        }
        in[i] = s / lu[(i * n) + i];
    }
    /* back substitution with L^T (unit upper triangular) */
    for (i = n - 2; (i >= 0) && (i < FF_MAX_SOLVE_DIM); i--) {
        ff_real s = in[i];
        for (j = i + 1; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
            s -= lu[(j * n) + i] * in[j];
        }
        in[i] = s;
    }
    /* out = P^T v: out[perm[i]] = v[i] */
    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        out[perm[i]] = in[i];
    }
}

/** ||v||_1. */
static ff_real ff_lu_norm1(int n, const ff_real *v)
{
    ff_real s = FF_R(0.0);
    int i;

    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        s += FF_FABS(v[i]);
    }
    return s;
}

/** Index of the first entry of largest magnitude (as BLAS idamax). */
static int ff_lu_argmax_abs(int n, const ff_real *v)
{
    int best = 0;
    ff_real best_abs = FF_FABS(v[0]);
    int i;

    for (i = 1; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        if (FF_FABS(v[i]) > best_abs) {
            best_abs = FF_FABS(v[i]);
            best = i;
        } else {
            /* keep the first maximum */
        }
    }
    return best;
}

/** sign(v) with sign(0) = +1, as dlacn2. */
static ff_real ff_lu_sign(ff_real v)
{
    return (v >= FF_R(0.0)) ? FF_R(1.0) : FF_R(-1.0);
}

/**
 * The final test vector of ff_lu_inverse_norm1_estimate(): v_i = (-1)^i (1 + i/(n-1)),
 * ||v||_1 = 3n/2, scaled to unit 1-norm before A^-1 is applied (dlacn2 scales after:
 * ||A^-1 v||_1 can overflow while the estimate 2 ||A^-1 v||_1 / (3n) does not, e.g.
 * A = 1e-308 I, whose kappa_1 is 1). Returns the larger of @p est and that estimate (n >= 2).
 */
static ff_real ff_lu_est_alternating(int n, const ff_real *lu, const int *perm, ff_real est,
                                     ff_real *xv, ff_real *yv)
{
    ff_real alt = FF_R(2.0) / (FF_R(3.0) * (ff_real)n);
    ff_real est_new;
    ff_real result = est;
    int i;
    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        xv[i] = alt * (FF_R(1.0) + ((ff_real)i / ((ff_real)n - FF_R(1.0))));
        alt = -alt;
    }
    ff_lu_apply_inverse(n, lu, perm, xv, yv);
    est_new = ff_lu_norm1(n, yv);
    if ((est_new > est) || (ff_is_finite(est_new) == 0)) {
        result = est_new;
    } else {
        /* keep est */
    }
    return result;
}

/**
 * Estimate ||A^-1||_1 from the factors (Higham 1988, Algorithm 4.1; the
 * control flow of LAPACK dlacn2 with ITMAX = FF_LU_EST_ITMAX, including its
 * final alternating-sign test vector). Every estimate is ||A^-1 v||_1 for a
 * unit-1-norm v, hence a lower bound; the largest one seen is returned.
 * Scratch: xv, yv, sv (n each). May return +Inf or NaN on overflow.
 */
static ff_real ff_lu_inverse_norm1_estimate(int n, const ff_real *lu, const int *perm,
                                            ff_real *xv, ff_real *yv, ff_real *sv)
{
    ff_real est;
    ff_real est_new;
    int i;
    int iter;
    int j;
    int j_last;
    int same_signs;
    int stop = 0;

    /* v = (1/n, ..., 1/n) */
    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        xv[i] = FF_R(1.0) / (ff_real)n;
    }
    ff_lu_apply_inverse(n, lu, perm, xv, yv);
    est = ff_lu_norm1(n, yv);

    if (n == 1) {
        /* A^-1 is the scalar 1/u_00: the estimate is exact */
        stop = 2;
    } else if (ff_is_finite(est) == 0) {
        /* overflow already: nothing better to find */
        stop = 1;
    } else {
        for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            sv[i] = ff_lu_sign(yv[i]);
            xv[i] = sv[i];
        }
        ff_lu_apply_inverse_transpose(n, lu, perm, xv, yv);
        j = ff_lu_argmax_abs(n, yv);

        for (iter = 2; (iter <= FF_LU_EST_ITMAX) && (stop == 0); iter++) {
            for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
                xv[i] = (i == j) ? FF_R(1.0) : FF_R(0.0);
            }
            ff_lu_apply_inverse(n, lu, perm, xv, yv);
            est_new = ff_lu_norm1(n, yv);

            same_signs = 1;
            for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
                if (ff_lu_sign(yv[i]) != sv[i]) {
                    same_signs = 0;
                } else {
                    /* sign unchanged */
                }
            }
            if (ff_is_finite(est_new) == 0) {
                /* overflow: stop, the caller reports the largest representable value */
                est = est_new;
                stop = 1;
            } else if (same_signs != 0) {
                /* repeated sign vector: converged */
                if (est_new > est) {
                    est = est_new;
                } else {
                    /* keep the larger lower bound */
                }
                stop = 1;
            } else if (est_new <= est) {
                /* estimate did not grow: cycling, keep the earlier (larger) bound */
                stop = 1;
            } else {
                est = est_new;
                for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
                    sv[i] = ff_lu_sign(yv[i]);
                    xv[i] = sv[i];
                }
                ff_lu_apply_inverse_transpose(n, lu, perm, xv, yv);
                j_last = j;
                j = ff_lu_argmax_abs(n, yv);
                if (!(FF_FABS(yv[j_last]) < FF_FABS(yv[j]))) {
                    /* the gradient picks no better column: converged */
                    stop = 1;
                } else {
                    /* another column to try */
                }
            }
        }
    }

    if ((stop != 2) && (ff_is_finite(est) != 0)) {
        est = ff_lu_est_alternating(n, lu, perm, est, xv, yv);
    } else {
        /* n == 1 (exact) or overflow: nothing to add */
    }
    return est;
}

/** Zero the outputs of a failed call (x only when its length n is valid). */
static void ff_lu_zero_outputs(int n, ff_real *x, ff_real *cond_estimate)
{
    int i;

    if ((x != NULL) && (n >= 1) && (n <= FF_MAX_SOLVE_DIM)) {
        for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            x[i] = FF_R(0.0);
        }
    } else {
        /* length unknown or no buffer: x untouched */
    }
    if (cond_estimate != NULL) {
        *cond_estimate = FF_R(0.0);
    } else {
        /* optional output not requested */
    }
}

/** Check finiteness of A and b; compute max|A_ij| and ||A||_1 (max column sum). */
static FfStatus ff_lu_scan_inputs(int n, const ff_real *a, const ff_real *b, ff_real *amax,
                                  ff_real *anorm1)
{
    FfStatus status = FF_OK;
    ff_real m = FF_R(0.0);
    ff_real cmax = FF_R(0.0);
    int i;
    int j;

    for (j = 0; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
        ff_real col = FF_R(0.0);
        for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            ff_real v = a[(i * n) + j];
            if (ff_is_finite(v) == 0) {
                status = FF_ERR_NOT_FINITE;
            } else {
                ff_real av = FF_FABS(v);
                col += av;
                if (av > m) {
                    m = av;
                } else {
                    /* not a new maximum */
                }
            }
        }
        if (col > cmax) {
            cmax = col;
        } else {
            /* not a new maximum */
        }
        if (ff_is_finite(b[j]) == 0) {
            status = FF_ERR_NOT_FINITE;
        } else {
            /* finite */
        }
    }
    *amax = m;
    *anorm1 = cmax;
    return status;
}

/**
 * In-place elimination with partial pivoting on lu (already holding A).
 * Returns FF_ERR_SINGULAR when a pivot is <= FF_PIVOT_REL_TOL * amax and
 * FF_ERR_NOT_FINITE when the elimination overflowed.
 */
static FfStatus ff_lu_factor(int n, ff_real amax, ff_real *lu, int *perm)
{
    const ff_real threshold = FF_R(FF_PIVOT_REL_TOL) * amax;
    FfStatus status = FF_OK;
    int i;
    int j;
    int k;

    for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
        perm[i] = i;
    }
    for (k = 0; (k < FF_MAX_SOLVE_DIM) && (k < n) && (status == FF_OK); k++) {
        int p = k;
        ff_real pabs = FF_FABS(lu[(k * n) + k]);
        for (i = k + 1; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            if (FF_FABS(lu[(i * n) + k]) > pabs) {
                pabs = FF_FABS(lu[(i * n) + k]);
                p = i;
            } else {
                /* keep the first largest */
            }
        }
        if (ff_is_finite(pabs) == 0) {
            status = FF_ERR_NOT_FINITE;
        } else if (pabs <= threshold) {
            status = FF_ERR_SINGULAR;
        } else {
            if (p != k) {
                int t = perm[k];
                perm[k] = perm[p];
                perm[p] = t;
                for (j = 0; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
                    ff_real v = lu[(k * n) + j];
                    lu[(k * n) + j] = lu[(p * n) + j];
                    lu[(p * n) + j] = v;
                }
            } else {
                /* pivot already in place */
            }
            for (i = k + 1; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
                ff_real l = lu[(i * n) + k] / lu[(k * n) + k];
                lu[(i * n) + k] = l;
                for (j = k + 1; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
                    lu[(i * n) + j] -= l * lu[(k * n) + j];
                }
            }
        }
    }
    return status;
}

FfStatus ff_lu_solve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, ff_real *lu, int *perm, ff_real *tmp,
                     ff_real *tmp2)
{
    FfStatus status = FF_OK;
    ff_real amax = FF_R(0.0);
    ff_real anorm1 = FF_R(0.0);
    ff_real cond = FF_R(0.0);
    int i;
    int j;

    if ((a == NULL) || (b == NULL) || (x == NULL) || (lu == NULL) || (perm == NULL) ||
        (tmp == NULL) || (tmp2 == NULL)) {
        status = FF_ERR_NULL_POINTER;
    } else if ((n < 1) || (n > FF_MAX_SOLVE_DIM)) {
        status = FF_ERR_DIM_RANGE;
    } else {
        status = ff_lu_scan_inputs(n, a, b, &amax, &anorm1);
    }

    if (status == FF_OK) {
        for (i = 0; (i < (FF_MAX_SOLVE_DIM * FF_MAX_SOLVE_DIM)) && (i < (n * n)); i++) {
            lu[i] = a[i];
        }
        status = ff_lu_factor(n, amax, lu, perm);
    } else {
        /* argument error: no work */
    }

    if (status == FF_OK) {
        /* kappa_1 = ||A||_1 ||A^-1||_1, x used as scratch */
        cond = anorm1 * ff_lu_inverse_norm1_estimate(n, lu, perm, x, tmp, tmp2);
        if (ff_is_finite(cond) == 0) {
            /* overflow (or NaN from it): as ill-conditioned as can be represented */
            cond = FF_LU_REAL_MAX;
        } else {
            /* representable estimate */
        }
        if (cond > FF_R(FF_COND_MAX)) {
            status = FF_ERR_ILL_CONDITIONED;
        } else {
            /* well enough conditioned */
        }
    } else {
        /* no factors */
    }

    if (status == FF_OK) {
        ff_lu_apply_inverse(n, lu, perm, b, x);
        /* one step of refinement with the original A: tmp = r = b - A x */
        for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            ff_real r = b[i];
            for (j = 0; (j < FF_MAX_SOLVE_DIM) && (j < n); j++) {
                r -= a[(i * n) + j] * x[j];
            }
            tmp[i] = r;
        }
        ff_lu_apply_inverse(n, lu, perm, tmp, tmp2);
        for (i = 0; (i < FF_MAX_SOLVE_DIM) && (i < n); i++) {
            x[i] += tmp2[i];
            if (ff_is_finite(x[i]) == 0) {
                /* the solution itself overflows ff_real (huge b or tiny A) */
                status = FF_ERR_NOT_FINITE;
            } else {
                /* representable */
            }
        }
    } else {
        /* no solve */
    }

    if (status == FF_OK) {
        if (cond_estimate != NULL) {
            *cond_estimate = cond;
        } else {
            /* optional output not requested */
        }
    } else if (status == FF_ERR_ILL_CONDITIONED) {
        ff_lu_zero_outputs(n, x, cond_estimate);
        if (cond_estimate != NULL) {
            *cond_estimate = cond;
        } else {
            /* optional output not requested */
        }
    } else {
        ff_lu_zero_outputs(n, x, cond_estimate);
    }
    return status;
}
