"""One run of a Monte Carlo campaign (:mod:`ffcore.campaign`, whose docstring is the design):
what is dispersed (:class:`Dispersions`, the scenario file's ``"dispersions"`` block), the
draws of run k of a campaign with seed S (:func:`draw`, from ``SeedSequence(S, spawn_key=(k,
c))`` alone), and the run itself (:func:`run_one`): ``closedloop.run`` with subclasses of
``TruthSim`` and ``core.Guidance`` that apply the draws, checked to have been built once each,
giving one table row per spacecraft (:data:`COLUMNS`).
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import time as _time
from dataclasses import dataclass
from pathlib import Path
from typing import List, Optional, Tuple

import numpy as np

from . import scenario as _scn

__all__ = ["CampaignError", "Dispersions", "DEFAULT_DISPERSIONS", "Draw", "STREAMS", "CLIP_SIGMAS", "CampaignSpec",
           "COLUMNS", "parse_dispersions", "check_jitter", "load_campaign", "draw", "dispersed_scenario", "run_one",
           "replay"]

#: Stream numbers c of SeedSequence(seed, spawn_key=(run, c)), one per dispersion.
STREAMS = {"initial": 0, "navigation": 1, "thrust": 2, "mass": 3, "perturbation": 4, "jitter": 5}
CLIP_SIGMAS = 3.0

class CampaignError(Exception):
    """Bad campaign input: one message; the CLI prints it and exits with status 2.
    ``argument`` names the option or field (e.g. ``--scheduler``, ``dispersions.mass_sigma``)."""

    def __init__(self, argument: str, message: str) -> None:
        super().__init__("%s: %s" % (argument, message))
        self.argument = argument


# =========================================================================== dispersions
@dataclass(frozen=True)
class Dispersions:
    """1-sigma dispersions of a campaign (SI; see the module docstring for how each is applied).

    Attributes:
        initial_position_sigma: (3,) per-axis sigma of the initial position offset [m], axes of
            the scenario's frame.
        initial_velocity_sigma: (3,) same for the initial velocity (d/dt) [m/s].
        navigation_position_sigma, navigation_velocity_sigma: white navigation noise per
            component and measurement [m], [m/s].
        thrust_scale_sigma: per-axis thrust magnitude scale factor sigma [-] (< 1/3).
        thrust_misalignment_sigma_deg: sigma of each component of the misalignment rotation
            vector [deg] (<= 10).
        mass_sigma: relative sigma of the true mass [-] (< 1/3).
        perturbation_seed: draw the truth's random seed per run (else the scenario's).
        replan_jitter_sigma: sigma of the replan instants' jitter [s].
    """

    initial_position_sigma: Tuple[float, float, float] = (10.0, 10.0, 10.0)
    initial_velocity_sigma: Tuple[float, float, float] = (1e-3, 1e-3, 1e-3)
    navigation_position_sigma: float = 1e-3
    navigation_velocity_sigma: float = 1e-6
    thrust_scale_sigma: float = 0.01
    thrust_misalignment_sigma_deg: float = 0.5
    mass_sigma: float = 0.01
    perturbation_seed: bool = True
    replan_jitter_sigma: float = 1.0

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        d["initial_position_sigma"] = list(self.initial_position_sigma)
        d["initial_velocity_sigma"] = list(self.initial_velocity_sigma)
        return d

    @classmethod
    def none(cls) -> "Dispersions":
        """Nothing dispersed (every run is the nominal closed loop, same truth seed)."""
        return cls((0.0,) * 3, (0.0,) * 3, 0.0, 0.0, 0.0, 0.0, 0.0, False, 0.0)


DEFAULT_DISPERSIONS = Dispersions()
_DISP_FIELDS = tuple(f.name for f in dataclasses.fields(Dispersions))


def _sigma3(v, where) -> Tuple[float, float, float]:
    if isinstance(v, tuple):
        v = list(v)
    if isinstance(v, list):
        if len(v) != 3:
            raise _scn.ScenarioError(where, "expected a number or a list of 3 numbers (per axis), got %d" % len(v))
        return tuple(_scn._number(c, "%s[%d]" % (where, k), ge=0.0) for k, c in enumerate(v))
    x = _scn._number(v, where, ge=0.0)
    return (x, x, x)


def parse_dispersions(block, sc: Optional[_scn.Scenario] = None) -> Dispersions:
    """Validate a ``"dispersions"`` block (a dict, or None for the defaults) and return
    :class:`Dispersions`; any subset of the keys may be given, the rest take the defaults.
    ``sc`` (optional) checks the replan jitter against the scenario's schedule. Raises
    :class:`ffcore.scenario.ScenarioError` naming the field (``dispersions.<key>``)."""
    if block is None:
        return DEFAULT_DISPERSIONS
    d = _scn._obj(block, "dispersions")
    _scn._no_unknown(d, _DISP_FIELDS, "dispersions")
    D0 = DEFAULT_DISPERSIONS
    p = "dispersions."
    g = lambda k: d.get(k, getattr(D0, k))  # noqa: E731
    out = Dispersions(
        initial_position_sigma=_sigma3(g("initial_position_sigma"), p + "initial_position_sigma"),
        initial_velocity_sigma=_sigma3(g("initial_velocity_sigma"), p + "initial_velocity_sigma"),
        navigation_position_sigma=_scn._number(g("navigation_position_sigma"), p + "navigation_position_sigma", ge=0.0),
        navigation_velocity_sigma=_scn._number(g("navigation_velocity_sigma"), p + "navigation_velocity_sigma", ge=0.0),
        thrust_scale_sigma=_scn._number(g("thrust_scale_sigma"), p + "thrust_scale_sigma", ge=0.0, lt=1.0 / 3.0),
        thrust_misalignment_sigma_deg=_scn._number(g("thrust_misalignment_sigma_deg"),
                                                   p + "thrust_misalignment_sigma_deg", ge=0.0, le=10.0),
        mass_sigma=_scn._number(g("mass_sigma"), p + "mass_sigma", ge=0.0, lt=1.0 / 3.0),
        perturbation_seed=_scn._boolean(g("perturbation_seed"), p + "perturbation_seed"),
        replan_jitter_sigma=_scn._number(g("replan_jitter_sigma"), p + "replan_jitter_sigma", ge=0.0),
    )
    if sc is not None:
        check_jitter(out, sc)
    return out


def check_jitter(disp: Dispersions, sc: _scn.Scenario) -> None:
    """3 sigma of the replan jitter must stay below 0.45 x the shorter replan period."""
    g = sc.guidance
    limit = 0.45 * min(g.replan_every, g.final_replan_every)
    if CLIP_SIGMAS * disp.replan_jitter_sigma >= limit:
        raise _scn.ScenarioError("dispersions.replan_jitter_sigma",
                                 "3 sigma = %g s must be < 0.45 x the shorter replan period = %g s"
                                 % (CLIP_SIGMAS * disp.replan_jitter_sigma, limit))


def load_campaign(source, dispersions_file: Optional[str] = None) -> Tuple[_scn.Scenario, Dispersions]:
    """(scenario, dispersions) of a built-in name or a JSON scenario file whose optional
    ``"dispersions"`` block is parsed here (the rest goes to :func:`ffcore.scenario.from_dict`).
    ``dispersions_file``: a JSON file holding the block (``{"dispersions": {...}}`` or the
    block itself), overriding the scenario file's. Raises ScenarioError naming the field."""
    s = str(source)
    block = None
    if s in _scn.BUILTIN:
        sc = _scn.builtin(s)
    else:
        try:
            text = Path(s).read_text()
        except OSError as exc:
            raise _scn.ScenarioError("(file)", "cannot read %r: %s" % (s, exc.strerror or exc)) from None
        except UnicodeDecodeError:
            raise _scn.ScenarioError("(file)", "%r is not UTF-8 text" % s) from None
        try:
            d = json.loads(text)
        except json.JSONDecodeError as exc:
            raise _scn.ScenarioError("(file)", "not valid JSON: %s at line %d column %d"
                                     % (exc.msg, exc.lineno, exc.colno)) from None
        if isinstance(d, dict) and "dispersions" in d:
            d = dict(d)
            block = d.pop("dispersions")
        sc = _scn.from_dict(d)
    if dispersions_file is not None:
        try:
            dd = json.loads(Path(dispersions_file).read_text())
        except OSError as exc:
            raise _scn.ScenarioError("(dispersions file)", "cannot read %r: %s"
                                     % (dispersions_file, exc.strerror or exc)) from None
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise _scn.ScenarioError("(dispersions file)", "not valid JSON: %s" % exc) from None
        block = dd["dispersions"] if isinstance(dd, dict) and set(dd) == {"dispersions"} else dd
    return sc, parse_dispersions(block, sc)


