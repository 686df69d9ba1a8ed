"""Closed loop on the built-in gto scenario (issue 3 acceptance): the C planner/guidance against
the brahe truth with every perturbation on (EGM2008 8x8, Sun/Moon, SRP, drag, micrometeoroids).

The full 4 h gto closed loop takes about 1.6 s here (2.5 s with avoidance; truth at 10 s steps:
docs/truth.md), so the acceptance cases run by default; nothing needs a cheaper variant. The
closed loop runs the C guidance object (ff_guidance.h) by default; the Python schedule is the
oracle it is compared with.
"""

import dataclasses
import math

import numpy as np
import pytest

from ffcore import closedloop, core, scenario

# Paper (Dumitriu et al. 2005, sec. 4): final error "of the order of 0.1 m for position
# components and of 0.05 mm/s for velocities".
PAPER_POS_M = 0.1
PAPER_VEL_MPS = 0.05e-3
# Navigation error of the nav-error case: 5 cm and 0.01 mm/s (1 sigma per component), the
# class of a relative RF/GNSS-carrier-phase sensor; see test_gto_with_navigation_error.
NAV_POS_SIGMA_M = 0.05
NAV_VEL_SIGMA_MPS = 1e-5


@pytest.fixture(scope="module")
def gto():
    return scenario.gto()


@pytest.fixture(scope="module")
def gto_run(gto):
    return closedloop.run(gto, avoidance=False)


def test_gto_meets_paper_targets(gto_run):
    """Every perturbation on, no navigation error, avoidance off: each spacecraft ends within
    the paper's 0.1 m and 0.05 mm/s of its target (measured ~2e-5 m and ~1e-6 m/s)."""
    r = gto_run
    assert r.names == ["SC1", "SC2", "SC3"]
    assert np.all(r.final_position_error < PAPER_POS_M), r.final_position_error
    assert np.all(r.final_velocity_error < PAPER_VEL_MPS), r.final_velocity_error
    assert r.micrometeoroid_hits > 0  # the perturbation is really there (seed 0: 20 hits)
    assert r.time[0] == gto_run.time[0] and r.time[-1] == pytest.approx(28816.94, abs=1e-9)
    print("\ngto closed loop, no nav error: pos err %s m, vel err %s m/s, dv %s m/s, "
          "closest %.2f m %s at %.0f s, replans %d, %.2f s"
          % (r.final_position_error, r.final_velocity_error, r.delta_v, r.min_distance,
             r.min_distance_pair, r.min_distance_time, r.replans, r.runtime_s))


def test_gto_delta_v_and_conjunction_match_open_loop_plan(gto_run):
    """The closed loop only corrects decimetre-level perturbations, so its delta-v and its
    unprotected conjunction are those of the open-loop energy-optimal plans (docs/scenario.md:
    delta-v 0.61, 0.64, 0.61 m/s; SC1-SC2 at 51.0 m, t ~ 26900 s): 2 % and 1 m / 60 s."""
    r = gto_run
    assert r.delta_v == pytest.approx([0.61, 0.64, 0.61], rel=0.02)
    assert r.min_distance_pair == ("SC1", "SC2")
    assert r.min_distance == pytest.approx(51.0, abs=1.0)
    assert r.min_distance < 100.0  # violates rho_min without avoidance
    assert r.min_distance_time == pytest.approx(26900.0, abs=60.0)
    # and it is the minimum of the sampled distances up to the Hermite refinement (<= 0.5 m)
    assert r.min_distance <= r.distances.min() <= r.min_distance + 0.5


def test_gto_schedule_and_bookkeeping(gto, gto_run):
    """Replans at the paper's instants (32 every 400 s, then 26 every 70 s in the last 1800 s,
    none in the last 10 s), delta-v = sum |u| h of the applied commands, clamp never binds
    at 150 kg (plans peak at 22 % of u_max, docs/scenario.md)."""
    r = gto_run
    g = gto.guidance
    expect = closedloop.replan_instants(gto.window.t1, gto.window.t2, g.replan_every,
                                        g.final_replan_every, g.final_window)
    assert r.replans == len(expect) == 58
    assert np.allclose(r.replan_times, expect, rtol=0.0, atol=1e-6)
    hs = np.diff(r.time)
    assert np.all(hs <= r.dt + 1e-9) and np.all(hs > 0.0)
    assert r.delta_v == pytest.approx(np.sum(np.linalg.norm(r.commands, axis=2) * hs[:, None], axis=0),
                                      rel=1e-12)
    assert np.all(r.clamped_fraction == 0.0)
    assert r.plan_info[-1]["steps"] == closedloop.GUIDANCE_MIN_STEPS  # last replan, 50 s left
    assert r.plan_info[0]["steps"] == g.steps
    # commands are the zero-order hold of plans that never exceed u_max / m
    assert np.max(np.abs(r.commands)) <= gto.thrust.u_max / 150.0
    assert np.all(np.isfinite(r.states)) and r.states.shape == (len(r.time), 3, 6)


