"""Monte Carlo dispersion campaigns of the closed loop on dask.distributed (issue 6).

A campaign runs :func:`ffcore.closedloop.run` many times with everything that can be off
dispersed, on a dask.distributed cluster (a :class:`distributed.LocalCluster` of W worker
processes by default, or an existing scheduler), and writes one table row per run and
spacecraft plus a summary (percentiles, probabilities with confidence intervals, worst runs
with what is needed to replay them, figures). docs/campaign.md is the user's guide; this
docstring is the design.

Dispersions (:class:`Dispersions`, the scenario file's ``"dispersions"`` block; defaults in
``DEFAULT_DISPERSIONS`` and docs/campaign.md). Per run and spacecraft:

* initial relative state: a Gaussian offset per axis of the scenario's frame (position [m],
  velocity [m/s]) added to the scenario's ``initial`` state: the truth starts there and the
  guidance sees it in its first measurement;
* navigation error: white Gaussian noise per component and measurement on the states the
  guidance receives (what ``TruthSim.measured_relative_states`` returns), from the run's own
  stream (not the truth's, so that fixing the micrometeoroid seed leaves it dispersed);
* thruster: a magnitude scale factor per axis (1 + N(0, s^2), clipped to 3 sigma) and a
  misalignment (a small rotation, rotation vector N(0, sigma^2 I3) [rad], clipped to 3 sigma
  per component) of the thrust actually applied: the truth receives
  ``(m_nominal / m_true) R diag(scale) u_cmd`` where ``u_cmd`` is the guidance's command;
* spacecraft mass: true mass m_nominal (1 + N(0, s^2)) (clipped to 3 sigma); the truth
  (thrust acceleration, SRP, drag, micrometeoroid delta-v) uses it, the guidance keeps the
  scenario's nominal mass (it does not know the dispersion);
* perturbation seed: the truth's random seed (micrometeoroid arrivals, momenta, directions)
  drawn per run (``perturbation_seed: false`` keeps the scenario's ``truth.seed``);
* replan timing jitter: every replan after the first happens at its scheduled instant plus
  N(0, sigma^2) (clipped to 3 sigma; 3 sigma must stay below 0.45 x the shorter replan
  period, so the order of replans is kept); the jitter does not accumulate (each jittered
  instant is the C schedule's next instant after the previous replan, plus its own draw).

Reproducibility. Every random draw of run ``k`` of a campaign with seed ``S`` comes from
``numpy.random.SeedSequence(S, spawn_key=(k, c))`` -- the c-th child of the k-th child of
``SeedSequence(S).spawn`` -- where c is a fixed stream number per dispersion
(``STREAMS``), so a run depends on (S, k) alone: not on the number of workers, the order
they finish in, which other runs exist, or which other dispersions are on. The runs themselves
are deterministic (brahe and the C core), so a replayed run (:func:`replay`, ``ffcore
campaign --replay K``) reproduces its row bit for bit. Wall-clock figures are kept out of the
table (they are in summary.json).

How dispersions reach the model. ``closedloop.run`` builds its truth and its C guidance
through its ``truth_factory`` and ``guidance_factory`` arguments; a run of a campaign
(:func:`run_one`) passes subclasses of ``ffcore.truth.TruthSim`` and ``ffcore.core.Guidance``
that apply the draws above (nothing module-level is swapped, so no lock and no restoring).
After the run it checks that both subclasses were actually instantiated exactly once and
records the run as an error otherwise, so a dispersion can never be silently dropped
(tests/python/test_campaign.py spies on the base classes' inputs, and simulates a closedloop
that ignores its truth factory).

Nothing lost or doubled. Runs are dask tasks keyed by their index (``ffcore-run-<k>``): a
worker lost mid-run has its tasks rerun by the scheduler. Rows are written as they arrive, in
parts (``parts/part-*.parquet``, each written to a temporary name and renamed), merged into
``runs.parquet`` (or ``runs.csv``) at the end, again by rename, and de-duplicated by run
index. ``--resume`` skips every run already in the output (final table or parts). A run that
raises (any exception, also brahe's ``PanicException``) is a row per spacecraft with
``status = "error"`` and the error text, never dropped. A run lost to the infrastructure
(dask gave up on it) is not written and the campaign says so (exit 1; ``--resume`` redoes it).

Bad input (malformed dispersion block, unreachable scheduler, an output folder holding a
different campaign) raises :class:`CampaignError` before anything is written; the CLI turns
it into one line on stderr and exit status 2.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import time as _time
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _argtypes
from . import scenario as _scn
from ._cmdline import check_writable_dir, preflight, run_handler, scenario_refused
# One run (dispersions, draws, the dispersed closed loop, its rows) is campaign_run.py; its
# names are this module's too (the helpers under their old private names as well).
from .campaign_run import (CLIP_SIGMAS, COLUMNS, DEFAULT_DISPERSIONS, STREAMS, CampaignError,  # noqa: F401
                           CampaignSpec, Dispersions, Draw, check_jitter, dispersed_scenario, draw, load_campaign,
                           parse_dispersions, replay, run_one)
from .campaign_run import (_COLS, _DISP_FIELDS, _clipped_normal, _guidance_class, _rotation,  # noqa: F401
                           _sigma3, _ss, _truth_class)

__all__ = [
    "CampaignError", "Dispersions", "DEFAULT_DISPERSIONS", "Draw", "STREAMS", "CampaignSpec",
    "parse_dispersions", "load_campaign", "draw", "run_one", "replay", "run_campaign",
    "summarize", "read_table", "write_figures", "add_campaign_parser", "campaign_command", "run_campaign_cli",
    "COLUMNS", "TARGET_POSITION_M", "TARGET_VELOCITY_MPS",
]

#: The paper's final accuracy (Dumitriu et al. 2005): 0.1 m and 0.05 mm/s.
TARGET_POSITION_M = 0.1
TARGET_VELOCITY_MPS = 0.05e-3
RUNS_PARQUET = "runs.parquet"
RUNS_CSV = "runs.csv"
PARTS_DIR = "parts"
CONFIG_JSON = "campaign.json"


# =========================================================================== tables
def _schema():
    import pyarrow as pa

    return pa.schema([(c, getattr(pa, t)()) for c, t in COLUMNS])


def _rows_to_table(rows: List[dict]):
    import pyarrow as pa

    rows = sorted(rows, key=lambda r: (r["run"], r["sc_index"]))
    return pa.Table.from_pylist(rows, schema=_schema())


def _atomic(path: Path, write: Callable[[Path], None]) -> None:
    """write(tmp) then rename onto path (same folder): path is complete or absent."""
    tmp = path.with_name(".%s.tmp-%d" % (path.name, os.getpid()))
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _write_table(rows: List[dict], path: Path, csv: bool) -> None:
    import pyarrow.csv as pcsv
    import pyarrow.parquet as pq

    table = _rows_to_table(rows)
    if csv:
        _atomic(path, lambda p: pcsv.write_csv(table, str(p)))
    else:
        _atomic(path, lambda p: pq.write_table(table, str(p)))


def _read_any(path: Path) -> List[dict]:
    import pyarrow.csv as pcsv
    import pyarrow.parquet as pq

    if path.suffix == ".csv":
        opts = pcsv.ConvertOptions(column_types=_schema(), strings_can_be_null=False,
                                   quoted_strings_can_be_null=False)
        t = pcsv.read_csv(str(path), convert_options=opts)
    else:
        t = pq.read_table(str(path))
    return t.to_pylist()


def read_table(out_dir) -> List[dict]:
    """Every row of a campaign output folder (final table and any parts), one per (run,
    spacecraft), sorted by run then spacecraft index."""
    out = Path(out_dir)
    seen: Dict[Tuple[int, int], dict] = {}
    files = [out / RUNS_PARQUET, out / RUNS_CSV] + sorted((out / PARTS_DIR).glob("part-*.parquet"))
    for f in files:
        if f.is_file():
            for r in _read_any(f):
                seen.setdefault((int(r["run"]), int(r["sc_index"])), r)
    return [seen[k] for k in sorted(seen)]


# =========================================================================== statistics
def wilson(k: int, n: int, conf: float = 0.95) -> Tuple[float, float]:
    """Wilson score interval of a binomial proportion k / n."""
    if n == 0:
        return (0.0, 1.0)
    from scipy.stats import norm

    z = float(norm.ppf(0.5 + conf / 2.0))
    p = k / n
    den = 1.0 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    lo = 0.0 if k == 0 else max(0.0, c - h)  # exact ends (round-off would leave 1e-17)
    hi = 1.0 if k == n else min(1.0, c + h)
    return (lo, hi)


def clopper_pearson(k: int, n: int, conf: float = 0.95) -> Tuple[float, float]:
    """Exact (Clopper-Pearson) interval of a binomial proportion k / n."""
    if n == 0:
        return (0.0, 1.0)
    from scipy.stats import beta

    a = 1.0 - conf
    lo = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return (lo, hi)


def _pct(x) -> dict:
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return {"p50": None, "p90": None, "p99": None, "max": None}
    p = np.percentile(x, [50, 90, 99])
    return {"p50": float(p[0]), "p90": float(p[1]), "p99": float(p[2]), "max": float(np.max(x))}


def _low(x) -> dict:
    """Lower tail (closest approach: small is bad): min, p1, p10."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return {"min": None, "p1": None, "p10": None}
    p = np.percentile(x, [1, 10])
    return {"min": float(np.min(x)), "p1": float(p[0]), "p10": float(p[1])}


