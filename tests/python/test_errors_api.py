"""The error contract of docs/errors.md through the Python API (issue 5).

Two halves:

1. **The C table, row by row, through Python.** The rows are parsed from the table of
   docs/errors.md (the output of tests/c/test_robust_errors --markdown), so the two cannot
   drift: every row is either mapped below to a call of the public Python API that produces
   that input class (``ROW_CASES``), or excluded with the reason Python cannot express it
   (``EXCLUDED``: NULL pointers, buffer capacities, corrupted C structs, ...);
   ``test_every_table_row_is_mapped_or_excluded`` fails on a new row until it is classified,
   and on a mapping whose row no longer exists. Each mapped row checks the exception class of
   the row's C status (``.code`` and the C ``.message`` included) and that the exception names
   the Python argument at fault (``.argument``, and in the message). The expected status of
   each row is the table's; the expected argument is the parameter the row's input changes.

2. **What C cannot see**, for every wrapped function (``API``): a value that is not a real
   number (None, str, bool, complex; whole or as one element) is a TypeError naming the
   argument before any C call; NaN/Inf in any real argument or any array element (first and
   last) is a NotFiniteError naming that argument and element; a count that is not an integer
   is a TypeError, one beyond the C int range the count's range status; a wrong array shape
   is a ValueError naming the array; an orbit of the wrong class is a TypeError.

Expected values: the statuses come from docs/errors.md; the inputs of the numeric rows are
those of tests/c/test_robust_errors.c (e.g. |theta| = 7e6 rad > FF_MAX_ABS_ANGLE_RAD, the 2x2
matrices of the ff_linsolve rows). No tolerance is involved except the ill-conditioned
linsolve row, whose estimate must exceed COND_MAX (the C row's own check).
"""

import copy
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Optional, Tuple

import numpy as np
import pytest

import ffcore
from ffcore import _errors, core
from ffcore._ffcore_cffi import ffi, lib

ERRORS_MD = Path(__file__).resolve().parents[2] / "docs" / "errors.md"
NAN, INF = float("nan"), float("inf")
OOR_ANG = 7.0e6  # > FF_MAX_ABS_ANGLE_RAD = 2 pi 1e6 (test_robust_errors.c's OOR_ANG)
TWO_PI = 2.0 * math.pi
CLASS_OF = {cls.status_name: cls for cls in _errors._ERROR_CLASSES}


# ---------------------------------------------------------------------------
# The C table
# ---------------------------------------------------------------------------
_ROW_RE = re.compile(r"^\| `(ff_\w+)` \| (.+?) \| `(FF_[A-Z_]+)` \| (.*) \|\s*$")


def table_rows():
    """(C function, input class, status) of every row of docs/errors.md's table (the input
    cell may itself contain '|', as in '|theta| too large')."""
    rows = [m.groups()[:3] for m in map(_ROW_RE.match, ERRORS_MD.read_text().splitlines()) if m]
    assert len(rows) > 300, "docs/errors.md: table not found or truncated (%d rows)" % len(rows)
    return rows


ROWS = table_rows()


# ---------------------------------------------------------------------------
# The wrapped functions, each with a call that succeeds
# ---------------------------------------------------------------------------
MU = core.MU_EARTH
ORB = ffcore.Orbit(2.66241e7, 0.7304)  # the GTO-like orbit of test_robust_errors.c
BAD_ORBIT = core.Orbit.__new__(core.Orbit)  # an Orbit that was never initialised (zeroed FfOrbit)
X0 = [250.0, 0.0, 500.0, 0.0, -0.5, 0.0]
XF = [500.0, 10.0, 1000.0, 0.1, -1.0, 0.02]
PLAN = ffcore.plan(ORB, 0.5, 2.0, X0, XF)
T1, T2 = 1000.0, 7000.0  # guidance window [s since perigee] (period 43 200 s)
PMP_X0 = [[50.0, 0.0, 10.0, 0.0, 0.0, 0.0], [-50.0, 0.0, -10.0, 0.0, 0.0, 0.0]]
PMP_XF = [[100.0, 0.0, 20.0, 0.0, 5.0, 0.0], [-100.0, 0.0, -20.0, 0.0, -5.0, 0.0]]
W_UNIT = core.avoidance_unit_weight(ORB)
STEPS = 32
#: Avoidance fields whose None keeps the C default of ff_pmp_avoidance_init
AVOID_OPTIONAL = ("avoidance.relaxation", "avoidance.max_iterations", "avoidance.tol_rel",
                  "avoidance.auto_growth", "avoidance.auto_fraction")
AVOID = {"avoidance.rho_min": 10.0, "avoidance.weight": W_UNIT, "avoidance.relaxation": 0.5,
         "avoidance.tol_rel": 1e-3, "avoidance.auto_growth": 4.0, "avoidance.auto_fraction": 0.9,
         "avoidance.max_iterations": 16}


def _avoidance(k):
    return core.Avoidance(k["avoidance.rho_min"], k["avoidance.weight"], relaxation=k["avoidance.relaxation"],
                          max_iterations=k["avoidance.max_iterations"], tol_rel=k["avoidance.tol_rel"],
                          auto_growth=k["avoidance.auto_growth"], auto_fraction=k["avoidance.auto_fraction"],
                          auto_start=k.get("avoidance.auto_start"))


def _pmp_args(k):
    return (k["theta1"], k["theta2"], k["initial_lvlh_dtheta"], k["target_lvlh_dtheta"], k["masses"])


def _pmp_opts(k):
    return dict(u_min=k["u_min"], u_max=k["u_max"], steps=k["steps"], discretization=k["discretization"])


def _config(k):
    return core.GuidanceConfig(
        t1=k["t1"], t2=k["t2"], targets_lvlh_dt=k["targets_lvlh_dt"], masses=k["masses"], steps=k["steps"],
        discretization=k["discretization"], u_min=k["u_min"], u_max=k["u_max"], avoidance=_avoidance(k),
        replan_every=k["replan_every"], final_replan_every=k["final_replan_every"],
        final_window=k["final_window"], min_replan_window=k["min_replan_window"])


GUIDANCE_GOOD = dict(t1=T1, t2=T2, targets_lvlh_dt=PMP_XF, masses=[10.0, 12.0], steps=STEPS,
                     discretization="exact", u_min=0.0, u_max=1.0, replan_every=400.0,
                     final_replan_every=70.0, final_window=1800.0, min_replan_window=10.0, **AVOID)
PMP_GOOD = dict(theta1=0.5, theta2=1.5, initial_lvlh_dtheta=PMP_X0, target_lvlh_dtheta=PMP_XF,
                masses=[10.0, 12.0], u_min=0.0, u_max=1.0, steps=STEPS, discretization="exact")


def _guidance(orbit=ORB):
    return core.Guidance(orbit, _config(GUIDANCE_GOOD))


def _guidance_with_plan():
    g = _guidance()
    g.replan(T1 + 100.0, PMP_X0)
    return g


@dataclass
class Api:
    """A wrapped function: ``call(kwargs, orbit)`` with ``good`` kwargs succeeds. ``ints``: C int
    arguments; ``other``: arguments that are neither reals nor ints (modes, strings)."""

    name: str
    call: Callable[[Dict[str, Any], Any], Any]
    good: Dict[str, Any]
    ints: Tuple[str, ...] = ()
    other: Tuple[str, ...] = ()
    takes_orbit: bool = True
    #: arguments where None is documented (the default: C's default or DEFAULT_NODES)
    optional: Tuple[str, ...] = ()

    def run(self, overrides: Optional[Dict[str, Any]] = None, orbit=ORB):
        return self.call(kwargs(self, overrides or {}), orbit)

    @property
    def reals(self):
        return [k for k in self.good if k not in self.ints and k not in self.other]

    def is_array(self, key):
        return np.ndim(self.good[key]) > 0


@dataclass
class At:
    """Override of one array element: ``index`` of the good array set to ``value``."""

    index: Any
    value: float


def kwargs(api: Api, overrides: Dict[str, Any]) -> Dict[str, Any]:
    k = copy.deepcopy(api.good)
    for key, value in overrides.items():
        if isinstance(value, At):
            arr = np.array(k[key], dtype=np.float64)
            arr[value.index] = value.value
            k[key] = arr
        else:
            k[key] = value
    return k


def _th(fn):
    return Api(fn.__name__, lambda k, o: fn(o, k["theta_rad"], k["theta0_rad"]), dict(theta_rad=1.0, theta0_rad=0.5))


def _anomaly(method, arg):
    return Api("Orbit." + method, lambda k, o: getattr(o, method)(k[arg]), {arg: 1.0})


def _state_map(fn, arg):
    return Api(fn.__name__, lambda k, o: fn(o, k["theta_rad"], k[arg]), {"theta_rad": 1.0, arg: X0})


def _guidance_step(k, o):
    return _guidance().step(k["t_s"], k["states_lvlh_dt"])


def _guidance_replan(k, o):
    return _guidance().replan(k["t_s"], k["states_lvlh_dt"])


