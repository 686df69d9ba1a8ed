"""Typed, documented thin layer over the ffcore C core (CFFI, API mode).

Every function here calls the same C code as the flight build. Conventions:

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

from __future__ import annotations

import math
import numbers
import operator
from dataclasses import dataclass
from typing import Any, Callable, Dict, Optional, Sequence, Tuple, Type, Union

import numpy as np
import numpy.typing as npt

from ._ffcore_cffi import ffi, lib

__all__ = [
    "MU_EARTH", "DEFAULT_NODES", "MAX_NODES", "GL_ORDER", "MAX_SPAN_REV", "MAX_SOLVE_DIM",
    "STATE_DIM", "DELTA_V_NODE_FACTOR", "PIVOT_REL_TOL", "COND_MAX", "VERSION",
    "FfcoreError", "NullPointerError", "NotFiniteError", "SemiMajorAxisRangeError",
    "EccentricityRangeError", "GravParameterRangeError", "AngleOrderError", "SpanRangeError",
    "NodesRangeError", "DimensionRangeError", "SingularMatrixError", "IllConditionedError",
    "NoConvergenceError", "ThrustLimitsError", "NotInitialisedError", "OutOfRangeError",
    "BadModeError", "SpacecraftRangeError", "StepsRangeError", "MassRangeError", "BufferSizeError",
    "RhoMinRangeError", "WeightRangeError", "RelaxationRangeError", "IterationsRangeError",
    "ToleranceRangeError", "ContinuationRangeError", "ScheduleRangeError",
    "error_for_status", "check_status", "status_message",
    "Orbit", "phi", "psi", "phi_inverse", "stm", "c_matrix", "c_inverse", "s_matrix",
    "physical_to_pseudo", "pseudo_to_physical", "linsolve", "clamp_thrust", "Plan", "plan",
    "MAX_SPACECRAFT", "MAX_STEPS", "PMP_MIN_STEPS", "PMP_DEFAULT_STEPS",
    "lvlh_input_scale", "lvlh_a_blocks", "lvlh_a_matrix", "lvlh_stm", "rsw_to_lvlh_vector",
    "lvlh_to_rsw_vector", "rsw_dt_to_lvlh_dtheta", "lvlh_dtheta_to_rsw_dt", "lvlh_dt_to_dtheta",
    "lvlh_dtheta_to_dt", "lvlh_xyz_to_paper_order", "lvlh_paper_order_to_xyz", "PmpPlan", "pmp_plan",
    "has_avoidance", "has_guidance", "avoidance_unit_weight", "Avoidance", "PmpAvoider",
    "PmpAvoidReport", "pmp_plan_avoid", "GUIDANCE_MIN_STEPS", "GuidanceConfig", "Guidance",
]

Scalar = Union[float, int, np.floating, np.integer]

# The binding is written for the double build (the CMake default, which the
# package build reads). A float build would need a float32 binding: refuse it.
if lib.FF_REAL_IS_FLOAT != 0 or ffi.sizeof("ff_real") != ffi.sizeof("double"):
    raise ImportError("ffcore._ffcore_cffi was built with FF_REAL=float; the Python layer needs double")

#: Earth's gravitational parameter [m^3/s^2] (FF_MU_EARTH_M3S2, Cho et al. 2008).
MU_EARTH: float = float(lib.FF_MU_EARTH_M3S2)
#: Default quadrature nodes per revolution of eccentric anomaly (FF_DEFAULT_NODES).
DEFAULT_NODES: int = int(lib.FF_DEFAULT_NODES)
#: Largest quadrature node count per revolution of E (FF_MAX_NODES).
MAX_NODES: int = int(lib.FF_MAX_NODES)
#: Gauss-Legendre nodes per panel; node counts must be multiples of it (FF_GL_ORDER).
GL_ORDER: int = int(lib.FF_GL_ORDER)
#: Longest manoeuvre in revolutions (FF_MAX_SPAN_REV).
MAX_SPAN_REV: int = int(lib.FF_MAX_SPAN_REV)
#: Largest dimension accepted by :func:`linsolve` (FF_MAX_SOLVE_DIM).
MAX_SOLVE_DIM: int = int(lib.FF_MAX_SOLVE_DIM)
#: Dimension of a relative state (FF_STATE_DIM).
STATE_DIM: int = int(lib.FF_STATE_DIM)
#: Relative pivot threshold of :func:`linsolve` (FF_PIVOT_REL_TOL).
PIVOT_REL_TOL: float = float(lib.FF_PIVOT_REL_TOL)
#: Largest accepted condition estimate of :func:`linsolve` (FF_COND_MAX).
COND_MAX: float = float(lib.FF_COND_MAX)
#: Version of the C core, (major, minor, patch).
VERSION: Tuple[int, int, int] = (int(lib.FFCORE_VERSION_MAJOR), int(lib.FFCORE_VERSION_MINOR),
                                 int(lib.FFCORE_VERSION_PATCH))
#: :attr:`Plan.delta_v` integrates |T| with this many times the plan's node
#: count (capped at MAX_NODES): |T| has kinks where a component of T changes
#: sign, so the quadrature converges more slowly than the smooth S~ integral.
DELTA_V_NODE_FACTOR: int = 8

_N6 = 6
_MAT6 = 36


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------
class FfcoreError(Exception):
    """A C function of ffcore returned a status other than FF_OK.

    Attributes:
        code: the C ``FfStatus`` value (int).
        message: the C message of that status (``ff_status_message``).
        detail: optional context added by the Python layer (argument values), or None.
        argument: the Python argument the status points at (``"ecc"``, ``"masses[1]"``,
            ``"avoidance.rho_min"``, ...), or None when no single argument is at fault.
    """

    #: C name of the status this class stands for (None for the base class).
    status_name: Optional[str] = None

    def __init__(self, code: int, message: str, detail: Optional[str] = None,
                 argument: Optional[str] = None) -> None:
        self.code = int(code)
        self.message = str(message)
        self.detail = detail
        self.argument = argument
        text = self.message if detail is None else "%s (%s)" % (self.message, detail)
        super().__init__(text)


class NullPointerError(FfcoreError):
    """FF_ERR_NULL_POINTER: a required pointer was NULL (a binding bug if seen from Python)."""
    status_name = "FF_ERR_NULL_POINTER"


class NotFiniteError(FfcoreError):
    """FF_ERR_NOT_FINITE: a real argument or array element was NaN or +-Inf."""
    status_name = "FF_ERR_NOT_FINITE"


class SemiMajorAxisRangeError(FfcoreError):
    """FF_ERR_SMA_RANGE: semi-major axis a <= 0."""
    status_name = "FF_ERR_SMA_RANGE"


class EccentricityRangeError(FfcoreError):
    """FF_ERR_ECC_RANGE: eccentricity e < 0 or e >= 1."""
    status_name = "FF_ERR_ECC_RANGE"


class GravParameterRangeError(FfcoreError):
    """FF_ERR_MU_RANGE: gravitational parameter mu <= 0."""
    status_name = "FF_ERR_MU_RANGE"


class AngleOrderError(FfcoreError):
    """FF_ERR_ANGLE_ORDER: final true anomaly not greater than the initial one."""
    status_name = "FF_ERR_ANGLE_ORDER"


class SpanRangeError(FfcoreError):
    """FF_ERR_SPAN_RANGE: manoeuvre longer than MAX_SPAN_REV revolutions."""
    status_name = "FF_ERR_SPAN_RANGE"


class NodesRangeError(FfcoreError):
    """FF_ERR_NODES_RANGE: node count not a multiple of GL_ORDER in [GL_ORDER, MAX_NODES]."""
    status_name = "FF_ERR_NODES_RANGE"


class DimensionRangeError(FfcoreError):
    """FF_ERR_DIM_RANGE: matrix dimension outside [1, MAX_SOLVE_DIM]."""
    status_name = "FF_ERR_DIM_RANGE"


class SingularMatrixError(FfcoreError):
    """FF_ERR_SINGULAR: a pivot fell below PIVOT_REL_TOL times the largest entry."""
    status_name = "FF_ERR_SINGULAR"


class IllConditionedError(FfcoreError):
    """FF_ERR_ILL_CONDITIONED: condition estimate above COND_MAX.

    ``cond_estimate`` holds the estimate when the raising function has it, else None.
    """
    status_name = "FF_ERR_ILL_CONDITIONED"
    cond_estimate: Optional[float] = None


class NoConvergenceError(FfcoreError):
    """FF_ERR_NO_CONVERGENCE: a bounded iteration (Kepler solver) did not converge."""
    status_name = "FF_ERR_NO_CONVERGENCE"


class ThrustLimitsError(FfcoreError):
    """FF_ERR_THRUST_LIMITS: thrust limits negative or u_min > u_max."""
    status_name = "FF_ERR_THRUST_LIMITS"


class NotInitialisedError(FfcoreError):
    """FF_ERR_NOT_INITIALISED: an orbit or plan used before successful initialisation."""
    status_name = "FF_ERR_NOT_INITIALISED"


class OutOfRangeError(FfcoreError):
    """FF_ERR_OUT_OF_RANGE: evaluation point outside the valid interval (or |angle| too large)."""
    status_name = "FF_ERR_OUT_OF_RANGE"


class BadModeError(FfcoreError):
    """FF_ERR_BAD_MODE: an enumerated argument is not one of its values."""
    status_name = "FF_ERR_BAD_MODE"


class SpacecraftRangeError(FfcoreError):
    """FF_ERR_SPACECRAFT_RANGE: spacecraft count outside [1, MAX_SPACECRAFT]."""
    status_name = "FF_ERR_SPACECRAFT_RANGE"


class StepsRangeError(FfcoreError):
    """FF_ERR_STEPS_RANGE: step count outside [PMP_MIN_STEPS, MAX_STEPS]."""
    status_name = "FF_ERR_STEPS_RANGE"


class MassRangeError(FfcoreError):
    """FF_ERR_MASS_RANGE: a spacecraft mass is not > 0."""
    status_name = "FF_ERR_MASS_RANGE"


class BufferSizeError(FfcoreError):
    """FF_ERR_BUFFER_SIZE: a caller buffer is smaller than the output it must hold
    (a binding bug if seen from the typed layer, which sizes every buffer)."""
    status_name = "FF_ERR_BUFFER_SIZE"


class RhoMinRangeError(FfcoreError):
    """FF_ERR_RHO_MIN_RANGE: collision-avoidance distance rho_min not > 0."""
    status_name = "FF_ERR_RHO_MIN_RANGE"


class WeightRangeError(FfcoreError):
    """FF_ERR_WEIGHT_RANGE: avoidance weight delta0 < 0 (or not > 0 where a start weight is needed)."""
    status_name = "FF_ERR_WEIGHT_RANGE"


class RelaxationRangeError(FfcoreError):
    """FF_ERR_RELAXATION_RANGE: relaxation factor of the damped update outside (0, 1]."""
    status_name = "FF_ERR_RELAXATION_RANGE"


class IterationsRangeError(FfcoreError):
    """FF_ERR_ITERATIONS_RANGE: iteration bound outside [1, FF_PMP_AVOID_MAX_ITER]."""
    status_name = "FF_ERR_ITERATIONS_RANGE"


class ToleranceRangeError(FfcoreError):
    """FF_ERR_TOLERANCE_RANGE: convergence tolerance not > 0."""
    status_name = "FF_ERR_TOLERANCE_RANGE"


class ContinuationRangeError(FfcoreError):
    """FF_ERR_CONTINUATION_RANGE: automatic-weight continuation growth <= 1 or fraction outside (0, 1]."""
    status_name = "FF_ERR_CONTINUATION_RANGE"


class ScheduleRangeError(FfcoreError):
    """FF_ERR_SCHEDULE_RANGE: guidance replan schedule or window invalid."""
    status_name = "FF_ERR_SCHEDULE_RANGE"


_ERROR_CLASSES: Tuple[Type[FfcoreError], ...] = (
    NullPointerError, NotFiniteError, SemiMajorAxisRangeError, EccentricityRangeError,
    GravParameterRangeError, AngleOrderError, SpanRangeError, NodesRangeError,
    DimensionRangeError, SingularMatrixError, IllConditionedError, NoConvergenceError,
    ThrustLimitsError, NotInitialisedError, OutOfRangeError, BadModeError,
    SpacecraftRangeError, StepsRangeError, MassRangeError, BufferSizeError,
    RhoMinRangeError, WeightRangeError, RelaxationRangeError, IterationsRangeError,
    ToleranceRangeError, ContinuationRangeError, ScheduleRangeError,
)
#: C status value -> exception class (values come from the compiled header). A
#: class whose status the compiled cdef does not declare is left out rather than
#: breaking the import, and a status value without a class here (one appended to
#: the C enum after this binding was written) raises the base FfcoreError with
#: the C message: see :func:`error_for_status`.
_CLASS_BY_CODE: Dict[int, Type[FfcoreError]] = {
    int(getattr(lib, cls.status_name)): cls for cls in _ERROR_CLASSES
    if hasattr(lib, cls.status_name)
}


def status_message(code: int) -> str:
    """C message of status ``code`` (``"unknown status"`` for a value outside the enum)."""
    try:
        value = int(code)
    except (TypeError, ValueError):
        return "unknown status"
    out = ffi.new("const char **")
    # The only non-OK outcome with a valid pointer is FF_ERR_BAD_MODE for an
    # unknown code, and the message is set then too. A value the enum type
    # cannot hold (the compiler may make it unsigned) is not a status either.
    try:
        lib.ff_status_message(value, out)
    except OverflowError:
        return "unknown status"
    if out[0] == ffi.NULL:
        return "unknown status"
    return ffi.string(out[0]).decode("ascii", "replace")


def error_for_status(code: int, detail: Optional[str] = None,
                     argument: Optional[str] = None) -> FfcoreError:
    """Exception instance for a non-OK C status (``argument``: the Python argument at fault).

    A status this binding has no class for (for example one appended to the C
    enum after the binding was written) gives the base :class:`FfcoreError`
    carrying the code and the C message, never a crash.
    """
    cls = _CLASS_BY_CODE.get(int(code), FfcoreError)
    return cls(int(code), status_message(code), detail, argument)


def check_status(code: int, detail: Optional[str] = None) -> None:
    """Raise the :class:`FfcoreError` subclass of ``code`` unless it is FF_OK."""
    if code != lib.FF_OK:
        raise error_for_status(code, detail)


# ---------------------------------------------------------------------------
# Argument conversion and status checks
# ---------------------------------------------------------------------------
_INT_BITS = 8 * int(ffi.sizeof("int"))
_INT_MIN, _INT_MAX = -(2 ** (_INT_BITS - 1)), 2 ** (_INT_BITS - 1) - 1
_KIND_NAMES = {"b": "bool", "U": "str", "S": "bytes", "c": "complex", "M": "datetime64",
               "m": "timedelta64", "V": "void"}


def _reals(x: Any, name: str) -> np.ndarray:
    """float64 array of ``x``; TypeError unless it holds real numbers only (int or float).

    numpy would silently turn None into NaN, "7e6" into 7e6, True into 1 and drop the
    imaginary part of a complex number; none of these reaches the C side.
    """
    if x is None:
        raise TypeError("%s must be a real number or an array of them, got None" % name)
    try:
        arr = np.asarray(x)
    except (ValueError, TypeError) as err:  # ragged nested lists
        raise ValueError("%s is not a rectangular array of real numbers (%s)" % (name, err)) from None
    kind = arr.dtype.kind
    if kind in "iuf":
        return arr.astype(np.float64, copy=False)
    if kind == "O":
        flat = arr.ravel()
        bad = [v for v in flat if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real)]
        if not bad:
            try:
                return np.array([float(v) for v in flat], dtype=np.float64).reshape(arr.shape)
            except OverflowError:
                raise ValueError("%s holds an integer too large for a double" % name) from None
        what = "None" if bad[0] is None else type(bad[0]).__name__
    else:
        what = _KIND_NAMES.get(kind, str(arr.dtype))
    raise TypeError("%s must hold real numbers (int or float), got %s" % (name, what))


def _array_in(x: npt.ArrayLike, shape: Tuple[int, ...], name: str):
    """Contiguous float64 copy/view of ``x`` with ``shape`` and its C buffer."""
    arr = np.ascontiguousarray(_reals(x, name))
    if arr.shape != shape:
        raise ValueError("%s must have shape %s, got %s" % (name, shape, arr.shape))
    return arr, ffi.from_buffer("double[]", arr)


def _array_out(shape: Tuple[int, ...]):
    arr = np.zeros(shape, dtype=np.float64)
    return arr, ffi.from_buffer("double[]", arr, require_writable=True)


def _scalar(x: Scalar, name: str) -> float:
    """A Python float from a real scalar (0-d arrays allowed)."""
    arr = _reals(x, name)
    if arr.ndim != 0:
        raise ValueError("%s must be a scalar, got shape %s" % (name, arr.shape))
    return float(arr)


def _index(x: Any, name: str, range_status: int) -> int:
    """A Python int for a C ``int`` argument: TypeError unless ``x`` is an integer (not a
    bool or a float), the range status ``range_status`` if it does not fit a C int."""
    if isinstance(x, (bool, np.bool_)):
        raise TypeError("%s must be an integer, got bool %r" % (name, x))
    try:
        value = operator.index(x)
    except TypeError:
        raise TypeError("%s must be an integer, got %s %r" % (name, type(x).__name__, x)) from None
    if not _INT_MIN <= value <= _INT_MAX:
        raise error_for_status(range_status, "argument %s: %d does not fit a C int" % (name, value), name)
    return value


def _choice(x: Any, name: str, choices) -> str:
    """A string key of ``choices``: TypeError if not a str, BadModeError if not one of them."""
    if not isinstance(x, str):
        raise TypeError("%s must be a str (one of %s), got %s"
                        % (name, ", ".join(repr(c) for c in choices), type(x).__name__))
    if x not in choices:
        raise error_for_status(lib.FF_ERR_BAD_MODE, "argument %s: %r, expected %s"
                               % (name, x, " or ".join(repr(c) for c in choices)), name)
    return x


def _first_non_finite(named: Sequence[Tuple[str, Any]]) -> Optional[Tuple[str, float]]:
    """(name or name[i, j], value) of the first NaN/Inf among the (name, value) inputs."""
    for name, value in named:
        arr = np.asarray(value, dtype=np.float64)
        if arr.ndim == 0:
            if not math.isfinite(float(arr)):
                return name, float(arr)
            continue
        bad = np.argwhere(~np.isfinite(arr))
        if bad.size:
            idx = tuple(int(i) for i in bad[0])
            return "%s[%s]" % (name, ", ".join(str(i) for i in idx)), float(arr[idx])
    return None


_Culprits = Dict[str, Union[str, Callable[[], Optional[str]]]]
#: C status value -> its name without "FF_ERR_" (the keys of a culprits dict)
_SUFFIX_OF_CODE: Dict[int, str] = {code: cls.status_name[len("FF_ERR_"):]
                                   for code, cls in _CLASS_BY_CODE.items() if cls.status_name}


def _culprits(**by_status: Union[str, Callable[[], Optional[str]]]) -> _Culprits:
    """{FF_ERR_ suffix (e.g. "ECC_RANGE"): argument name, or a function giving it}; looked up
    by :func:`_check` only when a call fails (cheap to build on every call)."""
    return by_status


def _check(code: int, context: Optional[str], named: Sequence[Tuple[str, Any]] = (),
           culprits: Optional[_Culprits] = None) -> None:
    """Raise the exception of a non-OK status, naming the argument at fault.

    FF_ERR_NOT_FINITE names the first non-finite value among ``named`` (the inputs
    as passed to C), or says that the result overflowed when every input is finite;
    other statuses name ``culprits[code]`` when given.
    """
    if code == lib.FF_OK:
        return
    argument: Optional[str] = None
    if code == lib.FF_ERR_NOT_FINITE:
        bad = _first_non_finite(named)
        if bad is not None:
            argument = bad[0]
            why = "argument %s = %r is not finite" % bad
        else:
            why = "every input is finite: the result overflows"
    else:
        found = (culprits or {}).get(_SUFFIX_OF_CODE.get(int(code), ""))
        argument = found() if callable(found) else found
        why = None if argument is None else "argument %s" % argument
    detail = "; ".join(part for part in (why, context) if part)
    raise error_for_status(code, detail or None, argument)


def _larger(*named: Tuple[str, float]) -> Callable[[], str]:
    """Culprit of FF_ERR_OUT_OF_RANGE among angles: the one of largest magnitude."""
    return lambda: max(named, key=lambda nv: abs(nv[1]))[0]


def _elementwise(fn: Callable[[float], float], x: npt.ArrayLike, name: str):
    """Apply a scalar function: float for a scalar, ndarray of the same shape otherwise."""
    arr = _reals(x, name)
    if arr.ndim == 0:
        return fn(float(arr))
    flat = np.array([fn(float(v)) for v in arr.ravel()], dtype=np.float64)
    return flat.reshape(arr.shape)


# ---------------------------------------------------------------------------
# Orbit
# ---------------------------------------------------------------------------
class Orbit:
    """Keplerian reference (chief) orbit, the C ``FfOrbit``.

    Args:
        sma_m: semi-major axis a [m], > 0.
        ecc: eccentricity e [-], 0 <= e < 1.
        mu_m3s2: gravitational parameter mu [m^3/s^2], > 0 (default Earth's).

    Raises:
        SemiMajorAxisRangeError, EccentricityRangeError, GravParameterRangeError,
        NotFiniteError.

    The anomaly methods accept a scalar (returning a float) or an array
    (returning an array of the same shape).
    """

    __slots__ = ("_c",)

    def __new__(cls, *args: Any, **kwargs: Any) -> "Orbit":
        # Every Orbit holds an FfOrbit, zeroed until ff_orbit_init succeeds: an instance made
        # without __init__ (Orbit.__new__(Orbit), a subclass that skips it) is refused by the
        # C side's own check (FF_ERR_NOT_INITIALISED), not an AttributeError.
        self = super().__new__(cls)
        self._c = ffi.new("FfOrbit *")
        return self

    def __init__(self, sma_m: Scalar, ecc: Scalar, mu_m3s2: Scalar = MU_EARTH) -> None:
        self._c = ffi.new("FfOrbit *")
        a, e, mu = _scalar(sma_m, "sma_m"), _scalar(ecc, "ecc"), _scalar(mu_m3s2, "mu_m3s2")
        _check(lib.ff_orbit_init(self._c, a, e, mu), "a=%r m, e=%r, mu=%r m^3/s^2" % (a, e, mu),
               (("sma_m", a), ("ecc", e), ("mu_m3s2", mu)),
               _culprits(SMA_RANGE="sma_m", ECC_RANGE="ecc", MU_RANGE="mu_m3s2"))

    def check(self) -> None:
        """Raise NotInitialisedError unless this orbit was initialised (C ``ff_orbit_check``)."""
        _check(lib.ff_orbit_check(self._c), "orbit", culprits=_culprits(NOT_INITIALISED="orbit"))

    @property
    def sma_m(self) -> float:
        """Semi-major axis a [m]."""
        return float(self._c.sma_m)

    @property
    def ecc(self) -> float:
        """Eccentricity e [-]."""
        return float(self._c.ecc)

    @property
    def mu_m3s2(self) -> float:
        """Gravitational parameter mu [m^3/s^2]."""
        return float(self._c.mu_m3s2)

    @property
    def n(self) -> float:
        """Mean motion n = sqrt(mu/a^3) [rad/s]."""
        return float(self._c.n_rad_s)

    @property
    def p(self) -> float:
        """Semi-latus rectum p = a (1 - e^2) [m]."""
        return float(self._c.p_m)

    @property
    def h(self) -> float:
        """Specific angular momentum h = sqrt(mu p) [m^2/s]."""
        return float(self._c.h_m2_s)

    @property
    def gamma(self) -> float:
        """Gamma = h^(3/2) / mu [s^(1/2)] (Cho et al. 2008, eq. 1)."""
        return float(self._c.gamma_s05)

    @property
    def eta(self) -> float:
        """sqrt(1 - e^2) [-]."""
        return float(self._c.eta)

    @property
    def period(self) -> float:
        """Orbital period 2 pi / n [s] (NotInitialisedError for an orbit never initialised)."""
        self.check()
        return 2.0 * math.pi / self.n

    def __repr__(self) -> str:
        return "Orbit(sma_m=%r, ecc=%r, mu_m3s2=%r)" % (self.sma_m, self.ecc, self.mu_m3s2)

    # -- anomalies (the C functions take e only; they use this orbit's e) --
    def _ecc_fn(self, cfun, name: str):
        self.check()  # the C function sees e only, not the orbit
        ecc = float(self._c.ecc)
        culprits = _culprits(OUT_OF_RANGE=name, ECC_RANGE="orbit.ecc")

        def fn(value: float) -> float:
            out = ffi.new("double *")
            _check(cfun(ecc, value, out), "%s=%r" % (name, value), ((name, value),), culprits)
            return float(out[0])
        return fn

    def true_to_eccentric(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> unwrapped eccentric anomaly E [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_true_to_eccentric, "theta_rad"), theta_rad, "theta_rad")

    def eccentric_to_true(self, ecc_anom_rad: npt.ArrayLike):
        """Unwrapped eccentric anomaly E [rad] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_eccentric_to_true, "ecc_anom_rad"), ecc_anom_rad, "ecc_anom_rad")

    def eccentric_to_mean(self, ecc_anom_rad: npt.ArrayLike):
        """Eccentric anomaly E [rad] -> mean anomaly M = E - e sin E [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_eccentric_to_mean, "ecc_anom_rad"), ecc_anom_rad, "ecc_anom_rad")

    def mean_to_eccentric(self, mean_anom_rad: npt.ArrayLike):
        """Mean anomaly M [rad] -> eccentric anomaly E [rad] (bounded Newton on Kepler's equation).

        Raises NoConvergenceError if the Kepler iteration does not converge.
        """
        self.check()
        ecc = float(self._c.ecc)
        culprits = _culprits(OUT_OF_RANGE="mean_anom_rad", ECC_RANGE="orbit.ecc",
                             NO_CONVERGENCE="mean_anom_rad")

        def fn(value: float) -> float:
            out = ffi.new("double *")
            iterations = ffi.new("int *")
            _check(lib.ff_mean_to_eccentric(ecc, value, out, iterations), "mean_anom_rad=%r" % value,
                   (("mean_anom_rad", value),), culprits)
            return float(out[0])
        return _elementwise(fn, mean_anom_rad, "mean_anom_rad")

    def true_to_mean(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> unwrapped mean anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_true_to_mean, "theta_rad"), theta_rad, "theta_rad")

    def mean_to_true(self, mean_anom_rad: npt.ArrayLike):
        """Unwrapped mean anomaly [rad] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._ecc_fn(lib.ff_mean_to_true, "mean_anom_rad"), mean_anom_rad, "mean_anom_rad")

    def _orbit_fn(self, cfun, name: str):
        c = self._c
        culprits = _culprits(OUT_OF_RANGE=name, NOT_INITIALISED="orbit", NO_CONVERGENCE=name)

        def fn(value: float) -> float:
            out = ffi.new("double *")
            _check(cfun(c, value, out), "%s=%r" % (name, value), ((name, value),), culprits)
            return float(out[0])
        return fn

    def time_to_true(self, t_s: npt.ArrayLike):
        """Time since the perigee passage at theta = 0 [s] -> unwrapped true anomaly [rad]."""
        return _elementwise(self._orbit_fn(lib.ff_time_to_true, "t_s"), t_s, "t_s")

    def true_to_time(self, theta_rad: npt.ArrayLike):
        """Unwrapped true anomaly [rad] -> time since the perigee passage at theta = 0 [s]."""
        return _elementwise(self._orbit_fn(lib.ff_true_to_time, "theta_rad"), theta_rad, "theta_rad")

    def true_anomaly_rate(self, theta_rad: npt.ArrayLike):
        """theta_dot = h (1 + e cos theta)^2 / p^2 [rad/s]."""
        return _elementwise(self._orbit_fn(lib.ff_true_anomaly_rate, "theta_rad"), theta_rad, "theta_rad")