# =========================================================================== draws
def _ss(seed: int, run: int, stream: str) -> np.random.SeedSequence:
    return np.random.SeedSequence(int(seed), spawn_key=(int(run), STREAMS[stream]))


def _rotation(rv: np.ndarray) -> np.ndarray:
    """Rotation matrix of rotation vector rv [rad] (Rodrigues)."""
    th = float(np.linalg.norm(rv))
    if th == 0.0:
        return np.eye(3)
    k = rv / th
    K = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(th) * K + (1.0 - math.cos(th)) * (K @ K)


def _clipped_normal(rng, size, sigma):
    return np.clip(rng.normal(size=size), -CLIP_SIGMAS, CLIP_SIGMAS) * sigma


@dataclass
class Draw:
    """The random draws of one run (all derived from (seed, run) by :func:`draw`).

    ``initial_offset`` (N, 6) scenario frame [m, m/s]; ``thrust_scale`` (N, 3) [-];
    ``misalignment`` (N, 3) rotation vectors [rad] (LVLH axes); ``mass_true`` (N,) [kg];
    ``truth_seed``; ``thrust_matrix`` (N, 3, 3) = (m_nom / m_true) R diag(scale), the map from
    the guidance's LVLH command to the acceleration the truth applies; ``navigation_ss`` and
    ``jitter_ss``: the SeedSequences of the two per-measurement / per-replan streams."""

    seed: int
    run: int
    initial_offset: np.ndarray
    thrust_scale: np.ndarray
    misalignment: np.ndarray
    mass_nominal: np.ndarray
    mass_true: np.ndarray
    truth_seed: int
    thrust_matrix: np.ndarray
    navigation_ss: np.random.SeedSequence
    jitter_ss: np.random.SeedSequence


