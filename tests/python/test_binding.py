"""Tests of the CFFI binding (ffcore.core) against the paper and the numpy reference.

Tolerances, and why:
* paper values: printed to 6 digits -> 1e-5 relative; lambda2, lambda5 1e-3 and
  lambda3 = 0 absolute (papers/README.md);
* C vs reference (two double-precision implementations of the same closed
  forms): 1e-10 relative, see the property test for the scales used.
"""

import builtins
import math
import os

import numpy as np
import pytest

import ffcore
from ffcore import _errors, core, pmp, reference
from ffcore._ffcore_cffi import ffi, lib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

MU = 3.986004418e14
PAPER = dict(sma=7.78e6, ecc=0.1, theta0=0.0, thetaf=2.0 * math.pi,
             xi0=np.array([250.0, 0.0, 500.0, 0.0, -0.539385, 0.0]),
             xif=np.array([500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0]),
             cost=3.61816e-8,
             lambda0=np.array([1.13538e-10, -5.72925e-14, 0.0, -3.84234e-10, -2.19623e-14, 4.13561e-9]))


@pytest.fixture(scope="module")
def paper_orbit():
    return ffcore.Orbit(PAPER["sma"], PAPER["ecc"], MU)


@pytest.fixture(scope="module")
def paper_plan(paper_orbit):
    return ffcore.plan(paper_orbit, PAPER["theta0"], PAPER["thetaf"], PAPER["xi0"], PAPER["xif"])


@pytest.fixture(scope="module")
def paper_ref():
    return reference.plan(PAPER["sma"], PAPER["ecc"], MU, PAPER["theta0"], PAPER["thetaf"],
                          PAPER["xi0"], PAPER["xif"])


def _rel(a, b):
    """max |a - b| / max |b|."""
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(np.asarray(b))))


# ---------------------------------------------------------------------------
# Build configuration: the mode asked for is the mode we got
# ---------------------------------------------------------------------------
def _cmake_defaults():
    import importlib.util
    spec = importlib.util.spec_from_file_location("ffbuild", os.path.join(ROOT, "python", "ffcore", "_build_ffi.py"))
    # Only the parser is needed: read the CMakeLists.txt lines directly, as the build does.
    import re
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    found = dict(re.findall(r'^\s*set\(\s*(FF_[A-Z0-9_]+)\s+"([^"]*)"\s+CACHE\s+STRING', text, re.M))
    assert spec is not None
    return found


def test_build_uses_cmake_defaults():
    found = _cmake_defaults()
    assert found["FF_REAL"] == "double" and lib.FF_REAL_IS_FLOAT == 0
    assert ffi.sizeof("ff_real") == ffi.sizeof("double")
    assert lib.FF_MAX_SOLVE_DIM == int(found["FF_MAX_SOLVE_DIM"]) == ffcore.MAX_SOLVE_DIM
    assert lib.FF_MAX_NODES == int(found["FF_MAX_NODES"]) == ffcore.MAX_NODES
    assert lib.FF_DEFAULT_NODES == int(found["FF_DEFAULT_NODES"]) == ffcore.DEFAULT_NODES
    assert lib.FF_MAX_SPAN_REV == int(found["FF_MAX_SPAN_REV"]) == ffcore.MAX_SPAN_REV


def test_status_enum_is_contiguous_and_complete():
    """One class per C status 1 .. FF_STATUS_COUNT - 1, in code order, each named after the
    compiled library's own ff_status_name of its code (the list the classes are built from)."""
    codes = [int(getattr(lib, cls.status_name)) for cls in _errors._ERROR_CLASSES]
    assert lib.FF_OK == 0
    assert codes == list(range(1, int(lib.FF_STATUS_COUNT)))
    out = ffi.new("const char **")
    for code, cls in enumerate(_errors._ERROR_CLASSES, start=1):
        assert lib.ff_status_name(code, out) == lib.FF_OK
        assert ffi.string(out[0]).decode() == cls.status_name == _errors.STATUS_NAMES[code]
    assert lib.ff_status_name(lib.FF_OK, out) == lib.FF_OK and ffi.string(out[0]) == b"FF_OK"
    for bad in (int(lib.FF_STATUS_COUNT), int(lib.FF_STATUS_COUNT) + 7):  # the enum is unsigned here
        assert lib.ff_status_name(bad, out) == lib.FF_ERR_BAD_MODE and ffi.string(out[0]) == b"unknown status"


def test_status_table_disagreeing_with_the_library_fails_loudly():
    """A C status without a Python class, or a class for a status the library lacks, refuses
    the import (ImportError naming it) instead of silently raising the base class."""
    names = _errors.STATUS_NAMES
    classes = _errors.build_error_classes(names)
    assert [c.__name__ for c in classes] == [c.__name__ for c in _errors._ERROR_CLASSES]
    with pytest.raises(ImportError, match="FF_ERR_SOMETHING_NEW"):
        _errors.build_error_classes(names + ("FF_ERR_SOMETHING_NEW",))
    with pytest.raises(ImportError, match="FF_ERR_SCHEDULE_RANGE"):
        _errors.build_error_classes(tuple(n for n in names if n != "FF_ERR_SCHEDULE_RANGE"))


def test_status_mapping_is_robust():
    """Any integer gives an FfcoreError, never a crash: far outside the enum, negative, huge."""
    for code in (-1, int(lib.FF_STATUS_COUNT), 2**31 - 1, 2**40, -2**40):
        err = ffcore.error_for_status(code, "ctx")
        assert type(err) is ffcore.FfcoreError and err.code == code
        assert err.message == "unknown status"
        with pytest.raises(ffcore.FfcoreError):
            ffcore.check_status(code)


def test_constants():
    assert ffcore.MU_EARTH == MU
    from ffcore import cli
    assert cli.MU_EARTH_M3S2 == ffcore.MU_EARTH
    assert ffcore.VERSION == (0, 1, 0)


# ---------------------------------------------------------------------------
# The paper's worked example
# ---------------------------------------------------------------------------
def test_paper_cost_and_lambda(paper_plan):
    assert paper_plan.cost == pytest.approx(PAPER["cost"], rel=1e-5)
    lam = paper_plan.lambda0
    assert lam.shape == (6,)
    for i, tol in ((0, 1e-5), (1, 1e-3), (3, 1e-5), (4, 1e-3), (5, 1e-5)):
        assert lam[i] == pytest.approx(PAPER["lambda0"][i], rel=tol), i
    assert abs(lam[2]) <= 1e-12 * np.max(np.abs(lam))
    assert paper_plan.nodes == ffcore.DEFAULT_NODES
    assert 1.0 <= paper_plan.cond_estimate < ffcore.COND_MAX


def test_paper_vs_reference(paper_plan, paper_ref):
    assert paper_plan.cost == pytest.approx(paper_ref.cost, rel=1e-10)
    assert _rel(paper_plan.lambda0, paper_ref.lambda0) <= 1e-10
    th = np.linspace(PAPER["theta0"], PAPER["thetaf"], 97)
    assert _rel(paper_plan.thrust(th), paper_ref.thrust(th)) <= 1e-10
    assert _rel(paper_plan.state(th), paper_ref.state(th)) <= 1e-10
    np.testing.assert_allclose(paper_plan.k, paper_ref.k, rtol=0, atol=1e-10 * np.max(np.abs(paper_ref.k)))
    np.testing.assert_allclose(paper_plan.s_f, paper_ref.s_f, rtol=0, atol=1e-12 * np.max(np.abs(paper_ref.s_f)))