def test_gto_segments_stepping_matches_cycles(gto, gto_run):
    """The truth's "segments" stepping (the default: stops at the replans and every <= 240 s
    instead of at every 10 s command; docs/truth.md "Stepping") in the gto closed loop (every perturbation,
    micrometeoroids, avoidance off); expected: the same replan instants and sample times as the
    "cycles" run, final relative states within 1e-7 m and 1e-9 m/s of it (measured 8e-9 m,
    4e-10 m/s), commands within 1e-5 of the largest (measured 4e-7: the replans see states
    differing by round-off), the sampled history within 2e-5 m (interpolated between stops)."""
    r = gto_run  # the default stepping
    ref = closedloop.run(gto, avoidance=False, truth_overrides=dict(stepping="cycles"))
    assert r.replan_times == ref.replan_times and np.array_equal(r.time, ref.time)
    d = r.states[-1] - ref.states[-1]
    assert np.abs(d[:, :3]).max() < 1e-7 and np.abs(d[:, 3:]).max() < 1e-9
    assert np.abs(r.commands - ref.commands).max() < 1e-5 * np.abs(ref.commands).max()
    assert np.abs(r.states - ref.states)[..., :3].max() < 2e-5
    assert r.micrometeoroid_hits == ref.micrometeoroid_hits > 0


def test_gto_with_navigation_error(gto):
    """Same case with a navigation error (5 cm, 0.01 mm/s per component). Reported, with
    bounds from the mechanism: the last replan (50 s before t2) steers the *measured* state onto
    the target, so the final position error is about the position noise (sqrt(3) sigma = 0.09 m)
    and the velocity error about that divided by the last horizon (0.09 m / 50 s ~ 2 mm/s):
    asserted at 5x those (0.45 m, 1e-2 m/s). The paper's 0.05 mm/s is out of reach with this
    sensor and a 50 s last horizon (measured: 0.09-0.21 m, 1.4-3.7 mm/s)."""
    r = closedloop.run(gto, avoidance=False,
                       truth_overrides=dict(position_sigma=NAV_POS_SIGMA_M, velocity_sigma=NAV_VEL_SIGMA_MPS))
    print("\ngto closed loop, nav error %g m / %g m/s: pos err %s m, vel err %s m/s, dv %s m/s, "
          "closest %.2f m %s, replans %d" % (NAV_POS_SIGMA_M, NAV_VEL_SIGMA_MPS, r.final_position_error,
                                             r.final_velocity_error, r.delta_v, r.min_distance,
                                             r.min_distance_pair, r.replans))
    assert np.all(r.final_position_error < 5 * math.sqrt(3) * NAV_POS_SIGMA_M)
    assert np.all(r.final_velocity_error < 1e-2)
    assert r.delta_v == pytest.approx([0.61, 0.64, 0.61], rel=0.05)
    assert r.replans == 58


def test_gto_navigation_error_with_avoidance(gto):
    """The navigation-error case of test_gto_with_navigation_error with avoidance on (the
    scenario's rho_min 100 m, delta0 2.155e-11): the same bounds from the same mechanism on the
    final errors, and the avoidance requirement of the closed loop (closest approach >= 0.85
    rho_min, docs/pontryagin.md): the noise moves each replan's fixed point a little, the warm
    start absorbs it (measured: 95.5 m, every replan converged)."""
    if not closedloop.has_c_avoidance():
        pytest.skip("C core without ff_pmp_plan_avoid")
    r = closedloop.run(gto, truth_overrides=dict(position_sigma=NAV_POS_SIGMA_M,
                                                 velocity_sigma=NAV_VEL_SIGMA_MPS))
    print("\ngto closed loop with avoidance, nav error %g m / %g m/s: pos err %s m, vel err %s m/s, "
          "closest %.2f m %s, unconverged %d" % (NAV_POS_SIGMA_M, NAV_VEL_SIGMA_MPS, r.final_position_error,
                                                r.final_velocity_error, r.min_distance, r.min_distance_pair,
                                                r.unconverged_avoidance_replans))
    assert r.avoidance and r.replans == 58
    assert np.all(r.final_position_error < 5 * math.sqrt(3) * NAV_POS_SIGMA_M)
    assert np.all(r.final_velocity_error < 1e-2)
    assert r.min_distance >= 0.85 * gto.avoidance.rho_min
    assert r.unconverged_avoidance_replans == 0
    # every replan after the first is warm-started (ff_guidance.h); plan_info says so per replan
    assert [p["warm"] for p in r.plan_info] == [False] + [True] * 57
    assert all(isinstance(p["iterations"], int) for p in r.plan_info)