def draw(sc: _scn.Scenario, disp: Dispersions, seed: int, run: int) -> Draw:
    """The draws of run ``run`` of a campaign with seed ``seed`` (module docstring). A zero
    sigma gives exactly the nominal value (offset 0, scale 1, no rotation, nominal mass)."""
    n = sc.n_spacecraft
    rng = np.random.default_rng(_ss(seed, run, "initial"))
    sig = np.array(list(disp.initial_position_sigma) + list(disp.initial_velocity_sigma))
    offset = rng.normal(size=(n, 6)) * sig
    rng = np.random.default_rng(_ss(seed, run, "thrust"))
    scale = 1.0 + _clipped_normal(rng, (n, 3), disp.thrust_scale_sigma)
    mis = _clipped_normal(rng, (n, 3), math.radians(disp.thrust_misalignment_sigma_deg))
    rng = np.random.default_rng(_ss(seed, run, "mass"))
    m_nom = sc.masses.astype(float)
    m_true = m_nom * (1.0 + _clipped_normal(rng, n, disp.mass_sigma))
    if disp.perturbation_seed:
        truth_seed = int(_ss(seed, run, "perturbation").generate_state(1, np.uint32)[0])
    else:
        truth_seed = int(sc.truth.seed)
    M = np.array([(m_nom[i] / m_true[i]) * (_rotation(mis[i]) @ np.diag(scale[i])) for i in range(n)])
    return Draw(int(seed), int(run), offset, scale, mis, m_nom, m_true, truth_seed, M,
                _ss(seed, run, "navigation"), _ss(seed, run, "jitter"))


