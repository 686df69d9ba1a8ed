"""Closed-loop guidance of a formation: the C planner/guidance against the truth simulation.

This is the closed loop of Dumitriu, Lima & Udrea (2005), section 3.5 and 4: at scheduled
instants the guidance replans from the navigation states (what
:meth:`ffcore.truth.TruthSim.measured_relative_states` returns) to the targets at t2; between
replans the command of the plan step that contains the current true anomaly is held (zero-order
hold) while the truth (:class:`ffcore.truth.TruthSim`, brahe, every perturbation) advances.

Who decides. Two guidance back ends run the same schedule and the same plans:

* ``"c"`` (the default): the on-board guidance object of ``ff_guidance.h`` through
  :class:`ffcore.core.Guidance` (``ff_guidance_step_lvlhd_dt``): the C code decides when to
  replan, what to plan and which command to apply; Python only moves data between it and the
  truth. It is handed the navigation estimate at every control cycle (a navigation filter's
  output) and reads it only when it replans. Its ~3.1 MB ``FfGuidance`` is allocated once per
  :func:`run`.
* ``"python"``: the same schedule written in Python around ``ff_pmp_plan`` /
  ``ff_pmp_plan_avoid`` (the C planner), kept only as the test oracle of the C object
  (tests/python/test_closedloop.py: same replan instants, bit-identical commands on gto with
  avoidance off and on). It measures only at its own replan instants.

Injection points. :func:`run` builds its truth and its C guidance object through
``truth_factory`` and ``guidance_factory`` (defaults ``TruthSim`` and ``core.Guidance``), each
called exactly once per run; ``ffcore.campaign`` passes subclasses that apply a run's
dispersions, so nothing module-level is swapped and runs in threads of one process do not
interfere.

With a navigation error the two back ends draw the noise at different cycles (every cycle vs
replans only), so their nav-error runs differ statistically, not in the mechanism; without
one the measurement is the truth and they agree bit for bit.

Schedule (both back ends, the C header's rule): replan instants are t1 + k replan_every before
t_f = t2 - final_window, then t_f + m final_replan_every before t2, minus those with less than
``min_replan_window`` (10 s) left. A replan at t plans over [theta(t), theta2] with
n = ceil(steps (theta2 - theta(t)) / (theta2 - theta1)) steps (at least 16): the step in true
anomaly stays that of the full-window plan. theta(t) is the nominal Keplerian anomaly of time t
(Kepler's equation on board; the truth's osculating anomaly differs by the perturbations, which
the replanning absorbs).

Truth steps (``dt``, default 10 s). The truth advances in steps of at most ``dt``, cut at the
replan instants so that every replan sees the state at its own instant; the command is the
clamped control of the plan step containing theta at the START of each truth step, held
constant in the chief's rotating LVLH frame for that truth step (TruthSim's convention). The
plan's steps are about 7 s long at the gto orbit's apogee (n = 2000 over 4 h), so with
dt = 10 s a truth step spans one or two plan steps and applies only the first one's command:
this sampling is what an on-board controller with a 10 s cycle does, and its error (the plan's
thrust changes slowly, about 1e-9 m/s^2 per step) is corrected at the next replan. A smaller dt
follows the plan more closely at a proportional cost in truth calls (docs/truth.md: the truth
costs about 0.04 s per simulated hour per spacecraft at 10 s steps). Measured on gto, no
avoidance, every perturbation: dt = 10 s gives final errors of 1-2e-5 m and 0.6-1e-6 m/s in
1.6 s; dt = 60 s gives 1.4-1.6e-5 m and 0.8-1e-6 m/s in 0.35 s (the last replans, 70 s apart
and 50 s before t2, absorb the sampling error; tests/python/test_closedloop.py).

The loop asks the truth for states only at the replans (and for the history of every truth-step
boundary at the end, ``TruthSim.boundary_states``); between replans the C guidance is handed its
last measurement, which it does not read (it reads states only when it replans), and the skipped
measurements' navigation noise is drawn all the same (``TruthSim.skip_measurement``). With the
truth's default ``stepping="segments"`` the truth then integrates only at the replans and every
<= 240 s instead of at every truth step (docs/truth.md, "Stepping"; ``truth_overrides=
{"stepping": "cycles"}`` gives the stop at every truth step).

Outputs (:class:`ClosedLoopResult`): histories at every truth-step boundary (time, true
relative states in LVLH with d/dt velocities, applied commands, pair distances), final
position/velocity errors of each spacecraft against its target, delta-v actually applied
(sum of |u| h), clamped fraction of the applied axis commands, the closest approach (pair,
time; refined between samples by cubic Hermite interpolation of the true positions and
velocities), the replan count, and the runtime.

Frames: "lvlh" is the GTO paper's (x along-track, y = -angular momentum, z nadir); states
``[x, y, z, vx, vy, vz]`` (m, m/s, d/dt in the rotating frame) unless said otherwise; the C
side's paper order [x, x', z, z', y, y'] is used only at the interface.
"""
from __future__ import annotations