API_LIST = [
    Api("Orbit", lambda k, o: core.Orbit(k["sma_m"], k["ecc"], k["mu_m3s2"]),
        dict(sma_m=2.66241e7, ecc=0.7304, mu_m3s2=MU), takes_orbit=False),
    _anomaly("true_to_eccentric", "theta_rad"), _anomaly("eccentric_to_true", "ecc_anom_rad"),
    _anomaly("eccentric_to_mean", "ecc_anom_rad"), _anomaly("mean_to_eccentric", "mean_anom_rad"),
    _anomaly("true_to_mean", "theta_rad"), _anomaly("mean_to_true", "mean_anom_rad"),
    _anomaly("time_to_true", "t_s"), _anomaly("true_to_time", "theta_rad"),
    _anomaly("true_anomaly_rate", "theta_rad"),
    _th(core.phi), _th(core.psi), _th(core.phi_inverse), _th(core.stm), _th(core.lvlh_stm),
    Api("c_matrix", lambda k, o: core.c_matrix(k["ecc"]), dict(ecc=0.7304), takes_orbit=False),
    Api("c_inverse", lambda k, o: core.c_inverse(k["ecc"]), dict(ecc=0.7304), takes_orbit=False),
    Api("s_matrix", lambda k, o: core.s_matrix(o, k["theta0_rad"], k["theta_rad"], nodes=k["nodes"]),
        dict(theta0_rad=0.5, theta_rad=1.5, nodes=64), ints=("nodes",), optional=("nodes",)),
    Api("physical_to_pseudo", lambda k, o: core.physical_to_pseudo(o, k["theta_rad"], k["state_rsw"]),
        dict(theta_rad=1.0, state_rsw=X0)),
    Api("pseudo_to_physical", lambda k, o: core.pseudo_to_physical(o, k["theta_rad"], k["pseudo"]),
        dict(theta_rad=1.0, pseudo=X0)),
    Api("linsolve", lambda k, o: core.linsolve(k["a"], k["b"]), dict(a=[[2.0, 1.0], [1.0, 3.0]], b=[1.0, 2.0]),
        takes_orbit=False),
    Api("clamp_thrust", lambda k, o: core.clamp_thrust(k["u"], k["u_min"], k["u_max"], mode=k["mode"]),
        dict(u=[0.5, -2.0, 0.001], u_min=0.0, u_max=1.0, mode="axis"), other=("mode",), takes_orbit=False),
    Api("plan", lambda k, o: core.plan(o, k["theta0"], k["thetaf"], k["initial"], k["final"], nodes=k["nodes"]),
        dict(theta0=0.5, thetaf=2.0, initial=X0, final=XF, nodes=64), ints=("nodes",), optional=("nodes",)),
    Api("Plan.thrust", lambda k, o: PLAN.thrust(k["theta_rad"]), dict(theta_rad=1.0), takes_orbit=False),
    Api("Plan.state", lambda k, o: PLAN.state(k["theta_rad"]), dict(theta_rad=1.0), takes_orbit=False),
    Api("Plan.delta_v_with", lambda k, o: PLAN.delta_v_with(k["nodes"]), dict(nodes=64), ints=("nodes",),
        takes_orbit=False),
    Api("lvlh_input_scale", lambda k, o: core.lvlh_input_scale(o, k["theta_rad"]), dict(theta_rad=1.0)),
    Api("lvlh_a_blocks", lambda k, o: core.lvlh_a_blocks(k["ecc"], k["theta_rad"]), dict(ecc=0.7304, theta_rad=1.0),
        takes_orbit=False),
    Api("lvlh_a_matrix", lambda k, o: core.lvlh_a_matrix(k["ecc"], k["theta_rad"]), dict(ecc=0.7304, theta_rad=1.0),
        takes_orbit=False),
    Api("rsw_to_lvlh_vector", lambda k, o: core.rsw_to_lvlh_vector(k["v_rsw"]), dict(v_rsw=[1.0, 2.0, 3.0]),
        takes_orbit=False),
    Api("lvlh_to_rsw_vector", lambda k, o: core.lvlh_to_rsw_vector(k["v_lvlh"]), dict(v_lvlh=[1.0, 2.0, 3.0]),
        takes_orbit=False),
    _state_map(core.rsw_dt_to_lvlh_dtheta, "state_rsw_dt"), _state_map(core.lvlh_dtheta_to_rsw_dt, "state_lvlh_dtheta"),
    _state_map(core.lvlh_dt_to_dtheta, "state_lvlh_dt"), _state_map(core.lvlh_dtheta_to_dt, "state_lvlh_dtheta"),
    Api("lvlh_xyz_to_paper_order", lambda k, o: core.lvlh_xyz_to_paper_order(k["state_xyz"]), dict(state_xyz=X0),
        takes_orbit=False),
    Api("lvlh_paper_order_to_xyz", lambda k, o: core.lvlh_paper_order_to_xyz(k["state_paper"]),
        dict(state_paper=X0), takes_orbit=False),
    Api("avoidance_unit_weight", lambda k, o: core.avoidance_unit_weight(o), {}),
    Api("pmp_plan", lambda k, o: core.pmp_plan(o, *_pmp_args(k), **_pmp_opts(k)), dict(PMP_GOOD),
        ints=("steps",), other=("discretization",)),
    Api("pmp_plan_avoid", lambda k, o: core.pmp_plan_avoid(o, *_pmp_args(k), _avoidance(k), **_pmp_opts(k)),
        dict(PMP_GOOD, **AVOID), ints=("steps", "avoidance.max_iterations"),
        other=("discretization", "avoidance.weight"), optional=AVOID_OPTIONAL),
    Api("pmp_plan_avoid(reference)",
        lambda k, o: core.pmp_plan_avoid(o, *_pmp_args(k), _avoidance(k), reference=k["reference"], **_pmp_opts(k)),
        dict(PMP_GOOD, reference=np.repeat(np.array([[[50.0, 0.0, 10.0], [-50.0, 0.0, -10.0]]]), STEPS + 1, axis=0),
             **AVOID),
        ints=("steps", "avoidance.max_iterations"), other=("discretization", "avoidance.weight"),
        optional=AVOID_OPTIONAL + ("reference",)),
    Api("PmpAvoider.resample",
        lambda k, o: core.PmpAvoider(o, 10.0, W_UNIT).resample(k["num_spacecraft"], k["theta_old"], k["steps_old"],
                                                               k["theta_new"], k["steps_new"], k["theta2"]),
        dict(num_spacecraft=2, theta_old=0.5, steps_old=STEPS, theta_new=0.6, steps_new=16, theta2=1.5),
        ints=("num_spacecraft", "steps_old", "steps_new")),
    Api("PmpAvoider.reference", lambda k, o: core.PmpAvoider(o, 10.0, W_UNIT).reference(k["steps"], k["num_spacecraft"]),
        dict(steps=STEPS, num_spacecraft=2), ints=("steps", "num_spacecraft")),
    Api("Guidance", lambda k, o: core.Guidance(o, _config(k)), dict(GUIDANCE_GOOD),
        ints=("steps", "avoidance.max_iterations"), other=("discretization", "avoidance.weight"),
        optional=AVOID_OPTIONAL),
    Api("Guidance.step", _guidance_step, dict(t_s=T1 + 100.0, states_lvlh_dt=PMP_X0), takes_orbit=False),
    Api("Guidance.replan", _guidance_replan, dict(t_s=T1 + 100.0, states_lvlh_dt=PMP_X0), takes_orbit=False),
    Api("Guidance.command", lambda k, o: _guidance_with_plan().command(k["t_s"]), dict(t_s=T1 + 200.0),
        takes_orbit=False),
    Api("Guidance.next_replan_after", lambda k, o: _guidance().next_replan_after(k["t_s"]), dict(t_s=T1 + 200.0),
        takes_orbit=False),
    Api("replan_due", lambda k, o: core.replan_due(k["have_plan"], k["t_s"], k["next_replan_s"], k["t2_s"],
                                                   k["min_replan_window_s"]),
        dict(have_plan=True, t_s=T1 + 100.0, next_replan_s=T1 + 400.0, t2_s=T2, min_replan_window_s=10.0),
        other=("have_plan",), takes_orbit=False),
    Api("replan_steps", lambda k, o: core.replan_steps(k["steps"], k["theta1_rad"], k["theta2_rad"], k["theta_rad"]),
        dict(steps=STEPS, theta1_rad=0.5, theta2_rad=1.5, theta_rad=0.7), ints=("steps",), takes_orbit=False),
]
API = {a.name: a for a in API_LIST}
assert len(API) == len(API_LIST)


# ---------------------------------------------------------------------------
# Table rows -> Python calls
# ---------------------------------------------------------------------------
@dataclass
class Case:
    """A table row through Python: ``api`` with ``overrides`` (``orbit`` for the orbit), or a
    ``custom`` callable; ``argument``: the Python argument the error must name (None: none,
    e.g. a result that overflows from finite inputs)."""

    api: Optional[str]
    overrides: Dict[str, Any] = field(default_factory=dict)
    argument: Optional[str] = None
    custom: Optional[Callable[[], Any]] = None
    orbit: Any = ORB

    def run(self):
        if self.custom is not None:
            return self.custom()
        return API[self.api].run(self.overrides, self.orbit)


def C(api, argument, orbit=ORB, **overrides):
    return Case(api, overrides, argument, orbit=orbit)


def _ov(**kw):
    """Overrides with dotted names (avoidance.rho_min): pass as _ov(rho_min=...)."""
    return {("avoidance." + k if k in ("rho_min", "weight", "relaxation", "tol_rel", "auto_growth", "auto_fraction",
                                       "max_iterations", "auto_start") else k): v for k, v in kw.items()}


def A(api, argument, **kw):
    return Case(api, _ov(**kw), argument)


SPAN_TOO_LONG = (core.MAX_SPAN_REV + 0.01) * TWO_PI
MAXN = core.MAX_SPACECRAFT
TARGETS_MAX = [[100.0 * (i + 1), 0.0, 0.0, 0.0, 0.0, 0.0] for i in range(MAXN)]
TARGETS_MAX_NAN = copy.deepcopy(TARGETS_MAX)
TARGETS_MAX_NAN[MAXN - 1][5] = NAN


def _zeroed_plan():
    return core.Plan(ORB, ffi.new("FfEoPlan *"))  # a plan struct ff_eo_plan never filled


def _failed_replan_then_command():
    g = _guidance_with_plan()
    with pytest.raises(core.NotFiniteError):  # the planner's error discards the stored plan
        g.replan(T1 + 200.0, [[1e300, 0, 0, 0, 0, 0], PMP_X0[1]])
    assert not g.have_plan and g.failed_replans == 1
    return g.command(T1 + 300.0)


