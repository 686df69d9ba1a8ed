"""Tests of the independent numpy/scipy reference (python/ffcore/reference.py).

Every expected value comes from a source independent of the function under test: the paper's
printed numbers (Cho, Park & Choi 2008, section 3) and the checked notes of
/work/shared/papers/README.md, mathematical identities (Psi~^T Phi~ = C~, Phi~' = A~ Phi~),
adaptive scipy quadrature, DOP853 integration of the physical equations, solve_bvp, OSQP.

The module is loaded by file path so that these tests run whether or not the C extension is
built (python/ffcore/__init__.py belongs to the binding and may import it).
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate, optimize

_PATH = Path(__file__).resolve().parents[2] / "python" / "ffcore" / "reference.py"
_spec = importlib.util.spec_from_file_location("_ffcore_reference_under_test", _PATH)
R = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = R  # dataclasses need the module registered
_spec.loader.exec_module(R)

MU = 3.986004418e14
# Paper case, eq. (34)
A_P, E_P, TH0_P, THF_P = 7.78e6, 0.1, 0.0, 2.0 * np.pi
XI0_P = np.array([250.0, 0.0, 500.0, 0.0, -0.539385, 0.0])
XIF_P = np.array([500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0])


@pytest.fixture(scope="module")
def paper_plan():
    return R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P)


def periodic_state(sma, ecc, x0, z0, theta):
    """Drift-free relative orbit through [x0, 0, z0, 0, vy0, 0] at perigee (README: vy0 =
    -x0 n (2+e)/sqrt((1+e)(1-e)^3)), propagated to theta with the physical equations."""
    n = R.orbit_constants(sma, ecc, MU)["n"]
    xi = np.array([x0, 0.0, z0, 0.0, -x0 * n * (2 + ecc) / np.sqrt((1 + ecc) * (1 - ecc) ** 3), 0.0])
    if theta == 0.0:
        return xi
    return R.integrate_th(sma, ecc, MU, 0.0, theta, xi, None, rtol=1e-13)


# Cases beyond the paper: (sma, ecc, theta0, thetaf) and end states (periodic orbits, resized)
OTHER_CASES = [
    (7.78e6, 0.5, 1.3, 1.3 + 3.0 * np.pi),  # e = 0.5, 1.5 revolutions from an arbitrary start
    (2.66241e7, 0.7304, np.radians(165.55706), np.radians(194.44307)),  # GTO arc around apogee
    (7.78e6, 0.9, 0.0, 2.0 * np.pi),  # e = 0.9, one revolution
]


def case_states(sma, ecc, th0, thf):
    return periodic_state(sma, ecc, 250.0, 300.0, th0), periodic_state(sma, ecc, 400.0, -200.0, thf)


# ----------------------------------------------------------------------------------------------
# Orbit constants and anomalies
# ----------------------------------------------------------------------------------------------
def test_orbit_constants_identities():
    # Expected: Keplerian identities; theta_dot = h/r^2 with r = p/rho must equal rho^2/Gamma^2
    # (paper after eq. 2) and mu/r^3 = rho^3/Gamma^4.  Tolerance: rounding (1e-14 relative).
    for ecc in (0.0, 0.1, 0.7, 0.95):
        oc = R.orbit_constants(7.0e6, ecc, MU)
        assert oc["gamma"] ** 2 * oc["n"] == pytest.approx((1 - ecc**2) ** 1.5, rel=1e-14)
        for th in (0.0, 1.0, 3.0):
            rho = 1 + ecc * np.cos(th)
            r = oc["p"] / rho
            assert oc["h"] / r**2 == pytest.approx(rho**2 / oc["gamma"] ** 2, rel=1e-14)
            assert MU / r**3 == pytest.approx(rho**3 / oc["gamma"] ** 4, rel=1e-14)
    with pytest.raises(ValueError):
        R.orbit_constants(7e6, 1.0)


@pytest.mark.parametrize("ecc", [0.0, 0.1, 0.5, 0.9, 0.99])
def test_anomaly_round_trip_and_kepler(ecc):
    # Expected: Kepler's equation M = E - e sin E and round trips, unwrapped over several
    # revolutions (negative too).  Tolerance: 1e-12 rad (Newton to rounding; near-parabolic
    # e = 0.99 costs a few digits near perigee).
    th = np.linspace(-20.0, 20.0, 4001)
    M = R.true_to_mean(ecc, th)
    assert np.all(np.diff(M) > 0)
    assert np.max(np.abs(R.mean_to_true(ecc, M) - th)) < 1e-12 * max(1.0, 1.0 / (1.0 - ecc))
    Ms = np.linspace(-30.0, 30.0, 3001)
    E = R.true_to_ecc(ecc, R.mean_to_true(ecc, Ms))
    assert np.max(np.abs(E - ecc * np.sin(E) - Ms)) < 1e-12
    # one full revolution of true anomaly is one period of time
    sma = 7.0e6
    T = 2 * np.pi / R.orbit_constants(sma, ecc, MU)["n"]
    assert R.true_to_time(sma, ecc, MU, 2 * np.pi) == pytest.approx(T, rel=1e-14)
    t = np.linspace(-T, 3 * T, 101)
    assert np.allclose(R.true_to_time(sma, ecc, MU, R.time_to_true(sma, ecc, MU, t)), t, rtol=0, atol=1e-9 * T)


def test_omega_closed_form_against_quadrature():
    # Expected: Omega = int_{theta0}^{theta} dphi/rho^2 by adaptive scipy.integrate.quad (eq. 17).
    # Tolerance: 1e-11 relative (quad's own accuracy).
    for ecc, th0, th in [(0.1, 0.0, 2 * np.pi), (0.5, 1.3, 10.0), (0.9, -0.1, 0.1), (0.9, 2.0, 14.0)]:
        brk = [k * np.pi for k in range(int(np.ceil(th0 / np.pi)), int(np.floor(th / np.pi)) + 1)]
        pts = sorted({th0, th, *[b for b in brk if th0 < b < th]})
        ref = sum(integrate.quad(lambda p: (1 + ecc * np.cos(p)) ** -2, a, b, epsabs=0, epsrel=1e-13)[0]
                  for a, b in zip(pts[:-1], pts[1:]))
        assert R.omega(th, th0, ecc) == pytest.approx(ref, rel=1e-11)


# ----------------------------------------------------------------------------------------------
# Fundamental matrices (eqs. 16, 22, 23, 24)
# ----------------------------------------------------------------------------------------------
def _fd(fun, th, h=1e-3):
    # 6th-order central difference
    return (-fun(th - 3 * h) + 9 * fun(th - 2 * h) - 45 * fun(th - h) + 45 * fun(th + h)
            - 9 * fun(th + 2 * h) + fun(th + 3 * h)) / (60 * h)


@pytest.mark.parametrize("ecc", [0.0, 0.1, 0.5, 0.9])
def test_phi_satisfies_pseudo_th_equations(ecc):
    # Expected: Phi~' = A~ Phi~ (Phi~ fundamental matrix of eq. 4-5; README: "checked").
    # Derivative by a 6th-order central finite difference, h = 1e-3: truncation ~1e-18 * |Phi^(7)|
    # plus rounding ~1e-13 * |Phi|.  Tolerance 1e-8 relative to max |Phi~| (e = 0.9 has large
    # derivatives near perigee: rho^-2 in Omega).
    th0 = 0.7
    th = np.array([-2.0, 0.3, 1.7, 3.1, 5.0, 9.0])
    dP = _fd(lambda t: R.phi(t, th0, ecc), th)
    P = R.phi(th, th0, ecc)
    err = np.abs(dP - R.a_tilde(th, ecc) @ P).max() / np.abs(P).max()
    assert err < 1e-8
    # Psi~ solves the adjoint system: Psi~' = -A~^T Psi~
    dS = _fd(lambda t: R.psi(t, th0, ecc), th)
    S = R.psi(th, th0, ecc)
    err = np.abs(dS + np.swapaxes(R.a_tilde(th, ecc), -1, -2) @ S).max() / np.abs(S).max()
    assert err < 1e-8


def test_psi_rows_match_errata_identity():
    # Expected: README erratum (22): Psi~ = [2Phi2 - Phi4; -2Phi1 - Phi5; -Phi6; Phi1; Phi2; Phi3]
    # built from Phi~ rows; psi() implements the printed numeric matrix.  Tolerance: rounding.
    th = np.linspace(-7, 13, 41)
    for ecc in (0.0, 0.3, 0.9):
        P = R.phi(th, 0.4, ecc)
        rows = np.stack([2 * P[:, 1] - P[:, 3], -2 * P[:, 0] - P[:, 4], -P[:, 5], P[:, 0], P[:, 1], P[:, 2]], axis=1)
        assert np.allclose(R.psi(th, 0.4, ecc), rows, rtol=0, atol=1e-12 * np.abs(rows).max())


@pytest.mark.parametrize("ecc", [0.0, 0.1, 0.5, 0.9, 0.99])
def test_psi_transpose_phi_is_c(ecc):
    # Expected: Psi~^T Phi~ = C~ for any theta, theta0, e (Carter 1998; README: holds to 1e-15).
    # Tolerance 1e-15 * max(|Psi|)*max(|Phi|) (the products grow with Omega over revolutions).
    rng = np.random.default_rng(7)
    th = rng.uniform(-15, 15, 50)
    th0 = 1.1
    P, S = R.phi(th, th0, ecc), R.psi(th, th0, ecc)
    scale = np.abs(P).max(axis=(1, 2)) * np.abs(S).max(axis=(1, 2))
    err = np.abs(np.swapaxes(S, -1, -2) @ P - R.c_matrix(ecc)).max(axis=(1, 2))
    assert np.all(err <= 4e-15 * scale)
    # C~^-1 (with erratum on rows 3, 6) inverts C~, and Phi~^-1 = C~^-1 Psi~^T inverts Phi~
    assert np.allclose(R.c_inverse(ecc) @ R.c_matrix(ecc), np.eye(6), rtol=0, atol=1e-14 / (1 - ecc**2))
    err = np.abs(R.phi_inverse(th, th0, ecc) @ P - np.eye(6)).max(axis=(1, 2))
    assert np.all(err <= 1e-14 * scale / (1 - ecc**2))


def test_pseudo_transform_round_trip():
    # Expected: eq. (6) and its inverse are inverse maps.  Tolerance: rounding.
    rng = np.random.default_rng(3)
    xi = rng.normal(size=(20, 6)) * [300, 300, 300, 0.3, 0.3, 0.3]
    th = rng.uniform(-5, 5, 20)
    G = R.orbit_constants(7.78e6, 0.6, MU)["gamma"]
    back = R.from_pseudo(th, R.to_pseudo(th, xi, 0.6, G), 0.6, G)
    assert np.allclose(back, xi, rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("ecc,th0,thf", [(0.1, 0.0, 2 * np.pi), (0.5, 1.3, 1.3 + 3 * np.pi), (0.9, -2.0, 5.0)])
def test_free_motion_closed_form_equals_physical_integration(ecc, th0, thf):
    # Expected: DOP853 integration of the physical eq. (1) (th_rhs_physical, written without
    # pseudo coordinates) at rtol 1e-13 equals Phi~(th) Phi~^-1(th0) xi~0 mapped back by eq. (6).
    # Tolerance 1e-9 relative to the state size (integration error).
    sma = 7.78e6
    G = R.orbit_constants(sma, ecc, MU)["gamma"]
    xi0 = np.array([120.0, -300.0, 80.0, 0.05, 0.1, -0.2])
    xf, sol = R.integrate_th(sma, ecc, MU, th0, thf, xi0, None, rtol=1e-13, dense_output=True)
    xf_th = R.integrate_th(sma, ecc, MU, th0, thf, xi0, None, rtol=1e-13, variable="theta")
    assert np.abs(xf_th - xf).max() < 1e-8 * np.abs(xf).max()  # literal theta-domain run agrees
    th = np.linspace(th0, thf, 9)
    stm = R.phi(th, th0, ecc) @ R.phi_inverse(th0, th0, ecc)
    closed = R.from_pseudo(th, (stm @ R.to_pseudo(th0, xi0, ecc, G)[:, None])[..., 0], ecc, G)
    num = sol.sol(th).T
    scale = np.abs(num[:, :3]).max()
    assert np.abs(num[:, :3] - closed[:, :3]).max() < 1e-9 * scale
    assert np.abs(num[:, 3:] - closed[:, 3:]).max() < 1e-9 * np.abs(num[:, 3:]).max()


def test_paper_initial_state_is_periodic():
    # Expected: README: (34a) is drift-free, vy0 = -x0 n (2+e)/sqrt((1+e)(1-e)^3) = -0.539385
    # (printed to 6 digits), and free motion returns to the start after one revolution.
    n = R.orbit_constants(A_P, E_P, MU)["n"]
    vy0 = -250.0 * n * (2 + E_P) / np.sqrt((1 + E_P) * (1 - E_P) ** 3)
    assert vy0 == pytest.approx(-0.539385, abs=5e-7)
    xi0 = periodic_state(A_P, E_P, 250.0, 500.0, 0.0)
    xf = R.integrate_th(A_P, E_P, MU, 0.0, 2 * np.pi, xi0, None, rtol=1e-13)
    assert np.allclose(xf, xi0, rtol=0, atol=1e-7)


# ----------------------------------------------------------------------------------------------
# S~ (eq. 29)
# ----------------------------------------------------------------------------------------------
S_CASES = [(0.1, 0.0, 2 * np.pi), (0.5, 1.3, 1.3 + 6 * np.pi), (0.9, 0.0, 2 * np.pi), (0.9, -0.1, 0.1),
           (0.3, 2.0, 2.05), (0.0, 0.5, 4.0)]


@pytest.mark.parametrize("ecc,th0,thf", S_CASES)
def test_s_matrix_quadratures_agree(ecc, th0, thf):
    # Expected: four different quadratures (composite GL in E, 48-node GL "truth", adaptive
    # Gauss-Kronrod in E, adaptive Gauss-Kronrod directly in theta) agree.  Tolerance 1e-11
    # relative to max|S~| (quad_vec's epsrel 1e-13 plus rounding), zero pattern of eq. (33)
    # exact to rounding, symmetry exact.
    S = {m: R.s_matrix(th0, thf, ecc, method=m) for m in ("gl", "truth", "quad", "quad_theta")}
    scale = np.abs(S["truth"]).max()
    for m in ("gl", "quad", "quad_theta"):
        assert np.abs(S[m] - S["truth"]).max() < 1e-11 * scale, m
    Sg = S["gl"]
    assert np.array_equal(Sg, Sg.T)
    inplane, outplane = [0, 1, 3, 4], [2, 5]
    assert np.abs(Sg[np.ix_(inplane, outplane)]).max() < 1e-15 * scale
    # positive definite
    assert np.linalg.eigvalsh(Sg).min() > 0


def test_s_matrix_vectorized_cumulative_and_derivative():
    # Expected: S~(theta) for an array equals the scalar calls; dS~/dtheta = Phi_A^T Phi_A/rho^6
    # (fundamental theorem of calculus; 6th-order finite difference, tolerance 1e-8 relative).
    ecc, th0 = 0.6, 0.4
    th = np.array([3.0, 0.4, -1.0, 7.5, 2.0])
    Sv = R.s_matrix(th0, th, ecc)
    for i, t in enumerate(th):
        assert np.allclose(Sv[i], R.s_matrix(th0, t, ecc), rtol=1e-13, atol=1e-14 * np.abs(Sv[i]).max())
    assert np.abs(Sv[1]).max() == 0.0
    tt = np.array([0.9, 2.5, 4.0])
    d = _fd(lambda t: R.s_matrix(th0, t, ecc, method="truth"), tt, h=1e-2)
    A = R.phi(tt, th0, ecc)[:, :3, :]
    rho = 1 + ecc * np.cos(tt)
    expect = np.swapaxes(A, -1, -2) @ A / rho[:, None, None] ** 6
    assert np.abs(d - expect).max() < 1e-8 * np.abs(expect).max()


# ----------------------------------------------------------------------------------------------
# The paper's worked example (section 3)
# ----------------------------------------------------------------------------------------------
def test_paper_cost_and_multipliers(paper_plan):
    # Expected: paper section 3 / README: J = 3.61816e-8 m^2/s^4 (1e-5 rel, printed digits);
    # lambda1, 4, 6 to 1e-5; lambda2, 5 to 1e-3 (sensitive to the rounding of vy0); |lambda3| < 1e-20.
    p = paper_plan
    assert p.cost == pytest.approx(3.61816e-8, rel=1e-5)
    lam = p.lambda0
    assert lam[0] == pytest.approx(1.13538e-10, rel=1e-5)
    assert lam[3] == pytest.approx(-3.84234e-10, rel=1e-5)
    assert lam[5] == pytest.approx(4.13561e-9, rel=1e-5)
    assert lam[1] == pytest.approx(-5.72925e-14, rel=1e-3)
    assert lam[4] == pytest.approx(-2.19623e-14, rel=1e-3)
    assert abs(lam[2]) < 1e-20
    # all quadrature methods give the same J (to 1e-12)
    for m in ("truth", "quad", "quad_theta"):
        assert R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, method=m).cost == pytest.approx(p.cost, rel=1e-12)


def test_paper_thrust_matches_printed_closed_form(paper_plan):
    # Expected: the explicit T(theta) printed after Fig. 1 (written out component by component
    # from the lambdas).  Tolerance: rounding (1e-12 relative to max |T|).
    p = paper_plan
    G, e = p.gamma, E_P
    l1, l2, l3, l4, l5, l6 = p.lambda0
    th = np.linspace(0, 2 * np.pi, 101)
    rho = 1 + e * np.cos(th)
    Om = R.omega(th, 0.0, e)
    T = -(G**3 / rho**3)[:, None] * np.stack([
        -l2 * rho * np.cos(th) - l4 * rho * np.sin(th) + l5 * (3 * e * rho * np.sin(th) * Om - 2),
        l1 + l2 * np.sin(th) * (1 + rho) - l4 * np.cos(th) * (1 + rho) + 3 * l5 * rho**2 * Om,
        l3 * np.cos(th) + l6 * np.sin(th)], axis=1)
    assert np.abs(p.thrust(th) - T).max() < 1e-12 * np.abs(T).max()
    assert p.thrust(1.0).shape == (3,)
    assert p.state(1.0).shape == (6,)
    assert p.thrust(th).shape == (101, 3)


# ----------------------------------------------------------------------------------------------
# The plan checked by integration of the physical equations
# ----------------------------------------------------------------------------------------------
def _plan_case(i):
    if i == -1:
        return (A_P, E_P, TH0_P, THF_P), XI0_P, XIF_P
    sma, ecc, th0, thf = OTHER_CASES[i]
    xi0, xif = case_states(sma, ecc, th0, thf)
    return (sma, ecc, th0, thf), xi0, xif


@pytest.mark.parametrize("i", [-1, 0, 1, 2])
def test_planned_thrust_lands_on_target(i):
    # Expected: xif, by DOP853 on the physical eq. (1) driven by plan.thrust (rtol 1e-12; 1e-13
    # for e = 0.9, where at 1e-12 the integrator itself misses by ~1e-9 m/s).  Tolerance
    # (brief): <= 1e-6 m and 1e-9 m/s.  Achieved: ~1e-10 m, ~1e-13 m/s (paper case);
    # 1.3e-8 m, 2.6e-10 m/s (e = 0.9, integration-error limited).
    (sma, ecc, th0, thf), xi0, xif = _plan_case(i)
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
    rtol = 1e-13 if ecc > 0.8 else 1e-12
    xf, sol = R.integrate_th(sma, ecc, MU, th0, thf, xi0, p.thrust, rtol=rtol, dense_output=True)
    assert np.abs(xf[:3] - xif[:3]).max() <= 1e-6
    assert np.abs(xf[3:] - xif[3:]).max() <= 1e-9
    # the closed-form trajectory (eq. 32) follows the integrated one
    th = np.linspace(th0, thf, 13)
    st = p.state(th)
    assert np.abs(st[:, :3] - sol.sol(th).T[:, :3]).max() <= 1e-6
    assert np.abs(st[:, 3:] - sol.sol(th).T[:, 3:]).max() <= 1e-9
    assert np.allclose(st[0], xi0, rtol=0, atol=1e-9) and np.allclose(st[-1], xif, rtol=0, atol=1e-8)


@pytest.mark.parametrize("i", [-1, 0, 1, 2])
def test_cost_equals_integral_of_thrust(i):
    # Expected: J (eq. 31, algebraic) = 1/2 int T.T dtheta by adaptive scipy.integrate.quad of
    # plan.thrust (eq. 7).  Tolerance 1e-10 relative (quad's epsrel 1e-12 plus rounding).
    (sma, ecc, th0, thf), xi0, xif = _plan_case(i)
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
    val = integrate.quad(lambda t: 0.5 * float(np.sum(p.thrust(t) ** 2)), th0, thf, epsabs=0, epsrel=1e-12,
                         limit=1000)[0]
    assert val == pytest.approx(p.cost, rel=1e-10)


def test_optimality_against_perturbed_controls(paper_plan):
    # Expected: first-order optimality. Any admissible perturbation dT that keeps the endpoint
    # (dT built from free-motion-null directions) cannot lower J; here: J(T + eps dT) - J(T) =
    # 1/2 eps^2 int dT.dT > 0 and the cross term int T.dT dtheta = 0 for dT in the
    # null space of the endpoint map (computed by DOP853).  Tolerance 1e-6 relative on the
    # cross term (quadrature + integration).
    p = paper_plan
    sma, ecc = A_P, E_P
    G = p.gamma
    th = np.linspace(TH0_P, THF_P, 401)
    # basis of 7 smooth perturbations, endpoint map by integration from zero state
    basis = [lambda t, k=k, j=j: np.eye(3)[j] * np.sin((k + 1) * t / 2) for k in range(3) for j in range(3)]
    endm = np.array([R.integrate_th(sma, ecc, MU, TH0_P, THF_P, np.zeros(6), f, rtol=1e-11, atol=1e-14)
                     for f in basis]).T  # (6, 9)
    _, _, vt = np.linalg.svd(endm)
    null = vt[6:]  # 3 combinations with (numerically) zero endpoint effect
    for c in null:
        def dT(t, c=c):
            return sum(ci * f(t) for ci, f in zip(c, basis))
        norm = np.sqrt(integrate.quad(lambda t: float(dT(t) @ dT(t)), TH0_P, THF_P)[0] * 2 * p.cost)
        cross = integrate.quad(lambda t: float(p.thrust(t) @ dT(t)), TH0_P, THF_P, epsabs=1e-12 * norm,
                               epsrel=0, limit=500)[0]
        assert abs(cross) < 1e-6 * norm



def test_delta_v_against_time_domain_quadrature(paper_plan):
    # Expected: int |T| dt by scipy.integrate.quad in TIME (theta(t) from Kepler's equation),
    # independent of delta_v's E-domain graded GL.  Tolerance 1e-9 relative.
    p = paper_plan
    t0 = R.true_to_time(A_P, E_P, MU, TH0_P)
    tf = R.true_to_time(A_P, E_P, MU, THF_P)
    val = integrate.quad(lambda t: float(np.linalg.norm(p.thrust(R.time_to_true(A_P, E_P, MU, t)))),
                         t0, tf, epsabs=0, epsrel=1e-12, limit=1000)[0]
    assert p.delta_v() == pytest.approx(val, rel=1e-9)


def test_delta_v_with_kinks():
    # Expected: a pure out-of-plane manoeuvre has T = (0, 0, Tz): |T| = |Tz| has kinks at the
    # zeros of Tz.  Reference: zeros by brentq, then quad in time between zeros.  Tolerance 1e-9.
    sma, ecc, th0, thf = 7.78e6, 0.4, 0.3, 0.3 + 4 * np.pi
    xi0 = np.array([0.0, 0.0, 300.0, 0.0, 0.0, 0.0])
    xif = np.array([0.0, 0.0, -100.0, 0.0, 0.0, 0.25])
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
    th = np.linspace(th0, thf, 4001)
    T = p.thrust(th)
    assert np.abs(T[:, :2]).max() < 1e-12 * np.abs(T[:, 2]).max()
    tz = lambda t: p.thrust(t)[2]
    idx = np.nonzero(np.sign(T[:-1, 2]) != np.sign(T[1:, 2]))[0]
    assert idx.size >= 3
    zeros = [optimize.brentq(tz, th[k], th[k + 1], xtol=1e-15) for k in idx]
    tb = R.true_to_time(sma, ecc, MU, np.array([th0, *zeros, thf]))
    val = sum(integrate.quad(lambda t: abs(tz(R.time_to_true(sma, ecc, MU, t))), a, b, epsabs=0,
                             epsrel=1e-12, limit=500)[0] for a, b in zip(tb[:-1], tb[1:]))
    assert p.delta_v() == pytest.approx(val, rel=1e-9)


# ----------------------------------------------------------------------------------------------
# Independent numerical optimum: solve_bvp in physical coordinates
# ----------------------------------------------------------------------------------------------
def test_costate_equations_derived_from_hamiltonian():
    # Expected: the costate equations used by solve_ocp_bvp are -dH/dX with H = 1/2 T.T +
    # lambda.f and f = th_rhs_physical (eq. 1), checked by central finite differences of H;
    # dH/dT = 0 at the thrust law; th_matrix reproduces th_rhs_physical.  Tolerance 1e-7
    # relative (FD of a function linear in X: rounding-limited).
    rng = np.random.default_rng(11)
    ecc, G = 0.6, R.orbit_constants(7.78e6, 0.6, MU)["gamma"]
    for _ in range(5):
        th = rng.uniform(-4, 4)
        X = rng.normal(size=6) * [300, 300, 300, 0.3, 0.3, 0.3]
        lam = rng.normal(size=6) * 1e-6
        T = rng.normal(size=3) * 1e-5
        F = R.th_matrix(th, ecc, G)
        g = G**2 / (1 + ecc * np.cos(th)) ** 2
        assert np.allclose(F @ X + g * np.r_[0, 0, 0, T], R.th_rhs_physical(th, X, ecc, G, T), rtol=1e-13, atol=0)
        grad = np.zeros(6)
        for k in range(6):
            h = 1e-3 * (300 if k < 3 else 0.3)
            dX = np.eye(6)[k] * h
            grad[k] = (R.ocp_hamiltonian(th, X + dX, lam, T, ecc, G) - R.ocp_hamiltonian(th, X - dX, lam, T, ecc, G)) / (2 * h)
        lp = R.ocp_costate_rhs(th, lam, ecc, G)
        assert np.allclose(lp, -grad, rtol=1e-7, atol=1e-7 * np.abs(lp).max())
        Ts = R.ocp_optimal_thrust(th, lam, ecc, G)
        gT = np.array([(R.ocp_hamiltonian(th, X, lam, Ts + d, ecc, G) - R.ocp_hamiltonian(th, X, lam, Ts - d, ecc, G))
                       / (2e-9) for d in np.eye(3) * 1e-9])
        assert np.abs(gT).max() < 1e-6 * np.abs(Ts).max()


@pytest.mark.parametrize("i", [-1, 0, 1, 2])
def test_bvp_thrust_agrees_with_closed_form(i):
    # Expected: solve_bvp (4th-order collocation, tol 1e-8 on the residuals) on the physical
    # Euler-Lagrange system reproduces the closed-form T(theta).  Achieved: max|dT|/max|T| ~6e-11
    # (paper case), <= ~5e-11 for the others; asserted at 1e-9, and dJ/J < 1e-9.
    (sma, ecc, th0, thf), xi0, xif = _plan_case(i)
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
    b = R.solve_ocp_bvp(sma, ecc, MU, th0, thf, xi0, xif, tol=1e-8)
    assert b.status == 0, b.message
    th = np.linspace(th0, thf, 2001)
    Tc = p.thrust(th)
    assert np.abs(b.thrust(th) - Tc).max() < 1e-9 * np.abs(Tc).max()
    assert b.cost == pytest.approx(p.cost, rel=1e-9)
    assert np.abs(b.state(th)[:, :3] - p.state(th)[:, :3]).max() < 1e-6


@pytest.mark.slow
def test_bvp_tight_tolerance_paper_case(paper_plan):
    # Expected: at tol 1e-10 the BVP agrees with the closed form to ~3e-13 (relative to max|T|);
    # asserted at 1e-11.  Slow: ~4000 collocation nodes.
    b = R.solve_ocp_bvp(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, tol=1e-10)
    th = np.linspace(TH0_P, THF_P, 4001)
    Tc = paper_plan.thrust(th)
    assert np.abs(b.thrust(th) - Tc).max() < 1e-11 * np.abs(Tc).max()


# ----------------------------------------------------------------------------------------------
# Direct-transcription QP (OSQP)
# ----------------------------------------------------------------------------------------------
def test_qp_cost_converges_to_closed_form(paper_plan):
    # Expected: the QP optimum over piecewise-constant thrust is >= J and converges to J as
    # O(h^2) (error ratio ~4 per doubling).  Observed: rel. error 3.5e-4 (100 steps), 8.8e-5
    # (200), 2.2e-5 (400).  Asserted: monotone decrease, ratio in [3.5, 4.5], < 1e-4 at 200.
    pytest.importorskip("osqp", reason="osqp (benchmark-only dependency) is not installed")
    errs = []
    for N in (100, 200, 400):
        q = R.qp_transcription(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, N, eps=1e-6)
        assert q.status == "solved"
        assert q.thrust.shape == (N, 3) and q.theta.shape == (N + 1,)
        assert np.abs(q.terminal_error[:3]).max() < 1e-6 and np.abs(q.terminal_error[3:]).max() < 1e-9
        errs.append(q.cost / paper_plan.cost - 1.0)
    assert all(err > -1e-9 for err in errs)
    assert errs[1] < 1e-4
    assert 3.5 < errs[0] / errs[1] < 4.5 and 3.5 < errs[1] / errs[2] < 4.5
    # the QP thrust samples follow the closed-form thrust (midpoint values, O(h^2))
    mid = 0.5 * (q.theta[:-1] + q.theta[1:])
    Tc = paper_plan.thrust(mid)
    assert np.abs(q.thrust - Tc).max() < 1e-3 * np.abs(Tc).max()