import math
import os
import sys
import time as _time
from dataclasses import dataclass, field
from typing import Callable, List, Optional, Tuple

import numpy as np

from . import core
from . import scenario as _scn

__all__ = ["ClosedLoopResult", "run", "replan_instants", "guidance_config", "has_c_guidance", "has_c_avoidance",
           "DEFAULT_DT", "MIN_REPLAN_WINDOW", "GUIDANCE_MIN_STEPS"]

#: Default truth step [s] (see the module docstring for its effect).
DEFAULT_DT = 10.0
#: No replan with less than this left before t2 [s] (ff_guidance.h default).
MIN_REPLAN_WINDOW = 10.0
#: Fewest steps of a replan (FF_GUIDANCE_MIN_STEPS).
GUIDANCE_MIN_STEPS = core.GUIDANCE_MIN_STEPS


def has_c_guidance() -> bool:
    """True: the compiled extension always has the on-board guidance object (ff_guidance.h)."""
    return True


def has_c_avoidance() -> bool:
    """True: the compiled extension always has the collision-avoiding planner (ff_pmp_plan_avoid)."""
    return True


def replan_instants(t1: float, t2: float, replan_every: float, final_replan_every: float,
                    final_window: float, min_replan_window: float = MIN_REPLAN_WINDOW) -> np.ndarray:
    """The replan instants [s] of the schedule (module docstring; ff_guidance.h's rule)."""
    t_f = t2 - final_window
    coarse = t1 + replan_every * np.arange(int(math.ceil(max(t_f - t1, 0.0) / replan_every)) + 1)
    coarse = coarse[coarse < t_f]
    start = max(t_f, t1)
    fine = start + final_replan_every * np.arange(int(math.ceil((t2 - start) / final_replan_every)) + 1)
    fine = fine[fine < t2]
    out = np.union1d(coarse, fine)
    return out[out <= t2 - min_replan_window]


