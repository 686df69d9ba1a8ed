"""Nonlinear "truth" simulation of a formation: chief (reference orbit) and N deputies.

Independent of the C core: every spacecraft, and the chief, is propagated in the Earth-centred
inertial frame (brahe's GCRF, written ECI here) by brahe's ``NumericalOrbitPropagator`` with
brahe's force models (no home-made forces):

* gravity: point mass (``gravity_degree = 0``) or the packaged EGM2008 spherical-harmonic field
  to degree/order ``gravity_degree``/``gravity_order`` (2..120);
* Sun and Moon third-body attraction with ``EphemerisSource.LowPrecision`` (analytical
  ephemerides: DE440/DE440s need a download and fail offline);
* Harris-Priester drag (NRLMSISE-00 needs space-weather data and fails offline) -- note that
  Harris-Priester is zero above 1000 km, so on the GTO it acts only near perigee (~800 km);
* solar radiation pressure with a conical Earth shadow;
* thrust: a brahe ``control_input`` adding the commanded acceleration, given in the chief's
  RSW or the paper's LVLH axes and turned into ECI (see :meth:`TruthSim.propagate`).

On top of brahe: micrometeoroid impulses (seeded Poisson process, see :class:`TruthOptions`)
applied to the deputies, and an optional Gaussian navigation error on the relative states the
guidance sees (:meth:`TruthSim.measured_relative_states`).

The chief is the paper's virtual spacecraft VSC4 (Dumitriu et al. 2005, remark 1): it carries no
thrust and no micrometeoroids but feels the same natural perturbations, with the mean mass and
the same areas/coefficients as the deputies.

Units: SI throughout (m, m/s, m/s^2, s, kg, N s).  Time ``t`` is seconds since the chief's
perigee passage (the scenario's time origin); the calendar epoch of that perigee is
``TruthOptions.epoch_perigee_utc``.  Relative states are ``[x, y, z, vx, vy, vz]`` of each deputy
w.r.t. the chief in RSW (x radial, y along-track, z angular momentum) or LVLH (the paper's
axes: x along-track, y = -h, z nadir), velocities d/dt in the rotating frame (see
:mod:`ffcore.frames`).  Deterministic for a given seed and sequence of calls.

Offline set-up: spherical-harmonic gravity, drag and SRP need Earth orientation parameters; the
simulator calls ``brahe.initialize_eop()`` once if no provider is set (it reads brahe's cached
IERS file, present here, and needs no network).
"""
from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from typing import Optional, Sequence

import numpy as np

from . import frames as _fr
from . import reference as _ref

__all__ = ["TruthOptions", "TruthSim", "MicrometeoroidHit", "brahe_gm_earth", "measure_speed"]


def _bh():
    import brahe

    return brahe


def brahe_gm_earth() -> float:
    """brahe's Earth gravitational parameter [m^3/s^2] (point-mass and EGM2008 central term)."""
    return float(_bh().GM_EARTH)


@dataclass
class TruthOptions:
    """Options of the truth model (all SI).  Defaults: two-body, everything off.

    Force models (brahe):
      ``gravity_degree`` 0 = point mass, 2..120 = EGM2008 spherical harmonics of that degree;
      ``gravity_order`` defaults to ``gravity_degree``.  ``third_body``: Sun + Moon,
      LowPrecision ephemerides.  ``srp``: cannonball SRP, conical Earth shadow.  ``drag``:
      Harris-Priester.  ``drag_area``/``srp_area`` [m^2], ``cd``/``cr`` [-]: scalars or one per
      deputy (the chief gets their mean).

    Micrometeoroids (``micrometeoroids=True``), per deputy, independent: Poisson arrivals of
    rate ``micrometeoroid_rate`` [1/s] (default 1/1800: two per hour); each hit transfers a
    momentum drawn LOG-UNIFORMLY in [``micrometeoroid_impulse_min``, ``_max``] = [1e-6, 1e-3]
    N s (e.g. 5e-11..5e-8 kg at 20 km/s) in an isotropically random direction: delta-v =
    momentum / mass (<= 6.7e-6 m/s for 150 kg).  The real flux of such particles is orders of
    magnitude lower: the defaults are a deliberate stress test, as in the paper's Fig. 4 where
    the "reactions to micrometeoroids are visible".

    Navigation (``measured_relative_states``): zero-mean Gaussian, independent per component and
    call, ``position_sigma`` [m] and ``velocity_sigma`` [m/s] (d/dt velocity).  0 = perfect.

    Integration: brahe RKN1210, ``rel_tol``/``abs_tol`` (defaults 1e-12, 1e-9 m); the
    chief-deputy difference then carries < 1e-6 m of integration error over 4 h.

    Earth orientation for the body-fixed terms (gravity field, drag): ``full_earth_rotation``
    False (default) uses brahe's ``EARTH_ROTATION_ONLY`` model (the field turns with Earth's
    rotation angle but its pole stays on the GCRF z axis: precession-nutation, ~0.07 deg in 2005,
    is ignored); True uses ``FULL_EARTH_ROTATION`` (IAU 2006/2000A), ~50 times slower here
    because brahe re-evaluates the full rotation at every force evaluation.  Both spacecraft of
    a pair see the same field, so the relative-motion effect of the simplification is ~1e-3 of
    the differential J2 effect.

    ``stepping``: "segments" (default) records the commands of :meth:`TruthSim.propagate` and
    integrates when a state is asked for, in segments of up to 240 s, the command changes within
    them carried exactly without integrator stops (docs/truth.md, "Stepping"; ~3x cheaper at
    10 s commands); "cycles" integrates each call when it is made, with a stop at its end.
    """

    gravity_degree: int = 0
    gravity_order: Optional[int] = None
    third_body: bool = False
    srp: bool = False
    drag: bool = False
    micrometeoroids: bool = False
    micrometeoroid_rate: float = 1.0 / 1800.0
    micrometeoroid_impulse_min: float = 1e-6
    micrometeoroid_impulse_max: float = 1e-3
    position_sigma: float = 0.0
    velocity_sigma: float = 0.0
    drag_area: object = 2.0
    srp_area: object = 2.0
    cd: object = 2.2
    cr: object = 1.3
    epoch_perigee_utc: tuple = (2005, 1, 1, 0, 0, 0.0)
    rel_tol: float = 1e-12
    abs_tol: float = 1e-9
    full_earth_rotation: bool = False
    stepping: str = "segments"

    def validate(self) -> None:
        """Raise ValueError on an inconsistent option."""
        d = int(self.gravity_degree)
        if d != self.gravity_degree or not (d == 0 or 2 <= d <= 120):
            raise ValueError("gravity_degree must be 0 (point mass) or an integer in 2..120")
        o = d if self.gravity_order is None else self.gravity_order
        if not (0 <= o <= d):
            raise ValueError("gravity_order must be in 0..gravity_degree")
        if not self.micrometeoroid_rate >= 0.0:
            raise ValueError("micrometeoroid_rate must be >= 0")
        if not (0.0 < self.micrometeoroid_impulse_min <= self.micrometeoroid_impulse_max):
            raise ValueError("need 0 < micrometeoroid_impulse_min <= micrometeoroid_impulse_max")
        if not (self.position_sigma >= 0.0 and self.velocity_sigma >= 0.0):
            raise ValueError("navigation sigmas must be >= 0")
        if not (self.rel_tol > 0.0 and self.abs_tol > 0.0):
            raise ValueError("tolerances must be > 0")
        if self.stepping not in ("cycles", "segments"):
            raise ValueError("stepping must be 'cycles' or 'segments'")


