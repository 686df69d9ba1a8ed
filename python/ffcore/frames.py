"""Frame transformations for formation flying (pure numpy; no C extension needed).

Every function names the frames it maps between and the kind of velocity it takes or returns.

Frames
------
* **ECI** (= the paper's IPQ, Dumitriu, Lima & Udrea 2005, section 2.1): Earth-centred inertial,
  x to the vernal equinox, z to the north pole.  States ``[r (m), v (m/s)]``, v = inertial d/dt.
* **RSW** (Hill / RTN) of the chief: x radial (outward), y along-track (completes the triad),
  z along the chief's orbital angular momentum h.  This is the frame of Cho, Park & Choi (2008)
  and of :mod:`ffcore.reference`.
* **LVLH** = the GTO paper's frame (Dumitriu et al. 2005, section 2.1 and the errata in
  /work/shared/papers/README.md): x completes the triad (along-track), y = -angular momentum,
  z = nadir.  ``x_D = y_RSW, y_D = -z_RSW, z_D = -x_RSW`` (a constant proper rotation).

Relative states ``[x, y, z, vx, vy, vz]`` (m, m/s) are those of a deputy with respect to the
chief, in RSW or LVLH axes.  Their velocity is either

* ``dt``: the time derivative *seen in the rotating frame* (transport theorem
  ``v_rel = C^T (v_d - v_c) - omega x rho``, omega = (h/r^2) h_hat the chief's RSW angular
  velocity, exact for the chief's eccentric Keplerian motion), or
* ``dtheta``: the derivative with respect to the chief's true anomaly, ``d/dtheta = (d/dt) /
  theta_dot`` with ``theta_dot = h / r^2`` (the state of the paper's eqs. 2-5).

The state ORDER is always ``[x, y, z, vx, vy, vz]`` here; the paper's planner orders its state
``[x, x', z, z', y, y']`` (see :func:`to_paper_order`).

The rotation matrix of the GTO paper (section 2.1) is misprinted; :func:`lvlh_rotation_eci`
implements the errata's form ``R = Rz(RAAN) Rx(i) Rz(argp + theta) T`` with ACTIVE elementary
rotations (columns of R = LVLH axes in ECI), and the velocity transformation
``v_ECI = R_dot x_LVLH + R v_LVLH``.  :func:`lvlh_rotation_printed` is the paper's printed form,
kept only so that a test can show it is wrong.

Scope of the angular velocity: for a perturbed chief the osculating RSW frame also turns about
its radial axis at (r / h) a_h (a_h = out-of-plane perturbing acceleration).  That term is
neglected here (|a_h| < 1e-5 m/s^2 near GTO apogee gives < 1e-9 rad/s); the frame angular
velocity used is the two-body one, h/r^2 along h, computed from the chief's actual r and v.
"""
from __future__ import annotations

import numpy as np

__all__ = [
    "rot_x",
    "rot_z",
    "T_LVLH_FROM_RSW",
    "kepler_to_eci",
    "eci_to_kepler",
    "rsw_basis_eci",
    "rsw_angular_velocity_eci",
    "theta_dot",
    "theta_dot_keplerian",
    "eci_to_rsw",
    "rsw_to_eci",
    "rsw_to_lvlh",
    "lvlh_to_rsw",
    "dt_to_dtheta",
    "dtheta_to_dt",
    "lvlh_rotation_eci",
    "lvlh_rotation_rate_eci",
    "lvlh_rotation_printed",
    "eci_to_lvlh_rotation",
    "lvlh_rotation_to_eci",
    "to_paper_order",
    "from_paper_order",
]

# --------------------------------------------------------------------------------------------
# Elementary rotations and the constant RSW -> LVLH map
# --------------------------------------------------------------------------------------------


def rot_x(angle_rad: float) -> np.ndarray:
    """ACTIVE rotation by ``angle_rad`` about x: rot_x(a) @ v turns v by +a (right hand)."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(angle_rad: float) -> np.ndarray:
    """ACTIVE rotation by ``angle_rad`` about z: rot_z(a) @ v turns v by +a (right hand)."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


