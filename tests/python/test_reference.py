"""Tests of the independent numpy/scipy reference (python/ffcore/reference.py).

Every expected value comes from a source independent of the function under test: the paper's
printed numbers (Cho, Park & Choi 2008, section 3) and the checked notes of
/work/shared/papers/README.md, mathematical identities (Psi~^T Phi~ = C~, Phi~' = A~ Phi~),
adaptive scipy quadrature, DOP853 integration of the physical equations, solve_bvp, OSQP.

The reference (python/ffcore/reference.py and the parts it gathers, python/ffcore/_reference/)
is loaded by file path, inside a synthetic package over python/ffcore whose __init__ (the
binding's, which may import the C extension) is not run, so that these tests run whether or not
the extension is built and prove that the reference loads nothing else of the package.
"""
from __future__ import annotations

import importlib
import sys
import types
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate, optimize

_PKG_DIR = Path(__file__).resolve().parents[2] / "python" / "ffcore"
_PKG = "_ffcore_reference_under_test"


def _load_reference():
    """(the reference module, the names of the modules its loading added to sys.modules)."""
    pkg = types.ModuleType(_PKG)
    pkg.__path__ = [str(_PKG_DIR)]
    sys.modules[_PKG] = pkg
    before = set(sys.modules)
    module = importlib.import_module(_PKG + ".reference")
    return module, sorted(set(sys.modules) - before)


R, _LOADED = _load_reference()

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


def test_reference_loads_nothing_else_of_the_package():
    # Expected: loading the facade brings in exactly itself, its subpackage and every part of
    # it (python/ffcore/_reference/*.py), and no ffcore module (neither through the synthetic
    # package nor by an absolute import).
    parts = sorted(p.stem for p in (_PKG_DIR / "_reference").glob("*.py") if p.stem != "__init__")
    expected = [_PKG + ".reference", _PKG + "._reference"] + [_PKG + "._reference." + p for p in parts]
    assert [m for m in _LOADED if m.startswith(_PKG + ".")] == sorted(expected)
    assert [m for m in _LOADED if m == "ffcore" or m.startswith("ffcore.")] == []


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


# ----------------------------------------------------------------------------------------------
# Extended-precision oracle mode (plan(..., precision="extended")) against a 40-digit mpmath truth
# ----------------------------------------------------------------------------------------------
# The truth below is written independently of the reference's code paths: Phi~ from eq. (16)
# literally, Phi~^-1 by mpmath's matrix inverse (no Psi~, no C~^-1), S~f entry by entry with
# mpmath's tanh-sinh quadrature (not Gauss-Legendre) on pieces of E split at multiples of pi,
# the 6x6 solve by mpmath's LU, all at 40 significant digits.  Checked: 40 vs 60 digits agree
# to <= 1e-35 on these cases.  Requires mpmath (test dependency).
try:
    import mpmath as mp
except ImportError:  # pragma: no cover - mpmath is a test dependency
    mp = None
needs_mpmath = pytest.mark.skipif(mp is None, reason="mpmath (test dependency) is not installed")


