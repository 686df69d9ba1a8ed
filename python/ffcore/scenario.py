"""Scenario description of the closed-loop guidance case (issue 3), its JSON file format, a
validating loader, and the built-in ``gto`` scenario of Dumitriu, Lima & Udrea (2005).

File format (JSON; SI units; all states ``[x, y, z, vx, vy, vz]`` in m and m/s, velocities
d/dt in the chief's rotating frame, expressed in ``frame`` axes; ``initial`` at t1, ``final``
at t2; times in seconds since the chief's perigee passage)::

    {"name": str, "mu": m^3/s^2,
     "orbit": {"sma": m, "ecc": -, "inc_deg": deg, "raan_deg": deg, "argp_deg": deg},
     "window": {"t1": s, "t2": s},
     "frame": "lvlh" | "rsw",
     "spacecraft": [{"name": str, "mass": kg, "initial": [6 numbers], "final": [6 numbers]}],
     "thrust": {"u_min": N, "u_max": N},
     "avoidance": {"rho_min": m, "weight": delta0 (1/s^4) | "auto"} | null,
     "guidance": {"steps": n, "discretization": "exact" | "euler",
                  "replan_every": s, "final_replan_every": s, "final_window": s},
     "truth": {"gravity_degree": int, "third_body": bool, "srp": bool, "drag": bool,
               "micrometeoroids": bool, "seed": int},
     "navigation": {"position_sigma": m, "velocity_sigma": m/s}}

Required: ``name``, ``orbit``, ``window``, ``frame``, ``spacecraft``, ``thrust``.  Optional, with
defaults (module constants ``DEFAULT_*``):

* ``mu``: 3.986004418e14 (reference.MU_EARTH);
* ``avoidance``: absent or null = collision avoidance off;
* ``guidance``: steps 2000, "exact", replan_every 400 s, final_replan_every 70 s,
  final_window 1800 s (the paper's schedule: every 400 s, every 70 s in the last 30 min);
  any subset of the keys may be given;
* ``truth``: gravity_degree 8, third_body, srp, drag and micrometeoroids true, seed 0 (the
  paper's simulator has every perturbation on); any subset may be given;
* ``navigation``: both sigmas 0 (perfect navigation); any subset may be given.

Frames: ``lvlh`` is the GTO paper's (x along-track, y = -angular momentum, z nadir), ``rsw`` is
radial / along-track / angular momentum (see :mod:`ffcore.frames`).

Every problem in a file raises ONE :class:`ScenarioError` whose message starts with the field
path (``spacecraft[1].initial``, ``orbit.ecc``, ...) and says what is wrong.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Optional, Tuple, Union

import numpy as np

from . import frames as _fr
from . import reference as _ref

__all__ = [
    "ScenarioError", "Orbit", "Window", "SpacecraftSpec", "Thrust", "Avoidance", "Guidance",
    "TruthConfig", "Navigation", "Scenario", "load", "loads", "from_dict", "gto", "builtin",
    "BUILTIN", "GTO_SEED", "periodic_velocity", "drift_coefficient",
]

R_EARTH_M = 6378137.0  #: WGS-84 equatorial radius [m], to reject orbits inside the Earth


class ScenarioError(ValueError):
    """A malformed scenario.  ``.path`` names the field (e.g. ``"spacecraft[0].mass"``),
    ``.reason`` says what is wrong; ``str(err)`` is ``"<path>: <reason>"``."""

    def __init__(self, path: str, reason: str):
        self.path = path
        self.reason = reason
        super().__init__(f"{path}: {reason}" if path else reason)


Vec6 = Tuple[float, float, float, float, float, float]


@dataclass(frozen=True)
class Orbit:
    """Chief's Keplerian orbit: sma [m], ecc [-], inc/raan/argp [deg]; perigee at t = 0."""

    sma: float
    ecc: float
    inc_deg: float
    raan_deg: float
    argp_deg: float


@dataclass(frozen=True)
class Window:
    """Manoeuvre window [s since perigee]: t1 start (initial states), t2 end (targets)."""

    t1: float
    t2: float