#: Components in LVLH (paper) axes from components in RSW axes: ``v_LVLH = T_LVLH_FROM_RSW @
#: v_RSW``, i.e. x_D = y_RSW, y_D = -z_RSW, z_D = -x_RSW.  A proper rotation (det = +1).
T_LVLH_FROM_RSW = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]])

#: The constant matrix T of the paper (section 2.1): ``v_RSW = T @ v_LVLH`` (T = T_LVLH_FROM_RSW^T).
T_PAPER = T_LVLH_FROM_RSW.T.copy()

# Small-vector helpers of the per-step conversions. numpy.cross spends ~45 us per call on axis
# bookkeeping for a single 3-vector; these do the SAME floating-point operations (a1 b2 - a2 b1,
# a2 b0 - a0 b2, a0 b1 - a1 b0; sqrt(x . x) as numpy.linalg.norm), so results are bit-identical
# (tests/python/test_frames.py compares them with numpy.cross / numpy.linalg.norm).


def _cross3(a, b) -> np.ndarray:
    """numpy.cross(a, b) of two 3-vectors (bit-identical)."""
    a0, a1, a2 = a.tolist() if isinstance(a, np.ndarray) else a
    b0, b1, b2 = b.tolist() if isinstance(b, np.ndarray) else b
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def _cross3_rows(w, x) -> np.ndarray:
    """numpy.cross(w, x) of a 3-vector w and x of shape (3,) or (..., 3) (bit-identical)."""
    w0, w1, w2 = w.tolist()
    x0, x1, x2 = x[..., 0], x[..., 1], x[..., 2]
    return np.stack([w1 * x2 - w2 * x1, w2 * x0 - w0 * x2, w0 * x1 - w1 * x0], axis=-1)


def _norm3(v: np.ndarray) -> float:
    """numpy.linalg.norm of a 1-D float vector (sqrt(v . v), the same operations)."""
    return float(np.sqrt(v.dot(v)))


# --------------------------------------------------------------------------------------------
# Keplerian elements <-> ECI state of the chief
# --------------------------------------------------------------------------------------------


def kepler_to_eci(sma_m, ecc, inc_rad, raan_rad, argp_rad, theta_rad, mu_m3s2) -> np.ndarray:
    """Chief ECI state ``[r (m), v (m/s)]`` (inertial velocity) from classical Keplerian
    elements: semi-major axis [m], eccentricity [-] in [0, 1), inclination, RAAN, argument of
    perigee and TRUE anomaly [rad], gravitational parameter [m^3/s^2].

    r = Rz(RAAN) Rx(i) Rz(argp) r_pf with the perifocal r_pf = p/(1+e cos th) [cos th, sin th, 0]
    and v_pf = sqrt(mu/p) [-sin th, e + cos th, 0]."""
    e = float(ecc)
    if not (0.0 <= e < 1.0):
        raise ValueError(f"eccentricity must be in [0, 1), got {ecc!r}")
    p = sma_m * (1.0 - e * e)
    th = float(theta_rad)
    rmag = p / (1.0 + e * np.cos(th))
    r_pf = rmag * np.array([np.cos(th), np.sin(th), 0.0])
    v_pf = np.sqrt(mu_m3s2 / p) * np.array([-np.sin(th), e + np.cos(th), 0.0])
    Q = rot_z(raan_rad) @ rot_x(inc_rad) @ rot_z(argp_rad)
    return np.concatenate([Q @ r_pf, Q @ v_pf])


