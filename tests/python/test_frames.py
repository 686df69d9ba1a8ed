"""Tests of python/ffcore/frames.py.

Independent sources of the expected values:
* brahe's own Keplerian-elements -> ECI conversion (state_koe_to_eci, mean anomaly);
* two-body Keplerian motion, solved here from Kepler's equation (reference.mean_to_true, itself
  tested in test_reference.py), differentiated by finite differences for the transport theorem;
* the linear Tschauner-Hempel (TH) closed-form solution of ffcore.reference (Yamanaka-Ankersen
  Phi~, tested against DOP853 in test_reference.py): a deputy on a nearby Keplerian orbit
  must match it to SECOND order in the separation;
* geometry of the chief's orbit (position, velocity and angular momentum directions) for the
  LVLH rotation, the errata of /work/shared/papers/README.md for the correct form.
"""
from __future__ import annotations

import numpy as np
import pytest

from _ffpure import load

F = load("frames")
REF = load("reference")

MU = 3.986004418e14
# gto orbit of Dumitriu et al. (2005), section 4
A, E = 26624.1e3, 0.7304
INC, RAAN, ARGP = np.radians(7.0), 0.0, np.radians(-90.0)
T1, T2 = 14416.94, 28816.94


def kepler_state(sma, ecc, inc, raan, argp, m0, t, mu=MU):
    """Two-body ECI state at time t [s] for an orbit whose mean anomaly is m0 at t = 0."""
    n = np.sqrt(mu / sma**3)
    th = float(REF.mean_to_true(ecc, m0 + n * t))
    return F.kepler_to_eci(sma, ecc, inc, raan, argp, th, mu)


def chief(t):
    return kepler_state(A, E, INC, RAAN, ARGP, 0.0, t)


def test_kepler_to_eci_matches_brahe():
    """kepler_to_eci against brahe.state_koe_to_eci (mean anomaly input, brahe's GM)."""
    import brahe as bh

    th = 2.9
    M = float(REF.true_to_mean(E, th))
    mine = F.kepler_to_eci(A, E, INC, 0.3, ARGP, th, bh.GM_EARTH)
    theirs = bh.state_koe_to_eci(np.array([A, E, INC, 0.3, ARGP, M]), bh.AngleFormat.RADIANS)
    # both double precision; brahe's Kepler solve converges to ~1e-12 relative
    np.testing.assert_allclose(mine[:3], theirs[:3], rtol=0, atol=1e-5)
    np.testing.assert_allclose(mine[3:], theirs[3:], rtol=0, atol=1e-8)


@pytest.mark.parametrize("th", [0.1, 2.0, 2.889, 3.4, 5.9])
def test_round_trips(th):
    rng = np.random.default_rng(7)
    s = F.kepler_to_eci(A, E, INC, 0.4, 1.3, th, MU)
    el = F.eci_to_kepler(s, MU)
    assert el["sma"] == pytest.approx(A, rel=1e-12)
    assert el["ecc"] == pytest.approx(E, rel=1e-12)
    for k, v in (("inc", INC), ("raan", 0.4), ("argp", 1.3), ("theta", th)):
        assert el[k] == pytest.approx(v, abs=1e-11), k
    rel = rng.normal(size=(5, 6)) * np.array([1e3, 1e3, 1e3, 0.1, 0.1, 0.1])
    dep = F.rsw_to_eci(s, rel)
    np.testing.assert_allclose(F.eci_to_rsw(s, dep), rel, rtol=0, atol=1e-8)
    np.testing.assert_allclose(F.lvlh_to_rsw(F.rsw_to_lvlh(rel)), rel, rtol=0, atol=1e-12)
    td = F.theta_dot(s)
    np.testing.assert_allclose(F.dtheta_to_dt(F.dt_to_dtheta(rel, td), td), rel, rtol=1e-14)
    np.testing.assert_allclose(F.from_paper_order(F.to_paper_order(rel)), rel)
    # theta_dot from the state equals the Keplerian closed form
    assert td == pytest.approx(F.theta_dot_keplerian(A, E, th, MU), rel=1e-12)


