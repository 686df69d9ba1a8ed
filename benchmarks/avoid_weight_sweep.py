"""The gto closed loop against the avoidance weight (docs/scenario.md, "delta0"), and the damped
iteration's convergence on the first replan (docs/scenario.md, "What the figures show").

    .venv/bin/python benchmarks/avoid_weight_sweep.py                 # warm and cold, every weight
    .venv/bin/python benchmarks/avoid_weight_sweep.py --weights 2.155e-11 auto --modes warm
    .venv/bin/python benchmarks/avoid_weight_sweep.py --trace 2.16e-10 --iterations 200

Sweep: for each weight, `closedloop.run` of the built-in gto scenario (C guidance, every
perturbation, truth seed 0, no navigation error, dt 10 s) with the scenario's avoidance weight
replaced, warm-started replans (FfGuidanceConfig.warm_start, the default) and cold ones; prints
the closest approach, the replans reporting converged = 0 (and auto_reached = 0 for "auto"), the
avoidance iterations over all replans and the most in one replan.

Trace: the damped update of ff_pmp_plan_avoid written out in Python around the C planner's
"reference" mode (one plan per call with D evaluated on the given reference) on the gto problem at
t1, with the C defaults (omega 0.5, halved after a non-decreasing residual, x1.25 towards 0.5
after one that at least halved; floor 0.5/1024): residual, omega and active nodes every 5
iterations.
"""
import argparse
import dataclasses

import numpy as np

from ffcore import closedloop, core, scenario

WEIGHTS = (1e-9, 2.16e-10, 4.33e-11, 2.17e-11, 2.155e-11, 2.142e-11, 2.0e-11, 1.3e-11, 4.33e-12,
           3.03e-12, 2.6e-12, 2.16e-12, "auto")


def sweep(weight, warm: bool) -> dict:
    sc = scenario.gto()
    sc = dataclasses.replace(sc, avoidance=dataclasses.replace(sc.avoidance, weight=weight))

    def factory(orbit, config):
        return core.Guidance(orbit, dataclasses.replace(config, warm_start=warm))
    r = closedloop.run(sc, guidance_factory=factory)
    its = [p["iterations"] for p in r.plan_info]
    return {"closest": r.min_distance, "replans": r.replans,
            "unconverged": r.unconverged_avoidance_replans,
            "unreached": sum(1 for p in r.plan_info if p["auto_reached"] is False),
            "iterations": sum(its), "most": max(its)}


def trace(weight: float, iterations: int) -> None:
    sc = scenario.gto()
    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    th1, th2 = sc.theta1, sc.theta2
    a = core.lvlh_dt_to_dtheta(orbit, th1, core.lvlh_xyz_to_paper_order(sc.initial_states("lvlh")))
    b = core.lvlh_dt_to_dtheta(orbit, th2, core.lvlh_xyz_to_paper_order(sc.final_states("lvlh")))
    n, rho = sc.guidance.steps, sc.avoidance.rho_min
    avoider = core.PmpAvoider(orbit, rho, weight)

    def plan_positions(ref=None):
        if ref is None:
            p = core.pmp_plan(orbit, th1, th2, a, b, sc.masses, steps=n, keep_controls=False)
        else:
            p, _ = avoider.plan(th1, th2, a, b, sc.masses, steps=n, reference=ref, keep_controls=False)
        return p.trajectory[:, :, [0, 4, 2]]  # paper order [x, x', z, z', y, y'] -> (x, y, z)

    ref = plan_positions()
    omega1 = omega = 0.5
    res_prev = -1.0
    print("weight %g 1/s^4, n = %d, rho_min %g m, tol %g m" % (weight, n, rho, 1e-3 * rho))
    for it in range(iterations):
        f = plan_positions(ref) - ref
        res = float(np.linalg.norm(f, axis=2).max())
        d12 = np.linalg.norm(ref[:, 0] - ref[:, 1], axis=1)
        if it % 5 == 0 or res <= 1e-3 * rho:
            print("iteration %3d  residual %10.4g m  omega %.4f  active nodes (SC1-SC2) %d"
                  % (it + 1, res, omega, int((d12[1:-1] < rho).sum())))
        if res <= 1e-3 * rho:
            break
        ref = ref + omega * f
        if res_prev >= 0.0 and res >= res_prev:
            omega = max(0.5 * omega, omega1 / 1024.0)
        elif res_prev >= 0.0 and res < 0.5 * res_prev:
            omega = min(1.25 * omega, omega1)
        res_prev = res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--weights", nargs="*", default=None, help="delta0 values [1/s^4] or 'auto'")
    ap.add_argument("--modes", nargs="*", default=["warm", "cold"], choices=["warm", "cold"])
    ap.add_argument("--trace", type=float, default=None, help="trace the first replan at this weight")
    ap.add_argument("--iterations", type=int, default=200, help="iterations of --trace")
    args = ap.parse_args()
    if args.trace is not None:
        trace(args.trace, args.iterations)
        return
    weights = WEIGHTS if args.weights is None else [w if w == "auto" else float(w) for w in args.weights]
    unit = core.avoidance_unit_weight(core.Orbit(scenario.gto().orbit.sma, scenario.gto().orbit.ecc))
    print("| delta0 [1/s^4] | ~Gamma^-8 | mode | closest [m] | unconverged | auto unreached | iterations (most) |")
    for w in weights:
        for mode in args.modes:
            r = sweep(w, mode == "warm")
            print("| %s | %s | %s | %.2f | %d/%d | %s | %d (%d) |" % (
                w, "-" if w == "auto" else "%.0f" % (w / unit), mode, r["closest"], r["unconverged"], r["replans"],
                r["unreached"] if w == "auto" else "-", r["iterations"], r["most"]), flush=True)


if __name__ == "__main__":
    main()
