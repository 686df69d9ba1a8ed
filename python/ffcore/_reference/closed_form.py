"""The closed-form energy-optimal plan of Cho, Park & Choi (2008), eqs. (25)-(32)
(ffcore.reference): :func:`plan` and its result :class:`RefPlan` (thrust, state, delta-v).
The extended-precision evaluation it can hand over to lives in :mod:`.extended`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np
import scipy.integrate as _si
import scipy.linalg as _sla

from .anomalies import _TWO_PI, _check_ecc, ecc_to_true, omega, orbit_constants, true_to_ecc
from .extended import _ExtendedData, _ld, _plan_extended
from .pseudo import _phi_core, c_inverse, c_matrix, from_pseudo, phi, phi_inverse, to_pseudo
from .s_tilde import _leggauss, s_matrix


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
    ext: Optional[_ExtendedData] = None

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
        Ea, Eb = true_to_ecc(e, self.theta0), true_to_ecc(e, self.thetaf)
        if Eb == Ea:
            return 0.0
        sgn = 1.0 if Eb > Ea else -1.0
        lo, hi = min(Ea, Eb), max(Ea, Eb)
        cuts = np.unique(np.concatenate([[lo], self._thrust_minima_E(lo, hi), [hi]]))
        if method == "quad":
            tot = sum(_si.quad(lambda E: float(self._dv_integrand(E)), u, v, epsabs=0.0, epsrel=1e-12,
                               limit=500)[0]
                      for u, v in zip(cuts[:-1], cuts[1:]))
            return sgn * tot
        return sgn * self._dv_graded_gl(cuts, lo, hi)

    def _dv_integrand(self, E):
        """|T| dt/dE [m/s per rad of E], dt/dE = Gamma^2 / (rho sqrt(1-e^2))."""
        e = self.ecc
        q = 1.0 - e * e
        th = ecc_to_true(e, E)
        rho = 1.0 + e * np.cos(th)
        return np.linalg.norm(self.thrust(th), axis=-1) * self.gamma**2 / (rho * np.sqrt(q))

    def _dv_slope(self, E):
        """The sign of d|T|^2/dtheta = 2 T . T' at eccentric anomalies E (any positive factor)."""
        e = self.ecc
        th = ecc_to_true(e, E)
        F = _phi_core(np.cos(th), np.sin(th), omega(th, self.theta0, e), e, rows=6)
        rho = 1.0 + e * np.cos(th)
        u = F[..., :3, :] @ self.lambda0
        du = F[..., 3:, :] @ self.lambda0
        T = u / rho[..., None] ** 3
        dT = du / rho[..., None] ** 3 + 3.0 * e * np.sin(th)[..., None] * u / rho[..., None] ** 4
        return np.sum(T * dT, axis=-1)

    def _thrust_minima_E(self, lo, hi):
        """The local minima of |T| inside [lo, hi] (rad of E): sign changes of the slope on a
        grid of 512 per revolution (at least 64), refined by 60 vectorized bisections."""
        ngrid = int(max(64, np.ceil((hi - lo) / _TWO_PI * 512)))
        Eg = np.linspace(lo, hi, ngrid + 1)
        gg = self._dv_slope(Eg)
        brk = np.nonzero((gg[:-1] < 0.0) & (gg[1:] >= 0.0))[0]  # a local minimum of |T| inside
        a, b = Eg[brk], Eg[brk + 1]
        for _ in range(60):
            m = 0.5 * (a + b)
            neg = self._dv_slope(m) < 0.0
            a = np.where(neg, m, a)
            b = np.where(neg, b, m)
        return 0.5 * (a + b)

    def _dv_graded_gl(self, cuts, lo, hi):
        """int |T| dt/dE dE over [lo, hi] split at ``cuts``: graded panels, breakpoints at
        u = 0.5 s^k and 1 - 0.5 s^k in each piece, every panel further cut to at most pi/8 of
        E, 16-node Gauss-Legendre on each."""
        sig, K = 0.15, 18
        ug = 0.5 * sig ** np.arange(K, -1, -1)
        unit = np.concatenate([[0.0], ug, 1.0 - ug[::-1][1:], [1.0]])
        bps = (cuts[:-1, None] + (cuts[1:] - cuts[:-1])[:, None] * unit[None, :]).ravel()
        bps = np.unique(np.concatenate([bps, np.linspace(lo, hi, int(np.ceil((hi - lo) / (np.pi / 8))) + 1)]))
        x, w = _leggauss(16)
        h = np.diff(bps)
        En = bps[:-1, None] + 0.5 * h[:, None] * (x[None, :] + 1.0)
        return float(np.sum(self._dv_integrand(En) * w[None, :] * 0.5 * h[:, None]))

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