@dataclass(frozen=True)
class MicrometeoroidHit:
    """One micrometeoroid impact: time [s since perigee], deputy index, momentum [N s],
    delta-v applied [m/s] in ECI."""

    time: float
    spacecraft: int
    impulse: float
    delta_v_eci: tuple


def _get(obj, name):
    return obj[name] if isinstance(obj, dict) else getattr(obj, name)


def _per_sc(value, n, what):
    v = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if not np.all(v > 0.0):
        raise ValueError(f"{what} must be > 0")
    return v


_EOP_READY = False


def _ensure_eop():
    global _EOP_READY
    bh = _bh()
    if not _EOP_READY:
        if not bh.get_global_eop_initialization():
            bh.initialize_eop()
        _EOP_READY = True


class _Thrust:
    """Control input for one deputy: commanded acceleration in the chief's RSW axes, held
    constant in the chief's ROTATING frame over a propagation chunk.

    The RSW axes at time tau after the chunk start are those at the start turned about w_hat by
    phi(tau) = theta(t0 + tau) - theta(t0), the chief's true-anomaly advance on its osculating
    Keplerian orbit at the chunk start, a polynomial in tau / h: its Taylor series in closed
    form (:func:`_phi_series`, chunks of at most _MAX_THRUST_CHUNK s), exact to round-off
    even at perigee.  The orbit plane is taken as fixed over a chunk (perturbations turn it by
    < 1e-10 rad in 120 s)."""

    def __init__(self):
        self.a_rsw = np.zeros(3)
        self.on = False
        self.t_start = 0.0  # chunk start, seconds since this propagator's initial epoch
        self.h = 1.0  # chunk length [s]
        self.basis = np.eye(3)
        self.coef = [0.0]  # phi polynomial in s = tau / h, highest power first
        self._chunk = None  # the above as Python floats, built by set_chunk

    def set_chunk(self, a_rsw, on, t_start, h, basis, coef) -> None:
        """Set the command and the chunk's frame motion (called once per chunk, before brahe
        evaluates the forces many times)."""
        self.a_rsw, self.on, self.t_start, self.h, self.basis, self.coef = a_rsw, on, t_start, h, basis, coef
        b = basis.tolist()
        self._chunk = (float(t_start), float(h), [float(c) for c in coef], a_rsw.tolist(),
                       [b[0][0], b[1][0], b[2][0]], [b[0][1], b[1][1], b[2][1]], [b[0][2], b[1][2], b[2][2]])

    def __call__(self, t, state, params):
        # brahe calls this at every force evaluation (~50 per 10 s step): Python floats and
        # math.cos/sin instead of numpy scalars; the floating-point operations and their order
        # are those of the array form (a0 c - a1 s) r0 + (a0 s + a1 c) s0 + a2 w0, so the
        # acceleration is bit-identical (tests/python/test_truth.py checks it).
        if not self.on:
            return np.zeros(6)
        t_start, h, coef, a, r0, s0, w0 = self._chunk
        sv = (t - t_start) / h
        phi = 0.0
        for c in coef:
            phi = phi * sv + c
        c, s = math.cos(phi), math.sin(phi)
        p = a[0] * c - a[1] * s
        q = a[0] * s + a[1] * c
        a2 = a[2]
        return np.array([0.0, 0.0, 0.0, p * r0[0] + q * s0[0] + a2 * w0[0], p * r0[1] + q * s0[1] + a2 * w0[1],
                         p * r0[2] + q * s0[2] + a2 * w0[2]])

    def reference_call(self, t, state, params):
        """The acceleration in array form (the specification :meth:`__call__` must equal)."""
        out = np.zeros(6)
        if self.on:
            sv = (t - self.t_start) / self.h
            phi = 0.0
            for c in self.coef:
                phi = phi * sv + c
            c, s = np.cos(phi), np.sin(phi)
            r0, s0, w0 = self.basis[:, 0], self.basis[:, 1], self.basis[:, 2]
            a = self.a_rsw
            out[3:] = (a[0] * c - a[1] * s) * r0 + (a[0] * s + a[1] * c) * s0 + a[2] * w0
        return out


_MAX_THRUST_CHUNK = 120.0  # [s]
_SEGMENT_MAX = 240.0  # longest segment of the "segments" stepping [s] ...
_SEGMENT_TURN = 0.01  # ... and the most its chief's RSW frame turns [rad]
_PHI_TERM_TOL = 1e-17  # [rad]: the series stops after two consecutive terms below this
_PHI_MAX_TERMS = 40