def _step_before_plan_start():
    return _guidance_with_plan().step(T1 + 50.0, PMP_X0)


def _uninitialised_guidance():
    return core.Guidance.__new__(core.Guidance)


def _coincident():
    """Two spacecraft at the same position at every node of the reference: FF_OK, finite."""
    same = [[50.0, 0.0, 10.0, 0.0, 0.0, 0.0]] * 2
    ref = np.repeat(np.array([[[50.0, 0.0, 10.0]] * 2]), STEPS + 1, axis=0)
    p, rep = core.pmp_plan_avoid(ORB, 0.5, 1.5, same, [[100.0, 0, 20.0, 0, 5.0, 0]] * 2, 10.0,
                                 core.Avoidance(10.0, W_UNIT), steps=STEPS, reference=ref)
    assert rep.mode == "reference" and rep.closest == 0.0
    assert np.all(np.isfinite(p.trajectory)) and np.all(np.isfinite(p.controls)) and math.isfinite(p.cost)
    return p


GOOD_REFERENCE = np.repeat(np.array([[[50.0, 0.0, 10.0], [-50.0, 0.0, -10.0]]]), STEPS + 1, axis=0)


def _warm_plan(nan_at):
    """A warm-started fixed-weight plan from a reference with one NaN element."""
    ref = kwargs(Api("ref", None, dict(reference=GOOD_REFERENCE)), dict(reference=nan_at))["reference"]
    avoider = core.PmpAvoider(ORB, 10.0, W_UNIT)
    return avoider.plan(*_pmp_args(PMP_GOOD), steps=STEPS, reference=ref, warm_start=True)


def _resample_nan_reference():
    """The avoider's work holds a reference with a NaN (left by a refused plan): resampling it
    is refused too, naming the element."""
    avoider = core.PmpAvoider(ORB, 10.0, W_UNIT)
    ref = GOOD_REFERENCE.copy()
    ref[3, 1, 2] = NAN
    with pytest.raises(core.NotFiniteError):
        avoider.plan(*_pmp_args(PMP_GOOD), steps=STEPS, reference=ref, warm_start=True)
    return avoider.resample(2, 0.5, STEPS, 0.6, 16, 1.5)


