"""The TH model in pseudo coordinates (ffcore.reference): A~ (eq. 5), the Yamanaka-Ankersen
fundamental matrix Phi~ (16), the adjoint Psi~ (22), C~ and C~^-1 (23), the inverse-free
Phi~^-1 (24) and the change between physical and pseudo states (eqs. 2, 6).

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
"""
from __future__ import annotations

import numpy as np

from .anomalies import _check_ecc, omega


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
    return _psi_core(np.cos(th), np.sin(th), omega(th, theta0, e), e)


def _psi_core(ct, st, Om, ecc):
    """Psi~ (eq. 22) from cos(theta), sin(theta) and Omega (same shapes, dtype kept)."""
    e = ecc
    rho = 1.0 + e * ct
    s = rho * st
    P = np.zeros(np.shape(ct) + (6, 6), dtype=np.result_type(ct, Om))  # longdouble in, longdouble out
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