def _phi_series(chief_eci, h, mu):
    """Coefficients (highest power first) of the Taylor series of phi(s) = theta(t0 + s h) -
    theta(t0), s in [0, 1], on the chief's osculating two-body orbit, to round-off.

    Closed form, no fit: with X = e cos E and Y = e sin E (E the eccentric anomaly) and s the
    time in units of h, Kepler's equation gives E' = nu / D with D = 1 - X and nu = n h, so
    X' = -Y E', Y' = X E' and theta' = sqrt(1 - e^2) nu / D^2.  Their power series follow
    term by term from X(0) = 1 - r/a and Y(0) = r.v / sqrt(mu a) (Cauchy products; Q = 1/D);
    the series of E in M converges within ~0.15 rad of M even at the GTO perigee, so for h <=
    _MAX_THRUST_CHUNK the terms fall geometrically (4-20 terms) and it stops after two
    consecutive terms below _PHI_TERM_TOL.  tests/python/test_truth.py checks it against
    Kepler's equation solved at the evaluation points (reference.mean_to_true): < 1e-13 rad."""
    rx, ry, rz, vx, vy, vz = np.asarray(chief_eci, dtype=float)[:6].tolist()
    r = math.sqrt(rx * rx + ry * ry + rz * rz)
    a = 1.0 / (2.0 / r - (vx * vx + vy * vy + vz * vz) / mu)
    sq = math.sqrt(mu * a)
    hn = math.sqrt((ry * vz - rz * vy) ** 2 + (rz * vx - rx * vz) ** 2 + (rx * vy - ry * vx) ** 2)
    d0 = r / a
    nu = math.sqrt(mu / (a * a * a)) * h
    f = hn / sq * nu  # sqrt(1 - e^2) nu
    X, Y = [1.0 - d0], [(rx * vx + ry * vy + rz * vz) / sq]  # series of e cos E, e sin E
    jE = [0.0, nu / d0]  # j E_j, E_j the series of E
    Q = [1.0 / d0]  # series of 1 / D
    c = [0.0, f * Q[0] * Q[0]]  # c_k = theta_k h^k
    small = 0
    for m in range(1, _PHI_MAX_TERMS):
        xm = ym = q = p = e_next = 0.0
        for j in range(1, m + 1):
            xm -= jE[j] * Y[m - j]
            ym += jE[j] * X[m - j]
        X.append(xm / m)
        Y.append(ym / m)
        for j in range(1, m + 1):
            q += X[j] * Q[m - j]
        Q.append(q * Q[0])
        for j in range(m + 1):
            p += Q[j] * Q[m - j]
        c.append(f * p / (m + 1))
        small = small + 1 if abs(c[-1]) <= _PHI_TERM_TOL else 0
        if small == 2:
            return c[::-1]
        for j in range(1, m + 1):
            e_next += X[j] * jE[m - j + 1]
        jE.append(e_next / d0)
    raise RuntimeError("phi series: no convergence in %d terms (h = %g s too long)" % (_PHI_MAX_TERMS, h))


# ------------------------------------------------------------------------------ segment stepping
_SMOOTH_DEGREE = 3  # degree of the smooth thrust carried by brahe over a segment
_GL_X, _GL_WX = np.polynomial.legendre.leggauss(8)
_GL_S, _GL_W = 0.5 * (_GL_X + 1.0), 0.5 * _GL_WX  # Gauss-Legendre nodes and weights on [0, 1]


class _SmoothThrust:
    """Control input for one deputy over a segment of the "segments" stepping: a smooth
    commanded acceleration p(s), three polynomials in s = tau / h (chief's RSW axes, held in the
    ROTATING frame), turned into ECI like :class:`_Thrust` (basis at the segment start turned by
    phi(s) about w_hat).  The exact piecewise-constant command differs from p by a small
    residual that :meth:`TruthSim._integrate_segment` adds to the state linearly."""

    def __init__(self):
        self.on = False
        self._seg = None

    def set_segment(self, on, t_start, h, basis, coef_phi, poly) -> None:
        """poly: (3, d+1) coefficients in s, highest power first."""
        self.on = on
        b = basis.tolist()
        self._seg = (float(t_start), float(h), [float(c) for c in coef_phi], [list(map(float, p)) for p in poly],
                     [b[0][0], b[1][0], b[2][0]], [b[0][1], b[1][1], b[2][1]], [b[0][2], b[1][2], b[2][2]])

    def __call__(self, t, state, params):
        if not self.on:
            return np.zeros(6)
        t_start, h, coef, (px, py, pz), r0, s0, w0 = self._seg
        sv = (t - t_start) / h
        phi = a0 = a1 = a2 = 0.0
        for c in coef:
            phi = phi * sv + c
        for c in px:
            a0 = a0 * sv + c
        for c in py:
            a1 = a1 * sv + c
        for c in pz:
            a2 = a2 * sv + c
        c, s = math.cos(phi), math.sin(phi)
        p = a0 * c - a1 * s
        q = a0 * s + a1 * c
        return np.array([0.0, 0.0, 0.0, p * r0[0] + q * s0[0] + a2 * w0[0], p * r0[1] + q * s0[1] + a2 * w0[1],
                         p * r0[2] + q * s0[2] + a2 * w0[2]])


def _fit_smooth(sa, sb, b):
    """(3, d+1) polynomial coefficients in s (highest first) whose means over the pieces [sa_j,
    sb_j] fit the piece commands b (J, 3) in least squares (degree d = min(J - 1,
    _SMOOTH_DEGREE)); exactly the constant when every piece has the same command."""
    if np.all(b == b[0]):
        return b[0][:, None].copy()
    d = min(len(sa) - 1, _SMOOTH_DEGREE)
    m = np.arange(d + 1)
    A = (sb[:, None] ** (m + 1) - sa[:, None] ** (m + 1)) / ((m + 1) * (sb - sa)[:, None])
    c = np.linalg.lstsq(A, b, rcond=None)[0]  # (d+1, 3), lowest power first
    return c[::-1].T.copy()


def _rotate_rsw(basis, phi, v):
    """ECI vectors of RSW-axis vectors v (..., 3) held in the rotating frame, the frame turned by
    phi (...) about w_hat from ``basis`` (columns r, s, w)."""
    c, s = np.cos(phi), np.sin(phi)
    p = v[..., 0] * c - v[..., 1] * s
    q = v[..., 0] * s + v[..., 1] * c
    return p[..., None] * basis[:, 0] + q[..., None] * basis[:, 1] + v[..., 2:3] * basis[:, 2]


