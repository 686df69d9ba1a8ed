"""Python values to C arguments and back: the conversions every wrapper module shares.

What the C side cannot see is refused here, before the call: ``TypeError`` for a value that
is not a real number (None, str, bool, complex) or a count that is not an integer, ``ValueError``
for a wrong array shape; an integer too large for a C ``int`` gets its argument's range status.
"""

from __future__ import annotations

import numbers
import operator
from typing import Any, Callable, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._errors import error_for_status
from ._ffcore_cffi import ffi, lib

Scalar = Union[float, int, np.floating, np.integer]

# The binding is written for the double build (the CMake default, which the
# package build reads). A float build would need a float32 binding: refuse it.
if lib.FF_REAL_IS_FLOAT != 0 or ffi.sizeof("ff_real") != ffi.sizeof("double"):
    raise ImportError("ffcore._ffcore_cffi was built with FF_REAL=float; the Python layer needs double")

#: Version of the C core, (major, minor, patch).
VERSION: Tuple[int, int, int] = (int(lib.FFCORE_VERSION_MAJOR), int(lib.FFCORE_VERSION_MINOR),
                                 int(lib.FFCORE_VERSION_PATCH))

N6 = 6  # entries of a relative state
MAT6 = 36  # entries of a 6x6 matrix

_INT_BITS = 8 * int(ffi.sizeof("int"))
_INT_MIN, _INT_MAX = -(2 ** (_INT_BITS - 1)), 2 ** (_INT_BITS - 1) - 1
_KIND_NAMES = {"b": "bool", "U": "str", "S": "bytes", "c": "complex", "M": "datetime64",
               "m": "timedelta64", "V": "void"}


def reals(x: Any, name: str) -> np.ndarray:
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


def array_in(x: npt.ArrayLike, shape: Tuple[int, ...], name: str):
    """Contiguous float64 copy/view of ``x`` with ``shape`` and its C buffer."""
    arr = np.ascontiguousarray(reals(x, name))
    if arr.shape != shape:
        raise ValueError("%s must have shape %s, got %s" % (name, shape, arr.shape))
    return arr, ffi.from_buffer("double[]", arr)


def array_out(shape: Tuple[int, ...]):
    """A zeroed float64 array of ``shape`` and its writable C buffer."""
    arr = np.zeros(shape, dtype=np.float64)
    return arr, ffi.from_buffer("double[]", arr, require_writable=True)


def scalar(x: Scalar, name: str) -> float:
    """A Python float from a real scalar (0-d arrays allowed)."""
    arr = reals(x, name)
    if arr.ndim != 0:
        raise ValueError("%s must be a scalar, got shape %s" % (name, arr.shape))
    return float(arr)


def index(x: Any, name: str, range_status: int) -> int:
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


def choice(x: Any, name: str, choices) -> str:
    """A string key of ``choices``: TypeError if not a str, BadModeError if not one of them."""
    if not isinstance(x, str):
        raise TypeError("%s must be a str (one of %s), got %s"
                        % (name, ", ".join(repr(c) for c in choices), type(x).__name__))
    if x not in choices:
        raise error_for_status(lib.FF_ERR_BAD_MODE, "argument %s: %r, expected %s"
                               % (name, x, " or ".join(repr(c) for c in choices)), name)
    return x


def flag(x: Any, name: str) -> int:
    """1 or 0 for a C ``int`` switch from a bool; TypeError for anything else."""
    if not isinstance(x, bool):
        raise TypeError("%s must be a bool, got %s" % (name, type(x).__name__))
    return 1 if x else 0


def elementwise(fn: Callable[[float], float], x: npt.ArrayLike, name: str):
    """Apply a scalar function: float for a scalar, ndarray of the same shape otherwise."""
    arr = reals(x, name)
    if arr.ndim == 0:
        return fn(float(arr))
    flat = np.array([fn(float(v)) for v in arr.ravel()], dtype=np.float64)
    return flat.reshape(arr.shape)


def unpack(cdata, n: int) -> np.ndarray:
    """The first ``n`` reals of a C array, as a new float64 array."""
    return np.array(ffi.unpack(cdata, n), dtype=np.float64)


def put(c_array, values: np.ndarray) -> None:
    """Copy float64 ``values`` (any shape, row-major) into the C array ``c_array`` from its first
    element: the bytes as they are, so every double arrives bit for bit."""
    flat = np.ascontiguousarray(values, dtype=np.float64).ravel()
    if flat.size > len(c_array):
        raise ValueError("%d reals do not fit a C array of %d" % (flat.size, len(c_array)))
    ffi.memmove(c_array, flat, flat.nbytes)


def reals_view(c_array, n: int) -> np.ndarray:
    """A float64 view (no copy) of the first ``n`` reals of the C array ``c_array``."""
    return np.frombuffer(ffi.buffer(c_array), dtype=np.float64)[:n]