def _prob(k: int, n: int) -> dict:
    return {"count": int(k), "runs": int(n), "p": (k / n) if n else None,
            "wilson95": list(wilson(k, n)), "clopper_pearson95": list(clopper_pearson(k, n))}


def summarize(rows: List[dict], spec: CampaignSpec, worst: int = 5, replay_cmd: str = "") -> dict:
    """Summary of a campaign table (module docstring; docs/campaign.md "Summary")."""
    sc = spec.scenario
    names = [s.name for s in sc.spacecraft]
    runs: Dict[int, List[dict]] = {}
    for r in rows:
        runs.setdefault(int(r["run"]), []).append(r)
    ok = {k: v for k, v in runs.items() if all(r["status"] == "ok" for r in v)}
    err = {k: v for k, v in runs.items() if k not in ok}
    per_sc = {}
    for i, nm in enumerate(names):
        sel = [r for v in ok.values() for r in v if r["sc_index"] == i]
        per_sc[nm] = {"final_position_error": _pct([r["final_position_error"] for r in sel]),
                      "final_velocity_error": _pct([r["final_velocity_error"] for r in sel]),
                      "delta_v": _pct([r["delta_v"] for r in sel])}
    allsel = [r for v in ok.values() for r in v]
    closest = {k: v[0]["min_distance"] for k, v in ok.items()}
    pos_max = {k: max(r["final_position_error"] for r in v) for k, v in ok.items()}
    vel_max = {k: max(r["final_velocity_error"] for r in v) for k, v in ok.items()}
    dv_tot = {k: sum(r["delta_v"] for r in v) for k, v in ok.items()}
    rho = sc.avoidance.rho_min if sc.avoidance is not None else None
    avoid = (sc.avoidance is not None) if spec.avoidance is None else bool(spec.avoidance)
    n_ok, n_all = len(ok), len(runs)
    miss = sum(1 for k in ok if pos_max[k] > TARGET_POSITION_M or vel_max[k] > TARGET_VELOCITY_MPS)
    miss_pos = sum(1 for k in ok if pos_max[k] > TARGET_POSITION_M)
    miss_vel = sum(1 for k in ok if vel_max[k] > TARGET_VELOCITY_MPS)

    def entry(k, value):
        return {"run": int(k), "value": value, "campaign_seed": int(spec.seed),
                "truth_seed": int(runs[k][0]["truth_seed"]),
                "replay": (replay_cmd + " --replay %d" % k) if replay_cmd else None}

    def top(d, reverse):
        return [entry(k, float(v)) for k, v in sorted(d.items(), key=lambda kv: (kv[1], kv[0]),
                                                      reverse=reverse)[:worst]]

    return {
        "scenario": sc.name, "campaign_seed": int(spec.seed), "runs": n_all, "runs_ok": n_ok,
        "runs_error": len(err), "avoidance": avoid, "dt": spec.dt, "rho_min": rho,
        "targets": {"position_m": TARGET_POSITION_M, "velocity_mps": TARGET_VELOCITY_MPS},
        "dispersions": spec.dispersions.to_dict(),
        "spacecraft": per_sc,
        "all_spacecraft": {"final_position_error": _pct([r["final_position_error"] for r in allsel]),
                           "final_velocity_error": _pct([r["final_velocity_error"] for r in allsel])},
        "closest_approach": _pct(list(closest.values())) | _low(list(closest.values())),
        "delta_v_total": _pct(list(dv_tot.values())),
        "probability": {
            "violate_rho_min": (_prob(sum(1 for v in closest.values() if v < rho), n_ok) if rho else None),
            "miss_target": _prob(miss + len(err), n_all),
            "miss_position": _prob(miss_pos, n_ok),
            "miss_velocity": _prob(miss_vel, n_ok),
        },
        "worst": {
            "final_position_error": top(pos_max, True),
            "final_velocity_error": top(vel_max, True),
            "closest_approach": top(closest, False),
            "delta_v_total": top(dv_tot, True),
            "errors": [dict(entry(k, v[0]["error"])) for k, v in sorted(err.items())][:50],
        },
    }


