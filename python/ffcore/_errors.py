"""Statuses of the C core as Python exceptions, and the one status check after every C call.

The status names come from the compiled library (``ff_status_name`` over 0 ..
FF_STATUS_COUNT - 1, :data:`STATUS_NAMES`); the exception classes are built from them and the
rows of :mod:`ffcore._status_table`, and the import fails when the two disagree.

:func:`check` raises the exception of a non-OK status naming the Python argument at fault:
the first non-finite input for FF_ERR_NOT_FINITE, else the argument a call's ``culprits`` give
for that status (see :func:`culprits`).
"""

from __future__ import annotations

import math
from typing import Any, Callable, Dict, Optional, Sequence, Tuple, Type, Union

import numpy as np

from ._ffcore_cffi import ffi, lib
from ._status_table import STATUS_CLASSES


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


def _c_status_names() -> Tuple[str, ...]:
    """``ff_status_name`` of every code 0 .. FF_STATUS_COUNT - 1 (index = code)."""
    out = ffi.new("const char **")
    names = []
    for code in range(int(lib.FF_STATUS_COUNT)):
        if lib.ff_status_name(code, out) != lib.FF_OK:
            raise ImportError("ff_status_name(%d) failed below FF_STATUS_COUNT" % code)
        names.append(ffi.string(out[0]).decode("ascii"))
    return tuple(names)


#: C name of each status, indexed by its value (STATUS_NAMES[0] == "FF_OK").
STATUS_NAMES: Tuple[str, ...] = _c_status_names()

#: Class attributes beyond status_name, by class name.
_EXTRA_ATTRIBUTES: Dict[str, Dict[str, Any]] = {
    "IllConditionedError": {"cond_estimate": None, "__annotations__": {"cond_estimate": Optional[float]}},
}


def build_error_classes(c_names: Sequence[str], rows=STATUS_CLASSES) -> Tuple[Type[FfcoreError], ...]:
    """One FfcoreError subclass per non-OK status of ``c_names`` (index = code), in code order.

    ImportError when a C status has no row in ``rows`` or a row names a status ``c_names``
    lacks: the binding and the compiled library would disagree about the status list.
    """
    by_name = {c_name: (cls_name, doc) for c_name, cls_name, doc in rows}
    missing = [name for name in c_names[1:] if name not in by_name]
    stale = sorted(set(by_name) - set(c_names[1:]))
    if missing or stale:
        raise ImportError("ffcore/_status_table.py and the compiled library disagree: C statuses without a "
                          "Python class %s, classes for statuses the library lacks %s" % (missing, stale))
    classes = []
    for c_name in c_names[1:]:
        cls_name, doc = by_name[c_name]
        namespace = {"__doc__": doc, "__module__": __name__, "__qualname__": cls_name, "status_name": c_name}
        namespace.update(_EXTRA_ATTRIBUTES.get(cls_name, {}))
        classes.append(type(cls_name, (FfcoreError,), namespace))
    return tuple(classes)


#: The exception classes in status order (code 1 first).
_ERROR_CLASSES: Tuple[Type[FfcoreError], ...] = build_error_classes(STATUS_NAMES)
globals().update({cls.__name__: cls for cls in _ERROR_CLASSES})
#: C status value -> exception class.
_CLASS_BY_CODE: Dict[int, Type[FfcoreError]] = {code: cls for code, cls in enumerate(_ERROR_CLASSES, start=1)}

__all__ = ["FfcoreError"] + [cls.__name__ for cls in _ERROR_CLASSES] + [
    "error_for_status", "check_status", "status_message"]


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

    A value outside the enum gives the base :class:`FfcoreError` carrying the code and
    "unknown status", never a crash.
    """
    cls = _CLASS_BY_CODE.get(int(code), FfcoreError)
    return cls(int(code), status_message(code), detail, argument)


def check_status(code: int, detail: Optional[str] = None) -> None:
    """Raise the :class:`FfcoreError` subclass of ``code`` unless it is FF_OK."""
    if code != lib.FF_OK:
        raise error_for_status(code, detail)


# ---------------------------------------------------------------------------
# Naming the argument at fault
# ---------------------------------------------------------------------------
Culprits = Dict[str, Union[str, Callable[[], Optional[str]]]]
#: C status value -> its name without "FF_ERR_" (the keys of a culprits dict)
_SUFFIX_OF_CODE: Dict[int, str] = {code: cls.status_name[len("FF_ERR_"):] for code, cls in _CLASS_BY_CODE.items()}


def first_non_finite(named: Sequence[Tuple[str, Any]]) -> Optional[Tuple[str, float]]:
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


def culprits(**by_status: Union[str, Callable[[], Optional[str]]]) -> Culprits:
    """{FF_ERR_ suffix (e.g. "ECC_RANGE"): argument name, or a function giving it}; looked up
    by :func:`check` only when a call fails (cheap to build on every call)."""
    return by_status


def check(code: int, context: Optional[str], named: Sequence[Tuple[str, Any]] = (),
          culprits: Optional[Culprits] = None) -> None:
    """Raise the exception of a non-OK status, naming the argument at fault.

    FF_ERR_NOT_FINITE names the first non-finite value among ``named`` (the inputs
    as passed to C), or says that the result overflowed when every input is finite;
    other statuses name ``culprits[code]`` when given.
    """
    if code == lib.FF_OK:
        return
    argument: Optional[str] = None
    if code == lib.FF_ERR_NOT_FINITE:
        bad = first_non_finite(named)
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


def larger(*named: Tuple[str, float]) -> Callable[[], str]:
    """Culprit of FF_ERR_OUT_OF_RANGE among angles: the one of largest magnitude."""
    return lambda: max(named, key=lambda nv: abs(nv[1]))[0]


def thrust_limits_culprit(u_min: float, u_max: float) -> Callable[[], str]:
    """Culprit of FF_ERR_THRUST_LIMITS: u_min when it is negative or above u_max, else u_max."""
    return lambda: "u_min" if (u_min < 0.0 or u_min > u_max) else "u_max"
