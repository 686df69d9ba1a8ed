"""The Python golden harness of issue 11 ("How to prove nothing moved"), generator and
comparison: ffcore's Python outputs recorded bit for bit, compared with the baseline
tests/golden/baseline/python-host.json (tests/golden/README.md).

    .venv/bin/python tests/golden/python_golden.py            # compare; list every key that moved
    .venv/bin/python tests/golden/python_golden.py --update   # deliberate re-baseline (lists them too)
    .venv/bin/python tests/golden/python_golden.py --sections api,cli_plan

Exit status 0 when the record equals the baseline (or was written), 1 when keys differ, 2 when
there is no baseline. tests/python/test_golden_python.py runs the same comparison, one test per
section, in the default test run.

Sections (each a function returning nested values; golden_record.flatten makes the keys):

* ``api``: the public API (``ffcore.__all__``) over fixed inputs (golden_api.py);
* ``errors_api``, ``errors_python``, ``errors_cli``: every row of the error tables of the tests
  (golden_errors.py);
* ``cli_plan``, ``cli_validate``, ``cli_gc``: ``ffcore plan`` (README example), ``validate``,
  ``gc`` (gto, a low-orbit scenario, one spacecraft), and ``gc_api``: the arrays of
  ``closedloop.run`` on gto (golden_cli.py);
* ``campaign``: the 20-run gto campaign on one worker (rows, summary, configuration);
  ``--campaign-runs 5`` compares a campaign of its first 5 runs with their rows only (what the
  default test run does: the 20 runs cost about 45 s on an idle 2-core host, 100 s on a busy one).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import time
from typing import Any, Callable, Dict, Iterable, List

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BASELINE = os.path.join(HERE, "baseline", "python-host.json")
for _p in (HERE, os.path.join(ROOT, "tests", "python")):  # the section modules; the test tables
    if _p not in sys.path:
        sys.path.insert(0, _p)

import golden_api  # noqa: E402
import golden_cli  # noqa: E402
import golden_errors  # noqa: E402
import golden_record  # noqa: E402

SECTIONS: Dict[str, Callable[[], Dict[str, Any]]] = {
    "api": golden_api.section_api,
    "errors_api": golden_errors.section_errors_api,
    "errors_python": golden_errors.section_errors_python,
    "errors_cli": golden_errors.section_errors_cli,
    "cli_plan": golden_cli.section_cli_plan,
    "cli_validate": golden_cli.section_cli_validate,
    "cli_gc": golden_cli.section_cli_gc,
    "gc_api": golden_cli.section_gc_api,
    "campaign": lambda: golden_cli.campaign_record(golden_cli.CAMPAIGN_RUNS),
}
#: Sections compared whole in the default test run (the 20-run campaign is --runslow's; the
#: default run compares a campaign of its first QUICK_CAMPAIGN_RUNS runs).
DEFAULT_SECTIONS = [n for n in SECTIONS if n != "campaign"]


#: Runs of the short campaign of the default test run (the first runs of the baseline's 20).
QUICK_CAMPAIGN_RUNS = 5


def record_section(name: str) -> Dict[str, Any]:
    """The flat record of one section (keys ``name/...``)."""
    return golden_record.flatten(SECTIONS[name](), name)


def record_campaign(runs: int, workers: int = 1) -> Dict[str, Any]:
    """The ``campaign`` section of a campaign of ``runs`` runs: the whole section for 20 runs,
    else its :func:`campaign_subset`."""
    got = golden_record.flatten(golden_cli.campaign_record(runs, workers), "campaign")
    return got if runs == golden_cli.CAMPAIGN_RUNS else campaign_subset(got, runs)


def campaign_subset(record: Dict[str, Any], runs: int) -> Dict[str, Any]:
    """The keys of ``record``'s campaign that a campaign of its first ``runs`` runs also makes:
    its rows of runs 0 .. runs-1 (a run depends only on the seed and its index), exit status,
    stderr and configuration; not the summary, which is over all runs."""
    def kept(key: str) -> bool:
        parts = key.split("/")
        if parts[1] == "rows":
            return int(parts[2][len("run="):]) < runs
        return parts[1] != "summary"
    return {k: v for k, v in in_section(record, ["campaign"]).items() if kept(k)}


def in_section(record: Dict[str, Any], names: Iterable[str]) -> Dict[str, Any]:
    prefixes = tuple(n + "/" for n in names)
    return {k: v for k, v in record.items() if k.startswith(prefixes)}


def _git(*args: str) -> str:
    try:
        return subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True, text=True,
                              timeout=30).stdout.strip()
    except OSError:
        return ""


def header() -> Dict[str, Any]:
    """Where and with what a record was made: the commit, whether python/ffcore and c/ were
    as committed, and the versions of Python, numpy, brahe and pyarrow."""
    import brahe
    import numpy
    import pyarrow

    return {"commit": _git("rev-parse", "HEAD"), "code_commit": _git("log", "-1", "--format=%H", "--", "python", "c"),
            "code_clean": _git("status", "--porcelain", "--", "python/ffcore", "c") == "",
            "python": platform.python_version(), "numpy": numpy.__version__, "brahe": brahe.__version__,
            "pyarrow": pyarrow.__version__, "machine": platform.machine(),
            "command": "python tests/golden/python_golden.py --update"}


def version_note(old: Dict[str, Any]) -> str:
    """A line naming the library versions that differ from the baseline's header (they may
    explain a difference), or saying they are the same."""
    new = header()
    moved = ["%s %s -> %s" % (k, old.get(k), new[k]) for k in ("python", "numpy", "brahe", "pyarrow", "machine")
             if old.get(k) != new[k]]
    if not moved:
        return "versions as in the baseline's header (%s)" % ", ".join("%s %s" % (k, old.get(k)) for k in
                                                                       ("python", "numpy", "brahe", "pyarrow"))
    return "note: the baseline was made with other versions: " + ", ".join(moved)


def _parse(argv: List[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--update", action="store_true", help="write the record as the new baseline")
    p.add_argument("--baseline", default=BASELINE, help="baseline file (default %(default)s)")
    p.add_argument("--sections", default=",".join(SECTIONS),
                   help="comma-separated sections (default all); with --update only their keys are replaced")
    p.add_argument("--campaign-runs", type=int, default=golden_cli.CAMPAIGN_RUNS, metavar="N",
                   help="compare a campaign of the first N runs only (its rows; default %(default)s: all)")
    p.add_argument("--limit", type=int, default=200, help="differences listed (default %(default)s)")
    return p.parse_args(argv)


def record(names: List[str], campaign_runs: int) -> Dict[str, Any]:
    """The flat record of sections ``names`` (the campaign with ``campaign_runs`` runs), with
    each section's time on stderr."""
    got: Dict[str, Any] = {}
    for name in names:
        t0 = time.perf_counter()
        got.update(record_campaign(campaign_runs) if name == "campaign" else record_section(name))
        sys.stderr.write("%-14s %6.1f s\n" % (name, time.perf_counter() - t0))
    return got