def format_summary(s: dict) -> str:
    """The summary as text (printed by the CLI, written to summary.txt)."""
    L = ["ffcore campaign: scenario %r, seed %d, %d runs (%d ok, %d error), avoidance %s, dt %g s"
         % (s["scenario"], s["campaign_seed"], s["runs"], s["runs_ok"], s["runs_error"],
            "on" if s["avoidance"] else "off", s["dt"])]

    def fmt(p, unit):
        if p["p50"] is None:
            return "n/a"
        return "p50 %.3e  p90 %.3e  p99 %.3e  max %.3e %s" % (p["p50"], p["p90"], p["p99"], p["max"], unit)

    for nm, d in s["spacecraft"].items():
        L.append("%s final position error  %s" % (nm, fmt(d["final_position_error"], "m")))
        L.append("%s final velocity error  %s" % (nm, fmt(d["final_velocity_error"], "m/s")))
        L.append("%s delta-v               %s" % (nm, fmt(d["delta_v"], "m/s")))
    ca = s["closest_approach"]
    if ca["p50"] is not None:
        L.append("closest approach        min %.2f  p1 %.2f  p10 %.2f  p50 %.2f  p90 %.2f  p99 %.2f  max %.2f m"
                 % (ca["min"], ca["p1"], ca["p10"], ca["p50"], ca["p90"], ca["p99"], ca["max"]))
    for key, label in (("violate_rho_min", "P(closest approach < rho_min = %s m)" % s["rho_min"]),
                       ("miss_target", "P(miss 0.1 m or 0.05 mm/s; errors count as misses)"),
                       ("miss_position", "P(miss 0.1 m)"), ("miss_velocity", "P(miss 0.05 mm/s)")):
        p = s["probability"][key]
        if p is None or p["p"] is None:
            continue
        L.append("%-58s %d/%d = %.4f  95%% CI Wilson [%.4f, %.4f]  Clopper-Pearson [%.4f, %.4f]"
                 % ((label, p["count"], p["runs"], p["p"]) + tuple(p["wilson95"]) + tuple(p["clopper_pearson95"])))
    for key, label in (("final_position_error", "largest final position error [m]"),
                       ("final_velocity_error", "largest final velocity error [m/s]"),
                       ("closest_approach", "smallest closest approach [m]"),
                       ("delta_v_total", "largest total delta-v [m/s]")):
        w = s["worst"][key]
        if w:
            L.append("worst by %s: %s" % (label, ", ".join("run %d (%.4g, truth seed %d)"
                                                            % (e["run"], e["value"], e["truth_seed"]) for e in w)))
    for e in s["worst"]["errors"]:
        L.append("error in run %d: %s" % (e["run"], e["value"]))
    if s["worst"]["closest_approach"] and s["worst"]["closest_approach"][0]["replay"]:
        L.append("replay a run: %s" % s["worst"]["closest_approach"][0]["replay"])
    return "\n".join(L)


