"""Independent numpy/scipy reference ("oracle") for ffcore's energy-optimal planner.

This module re-implements, from the paper only and never from the C sources, the method of
Cho, Park & Choi (2008), *Application of Analytic Solution in Relative Motion to Spacecraft
Formation Flying in Elliptic Orbit*, JASS 25(3): the Tschauner-Hempel (TH) equations in pseudo
coordinates (eqs. 1-6), the Yamanaka-Ankersen fundamental matrix (16), the adjoint matrix
Psi~ (22), the constant C~ (23), the inverse-free Phi~^-1 = C~^-1 Psi~^T (24), the optimal
thrust (25), S~ (29), K~ (30), J (31) and the state (32).  It also provides checks that do not
use the closed form at all: the physical TH equations integrated with DOP853, a numerical
solution of the Euler-Lagrange two-point boundary-value problem in physical coordinates
(scipy.integrate.solve_bvp), and a direct-transcription QP (OSQP, benchmark only).

It imports only numpy and scipy (osqp lazily, inside :func:`qp_transcription`) and nothing
else from ffcore, so it works without the C extension.

Conventions (everywhere in this module)
---------------------------------------
* Frame: RSW / Hill / LVLH of the chief: x radial (outward), y along-track, z along the orbital
  angular momentum.
* Physical state ``xi = [x, y, z, vx, vy, vz]`` in m and m/s, velocities being time derivatives
  in the rotating frame.  Thrust ``T`` (acceleration) in m/s^2, RSW axes.
* Independent variable: true anomaly theta [rad] of the chief, unwrapped (theta may exceed 2 pi
  for multi-revolution manoeuvres).  Time is measured from perigee passage (theta = 0).
* Pseudo state ``xi~ = [r~, r~']`` with r~ = (rho/Gamma) r, ' = d/dtheta (eqs. 2, 6).
* rho = 1 + e cos(theta), Gamma = h^{3/2}/mu [s^{1/2}], theta_dot = rho^2/Gamma^2,
  Omega(theta) = int_{theta0}^{theta} dphi/rho^2 = (M(theta) - M(theta0)) / (1-e^2)^{3/2}.
* Cost J = 1/2 int_{theta0}^{thetaf} T.T dtheta, an integral over TRUE ANOMALY, unit
  m^2/s^4 (per radian).

Errata applied (from /work/shared/papers/README.md, checked numerically there and in
tests/python/test_reference.py)
-----------------------------------------------------------------------------------------
* Eq. (16) used as printed, with c' = -(sin th + e sin 2th), s' = cos th + e cos 2th, Omega
  measured from the start of the manoeuvre theta0 (closed form via the mean anomaly).
* Eq. (21) lists Phi~2 twice: lambda_v = [Phi~1; Phi~2; Phi~3] Lambda0 (Phi~_A = rows 1-3).
* Eq. (22): Phi~_B = [2 Phi~2 - Phi~4; -2 Phi~1 - Phi~5; -Phi~6]; the numeric matrix printed
  in (22) is right and is what :func:`psi` implements (the row identity is a test).
* Eq. (23): in C~^-1 the third row lost its zeros; (1-e^2) C~^-1 row 3 is [0 0 0 0 0 e^2-1]
  and row 6 is [0 0 1-e^2 0 0 0].
* Eq. (32), last matrix: the velocity row is [e sin th / Gamma, rho / Gamma] as in eq. (6).
* J is an integral over true anomaly (m^2/s^4).

Quadrature for S~ (eq. 29)
--------------------------
S~ is integrated in the eccentric anomaly E (dtheta = rho / sqrt(1-e^2) dE).  In E every
entry of Phi~_A has at most (1 - e cos E)^2 in its denominator, so the integrand
Phi~_A^T Phi~_A / rho^6 dtheta/dE is a trigonometric polynomial in E times a polynomial in
E (through Omega): entire and periodic-like, ideal for Gauss-Legendre.  Methods:
``"gl"`` (composite Gauss-Legendre on equal panels in E, the default), ``"quad"`` (adaptive
Gauss-Kronrod, scipy.integrate.quad_vec, in E), ``"quad_theta"`` (quad_vec directly in theta,
no change of variable: the most independent scheme) and ``"truth"`` (GL, 48 nodes on panels
of at most pi/16 in E: converged to rounding; use as the accurate reference).
"""
from __future__ import annotations

import functools as _functools
import time as _time
from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np
import scipy.integrate as _si
import scipy.linalg as _sla

__all__ = [
    "MU_EARTH",
    "orbit_constants",
    "true_to_ecc",
    "ecc_to_true",
    "true_to_mean",
    "mean_to_true",
    "time_to_true",
    "true_to_time",
    "omega",
    "a_tilde",
    "phi",
    "psi",
    "c_matrix",
    "c_inverse",
    "phi_inverse",
    "to_pseudo",
    "from_pseudo",
    "s_matrix",
    "RefPlan",
    "plan",
    "th_matrix",
    "th_rhs_physical",
    "integrate_th",
    "ocp_hamiltonian",
    "ocp_costate_rhs",
    "ocp_optimal_thrust",
    "BVPSolution",
    "solve_ocp_bvp",
    "QPResult",
    "qp_transcription",
]

MU_EARTH = 3.986004418e14  #: Earth's gravitational parameter [m^3/s^2]
_TWO_PI = 2.0 * np.pi


# --------------------------------------------------------------------------------------------
# Orbit constants and anomalies
# --------------------------------------------------------------------------------------------
def _check_ecc(ecc: float) -> float:
    ecc = float(ecc)
    if not (0.0 <= ecc < 1.0):
        raise ValueError(f"eccentricity must be in [0, 1), got {ecc!r}")
    return ecc


def orbit_constants(sma_m: float, ecc: float, mu_m3s2: float = MU_EARTH) -> dict:
    """Constants of the chief's Keplerian orbit.

    Parameters: semi-major axis ``sma_m`` [m], eccentricity ``ecc`` [-] in [0, 1),
    gravitational parameter ``mu_m3s2`` [m^3/s^2].

    Returns a dict with ``n`` mean motion [rad/s], ``p`` semi-latus rectum [m], ``h`` specific
    angular momentum [m^2/s] and ``gamma`` = Gamma = h^{3/2}/mu [s^{1/2}] (paper, after eq. 1),
    so that theta_dot = rho^2 / Gamma^2 and mu/r^3 = rho^3 / Gamma^4.
    """
    ecc = _check_ecc(ecc)
    a = float(sma_m)
    mu = float(mu_m3s2)
    if not (a > 0.0 and mu > 0.0):
        raise ValueError("sma_m and mu_m3s2 must be positive")
    n = np.sqrt(mu / a**3)
    p = a * (1.0 - ecc * ecc)
    h = np.sqrt(mu * p)
    return {"n": n, "p": p, "h": h, "gamma": h**1.5 / mu}


def _split_rev(angle):
    """angle = 2 pi k + r with r in [-pi, pi] (k integer, as float)."""
    angle = np.asarray(angle, dtype=float)
    k = np.round(angle / _TWO_PI)
    return k, angle - _TWO_PI * k


def true_to_ecc(ecc: float, theta):
    """Eccentric anomaly E [rad] from true anomaly theta [rad], unwrapped across revolutions
    (E = theta at every multiple of pi; continuous and increasing).  Vectorized."""
    ecc = _check_ecc(ecc)
    k, r = _split_rev(theta)
    E = 2.0 * np.arctan2(np.sqrt(1.0 - ecc) * np.sin(0.5 * r), np.sqrt(1.0 + ecc) * np.cos(0.5 * r))
    return E + _TWO_PI * k


def ecc_to_true(ecc: float, E):
    """True anomaly theta [rad] from eccentric anomaly E [rad], unwrapped.  Vectorized."""
    ecc = _check_ecc(ecc)
    k, r = _split_rev(E)
    th = 2.0 * np.arctan2(np.sqrt(1.0 + ecc) * np.sin(0.5 * r), np.sqrt(1.0 - ecc) * np.cos(0.5 * r))
    return th + _TWO_PI * k


def true_to_mean(ecc: float, theta):
    """Mean anomaly M = E - e sin E [rad] from true anomaly theta [rad], unwrapped.  Vectorized."""
    E = true_to_ecc(ecc, theta)
    return E - ecc * np.sin(E)


def _kepler_E(ecc: float, M):
    """Solve Kepler's equation E - e sin E = M (unwrapped), vectorized Newton iteration."""
    k, Mr = _split_rev(M)
    E = Mr + 0.85 * ecc * np.sign(np.sin(Mr))  # Danby's starting value, |Mr| <= pi
    for _ in range(60):
        f = E - ecc * np.sin(E) - Mr
        dE = f / (1.0 - ecc * np.cos(E))
        E = np.clip(E - dE, -np.pi, np.pi)
        if np.all(np.abs(dE) <= 4e-16 * (1.0 + np.abs(E))):
            break
    f = E - ecc * np.sin(E) - Mr  # one polishing step
    E = E - f / (1.0 - ecc * np.cos(E))
    return E + _TWO_PI * k