@dataclass(frozen=True)
class SpacecraftSpec:
    """One spacecraft: name, mass [kg], initial state at t1 and final (target) state at t2,
    ``[x, y, z, vx, vy, vz]`` [m, m/s] in the scenario's frame, d/dt velocities."""

    name: str
    mass: float
    initial: Vec6
    final: Vec6


@dataclass(frozen=True)
class Thrust:
    """Per-axis thrust FORCE limits [N] (paper eq. 9): dead band below u_min, saturation at u_max."""

    u_min: float
    u_max: float


@dataclass(frozen=True)
class Avoidance:
    """Collision avoidance (paper eq. 10): penalty active below rho_min [m]; weight delta0
    [1/s^4] (cost = int sum U^2 + delta0 (rho - rho_min)^2 dtheta with U in m/s^2), or "auto"."""

    rho_min: float
    weight: Union[float, str]


@dataclass(frozen=True)
class Guidance:
    """Planner and replanning schedule: steps n over [theta1, theta2], discretization,
    replan period [s], replan period in the final window [s], final window length [s]."""

    steps: int = 2000
    discretization: str = "exact"
    replan_every: float = 400.0
    final_replan_every: float = 70.0
    final_window: float = 1800.0


@dataclass(frozen=True)
class TruthConfig:
    """Truth-model switches (see ffcore.truth.TruthOptions for what each includes)."""

    gravity_degree: int = 8
    third_body: bool = True
    srp: bool = True
    drag: bool = True
    micrometeoroids: bool = True
    seed: int = 0


@dataclass(frozen=True)
class Navigation:
    """Navigation error on the relative states the guidance sees: Gaussian sigmas per
    component, position [m] and velocity [m/s]."""

    position_sigma: float = 0.0
    velocity_sigma: float = 0.0


DEFAULT_MU = _ref.MU_EARTH
DEFAULT_GUIDANCE = Guidance()
DEFAULT_TRUTH = TruthConfig()
DEFAULT_NAVIGATION = Navigation()


@dataclass(frozen=True)
class Scenario:
    """A complete closed-loop scenario (see the module docstring for the file format)."""

    name: str
    orbit: Orbit
    window: Window
    frame: str
    spacecraft: Tuple[SpacecraftSpec, ...]
    thrust: Thrust
    mu: float = DEFAULT_MU
    avoidance: Optional[Avoidance] = None
    guidance: Guidance = DEFAULT_GUIDANCE
    truth: TruthConfig = DEFAULT_TRUTH
    navigation: Navigation = DEFAULT_NAVIGATION

    # ------------------------------------------------------------ derived quantities
    @property
    def n_spacecraft(self) -> int:
        return len(self.spacecraft)

    @property
    def theta1(self) -> float:
        """Chief's true anomaly at t1 [rad] (Kepler's equation, eq. 1 of the paper, unwrapped)."""
        return float(_ref.time_to_true(self.orbit.sma, self.orbit.ecc, self.mu, self.window.t1))

    @property
    def theta2(self) -> float:
        """Chief's true anomaly at t2 [rad]."""
        return float(_ref.time_to_true(self.orbit.sma, self.orbit.ecc, self.mu, self.window.t2))

    @property
    def masses(self) -> np.ndarray:
        return np.array([s.mass for s in self.spacecraft])

    def initial_states(self, frame: Optional[str] = None) -> np.ndarray:
        """(N, 6) initial states at t1 in ``frame`` ("rsw" | "lvlh"; default the scenario's),
        d/dt velocities."""
        return self._states("initial", frame)

    def final_states(self, frame: Optional[str] = None) -> np.ndarray:
        """(N, 6) target states at t2 in ``frame``, d/dt velocities."""
        return self._states("final", frame)

    def _states(self, which, frame):
        x = np.array([getattr(s, which) for s in self.spacecraft], dtype=float)
        frame = frame or self.frame
        if frame not in ("rsw", "lvlh"):
            raise ValueError("frame must be 'rsw' or 'lvlh'")
        if frame == self.frame:
            return x
        return _fr.lvlh_to_rsw(x) if frame == "rsw" else _fr.rsw_to_lvlh(x)

    def truth_options(self, **overrides):
        """A :class:`ffcore.truth.TruthOptions` from the ``truth`` and ``navigation`` blocks
        (keyword overrides for the other TruthOptions fields)."""
        from .truth import TruthOptions

        t, n = self.truth, self.navigation
        kw = dict(gravity_degree=t.gravity_degree, third_body=t.third_body, srp=t.srp,
                  drag=t.drag, micrometeoroids=t.micrometeoroids,
                  position_sigma=n.position_sigma, velocity_sigma=n.velocity_sigma)
        kw.update(overrides)
        return TruthOptions(**kw)

    # ------------------------------------------------------------ serialisation
    def to_dict(self) -> dict:
        """The JSON file structure (every block written out, defaults included)."""
        return {
            "name": self.name,
            "mu": self.mu,
            "orbit": {k: getattr(self.orbit, k) for k in ("sma", "ecc", "inc_deg", "raan_deg", "argp_deg")},
            "window": {"t1": self.window.t1, "t2": self.window.t2},
            "frame": self.frame,
            "spacecraft": [{"name": s.name, "mass": s.mass, "initial": list(s.initial),
                            "final": list(s.final)} for s in self.spacecraft],
            "thrust": {"u_min": self.thrust.u_min, "u_max": self.thrust.u_max},
            "avoidance": None if self.avoidance is None else
            {"rho_min": self.avoidance.rho_min, "weight": self.avoidance.weight},
            "guidance": {k: getattr(self.guidance, k) for k in
                         ("steps", "discretization", "replan_every", "final_replan_every", "final_window")},
            "truth": {k: getattr(self.truth, k) for k in
                      ("gravity_degree", "third_body", "srp", "drag", "micrometeoroids", "seed")},
            "navigation": {"position_sigma": self.navigation.position_sigma,
                           "velocity_sigma": self.navigation.velocity_sigma},
        }

    def to_json(self, indent: int = 2) -> str:
        """JSON text (floats written with repr, so a round trip is exact)."""
        return json.dumps(self.to_dict(), indent=indent)

    def save(self, path) -> None:
        Path(path).write_text(self.to_json() + "\n")