def eci_to_kepler(state_eci, mu_m3s2) -> dict:
    """Osculating Keplerian elements of an ECI state ``[r (m), v (m/s)]`` (inertial velocity).

    Returns a dict: ``sma`` [m], ``ecc`` [-], ``inc``, ``raan``, ``argp``, ``theta`` (true
    anomaly) [rad] with raan, argp, theta in [0, 2 pi).  Non-singular for 0 < e < 1 and
    0 < i < pi (the GTO case); for e = 0 or i = 0 the undefined angles are set to 0 and the
    remaining angle measured from the line of nodes / x axis."""
    s = np.asarray(state_eci, dtype=float).reshape(6)
    r, v = s[:3], s[3:]
    rn, vn = _norm3(r), _norm3(v)
    h = _cross3(r, v)
    hn = _norm3(h)
    evec = _cross3(v, h) / mu_m3s2 - r / rn
    e = _norm3(evec)
    sma = 1.0 / (2.0 / rn - vn * vn / mu_m3s2)
    inc = np.arccos(np.clip(h[2] / hn, -1.0, 1.0))
    nvec = np.array([-h[1], h[0], 0.0])
    nn = _norm3(nvec)
    two_pi = 2.0 * np.pi
    if nn > 1e-12 * hn:
        raan = np.arctan2(nvec[1], nvec[0]) % two_pi
        nhat = nvec / nn
    else:
        raan = 0.0
        nhat = np.array([1.0, 0.0, 0.0])
    what = h / hn
    if e > 1e-14:
        ehat = evec / e
        argp = np.arctan2(np.dot(_cross3(nhat, ehat), what), np.dot(nhat, ehat)) % two_pi
        theta = np.arctan2(np.dot(_cross3(ehat, r), what), np.dot(ehat, r)) % two_pi
    else:
        argp = 0.0
        theta = np.arctan2(np.dot(_cross3(nhat, r), what), np.dot(nhat, r)) % two_pi
    return {"sma": sma, "ecc": e, "inc": inc, "raan": raan, "argp": argp, "theta": theta}


# --------------------------------------------------------------------------------------------
# RSW frame of the chief
# --------------------------------------------------------------------------------------------


def rsw_basis_eci(chief_eci) -> np.ndarray:
    """(3, 3) matrix C whose COLUMNS are the chief's RSW unit vectors (r_hat, s_hat, w_hat) in
    ECI components: ``v_ECI = C @ v_RSW``.  ``chief_eci`` = [r (m), v (m/s)] ECI."""
    s = np.asarray(chief_eci, dtype=float).reshape(6)
    r, v = s[:3], s[3:]
    rh = r / _norm3(r)
    h = _cross3(r, v)
    wh = h / _norm3(h)
    sh = _cross3(wh, rh)
    return np.column_stack([rh, sh, wh])


def rsw_angular_velocity_eci(chief_eci) -> np.ndarray:
    """Angular velocity [rad/s] of the chief's RSW frame in ECI components, (h/r^2) w_hat =
    (r x v)/r^2 (two-body; see the module note on the neglected (r/h) a_h term)."""
    s = np.asarray(chief_eci, dtype=float).reshape(6)
    r, v = s[:3], s[3:]
    return _cross3(r, v) / np.dot(r, r)


def theta_dot(chief_eci) -> float:
    """theta_dot = h / r^2 [rad/s] of the chief from its ECI state."""
    return _norm3(rsw_angular_velocity_eci(chief_eci))


def theta_dot_keplerian(sma_m, ecc, theta_rad, mu_m3s2):
    """theta_dot = n (1 + e cos theta)^2 / (1 - e^2)^{3/2} [rad/s] on a Keplerian orbit
    (true anomaly ``theta_rad`` [rad], vectorized)."""
    n = np.sqrt(mu_m3s2 / sma_m**3)
    return n * (1.0 + ecc * np.cos(theta_rad)) ** 2 / (1.0 - ecc * ecc) ** 1.5