ROW_CASES: Dict[Tuple[str, str], Case] = {
    # ff_orbit_init / ff_orbit_check
    ("ff_orbit_init", "a NaN"): C("Orbit", "sma_m", sma_m=NAN),
    ("ff_orbit_init", "e +Inf"): C("Orbit", "ecc", ecc=INF),
    ("ff_orbit_init", "mu -Inf"): C("Orbit", "mu_m3s2", mu_m3s2=-INF),
    ("ff_orbit_init", "a = 0"): C("Orbit", "sma_m", sma_m=0.0),
    ("ff_orbit_init", "a < 0"): C("Orbit", "sma_m", sma_m=-7e6),
    ("ff_orbit_init", "a = 1e300 (n underflows)"): C("Orbit", "sma_m", sma_m=1e300, ecc=0.1),
    ("ff_orbit_init", "a = 1e-300 (n overflows)"): C("Orbit", "sma_m", sma_m=1e-300, ecc=0.1, mu_m3s2=3.986e14),
    ("ff_orbit_init", "a = 1e300, mu = 1e300 (h overflows)"): C("Orbit", "sma_m", sma_m=1e300, ecc=0.0, mu_m3s2=1e300),
    ("ff_orbit_init", "a = 1.7e308, mu = 4.9e-324 (Gamma overflows)"):
        C("Orbit", "sma_m", sma_m=1.7e308, ecc=0.0, mu_m3s2=4.9406564584124654e-324),
    ("ff_orbit_init", "a = 1e-10, mu = 4.9e-324 (h underflows to 0)"):
        C("Orbit", "sma_m", sma_m=1e-10, ecc=0.0, mu_m3s2=4.9406564584124654e-324),
    ("ff_orbit_init", "e < 0"): C("Orbit", "ecc", ecc=-0.1),
    ("ff_orbit_init", "e = 1"): C("Orbit", "ecc", ecc=1.0),
    ("ff_orbit_init", "e > 1"): C("Orbit", "ecc", ecc=1.5),
    ("ff_orbit_init", "mu = 0"): C("Orbit", "mu_m3s2", mu_m3s2=0.0),
    ("ff_orbit_init", "mu < 0"): C("Orbit", "mu_m3s2", mu_m3s2=-MU),
    ("ff_orbit_check", "never initialised (zeroed)"): Case(None, argument="orbit", custom=BAD_ORBIT.check),
    # anomalies
    ("ff_true_to_eccentric", "theta NaN"): C("Orbit.true_to_eccentric", "theta_rad", theta_rad=NAN),
    ("ff_true_to_eccentric", "|theta| > FF_MAX_ABS_ANGLE_RAD"): C("Orbit.true_to_eccentric", "theta_rad", theta_rad=OOR_ANG),
    ("ff_eccentric_to_true", "E +Inf"): C("Orbit.eccentric_to_true", "ecc_anom_rad", ecc_anom_rad=INF),
    ("ff_eccentric_to_true", "|E| too large"): C("Orbit.eccentric_to_true", "ecc_anom_rad", ecc_anom_rad=-OOR_ANG),
    ("ff_eccentric_to_mean", "E NaN"): C("Orbit.eccentric_to_mean", "ecc_anom_rad", ecc_anom_rad=NAN),
    ("ff_eccentric_to_mean", "|E| too large"): C("Orbit.eccentric_to_mean", "ecc_anom_rad", ecc_anom_rad=OOR_ANG),
    ("ff_true_to_mean", "theta NaN"): C("Orbit.true_to_mean", "theta_rad", theta_rad=NAN),
    ("ff_true_to_mean", "|theta| too large"): C("Orbit.true_to_mean", "theta_rad", theta_rad=OOR_ANG),
    ("ff_mean_to_true", "M NaN"): C("Orbit.mean_to_true", "mean_anom_rad", mean_anom_rad=NAN),
    ("ff_mean_to_true", "|M| too large"): C("Orbit.mean_to_true", "mean_anom_rad", mean_anom_rad=OOR_ANG),
    ("ff_mean_to_eccentric", "M NaN"): C("Orbit.mean_to_eccentric", "mean_anom_rad", mean_anom_rad=NAN),
    ("ff_mean_to_eccentric", "|M| too large"): C("Orbit.mean_to_eccentric", "mean_anom_rad", mean_anom_rad=OOR_ANG),
    ("ff_time_to_true", "orbit not initialised"): C("Orbit.time_to_true", "orbit", orbit=BAD_ORBIT),
    ("ff_time_to_true", "t NaN"): C("Orbit.time_to_true", "t_s", t_s=NAN),
    ("ff_time_to_true", "|n t| beyond FF_MAX_ABS_ANGLE_RAD"): C("Orbit.time_to_true", "t_s", t_s=1e15),
    ("ff_true_to_time", "orbit not initialised"): C("Orbit.true_to_time", "orbit", orbit=BAD_ORBIT),
    ("ff_true_to_time", "theta -Inf"): C("Orbit.true_to_time", "theta_rad", theta_rad=-INF),
    ("ff_true_to_time", "|theta| too large"): C("Orbit.true_to_time", "theta_rad", theta_rad=OOR_ANG),
    ("ff_true_anomaly_rate", "orbit not initialised"): C("Orbit.true_anomaly_rate", "orbit", orbit=BAD_ORBIT),
    ("ff_true_anomaly_rate", "theta NaN"): C("Orbit.true_anomaly_rate", "theta_rad", theta_rad=NAN),
    ("ff_true_anomaly_rate", "|theta| too large"): C("Orbit.true_anomaly_rate", "theta_rad", theta_rad=OOR_ANG),
    # C~, A(theta)
    ("ff_th_c", "e NaN"): C("c_matrix", "ecc", ecc=NAN),
    ("ff_th_c", "e < 0"): C("c_matrix", "ecc", ecc=-0.1),
    ("ff_th_c", "e = 1"): C("c_matrix", "ecc", ecc=1.0),
    ("ff_th_c_inv", "e +Inf"): C("c_inverse", "ecc", ecc=INF),
    ("ff_th_c_inv", "e < 0"): C("c_inverse", "ecc", ecc=-0.1),
    ("ff_th_c_inv", "e = 1"): C("c_inverse", "ecc", ecc=1.0),
    ("ff_lvlh_a_matrix", "e NaN"): C("lvlh_a_matrix", "ecc", ecc=NAN),
    ("ff_lvlh_a_matrix", "e = 1"): C("lvlh_a_matrix", "ecc", ecc=1.0),
    ("ff_lvlh_a_matrix", "|theta| too large"): C("lvlh_a_matrix", "theta_rad", theta_rad=OOR_ANG),
    ("ff_lvlh_a_blocks", "theta NaN"): C("lvlh_a_blocks", "theta_rad", theta_rad=NAN),
    ("ff_lvlh_a_blocks", "e >= 1"): C("lvlh_a_blocks", "ecc", ecc=1.0),
    ("ff_lvlh_a_blocks", "|theta| too large"): C("lvlh_a_blocks", "theta_rad", theta_rad=OOR_ANG),
    # vectors, input scale
    ("ff_lvlh_input_scale", "orbit not initialised"): C("lvlh_input_scale", "orbit", orbit=BAD_ORBIT),
    ("ff_lvlh_input_scale", "theta NaN"): C("lvlh_input_scale", "theta_rad", theta_rad=NAN),
    ("ff_lvlh_input_scale", "|theta| too large"): C("lvlh_input_scale", "theta_rad", theta_rad=OOR_ANG),
    # S~
    ("ff_th_s_matrix", "orbit not initialised"): C("s_matrix", "orbit", orbit=BAD_ORBIT),
    ("ff_th_s_matrix", "theta NaN"): C("s_matrix", "theta_rad", theta_rad=NAN),
    ("ff_th_s_matrix", "theta = theta0"): C("s_matrix", "theta_rad", theta_rad=0.5),
    ("ff_th_s_matrix", "theta < theta0"): C("s_matrix", "theta_rad", theta_rad=0.4),
    ("ff_th_s_matrix", "span > FF_MAX_SPAN_REV rev"): C("s_matrix", "theta_rad", theta_rad=0.5 + SPAN_TOO_LONG),
    ("ff_th_s_matrix", "nodes 0"): C("s_matrix", "nodes", nodes=0),
    ("ff_th_s_matrix", "nodes not a multiple of FF_GL_ORDER"): C("s_matrix", "nodes", nodes=core.GL_ORDER + 1),
    ("ff_th_s_matrix", "nodes > FF_MAX_NODES"): C("s_matrix", "nodes", nodes=core.MAX_NODES + core.GL_ORDER),
    ("ff_th_s_matrix", "|theta| too large"): C("s_matrix", "theta_rad", theta0_rad=OOR_ANG, theta_rad=OOR_ANG + 1.0),
    # linsolve (the matrices of test_robust_errors.c)
    ("ff_linsolve", "n = 0"): C("linsolve", "a", a=np.zeros((0, 0)), b=np.zeros(0)),
    ("ff_linsolve", "n > FF_MAX_SOLVE_DIM"):
        C("linsolve", "a", a=np.eye(core.MAX_SOLVE_DIM + 1), b=np.ones(core.MAX_SOLVE_DIM + 1)),
    ("ff_linsolve", "a element NaN"): C("linsolve", "a[0, 1]", a=[[1.0, NAN], [0.0, 1.0]]),
    ("ff_linsolve", "b element +Inf"): C("linsolve", "b[1]", b=[1.0, INF]),
    ("ff_linsolve", "x overflows (huge b over tiny A)"): C("linsolve", None, a=[[1e-300, 0.0], [0.0, 1e-300]],
                                                           b=[1e300, 1e300]),
    ("ff_linsolve", "elimination overflows (a22 - l a12 = -2e308)"):
        C("linsolve", None, a=[[1e308, 1e308], [1e308, -1e308]]),
    ("ff_linsolve", "||A||_1 overflows (entries 1e308)"): C("linsolve", "a", a=[[1e308, 0.0], [1e308, 1e308]]),
    ("ff_linsolve", "A singular"): C("linsolve", "a", a=[[1.0, 2.0], [2.0, 4.0]]),
    ("ff_linsolve", "A ill-conditioned (kappa ~ 4e13)"): C("linsolve", "a", a=[[1.0, 1.0], [1.0, 1.0 + 1e-13]]),
    # clamp
    ("ff_clamp_thrust", "u_in element NaN"): C("clamp_thrust", "u[1]", u=At(1, NAN)),
    ("ff_clamp_thrust", "u_min NaN"): C("clamp_thrust", "u_min", u_min=NAN),
    ("ff_clamp_thrust", "u_max +Inf"): C("clamp_thrust", "u_max", u_max=INF),
    ("ff_clamp_thrust", "u_min < 0"): C("clamp_thrust", "u_min", u_min=-0.1),
    ("ff_clamp_thrust", "u_min > u_max"): C("clamp_thrust", "u_min", u_min=2.0, u_max=1.0),
    ("ff_clamp_thrust", "mode not a FfClampMode"): C("clamp_thrust", "mode", mode="bogus"),
    # energy-optimal plan
    ("ff_eo_plan", "orbit not initialised"): C("plan", "orbit", orbit=BAD_ORBIT),
    ("ff_eo_plan", "theta0 NaN"): C("plan", "theta0", theta0=NAN),
    ("ff_eo_plan", "thetaf +Inf"): C("plan", "thetaf", thetaf=INF),
    ("ff_eo_plan", "xi0 element NaN"): C("plan", "initial[2]", initial=At(2, NAN)),
    ("ff_eo_plan", "xif element +Inf"): C("plan", "final[5]", final=At(5, INF)),
    ("ff_eo_plan", "thetaf = theta0"): C("plan", "thetaf", thetaf=0.5),
    ("ff_eo_plan", "thetaf < theta0"): C("plan", "thetaf", thetaf=0.4),
    ("ff_eo_plan", "span < FF_EO_MIN_SPAN_RAD"): C("plan", "thetaf", thetaf=0.5 + 0.5e-6),
    ("ff_eo_plan", "span > FF_MAX_SPAN_REV rev"): C("plan", "thetaf", thetaf=0.5 + SPAN_TOO_LONG),
    ("ff_eo_plan", "nodes 0"): C("plan", "nodes", nodes=0),
    ("ff_eo_plan", "nodes not a multiple of FF_GL_ORDER"): C("plan", "nodes", nodes=core.GL_ORDER + 1),
    ("ff_eo_plan", "nodes > FF_MAX_NODES"): C("plan", "nodes", nodes=core.MAX_NODES + core.GL_ORDER),
    ("ff_eo_plan", "|theta| too large"): C("plan", "thetaf", theta0=OOR_ANG, thetaf=OOR_ANG + 1.0),
    ("ff_eo_plan", "e > FF_EO_MAX_ECC (e = 0.995)"): C("plan", "orbit", orbit=ffcore.Orbit(2.6e7, 0.995)),
    ("ff_eo_plan", "cond_estimate > FF_EO_COND_MAX (e = 0.98, theta pi .. pi + 1)"):
        C("plan", None, orbit=ffcore.Orbit(2.6e7, 0.98), theta0=math.pi, thetaf=math.pi + 1.0),
    ("ff_eo_thrust", "plan never made (zeroed)"): Case(None, argument="plan", custom=lambda: _zeroed_plan().thrust(0.0)),
    ("ff_eo_thrust", "theta NaN"): C("Plan.thrust", "theta_rad", theta_rad=NAN),
    ("ff_eo_thrust", "theta < theta0"): C("Plan.thrust", "theta_rad", theta_rad=0.4),
    ("ff_eo_thrust", "theta > thetaf"): C("Plan.thrust", "theta_rad", theta_rad=2.1),
    ("ff_eo_state", "plan never made (zeroed)"): Case(None, argument="plan", custom=lambda: _zeroed_plan().state(0.0)),
    ("ff_eo_state", "theta +Inf"): C("Plan.state", "theta_rad", theta_rad=INF),
    ("ff_eo_state", "theta < theta0"): C("Plan.state", "theta_rad", theta_rad=0.4),
    ("ff_eo_state", "theta > thetaf"): C("Plan.state", "theta_rad", theta_rad=2.1),
    ("ff_eo_delta_v", "plan never made (zeroed)"):
        Case(None, argument="plan", custom=lambda: _zeroed_plan().delta_v_with(64)),
    ("ff_eo_delta_v", "nodes 0"): C("Plan.delta_v_with", "nodes", nodes=0),
    ("ff_eo_delta_v", "nodes not a multiple of FF_GL_ORDER"): C("Plan.delta_v_with", "nodes", nodes=core.GL_ORDER + 1),
    # Pontryagin plan
    ("ff_pmp_avoidance_unit_weight", "orbit not initialised"): C("avoidance_unit_weight", "orbit", orbit=BAD_ORBIT),
    ("ff_pmp_plan", "orbit not initialised"): C("pmp_plan", "orbit", orbit=BAD_ORBIT),
    ("ff_pmp_plan", "N = 0"): C("pmp_plan", "initial_lvlh_dtheta", initial_lvlh_dtheta=np.zeros((0, 6)),
                                target_lvlh_dtheta=np.zeros((0, 6)), masses=10.0),
    ("ff_pmp_plan", "N > FF_MAX_SPACECRAFT"):
        C("pmp_plan", "initial_lvlh_dtheta", initial_lvlh_dtheta=np.ones((MAXN + 1, 6)),
          target_lvlh_dtheta=np.ones((MAXN + 1, 6)), masses=10.0),
    ("ff_pmp_plan", "steps < FF_PMP_MIN_STEPS"): C("pmp_plan", "steps", steps=core.PMP_MIN_STEPS - 1),
    ("ff_pmp_plan", "steps > FF_MAX_STEPS"): C("pmp_plan", "steps", steps=core.MAX_STEPS + 1),
    ("ff_pmp_plan", "discretization not a FfPmpDiscretization"): C("pmp_plan", "discretization", discretization="rk4"),
    ("ff_pmp_plan", "theta1 NaN"): C("pmp_plan", "theta1", theta1=NAN),
    ("ff_pmp_plan", "theta2 +Inf"): C("pmp_plan", "theta2", theta2=INF),
    ("ff_pmp_plan", "initial state element NaN"):
        C("pmp_plan", "initial_lvlh_dtheta[1, 1]", initial_lvlh_dtheta=At((1, 1), NAN)),
    ("ff_pmp_plan", "target state element -Inf"):
        C("pmp_plan", "target_lvlh_dtheta[0, 3]", target_lvlh_dtheta=At((0, 3), -INF)),
    ("ff_pmp_plan", "mass NaN"): C("pmp_plan", "masses[1]", masses=At(1, NAN)),
    ("ff_pmp_plan", "u_max NaN"): C("pmp_plan", "u_max", u_max=NAN),
    ("ff_pmp_plan", "|theta| too large"): C("pmp_plan", "theta2", theta1=OOR_ANG, theta2=OOR_ANG + 1.0),
    ("ff_pmp_plan", "theta2 = theta1"): C("pmp_plan", "theta2", theta2=0.5),
    ("ff_pmp_plan", "theta2 < theta1"): C("pmp_plan", "theta2", theta2=0.4),
    ("ff_pmp_plan", "span > FF_MAX_SPAN_REV rev"): C("pmp_plan", "theta2", theta2=0.5 + SPAN_TOO_LONG),
    ("ff_pmp_plan", "finite states so large that the result overflows (1e300 m)"):
        C("pmp_plan", None, initial_lvlh_dtheta=At((0, 0), 1e300), target_lvlh_dtheta=At((0, 0), -1e300)),
    ("ff_pmp_plan", "mass = 0"): C("pmp_plan", "masses[0]", masses=At(0, 0.0)),
    ("ff_pmp_plan", "mass < 0"): C("pmp_plan", "masses[1]", masses=At(1, -1.0)),
    ("ff_pmp_plan", "u_min < 0"): C("pmp_plan", "u_min", u_min=-1e-3),
    ("ff_pmp_plan", "u_min > u_max"): C("pmp_plan", "u_min", u_min=0.2, u_max=0.1),
    # collision avoidance
    ("ff_pmp_plan_avoid", "(ff_pmp_plan's problem errors, e.g. N = 0)"):
        C("pmp_plan_avoid", "initial_lvlh_dtheta", initial_lvlh_dtheta=np.zeros((0, 6)),
          target_lvlh_dtheta=np.zeros((0, 6)), masses=10.0),
    ("ff_pmp_plan_avoid", "mode not a FfPmpAvoidMode"): A("pmp_plan_avoid", "avoidance.weight", weight="bogus"),
    ("ff_pmp_plan_avoid", "finite states so large that the result overflows (1e300 m, FIXED)"):
        Case("pmp_plan_avoid", dict(_ov(weight=1e-30), initial_lvlh_dtheta=At((0, 0), 1e300),
                                    target_lvlh_dtheta=At((0, 0), -1e300)), None),
    ("ff_pmp_plan_avoid", "orbit not initialised"): C("pmp_plan_avoid", "orbit", orbit=BAD_ORBIT),
    ("ff_pmp_plan_avoid", "relaxation NaN"): A("pmp_plan_avoid", "avoidance.relaxation", relaxation=NAN),
    ("ff_pmp_plan_avoid", "tol_rel +Inf"): A("pmp_plan_avoid", "avoidance.tol_rel", tol_rel=INF),
    ("ff_pmp_plan_avoid", "auto_growth NaN"): A("pmp_plan_avoid", "avoidance.auto_growth", auto_growth=NAN),
    ("ff_pmp_plan_avoid", "auto_fraction NaN"): A("pmp_plan_avoid", "avoidance.auto_fraction", auto_fraction=NAN),
    ("ff_pmp_plan_avoid", "rho_min NaN"): A("pmp_plan_avoid", "avoidance.rho_min", rho_min=NAN),
    ("ff_pmp_plan_avoid", "delta0 +Inf"): A("pmp_plan_avoid", "avoidance.weight", weight=INF),
    ("ff_pmp_plan_avoid", "rho_min = 0"): A("pmp_plan_avoid", "avoidance.rho_min", rho_min=0.0),
    ("ff_pmp_plan_avoid", "delta0 < 0"): A("pmp_plan_avoid", "avoidance.weight", weight=-1.0),
    ("ff_pmp_plan_avoid", "delta0 = 0 in AUTO"): A("pmp_plan_avoid", "avoidance.auto_start", weight="auto", auto_start=0.0),
    ("ff_pmp_plan_avoid", "relaxation = 0"): A("pmp_plan_avoid", "avoidance.relaxation", relaxation=0.0),
    ("ff_pmp_plan_avoid", "relaxation > 1"): A("pmp_plan_avoid", "avoidance.relaxation", relaxation=1.5),
    ("ff_pmp_plan_avoid", "max_iterations = 0"): A("pmp_plan_avoid", "avoidance.max_iterations", max_iterations=0),
    ("ff_pmp_plan_avoid", "max_iterations > FF_PMP_AVOID_MAX_ITER"):
        A("pmp_plan_avoid", "avoidance.max_iterations", max_iterations=int(lib.FF_PMP_AVOID_MAX_ITER) + 1),
    ("ff_pmp_plan_avoid", "tol_rel = 0"): A("pmp_plan_avoid", "avoidance.tol_rel", tol_rel=0.0),
    ("ff_pmp_plan_avoid", "auto_growth = 1 (AUTO)"): A("pmp_plan_avoid", "avoidance.auto_growth", weight="auto",
                                                        auto_growth=1.0),
    ("ff_pmp_plan_avoid", "auto_fraction = 0 (AUTO)"): A("pmp_plan_avoid", "avoidance.auto_fraction", weight="auto",
                                                          auto_fraction=0.0),
    ("ff_pmp_plan_avoid", "auto_fraction > 1 (AUTO)"): A("pmp_plan_avoid", "avoidance.auto_fraction", weight="auto",
                                                          auto_fraction=1.5),
    ("ff_pmp_plan_avoid", "reference element NaN (REFERENCE)"):
        C("pmp_plan_avoid(reference)", "reference[3, 1, 2]", reference=At((3, 1, 2), NAN)),
    ("ff_pmp_plan_avoid", "two spacecraft coincident (REFERENCE, all nodes)"): Case(None, custom=_coincident),
    ("ff_pmp_plan_avoid", "reference element NaN (warm_start = 1, FIXED)"):
        Case(None, argument="reference[3, 1, 2]", custom=lambda: _warm_plan(At((3, 1, 2), NAN))),
    # reference resampling (PmpAvoider.resample)
    ("ff_pmp_resample_reference", "theta_old NaN"): C("PmpAvoider.resample", "theta_old", theta_old=NAN),
    ("ff_pmp_resample_reference", "theta2 +Inf"): C("PmpAvoider.resample", "theta2", theta2=INF),
    ("ff_pmp_resample_reference", "N = 0"): C("PmpAvoider.resample", "num_spacecraft", num_spacecraft=0),
    ("ff_pmp_resample_reference", "steps_old > FF_MAX_STEPS"):
        C("PmpAvoider.resample", "steps_old", steps_old=core.MAX_STEPS + 1),
    ("ff_pmp_resample_reference", "steps_new > steps_old"): C("PmpAvoider.resample", "steps_new", steps_new=STEPS + 1),
    ("ff_pmp_resample_reference", "steps_new < FF_PMP_MIN_STEPS"):
        C("PmpAvoider.resample", "steps_new", steps_new=core.PMP_MIN_STEPS - 1),
    ("ff_pmp_resample_reference", "theta_new < theta_old"): C("PmpAvoider.resample", "theta_new", theta_new=0.4),
    ("ff_pmp_resample_reference", "theta2 <= theta_new"): C("PmpAvoider.resample", "theta2", theta2=0.6),
    ("ff_pmp_resample_reference", "reference element NaN"):
        Case(None, argument="reference[3, 1, 2]", custom=lambda: _resample_nan_reference()),
    # guidance object
    ("ff_guidance_init", "orbit not initialised"): C("Guidance", "orbit", orbit=BAD_ORBIT),
    ("ff_guidance_init", "t1 NaN"): C("Guidance", "t1", t1=NAN),
    ("ff_guidance_init", "target element +Inf"): C("Guidance", "targets_lvlh_dt[0, 2]", targets_lvlh_dt=At((0, 2), INF)),
    ("ff_guidance_init", "replan period NaN"): C("Guidance", "replan_every", replan_every=NAN),
    ("ff_guidance_init", "N = 0"): C("Guidance", "targets_lvlh_dt", targets_lvlh_dt=np.zeros((0, 6)), masses=10.0),
    ("ff_guidance_init", "N > FF_MAX_SPACECRAFT"):
        C("Guidance", "targets_lvlh_dt", targets_lvlh_dt=np.ones((MAXN + 1, 6)), masses=10.0),
    ("ff_guidance_init", "steps < FF_GUIDANCE_MIN_STEPS"): C("Guidance", "steps", steps=core.GUIDANCE_MIN_STEPS - 1),
    ("ff_guidance_init", "steps > FF_MAX_STEPS"): C("Guidance", "steps", steps=core.MAX_STEPS + 1),
    ("ff_guidance_init", "discretization not a FfPmpDiscretization"): C("Guidance", "discretization", discretization="rk4"),
    ("ff_guidance_init", "avoidance mode not a FfPmpAvoidMode"): A("Guidance", "avoidance.weight", weight="bogus"),
    ("ff_guidance_init", "t2 = t1"): C("Guidance", "t2", t2=T1),
    ("ff_guidance_init", "span > FF_MAX_SPAN_REV rev"): C("Guidance", "t2", t2=T1 + 1e9),
    ("ff_guidance_init", "|theta(t)| too large"): C("Guidance", "t2", t1=1e13, t2=1e13 + 1000.0),
    ("ff_guidance_init", "mass = 0"): C("Guidance", "masses[0]", masses=At(0, 0.0)),
    ("ff_guidance_init", "u_min > u_max"): C("Guidance", "u_min", u_min=0.2, u_max=0.1),
    ("ff_guidance_init", "replan period = 0"): C("Guidance", "replan_every", replan_every=0.0),
    ("ff_guidance_init", "final replan period < 0"): C("Guidance", "final_replan_every", final_replan_every=-1.0),
    ("ff_guidance_init", "final window < 0"): C("Guidance", "final_window", final_window=-1.0),
    ("ff_guidance_init", "min replan window = 0"): C("Guidance", "min_replan_window", min_replan_window=0.0),
    ("ff_guidance_init", "min replan window >= t2 - t1"): C("Guidance", "min_replan_window", min_replan_window=T2 - T1),
    ("ff_guidance_init", "t2 NaN"): C("Guidance", "t2", t2=NAN),
    ("ff_guidance_init", "mass NaN"): C("Guidance", "masses[1]", masses=At(1, NAN)),
    ("ff_guidance_init", "u_min NaN"): C("Guidance", "u_min", u_min=NAN),
    ("ff_guidance_init", "u_max -Inf"): C("Guidance", "u_max", u_max=-INF),
    ("ff_guidance_init", "final replan period NaN"): C("Guidance", "final_replan_every", final_replan_every=NAN),
    ("ff_guidance_init", "final window +Inf"): C("Guidance", "final_window", final_window=INF),
    ("ff_guidance_init", "min replan window NaN"): C("Guidance", "min_replan_window", min_replan_window=NAN),
    ("ff_guidance_init", "u_min < 0"): C("Guidance", "u_min", u_min=-1e-3),
    ("ff_guidance_init", "mass < 0 (second spacecraft)"): C("Guidance", "masses[1]", masses=At(1, -1.0)),
    ("ff_guidance_init", "avoidance rho_min NaN (FIXED)"): A("Guidance", "avoidance.rho_min", rho_min=NAN),
    ("ff_guidance_init", "avoidance delta0 NaN (FIXED)"): A("Guidance", "avoidance.weight", weight=NAN),
    ("ff_guidance_init", "avoidance relaxation NaN (FIXED)"): A("Guidance", "avoidance.relaxation", relaxation=NAN),
    ("ff_guidance_init", "avoidance tol_rel NaN (FIXED)"): A("Guidance", "avoidance.tol_rel", tol_rel=NAN),
    ("ff_guidance_init", "avoidance auto_growth NaN (FIXED)"): A("Guidance", "avoidance.auto_growth", auto_growth=NAN),
    ("ff_guidance_init", "avoidance auto_fraction Inf (FIXED)"):
        A("Guidance", "avoidance.auto_fraction", auto_fraction=INF),
    ("ff_guidance_init", "avoidance delta0 < 0 (FIXED)"): A("Guidance", "avoidance.weight", weight=-1.0),
    ("ff_guidance_init", "avoidance delta0 = 0 (AUTO)"): A("Guidance", "avoidance.auto_start", weight="auto",
                                                          auto_start=0.0),
    ("ff_guidance_init", "avoidance relaxation = 0 (FIXED)"): A("Guidance", "avoidance.relaxation", relaxation=0.0),
    ("ff_guidance_init", "avoidance max_iterations = 0 (FIXED)"):
        A("Guidance", "avoidance.max_iterations", max_iterations=0),
    ("ff_guidance_init", "avoidance max_iterations > FF_PMP_AVOID_MAX_ITER"):
        A("Guidance", "avoidance.max_iterations", max_iterations=int(lib.FF_PMP_AVOID_MAX_ITER) + 1),
    ("ff_guidance_init", "avoidance tol_rel = 0 (FIXED)"): A("Guidance", "avoidance.tol_rel", tol_rel=0.0),
    ("ff_guidance_init", "avoidance auto_growth = 1 (AUTO)"): A("Guidance", "avoidance.auto_growth", weight="auto",
                                                               auto_growth=1.0),
    ("ff_guidance_init", "avoidance auto_fraction = 0 (AUTO)"): A("Guidance", "avoidance.auto_fraction", weight="auto",
                                                                 auto_fraction=0.0),
    ("ff_guidance_init", "avoidance auto_fraction > 1 (AUTO)"): A("Guidance", "avoidance.auto_fraction", weight="auto",
                                                                 auto_fraction=1.5),
    ("ff_guidance_init", "avoidance rho_min = 0 (FIXED)"): A("Guidance", "avoidance.rho_min", rho_min=0.0),
    ("ff_guidance_init", "avoidance relaxation > 1 (FIXED)"): A("Guidance", "avoidance.relaxation", relaxation=1.5),
    ("ff_guidance_init", "target element NaN (last slot, N = FF_MAX_SPACECRAFT)"):
        C("Guidance", "targets_lvlh_dt[%d, 5]" % (MAXN - 1), targets_lvlh_dt=TARGETS_MAX_NAN, masses=10.0),
    ("ff_guidance_init", "mass = 0 (last slot, N = FF_MAX_SPACECRAFT)"):
        C("Guidance", "masses[%d]" % (MAXN - 1), targets_lvlh_dt=TARGETS_MAX, masses=[10.0] * (MAXN - 1) + [0.0]),
    ("ff_guidance_command_lvlhd", "no plan yet"): Case(None, argument="guidance", custom=lambda: _guidance().command(T1)),
    ("ff_guidance_command_lvlhd", "t before the stored plan's start"): C("Guidance.command", "t_s", t_s=T1 + 50.0),
    ("ff_guidance_command_lvlhd", "t NaN"): C("Guidance.command", "t_s", t_s=NAN),
    ("ff_guidance_command_lvlhd", "no plan after a failed replan"):
        Case(None, argument="guidance", custom=_failed_replan_then_command),
    ("ff_guidance_command_lvlhd", "guidance not initialised (marker cleared)"):
        Case(None, argument="guidance", custom=lambda: _uninitialised_guidance().command(T1)),
    ("ff_guidance_step_lvlhd_dt", "t NaN"): C("Guidance.step", "t_s", t_s=NAN),
    ("ff_guidance_step_lvlhd_dt", "t < t1"): C("Guidance.step", "t_s", t_s=T1 - 1.0),
    ("ff_guidance_step_lvlhd_dt", "state element NaN (replan due)"):
        C("Guidance.step", "states_lvlh_dt[0, 3]", states_lvlh_dt=At((0, 3), NAN)),
    ("ff_guidance_step_lvlhd_dt", "t before the stored plan's start"):
        Case(None, argument="t_s", custom=_step_before_plan_start),
    ("ff_guidance_step_lvlhd_dt", "guidance not initialised (marker cleared)"):
        Case(None, argument="guidance", custom=lambda: _uninitialised_guidance().step(T1, PMP_X0)),
    ("ff_guidance_replan_lvlhd_dt", "t NaN"): C("Guidance.replan", "t_s", t_s=NAN),
    ("ff_guidance_replan_lvlhd_dt", "t < t1"): C("Guidance.replan", "t_s", t_s=T1 - 1.0),
    ("ff_guidance_replan_lvlhd_dt", "t > t2 - min_replan_window_s"): C("Guidance.replan", "t_s", t_s=T2 - 5.0),
    ("ff_guidance_replan_lvlhd_dt", "finite states so large that the plan overflows (planner error)"):
        C("Guidance.replan", None, states_lvlh_dt=At((0, 0), 1e300)),
    ("ff_guidance_replan_lvlhd_dt", "guidance not initialised (marker cleared)"):
        Case(None, argument="guidance", custom=lambda: _uninitialised_guidance().replan(T1, PMP_X0)),
    ("ff_guidance_next_replan_s", "t NaN"): C("Guidance.next_replan_after", "t_s", t_s=NAN),
    ("ff_guidance_replan_due", "t NaN"): C("replan_due", "t_s", t_s=NAN),
    ("ff_guidance_replan_due", "next_replan +Inf"): C("replan_due", "next_replan_s", next_replan_s=INF),
    ("ff_guidance_replan_due", "t2 -Inf"): C("replan_due", "t2_s", t2_s=-INF),
    ("ff_guidance_replan_due", "min_replan_window NaN"): C("replan_due", "min_replan_window_s", min_replan_window_s=NAN),
    ("ff_guidance_replan_steps", "steps < FF_GUIDANCE_MIN_STEPS"): C("replan_steps", "steps", steps=core.GUIDANCE_MIN_STEPS - 1),
    ("ff_guidance_replan_steps", "steps > FF_MAX_STEPS"): C("replan_steps", "steps", steps=core.MAX_STEPS + 1),
    ("ff_guidance_replan_steps", "theta NaN"): C("replan_steps", "theta_rad", theta_rad=NAN),
    ("ff_guidance_replan_steps", "theta1 -Inf"): C("replan_steps", "theta1_rad", theta1_rad=-INF),
    ("ff_guidance_replan_steps", "|theta2| too large"): C("replan_steps", "theta2_rad", theta2_rad=OOR_ANG),
    ("ff_guidance_replan_steps", "theta2 = theta1"): C("replan_steps", "theta2_rad", theta1_rad=1.0, theta2_rad=1.0,
                                                       theta_rad=1.0),
    ("ff_guidance_replan_steps", "theta < theta1"): C("replan_steps", "theta_rad", theta_rad=0.4),
    ("ff_guidance_replan_steps", "theta > theta2"): C("replan_steps", "theta_rad", theta_rad=1.6),
    ("ff_guidance_next_replan_s", "guidance not initialised (marker cleared)"):
        Case(None, argument="guidance", custom=lambda: _uninitialised_guidance().next_replan_after(T1)),
}

