"""Tests of python/ffcore/scenario.py: the built-in gto scenario and the JSON loader.

Expected values: the paper's printed theta1/theta2 (Dumitriu et al. 2005, section 4) at the
1e-3 deg the README errata allow; periodicity checked by propagating the linear elliptic model
(closed-form Yamanaka-Ankersen Phi~ of ffcore.reference, and DOP853 on the physical TH
equations) over one full orbit; the closest approach of the energy-optimal plans from the
closed-form Cho et al. planner (ffcore.reference.plan) after the LVLH -> RSW change of frame.
"""
from __future__ import annotations

import copy
import json

import numpy as np
import pytest

from _ffpure import load

S = load("scenario")
F = load("frames")
REF = load("reference")


@pytest.fixture(scope="module")
def gto():
    return S.gto()


def test_gto_builds(gto):
    assert gto.name == "gto" and gto.frame == "lvlh" and gto.n_spacecraft == 3
    assert [s.name for s in gto.spacecraft] == ["SC1", "SC2", "SC3"]
    assert gto.orbit == S.Orbit(26624.1e3, 0.7304, 7.0, 0.0, -90.0)
    assert gto.window == S.Window(14416.94, 28816.94)
    assert gto.thrust == S.Thrust(0.1e-6, 50e-3)
    x0 = gto.initial_states()
    np.testing.assert_array_equal(x0[1], [2996.28, 296.12, -866.78, -0.041224, -0.040155, -0.040108])
    assert np.all(np.linalg.norm(x0[:, :3], axis=1) <= 4000.0)  # 8 km diameter sphere
    assert np.all(np.abs(x0[:, 3:]) <= 0.1)
    assert np.all(gto.masses <= 300.0)  # "a few hundred kg at most" (errata)
    # frames: RSW view is the fixed axis permutation of the LVLH one
    np.testing.assert_allclose(F.rsw_to_lvlh(gto.initial_states("rsw")), x0)


def test_gto_final_triangle(gto):
    p = gto.final_states()[:, :3]
    d12, d13 = np.linalg.norm(p[1] - p[0]), np.linalg.norm(p[2] - p[0])
    assert d12 == pytest.approx(250.0, abs=1e-3) and d13 == pytest.approx(250.0, abs=1e-3)
    cosang = np.dot(p[1] - p[0], p[2] - p[0]) / (d12 * d13)
    assert np.degrees(np.arccos(cosang)) == pytest.approx(120.0, abs=1e-6)
    np.testing.assert_array_equal(p[1], [-242.10, 0.0, 62.35])  # Table 1's final position


def th_one_orbit(scn, x_rsw, theta):
    """Closed-form linear TH propagation by one full revolution."""
    e, G = scn.orbit.ecc, REF.orbit_constants(scn.orbit.sma, scn.orbit.ecc, scn.mu)["gamma"]
    xt = REF.to_pseudo(theta, x_rsw, e, G)
    th_end = theta + 2.0 * np.pi
    xt_end = REF.phi(th_end, theta, e) @ (REF.phi_inverse(theta, theta, e) @ xt)
    return REF.from_pseudo(th_end, xt_end, e, G)


def test_gto_final_states_are_periodic(gto):
    """Each target, propagated one orbit by the linear elliptic model, returns to itself
    (closed form and DOP853 agree); Table 1's SC2 target read as d/dt does NOT (errata: ~190 m
    along-track drift per orbit), so the check can fail."""
    th2 = gto.theta2
    for x in gto.final_states("rsw"):
        assert abs(S.drift_coefficient(gto.orbit.sma, gto.orbit.ecc, gto.mu, th2, x)) < 1e-12
        back = th_one_orbit(gto, x, th2)
        # round-off of Phi~ products on a 250 m state: < 1e-6 m, 1e-9 m/s
        np.testing.assert_allclose(back[:3], x[:3], rtol=0, atol=1e-6)
        np.testing.assert_allclose(back[3:], x[3:], rtol=0, atol=1e-9)
        xf = REF.integrate_th(gto.orbit.sma, gto.orbit.ecc, gto.mu, th2, th2 + 2 * np.pi, x, rtol=1e-12)
        np.testing.assert_allclose(xf[:3], x[:3], rtol=0, atol=1e-4)  # DOP853 at rtol 1e-12
    table1 = F.lvlh_to_rsw(np.array([-242.10, 0.0, 62.35, 0.000559, 0.000155, 0.012858]))
    drift = np.linalg.norm(th_one_orbit(gto, table1, th2)[:3] - table1[:3])
    assert 150.0 < drift < 250.0


