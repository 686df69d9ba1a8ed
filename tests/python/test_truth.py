"""Tests of python/ffcore/truth.py (brahe-based nonlinear truth model).

Where the expected values come from:
* two-body relative motion: the closed-form linear Tschauner-Hempel solution of
  ffcore.reference (Yamanaka-Ankersen Phi~, checked against DOP853 in test_reference.py); the
  nonlinear truth must match it to SECOND order in the separation (error ratio 4 on halving);
* thrust: an independent scipy DOP853 integration (rtol 1e-12) of chief + deputy two-body
  equations in ECI with the commanded RSW acceleration rotated by the chief's exact RSW frame;
* perturbation magnitudes: order-of-magnitude estimates written next to each assertion;
* micrometeoroids and navigation: the laws stated in TruthOptions (Poisson arrivals,
  log-uniform momentum, isotropic directions, Gaussian errors) with statistical tolerances
  of at least 4 standard errors (fixed seeds, so the tests are deterministic).
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy import integrate, stats

from _ffpure import load

T = load("truth")
F = load("frames")
REF = load("reference")

GTO = {"sma": 26624.1e3, "ecc": 0.7304, "inc_deg": 7.0, "raan_deg": 0.0, "argp_deg": -90.0}
T1, T2 = 14416.94, 28816.94
MU = T.brahe_gm_earth()
X0 = np.array([1500.0, -2500.0, 800.0, 0.05, -0.08, 0.03])  # RSW, m and m/s (d/dt)


def th_linear(t0, t, xi0):
    e, a = GTO["ecc"], GTO["sma"]
    G = REF.orbit_constants(a, e, MU)["gamma"]
    th0 = float(REF.time_to_true(a, e, MU, t0))
    th = float(REF.time_to_true(a, e, MU, t))
    xt0 = REF.to_pseudo(th0, xi0, e, G)
    xt = REF.phi(th, th0, e) @ (REF.phi_inverse(th0, th0, e) @ xt0)
    return REF.from_pseudo(th, xt, e, G)


def run(x0, options=None, hours=4.0, chunks=4, masses=(150.0,), cmd=None, seed=0, frame="rsw"):
    sim = T.TruthSim(GTO, list(masses), x0, t0=T1, frame=frame, options=options, seed=seed)
    for _ in range(chunks):
        sim.propagate(hours * 3600.0 / chunks, cmd)
    return sim


def test_two_body_matches_tschauner_hempel_to_second_order():
    """All perturbations off: nonlinear relative state after 4 h (t1 -> t2) minus the linear
    TH prediction scales as separation^2 (ratio 4 on halving), and is small in absolute terms."""
    errs = []
    for eps in (1.0, 0.5):
        sim = run(eps * X0[None, :])
        assert sim.time == pytest.approx(T2)
        x = sim.relative_states()[0]
        lin = th_linear(T1, T2, eps * X0)
        errs.append((np.linalg.norm(x[:3] - lin[:3]), np.linalg.norm(x[3:] - lin[3:])))
    (er1, ev1), (er2, ev2) = errs
    # integrator error (< 1e-5 m over 4 h at rel_tol 1e-12) is far below the 2nd-order term
    assert er1 / er2 == pytest.approx(4.0, rel=0.05)
    assert ev1 / ev2 == pytest.approx(4.0, rel=0.05)
    assert er1 < 5.0  # ~|x|^2/r: (3 km + 4 h * 0.1 m/s)^2 / 4.6e7 m ~ 1 m
    # and the truth moved far from the initial state (the comparison is not trivial)
    assert np.linalg.norm(sim.relative_states()[0, :3] - 0.5 * X0[:3]) > 500.0


def test_lvlh_and_rsw_views_agree():
    sim = run(X0[None, :], hours=0.5, chunks=1)
    np.testing.assert_allclose(sim.relative_states("lvlh"), F.rsw_to_lvlh(sim.relative_states("rsw")))
    sim2 = T.TruthSim(GTO, [150.0], F.rsw_to_lvlh(X0)[None, :], t0=T1, frame="lvlh")
    sim2.propagate(1800.0)
    np.testing.assert_allclose(sim2.relative_states("rsw"), sim.relative_states("rsw"), atol=1e-6)
    # true anomaly: osculating equals nominal on a two-body orbit
    assert sim.true_anomaly == pytest.approx(sim.true_anomaly_nominal, abs=1e-9)
    assert sim.true_anomaly_nominal == pytest.approx(REF.time_to_true(GTO["sma"], GTO["ecc"], MU, T1 + 1800))


def scipy_thrust_reference(x0_rsw, a_rsw, dt, t0=T1):
    """Chief + deputy two-body ECI integration (DOP853), deputy thrust = C_rsw(chief(t)) a_rsw."""
    th0 = float(REF.time_to_true(GTO["sma"], GTO["ecc"], MU, t0))
    c0 = F.kepler_to_eci(GTO["sma"], GTO["ecc"], np.radians(7.0), 0.0, np.radians(-90.0), th0, MU)
    d0 = F.rsw_to_eci(c0, x0_rsw)

    def f(t, y):
        c, d = y[:6], y[6:]
        ac = -MU * c[:3] / np.linalg.norm(c[:3]) ** 3
        ad = -MU * d[:3] / np.linalg.norm(d[:3]) ** 3 + F.rsw_basis_eci(c) @ a_rsw
        return np.concatenate([c[3:], ac, d[3:], ad])

    sol = integrate.solve_ivp(f, (0.0, dt), np.concatenate([c0, d0]), method="DOP853",
                              rtol=1e-12, atol=1e-6)
    return sol.y[:6, -1], sol.y[6:, -1]


@pytest.mark.parametrize("frame,t0", [("rsw", T1), ("lvlh", T1), ("rsw", 200.0)])
def test_constant_thrust_gives_expected_delta_v(frame, t0):
    """Thrust held constant in the chief's rotating frame over dt = 600 s (near apogee, and
    from t0 = 200 s through perigee where the frame turns by ~1 rad): the states match an
    independent scipy integration, and the velocity change due to thrust (thrust run minus
    coast run) is |a| dt to first order."""
    a_rsw = np.array([1e-4, -2e-4, 5e-5])
    cmd = a_rsw if frame == "rsw" else F.T_LVLH_FROM_RSW @ a_rsw
    x0 = X0 if frame == "rsw" else F.rsw_to_lvlh(X0)
    dt = 600.0
    sim = T.TruthSim(GTO, [150.0], x0[None, :], t0=t0, frame=frame)
    sim.propagate(dt, cmd[None, :])
    coast = T.TruthSim(GTO, [150.0], x0[None, :], t0=t0, frame=frame)
    coast.propagate(dt)
    c_ref, d_ref = scipy_thrust_reference(X0, a_rsw, dt, t0)
    # tolerances: both integrators at ~1e-12 relative on 4.6e7 m -> ~1e-4 m in ECI; in the
    # relative state the chief's and deputy's errors largely cancel; the thrust-frame rotation
    # is a closed-form series exact to round-off (see truth._phi_series)
    np.testing.assert_allclose(sim.deputies_eci()[0, :3], d_ref[:3], rtol=0, atol=2e-4)
    np.testing.assert_allclose(sim.deputies_eci()[0, 3:], d_ref[3:], rtol=0, atol=1e-7)
    np.testing.assert_allclose(sim.chief_eci(), c_ref, rtol=0, atol=2e-4)
    rel_ref = F.eci_to_rsw(c_ref, d_ref)
    np.testing.assert_allclose(sim.relative_states("rsw")[0, :3], rel_ref[:3], rtol=0, atol=1e-5)
    np.testing.assert_allclose(sim.relative_states("rsw")[0, 3:], rel_ref[3:], rtol=0, atol=1e-8)
    dv = sim.deputies_eci()[0, 3:] - coast.deputies_eci()[0, 3:]
    # expected: integral of C_rsw(t) a dt along the chief's Keplerian orbit (Gauss-Legendre);
    # its norm is |a| dt = 0.137 m/s less the frame-rotation loss.  The thrust run also drifts
    # ~ a dt^2 / 2 from the coast run, so the gravity gradient (<= 2 mu / r^3) adds a relative
    # error of at most ~ (2 mu / r_min^3) dt^2 / 3: ~1e-3 near apogee, ~0.25 through perigee.
    xg, wg = np.polynomial.legendre.leggauss(40)
    dv_quad = np.zeros(3)
    r_min = np.inf
    for x, w in zip(xg, wg):
        tt = t0 + 0.5 * dt * (x + 1.0)
        th = float(REF.time_to_true(GTO["sma"], GTO["ecc"], MU, tt))
        c = F.kepler_to_eci(GTO["sma"], GTO["ecc"], np.radians(7.0), 0.0, np.radians(-90.0), th, MU)
        dv_quad += 0.5 * dt * w * (F.rsw_basis_eci(c) @ a_rsw)
        r_min = min(r_min, np.linalg.norm(c[:3]))
    tol = 2.0 * MU / r_min**3 * dt**2 / 3.0
    np.testing.assert_allclose(dv, dv_quad, rtol=0, atol=tol * np.linalg.norm(dv_quad))
    if t0 == T1:  # frame turns by only ~0.02 rad: |dv| = |a| dt to the same tolerance
        assert np.linalg.norm(dv) == pytest.approx(np.linalg.norm(a_rsw) * dt, rel=tol)
    assert sim.delta_v_thrust[0] == pytest.approx(np.linalg.norm(a_rsw) * dt, rel=1e-12)


def perturbation_effects():
    """Relative-position change at t2 due to each perturbation alone (4 h from t1), for two
    deputies ~3 km from the chief with masses 100 and 200 kg (different area/mass, chief = mean)."""
    x0 = np.vstack([X0, -X0])
    base = run(x0, masses=(100.0, 200.0), chunks=1).relative_states()
    out = {}
    for name, opts in (("J2 (degree 2)", T.TruthOptions(gravity_degree=2)),
                       ("degree 20", T.TruthOptions(gravity_degree=20)),
                       ("Sun+Moon", T.TruthOptions(third_body=True)),
                       ("SRP", T.TruthOptions(srp=True)),
                       ("drag", T.TruthOptions(drag=True))):
        x = run(x0, options=opts, masses=(100.0, 200.0), chunks=1).relative_states()
        out[name] = np.linalg.norm(x[:, :3] - base[:, :3], axis=1)
    return out


def test_perturbations_change_relative_motion_plausibly():
    """Orders of magnitude (4 h about GTO apogee, r ~ 4.6e7 m, separation ~3 km):
    * differential J2: ~ 6 J2 (mu/r^2)(R/r)^2 (rho/r) ~ 2e-9 m/s^2 -> 1/2 a t^2 ~ 0.2 m;
    * Sun+Moon tidal: ~ 2 mu_moon rho / d^3 ~ 5e-10 m/s^2 (Sun about half) -> ~0.05 m;
    * SRP with A/m differing by 2x: P Cr A (1/m1 - 1/m2) ~ 4e-8 m/s^2 -> metres;
    * Harris-Priester drag is identically zero above 1000 km (the whole window): no effect."""
    eff = perturbation_effects()
    assert np.all((eff["J2 (degree 2)"] > 1e-2) & (eff["J2 (degree 2)"] < 5.0))
    # degree 20 differs from J2-only by a small amount (higher harmonics decay as (R/r)^n)
    assert np.all(np.abs(eff["degree 20"] - eff["J2 (degree 2)"]) < 0.1 * eff["J2 (degree 2)"])
    assert np.all((eff["Sun+Moon"] > 5e-3) & (eff["Sun+Moon"] < 0.5))
    assert np.all((eff["SRP"] > 0.1) & (eff["SRP"] < 50.0))
    assert np.all(eff["drag"] < 1e-6)


def mm_options(**kw):
    base = dict(micrometeoroids=True, micrometeoroid_rate=1.0 / 120.0)
    base.update(kw)
    return T.TruthOptions(**base)


def test_micrometeoroids_reproducible_and_step_independent():
    x0 = np.vstack([X0, -X0])
    a = run(x0, options=mm_options(), hours=1.0, chunks=6, masses=(100.0, 200.0), seed=42)
    b = run(x0, options=mm_options(), hours=1.0, chunks=97, masses=(100.0, 200.0), seed=42)
    c = run(x0, options=mm_options(), hours=1.0, chunks=6, masses=(100.0, 200.0), seed=43)
    assert len(a.micrometeoroid_log) > 20
    assert a.micrometeoroid_log == b.micrometeoroid_log  # same hits whatever the step sizes
    assert a.micrometeoroid_log != c.micrometeoroid_log
    np.testing.assert_allclose(a.relative_states(), b.relative_states(), rtol=0, atol=1e-5)
    for hit in a.micrometeoroid_log:
        m = (100.0, 200.0)[hit.spacecraft]
        assert np.linalg.norm(hit.delta_v_eci) == pytest.approx(hit.impulse / m, rel=1e-12)
        assert 1e-6 <= hit.impulse <= 1e-3


def test_micrometeoroid_statistics():
    """6 deputies, rate 1/20 s^-1, 2 h: ~2160 hits.  Count within 4 sigma of Poisson; the
    inter-arrival times exponential, log-momentum uniform and directions isotropic (KS tests at
    p > 1e-3, mean direction |<u>| < 4/sqrt(3 n))."""
    rate, hours, n = 1.0 / 20.0, 2.0, 6
    x0 = np.tile(X0, (n, 1)) * np.linspace(0.5, 1.0, n)[:, None]
    sim = run(x0, options=mm_options(micrometeoroid_rate=rate), hours=hours, chunks=3,
              masses=[150.0] * n, seed=5)
    log = sim.micrometeoroid_log
    expect = rate * hours * 3600.0 * n
    assert abs(len(log) - expect) < 4.0 * np.sqrt(expect)
    gaps = []
    for i in range(n):
        t = np.array([h.time for h in log if h.spacecraft == i])
        gaps.extend(np.diff(np.concatenate([[T1], t])))
    assert stats.kstest(gaps, "expon", args=(0.0, 1.0 / rate)).pvalue > 1e-3
    lp = np.log([h.impulse for h in log])
    assert stats.kstest(lp, "uniform", args=(np.log(1e-6), np.log(1e-3) - np.log(1e-6))).pvalue > 1e-3
    u = np.array([h.delta_v_eci for h in log])
    u /= np.linalg.norm(u, axis=1)[:, None]
    assert np.linalg.norm(u.mean(axis=0)) < 4.0 / np.sqrt(3.0 * len(u))
    # z component of an isotropic unit vector is uniform on [-1, 1]
    assert stats.kstest(u[:, 2], "uniform", args=(-1.0, 2.0)).pvalue > 1e-3


def test_navigation_error_statistics():
    opts = T.TruthOptions(position_sigma=2.0, velocity_sigma=1e-3)
    sim = T.TruthSim(GTO, [150.0, 150.0], np.vstack([X0, -X0]), t0=T1, options=opts, seed=9)
    truth = sim.relative_states()
    err = np.array([sim.measured_relative_states() - truth for _ in range(2000)]).reshape(-1, 6)
    n = err.shape[0]  # 4000 samples per component
    for k, sig in enumerate([2.0] * 3 + [1e-3] * 3):
        assert abs(err[:, k].mean()) < 4.0 * sig / np.sqrt(n)
        assert err[:, k].std() == pytest.approx(sig, rel=4.0 / np.sqrt(2 * n))
    # no noise requested -> exactly the truth; same seed -> same noise
    quiet = T.TruthSim(GTO, [150.0], X0[None, :], t0=T1)
    np.testing.assert_array_equal(quiet.measured_relative_states(), quiet.relative_states())
    again = T.TruthSim(GTO, [150.0, 150.0], np.vstack([X0, -X0]), t0=T1, options=opts, seed=9)
    sim2 = T.TruthSim(GTO, [150.0, 150.0], np.vstack([X0, -X0]), t0=T1, options=opts, seed=9)
    np.testing.assert_array_equal(again.measured_relative_states(), sim2.measured_relative_states())


def test_bad_arguments():
    with pytest.raises(ValueError):
        T.TruthSim(GTO, [150.0], X0[None, :], frame="ecef")
    with pytest.raises(ValueError):
        T.TruthSim(GTO, [-1.0], X0[None, :])
    with pytest.raises(ValueError):
        T.TruthSim(GTO, [150.0], X0[None, :], options=T.TruthOptions(gravity_degree=1))
    sim = T.TruthSim(GTO, [150.0], X0[None, :])
    with pytest.raises(ValueError):
        sim.propagate(0.0)
    with pytest.raises(ValueError):
        sim.propagate(1.0, [[np.nan, 0.0, 0.0]])


@pytest.mark.slow
def test_speed_report():
    """Prints the propagation speed (all perturbations on, degree 8, 10 s steps)."""
    r = T.measure_speed(hours=1.0, step=10.0)
    print("truth speed:", r)
    assert r["s_per_sim_hour_per_spacecraft"] < 5.0


def test_gto_scenario_all_perturbations_smoke():
    """The gto scenario's truth block (EGM2008 8x8, Sun/Moon, SRP, drag, micrometeoroids), 1 h
    coast from t1: runs, stays within 0.5 m of the linear TH prediction (measured 1-2 cm:
    perturbations and 2nd-order terms over 1 h at ~3 km, see docs/truth.md), and the chief's
    osculating true anomaly stays within 2e-5 rad of the nominal Keplerian one (measured
    5.6e-6 rad: J2 and third-body drift over 1 h, plus the 1e-6 relative mu mismatch)."""
    S = load("scenario")
    g = S.gto()
    sim = T.TruthSim(g.orbit, g.masses, g.initial_states("rsw"), t0=g.window.t1, frame="rsw",
                     options=g.truth_options(), seed=g.truth.seed, mu=g.mu)
    for _ in range(6):
        sim.propagate(600.0)
    x = sim.relative_states()
    for k in range(3):
        lin = th_linear(g.window.t1, g.window.t1 + 3600.0, g.initial_states("rsw")[k])
        assert np.linalg.norm(x[k, :3] - lin[:3]) < 0.5
    assert abs(sim.true_anomaly - sim.true_anomaly_nominal) < 2e-5


def test_thrust_callback_bit_identical_to_array_form():
    """The thrust control input brahe calls at every force evaluation is written with Python
    floats for speed; expected value: its array form (_Thrust.reference_call, the original
    code), EXACTLY, at random times of chunks with random commands and GTO frames."""
    rng = np.random.default_rng(8)
    th = T._Thrust()
    for k in range(200):
        t = T1 + rng.uniform(0.0, T2 - T1)
        chief = F.kepler_to_eci(GTO["sma"], GTO["ecc"], np.radians(7.0), 0.0, np.radians(-90.0),
                                float(REF.time_to_true(GTO["sma"], GTO["ecc"], MU, t)), MU)
        h = float(rng.choice([1e-3, 7.0, 10.0, 120.0]))
        coef = T._phi_series(chief, h, MU)
        a = rng.normal(size=3) * 10.0 ** rng.uniform(-9, -4)
        th.set_chunk(a, True, rng.uniform(0, 1e4), h, F.rsw_basis_eci(chief), coef)
        for tau in rng.uniform(0.0, h, 5):
            tt = th.t_start + tau
            assert np.array_equal(th(tt, None, None), th.reference_call(tt, None, None))
    th.on = False
    assert np.array_equal(th(1.0, None, None), np.zeros(6)) and np.array_equal(th.reference_call(1.0, None, None), np.zeros(6))


@pytest.mark.parametrize("ecc,sma", [(GTO["ecc"], GTO["sma"]), (0.1, GTO["sma"]), (0.0, GTO["sma"]),
                                     (0.95, 1.3e8)])
def test_phi_series_matches_kepler_solve(ecc, sma):
    """The frame-rotation angle phi(tau) of a thrust chunk (closed-form Taylor series of the
    true anomaly, truth._phi_series); expected: the independent reference theta(M0 + n tau) -
    theta(M0), Kepler's equation solved at each point (reference.mean_to_true), within 1e-13
    rad at 21 points of chunks of 1 ms to 120 s anywhere on the orbit (perigee included; e = 0.95
    with a 6500 km perigee as a harder case)."""
    rng = np.random.default_rng(5)
    s = np.linspace(0.0, 1.0, 21)
    period = 2.0 * np.pi * np.sqrt(sma ** 3 / MU)
    for _ in range(150):
        t = rng.uniform(0.0, period)
        chief = F.kepler_to_eci(sma, ecc, np.radians(7.0), 0.3, np.radians(-90.0),
                                float(REF.time_to_true(sma, ecc, MU, t)), MU)
        for h in (1e-3, 10.0, 120.0):
            el = F.eci_to_kepler(chief, MU)
            n = np.sqrt(MU / el["sma"] ** 3)
            M0 = float(REF.true_to_mean(el["ecc"], el["theta"]))
            th = REF.mean_to_true(el["ecc"], M0 + n * h * np.concatenate([[0.0], s]))
            phi = np.polyval(T._phi_series(chief, h, MU), s)
            np.testing.assert_allclose(phi, th[1:] - th[0], rtol=0, atol=1e-13)


def test_relative_states_cache_follows_the_state():
    """relative_states is cached between state changes; expected: a fresh eci_to_rsw of the
    propagators' states after every propagation and micrometeoroid hit, and returned arrays
    the caller may modify without affecting later calls."""
    opts = T.TruthOptions(micrometeoroids=True, micrometeoroid_rate=1.0 / 60.0)
    sim = T.TruthSim(GTO, [150.0], X0[None, :], t0=T1, options=opts, seed=2)
    for _ in range(6):
        a = sim.relative_states("rsw")
        a[:] = 0.0  # caller's copy
        fresh = F.eci_to_rsw(sim.chief_eci(), sim.deputies_eci())
        assert np.array_equal(sim.relative_states("rsw"), fresh)
        assert np.array_equal(sim.relative_states("lvlh"), F.rsw_to_lvlh(fresh))
        sim.propagate(50.0, [[1e-5, 0.0, 0.0]])
    assert len(sim.micrometeoroid_log) > 0


def _stepping_pair(t0, seed=4):
    from ffcore import scenario

    sc = scenario.gto()
    out = []
    for stepping in ("cycles", "segments", "cycles"):
        o = dataclasses.replace(sc.truth_options(), stepping=stepping)
        out.append(T.TruthSim(sc.orbit, sc.masses, sc.initial_states("lvlh"), t0=t0, frame="lvlh", options=o,
                              seed=seed, mu=sc.mu))
    return out


def _guidance_like_commands(n=240):
    """Commands as the guidance gives them: slowly varying, with a jitter of ~1e-3 of the
    command from one 10 s cycle to the next."""
    rng = np.random.default_rng(3)
    base = rng.normal(size=(3, 3)) * 3e-5
    return [base * (1 + 0.3 * np.sin(k / 30.0)) + rng.normal(size=(3, 3)) * 3e-8 for k in range(n)]


@pytest.mark.parametrize("t0", [T1, 200.0])
def test_segments_stepping_matches_cycles(t0):
    """The "segments" stepping (brahe carries a smooth fit of the commands between stops, the
    residual is added through the linearized motion, the states between stops interpolated;
    docs/truth.md "Stepping") against the "cycles" stepping (one integrator stop at every
    command change), 40 min of guidance-like 10 s and 3.5 s commands, every perturbation and
    micrometeoroids on. Expected, near apogee (t0 = t1): the same final relative states within
    1e-6 m and 1e-10 m/s (both are exact; what is left is round-off), the recorded states at
    every propagate boundary within 2e-5 m and 2e-7 m/s (interpolated), the same hit log.
    Through perigee (t0 = 200 s, the frame turns by ~1 rad) both differ from the exact rotating
    frame by how often they re-anchor its two-body model (10 s and 3.5 s cycles; <= 0.01 rad
    segments): against the "cycles" stepping with every command split in ten, the segments
    must be the closer (measured 3.3e-5 vs 6.5e-5 m)."""
    cyc, seg, fine = _stepping_pair(t0)
    cyc.record_boundary_states()
    seg.record_boundary_states()
    for k, c in enumerate(_guidance_like_commands()):
        h = 10.0 if k % 7 else 3.5
        cyc.propagate(h, c)
        seg.propagate(h, c)
        if t0 < T1:
            for _ in range(10):
                fine.propagate(h / 10.0, c)
    d = seg.relative_states("rsw") - cyc.relative_states("rsw")
    assert seg.micrometeoroid_log == cyc.micrometeoroid_log and len(seg.micrometeoroid_log) > 0
    if t0 >= T1:
        assert np.abs(d[:, :3]).max() < 1e-6 and np.abs(d[:, 3:]).max() < 1e-10
        (tc, hc), (ts, hs) = cyc.boundary_states("lvlh"), seg.boundary_states("lvlh")
        assert np.array_equal(tc, ts) and hc.shape == hs.shape == (241, 3, 6)
        assert np.abs(hs - hc)[..., :3].max() < 2e-5 and np.abs(hs - hc)[..., 3:].max() < 2e-7
    else:
        ref = fine.relative_states("rsw")
        err_seg = np.abs(seg.relative_states("rsw") - ref)[:, :3].max()
        err_cyc = np.abs(cyc.relative_states("rsw") - ref)[:, :3].max()
        assert err_seg < err_cyc < 1e-4


def test_segments_stepping_coast_and_constant_thrust_against_scipy():
    """Constant thrust held in the rotating frame for 600 s from near apogee, recorded in 10 s
    propagate calls, "segments" stepping; expected: the independent scipy DOP853 reference of
    test_constant_thrust_gives_expected_delta_v to the same tolerances."""
    a_rsw = np.array([1e-4, -2e-4, 5e-5])
    sim = T.TruthSim(GTO, [150.0], X0[None, :], t0=T1, frame="rsw", options=T.TruthOptions(stepping="segments"))
    for _ in range(60):
        sim.propagate(10.0, a_rsw[None, :])
    c_ref, d_ref = scipy_thrust_reference(X0, a_rsw, 600.0, T1)
    rel_ref = F.eci_to_rsw(c_ref, d_ref)
    np.testing.assert_allclose(sim.relative_states("rsw")[0, :3], rel_ref[:3], rtol=0, atol=1e-5)
    np.testing.assert_allclose(sim.relative_states("rsw")[0, 3:], rel_ref[3:], rtol=0, atol=1e-8)