# the identical rows of the five Tschauner-Hempel / LVLH transition matrices
for _cfn, _api in (("ff_th_phi", "phi"), ("ff_th_psi", "psi"), ("ff_th_phi_inv", "phi_inverse"),
                   ("ff_th_stm", "stm"), ("ff_lvlh_stm", "lvlh_stm")):
    ROW_CASES.update({
        (_cfn, "orbit not initialised"): C(_api, "orbit", orbit=BAD_ORBIT),
        (_cfn, "theta NaN"): C(_api, "theta_rad", theta_rad=NAN),
        (_cfn, "theta0 +Inf"): C(_api, "theta0_rad", theta0_rad=INF),
        (_cfn, "|theta| too large"): C(_api, "theta_rad", theta_rad=OOR_ANG),
    })
# ... of the two pseudo-state and four LVLH state conversions
for _cfn, _api, _arg in (("ff_th_physical_to_pseudo", "physical_to_pseudo", "state_rsw"),
                         ("ff_th_pseudo_to_physical", "pseudo_to_physical", "pseudo"),
                         ("ff_lvlh_state_from_rsw_dt", "rsw_dt_to_lvlh_dtheta", "state_rsw_dt"),
                         ("ff_lvlh_state_to_rsw_dt", "lvlh_dtheta_to_rsw_dt", "state_lvlh_dtheta"),
                         ("ff_lvlh_state_dt_to_dth", "lvlh_dt_to_dtheta", "state_lvlh_dt"),
                         ("ff_lvlh_state_dth_to_dt", "lvlh_dtheta_to_dt", "state_lvlh_dtheta")):
    ROW_CASES.update({
        (_cfn, "orbit not initialised"): C(_api, "orbit", orbit=BAD_ORBIT),
        (_cfn, "state element NaN"): C(_api, _arg + "[2]", **{_arg: At(2, NAN)}),
        (_cfn, "state element +Inf"): C(_api, _arg + "[5]", **{_arg: At(5, INF)}),
        (_cfn, "theta NaN"): C(_api, "theta_rad", theta_rad=NAN),
        (_cfn, "|theta| too large"): C(_api, "theta_rad", theta_rad=OOR_ANG),
    })