# ---------------------------------------------------------------------------------- guidance
class _PythonGuidance:
    """The schedule of ff_guidance.h in Python around ff_pmp_plan (see the module docstring)."""

    name = "python"
    needs_states_every_cycle = False  # measured only when its own schedule says a replan is due

    def __init__(self, orbit: core.Orbit, sc: _scn.Scenario, targets_paper_dt: np.ndarray,
                 avoidance: bool) -> None:
        g = sc.guidance
        self.avoider = (core.PmpAvoider(orbit, sc.avoidance.rho_min, sc.avoidance.weight)
                        if avoidance else None)
        self.orbit, self.sc = orbit, sc
        self.t1, self.t2 = sc.window.t1, sc.window.t2
        self.theta1, self.theta2 = sc.theta1, sc.theta2
        self.instants = replan_instants(self.t1, self.t2, g.replan_every, g.final_replan_every,
                                        g.final_window)
        self.targets = core.lvlh_dt_to_dtheta(orbit, self.theta2, targets_paper_dt)
        self.plan: Optional[core.PmpPlan] = None
        self.next_replan = float(self.instants[0]) if self.instants.size else self.t2
        self.replans = 0
        self.last_plan_info: dict = {}
        self.last_report: Optional[core.PmpAvoidReport] = None

    def replan_due(self, t: float) -> bool:
        return core.replan_due(self.plan is not None, t, self.next_replan, self.t2, MIN_REPLAN_WINDOW)

    def step(self, t: float, states_paper_dt: Optional[np.ndarray]) -> Tuple[np.ndarray, bool]:
        replanned = False
        if self.replan_due(t):
            self._replan(t, states_paper_dt)
            replanned = True
        return self.command(t), replanned

    def _replan(self, t: float, states_paper_dt: np.ndarray) -> None:
        g = self.sc.guidance
        theta = float(self.orbit.time_to_true(t))
        n = core.replan_steps(g.steps, self.theta1, self.theta2, theta)
        x0 = core.lvlh_dt_to_dtheta(self.orbit, theta, states_paper_dt)
        args = (theta, self.theta2, x0, self.targets, self.sc.masses, self.sc.thrust.u_min,
                self.sc.thrust.u_max)
        report = None
        if self.avoider is None:
            self.plan = core.pmp_plan(self.orbit, *args, steps=n, discretization=g.discretization,
                                      keep_trajectory=False)
        else:
            # ff_guidance's warm start: the previous plan's reference moved onto this grid
            prev = self.plan
            warm = prev is not None and theta >= prev.theta1 and n <= prev.steps
            resume = None
            if warm:
                self.avoider.resample(self.sc.n_spacecraft, prev.theta1, prev.steps, theta, n,
                                      self.theta2)
                # ff_gd_replan_avoidance: "auto" resumes at the last plan's weight if it is higher
                last = self.last_report.delta0_used
                resume = last if last > self.avoider.delta0 else None
            self.plan, report = self.avoider.plan(*args, steps=n, discretization=g.discretization,
                                                  keep_trajectory=False, warm_start=warm,
                                                  auto_start=resume)
            self.last_report = report
        self.replans += 1
        later = self.instants[self.instants > t]
        self.next_replan = float(later[0]) if later.size else self.t2
        self.last_plan_info = _plan_info(n, self.plan.cost, report, warm if self.avoider is not None else None)

    def command(self, t: float) -> np.ndarray:
        if t >= self.t2:
            return np.zeros((self.sc.n_spacecraft, 3))
        return self.plan.command(float(self.orbit.time_to_true(t)))


def guidance_config(sc: _scn.Scenario, avoidance: bool) -> core.GuidanceConfig:
    """The :class:`ffcore.core.GuidanceConfig` of scenario ``sc`` (targets in LVLH_D paper order,
    d/dt; the scenario's avoidance block when ``avoidance``)."""
    g = sc.guidance
    av = None
    if avoidance:
        av = core.Avoidance(sc.avoidance.rho_min, sc.avoidance.weight)
    return core.GuidanceConfig(
        t1=sc.window.t1, t2=sc.window.t2,
        targets_lvlh_dt=core.lvlh_xyz_to_paper_order(sc.final_states("lvlh")), masses=sc.masses,
        steps=g.steps, discretization=g.discretization, u_min=sc.thrust.u_min, u_max=sc.thrust.u_max,
        avoidance=av, replan_every=g.replan_every, final_replan_every=g.final_replan_every,
        final_window=g.final_window, min_replan_window=MIN_REPLAN_WINDOW)


def _plan_info(steps: int, cost: float, report, warm) -> dict:
    """What a replan reports (ClosedLoopResult.plan_info): steps, energy cost, and with avoidance
    the report's closest approach, convergence, iterations and auto_reached (None without a
    report) and whether the replan was warm-started (None without avoidance)."""
    return {"steps": steps, "cost": cost,
            "closest": None if report is None else report.closest,
            "converged": None if report is None else report.converged,
            "iterations": None if report is None else report.iterations,
            "auto_reached": None if report is None else report.auto_reached,
            "warm": None if warm is None else bool(warm)}


