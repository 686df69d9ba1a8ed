"""S~ (eq. 29) by quadrature (ffcore.reference).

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

import numpy as np
import scipy.integrate as _si

from .anomalies import _check_ecc, omega, true_to_ecc, true_to_mean
from .pseudo import _phi_core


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
        inc = _quad_increments(pts, theta0, e, epsrel)
    elif method == "quad_theta":
        inc = _quad_theta_increments(pts, theta0, e, epsrel)
    else:
        raise ValueError(f"unknown method {method!r}")
    cum = np.concatenate([np.zeros((1, 6, 6)), np.cumsum(inc, axis=0)], axis=0)
    cum = cum - cum[i0]
    S = cum[np.searchsorted(pts, thv)]
    S = 0.5 * (S + np.swapaxes(S, -1, -2))
    if scalar:
        return S[0]
    return S.reshape(th.shape + (6, 6))


def _quad_increments(pts, theta0, e, epsrel):
    """int of the S~ integrand between consecutive sorted pts [rad], adaptive quad_vec in E:
    (len(pts) - 1, 6, 6)."""
    Ep = true_to_ecc(e, pts)
    M0 = true_to_mean(e, theta0)
    return np.array(
        [
            _si.quad_vec(lambda E: _s_integrand_E(E, M0, e), a, b, epsabs=0.0, epsrel=epsrel, limit=2000)[0]
            for a, b in zip(Ep[:-1], Ep[1:])
        ]
    ).reshape(-1, 6, 6)


def _quad_theta_increments(pts, theta0, e, epsrel):
    """The same increments by adaptive quad_vec directly in theta, each interval split at the
    multiples of pi so that every piece is smooth and not too long: (len(pts) - 1, 6, 6)."""
    inc = []
    for a, b in zip(pts[:-1], pts[1:]):
        cuts = np.arange(np.ceil(a / np.pi), np.floor(b / np.pi) + 1) * np.pi
        br = np.unique(np.concatenate([[a], cuts[(cuts > a) & (cuts < b)], [b]]))
        acc = np.zeros((6, 6))
        for u, v in zip(br[:-1], br[1:]):
            acc += _si.quad_vec(lambda t: _s_integrand_theta(t, theta0, e), u, v,
                                epsabs=0.0, epsrel=epsrel, limit=2000)[0]
        inc.append(acc)
    return np.array(inc).reshape(-1, 6, 6)
