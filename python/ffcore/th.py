"""Tschauner-Hempel matrices in pseudo coordinates, RSW frame (C ``ff_th.h``).

Pseudo states (Cho, Park & Choi 2008, eq. 2) are ``[x~, y~, z~, x~', y~', z~']`` with
x~ = (rho/Gamma) x in m s^-1/2 and ' = d/dtheta; physical RSW states are ``[x, y, z, vx, vy, vz]``
in m and m/s (d/dt). Matrices are numpy arrays of shape (6, 6) (row-major arrays of 36 reals in C).
"""

from __future__ import annotations

from typing import Optional

import numpy as np
import numpy.typing as npt

from ._cdata import (N6 as _N6, Scalar, array_in as _array_in, array_out as _array_out, index as _index,
                     scalar as _scalar)
from ._errors import check as _check, culprits as _culprits, larger as _larger
from ._ffcore_cffi import lib
from .orbit import Orbit, _orbit_c

__all__ = ["DEFAULT_NODES", "MAX_NODES", "GL_ORDER", "MAX_SPAN_REV", "STATE_DIM", "phi", "psi", "phi_inverse",
           "stm", "c_matrix", "c_inverse", "s_matrix", "physical_to_pseudo", "pseudo_to_physical"]

#: Default quadrature nodes per revolution of eccentric anomaly (FF_DEFAULT_NODES).
DEFAULT_NODES: int = int(lib.FF_DEFAULT_NODES)
#: Largest quadrature node count per revolution of E (FF_MAX_NODES).
MAX_NODES: int = int(lib.FF_MAX_NODES)
#: Gauss-Legendre nodes per panel; node counts must be multiples of it (FF_GL_ORDER).
GL_ORDER: int = int(lib.FF_GL_ORDER)
#: Longest manoeuvre in revolutions (FF_MAX_SPAN_REV).
MAX_SPAN_REV: int = int(lib.FF_MAX_SPAN_REV)
#: Dimension of a relative state (FF_STATE_DIM).
STATE_DIM: int = int(lib.FF_STATE_DIM)


def _orbit_matrix(cfun, orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """(6, 6) matrix of ``cfun(orbit, theta, theta0, out)`` (ff_th.h and ff_lvlh.h's matrices)."""
    c = _orbit_c(orbit)
    th, th0 = _scalar(theta_rad, "theta_rad"), _scalar(theta0_rad, "theta0_rad")
    out, buf = _array_out((_N6, _N6))
    _check(cfun(c, th, th0, buf), "theta=%r rad, theta0=%r rad" % (th, th0),
           (("theta_rad", th), ("theta0_rad", th0)),
           _culprits(OUT_OF_RANGE=_larger(("theta_rad", th), ("theta0_rad", th0)), NOT_INITIALISED="orbit"))
    return out


def phi(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Fundamental matrix Phi~(theta; theta0) of the pseudo state (eq. 16), (6, 6).

    Omega is measured from ``theta0_rad``.
    """
    return _orbit_matrix(lib.ff_th_phi, orbit, theta_rad, theta0_rad)


def psi(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Adjoint fundamental matrix Psi~(theta; theta0) (eq. 22, rows per the errata), (6, 6)."""
    return _orbit_matrix(lib.ff_th_psi, orbit, theta_rad, theta0_rad)


def phi_inverse(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Phi~^-1(theta; theta0) = C~^-1 Psi~^T (eq. 24), without numerical inversion, (6, 6)."""
    return _orbit_matrix(lib.ff_th_phi_inv, orbit, theta_rad, theta0_rad)


def stm(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Pseudo-state transition matrix Phi~(theta) Phi~^-1(theta0), (6, 6).

    Maps the pseudo state at ``theta0_rad`` to the one at ``theta_rad`` (either
    order). For physical RSW states wrap it with :func:`physical_to_pseudo` and
    :func:`pseudo_to_physical`.
    """
    return _orbit_matrix(lib.ff_th_stm, orbit, theta_rad, theta0_rad)


def _ecc_matrix(cfun, ecc: Scalar) -> np.ndarray:
    e = _scalar(ecc, "ecc")
    out, buf = _array_out((_N6, _N6))
    _check(cfun(e, buf), "e=%r" % e, (("ecc", e),), _culprits(ECC_RANGE="ecc"))
    return out


def c_matrix(ecc: Scalar) -> np.ndarray:
    """Constant C~ = Psi~^T Phi~ (eq. 23), (6, 6)."""
    return _ecc_matrix(lib.ff_th_c, ecc)


def c_inverse(ecc: Scalar) -> np.ndarray:
    """Closed-form C~^-1 (eq. 23 with the errata's rows 3 and 6), (6, 6)."""
    return _ecc_matrix(lib.ff_th_c_inv, ecc)


def s_matrix(orbit: Orbit, theta0_rad: Scalar, theta_rad: Scalar,
             nodes: Optional[int] = None) -> np.ndarray:
    """S~(theta) = integral from theta0 to theta of Phi~_A^T Phi~_A / rho^6 dphi (eq. 29), (6, 6).

    Args:
        nodes: Gauss-Legendre nodes per revolution of eccentric anomaly (a
            multiple of GL_ORDER in [GL_ORDER, MAX_NODES]); None for DEFAULT_NODES.
    """
    c = _orbit_c(orbit)
    th0, th = _scalar(theta0_rad, "theta0_rad"), _scalar(theta_rad, "theta_rad")
    n_nodes = DEFAULT_NODES if nodes is None else _index(nodes, "nodes", lib.FF_ERR_NODES_RANGE)
    out, buf = _array_out((_N6, _N6))
    _check(lib.ff_th_s_matrix(c, th0, th, n_nodes, buf),
           "theta0=%r rad, theta=%r rad, nodes=%d" % (th0, th, n_nodes),
           (("theta0_rad", th0), ("theta_rad", th)),
           _culprits(OUT_OF_RANGE=_larger(("theta_rad", th), ("theta0_rad", th0)), NOT_INITIALISED="orbit",
                     ANGLE_ORDER="theta_rad", SPAN_RANGE="theta_rad", NODES_RANGE="nodes"))
    return out


def physical_to_pseudo(orbit: Orbit, theta_rad: Scalar, state_rsw: npt.ArrayLike) -> np.ndarray:
    """Physical RSW state [m, m/s] at true anomaly theta -> pseudo state (inverse of eq. 6), (6,)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    x, xin = _array_in(state_rsw, (_N6,), "state_rsw")
    out, buf = _array_out((_N6,))
    _check(lib.ff_th_physical_to_pseudo(c, th, xin, buf), "theta=%r rad" % th, (("theta_rad", th), ("state_rsw", x)),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return out


def pseudo_to_physical(orbit: Orbit, theta_rad: Scalar, pseudo: npt.ArrayLike) -> np.ndarray:
    """Pseudo state at true anomaly theta -> physical RSW state [m, m/s] (eq. 6), (6,)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    x, xin = _array_in(pseudo, (_N6,), "pseudo")
    out, buf = _array_out((_N6,))
    _check(lib.ff_th_pseudo_to_physical(c, th, xin, buf), "theta=%r rad" % th, (("theta_rad", th), ("pseudo", x)),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return out
