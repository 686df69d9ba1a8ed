"""The GTO paper's LVLH_D model and its conversions, Dumitriu, Lima & Udrea 2005 eqs. 2-5
(C ``ff_lvlh.h``).
"""

from __future__ import annotations

from typing import Any, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

from ._cdata import N6 as _N6, Scalar, array_out as _array_out, reals as _reals, scalar as _scalar
from ._errors import Culprits as _Culprits, check as _check, culprits as _culprits
from ._ffcore_cffi import ffi, lib
from .orbit import Orbit, _orbit_c
from .th import _orbit_matrix

__all__ = ["lvlh_input_scale", "lvlh_a_blocks", "lvlh_a_matrix", "lvlh_stm", "rsw_to_lvlh_vector",
           "lvlh_to_rsw_vector", "rsw_dt_to_lvlh_dtheta", "lvlh_dtheta_to_rsw_dt", "lvlh_dt_to_dtheta",
           "lvlh_dtheta_to_dt", "lvlh_xyz_to_paper_order", "lvlh_paper_order_to_xyz"]

# Frame names used below: "rsw" (x radial, y along-track, z angular momentum)
# and "lvlh" = the C side's LVLH_D, the GTO paper's frame (x along-track,
# y = -angular momentum, z nadir). LVLH_D *states* are in the paper's order
# [x, x', z, z', y, y'] (ff_lvlh.h), RSW states in [x, y, z, vx, vy, vz].
# Velocity kinds: "dt" (m/s, time derivative in the rotating frame) or
# "dtheta" (m/rad, derivative with respect to the chief's true anomaly).


def lvlh_input_scale(orbit: Orbit, theta_rad: Scalar) -> float:
    """1/theta_dot^2 = (1-e^2)^3 / ((1 + e cos theta)^4 n^2) [s^2], the input scale of eqs. (2)-(3)."""
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    out = ffi.new("double *")
    _check(lib.ff_lvlh_input_scale(c, th, out), "theta=%r rad" % th, (("theta_rad", th),),
           _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))
    return float(out[0])


def lvlh_a_blocks(ecc: Scalar, theta_rad: Scalar) -> Tuple[np.ndarray, np.ndarray]:
    """(A_xz (4, 4) of eq. 4, A_y (2, 2) of eq. 5 with the errata), LVLH_D, d/dtheta velocities."""
    e, th = _scalar(ecc, "ecc"), _scalar(theta_rad, "theta_rad")
    a_xz, bxz = _array_out((4, 4))
    a_y, by = _array_out((2, 2))
    _check(lib.ff_lvlh_a_blocks(e, th, bxz, by), "e=%r, theta=%r rad" % (e, th),
           (("ecc", e), ("theta_rad", th)), _culprits(ECC_RANGE="ecc", OUT_OF_RANGE="theta_rad"))
    return a_xz, a_y


def lvlh_a_matrix(ecc: Scalar, theta_rad: Scalar) -> np.ndarray:
    """A(theta) (6, 6) of one spacecraft, LVLH_D, state order [x, x', z, z', y, y'] (eqs. 2-5)."""
    e, th = _scalar(ecc, "ecc"), _scalar(theta_rad, "theta_rad")
    out, buf = _array_out((_N6, _N6))
    _check(lib.ff_lvlh_a_matrix(e, th, buf), "e=%r, theta=%r rad" % (e, th),
           (("ecc", e), ("theta_rad", th)), _culprits(ECC_RANGE="ecc", OUT_OF_RANGE="theta_rad"))
    return out


def lvlh_stm(orbit: Orbit, theta_rad: Scalar, theta0_rad: Scalar) -> np.ndarray:
    """Closed-form transition Phi_D(theta; theta0) (6, 6) of the LVLH_D d/dtheta state (paper order)."""
    return _orbit_matrix(lib.ff_lvlh_stm, orbit, theta_rad, theta0_rad)


def _batched(cfun, x: npt.ArrayLike, width: int, name: str, detail: str,
             named: Sequence[Tuple[str, Any]] = (), culprits: Optional[_Culprits] = None) -> np.ndarray:
    """Apply a C map of one ``width``-vector to (width,) or (..., width) input."""
    arr = np.ascontiguousarray(_reals(x, name))
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError("%s must have shape (%d,) or (..., %d), got %s" % (name, width, width, arr.shape))
    flat = arr.reshape(-1, width)
    out = np.zeros_like(flat)
    ibuf = ffi.from_buffer("double[]", flat)
    obuf = ffi.from_buffer("double[]", out, require_writable=True)
    for i in range(flat.shape[0]):
        _check(cfun(ibuf + i * width, obuf + i * width), detail, tuple(named) + ((name, arr),), culprits)
    return out.reshape(arr.shape)


