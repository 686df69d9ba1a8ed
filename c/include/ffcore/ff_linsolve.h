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
 * @def FF_PIVOT_REL_TOL
 * Relative pivot threshold: elimination stops with ::FF_ERR_SINGULAR when a
 * pivot's magnitude is <= FF_PIVOT_REL_TOL * max|A_ij| (the largest entry of
 * the original matrix), i.e. when the matrix is singular to working precision.
 * 1e-14 (about 45 eps) in the double build; 1e-6 (about 8 eps) in the float
 * build, where 1e-14 would lie below rounding level and let exactly singular
 * matrices through as FF_OK. In both builds 1/FF_PIVOT_REL_TOL is well above
 * FF_COND_MAX, so ill-conditioning is normally caught by the condition
 * estimate and the pivot test is the backstop for singularity.
 *
 * @def FF_COND_MAX
 * Largest accepted 1-norm condition estimate: above it ff_linsolve() returns
 * ::FF_ERR_ILL_CONDITIONED. Double build 1e12 (kappa eps ~ 2e-4: roughly
 * fewer than 4 significant digits left in x); float build 1e5 (kappa eps ~
 * 1e-2: fewer than 2 digits left).
 */
#if FF_REAL_IS_FLOAT
#define FF_PIVOT_REL_TOL (1.0e-6)
#define FF_COND_MAX (1.0e5)
#else
#define FF_PIVOT_REL_TOL (1.0e-14)
#define FF_COND_MAX (1.0e12)
#endif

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
 * @param[out] x     solution, n; zeroed on error, except with ::FF_ERR_DIM_RANGE
 *                   (its length is then unknown: left untouched); used as
 *                   scratch during the call, so it may alias neither a nor b
 * @param[out] cond_estimate kappa_1 estimate (may be NULL); set also with
 *                   ::FF_ERR_ILL_CONDITIONED, never Inf or NaN (an estimate
 *                   that overflows is reported as the largest finite ff_real);
 *                   0 on other errors
 * @param[in,out] work caller-owned scratch (may be uninitialised)
 * @return ::FF_OK;
 *         ::FF_ERR_NULL_POINTER a, b, x or work NULL (checked before n);
 *         ::FF_ERR_DIM_RANGE n outside [1, FF_MAX_SOLVE_DIM];
 *         ::FF_ERR_NOT_FINITE NaN/Inf in a or b, or overflow in the
 *         elimination or in x itself (finite but huge b over tiny A);
 *         ::FF_ERR_SINGULAR a pivot <= FF_PIVOT_REL_TOL max|A_ij|;
 *         ::FF_ERR_ILL_CONDITIONED estimate > FF_COND_MAX (x zeroed,
 *         cond_estimate set).
 */
FfStatus ff_linsolve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, FfLinsolveWork *work);

#ifdef __cplusplus
}
#endif

#endif /* FFCORE_FF_LINSOLVE_H */
