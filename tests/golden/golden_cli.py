"""Sections ``cli_*`` and ``campaign`` of the Python golden record: the ``ffcore`` command
(its entry point ``ffcore.cli.main``, run in this process, standard output and error
captured) on the documented examples, and the closed loop behind ``ffcore gc`` through the
public ``ffcore.closedloop.run``.

Standard output that is JSON is recorded parsed (every float through float.hex(): JSON's
shortest repr round-trips exactly); other output line by line. Wall times (``runtime_s``, the
campaign's ``timing``) and output paths are left out; the temporary folder's path is written
``<tmp>`` in messages.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import tempfile
from typing import Any, Dict, List, Optional

#: The README's ``ffcore plan`` example (Cho, Park & Choi 2008, one revolution at e = 0.1).
README_PLAN = ["plan", "--sma", "7.78e6", "--ecc", "0.1", "--theta0", "0", "--thetaf", "6.283185307179586",
               "--initial", "250,0,500,0,-0.539385,0", "--final", "500,0,1000,0,-1.07876,0"]
#: A second plan: the GTO-like orbit, an arc after perigee, explicit nodes and samples.
GTO_PLAN = ["plan", "--sma", "2.66241e7", "--ecc", "0.7304", "--theta0", "0.5", "--thetaf", "2.0",
            "--initial", "250,0,500,0,-0.5,0", "--final", "500,10,1000,0.1,-1,0.02", "--nodes", "128",
            "--samples", "9"]
#: Campaign options of the record (docs/campaign.md; --no-figures: the PNGs are not numbers).
CAMPAIGN = ["campaign", "--scenario", "gto", "--seed", "0", "--workers", "1", "--no-progress", "--no-figures"]
CAMPAIGN_RUNS = 20


def _stdout(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return text.splitlines()


def cli(argv: List[str], tmp: Optional[str] = None, cwd: Optional[str] = None) -> Dict[str, Any]:
    """``ffcore ARGV`` in this process: exit status (or the exception that escaped main),
    stdout (parsed JSON or lines) and stderr lines, ``tmp`` written as ``<tmp>``."""
    from ffcore import cli as ffcli

    out, err = io.StringIO(), io.StringIO()
    here = os.getcwd()
    raised = None
    try:
        if cwd is not None:
            os.chdir(cwd)
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status: Any = ffcli.main(argv)
            except SystemExit as exc:  # argparse
                status = exc.code
            except Exception as exc:  # noqa: BLE001 - a traceback today is recorded as such
                status, raised = None, "%s: %s" % (type(exc).__name__, exc)
    finally:
        os.chdir(here)

    def clean(text: str) -> str:
        return text if tmp is None else text.replace(os.path.realpath(tmp), "<tmp>").replace(tmp, "<tmp>")
    record: Dict[str, Any] = {"exit": status, "stdout": _stdout(clean(out.getvalue())),
                              "stderr": clean(err.getvalue()).splitlines()}
    if raised is not None:
        record["raised"] = clean(raised)
    return record


def _drop(d: Any, *keys: str) -> Any:
    if isinstance(d, dict):
        for k in keys:
            d.pop(k, None)
    return d


# ---------------------------------------------------------------------------
# plan, validate, gc
# ---------------------------------------------------------------------------
def section_cli_plan() -> Dict[str, Any]:
    return {"readme_json": cli(README_PLAN + ["--json"]), "readme_text": cli(README_PLAN),
            "gto_json": cli(GTO_PLAN + ["--json"]), "gto_text": cli(GTO_PLAN)}


def section_cli_validate() -> Dict[str, Any]:
    return {"json": cli(["validate", "--json"])}


def leo_dict() -> dict:
    """A second orbit for ``gc``: low Earth orbit (a = 7000 km, e = 0.02), RSW states, two
    spacecraft whose straight paths cross (the automatic avoidance weight acts), J2 and drag in
    the truth, a small navigation error (so the noise draws are part of the record)."""
    return {"name": "leo", "orbit": {"sma": 7.0e6, "ecc": 0.02, "inc_deg": 51.6, "raan_deg": 30.0, "argp_deg": 45.0},
            "window": {"t1": 600.0, "t2": 3600.0}, "frame": "rsw",
            "spacecraft": [{"name": "A", "mass": 20.0, "initial": [80.0, -300.0, 20.0, 0.0, 0.0, 0.0],
                            "final": [-60.0, 300.0, -20.0, 0.0, 0.13, 0.0]},
                           {"name": "B", "mass": 25.0, "initial": [-80.0, 300.0, -20.0, 0.0, 0.0, 0.0],
                            "final": [60.0, -300.0, 20.0, 0.0, -0.13, 0.0]}],
            "thrust": {"u_min": 1e-6, "u_max": 5e-3}, "avoidance": {"rho_min": 50.0, "weight": "auto"},
            "guidance": {"steps": 300, "replan_every": 300.0, "final_replan_every": 60.0, "final_window": 600.0},
            "truth": {"gravity_degree": 2, "third_body": False, "srp": False, "drag": True, "micrometeoroids": False,
                      "seed": 3},
            "navigation": {"position_sigma": 0.01, "velocity_sigma": 1e-5}}


def one_spacecraft_dict() -> dict:
    """gto's SC1 alone, point-mass truth, 300 steps (valid per docs/scenario.md)."""
    from ffcore import scenario

    d = scenario.gto().to_dict()
    d["spacecraft"] = d["spacecraft"][:1]
    d["guidance"]["steps"] = 300
    d["truth"].update(gravity_degree=0, third_body=False, srp=False, drag=False, micrometeoroids=False)
    return d