def _kepler_states(state0, dts, mu):
    """Two-body ECI states at times dts [s] after state0 (f and g functions in the
    eccentric-anomaly difference; elliptic orbits): state0 (6,) and dts (K,) -> (K, 6), or
    state0 (J, 6) and dts (J, M) -> (J, M, 6)."""
    one = np.ndim(state0) == 1
    x0 = np.atleast_2d(state0)
    dt = np.asarray(dts, dtype=float).reshape(1, -1) if one else np.asarray(dts, dtype=float)
    r0v, v0v = x0[:, :3], x0[:, 3:]
    r0 = np.sqrt(np.einsum("ji,ji->j", r0v, r0v))[:, None]
    a = 1.0 / (2.0 / r0 - np.einsum("ji,ji->j", v0v, v0v)[:, None] / mu)
    n = np.sqrt(mu / a ** 3)
    ec, es = 1.0 - r0 / a, np.einsum("ji,ji->j", r0v, v0v)[:, None] / np.sqrt(mu * a)  # e cos E0, e sin E0
    M = n * dt
    dE = M.copy()
    for _ in range(50):
        step = (dE - ec * np.sin(dE) + es * (1.0 - np.cos(dE)) - M) / (1.0 - ec * np.cos(dE) + es * np.sin(dE))
        dE -= step
        if np.all(np.abs(step) <= 1e-15 * (1.0 + np.abs(dE))):
            break
    cd, sd = np.cos(dE), np.sin(dE)
    r = a * (1.0 - ec * cd + es * sd)
    f = 1.0 - (a / r0) * (1.0 - cd)
    g = dt - (dE - sd) / n
    fd = -np.sqrt(mu * a) * sd / (r * r0)
    gd = 1.0 - (a / r) * (1.0 - cd)
    out = np.concatenate([f[..., None] * r0v[:, None, :] + g[..., None] * v0v[:, None, :],
                          fd[..., None] * r0v[:, None, :] + gd[..., None] * v0v[:, None, :]], axis=-1)
    return out[0] if one else out


def _hermite(y0, y1, h, u):
    """Cubic Hermite interpolation of a state [x, x'] (..., 6) known at u = 0 (y0) and u = 1 (y1),
    h the interval [s]: values and derivatives at u (K,) -> (K, ..., 6)."""
    u = np.asarray(u, dtype=float).reshape((-1,) + (1,) * np.ndim(y0))
    x0, d0, x1, d1 = y0[..., :3], y0[..., 3:] * h, y1[..., :3], y1[..., 3:] * h
    h00, h10, h01, h11 = 2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u, -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2
    g00, g10, g01, g11 = 6 * u ** 2 - 6 * u, 3 * u ** 2 - 4 * u + 1, -6 * u ** 2 + 6 * u, 3 * u ** 2 - 2 * u
    x = h00 * x0 + h10 * d0 + h01 * x1 + h11 * d1
    v = (g00 * x0 + g10 * d0 + g01 * x1 + g11 * d1) / h
    return np.concatenate([x, v], axis=-1)


def _rel_rsw_many(chief, rho):
    """Relative RSW states (K, N, 6) of ECI relative states rho (K, N, 6) = deputy - chief, from
    the chief's ECI states (K, 6) (eci_to_rsw, vectorized over K)."""
    r, v = chief[:, :3], chief[:, 3:]
    rh = r / np.linalg.norm(r, axis=1)[:, None]
    h = np.cross(r, v)
    wh = h / np.linalg.norm(h, axis=1)[:, None]
    sh = np.cross(wh, rh)
    C = np.stack([rh, sh, wh], axis=2)  # (K, 3, 3), columns r, s, w
    w = h / np.einsum("ki,ki->k", r, r)[:, None]
    dr = rho[..., :3]
    dv = rho[..., 3:] - np.cross(w[:, None, :], dr)
    return np.concatenate([np.einsum("kni,kij->knj", dr, C), np.einsum("kni,kij->knj", dv, C)], axis=-1)


class _ChiefArc:
    """The chief's states inside a segment [s0, s1] of known end states c0, c1: its two-body
    motion from s0 plus a cubic Hermite of the rest (the perturbations' displacement, < 0.05 m
    over 120 s and smooth), so within ~1e-8 m and 1e-11 m/s of the integrated chief."""

    def __init__(self, c0, c1, s0, s1, mu):
        self.c0, self.c1, self.s0, self.s1, self.mu = c0, c1, s0, s1, mu

    def at(self, times):
        """(K, 6) ECI states at times (K,) in [s0, s1]."""
        h = self.s1 - self.s0
        kep = _kepler_states(self.c0, np.append(times - self.s0, h), self.mu)
        return kep[:-1] + _hermite(np.zeros(6), self.c1 - kep[-1], h, (times - self.s0) / h)


class _PieceNodes:
    """Gauss-Legendre nodes of the pieces [ta_j, tb_j] of a segment and the exact commanded
    ECI accelerations there (``a``, (N, M, 3)): command b_j held in the chief's rotating frame
    from the piece's start, as the "cycles" stepping holds it (RSW axes of the chief at ta_j
    turned by the osculating true-anomaly advance, :func:`_phi_series`). ``w`` time weights
    (M,), ``tau`` times (M,). ``chief`` None: no thrust (a = 0)."""

    def __init__(self, ta, tb, b, chief, mu):
        L = tb - ta
        self.tau = (ta[:, None] + L[:, None] * _GL_S).ravel()
        self.w = (L[:, None] * _GL_W).ravel()
        n = b.shape[1]
        self.a = np.zeros((n, self.tau.size, 3))
        if chief is None:
            return
        starts = chief.at(ta)
        starts[0] = chief.c0
        # the RSW axes at a node: r_hat of the piece's two-body orbit there, w_hat of its plane
        kep = _kepler_states(starts, L[:, None] * _GL_S[None, :], mu)[..., :3]  # (J, k, 3)
        rh = kep / np.linalg.norm(kep, axis=-1)[..., None]
        h = np.cross(starts[:, :3], starts[:, 3:])
        wh = h / np.linalg.norm(h, axis=-1)[:, None]
        sh = np.cross(wh[:, None, :], rh)
        a = (b[:, :, None, 0:1] * rh[:, None] + b[:, :, None, 1:2] * sh[:, None]
             + b[:, :, None, 2:3] * wh[:, None, None, :])  # (J, N, k, 3)
        self.a = a.transpose(1, 0, 2, 3).reshape(n, -1, 3)