def test_paper_boundary_states(paper_plan):
    np.testing.assert_array_equal(paper_plan.initial, PAPER["xi0"])
    np.testing.assert_array_equal(paper_plan.final, PAPER["xif"])
    np.testing.assert_allclose(paper_plan.state(PAPER["theta0"]), PAPER["xi0"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(paper_plan.state(PAPER["thetaf"]), PAPER["xif"], rtol=0, atol=1e-9)


def test_paper_delta_v(paper_plan, paper_ref):
    # |T| has kinks where T crosses zero: the property uses DELTA_V_NODE_FACTOR x nodes
    assert paper_plan.delta_v_nodes == ffcore.DELTA_V_NODE_FACTOR * paper_plan.nodes
    assert paper_plan.delta_v == pytest.approx(paper_ref.delta_v(), rel=1e-8)
    assert paper_plan.delta_v_with(paper_plan.delta_v_nodes) == paper_plan.delta_v
    # and the integrand is integrated: fewer nodes give a (slightly) different value
    assert paper_plan.delta_v_with(ffcore.GL_ORDER) != paper_plan.delta_v


def test_thrust_and_state_shapes(paper_plan):
    assert paper_plan.thrust(1.0).shape == (3,)
    assert paper_plan.state(1.0).shape == (6,)
    th = np.linspace(0.0, 1.0, 5)
    assert paper_plan.thrust(th).shape == (5, 3)
    assert paper_plan.state(th).shape == (5, 6)
    grid = th[:4].reshape(2, 2)
    np.testing.assert_array_equal(paper_plan.thrust(grid).reshape(4, 3), paper_plan.thrust(th[:4]))
    np.testing.assert_array_equal(paper_plan.thrust(np.float64(0.5)), paper_plan.thrust(th[2]))
    # the closed-form thrust is what the reference integrator needs to hit the target
    xf = reference.integrate_th(PAPER["sma"], PAPER["ecc"], MU, PAPER["theta0"], PAPER["thetaf"],
                                PAPER["xi0"], paper_plan.thrust)
    np.testing.assert_allclose(xf, PAPER["xif"], rtol=0, atol=1e-6)


# ---------------------------------------------------------------------------
# Orbit and TH matrices vs the reference
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("ecc", [0.0, 0.1, 0.7304, 0.95])
def test_orbit_constants(ecc):
    orb = ffcore.Orbit(2.66241e7, ecc, MU)
    ref = reference.orbit_constants(2.66241e7, ecc, MU)
    for name in ("n", "p", "h", "gamma"):
        assert getattr(orb, name) == pytest.approx(ref[name], rel=1e-14), name
    assert orb.eta == pytest.approx(math.sqrt(1.0 - ecc * ecc), rel=1e-15)
    assert orb.period == pytest.approx(2.0 * math.pi / ref["n"], rel=1e-14)
    assert (orb.sma_m, orb.ecc, orb.mu_m3s2) == (2.66241e7, ecc, MU)


def test_anomalies():
    orb = ffcore.Orbit(2.66241e7, 0.7304, MU)
    th = np.array([-7.0, -0.3, 0.0, 1.0, 3.0, 3.2, 2.0 * math.pi + 0.3, 20.0])
    np.testing.assert_allclose(orb.true_to_mean(th), reference.true_to_mean(0.7304, th), rtol=0, atol=1e-12)
    np.testing.assert_allclose(orb.true_to_eccentric(th), reference.true_to_ecc(0.7304, th), rtol=0, atol=1e-12)
    np.testing.assert_allclose(orb.mean_to_true(orb.true_to_mean(th)), th, rtol=0, atol=1e-11)
    np.testing.assert_allclose(orb.eccentric_to_true(orb.true_to_eccentric(th)), th, rtol=0, atol=1e-12)
    E = orb.true_to_eccentric(th)
    np.testing.assert_allclose(orb.eccentric_to_mean(E), E - 0.7304 * np.sin(E), rtol=0, atol=1e-12)
    np.testing.assert_allclose(orb.mean_to_eccentric(orb.eccentric_to_mean(E)), E, rtol=0, atol=1e-11)
    t = orb.true_to_time(th)
    np.testing.assert_allclose(t, reference.true_to_time(2.66241e7, 0.7304, MU, th), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(orb.time_to_true(t), th, rtol=0, atol=1e-10)
    assert isinstance(orb.true_to_time(1.0), float)
    rate = orb.true_anomaly_rate(th)
    np.testing.assert_allclose(rate, orb.h * (1 + 0.7304 * np.cos(th)) ** 2 / orb.p ** 2, rtol=1e-14)
    # Dumitriu et al. (2005) GTO: t = 14416.94 s -> 165.557 deg (README: ~5e-4 deg of the paper)
    gto = ffcore.Orbit(2.66241e7, 0.7304, 3.986e14)
    assert math.degrees(gto.time_to_true(14416.94)) == pytest.approx(165.55706, abs=1e-4)


@pytest.mark.parametrize("ecc, theta, theta0", [(0.1, 1.3, 0.0), (0.7, 5.0, 0.4), (0.0, -2.0, 1.0),
                                                (0.9, 9.0, 3.0)])
def test_th_matrices(ecc, theta, theta0):
    orb = ffcore.Orbit(7.0e6, ecc, MU)
    tol = 1e-12
    for mine, ref in ((ffcore.phi(orb, theta, theta0), reference.phi(theta, theta0, ecc)),
                      (ffcore.psi(orb, theta, theta0), reference.psi(theta, theta0, ecc)),
                      (ffcore.phi_inverse(orb, theta, theta0), reference.phi_inverse(theta, theta0, ecc)),
                      (ffcore.c_matrix(ecc), reference.c_matrix(ecc)),
                      (ffcore.c_inverse(ecc), reference.c_inverse(ecc))):
        assert mine.shape == (6, 6)
        assert np.max(np.abs(mine - ref)) <= tol * max(1.0, np.max(np.abs(ref)))
    phi_ = ffcore.phi(orb, theta, theta0)
    np.testing.assert_allclose(ffcore.phi_inverse(orb, theta, theta0) @ phi_, np.eye(6), rtol=0, atol=1e-9)
    stm_ = ffcore.stm(orb, theta, theta0)
    expected = phi_ @ ffcore.phi_inverse(orb, theta0, theta0)
    assert np.max(np.abs(stm_ - expected)) <= 1e-12 * np.max(np.abs(expected))
    s = ffcore.s_matrix(orb, theta0, abs(theta) + theta0 + 0.5, nodes=256)
    s_ref = reference.s_matrix(theta0, abs(theta) + theta0 + 0.5, ecc)
    np.testing.assert_array_equal(s, s.T)
    assert np.max(np.abs(s - s_ref)) <= 1e-11 * np.max(np.abs(s_ref))


def test_pseudo_round_trip_and_reference():
    orb = ffcore.Orbit(7.0e6, 0.3, MU)
    x = np.array([120.0, -40.0, 9.0, 0.02, -0.1, 0.003])
    xt = ffcore.physical_to_pseudo(orb, 2.0, x)
    np.testing.assert_allclose(xt, reference.to_pseudo(2.0, x, 0.3, orb.gamma), rtol=1e-13, atol=0)
    np.testing.assert_allclose(ffcore.pseudo_to_physical(orb, 2.0, xt), x, rtol=1e-13, atol=0)
    # uncontrolled propagation: the STM agrees with numerical integration of the TH equations
    th1 = 2.0 + 4.0
    x1 = ffcore.pseudo_to_physical(orb, th1, ffcore.stm(orb, th1, 2.0) @ xt)
    x1_num = reference.integrate_th(7.0e6, 0.3, MU, 2.0, th1, x, None)
    np.testing.assert_allclose(x1, x1_num, rtol=0, atol=1e-8 * np.max(np.abs(x1_num)))


# ---------------------------------------------------------------------------
# linsolve and clamp
# ---------------------------------------------------------------------------
def test_linsolve_matches_numpy():
    rng = np.random.default_rng(3)
    for n in (1, 2, 6, 17, ffcore.MAX_SOLVE_DIM):
        a = rng.normal(size=(n, n)) + n * np.eye(n) * 0.1
        b = rng.normal(size=n)
        x, cond = ffcore.linsolve(a, b)
        np.testing.assert_allclose(x, np.linalg.solve(a, b), rtol=1e-10, atol=1e-12)
        true_cond = np.linalg.cond(a, 1)
        # Hager-Higham estimates from below, and is usually within a factor 3
        assert true_cond / 10.0 <= cond <= true_cond * (1.0 + 1e-8)


def test_linsolve_does_not_modify_inputs():
    a = np.array([[4.0, 1.0], [2.0, 3.0]])
    b = np.array([1.0, 2.0])
    a0, b0 = a.copy(), b.copy()
    x, _ = ffcore.linsolve(a, b)
    np.testing.assert_array_equal(a, a0)
    np.testing.assert_array_equal(b, b0)
    np.testing.assert_allclose(a @ x, b, rtol=1e-15)
    # non-contiguous and integer input go through ascontiguousarray
    xt, _ = ffcore.linsolve(np.asfortranarray(a).T.T, [1, 2])
    np.testing.assert_allclose(xt, x, rtol=1e-15)


def test_clamp_axis_and_norm():
    u, clamped = ffcore.clamp_thrust([0.05, -3.0, 1.0], 0.1, 2.0)
    np.testing.assert_array_equal(u, [0.0, -2.0, 1.0])
    assert clamped is True
    u, clamped = ffcore.clamp_thrust([0.5, -1.0, 1.0], 0.1, 2.0, mode="axis")
    np.testing.assert_array_equal(u, [0.5, -1.0, 1.0])
    assert clamped is False
    u, clamped = ffcore.clamp_thrust([3.0, 4.0, 0.0], 0.1, 2.0, mode="norm")
    np.testing.assert_allclose(u, [1.2, 1.6, 0.0], rtol=1e-15)
    assert clamped is True
    u, clamped = ffcore.clamp_thrust([0.03, 0.04, 0.0], 0.1, 2.0, mode="norm")
    np.testing.assert_array_equal(u, [0.0, 0.0, 0.0])
    assert clamped is True


# ---------------------------------------------------------------------------
# Errors: every class reachable, with .code and the C message
# ---------------------------------------------------------------------------
def _assert_error(excinfo, cls):
    err = excinfo.value
    assert type(err) is cls
    assert isinstance(err, ffcore.FfcoreError)
    assert err.code == getattr(lib, cls.status_name)
    assert err.message == ffcore.status_message(err.code)
    assert err.message and err.message != "unknown status"
    assert err.message in str(err)


def test_error_classes_not_named_after_builtins():
    for cls in _errors._ERROR_CLASSES + (ffcore.FfcoreError,):
        assert not hasattr(builtins, cls.__name__), cls.__name__
        assert issubclass(cls, Exception)


@pytest.mark.parametrize("cls", _errors._ERROR_CLASSES, ids=lambda c: c.__name__)
def test_every_status_maps_to_its_class(cls):
    code = getattr(lib, cls.status_name)
    err = ffcore.error_for_status(code, "ctx")
    assert type(err) is cls and err.code == code and err.detail == "ctx"
    out = ffi.new("const char **")
    assert lib.ff_status_message(code, out) == lib.FF_OK
    assert err.message == ffi.string(out[0]).decode()
    with pytest.raises(cls):
        ffcore.check_status(code)
    ffcore.check_status(lib.FF_OK)  # no exception


def test_unknown_status_is_base_error():
    err = ffcore.error_for_status(int(lib.FF_STATUS_COUNT) + 5)
    assert type(err) is ffcore.FfcoreError
    assert err.message == "unknown status"


_GOOD_X0 = [250.0, 0.0, 500.0, 0.0, -0.539385, 0.0]
_GOOD_XF = [500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0]


def _raises_from_api(cls):
    """A call of the public API (or, for binding-internal statuses, the raw lib) that fails with cls."""
    orb = ffcore.Orbit(7.78e6, 0.1)
    if cls is ffcore.NullPointerError:
        # unreachable through the typed layer by design: the raw call shows the mapping
        ffcore.check_status(lib.ff_orbit_init(ffi.NULL, 7.78e6, 0.1, MU))
    elif cls is ffcore.NotFiniteError:
        ffcore.Orbit(float("nan"), 0.1)
    elif cls is ffcore.SemiMajorAxisRangeError:
        ffcore.Orbit(-1.0, 0.1)
    elif cls is ffcore.EccentricityRangeError:
        ffcore.Orbit(7.78e6, 1.0)
    elif cls is ffcore.GravParameterRangeError:
        ffcore.Orbit(7.78e6, 0.1, 0.0)
    elif cls is ffcore.AngleOrderError:
        ffcore.plan(orb, 1.0, 1.0, _GOOD_X0, _GOOD_XF)
    elif cls is ffcore.SpanRangeError:
        ffcore.plan(orb, 0.0, 2.0 * math.pi * (ffcore.MAX_SPAN_REV + 0.5), _GOOD_X0, _GOOD_XF)
    elif cls is ffcore.NodesRangeError:
        ffcore.plan(orb, 0.0, 1.0, _GOOD_X0, _GOOD_XF, nodes=ffcore.GL_ORDER + 1)
    elif cls is ffcore.DimensionRangeError:
        n = ffcore.MAX_SOLVE_DIM + 1
        ffcore.linsolve(np.eye(n), np.ones(n))
    elif cls is ffcore.SingularMatrixError:
        ffcore.linsolve([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0])
    elif cls is ffcore.IllConditionedError:
        ffcore.linsolve(np.diag([1.0, 1e-13]), [1.0, 1.0])
    elif cls is ffcore.NoConvergenceError:
        # Kepler's equation converges for every valid input the solver accepts;
        # no public input reaches it, so exercise the mapping of the status.
        ffcore.check_status(lib.FF_ERR_NO_CONVERGENCE)
    elif cls is ffcore.ThrustLimitsError:
        ffcore.clamp_thrust([1.0, 0.0, 0.0], 2.0, 1.0)
    elif cls is ffcore.NotInitialisedError:
        out = ffi.new("double[3]")
        ffcore.check_status(lib.ff_eo_thrust(ffi.new("FfEoPlan *"), 0.0, out))
    elif cls is ffcore.OutOfRangeError:
        ffcore.plan(orb, 0.0, 1.0, _GOOD_X0, _GOOD_XF).thrust(1.5)
    elif cls is ffcore.BadModeError:
        ffcore.clamp_thrust([1.0, 0.0, 0.0], 0.0, 1.0, mode="diagonal")
    elif cls is core.SpacecraftRangeError:
        n = core.MAX_SPACECRAFT + 1
        core.pmp_plan(orb, 0.0, 1.0, np.zeros((n, 6)), np.ones((n, 6)), np.ones(n), steps=10)
    elif cls is core.StepsRangeError:
        core.pmp_plan(orb, 0.0, 1.0, np.zeros(6), np.ones(6), 1.0, steps=core.PMP_MIN_STEPS - 1)
    elif cls is core.MassRangeError:
        core.pmp_plan(orb, 0.0, 1.0, np.zeros(6), np.ones(6), 0.0, steps=10)
    elif cls in (core.RhoMinRangeError, core.WeightRangeError, core.RelaxationRangeError,
                 core.IterationsRangeError, core.ToleranceRangeError, core.ContinuationRangeError,
                 core.ScheduleRangeError):
        # avoidance settings through ffcore.pmp_plan_avoid, the schedule through ffcore.Guidance
        bad = {core.RhoMinRangeError: dict(rho_min=0.0), core.WeightRangeError: dict(weight=-1.0),
               core.RelaxationRangeError: dict(relaxation=1.5),
               core.IterationsRangeError: dict(max_iterations=lib.FF_PMP_AVOID_MAX_ITER + 1),
               core.ToleranceRangeError: dict(tol_rel=0.0),
               core.ContinuationRangeError: dict(weight="auto", auto_growth=1.0)}
        if cls is core.ScheduleRangeError:
            ffcore.Guidance(orb, ffcore.GuidanceConfig(0.0, 1000.0, np.zeros(6), 1.0, steps=100,
                                                       replan_every=0.0))
        else:
            settings = dict(dict(rho_min=100.0, weight=1e-12), **bad[cls])
            ffcore.pmp_plan_avoid(orb, 0.0, 1.0, np.zeros(6), np.ones(6), 1.0, ffcore.Avoidance(**settings),
                                  steps=10)
    elif cls is core.BufferSizeError:
        # the typed layer always sizes the buffers: the raw call with a short one
        problem = ffi.new("FfPmpProblem *")
        lib.ff_pmp_problem_init(problem)
        problem.theta2_rad, problem.steps = 1.0, 10
        problem.target_lvlhd_dth[0] = 1.0
        outputs = ffi.new("FfPmpOutputs *")
        short = ffi.new("double[6]")
        outputs.traj_lvlhd_dth, outputs.traj_capacity = short, 6
        ffcore.check_status(lib.ff_pmp_plan(orb._c, problem, ffi.new("FfPmpWork *"),
                                            ffi.new("FfPmpPlan *"), outputs))
    else:  # pragma: no cover
        raise AssertionError(cls)


@pytest.mark.parametrize("cls", _errors._ERROR_CLASSES, ids=lambda c: c.__name__)
def test_every_error_class_is_raised(cls):
    with pytest.raises(cls) as excinfo:
        _raises_from_api(cls)
    _assert_error(excinfo, cls)


def test_ill_conditioned_carries_estimate():
    with pytest.raises(ffcore.IllConditionedError) as excinfo:
        ffcore.linsolve(np.diag([1.0, 1e-13]), [1.0, 1.0])
    assert excinfo.value.cond_estimate > ffcore.COND_MAX


def test_bad_mode_from_c():
    u = ffi.new("double[3]", [1.0, 0.0, 0.0])
    out = ffi.new("double[3]")
    with pytest.raises(ffcore.BadModeError):
        ffcore.check_status(lib.ff_clamp_thrust(7, u, 0.0, 1.0, out, ffi.NULL))


def test_not_initialised_orbit_object():
    orb = ffcore.Orbit(7.78e6, 0.1)
    orb._c.valid_marker = 0  # simulate memory that was never initialised
    with pytest.raises(ffcore.NotInitialisedError):
        ffcore.phi(orb, 1.0, 0.0)


NAN, INF = float("nan"), float("inf")


@pytest.mark.parametrize("call", [
    lambda o: ffcore.Orbit(7.78e6, NAN),
    lambda o: ffcore.Orbit(7.78e6, 0.1, INF),
    lambda o: ffcore.plan(o, NAN, 1.0, _GOOD_X0, _GOOD_XF),
    lambda o: ffcore.plan(o, 0.0, INF, _GOOD_X0, _GOOD_XF),
    lambda o: ffcore.plan(o, 0.0, 1.0, [NAN, 0, 0, 0, 0, 0], _GOOD_XF),
    lambda o: ffcore.plan(o, 0.0, 1.0, _GOOD_X0, [0, 0, 0, 0, 0, -INF]),
    lambda o: ffcore.plan(o, 0.0, 1.0, _GOOD_X0, _GOOD_XF).thrust(NAN),
    lambda o: ffcore.plan(o, 0.0, 1.0, _GOOD_X0, _GOOD_XF).state([0.5, NAN]),
    lambda o: ffcore.phi(o, INF, 0.0),
    lambda o: ffcore.stm(o, 1.0, NAN),
    lambda o: ffcore.c_matrix(NAN),
    lambda o: ffcore.physical_to_pseudo(o, 0.0, [0, 0, NAN, 0, 0, 0]),
    lambda o: o.true_to_mean(NAN),
    lambda o: o.time_to_true(INF),
    lambda o: ffcore.linsolve([[1.0, NAN], [0.0, 1.0]], [1.0, 1.0]),
    lambda o: ffcore.clamp_thrust([NAN, 0.0, 0.0], 0.0, 1.0),
])
def test_non_finite_inputs(call):
    orb = ffcore.Orbit(7.78e6, 0.1)
    with pytest.raises(ffcore.NotFiniteError) as excinfo:
        call(orb)
    _assert_error(excinfo, ffcore.NotFiniteError)


@pytest.mark.parametrize("ecc", [1.0, 1.5, -0.01])
def test_eccentricity_range(ecc):
    with pytest.raises(ffcore.EccentricityRangeError) as excinfo:
        ffcore.Orbit(7.78e6, ecc)
    _assert_error(excinfo, ffcore.EccentricityRangeError)
    with pytest.raises(ffcore.EccentricityRangeError):
        ffcore.c_matrix(ecc)


def test_shape_errors_are_value_errors():
    orb = ffcore.Orbit(7.78e6, 0.1)
    with pytest.raises(ValueError):
        ffcore.plan(orb, 0.0, 1.0, [1.0, 2.0], _GOOD_XF)
    with pytest.raises(ValueError):
        ffcore.linsolve(np.ones((2, 3)), np.ones(2))
    with pytest.raises(ValueError):
        ffcore.linsolve(np.eye(2), np.ones(3))
    with pytest.raises(TypeError):
        ffcore.phi("not an orbit", 1.0, 0.0)
    with pytest.raises(TypeError):
        ffcore.plan(orb, 0.0, 1.0, _GOOD_X0, _GOOD_XF, nodes=64.5)


def test_reference_importable_without_extension(tmp_path):
    """``import ffcore.reference`` must not load the compiled extension."""
    import subprocess
    import sys
    code = ("import sys, ffcore.reference; "
            "assert 'ffcore._ffcore_cffi' not in sys.modules, 'extension loaded'; "
            "assert 'ffcore.core' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=str(tmp_path))


# ---------------------------------------------------------------------------
# LVLH_D model and conversions (ff_lvlh.h) against ffcore.frames (independent numpy)
# ---------------------------------------------------------------------------
import sys as _sys  # noqa: E402

_sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _pmp_dense  # noqa: E402
from ffcore import frames  # noqa: E402
from ffcore import scenario as _scenario  # noqa: E402


@pytest.mark.parametrize("seed", range(5))
def test_lvlh_conversions_match_frames(seed):
    """C conversions vs ffcore.frames (a separate numpy implementation of the same maps).
    Both are a permutation, a sign and a division by theta_dot: 1e-14 relative (a few ulp)."""
    rng = np.random.default_rng(seed)
    ecc = rng.uniform(0.0, 0.9)
    orb = ffcore.Orbit(rng.uniform(7e6, 4e7), ecc, MU)
    theta = rng.uniform(-10.0, 10.0)
    x_rsw = np.hstack([rng.uniform(-5e3, 5e3, (4, 3)), rng.uniform(-1.0, 1.0, (4, 3))])
    thd = frames.theta_dot_keplerian(orb.sma_m, ecc, theta, MU)
    expect = frames.to_paper_order(frames.dt_to_dtheta(frames.rsw_to_lvlh(x_rsw), thd))
    got = core.rsw_dt_to_lvlh_dtheta(orb, theta, x_rsw)
    assert got.shape == (4, 6)
    assert _rel(got, expect) <= 1e-14
    assert _rel(core.lvlh_dtheta_to_rsw_dt(orb, theta, got), x_rsw) <= 1e-14
    x_lvlh_dt = frames.to_paper_order(frames.rsw_to_lvlh(x_rsw))
    assert _rel(core.lvlh_dt_to_dtheta(orb, theta, x_lvlh_dt), expect) <= 1e-14
    assert _rel(core.lvlh_dtheta_to_dt(orb, theta, expect), x_lvlh_dt) <= 1e-14
    v = rng.normal(size=(5, 3))
    assert np.array_equal(core.rsw_to_lvlh_vector(v), v @ frames.T_LVLH_FROM_RSW.T)
    assert np.array_equal(core.lvlh_to_rsw_vector(core.rsw_to_lvlh_vector(v)), v)
    assert core.rsw_to_lvlh_vector(v[0]).shape == (3,)
    assert core.lvlh_input_scale(orb, theta) == pytest.approx(1.0 / thd ** 2, rel=1e-14)
    assert np.array_equal(core.lvlh_xyz_to_paper_order(x_rsw), frames.to_paper_order(x_rsw))
    assert np.array_equal(core.lvlh_paper_order_to_xyz(frames.to_paper_order(x_rsw)), x_rsw)


def test_lvlh_model_matches_paper_and_reference_stm():
    """A(theta) vs eqs. (4)-(5) (errata A_y) written in tests/python/_pmp_dense.py: same
    formulas, 1e-15; ff_lvlh_stm vs Cho's numpy Phi~ mapped to LVLH_D: 1e-12 relative
    (two closed forms; the C test bounds its own error at 2e-15)."""
    rng = np.random.default_rng(7)
    for _ in range(10):
        ecc, th, th0 = rng.uniform(0.0, 0.9), rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0)
        a = core.lvlh_a_matrix(ecc, th)
        assert np.max(np.abs(a - _pmp_dense.a_matrix(th, ecc))) <= 1e-15 * max(1.0, np.max(np.abs(a)))
        a_xz, a_y = core.lvlh_a_blocks(ecc, th)
        assert np.array_equal(a_xz, a[:4, :4]) and np.array_equal(a_y, a[4:, 4:])
        orb = ffcore.Orbit(2.0e7, ecc, MU)
        assert _rel(core.lvlh_stm(orb, th, th0), _pmp_dense.stm(th, th0, ecc)) <= 1e-12


def test_lvlh_bad_inputs():
    orb = ffcore.Orbit(7.78e6, 0.1)
    with pytest.raises(ffcore.NotFiniteError):
        core.rsw_dt_to_lvlh_dtheta(orb, 0.0, [1.0, np.nan, 0, 0, 0, 0])
    with pytest.raises(ffcore.EccentricityRangeError):
        core.lvlh_a_matrix(1.0, 0.0)
    with pytest.raises(ffcore.OutOfRangeError):
        core.lvlh_input_scale(orb, 1e12)
    with pytest.raises(ValueError):
        core.lvlh_dt_to_dtheta(orb, 0.0, np.zeros(5))


# ---------------------------------------------------------------------------
# Pontryagin planner (ff_pontryagin.h)
# ---------------------------------------------------------------------------
def _gto_problem():
    sc = _scenario.gto()
    orb = ffcore.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    th1, th2 = sc.theta1, sc.theta2
    x0 = core.lvlh_dt_to_dtheta(orb, th1, core.lvlh_xyz_to_paper_order(sc.initial_states("lvlh")))
    xf = core.lvlh_dt_to_dtheta(orb, th2, core.lvlh_xyz_to_paper_order(sc.final_states("lvlh")))
    return sc, orb, th1, th2, x0, xf


def test_pmp_plan_outputs_and_zoh_command():
    sc, orb, th1, th2, x0, xf = _gto_problem()
    p = core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, sc.thrust.u_min, sc.thrust.u_max, steps=400)
    assert (p.num_spacecraft, p.steps, p.discretization) == (3, 400, "exact")
    assert p.trajectory.shape == (401, 3, 6) and p.controls.shape == (400, 3, 3)
    assert p.controls_clamped.shape == (400, 3, 3) and p.lambda0.shape == (3, 6)
    assert p.thetas[0] == th1 and p.thetas[-1] == th2 and p.dtheta == pytest.approx((th2 - th1) / 400)
    # the plan starts at a and (exact mode) ends on b to round-off
    assert np.array_equal(p.trajectory[0], x0)
    assert np.max(np.abs(p.trajectory[-1] - xf)) <= 1e-8
    assert p.miss_position <= 1e-8
    # energy cost of the controls, as documented: sum_k dtheta |U(k)|^2
    assert p.cost == pytest.approx(p.dtheta * np.sum(p.controls ** 2), rel=1e-12)
    assert p.max_accel == pytest.approx(np.max(np.abs(p.controls)), rel=1e-15)
    # ZOH: the command at any theta inside step k is the clamped control of step k
    k = 123
    for th in (p.thetas[k], 0.5 * (p.thetas[k] + p.thetas[k + 1]), np.nextafter(p.thetas[k + 1], 0.0)):
        assert np.array_equal(p.command(th), p.controls_clamped[k])
    assert np.array_equal(p.command(th2), p.controls_clamped[-1])
    assert np.array_equal(p.command(th1 - 1.0), p.controls_clamped[0])
    # nothing kept on request
    q = core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, steps=400, keep_trajectory=False, keep_controls=False)
    assert q.trajectory is None and q.controls is None and q.cost == pytest.approx(p.cost, rel=1e-14)
    with pytest.raises(ValueError):
        q.command(th1)


def test_pmp_plan_clamp_reports_fraction():
    """Eq. (9) per axis on forces: 1e-5 m/s^2 at 150 kg is 1.5 mN; a 1 mN saturation must bind
    and every clamped component equals +-u_max/m or 0 (dead band), per the C doc."""
    sc, orb, th1, th2, x0, xf = _gto_problem()
    u_min, u_max, m = 0.2e-3, 1e-3, 150.0
    p = core.pmp_plan(orb, th1, th2, x0, xf, m, u_min, u_max, steps=400)
    force = p.controls * m
    expect = np.where(np.abs(force) < u_min, 0.0, np.clip(force, -u_max, u_max)) / m
    assert np.allclose(p.controls_clamped, expect, rtol=1e-14, atol=0.0)
    changed = int(np.sum((np.abs(force) < u_min) | (np.abs(force) > u_max)))
    assert p.clamped_count == changed > 0
    assert p.clamped_fraction == pytest.approx(changed / p.controls.size)


def test_pmp_plan_bad_inputs():
    sc, orb, th1, th2, x0, xf = _gto_problem()
    with pytest.raises(ffcore.BadModeError):
        core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, discretization="rk4")
    with pytest.raises(ffcore.AngleOrderError):
        core.pmp_plan(orb, th2, th1, x0, xf, sc.masses, steps=10)
    with pytest.raises(ffcore.ThrustLimitsError):
        core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, 2.0, 1.0, steps=10)
    with pytest.raises(core.MassRangeError):
        core.pmp_plan(orb, th1, th2, x0, xf, [150.0, -1.0, 150.0], steps=10)
    with pytest.raises(core.StepsRangeError):
        core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, steps=core.MAX_STEPS + 1)
    with pytest.raises(core.SpacecraftRangeError):
        core.pmp_plan(orb, th1, th2, np.zeros((0, 6)), np.zeros((0, 6)), [], steps=10)
    with pytest.raises(ffcore.NotFiniteError):
        core.pmp_plan(orb, th1, th2, np.where(x0 == x0[0, 0], np.nan, x0), xf, sc.masses, steps=10)
    with pytest.raises(ValueError):
        core.pmp_plan(orb, th1, th2, x0, xf[:2], sc.masses, steps=10)


