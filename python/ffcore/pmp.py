"""The Pontryagin planner of N spacecraft with collision avoidance, Dumitriu, Lima & Udrea 2005
eqs. 9-19 (C ``ff_pontryagin.h``).

Frame LVLH_D (the GTO paper's: x along-track, y = -angular momentum, z nadir), states in the
paper's order [x, x', z, z', y, y'] (m, m/rad: d/dtheta velocities), controls (u_x, u_y, u_z)
in LVLH_D [m/s^2].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._cdata import (N6 as _N6, Scalar, choice as _choice, flag as _flag, index as _index, put as _put,
                     reals as _reals, reals_view as _reals_view, scalar as _scalar, unpack as _unpack)
from ._errors import (Culprits as _Culprits, check as _check, check_status, culprits as _culprits,
                      error_for_status, first_non_finite as _first_non_finite,
                      larger as _larger, thrust_limits_culprit as _thrust_culprit)
from ._ffcore_cffi import ffi, lib
from .orbit import Orbit, _orbit_c

__all__ = ["MAX_SPACECRAFT", "MAX_STEPS", "PMP_MIN_STEPS", "PMP_DEFAULT_STEPS", "PmpPlan", "pmp_plan",
           "has_avoidance", "avoidance_unit_weight", "Avoidance", "PmpAvoider", "PmpAvoidReport",
           "pmp_plan_avoid"]

#: Largest spacecraft count of one Pontryagin plan (FF_MAX_SPACECRAFT).
MAX_SPACECRAFT: int = int(lib.FF_MAX_SPACECRAFT)
#: Largest step count of one Pontryagin plan (FF_MAX_STEPS).
MAX_STEPS: int = int(lib.FF_MAX_STEPS)
#: Smallest step count of one Pontryagin plan (FF_PMP_MIN_STEPS).
PMP_MIN_STEPS: int = int(lib.FF_PMP_MIN_STEPS)
#: Default step count of a Pontryagin plan (FF_PMP_DEFAULT_STEPS).
PMP_DEFAULT_STEPS: int = int(lib.FF_PMP_DEFAULT_STEPS)

_DISCRETIZATIONS = {"exact": "FF_PMP_EXACT", "euler": "FF_PMP_EULER"}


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
_MIN_MASS_KG = float(lib.FF_PMP_MIN_MASS_KG)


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
        _put(problem.initial_lvlhd_dth, x0)
        _put(problem.target_lvlhd_dth, xf)
        _put(problem.mass_kg, m)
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
        THRUST_LIMITS=_thrust_culprit(lo, hi))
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
    """True: the compiled core always has the collision-avoiding planner ff_pmp_plan_avoid
    (kept for callers written when it was optional)."""
    return True


def avoidance_unit_weight(orbit: Orbit) -> float:
    """The scale-free weight delta0 = Gamma^-8 = (n^2 / (1 - e^2)^3)^4 [1/s^4] of ``orbit``
    (C ``ff_pmp_avoidance_unit_weight``): unit penalty weight in the planner's internal
    scaling, the start of the ``"auto"`` continuation."""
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
        self.orbit = orbit
        _orbit_c(orbit)
        self.settings = Avoidance(rho_min, weight, **settings)
        self._avoid = ffi.new("FfPmpAvoidance *")
        self._named, self._culprits = _fill_avoidance(self._avoid, orbit, self.settings)
        self._work = ffi.new("FfPmpAvoidWork *")

    @property
    def delta0(self) -> float:
        """The configured weight [1/s^4]: the fixed weight, or the start weight of ``"auto"``."""
        return float(self._avoid.delta0)

    @classmethod
    def from_settings(cls, orbit: Orbit, settings: Avoidance) -> "PmpAvoider":
        """A planner with the given :class:`Avoidance` settings."""
        if not isinstance(settings, Avoidance):
            raise TypeError("avoidance must be an ffcore.Avoidance, got %s" % type(settings).__name__)
        fields = {k: v for k, v in vars(settings).items() if k not in ("rho_min", "weight")}
        return cls(orbit, settings.rho_min, settings.weight, **fields)

    def plan(self, theta1, theta2, initial_lvlh_dtheta, target_lvlh_dtheta, masses, u_min=0.0,
             u_max=1e30, steps=PMP_DEFAULT_STEPS, discretization="exact", keep_trajectory=True,
             keep_controls=True, reference: Optional[npt.ArrayLike] = None, warm_start: bool = False,
             auto_start: Optional[Scalar] = None) -> Tuple[PmpPlan, PmpAvoidReport]:
        """As :func:`pmp_plan`, with the penalty of eq. (10); returns (plan, report).

        ``reference``: optional (n+1, N, 3) positions (x, y, z) LVLH_D [m] at the nodes: one plan
        with D(k) evaluated on it (mode ``"reference"``, no iteration; for tests).
        ``warm_start``: start the damped iteration (weight a number or ``"auto"``) from
        ``reference`` instead of the avoidance-free plan (C ``warm_start = 1``), or, without
        ``reference``, from the work's current contents: the last plan's reference, possibly
        moved onto this grid by :meth:`resample`.
        ``auto_start``: with weight ``"auto"``, this call's start weight [1/s^4] instead of the
        settings' (ff_guidance's warm replans resume at the weight the previous plan ended with);
        ignored with a fixed weight.
        """
        report = ffi.new("FfPmpAvoidReport *")
        avoid, work = self._avoid, self._work
        named = self._named
        warm = _flag(warm_start, "warm_start")
        resume = auto_start is not None and self.settings.weight == "auto"
        if warm or reference is not None or resume:
            avoid = ffi.new("FfPmpAvoidance *", avoid[0])  # this call's settings; self's stay as set
            avoid.warm_start = warm
        if resume:
            avoid.delta0 = _scalar(auto_start, "auto_start")
            named = named + (("auto_start", float(avoid.delta0)),)
        if reference is not None:
            ref = np.ascontiguousarray(_reals(reference, "reference"))
            n_sc = _states(initial_lvlh_dtheta, "initial_lvlh_dtheta").shape[0]
            shape = (_index(steps, "steps", lib.FF_ERR_STEPS_RANGE) + 1, n_sc, 3)
            if ref.shape != shape:
                raise ValueError("reference must have shape %s, got %s" % (shape, ref.shape))
            if ref.size > int(lib.FF_PMP_REF_MAX_LEN):
                raise error_for_status(lib.FF_ERR_STEPS_RANGE, "argument steps: reference longer than "
                                       "FF_PMP_REF_MAX_LEN = %d reals" % int(lib.FF_PMP_REF_MAX_LEN), "steps")
            _put(work.ref_pos_lvlhd_m, ref)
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
        return _reals_view(self._work.ref_pos_lvlhd_m, size).copy().reshape(n_steps + 1, n_sc, 3)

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
            ref = _reals_view(self._work.ref_pos_lvlhd_m, (n_old + 1) * n_sc * 3)
            named += (("reference", ref.reshape(n_old + 1, n_sc, 3)),)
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
