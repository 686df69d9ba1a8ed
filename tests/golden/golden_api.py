"""Section ``api`` of the Python golden record: the public API of ``ffcore`` (every name of
``ffcore.__all__`` that computes something) over a fixed set of inputs, plus the helpers that
turn its objects into nested dicts for :func:`golden_record.flatten` (also used by
golden_errors.py).

The inputs reach every branch the restructuring of issue 11 moves: the GTO-like orbit
(e = 0.7304) of test_robust_errors.c, Cho et al.'s orbit (e = 0.1) and a circular one; angles
on both sides of perigee and beyond one revolution; both clamp modes, both discretizations,
clamped and unclamped plans, the three avoidance modes with the penalty acting (crossing
paths), a resampled warm start; a guidance object stepped across its whole schedule (replans
every 400 s, then every 70 s in the final window) without avoidance, with a fixed and with the
automatic weight.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Dict

import numpy as np

import ffcore
from ffcore import core

ORBITS = {"gto": (2.66241e7, 0.7304), "cho2008": (7.78e6, 0.1), "circular": (7.0e6, 0.0)}
ANGLES = np.linspace(-7.0, 7.0, 15)  # [rad]: both sides of perigee, more than one revolution
X0 = [250.0, 0.0, 500.0, 0.0, -0.5, 0.0]  # RSW [m, m/s]
XF = [500.0, 10.0, 1000.0, 0.1, -1.0, 0.02]
PMP_X0 = [[50.0, 0.0, 10.0, 0.0, 0.0, 0.0], [-50.0, 0.0, -10.0, 0.0, 0.0, 0.0]]  # LVLH_D paper order
PMP_XF = [[100.0, 0.0, 20.0, 0.0, 5.0, 0.0], [-100.0, 0.0, -20.0, 0.0, -5.0, 0.0]]
PMP_CROSS = PMP_XF[::-1]  # swapped targets: the two paths cross, so the avoidance penalty acts
STEPS = 32


def outcome(call: Callable[[], Any], encode: Callable[[Any], Any] = lambda v: v) -> Dict[str, Any]:
    """What ``call()`` did: ``{"returned": encode(value)}`` or the exception's class and every
    attribute an FfcoreError carries (code, status_name, message, detail, argument, text and,
    where set, cond_estimate / miss_rel)."""
    try:
        return {"returned": encode(call())}
    except Exception as err:  # noqa: BLE001 - the record keeps every kind of failure
        return {"raised": error_fields(err)}


def error_fields(err: BaseException) -> Dict[str, Any]:
    out: Dict[str, Any] = {"class": type(err).__name__, "text": str(err)}
    if isinstance(err, ffcore.FfcoreError):
        out.update(code=err.code, status_name=err.status_name, message=err.message, detail=err.detail,
                   argument=err.argument)
        for extra in ("cond_estimate", "miss_rel"):
            if hasattr(err, extra):
                out[extra] = getattr(err, extra)
    return out


# ---------------------------------------------------------------------------
# Objects -> nested dicts (their documented attributes only)
# ---------------------------------------------------------------------------
def plan_fields(p: core.Plan) -> Dict[str, Any]:
    fields = ("theta0", "thetaf", "nodes", "initial", "final", "cost", "lambda0", "k", "s_f", "a0",
              "cond_estimate", "delta_v_nodes")
    out = {f: getattr(p, f) for f in fields}
    thetas = np.linspace(p.theta0, p.thetaf, 7)
    out.update(thrust=p.thrust(thetas), state=p.state(thetas), thrust_scalar=p.thrust(thetas[3]),
               delta_v=p.delta_v, delta_v_with_64=p.delta_v_with(64), repr=repr(p))
    return out


def pmp_fields(p: core.PmpPlan) -> Dict[str, Any]:
    fields = ("num_spacecraft", "steps", "discretization", "theta1", "theta2", "dtheta", "thetas", "lambda0",
              "cost", "miss_position", "miss_velocity", "cond_xz", "cond_y", "max_accel", "clamped_fraction",
              "clamped_count", "trajectory", "controls", "controls_clamped")
    out = {f: getattr(p, f) for f in fields}
    mid = 0.5 * (p.theta1 + p.theta2)
    out.update(step_index_mid=p.step_index(mid), command_mid=p.command(mid), repr=repr(p))
    if p.controls is not None:
        out["command_mid_unclamped"] = p.command(mid, clamped=False)
    return out


def report_fields(r: core.PmpAvoidReport) -> Dict[str, Any]:
    return dict(r.as_dict(), repr=repr(r))


GUIDANCE_PROPERTIES = ("next_replan", "t1", "t2", "min_replan_window", "theta1", "theta2", "dtheta_nominal",
                       "have_plan", "replans", "failed_replans", "warm_replans", "last_replan_warm",
                       "last_replan_status", "plan_t", "plan_theta", "plan_steps", "plan_cost")


def guidance_fields(g: core.Guidance) -> Dict[str, Any]:
    out: Dict[str, Any] = {name: getattr(g, name) for name in GUIDANCE_PROPERTIES}
    out["last_replan_error"] = None if g.last_replan_error is None else error_fields(g.last_replan_error)
    out["plan"] = None if g.plan is None else pmp_fields(g.plan)
    out["report"] = None if g.report is None else report_fields(g.report)
    out["repr"] = repr(g)
    return out


# ---------------------------------------------------------------------------
# api
# ---------------------------------------------------------------------------
def api_constants() -> Dict[str, Any]:
    names = [n for n in ffcore.__all__ if isinstance(getattr(ffcore, n), (int, float, str, tuple))]
    out = {n: getattr(ffcore, n) for n in names}
    out["has_avoidance"], out["has_guidance"] = core.has_avoidance(), core.has_guidance()
    out["status"] = {str(code): {"message": core.status_message(code),
                                 "class": type(core.error_for_status(code)).__name__,
                                 "status_name": core.error_for_status(code).status_name}
                     for code in range(40)}
    return out


def api_orbit(sma: float, ecc: float) -> Dict[str, Any]:
    o = core.Orbit(sma, ecc)
    out: Dict[str, Any] = {p: getattr(o, p) for p in ("sma_m", "ecc", "mu_m3s2", "n", "p", "h", "gamma",
                                                      "eta", "period")}
    for method in ("true_to_eccentric", "eccentric_to_true", "eccentric_to_mean", "mean_to_eccentric",
                   "true_to_mean", "mean_to_true", "true_to_time", "true_anomaly_rate"):
        out[method] = getattr(o, method)(ANGLES)
    out["mean_to_eccentric_scalar"] = o.mean_to_eccentric(2.5)
    out["time_to_true"] = o.time_to_true(ANGLES * o.period / (2.0 * math.pi))
    out["unit_weight"] = core.avoidance_unit_weight(o)
    out["repr"] = repr(o)
    return out


def api_th(o: core.Orbit) -> Dict[str, Any]:
    pairs = {"forward": (1.5, 0.5), "backward": (-0.5, 2.0), "multi_rev": (15.0, 0.25)}
    out: Dict[str, Any] = {}
    for name, (th, th0) in pairs.items():
        out[name] = {fn.__name__: fn(o, th, th0) for fn in (core.phi, core.psi, core.phi_inverse, core.stm,
                                                             core.lvlh_stm)}
    out["s_matrix"] = {"default": core.s_matrix(o, 0.5, 2.0), "nodes_16": core.s_matrix(o, 0.5, 2.0, nodes=16),
                       "multi_rev_2048": core.s_matrix(o, 0.0, 13.0, nodes=2048)}
    out["c_matrix"] = core.c_matrix(o.ecc)
    out["c_inverse"] = core.c_inverse(o.ecc)
    pseudo = core.physical_to_pseudo(o, 1.0, X0)
    out["physical_to_pseudo"] = pseudo
    out["pseudo_to_physical"] = core.pseudo_to_physical(o, 1.0, pseudo)
    return out


def api_lvlh(o: core.Orbit) -> Dict[str, Any]:
    out: Dict[str, Any] = {"input_scale": core.lvlh_input_scale(o, 1.0),
                           "a_blocks": core.lvlh_a_blocks(o.ecc, 1.0), "a_matrix": core.lvlh_a_matrix(o.ecc, 1.0),
                           "rsw_to_lvlh_vector": core.rsw_to_lvlh_vector([1.0, 2.0, 3.0]),
                           "lvlh_to_rsw_vector": core.lvlh_to_rsw_vector([[1.0, 2.0, 3.0], [-4.0, 5.0, -6.0]])}
    for fn in (core.rsw_dt_to_lvlh_dtheta, core.lvlh_dtheta_to_rsw_dt, core.lvlh_dt_to_dtheta,
               core.lvlh_dtheta_to_dt):
        out[fn.__name__] = {"one": fn(o, 1.0, X0), "two": fn(o, -2.0, PMP_X0)}
    out["xyz_to_paper_order"] = core.lvlh_xyz_to_paper_order(PMP_X0)
    out["paper_order_to_xyz"] = core.lvlh_paper_order_to_xyz(PMP_XF)
    return out


def api_linsolve_clamp() -> Dict[str, Any]:
    rng = np.random.default_rng(11)
    a6 = rng.normal(size=(6, 6)) + 6.0 * np.eye(6)
    systems = {"2x2": ([[2.0, 1.0], [1.0, 3.0]], [1.0, 2.0]), "6x6": (a6, rng.normal(size=6)),
               "max_dim": (np.eye(core.MAX_SOLVE_DIM) + 0.1, np.arange(core.MAX_SOLVE_DIM, dtype=float)),
               "ill_conditioned": ([[1.0, 1.0], [1.0, 1.0 + 1e-13]], [1.0, 2.0])}
    out: Dict[str, Any] = {"linsolve": {k: outcome(lambda a=a, b=b: core.linsolve(a, b)) for k, (a, b) in systems.items()}}
    commands = {"inside": [0.5, -0.2, 0.3], "saturated": [0.5, -2.0, 0.001], "dead_band": [1e-5, -1e-6, 0.0]}
    out["clamp"] = {"%s/%s" % (mode, k): core.clamp_thrust(u, 1e-4, 1.0, mode=mode)
                    for mode in ("axis", "norm") for k, u in commands.items()}
    return out


def api_plan() -> Dict[str, Any]:
    cho = core.Orbit(7.78e6, 0.1)
    gto = core.Orbit(2.66241e7, 0.7304)
    cases = {
        "cho2008": (cho, 0.0, 2.0 * math.pi, [250, 0, 500, 0, -0.539385, 0], [500, 0, 1000, 0, -1.07876, 0], None),
        "gto_arc": (gto, 0.5, 2.0, X0, XF, 64),
        "gto_multi_rev": (gto, -1.0, 13.0, X0, XF, 512),
        "circular": (core.Orbit(7.0e6, 0.0), 0.0, 3.0, X0, XF, 16),
        "ill_conditioned_apogee": (core.Orbit(4.29e7, 0.99), math.pi, math.pi + 1.0, [1e3, 0, 0, 0, 0.1, 0],
                                   [2e3, 0, 0, 0, 0.2, 0], None),
    }
    return {name: outcome(lambda c=c: core.plan(c[0], c[1], c[2], c[3], c[4], nodes=c[5]), plan_fields)
            for name, c in cases.items()}


def api_pmp(o: core.Orbit) -> Dict[str, Any]:
    args = (0.5, 1.5, PMP_X0, PMP_XF, [10.0, 12.0])
    out: Dict[str, Any] = {}
    for disc in ("exact", "euler"):
        out[disc] = pmp_fields(core.pmp_plan(o, *args, steps=STEPS, discretization=disc))
        out[disc + "_clamped"] = pmp_fields(core.pmp_plan(o, *args, u_min=1e-4, u_max=2e-3, steps=STEPS,
                                                          discretization=disc))
    out["no_outputs"] = pmp_fields_without_outputs(core.pmp_plan(o, *args, steps=STEPS, keep_trajectory=False,
                                                                 keep_controls=False))
    return out


def pmp_fields_without_outputs(p: core.PmpPlan) -> Dict[str, Any]:
    return {"cost": p.cost, "lambda0": p.lambda0, "trajectory": p.trajectory is None, "controls": p.controls is None}


def api_avoid(o: core.Orbit) -> Dict[str, Any]:
    w = core.avoidance_unit_weight(o)
    args = (0.5, 1.5, PMP_X0, PMP_CROSS, [10.0, 12.0])
    reference = np.repeat(np.array([[[50.0, 0.0, 10.0], [-50.0, 0.0, -10.0]]]), STEPS + 1, axis=0)
    settings = {"fixed": core.Avoidance(80.0, w), "auto": core.Avoidance(80.0, "auto"),
                "fixed_tuned": core.Avoidance(80.0, 10.0 * w, relaxation=0.3, adapt_relaxation=False,
                                              max_iterations=8, tol_rel=1e-4)}
    out: Dict[str, Any] = {}
    for name, av in settings.items():
        p, r = core.pmp_plan_avoid(o, *args, av, u_max=2e-3, steps=STEPS)
        out[name] = {"plan": pmp_fields(p), "report": report_fields(r)}
    p, r = core.pmp_plan_avoid(o, *args, settings["fixed"], steps=STEPS, reference=reference)
    out["reference"] = {"plan": pmp_fields(p), "report": report_fields(r)}
    out["avoider"] = api_avoider(o, w, args)
    return out


def api_avoider(o: core.Orbit, w: float, args) -> Dict[str, Any]:
    """A PmpAvoider: plan, its reference, resampled onto a shorter grid, then a warm start from it."""
    avoider = core.PmpAvoider(o, 80.0, w)
    p, r = avoider.plan(*args, steps=STEPS)
    out: Dict[str, Any] = {"plan": pmp_fields(p), "report": report_fields(r), "reference": avoider.reference(STEPS, 2)}
    theta_new = p.thetas[STEPS // 4]
    avoider.resample(2, 0.5, STEPS, theta_new, 24, 1.5)
    out["resampled"] = avoider.reference(24, 2)
    p2, r2 = avoider.plan(theta_new, 1.5, p.trajectory[STEPS // 4], PMP_CROSS, [10.0, 12.0], steps=24, warm_start=True)
    out["warm"] = {"plan": pmp_fields(p2), "report": report_fields(r2)}
    return out


def api_guidance(o: core.Orbit, avoidance) -> Dict[str, Any]:
    """A guidance object stepped every 150 s across its window (t1 = 1000 s, t2 = 7000 s), then
    replan/command/next_replan_after. The states stay at PMP_X0 for the first half of the window
    (every replan then plans crossing paths, so the avoidance acts) and drift linearly to the
    targets in the second half: any finite states will do, only the C object's response to them
    is recorded."""
    cfg = core.GuidanceConfig(t1=1000.0, t2=7000.0, targets_lvlh_dt=PMP_CROSS, masses=[10.0, 12.0], steps=64,
                              u_min=1e-5, u_max=0.02, avoidance=avoidance)
    g = core.Guidance(o, cfg)
    x0, xf = np.array(PMP_X0), np.array(PMP_CROSS)
    steps: Dict[str, Any] = {}
    for t in np.arange(1000.0, 7000.0, 150.0):
        s = max(0.0, (t - 4000.0) / 3000.0)
        cmd, replanned = g.step(t, (1.0 - s) * x0 + s * xf)
        steps["t=%06.0f" % t] = {"command": cmd, "replanned": replanned, "next_replan": g.next_replan}
    out: Dict[str, Any] = {"steps": steps, "state": guidance_fields(g)}
    g.replan(6500.0, xf)
    out["after_replan"] = {"command_6600": g.command(6600.0), "command_t2": g.command(7000.0),
                           "next_replan_after_5000": g.next_replan_after(5000.0), "state": guidance_fields(g)}
    return out


def section_api() -> Dict[str, Any]:
    gto = core.Orbit(*ORBITS["gto"])
    w = core.avoidance_unit_weight(gto)
    return {
        "constants": api_constants(),
        "orbit": {name: api_orbit(*se) for name, se in ORBITS.items()},
        "th": {name: api_th(core.Orbit(*se)) for name, se in ORBITS.items()},
        "lvlh": {name: api_lvlh(core.Orbit(*se)) for name, se in ORBITS.items()},
        "linsolve_clamp": api_linsolve_clamp(),
        "plan": api_plan(),
        "pmp": api_pmp(gto),
        "avoid": api_avoid(gto),
        "guidance": {"no_avoidance": api_guidance(gto, None),
                     "avoidance_fixed": api_guidance(gto, core.Avoidance(80.0, w)),
                     "avoidance_auto": api_guidance(gto, core.Avoidance(80.0, "auto"))},
    }