def test_pmp_converges_to_closed_form():
    """Avoidance off, each spacecraft's plan is Cho et al.'s energy-optimal one after the frame
    change (errata). At the default n in exact mode: J_pmp = 2 sum J_cho (eq. 10's integral of
    sum U^2 against 1/2 int T.T) within 1e-4 relative and the thrust at the step midpoints within
    1e-4 of max|T| (issue 3 acceptance; docs/pontryagin.md measures 2e-7 .. 2e-6). The
    reference works in RSW d/dt, the conversion to it is ffcore.frames (not the C one)."""
    sc, orb, th1, th2, x0, xf = _gto_problem()
    p = core.pmp_plan(orb, th1, th2, x0, xf, sc.masses, steps=core.PMP_DEFAULT_STEPS)
    thd1 = frames.theta_dot_keplerian(sc.orbit.sma, sc.orbit.ecc, th1, sc.mu)
    thd2 = frames.theta_dot_keplerian(sc.orbit.sma, sc.orbit.ecc, th2, sc.mu)
    mids = 0.5 * (p.thetas[:-1] + p.thetas[1:])
    j_cho = 0.0
    for i in range(3):
        a_rsw = frames.lvlh_to_rsw(frames.dtheta_to_dt(frames.from_paper_order(x0[i]), thd1))
        b_rsw = frames.lvlh_to_rsw(frames.dtheta_to_dt(frames.from_paper_order(xf[i]), thd2))
        ref = reference.plan(sc.orbit.sma, sc.orbit.ecc, sc.mu, th1, th2, a_rsw, b_rsw)
        j_cho += ref.cost
        t_lvlh = ref.thrust(mids) @ frames.T_LVLH_FROM_RSW.T
        assert _rel(p.controls[:, i, :], t_lvlh) <= 1e-4, i
    assert p.cost == pytest.approx(2.0 * j_cho, rel=1e-4)


