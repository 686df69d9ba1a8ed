"""Orbit constants and anomalies of the chief's Keplerian orbit (ffcore.reference).

True, eccentric and mean anomaly unwrapped across revolutions (continuous and increasing), time
since perigee passage, and Omega(theta) = int dphi / rho^2 in closed form (eq. 17).
"""
from __future__ import annotations

import numpy as np


MU_EARTH = 3.986004418e14  #: Earth's gravitational parameter [m^3/s^2]
_TWO_PI = 2.0 * np.pi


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