class TruthSim:
    """Step-by-step truth simulator of a chief and N deputies (see the module docstring).

    Parameters
    ----------
    orbit : mapping or object with ``sma`` [m], ``ecc``, ``inc_deg``, ``raan_deg``, ``argp_deg``
        [deg] (e.g. ``Scenario.orbit``): the chief's Keplerian orbit, perigee at t = 0.
    masses : (N,) deputy masses [kg].
    initial_states : (N, 6) deputy relative states at ``t0`` in ``frame`` axes, d/dt velocities.
    t0 : start time [s since perigee].
    frame : ``"rsw"`` or ``"lvlh"``: default axes of states and commands.
    options : :class:`TruthOptions` (default: two-body, nothing random).
    seed : int, seeds the micrometeoroid and navigation streams (independent streams per deputy,
        so hit times do not depend on how the caller splits time into steps).
    mu : gravitational parameter [m^3/s^2] used to place the chief at t0 (true anomaly from
        Kepler's equation and the Keplerian state); default brahe's GM_EARTH, the value of
        brahe's gravity, so that the chief's osculating orbit is the nominal one.
    """

    def __init__(self, orbit, masses: Sequence[float], initial_states, t0: float = 0.0,
                 frame: str = "rsw", options: Optional[TruthOptions] = None, seed: int = 0,
                 mu: Optional[float] = None):
        bh = _bh()
        self.options = opts = options if options is not None else TruthOptions()
        opts.validate()
        self.frame = self._check_frame(frame)
        x0 = np.atleast_2d(np.asarray(initial_states, dtype=float))
        if x0.ndim != 2 or x0.shape[1] != 6:
            raise ValueError("initial_states must have shape (N, 6)")
        self.n = x0.shape[0]
        self.masses = _per_sc(masses, self.n, "masses")
        self.mu = brahe_gm_earth() if mu is None else float(mu)
        self.sma = float(_get(orbit, "sma"))
        self.ecc = float(_get(orbit, "ecc"))
        self.inc = np.radians(float(_get(orbit, "inc_deg")))
        self.raan = np.radians(float(_get(orbit, "raan_deg")))
        self.argp = np.radians(float(_get(orbit, "argp_deg")))
        self.t0 = float(t0)
        self._time = float(t0)
        _ensure_eop()
        y, mo, d, hh, mi, ss = opts.epoch_perigee_utc
        self._epoch_perigee = bh.Epoch.from_datetime(int(y), int(mo), int(d), int(hh), int(mi),
                                                     float(ss), 0.0, bh.TimeSystem.UTC)
        self._cfg_prop = (bh.NumericalPropagationConfig.with_method(bh.IntegrationMethod.RKN1210)
                          .with_rel_tol(opts.rel_tol).with_abs_tol(opts.abs_tol))
        if opts.stepping == "segments":  # a propagator restarted at a segment's end: first try a whole one
            self._cfg_prop = self._cfg_prop.with_initial_step(_SEGMENT_MAX)
        self._force = self._force_config()
        cd = _per_sc(opts.cd, self.n, "cd")
        cr = _per_sc(opts.cr, self.n, "cr")
        ad = _per_sc(opts.drag_area, self.n, "drag_area")
        asrp = _per_sc(opts.srp_area, self.n, "srp_area")
        self._params = [np.array([self.masses[i], ad[i], cd[i], asrp[i], cr[i]]) for i in range(self.n)]
        self._params_chief = np.array([self.masses.mean(), ad.mean(), cd.mean(), asrp.mean(), cr.mean()])
        # chief at t0 on the nominal Keplerian orbit
        th0 = float(_ref.time_to_true(self.sma, self.ecc, self.mu, self.t0))
        chief = _fr.kepler_to_eci(self.sma, self.ecc, self.inc, self.raan, self.argp, th0, self.mu)
        rel_rsw = x0 if self.frame == "rsw" else _fr.lvlh_to_rsw(x0)
        deps = _fr.rsw_to_eci(chief, rel_rsw)
        self._gm = brahe_gm_earth()
        self._segments = opts.stepping == "segments"
        self._thrust = [_SmoothThrust() if self._segments else _Thrust() for _ in range(self.n)]
        self._t_int = self._time  # time the propagators have reached [s]
        self._pending: list = []  # (t_start, t_end, a_rsw (N, 3)) propagated but not yet integrated
        self._samples = None  # [(t, relative RSW states)] at propagate() boundaries, once recording
        self._prop_chief = self._make_prop(chief, self._params_chief, None, self._time)
        self._props = [self._make_prop(deps[i], self._params[i], self._thrust[i], self._time) for i in range(self.n)]
        self._prop_t0 = [self._time] * (self.n + 1)  # initial time of each propagator [s]
        # random streams: one per deputy for micrometeoroids, one for navigation
        ss_ = np.random.SeedSequence(int(seed))
        kids = ss_.spawn(self.n + 1)
        self._rng_mm = [np.random.default_rng(k) for k in kids[: self.n]]
        self._rng_nav = np.random.default_rng(kids[self.n])
        self._next_hit = np.full(self.n, np.inf)
        if opts.micrometeoroids and opts.micrometeoroid_rate > 0.0:
            for i in range(self.n):
                self._next_hit[i] = self._time + self._rng_mm[i].exponential(1.0 / opts.micrometeoroid_rate)
        self._mm_log: list = []
        self.delta_v_thrust = np.zeros(self.n)  # integral of |commanded accel| dt [m/s]
        self._chief_cache = None
        self._changes = 0  # counts state changes (propagation chunks, hits): relative_states' cache key
        self._rel_cache = None

    # ---------------------------------------------------------------- set-up helpers
    @staticmethod
    def _check_frame(frame):
        if frame not in ("rsw", "lvlh"):
            raise ValueError("frame must be 'rsw' or 'lvlh'")
        return frame

    def _force_config(self):
        bh = _bh()
        o = self.options
        PI = bh.ParameterSource.parameter_index
        if o.gravity_degree == 0:
            grav = bh.GravityConfiguration.point_mass()
        else:
            order = o.gravity_degree if o.gravity_order is None else o.gravity_order
            grav = bh.GravityConfiguration.spherical_harmonic(int(o.gravity_degree), int(order))
        kw = {"gravity": grav}
        if o.third_body:
            kw["third_body"] = [bh.ThirdBodyConfiguration(bh.ThirdBody.SUN, bh.EphemerisSource.LowPrecision),
                                bh.ThirdBodyConfiguration(bh.ThirdBody.MOON, bh.EphemerisSource.LowPrecision)]
        if o.drag:
            kw["drag"] = bh.DragConfiguration(bh.AtmosphericModel.HARRIS_PRIESTER, PI(1), PI(2))
        if o.srp:
            kw["srp"] = bh.SolarRadiationPressureConfiguration(PI(3), PI(4), bh.EclipseModel.CONICAL)
        if o.drag or o.srp:
            kw["mass"] = PI(0)
        kw["frame_transform"] = (bh.FrameTransformationModel.FULL_EARTH_ROTATION if o.full_earth_rotation
                                 else bh.FrameTransformationModel.EARTH_ROTATION_ONLY)
        return bh.ForceModelConfig(**kw)

    def _epoch(self, t):
        return self._epoch_perigee + float(t)

    def _make_prop(self, state_eci, params, control, t):
        bh = _bh()
        p = bh.NumericalOrbitPropagator(self._epoch(t), np.asarray(state_eci, dtype=float),
                                        self._cfg_prop, self._force, params, control_input=control)
        p.set_trajectory_mode(bh.TrajectoryMode.DISABLED)
        return p

    # ---------------------------------------------------------------- state access
    @property
    def time(self) -> float:
        """Current time [s since the chief's perigee passage]."""
        return self._time

    def chief_eci(self) -> np.ndarray:
        """Chief ECI (GCRF) state [m, m/s], inertial velocity."""
        self._settle()
        return self._chief_now()

    def deputies_eci(self) -> np.ndarray:
        """(N, 6) deputy ECI states [m, m/s]."""
        self._settle()
        return self._deputies_now()

    def _chief_now(self) -> np.ndarray:
        return np.asarray(self._prop_chief.current_state(), dtype=float)[:6].copy()

    def _deputies_now(self) -> np.ndarray:
        return np.array([np.asarray(p.current_state(), dtype=float)[:6] for p in self._props])

    @property
    def micrometeoroid_log(self) -> list:
        """The hits applied so far (:class:`MicrometeoroidHit`, in time order)."""
        self._settle()
        return self._mm_log

    def record_boundary_states(self) -> None:
        """Start recording the true relative states at every :meth:`propagate` boundary (from
        now on, this instant included): :meth:`boundary_states` returns them."""
        self._samples = [(self._time, self.relative_states("rsw"))]

    def boundary_states(self, frame: Optional[str] = None):
        """(times (K,), states (K, N, 6)) recorded since :meth:`record_boundary_states`: true
        relative states in ``frame`` at that instant and at the end of every later
        :meth:`propagate` call."""
        frame = self._check_frame(frame or self.frame)
        self._settle()
        times = np.array([t for t, _ in self._samples])
        rel = np.array([x for _, x in self._samples])
        return times, (rel if frame == "rsw" else _fr.rsw_to_lvlh(rel))

    @property
    def true_anomaly(self) -> float:
        """The chief's osculating true anomaly [rad] (elements with brahe's GM, the truth's
        gravity), unwrapped consistently with ``true_anomaly_nominal`` (same revolution)."""
        th = _fr.eci_to_kepler(self.chief_eci(), brahe_gm_earth())["theta"]
        nom = self.true_anomaly_nominal
        return th + 2.0 * np.pi * np.round((nom - th) / (2.0 * np.pi))

    @property
    def true_anomaly_nominal(self) -> float:
        """True anomaly [rad] of the nominal Keplerian orbit at the current time (unwrapped)."""
        return float(_ref.time_to_true(self.sma, self.ecc, self.mu, self._time))

    @property
    def theta_dot(self) -> float:
        """The chief's h / r^2 [rad/s] now (to turn d/dt velocities into d/dtheta)."""
        return _fr.theta_dot(self.chief_eci())

    def relative_states(self, frame: Optional[str] = None) -> np.ndarray:
        """(N, 6) TRUE relative states [m, m/s] in ``frame`` ("rsw" | "lvlh"; default the
        simulator's), velocities d/dt in the chief's rotating frame."""
        frame = self._check_frame(frame or self.frame)
        # the closed loop asks twice per cycle (measurement, then history): the RSW state is
        # kept until the next propagation or micrometeoroid hit changes a state
        self._settle()
        if self._rel_cache is None or self._rel_cache[0] != self._changes:
            self._rel_cache = (self._changes, _fr.eci_to_rsw(self._chief_now(), self._deputies_now()))
        rel = self._rel_cache[1]
        return rel.copy() if frame == "rsw" else _fr.rsw_to_lvlh(rel)

    def measured_relative_states(self, frame: Optional[str] = None) -> np.ndarray:
        """Relative states as the guidance sees them: :meth:`relative_states` plus a fresh
        Gaussian navigation error (``position_sigma`` m, ``velocity_sigma`` m/s per component;
        isotropic, so the same in RSW and LVLH).  Equals the truth when both sigmas are 0
        (no random number is drawn then)."""
        x = self.relative_states(frame)
        o = self.options
        if o.position_sigma > 0.0 or o.velocity_sigma > 0.0:
            sig = np.array([o.position_sigma] * 3 + [o.velocity_sigma] * 3)
            x = x + self._rng_nav.normal(size=x.shape) * sig
        return x

    def skip_measurement(self) -> None:
        """Draw the navigation error of one :meth:`measured_relative_states` call and discard
        it (no state is needed): a caller that skips a measurement keeps the noise sequence of
        one that takes every one."""
        o = self.options
        if o.position_sigma > 0.0 or o.velocity_sigma > 0.0:
            self._rng_nav.normal(size=(self.n, 6))

    # ---------------------------------------------------------------- propagation
    def propagate(self, dt: float, accel_cmds=None, frame: Optional[str] = None) -> None:
        """Advance every spacecraft by ``dt`` [s] > 0.

        ``accel_cmds``: None (coast) or (N, 3) commanded thrust accelerations [m/s^2] in the
        chief's ``frame`` axes ("rsw" | "lvlh", default the simulator's), HELD CONSTANT IN THE
        CHIEF'S ROTATING FRAME over dt (the frame turns during dt; see :class:`_Thrust`).
        Micrometeoroid hits falling inside (t, t + dt] are applied at their own times.
        """
        dt = float(dt)
        if not dt > 0.0:
            raise ValueError("dt must be > 0")
        frame = self._check_frame(frame or self.frame)
        if accel_cmds is None:
            a = np.zeros((self.n, 3))
        else:
            a = np.asarray(accel_cmds, dtype=float).reshape(self.n, 3)
            if not np.all(np.isfinite(a)):
                raise ValueError("accel_cmds must be finite")
        a_rsw = a if frame == "rsw" else a @ _fr.T_LVLH_FROM_RSW
        t_end = self._time + dt
        if self._segments:
            self._pending.append((self._time, t_end, a_rsw.copy()))
            self._changes += 1
        else:
            while True:
                i_hit = int(np.argmin(self._next_hit))
                t_hit = self._next_hit[i_hit]
                t_stop = t_hit if t_hit <= t_end else t_end
                if t_stop > self._time:
                    self._advance(t_stop, a_rsw)
                if t_hit <= t_end:
                    self._apply_hit(i_hit, self._time)
                else:
                    break
        self._time = t_end
        self.delta_v_thrust += np.linalg.norm(a, axis=1) * dt
        if self._samples is not None and not self._segments:
            self._samples.append((t_end, self.relative_states("rsw")))

    def _advance(self, t_stop, a_rsw):
        on = [bool(np.any(a_rsw[i] != 0.0)) for i in range(self.n)]
        while self._time < t_stop:
            t_next = min(t_stop, self._time + _MAX_THRUST_CHUNK) if any(on) else t_stop
            if any(on):
                chief = self._chief_now()
                C = _fr.rsw_basis_eci(chief)
                h = t_next - self._time
                coef = _phi_series(chief, h, brahe_gm_earth())
                for i, th in enumerate(self._thrust):
                    th.set_chunk(a_rsw[i].copy(), on[i], self._time - self._prop_t0[i + 1], h, C, coef)
            else:
                for th in self._thrust:
                    th.on = False
            self._propagate_all(t_next)
            self._time = t_next

    def _propagate_all(self, t) -> None:
        """Every propagator to time t (one integrator stop)."""
        target = self._epoch(t)
        self._prop_chief.propagate_to(target)
        for p in self._props:
            p.propagate_to(target)
        self._changes += 1

    def _apply_hit(self, i, t):
        o = self.options
        rng = self._rng_mm[i]
        lo, hi = np.log(o.micrometeoroid_impulse_min), np.log(o.micrometeoroid_impulse_max)
        p = float(np.exp(rng.uniform(lo, hi)))
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        dv = u * p / self.masses[i]
        s = np.asarray(self._props[i].current_state(), dtype=float)[:6].copy()
        s[3:] += dv
        self._props[i] = self._make_prop(s, self._params[i], self._thrust[i], t)
        self._changes += 1
        self._prop_t0[i + 1] = t
        self._mm_log.append(MicrometeoroidHit(t, i, p, tuple(dv)))
        self._next_hit[i] = t + rng.exponential(1.0 / o.micrometeoroid_rate)


    # ------------------------------------------------------------ "segments" stepping
    def _settle(self) -> None:
        """Integrate what :meth:`propagate` recorded ("segments" stepping; nothing to do with
        "cycles")."""
        if self._pending:
            pieces, self._pending = self._pending, []
            self._flush(pieces)

    def _flush(self, pieces) -> None:
        """Integrate the recorded commands: segments of at most _SEGMENT_MAX s, cut at the
        micrometeoroid hits; the relative states at the pieces' ends are recorded when asked."""
        seg, s0 = [], self._t_int
        s_max = s0 + self._segment_length()
        last = pieces[-1][1]
        for ta, tb, a in pieces:
            t = ta
            while t < tb:
                t_hit = float(np.min(self._next_hit))
                t_cut = min(tb, s_max, t_hit)
                seg.append((t, t_cut, a, t_cut == tb))
                t = t_cut
                if t_cut == t_hit or t_cut == s_max or t_cut == last:
                    samples = self._integrate_segment(s0, t_cut, seg)
                    while float(np.min(self._next_hit)) <= t_cut:
                        self._apply_hit(int(np.argmin(self._next_hit)), t_cut)
                    if self._samples is not None:
                        self._samples.extend(samples)
                        if seg[-1][3]:
                            self._samples.append((t_cut, _fr.eci_to_rsw(self._chief_now(), self._deputies_now())))
                    seg, s0 = [], t_cut
                    s_max = s0 + self._segment_length()

    def _segment_length(self) -> float:
        """Longest segment from now [s]: _SEGMENT_MAX, or less where the chief's frame would
        turn by more than _SEGMENT_TURN (near perigee)."""
        return min(_SEGMENT_MAX, _SEGMENT_TURN / _fr.theta_dot(self._chief_now()))

    def _integrate_segment(self, s0, s1, seg) -> list:
        """Integrate [s0, s1] (pieces ``seg`` of piecewise-constant rotating-frame commands):
        brahe carries a smooth fit of the commands (:func:`_fit_smooth`, no stop at the
        pieces' ends), the residual (exact command minus fit, small) is added to the deputies'
        states at s1 through the linearized motion (gravity gradient included), and the
        relative states at the interior pieces' ends are interpolated (docs/truth.md,
        "Stepping"). Returns those interior samples [(t, relative RSW states)]."""
        h = s1 - s0
        c0, x0 = self._chief_now(), self._deputies_now()
        ta = np.array([p[0] for p in seg])
        tb = np.array([p[1] for p in seg])
        b = np.array([p[2] for p in seg])  # (J, N, 3) RSW
        on = np.any(b != 0.0, axis=(0, 2))
        polys = [_fit_smooth((ta - s0) / h, (tb - s0) / h, b[:, i]) for i in range(self.n)]
        frame = (_fr.rsw_basis_eci(c0), _phi_series(c0, h, self._gm)) if on.any() else None
        for i, th in enumerate(self._thrust):
            if on[i]:
                th.set_segment(True, s0 - self._prop_t0[i + 1], h, frame[0], frame[1], polys[i])
            else:
                th.on = False
        self._propagate_all(s1)
        self._t_int = s1
        c1, x1 = self._chief_now(), self._deputies_now()
        interior = np.array([k for k in range(len(seg)) if seg[k][3] and tb[k] < s1], dtype=int)
        if not on.any() and not interior.size:
            return []
        chief = _ChiefArc(c0, c1, s0, s1, self._gm)
        nodes = _PieceNodes(ta, tb, b, chief if on.any() else None, self._gm)
        if on.any():
            x1 = self._add_residual(x0, x1, s0, s1, nodes, polys, frame, on)
        if not interior.size:
            return []
        return self._interpolate(chief, x0, x1, nodes, tb[interior])

    def _add_residual(self, x0, x1, s0, s1, nodes, polys, frame, on):
        """Deputy states at s1 with the effect of (exact command - smooth fit) added:
        dx(s1) = int Phi(s1, tau) [0; da(tau)] dtau, Phi of the linearized motion to second order
        in the gravity gradient G (at the deputy's position at s0; G s^2 / 2 < 3e-5 over 120 s, the
        neglected terms < 1e-9 of dx). Restarts the propagators of the corrected deputies."""
        h = s1 - s0
        s = (nodes.tau - s0) / h
        deg = max(p.shape[1] for p in polys)
        P = np.array([np.pad(p, ((0, 0), (deg - p.shape[1], 0))) for p in polys])  # (N, 3, deg), highest first
        V = s[:, None] ** np.arange(deg - 1, -1, -1)[None, :]  # (M, deg)
        p_rsw = np.einsum("nkd,md->nmk", P, V)
        da = nodes.a - _rotate_rsw(frame[0], np.polyval(frame[1], s)[None, :], p_rsw)  # (N, M, 3)
        r = x0[:, :3]
        rn = np.linalg.norm(r, axis=1)
        G = (self._gm / rn ** 3)[:, None, None] * (3.0 * np.einsum("ni,nj->nij", r, r) / (rn * rn)[:, None, None]
                                                   - np.eye(3))
        gda = np.einsum("nij,nmj->nmi", G, da)
        w, sig = nodes.w, s1 - nodes.tau
        dv = np.einsum("m,nmi->ni", w, da) + np.einsum("m,nmi->ni", w * sig * sig / 2.0, gda)
        dr = np.einsum("m,nmi->ni", w * sig, da) + np.einsum("m,nmi->ni", w * sig ** 3 / 6.0, gda)
        x1 = x1.copy()
        for i in range(self.n):
            if on[i]:
                x1[i, :3] += dr[i]
                x1[i, 3:] += dv[i]
                self._props[i] = self._make_prop(x1[i], self._params[i], self._thrust[i], s1)
                self._prop_t0[i + 1] = s1
        return x1

    def _interpolate(self, chief, x0, x1, nodes, times):
        """Relative RSW states at interior times of a segment: the chief by :class:`_ChiefArc`;
        each deputy's relative ECI state as the free response to its exact commands plus a
        cubic Hermite of the rest (the relative gravity, smooth): below 1e-6 m and 1e-9 m/s
        over 120 s (docs/truth.md)."""
        c0, c1, s0, s1 = chief.c0, chief.c1, chief.s0, chief.s1
        h = s1 - s0
        free = self._free_response(nodes.a, nodes.w, nodes.tau, times, nodes.tau[None, :] < times[:, None])
        free1 = self._free_response(nodes.a, nodes.w, nodes.tau, np.array([s1]), np.ones((1, len(nodes.tau)), bool))[0]
        rho = _hermite(x0 - c0, x1 - c1 - free1, h, (times - s0) / h) + free
        return [(float(t), r) for t, r in zip(times, _rel_rsw_many(chief.at(times), rho))]

    @staticmethod
    def _free_response(a_nodes, w, tau, times, mask):
        """(K, N, 6) [int (t - tau) a dtau, int a dtau] over the masked nodes, at each time t."""
        sig = (times[:, None] - tau[None, :]) * mask * w[None, :]  # (K, M)
        wm = mask * w[None, :]
        return np.concatenate([np.einsum("km,nmi->kni", sig, a_nodes), np.einsum("km,nmi->kni", wm, a_nodes)],
                              axis=-1)


