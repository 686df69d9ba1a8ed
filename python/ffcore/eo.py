"""Energy-optimal reconfiguration of one deputy, Cho, Park & Choi 2008 (C ``ff_eo.h``).

RSW frame, SI units: states ``[x, y, z, vx, vy, vz]`` in m and m/s, thrust accelerations in
m/s^2, true anomalies unwrapped.
"""

from __future__ import annotations

from typing import Optional

import numpy as np
import numpy.typing as npt

from ._cdata import (N6 as _N6, MAT6 as _MAT6, Scalar, array_in as _array_in, index as _index,
                     reals as _reals, scalar as _scalar, unpack as _unpack)
from ._errors import (IllConditionedError, check as _check, culprits as _culprits, error_for_status,
                      larger as _larger)
from ._ffcore_cffi import ffi, lib
from .orbit import Orbit, _orbit_c
from .th import DEFAULT_NODES, GL_ORDER, MAX_NODES

__all__ = ["DELTA_V_NODE_FACTOR", "Plan", "plan"]

#: :attr:`Plan.delta_v` integrates |T| with this many times the plan's node
#: count (capped at MAX_NODES): |T| has kinks where a component of T changes
#: sign, so the quadrature converges more slowly than the smooth S~ integral.
DELTA_V_NODE_FACTOR: int = 8


class Plan:
    """An energy-optimal reconfiguration plan, the C ``FfEoPlan`` (made by :func:`plan`).

    Attributes (read-only copies of the C fields):
        orbit: the reference :class:`Orbit`.
        theta0, thetaf: start and end true anomaly [rad].
        nodes: quadrature nodes per revolution of E used for S~f (and for :meth:`state`).
        initial, final: RSW states [m, m/s] at theta0 and thetaf, (6,).
        cost: J = 1/2 integral of T.T dtheta [m^2/s^4] (eq. 31).
        lambda0: Lambda~0 (eq. 28), (6,).
        k: K~ (eq. 30), (6,).
        s_f: S~(thetaf) (eq. 29), (6, 6).
        a0: Phi~0^-1 xi~0, (6,).
        cond_estimate: 1-norm condition estimate of the equilibrated S~f solve.
    """

    def __init__(self, orbit: Orbit, cplan) -> None:
        self._c = cplan
        self.orbit = orbit
        self.theta0 = float(cplan.theta0_rad)
        self.thetaf = float(cplan.thetaf_rad)
        self.nodes = int(cplan.nodes)
        self.initial = _unpack(cplan.xi0_rsw, _N6)
        self.final = _unpack(cplan.xif_rsw, _N6)
        self.k = _unpack(cplan.k, _N6)
        self.s_f = _unpack(cplan.s_f, _MAT6).reshape(_N6, _N6)
        self.lambda0 = _unpack(cplan.lambda0, _N6)
        self.a0 = _unpack(cplan.a0, _N6)
        self.cost = float(cplan.cost_j)
        self.cond_estimate = float(cplan.cond_estimate)
        self._delta_v: Optional[float] = None

    def __repr__(self) -> str:
        return "Plan(%r, theta0=%r, thetaf=%r, nodes=%d, cost=%r)" % (
            self.orbit, self.theta0, self.thetaf, self.nodes, self.cost)

    def _cplan(self):
        cplan = getattr(self, "_c", None)
        if cplan is None:  # Plan.__new__(Plan) without __init__
            raise error_for_status(lib.FF_ERR_NOT_INITIALISED, "argument plan: never made by ffcore.plan", "plan")
        return cplan

    def _sample(self, cfun, theta_rad: npt.ArrayLike, width: int) -> np.ndarray:
        cplan = self._cplan()
        thetas = _reals(theta_rad, "theta_rad")
        flat = thetas.ravel()
        out = np.zeros((flat.size, width), dtype=np.float64)
        buf = ffi.from_buffer("double[]", out, require_writable=True)
        culprits = _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="plan")
        for i, th in enumerate(flat):
            _check(cfun(cplan, float(th), buf + i * width),
                   "theta=%r rad, plan over [%r, %r] rad" % (float(th), self.theta0, self.thetaf),
                   (("theta_rad", float(th)),), culprits)
        if thetas.ndim == 0:
            return out[0]
        return out.reshape(thetas.shape + (width,))

    def thrust(self, theta_rad: npt.ArrayLike) -> np.ndarray:
        """Optimal thrust acceleration T(theta), RSW [m/s^2] (eq. 25).

        A scalar theta gives shape (3,); an array of shape S gives S + (3,)
        (so K angles give (K, 3)). Angles must lie in [theta0, thetaf]
        (OutOfRangeError otherwise).
        """
        return self._sample(lib.ff_eo_thrust, theta_rad, 3)

    def state(self, theta_rad: npt.ArrayLike) -> np.ndarray:
        """Planned RSW state xi(theta) [m, m/s] (eq. 32): (6,) for a scalar, S + (6,) for an array."""
        return self._sample(lib.ff_eo_state, theta_rad, _N6)

    @property
    def delta_v_nodes(self) -> int:
        """Node count of :attr:`delta_v`: DELTA_V_NODE_FACTOR times the plan's, capped at MAX_NODES."""
        return min(DELTA_V_NODE_FACTOR * self.nodes, MAX_NODES - MAX_NODES % GL_ORDER)

    def delta_v_with(self, nodes: int) -> float:
        """Delta-v integral of |T| dt [m/s] with ``nodes`` per revolution of E (multiple of GL_ORDER)."""
        cplan = self._cplan()
        n_nodes = _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
        out = ffi.new("double *")
        _check(lib.ff_eo_delta_v(cplan, n_nodes, out), "nodes=%d" % n_nodes,
               culprits=_culprits(NODES_RANGE="nodes", NOT_INITIALISED="plan"))
        return float(out[0])

    @property
    def delta_v(self) -> float:
        """Delta-v, integral of |T| dt from theta0 to thetaf [m/s], with :attr:`delta_v_nodes` nodes."""
        if self._delta_v is None:
            self._delta_v = self.delta_v_with(self.delta_v_nodes)
        return self._delta_v