@pytest.mark.parametrize("n_sc", range(1, 9))
@pytest.mark.parametrize("mode", ["euler", "exact"])
def test_pmp_matches_dense_oracle(n_sc, mode):
    """Random scenarios, N = 1..8: the C planner (4x4/2x2 blocks) against the dense (6N)^3
    recurrences of the paper (tests/python/_pmp_dense.py) to <= 1e-9 relative (issue 3
    acceptance). n = 60 keeps the dense oracle fast; random orbits e in [0, 0.8], spans
    0.3..2 rad, km positions and 0.1 m/s-class velocities, at either side of perigee."""
    rng = np.random.default_rng(100 + 10 * n_sc + (mode == "exact"))
    sma, ecc = rng.uniform(7e6, 4e7), rng.uniform(0.0, 0.8)
    orb = ffcore.Orbit(sma, ecc, MU)
    th1 = rng.uniform(-3.0, 3.0)
    th2 = th1 + rng.uniform(0.3, 2.0)
    x0 = np.hstack([rng.uniform(-4e3, 4e3, (n_sc, 3)), rng.uniform(-0.1, 0.1, (n_sc, 3))])
    xf = np.hstack([rng.uniform(-300, 300, (n_sc, 3)), rng.uniform(-0.05, 0.05, (n_sc, 3))])
    x0 = core.lvlh_dt_to_dtheta(orb, th1, x0)
    xf = core.lvlh_dt_to_dtheta(orb, th2, xf)
    steps = 60
    c = core.pmp_plan(orb, th1, th2, x0, xf, np.full(n_sc, 100.0), steps=steps, discretization=mode)
    d = _pmp_dense.plan(sma, ecc, MU, th1, th2, x0, xf, steps, mode)
    assert _rel(c.controls, d["controls"]) <= 1e-9
    assert _rel(c.trajectory, d["trajectory"]) <= 1e-9
    assert _rel(c.lambda0, d["lambda0"]) <= 1e-9
    assert c.cost == pytest.approx(d["cost"], rel=1e-9)


