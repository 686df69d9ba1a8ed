"""Dense (6N x 6N) numpy oracle of the Pontryagin planner of Dumitriu, Lima & Udrea (2005).

Written from the paper (sections 2.2, 3.4, 3.5, with the errata of
/work/shared/papers/README.md) and, for the exact discretization, from the derivation in
docs/pontryagin.md; it shares no code with the C planner and uses no structure: every matrix is
the full 6N x 6N one, so its cost is (6N)^3 per step. Frame LVLH_D (x along-track, y = -h,
z nadir), states per spacecraft [x, x', z, z', y, y'] (' = d/dtheta), spacecraft i at 6i.

* A(theta): eq. (4) for A_xz and eq. (5) as corrected by the errata,
  A_y = [[0, 1], [-1/rho, 2 e sin(theta)/rho]], rho = 1 + e cos(theta).
* Input scale g(theta) = (1-e^2)^3 / ((1 + e cos theta)^4 n^2) (eqs. 2-3); U_j = -g lambda_2j / 2
  (eq. 13); B^Lambda = -g^2/2 I* with I* = diag(0,1,0,1,0,1) (errata).
* euler (section 3.5): Abar = I + dtheta A(theta_k), Bbar = dtheta B^Lambda(theta_k),
  Cbar = I - dtheta A(theta_k)^T (costate eq. 11 without avoidance), then the recurrence
  P(0) = Abar(0), Q(0) = Bbar(0), N(0) = Cbar(0); P(k) = Abar(k) P(k-1),
  Q(k) = Abar(k) Q(k-1) + Bbar(k) N(k-1), N(k) = Cbar(k) N(k-1), and eq. (19)
  Q(n-1) Lambda(0) = b - P(n-1) a. Lambda(k) = N(k-1) Lambda(0), X(k+1) = Abar X(k) + Bbar Lambda(k).
* exact (docs/pontryagin.md): Abar(k) = Phi(theta_k+1, theta_k), the transition matrix taken
  from the numpy closed form of Cho et al. (ffcore.reference.phi / phi_inverse, pseudo
  coordinates) mapped to LVLH_D d/dtheta; G(k) = int_step Phi(theta_k+1, phi) E g(phi) dphi
  by 8-node Gauss-Legendre; Bbar = -G G^T / (2 dtheta), Cbar(k) = Abar(k+1)^-T,
  U(k) = -G(k)^T Lambda(k) / (2 dtheta); the same recurrence and solve.
"""

import numpy as np

from ffcore import reference

# RSW [x, y, z, x', y', z'] -> LVLH_D paper order [x, x', z, z', y, y']:
# x_D = y_R, z_D = -x_R, y_D = -z_R (errata), same for the derivatives.
_M = np.zeros((6, 6))
_M[0, 1] = 1.0
_M[1, 4] = 1.0
_M[2, 0] = -1.0
_M[3, 3] = -1.0
_M[4, 2] = -1.0
_M[5, 5] = -1.0
# E: acceleration (u_x, u_y, u_z) LVLH_D -> (x', z', y') rows of the paper-order state
_E = np.zeros((6, 3))
_E[1, 0] = 1.0
_E[3, 2] = 1.0
_E[5, 1] = 1.0


def a_matrix(theta, ecc, dtype=float):
    """A(theta) of one spacecraft, eqs. (4) and (5) (errata), paper order (dtype: e.g.
    np.longdouble with theta and ecc of that type, for a truth propagation)."""
    rho = 1.0 + ecc * np.cos(theta)
    es = ecc * np.sin(theta)
    a = np.zeros((6, 6), dtype=dtype)
    a[0, 1] = 1.0
    a[1] = [ecc * np.cos(theta) / rho, 2.0 * es / rho, -2.0 * es / rho, 2.0, 0.0, 0.0]
    a[2, 3] = 1.0
    a[3] = [2.0 * es / rho, -2.0, (3.0 + ecc * np.cos(theta)) / rho, 2.0 * es / rho, 0.0, 0.0]
    a[4, 5] = 1.0
    a[5, 4] = -1.0 / rho
    a[5, 5] = 2.0 * es / rho
    return a


def input_scale(theta, ecc, n_rad_s):
    """g = 1/theta_dot^2 = (1-e^2)^3 / ((1 + e cos theta)^4 n^2) [s^2] (eqs. 2-3)."""
    return (1.0 - ecc * ecc) ** 3 / ((1.0 + ecc * np.cos(theta)) ** 4 * n_rad_s ** 2)