def _gc_file(d: dict, tmp: str, extra: List[str]) -> Dict[str, Any]:
    path = os.path.join(tmp, d["name"] + ".json")
    with open(path, "w") as f:
        json.dump(d, f)
    return _gc_record(cli(["gc", "--scenario", path, "--json", "--no-progress"] + extra, tmp))


def _gc_record(rec: Dict[str, Any]) -> Dict[str, Any]:
    _drop(rec["stdout"], "runtime_s")
    return rec


def section_cli_gc() -> Dict[str, Any]:
    with tempfile.TemporaryDirectory(prefix="ffcore-golden-") as tmp:
        return {"gto": _gc_record(cli(["gc", "--scenario", "gto", "--json", "--no-progress"])),
                "gto_no_avoidance_dt60": _gc_record(cli(["gc", "--scenario", "gto", "--json", "--no-progress",
                                                         "--no-avoidance", "--dt", "60"])),
                "leo": _gc_file(leo_dict(), tmp, []),
                "one_spacecraft": _gc_file(one_spacecraft_dict(), tmp, ["--dt", "60"])}


def closed_loop_fields(result) -> Dict[str, Any]:
    """Every documented field of a ClosedLoopResult but the wall time (arrays hashed)."""
    fields = ("names", "time", "states", "commands", "targets", "target_history", "final_position_error",
              "final_velocity_error", "delta_v", "clamped_fraction", "min_distance", "min_distance_pair",
              "min_distance_time", "distances", "pairs", "replans", "replan_times", "guidance", "avoidance", "dt",
              "micrometeoroid_hits", "plan_info", "unconverged_avoidance_replans")
    import numpy as np

    out = {f: getattr(result, f) for f in fields}
    out["replan_times"] = np.array(result.replan_times)
    return out


def section_gc_api() -> Dict[str, Any]:
    """``closedloop.run`` of gto (what ``ffcore gc --scenario gto`` runs), every array kept."""
    from ffcore import closedloop, scenario

    return {"gto": closed_loop_fields(closedloop.run(scenario.gto()))}


# ---------------------------------------------------------------------------
# campaign
# ---------------------------------------------------------------------------
def campaign_record(runs: int, workers: int = 1) -> Dict[str, Any]:
    """``ffcore campaign --scenario gto --runs RUNS --seed 0 --workers W --out DIR``: exit
    status, every row of DIR/runs.parquet (keyed by run and spacecraft, so the rows of a
    shorter campaign are a subset of the longer one's keys), summary.json without its timing
    and paths, and campaign.json."""
    import pyarrow.parquet as pq

    argv = list(CAMPAIGN)
    argv[argv.index("--workers") + 1] = str(workers)
    with tempfile.TemporaryDirectory(prefix="ffcore-golden-") as tmp:
        out_dir = os.path.join(tmp, "out")
        rec = cli(argv + ["--runs", str(runs), "--out", out_dir], tmp)
        rows = pq.read_table(os.path.join(out_dir, "runs.parquet")).to_pylist()
        with open(os.path.join(out_dir, "summary.json")) as f:
            summary = _drop(json.loads(f.read().replace(out_dir, "<out>")), "timing", "output")
        with open(os.path.join(out_dir, "campaign.json")) as f:
            config = json.load(f)
    return {"exit": rec["exit"], "stderr": rec["stderr"],
            "rows": {"run=%03d/%s" % (r["run"], r["spacecraft"]): r for r in rows},
            "summary": summary, "config": config}