def mp_truth(sma, e, mu, th0, thf, xi0, xif, th_samples=(), dps=40):
    """J, Lambda~0 and T(th_samples) (mpf) of Cho-Park-Choi's closed form at ``dps`` digits."""
    with mp.workdps(dps):
        e, mu, a = mp.mpf(float(e)), mp.mpf(float(mu)), mp.mpf(float(sma))
        th0, thf = mp.mpf(float(th0)), mp.mpf(float(thf))
        q = 1 - e**2
        h = mp.sqrt(mu * a * q)
        G = h**mp.mpf(1.5) / mu

        def E_of(th):
            k = mp.nint(th / (2 * mp.pi))
            r = th - 2 * mp.pi * k
            return 2 * mp.atan2(mp.sqrt(1 - e) * mp.sin(r / 2), mp.sqrt(1 + e) * mp.cos(r / 2)) + 2 * mp.pi * k

        def th_of(E):
            k = mp.nint(E / (2 * mp.pi))
            r = E - 2 * mp.pi * k
            return 2 * mp.atan2(mp.sqrt(1 + e) * mp.sin(r / 2), mp.sqrt(1 - e) * mp.cos(r / 2)) + 2 * mp.pi * k

        def M_of(th):
            E = E_of(th)
            return E - e * mp.sin(E)

        M0 = M_of(th0)

        def phi(th, rows=6):
            ct, st = mp.cos(th), mp.sin(th)
            rho = 1 + e * ct
            s, c = rho * st, rho * ct
            Om = (M_of(th) - M0) / q**mp.mpf(1.5)
            P = [[0, -c, 0, -s, 3 * e * s * Om - 2, 0],
                 [1, s * (1 + 1 / rho), 0, -c * (1 + 1 / rho), 3 * rho**2 * Om, 0],
                 [0, 0, c / rho, 0, 0, s / rho]]
            if rows == 6:
                cp, sp = -(st + e * mp.sin(2 * th)), ct + e * mp.cos(2 * th)
                P += [[0, -cp, 0, -sp, 3 * e * (sp * Om + s / rho**2), 0],
                      [0, 2 * c - e, 0, 2 * s, 3 * (1 - 2 * e * s * Om), 0],
                      [0, 0, -s / rho, 0, 0, c / rho]]
            return mp.matrix(P)

        def to_pseudo(th, x):
            rho = 1 + e * mp.cos(th)
            x = [mp.mpf(float(v)) for v in x]
            r = [rho / G * v for v in x[:3]]
            return mp.matrix(r + [(G * x[3 + i] - e * mp.sin(th) * r[i]) / rho for i in range(3)])

        cache = {}  # the 21 entry-wise quadratures share their nodes

        def integrand(E):
            if E not in cache:
                th = th_of(E)
                A = phi(th, rows=3)
                cache[E] = (A.T * A) * (mp.sqrt(q) / (1 - e * mp.cos(E)) / (1 + e * mp.cos(th)) ** 6)
            return cache[E]

        Ea, Eb = E_of(th0), E_of(thf)
        cuts = [Ea] + [k * mp.pi for k in range(int(mp.ceil(Ea / mp.pi)), int(mp.floor(Eb / mp.pi)) + 1)
                       if Ea < k * mp.pi < Eb] + [Eb]
        S = mp.matrix(6, 6)
        for i in range(6):
            for j in range(i, 6):
                S[i, j] = S[j, i] = mp.quad(lambda E: integrand(E)[i, j], cuts)
        K = mp.inverse(phi(thf)) * to_pseudo(thf, xif) - mp.inverse(phi(th0)) * to_pseudo(th0, xi0)
        C = mp.matrix([[0, -e, 0, 0, -1, 0], [e, 0, 0, 1, 0, 0], [0, 0, 0, 0, 0, 1],
                       [0, -1, 0, 0, -e, 0], [1, 0, 0, e, 0, 0], [0, 0, -1, 0, 0, 0]])  # eq. (23)
        b = C * K
        y = mp.lu_solve(S, b)
        lam = -y / G**6
        T = []
        for t in th_samples:
            t = mp.mpf(float(t))
            T.append(list(-(G**3 / (1 + e * mp.cos(t)) ** 3) * (phi(t, rows=3) * lam)))
        return {"J": (b.T * y)[0] / (2 * G**6), "lambda0": list(lam), "T": T}


def _ld_to_mp(x):
    """longdouble -> mpf exactly (64-bit mantissa = double head + double tail)."""
    x = np.longdouble(x)
    hi = float(x)
    return mp.mpf(hi) + mp.mpf(float(x - np.longdouble(hi)))


def _rand_states(rng):
    def one():
        return rng.normal(size=6) * np.r_[[10 ** rng.uniform(0, 4)] * 3, [10 ** rng.uniform(-3, 0)] * 3]
    return one(), one()


# (sma, e, theta0, span): the hard cases of the brief, plus the paper case
HARD_CASES = {
    "e0.9_0.2rad_before_perigee": (7.0e6, 0.9, -0.262, 0.2),
    "e0.9_0.2rad_at_perigee": (7.0e6, 0.9, 0.0, 0.2),
    "e0.9_0.05rad_across_perigee": (7.0e6, 0.9, -0.025, 0.05),
    "e0.9_0.05rad_at_perigee": (7.0e6, 0.9, 0.0, 0.05),
    "e0.5_0.2rad": (7.0e6, 0.5, 0.3, 0.2),
    "paper": (A_P, E_P, TH0_P, 2 * np.pi),
    "e0.7_3rev": (7.78e6, 0.7, 0.3, 6 * np.pi),
}


def hard_case(name):
    sma, ecc, th0, span = HARD_CASES[name]
    if name == "paper":
        xi0, xif = XI0_P, XIF_P
    else:
        xi0, xif = _rand_states(np.random.default_rng(sorted(HARD_CASES).index(name)))
    return sma, ecc, th0, th0 + span, xi0, xif


def accuracy(p, tr, th):
    """(|dJ|/J, max|dT|/max|T|) of a plan against the mpmath truth; extended plans are compared
    with their longdouble values (cost_ld, thrust_ld), double plans with their float64 ones."""
    if p.ext is not None:
        J, T = _ld_to_mp(p.cost_ld), p.thrust_ld(th)
    else:
        J, T = mp.mpf(p.cost), p.thrust(th)
    Tt = tr["T"]
    tmax = max(abs(v) for row in Tt for v in row)
    dT = max(abs(_ld_to_mp(T[k, i]) - Tt[k][i]) for k in range(len(Tt)) for i in range(3))
    return float(abs(J - tr["J"]) / tr["J"]), float(dT / tmax)