def expected_part(old: Dict[str, Any], names: List[str], campaign_runs: int) -> Dict[str, Any]:
    """The keys of baseline ``old`` that :func:`record` of the same arguments makes."""
    quick = campaign_runs != golden_cli.CAMPAIGN_RUNS
    expected = in_section(old, [n for n in names if not (quick and n == "campaign")])
    if quick and "campaign" in names:
        expected.update(campaign_subset(old, campaign_runs))
    return expected


def main(argv: List[str]) -> int:
    args = _parse(argv)
    names = [n for n in args.sections.split(",") if n]
    unknown = sorted(set(names) - set(SECTIONS))
    if unknown:
        sys.stderr.write("unknown section(s) %s (known: %s)\n" % (", ".join(unknown), ", ".join(SECTIONS)))
        return 2
    if args.update and args.campaign_runs != golden_cli.CAMPAIGN_RUNS:
        sys.stderr.write("--update records the whole %d-run campaign: drop --campaign-runs\n" % golden_cli.CAMPAIGN_RUNS)
        return 2
    got = record(names, args.campaign_runs)
    have = os.path.exists(args.baseline)
    old_header, old = golden_record.read_baseline(args.baseline) if have else ({}, {})
    diffs = golden_record.compare(expected_part(old, names, args.campaign_runs), got)
    if have:
        print(golden_record.report(diffs, args.limit) if diffs else "record equals the baseline (%d keys)" % len(got))
        print(version_note(old_header))
    if args.update:
        kept = {k: v for k, v in old.items() if k not in in_section(old, names)}
        os.makedirs(os.path.dirname(os.path.abspath(args.baseline)), exist_ok=True)
        golden_record.write_baseline(args.baseline, header(), dict(kept, **got))
        print("wrote %s (%d keys)" % (args.baseline, len(kept) + len(got)))
        return 0
    if not have:
        print("no baseline %s: make it with --update" % args.baseline)
        return 2
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