def test_theta1_theta2_match_paper(gto):
    """Paper: theta1 = 165.5566 deg, theta2 = 194.4434 deg.  README: expect ~5e-4 deg (the
    paper used a half period of 21616.94 s); test at 1e-3 deg."""
    assert np.degrees(gto.theta1) == pytest.approx(165.5566, abs=1e-3)
    assert np.degrees(gto.theta2) == pytest.approx(194.4434, abs=1e-3)


def closest_approach_without_avoidance(scn, n=1601):
    th = np.linspace(scn.theta1, scn.theta2, n)
    x0, xf = scn.initial_states("rsw"), scn.final_states("rsw")
    plans = [REF.plan(scn.orbit.sma, scn.orbit.ecc, scn.mu, scn.theta1, scn.theta2, a, b) for a, b in zip(x0, xf)]
    traj = [p.state(th)[:, :3] for p in plans]
    best = (np.inf, None, None)
    for i in range(3):
        for j in range(i + 1, 3):
            d = np.linalg.norm(traj[i] - traj[j], axis=1)
            k = int(np.argmin(d))
            if d[k] < best[0]:
                best = (float(d[k]), (i, j), float(th[k]))
    peak = max(float(np.abs(p.thrust(th)).max()) for p in plans)
    return best, peak


def test_gto_violates_rho_min_without_avoidance(gto):
    """The seed was chosen so that the energy-optimal plans (avoidance off) bring SC1 and SC2
    to ~51 m < rho_min = 100 m near theta = 190.3 deg (the paper's came to 50 m); and with
    150 kg the open-loop plans use < 25 % of u_max (no saturation)."""
    (dmin, pair, th), peak = closest_approach_without_avoidance(gto)
    assert gto.avoidance is not None and dmin < gto.avoidance.rho_min
    assert pair == (0, 1)
    assert dmin == pytest.approx(51.0, abs=1.0)
    assert np.degrees(th) == pytest.approx(190.3, abs=0.2)
    assert peak * gto.masses.max() < 0.25 * gto.thrust.u_max


def test_gto_weight_converges_every_replan():
    """delta0 = GTO_DELTA0 (2.155e-11 1/s^4, ~498 Gamma^-8; docs/scenario.md): in the closed
    loop (C guidance, every perturbation, no navigation error) every one of the 58 replans'
    damped avoidance iterations converges (the first, cold, takes 55 of the 64 allowed; the warm
    ones after it 1 to 8, docs/scenario.md) and the
    closest approach is >= 0.85 rho_min (measured 95.5 m, SC1-SC2); without avoidance the same
    loop still goes to 51 m. Needs the compiled core with ff_pmp_plan_avoid."""
    closedloop = pytest.importorskip("ffcore.closedloop")
    if not closedloop.has_c_avoidance():
        pytest.skip("C core without ff_pmp_plan_avoid")
    from ffcore import scenario as scn
    sc = scn.gto()
    assert sc.avoidance.weight == scn.GTO_DELTA0 == 2.155e-11
    r = closedloop.run(sc)
    assert r.avoidance and r.replans == 58
    assert r.unconverged_avoidance_replans == 0
    assert all(p["converged"] is True for p in r.plan_info)
    assert r.min_distance >= 0.85 * sc.avoidance.rho_min
    assert r.min_distance == pytest.approx(95.5, abs=0.5) and r.min_distance_pair == ("SC1", "SC2")
    off = closedloop.run(sc, avoidance=False)
    assert off.min_distance < sc.avoidance.rho_min


def test_json_round_trip(gto, tmp_path):
    again = S.loads(gto.to_json())
    assert again == gto
    path = tmp_path / "gto.json"
    gto.save(path)
    assert S.load(path) == gto
    assert S.load("gto") == gto


def test_optional_blocks_take_documented_defaults(gto):
    d = gto.to_dict()
    for k in ("mu", "avoidance", "guidance", "truth", "navigation"):
        del d[k]
    s = S.from_dict(d)
    assert s.mu == S.DEFAULT_MU and s.avoidance is None
    assert s.guidance == S.Guidance(2000, "exact", 400.0, 70.0, 1800.0)
    assert s.truth == S.TruthConfig(8, True, True, True, True, 0)
    assert s.navigation == S.Navigation(0.0, 0.0)
    d["guidance"] = {"steps": 500}
    d["avoidance"] = {"rho_min": 50.0, "weight": "auto"}
    s = S.from_dict(d)
    assert s.guidance.steps == 500 and s.guidance.replan_every == 400.0
    assert s.avoidance.weight == "auto"
    opts = s.truth_options()
    assert opts.gravity_degree == 8 and opts.micrometeoroids and opts.position_sigma == 0.0