def mean_to_true(ecc: float, M):
    """True anomaly theta [rad] from mean anomaly M [rad] (Kepler's equation), unwrapped
    across revolutions.  Vectorized."""
    ecc = _check_ecc(ecc)
    return ecc_to_true(ecc, _kepler_E(ecc, np.asarray(M, dtype=float)))


def time_to_true(sma: float, ecc: float, mu: float, t):
    """True anomaly theta [rad] at time t [s] since perigee passage (theta = 0 at t = 0)."""
    n = orbit_constants(sma, ecc, mu)["n"]
    return mean_to_true(ecc, n * np.asarray(t, dtype=float))


def true_to_time(sma: float, ecc: float, mu: float, theta):
    """Time since perigee passage t [s] at true anomaly theta [rad] (unwrapped)."""
    n = orbit_constants(sma, ecc, mu)["n"]
    return true_to_mean(ecc, theta) / n


def omega(theta, theta0, ecc):
    """Omega(theta) = int_{theta0}^{theta} dphi / rho(phi)^2 = (t - t0)/Gamma^2 (eq. 17) [-],
    in closed form (M(theta) - M(theta0)) / (1-e^2)^{3/2}.  Vectorized over theta."""
    ecc = _check_ecc(ecc)
    return (true_to_mean(ecc, theta) - true_to_mean(ecc, theta0)) / (1.0 - ecc * ecc) ** 1.5


# --------------------------------------------------------------------------------------------
# Pseudo-coordinate matrices of the paper
# --------------------------------------------------------------------------------------------
def a_tilde(theta, ecc):
    """System matrix A~(theta) of the pseudo TH equations xi~' = A~ xi~ + B~ u~ (eq. 5),
    shape (6, 6) or (K, 6, 6) for array theta [rad]."""
    th = np.asarray(theta, dtype=float)
    rho = 1.0 + ecc * np.cos(th)
    A = np.zeros(th.shape + (6, 6))
    A[..., 0, 3] = A[..., 1, 4] = A[..., 2, 5] = 1.0
    A[..., 3, 0] = 3.0 / rho
    A[..., 5, 2] = -1.0
    A[..., 3, 4] = 2.0
    A[..., 4, 3] = -2.0
    return A


def _phi_core(ct, st, Om, ecc, rows=6):
    """Yamanaka-Ankersen Phi~ (eq. 16) from cos(theta), sin(theta) and Omega (same shapes).
    rows=3 returns only Phi~_A (rows 1-3)."""
    e = ecc
    rho = 1.0 + e * ct
    s = rho * st
    c = rho * ct
    F = np.zeros(np.shape(ct) + (rows, 6), dtype=np.result_type(ct, Om))  # longdouble in, longdouble out
    F[..., 0, 1] = -c
    F[..., 0, 3] = -s
    F[..., 0, 4] = 3.0 * e * s * Om - 2.0
    F[..., 1, 0] = 1.0
    F[..., 1, 1] = s * (1.0 + 1.0 / rho)
    F[..., 1, 3] = -c * (1.0 + 1.0 / rho)
    F[..., 1, 4] = 3.0 * rho * rho * Om
    F[..., 2, 2] = ct  # c / rho
    F[..., 2, 5] = st  # s / rho
    if rows == 6:
        s2 = 2.0 * st * ct
        c2 = 2.0 * ct * ct - 1.0
        cp = -(st + e * s2)  # c' = dc/dtheta
        sp = ct + e * c2  # s' = ds/dtheta
        F[..., 3, 1] = -cp
        F[..., 3, 3] = -sp
        F[..., 3, 4] = 3.0 * e * (sp * Om + s / (rho * rho))
        F[..., 4, 1] = 2.0 * c - e
        F[..., 4, 3] = 2.0 * s
        F[..., 4, 4] = 3.0 * (1.0 - 2.0 * e * s * Om)
        F[..., 5, 2] = -st
        F[..., 5, 5] = ct
    return F


def phi(theta, theta0, ecc):
    """Fundamental matrix Phi~(theta) of the pseudo TH equations (eq. 16, Yamanaka & Ankersen
    2002) with Omega measured from theta0.  theta, theta0 in rad (theta may be an array);
    returns (6, 6) or (K, 6, 6), dimensionless pseudo units."""
    ecc = _check_ecc(ecc)
    th = np.asarray(theta, dtype=float)
    return _phi_core(np.cos(th), np.sin(th), omega(th, theta0, ecc), ecc)


def psi(theta, theta0, ecc):
    """Fundamental matrix Psi~(theta) of the adjoint system (eq. 22, numeric matrix as printed,
    which equals [2Phi~2 - Phi~4; -2Phi~1 - Phi~5; -Phi~6; Phi~1; Phi~2; Phi~3]).
    Returns (6, 6) or (K, 6, 6)."""
    e = _check_ecc(ecc)
    th = np.asarray(theta, dtype=float)
    ct, st = np.cos(th), np.sin(th)
    Om = omega(th, theta0, e)
    rho = 1.0 + e * ct
    s = rho * st
    c = rho * ct
    P = np.zeros(th.shape + (6, 6))
    P[..., 0, 0] = 2.0
    P[..., 0, 1] = 3.0 * st  # 3 s / rho
    P[..., 0, 3] = -e - 3.0 * ct  # -e - 3 c / rho
    P[..., 0, 4] = 3.0 * Om * (3.0 * rho + e * e - 1.0) - 3.0 * e * s / (rho * rho)
    P[..., 1, 1] = e
    P[..., 1, 4] = 1.0
    P[..., 2, 2] = st
    P[..., 2, 5] = -ct
    P[..., 3:6, :] = _phi_core(ct, st, Om, e, rows=3)
    return P


