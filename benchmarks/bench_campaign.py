"""Throughput of Monte Carlo campaigns (issues 6 and 14): runs per second of the gto campaign on a
local dask cluster of 1 and of 2 worker processes, the speed-up, resident memory per worker, the
share of each run's time spent in the C guidance (planner + command look-up,
``core.Guidance.step``) against the truth propagation (brahe, ``TruthSim.propagate``), and, with
``--baseline``, the ratio to another source tree measured in the same session.

    .venv/bin/python benchmarks/bench_campaign.py [--scenario gto|FILE] [--runs1 4] [--runs2 8]
                                                 [--dt 10] [--seed 0]
                                                 [--baseline DIR [--rounds 2]]

Each configuration runs a fresh campaign into a temporary folder (default dispersions of the
scenario), in its own Python process; the runs/s figure is measured from the submission of the
first run to the last result (cluster start-up excluded, reported separately). "CPU s per run"
is the worker process's CPU time per run (``time.process_time``), which depends much less than
the wall figures on what else the machine runs.

``--baseline DIR``: a source tree of the code to compare with (e.g. ``git worktree add DIR
<commit>`` or ``git archive <commit> | tar -x -C DIR``, then ``python
python/ffcore/_build_ffi.py`` in DIR to build its extension). Both trees are measured in
``--rounds`` interleaved rounds (baseline, current, baseline, current, ...), so that both see
the same load; the ratios current / baseline of runs/s (summed over the rounds) and of CPU s
per run are printed. Prints the figures; nothing is kept. Figures depend on the machine and on
its load (docs/campaign.md gives the measured ones).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
CURRENT = os.path.dirname(HERE)


def one(tree, scenario, runs, workers, dt, seed):
    """One campaign of ``runs`` runs on ``workers`` local workers with the code of ``tree``
    (a child process whose ffcore is ``tree``'s): its figures as a dict."""
    env = dict(os.environ, PYTHONPATH=os.path.join(tree, "python"))
    cmd = [sys.executable, os.path.abspath(__file__), "--child", "--scenario", scenario, "--runs1", str(runs),
           "--runs2", str(workers), "--dt", repr(dt), "--seed", str(seed)]
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def child(a):
    """In the child: run the campaign (``--runs1`` runs on ``--runs2`` workers) and print one
    JSON line."""
    from ffcore import campaign as cp

    sc, disp = cp.load_campaign(a.scenario)
    spec = cp.CampaignSpec(sc, disp, seed=a.seed, dt=a.dt)
    runs, workers = a.runs1, a.runs2
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        s = cp.run_campaign(spec, runs, out, workers=workers, figures=False)
        total = time.perf_counter() - t0
    t = s["timing"]
    print(json.dumps({"workers": workers, "runs": runs, "wall_s": t["wall_s"], "total_s": total,
                      "runs_per_s": t["runs_per_s"], "run_s": t["run_wall_s_mean"], "cpu_s": t.get("run_cpu_s_mean"),
                      "truth_s": t["truth_s"], "guidance_s": t["guidance_s"], "run_total_s": t["run_wall_s_total"],
                      "rss": t["worker_rss_mb"], "errors": s["runs_error"], "scenario": sc.name,
                      "avoidance": sc.avoidance is not None, "ffcore": cp.__file__}))


def _line(label, r):
    return "%-10s %8d %6d %10.2f %10.3f %12.2f %14.2f %12.2f %16s" % (
        label, r["workers"], r["runs"], r["wall_s"], r["runs_per_s"], r["run_s"], r["cpu_s"],
        r["total_s"] - r["wall_s"], ", ".join("%.0f" % m for m in r["rss"]))


def _shares(res):
    tot = sum(r["run_total_s"] for r in res)
    tr = sum(r["truth_s"] for r in res)
    gd = sum(r["guidance_s"] for r in res)
    return ("time per run: truth propagation (brahe) %.1f %%, C guidance (planner + look-up) %.1f %%, "
            "rest (closed-loop bookkeeping, frames, dispersion wrappers) %.1f %%"
            % (100 * tr / tot, 100 * gd / tot, 100 * (tot - tr - gd) / tot))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="gto")
    ap.add_argument("--runs1", type=int, default=4, help="runs with 1 worker (default 4)")
    ap.add_argument("--runs2", type=int, default=8, help="runs with 2 workers (default 8)")
    ap.add_argument("--dt", type=float, default=10.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--baseline", metavar="DIR", default=None,
                    help="source tree (extension built) to compare with, measured in interleaved rounds")
    ap.add_argument("--rounds", type=int, default=2, help="interleaved rounds with --baseline (default 2)")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        child(a)
        return 0
    trees = [("current", CURRENT)] if a.baseline is None else [("baseline", os.path.abspath(a.baseline)),
                                                             ("current", CURRENT)]
    rounds = 1 if a.baseline is None else a.rounds
    load0 = os.getloadavg()
    res = {label: [] for label, _ in trees}
    for _ in range(rounds):
        for label, tree in trees:
            for runs, workers in ((a.runs1, 1), (a.runs2, 2)):
                if runs > 0:
                    res[label].append(one(tree, a.scenario, runs, workers, a.dt, a.seed))
    first = res[trees[0][0]][0]
    print("bench_campaign: scenario %s, dt %g s, avoidance %s, %d CPUs, load average %s at the start, %s at the end"
          % (first["scenario"], a.dt, "on" if first["avoidance"] else "off", os.cpu_count(),
             " ".join("%.2f" % x for x in load0), " ".join("%.2f" % x for x in os.getloadavg())))
    for label, tree in trees:
        print("%s: %s" % (label, res[label][0]["ffcore"]))
    print("%-10s %8s %6s %10s %10s %12s %14s %12s %16s" % ("code", "workers", "runs", "wall [s]", "runs/s",
                                                           "s per run", "CPU s per run", "start-up [s]",
                                                           "RSS/worker [MB]"))
    for label, _ in trees:
        for r in res[label]:
            print(_line(label, r))
    for label, _ in trees:
        one_w = [r for r in res[label] if r["workers"] == 1]
        two_w = [r for r in res[label] if r["workers"] == 2]
        if one_w and two_w:
            print("%s: speed-up 2 workers / 1 worker: %.2f x" % (label, _rate(two_w) / _rate(one_w)))
        print("%s: %s" % (label, _shares(res[label])))
    if a.baseline is not None:
        for w in (1, 2):
            new = [r for r in res["current"] if r["workers"] == w]
            old = [r for r in res["baseline"] if r["workers"] == w]
            if new and old:
                print("ratio current / baseline, %d worker%s: runs/s %.2f x, CPU s per run %.2f x"
                      % (w, "s" if w > 1 else "", _rate(new) / _rate(old), _cpu(new) / _cpu(old)))
    errors = sum(r["errors"] for rs in res.values() for r in rs)
    if errors:
        print("WARNING: %d runs raised" % errors)
    return 0


def _rate(rs):
    """Runs per second over several campaigns: total runs / total wall time."""
    return sum(r["runs"] for r in rs) / sum(r["wall_s"] for r in rs)


def _cpu(rs):
    """Mean CPU seconds per run over several campaigns (weighted by runs)."""
    return sum(r["cpu_s"] * r["runs"] for r in rs) / sum(r["runs"] for r in rs)


if __name__ == "__main__":
    sys.exit(main())
