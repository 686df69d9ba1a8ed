/**
 * @file ff_linsolve.h
 * @brief Dense linear solve A x = b by Gaussian elimination with partial
 *        pivoting, with singularity detection and a condition estimate.
 */
#ifndef FFCORE_FF_LINSOLVE_H
#define FFCORE_FF_LINSOLVE_H

#include "ffcore/ff_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Relative pivot threshold: elimination stops with ::FF_ERR_SINGULAR when a
 * pivot's magnitude is <= FF_PIVOT_REL_TOL * max|A_ij| (the largest entry of
 * the original matrix), i.e. when the matrix is singular to working precision.
 */
#define FF_PIVOT_REL_TOL (1.0e-14)

/**
 * Largest accepted 1-norm condition estimate: above it ff_linsolve() returns
 * ::FF_ERR_ILL_CONDITIONED (roughly: fewer than 4 significant digits left in x).
 */
#define FF_COND_MAX (1.0e12)

/** Caller-owned workspace of ff_linsolve(); no initialisation needed. */
typedef struct {
    ff_real lu[FF_MAX_SOLVE_DIM * FF_MAX_SOLVE_DIM]; /**< LU factors, row-major */
    ff_real tmp[FF_MAX_SOLVE_DIM];                   /**< scratch vector */
    ff_real tmp2[FF_MAX_SOLVE_DIM];                  /**< scratch vector */
    int perm[FF_MAX_SOLVE_DIM];                      /**< row permutation */
} FfLinsolveWork;

/**
 * @brief Solve A x = b, n <= FF_MAX_SOLVE_DIM.
 *
 * Gaussian elimination with partial pivoting on a copy of A in @p work, then
 * a 1-norm condition estimate kappa_1(A) ~ ||A||_1 ||A^-1||_1 (Hager-Higham
 * estimator, as LAPACK's dgecon) and one step of iterative refinement.
 * @param[in]  n     dimension, 1 <= n <= FF_MAX_SOLVE_DIM
 * @param[in]  a     n x n row-major (not modified)
 * @param[in]  b     right-hand side, n (not modified; may not alias x)
 * @param[out] x     solution, n; zeroed on error
 * @param[out] cond_estimate kappa_1 estimate (may be NULL); set also with
 *                   ::FF_ERR_ILL_CONDITIONED, +Inf-free: 0 on other errors
 * @param[in,out] work caller-owned scratch
 * @return ::FF_OK; ::FF_ERR_NULL_POINTER; ::FF_ERR_DIM_RANGE; ::FF_ERR_NOT_FINITE;
 *         ::FF_ERR_SINGULAR; ::FF_ERR_ILL_CONDITIONED (x zeroed).
 */
FfStatus ff_linsolve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, FfLinsolveWork *work);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_LINSOLVE_H */