def write_figures(rows: List[dict], spec: CampaignSpec, fig_dir) -> List[str]:
    """Histograms of the final errors, CDF of the closest approach, closest approach against
    total delta-v (PNG files in fig_dir, each written atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir = Path(fig_dir)
    fig_dir.mkdir(parents=True, exist_ok=True)
    ok = [r for r in rows if r["status"] == "ok"]
    names = [s.name for s in spec.scenario.spacecraft]
    written = []

    def save(fig, name):
        path = fig_dir / name
        _atomic(path, lambda p: fig.savefig(str(p), dpi=110, format="png"))
        plt.close(fig)
        written.append(str(path))

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, key, thr, unit in ((axes[0], "final_position_error", TARGET_POSITION_M, "m"),
                               (axes[1], "final_velocity_error", TARGET_VELOCITY_MPS, "m/s")):
        vals = [np.array([r[key] for r in ok if r["spacecraft"] == nm]) for nm in names]
        allv = np.concatenate(vals) if vals else np.zeros(0)
        pos = allv[allv > 0]
        if pos.size:
            bins = np.logspace(np.log10(pos.min()) - 0.1, np.log10(max(pos.max(), thr)) + 0.1, 40)
            for nm, v in zip(names, vals):
                ax.hist(v[v > 0], bins=bins, histtype="step", label=nm)
            ax.set_xscale("log")
        ax.axvline(thr, color="k", ls="--", label="target %g %s" % (thr, unit))
        ax.set_xlabel("%s [%s]" % (key.replace("_", " "), unit))
        ax.set_ylabel("runs")
        ax.legend(fontsize=8)
    fig.suptitle("final errors, %d runs" % len({r["run"] for r in ok}))
    fig.tight_layout()
    save(fig, "final_errors_hist.png")

    runs = {}
    for r in ok:
        runs.setdefault(r["run"], []).append(r)
    closest = np.array([v[0]["min_distance"] for v in runs.values()])
    dv = np.array([sum(r["delta_v"] for r in v) for v in runs.values()])
    rho = spec.scenario.avoidance.rho_min if spec.scenario.avoidance is not None else None
    fig, ax = plt.subplots(figsize=(6, 4))
    if closest.size:
        xs = np.sort(closest)
        ax.step(xs, np.arange(1, xs.size + 1) / xs.size, where="post")
    if rho:
        ax.axvline(rho, color="r", ls="--", label="rho_min %g m" % rho)
        ax.legend()
    ax.set_xlabel("closest approach [m]")
    ax.set_ylabel("CDF")
    fig.tight_layout()
    save(fig, "closest_approach_cdf.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.scatter(dv, closest, s=8)
    if rho:
        ax.axhline(rho, color="r", ls="--", label="rho_min %g m" % rho)
        ax.legend()
    ax.set_xlabel("total delta-v of the formation [m/s]")
    ax.set_ylabel("closest approach [m]")
    fig.tight_layout()
    save(fig, "closest_approach_vs_delta_v.png")
    return written


# =========================================================================== the campaign
class _Bar:
    """One-line progress bar on stderr (a line per 10 % when stderr is not a terminal)."""

    def __init__(self, total: int, enabled: bool) -> None:
        self.total, self.enabled, self.t0, self.last = total, enabled, _time.perf_counter(), -1

    def update(self, done: int, errors: int) -> None:
        if not self.enabled or self.total <= 0:
            return
        pct = int(100 * done / self.total)
        tty = sys.stderr.isatty()
        if not tty:
            pct = 10 * (pct // 10)
        if pct == self.last:
            return
        self.last = pct
        el = _time.perf_counter() - self.t0
        rate = done / el if el > 0 else 0.0
        eta = (self.total - done) / rate if rate > 0 else float("nan")
        filled = pct // 4
        sys.stderr.write("%scampaign [%s%s] %d/%d runs %3d%%  %.2f runs/s  ETA %.0f s  errors %d%s"
                         % ("\r" if tty else "", "#" * filled, "." * (25 - filled), done, self.total, pct,
                            rate, eta, errors, "" if tty else "\n"))
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled and sys.stderr.isatty():
            sys.stderr.write("\n")
            sys.stderr.flush()


def _connect(workers: Optional[int], scheduler: Optional[str], timeout: float):
    """(client, cluster or None). Unreachable scheduler -> CampaignError("--scheduler")."""
    import logging

    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout="%gs" % timeout)
        except (OSError, TimeoutError, ValueError) as exc:
            raise CampaignError("--scheduler", "cannot connect to the dask scheduler at %r: %s"
                                % (scheduler, " ".join(str(exc).split()) or type(exc).__name__)) from None
        return client, None
    n = workers or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _rss_mb() -> float:
    """Resident memory of this (worker) process [MB]."""
    import psutil

    return psutil.Process().memory_info().rss / 1e6


def _check_output(out: Path, spec: CampaignSpec, resume: bool, csv: bool) -> List[dict]:
    """Rows already in ``out`` (for --resume); CampaignError on a clash. Writes nothing."""
    if out.exists() and not out.is_dir():
        raise CampaignError("--out", "not a directory: %r" % str(out))
    cfg_path = out / CONFIG_JSON
    existing = read_table(out) if out.is_dir() else []
    has_any = cfg_path.exists() or bool(existing)
    if not has_any:
        return []
    if not resume:
        raise CampaignError("--out", "%r already holds a campaign (%d rows): use --resume to continue it, "
                                     "or another --out" % (str(out), len(existing)))
    if cfg_path.exists():
        try:
            old = json.loads(cfg_path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise CampaignError("--out", "cannot read %s: %s" % (cfg_path, exc)) from None
        if old.get("digest") != spec.digest():
            raise CampaignError("--resume", "%r holds a different campaign (scenario, dispersions, seed, dt or "
                                            "avoidance differ); use another --out" % str(out))
    return existing


class _Collector:
    """The finished runs of one session: rows and timings, and the rows not yet saved, written
    to ``parts/part-NNNNNN.parquet`` every ``every`` rows so that an interrupted campaign keeps
    them (``--resume``)."""

    def __init__(self, parts: Path, every: int) -> None:
        self.parts, self.every = parts, every
        self.part_no = len(list(parts.glob("part-*.parquet")))
        self.rows: List[dict] = []
        self.pending: List[dict] = []
        self.timings: List[dict] = []
        self.lost: List[Tuple[int, str]] = []
        self.seen: set = set()
        self.n_err = 0

    def add(self, k: int, res: dict) -> bool:
        """Record run k's result; False for a run already recorded (dask retried it)."""
        if k in self.seen:
            return False
        self.seen.add(k)
        self.rows.extend(res["rows"])
        self.pending.extend(res["rows"])
        self.timings.append(res["timing"])
        self.n_err += res["rows"][0]["status"] != "ok"
        if len(self.pending) >= self.every:
            self.flush()
        return True

    def flush(self) -> None:
        if self.pending:
            _write_table(self.pending, self.parts / ("part-%06d.parquet" % self.part_no), csv=False)
            self.part_no += 1
            self.pending = []