# ================================================================================ validation
_MISSING = object()


def _type_name(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, (int, float)):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, dict):
        return "an object"
    return type(v).__name__


def _obj(v, path):
    if not isinstance(v, dict):
        raise ScenarioError(path, f"expected an object, got {_type_name(v)}")
    return v


def _no_unknown(d, allowed, path):
    for k in d:
        if k not in allowed:
            where = f"{path}.{k}" if path else str(k)
            raise ScenarioError(where, f"unknown field (allowed: {', '.join(allowed)})")


def _get(d, key, path, default=_MISSING):
    where = f"{path}.{key}" if path else key
    if key not in d:
        if default is _MISSING:
            raise ScenarioError(where, "missing required field")
        return default, where
    return d[key], where


def _number(v, where, *, gt=None, ge=None, lt=None, le=None):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ScenarioError(where, f"expected a number, got {_type_name(v)}")
    x = float(v)
    if not math.isfinite(x):
        raise ScenarioError(where, f"must be finite, got {v!r}")
    if gt is not None and not x > gt:
        raise ScenarioError(where, f"must be > {gt:g}, got {x:g}")
    if ge is not None and not x >= ge:
        raise ScenarioError(where, f"must be >= {ge:g}, got {x:g}")
    if lt is not None and not x < lt:
        raise ScenarioError(where, f"must be < {lt:g}, got {x:g}")
    if le is not None and not x <= le:
        raise ScenarioError(where, f"must be <= {le:g}, got {x:g}")
    return x


def _integer(v, where, *, ge=None, le=None):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or (isinstance(v, float) and not v.is_integer()):
        raise ScenarioError(where, f"expected an integer, got {_type_name(v) if not isinstance(v, float) else repr(v)}")
    i = int(v)
    if ge is not None and i < ge:
        raise ScenarioError(where, f"must be >= {ge}, got {i}")
    if le is not None and i > le:
        raise ScenarioError(where, f"must be <= {le}, got {i}")
    return i


def _boolean(v, where):
    if not isinstance(v, bool):
        raise ScenarioError(where, f"expected true or false, got {_type_name(v)}")
    return v


