/**
 * @file ff_linsolve.c
 * @brief ff_linsolve(): the public dense solver, on the FF_MAX_SOLVE_DIM
 *        workspace FfLinsolveWork; all the numerical work is in ff_lu_solve().
 */
#include <stddef.h>

#include "ffcore/ff_linsolve.h"
#include "ff_lu.h"

FfStatus ff_linsolve(int n, const ff_real *a, const ff_real *b, ff_real *x,
                     ff_real *cond_estimate, FfLinsolveWork *work)
{
    FfStatus status;

    if (work == NULL) {
        /* outputs still put in their documented error state */
        status = ff_lu_solve(n, a, b, x, cond_estimate, NULL, NULL, NULL, NULL);
    } else {
        status = ff_lu_solve(n, a, b, x, cond_estimate, work->lu, work->perm, work->tmp,
                             work->tmp2);
    }
    return status;
}