@pytest.fixture(scope="module")
def hard_truths():
    return {}


def _truth_of(cache, name, th):
    if name not in cache:
        sma, ecc, th0, thf, xi0, xif = hard_case(name)
        cache[name] = mp_truth(sma, ecc, MU, th0, thf, xi0, xif, th)
    return cache[name]


@needs_mpmath
def test_extended_platform_constants_and_nodes():
    # Expected: longdouble is 80-bit extended here (eps 2^-63); pi, sin, cos, arctan2 on
    # longdouble are extended-accurate (vs mpmath, <= 2 ulp); the longdouble GL rule integrates
    # x^k exactly for k <= 2n-1 and its nodes are roots of P_n (mpmath) to ~1 ulp.
    if not np.finfo(np.longdouble).eps < 1e-18:
        pytest.skip("numpy.longdouble is plain double on this platform")
        return
    LD = np.longdouble
    c = R._ld_constants()
    assert abs(_ld_to_mp(c["pi"]) - mp.pi) < 2e-19 * mp.pi
    with mp.workdps(30):
        for x in ("0.3", "1.7", "-2.9", "17.25"):
            xl = LD(x)
            xm = _ld_to_mp(xl)
            assert abs(_ld_to_mp(np.sin(xl)) - mp.sin(xm)) < 3e-19
            assert abs(_ld_to_mp(np.cos(xl)) - mp.cos(xm)) < 3e-19
            assert abs(_ld_to_mp(np.arctan2(xl, LD(1.3))) - mp.atan2(xm, mp.mpf(1.3))) < 5e-19
    for n in (16, 24):
        x, w = R._leggauss_ld(n)
        assert x.dtype == LD and w.dtype == LD
        for k in range(2 * n):
            exact = 0.0 if k % 2 else 2.0 / (k + 1)
            assert abs(float(np.sum(w * x**k)) - exact) < 2e-18
        with mp.workdps(30):
            assert max(abs(mp.legendre(n, _ld_to_mp(xi))) for xi in x) < 1e-17 * n


@needs_mpmath
@pytest.mark.parametrize("name", list(HARD_CASES))
def test_extended_against_mpmath(name, hard_truths):
    # Expected: the 40-digit mpmath truth (mp_truth).  Tolerance (brief: J <= 1e-13, T <= 1e-12
    # of max|T|) asserted tighter: J <= 1e-15 relative and the longdouble thrust <= 1e-15 of
    # max|T| at 11 samples.  Achieved (docs/reference.md): <= 1.1e-16 for J and <= 2e-16 for T.
    # The double default mode is checked at its own (condition-limited) level: 1e-8 (worst
    # here 2.9e-9, e = 0.9, 0.05 rad at perigee).
    sma, ecc, th0, thf, xi0, xif = hard_case(name)
    th = np.linspace(th0, thf, 11)
    tr = _truth_of(hard_truths, name, th)
    pe = R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended")
    eJ, eT = accuracy(pe, tr, th)
    assert eJ <= 1e-15 and eT <= 1e-15, (eJ, eT)
    # the float64 outputs are the longdouble values rounded
    assert pe.cost == float(pe.cost_ld) and np.array_equal(pe.thrust(th), pe.thrust_ld(th).astype(float))
    pd = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
    dJ, dT = accuracy(pd, tr, th)
    assert dJ <= 1e-8 and dT <= 1e-8, (dJ, dT)


@pytest.mark.parametrize("name", list(HARD_CASES))
def test_extended_state_meets_boundary_conditions(name):
    # Expected: xi(theta0) = xi0 and xi(thetaf) = xif (eq. 32 in longdouble; the local-basis
    # path goes through Phi~_m^-1 W(theta) z).  Tolerance 1e-14 of the largest end position
    # (achieved <= 7e-16) and 1e-12 of the largest end velocity (achieved <= 2.1e-13 at e = 0.9;
    # the random end velocities are small against n |r|, and Phi~ mixes them).  The double mode
    # reaches only ~1e-7 of the velocity there.
    sma, ecc, th0, thf, xi0, xif = hard_case(name)
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended")
    st = p.state_ld(np.array([th0, thf]))
    for got, want in ((st[0], xi0), (st[1], xif)):
        assert np.abs(got[:3] - want[:3]).max() <= 1e-14 * np.abs(np.r_[xi0[:3], xif[:3]]).max()
        assert np.abs(got[3:] - want[3:]).max() <= 1e-12 * np.abs(np.r_[xi0[3:], xif[3:]]).max()
    assert p.state(th0).shape == (6,) and p.state(np.array([th0, thf])).dtype == np.float64