class _CGuidance:
    """The on-board guidance object of ff_guidance.h through :class:`ffcore.core.Guidance`: the C
    code decides when to replan and what to command. It is given the navigation estimate at every
    cycle (``needs_states_every_cycle``), as a navigation filter would, and reads it only when
    it replans. The ~3.1 MB C object is allocated once per run, here."""

    name = "c"
    needs_states_every_cycle = True

    def __init__(self, orbit: core.Orbit, sc: _scn.Scenario, targets_paper_dt: np.ndarray,
                 avoidance: bool, factory: Optional[Callable] = None) -> None:
        make = core.Guidance if factory is None else factory
        self.guidance = make(orbit, guidance_config(sc, avoidance))
        self.avoidance = avoidance
        self.last_plan_info: dict = {}

    @property
    def replans(self) -> int:
        return self.guidance.replans

    def replan_due(self, t: float) -> bool:
        """Whether :meth:`step` at t replans (ff_guidance_step_lvlhd_dt's rule), so reads the
        states it is handed."""
        g = self.guidance
        return core.replan_due(g.have_plan, t, g.next_replan, g.t2, g.min_replan_window)

    @property
    def next_replan(self) -> float:
        return self.guidance.next_replan

    def step(self, t: float, states_paper_dt: np.ndarray) -> Tuple[np.ndarray, bool]:
        cmd, replanned = self.guidance.step(t, states_paper_dt)
        if replanned:
            self.last_plan_info = _plan_info(self.guidance.plan_steps, self.guidance.plan_cost,
                                             self.guidance.report,
                                             self.guidance.last_replan_warm if self.avoidance else None)
        return cmd, replanned


# ---------------------------------------------------------------------------------- results
@dataclass
class ClosedLoopResult:
    """What :func:`run` returns. Arrays: K samples (truth-step boundaries, t1 .. t2), N spacecraft.

    Attributes:
        names: spacecraft names.
        time: (K,) [s since perigee].
        states: (K, N, 6) true relative states, LVLH, [x, y, z, vx, vy, vz] (m, m/s, d/dt).
        commands: (K-1, N, 3) applied accelerations on [time[k], time[k+1]), LVLH [m/s^2].
        targets: (N, 6) target states at t2 (same frame and order as ``states``).
        target_history: (K, N, 6) the targets' free linear motion (the final formation's
            relative orbit through the targets, ff_lvlh_stm) at each sample.
        final_position_error, final_velocity_error: (N,) |r(t2) - r_target| [m],
            |v(t2) - v_target| [m/s].
        delta_v: (N,) sum |u| h applied [m/s].
        clamped_fraction: (N,) time-weighted fraction of the applied axis commands changed
            by eq. (9) (exactly 0 from the dead band or +-u_max/m from saturation).
        min_distance, min_distance_pair, min_distance_time: closest approach [m], the pair
            (names), its time [s].
        distances: (K, P) pair distances [m], pairs in ``pairs`` order.
        pairs: list of (i, j), i < j.
        replans, replan_times: count and instants [s].
        guidance: ``"c"`` or ``"python"``; avoidance: whether the plans avoided collisions.
        dt: truth step [s]; runtime_s: wall time of the loop [s].
        micrometeoroid_hits: number of hits applied by the truth.
    """

    names: List[str]
    time: np.ndarray
    states: np.ndarray
    commands: np.ndarray
    targets: np.ndarray
    target_history: np.ndarray
    final_position_error: np.ndarray
    final_velocity_error: np.ndarray
    delta_v: np.ndarray
    clamped_fraction: np.ndarray
    min_distance: float
    min_distance_pair: Tuple[str, str]
    min_distance_time: float
    distances: np.ndarray
    pairs: List[Tuple[int, int]]
    replans: int
    replan_times: List[float]
    guidance: str
    avoidance: bool
    dt: float
    runtime_s: float
    micrometeoroid_hits: int
    plan_info: List[dict] = field(default_factory=list)

    @property
    def unconverged_avoidance_replans(self) -> int:
        """Replans whose avoidance iteration did not converge (0 with avoidance off): their
        plans still meet the targets but may not keep rho_min (ff_pmp_plan_avoid's report)."""
        if not self.avoidance:
            return 0
        return sum(1 for p in self.plan_info if p.get("converged") is False)

    def summary(self) -> dict:
        """The JSON object of ``ffcore gc --json`` (issue 3), plus run information."""
        return {
            "spacecraft": [{"name": n, "final_position_error": float(p), "final_velocity_error": float(v),
                            "delta_v": float(d), "clamped_fraction": float(c)}
                           for n, p, v, d, c in zip(self.names, self.final_position_error,
                                                    self.final_velocity_error, self.delta_v,
                                                    self.clamped_fraction)],
            "min_distance": float(self.min_distance),
            "min_distance_pair": list(self.min_distance_pair),
            "min_distance_time": float(self.min_distance_time),
            "replans": int(self.replans),
            "avoidance": bool(self.avoidance),
            "unconverged_avoidance_replans": int(self.unconverged_avoidance_replans),
            "guidance": self.guidance,
            "dt": float(self.dt),
            "runtime_s": float(self.runtime_s),
        }


