"""ffcore: spacecraft formation-flying guidance (Python binding of the C core).

The public API lives in :mod:`ffcore.core` and is re-exported here: ``Orbit``,
``plan``/``Plan``, the Tschauner-Hempel matrices (``phi``, ``psi``,
``phi_inverse``, ``stm``, ``c_matrix``, ``c_inverse``, ``s_matrix``), the state
conversions, ``linsolve``, ``clamp_thrust`` and the ``FfcoreError`` hierarchy.
SI units and the RSW frame throughout (see :mod:`ffcore.core`).

The compiled extension is imported lazily, on first use of one of these names,
so that ``import ffcore.reference`` (pure numpy/scipy) works without it.
"""

import importlib

__version__ = "0.1.0"

_CORE_NAMES = (
    "MU_EARTH", "DEFAULT_NODES", "MAX_NODES", "GL_ORDER", "MAX_SPAN_REV", "MAX_SOLVE_DIM",
    "STATE_DIM", "DELTA_V_NODE_FACTOR", "PIVOT_REL_TOL", "COND_MAX", "VERSION",
    "FfcoreError", "NullPointerError", "NotFiniteError", "SemiMajorAxisRangeError",
    "EccentricityRangeError", "GravParameterRangeError", "AngleOrderError", "SpanRangeError",
    "NodesRangeError", "DimensionRangeError", "SingularMatrixError", "IllConditionedError",
    "NoConvergenceError", "ThrustLimitsError", "NotInitialisedError", "OutOfRangeError",
    "BadModeError", "error_for_status", "check_status", "status_message",
    "Orbit", "phi", "psi", "phi_inverse", "stm", "c_matrix", "c_inverse", "s_matrix",
    "physical_to_pseudo", "pseudo_to_physical", "linsolve", "clamp_thrust", "Plan", "plan",
)

__all__ = list(_CORE_NAMES) + ["__version__"]


def __getattr__(name):
    """Import ffcore.core (and the C extension) on first access of a public name."""
    if name in _CORE_NAMES:
        core = importlib.import_module("ffcore.core")
        value = getattr(core, name)
        globals()[name] = value
        return value
    raise AttributeError("module 'ffcore' has no attribute %r" % (name,))


def __dir__():
    return sorted(set(globals()) | set(_CORE_NAMES))