def plan(orbit: Orbit, theta0: Scalar, thetaf: Scalar, initial: npt.ArrayLike,
         final: npt.ArrayLike, nodes: Optional[int] = None) -> Plan:
    """Closed-form energy-optimal reconfiguration of one deputy (Cho, Park & Choi 2008).

    Minimises J = 1/2 integral of T.T dtheta subject to the Tschauner-Hempel
    equations, from ``initial`` at ``theta0`` to ``final`` at ``thetaf``.

    Args:
        orbit: reference orbit.
        theta0: start true anomaly [rad] (unwrapped).
        thetaf: end true anomaly [rad], > theta0, span <= MAX_SPAN_REV revolutions.
        initial: RSW state [x, y, z, vx, vy, vz] at theta0 [m, m/s].
        final: RSW state at thetaf [m, m/s].
        nodes: quadrature nodes per revolution of eccentric anomaly for S~f (multiple
            of GL_ORDER); None for DEFAULT_NODES, validated for every span up to MAX_SPAN_REV.

    Raises:
        NotFiniteError, AngleOrderError, SpanRangeError, NodesRangeError,
        OutOfRangeError, SingularMatrixError, IllConditionedError.
    """
    c = _orbit_c(orbit)
    th0, thf = _scalar(theta0, "theta0"), _scalar(thetaf, "thetaf")
    xi0, x0 = _array_in(initial, (_N6,), "initial")
    xif, xf = _array_in(final, (_N6,), "final")
    n_nodes = DEFAULT_NODES if nodes is None else _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
    cplan = ffi.new("FfEoPlan *")
    work = ffi.new("FfEoWork *")
    try:
        _check(lib.ff_eo_plan(c, th0, thf, x0, xf, n_nodes, cplan, work),
               "theta0=%r rad, thetaf=%r rad, nodes=%d" % (th0, thf, n_nodes),
               (("theta0", th0), ("thetaf", thf), ("initial", xi0), ("final", xif)),
               _culprits(NOT_INITIALISED="orbit", ANGLE_ORDER="thetaf", SPAN_RANGE="thetaf",
                         ECC_RANGE="orbit",  # the orbit's e above FF_EO_MAX_ECC (docs/envelope.md)
                         NODES_RANGE="nodes", OUT_OF_RANGE=_larger(("theta0", th0), ("thetaf", thf))))
    except IllConditionedError as err:
        err.cond_estimate = float(cplan.cond_estimate)  # ff_eo_plan keeps it (docs/errors.md)
        err.miss_rel = float(cplan.miss_rel)  # the self-check's miss, kept when it refused
        raise
    return Plan(orbit, cplan)
