/**
 * @file ff_lu.h
 * @brief Private: Gaussian elimination with partial pivoting on caller buffers.
 *
 * Shared by ff_linsolve() (FF_MAX_SOLVE_DIM workspace) and the planners
 * (small fixed workspaces), so that one elimination routine serves all.
 */
#ifndef FFCORE_FF_LU_H
#define FFCORE_FF_LU_H

#include "ffcore/ff_types.h"

/**
 * @brief Solve A x = b with the same contract as ff_linsolve(), on buffers the
 *        caller sizes: lu holds n*n reals, perm n ints, tmp and tmp2 n reals.
 *        n must be in [1, FF_MAX_SOLVE_DIM]; arguments are checked as in ff_linsolve().
 */
FfStatus ff_lu_solve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, ff_real *lu, int *perm, ff_real *tmp,
                     ff_real *tmp2);

#endif /* FFCORE_FF_LU_H */
