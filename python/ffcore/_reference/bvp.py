"""The Euler-Lagrange system of the energy-optimal problem in physical coordinates and its
numerical solution by scipy.integrate.solve_bvp (ffcore.reference): a check of the closed form
that uses no fundamental matrix.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.integrate as _si

from .anomalies import _TWO_PI, _check_ecc, ecc_to_true, orbit_constants, true_to_ecc
from .physical import th_matrix, th_rhs_physical
from .s_tilde import _leggauss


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
    n = orbit_constants(sma, e, mu)["n"]
    Gs = (1.0 - e * e) ** 0.75  # Gamma in units where the time unit is 1/n
    xi0 = np.asarray(xi0_rsw, dtype=float).reshape(6)
    xif = np.asarray(xif_rsw, dtype=float).reshape(6)
    L = max(np.linalg.norm(xi0[:3]), np.linalg.norm(xif[:3]), 1.0)
    sc = np.array([L, L, L, L * n, L * n, L * n])
    x0, xf = xi0 / sc, xif / sc
    th0, thf = float(theta0), float(thetaf)
    mesh = _bvp_mesh(e, th0, thf, n_mesh)
    res, sig = _bvp_solve(e, Gs, mesh, x0, xf, tol, max_nodes)
    out = BVPSolution(sol=res, ecc=e, n=n, length_unit=L, theta0=th0, thetaf=thf, tol=tol,
                      costate_scale=sig)
    out.cost = _bvp_cost(out)
    return out


def _bvp_mesh(e, th0, thf, n_mesh):
    """Initial mesh in theta [rad], uniform in the eccentric anomaly (n_mesh points, default 200
    per revolution of E and at least 200), ends exactly th0 and thf."""
    Ea, Eb = true_to_ecc(e, th0), true_to_ecc(e, thf)
    if n_mesh is None:
        n_mesh = int(max(200, 200 * (Eb - Ea) / _TWO_PI))
    mesh = ecc_to_true(e, np.linspace(Ea, Eb, n_mesh))
    mesh[0], mesh[-1] = th0, thf
    return mesh


def _bvp_system(e, Gs, sig):
    """Right-hand side and Jacobian of the state/costate system in scaled units, the costate
    scaled by sig (lambda = sig * mu): fun(theta, Y) -> (12, m), jac(theta) -> (12, 12, m)."""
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


def _bvp_solve(e, Gs, mesh, x0, xf, tol, max_nodes):
    """solve_bvp in two passes: pass 1 (loose) only to find the size of the costate; pass 2 with
    the costate rescaled so that state and scaled costate are of the same size (otherwise the
    collocation residual hits a rounding floor when |lambda| >> |X|, e.g. short arcs or large
    manoeuvres).  Returns (pass-2 result, costate scale)."""
    def bc(ya, yb):
        return np.concatenate([ya[:6] - x0, yb[:6] - xf])

    bcj_a = np.zeros((12, 12))
    bcj_a[:6, :6] = np.eye(6)
    bcj_b = np.zeros((12, 12))
    bcj_b[6:, :6] = np.eye(6)

    Y0 = np.zeros((12, mesh.size))
    u = (mesh - mesh[0]) / (mesh[-1] - mesh[0])
    Y0[:6] = x0[:, None] * (1.0 - u) + xf[:, None] * u
    fun, jac = _bvp_system(e, Gs, 1.0)
    r1 = _si.solve_bvp(fun, bc, mesh, Y0, fun_jac=lambda th, Y: jac(th),
                       bc_jac=lambda ya, yb: (bcj_a, bcj_b), tol=1e-3, max_nodes=max_nodes)
    sig = float(np.max(np.abs(r1.y[6:])) / max(np.max(np.abs(r1.y[:6])), 1e-300))
    sig = sig if np.isfinite(sig) and sig > 0.0 else 1.0
    Y1 = r1.y.copy()
    Y1[6:] /= sig
    fun, jac = _bvp_system(e, Gs, sig)
    res = _si.solve_bvp(fun, bc, r1.x, Y1, fun_jac=lambda th, Y: jac(th),
                        bc_jac=lambda ya, yb: (bcj_a, bcj_b), tol=tol, max_nodes=max_nodes)
    return res, sig


def _bvp_cost(out):
    """J = 1/2 int T.T dtheta [m^2/s^4] of the solution's (C1 cubic) interpolant: 8-node
    Gauss-Legendre between consecutive points of the final mesh."""
    x, w = _leggauss(8)
    m = out.sol.x
    h = np.diff(m)
    tn = m[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)
    T = out.thrust(tn.ravel()).reshape(tn.shape + (3,))
    return 0.5 * float(np.sum(np.sum(T * T, axis=-1) * w[None, :] * 0.5 * h[:, None]))