def _orbit_c(orbit: Orbit):
    if not isinstance(orbit, Orbit):
        raise TypeError("orbit must be an ffcore.Orbit, got %s" % type(orbit).__name__)
    return orbit._c


# ---------------------------------------------------------------------------
# Tschauner-Hempel matrices (pseudo coordinates, RSW)
# ---------------------------------------------------------------------------
def _orbit_matrix(cfun, orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    c = _orbit_c(orbit)
    th, th0 = _scalar(theta_rad, "theta_rad"), _scalar(theta0_rad, "theta0_rad")
    out, buf = _array_out((_N6, _N6))
    _check(cfun(c, th, th0, buf), "theta=%r rad, theta0=%r rad" % (th, th0),
           (("theta_rad", th), ("theta0_rad", th0)),
           _culprits(OUT_OF_RANGE=_larger(("theta_rad", th), ("theta0_rad", th0)), NOT_INITIALISED="orbit"))
    return out


def phi(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Fundamental matrix Phi~(theta; theta0) of the pseudo state (eq. 16), (6, 6).

    Omega is measured from ``theta0_rad``.
    """
    return _orbit_matrix(lib.ff_th_phi, orbit, theta_rad, theta0_rad)


def psi(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Adjoint fundamental matrix Psi~(theta; theta0) (eq. 22, rows per the errata), (6, 6)."""
    return _orbit_matrix(lib.ff_th_psi, orbit, theta_rad, theta0_rad)


def phi_inverse(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Phi~^-1(theta; theta0) = C~^-1 Psi~^T (eq. 24), without numerical inversion, (6, 6)."""
    return _orbit_matrix(lib.ff_th_phi_inv, orbit, theta_rad, theta0_rad)


def stm(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Pseudo-state transition matrix Phi~(theta) Phi~^-1(theta0), (6, 6).

    Maps the pseudo state at ``theta0_rad`` to the one at ``theta_rad`` (either
    order). For physical RSW states wrap it with :func:`physical_to_pseudo` and
    :func:`pseudo_to_physical`.
    """
    return _orbit_matrix(lib.ff_th_stm, orbit, theta_rad, theta0_rad)


def _ecc_matrix(cfun, ecc: Scalar) -> np.ndarray:
    e = _scalar(ecc, "ecc")
    out, buf = _array_out((_N6, _N6))
    _check(cfun(e, buf), "e=%r" % e, (("ecc", e),), _culprits(ECC_RANGE="ecc"))
    return out


def c_matrix(ecc: Scalar) -> np.ndarray:
    """Constant C~ = Psi~^T Phi~ (eq. 23), (6, 6)."""
    return _ecc_matrix(lib.ff_th_c, ecc)


def c_inverse(ecc: Scalar) -> np.ndarray:
    """Closed-form C~^-1 (eq. 23 with the errata's rows 3 and 6), (6, 6)."""
    return _ecc_matrix(lib.ff_th_c_inv, ecc)


def s_matrix(orbit: Orbit, theta0_rad: Scalar, theta_rad: Scalar,
             nodes: Optional[int] = None) -> np.ndarray:
    """S~(theta) = integral from theta0 to theta of Phi~_A^T Phi~_A / rho^6 dphi (eq. 29), (6, 6).

    Args:
        nodes: Gauss-Legendre nodes per revolution of eccentric anomaly (a
            multiple of GL_ORDER in [GL_ORDER, MAX_NODES]); None for DEFAULT_NODES.
    """
    c = _orbit_c(orbit)
    th0, th = _scalar(theta0_rad, "theta0_rad"), _scalar(theta_rad, "theta_rad")
    n_nodes = DEFAULT_NODES if nodes is None else _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
    out, buf = _array_out((_N6, _N6))
    _check(lib.ff_th_s_matrix(c, th0, th, n_nodes, buf),
           "theta0=%r rad, theta=%r rad, nodes=%d" % (th0, th, n_nodes),
           (("theta0_rad", th0), ("theta_rad", th)),
           _culprits(OUT_OF_RANGE=_larger(("theta_rad", th), ("theta0_rad", th0)), NOT_INITIALISED="orbit",
                     ANGLE_ORDER="theta_rad", SPAN_RANGE="theta_rad", NODES_RANGE="nodes"))
    return out


def physical_to_pseudo(orbit: Orbit, theta_rad: Scalar, state_rsw: npt.ArrayLike) -> np.ndarray:
    """Physical RSW state [m, m/s] at true anomaly theta -> pseudo state (inverse of eq. 6), (6,)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    x, xin = _array_in(state_rsw, (_N6,), "state_rsw")
    out, buf = _array_out((_N6,))
    _check(lib.ff_th_physical_to_pseudo(c, th, xin, buf), "theta=%r rad" % th, (("theta_rad", th), ("state_rsw", x)),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return out


def pseudo_to_physical(orbit: Orbit, theta_rad: Scalar, pseudo: npt.ArrayLike) -> np.ndarray:
    """Pseudo state at true anomaly theta -> physical RSW state [m, m/s] (eq. 6), (6,)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    x, xin = _array_in(pseudo, (_N6,), "pseudo")
    out, buf = _array_out((_N6,))
    _check(lib.ff_th_pseudo_to_physical(c, th, xin, buf), "theta=%r rad" % th, (("theta_rad", th), ("pseudo", x)),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return out


# ---------------------------------------------------------------------------
# Linear solve and clamping
# ---------------------------------------------------------------------------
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
           _culprits(THRUST_LIMITS=lambda: "u_min" if (lo < 0.0 or lo > hi) else "u_max"))
    return out, bool(clamped[0])


# ---------------------------------------------------------------------------
# Energy-optimal plan (Cho, Park & Choi 2008, eqs. 25-32)
# ---------------------------------------------------------------------------
def _unpack(cdata, n: int) -> np.ndarray:
    return np.array(ffi.unpack(cdata, n), dtype=np.float64)


class Plan:
    """An energy-optimal reconfiguration plan, the C ``FfEoPlan`` (made by :func:`plan`).

    Attributes (read-only copies of the C fields):
        orbit: the reference :class:`Orbit`.
        theta0, thetaf: start and end true anomaly [rad].
        nodes: quadrature nodes per revolution of E used for S~f (and for :meth:`state`).
        initial, final: RSW states [m, m/s] at theta0 and thetaf, (6,).
        cost: J = 1/2 integral of T.T dtheta [m^2/s^4] (eq. 31).
        lambda0: Lambda~0 (eq. 28), (6,).
        k: K~ (eq. 30), (6,).
        s_f: S~(thetaf) (eq. 29), (6, 6).
        a0: Phi~0^-1 xi~0, (6,).
        cond_estimate: 1-norm condition estimate of the equilibrated S~f solve.
    """

    def __init__(self, orbit: Orbit, cplan) -> None:
        self._c = cplan
        self.orbit = orbit
        self.theta0 = float(cplan.theta0_rad)
        self.thetaf = float(cplan.thetaf_rad)
        self.nodes = int(cplan.nodes)
        self.initial = _unpack(cplan.xi0_rsw, _N6)
        self.final = _unpack(cplan.xif_rsw, _N6)
        self.k = _unpack(cplan.k, _N6)
        self.s_f = _unpack(cplan.s_f, _MAT6).reshape(_N6, _N6)
        self.lambda0 = _unpack(cplan.lambda0, _N6)
        self.a0 = _unpack(cplan.a0, _N6)
        self.cost = float(cplan.cost_j)
        self.cond_estimate = float(cplan.cond_estimate)
        self._delta_v: Optional[float] = None

    def __repr__(self) -> str:
        return "Plan(%r, theta0=%r, thetaf=%r, nodes=%d, cost=%r)" % (
            self.orbit, self.theta0, self.thetaf, self.nodes, self.cost)

    def _cplan(self):
        cplan = getattr(self, "_c", None)
        if cplan is None:  # Plan.__new__(Plan) without __init__
            raise error_for_status(lib.FF_ERR_NOT_INITIALISED, "argument plan: never made by ffcore.plan", "plan")
        return cplan

    def _sample(self, cfun, theta_rad: npt.ArrayLike, width: int) -> np.ndarray:
        cplan = self._cplan()
        thetas = _reals(theta_rad, "theta_rad")
        flat = thetas.ravel()
        out = np.zeros((flat.size, width), dtype=np.float64)
        buf = ffi.from_buffer("double[]", out, require_writable=True)
        culprits = _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="plan")
        for i, th in enumerate(flat):
            _check(cfun(cplan, float(th), buf + i * width),
                   "theta=%r rad, plan over [%r, %r] rad" % (float(th), self.theta0, self.thetaf),
                   (("theta_rad", float(th)),), culprits)
        if thetas.ndim == 0:
            return out[0]
        return out.reshape(thetas.shape + (width,))

    def thrust(self, theta_rad: npt.ArrayLike) -> np.ndarray:
        """Optimal thrust acceleration T(theta), RSW [m/s^2] (eq. 25).

        A scalar theta gives shape (3,); an array of shape S gives S + (3,)
        (so K angles give (K, 3)). Angles must lie in [theta0, thetaf]
        (OutOfRangeError otherwise).
        """
        return self._sample(lib.ff_eo_thrust, theta_rad, 3)

    def state(self, theta_rad: npt.ArrayLike) -> np.ndarray:
        """Planned RSW state xi(theta) [m, m/s] (eq. 32): (6,) for a scalar, S + (6,) for an array."""
        return self._sample(lib.ff_eo_state, theta_rad, _N6)

    @property
    def delta_v_nodes(self) -> int:
        """Node count of :attr:`delta_v`: DELTA_V_NODE_FACTOR times the plan's, capped at MAX_NODES."""
        return min(DELTA_V_NODE_FACTOR * self.nodes, MAX_NODES - MAX_NODES % GL_ORDER)

    def delta_v_with(self, nodes: int) -> float:
        """Delta-v integral of |T| dt [m/s] with ``nodes`` per revolution of E (multiple of GL_ORDER)."""
        cplan = self._cplan()
        n_nodes = _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
        out = ffi.new("double *")
        _check(lib.ff_eo_delta_v(cplan, n_nodes, out), "nodes=%d" % n_nodes,
               culprits=_culprits(NODES_RANGE="nodes", NOT_INITIALISED="plan"))
        return float(out[0])

    @property
    def delta_v(self) -> float:
        """Delta-v, integral of |T| dt from theta0 to thetaf [m/s], with :attr:`delta_v_nodes` nodes."""
        if self._delta_v is None:
            self._delta_v = self.delta_v_with(self.delta_v_nodes)
        return self._delta_v


def plan(orbit: Orbit, theta0: Scalar, thetaf: Scalar, initial: npt.ArrayLike,
         final: npt.ArrayLike, nodes: Optional[int] = None) -> Plan:
    """Closed-form energy-optimal reconfiguration of one deputy (Cho, Park & Choi 2008).

    Minimises J = 1/2 integral of T.T dtheta subject to the Tschauner-Hempel
    equations, from ``initial`` at ``theta0`` to ``final`` at ``thetaf``.

    Args:
        orbit: reference orbit.
        theta0: start true anomaly [rad] (unwrapped).
        thetaf: end true anomaly [rad], > theta0, span <= MAX_SPAN_REV revolutions.
        initial: RSW state [x, y, z, vx, vy, vz] at theta0 [m, m/s].
        final: RSW state at thetaf [m, m/s].
        nodes: quadrature nodes per revolution of eccentric anomaly for S~f (multiple
            of GL_ORDER); None for DEFAULT_NODES, validated for every span up to MAX_SPAN_REV.

    Raises:
        NotFiniteError, AngleOrderError, SpanRangeError, NodesRangeError,
        OutOfRangeError, SingularMatrixError, IllConditionedError.
    """
    c = _orbit_c(orbit)
    th0, thf = _scalar(theta0, "theta0"), _scalar(thetaf, "thetaf")
    xi0, x0 = _array_in(initial, (_N6,), "initial")
    xif, xf = _array_in(final, (_N6,), "final")
    n_nodes = DEFAULT_NODES if nodes is None else _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
    cplan = ffi.new("FfEoPlan *")
    work = ffi.new("FfEoWork *")
    try:
        _check(lib.ff_eo_plan(c, th0, thf, x0, xf, n_nodes, cplan, work),
               "theta0=%r rad, thetaf=%r rad, nodes=%d" % (th0, thf, n_nodes),
               (("theta0", th0), ("thetaf", thf), ("initial", xi0), ("final", xif)),
               _culprits(NOT_INITIALISED="orbit", ANGLE_ORDER="thetaf", SPAN_RANGE="thetaf",
                         ECC_RANGE="orbit",  # the orbit's e above FF_EO_MAX_ECC (docs/envelope.md)
                         NODES_RANGE="nodes", OUT_OF_RANGE=_larger(("theta0", th0), ("thetaf", thf))))
    except IllConditionedError as err:
        err.cond_estimate = float(cplan.cond_estimate)  # ff_eo_plan keeps it (docs/errors.md)
        err.miss_rel = float(cplan.miss_rel)  # the self-check's miss, kept when it refused
        raise
    return Plan(orbit, cplan)


# ---------------------------------------------------------------------------
# LVLH_D model and conversions (Dumitriu, Lima & Udrea 2005, eqs. 2-5)
# ---------------------------------------------------------------------------
# Frame names used below: "rsw" (x radial, y along-track, z angular momentum)
# and "lvlh" = the C side's LVLH_D, the GTO paper's frame (x along-track,
# y = -angular momentum, z nadir). LVLH_D *states* are in the paper's order
# [x, x', z, z', y, y'] (ff_lvlh.h), RSW states in [x, y, z, vx, vy, vz].
# Velocity kinds: "dt" (m/s, time derivative in the rotating frame) or
# "dtheta" (m/rad, derivative with respect to the chief's true anomaly).

#: Largest spacecraft count of one Pontryagin plan (FF_MAX_SPACECRAFT).
MAX_SPACECRAFT: int = int(lib.FF_MAX_SPACECRAFT)
#: Largest step count of one Pontryagin plan (FF_MAX_STEPS).
MAX_STEPS: int = int(lib.FF_MAX_STEPS)
#: Smallest step count of one Pontryagin plan (FF_PMP_MIN_STEPS).
PMP_MIN_STEPS: int = int(lib.FF_PMP_MIN_STEPS)
#: Default step count of a Pontryagin plan (FF_PMP_DEFAULT_STEPS).
PMP_DEFAULT_STEPS: int = int(lib.FF_PMP_DEFAULT_STEPS)

_DISCRETIZATIONS = {"exact": "FF_PMP_EXACT", "euler": "FF_PMP_EULER"}


def lvlh_input_scale(orbit: Orbit, theta_rad: Scalar) -> float:
    """1/theta_dot^2 = (1-e^2)^3 / ((1 + e cos theta)^4 n^2) [s^2], the input scale of eqs. (2)-(3)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    out = ffi.new("double *")
    _check(lib.ff_lvlh_input_scale(c, th, out), "theta=%r rad" % th, (("theta_rad", th),),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return float(out[0])


def lvlh_a_blocks(ecc: Scalar, theta_rad: Scalar) -> Tuple[np.ndarray, np.ndarray]:
    """(A_xz (4, 4) of eq. 4, A_y (2, 2) of eq. 5 with the errata), LVLH_D, d/dtheta velocities."""
    e, th = _scalar(ecc, "ecc"), _scalar(theta_rad, "theta_rad")
    a_xz, bxz = _array_out((4, 4))
    a_y, by = _array_out((2, 2))
    _check(lib.ff_lvlh_a_blocks(e, th, bxz, by), "e=%r, theta=%r rad" % (e, th),
           (("ecc", e), ("theta_rad", th)), _culprits(ECC_RANGE="ecc", OUT_OF_RANGE="theta_rad"))
    return a_xz, a_y


def lvlh_a_matrix(ecc: Scalar, theta_rad: Scalar) -> np.ndarray:
    """A(theta) (6, 6) of one spacecraft, LVLH_D, state order [x, x', z, z', y, y'] (eqs. 2-5)."""
    e, th = _scalar(ecc, "ecc"), _scalar(theta_rad, "theta_rad")
    out, buf = _array_out((_N6, _N6))
    _check(lib.ff_lvlh_a_matrix(e, th, buf), "e=%r, theta=%r rad" % (e, th),
           (("ecc", e), ("theta_rad", th)), _culprits(ECC_RANGE="ecc", OUT_OF_RANGE="theta_rad"))
    return out


def lvlh_stm(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Closed-form transition Phi_D(theta; theta0) (6, 6) of the LVLH_D d/dtheta state (paper order)."""
    return _orbit_matrix(lib.ff_lvlh_stm, orbit, theta_rad, theta0_rad)


def _batched(cfun, x: npt.ArrayLike, width: int, name: str, detail: str,
             named: Sequence[Tuple[str, Any]] = (), culprits: Optional[_Culprits] = None) -> np.ndarray:
    """Apply a C map of one ``width``-vector to (width,) or (..., width) input."""
    arr = np.ascontiguousarray(_reals(x, name))
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError("%s must have shape (%d,) or (..., %d), got %s" % (name, width, width, arr.shape))
    flat = arr.reshape(-1, width)
    out = np.zeros_like(flat)
    ibuf = ffi.from_buffer("double[]", flat)
    obuf = ffi.from_buffer("double[]", out, require_writable=True)
    for i in range(flat.shape[0]):
        _check(cfun(ibuf + i * width, obuf + i * width), detail, tuple(named) + ((name, arr),), culprits)
    return out.reshape(arr.shape)


def rsw_to_lvlh_vector(v_rsw: npt.ArrayLike) -> np.ndarray:
    """3-vector(s) RSW -> LVLH_D components (any unit): (x_D, y_D, z_D) = (y_R, -z_R, -x_R).

    ``v_rsw`` (3,) or (..., 3); same shape out.
    """
    return _batched(lib.ff_lvlh_vec_from_rsw, v_rsw, 3, "v_rsw", "rsw -> lvlh vector")


def lvlh_to_rsw_vector(v_lvlh: npt.ArrayLike) -> np.ndarray:
    """3-vector(s) LVLH_D -> RSW components (any unit): (x_R, y_R, z_R) = (-z_D, x_D, -y_D)."""
    return _batched(lib.ff_lvlh_vec_to_rsw, v_lvlh, 3, "v_lvlh", "lvlh -> rsw vector")


def _state_map(cfun, orbit: Orbit, theta_rad: Scalar, x: npt.ArrayLike, name: str) -> np.ndarray:
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    return _batched(lambda i, o: cfun(c, th, i, o), x, _N6, name, "theta=%r rad" % th, (("theta_rad", th),),
                    _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))


def rsw_dt_to_lvlh_dtheta(orbit: Orbit, theta_rad: Scalar, state_rsw_dt: npt.ArrayLike) -> np.ndarray:
    """RSW state(s) [x, y, z, vx, vy, vz] (m, m/s, d/dt) at the chief's true anomaly theta ->
    LVLH_D state(s) [x, x', z, z', y, y'] (m, m/rad, d/dtheta). (6,) or (N, 6)."""
    return _state_map(lib.ff_lvlh_state_from_rsw_dt, orbit, theta_rad, state_rsw_dt, "state_rsw_dt")


def lvlh_dtheta_to_rsw_dt(orbit: Orbit, theta_rad: Scalar, state_lvlh_dtheta: npt.ArrayLike) -> np.ndarray:
    """Inverse of :func:`rsw_dt_to_lvlh_dtheta`: LVLH_D [x, x', z, z', y, y'] (d/dtheta) -> RSW
    [x, y, z, vx, vy, vz] (d/dt)."""
    return _state_map(lib.ff_lvlh_state_to_rsw_dt, orbit, theta_rad, state_lvlh_dtheta, "state_lvlh_dtheta")


def lvlh_dt_to_dtheta(orbit: Orbit, theta_rad: Scalar, state_lvlh_dt: npt.ArrayLike) -> np.ndarray:
    """LVLH_D state(s) in paper order with d/dt velocities (m/s, Table 1's kind) -> d/dtheta
    velocities (m/rad): v' = v / theta_dot. (6,) or (N, 6)."""
    return _state_map(lib.ff_lvlh_state_dt_to_dth, orbit, theta_rad, state_lvlh_dt, "state_lvlh_dt")


def lvlh_dtheta_to_dt(orbit: Orbit, theta_rad: Scalar, state_lvlh_dtheta: npt.ArrayLike) -> np.ndarray:
    """LVLH_D state(s) in paper order, d/dtheta velocities -> d/dt velocities: v = theta_dot v'."""
    return _state_map(lib.ff_lvlh_state_dth_to_dt, orbit, theta_rad, state_lvlh_dtheta, "state_lvlh_dtheta")


def lvlh_xyz_to_paper_order(state_xyz: npt.ArrayLike) -> np.ndarray:
    """[x, y, z, vx, vy, vz] -> the paper's (and the C side's) order [x, x', z, z', y, y']."""
    s = _reals(state_xyz, "state_xyz")
    if s.ndim == 0 or s.shape[-1] != _N6:
        raise ValueError("state_xyz must have shape (6,) or (..., 6), got %s" % (s.shape,))
    return s[..., [0, 3, 2, 5, 1, 4]].copy()


def lvlh_paper_order_to_xyz(state_paper: npt.ArrayLike) -> np.ndarray:
    """The paper's order [x, x', z, z', y, y'] -> [x, y, z, vx, vy, vz]."""
    s = _reals(state_paper, "state_paper")
    if s.ndim == 0 or s.shape[-1] != _N6:
        raise ValueError("state_paper must have shape (6,) or (..., 6), got %s" % (s.shape,))
    return s[..., [0, 4, 2, 1, 5, 3]].copy()


# ---------------------------------------------------------------------------
# Pontryagin planner (Dumitriu, Lima & Udrea 2005, eqs. 11-19, clamp eq. 9)
# ---------------------------------------------------------------------------
class PmpPlan:
    """A Pontryagin plan of N spacecraft, the C ``FfPmpPlan`` plus the optional outputs.

    Frame LVLH_D (the GTO paper's), states in paper order [x, x', z, z', y, y']
    (m, m/rad), controls (u_x, u_y, u_z) in LVLH_D [m/s^2], held constant on
    [theta_k, theta_k+1] (k = 0..n-1).

    Attributes:
        orbit: the reference :class:`Orbit`.
        num_spacecraft, steps: N and n.
        discretization: ``"exact"`` or ``"euler"``.
        theta1, theta2, dtheta: start, end and step of the true anomaly [rad].
        thetas: (n+1,) node anomalies theta1 + k dtheta [rad] (last one is theta2).
        lambda0: (N, 6) Lambda(0) of eq. (19) in the paper's units (velocity costates
            [m/s^4]; in exact mode the costate at theta1 + dtheta, see docs/pontryagin.md).
        cost: J_energy = sum_k dtheta sum_j U_j(k)^2 [m^2/s^4 rad] (= 2 J of Cho et al.).
        miss_position, miss_velocity: largest |X(n) - b| of the planned trajectory,
            positions [m] and d/dtheta velocities [m/rad].
        cond_xz, cond_y: condition estimates of the equilibrated Q(n-1) blocks.
        max_accel: largest |U_j(k)| of the unclamped plan [m/s^2].
        clamped_fraction, clamped_count: axis commands changed by eq. (9).
        trajectory: (n+1, N, 6) planned states X(k) (eq. 17), or None if not kept.
        controls: (n, N, 3) optimal accelerations U(k) (eq. 13), or None if not kept.
        controls_clamped: (n, N, 3) controls clamped by eq. (9), or None if not kept.
    """

    def __init__(self, orbit: Orbit, cplan, trajectory, controls, controls_clamped) -> None:
        self.orbit = orbit
        self.num_spacecraft = int(cplan.num_spacecraft)
        self.steps = int(cplan.steps)
        self.discretization = "euler" if cplan.discretization == lib.FF_PMP_EULER else "exact"
        self.theta1 = float(cplan.theta1_rad)
        self.theta2 = float(cplan.theta2_rad)
        self.dtheta = float(cplan.dtheta_rad)
        n_sc = self.num_spacecraft
        self.lambda0 = _unpack(cplan.lambda0, n_sc * _N6).reshape(n_sc, _N6)
        self.cost = float(cplan.cost_energy)
        self.miss_position = float(cplan.miss_pos_m)
        self.miss_velocity = float(cplan.miss_vel_m_rad)
        self.cond_xz = float(cplan.cond_xz)
        self.cond_y = float(cplan.cond_y)
        self.max_accel = float(cplan.max_accel_mps2)
        self.clamped_fraction = float(cplan.clamped_fraction)
        self.clamped_count = int(cplan.clamped_count)
        self.trajectory = trajectory
        self.controls = controls
        self.controls_clamped = controls_clamped

    @property
    def thetas(self) -> np.ndarray:
        """(n+1,) node anomalies [rad]; the last is exactly theta2 (as in the C step generator)."""
        th = self.theta1 + self.dtheta * np.arange(self.steps + 1, dtype=np.float64)
        th[-1] = self.theta2
        return th

    def step_index(self, theta_rad: npt.ArrayLike):
        """Index k of the step [theta_k, theta_k+1) containing theta, clipped to [0, n-1]."""
        th = _reals(theta_rad, "theta_rad")
        bad = _first_non_finite((("theta_rad", th),))
        if bad is not None:  # NaN would become an arbitrary integer, clipped to a valid step
            raise error_for_status(lib.FF_ERR_NOT_FINITE, "argument %s = %r is not finite" % bad, bad[0])
        k = np.floor((th - self.theta1) / self.dtheta).astype(int)
        k = np.clip(k, 0, self.steps - 1)
        return int(k) if k.ndim == 0 else k

    def command(self, theta_rad: Scalar, clamped: bool = True) -> np.ndarray:
        """(N, 3) control [m/s^2], LVLH_D, of the step containing theta (zero-order hold)."""
        src = self.controls_clamped if clamped else self.controls
        if src is None:
            raise ValueError("controls were not kept (pmp_plan(..., keep_controls=False))")
        return src[self.step_index(_scalar(theta_rad, "theta_rad"))].copy()

    def __repr__(self) -> str:
        return "PmpPlan(N=%d, n=%d, %s, theta1=%r, theta2=%r, cost=%r)" % (
            self.num_spacecraft, self.steps, self.discretization, self.theta1, self.theta2, self.cost)


def pmp_plan(orbit: Orbit, theta1: Scalar, theta2: Scalar, initial_lvlh_dtheta: npt.ArrayLike,
             target_lvlh_dtheta: npt.ArrayLike, masses: npt.ArrayLike, u_min: Scalar = 0.0,
             u_max: Scalar = 1e30, steps: int = PMP_DEFAULT_STEPS, discretization: str = "exact",
             keep_trajectory: bool = True, keep_controls: bool = True) -> PmpPlan:
    """Energy-optimal plan of N spacecraft (Dumitriu et al. 2005, eqs. 13-19; C ``ff_pmp_plan``).

    Args:
        orbit: reference (chief) orbit.
        theta1, theta2: start and end true anomaly [rad] (unwrapped, theta2 > theta1).
        initial_lvlh_dtheta: (N, 6) (or (6,) for N = 1) states at theta1, LVLH_D, paper
            order [x, x', z, z', y, y'], m and m/rad (d/dtheta; see :func:`lvlh_dt_to_dtheta`).
        target_lvlh_dtheta: (N, 6) targets at theta2, same frame, order and units.
        masses: (N,) spacecraft masses [kg] (eq. 9 forces -> accelerations), or one
            scalar for all.
        u_min, u_max: per-axis dead band and saturation of eq. (9) [N]; the defaults
            (0, 1e30) do not clamp.
        steps: n, PMP_MIN_STEPS..MAX_STEPS.
        discretization: ``"exact"`` (default; the plan propagated exactly meets the
            target) or ``"euler"`` (the paper's first-order scheme).
        keep_trajectory: also return the (n+1, N, 6) planned states.
        keep_controls: also return the unclamped and clamped (n, N, 3) controls.

    Raises:
        SpacecraftRangeError, StepsRangeError, BadModeError, NotFiniteError,
        OutOfRangeError, AngleOrderError, SpanRangeError, MassRangeError,
        ThrustLimitsError, SingularMatrixError, IllConditionedError (C statuses);
        ValueError for inconsistent array shapes; TypeError for values that are not reals
        (or, for steps, not an integer).
    """
    return _pmp_call(lambda c, problem, work, cplan, outputs: lib.ff_pmp_plan(c, problem, work, cplan, outputs),
                     orbit, theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses, u_min, u_max,
                     steps, discretization, keep_trajectory, keep_controls)


def _states(x: npt.ArrayLike, name: str, n_sc: Optional[int] = None) -> np.ndarray:
    """(N, 6) contiguous float64 states (a (6,) array is one spacecraft); ``n_sc`` fixes N."""
    arr = np.ascontiguousarray(_reals(x, name))
    if arr.shape == (_N6,) and n_sc in (None, 1):
        arr = arr.reshape(1, _N6)
    if n_sc is None:
        if arr.ndim != 2 or arr.shape[1] != _N6:
            raise ValueError("%s must have shape (N, 6), got %s" % (name, arr.shape))
    elif arr.shape != (n_sc, _N6):
        raise ValueError("%s must have shape %s, got %s" % (name, (n_sc, _N6), arr.shape))
    return arr


def _masses(x: npt.ArrayLike, n_sc: int, name: str = "masses") -> np.ndarray:
    """(N,) masses [kg] from one scalar or N values."""
    m = _reals(x, name)
    if m.ndim == 0:
        return np.full(n_sc, float(m))
    if m.shape != (n_sc,):
        raise ValueError("%s must be a scalar or have shape (%d,) (one per spacecraft), got %s"
                         % (name, n_sc, m.shape))
    return np.ascontiguousarray(m)


def _mass_culprit(masses: np.ndarray, name: str = "masses") -> Callable[[], str]:
    def culprit() -> str:
        low = np.flatnonzero(~(masses >= _MIN_MASS_KG))
        return "%s[%d]" % (name, int(low[0])) if low.size else name
    return culprit


#: Smallest accepted mass [kg] (FF_PMP_MIN_MASS_KG of ff_pontryagin.h, 1e-6 kg): names the culprit only.
_MIN_MASS_KG = float(getattr(lib, "FF_PMP_MIN_MASS_KG", 1e-6))


def _pmp_call(cfun, orbit, theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses, u_min,
              u_max, steps, discretization, keep_trajectory, keep_controls,
              extra_named: Sequence[Tuple[str, Any]] = (),
              extra_culprits: Optional[_Culprits] = None) -> PmpPlan:
    """Fill an FfPmpProblem and the output buffers, call ``cfun(orbit, problem, work, plan, outputs)``."""
    c = _orbit_c(orbit)
    _choice(discretization, "discretization", _DISCRETIZATIONS)
    n_steps = _index(steps, "steps", lib.FF_ERR_STEPS_RANGE)
    x0 = _states(initial_lvlh_dtheta, "initial_lvlh_dtheta")
    n_sc = x0.shape[0]
    xf = _states(target_lvlh_dtheta, "target_lvlh_dtheta", n_sc)
    m = _masses(masses, n_sc)
    th1, th2 = _scalar(theta1, "theta1"), _scalar(theta2, "theta2")
    lo, hi = _scalar(u_min, "u_min"), _scalar(u_max, "u_max")
    problem = ffi.new("FfPmpProblem *")
    check_status(lib.ff_pmp_problem_init(problem))
    problem.num_spacecraft = n_sc
    problem.steps = n_steps
    problem.discretization = getattr(lib, _DISCRETIZATIONS[discretization])
    problem.theta1_rad = th1
    problem.theta2_rad = th2
    problem.u_min_n = lo
    problem.u_max_n = hi
    # N beyond MAX_SPACECRAFT: leave the arrays alone and let the C side say so.
    if 1 <= n_sc <= MAX_SPACECRAFT:
        for i in range(n_sc * _N6):
            problem.initial_lvlhd_dth[i] = float(x0.flat[i])
            problem.target_lvlhd_dth[i] = float(xf.flat[i])
        for i in range(n_sc):
            problem.mass_kg[i] = float(m[i])
    outputs = ffi.new("FfPmpOutputs *")
    traj = u = uc = None
    keep = []  # keeps the cdata buffers alive until the call returns
    sizes_ok = 1 <= n_sc <= MAX_SPACECRAFT and PMP_MIN_STEPS <= n_steps <= MAX_STEPS
    if sizes_ok and keep_trajectory:
        traj = np.zeros((n_steps + 1, n_sc, _N6))
        keep.append(ffi.from_buffer("double[]", traj, require_writable=True))
        outputs.traj_lvlhd_dth = keep[-1]
        outputs.traj_capacity = traj.size
    if sizes_ok and keep_controls:
        u = np.zeros((n_steps, n_sc, 3))
        uc = np.zeros((n_steps, n_sc, 3))
        keep.append(ffi.from_buffer("double[]", u, require_writable=True))
        outputs.u_lvlhd_mps2 = keep[-1]
        outputs.u_capacity = u.size
        keep.append(ffi.from_buffer("double[]", uc, require_writable=True))
        outputs.u_clamped_lvlhd_mps2 = keep[-1]
        outputs.u_clamped_capacity = uc.size
    cplan = ffi.new("FfPmpPlan *")
    work = ffi.new("FfPmpWork *")
    culprits = _culprits(
        NOT_INITIALISED="orbit", SPACECRAFT_RANGE="initial_lvlh_dtheta", STEPS_RANGE="steps",
        BAD_MODE="discretization", OUT_OF_RANGE=_larger(("theta1", th1), ("theta2", th2)),
        ANGLE_ORDER="theta2", SPAN_RANGE="theta2", MASS_RANGE=_mass_culprit(m),
        THRUST_LIMITS=lambda: "u_min" if (lo < 0.0 or lo > hi) else "u_max")
    culprits.update(extra_culprits or {})
    _check(cfun(c, problem, work, cplan, outputs),
           "N=%d, n=%d, %s, theta1=%r rad, theta2=%r rad" % (n_sc, n_steps, discretization, th1, th2),
           (("theta1", th1), ("theta2", th2), ("initial_lvlh_dtheta", x0), ("target_lvlh_dtheta", xf),
            ("masses", m), ("u_min", lo), ("u_max", hi)) + tuple(extra_named), culprits)
    return PmpPlan(orbit, cplan, traj, u, uc)


# ---------------------------------------------------------------------------
# Collision avoidance (eq. 10; C ff_pmp_plan_avoid)
# ---------------------------------------------------------------------------
_AVOID_MODES = {"off": "FF_PMP_AVOID_OFF", "fixed": "FF_PMP_AVOID_FIXED", "auto": "FF_PMP_AVOID_AUTO",
                "reference": "FF_PMP_AVOID_REFERENCE"}


def has_avoidance() -> bool:
    """True when the compiled core implements ff_pmp_plan_avoid (see _build_ffi.OPTIONAL_CDEFS)."""
    return hasattr(lib, "ff_pmp_plan_avoid")


def has_guidance() -> bool:
    """True when the compiled core implements the guidance object of ff_guidance.h."""
    return hasattr(lib, "ff_guidance_init")


def _need(flag: bool, what: str) -> None:
    if not flag:
        raise NotImplementedError("the compiled core has no %s" % what)


def avoidance_unit_weight(orbit: Orbit) -> float:
    """The scale-free weight delta0 = Gamma^-8 = (n^2 / (1 - e^2)^3)^4 [1/s^4] of ``orbit``
    (C ``ff_pmp_avoidance_unit_weight``): unit penalty weight in the planner's internal
    scaling, the start of the ``"auto"`` continuation."""
    _need(has_avoidance(), "ff_pmp_avoidance_unit_weight")
    out = ffi.new("double *")
    _check(lib.ff_pmp_avoidance_unit_weight(_orbit_c(orbit), out), None,
           culprits=_culprits(NOT_INITIALISED="orbit"))
    return float(out[0])


@dataclass
class Avoidance:
    """Collision-avoidance settings (eq. 10), the C ``FfPmpAvoidance``.

    Args:
        rho_min: distance below which the penalty acts [m], > 0.
        weight: delta0 [1/s^4] (fixed weight, damped iteration) or ``"auto"`` (bounded
            continuation of delta0 until the closest approach reaches auto_fraction rho_min;
            it starts at ``auto_start``, default :func:`avoidance_unit_weight`).
        relaxation, adapt_relaxation, max_iterations, tol_rel, auto_growth, auto_fraction:
            the damped iteration and continuation (C field names); None keeps the C default of
            ``ff_pmp_avoidance_init`` (0.5, adaptive, FF_PMP_AVOID_MAX_ITER = 64, 1e-3, 4, 0.9).
        auto_start: start weight of ``"auto"`` [1/s^4], None = the orbit's unit weight.

    Out-of-range values are reported by the C side when the settings are used
    (RhoMinRangeError, WeightRangeError, RelaxationRangeError, IterationsRangeError,
    ToleranceRangeError, ContinuationRangeError, NotFiniteError).
    """

    rho_min: float
    weight: Union[float, str]
    relaxation: Optional[float] = None
    adapt_relaxation: Optional[bool] = None
    max_iterations: Optional[int] = None
    tol_rel: Optional[float] = None
    auto_growth: Optional[float] = None
    auto_fraction: Optional[float] = None
    auto_start: Optional[float] = None


def _fill_avoidance(cavoid, orbit: Orbit, settings: Optional[Avoidance], prefix: str = "avoidance."
                    ) -> Tuple[Tuple[Tuple[str, Any], ...], _Culprits]:
    """ff_pmp_avoidance_init into ``cavoid`` (FfPmpAvoidance * cdata), then ``settings`` (None: off).

    Returns the (name, value) settings as given to C and the argument each avoidance status
    points at (names ``prefix`` + field), for :func:`_check`.
    """
    check_status(lib.ff_pmp_avoidance_init(cavoid))
    if settings is None:
        return (), {}
    if not isinstance(settings, Avoidance):
        raise TypeError("%s must be an ffcore.Avoidance (or None), got %s"
                        % (prefix.rstrip(".") or "avoidance", type(settings).__name__))
    cavoid.rho_min_m = _scalar(settings.rho_min, prefix + "rho_min")
    weight_name = prefix + "weight"
    if isinstance(settings.weight, str):
        _choice(settings.weight, weight_name, ("auto",))
        cavoid.mode = lib.FF_PMP_AVOID_AUTO
        if settings.auto_start is None:
            cavoid.delta0 = avoidance_unit_weight(orbit)
        else:
            weight_name = prefix + "auto_start"
            cavoid.delta0 = _scalar(settings.auto_start, weight_name)
    else:
        cavoid.mode = lib.FF_PMP_AVOID_FIXED
        cavoid.delta0 = _scalar(settings.weight, weight_name)
    for name in ("relaxation", "tol_rel", "auto_growth", "auto_fraction"):
        value = getattr(settings, name)
        if value is not None:
            setattr(cavoid, name, _scalar(value, prefix + name))
    if settings.adapt_relaxation is not None:
        cavoid.adapt_relaxation = 1 if settings.adapt_relaxation else 0
    if settings.max_iterations is not None:
        cavoid.max_iterations = _index(settings.max_iterations, prefix + "max_iterations",
                                       lib.FF_ERR_ITERATIONS_RANGE)
    named = ((prefix + "rho_min", float(cavoid.rho_min_m)), (weight_name, float(cavoid.delta0)),
             (prefix + "relaxation", float(cavoid.relaxation)), (prefix + "tol_rel", float(cavoid.tol_rel)),
             (prefix + "auto_growth", float(cavoid.auto_growth)),
             (prefix + "auto_fraction", float(cavoid.auto_fraction)))
    growth = float(cavoid.auto_growth)
    culprits = _culprits(
        RHO_MIN_RANGE=prefix + "rho_min", WEIGHT_RANGE=weight_name, RELAXATION_RANGE=prefix + "relaxation",
        ITERATIONS_RANGE=prefix + "max_iterations", TOLERANCE_RANGE=prefix + "tol_rel",
        CONTINUATION_RANGE=lambda: prefix + ("auto_growth" if not growth > 1.0 else "auto_fraction"))
    return named, culprits


class PmpAvoidReport:
    """What ff_pmp_plan_avoid did, the C ``FfPmpAvoidReport`` (copied; see ff_pontryagin.h).

    Attributes:
        mode: ``"off"``, ``"fixed"``, ``"auto"`` or ``"reference"``.
        converged: the last damped iteration met tol_rel (True when no penalty was active).
        iterations: plans solved after the avoidance-free one (all continuation steps).
        auto_steps: weights tried by ``"auto"`` (else 0 or 1).
        auto_reached: ``"auto"`` reached auto_fraction rho_min with a settled residual.
        endpoint_violation: a pair is inside rho_min at theta1 or theta2 (no weight can help).
        residual: last max_k,i |X_m(k) - r_m(k)| [m]; relaxation_final: omega of the last update.
        delta0_used: weight of the returned plan [1/s^4]; cost_avoidance: its penalty
            [m^2/(s^4 rad)].
        closest: closest approach of the returned plan over the nodes [m] (planned, linear
            model); closest_pair (i, j) 0-based, i < j; closest_step: node k; closest_theta [rad].
        unprotected_closest: closest approach of the avoidance-free plan [m].
    """

    _FIELDS = ("mode", "converged", "iterations", "auto_steps", "auto_reached", "endpoint_violation",
               "residual", "relaxation_final", "delta0_used", "cost_avoidance", "closest", "closest_pair",
               "closest_step", "closest_theta", "unprotected_closest")

    def __init__(self, c) -> None:
        self.mode = {int(getattr(lib, v)): k for k, v in _AVOID_MODES.items()}.get(int(c.mode), int(c.mode))
        self.converged = bool(c.converged)
        self.iterations = int(c.iterations)
        self.auto_steps = int(c.auto_steps)
        self.auto_reached = bool(c.auto_reached)
        self.endpoint_violation = bool(c.endpoint_violation)
        self.residual = float(c.residual_m)
        self.relaxation_final = float(c.relaxation_final)
        self.delta0_used = float(c.delta0_used)
        self.cost_avoidance = float(c.cost_avoidance)
        self.closest = float(c.closest_m)
        self.closest_pair = (int(c.closest_i), int(c.closest_j))
        self.closest_step = int(c.closest_step)
        self.closest_theta = float(c.closest_theta_rad)
        self.unprotected_closest = float(c.unprotected_closest_m)

    def as_dict(self) -> dict:
        """The fields as a plain dict (closest_pair as a list)."""
        out = {k: getattr(self, k) for k in self._FIELDS}
        out["closest_pair"] = list(self.closest_pair)
        return out

    def __repr__(self) -> str:
        return ("PmpAvoidReport(mode=%r, converged=%r, iterations=%d, closest=%.6g m %r, "
                "unprotected_closest=%.6g m, delta0_used=%.6g)"
                % (self.mode, self.converged, self.iterations, self.closest, self.closest_pair,
                   self.unprotected_closest, self.delta0_used))


class PmpAvoider:
    """Reusable collision-avoiding planner (C ``ff_pmp_plan_avoid``).

    Owns the C reference-trajectory work ``FfPmpAvoidWork`` (FF_PMP_REF_MAX_LEN reals, about
    1.5 MB at the default 8192 steps / 8 spacecraft), allocated once here and reused by every
    :meth:`plan`, so a loop of replans does not reallocate it. Its contents do not carry over
    between calls (each plan starts from its own avoidance-free plan).

    Args:
        orbit: reference orbit.
        rho_min: rho_min [m]; weight: delta0 [1/s^4] or ``"auto"``; settings: the other
            fields of :class:`Avoidance` (relaxation, adapt_relaxation, max_iterations,
            tol_rel, auto_growth, auto_fraction, auto_start). Or :meth:`from_settings`.
    """

    def __init__(self, orbit: Orbit, rho_min: Scalar, weight, **settings) -> None:
        _need(has_avoidance(), "ff_pmp_plan_avoid")
        self.orbit = orbit
        _orbit_c(orbit)
        self.settings = Avoidance(rho_min, weight, **settings)
        self._avoid = ffi.new("FfPmpAvoidance *")
        self._named, self._culprits = _fill_avoidance(self._avoid, orbit, self.settings)
        self._work = ffi.new("FfPmpAvoidWork *")

    @classmethod
    def from_settings(cls, orbit: Orbit, settings: Avoidance) -> "PmpAvoider":
        """A planner with the given :class:`Avoidance` settings."""
        if not isinstance(settings, Avoidance):
            raise TypeError("avoidance must be an ffcore.Avoidance, got %s" % type(settings).__name__)
        fields = {k: v for k, v in vars(settings).items() if k not in ("rho_min", "weight")}
        return cls(orbit, settings.rho_min, settings.weight, **fields)

    def plan(self, theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses, u_min=0.0,
             u_max=1e30, steps=PMP_DEFAULT_STEPS, discretization="exact", keep_trajectory=True,
             keep_controls=True, reference: Optional[npt.ArrayLike] = None, warm_start: bool = False
             ) -> Tuple[PmpPlan, PmpAvoidReport]:
        """As :func:`pmp_plan`, with the penalty of eq. (10); returns (plan, report).

        ``reference``: optional (n+1, N, 3) positions (x, y, z) LVLH_D [m] at the nodes: one plan
        with D(k) evaluated on it (mode ``"reference"``, no iteration; for tests).
        ``warm_start``: start the damped iteration (weight a number or ``"auto"``) from
        ``reference`` instead of the avoidance-free plan (C ``warm_start = 1``), or, without
        ``reference``, from the work's current contents: the last plan's reference, possibly
        moved onto this grid by :meth:`resample`.
        """
        report = ffi.new("FfPmpAvoidReport *")
        avoid, work = self._avoid, self._work
        named = self._named
        if not isinstance(warm_start, bool):
            raise TypeError("warm_start must be a bool, got %s" % type(warm_start).__name__)
        if warm_start or reference is not None:
            avoid = ffi.new("FfPmpAvoidance *", avoid[0])  # this call's settings; self's stay as set
            avoid.warm_start = 1 if warm_start else 0
        if reference is not None:
            ref = np.ascontiguousarray(_reals(reference, "reference"))
            n_sc = _states(initial_lvlh_dtheta, "initial_lvlh_dtheta").shape[0]
            shape = (_index(steps, "steps", lib.FF_ERR_STEPS_RANGE) + 1, n_sc, 3)
            if ref.shape != shape:
                raise ValueError("reference must have shape %s, got %s" % (shape, ref.shape))
            if ref.size > int(lib.FF_PMP_REF_MAX_LEN):
                raise error_for_status(lib.FF_ERR_STEPS_RANGE, "argument steps: reference longer than "
                                       "FF_PMP_REF_MAX_LEN = %d reals" % int(lib.FF_PMP_REF_MAX_LEN), "steps")
            np.frombuffer(ffi.buffer(work.ref_pos_lvlhd_m), dtype=np.float64)[:ref.size] = ref.ravel()
            if not warm_start:
                avoid.mode = lib.FF_PMP_AVOID_REFERENCE
            named = named + (("reference", ref),)

        def call(c, problem, pwork, cplan, outputs):
            return lib.ff_pmp_plan_avoid(c, problem, avoid, pwork, work, cplan, report, outputs)
        p = _pmp_call(call, self.orbit, theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses,
                      u_min, u_max, steps, discretization, keep_trajectory, keep_controls,
                      extra_named=named, extra_culprits=self._culprits)
        return p, PmpAvoidReport(report)


    def reference(self, steps: int, num_spacecraft: int) -> np.ndarray:
        """Copy of the work's reference, (steps+1, N, 3) positions (x, y, z) LVLH_D [m]: after a
        plan, its last relaxed reference (meaningless after an error)."""
        n_steps = _index(steps, "steps", lib.FF_ERR_STEPS_RANGE)
        n_sc = _index(num_spacecraft, "num_spacecraft", lib.FF_ERR_SPACECRAFT_RANGE)
        if not 1 <= n_sc <= MAX_SPACECRAFT:
            raise error_for_status(lib.FF_ERR_SPACECRAFT_RANGE, "argument num_spacecraft: %d" % n_sc,
                                   "num_spacecraft")
        size = (n_steps + 1) * n_sc * 3
        if n_steps < 0 or size > int(lib.FF_PMP_REF_MAX_LEN):
            raise error_for_status(lib.FF_ERR_STEPS_RANGE, "argument steps: (steps+1) N 3 = %d outside "
                                   "1..FF_PMP_REF_MAX_LEN" % size, "steps")
        buf = np.frombuffer(ffi.buffer(self._work.ref_pos_lvlhd_m), dtype=np.float64)[:size]
        return buf.copy().reshape(n_steps + 1, n_sc, 3)

    def resample(self, num_spacecraft: int, theta_old: Scalar, steps_old: int, theta_new: Scalar,
                 steps_new: int, theta2: Scalar) -> None:
        """Move the work's reference from the grid (theta_old, steps_old) onto (theta_new,
        steps_new) with the same end theta2, in place (C ``ff_pmp_resample_reference``: linear in
        theta; theta_old <= theta_new < theta2, steps_new <= steps_old), for a warm start."""
        n_sc = _index(num_spacecraft, "num_spacecraft", lib.FF_ERR_SPACECRAFT_RANGE)
        n_old = _index(steps_old, "steps_old", lib.FF_ERR_STEPS_RANGE)
        n_new = _index(steps_new, "steps_new", lib.FF_ERR_STEPS_RANGE)
        th_old, th_new = _scalar(theta_old, "theta_old"), _scalar(theta_new, "theta_new")
        th2 = _scalar(theta2, "theta2")
        named: Tuple[Tuple[str, Any], ...] = (("theta_old", th_old), ("theta_new", th_new), ("theta2", th2))
        if 1 <= n_sc <= MAX_SPACECRAFT and 0 <= n_old and (n_old + 1) * n_sc * 3 <= int(lib.FF_PMP_REF_MAX_LEN):
            # the work's reference is an input too (a NaN in it is FF_ERR_NOT_FINITE): name its element
            ref = np.frombuffer(ffi.buffer(self._work.ref_pos_lvlhd_m), dtype=np.float64)
            named += (("reference", ref[:(n_old + 1) * n_sc * 3].reshape(n_old + 1, n_sc, 3)),)
        _check(lib.ff_pmp_resample_reference(self._work, n_sc, th_old, n_old, th_new, n_new, th2),
               "resample N=%d, %d steps from %r to %d steps from %r, theta2 %r"
               % (n_sc, n_old, th_old, n_new, th_new, th2), named,
               _culprits(SPACECRAFT_RANGE="num_spacecraft",
                         STEPS_RANGE=lambda: "steps_new" if PMP_MIN_STEPS <= n_old <= MAX_STEPS else "steps_old",
                         ANGLE_ORDER=lambda: "theta_new" if th_new < th_old else "theta2"))


def pmp_plan_avoid(orbit: Orbit, theta1: Scalar, theta2: Scalar, initial_lvlh_dtheta: npt.ArrayLike,
                   target_lvlh_dtheta: npt.ArrayLike, masses: npt.ArrayLike, avoidance: Avoidance,
                   u_min: Scalar = 0.0, u_max: Scalar = 1e30, steps: int = PMP_DEFAULT_STEPS,
                   discretization: str = "exact", keep_trajectory: bool = True, keep_controls: bool = True,
                   reference: Optional[npt.ArrayLike] = None) -> Tuple[PmpPlan, PmpAvoidReport]:
    """Plan with collision avoidance (eqs. 10-19 with D(k); C ``ff_pmp_plan_avoid``).

    Arguments as :func:`pmp_plan`, plus ``avoidance`` (:class:`Avoidance`) and ``reference``
    (see :meth:`PmpAvoider.plan`). Allocates the 1.5 MB avoidance work per call: use a
    :class:`PmpAvoider` for repeated plans. Every returned plan meets its targets; whether
    the iteration converged and the closest approach are in the :class:`PmpAvoidReport`.

    Raises:
        the statuses of :func:`pmp_plan`, and RhoMinRangeError, WeightRangeError,
        RelaxationRangeError, IterationsRangeError, ToleranceRangeError,
        ContinuationRangeError, BadModeError, NotFiniteError for bad settings.
    """
    _orbit_c(orbit)
    return PmpAvoider.from_settings(orbit, avoidance).plan(
        theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses, u_min=u_min, u_max=u_max,
        steps=steps, discretization=discretization, keep_trajectory=keep_trajectory,
        keep_controls=keep_controls, reference=reference)


# ---------------------------------------------------------------------------
# On-board guidance object (ff_guidance.h)
# ---------------------------------------------------------------------------
#: Fewest steps of a guidance replan (FF_GUIDANCE_MIN_STEPS).
GUIDANCE_MIN_STEPS: int = int(getattr(lib, "FF_GUIDANCE_MIN_STEPS", 16))


@dataclass
class GuidanceConfig:
    """Configuration of the on-board guidance object, the C ``FfGuidanceConfig``.

    The defaults are those of ``ff_guidance_config_init`` (the paper's schedule 400 s / 70 s /
    1800 s, no clamp, no avoidance; tests/python/test_binding.py checks they agree).

    Args:
        t1, t2: manoeuvre window, time since perigee [s], t2 > t1.
        targets_lvlh_dt: (N, 6) (or (6,) for N = 1) states at t2, LVLH_D in paper order
            [x, dx/dt, z, dz/dt, y, dy/dt], m and m/s (d/dt velocities, as a navigation filter
            gives them; converted to d/dtheta inside the C code).
        masses: (N,) masses [kg] (a scalar is broadcast).
        steps: steps of a plan over the full window; later replans keep its step size.
        discretization: ``"exact"`` or ``"euler"``.
        u_min, u_max: per-axis dead band and saturation of eq. (9) [N].
        avoidance: :class:`Avoidance` settings of every replan, or None (off).
        replan_every, final_replan_every, final_window: the schedule [s].
        min_replan_window: no replan with less than this left before t2 [s].
        warm_start: start each replan's avoidance iteration from the previous replan's
            reference, resampled onto the new nodes (C ``FfGuidanceConfig::warm_start``).
    """

    t1: float
    t2: float
    targets_lvlh_dt: npt.ArrayLike
    masses: npt.ArrayLike
    steps: int = PMP_DEFAULT_STEPS
    discretization: str = "exact"
    u_min: float = 0.0
    u_max: float = 1e30
    avoidance: Optional[Avoidance] = None
    replan_every: float = 400.0
    final_replan_every: float = 70.0
    final_window: float = 1800.0
    min_replan_window: float = 10.0
    warm_start: bool = True


class Guidance:
    """The on-board guidance object of ff_guidance.h (C ``FfGuidance``): initialised once,
    replanned from the estimated states at the scheduled instants, asked for the clamped
    command at any time. The C code decides when to replan and what to command; this class only
    moves arrays in and out and turns statuses into exceptions.

    Frames: states in and targets LVLH_D in paper order [x, dx/dt, z, dz/dt, y, dy/dt] (m, m/s,
    **d/dt** velocities), shape (N, 6); commands out (N, 3) clamped accelerations (u_x, u_y, u_z)
    in LVLH_D [m/s^2], zero from t2 on. Times are seconds since perigee.

    Memory: the C object holds the stored plan's controls and the avoidance reference inline,
    ``nbytes`` = sizeof(FfGuidance) = 3 148 544 bytes at the default FF_MAX_STEPS = 8192 /
    FF_MAX_SPACECRAFT = 8. It is allocated ONCE, here (``ffi.new``, zero-filled, owned by this
    Python object and freed with it); keep one instance per closed-loop run and call
    :meth:`step` every cycle, never re-create it per cycle. Not re-entrant: do not share an
    instance between threads.

    Args:
        orbit: reference orbit (copied into the C object).
        config: :class:`GuidanceConfig`.

    Raises (at construction, from ff_guidance_init): SpacecraftRangeError, StepsRangeError
    (steps outside [GUIDANCE_MIN_STEPS, MAX_STEPS]), BadModeError, NotFiniteError,
    AngleOrderError (t2 <= t1), SpanRangeError, OutOfRangeError, MassRangeError,
    ThrustLimitsError, ScheduleRangeError, and the avoidance statuses (RhoMinRangeError ..
    ContinuationRangeError); ValueError for inconsistent array shapes.
    """

    def __init__(self, orbit: Orbit, config: GuidanceConfig) -> None:
        _need(has_guidance(), "ff_guidance.h implementation")
        c_orbit = _orbit_c(orbit)
        if not isinstance(config, GuidanceConfig):
            raise TypeError("config must be an ffcore.GuidanceConfig, got %s" % type(config).__name__)
        _choice(config.discretization, "discretization", _DISCRETIZATIONS)
        targets = _states(config.targets_lvlh_dt, "targets_lvlh_dt")
        n_sc = targets.shape[0]
        masses = _masses(config.masses, n_sc)
        cfg = ffi.new("FfGuidanceConfig *")
        check_status(lib.ff_guidance_config_init(cfg))
        cfg.t1_s = _scalar(config.t1, "t1")
        cfg.t2_s = _scalar(config.t2, "t2")
        cfg.num_spacecraft = n_sc
        cfg.steps = _index(config.steps, "steps", lib.FF_ERR_STEPS_RANGE)
        cfg.discretization = getattr(lib, _DISCRETIZATIONS[config.discretization])
        if 1 <= n_sc <= MAX_SPACECRAFT:  # beyond: leave the arrays alone and let the C side say so
            for i in range(n_sc * _N6):
                cfg.target_lvlhd_dt[i] = float(targets.flat[i])
            for i in range(n_sc):
                cfg.mass_kg[i] = float(masses[i])
        cfg.u_min_n = _scalar(config.u_min, "u_min")
        cfg.u_max_n = _scalar(config.u_max, "u_max")
        avoid_named, avoid_culprits = _fill_avoidance(ffi.addressof(cfg[0], "avoidance"), orbit,
                                                      config.avoidance)
        schedule = {}
        for name in ("replan_every", "final_replan_every", "final_window", "min_replan_window"):
            schedule[name] = _scalar(getattr(config, name), name)
            setattr(cfg, name + "_s", schedule[name])
        if not isinstance(config.warm_start, bool):
            raise TypeError("warm_start must be a bool, got %s" % type(config.warm_start).__name__)
        cfg.warm_start = 1 if config.warm_start else 0
        t1, t2, lo, hi = float(cfg.t1_s), float(cfg.t2_s), float(cfg.u_min_n), float(cfg.u_max_n)

        def schedule_culprit() -> str:  # the rule of ff_guidance.h's FF_ERR_SCHEDULE_RANGE
            if not schedule["replan_every"] > 0.0:
                return "replan_every"
            if not schedule["final_replan_every"] > 0.0:
                return "final_replan_every"
            if not schedule["final_window"] >= 0.0:
                return "final_window"
            return "min_replan_window"
        culprits = _culprits(
            NOT_INITIALISED="orbit", SPACECRAFT_RANGE="targets_lvlh_dt", STEPS_RANGE="steps",
            BAD_MODE="discretization", ANGLE_ORDER="t2", SPAN_RANGE="t2",
            OUT_OF_RANGE=lambda: "t1" if abs(t1) >= abs(t2) else "t2", MASS_RANGE=_mass_culprit(masses),
            THRUST_LIMITS=lambda: "u_min" if (lo < 0.0 or lo > hi) else "u_max",
            SCHEDULE_RANGE=schedule_culprit)
        culprits.update(avoid_culprits)
        named = ((("t1", t1), ("t2", t2), ("targets_lvlh_dt", targets), ("masses", masses), ("u_min", lo),
                  ("u_max", hi)) + tuple(schedule.items()) + avoid_named)
        self.orbit = orbit
        self.config = config
        self.num_spacecraft = n_sc
        self._g = ffi.new("FfGuidance *")  # the one ~3.1 MB allocation (see the class docstring)
        _check(lib.ff_guidance_init(self._g, c_orbit, cfg),
               "guidance configuration: N=%d, steps=%d, t1=%r s, t2=%r s" % (n_sc, int(cfg.steps), t1, t2),
               named, culprits)
        self._states = np.zeros(MAX_SPACECRAFT * _N6)
        self._states_c = ffi.from_buffer("double[]", self._states)
        self._cmd = np.zeros(int(lib.FF_GUIDANCE_CMD_LEN))
        self._cmd_c = ffi.from_buffer("double[]", self._cmd, require_writable=True)
        self._replanned = ffi.new("int *")

    #: sizeof(FfGuidance) [bytes] of this build.
    nbytes: int = int(ffi.sizeof("FfGuidance")) if has_guidance() else 0

    # -- calls ---------------------------------------------------------------------------
    def _guidance(self):
        g = getattr(self, "_g", None)
        if g is None or not hasattr(self, "_cmd_c"):  # Guidance.__new__ without (a successful) __init__
            raise error_for_status(lib.FF_ERR_NOT_INITIALISED, "argument guidance: Guidance.__init__ did not "
                                   "complete", "guidance")
        return g

    def _load_states(self, states_lvlh_dt: npt.ArrayLike) -> np.ndarray:
        x = _states(states_lvlh_dt, "states_lvlh_dt", self.num_spacecraft)
        self._states[:self.num_spacecraft * _N6] = x.ravel()
        return x

    _CULPRITS = _culprits(OUT_OF_RANGE="t_s", NOT_INITIALISED="guidance")

    def _command_out(self) -> np.ndarray:
        return self._cmd[:3 * self.num_spacecraft].reshape(self.num_spacecraft, 3).copy()

    def step(self, t_s: Scalar, states_lvlh_dt: npt.ArrayLike) -> Tuple[np.ndarray, bool]:
        """One guidance cycle (``ff_guidance_step_lvlhd_dt``): replan from the estimated states
        if the C schedule says one is due (or there is no plan yet), then return the clamped
        command at t.

        Args:
            t_s: time since perigee [s], >= t1.
            states_lvlh_dt: (N, 6) estimated states at t (LVLH_D, paper order, d/dt); read by
                the C code only when it replans.

        Returns:
            (command (N, 3) LVLH_D [m/s^2], replanned: True if a replan succeeded in this call).

        Raises:
            OutOfRangeError (t < t1 or before the stored plan), NotFiniteError, a failed
            replan's status (e.g. IllConditionedError): the C object then holds no plan and
            retries at the next call; it stays usable.
        """
        g = self._guidance()
        t = _scalar(t_s, "t_s")
        x = self._load_states(states_lvlh_dt)
        _check(lib.ff_guidance_step_lvlhd_dt(g, t, self._states_c, self._cmd_c, self._replanned),
               "guidance step at t=%r s" % t, (("t_s", t), ("states_lvlh_dt", x)), self._CULPRITS)
        return self._command_out(), bool(self._replanned[0])

    def replan(self, t_s: Scalar, states_lvlh_dt: npt.ArrayLike) -> None:
        """Replan now (``ff_guidance_replan_lvlhd_dt``) over [theta(t), theta2] from the estimated
        states; the next scheduled instant becomes the first one after t.

        Raises OutOfRangeError (t outside [t1, t2 - min_replan_window]), NotFiniteError, the
        planner's statuses (the stored plan is then discarded: commands zero until a replan
        succeeds)."""
        g = self._guidance()
        t = _scalar(t_s, "t_s")
        x = self._load_states(states_lvlh_dt)
        _check(lib.ff_guidance_replan_lvlhd_dt(g, t, self._states_c), "guidance replan at t=%r s" % t,
               (("t_s", t), ("states_lvlh_dt", x)), self._CULPRITS)

    def command(self, t_s: Scalar) -> np.ndarray:
        """(N, 3) clamped command of the stored plan at t (``ff_guidance_command_lvlhd``): the
        control of the plan step containing theta(t), zero from t2 on. No replan.

        Raises NotInitialisedError (no plan), OutOfRangeError (t before the plan's start)."""
        g = self._guidance()
        t = _scalar(t_s, "t_s")
        _check(lib.ff_guidance_command_lvlhd(g, t, self._cmd_c), "guidance command at t=%r s" % t,
               (("t_s", t),), self._CULPRITS)
        return self._command_out()

    def next_replan_after(self, t_s: Scalar) -> float:
        """First scheduled replan instant strictly after t [s] (t2 when none is left); the
        schedule only (``ff_guidance_next_replan_s``)."""
        g = self._guidance()
        t = _scalar(t_s, "t_s")
        out = ffi.new("double *")
        _check(lib.ff_guidance_next_replan_s(g, t, out), "t=%r s" % t, (("t_s", t),), self._CULPRITS)
        return float(out[0])

    # -- state of the C object (read-only copies) ----------------------------------------
    @property
    def next_replan(self) -> float:
        """The next scheduled replan instant [s] (t2 when none is left; t1 before the first plan)."""
        return float(self._guidance().next_replan_s)

    @property
    def t1(self) -> float:
        return float(self._guidance().config.t1_s)

    @property
    def t2(self) -> float:
        return float(self._guidance().config.t2_s)

    @property
    def min_replan_window(self) -> float:
        return float(self._guidance().config.min_replan_window_s)

    @property
    def theta1(self) -> float:
        """theta(t1) [rad] (unwrapped)."""
        return float(self._guidance().theta1_rad)

    @property
    def theta2(self) -> float:
        """theta(t2) [rad]."""
        return float(self._guidance().theta2_rad)

    @property
    def dtheta_nominal(self) -> float:
        """(theta2 - theta1) / steps: the step size every replan keeps [rad]."""
        return float(self._guidance().dtheta_nominal_rad)

    @property
    def have_plan(self) -> bool:
        return bool(self._guidance().have_plan)

    @property
    def replans(self) -> int:
        """Successful replans so far."""
        return int(self._guidance().replans)

    @property
    def failed_replans(self) -> int:
        """Replan attempts that returned an error."""
        return int(self._guidance().failed_replans)

    @property
    def warm_replans(self) -> int:
        """Successful replans whose avoidance iteration was warm-started."""
        return int(self._guidance().warm_replans)

    @property
    def last_replan_warm(self) -> bool:
        """Whether the last replan attempt was warm-started."""
        return bool(self._guidance().last_replan_warm)

    @property
    def last_replan_status(self) -> int:
        """C status of the last replan attempt (FF_OK = 0 before any)."""
        return int(self._guidance().last_replan_status)

    @property
    def last_replan_error(self) -> Optional[FfcoreError]:
        """The exception of the last replan attempt's status, or None if it succeeded."""
        code = self.last_replan_status
        return None if code == lib.FF_OK else error_for_status(code)

    @property
    def plan_t(self) -> float:
        """Time of the stored plan's start [s]."""
        return float(self._guidance().plan_t_s)

    @property
    def plan_theta(self) -> float:
        """theta at the stored plan's start [rad]."""
        return float(self._guidance().plan_theta_rad)

    @property
    def plan_steps(self) -> int:
        """Steps of the stored plan (0 without one)."""
        return int(self._guidance().plan.steps) if self.have_plan else 0

    @property
    def plan_cost(self) -> float:
        """J_energy of the stored plan [m^2/s^4 rad] (0 without one)."""
        return float(self._guidance().plan.cost_energy) if self.have_plan else 0.0

    @property
    def plan(self) -> Optional[PmpPlan]:
        """The stored plan as a :class:`PmpPlan` (copies; ``controls_clamped`` (n, N, 3) is the
        table the commands come from; no trajectory or unclamped controls), None without one."""
        if not self.have_plan:
            return None
        p = self._guidance().plan
        n, n_sc = int(p.steps), int(p.num_spacecraft)
        uc = np.frombuffer(ffi.buffer(self._guidance().u_clamped_lvlhd_mps2), dtype=np.float64)[:3 * n * n_sc]
        return PmpPlan(self.orbit, p, None, None, uc.reshape(n, n_sc, 3).copy())

    @property
    def report(self) -> Optional[PmpAvoidReport]:
        """Avoidance report of the stored plan (closest approach also with avoidance off), None
        without a plan."""
        return PmpAvoidReport(self._guidance().report) if self.have_plan else None

    def __repr__(self) -> str:
        if getattr(self, "_g", None) is None or not hasattr(self, "_cmd_c"):
            return "Guidance(<not initialised>)"
        return "Guidance(N=%d, t1=%r, t2=%r, replans=%d, next_replan=%r)" % (
            self.num_spacecraft, self.t1, self.t2, self.replans, self.next_replan)