def _run_futures(client, spec: CampaignSpec, todo: List[int], col: _Collector, bar,
                 on_result: Optional[Callable[[int, Any], None]]) -> None:
    """Submit runs ``todo`` to dask and collect them as they finish."""
    from distributed import as_completed

    from ffcore import campaign as _this  # by module name, also when run as __main__

    futures = [client.submit(_this.run_one, spec, k, key="ffcore-run-%d-%s" % (k, spec.digest()), pure=False)
               for k in todo]
    fut_run = {f.key: k for f, k in zip(futures, todo)}
    for fut in as_completed(futures):
        k = fut_run[fut.key]
        try:
            res = fut.result()
        except Exception as exc:  # the infrastructure gave up (e.g. KilledWorker): not a run error
            col.lost.append((k, "%s: %s" % (type(exc).__name__, exc)))
            continue
        finally:
            fut.release()
        if not col.add(k, res):
            continue
        bar.update(len(col.timings), col.n_err)
        if on_result is not None:
            on_result(len(col.timings), client)
    col.flush()
    bar.close()


def _worker_figures(client) -> Tuple[int, dict]:
    """(number of workers, {worker: resident memory [MB]}) of the cluster."""
    n_workers = len(client.scheduler_info().get("workers", {}))
    try:
        rss = client.run(_rss_mb)
    except Exception:  # noqa: BLE001 -- a figure, not a result
        rss = {}
    return n_workers, rss