def dispersed_scenario(sc: _scn.Scenario, disp: Dispersions, d: Draw) -> _scn.Scenario:
    """The scenario of one run: initial states offset, navigation sigmas and truth seed set
    (the thrust, mass and jitter dispersions are applied by :func:`run_one`'s subclasses)."""
    scs = tuple(dataclasses.replace(s, initial=tuple(float(v) for v in np.asarray(s.initial) + d.initial_offset[i]))
                for i, s in enumerate(sc.spacecraft))
    return dataclasses.replace(
        sc, spacecraft=scs, truth=dataclasses.replace(sc.truth, seed=d.truth_seed),
        navigation=_scn.Navigation(disp.navigation_position_sigma, disp.navigation_velocity_sigma))


# =========================================================================== one run
def _truth_class(base, d: Draw, disp: Dispersions, probe: dict):
    """A TruthSim subclass applying the mass, thrust and navigation dispersions of draw d."""
    from . import frames as _fr

    class DispersedTruthSim(base):
        def __init__(self, orbit, masses, initial_states, *args, **kwargs):
            probe["truth_instances"] += 1
            probe["nominal_masses"] = np.array(masses, dtype=float)
            super().__init__(orbit, d.mass_true, initial_states, *args, **kwargs)
            self._cmp_nav_rng = np.random.default_rng(d.navigation_ss)
            self._cmp_nav_sig = np.array([disp.navigation_position_sigma] * 3 + [disp.navigation_velocity_sigma] * 3)

        def propagate(self, dt, accel_cmds=None, frame=None):
            if accel_cmds is not None:
                a = np.asarray(accel_cmds, dtype=float).reshape(self.n, 3)
                if self._check_frame(frame or self.frame) == "rsw":  # the matrices are in LVLH axes
                    a = np.einsum("nij,nj->ni", _fr.T_LVLH_FROM_RSW.T @ d.thrust_matrix @ _fr.T_LVLH_FROM_RSW, a)
                else:
                    a = np.einsum("nij,nj->ni", d.thrust_matrix, a)
                accel_cmds = a
            t0 = _time.perf_counter()
            try:
                return super().propagate(dt, accel_cmds, frame)
            finally:
                probe["truth_s"] += _time.perf_counter() - t0

        def _settle(self):  # the "segments" stepping integrates here, when a state is asked for
            t0 = _time.perf_counter()
            try:
                return super()._settle()
            finally:
                probe["truth_s"] += _time.perf_counter() - t0

        def skip_measurement(self):
            if np.any(self._cmp_nav_sig > 0.0):
                self._cmp_nav_rng.normal(size=(self.n, 6))

        def measured_relative_states(self, frame=None):
            x = self.relative_states(frame)
            if np.any(self._cmp_nav_sig > 0.0):
                x = x + self._cmp_nav_rng.normal(size=x.shape) * self._cmp_nav_sig
            return x

    return DispersedTruthSim