@pytest.mark.parametrize("weight", [4.33e-12, 1.3e-11, 2.17e-11])
def test_gto_avoidance_over_a_weight_range(gto, weight):
    """Warm-started replans (FfGuidanceConfig.warm_start, the default) keep every replan's damped
    iteration converged over a factor-5 range of delta0 around the scenario's 2.155e-11 (cold,
    the same loop left 1-2 replans unconverged at 4.33e-12, 1.3e-11 and 2.17e-11; the table of
    docs/scenario.md). The closest approach grows with the weight and stays >= 0.85 rho_min
    (measured 87.9, 93.8, 95.5 m)."""
    if not closedloop.has_c_avoidance():
        pytest.skip("C core without ff_pmp_plan_avoid")
    sc = dataclasses.replace(gto, avoidance=dataclasses.replace(gto.avoidance, weight=weight))
    r = closedloop.run(sc)
    assert r.replans == 58
    assert r.unconverged_avoidance_replans == 0
    assert r.min_distance >= 0.85 * gto.avoidance.rho_min


def test_gto_coarse_truth_step_still_converges(gto):
    """dt = 60 s (commands held 8x longer than a plan step): the replanning absorbs the
    sampling error; the paper's targets still hold (measured ~1.5e-5 m, ~1e-6 m/s)."""
    r = closedloop.run(gto, dt=60.0, avoidance=False)
    assert np.all(r.final_position_error < PAPER_POS_M)
    assert np.all(r.final_velocity_error < PAPER_VEL_MPS)


@pytest.fixture(scope="module")
def gto_avoid_run(gto):
    return closedloop.run(gto)  # the scenario's avoidance block: rho_min 100 m, delta0 2.155e-11


def _assert_same_decisions(r, ref):
    """Same replan instants and commands; measured: bit-identical (the C object and the Python
    oracle call the same C planner with the same inputs: theta(t) by ff_time_to_true, states by
    ff_lvlh_state_dt_to_dth, n = ceil(steps (theta2 - theta)/(theta2 - theta1)), the same floor
    look-up of the plan step)."""
    assert r.guidance == "python" and ref.guidance == "c"
    assert r.replans == ref.replans == 58
    assert np.allclose(r.replan_times, ref.replan_times, rtol=0.0, atol=1e-9)
    assert r.commands.shape == ref.commands.shape
    scale = np.max(np.abs(ref.commands))
    assert np.max(np.abs(r.commands - ref.commands)) <= 1e-12 * scale
    assert np.allclose(r.final_position_error, ref.final_position_error, rtol=1e-6, atol=1e-9)
    assert r.min_distance == pytest.approx(ref.min_distance, rel=1e-9)


def test_python_and_c_guidance_agree(gto, gto_run):
    """The on-board guidance object (the default back end) decides exactly what the Python
    schedule around ff_pmp_plan decides (the oracle): avoidance off."""
    assert gto_run.guidance == "c"
    _assert_same_decisions(closedloop.run(gto, avoidance=False, guidance="python"), gto_run)


def test_python_and_c_guidance_agree_with_avoidance(gto, gto_avoid_run):
    """Same with the scenario's collision avoidance (ff_pmp_plan_avoid inside the C object vs
    PmpAvoider in the oracle), including the avoidance reports of every replan."""
    r = closedloop.run(gto, guidance="python")
    _assert_same_decisions(r, gto_avoid_run)
    assert [p["converged"] for p in r.plan_info] == [p["converged"] for p in gto_avoid_run.plan_info]
    assert [p["closest"] for p in r.plan_info] == [p["closest"] for p in gto_avoid_run.plan_info]


def test_bad_arguments(gto):
    with pytest.raises(ValueError):
        closedloop.run(gto, dt=0.0)
    with pytest.raises(ValueError):
        closedloop.run(gto, guidance="fortran")
    from dataclasses import replace
    with pytest.raises(ValueError):
        closedloop.run(replace(gto, avoidance=None), avoidance=True)
    with pytest.raises(core.StepsRangeError):
        from dataclasses import replace
        closedloop.run(replace(gto, guidance=replace(gto.guidance, steps=core.MAX_STEPS + 1)))