def _final_table(out: Path, existing: List[dict], new_rows: List[dict], csv: bool) -> Tuple[List[dict], Path]:
    """The whole table (earlier sessions' rows first, a run once), written as runs.parquet or
    runs.csv (the other removed) with the session's part files deleted; (rows, path)."""
    all_rows = {(int(r["run"]), int(r["sc_index"])): r for r in existing}
    for r in new_rows:
        all_rows.setdefault((int(r["run"]), int(r["sc_index"])), r)
    rows = [all_rows[k] for k in sorted(all_rows)]
    table = out / (RUNS_CSV if csv else RUNS_PARQUET)
    _write_table(rows, table, csv)
    other = out / (RUNS_PARQUET if csv else RUNS_CSV)
    if other.exists():
        other.unlink()
    for p in (out / PARTS_DIR).glob("part-*.parquet"):
        p.unlink()
    with contextlib.suppress(OSError):
        (out / PARTS_DIR).rmdir()
    return rows, table


def _timing_summary(timings: List[dict], wall: float, n_workers: int, rss: dict) -> dict:
    """The summary's "timing" block: this session's throughput and where the runs' time went."""
    return {"runs_this_session": len(timings), "wall_s": wall,
            "runs_per_s": (len(timings) / wall) if wall > 0 else None, "workers": n_workers,
            "run_wall_s_mean": float(np.mean([t["wall_s"] for t in timings])) if timings else None,
            "truth_s": float(sum(t["truth_s"] for t in timings)),
            "guidance_s": float(sum(t["guidance_s"] for t in timings)),
            "run_wall_s_total": float(sum(t["wall_s"] for t in timings)),
            "run_cpu_s_mean": float(np.mean([t["cpu_s"] for t in timings])) if timings else None,
            "worker_rss_mb": sorted(float(v) for v in rss.values())}


