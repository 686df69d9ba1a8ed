"""Numerical envelope of the energy-optimal planner ff_eo (issue #5, docs/envelope.md).

Sweeps eccentricity, span, start anomaly and state scale, plans each case with the C planner
(``ff_eo_plan`` through the CFFI binding) and measures, per case:

* ``status`` (C status name) and ``cond`` (``FfEoPlan::cond_estimate``, kept on refusal);
* ``dj_ref``: |J - J_ref| / J_ref against the extended-precision (numpy.longdouble) reference
  ``ffcore.reference.plan(..., precision="extended")``;
* ``dr_ref``, ``dv_ref``: max over the samples of |xi_C - xi_ref| (``ff_eo_state`` against the
  reference's longdouble state), positions relative to the trajectory's max |r|, velocities to
  its max |v| (the trajectory scale, sampled);
* ``dj_int``, ``miss_r_int``, ``miss_v_int``: DOP853 (scipy ``solve_ivp``, rtol 3e-14 in the
  eccentric anomaly) of the physical Tschauner-Hempel equations (``reference.th_rhs_physical``)
  flying the C plan's thrust (``ff_eo_thrust``) from xi0 at theta0 to thetaf, with
  dJ/dtheta = |T|^2 / 2 as a seventh state: J against the plan's, and the final state against
  the target xif, relative to the same trajectory scales;
* ``miss``: max of the state against the reference and the integrated final-state miss.

Each FF_OK case is checked (:func:`within_bound`) against :func:`miss_bound`, the bound of
ff_eo.h (FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * cond * eps).

``python -m ffcore.envelope [--quick] [--out DIR] [--jobs N] [--seed S] [--no-plot]
[--no-integrate] [--long-table]`` writes ``envelope.json``, ``envelope.csv`` and (unless
--no-plot) ``envelope.png`` in DIR, prints the table of docs/envelope.md and exits 1 if any
FF_OK case is above the bound, or if a case fails with a status other than the documented
refusals (:data:`REFUSAL_STATUSES`).
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import sys
import time
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import core
from . import reference as ref
from ._errors import STATUS_NAMES
from ._ffcore_cffi import ffi, lib

#: Eccentricities of the sweep (issue #5).
ECCS_FULL = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
#: Spans [rad]: log grid from 0.05 rad to 10 revolutions.
SPANS_FULL = tuple(float(s) for s in np.geomspace(0.05, 20.0 * math.pi, 9))
#: Start true anomalies [rad]: perigee, apogee, and two in between.
STARTS_FULL = (0.0, math.pi, 0.5 * math.pi, 4.0)
#: State scales [m] (velocities scale with the mean motion).
SCALES_FULL = (1.0, 100.0, 1.0e4, 5.0e4)

#: Beyond the issue's grid, to show the refusals: FF_EO_COND_MAX bites near e = 0.99,
#: FF_EO_MAX_ECC refuses 0.995.
ECCS_EXTRA = (0.97, 0.99, 0.995)

ECCS_QUICK = (0.0, 0.5, 0.9, 0.95, 0.99, 0.995)
SPANS_QUICK = (0.05, 1.0, 2.0 * math.pi, 20.0 * math.pi)
STARTS_QUICK = (0.0, math.pi)
SCALES_QUICK = (1.0, 5.0e4)

#: Chief orbit semi-major axis [m] and mu [m^3/s^2] (results are dimensionless in n).
SMA_M = 2.6e7
MU = core.MU_EARTH

#: Statuses a case may end with besides FF_OK: the planner's documented refusals.
REFUSAL_STATUSES = ("FF_ERR_ILL_CONDITIONED", "FF_ERR_ECC_RANGE")

EPS = float(np.finfo(float).eps)


#: Constants of c/include/ffcore/ff_eo.h, from the compiled binding (the build's own values);
#: tests/python/test_envelope.py also checks them against the header's double-build values.
FF_EO_MISS_REL = float(lib.FF_EO_MISS_REL)
FF_EO_MISS_COND_FACTOR = float(lib.FF_EO_MISS_COND_FACTOR)
FF_EO_COND_MAX = float(lib.FF_EO_COND_MAX)
FF_EO_MAX_ECC = float(lib.FF_EO_MAX_ECC)
FF_EO_MIN_SPAN_RAD = float(lib.FF_EO_MIN_SPAN_RAD)


def miss_bound(cond: float) -> float:
    """Documented bound on the miss of an FF_OK plan, relative to the trajectory scale
    (docs/envelope.md): FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * cond * eps."""
    return FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * max(1.0, cond) * EPS


#: C status value -> its name (the compiled library's ff_status_name list).
_STATUS: Dict[int, str] = dict(enumerate(STATUS_NAMES))


def make_cases(quick: bool = False, seed: int = 5) -> List[dict]:
    """The grid (e x span x start x scale), with random state directions from ``seed``."""
    eccs, spans, starts, scales = ((ECCS_QUICK, SPANS_QUICK, STARTS_QUICK, SCALES_QUICK) if quick
                                   else (ECCS_FULL + ECCS_EXTRA, SPANS_FULL, STARTS_FULL, SCALES_FULL))
    rng = np.random.default_rng(seed)
    n = math.sqrt(MU / SMA_M**3)
    out = []
    for e in eccs:
        for span in spans:
            for th0 in starts:
                for s in scales:
                    def rand_state():
                        r = rng.normal(size=3)
                        v = rng.normal(size=3)
                        r *= s * rng.uniform(0.2, 1.0) / np.linalg.norm(r)
                        v *= s * n * rng.uniform(0.2, 1.0) / np.linalg.norm(v)
                        return np.concatenate([r, v])
                    out.append(dict(ecc=float(e), span=float(span), theta0=float(th0), scale=float(s),
                                    xi0=rand_state().tolist(), xif=rand_state().tolist()))
    return out


def _c_plan(orbit: core.Orbit, th0: float, thf: float, xi0, xif):
    cplan = ffi.new("FfEoPlan *")
    work = ffi.new("FfEoWork *")
    x0 = ffi.new("double[6]", list(xi0))
    xf = ffi.new("double[6]", list(xif))
    st = lib.ff_eo_plan(orbit._c, th0, thf, x0, xf, core.DEFAULT_NODES, cplan, work)
    return int(st), cplan


def _integrate(thrust, th_lo: float, th_hi: float, xi0, ecc: float, gamma: float,
               scale_r: float, scale_v: float, jscale: float):
    """DOP853 in E of eq. (1) flying ``thrust(theta) -> (3,)`` from xi0, plus J = 1/2 int T.T
    dtheta as a seventh state; rtol 3e-14, atol 1e-15 of the trajectory scales. Returns
    (xi(thetaf), J, function evaluations)."""
    from scipy.integrate import solve_ivp

    q = math.sqrt(1.0 - ecc * ecc)

    def f(E, y):
        th = min(max(float(ref.ecc_to_true(ecc, E)), th_lo), th_hi)
        t = thrust(th)
        d = ref.th_rhs_physical(th, y[:6], ecc, gamma, t)
        dth = (1.0 + ecc * math.cos(th)) / q
        return np.concatenate([d, [0.5 * float(t @ t)]]) * dth

    e0 = float(ref.true_to_ecc(ecc, th_lo))
    e1 = float(ref.true_to_ecc(ecc, th_hi))
    y0 = np.concatenate([np.asarray(xi0, dtype=float), [0.0]])
    atol = 1e-15 * np.array([scale_r] * 3 + [scale_v] * 3 + [max(jscale, 1e-300)])
    sol = solve_ivp(f, (e0, e1), y0, method="DOP853", rtol=3e-14, atol=atol)
    if not sol.success:
        raise RuntimeError("solve_ivp: %s" % sol.message)
    return sol.y[:6, -1], float(sol.y[6, -1]), int(sol.nfev)


def _c_thrust(plan: core.Plan):
    buf = ffi.new("double[3]")

    def thrust(th):
        st = lib.ff_eo_thrust(plan._c, th, buf)
        if st != 0:
            raise RuntimeError("ff_eo_thrust status %d" % st)
        return np.array([buf[0], buf[1], buf[2]])
    return thrust


def run_case(case: dict, integrate: bool = True) -> dict:
    """Plan one case in C and compare with the extended reference and with integration."""
    e, span, th0 = case["ecc"], case["span"], case["theta0"]
    thf = th0 + span
    xi0, xif = np.array(case["xi0"]), np.array(case["xif"])
    orbit = core.Orbit(SMA_M, e, MU)
    t_start = time.perf_counter()
    st, cplan = _c_plan(orbit, th0, thf, xi0, xif)
    res = dict(case)
    res.update(status=_STATUS.get(st, str(st)), cond=float(cplan.cond_estimate))
    for k in ("dj_ref", "dr_ref", "dv_ref", "dj_int", "miss_r_int", "miss_v_int", "miss_ref",
              "miss_int", "miss_int_floor", "miss", "ok"):
        res[k] = None
    if st != 0:
        res["seconds"] = time.perf_counter() - t_start
        return res
    plan = core.Plan(orbit, cplan)
    # samples: 8 per revolution, at least 17, both ends included
    ns = max(17, int(8 * span / (2 * math.pi)) + 1)
    ths = np.linspace(th0, thf, ns)
    ths[-1] = thf
    xs_c = plan.state(ths)
    rp = ref.plan(SMA_M, e, MU, th0, thf, xi0, xif, precision="extended")
    xs_r = np.asarray(rp.state_ld(np.asarray(ths, dtype=np.longdouble)), dtype=float)
    scale_r = max(np.abs(xs_r[:, :3]).max(), 1e-300)
    scale_v = max(np.abs(xs_r[:, 3:]).max(), 1e-300)
    jr = float(rp.cost_ld)
    res["dj_ref"] = abs(plan.cost - jr) / jr
    res["dr_ref"] = float(np.abs(xs_c[:, :3] - xs_r[:, :3]).max() / scale_r)
    res["dv_ref"] = float(np.abs(xs_c[:, 3:] - xs_r[:, 3:]).max() / scale_v)
    res["scale_r"], res["scale_v"] = float(scale_r), float(scale_v)
    res["miss_ref"] = max(res["dr_ref"], res["dv_ref"])
    res["miss_int_floor"] = None
    bound = miss_bound(res["cond"])
    if integrate:
        gamma = float(ref.orbit_constants(SMA_M, e, MU)["gamma"])
        xf_int, j_int, nfev = _integrate(_c_thrust(plan), th0, thf, xi0, e, gamma, scale_r, scale_v,
                                         plan.cost)
        res["dj_int"] = abs(j_int - plan.cost) / plan.cost
        res["miss_r_int"] = float(np.abs(xf_int[:3] - xif[:3]).max() / scale_r)
        res["miss_v_int"] = float(np.abs(xf_int[3:] - xif[3:]).max() / scale_v)
        res["miss_int"] = max(res["miss_r_int"], res["miss_v_int"])
        res["nfev"] = nfev
        if res["miss_int"] > bound:
            # the integrator's own floor on this case: the same integration flying the
            # reference's (extended-precision) thrust
            def ref_thrust(th):
                return np.asarray(rp.thrust(th), dtype=float)
            xf_ref, _, _ = _integrate(ref_thrust, th0, thf, xi0, e, gamma, scale_r, scale_v, plan.cost)
            res["miss_int_floor"] = float(max(np.abs(xf_ref[:3] - xif[:3]).max() / scale_r,
                                              np.abs(xf_ref[3:] - xif[3:]).max() / scale_v))
    else:
        res["miss_int"] = None
    res["miss"] = res["miss_ref"] if res["miss_int"] is None else max(res["miss_ref"], res["miss_int"])
    res["ok"] = bool(within_bound(res))
    res["seconds"] = time.perf_counter() - t_start
    return res


def within_bound(r: dict) -> bool:
    """An FF_OK case is within the bound when its state against the extended reference is,
    and its DOP853 final-state miss is within the bound plus twice the integrator's own miss
    flying the reference thrust on the same case (only computed when needed)."""
    b = miss_bound(r["cond"])
    if not (r["miss_ref"] <= b):
        return False
    if r.get("miss_int") is None or r["miss_int"] <= b:
        return True
    floor = r.get("miss_int_floor")
    return floor is not None and r["miss_int"] <= b + 2.0 * floor


def check(results: Sequence[dict]) -> List[str]:
    """Violations: FF_OK cases above the bound, failures with an undocumented status."""
    bad = []
    for r in results:
        if r["status"] == "FF_OK":
            if not r["ok"]:
                bad.append("FF_OK above the bound: e=%g span=%g theta0=%g scale=%g miss_ref=%.3g "
                           "miss_int=%s floor=%s cond=%.3g bound=%.3g"
                           % (r["ecc"], r["span"], r["theta0"], r["scale"], r["miss_ref"], r["miss_int"],
                              r["miss_int_floor"], r["cond"], miss_bound(r["cond"])))
        elif r["status"] not in REFUSAL_STATUSES:
            bad.append("undocumented status %s: e=%g span=%g theta0=%g scale=%g"
                       % (r["status"], r["ecc"], r["span"], r["theta0"], r["scale"]))
    return bad


def span_band(span: float) -> str:
    rev = span / (2 * math.pi)
    if span < 0.5:
        return "< 0.5 rad"
    if rev < 1.0:
        return "0.5 rad - 1 rev"
    if rev < 3.0:
        return "1 - 3 rev"
    return "3 - 10 rev"


BANDS = ("< 0.5 rad", "0.5 rad - 1 rev", "1 - 3 rev", "3 - 10 rev")


def summary_table(results: Sequence[dict]) -> str:
    """Markdown: per e and span band, worst cond, worst miss / dJ of FF_OK cases, refusals."""
    lines = ["| e | span band | cases | refused | max cond | max dJ ref | max dJ int | max miss |",
             "|---|---|---|---|---|---|---|---|"]
    eccs = sorted({r["ecc"] for r in results})
    for e in eccs:
        for b in BANDS:
            rs = [r for r in results if r["ecc"] == e and span_band(r["span"]) == b]
            if not rs:
                continue
            ok = [r for r in rs if r["status"] == "FF_OK"]
            def mx(key, rows):
                v = [r[key] for r in rows if r[key] is not None]
                return "%.1e" % max(v) if v else "-"
            lines.append("| %g | %s | %d | %d | %s | %s | %s | %s |" % (
                e, b, len(rs), len(rs) - len(ok), mx("cond", rs), mx("dj_ref", ok), mx("dj_int", ok),
                mx("miss", ok)))
    return "\n".join(lines)


def compact_table(results: Sequence[dict]) -> str:
    """Markdown, one row per e: worst miss of the FF_OK cases per span band (refused/cases
    in brackets when some were refused), worst cond, worst dJ against the reference."""
    head = "| e | " + " | ".join(BANDS) + " | max cond | max dJ/J ref |"
    lines = [head, "|---" * (len(BANDS) + 3) + "|"]
    for e in sorted({r["ecc"] for r in results}):
        cells = []
        for b in BANDS:
            rs = [r for r in results if r["ecc"] == e and span_band(r["span"]) == b]
            ok = [r["miss"] for r in rs if r["status"] == "FF_OK"]
            cell = "%.1e" % max(ok) if ok else "-"
            if len(ok) < len(rs):
                cell += " (%d/%d refused)" % (len(rs) - len(ok), len(rs))
            cells.append(cell)
        ok = [r for r in results if r["ecc"] == e and r["status"] == "FF_OK"]
        cond = "%.1e" % max(r["cond"] for r in ok) if ok else "-"
        dj = "%.1e" % max(r["dj_ref"] for r in ok) if ok else "-"
        lines.append("| %g | %s | %s | %s |" % (e, " | ".join(cells), cond, dj))
    return "\n".join(lines)


def plot(results: Sequence[dict], path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5))
    ok = [r for r in results if r["status"] == "FF_OK"]
    eccs = sorted({r["ecc"] for r in results})
    cmap = plt.get_cmap("viridis")
    for i, e in enumerate(eccs):
        rs = [r for r in ok if r["ecc"] == e]
        if rs:
            ax1.scatter([r["cond"] for r in rs], [max(r["miss"], 1e-17) for r in rs], s=10,
                        color=cmap(i / max(1, len(eccs) - 1)), label="e=%g" % e)
    cs = np.geomspace(1.0, 1e8, 50)
    ax1.plot(cs, [miss_bound(c) for c in cs], "r--", label="bound FF_EO_MISS_REL + 64 cond eps")
    ax1.axvline(FF_EO_COND_MAX, color="k", ls=":", label="FF_EO_COND_MAX")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("cond_estimate")
    ax1.set_ylabel("miss / trajectory scale (vs reference and DOP853)")
    ax1.legend(fontsize=7, ncol=2)
    ax1.set_title("FF_OK plans: error vs condition estimate")
    spans = sorted({r["span"] for r in results})
    grid = np.full((len(eccs), len(spans)), np.nan)
    for i, e in enumerate(eccs):
        for j, s in enumerate(spans):
            rs = [r for r in results if r["ecc"] == e and r["span"] == s]
            if rs:
                grid[i, j] = sum(r["status"] != "FF_OK" for r in rs) / len(rs)
    im = ax2.imshow(grid, origin="lower", aspect="auto", cmap="Reds", vmin=0, vmax=1)
    ax2.set_xticks(range(len(spans)))
    ax2.set_xticklabels(["%.2g" % (s / (2 * math.pi)) for s in spans], rotation=45)
    ax2.set_yticks(range(len(eccs)))
    ax2.set_yticklabels(["%g" % e for e in eccs])
    ax2.set_xlabel("span [rev]")
    ax2.set_ylabel("e")
    ax2.set_title("fraction refused (ILL_CONDITIONED; ECC_RANGE above e = 0.99)")
    fig.colorbar(im, ax=ax2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _worker(args):
    case, integrate = args
    return run_case(case, integrate)


DESCRIPTION = ("Numerical envelope of ff_eo_plan: e x span x start x state scale, against the extended "
               "reference and DOP853 integration (docs/envelope.md). Exit 1 if an FF_OK plan misses "
               "by more than the documented bound or a case ends with an undocumented status.")


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of the sweep (``python -m ffcore.envelope`` and ``ffcore envelope``)."""
    ap.add_argument("--quick", action="store_true", help="the CI grid (96 cases, about 20 s)")
    ap.add_argument("--out", default="envelope", help="output directory (default: envelope)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    ap.add_argument("--seed", type=int, default=5, help="seed of the state directions (default 5)")
    ap.add_argument("--no-plot", action="store_true", help="skip envelope.png")
    ap.add_argument("--no-integrate", action="store_true", help="skip the DOP853 integration (check against the reference only)")
    ap.add_argument("--long-table", action="store_true",
                    help="print one row per e and span band instead of one per e")
    return ap


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = add_arguments(argparse.ArgumentParser(prog="ffcore envelope", description=DESCRIPTION))
    a = ap.parse_args(argv)
    if a.jobs < 1:
        ap.error("--jobs must be >= 1")
    return run(a)


def run(a: argparse.Namespace) -> int:
    """The sweep with parsed options ``a`` (see :func:`add_arguments`); returns the exit status."""
    cases = make_cases(a.quick, a.seed)
    t0 = time.perf_counter()
    todo = [(c, not a.no_integrate) for c in cases]
    if a.jobs > 1:
        import multiprocessing as mp
        with mp.get_context("fork").Pool(a.jobs) as pool:
            results = pool.map(_worker, todo, chunksize=4)
    else:
        results = [_worker(t) for t in todo]
    elapsed = time.perf_counter() - t0
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "envelope.json"), "w") as fh:
        json.dump(dict(cases=results, seconds=elapsed, quick=a.quick, seed=a.seed,
                       miss_rel=FF_EO_MISS_REL,
                       miss_cond_factor=FF_EO_MISS_COND_FACTOR, cond_max=FF_EO_COND_MAX), fh, indent=1)
    keys = ["ecc", "span", "theta0", "scale", "status", "cond", "dj_ref", "dr_ref", "dv_ref", "dj_int",
            "miss_r_int", "miss_v_int", "miss_int_floor", "miss", "ok", "seconds"]
    with open(os.path.join(a.out, "envelope.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        for r in results:
            w.writerow([r.get(k) for k in keys])
    if not a.no_plot:
        plot(results, os.path.join(a.out, "envelope.png"))
    print(summary_table(results) if a.long_table else compact_table(results))
    ok = [r for r in results if r["status"] == "FF_OK"]
    print("%d cases (%d FF_OK, %d refused) in %.1f s; worst FF_OK miss %.2e; bound %.1e"
          % (len(results), len(ok), len(results) - len(ok), elapsed,
             max([r["miss"] for r in ok], default=0.0), miss_bound(1.0)))
    bad = check(results)
    for b in bad:
        print(b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