def eci_to_rsw(chief_eci, deputy_eci) -> np.ndarray:
    """Relative state of deputy(s) w.r.t. the chief in RSW axes, velocity = d/dt in the
    rotating RSW frame (transport theorem, omega = h/r^2 along h).

    ``chief_eci`` (6,) and ``deputy_eci`` (6,) or (N, 6): ECI [m, m/s], inertial velocities.
    Returns (6,) or (N, 6) [m, m/s]."""
    c = np.asarray(chief_eci, dtype=float).reshape(6)
    d = np.asarray(deputy_eci, dtype=float)
    C = rsw_basis_eci(c)
    w = rsw_angular_velocity_eci(c)
    dr = d[..., :3] - c[:3]
    dv = d[..., 3:] - c[3:] - _cross3_rows(w, dr)
    return np.concatenate([dr @ C, dv @ C], axis=-1)


def rsw_to_eci(chief_eci, rel_rsw) -> np.ndarray:
    """Inverse of :func:`eci_to_rsw`: deputy ECI state(s) [m, m/s] (inertial velocity) from the
    chief's ECI state and relative RSW state(s) (velocity d/dt in the rotating frame)."""
    c = np.asarray(chief_eci, dtype=float).reshape(6)
    x = np.asarray(rel_rsw, dtype=float)
    C = rsw_basis_eci(c)
    w = rsw_angular_velocity_eci(c)
    dr = x[..., :3] @ C.T
    dv = x[..., 3:] @ C.T + _cross3_rows(w, dr)
    return np.concatenate([c[:3] + dr, c[3:] + dv], axis=-1)


# --------------------------------------------------------------------------------------------
# RSW <-> LVLH (paper) and d/dt <-> d/dtheta
# --------------------------------------------------------------------------------------------


def rsw_to_lvlh(rel_rsw) -> np.ndarray:
    """Relative state(s) RSW -> LVLH (paper axes), same velocity kind in and out (d/dt or
    d/dtheta: the map is a constant rotation).  (6,) or (N, 6)."""
    x = np.asarray(rel_rsw, dtype=float)
    return np.concatenate([x[..., :3] @ T_LVLH_FROM_RSW.T, x[..., 3:] @ T_LVLH_FROM_RSW.T], axis=-1)


def lvlh_to_rsw(rel_lvlh) -> np.ndarray:
    """Relative state(s) LVLH (paper axes) -> RSW, same velocity kind in and out."""
    x = np.asarray(rel_lvlh, dtype=float)
    return np.concatenate([x[..., :3] @ T_LVLH_FROM_RSW, x[..., 3:] @ T_LVLH_FROM_RSW], axis=-1)


def dt_to_dtheta(rel, theta_dot_rads) -> np.ndarray:
    """Relative state(s) with d/dt velocities [m/s] -> d/dtheta velocities [m/rad] (any axes):
    v' = v / theta_dot.  ``theta_dot_rads`` scalar or (N,) [rad/s] of the chief."""
    x = np.array(rel, dtype=float)
    td = np.asarray(theta_dot_rads, dtype=float)
    x[..., 3:] = x[..., 3:] / (td[..., None] if td.ndim else td)
    return x


def dtheta_to_dt(rel, theta_dot_rads) -> np.ndarray:
    """Relative state(s) with d/dtheta velocities [m/rad] -> d/dt velocities [m/s]."""
    x = np.array(rel, dtype=float)
    td = np.asarray(theta_dot_rads, dtype=float)
    x[..., 3:] = x[..., 3:] * (td[..., None] if td.ndim else td)
    return x


def to_paper_order(state_xyz) -> np.ndarray:
    """[x, y, z, vx, vy, vz] -> the paper's per-spacecraft order [x, x', z, z', y, y']."""
    s = np.asarray(state_xyz, dtype=float)
    return s[..., [0, 3, 2, 5, 1, 4]]


def from_paper_order(state_paper) -> np.ndarray:
    """The paper's order [x, x', z, z', y, y'] -> [x, y, z, vx, vy, vz]."""
    s = np.asarray(state_paper, dtype=float)
    return s[..., [0, 4, 2, 1, 5, 3]]