def _string(v, where, choices=None):
    if not isinstance(v, str):
        raise ScenarioError(where, f"expected a string, got {_type_name(v)}")
    if choices is not None and v not in choices:
        raise ScenarioError(where, f"must be one of {', '.join(repr(c) for c in choices)}, got {v!r}")
    return v


def _vec6(v, where):
    if not isinstance(v, list):
        raise ScenarioError(where, f"expected a list of 6 numbers, got {_type_name(v)}")
    if len(v) != 6:
        raise ScenarioError(where, f"expected 6 numbers [x, y, z, vx, vy, vz], got {len(v)}")
    return tuple(_number(c, f"{where}[{k}]") for k, c in enumerate(v))


def from_dict(d) -> Scenario:
    """Validate a parsed scenario (the JSON structure) and build a :class:`Scenario`.
    Raises :class:`ScenarioError` naming the first offending field (the fields are checked in
    the order below)."""
    d = _obj(d, "(top level)")
    _no_unknown(d, ("name", "mu", "orbit", "window", "frame", "spacecraft", "thrust", "avoidance",
                    "guidance", "truth", "navigation"), "")
    name = _name(*_get(d, "name", ""))
    v, w = _get(d, "mu", "", DEFAULT_MU)
    mu = _number(v, w, gt=0.0)
    orbit = _orbit(*_get(d, "orbit", ""))
    window = _window(*_get(d, "window", ""))
    v, w = _get(d, "frame", "")
    frame = _string(v, w, ("lvlh", "rsw"))
    scs = _spacecraft(*_get(d, "spacecraft", ""))
    thrust = _thrust(*_get(d, "thrust", ""))
    avoidance = _avoidance(*_get(d, "avoidance", "", None), scs)
    guidance = _guidance(*_get(d, "guidance", "", {}), window)
    truth = _truth(*_get(d, "truth", "", {}))
    nav = _navigation(*_get(d, "navigation", "", {}))
    return Scenario(name=name, orbit=orbit, window=window, frame=frame, spacecraft=tuple(scs),
                    thrust=thrust, mu=mu, avoidance=avoidance, guidance=guidance, truth=truth,
                    navigation=nav)


def _name(v, w):
    name = _string(v, w)
    if not name.strip():
        raise ScenarioError(w, "must not be empty")
    return name


def _orbit(v, w) -> Orbit:
    """The "orbit" field: the chief's elements, its perigee above the Earth's surface."""
    o = _obj(v, w)
    _no_unknown(o, ("sma", "ecc", "inc_deg", "raan_deg", "argp_deg"), "orbit")
    sma = _number(_get(o, "sma", "orbit")[0], "orbit.sma", gt=0.0)
    ecc = _number(_get(o, "ecc", "orbit")[0], "orbit.ecc", ge=0.0, lt=1.0)
    if sma * (1.0 - ecc) <= R_EARTH_M:
        raise ScenarioError("orbit.ecc", f"perigee radius sma (1 - ecc) = {sma * (1.0 - ecc):.6g} m "
                            f"is inside the Earth (radius {R_EARTH_M:.7g} m)")
    inc = _number(_get(o, "inc_deg", "orbit")[0], "orbit.inc_deg", ge=0.0, le=180.0)
    raan = _number(_get(o, "raan_deg", "orbit")[0], "orbit.raan_deg", ge=-360.0, le=360.0)
    argp = _number(_get(o, "argp_deg", "orbit")[0], "orbit.argp_deg", ge=-360.0, le=360.0)
    return Orbit(sma, ecc, inc, raan, argp)


def _window(v, w) -> Window:
    wd = _obj(v, w)
    _no_unknown(wd, ("t1", "t2"), "window")
    t1 = _number(_get(wd, "t1", "window")[0], "window.t1")
    t2 = _number(_get(wd, "t2", "window")[0], "window.t2")
    if not t2 > t1:
        raise ScenarioError("window.t2", f"must be later than window.t1 = {t1:g} s, got {t2:g} s")
    return Window(t1, t2)