def _closest_approach(time: np.ndarray, states: np.ndarray, pairs):
    """Closest approach over the samples, refined on the two intervals around the sampled
    minimum of each pair by cubic Hermite interpolation of the relative position (positions and
    d/dt velocities at both ends; rotating frame, so exact for cubic motion)."""
    best = (math.inf, pairs[0] if pairs else (0, 0), float(time[0]))
    for (i, j) in pairs:
        rel = states[:, j, :] - states[:, i, :]
        d = np.linalg.norm(rel[:, :3], axis=1)
        k = int(np.argmin(d))
        cand = [(float(d[k]), float(time[k]))]
        for a in (k - 1, k):
            if a < 0 or a + 1 >= len(time):
                continue
            h = time[a + 1] - time[a]
            s = np.linspace(0.0, 1.0, 201)[:, None]
            h00, h10 = 2 * s ** 3 - 3 * s ** 2 + 1, s ** 3 - 2 * s ** 2 + s
            h01, h11 = -2 * s ** 3 + 3 * s ** 2, s ** 3 - s ** 2
            p = (h00 * rel[a, :3] + h10 * h * rel[a, 3:] + h01 * rel[a + 1, :3] + h11 * h * rel[a + 1, 3:])
            dd = np.linalg.norm(p, axis=1)
            m = int(np.argmin(dd))
            cand.append((float(dd[m]), float(time[a] + s[m, 0] * h)))
        dmin, tmin = min(cand)
        if dmin < best[0]:
            best = (dmin, (i, j), tmin)
    return best