# ---------------------------------------------------------------------------
# Public names, collision avoidance and the on-board guidance object
# ---------------------------------------------------------------------------
def test_package_reexports_every_core_name():
    """ffcore re-exports exactly ffcore.core.__all__ (lazily), including the Pontryagin planner,
    the guidance object, the LVLH_D conversions and every exception class."""
    assert set(ffcore._CORE_NAMES) == set(core.__all__)
    for name in core.__all__:
        assert getattr(ffcore, name) is getattr(core, name), name
    for cls in _errors._ERROR_CLASSES:
        assert cls.__name__ in ffcore.__all__


def _gto_dt_problem():
    from ffcore import scenario
    sc = scenario.gto()
    orb = ffcore.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    x0 = core.lvlh_xyz_to_paper_order(sc.initial_states("lvlh"))
    xf = core.lvlh_xyz_to_paper_order(sc.final_states("lvlh"))
    return sc, orb, x0, xf


def test_avoidance_unit_weight_and_defaults():
    sc, orb, _, _ = _gto_dt_problem()
    assert ffcore.avoidance_unit_weight(orb) == pytest.approx((orb.n ** 2 / (1.0 - orb.ecc ** 2) ** 3) ** 4,
                                                              rel=1e-13)
    c = ffi.new("FfPmpAvoidance *")
    lib.ff_pmp_avoidance_init(c)
    filled = ffi.new("FfPmpAvoidance *")
    pmp._fill_avoidance(filled, orb, ffcore.Avoidance(c.rho_min_m, 0.0))  # None keeps every C default
    for name in ("relaxation", "adapt_relaxation", "max_iterations", "tol_rel", "auto_growth", "auto_fraction"):
        assert getattr(filled, name) == getattr(c, name), name
    assert filled.mode == lib.FF_PMP_AVOID_FIXED


