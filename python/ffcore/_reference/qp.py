"""Direct transcription of the energy-optimal problem as a QP solved with OSQP
(ffcore.reference; benchmark only, osqp imported lazily).
"""
from __future__ import annotations

import time as _time
from dataclasses import dataclass

import numpy as np
import scipy.integrate as _si

from .anomalies import _check_ecc, orbit_constants
from .physical import th_matrix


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
    Pf, Pfi, W = _qp_transition(e, Gs, th)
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


def _qp_transition(e, Gs, th):
    """The discrete dynamics in scaled units, by DOP853 on the physical TH equations in theta:
    (Phi_f, Phi_f^-1, W) with Phi the STM from th[0], W(theta_k) = int Phi^-1 g B dtheta at
    every step boundary, (len(th), 6, 3)."""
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
    W = sol.y[72:].T.reshape(th.size, 6, 3)
    return sol.y[:36, -1].reshape(6, 6), sol.y[36:72, -1].reshape(6, 6), W