class _Progress:
    """tqdm on stderr when it is installed, else a simple one-line bar (no new dependency)."""

    def __init__(self, total: float, enabled: bool, desc: str = "gc") -> None:
        self.enabled, self.total, self.done, self._bar = enabled, total, 0.0, None
        self._last = -1
        if not enabled:
            return
        try:
            from tqdm import tqdm  # optional
            self._bar = tqdm(total=round(total), desc=desc, unit="s", file=sys.stderr, leave=False)
        except ImportError:
            self._bar = None
        self.desc = desc

    def update(self, amount: float, note: str = "") -> None:
        if not self.enabled:
            return
        self.done += amount
        if self._bar is not None:
            self._bar.update(round(self.done) - self._bar.n)
            if note:
                self._bar.set_postfix_str(note, refresh=False)
            return
        pct = int(100.0 * self.done / self.total) if self.total > 0 else 100
        tty = sys.stderr.isatty()
        if not tty:
            pct = 10 * (pct // 10)  # a log, not a terminal: one line per 10 %
        if pct != self._last:
            self._last = pct
            filled = pct // 4
            sys.stderr.write("%s%s [%s%s] %3d%% %s%s" % ("\r" if tty else "", self.desc, "#" * filled,
                                                         "." * (25 - filled), pct, note, "" if tty else "\n"))
            sys.stderr.flush()

    def close(self) -> None:
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.close()
        elif sys.stderr.isatty():
            sys.stderr.write("\r" + " " * 60 + "\r")
            sys.stderr.flush()


# ---------------------------------------------------------------------------------- the loop
def run(sc: _scn.Scenario, dt: float = DEFAULT_DT, avoidance: Optional[bool] = None,
        guidance: Optional[str] = None, progress: bool = False, window: Optional[Tuple[float, float]] = None,
        truth_overrides: Optional[dict] = None,
        callback: Optional[Callable[[float], None]] = None,
        truth_factory: Optional[Callable] = None,
        guidance_factory: Optional[Callable] = None) -> ClosedLoopResult:
    """Run the closed loop of scenario ``sc``.

    Args:
        sc: the scenario (``ffcore.scenario.load`` / ``gto()``).
        dt: largest truth step [s] (module docstring).
        avoidance: None = as the scenario says; False = off; True = on (ValueError if the
            scenario has no ``avoidance`` block).
        guidance: ``"c"`` (the on-board object, the default) or ``"python"``.
        progress: progress bar on stderr.
        window: (t1, t2) overriding the scenario's (for cheaper test variants): the scenario's
            initial states are then taken at the new t1 and its targets at the new t2 (a
            different, still valid problem).
        truth_overrides: extra :class:`ffcore.truth.TruthOptions` fields (e.g. sigmas).
        callback: called with the time after every truth step.
        truth_factory: builds the truth, called exactly once with
            :class:`ffcore.truth.TruthSim`'s arguments ``(orbit, masses, initial_states, t0=,
            frame="lvlh", options=, seed=, mu=)``; default ``TruthSim``. It must return an object
            with ``TruthSim``'s interface (a subclass, typically: ``ffcore.campaign`` uses one to
            apply the true masses, the thruster errors and its navigation noise).
        guidance_factory: builds the C guidance object (``guidance="c"`` only), called exactly
            once as ``guidance_factory(orbit, config)`` with a :class:`ffcore.core.Orbit` and the
            :class:`ffcore.core.GuidanceConfig` of :func:`guidance_config`; default
            ``core.Guidance`` (``ffcore.campaign`` passes a subclass that jitters the replans).

    Returns:
        :class:`ClosedLoopResult`.
    """
    setup = _build(sc, dt, avoidance, guidance, window, truth_overrides, truth_factory, guidance_factory)
    history = _loop(setup, progress, callback)
    return _summarize(setup, history)


@dataclass
class _Setup:
    """What :func:`_build` makes for one run: the scenario actually flown, its orbit, the
    guidance back end, the truth and the quantities the loop and the summary need."""

    sc: _scn.Scenario
    dt: float
    avoidance: bool
    orbit: core.Orbit
    guidance: object  # _CGuidance or _PythonGuidance
    sim: object  # TruthSim (or the truth_factory's object)
    noisy: bool  # the truth has a navigation error: measure it, not the sampled truth
    targets_xyz: np.ndarray  # (N, 6) LVLH [x, y, z, vx, vy, vz], d/dt
    targets_paper: np.ndarray  # the same in paper order
    t_wall: float  # perf_counter() before the truth was built (start of runtime_s)


@dataclass
class _History:
    """What :func:`_loop` records at every truth-step boundary."""

    times: List[float]
    states: List[np.ndarray]
    commands: List[np.ndarray]
    replan_times: List[float]
    plan_info: List[dict]
    clamped_time: np.ndarray  # (N,) time-weighted count of axis commands at 0 or +-u_max/m [s]
    runtime_s: float


def _build(sc: _scn.Scenario, dt: float, avoidance: Optional[bool], guidance: Optional[str],
           window: Optional[Tuple[float, float]], truth_overrides: Optional[dict],
           truth_factory: Optional[Callable], guidance_factory: Optional[Callable]) -> _Setup:
    """Check the arguments of :func:`run` and build its guidance back end and truth."""
    from .truth import TruthSim

    if not dt > 0.0:
        raise ValueError("dt must be > 0, got %r" % (dt,))
    if window is not None:
        from dataclasses import replace
        sc = replace(sc, window=_scn.Window(float(window[0]), float(window[1])))
    want_avoid = sc.avoidance is not None if avoidance is None else bool(avoidance)
    if want_avoid and sc.avoidance is None:
        raise ValueError("avoidance requested but the scenario has no 'avoidance' block")
    if guidance is None:
        guidance = "c"
    if guidance not in ("c", "python"):
        raise ValueError("guidance must be 'c' or 'python', got %r" % (guidance,))
    if guidance_factory is not None and guidance != "c":
        raise ValueError("guidance_factory builds the C guidance object: only with guidance='c'")

    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    targets_xyz = sc.final_states("lvlh")
    targets_paper = core.lvlh_xyz_to_paper_order(targets_xyz)
    if guidance == "c":
        g = _CGuidance(orbit, sc, targets_paper, want_avoid, guidance_factory)
    else:
        g = _PythonGuidance(orbit, sc, targets_paper, want_avoid)
    opts = sc.truth_options(**(truth_overrides or {}))
    t_wall = _time.perf_counter()
    make_truth = TruthSim if truth_factory is None else truth_factory
    sim = make_truth(sc.orbit, sc.masses, sc.initial_states("lvlh"), t0=sc.window.t1, frame="lvlh",
                     options=opts, seed=sc.truth.seed, mu=sc.mu)
    return _Setup(sc=sc, dt=dt, avoidance=want_avoid, orbit=orbit, guidance=g, sim=sim,
                  noisy=opts.position_sigma > 0.0 or opts.velocity_sigma > 0.0, targets_xyz=targets_xyz,
                  targets_paper=targets_paper, t_wall=t_wall)


def _loop(setup: _Setup, progress: bool, callback: Optional[Callable[[float], None]]) -> _History:
    """Fly the closed loop from t1 to t2 in truth steps of at most dt, cut at the replan
    instants (module docstring), recording the samples, commands and replans."""
    sc, g, sim, dt = setup.sc, setup.guidance, setup.sim, setup.dt
    t1, t2 = sc.window.t1, sc.window.t2
    sim.record_boundary_states()
    meas = None
    cmds: List[np.ndarray] = []
    replan_times: List[float] = []
    plan_info: List[dict] = []
    bar = _Progress(t2 - t1, progress)
    t = t1
    eps = 1e-6
    u_max_acc = sc.thrust.u_max / sc.masses
    u_lim = u_max_acc[:, None]
    u_tol = 1e-12 * np.abs(u_lim)
    clamped_time = np.zeros(sc.n_spacecraft)
    try:
        while t < t2 - eps:
            if g.replan_due(t):
                meas = core.lvlh_xyz_to_paper_order(sim.measured_relative_states("lvlh") if setup.noisy
                                                    else sim.relative_states("lvlh"))
            elif g.needs_states_every_cycle and setup.noisy:
                sim.skip_measurement()  # the same noise draws as a measurement at every cycle
            # a guidance handed states every cycle reads them only when it replans: between
            # replans it gets the last measurement, so the truth is not asked for a state
            cmd, replanned = g.step(t, meas)
            if replanned:
                replan_times.append(t)
                plan_info.append(dict(g.last_plan_info, t=t))
            t_next = min(t + dt, t2)
            nxt = g.next_replan
            if t < nxt < t_next - eps:
                t_next = nxt
            h = t_next - t
            sim.propagate(h, cmd, "lvlh")
            cmds.append(cmd)
            # np.isclose(|cmd|, u_max/m, rtol=1e-12, atol=0) for finite commands (the truth refuses
            # others), written out: the same comparison |a - b| <= rtol |b| at a tenth of the cost
            acmd = np.abs(cmd)
            at_limit = (cmd == 0.0) | (np.abs(acmd - u_lim) <= u_tol)
            clamped_time += h * at_limit.sum(axis=1) / 3.0
            t = t_next
            bar.update(h, "replans %d" % g.replans)
            if callback is not None:
                callback(t)
    finally:
        bar.close()
    times, states = sim.boundary_states("lvlh")
    return _History(times=list(times), states=list(states), commands=cmds, replan_times=replan_times, plan_info=plan_info,
                    clamped_time=clamped_time, runtime_s=_time.perf_counter() - setup.t_wall)


def _target_history(orbit: core.Orbit, theta2: float, targets_paper: np.ndarray, time: np.ndarray) -> np.ndarray:
    """(K, N, 6) the free linear motion of the final formation through the targets at theta2
    (ff_lvlh_stm), LVLH [x, y, z, vx, vy, vz] d/dt, at the sample times."""
    b = core.lvlh_dt_to_dtheta(orbit, theta2, targets_paper)
    thetas = orbit.time_to_true(time)
    hist = np.empty((len(time),) + targets_paper.shape)
    for k, th in enumerate(thetas):
        phi = core.lvlh_stm(orbit, th, theta2)
        hist[k] = core.lvlh_paper_order_to_xyz(core.lvlh_dtheta_to_dt(orbit, th, b @ phi.T))
    return hist


def _summarize(setup: _Setup, history: _History) -> ClosedLoopResult:
    """The :class:`ClosedLoopResult` of a flown loop: final errors, delta-v, clamped fraction,
    pair distances and the closest approach, the targets' history."""
    sc = setup.sc
    t1, t2 = sc.window.t1, sc.window.t2
    n_sc = sc.n_spacecraft
    time_arr = np.array(history.times)
    st = np.array(history.states)
    cm = np.array(history.commands)
    hs = np.diff(time_arr)
    delta_v = np.sum(np.linalg.norm(cm, axis=2) * hs[:, None], axis=0)
    err = st[-1] - setup.targets_xyz
    pairs = [(i, j) for i in range(n_sc) for j in range(i + 1, n_sc)]
    dist = (np.array([np.linalg.norm(st[:, j, :3] - st[:, i, :3], axis=1) for i, j in pairs]).T
            if pairs else np.zeros((len(time_arr), 0)))
    if pairs:
        dmin, (pi, pj), tmin = _closest_approach(time_arr, st, pairs)
        pair_names = (sc.spacecraft[pi].name, sc.spacecraft[pj].name)
    else:
        dmin, pair_names, tmin = math.inf, ("", ""), t1
    hist = _target_history(setup.orbit, sc.theta2, setup.targets_paper, time_arr)
    return ClosedLoopResult(
        names=[s.name for s in sc.spacecraft], time=time_arr, states=st, commands=cm,
        targets=setup.targets_xyz, target_history=hist,
        final_position_error=np.linalg.norm(err[:, :3], axis=1),
        final_velocity_error=np.linalg.norm(err[:, 3:], axis=1),
        delta_v=delta_v, clamped_fraction=history.clamped_time / (t2 - t1),
        min_distance=dmin, min_distance_pair=pair_names, min_distance_time=tmin,
        distances=dist, pairs=pairs, replans=setup.guidance.replans, replan_times=history.replan_times,
        guidance=setup.guidance.name, avoidance=setup.avoidance, dt=float(setup.dt), runtime_s=history.runtime_s,
        micrometeoroid_hits=len(setup.sim.micrometeoroid_log), plan_info=history.plan_info)


# ---------------------------------------------------------------------------------- figures
def write_gc_plots(plots_dir: str, sc, result, prefix: str = "gc") -> List[str]:
    """The closed-loop figures (paper's Figs. 2-4 and the final-error history) into plots_dir."""
    from . import frames, plots

    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    thetas = orbit.time_to_true(result.time)
    inc, raan, argp = (math.radians(sc.orbit.inc_deg), math.radians(sc.orbit.raan_deg),
                       math.radians(sc.orbit.argp_deg))
    rot = np.array([frames.lvlh_rotation_eci(raan, inc, argp, th) for th in thetas])  # (K, 3, 3)
    pos_ipq = np.einsum("kab,knb->kna", rot, result.states[:, :, :3])
    tgt_ipq = result.targets[:, :3] @ rot[-1].T
    out = [plots.plot_gc_trajectories_xy(os.path.join(plots_dir, prefix + "_fig2_trajectories_xy.png"),
                                         pos_ipq, result.names, tgt_ipq)]
    labels = ["%s-%s" % (result.names[i], result.names[j]) for i, j in result.pairs]
    rho_min = sc.avoidance.rho_min if sc.avoidance is not None else None
    if result.pairs:
        out.append(plots.plot_gc_distances(
            os.path.join(plots_dir, prefix + "_fig3_distances.png"), result.time, result.distances, labels,
            rho_min, "Inter-spacecraft distances (avoidance %s)" % ("on" if result.avoidance else "off")))
    k = 1 if len(result.names) > 1 else 0  # SC2, as in the paper's Fig. 4
    u_ipq = np.einsum("kab,kb->ka", rot[:-1], result.commands[:, k, :])
    out.append(plots.plot_gc_controls(
        os.path.join(plots_dir, prefix + "_fig4_controls_%s.png" % result.names[k]), result.time, u_ipq,
        ("u_x IPQ [m/s^2]", "u_y IPQ [m/s^2]", "u_z IPQ [m/s^2]"),
        "%s applied control accelerations (IPQ axes)" % result.names[k]))
    err = result.states - result.target_history
    out.append(plots.plot_gc_error_history(
        os.path.join(plots_dir, prefix + "_final_error_history.png"), result.time,
        np.linalg.norm(err[:, :, :3], axis=2), np.linalg.norm(err[:, :, 3:], axis=2), result.names))
    return out
