"""The on-board guidance object (C ``ff_guidance.h``): replans on its schedule from estimated
states and gives the clamped command at any time.

Frame LVLH_D in the paper's order [x, dx/dt, z, dz/dt, y, dy/dt] (m, m/s: **d/dt** velocities,
as a navigation filter gives them); commands (u_x, u_y, u_z) in LVLH_D [m/s^2]; times in seconds
since perigee.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np
import numpy.typing as npt

from ._cdata import (N6 as _N6, Scalar, choice as _choice, flag as _flag, index as _index, put as _put,
                     reals_view as _reals_view, scalar as _scalar)
from ._errors import (FfcoreError, check as _check, check_status, culprits as _culprits, error_for_status,
                      thrust_limits_culprit as _thrust_culprit)
from ._ffcore_cffi import ffi, lib
from .orbit import Orbit, _orbit_c
from .pmp import (MAX_SPACECRAFT, PMP_DEFAULT_STEPS, Avoidance, PmpAvoidReport, PmpPlan,
                  _DISCRETIZATIONS, _fill_avoidance, _masses, _mass_culprit, _states)

__all__ = ["GUIDANCE_MIN_STEPS", "has_guidance", "replan_due", "replan_steps", "GuidanceConfig", "Guidance"]

#: Fewest steps of a guidance replan (FF_GUIDANCE_MIN_STEPS).
GUIDANCE_MIN_STEPS: int = int(lib.FF_GUIDANCE_MIN_STEPS)


def has_guidance() -> bool:
    """True: the compiled core always has the guidance object of ff_guidance.h (kept for callers
    written when it was optional)."""
    return True


def replan_due(have_plan: bool, t_s: Scalar, next_replan_s: Scalar, t2_s: Scalar,
               min_replan_window_s: Scalar) -> bool:
    """The guidance's replan-due rule (C ``ff_guidance_replan_due``, the one copy of it): a replan
    is due at ``t_s`` [s] when no plan is stored, or when ``t_s >= next_replan_s``, and in both
    cases only while at least ``min_replan_window_s`` is left before ``t2_s``."""
    due = ffi.new("int *")
    named = (("t_s", t_s), ("next_replan_s", next_replan_s), ("t2_s", t2_s),
             ("min_replan_window_s", min_replan_window_s))
    values = [_scalar(v, k) for k, v in named]
    _check(lib.ff_guidance_replan_due(_flag(have_plan, "have_plan"), *values, due), None,
           tuple(zip((k for k, _ in named), values)))
    return bool(due[0])


def _replan_steps_culprits(theta1: float, theta2: float):
    """FF_ERR_OUT_OF_RANGE of ff_guidance_replan_steps: an end beyond FF_MAX_ABS_ANGLE_RAD (the
    larger one), else theta outside [theta1, theta2]."""
    def out_of_range() -> str:
        ends = (("theta1_rad", theta1), ("theta2_rad", theta2))
        big = max(ends, key=lambda nv: abs(nv[1]))
        return big[0] if abs(big[1]) > float(lib.FF_MAX_ABS_ANGLE_RAD) else "theta_rad"
    return _culprits(STEPS_RANGE="steps", ANGLE_ORDER="theta2_rad", OUT_OF_RANGE=out_of_range)


def replan_steps(steps: int, theta1_rad: Scalar, theta2_rad: Scalar, theta_rad: Scalar) -> int:
    """The step count of a replan starting at ``theta_rad`` (C ``ff_guidance_replan_steps``, the
    rule ff_guidance uses): ceil(steps (theta2 - theta) / (theta2 - theta1)) with no tolerance,
    limited to [GUIDANCE_MIN_STEPS, steps]."""
    out = ffi.new("int *")
    named = (("theta1_rad", theta1_rad), ("theta2_rad", theta2_rad), ("theta_rad", theta_rad))
    values = [_scalar(v, k) for k, v in named]
    _check(lib.ff_guidance_replan_steps(_index(steps, "steps", lib.FF_ERR_STEPS_RANGE), *values, out),
           None, tuple(zip((k for k, _ in named), values)), _replan_steps_culprits(values[0], values[1]))
    return int(out[0])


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
            _put(cfg.target_lvlhd_dt, targets)
            _put(cfg.mass_kg, masses)
        cfg.u_min_n = _scalar(config.u_min, "u_min")
        cfg.u_max_n = _scalar(config.u_max, "u_max")
        avoid_named, avoid_culprits = _fill_avoidance(ffi.addressof(cfg[0], "avoidance"), orbit,
                                                      config.avoidance)
        schedule = {}
        for name in ("replan_every", "final_replan_every", "final_window", "min_replan_window"):
            schedule[name] = _scalar(getattr(config, name), name)
            setattr(cfg, name + "_s", schedule[name])
        cfg.warm_start = _flag(config.warm_start, "warm_start")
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
            THRUST_LIMITS=_thrust_culprit(lo, hi),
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
    nbytes: int = int(ffi.sizeof("FfGuidance"))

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
        uc = _reals_view(self._guidance().u_clamped_lvlhd_mps2, 3 * n * n_sc)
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
