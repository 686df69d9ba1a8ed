"""The extended-precision oracle, ``plan(..., precision="extended")`` (ffcore.reference).

Everything that determines J, Lambda~0, T and xi is recomputed in numpy.longdouble (x87
80-bit extended on x86-64 Linux: 64-bit mantissa, eps = 2^-63 = 1.08e-19): orbit constants,
pi, the anomalies (arctan2/sin/cos on longdouble arrays call glibc's atan2l/sinl/cosl),
Phi~, Psi~, C~^-1, K~, the Gauss-Legendre nodes and weights (Newton on the Legendre
three-term recurrence, in longdouble), the S~f quadrature, a Cholesky solve, Lambda~0, J and
the thrust/state evaluation.  Inputs are doubles, converted exactly.
"""
from __future__ import annotations

import functools as _functools
from dataclasses import dataclass

import numpy as np

from .anomalies import mean_to_true, true_to_mean
from .pseudo import _phi_core, _psi_core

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
    return _psi_core(np.cos(th), np.sin(th), _omega_ld(th, th0, e), e)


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