def test_pmp_plan_avoid_on_gto():
    """The gto window's full plan (SC1-SC2 at 51 m without avoidance): delta0 = 300 Gamma^-8
    converges and keeps >= 0.9 rho_min (measured 93.7 m) while every target is still met; the
    report is consistent with the returned trajectory; "reference" mode with the converged
    plan's own positions reproduces it to the iteration's tolerance."""
    sc, orb, x0, xf = _gto_dt_problem()
    th1, th2 = sc.theta1, sc.theta2
    a, b = core.lvlh_dt_to_dtheta(orb, th1, x0), core.lvlh_dt_to_dtheta(orb, th2, xf)
    free = core.pmp_plan(orb, th1, th2, a, b, sc.masses)
    settings = ffcore.Avoidance(100.0, 300.0 * ffcore.avoidance_unit_weight(orb))
    p, rep = ffcore.pmp_plan_avoid(orb, th1, th2, a, b, sc.masses, settings)
    assert isinstance(rep, ffcore.PmpAvoidReport) and rep.mode == "fixed"
    assert rep.converged and 0 < rep.iterations <= lib.FF_PMP_AVOID_MAX_ITER
    assert rep.residual <= 1e-3 * 100.0 and not rep.endpoint_violation
    assert rep.delta0_used == settings.weight and rep.cost_avoidance > 0.0
    pos = p.trajectory[:, :, [0, 4, 2]]
    d = np.linalg.norm(pos[:, 0] - pos[:, 1], axis=1)
    assert rep.closest_pair == (0, 1) and rep.closest == pytest.approx(d.min(), rel=1e-12)
    assert rep.closest_step == int(np.argmin(d)) and rep.closest_theta == pytest.approx(p.thetas[rep.closest_step])
    assert rep.closest >= 0.9 * 100.0
    fpos = free.trajectory[:, :, [0, 4, 2]]
    assert rep.unprotected_closest == pytest.approx(np.linalg.norm(fpos[:, 0] - fpos[:, 1], axis=1).min(), rel=1e-12)
    assert rep.unprotected_closest < 60.0
    assert p.miss_position < 1e-6 and p.cost > free.cost
    assert set(rep.as_dict()) == set(core.PmpAvoidReport._FIELDS)
    p_ref, rep_ref = ffcore.pmp_plan_avoid(orb, th1, th2, a, b, sc.masses, settings, reference=pos)
    assert rep_ref.mode == "reference" and rep_ref.iterations == 0
    assert np.max(np.abs(p_ref.trajectory[:, :, [0, 4, 2]] - pos)) <= 10.0 * rep.residual
    with pytest.raises(ValueError):
        ffcore.pmp_plan_avoid(orb, th1, th2, a, b, sc.masses, settings, reference=pos[1:])
    with pytest.raises(ffcore.BadModeError):
        ffcore.pmp_plan_avoid(orb, th1, th2, a, b, sc.masses, ffcore.Avoidance(100.0, "sometimes"))