def test_rsw_lvlh_axes():
    """x_D = y_RSW, y_D = -z_RSW, z_D = -x_RSW (README erratum), a proper rotation."""
    r = np.array([1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    np.testing.assert_array_equal(F.rsw_to_lvlh(r), [2.0, -3.0, -1.0, 0.2, -0.3, -0.1])
    assert np.linalg.det(F.T_LVLH_FROM_RSW) == pytest.approx(1.0)


def test_transport_theorem_against_finite_differences():
    """The d/dt relative velocity of eci_to_rsw equals the finite-difference derivative of the
    RSW relative position along two exact two-body trajectories (deputy on another orbit)."""
    dep = lambda t: kepler_state(A + 2e3, E + 1e-4, INC + 1e-4, 1e-4, ARGP - 1e-4, 2e-4, t)  # noqa: E731
    for t in (T1, 0.5 * (T1 + T2), 500.0):  # 500 s: near perigee, fast frame rotation
        h = 0.5 if t > 1000 else 0.05
        x = lambda tt: F.eci_to_rsw(chief(tt), dep(tt))[:3]  # noqa: E731
        fd = (-x(t + 2 * h) + 8 * x(t + h) - 8 * x(t - h) + x(t - 2 * h)) / (12 * h)
        v = F.eci_to_rsw(chief(t), dep(t))[3:]
        # 4th-order FD: truncation ~ h^4 x^(5), rounding ~ 1e-8 m / h; both < 1e-6 m/s here
        np.testing.assert_allclose(v, fd, rtol=0, atol=2e-6)


def th_linear(theta0, theta, xi0_rsw, mu=MU):
    """Closed-form linear TH propagation (reference: Yamanaka-Ankersen Phi~, eq. 6 maps)."""
    G = REF.orbit_constants(A, E, mu)["gamma"]
    xt0 = REF.to_pseudo(theta0, xi0_rsw, E, G)
    xt = REF.phi(theta, theta0, E) @ (REF.phi_inverse(theta0, theta0, E) @ xt0)
    return REF.from_pseudo(theta, xt, E, G)


def nonlinear_vs_th_error(eps):
    """Deputy on a Keplerian orbit with elements offset by eps * (fixed vector); RSW relative
    state at t2 (nonlinear, two-body exact) minus the TH prediction from the state at t1."""
    d = dict(a=800.0 * eps, e=4e-5 * eps, i=3e-5 * eps, O=2e-5 * eps, w=-3e-5 * eps, M=5e-5 * eps)
    dep = lambda t: kepler_state(A + d["a"], E + d["e"], INC + d["i"], RAAN + d["O"],  # noqa: E731
                                 ARGP + d["w"], d["M"], t)
    x1 = F.eci_to_rsw(chief(T1), dep(T1))
    x2 = F.eci_to_rsw(chief(T2), dep(T2))
    th1 = float(REF.time_to_true(A, E, MU, T1))
    th2 = float(REF.time_to_true(A, E, MU, T2))
    lin = th_linear(th1, th2, x1)
    return np.linalg.norm(x1[:3]), np.linalg.norm(x2[:3] - lin[:3]), np.linalg.norm(x2[3:] - lin[3:])


def test_nonlinear_relative_motion_is_th_to_second_order():
    """Error of the linear TH model against exact Keplerian relative motion must scale as the
    separation squared: halving the offsets divides it by ~4 (first-order frame or velocity
    mistakes would give ratio ~2 and errors comparable to the separation itself)."""
    out = [nonlinear_vs_th_error(eps) for eps in (1.0, 0.5, 0.25)]
    seps = [o[0] for o in out]
    errs_r = [o[1] for o in out]
    errs_v = [o[2] for o in out]
    assert 1e3 < seps[0] < 2e4  # km-level separation, as in the GTO scenario
    for k in (0, 1):
        assert errs_r[k] / errs_r[k + 1] == pytest.approx(4.0, rel=0.1)
        assert errs_v[k] / errs_v[k + 1] == pytest.approx(4.0, rel=0.1)
    # second order in d/r: |err| ~ sep^2 / r ~ (a few km)^2 / 4e7 m, well under 1 % of sep
    assert errs_r[0] < 1e-2 * seps[0]


def test_errata_rotation_is_the_lvlh_frame():
    """R = Rz(RAAN) Rx(i) Rz(argp+theta) T has columns (along-track, -h, nadir) of the chief,
    built independently from the chief's r and v; velocity map v_ECI = R_dot x + R v agrees
    with the transport-theorem route through RSW."""
    for raan, th in ((0.0, 2.9), (0.7, 1.1), (2.5, 4.0)):
        s = F.kepler_to_eci(A, E, INC, raan, ARGP, th, MU)
        C = F.rsw_basis_eci(s)  # columns r_hat, s_hat, w_hat
        expect = np.column_stack([C[:, 1], -C[:, 2], -C[:, 0]])
        R = F.lvlh_rotation_eci(raan, INC, ARGP, th)
        np.testing.assert_allclose(R, expect, rtol=0, atol=1e-13)
        # nadir: chief position = R @ (0, 0, -|r|)
        np.testing.assert_allclose(R @ [0, 0, -np.linalg.norm(s[:3])], s[:3], rtol=1e-13)
        td = F.theta_dot(s)
        rel = np.array([300.0, -200.0, 150.0, 0.02, -0.01, 0.03])  # LVLH, d/dt
        via_rsw = F.rsw_to_eci(s, F.lvlh_to_rsw(rel)) - s
        # via_rsw is a difference of two ~4.6e7 m vectors: rounding ~ 4.6e7 * 2e-16 ~ 1e-8 m
        np.testing.assert_allclose(F.lvlh_rotation_to_eci(raan, INC, ARGP, th, td, rel), via_rsw,
                                   rtol=0, atol=3e-8)
        np.testing.assert_allclose(F.eci_to_lvlh_rotation(raan, INC, ARGP, th, td, via_rsw), rel,
                                   rtol=0, atol=3e-8)
        # R_dot against a central difference of R along the Keplerian orbit
        dth = 1e-6
        Rd_fd = (F.lvlh_rotation_eci(raan, INC, ARGP, th + dth)
                 - F.lvlh_rotation_eci(raan, INC, ARGP, th - dth)) / (2 * dth) * td
        np.testing.assert_allclose(F.lvlh_rotation_rate_eci(raan, INC, ARGP, th, td), Rd_fd,
                                   rtol=0, atol=1e-12)


@pytest.mark.parametrize("passive", [True, False])
def test_printed_rotation_is_wrong(passive):
    """The paper's printed R = [Rz(argp+theta) Rx(i) Rz(RAAN)] T (either reading of the
    elementary rotations) is a rotation matrix but NOT the LVLH->IPQ map: on the GTO orbit it
    does not send the LVLH zenith (0, 0, -|r|) to the chief's position, nor x to the
    along-track direction; the errors are hundreds of km, not rounding."""
    th = float(REF.time_to_true(A, E, MU, 0.5 * (T1 + T2)))
    s = F.kepler_to_eci(A, E, INC, RAAN, ARGP, th, MU)
    Rp = F.lvlh_rotation_printed(RAAN, INC, ARGP, th, passive=passive)
    R = F.lvlh_rotation_eci(RAAN, INC, ARGP, th)
    np.testing.assert_allclose(Rp @ Rp.T, np.eye(3), atol=1e-14)  # still orthogonal
    miss = np.linalg.norm(Rp @ [0, 0, -np.linalg.norm(s[:3])] - s[:3])
    assert miss > 1e5  # > 100 km off (|r| ~ 4.6e7 m); the errata form hits it to 1e-8 relative
    assert np.max(np.abs(Rp - R)) > 1e-2
    # the printed velocity formula v = R_dot v_L + R v_L (velocity in both terms) is also wrong
    td = F.theta_dot(s)
    rel = np.array([300.0, -200.0, 150.0, 0.02, -0.01, 0.03])
    Rd = F.lvlh_rotation_rate_eci(RAAN, INC, ARGP, th, td)
    v_printed = Rd @ rel[3:] + R @ rel[3:]
    v_true = (F.rsw_to_eci(s, F.lvlh_to_rsw(rel)) - s)[3:]
    assert np.linalg.norm(v_printed - v_true) > 1e-3  # R_dot x term ~ td * |x| ~ 1e-2 m/s


def test_fast_cross_and_norm_are_numpys_bit_for_bit():
    """The per-step helpers (_cross3, _cross3_rows, _norm3) replace numpy.cross / numpy.linalg.norm
    for speed; expected values: numpy itself, EXACTLY (same floating-point operations), on random
    vectors spanning 1e-6..1e8 (GTO separations to ECI radii and velocities)."""
    rng = np.random.default_rng(5)
    for _ in range(500):
        a = rng.normal(size=3) * 10.0 ** rng.uniform(-6, 8, 3)
        b = rng.normal(size=3) * 10.0 ** rng.uniform(-6, 8, 3)
        x = rng.normal(size=(4, 3)) * 10.0 ** rng.uniform(-6, 8, (4, 1))
        assert np.array_equal(F._cross3(a, b), np.cross(a, b))
        assert np.array_equal(F._cross3_rows(a, x), np.cross(a, x))
        assert np.array_equal(F._cross3_rows(a, x[0]), np.cross(a, x[0]))
        assert F._norm3(a) == np.linalg.norm(a)