def test_replan_instants_rule():
    """The schedule rule of ff_guidance.h on a small example: coarse grid before t2 - final
    window, fine grid after, nothing in the last min_replan_window."""
    got = closedloop.replan_instants(0.0, 1000.0, 300.0, 70.0, 200.0)
    assert np.allclose(got, [0.0, 300.0, 600.0, 800.0, 870.0, 940.0])


def test_gto_with_avoidance(gto, gto_avoid_run):
    """Issue 3 acceptance: with avoidance the closest approach stays >= 0.85 rho_min (the
    unprotected loop goes to 51 m, test above) and the targets are still met (paper's 0.1 m,
    0.05 mm/s). Measured with the scenario's delta0 = 2.155e-11 1/s^4 (docs/scenario.md):
    95.5 m; final errors 1.5-4.2e-5 m, 0.7-2.1e-6 m/s; every replan's avoidance iteration
    converged. That weight lies in a narrow band where every replan converges (docs/scenario.md
    shows the sweep), so the convergence count is reported but not asserted here beyond the
    final approach; test_scenario.py pins the all-converged property of the shipped weight."""
    r = gto_avoid_run
    print("\ngto closed loop with avoidance: pos err %s m, vel err %s m/s, dv %s m/s, closest %.2f m "
          "%s at %.0f s, replans %d (%d unconverged), %.2f s"
          % (r.final_position_error, r.final_velocity_error, r.delta_v, r.min_distance, r.min_distance_pair,
             r.min_distance_time, r.replans, r.unconverged_avoidance_replans, r.runtime_s))
    assert r.avoidance and r.guidance == "c"
    assert r.min_distance >= 0.85 * gto.avoidance.rho_min
    assert np.all(r.final_position_error < PAPER_POS_M)
    assert np.all(r.final_velocity_error < PAPER_VEL_MPS)
    assert r.summary()["unconverged_avoidance_replans"] == r.unconverged_avoidance_replans < r.replans
    assert all(p["converged"] for p in r.plan_info[-20:])  # the final approach is planned converged


def test_python_and_c_guidance_agree_with_automatic_weight(gto):
    """The oracle resumes the automatic weight at warm replans as ff_guidance does (the weight the
    last plan ended with, when above the start weight), so the two back ends also agree with
    weight "auto" (without the resume the oracle restarts every continuation at the orbit's unit
    weight and plans other commands)."""
    from dataclasses import replace
    sc = replace(gto, avoidance=replace(gto.avoidance, weight="auto"))
    ref = closedloop.run(sc)
    r = closedloop.run(sc, guidance="python")
    _assert_same_decisions(r, ref)
    assert [p["closest"] for p in r.plan_info] == [p["closest"] for p in ref.plan_info]
    assert any(p["warm"] for p in r.plan_info)


def test_replan_rules_are_the_c_functions():
    """closedloop's oracle and the campaign's jittered guidance call C's replan rules
    (ff_guidance_replan_due, ff_guidance_replan_steps); their boundary values, from the rules'
    definitions in ff_guidance.h: due at t = next_replan, not within min_replan_window of t2, always
    without a plan; the step count is a plain ceil (1000 + 4.5e-10 steps of work -> 1001, which a
    ceil(x - 1e-9) would round to 1000) limited to [16, steps]."""
    assert core.replan_due(False, 0.0, 50.0, 100.0, 10.0)
    assert not core.replan_due(True, 49.0, 50.0, 100.0, 10.0)
    assert core.replan_due(True, 50.0, 50.0, 100.0, 10.0)
    assert not core.replan_due(True, 91.0, 50.0, 100.0, 10.0)
    assert not core.replan_due(False, 91.0, 50.0, 100.0, 10.0)
    assert core.replan_steps(2000, 0.0, 1.0, 0.25) == 1500
    assert core.replan_steps(2000, 0.0, 2.0, 1.0 - 4.5e-13) == 1001  # 1000 + 4.5e-10
    assert core.replan_steps(2000, 0.0, 1.0, 0.9999) == core.GUIDANCE_MIN_STEPS
    with pytest.raises(core.OutOfRangeError):
        core.replan_steps(2000, 0.0, 1.0, 1.5)
    with pytest.raises(core.AngleOrderError):
        core.replan_steps(2000, 1.0, 1.0, 1.0)
    with pytest.raises(core.NotFiniteError):
        core.replan_due(True, float("nan"), 50.0, 100.0, 10.0)
