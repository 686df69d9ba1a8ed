"""Benchmark of the energy-optimal planner (issue #2). Prints figures; never fails on speed.

In one run it times, on the paper's case (Cho, Park & Choi 2008, eq. 34):
  - a full plan in C at the default node count, one T(theta) and one xi(theta) in C
    (the C program benchmarks/c/bench_eo, timed with CLOCK_MONOTONIC in C);
  - the same plan through the Python binding (CFFI);
  - the vectorized numpy reference (ffcore.reference.plan);
  - a direct-transcription QP of the same problem solved by OSQP to 1e-6 (what a user
    would otherwise reach for);
and prints medians and the ratios between them. Run with `bash scripts/bench.sh`.
"""
from __future__ import annotations

import argparse
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import ffcore
from ffcore import reference

MU = 3.986004418e14
SMA, ECC = 7.78e6, 0.1
TH0, THF = 0.0, 2.0 * np.pi
XI0 = np.array([250.0, 0.0, 500.0, 0.0, -0.539385, 0.0])
XIF = np.array([500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0])


def median_seconds(fn, repeat: int, number: int) -> float:
    """Median over `repeat` batches of the mean time of `number` calls [s]."""
    samples = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        samples.append((time.perf_counter() - t0) / number)
    return statistics.median(samples)


def run_c_bench(exe: Path) -> dict[str, float]:
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    line = next(l for l in out.splitlines() if l.startswith("bench_eo "))
    return {k: float(v) for k, v in re.findall(r"(\w+)=([-+0-9.eE]+)", line)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--c-bench", type=Path, required=True, help="path of the bench_eo executable")
    ap.add_argument("--repeat", type=int, default=15, help="batches per timing (median taken)")
    ap.add_argument("--qp-steps", type=int, default=200, help="steps of the OSQP transcription")
    args = ap.parse_args(argv)

    c = run_c_bench(args.c_bench)
    orbit = ffcore.Orbit(SMA, ECC, MU)
    t_bind = median_seconds(lambda: ffcore.plan(orbit, TH0, THF, XI0, XIF), args.repeat, 200)
    t_ref = median_seconds(lambda: reference.plan(SMA, ECC, MU, TH0, THF, XI0, XIF),
                           args.repeat, 20)
    p_c = ffcore.plan(orbit, TH0, THF, XI0, XIF)
    p_ref = reference.plan(SMA, ECC, MU, TH0, THF, XI0, XIF)
    rel_j = abs(p_c.cost - p_ref.cost) / p_ref.cost

    t_c = c["plan_median_us"] * 1e-6
    print(f"plan in C (default {int(c['nodes'])} nodes): {c['plan_median_us']:.3f} us"
          f"   |dJ|/J vs fine quadrature {c['rel_dJ']:.1e}")
    print(f"one T(theta) in C:                  {c['thrust_median_us']:.4f} us")
    print(f"one xi(theta) in C:                 {c['state_median_us']:.3f} us")
    print(f"plan through the Python binding:    {t_bind * 1e6:.3f} us")
    print(f"plan by the numpy reference:        {t_ref * 1e6:.1f} us   (|dJ|/J vs C {rel_j:.1e})")
    print(f"ratio numpy reference / C plan:     {t_ref / t_c:.1f}x")
    print(f"ratio binding / C plan:             {t_bind / t_c:.1f}x")
    try:
        qp = reference.qp_transcription(SMA, ECC, MU, TH0, THF, XI0, XIF, args.qp_steps, eps=1e-6)
    except ImportError as exc:
        print(f"OSQP transcription: skipped ({exc})")
    else:
        t_qp = qp["solve_time"] if isinstance(qp, dict) else qp.solve_time
        cost_qp = qp["cost"] if isinstance(qp, dict) else qp.cost
        print(f"OSQP direct transcription ({args.qp_steps} steps, eps 1e-6): {t_qp * 1e3:.2f} ms"
              f"   J_qp/J = {cost_qp / p_c.cost:.6f}   ratio to C plan {t_qp / t_c:.0f}x")
    print(f"targets: C plan <= 5 us: {'met' if c['plan_median_us'] <= 5 else 'NOT met'}; "
          f">= 10x numpy: {'met' if t_ref / t_c >= 10 else 'NOT met'}; "
          f"T(theta) <= 0.2 us: {'met' if c['thrust_median_us'] <= 0.2 else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
