"""Thrust clamping: per-axis dead band and saturation, or on the norm (C ``ff_clamp.h``).
"""

from __future__ import annotations

from typing import Tuple

import numpy as np
import numpy.typing as npt

from ._cdata import (Scalar, array_in as _array_in, array_out as _array_out, choice as _choice,
                     scalar as _scalar)
from ._errors import check as _check, culprits as _culprits, thrust_limits_culprit as _thrust_culprit
from ._ffcore_cffi import ffi, lib

__all__ = ["clamp_thrust"]

_CLAMP_MODES = {"axis": "FF_CLAMP_PER_AXIS", "norm": "FF_CLAMP_NORM"}


def clamp_thrust(u: npt.ArrayLike, u_min: Scalar, u_max: Scalar,
                 mode: str = "axis") -> Tuple[np.ndarray, bool]:
    """Clamp a thrust command (any consistent unit, any frame).

    Args:
        u: command, 3 components.
        u_min: dead band (>= 0): smaller components (``"axis"``) or norm (``"norm"``) become 0.
        u_max: saturation (>= u_min).
        mode: ``"axis"`` (per component, Dumitriu et al. eq. 9) or ``"norm"``
            (on the norm, direction kept).

    Returns:
        (u_clamped, clamped): the clamped command and whether anything changed.

    Raises:
        ThrustLimitsError, NotFiniteError, BadModeError (unknown mode).
    """
    _choice(mode, "mode", _CLAMP_MODES)
    uin, ubuf = _array_in(u, (3,), "u")
    lo, hi = _scalar(u_min, "u_min"), _scalar(u_max, "u_max")
    out, obuf = _array_out((3,))
    clamped = ffi.new("int *")
    _check(lib.ff_clamp_thrust(getattr(lib, _CLAMP_MODES[mode]), ubuf, lo, hi, obuf, clamped),
           "u_min=%r, u_max=%r, mode=%r" % (lo, hi, mode), (("u", uin), ("u_min", lo), ("u_max", hi)),
           _culprits(THRUST_LIMITS=_thrust_culprit(lo, hi)))
    return out, bool(clamped[0])
