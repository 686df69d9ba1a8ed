"""ffcore: spacecraft formation-flying guidance (Python binding of the C core).

The public API is gathered in :mod:`ffcore.core` (from one module per C header: orbit, th,
linear, clamp, eo, lvlh, pmp, guidance) and re-exported here (every name of
``ffcore.core.__all__``):

* ``Orbit``; Cho et al.'s energy-optimal ``plan``/``Plan``; the Tschauner-Hempel matrices
  (``phi``, ``psi``, ``phi_inverse``, ``stm``, ``c_matrix``, ``c_inverse``, ``s_matrix``), the
  pseudo-state conversions, ``linsolve``, ``clamp_thrust`` (RSW frame);
* the GTO paper's LVLH_D model and conversions (``lvlh_stm``, ``lvlh_a_matrix``,
  ``lvlh_dt_to_dtheta``, ``rsw_dt_to_lvlh_dtheta``, ...), the Pontryagin planner
  ``pmp_plan``/``PmpPlan``, collision avoidance (``Avoidance``, ``pmp_plan_avoid``,
  ``PmpAvoider``, ``PmpAvoidReport``, ``avoidance_unit_weight``) and the on-board guidance
  object (``GuidanceConfig``, ``Guidance``);
* the ``FfcoreError`` hierarchy, one class per C status (the names of
  :mod:`ffcore._status_table`, checked against the compiled library's status list).

SI units throughout (see :mod:`ffcore.core` for frames and orders).

The compiled extension is imported lazily, on first use of one of these names,
so that ``import ffcore.reference`` (pure numpy/scipy) works without it.
"""

import importlib

from ._status_table import CLASS_NAMES as _ERROR_CLASS_NAMES

__version__ = "0.1.0"

# Must equal ffcore.core.__all__ (tests/python/test_binding.py checks it); listed here so that
# the extension is not imported before a name is used. The exception class names come from
# _status_table (pure Python), the one table of them.
_CORE_NAMES = (
    "MU_EARTH", "DEFAULT_NODES", "MAX_NODES", "GL_ORDER", "MAX_SPAN_REV", "MAX_SOLVE_DIM",
    "STATE_DIM", "DELTA_V_NODE_FACTOR", "PIVOT_REL_TOL", "COND_MAX", "VERSION",
    "FfcoreError") + _ERROR_CLASS_NAMES + (
    "error_for_status", "check_status", "status_message",
    "Orbit", "phi", "psi", "phi_inverse", "stm", "c_matrix", "c_inverse", "s_matrix",
    "physical_to_pseudo", "pseudo_to_physical", "linsolve", "clamp_thrust", "Plan", "plan",
    "MAX_SPACECRAFT", "MAX_STEPS", "PMP_MIN_STEPS", "PMP_DEFAULT_STEPS",
    "lvlh_input_scale", "lvlh_a_blocks", "lvlh_a_matrix", "lvlh_stm", "rsw_to_lvlh_vector",
    "lvlh_to_rsw_vector", "rsw_dt_to_lvlh_dtheta", "lvlh_dtheta_to_rsw_dt", "lvlh_dt_to_dtheta",
    "lvlh_dtheta_to_dt", "lvlh_xyz_to_paper_order", "lvlh_paper_order_to_xyz", "PmpPlan", "pmp_plan",
    "has_avoidance", "has_guidance", "avoidance_unit_weight", "Avoidance", "PmpAvoider",
    "PmpAvoidReport", "pmp_plan_avoid", "GUIDANCE_MIN_STEPS", "replan_due", "replan_steps", "GuidanceConfig",
    "Guidance",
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