def _spacecraft(v, w) -> list:
    """The "spacecraft" field: a non-empty list, names unique."""
    if not isinstance(v, list):
        raise ScenarioError(w, f"expected a list of spacecraft, got {_type_name(v)}")
    if not v:
        raise ScenarioError(w, "needs at least one spacecraft")
    scs = []
    names = set()
    for k, item in enumerate(v):
        scs.append(_one_spacecraft(item, f"spacecraft[{k}]", names))
        names.add(scs[-1].name)
    return scs


def _one_spacecraft(item, p, names) -> SpacecraftSpec:
    """One element of "spacecraft" at path ``p``; ``names`` those of the elements before it."""
    s = _obj(item, p)
    _no_unknown(s, ("name", "mass", "initial", "final"), p)
    nm = _string(_get(s, "name", p)[0], f"{p}.name")
    if not nm.strip():
        raise ScenarioError(f"{p}.name", "must not be empty")
    if nm in names:
        raise ScenarioError(f"{p}.name", f"duplicate spacecraft name {nm!r}")
    mass = _number(_get(s, "mass", p)[0], f"{p}.mass", gt=0.0)
    ini = _vec6(_get(s, "initial", p)[0], f"{p}.initial")
    fin = _vec6(_get(s, "final", p)[0], f"{p}.final")
    return SpacecraftSpec(nm, mass, ini, fin)


def _thrust(v, w) -> Thrust:
    th = _obj(v, w)
    _no_unknown(th, ("u_min", "u_max"), "thrust")
    u_min = _number(_get(th, "u_min", "thrust")[0], "thrust.u_min", ge=0.0)
    u_max = _number(_get(th, "u_max", "thrust")[0], "thrust.u_max", gt=0.0)
    if u_min > u_max:
        raise ScenarioError("thrust.u_min", f"must not exceed thrust.u_max = {u_max:g} N, got {u_min:g} N")
    return Thrust(u_min, u_max)


def _avoidance(v, w, scs):
    """The "avoidance" field (optional: None when absent); the targets themselves must not sit inside
    the penalty zone."""
    if v is None:
        return None
    a = _obj(v, w)
    _no_unknown(a, ("rho_min", "weight"), "avoidance")
    rho = _number(_get(a, "rho_min", "avoidance")[0], "avoidance.rho_min", gt=0.0)
    wt, ww = _get(a, "weight", "avoidance")
    if isinstance(wt, str):
        _string(wt, ww, ("auto",))
    else:
        wt = _number(wt, ww, gt=0.0)
    fin = np.array([s.final for s in scs])[:, :3]
    for i in range(len(scs)):
        for j in range(i + 1, len(scs)):
            dist = float(np.linalg.norm(fin[i] - fin[j]))
            if dist < rho:
                raise ScenarioError("avoidance.rho_min",
                                    f"{rho:g} m exceeds the distance {dist:.6g} m between the final "
                                    f"states of {scs[i].name!r} and {scs[j].name!r}")
    return Avoidance(rho, wt)


def _guidance(v, w, window) -> Guidance:
    """The "guidance" field (optional fields, DEFAULT_GUIDANCE's when absent); the final window fits in
    the scenario's window."""
    g = _obj(v, w)
    _no_unknown(g, ("steps", "discretization", "replan_every", "final_replan_every", "final_window"), "guidance")
    G0 = DEFAULT_GUIDANCE
    steps = _integer(g.get("steps", G0.steps), "guidance.steps", ge=2)
    disc = _string(g.get("discretization", G0.discretization), "guidance.discretization", ("exact", "euler"))
    rep = _number(g.get("replan_every", G0.replan_every), "guidance.replan_every", gt=0.0)
    frep = _number(g.get("final_replan_every", G0.final_replan_every), "guidance.final_replan_every", gt=0.0)
    fwin = _number(g.get("final_window", G0.final_window), "guidance.final_window", ge=0.0,
                   le=window.t2 - window.t1)
    return Guidance(steps, disc, rep, frep, fwin)