def _pseudo_map(theta, ecc):
    """Gamma-free physical d/dtheta RSW [r, r'] -> pseudo [r~, r~']: r~ = rho r,
    r~' = -e sin(theta) r + rho r' (Cho et al. eq. 6 differentiated)."""
    rho = 1.0 + ecc * np.cos(theta)
    t = np.zeros((6, 6))
    t[:3, :3] = rho * np.eye(3)
    t[3:, :3] = -ecc * np.sin(theta) * np.eye(3)
    t[3:, 3:] = rho * np.eye(3)
    return t


def stm(theta, theta0, ecc):
    """Phi_D(theta, theta0) of one spacecraft, LVLH_D d/dtheta, from reference.phi."""
    pseudo = reference.phi(theta, theta0, ecc) @ reference.phi_inverse(theta0, theta0, ecc)
    rsw = np.linalg.solve(_pseudo_map(theta, ecc), pseudo @ _pseudo_map(theta0, ecc))
    return _M @ rsw @ _M.T


def _blockdiag(block, n_sc):
    return np.kron(np.eye(n_sc), block)


def plan(sma, ecc, mu, theta1, theta2, initial, target, steps, discretization):
    """Dense plan of N spacecraft. initial/target (N, 6) LVLH_D d/dtheta, paper order.

    Returns a dict: lambda0 (N, 6), controls (n, N, 3) [m/s^2] (u_x, u_y, u_z),
    trajectory (n+1, N, 6), cost = sum_k dtheta |U(k)|^2.
    """
    a0 = np.asarray(initial, dtype=float)
    b = np.asarray(target, dtype=float)
    n_sc = a0.shape[0]
    dim = 6 * n_sc
    n_mm = np.sqrt(mu / sma ** 3)
    dth = (theta2 - theta1) / steps
    thetas = theta1 + dth * np.arange(steps + 1)
    thetas[-1] = theta2
    istar = np.diag([0.0, 1.0, 0.0, 1.0, 0.0, 1.0])

    if discretization == "euler":
        abar = [_blockdiag(np.eye(6) + dth * a_matrix(th, ecc), n_sc) for th in thetas[:-1]]
        gs = [input_scale(th, ecc, n_mm) for th in thetas[:-1]]
        bbar = [_blockdiag(dth * (-0.5 * g * g) * istar, n_sc) for g in gs]
        cbar = [_blockdiag(np.eye(6) - dth * a_matrix(th, ecc).T, n_sc) for th in thetas[:-1]]

        def control(k, lam):
            lam = lam.reshape(n_sc, 6)
            return -0.5 * gs[k] * lam[:, [1, 5, 3]]  # (x', y', z') costates -> (u_x, u_y, u_z)
    elif discretization == "exact":
        xg, wg = np.polynomial.legendre.leggauss(8)
        abar1, g1 = [], []
        for k in range(steps):
            lo, hi = thetas[k], thetas[k + 1]
            abar1.append(stm(hi, lo, ecc))
            nodes = lo + 0.5 * (hi - lo) * (xg + 1.0)
            g = sum(w * 0.5 * (hi - lo) * stm(hi, ph, ecc) @ _E * input_scale(ph, ecc, n_mm)
                    for ph, w in zip(nodes, wg))
            g1.append(g)
        abar = [_blockdiag(m, n_sc) for m in abar1]
        gfull = [_blockdiag(g, n_sc) for g in g1]
        bbar = [-(g @ g.T) / (2.0 * dth) for g in gfull]
        cbar = [np.linalg.inv(abar[k + 1]).T for k in range(steps - 1)]

        def control(k, lam):
            return (-(gfull[k].T @ lam) / (2.0 * dth)).reshape(n_sc, 3)
    else:
        raise ValueError(discretization)

    # the paper's recurrence (section 3.5, items 1 and 2)
    p = abar[0].copy()
    q = bbar[0].copy()
    nmat = cbar[0].copy() if steps > 1 else None
    for k in range(1, steps):
        q = abar[k] @ q + bbar[k] @ nmat
        p = abar[k] @ p
        if k < steps - 1:
            nmat = cbar[k] @ nmat
    lam0 = np.linalg.solve(q, b.reshape(dim) - p @ a0.reshape(dim))

    x = a0.reshape(dim).copy()
    lam = lam0.copy()
    traj = [x.reshape(n_sc, 6).copy()]
    us = []
    for k in range(steps):
        if k > 0:
            lam = cbar[k - 1] @ lam
        us.append(control(k, lam))
        x = abar[k] @ x + bbar[k] @ lam
        traj.append(x.reshape(n_sc, 6).copy())
    us = np.array(us)
    return {"lambda0": lam0.reshape(n_sc, 6), "controls": us, "trajectory": np.array(traj),
            "cost": float(dth * np.sum(us ** 2))}