def test_extended_bases_and_defaults():
    # Expected: basis "auto" picks the midpoint (local) basis for short arcs and the paper basis
    # where S~f is better conditioned than the midpoint Gramian (e.g. e = 0.85, 2 revolutions
    # from theta0 = 0.5: cond 7.7e3 against 2.3e7, secular drift); the three bases give the same plan where all are well
    # conditioned (J to 1e-15, lambda0 to 1e-12 of its max); precision="double" is the default and
    # bit-identical to it; bad options are rejected.
    sma, ecc, th0, thf, xi0, xif = hard_case("e0.5_0.2rad")
    p = R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended")
    assert p.ext.basis == "local" and p.precision == "extended"
    pp = R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended", basis="paper")
    assert float(abs(pp.cost_ld / p.cost_ld - 1)) < 1e-15
    assert np.abs(pp.lambda0 - p.lambda0).max() < 1e-12 * np.abs(p.lambda0).max()
    assert np.allclose(p.s_f, pp.s_f, rtol=1e-12, atol=1e-15 * np.abs(pp.s_f).max())
    assert p.ext.cond[0] < 10 < 1e4 < p.ext.cond[1]
    pl = R.plan(7e6, 0.85, MU, 0.5, 0.5 + 4 * np.pi, xi0, xif, precision="extended")
    assert pl.ext.basis == "paper" and pl.ext.cond[1] < pl.ext.cond[0]
    a = R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P)
    b = R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, precision="double")
    assert a.cost == b.cost and np.array_equal(a.lambda0, b.lambda0) and a.ext is None
    with pytest.raises(AttributeError):
        a.cost_ld
    with pytest.raises(ValueError):
        R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, precision="quad")
    with pytest.raises(ValueError):
        R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, precision="extended", method="quad")
    # the paper case in extended precision still reproduces the printed numbers
    pe = R.plan(A_P, E_P, MU, TH0_P, THF_P, XI0_P, XIF_P, precision="extended")
    assert pe.cost == pytest.approx(3.61816e-8, rel=1e-5) and pe.cost == pytest.approx(a.cost, rel=1e-13)


@needs_mpmath
@pytest.mark.slow
def test_extended_random_sweep_against_mpmath():
    # Expected: mpmath truth on 24 random cases, e in [0, 0.9], span log-uniform in [0.2 rad, 3 rev],
    # random start, end states of random sizes (the C property test's domain).  Tolerance 1e-15
    # for J and T (achieved <= 9e-17 and <= 4e-17).  Slow: ~10 s of mpmath.
    rng = np.random.default_rng(11)
    for _ in range(24):
        e = rng.uniform(0, 0.9)
        th0 = rng.uniform(-np.pi, np.pi)
        span = np.exp(rng.uniform(np.log(0.2), np.log(6 * np.pi)))
        xi0, xif = _rand_states(rng)
        th = np.linspace(th0, th0 + span, 7)
        tr = mp_truth(7e6, e, MU, th0, th0 + span, xi0, xif, th)
        p = R.plan(7e6, e, MU, th0, th0 + span, xi0, xif, precision="extended")
        eJ, eT = accuracy(p, tr, th)
        assert eJ <= 1e-15 and eT <= 1e-15, (e, th0, span, eJ, eT)


def _accuracy_table():  # pragma: no cover - documentation helper
    import time
    print("| case | e | theta0 | span | double J | double T | extended J | extended T | ext. basis | ext. ms/plan |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in HARD_CASES:
        sma, ecc, th0, thf, xi0, xif = hard_case(name)
        th = np.linspace(th0, thf, 11)
        tr = mp_truth(sma, ecc, MU, th0, thf, xi0, xif, th)
        pd = R.plan(sma, ecc, MU, th0, thf, xi0, xif)
        pe = R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended")
        t = time.perf_counter()
        for _ in range(20):
            R.plan(sma, ecc, MU, th0, thf, xi0, xif, precision="extended")
        ms = (time.perf_counter() - t) / 20 * 1e3
        (dJ, dT), (eJ, eT) = accuracy(pd, tr, th), accuracy(pe, tr, th)
        print(f"| {name} | {ecc} | {th0:.3f} | {thf - th0:.3f} | {dJ:.1e} | {dT:.1e} | {eJ:.1e} | {eT:.1e} "
              f"| {pe.ext.basis} | {ms:.2f} |")


if __name__ == "__main__":  # pragma: no cover
    _accuracy_table()