def _truth(v, w) -> TruthConfig:
    """The "truth" field (optional fields, DEFAULT_TRUTH's when absent)."""
    t = _obj(v, w)
    _no_unknown(t, ("gravity_degree", "third_body", "srp", "drag", "micrometeoroids", "seed"), "truth")
    T0 = DEFAULT_TRUTH
    gdeg = _integer(t.get("gravity_degree", T0.gravity_degree), "truth.gravity_degree", ge=0, le=120)
    if gdeg == 1:
        raise ScenarioError("truth.gravity_degree", "must be 0 (point mass) or 2..120 (degree 1 is not a field)")
    return TruthConfig(
        gdeg,
        _boolean(t.get("third_body", T0.third_body), "truth.third_body"),
        _boolean(t.get("srp", T0.srp), "truth.srp"),
        _boolean(t.get("drag", T0.drag), "truth.drag"),
        _boolean(t.get("micrometeoroids", T0.micrometeoroids), "truth.micrometeoroids"),
        _integer(t.get("seed", T0.seed), "truth.seed", ge=0),
    )


def _navigation(v, w) -> Navigation:
    """The "navigation" field (optional fields, DEFAULT_NAVIGATION's when absent)."""
    nv = _obj(v, w)
    _no_unknown(nv, ("position_sigma", "velocity_sigma"), "navigation")
    N0 = DEFAULT_NAVIGATION
    return Navigation(
        _number(nv.get("position_sigma", N0.position_sigma), "navigation.position_sigma", ge=0.0),
        _number(nv.get("velocity_sigma", N0.velocity_sigma), "navigation.velocity_sigma", ge=0.0),
    )


def loads(text: str) -> Scenario:
    """Parse and validate scenario JSON text.  Raises :class:`ScenarioError`."""
    try:
        d = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ScenarioError("(file)", f"not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}") from None
    return from_dict(d)