def _guidance_class(base, d: Draw, disp: Dispersions, probe: dict):
    """A core.Guidance subclass applying the replan timing jitter of draw d and timing the C
    guidance (planner + command look-up)."""
    from . import core  # the C guidance's replan-due rule, one copy (ff_guidance_replan_due)
    sigma = float(disp.replan_jitter_sigma)

    class JitteredGuidance(base):
        def __init__(self, *args, **kwargs):
            probe["guidance_instances"] += 1
            super().__init__(*args, **kwargs)
            self._cmp_rng = np.random.default_rng(d.jitter_ss)
            self._cmp_next: Optional[float] = None  # jittered instant of the next replan
            self._cmp_nom: Optional[float] = None  # its nominal (scheduled) instant
            probe["jitter"] = []
            probe["replan_times"] = []

        @property
        def next_replan(self) -> float:
            return base.next_replan.fget(self) if self._cmp_next is None else self._cmp_next

        def step(self, t_s, states_lvlh_dt):
            t0 = _time.perf_counter()
            try:
                if sigma == 0.0:
                    out = super().step(t_s, states_lvlh_dt)
                    if out[1]:
                        probe["replan_times"].append(float(t_s))
                    return out
                t = float(t_s)
                last = self.t2 - self.min_replan_window
                due = core.replan_due(self.have_plan, t, self.next_replan, self.t2, self.min_replan_window)
                if due:
                    self.replan(t, states_lvlh_dt)
                    probe["replan_times"].append(t)
                    nom = self.next_replan_after(t if self._cmp_nom is None else self._cmp_nom)
                    if nom > last:
                        self._cmp_nom = self._cmp_next = self.t2  # none left
                    else:
                        dj = float(_clipped_normal(self._cmp_rng, None, sigma))
                        probe["jitter"].append(dj)
                        self._cmp_nom, self._cmp_next = nom, nom + dj
                return self.command(t), due
            finally:
                probe["guidance_s"] += _time.perf_counter() - t0

    return JitteredGuidance


@dataclass(frozen=True)
class CampaignSpec:
    """Everything a run depends on (picklable; sent to the workers)."""

    scenario: _scn.Scenario
    dispersions: Dispersions
    seed: int = 0
    dt: float = 10.0
    avoidance: Optional[bool] = None
    inject_failures: Tuple[int, ...] = ()  # fault injection for the tests: these runs raise

    def config(self) -> dict:
        """The identity of the campaign (resume refuses an output of another campaign)."""
        return {"scenario": self.scenario.to_dict(), "dispersions": self.dispersions.to_dict(),
                "seed": int(self.seed), "dt": float(self.dt), "avoidance": self.avoidance,
                "inject_failures": list(self.inject_failures)}

    def digest(self) -> str:
        return hashlib.sha256(json.dumps(self.config(), sort_keys=True).encode()).hexdigest()[:16]


#: Table columns (one row per run and spacecraft), in order, with their Arrow types.
COLUMNS = [
    ("run", "int64"), ("spacecraft", "string"), ("sc_index", "int64"), ("status", "string"),
    ("error", "string"), ("campaign_seed", "int64"), ("truth_seed", "int64"),
    ("final_position_error", "float64"), ("final_velocity_error", "float64"),
    ("delta_v", "float64"), ("clamped_fraction", "float64"),
    ("min_distance", "float64"), ("min_distance_pair", "string"), ("min_distance_time", "float64"),
    ("replans", "int64"), ("micrometeoroid_hits", "int64"),
    ("mass_nominal", "float64"), ("mass_true", "float64"),
    ("thrust_scale_x", "float64"), ("thrust_scale_y", "float64"), ("thrust_scale_z", "float64"),
    ("misalignment_x", "float64"), ("misalignment_y", "float64"), ("misalignment_z", "float64"),
    ("initial_offset_x", "float64"), ("initial_offset_y", "float64"), ("initial_offset_z", "float64"),
    ("initial_offset_vx", "float64"), ("initial_offset_vy", "float64"), ("initial_offset_vz", "float64"),
    ("max_abs_replan_jitter", "float64"),
]
_COLS = [c for c, _ in COLUMNS]