def run_campaign(spec: CampaignSpec, runs: int, out_dir, workers: Optional[int] = None,
                 scheduler: Optional[str] = None, resume: bool = False, csv: bool = False,
                 progress: bool = False, figures: bool = True, replay_cmd: str = "",
                 connect_timeout: float = 10.0, part_every: int = 20,
                 on_result: Optional[Callable[[int, Any], None]] = None) -> dict:
    """Run runs 0 .. runs-1 of ``spec`` (those not already in ``out_dir`` with ``resume``) on
    dask and write the output folder (docs/campaign.md "Output"). Returns the summary dict
    with ``"output"`` (paths), ``"timing"`` and ``"lost"`` (runs dask gave up on).

    Raises CampaignError (nothing written) for an output folder holding another campaign, or
    an unreachable scheduler. ``on_result(done, client)`` is called after every finished run
    (tests use it to kill a worker)."""
    out = Path(out_dir)
    existing = _check_output(out, spec, resume, csv)
    done_runs = {int(r["run"]) for r in existing}
    todo = [k for k in range(int(runs)) if k not in done_runs]
    client, cluster = _connect(workers, scheduler, connect_timeout)
    created = not out.exists()
    t0 = _time.perf_counter()
    col: Optional[_Collector] = None
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / PARTS_DIR).mkdir(exist_ok=True)
        cfg = {"digest": spec.digest(), "config": spec.config()}
        _atomic(out / CONFIG_JSON, lambda p: p.write_text(json.dumps(cfg, indent=1) + "\n"))
        col = _Collector(out / PARTS_DIR, part_every * max(1, spec.scenario.n_spacecraft))
        _run_futures(client, spec, todo, col, _Bar(len(todo), progress), on_result)
        wall = _time.perf_counter() - t0
        n_workers, rss = _worker_figures(client)
    except BaseException:
        if created and (col is None or not col.rows):  # nothing to keep: leave no half-made folder
            import shutil

            shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    rows, table = _final_table(out, existing, col.rows, csv)
    summary = summarize(rows, spec, replay_cmd=replay_cmd)
    summary["timing"] = _timing_summary(col.timings, wall, n_workers, rss)
    summary["lost"] = [{"run": k, "error": e} for k, e in col.lost]
    paths = {"table": str(table)}
    if figures and rows:
        paths["figures"] = write_figures(rows, spec, out / "figures")
    summary["output"] = paths
    _atomic(out / "summary.json", lambda p: p.write_text(json.dumps(summary, indent=1, allow_nan=True) + "\n"))
    _atomic(out / "summary.txt", lambda p: p.write_text(format_summary(summary) + "\n"))
    return summary


# =========================================================================== CLI
_positive_int = _argtypes.int_at_least(1)
_nonneg_int = _argtypes.int_at_least(0)
_pos_real = _argtypes.positive_real


def add_campaign_parser(subparsers) -> argparse.ArgumentParser:
    """Add ``campaign`` to the ``ffcore`` subcommands (``subparsers`` from add_subparsers)."""
    p = subparsers.add_parser(
        "campaign", help="Monte Carlo dispersion campaign of the closed loop on dask",
        description="Monte Carlo campaign: runs the closed loop of a scenario --runs times with the "
                    "dispersions of its \"dispersions\" block (docs/campaign.md) on a dask local "
                    "cluster (--workers) or an existing scheduler (--scheduler), writes one row per "
                    "run and spacecraft to DIR/runs.parquet (--csv: runs.csv), DIR/summary.json, "
                    "DIR/summary.txt and DIR/figures/, and prints the summary. --replay K reruns run "
                    "K alone and compares it with its row. Exit status 2 on bad input (nothing "
                    "written), 1 if runs were lost or a replay differs.")
    p.add_argument("--scenario", required=True, metavar="gto|FILE",
                   help="built-in scenario (gto) or a JSON scenario file, optionally with a \"dispersions\" block")
    p.add_argument("--dispersions", metavar="FILE", default=None,
                   help="JSON file with the dispersions block (overrides the scenario file's)")
    p.add_argument("--runs", type=_positive_int, default=None, metavar="N", help="number of runs (0 .. N-1)")
    p.add_argument("--seed", type=_nonneg_int, default=0, metavar="S", help="campaign seed (default 0)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=_positive_int, default=None, metavar="W",
                   help="local cluster of W worker processes (default: the number of CPUs)")
    g.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="address of a running dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--scheduler-timeout", type=_pos_real, default=10.0, metavar="S",
                   help="give up connecting to --scheduler after S seconds (default 10)")
    p.add_argument("--out", default="campaign-out", metavar="DIR", help="output folder (default campaign-out)")
    p.add_argument("--resume", action="store_true", help="skip the runs already in DIR")
    p.add_argument("--csv", action="store_true", help="write runs.csv instead of runs.parquet")
    p.add_argument("--dt", type=_pos_real, default=10.0, metavar="S", help="largest truth step [s] (default 10)")
    p.add_argument("--no-avoidance", action="store_true", help="plan without collision avoidance")
    p.add_argument("--no-figures", action="store_true", help="do not draw the figures")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p.add_argument("--replay", type=_nonneg_int, default=None, metavar="K",
                   help="rerun run K alone (no dask), print its rows as JSON, compare with DIR's table")
    p.add_argument("--plots", metavar="DIR", default=None,
                   help="with --replay: also draw the run's closed-loop figures (as ffcore gc --plots) into DIR")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(handler=campaign_command)
    return p


def campaign_command(args) -> int:
    """The handler of ``ffcore campaign`` (and ``python -m ffcore.campaign``): the output
    folders are checked and the nominal scenario is given to the C guidance object first
    (UsageError: exit 2, nothing written, no cluster started), then :func:`run_campaign_cli`
    runs (its own exit statuses)."""
    from . import core

    if args.replay is None:
        check_writable_dir("--out", args.out)
    if args.plots is not None:
        check_writable_dir("--plots", args.plots)
    try:
        sc, _ = load_campaign(args.scenario, args.dispersions)
    except _scn.ScenarioError:
        sc = None  # reported by run_campaign_cli, with the field
    if sc is not None:
        try:
            preflight(sc, sc.avoidance is not None and not args.no_avoidance)
        except core.FfcoreError as err:
            raise scenario_refused(err) from None
    return int(run_campaign_cli(args))