def load(source) -> Scenario:
    """A scenario from a built-in name (``"gto"``) or a JSON file path.  Raises
    :class:`ScenarioError` (also for an unreadable file)."""
    s = str(source)
    if s in BUILTIN:
        return BUILTIN[s]()
    try:
        text = Path(s).read_text()
    except OSError as exc:
        raise ScenarioError("(file)", f"cannot read {s!r}: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise ScenarioError("(file)", f"{s!r} is not UTF-8 text") from None
    return loads(text)


# ================================================================================ gto scenario
def drift_coefficient(sma, ecc, mu, theta, state_rsw) -> float:
    """Secular (along-track drift) integration constant of the linear elliptic TH solution
    through ``state_rsw`` [m, m/s, d/dt] at true anomaly ``theta`` [rad]: component 4 of
    Phi~^-1(theta) x~(theta) (the only constant multiplying Omega(theta) in Phi~, eq. 16 of
    Cho et al. 2008, i.e. Yamanaka-Ankersen).  Zero <=> drift-free (periodic) relative orbit."""
    G = _ref.orbit_constants(sma, ecc, mu)["gamma"]
    xt = _ref.to_pseudo(theta, np.asarray(state_rsw, dtype=float), ecc, G)
    return float((_ref.phi_inverse(theta, theta, ecc) @ xt)[4])


def periodic_velocity(sma, ecc, mu, theta, pos_rsw) -> np.ndarray:
    """Smallest (minimum 2-norm) RSW d/dt velocity [m/s] that makes the relative orbit
    through ``pos_rsw`` [m] at true anomaly ``theta`` drift-free under the linear elliptic model
    (:func:`drift_coefficient` = 0, a single linear condition on the in-plane velocity; the
    out-of-plane motion is always periodic, so its velocity is 0 here)."""
    pos = np.asarray(pos_rsw, dtype=float).reshape(3)
    b = drift_coefficient(sma, ecc, mu, theta, np.concatenate([pos, np.zeros(3)]))
    g = np.array([drift_coefficient(sma, ecc, mu, theta, np.concatenate([np.zeros(3), e])) for e in np.eye(3)])
    return -b * g / float(g @ g)


#: Seed of the draw of SC1's and SC3's initial states (see docs/scenario.md: chosen so that the
#: energy-optimal plans without avoidance bring SC1 and SC2 to 51.0 m, below rho_min = 100 m).
GTO_SEED = 36
GTO_MASS_KG = 150.0
GTO_RHO_MIN_M = 100.0
#: delta0 [1/s^4], about 498 Gamma^-8 of this orbit: every replan's damped avoidance iteration
#: converges in the closed loop (docs/scenario.md, "delta0"; 1e-9 left the first 19 unconverged)
GTO_DELTA0 = 2.155e-11
GTO_STEPS = 2000
#: SC2 of Table 1 (Dumitriu et al. 2005), LVLH, [x, y, z, vx, vy, vz] (velocities d/dt, m/s)
GTO_SC2_INITIAL = (2996.28, 296.12, -866.78, -0.041224, -0.040155, -0.040108)
#: SC2's final POSITION of Table 1 (LVLH), |r| = 250.0 m; its velocity is recomputed (errata)
GTO_SC2_FINAL_POS = (-242.10, 0.00, 62.35)


def _gto_draw(seed):
    """SC1 and SC3 initial LVLH states: positions uniform in the ball of radius 4 km (the
    paper's "sphere of 8 km in diameter"), velocity components uniform in [-0.1, 0.1] m/s."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(2):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        r = 4000.0 * rng.uniform() ** (1.0 / 3.0)
        out.append(tuple(float(c) for c in np.concatenate([u * r, rng.uniform(-0.1, 0.1, 3)])))
    return out


def gto(seed: int = GTO_SEED) -> Scenario:
    """The paper's GTO formation-acquisition case (section 4; choices documented in
    docs/scenario.md): 3 spacecraft of 150 kg, SC2 from Table 1, SC1/SC3 drawn with ``seed``,
    final isosceles triangle (apex SC1 at the LVLH origin, SC2 at Table 1's final position,
    SC3 at 250 m from SC1 turned 120 deg from SC2 in the orbital plane), drift-free final
    velocities, rho_min 100 m, delta0 2.155e-11 1/s^4, n = 2000 exact steps."""
    mu = 3.986e14  # the paper's value (section 2.2); reproduces theta1/theta2 (README)
    orbit = Orbit(26624.1e3, 0.7304, 7.0, 0.0, -90.0)
    window = Window(14416.94, 28816.94)
    th2 = float(_ref.time_to_true(orbit.sma, orbit.ecc, mu, window.t2))
    p2 = np.array(GTO_SC2_FINAL_POS)
    c, s = np.cos(np.radians(120.0)), np.sin(np.radians(120.0))
    # SC2's apex-relative position turned by 120 deg in the orbital (LVLH x-z) plane, from +x
    # towards +z: SC3 at (67.05, 0, -240.84) m, 433.0 m from SC2
    p3 = np.array([c * p2[0] - s * p2[2], 0.0, s * p2[0] + c * p2[2]])
    finals = []
    for p in (np.zeros(3), p2, p3):
        pos_rsw = _fr.lvlh_to_rsw(np.concatenate([p, np.zeros(3)]))[:3]
        v_rsw = periodic_velocity(orbit.sma, orbit.ecc, mu, th2, pos_rsw)
        finals.append(tuple(float(x) for x in _fr.rsw_to_lvlh(np.concatenate([pos_rsw, v_rsw]))))
    sc1, sc3 = _gto_draw(seed)
    inits = (sc1, GTO_SC2_INITIAL, sc3)
    scs = tuple(SpacecraftSpec(f"SC{k + 1}", GTO_MASS_KG, inits[k], finals[k]) for k in range(3))
    return Scenario(
        name="gto", orbit=orbit, window=window, frame="lvlh", spacecraft=scs,
        thrust=Thrust(0.1e-6, 50e-3), mu=mu,
        avoidance=Avoidance(GTO_RHO_MIN_M, GTO_DELTA0),
        guidance=Guidance(GTO_STEPS, "exact", 400.0, 70.0, 1800.0),
        truth=TruthConfig(8, True, True, True, True, 0),
        navigation=Navigation(0.0, 0.0),
    )


BUILTIN = {"gto": gto}


def builtin(name: str) -> Scenario:
    """A built-in scenario by name (``"gto"``)."""
    if name not in BUILTIN:
        raise ScenarioError("(scenario)", f"unknown built-in scenario {name!r} (known: {', '.join(BUILTIN)})")
    return BUILTIN[name]()