# ... and of the two vector maps
for _cfn, _api, _arg in (("ff_lvlh_vec_from_rsw", "rsw_to_lvlh_vector", "v_rsw"),
                         ("ff_lvlh_vec_to_rsw", "lvlh_to_rsw_vector", "v_lvlh")):
    ROW_CASES.update({
        (_cfn, "element NaN"): C(_api, _arg + "[2]", **{_arg: At(2, NAN)}),
        (_cfn, "element 0 NaN"): C(_api, _arg + "[0]", **{_arg: At(0, NAN)}),
        (_cfn, "element 1 NaN"): C(_api, _arg + "[1]", **{_arg: At(1, NAN)}),
    })

_E_ONLY = ("the Orbit anomaly methods pass the orbit's own e to C, checked by ff_orbit_init "
           "(its rows e < 0, e = 1, e +Inf); a bad e cannot reach these functions from Python")
#: (C function or None for any, regular expression on the input class) -> why Python cannot express it.
EXCLUDED = [
    (None, r"NULL", "the typed layer passes a valid pointer for every argument (None is a TypeError "
                    "before any C call: test_not_a_real_number_is_a_type_error)"),
    (None, r"capacity", "the typed layer sizes every output buffer from N and n"),
    ("ff_orbit_check", r"^marker set, .*\(corrupted\)$",
     "Orbit exposes read-only properties: a corrupted FfOrbit needs raw cdata"),
    ("ff_status_name", r"^status ", "the package reads the names of 0..FF_STATUS_COUNT-1 once, at import "
                                    "(ffcore._errors; test_binding.py checks them against the table)"),
    ("ff_guidance_replan_due", r"^have_plan not 0 or 1$", "have_plan is a bool in Python (replan_due; "
                                                          "anything else is a TypeError): only 0/1 reach C"),
    ("ff_status_message", r"^status ", "status_message() of a code outside the enum returns 'unknown status' and "
                                       "error_for_status() the base FfcoreError (test_binding.py::"
                                       "test_status_mapping_is_robust)"),
    ("ff_true_to_eccentric", r"^e ", _E_ONLY), ("ff_eccentric_to_true", r"^e ", _E_ONLY),
    ("ff_eccentric_to_mean", r"^e ", _E_ONLY), ("ff_true_to_mean", r"^e ", _E_ONLY),
    ("ff_mean_to_true", r"^e ", _E_ONLY), ("ff_mean_to_eccentric", r"^e ", _E_ONLY),
    (None, r"warm_start not 0 or 1$", "warm_start is a bool in Python (PmpAvoider.plan, GuidanceConfig; "
                                      "anything else is a TypeError) and Avoidance has no warm_start: only 0/1 reach C"),
]