def run_one(spec: CampaignSpec, run: int, probe: Optional[dict] = None) -> dict:
    """Run ``run`` of the campaign: returns ``{"rows": [one dict per spacecraft], "timing":
    {...}}``. Never raises for a failing run: its rows carry ``status = "error"`` and the
    error (type and message), metrics NaN. ``probe`` (a dict) receives what the wrappers saw."""
    from . import closedloop, core, truth

    sc0, disp = spec.scenario, spec.dispersions
    d = draw(sc0, disp, spec.seed, run)
    probe = {} if probe is None else probe
    probe.update(truth_instances=0, guidance_instances=0, truth_s=0.0, guidance_s=0.0, jitter=[], draw=d)
    base = {
        "run": int(run), "campaign_seed": int(spec.seed), "truth_seed": int(d.truth_seed),
        "status": "ok", "error": "",
    }
    t_wall, t_cpu = _time.perf_counter(), _time.process_time()
    result, err = None, None
    try:
        if run in spec.inject_failures:
            raise RuntimeError("injected failure of run %d (CampaignSpec.inject_failures)" % run)
        sc = dispersed_scenario(sc0, disp, d)
        tcls = _truth_class(truth.TruthSim, d, disp, probe)
        gcls = _guidance_class(core.Guidance, d, disp, probe)
        kw = dict(dt=spec.dt, avoidance=spec.avoidance, guidance="c", progress=False)
        result = closedloop.run(sc, truth_factory=tcls, guidance_factory=gcls, **kw)
        probe["result"], probe["scenario"] = result, sc
        if probe["truth_instances"] != 1 or probe["guidance_instances"] != 1:
            raise RuntimeError("dispersions not applied: closedloop.run built %d truth and %d guidance objects "
                               "through the campaign's subclasses (expected 1 and 1)"
                               % (probe["truth_instances"], probe["guidance_instances"]))
    except BaseException as exc:  # noqa: B902 -- brahe's PanicException is a BaseException
        if isinstance(exc, (KeyboardInterrupt, SystemExit)):
            raise
        err = "%s: %s" % (type(exc).__name__, " ".join(str(exc).split()))
        result = None
    wall, cpu = _time.perf_counter() - t_wall, _time.process_time() - t_cpu
    rows = []
    jit = max((abs(x) for x in probe["jitter"]), default=0.0)
    for i, s in enumerate(sc0.spacecraft):
        row = dict(base, spacecraft=s.name, sc_index=i,
                   mass_nominal=float(d.mass_nominal[i]), mass_true=float(d.mass_true[i]),
                   thrust_scale_x=float(d.thrust_scale[i, 0]), thrust_scale_y=float(d.thrust_scale[i, 1]),
                   thrust_scale_z=float(d.thrust_scale[i, 2]),
                   misalignment_x=float(d.misalignment[i, 0]), misalignment_y=float(d.misalignment[i, 1]),
                   misalignment_z=float(d.misalignment[i, 2]),
                   initial_offset_x=float(d.initial_offset[i, 0]), initial_offset_y=float(d.initial_offset[i, 1]),
                   initial_offset_z=float(d.initial_offset[i, 2]), initial_offset_vx=float(d.initial_offset[i, 3]),
                   initial_offset_vy=float(d.initial_offset[i, 4]), initial_offset_vz=float(d.initial_offset[i, 5]),
                   max_abs_replan_jitter=float(jit))
        if result is not None:
            row.update(final_position_error=float(result.final_position_error[i]),
                       final_velocity_error=float(result.final_velocity_error[i]),
                       delta_v=float(result.delta_v[i]), clamped_fraction=float(result.clamped_fraction[i]),
                       min_distance=float(result.min_distance),
                       min_distance_pair="-".join(result.min_distance_pair),
                       min_distance_time=float(result.min_distance_time),
                       replans=int(result.replans), micrometeoroid_hits=int(result.micrometeoroid_hits))
        else:
            nan = float("nan")
            row.update(status="error", error=err, final_position_error=nan, final_velocity_error=nan,
                       delta_v=nan, clamped_fraction=nan, min_distance=nan, min_distance_pair="",
                       min_distance_time=nan, replans=0, micrometeoroid_hits=0)
        rows.append({c: row[c] for c in _COLS})
    return {"rows": rows, "timing": {"run": int(run), "wall_s": wall, "cpu_s": cpu, "truth_s": probe["truth_s"],
                                     "guidance_s": probe["guidance_s"], "pid": os.getpid()}}


def replay(spec: CampaignSpec, run: int) -> List[dict]:
    """The rows of run ``run``, recomputed alone in this process (equal to the campaign's)."""
    return run_one(spec, run)["rows"]
