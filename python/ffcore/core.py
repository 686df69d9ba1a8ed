"""Typed, documented thin layer over the ffcore C core (CFFI, API mode): every public name.

This module gathers the wrappers, one module per C header: :mod:`ffcore.orbit` (ff_orbit.h),
:mod:`ffcore.th` (ff_th.h), :mod:`ffcore.linear` (ff_linsolve.h), :mod:`ffcore.clamp`
(ff_clamp.h), :mod:`ffcore.eo` (ff_eo.h), :mod:`ffcore.lvlh` (ff_lvlh.h), :mod:`ffcore.pmp`
(ff_pontryagin.h), :mod:`ffcore.guidance` (ff_guidance.h), and the statuses of ff_types.h as
exceptions (:mod:`ffcore._errors`); ``ffcore.core.X is ffcore.<module>.X``. Every function
calls the same C code as the flight build. Conventions:

* SI units: metres, seconds, radians, m/s, m/s^2, m^3/s^2.
* Frame RSW: x radial (R), y along-track (S), z along the orbital angular
  momentum (W). Physical relative states are ``[x, y, z, vx, vy, vz]`` in m and
  m/s, velocities d/dt in the rotating frame. Pseudo states (Cho, Park & Choi
  2008, eq. 2) are ``[x~, y~, z~, x~', y~', z~']`` with x~ = (rho/Gamma) x in
  m s^-1/2 and ' = d/dtheta.
* True anomalies are *unwrapped* (theta = 2 pi + 0.3 is on the second
  revolution); time is measured from the perigee passage at theta = 0.
* 6x6 matrices are returned as numpy arrays of shape (6, 6) (the C side uses
  row-major arrays of 36 reals).
* Every C call is followed by one status check: a non-zero status raises a
  subclass of :class:`FfcoreError` that keeps the C status ``.code``, the C
  message ``.message`` and the Python argument it points at, ``.argument``
  (e.g. ``"initial[3]"`` for a NaN element; None when the status names no single
  argument, such as a result that overflows). What the C side cannot see is
  refused before the call: ``TypeError`` for a value that is not a real number
  (None, str, bool, complex) or an integer argument that is not an integer,
  or an object of the wrong class; ``ValueError`` for a wrong array shape. An
  integer too large for the C ``int`` gets the range status of its argument
  (e.g. StepsRangeError). docs/errors.md, "Through Python and the CLI", lists
  the mapping; tests/python/test_errors_api.py checks it row by row.
"""

from . import _errors, clamp, eo, guidance, linear, lvlh, orbit, pmp, th
from ._cdata import VERSION
from ._errors import *  # noqa: F401,F403 - the exception classes, built from the C status list
from .clamp import *  # noqa: F401,F403
from .eo import *  # noqa: F401,F403
from .guidance import *  # noqa: F401,F403
from .linear import *  # noqa: F401,F403
from .lvlh import *  # noqa: F401,F403
from .orbit import *  # noqa: F401,F403
from .pmp import *  # noqa: F401,F403
from .th import *  # noqa: F401,F403

# The C binding and the helpers core.py defined before the split, under their old names: not
# API (underscored), kept so that code which reached into ffcore.core still imports.
from ._cdata import (_INT_BITS, _INT_MAX, _INT_MIN, _KIND_NAMES, MAT6 as _MAT6, N6 as _N6, Scalar,  # noqa: F401
                     array_in as _array_in, array_out as _array_out, choice as _choice,
                     elementwise as _elementwise, index as _index, reals as _reals, scalar as _scalar,
                     unpack as _unpack)
from ._errors import (_CLASS_BY_CODE, _ERROR_CLASSES, _SUFFIX_OF_CODE, Culprits as _Culprits,  # noqa: F401
                      check as _check, culprits as _culprits, first_non_finite as _first_non_finite,
                      larger as _larger)
from ._ffcore_cffi import ffi, lib  # noqa: F401
from .clamp import _CLAMP_MODES  # noqa: F401
from .lvlh import _batched, _state_map  # noqa: F401
from .orbit import _orbit_c  # noqa: F401
from .pmp import (_AVOID_MODES, _DISCRETIZATIONS, _MIN_MASS_KG, _fill_avoidance, _mass_culprit,  # noqa: F401
                  _masses, _pmp_call, _states)
from .th import _ecc_matrix, _orbit_matrix  # noqa: F401

__all__ = ["VERSION"] + [name for module in (_errors, orbit, th, linear, clamp, eo, lvlh, pmp, guidance)
                         for name in module.__all__]