def c_matrix(ecc):
    """Constant C~ = Psi~^T Phi~ (eq. 23), (6, 6)."""
    e = _check_ecc(ecc)
    return np.array(
        [
            [0.0, -e, 0.0, 0.0, -1.0, 0.0],
            [e, 0.0, 0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            [0.0, -1.0, 0.0, 0.0, -e, 0.0],
            [1.0, 0.0, 0.0, e, 0.0, 0.0],
            [0.0, 0.0, -1.0, 0.0, 0.0, 0.0],
        ]
    )


def c_inverse(ecc):
    """C~^-1 (eq. 23 with the README erratum on rows 3 and 6), (6, 6)."""
    e = _check_ecc(ecc)
    q = 1.0 - e * e
    return (
        np.array(
            [
                [0.0, -e, 0.0, 0.0, 1.0, 0.0],
                [e, 0.0, 0.0, -1.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, 0.0, 0.0, e * e - 1.0],
                [0.0, 1.0, 0.0, 0.0, -e, 0.0],
                [-1.0, 0.0, 0.0, e, 0.0, 0.0],
                [0.0, 0.0, q, 0.0, 0.0, 0.0],
            ]
        )
        / q
    )


def phi_inverse(theta, theta0, ecc):
    """Phi~^-1(theta) = C~^-1 Psi~^T(theta) (eq. 24), no matrix inversion.  (6,6) or (K,6,6)."""
    P = psi(theta, theta0, ecc)
    return c_inverse(ecc) @ np.swapaxes(P, -1, -2)


def to_pseudo(theta, xi, ecc, gamma):
    """Physical RSW state xi = [r (m), v (m/s)] -> pseudo state [r~, r~'] (eqs. 2, 6).
    theta [rad] scalar or (K,), xi (6,) or (K, 6); gamma = Gamma [s^1/2]."""
    th = np.asarray(theta, dtype=float)[..., None]
    xi = np.asarray(xi, dtype=float)
    rho = 1.0 + ecc * np.cos(th)
    rt = rho / gamma * xi[..., :3]
    vt = (gamma * xi[..., 3:] - ecc * np.sin(th) * rt) / rho
    return np.concatenate([rt, vt], axis=-1)


def from_pseudo(theta, xit, ecc, gamma):
    """Pseudo state [r~, r~'] -> physical RSW state [r (m), v (m/s)] (eq. 6 / 32 with the
    erratum: v = e sin(theta)/Gamma r~ + rho/Gamma r~')."""
    th = np.asarray(theta, dtype=float)[..., None]
    xit = np.asarray(xit, dtype=float)
    rho = 1.0 + ecc * np.cos(th)
    r = gamma / rho * xit[..., :3]
    v = (ecc * np.sin(th) * xit[..., :3] + rho * xit[..., 3:]) / gamma
    return np.concatenate([r, v], axis=-1)


# --------------------------------------------------------------------------------------------
# S~ (eq. 29)
# --------------------------------------------------------------------------------------------
def _s_integrand_E(E, M0, ecc):
    """Integrand of S~ in the eccentric anomaly: Phi~_A^T Phi~_A / rho^6 * dtheta/dE, (..., 6, 6)."""
    e = ecc
    q = 1.0 - e * e
    cE, sE = np.cos(E), np.sin(E)
    den = 1.0 - e * cE
    ct = (cE - e) / den
    st = np.sqrt(q) * sE / den
    rho = q / den
    Om = (E - e * sE - M0) / q**1.5
    A = _phi_core(ct, st, Om, e, rows=3)
    w = 1.0 / (rho**5 * np.sqrt(q))
    return np.einsum("...,...ki,...kj->...ij", w, A, A)


def _s_integrand_theta(th, theta0, ecc):
    A = _phi_core(np.cos(th), np.sin(th), omega(th, theta0, ecc), ecc, rows=3)
    rho = 1.0 + ecc * np.cos(th)
    return np.einsum("...,...ki,...kj->...ij", rho**-6, A, A)


@_functools.lru_cache(maxsize=32)
def _leggauss(n):
    """Gauss-Legendre nodes and weights on [-1, 1] (cached; read-only arrays)."""
    x, w = np.polynomial.legendre.leggauss(int(n))
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


def _gl_increments(Ea, Eb, M0, ecc, nodes, panel):
    """int_{Ea_i}^{Eb_i} integrand dE for every interval i, composite GL: each interval split
    into ceil(|Eb-Ea|/panel) equal panels with `nodes` Gauss-Legendre nodes.  (N, 6, 6)."""
    x, w = _leggauss(int(nodes))
    Ea = np.asarray(Ea, float)
    Eb = np.asarray(Eb, float)
    npan = np.maximum(1, np.ceil(np.abs(Eb - Ea) / panel - 1e-12)).astype(int)
    idx = np.repeat(np.arange(Ea.size), npan)  # interval of each panel
    j = np.arange(idx.size) - np.repeat(np.cumsum(npan) - npan, npan)  # panel number within
    h = (Eb - Ea)[idx] / npan[idx]
    a = Ea[idx] + j * h
    Enodes = a[:, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)  # (P, n)
    F = _s_integrand_E(Enodes, M0, ecc)  # (P, n, 6, 6)
    panel_int = np.einsum("n,pnij->pij", w, F) * (0.5 * h)[:, None, None]
    starts = np.cumsum(npan) - npan
    return np.add.reduceat(panel_int, starts, axis=0)


_TRUTH = {"nodes": 48, "panel": np.pi / 16}


def s_matrix(theta0, theta, ecc, method="gl", nodes=16, panel=np.pi / 2, epsrel=1e-13):
    """S~(theta) = int_{theta0}^{theta} Phi~_A^T Phi~_A / rho^6 dphi (eq. 29), symmetric (6,6),
    dimensionless, with Phi~ from theta0 (Omega(theta0) = 0).

    theta [rad] scalar -> (6, 6); array (K,) -> (K, 6, 6) (any order; theta < theta0 gives the
    signed integral).  ``method``:
      * ``"gl"``: composite Gauss-Legendre in the eccentric anomaly, ``nodes`` per panel, equal
        panels of at most ``panel`` rad of E (vectorized; for arrays the increments between
        sorted abscissae are accumulated);
      * ``"quad"``: adaptive scipy.integrate.quad_vec in E (``epsrel``);
      * ``"quad_theta"``: adaptive quad_vec directly in theta, no change of variable;
      * ``"truth"``: GL with 48 nodes on panels <= pi/16 in E (converged to rounding).
    """
    e = _check_ecc(ecc)
    th = np.asarray(theta, dtype=float)
    scalar = th.ndim == 0
    thv = np.atleast_1d(th).ravel()
    pts = np.unique(np.concatenate([[float(theta0)], thv]))
    i0 = int(np.searchsorted(pts, float(theta0)))
    if method in ("gl", "truth"):
        if method == "truth":
            nodes, panel = _TRUTH["nodes"], _TRUTH["panel"]
        Ep = true_to_ecc(e, pts)
        M0 = true_to_mean(e, theta0)
        if pts.size > 1:
            inc = _gl_increments(Ep[:-1], Ep[1:], M0, e, nodes, panel)
        else:
            inc = np.zeros((0, 6, 6))
    elif method == "quad":
        Ep = true_to_ecc(e, pts)
        M0 = true_to_mean(e, theta0)
        inc = np.array(
            [
                _si.quad_vec(lambda E: _s_integrand_E(E, M0, e), a, b, epsabs=0.0, epsrel=epsrel, limit=2000)[0]
                for a, b in zip(Ep[:-1], Ep[1:])
            ]
        ).reshape(-1, 6, 6)
    elif method == "quad_theta":
        # split at multiples of pi so each piece is smooth and not too long
        inc = []
        for a, b in zip(pts[:-1], pts[1:]):
            cuts = np.arange(np.ceil(a / np.pi), np.floor(b / np.pi) + 1) * np.pi
            br = np.unique(np.concatenate([[a], cuts[(cuts > a) & (cuts < b)], [b]]))
            acc = np.zeros((6, 6))
            for u, v in zip(br[:-1], br[1:]):
                acc += _si.quad_vec(lambda t: _s_integrand_theta(t, theta0, e), u, v,
                                    epsabs=0.0, epsrel=epsrel, limit=2000)[0]
            inc.append(acc)
        inc = np.array(inc).reshape(-1, 6, 6)
    else:
        raise ValueError(f"unknown method {method!r}")
    cum = np.concatenate([np.zeros((1, 6, 6)), np.cumsum(inc, axis=0)], axis=0)
    cum = cum - cum[i0]
    S = cum[np.searchsorted(pts, thv)]
    S = 0.5 * (S + np.swapaxes(S, -1, -2))
    if scalar:
        return S[0]
    return S.reshape(th.shape + (6, 6))


# --------------------------------------------------------------------------------------------
# Closed-form plan (eqs. 25-32)
# --------------------------------------------------------------------------------------------
@dataclass
class RefPlan:
    """Closed-form energy-optimal reconfiguration (reference).

    Attributes: ``cost`` J [m^2/s^4] (eq. 31); ``lambda0`` Lambda~_0 (6,) (eq. 28, pseudo
    units: T = -(Gamma^3/rho^3) Phi~_A Lambda~_0 is in m/s^2); ``k`` K~ (6,) (eq. 30);
    ``s_f`` S~_f (6, 6) (eq. 29); ``c`` C~; orbit data ``sma``, ``ecc``, ``mu``, ``gamma``,
    ``n``; ``theta0``, ``thetaf`` [rad]; ``xi0``, ``xif`` physical RSW states [m, m/s].
    """

    sma: float
    ecc: float
    mu: float
    gamma: float
    n: float
    theta0: float
    thetaf: float
    xi0: np.ndarray
    xif: np.ndarray
    k: np.ndarray
    s_f: np.ndarray
    c: np.ndarray
    lambda0: np.ndarray
    cost: float
    quad_opts: dict = field(default_factory=dict)
    precision: str = "double"
    ext: Optional["_ExtendedData"] = None

    @property
    def cost_ld(self):
        """J as numpy.longdouble (precision="extended" only)."""
        return self._need_ext().cost

    @property
    def lambda0_ld(self):
        """Lambda~0 (6,) as numpy.longdouble (precision="extended" only)."""
        return self._need_ext().lambda0

    def _need_ext(self):
        if self.ext is None:
            raise AttributeError("extended values exist only for plan(..., precision='extended')")
        return self.ext

    def thrust_ld(self, theta):
        """T(theta) as numpy.longdouble, evaluated in extended precision (theta converted to
        longdouble; pass longdouble theta to avoid rounding it to double first)."""
        return self._need_ext().thrust(_ld(theta))

    def state_ld(self, theta):
        """xi(theta) as numpy.longdouble, evaluated in extended precision."""
        return self._need_ext().state(_ld(theta))

    def thrust(self, theta):
        """Optimal thrust acceleration T(theta) [m/s^2], RSW (eq. 25).  theta [rad] scalar ->
        (3,), array (K,) -> (K, 3).  Defined for any theta (meaningful in [theta0, thetaf]).
        For an extended-precision plan, evaluated in longdouble and rounded to float64."""
        if self.ext is not None:
            return self.ext.thrust(_ld(theta)).astype(float)
        th = np.asarray(theta, dtype=float)
        A = _phi_core(np.cos(th), np.sin(th), omega(th, self.theta0, self.ecc), self.ecc, rows=3)
        rho = 1.0 + self.ecc * np.cos(th)
        return -(self.gamma**3 / rho**3)[..., None] * (A @ self.lambda0)

    def state(self, theta):
        """Optimal trajectory xi(theta) = [r (m), v (m/s)] RSW (eq. 32).  theta [rad] scalar ->
        (6,), array -> (K, 6).  Extended-precision plans evaluate it in longdouble."""
        if self.ext is not None:
            return self.ext.state(_ld(theta)).astype(float)
        th = np.asarray(theta, dtype=float)
        e = self.ecc
        S = s_matrix(self.theta0, th, e, **self.quad_opts)
        y = np.linalg.solve(self.s_f, self.c @ self.k)  # S_f^-1 C K
        xt0 = to_pseudo(self.theta0, self.xi0, e, self.gamma)
        base = phi_inverse(self.theta0, self.theta0, e) @ xt0
        coef = base + (c_inverse(e) @ (S @ y)[..., None])[..., 0]
        xit = (phi(th, self.theta0, e) @ coef[..., None])[..., 0]
        return from_pseudo(th, xit, e, self.gamma)

    def delta_v(self, method="gl"):
        """Delta-v = int |T| dt [m/s] over [theta0, thetaf] (dt = Gamma^2/rho^2 dtheta).

        ``"gl"``: integral in E split at the refined local minima of |T| (the only places where
        |T| can have a kink, when T vanishes) with panels graded geometrically towards each
        split point, 16-node Gauss-Legendre on each panel (vectorized).  ``"quad"``:
        scipy.integrate.quad in E with the same break points (slow, a cross-check).
        """
        e = self.ecc
        q = 1.0 - e * e
        Ea, Eb = true_to_ecc(e, self.theta0), true_to_ecc(e, self.thetaf)
        if Eb == Ea:
            return 0.0
        sgn = 1.0 if Eb > Ea else -1.0
        lo, hi = min(Ea, Eb), max(Ea, Eb)

        def integrand(E):  # |T| dt/dE, dt/dE = Gamma^2 / (rho sqrt(1-e^2))
            th = ecc_to_true(e, E)
            rho = 1.0 + e * np.cos(th)
            return np.linalg.norm(self.thrust(th), axis=-1) * self.gamma**2 / (rho * np.sqrt(q))

        def g(E):  # sign of d|T|^2/dtheta = 2 T . T'
            th = ecc_to_true(e, E)
            F = _phi_core(np.cos(th), np.sin(th), omega(th, self.theta0, e), e, rows=6)
            rho = 1.0 + e * np.cos(th)
            u = F[..., :3, :] @ self.lambda0
            du = F[..., 3:, :] @ self.lambda0
            T = u / rho[..., None] ** 3
            dT = du / rho[..., None] ** 3 + 3.0 * e * np.sin(th)[..., None] * u / rho[..., None] ** 4
            return np.sum(T * dT, axis=-1)

        ngrid = int(max(64, np.ceil((hi - lo) / _TWO_PI * 512)))
        Eg = np.linspace(lo, hi, ngrid + 1)
        gg = g(Eg)
        brk = np.nonzero((gg[:-1] < 0.0) & (gg[1:] >= 0.0))[0]  # a local minimum of |T| inside
        a, b = Eg[brk], Eg[brk + 1]
        for _ in range(60):  # vectorized bisection on g
            m = 0.5 * (a + b)
            neg = g(m) < 0.0
            a = np.where(neg, m, a)
            b = np.where(neg, b, m)
        mins = 0.5 * (a + b)
        cuts = np.unique(np.concatenate([[lo], mins, [hi]]))
        if method == "quad":
            tot = sum(_si.quad(lambda E: float(integrand(E)), u, v, epsabs=0.0, epsrel=1e-12, limit=500)[0]
                      for u, v in zip(cuts[:-1], cuts[1:]))
            return sgn * tot
        # graded panels: breakpoints at u = 0.5 s^k and 1 - 0.5 s^k in each piece, then
        # every panel further cut to at most pi/8 of E
        sig, K = 0.15, 18
        ug = 0.5 * sig ** np.arange(K, -1, -1)
        unit = np.concatenate([[0.0], ug, 1.0 - ug[::-1][1:], [1.0]])
        bps = (cuts[:-1, None] + (cuts[1:] - cuts[:-1])[:, None] * unit[None, :]).ravel()
        bps = np.unique(np.concatenate([bps, np.linspace(lo, hi, int(np.ceil((hi - lo) / (np.pi / 8))) + 1)]))
        x, w = _leggauss(16)
        h = np.diff(bps)
        En = bps[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)
        return sgn * float(np.sum(integrand(En) * w[None, :] * 0.5 * h[:, None]))


def plan(sma_m, ecc, mu_m3s2, theta0_rad, thetaf_rad, xi0_rsw, xif_rsw, precision="double",
         **quad_opts) -> RefPlan:
    """Closed-form energy-optimal reconfiguration of Cho, Park & Choi (2008), eq. (32).

    Parameters: chief semi-major axis ``sma_m`` [m], eccentricity ``ecc``, ``mu_m3s2``
    [m^3/s^2], start/end true anomalies [rad] (unwrapped, thetaf > theta0; several revolutions
    allowed), initial/final deputy states ``xi0_rsw``, ``xif_rsw`` = [x y z vx vy vz] RSW
    [m, m/s].  ``quad_opts`` go to :func:`s_matrix` (method, nodes, panel, epsrel).

    ``precision``: ``"double"`` (default, vectorized float64, fast) or ``"extended"``: the
    oracle mode, every step (orbit constants, anomalies, Phi~, Psi~/Phi~^-1, K~, Gauss-Legendre
    nodes and the S~f quadrature, a Cholesky solve, Lambda~0, J, and later ``.thrust`` /
    ``.state``) in numpy.longdouble (needs an 80-bit or wider longdouble, else RuntimeError).
    The float64 fields hold the extended results rounded to double; ``.cost_ld``,
    ``.lambda0_ld``, ``.thrust_ld()``, ``.state_ld()`` and ``.ext`` keep them in longdouble.
    Extended accepts only ``nodes`` (GL nodes per panel, default 24) and ``panel_frac`` (panels
    of at most pi/panel_frac of E, default 8) as quadrature options.

    Minimizes J = 1/2 int T.T dtheta subject to the TH equations.  Returns a :class:`RefPlan`
    with K~ = Phi~_f^-1 xi~_f - Phi~_0^-1 xi~_0, Lambda~_0 = -S~_f^-1 C~ K~ / Gamma^6 and
    J = K~^T C~^T S~_f^-1 C~ K~ / (2 Gamma^6).
    """
    e = _check_ecc(ecc)
    oc = orbit_constants(sma_m, e, mu_m3s2)
    G = oc["gamma"]
    th0, thf = float(theta0_rad), float(thetaf_rad)
    if not thf > th0:
        raise ValueError("thetaf_rad must be greater than theta0_rad")
    xi0 = np.asarray(xi0_rsw, dtype=float).reshape(6)
    xif = np.asarray(xif_rsw, dtype=float).reshape(6)
    if precision == "extended":
        bad = set(quad_opts) - {"nodes", "panel_frac", "basis"}
        if bad:
            raise ValueError(f"precision='extended' accepts only nodes, panel_frac and basis, got {sorted(bad)}")
        x = _plan_extended(sma_m, e, mu_m3s2, th0, thf, xi0, xif, **quad_opts)
        return RefPlan(sma=float(sma_m), ecc=e, mu=float(mu_m3s2), gamma=float(x.gamma), n=float(x.n),
                       theta0=th0, thetaf=thf, xi0=xi0, xif=xif, k=x.k.astype(float),
                       s_f=x.s_f.astype(float), c=c_matrix(e), lambda0=x.lambda0.astype(float),
                       cost=float(x.cost), quad_opts=dict(quad_opts), precision="extended", ext=x)
    if precision != "double":
        raise ValueError(f"precision must be 'double' or 'extended', got {precision!r}")
    xt0 = to_pseudo(th0, xi0, e, G)
    xtf = to_pseudo(thf, xif, e, G)
    K = phi_inverse(thf, th0, e) @ xtf - phi_inverse(th0, th0, e) @ xt0
    Sf = s_matrix(th0, thf, e, **quad_opts)
    C = c_matrix(e)
    b = C @ K
    y = _sla.solve(Sf, b, assume_a="pos")
    lam0 = -y / G**6
    J = 0.5 * float(b @ y) / G**6
    return RefPlan(sma=float(sma_m), ecc=e, mu=float(mu_m3s2), gamma=G, n=oc["n"], theta0=th0,
                   thetaf=thf, xi0=xi0, xif=xif, k=K, s_f=Sf, c=C, lambda0=lam0, cost=J,
                   quad_opts=dict(quad_opts))


# --------------------------------------------------------------------------------------------
# Extended-precision oracle (plan(..., precision="extended"))
# --------------------------------------------------------------------------------------------
# Everything that determines J, Lambda~0, T and xi is recomputed in numpy.longdouble (x87
# 80-bit extended on x86-64 Linux: 64-bit mantissa, eps = 2^-63 = 1.08e-19): orbit constants,
# pi, the anomalies (arctan2/sin/cos on longdouble arrays call glibc's atan2l/sinl/cosl),
# Phi~, Psi~, C~^-1, K~, the Gauss-Legendre nodes and weights (Newton on the Legendre
# three-term recurrence, in longdouble), the S~f quadrature, a Cholesky solve, Lambda~0, J and
# the thrust/state evaluation.  Inputs are doubles, converted exactly.
_LD = np.longdouble
_EXT_NODES, _EXT_PANEL_FRAC = 24, 8  # 24 GL nodes per panel of at most pi/8 of E


@_functools.lru_cache(maxsize=1)
def _ld_constants():
    fi = np.finfo(_LD)
    if not fi.eps < 1e-18:
        raise RuntimeError(
            "precision='extended' needs numpy.longdouble with a 64-bit (or longer) mantissa; on this "
            f"platform longdouble has eps = {float(fi.eps):.3g} (it is plain double, e.g. on Windows or "
            "macOS arm64), so the extended oracle would be no more accurate than precision='double'")
    pi = _LD(4) * np.arctan(_LD(1))  # atanl(1): pi to longdouble accuracy (np.pi is a double)
    return {"pi": pi, "two_pi": 2 * pi, "eps": fi.eps}


@_functools.lru_cache(maxsize=16)
def _leggauss_ld(n):
    """Gauss-Legendre nodes and weights on [-1, 1] in longdouble: Newton iteration on P_n from
    the three-term recurrence (k P_k = (2k-1) x P_{k-1} - (k-1) P_{k-2}), started from
    Tricomi's approximation; weights 2 / ((1 - x^2) P_n'(x)^2).  Read-only arrays."""
    pi = _ld_constants()["pi"]
    n = int(n)
    i = np.arange(1, n + 1, dtype=_LD)
    x = np.cos(pi * (i - _LD(0.25)) / (n + _LD(0.5)))

    def pn(x):
        p0, p1 = np.ones_like(x), x.copy()
        for k in range(2, n + 1):
            p0, p1 = p1, ((2 * k - 1) * x * p1 - (k - 1) * p0) / k
        return p1, n * (x * p1 - p0) / (x * x - 1)  # P_n, P_n'

    for it in range(100):
        p, dp = pn(x)
        dx = p / dp
        x = x - dx
        if np.max(np.abs(dx)) < 1e-17:  # quadratic convergence: the next step is ~1e-34
            break
    p, dp = pn(x)
    x = x - p / dp
    p, dp = pn(x)
    w = 2 / ((1 - x * x) * dp * dp)
    order = np.argsort(x)
    x, w = x[order], w[order]
    x.setflags(write=False)
    w.setflags(write=False)
    return x, w


def _ld(a):
    return np.asarray(a, dtype=_LD)


def _split_rev_ld(angle):
    tp = _ld_constants()["two_pi"]
    k = np.round(angle / tp)
    return k, angle - tp * k


def _true_to_ecc_ld(e, th):
    k, r = _split_rev_ld(th)
    E = 2 * np.arctan2(np.sqrt(1 - e) * np.sin(r / 2), np.sqrt(1 + e) * np.cos(r / 2))
    return E + _ld_constants()["two_pi"] * k


def _true_to_mean_ld(e, th):
    E = _true_to_ecc_ld(e, th)
    return E - e * np.sin(E)


def _omega_ld(th, th0, e):
    return (_true_to_mean_ld(e, th) - _true_to_mean_ld(e, th0)) / ((1 - e * e) * np.sqrt(1 - e * e))


def _phi_ld(th, th0, e, rows=6):
    return _phi_core(np.cos(th), np.sin(th), _omega_ld(th, th0, e), e, rows=rows)


def _c_inverse_ld(e):
    q = 1 - e * e
    Ci = np.zeros((6, 6), dtype=_LD)
    Ci[0, 1], Ci[0, 4] = -e, 1
    Ci[1, 0], Ci[1, 3] = e, -1
    Ci[2, 5] = e * e - 1
    Ci[3, 1], Ci[3, 4] = 1, -e
    Ci[4, 0], Ci[4, 3] = -1, e
    Ci[5, 2] = q
    return Ci / q


def _c_matrix_ld(e):
    C = np.zeros((6, 6), dtype=_LD)
    C[0, 1], C[0, 4] = -e, -1
    C[1, 0], C[1, 3] = e, 1
    C[2, 5] = 1
    C[3, 1], C[3, 4] = -1, -e
    C[4, 0], C[4, 3] = 1, e
    C[5, 2] = -1
    return C


def _phi_inverse_ld(th, th0, e):
    """Phi~^-1 = C~^-1 Psi~^T in longdouble."""
    return _c_inverse_ld(e) @ np.swapaxes(_psi_ld(th, th0, e), -1, -2)


def _psi_ld(th, th0, e):
    """Psi~ (eq. 22, the printed numeric matrix, as :func:`psi`) in longdouble."""
    ct, st = np.cos(th), np.sin(th)
    Om = _omega_ld(th, th0, e)
    rho = 1 + e * ct
    s = rho * st
    P = np.zeros(np.shape(th) + (6, 6), dtype=_LD)
    P[..., 0, 0] = 2
    P[..., 0, 1] = 3 * st
    P[..., 0, 3] = -e - 3 * ct
    P[..., 0, 4] = 3 * Om * (3 * rho + e * e - 1) - 3 * e * s / (rho * rho)
    P[..., 1, 1] = e
    P[..., 1, 4] = 1
    P[..., 2, 2] = st
    P[..., 2, 5] = -ct
    P[..., 3:6, :] = _phi_core(ct, st, Om, e, rows=3)
    return P


def _to_pseudo_ld(th, xi, e, G):
    rho = 1 + e * np.cos(th)
    rt = rho / G * xi[..., :3]
    vt = (G * xi[..., 3:] - e * np.sin(th) * rt) / rho
    return np.concatenate([rt, vt], axis=-1)


def _from_pseudo_ld(th, xit, e, G):
    th = th[..., None]
    rho = 1 + e * np.cos(th)
    r = G / rho * xit[..., :3]
    v = (e * np.sin(th) * xit[..., :3] + rho * xit[..., 3:]) / G
    return np.concatenate([r, v], axis=-1)


def _s_increments_ld(Ea, Eb, M0, e, nodes, panel, Mt=None):
    """Longdouble twin of :func:`_gl_increments` (composite GL in E).  With ``Mt`` (6, 6) the
    integrand is (Phi~_A Mt)^T (Phi~_A Mt) / rho^6, i.e. M S~ M^T with M = Mt^T."""
    x, w = _leggauss_ld(nodes)
    npan = np.maximum(1, np.ceil(np.abs(Eb - Ea) / panel - _LD(1e-12)).astype(int))
    idx = np.repeat(np.arange(Ea.size), npan)
    j = (np.arange(idx.size) - np.repeat(np.cumsum(npan) - npan, npan)).astype(_LD)
    h = (Eb - Ea)[idx] / npan[idx]
    a = Ea[idx] + j * h
    En = a[:, None] + (h / 2)[:, None] * (x[None, :] + 1)
    q = 1 - e * e
    sq = np.sqrt(q)
    cE, sE = np.cos(En), np.sin(En)
    den = 1 - e * cE
    ct = (cE - e) / den
    st = sq * sE / den
    rho = q / den
    Om = (En - e * sE - M0) / (q * sq)
    A = _phi_core(ct, st, Om, e, rows=3)  # (P, n, 3, 6)
    if Mt is not None:
        A = A @ Mt
    wt = w[None, :] / (rho**5 * sq)  # GL weight * (dtheta/dE) / rho^6
    F = np.einsum("pn,pnki,pnkj->pij", wt, A, A) * (h / 2)[:, None, None]
    starts = np.cumsum(npan) - npan
    return np.add.reduceat(F, starts, axis=0)


def _s_matrix_ld(th0, thv, e, nodes=_EXT_NODES, panel_frac=_EXT_PANEL_FRAC, Mt=None):
    """S~(theta) (or M S~(theta) M^T with M = Mt^T) for a longdouble theta array thv (K,), from
    th0 (scalar longdouble): (K, 6, 6)."""
    pi = _ld_constants()["pi"]
    pts = np.unique(np.concatenate([th0.reshape(1), thv]))
    i0 = int(np.searchsorted(pts, th0))
    Ep = _true_to_ecc_ld(e, pts)
    M0 = _true_to_mean_ld(e, th0)
    if pts.size > 1:
        inc = _s_increments_ld(Ep[:-1], Ep[1:], M0, e, nodes, pi / panel_frac, Mt)
    else:
        inc = np.zeros((0, 6, 6), dtype=_LD)
    cum = np.concatenate([np.zeros((1, 6, 6), dtype=_LD), np.cumsum(inc, axis=0)], axis=0)
    cum = cum - cum[i0]
    S = cum[np.searchsorted(pts, thv)]
    return (S + np.swapaxes(S, -1, -2)) / 2


def _cholesky_ld(S):
    """Lower Cholesky factor of an SPD matrix, in the matrix's dtype (longdouble)."""
    n = S.shape[0]
    L = np.zeros_like(S)
    for j in range(n):
        d = S[j, j] - np.dot(L[j, :j], L[j, :j])
        if not d > 0:
            raise np.linalg.LinAlgError("S~f is not numerically positive definite in longdouble")
        L[j, j] = np.sqrt(d)
        for i in range(j + 1, n):
            L[i, j] = (S[i, j] - np.dot(L[i, :j], L[j, :j])) / L[j, j]
    return L


def _cho_solve_ld(L, b):
    """Solve (L L^T) y = b by forward and back substitution (longdouble)."""
    n = L.shape[0]
    z = np.zeros_like(b)
    for i in range(n):
        z[i] = (b[i] - np.dot(L[i, :i], z[:i])) / L[i, i]
    y = np.zeros_like(b)
    for i in range(n - 1, -1, -1):
        y[i] = (z[i] - np.dot(L[i + 1:, i], y[i + 1:])) / L[i, i]
    return y


@dataclass
class _ExtendedData:
    """Longdouble values of an extended-precision plan (see :attr:`RefPlan.ext`).

    ``basis="local"``: the problem is solved in the basis of the state at the arc's midpoint
    in time theta_m (mean anomaly halfway; any theta_m is exact, this one conditions W best): M = Phi~(theta_m) C~^-1 (so M Phi~^-1(tau) B~ = Phi~(theta_m) Phi~(tau)^-1 B~, the
    transition of a thrust impulse at tau to theta_m), W = M S~f M^T (the controllability
    Gramian at theta_m, well conditioned once diagonally scaled, unlike S~f), z = W^-1 Phi~_m K~,
    J = z^T Phi~_m K~ / (2 Gamma^6), T(theta) = Gamma^-3 rho^-3 (Phi~_A(theta) M^T) z and
    Lambda~0 = -M^T z / Gamma^6 (reported, not used for T).  ``basis="paper"``: eqs. (28)-(32)
    literally (S~f, Lambda~0), only in longdouble.  ``basis="auto"`` (the default) uses the
    local basis unless the equilibrated 2-norm condition number of S~f (obtained from W by
    congruence) is smaller than that of W, which happens for arcs of about a revolution or more
    (secular drift makes the midpoint Gramian ill-conditioned), and then redoes the quadrature
    in the paper basis.  ``basis`` holds the basis used, ``cond`` = (cond W, cond S~f) as
    estimated for that choice (equilibrated, 2-norm).
    """

    ecc: np.longdouble
    gamma: np.longdouble
    n: np.longdouble
    theta0: np.longdouble
    thetaf: np.longdouble
    xi0: np.ndarray
    xif: np.ndarray
    k: np.ndarray
    basis: str
    theta_m: np.longdouble
    cond: tuple
    Mt: np.ndarray  # M^T (identity for the paper basis)
    w_f: np.ndarray  # M S~f M^T (S~f for the paper basis)
    s_f: np.ndarray  # S~f = M^-1 W M^-T (paper basis: as integrated)
    chol: np.ndarray  # Cholesky factor of D w_f D, D = diag(w_f)^-1/2
    dscale: np.ndarray
    z: np.ndarray  # w_f^-1 (M C~ K~)
    lambda0: np.ndarray
    cost: np.longdouble
    nodes: int
    panel_frac: int

    def thrust(self, th):
        e = self.ecc
        A = _phi_ld(th, self.theta0, e, rows=3) @ self.Mt
        rho = 1 + e * np.cos(th)
        return (A @ self.z) / (self.gamma**3 * rho**3)[..., None]

    def state(self, th):
        # xi~(theta) = Phi~(theta) [Phi~0^-1 xi~0 + C~^-1 S~(theta) y], y = S~f^-1 C~ K~ = -Gamma^6 Lambda~0;
        # in the local basis C~^-1 S~(theta) y = C~^-1 M^-1 W(theta) z = Phi~_m^-1 W(theta) z.
        e = self.ecc
        Wt = _s_matrix_ld(self.theta0, th.ravel(), e, self.nodes, self.panel_frac, self.Mt).reshape(th.shape + (6, 6))
        xt0 = _to_pseudo_ld(self.theta0, self.xi0, e, self.gamma)
        base = _phi_inverse_ld(self.theta0, self.theta0, e) @ xt0
        if self.basis == "local":
            back = _phi_inverse_ld(self.theta_m, self.theta0, e)  # Phi~_m^-1 = C~^-1 Psi~_m^T
        else:
            back = _c_inverse_ld(e)
        coef = base + (back @ (Wt @ self.z)[..., None])[..., 0]
        xit = (_phi_ld(th, self.theta0, e) @ coef[..., None])[..., 0]
        return _from_pseudo_ld(th, xit, e, self.gamma)


def _scaled_cond(W):
    """2-norm condition number of D W D, D = diag(W)^-1/2 (float64 estimate)."""
    Wd = np.asarray(W, dtype=float)
    d = 1.0 / np.sqrt(np.diag(Wd))
    return float(np.linalg.cond(Wd * d[:, None] * d[None, :]))


def _plan_extended(sma_m, ecc, mu_m3s2, th0, thf, xi0, xif, nodes=_EXT_NODES, panel_frac=_EXT_PANEL_FRAC,
                   basis="auto"):
    """The closed form of :func:`plan` evaluated entirely in longdouble.  Returns _ExtendedData."""
    _ld_constants()
    if basis not in ("auto", "local", "paper"):
        raise ValueError(f"basis must be 'auto', 'local' or 'paper', got {basis!r}")
    e, a, mu = _LD(ecc), _LD(sma_m), _LD(mu_m3s2)
    t0, tf = _LD(th0), _LD(thf)
    x0, xf = _ld(xi0), _ld(xif)
    n = np.sqrt(mu / a) / a
    h = np.sqrt(mu * a * (1 - e * e))
    G = h * np.sqrt(h) / mu
    K = _phi_inverse_ld(tf, t0, e) @ _to_pseudo_ld(tf, xf, e, G) - _phi_inverse_ld(t0, t0, e) @ _to_pseudo_ld(t0, x0, e, G)
    C = _c_matrix_ld(e)
    Ci = _c_inverse_ld(e)
    # midpoint in time; its exact value does not matter (any theta_m gives the same plan)
    tm = _LD(mean_to_true(float(e), 0.5 * (true_to_mean(float(e), th0) + true_to_mean(float(e), thf))))
    cond = (float("nan"), float("nan"))
    if basis in ("auto", "local"):
        Phm = _phi_ld(tm, t0, e)
        Mt = np.ascontiguousarray((Phm @ Ci).T)  # M^T, M = Phi~_m C~^-1
        b = Phm @ K  # M C~ K~ = Phi~_m K~ (free motion of both end states to theta_m)
        W = _s_matrix_ld(t0, tf.reshape(1), e, nodes, panel_frac, Mt)[0]
        # S~f = M^-1 W M^-T with M^-1 = C~ Phi~_m^-1 = C~ C~^-1 Psi~_m^T = Psi~_m^T (no inversion)
        Minv = _psi_ld(tm, t0, e).T
        Sf = Minv @ W @ Minv.T
        cond = (_scaled_cond(W), _scaled_cond(Sf))
        used = "local"
        if basis == "auto" and cond[1] < cond[0]:
            used = "paper"
    else:
        used = "paper"
    if used == "paper":
        Mt = np.eye(6, dtype=_LD)
        b = C @ K
        W = Sf = _s_matrix_ld(t0, tf.reshape(1), e, nodes, panel_frac)[0]
    d = 1 / np.sqrt(np.diag(W))
    L = _cholesky_ld(W * d[:, None] * d[None, :])
    z = d * _cho_solve_ld(L, d * b)
    G6 = (G * G * G) ** 2
    return _ExtendedData(ecc=e, gamma=G, n=n, theta0=t0, thetaf=tf, xi0=x0, xif=xf, k=K, basis=used, theta_m=tm,
                         cond=cond, Mt=Mt, w_f=W, s_f=Sf, chol=L, dscale=d, z=z, lambda0=-(Mt @ z) / G6,
                         cost=np.dot(b, z) / (2 * G6), nodes=int(nodes), panel_frac=int(panel_frac))


# --------------------------------------------------------------------------------------------
# Physical TH equations in theta (eq. 1), integration
# --------------------------------------------------------------------------------------------
def th_rhs_physical(theta, state, ecc, gamma, thrust=None):
    """d/dtheta of the physical state [r (m), v (m/s)] for the TH equations (eq. 1) with true
    anomaly as independent variable: d/dtheta = (Gamma^2/rho^2) d/dt.

    Written directly from eq. (1), component by component (no pseudo coordinates):
        xdd = 2 thd yd + thd^2 x + thdd y + 2 k x + Tx
        ydd = -2 thd xd + thd^2 y - thdd x - k y + Ty
        zdd = -k z + Tz
    with thd = rho^2/Gamma^2, thdd = -2 e sin(theta) rho^3/Gamma^4, k = mu/r^3 = rho^3/Gamma^4.
    ``state`` (6,) or (6, K) (solve_ivp vectorized layout); ``thrust`` None, (3,) or (3, K)
    [m/s^2] RSW, or a callable thrust(theta) -> (3,).  Returns same shape as ``state``.
    """
    y = np.asarray(state, dtype=float)
    x, yy, z, vx, vy, vz = y
    if thrust is None:
        Tx = Ty = Tz = 0.0
    else:
        Tv = thrust(theta) if callable(thrust) else thrust
        Tx, Ty, Tz = np.asarray(Tv, dtype=float)
    rho = 1.0 + ecc * np.cos(theta)
    thd = rho**2 / gamma**2
    thdd = -2.0 * ecc * np.sin(theta) * rho**3 / gamma**4
    k = rho**3 / gamma**4
    ax = 2.0 * thd * vy + thd**2 * x + thdd * yy + 2.0 * k * x + Tx
    ay = -2.0 * thd * vx + thd**2 * yy - thdd * x - k * yy + Ty
    az = -k * z + Tz
    dtdth = gamma**2 / rho**2
    return dtdth * np.array([vx, vy, vz, ax, ay, az])


def th_matrix(theta, ecc, gamma):
    """Matrix F(theta) (6, 6) with d/dtheta [r, v] = F [r, v] + (Gamma^2/rho^2) [0; T] for the
    physical TH equations in theta (eq. 1); built from :func:`th_rhs_physical` semantics
    (tests check F x == th_rhs_physical).  Array theta -> (K, 6, 6)."""
    th = np.asarray(theta, dtype=float)
    rho = 1.0 + ecc * np.cos(th)
    thd = rho**2 / gamma**2
    thdd = -2.0 * ecc * np.sin(th) * rho**3 / gamma**4
    k = rho**3 / gamma**4
    g = gamma**2 / rho**2
    F = np.zeros(th.shape + (6, 6))
    F[..., 0, 3] = F[..., 1, 4] = F[..., 2, 5] = 1.0
    F[..., 3, 0] = thd**2 + 2.0 * k
    F[..., 3, 1] = thdd
    F[..., 3, 4] = 2.0 * thd
    F[..., 4, 0] = -thdd
    F[..., 4, 1] = thd**2 - k
    F[..., 4, 3] = -2.0 * thd
    F[..., 5, 2] = -k
    return g[..., None, None] * F


class _ThetaDense:
    """Dense output of :func:`integrate_th` in true anomaly: ``sol(theta) -> (6, K)``; ``t``
    (theta at the steps), ``y`` (6, steps), ``raw`` the solve_ivp result."""

    def __init__(self, raw, ecc, variable):
        self.raw, self._ecc, self._var = raw, ecc, variable
        self.t = raw.t if variable == "theta" else ecc_to_true(ecc, raw.t)
        self.y = raw.y

    def sol(self, theta):
        th = np.asarray(theta, dtype=float)
        return self.raw.sol(th if self._var == "theta" else true_to_ecc(self._ecc, th))


def integrate_th(sma, ecc, mu, theta0, thetaf, xi0_rsw, thrust_fn=None, rtol=1e-12, atol=None,
                 dense_output=False, variable="E"):
    """Integrate the physical TH equations (eq. 1, :func:`th_rhs_physical`) from theta0 to
    thetaf [rad] with DOP853 (scipy.integrate.solve_ivp).

    ``thrust_fn(theta) -> (3,)`` [m/s^2] RSW or None (free motion).  ``variable="E"`` (default)
    integrates d xi/dE = (dtheta/dE) th_rhs_physical, dtheta/dE = rho/sqrt(1-e^2), i.e. the
    same equations with the eccentric anomaly as step variable: for high eccentricity the
    theta-domain equations are stiff-ish near apogee and DOP853 loses 1-2 digits there;
    ``variable="theta"`` integrates th_rhs_physical literally.  ``atol`` defaults to rtol times a
    per-component scale (max(|r0|, 1 m) for positions; that times the mean motion, or |v0|, for
    velocities).  Returns the final physical state (6,) [m, m/s]; with ``dense_output=True``
    returns ``(xf, dense)`` with ``dense.sol(theta) -> (6, K)``.
    """
    oc = orbit_constants(sma, ecc, mu)
    G = oc["gamma"]
    xi0 = np.asarray(xi0_rsw, dtype=float).reshape(6)
    if atol is None:
        L = max(np.linalg.norm(xi0[:3]), 1.0)
        V = max(np.linalg.norm(xi0[3:]), L * oc["n"])
        atol = rtol * np.array([L, L, L, V, V, V])
    q = np.sqrt(1.0 - ecc * ecc)

    def f_theta(th, y):
        return th_rhs_physical(th, y, ecc, G, None if thrust_fn is None else thrust_fn(th))

    def f_E(E, y):
        th = float(ecc_to_true(ecc, E))
        return (1.0 + ecc * np.cos(th)) / q * f_theta(th, y)

    if variable == "theta":
        f, span = f_theta, (float(theta0), float(thetaf))
    elif variable == "E":
        f, span = f_E, (float(true_to_ecc(ecc, theta0)), float(true_to_ecc(ecc, thetaf)))
    else:
        raise ValueError("variable must be 'E' or 'theta'")
    sol = _si.solve_ivp(f, span, xi0, method="DOP853", rtol=rtol, atol=atol, dense_output=dense_output)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    xf = sol.y[:, -1].copy()
    return (xf, _ThetaDense(sol, ecc, variable)) if dense_output else xf


# --------------------------------------------------------------------------------------------
# Euler-Lagrange system in physical coordinates and solve_bvp
# --------------------------------------------------------------------------------------------
def ocp_hamiltonian(theta, state, costate, thrust, ecc, gamma):
    """H = 1/2 T.T + lambda . f(theta, X, T) with f = :func:`th_rhs_physical` (theta domain,
    physical units).  state, costate (6,), thrust (3,) [m/s^2]."""
    T = np.asarray(thrust, dtype=float)
    return 0.5 * float(T @ T) + float(np.asarray(costate) @ th_rhs_physical(theta, state, ecc, gamma, T))


def ocp_costate_rhs(theta, costate, ecc, gamma):
    """lambda' = -dH/dX = -F(theta)^T lambda (theta domain).  costate (6,) or (6, K)."""
    F = th_matrix(theta, ecc, gamma)
    lam = np.asarray(costate, dtype=float)
    if lam.ndim == 1:
        return -F.T @ lam
    return -np.einsum("...ji,j...->i...", F, lam)


def ocp_optimal_thrust(theta, costate, ecc, gamma):
    """dH/dT = 0  =>  T = -(Gamma^2/rho^2) lambda_v  [m/s^2] (costate in physical units)."""
    rho = 1.0 + ecc * np.cos(theta)
    return -(gamma**2 / rho**2) * np.asarray(costate, dtype=float)[3:6]


@dataclass
class BVPSolution:
    """Numerical solution of the Euler-Lagrange BVP (physical coordinates, theta domain).

    ``sol`` is the scipy solve_bvp result in scaled units (length ``length_unit`` [m], time
    unit 1/n [s]; costate = ``costate_scale`` * sol.y[6:]); ``cost`` = 1/2 int T.T dtheta [m^2/s^4] by adaptive quadrature of the
    interpolant; ``status``/``message`` from solve_bvp; ``tol`` the requested tolerance."""

    sol: object
    ecc: float
    n: float
    length_unit: float
    theta0: float
    thetaf: float
    tol: float
    costate_scale: float = 1.0
    cost: float = float("nan")

    @property
    def status(self):
        return self.sol.status

    @property
    def message(self):
        return self.sol.message

    def _g(self, th):
        rho = 1.0 + self.ecc * np.cos(th)
        return (1.0 - self.ecc**2) ** 1.5 / rho**2

    def thrust(self, theta):
        """Thrust T(theta) [m/s^2] RSW from the costate: T = -(Gamma^2/rho^2) lambda_v.
        theta scalar -> (3,), array (K,) -> (K, 3)."""
        th = np.asarray(theta, dtype=float)
        Y = self.sol.sol(np.atleast_1d(th))
        T = (-self._g(np.atleast_1d(th)) * self.costate_scale * Y[9:12]).T * (self.length_unit * self.n**2)
        return T[0] if th.ndim == 0 else T.reshape(th.shape + (3,))

    def state(self, theta):
        """State [r (m), v (m/s)] RSW from the collocation interpolant; (6,) or (K, 6)."""
        th = np.asarray(theta, dtype=float)
        Y = self.sol.sol(np.atleast_1d(th))[:6].T
        scale = self.length_unit * np.array([1, 1, 1, self.n, self.n, self.n])
        X = Y * scale
        return X[0] if th.ndim == 0 else X.reshape(th.shape + (6,))


def solve_ocp_bvp(sma, ecc, mu, theta0, thetaf, xi0_rsw, xif_rsw, tol=1e-9, n_mesh=None,
                  max_nodes=200000) -> BVPSolution:
    """Independent numerical solution of the energy-optimal problem
        min 1/2 int_{theta0}^{thetaf} T.T dtheta,  X' = F(theta) X + (Gamma^2/rho^2) [0; T],
        X(theta0) = xi0, X(thetaf) = xif
    by scipy.integrate.solve_bvp on the 12-dimensional state/costate system in PHYSICAL
    coordinates (no fundamental matrix, no pseudo coordinates):
        H = 1/2 T.T + lambda^T (F X + g [0; T]),  g = Gamma^2/rho^2,
        dH/dT = 0      =>  T = -g lambda_v,
        lambda' = -dH/dX = -F^T lambda,
        X' = F X - g^2 [0; lambda_v].
    Solved in scaled units (length = max endpoint distance, time = 1/n: Gamma is replaced by
    (1-e^2)^{3/4}); the initial mesh is uniform in the eccentric anomaly (dense near apogee,
    where the theta-domain dynamics are fastest).  ``tol`` is solve_bvp's relative residual
    tolerance.  Returns a :class:`BVPSolution` (``.thrust(theta)`` in m/s^2 RSW).
    """
    e = _check_ecc(ecc)
    oc = orbit_constants(sma, e, mu)
    n = oc["n"]
    Gs = (1.0 - e * e) ** 0.75  # Gamma in units where the time unit is 1/n
    xi0 = np.asarray(xi0_rsw, dtype=float).reshape(6)
    xif = np.asarray(xif_rsw, dtype=float).reshape(6)
    L = max(np.linalg.norm(xi0[:3]), np.linalg.norm(xif[:3]), 1.0)
    sc = np.array([L, L, L, L * n, L * n, L * n])
    x0, xf = xi0 / sc, xif / sc
    th0, thf = float(theta0), float(thetaf)
    Ea, Eb = true_to_ecc(e, th0), true_to_ecc(e, thf)
    if n_mesh is None:
        n_mesh = int(max(200, 200 * (Eb - Ea) / _TWO_PI))
    mesh = ecc_to_true(e, np.linspace(Ea, Eb, n_mesh))
    mesh[0], mesh[-1] = th0, thf

    def make(sig):  # costate scaled by sig: lambda = sig * mu
        def jac(th):
            F = th_matrix(th, e, Gs)  # (m, 6, 6)
            g = Gs**2 / (1.0 + e * np.cos(th)) ** 2
            J = np.zeros((12, 12, th.size))
            J[:6, :6] = np.moveaxis(F, 0, -1)
            J[6:, 6:] = -np.moveaxis(np.swapaxes(F, -1, -2), 0, -1)
            for i in range(3):
                J[3 + i, 9 + i] = -sig * g**2
            return J

        def fun(th, Y):
            return np.einsum("ijm,jm->im", jac(th), Y)

        return fun, jac

    def bc(ya, yb):
        return np.concatenate([ya[:6] - x0, yb[:6] - xf])

    bcj_a = np.zeros((12, 12))
    bcj_a[:6, :6] = np.eye(6)
    bcj_b = np.zeros((12, 12))
    bcj_b[6:, :6] = np.eye(6)

    Y0 = np.zeros((12, mesh.size))
    u = (mesh - th0) / (thf - th0)
    Y0[:6] = x0[:, None] * (1.0 - u) + xf[:, None] * u
    # pass 1 (loose) only to find the size of the costate; pass 2 with the costate rescaled so
    # that state and scaled costate are of the same size (otherwise the collocation residual
    # hits a rounding floor when |lambda| >> |X|, e.g. short arcs or large manoeuvres)
    fun, jac = make(1.0)
    r1 = _si.solve_bvp(fun, bc, mesh, Y0, fun_jac=lambda th, Y: jac(th),
                       bc_jac=lambda ya, yb: (bcj_a, bcj_b), tol=1e-3, max_nodes=max_nodes)
    sig = float(np.max(np.abs(r1.y[6:])) / max(np.max(np.abs(r1.y[:6])), 1e-300))
    sig = sig if np.isfinite(sig) and sig > 0.0 else 1.0
    Y1 = r1.y.copy()
    Y1[6:] /= sig
    fun, jac = make(sig)
    res = _si.solve_bvp(fun, bc, r1.x, Y1, fun_jac=lambda th, Y: jac(th),
                        bc_jac=lambda ya, yb: (bcj_a, bcj_b), tol=tol, max_nodes=max_nodes)
    out = BVPSolution(sol=res, ecc=e, n=n, length_unit=L, theta0=th0, thetaf=thf, tol=tol,
                      costate_scale=sig)
    # cost by adaptive quadrature of the (C1 cubic) interpolant, break points at the mesh
    x, w = _leggauss(8)
    m = res.x
    h = np.diff(m)
    tn = m[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)
    T = out.thrust(tn.ravel()).reshape(tn.shape + (3,))
    out.cost = 0.5 * float(np.sum(np.sum(T * T, axis=-1) * w[None, :] * 0.5 * h[:, None]))
    return out


# --------------------------------------------------------------------------------------------
# Direct-transcription QP (benchmark only)
# --------------------------------------------------------------------------------------------
@dataclass
class QPResult:
    """Direct-transcription QP result.  ``cost`` = 1/2 sum |T_k|^2 dtheta [m^2/s^4] (exact J of
    the piecewise-constant thrust); ``theta`` (n_steps+1,) step boundaries [rad]; ``thrust``
    (n_steps, 3) [m/s^2] RSW, constant on each step; ``solve_time`` OSQP setup + solve wall time
    [s]; ``build_time`` numerical STM/discretization time [s]; ``status`` OSQP status string;
    ``terminal_error`` (6,) [m, m/s] final-state miss of the discrete solution (exact
    discrete dynamics)."""

    cost: float
    theta: np.ndarray
    thrust: np.ndarray
    solve_time: float
    build_time: float
    status: str
    terminal_error: np.ndarray


def qp_transcription(sma, ecc, mu, theta0, thetaf, xi0, xif, n_steps, eps=1e-6) -> QPResult:
    """Direct transcription of the same problem as a QP solved with OSQP.

    Piecewise-constant thrust T_k on n_steps equal steps in true anomaly; exact discrete
    dynamics from the state-transition matrix computed NUMERICALLY (DOP853 on the physical TH
    equations in theta, not the closed-form Phi~): with Phi(theta) the STM from theta0 and
    W(theta) = int Phi^-1 g B dtheta, X(thetaf) = Phi_f [x0 + sum_k (W_{k+1} - W_k) T_k].  The
    QP (condensed, variables T only, scaled units) is
        min 1/2 dtheta sum |T_k|^2   s.t.  sum_k (W_{k+1}-W_k) T_k = Phi_f^-1 xf - x0.
    ``eps`` is OSQP's eps_abs = eps_rel (solution polishing on).  osqp is a benchmark-only
    dependency: ImportError with a clear message if missing.  Units: SI / RSW (see QPResult).
    """
    try:
        import osqp  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("qp_transcription needs the 'osqp' package (benchmark-only dependency): "
                          "pip install osqp") from exc
    import scipy.sparse as sp

    e = _check_ecc(ecc)
    oc = orbit_constants(sma, e, mu)
    n = oc["n"]
    Gs = (1.0 - e * e) ** 0.75
    xi0 = np.asarray(xi0, dtype=float).reshape(6)
    xif = np.asarray(xif, dtype=float).reshape(6)
    L = max(np.linalg.norm(xi0[:3]), np.linalg.norm(xif[:3]), 1.0)
    sc = np.array([L, L, L, L * n, L * n, L * n])
    x0s, xfs = xi0 / sc, xif / sc
    N = int(n_steps)
    th = np.linspace(float(theta0), float(thetaf), N + 1)
    dth = th[1] - th[0]

    t_build = _time.perf_counter()

    def rhs(t, y):
        F = th_matrix(t, e, Gs)
        P = y[:36].reshape(6, 6)
        Pi = y[36:72].reshape(6, 6)
        g = Gs**2 / (1.0 + e * np.cos(t)) ** 2
        return np.concatenate([(F @ P).ravel(), (-Pi @ F).ravel(), (g * Pi[:, 3:6]).ravel()])

    y0 = np.concatenate([np.eye(6).ravel(), np.eye(6).ravel(), np.zeros(18)])
    sol = _si.solve_ivp(rhs, (th[0], th[-1]), y0, method="DOP853", t_eval=th, rtol=1e-12, atol=1e-14)
    if not sol.success:
        raise RuntimeError(f"STM integration failed: {sol.message}")
    W = sol.y[72:].T.reshape(N + 1, 6, 3)
    Pf = sol.y[:36, -1].reshape(6, 6)
    Pfi = sol.y[36:72, -1].reshape(6, 6)
    dW = np.diff(W, axis=0)  # (N, 6, 3)
    Aeq = np.transpose(dW, (1, 0, 2)).reshape(6, 3 * N)
    beq = Pfi @ xfs - x0s
    build_time = _time.perf_counter() - t_build

    P = sp.identity(3 * N, format="csc") * dth
    q = np.zeros(3 * N)
    t0 = _time.perf_counter()
    m = osqp.OSQP()
    m.setup(P, q, sp.csc_matrix(Aeq), beq, beq, eps_abs=eps, eps_rel=eps, verbose=False,
            polishing=True, max_iter=100000)
    r = m.solve(raise_error=False)
    solve_time = _time.perf_counter() - t0
    Ts = np.asarray(r.x, dtype=float).reshape(N, 3)
    xN = Pf @ (x0s + Aeq @ Ts.ravel())
    cost = 0.5 * dth * float(np.sum(Ts * Ts)) * (L * n**2) ** 2
    return QPResult(cost=cost, theta=th, thrust=Ts * (L * n**2), solve_time=solve_time,
                    build_time=build_time, status=str(r.info.status),
                    terminal_error=(xN - xfs) * sc)