def _replay_cmd(args) -> str:
    parts = ["ffcore campaign --scenario %s --seed %d" % (args.scenario, args.seed)]
    if args.dispersions:
        parts.append("--dispersions %s" % args.dispersions)
    if args.dt != 10.0:
        parts.append("--dt %r" % args.dt)
    if args.no_avoidance:
        parts.append("--no-avoidance")
    parts.append("--out %s" % args.out)
    return " ".join(parts)


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def run_campaign_cli(args) -> int:
    """Handler of ``ffcore campaign`` (exit status: 0, 1 lost runs / replay mismatch, 2 bad input)."""
    try:
        try:
            sc, disp = load_campaign(args.scenario, args.dispersions)
        except _scn.ScenarioError as err:
            in_disp = str(err.path).startswith("dispersions") or err.path == "(dispersions file)"
            raise CampaignError("--dispersions" if (args.dispersions and in_disp) else "--scenario",
                                str(err)) from None
        spec = CampaignSpec(sc, disp, seed=args.seed, dt=args.dt, avoidance=False if args.no_avoidance else None)
        if args.plots is not None and args.replay is None:
            raise CampaignError("--plots", "only with --replay")
        if args.plots is not None and os.path.exists(args.plots) and not os.path.isdir(args.plots):
            raise CampaignError("--plots", "not a directory: %r" % args.plots)
        if args.replay is not None:
            probe: dict = {}
            rows = run_one(spec, args.replay, probe)["rows"]
            if args.plots is not None and probe.get("result") is not None:
                from .closedloop import write_gc_plots

                os.makedirs(args.plots, exist_ok=True)
                for path in write_gc_plots(args.plots, probe["scenario"], probe["result"],
                                           prefix="run%d" % args.replay):
                    sys.stderr.write("wrote %s\n" % path)
            for r in rows:
                print(json.dumps(r))
            table_rows = [r for r in (read_table(args.out) if Path(args.out).is_dir() else [])
                          if int(r["run"]) == args.replay]
            if not table_rows:
                sys.stderr.write("ffcore campaign: run %d is not in %s: nothing to compare\n" % (args.replay, args.out))
                return 0
            same = len(table_rows) == len(rows) and all(
                _same(a[c], b[c]) for a, b in zip(rows, table_rows) for c in _COLS)
            sys.stderr.write("ffcore campaign: replay of run %d %s its rows in %s (bit for bit when reproduced)\n"
                             % (args.replay, "reproduces" if same else "DIFFERS FROM", args.out))
            return 0 if same else 1
        if args.runs is None:
            raise CampaignError("--runs", "required (unless --replay)")
        workers = args.workers if args.workers or args.scheduler else (os.cpu_count() or 1)
        summary = run_campaign(spec, args.runs, args.out, workers=workers, scheduler=args.scheduler,
                               resume=args.resume, csv=args.csv, progress=not args.no_progress,
                               figures=not args.no_figures, replay_cmd=_replay_cmd(args),
                               connect_timeout=args.scheduler_timeout)
    except CampaignError as err:
        sys.stderr.write("ffcore campaign: error: %s\n" % " ".join(str(err).split()))
        return 2
    if args.json:
        print(json.dumps(summary, allow_nan=True))
    else:
        print(format_summary(summary))
        t = summary["timing"]
        print("%d runs in %.1f s on %d workers: %.3f runs/s; resident memory per worker %s MB; output in %s"
              % (t["runs_this_session"], t["wall_s"], t["workers"], t["runs_per_s"] or 0.0,
                 ", ".join("%.0f" % m for m in t["worker_rss_mb"]) or "?", args.out))
    if summary["lost"]:
        sys.stderr.write("ffcore campaign: %d runs lost to worker failures (%s): run again with --resume\n"
                         % (len(summary["lost"]), ", ".join(str(x["run"]) for x in summary["lost"][:10])))
        return 1
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python -m ffcore.campaign ...`` (same options as ``ffcore campaign``)."""
    parser = argparse.ArgumentParser(prog="ffcore")
    sub = parser.add_subparsers(dest="command", required=True)
    add_campaign_parser(sub)
    args = parser.parse_args(["campaign"] + list(sys.argv[1:] if argv is None else argv))
    return run_handler(args.command, args.handler, args)


if __name__ == "__main__":
    sys.exit(main())