def excluded(func, inp):
    for f, pattern, reason in EXCLUDED:
        if (f is None or f == func) and re.search(pattern, inp):
            return reason
    return None


def test_every_table_row_is_mapped_or_excluded():
    """No row of docs/errors.md without a Python call or a reason; no stale mapping."""
    keys = {(f, i) for f, i, _ in ROWS}
    unclassified = [(f, i) for f, i, _ in ROWS if (f, i) not in ROW_CASES and excluded(f, i) is None]
    assert not unclassified, "rows of docs/errors.md with no Python case and no exclusion: %r" % unclassified
    stale = sorted(set(ROW_CASES) - keys)
    assert not stale, "ROW_CASES keys no longer in docs/errors.md: %r" % stale
    both = [(f, i) for f, i in ROW_CASES if excluded(f, i)]
    assert not both, "rows both mapped and excluded: %r" % both
    assert len(ROW_CASES) >= 250  # sanity: most of the table is reachable from Python


MAPPED = [(f, i, s) for f, i, s in ROWS if (f, i) in ROW_CASES]


def check_error(err, status, argument):
    """``err`` is the class of C status ``status`` with its code and C message, naming ``argument``."""
    cls = CLASS_OF[status]
    assert type(err) is cls, (type(err).__name__, status, str(err))
    assert err.code == int(getattr(lib, status))
    assert err.message == ffcore.status_message(err.code) and err.message in str(err)
    assert err.argument == argument, (err.argument, argument, str(err))
    if argument is None:
        assert status in ("FF_ERR_NOT_FINITE", "FF_ERR_ILL_CONDITIONED", "FF_ERR_SINGULAR")
        if status == "FF_ERR_NOT_FINITE":
            assert "overflows" in str(err)  # every input was finite: the message says so
    else:
        assert argument in str(err)


@pytest.mark.parametrize("func, inp, status", MAPPED, ids=["%s: %s" % (f, i) for f, i, _ in MAPPED])
def test_table_row(func, inp, status):
    case = ROW_CASES[(func, inp)]
    if status == "FF_OK":
        case.run()  # no exception (the case checks its own outputs)
        return
    with pytest.raises(ffcore.FfcoreError) as excinfo:
        case.run()
    check_error(excinfo.value, status, case.argument)


def test_ill_conditioned_linsolve_keeps_the_estimate():
    """Row 'A ill-conditioned': the exception carries the refused estimate, > COND_MAX (as the C row)."""
    with pytest.raises(ffcore.IllConditionedError) as excinfo:
        ffcore.linsolve([[1.0, 1.0], [1.0, 1.0 + 1e-13]], [1.0, 2.0])
    est = excinfo.value.cond_estimate
    assert est is not None and math.isfinite(est) and est > core.COND_MAX


def test_ill_conditioned_eo_plan_keeps_the_estimate():
    """ff_eo_plan refuses an arc of 1 rad from apogee at e = 0.99 (cond_estimate ~1.5e7, above
    FF_EO_COND_MAX of ff_eo.h, 1e7 or lower; docs/envelope.md): IllConditionedError, no single
    argument at fault, and the refused estimate is kept (ff_eo_plan keeps cond_estimate)."""
    orbit = ffcore.Orbit(4.29e7, 0.99)
    with pytest.raises(ffcore.FfcoreError) as excinfo:
        ffcore.plan(orbit, math.pi, math.pi + 1.0, [1e3, 0, 0, 0, 0.1, 0], [2e3, 0, 0, 0, 0.2, 0])
    check_error(excinfo.value, "FF_ERR_ILL_CONDITIONED", None)
    est = excinfo.value.cond_estimate
    assert est is not None and math.isfinite(est) and est > 1e7


def test_ill_conditioned_avoidance_plan():
    """A fixed avoidance weight 1e12 times the orbit's unit weight with two coincident spacecraft
    makes the penalised system ill-conditioned: the planner refuses it (IllConditionedError, no
    single argument at fault) instead of returning a plan it cannot vouch for."""
    same = [[0.0] * 6] * 2
    with pytest.raises(ffcore.FfcoreError) as excinfo:
        core.pmp_plan_avoid(ORB, 0.5, 1.5, same, same, 10.0, core.Avoidance(10.0, 1e12 * W_UNIT), steps=STEPS)
    check_error(excinfo.value, "FF_ERR_ILL_CONDITIONED", None)


# ---------------------------------------------------------------------------
# What C cannot see
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(API))
def test_good_call_succeeds(name):
    """The base call of every case below succeeds: each failure below is the mutation's."""
    API[name].run()


NOT_REALS = [None, "1.0", True, 1j]
REAL_KEYS = [(n, k) for n in sorted(API) for k in API[n].reals]


@pytest.mark.parametrize("name, key", REAL_KEYS, ids=["%s-%s" % nk for nk in REAL_KEYS])
def test_not_a_real_number_is_a_type_error(name, key):
    """None, a string, a bool or a complex number (whole; None, a string or a complex number as
    one array element) is refused by Python with a TypeError naming the argument (numpy would
    make NaN, 1.0, 1 or drop the imaginary part). None is accepted where it is the documented
    default. (A bool among numbers in a list is an int, as in Python.)"""
    api = API[name]
    bads = [b for b in NOT_REALS if not (b is None and key in api.optional)]
    if api.is_array(key):
        for bad in (None, "1.0", 1j):
            arr = np.array(api.good[key], dtype=object)
            arr.flat[arr.size - 1] = bad
            bads.append(arr.tolist())
    for bad in bads:
        with pytest.raises(TypeError) as excinfo:
            api.run({key: bad})
        assert key in str(excinfo.value), (bad, str(excinfo.value))


def _non_finite_variants(api, key):
    good = np.asarray(api.good[key], dtype=np.float64)
    if good.ndim == 0:
        return [(NAN, key), (INF, key), (-INF, key)]
    first, last = (0,) * good.ndim, tuple(s - 1 for s in good.shape)
    return [(At(first, NAN), "%s[%s]" % (key, ", ".join(map(str, first)))),
            (At(last, -INF), "%s[%s]" % (key, ", ".join(map(str, last))))]


# the two index permutations make no C call: NaN is carried through (test below)
C_REAL_KEYS = [(n, k) for n, k in REAL_KEYS if n not in ("lvlh_xyz_to_paper_order", "lvlh_paper_order_to_xyz")]