def measure_speed(options: Optional[TruthOptions] = None, hours: float = 1.0, step: float = 10.0,
                  n_deputies: int = 3, thrust: float = 1e-5) -> dict:
    """Wall time of the truth model on the GTO window: N deputies ~km from the chief, stepping
    ``step`` s with a constant commanded acceleration ``thrust`` [m/s^2] (as the closed loop
    would).  Returns seconds per simulated hour, total and per spacecraft (N + 1, chief
    included)."""
    opts = options if options is not None else TruthOptions(gravity_degree=8, third_body=True,
                                                             srp=True, drag=True, micrometeoroids=True)
    orbit = {"sma": 26624.1e3, "ecc": 0.7304, "inc_deg": 7.0, "raan_deg": 0.0, "argp_deg": -90.0}
    rng = np.random.default_rng(1)
    x0 = np.hstack([rng.uniform(-3e3, 3e3, (n_deputies, 3)), rng.uniform(-0.1, 0.1, (n_deputies, 3))])
    t_build = _time.perf_counter()
    sim = TruthSim(orbit, [150.0] * n_deputies, x0, t0=14416.94, options=opts, seed=3)
    t_start = _time.perf_counter()
    cmd = np.full((n_deputies, 3), thrust)
    nsteps = int(round(hours * 3600.0 / step))
    for _ in range(nsteps):
        sim.propagate(step, cmd)
    sim.relative_states()  # the "segments" stepping integrates when a state is asked for
    wall = _time.perf_counter() - t_start
    per_hour = wall / (nsteps * step / 3600.0)
    return {"construct_s": t_start - t_build, "s_per_sim_hour": per_hour,
            "s_per_sim_hour_per_spacecraft": per_hour / (n_deputies + 1), "steps": nsteps, "step_s": step}