def test_guidance_config_defaults_match_c():
    c = ffi.new("FfGuidanceConfig *")
    lib.ff_guidance_config_init(c)
    d = ffcore.GuidanceConfig(0.0, 1.0, np.zeros(6), 1.0)
    assert (d.steps, d.u_min, d.u_max) == (c.steps, c.u_min_n, c.u_max_n)
    assert d.discretization == "exact" and c.discretization == lib.FF_PMP_EXACT
    assert (d.replan_every, d.final_replan_every, d.final_window, d.min_replan_window) == (
        c.replan_every_s, c.final_replan_every_s, c.final_window_s, c.min_replan_window_s)
    assert d.avoidance is None and c.avoidance.mode == lib.FF_PMP_AVOID_OFF
    assert core.GUIDANCE_MIN_STEPS == lib.FF_GUIDANCE_MIN_STEPS


def test_guidance_object_schedule_commands_and_plan():
    """ffcore.Guidance on the gto window (steps 400): the first step plans; the schedule is the
    closedloop rule; between replans the command is the stored plan's clamped control, equal
    bit for bit to ff_pmp_plan on the same inputs; zero from t2 on; a forced replan moves the
    schedule; the object is ~3.1 MB, allocated once."""
    from ffcore import closedloop
    sc, orb, x0, xf = _gto_dt_problem()
    t1, t2 = sc.window.t1, sc.window.t2
    g = ffcore.Guidance(orb, ffcore.GuidanceConfig(t1, t2, xf, sc.masses, steps=400, u_min=sc.thrust.u_min,
                                                   u_max=sc.thrust.u_max))
    assert g.nbytes == ffi.sizeof("FfGuidance") > 3_000_000
    assert not g.have_plan and g.plan is None and g.report is None and g.replans == 0
    with pytest.raises(ffcore.NotInitialisedError):
        g.command(t1)
    assert g.theta1 == pytest.approx(sc.theta1, abs=1e-15) and g.theta2 == pytest.approx(sc.theta2, abs=1e-15)
    assert g.dtheta_nominal == pytest.approx((g.theta2 - g.theta1) / 400, rel=1e-15)
    cmd, replanned = g.step(t1, x0)
    assert replanned and g.have_plan and g.replans == 1 and g.plan_t == t1 and g.plan_steps == 400
    assert cmd.shape == (3, 3)
    ref = core.pmp_plan(orb, g.theta1, g.theta2, core.lvlh_dt_to_dtheta(orb, g.theta1, x0),
                        core.lvlh_dt_to_dtheta(orb, g.theta2, xf), sc.masses, sc.thrust.u_min,
                        sc.thrust.u_max, steps=400)
    stored = g.plan
    np.testing.assert_array_equal(stored.controls_clamped, ref.controls_clamped)
    assert stored.cost == ref.cost and g.plan_cost == ref.cost
    for t in (t1, t1 + 123.4, t1 + 399.0):
        np.testing.assert_array_equal(g.command(t), ref.command(orb.time_to_true(t)))
    np.testing.assert_array_equal(cmd, ref.command(g.theta1))
    expect = closedloop.replan_instants(t1, t2, 400.0, 70.0, 1800.0)
    assert g.next_replan == expect[1]
    assert [g.next_replan_after(t) for t in expect[:-1]] == list(expect[1:])
    assert g.next_replan_after(expect[-1]) == t2
    cmd2, replanned = g.step(t1 + 200.0, x0 * 2.0)  # not due: states not read
    assert not replanned and g.replans == 1
    np.testing.assert_array_equal(cmd2, g.command(t1 + 200.0))
    rep = g.report
    assert rep.mode == "off" and rep.closest == pytest.approx(51.0, abs=1.0)  # closest reported even when off
    np.testing.assert_array_equal(g.command(t2), np.zeros((3, 3)))
    g.replan(t1 + 1000.0, x0)  # forced, off schedule
    assert g.replans == 2 and g.plan_t == t1 + 1000.0 and g.next_replan == expect[expect > t1 + 1000.0][0]
    assert g.plan_steps == math.ceil(400 * (g.theta2 - orb.time_to_true(t1 + 1000.0)) / (g.theta2 - g.theta1))
    assert g.last_replan_status == 0 and g.last_replan_error is None
    with pytest.raises(ffcore.OutOfRangeError):
        g.command(t1 + 999.0)  # before the stored plan
    with pytest.raises(ffcore.OutOfRangeError):
        g.replan(t2 - 5.0, x0)  # less than min_replan_window left
    assert isinstance(g.last_replan_error, ffcore.OutOfRangeError) and g.failed_replans == 1
    assert g.have_plan  # an argument error keeps the plan
    with pytest.raises(ffcore.NotFiniteError):
        g.replan(t1 + 1100.0, np.full((3, 6), np.nan))
    with pytest.raises(ValueError):
        g.step(t1 + 1100.0, x0[:2])
    assert "Guidance(N=3" in repr(g)


def test_guidance_with_avoidance_reports_the_plan():
    sc, orb, x0, xf = _gto_dt_problem()
    av = ffcore.Avoidance(100.0, 300.0 * ffcore.avoidance_unit_weight(orb))
    g = ffcore.Guidance(orb, ffcore.GuidanceConfig(sc.window.t1, sc.window.t2, xf, sc.masses, avoidance=av))
    g.step(sc.window.t1, x0)
    rep = g.report
    assert rep.mode == "fixed" and rep.converged and rep.closest >= 90.0 and rep.unprotected_closest < 60.0


@pytest.mark.parametrize("change, cls", [
    (dict(steps=core.GUIDANCE_MIN_STEPS - 1), core.StepsRangeError),
    (dict(t2=0.0), core.AngleOrderError),
    (dict(masses=0.0), core.MassRangeError),
    (dict(u_min=2.0, u_max=1.0), core.ThrustLimitsError),
    (dict(final_window=-1.0), core.ScheduleRangeError),
    (dict(min_replan_window=2000.0), core.ScheduleRangeError),
    (dict(discretization="rk4"), core.BadModeError),
    (dict(t1=float("nan")), core.NotFiniteError),
    (dict(targets_lvlh_dt=np.zeros((core.MAX_SPACECRAFT + 1, 6))), core.SpacecraftRangeError),
    (dict(avoidance=ffcore.Avoidance(0.0, 1e-12)), core.RhoMinRangeError),
    (dict(avoidance=ffcore.Avoidance(100.0, "auto", auto_fraction=1.5)), core.ContinuationRangeError),
])
def test_guidance_bad_configuration(change, cls):
    orb = ffcore.Orbit(2.66241e7, 0.7304)
    base = dict(t1=0.0, t2=1000.0, targets_lvlh_dt=np.zeros(6), masses=1.0, steps=100)
    with pytest.raises(cls):
        ffcore.Guidance(orb, ffcore.GuidanceConfig(**dict(base, **change)))
    with pytest.raises(ValueError):
        ffcore.Guidance(orb, ffcore.GuidanceConfig(**dict(base, targets_lvlh_dt=np.zeros(5))))