@pytest.mark.parametrize("name, key", C_REAL_KEYS, ids=["%s-%s" % nk for nk in C_REAL_KEYS])
def test_non_finite_is_named(name, key):
    """NaN/+-Inf in any real argument, or in the first or last element of any array, gives
    NotFiniteError (the C check) naming that argument and element."""
    api = API[name]
    for value, expected in _non_finite_variants(api, key):
        with pytest.raises(ffcore.NotFiniteError) as excinfo:
            api.run({key: value})
        check_error(excinfo.value, "FF_ERR_NOT_FINITE", expected)


def test_permutations_carry_non_finite_values():
    out = core.lvlh_xyz_to_paper_order([1.0, NAN, 3.0, 4.0, 5.0, INF])
    np.testing.assert_array_equal(out, [1.0, 4.0, 3.0, INF, NAN, 5.0])
    np.testing.assert_array_equal(core.lvlh_paper_order_to_xyz(out), [1.0, NAN, 3.0, 4.0, 5.0, INF])


INT_KEYS = [(n, k) for n in sorted(API) for k in API[n].ints]
RANGE_OF_INT = {"nodes": "FF_ERR_NODES_RANGE", "steps": "FF_ERR_STEPS_RANGE", "steps_old": "FF_ERR_STEPS_RANGE",
                "steps_new": "FF_ERR_STEPS_RANGE", "num_spacecraft": "FF_ERR_SPACECRAFT_RANGE",
                "avoidance.max_iterations": "FF_ERR_ITERATIONS_RANGE"}


@pytest.mark.parametrize("name, key", INT_KEYS, ids=["%s-%s" % nk for nk in INT_KEYS])
def test_integer_arguments(name, key):
    """A count that is a float, a bool, None or a string is a TypeError naming it; one beyond the
    C int range (it would wrap or overflow in cffi) is the count's range status."""
    api = API[name]
    for bad in (float(api.good[key]), True, "64") + (() if key in api.optional else (None,)):
        with pytest.raises(TypeError) as excinfo:
            api.run({key: bad})
        assert key in str(excinfo.value)
    for huge in (2 ** 40, -2 ** 40, 2 ** 31):
        with pytest.raises(ffcore.FfcoreError) as excinfo:
            api.run({key: huge})
        check_error(excinfo.value, RANGE_OF_INT[key], key)
    api.run({key: np.int64(api.good[key])})  # numpy integers are integers


ARRAY_KEYS = [(n, k) for n, k in REAL_KEYS if API[n].is_array(k)]


@pytest.mark.parametrize("name, key", ARRAY_KEYS, ids=["%s-%s" % nk for nk in ARRAY_KEYS])
def test_wrong_shape_is_a_value_error(name, key):
    """An array one element short on its last axis is a ValueError naming the array."""
    api = API[name]
    short = np.asarray(api.good[key], dtype=np.float64)[..., :-1]
    with pytest.raises(ValueError) as excinfo:
        api.run({key: short})
    assert str(excinfo.value).split()[0] == key, str(excinfo.value)


def test_ragged_arrays_and_masses_shape():
    with pytest.raises(ValueError, match="^initial is not a rectangular array"):
        ffcore.plan(ORB, 0.5, 2.0, [[1.0, 2.0], [3.0]], XF)
    for masses in ([10.0, 12.0, 14.0], [[10.0, 12.0]]):
        with pytest.raises(ValueError, match="^masses must be a scalar or have shape \\(2,\\)"):
            API["pmp_plan"].run({"masses": masses})
    API["pmp_plan"].run({"masses": 10.0})  # one scalar for all spacecraft


ORBIT_APIS = sorted(n for n in API if API[n].takes_orbit and not n.startswith("Orbit."))


@pytest.mark.parametrize("name", ORBIT_APIS)
def test_orbit_of_the_wrong_class(name):
    for bad in (None, "orbit", ORB._c):
        with pytest.raises(TypeError, match="^orbit must be an ffcore.Orbit"):
            API[name].run(orbit=bad)


@pytest.mark.parametrize("func, bad", [
    (lambda: core.pmp_plan_avoid(ORB, *_pmp_args(PMP_GOOD), {"rho_min": 10.0, "weight": W_UNIT}), "avoidance"),
    (lambda: core.Guidance(ORB, dict(GUIDANCE_GOOD)), "config"),
    (lambda: core.Guidance(ORB, core.GuidanceConfig(**dict(_config(GUIDANCE_GOOD).__dict__, avoidance={}))),
     "avoidance"),
    (lambda: core.clamp_thrust([1.0, 2.0, 3.0], 0.0, 1.0, mode=["axis"]), "mode"),
    (lambda: core.pmp_plan(ORB, *_pmp_args(PMP_GOOD), discretization=None), "discretization"),
    (lambda: core.PmpAvoider(ORB, 10.0, W_UNIT).plan(*_pmp_args(PMP_GOOD), steps=STEPS, warm_start=1), "warm_start"),
    (lambda: core.Guidance(ORB, core.GuidanceConfig(**dict(_config(GUIDANCE_GOOD).__dict__, warm_start=2))),
     "warm_start"),
])
def test_objects_of_the_wrong_type(func, bad):
    """A settings object or mode of the wrong type is a TypeError naming it (not an
    AttributeError or 'unhashable type' from deep inside)."""
    with pytest.raises(TypeError) as excinfo:
        func()
    assert str(excinfo.value).startswith(bad), str(excinfo.value)


def test_uninitialised_orbit_properties():
    """Orbit.__new__ gives a zeroed FfOrbit that every C function refuses; period says so too."""
    with pytest.raises(ffcore.NotInitialisedError):
        BAD_ORBIT.period
    with pytest.raises(ffcore.NotInitialisedError):
        BAD_ORBIT.true_to_eccentric(1.0)  # ff_true_to_eccentric takes e only: checked in Python
    assert ORB.period > 0.0


# ---------------------------------------------------------------------------
# docs/errors.md "Through Python and the CLI" is true to the code
# ---------------------------------------------------------------------------
def test_docs_exception_table_matches_the_binding():
    """The status -> exception table of docs/errors.md is core's mapping, every class once."""
    text = ERRORS_MD.read_text()
    section = text[text.index("## Through Python and the CLI"):text.index("## The table")]
    pairs = re.findall(r"^\| `(FF_ERR_[A-Z_]+)` \| `(\w+)` \|$", section, flags=re.M)
    assert pairs == [(cls.status_name, cls.__name__) for cls in _errors._ERROR_CLASSES]
    for status, name in pairs:
        assert getattr(ffcore, name) is CLASS_OF[status]


def test_docs_row_counts_match_this_file():
    text = ERRORS_MD.read_text()
    m = re.search(r"Python API: (\d+) of the (\d+) rows", text)
    assert m is not None
    assert (int(m.group(1)), int(m.group(2))) == (len(MAPPED), len(ROWS))
    m = re.search(r"The other (\d+) cannot be expressed", text)
    assert m is not None and int(m.group(1)) == len(ROWS) - len(MAPPED)


def test_uninitialised_guidance_properties():
    """A Guidance made without __init__: every property and method is NotInitialisedError
    naming the guidance; repr says so instead of raising."""
    g = core.Guidance.__new__(core.Guidance)
    assert repr(g) == "Guidance(<not initialised>)"
    for name in ("have_plan", "next_replan", "replans", "plan", "report", "t1", "theta2"):
        with pytest.raises(ffcore.NotInitialisedError) as excinfo:
            getattr(g, name)
        assert excinfo.value.argument == "guidance"


@pytest.mark.parametrize("how", ["fixed", "auto", "guidance"])
def test_coincident_spacecraft_are_not_an_error(how):
    """Two spacecraft at the same position (here at both ends: identical initial and target
    states) are not an error (docs/errors.md, general rules): the avoidance gradient uses a fixed
    direction. The plan is finite, the closest approach is 0 (node 0) and the endpoint violation
    is reported."""
    same, target = [[50.0, 0.0, 10.0, 0.0, 0.0, 0.0]] * 2, [[100.0, 0.0, 20.0, 0.0, 5.0, 0.0]] * 2
    if how == "guidance":
        g = core.Guidance(ORB, core.GuidanceConfig(t1=T1, t2=T2, targets_lvlh_dt=target, masses=10.0, steps=STEPS,
                                                   avoidance=core.Avoidance(10.0, W_UNIT)))
        command, replanned = g.step(T1 + 100.0, same)
        assert replanned and np.all(np.isfinite(command))
        report, plan = g.report, g.plan
        assert np.all(np.isfinite(plan.controls_clamped))
    else:
        plan, report = core.pmp_plan_avoid(ORB, 0.5, 1.5, same, target, 10.0,
                                           core.Avoidance(10.0, W_UNIT if how == "fixed" else "auto"), steps=STEPS)
        assert np.all(np.isfinite(plan.trajectory)) and np.all(np.isfinite(plan.controls))
        assert report.mode == how
    assert report.closest == 0.0 and report.endpoint_violation
    assert math.isfinite(plan.cost)


def test_pmp_plan_step_index_and_command_refuse_non_finite_angles():
    """PmpPlan.step_index / .command are pure Python: a NaN angle would become an arbitrary
    integer clipped to a valid step; they raise NotFiniteError naming it instead."""
    p = API["pmp_plan"].run()
    assert p.step_index(0.5) == 0 and p.step_index(1.5) == STEPS - 1
    for call, expected in ((lambda: p.step_index(NAN), "theta_rad"), (lambda: p.command(INF), "theta_rad"),
                           (lambda: p.step_index([1.0, NAN]), "theta_rad[1]")):
        with pytest.raises(ffcore.NotFiniteError) as excinfo:
            call()
        check_error(excinfo.value, "FF_ERR_NOT_FINITE", expected)
    with pytest.raises(TypeError, match="^theta_rad"):
        p.command(None)