def _set(path, value):
    def f(d):
        keys = path.split(".")
        node = d
        for k in keys[:-1]:
            node = node[int(k)] if k.isdigit() else node[k]
        last = keys[-1]
        if value is _DELETE:
            del node[int(last) if last.isdigit() else last]
        else:
            node[int(last) if last.isdigit() else last] = value
        return d
    return f


_DELETE = object()

BAD = [
    # (mutation, field path expected in the message, words expected in the reason)
    (_set("name", _DELETE), "name", "missing"),
    (_set("name", 3), "name", "string"),
    (_set("mu", -1.0), "mu", "> 0"),
    (_set("mu", "big"), "mu", "number"),
    (_set("orbit", [1, 2]), "orbit", "object"),
    (_set("orbit.sma", _DELETE), "orbit.sma", "missing"),
    (_set("orbit.ecc", 1.2), "orbit.ecc", "< 1"),
    (_set("orbit.ecc", 0.9), "orbit.ecc", "inside the Earth"),
    (_set("orbit.inc_deg", 200.0), "orbit.inc_deg", "<= 180"),
    (_set("orbit.inc_deg", True), "orbit.inc_deg", "number"),
    (_set("orbit.colour", "red"), "orbit.colour", "unknown field"),
    (_set("window.t2", 100.0), "window.t2", "later than"),
    (_set("frame", "eci"), "frame", "one of"),
    (_set("spacecraft", []), "spacecraft", "at least one"),
    (_set("spacecraft", {"a": 1}), "spacecraft", "list"),
    (_set("spacecraft.1.mass", 0.0), "spacecraft[1].mass", "> 0"),
    (_set("spacecraft.2.initial", [1.0, 2.0, 3.0, 4.0, 5.0]), "spacecraft[2].initial", "6 numbers"),
    (_set("spacecraft.0.final", "zero"), "spacecraft[0].final", "list"),
    (_set("spacecraft.0.final.3", None), "spacecraft[0].final[3]", "number"),
    (_set("spacecraft.1.name", "SC1"), "spacecraft[1].name", "duplicate"),
    (_set("spacecraft.0.fuel", 3.0), "spacecraft[0].fuel", "unknown field"),
    (_set("thrust.u_min", 1.0), "thrust.u_min", "must not exceed"),
    (_set("thrust.u_max", _DELETE), "thrust.u_max", "missing"),
    (_set("avoidance.rho_min", 300.0), "avoidance.rho_min", "exceeds the distance"),
    (_set("avoidance.weight", "big"), "avoidance.weight", "one of"),
    (_set("avoidance.weight", -1.0), "avoidance.weight", "> 0"),
    (_set("guidance.steps", 10.5), "guidance.steps", "integer"),
    (_set("guidance.steps", 1), "guidance.steps", ">= 2"),
    (_set("guidance.discretization", "rk4"), "guidance.discretization", "one of"),
    (_set("guidance.replan_every", 0.0), "guidance.replan_every", "> 0"),
    (_set("guidance.final_window", 1e6), "guidance.final_window", "<="),
    (_set("truth.gravity_degree", 1), "truth.gravity_degree", "degree 1"),
    (_set("truth.gravity_degree", 500), "truth.gravity_degree", "<= 120"),
    (_set("truth.srp", 1), "truth.srp", "true or false"),
    (_set("truth.seed", -3), "truth.seed", ">= 0"),
    (_set("navigation.position_sigma", -1.0), "navigation.position_sigma", ">= 0"),
    (_set("navigation.velocity_sigma", float("nan")), "navigation.velocity_sigma", "finite"),
    (_set("extra", 1), "extra", "unknown field"),
]


@pytest.mark.parametrize("mutate,path,words", BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_malformed_scenarios_name_the_field(gto, mutate, path, words):
    d = mutate(copy.deepcopy(gto.to_dict()))
    with pytest.raises(S.ScenarioError) as ei:
        S.from_dict(d)
    err = ei.value
    assert err.path == path
    assert str(err).startswith(path + ":")
    assert words in err.reason


def test_malformed_files(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"name": "x", "orbit": {')
    with pytest.raises(S.ScenarioError, match=r"^\(file\): not valid JSON.*line 1"):
        S.load(bad)
    with pytest.raises(S.ScenarioError, match=r"^\(file\): cannot read"):
        S.load(tmp_path / "missing.json")
    with pytest.raises(S.ScenarioError, match="top level"):
        S.loads("[1, 2, 3]")
    # NaN written by Python's json is rejected as a number that is not finite
    d = S.gto().to_dict()
    d["orbit"]["sma"] = float("inf")
    with pytest.raises(S.ScenarioError, match=r"^orbit\.sma: must be finite"):
        S.loads(json.dumps(d))
