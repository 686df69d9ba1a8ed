"""The physical TH equations in true anomaly (eq. 1) and their DOP853 integration
(ffcore.reference): a check that uses no closed form and no pseudo coordinates.
"""
from __future__ import annotations

import numpy as np
import scipy.integrate as _si

from .anomalies import ecc_to_true, orbit_constants, true_to_ecc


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
