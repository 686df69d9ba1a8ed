"""Throughput of Monte Carlo campaigns (issue 6): runs per second of the gto campaign on a local
dask cluster of 1 and of 2 worker processes, the speed-up, resident memory per worker, and the
share of each run's time spent in the C guidance (planner + command look-up,
``core.Guidance.step``) against the truth propagation (brahe, ``TruthSim.propagate``).

    .venv/bin/python benchmarks/bench_campaign.py [--scenario gto|FILE] [--runs1 4] [--runs2 8]
                                                 [--dt 10] [--seed 0]

Each configuration runs a fresh campaign into a temporary folder (default dispersions of the
scenario); the runs/s figure is measured from the submission of the first run to the last
result (cluster start-up excluded, reported separately). "CPU s per run" is the worker
process's CPU time per run (``time.process_time``), which depends much less than the wall
figures on what else the machine runs. Prints the figures; nothing is kept.
Figures depend on the machine and on its load (docs/campaign.md gives the measured ones).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "python"))

from ffcore import campaign as cp  # noqa: E402


def one(spec, runs, workers):
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        s = cp.run_campaign(spec, runs, out, workers=workers, figures=False)
        total = time.perf_counter() - t0
    t = s["timing"]
    return {"workers": workers, "runs": runs, "wall_s": t["wall_s"], "total_s": total,
            "runs_per_s": t["runs_per_s"], "run_s": t["run_wall_s_mean"], "cpu_s": t.get("run_cpu_s_mean"),
            "truth_s": t["truth_s"],
            "guidance_s": t["guidance_s"], "run_total_s": t["run_wall_s_total"], "rss": t["worker_rss_mb"],
            "errors": s["runs_error"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="gto")
    ap.add_argument("--runs1", type=int, default=4, help="runs with 1 worker (default 4)")
    ap.add_argument("--runs2", type=int, default=8, help="runs with 2 workers (default 8)")
    ap.add_argument("--dt", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args(argv)
    sc, disp = cp.load_campaign(a.scenario)
    spec = cp.CampaignSpec(sc, disp, seed=a.seed, dt=a.dt)
    print("bench_campaign: scenario %s, dt %g s, avoidance %s, %d CPUs, load average %s"
          % (sc.name, a.dt, "on" if sc.avoidance is not None else "off", os.cpu_count(),
             " ".join("%.2f" % x for x in os.getloadavg())))
    res = [one(spec, a.runs1, 1), one(spec, a.runs2, 2)]
    print("%8s %6s %10s %10s %12s %14s %12s %16s" % ("workers", "runs", "wall [s]", "runs/s", "s per run",
                                                     "CPU s per run", "start-up [s]", "RSS/worker [MB]"))
    for r in res:
        print("%8d %6d %10.2f %10.3f %12.2f %14.2f %12.2f %16s" % (
            r["workers"], r["runs"], r["wall_s"], r["runs_per_s"], r["run_s"], r["cpu_s"],
            r["total_s"] - r["wall_s"], ", ".join("%.0f" % m for m in r["rss"])))
    print("speed-up 2 workers / 1 worker: %.2f x" % (res[1]["runs_per_s"] / res[0]["runs_per_s"]))
    tot = sum(r["run_total_s"] for r in res)
    tr = sum(r["truth_s"] for r in res)
    gd = sum(r["guidance_s"] for r in res)
    print("time per run: truth propagation (brahe) %.1f %%, C guidance (planner + look-up) %.1f %%, "
          "rest (closed-loop bookkeeping, frames, dispersion wrappers) %.1f %%"
          % (100 * tr / tot, 100 * gd / tot, 100 * (tot - tr - gd) / tot))
    if any(r["errors"] for r in res):
        print("WARNING: %d runs raised" % sum(r["errors"] for r in res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