def _gto_full_window_problem():
    sc, orb, x0, xf = _gto_dt_problem()
    a = core.lvlh_dt_to_dtheta(orb, sc.theta1, x0)
    b = core.lvlh_dt_to_dtheta(orb, sc.theta2, xf)
    return sc, orb, a, b


def test_exact_plan_flown_in_long_double_meets_target():
    """The exact gto plan (N = 3, n = 2000) against a truth a thousand times finer than double
    round-off: classical RK4, 20 substeps per step, in numpy long double (x86-64: 64-bit
    mantissa) on the LVLH_D model written separately (_pmp_dense.a_matrix / input_scale,
    eqs. 2-5 with the errata), the plan's piecewise-constant controls. Measured at the block-frame
    passes (docs/pontryagin.md "Complexity"): 1.5e-10 m, 3.0e-10 m/rad (the per-step passes they
    replaced: 1.8e-9 m, 3.0e-9 m/rad; a blocked first pass with a per-step second pass: 2.6e-9 m,
    1.5e-8 m/rad). Bounds 1e-9 m and 1.5e-9 m/rad: ~5x the measured figures, below both of those.
    The RK4 truncation error (h = 2.5e-5 rad) is far below them: the truth is flown with 10 and
    20 substeps per step and the two final states must agree to 1e-12 m and 1e-12 m/rad."""
    ld = np.longdouble
    if np.finfo(ld).eps > 1e-18:
        pytest.skip("numpy long double is not wider than double on this platform")
    sc, orb, a, b = _gto_full_window_problem()
    p = core.pmp_plan(orb, sc.theta1, sc.theta2, a, b, sc.masses, steps=2000)
    ecc = ld(sc.orbit.ecc)
    n_mm = ld(math.sqrt(sc.mu / sc.orbit.sma ** 3))
    def rhs(t, s, u):
        d = s @ _pmp_dense.a_matrix(t, ecc, dtype=ld).T
        g = _pmp_dense.input_scale(t, ecc, n_mm)
        d[:, 1] += g * u[:, 0]  # x'' += g u_x
        d[:, 5] += g * u[:, 1]  # y'' += g u_y
        d[:, 3] += g * u[:, 2]  # z'' += g u_z
        return d

    def fly(m):
        """Final states after the plan's steps, m RK4 substeps per step."""
        x = np.array(a, dtype=ld)
        for k in range(p.steps):
            u = np.array(p.controls[k], dtype=ld)
            t0 = ld(p.thetas[k])
            h = (ld(p.thetas[k + 1]) - t0) / m
            for j in range(m):
                t = t0 + j * h
                k1 = rhs(t, x, u)
                k2 = rhs(t + h / 2, x + h / 2 * k1, u)
                k3 = rhs(t + h / 2, x + h / 2 * k2, u)
                k4 = rhs(t + h, x + h * k3, u)
                x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return x

    x = fly(20)
    conv = np.abs((x - fly(10)).astype(float))
    print("\nRK4 10 vs 20 substeps: %.1e m, %.1e m/rad" % (conv[:, [0, 2, 4]].max(), conv[:, [1, 3, 5]].max()))
    assert conv[:, [0, 2, 4]].max() <= 1e-12 and conv[:, [1, 3, 5]].max() <= 1e-12
    err = (x - np.array(b, dtype=ld)).astype(float)
    miss_p = np.max(np.linalg.norm(err[:, [0, 2, 4]], axis=1))
    miss_v = np.max(np.linalg.norm(err[:, [1, 3, 5]], axis=1))
    print("\nexact gto plan flown by long-double RK4: miss %.2e m, %.2e m/rad (planned %.2e m)"
          % (miss_p, miss_v, p.miss_position))
    assert miss_p <= 1e-9
    assert miss_v <= 1.5e-9


def test_pmp_matches_dense_oracle_at_default_steps():
    """The gto problem (N = 3) at the default n = 2000, exact: the C planner against the dense
    (6N)^3 numpy recurrences (tests/python/_pmp_dense.py, no shared code) to <= 1e-9 relative,
    as test_pmp_matches_dense_oracle does at n = 60 (measured: controls 2.1e-12, trajectory
    8.9e-13, Lambda(0) 9.7e-13, cost 1.5e-13; the dense oracle takes ~5 s here)."""
    sc, orb, a, b = _gto_full_window_problem()
    c = core.pmp_plan(orb, sc.theta1, sc.theta2, a, b, sc.masses, steps=2000)
    d = _pmp_dense.plan(sc.orbit.sma, sc.orbit.ecc, sc.mu, sc.theta1, sc.theta2, a, b, 2000, "exact")
    assert _rel(c.controls, d["controls"]) <= 1e-9
    assert _rel(c.trajectory, d["trajectory"]) <= 1e-9
    assert _rel(c.lambda0, d["lambda0"]) <= 1e-9
    assert c.cost == pytest.approx(d["cost"], rel=1e-9)


def test_exact_plan_flown_by_dop853_meets_target():
    """Issue 3: an exact plan, propagated by a high-accuracy ODE solver with its
    piecewise-constant controls, meets its target to <= 1e-6 m and 1e-9 m/s. The solver is
    scipy's DOP853 (rtol 1e-13, atol 1e-9 m), step by step over the plan's 2000 steps, on the
    LVLH_D model written separately in numpy (_pmp_dense.a_matrix / input_scale, eqs. 2-5 with
    the errata); the C test does the same with a fixed-step RK4. Measured: 1.5e-10 m, 1.2e-14 m/s
    (1.8e-9 m, 1.2e-13 m/s before the block-frame passes)."""
    from scipy.integrate import solve_ivp
    sc, orb, a, b = _gto_full_window_problem()
    p = core.pmp_plan(orb, sc.theta1, sc.theta2, a, b, sc.masses, steps=2000)
    ecc, n_mm = sc.orbit.ecc, math.sqrt(sc.mu / sc.orbit.sma ** 3)
    th = p.thetas
    x = np.array(a, dtype=float)  # (N, 6) paper order, d/dtheta
    n_sc = x.shape[0]
    for k in range(p.steps):
        u = p.controls[k]  # (N, 3) (u_x, u_y, u_z) [m/s^2], LVLH_D

        def rhs(t, y, u=u):
            s = y.reshape(n_sc, 6)
            ds = s @ _pmp_dense.a_matrix(t, ecc).T
            g = _pmp_dense.input_scale(t, ecc, n_mm)
            ds[:, 1] += g * u[:, 0]  # x'' += g u_x
            ds[:, 5] += g * u[:, 1]  # y'' += g u_y
            ds[:, 3] += g * u[:, 2]  # z'' += g u_z
            return ds.ravel()
        sol = solve_ivp(rhs, (th[k], th[k + 1]), x.ravel(), method="DOP853", rtol=1e-13, atol=1e-9)
        x = sol.y[:, -1].reshape(n_sc, 6)
    got = core.lvlh_dtheta_to_dt(orb, sc.theta2, x)
    want = core.lvlh_dtheta_to_dt(orb, sc.theta2, b)
    pos, vel = [0, 2, 4], [1, 3, 5]
    miss_p = np.max(np.linalg.norm(got[:, pos] - want[:, pos], axis=1))
    miss_v = np.max(np.linalg.norm(got[:, vel] - want[:, vel], axis=1))
    print("\nexact gto plan flown by DOP853: miss %.2e m, %.2e m/s" % (miss_p, miss_v))
    assert miss_p <= 1e-6
    assert miss_v <= 1e-9