# --------------------------------------------------------------------------------------------
# The paper's LVLH <-> IPQ rotation (section 2.1, corrected by the errata)
# --------------------------------------------------------------------------------------------


def lvlh_rotation_eci(raan_rad, inc_rad, argp_rad, theta_rad) -> np.ndarray:
    """R (3, 3) with ``x_ECI = R @ x_LVLH`` (components of a vector; LVLH = the paper's axes),
    errata form with ACTIVE rotations: R = Rz(RAAN) Rx(i) Rz(argp + theta) T, T = T_PAPER.
    Its columns are the LVLH unit vectors (along-track, -h, nadir) in ECI."""
    return rot_z(raan_rad) @ rot_x(inc_rad) @ rot_z(argp_rad + theta_rad) @ T_PAPER


def lvlh_rotation_rate_eci(raan_rad, inc_rad, argp_rad, theta_rad, theta_dot_rads) -> np.ndarray:
    """dR/dt (3, 3) [1/s] of :func:`lvlh_rotation_eci` for a Keplerian chief (only theta
    varies): Rz(RAAN) Rx(i) Rz'(argp + theta) T theta_dot."""
    u = argp_rad + theta_rad
    c, s = np.cos(u), np.sin(u)
    dRz = np.array([[-s, -c, 0.0], [c, -s, 0.0], [0.0, 0.0, 0.0]])
    return rot_z(raan_rad) @ rot_x(inc_rad) @ dRz @ T_PAPER * theta_dot_rads


def lvlh_rotation_printed(raan_rad, inc_rad, argp_rad, theta_rad, passive=True) -> np.ndarray:
    """The rotation R EXACTLY AS PRINTED in Dumitriu et al. (2005), section 2.1:
    R = [Rz(argp + theta) Rx(i) Rz(RAAN)] T.  WRONG (see the errata): kept only for the test
    that demonstrates it.  ``passive=True`` reads Rz, Rx as passive (frame) rotations, as in
    Sidi (1997) which the paper cites; ``passive=False`` as active ones."""
    if passive:
        Rz = lambda a: rot_z(a).T  # noqa: E731
        Rx = lambda a: rot_x(a).T  # noqa: E731
    else:
        Rz, Rx = rot_z, rot_x
    return Rz(argp_rad + theta_rad) @ Rx(inc_rad) @ Rz(raan_rad) @ T_PAPER


def lvlh_rotation_to_eci(raan_rad, inc_rad, argp_rad, theta_rad, theta_dot_rads, rel_lvlh) -> np.ndarray:
    """Relative state LVLH (d/dt velocity in the rotating frame) -> relative state in ECI axes
    (inertial d/dt of the separation) with the errata's formula x_ECI = R x, v_ECI = R_dot x +
    R v (Keplerian chief at true anomaly theta)."""
    R = lvlh_rotation_eci(raan_rad, inc_rad, argp_rad, theta_rad)
    Rd = lvlh_rotation_rate_eci(raan_rad, inc_rad, argp_rad, theta_rad, theta_dot_rads)
    x = np.asarray(rel_lvlh, dtype=float)
    return np.concatenate([x[..., :3] @ R.T, x[..., :3] @ Rd.T + x[..., 3:] @ R.T], axis=-1)


def eci_to_lvlh_rotation(raan_rad, inc_rad, argp_rad, theta_rad, theta_dot_rads, rel_eci) -> np.ndarray:
    """Inverse of :func:`lvlh_rotation_to_eci`: x = R^T x_ECI, v = R^T (v_ECI - R_dot x)."""
    R = lvlh_rotation_eci(raan_rad, inc_rad, argp_rad, theta_rad)
    Rd = lvlh_rotation_rate_eci(raan_rad, inc_rad, argp_rad, theta_rad, theta_dot_rads)
    y = np.asarray(rel_eci, dtype=float)
    x = y[..., :3] @ R
    v = (y[..., 3:] - x @ Rd.T) @ R
    return np.concatenate([x, v], axis=-1)