def rsw_to_lvlh_vector(v_rsw: npt.ArrayLike) -> np.ndarray:
    """3-vector(s) RSW -> LVLH_D components (any unit): (x_D, y_D, z_D) = (y_R, -z_R, -x_R).

    ``v_rsw`` (3,) or (..., 3); same shape out.
    """
    return _batched(lib.ff_lvlh_vec_from_rsw, v_rsw, 3, "v_rsw", "rsw -> lvlh vector")


def lvlh_to_rsw_vector(v_lvlh: npt.ArrayLike) -> np.ndarray:
    """3-vector(s) LVLH_D -> RSW components (any unit): (x_R, y_R, z_R) = (-z_D, x_D, -y_D)."""
    return _batched(lib.ff_lvlh_vec_to_rsw, v_lvlh, 3, "v_lvlh", "lvlh -> rsw vector")


def _state_map(cfun, orbit: Orbit, theta_rad: Scalar, x: npt.ArrayLike, name: str) -> np.ndarray:
    c = _orbit_c(orbit)
    th = _scalar(theta_rad, "theta_rad")
    return _batched(lambda i, o: cfun(c, th, i, o), x, _N6, name, "theta=%r rad" % th, (("theta_rad", th),),
                    _culprits(OUT_OF_RANGE="theta_rad", NOT_INITIALISED="orbit"))


def rsw_dt_to_lvlh_dtheta(orbit: Orbit, theta_rad: Scalar, state_rsw_dt: npt.ArrayLike) -> np.ndarray:
    """RSW state(s) [x, y, z, vx, vy, vz] (m, m/s, d/dt) at the chief's true anomaly theta ->
    LVLH_D state(s) [x, x', z, z', y, y'] (m, m/rad, d/dtheta). (6,) or (N, 6)."""
    return _state_map(lib.ff_lvlh_state_from_rsw_dt, orbit, theta_rad, state_rsw_dt, "state_rsw_dt")


def lvlh_dtheta_to_rsw_dt(orbit: Orbit, theta_rad: Scalar, state_lvlh_dtheta: npt.ArrayLike) -> np.ndarray:
    """Inverse of :func:`rsw_dt_to_lvlh_dtheta`: LVLH_D [x, x', z, z', y, y'] (d/dtheta) -> RSW
    [x, y, z, vx, vy, vz] (d/dt)."""
    return _state_map(lib.ff_lvlh_state_to_rsw_dt, orbit, theta_rad, state_lvlh_dtheta, "state_lvlh_dtheta")


def lvlh_dt_to_dtheta(orbit: Orbit, theta_rad: Scalar, state_lvlh_dt: npt.ArrayLike) -> np.ndarray:
    """LVLH_D state(s) in paper order with d/dt velocities (m/s, Table 1's kind) -> d/dtheta
    velocities (m/rad): v' = v / theta_dot. (6,) or (N, 6)."""
    return _state_map(lib.ff_lvlh_state_dt_to_dth, orbit, theta_rad, state_lvlh_dt, "state_lvlh_dt")


def lvlh_dtheta_to_dt(orbit: Orbit, theta_rad: Scalar, state_lvlh_dtheta: npt.ArrayLike) -> np.ndarray:
    """LVLH_D state(s) in paper order, d/dtheta velocities -> d/dt velocities: v = theta_dot v'."""
    return _state_map(lib.ff_lvlh_state_dth_to_dt, orbit, theta_rad, state_lvlh_dtheta, "state_lvlh_dtheta")


def lvlh_xyz_to_paper_order(state_xyz: npt.ArrayLike) -> np.ndarray:
    """[x, y, z, vx, vy, vz] -> the paper's (and the C side's) order [x, x', z, z', y, y']."""
    s = _reals(state_xyz, "state_xyz")
    if s.ndim == 0 or s.shape[-1] != _N6:
        raise ValueError("state_xyz must have shape (6,) or (..., 6), got %s" % (s.shape,))
    return s[..., [0, 3, 2, 5, 1, 4]].copy()


def lvlh_paper_order_to_xyz(state_paper: npt.ArrayLike) -> np.ndarray:
    """The paper's order [x, x', z, z', y, y'] -> [x, y, z, vx, vy, vz]."""
    s = _reals(state_paper, "state_paper")
    if s.ndim == 0 or s.shape[-1] != _N6:
        raise ValueError("state_paper must have shape (6,) or (..., 6), got %s" % (s.shape,))
    return s[..., [0, 4, 2, 1, 5, 3]].copy()
