"""Dense linear solve with a condition estimate (C ``ff_linsolve.h``).
"""

from __future__ import annotations

from typing import Tuple

import numpy as np
import numpy.typing as npt

from ._cdata import array_in as _array_in, array_out as _array_out, reals as _reals
from ._errors import IllConditionedError, check as _check, culprits as _culprits
from ._ffcore_cffi import ffi, lib

__all__ = ["MAX_SOLVE_DIM", "PIVOT_REL_TOL", "COND_MAX", "linsolve"]

#: Largest dimension accepted by :func:`linsolve` (FF_MAX_SOLVE_DIM).
MAX_SOLVE_DIM: int = int(lib.FF_MAX_SOLVE_DIM)
#: Relative pivot threshold of :func:`linsolve` (FF_PIVOT_REL_TOL).
PIVOT_REL_TOL: float = float(lib.FF_PIVOT_REL_TOL)
#: Largest accepted condition estimate of :func:`linsolve` (FF_COND_MAX).
COND_MAX: float = float(lib.FF_COND_MAX)


def linsolve(a: npt.ArrayLike, b: npt.ArrayLike) -> Tuple[np.ndarray, float]:
    """Solve A x = b with ffcore's dense solver (partial pivoting, one refinement step).

    Args:
        a: (n, n) matrix, 1 <= n <= MAX_SOLVE_DIM.
        b: (n,) right-hand side.

    Returns:
        (x, cond): the solution and the 1-norm condition estimate of A.

    Raises:
        DimensionRangeError, NotFiniteError, SingularMatrixError,
        IllConditionedError (its ``cond_estimate`` is set), ValueError for
        inconsistent shapes.
    """
    amat = np.ascontiguousarray(_reals(a, "a"))
    if amat.ndim != 2 or amat.shape[0] != amat.shape[1]:
        raise ValueError("a must be a square matrix, got shape %s" % (amat.shape,))
    n = amat.shape[0]
    abuf = ffi.from_buffer("double[]", amat)
    bvec, bbuf = _array_in(b, (n,), "b")
    x, xbuf = _array_out((n,))
    cond = ffi.new("double *")
    work = ffi.new("FfLinsolveWork *")
    try:
        _check(lib.ff_linsolve(n, abuf, bbuf, xbuf, cond, work), "n=%d" % n, (("a", amat), ("b", bvec)),
               _culprits(DIM_RANGE="a", SINGULAR="a", ILL_CONDITIONED="a"))
    except IllConditionedError as err:
        err.cond_estimate = float(cond[0])
        raise
    return x, float(cond[0])
