"""Sections ``errors_api``, ``errors_python`` and ``errors_cli`` of the Python golden record:
every row of the error tables, with what it raises (class, .code, .status_name, .message,
.detail, .argument, str(err)) or, for the CLI, its exit status, stdout and stderr.

The tables are imported from the test modules that check them (tests/python/test_errors_api.py,
test_errors_cli.py, test_cli.py), never copied: a row added there is a new key here. Rows
written inline in a ``@pytest.mark.parametrize`` are read from the test function's mark.
"""

from __future__ import annotations

import json
import os
import tempfile
from typing import Any, Dict, List, Sequence

import numpy as np

import golden_api
import golden_cli


def _tests():
    """The three test modules (tests/python is on sys.path: python_golden.py puts it there)."""
    import test_cli
    import test_errors_api
    import test_errors_cli
    return test_errors_api, test_errors_cli, test_cli


def parametrized(test_function) -> List[tuple]:
    """The rows of ``test_function``'s ``@pytest.mark.parametrize`` (argvalues, as tuples)."""
    (mark,) = [m for m in test_function.pytestmark if m.name == "parametrize"]
    return [v if isinstance(v, tuple) else (v,) for v in mark.args[1]]


def _returned(value: Any) -> Any:
    """The part of a successful call the record keeps: numbers and arrays in full, objects by
    their documented fields (a PmpPlan), anything else by its type."""
    if isinstance(value, tuple):
        return [_returned(v) for v in value]
    if isinstance(value, (np.ndarray, float, int, bool, str)) or value is None:
        return value
    if type(value).__name__ == "PmpPlan":
        return golden_api.pmp_fields(value)
    return {"type": type(value).__name__}


# ---------------------------------------------------------------------------
# errors_api: docs/errors.md's C table through Python (test_errors_api.ROW_CASES)
# ---------------------------------------------------------------------------
def section_errors_api() -> Dict[str, Any]:
    api, _, _ = _tests()
    out: Dict[str, Any] = {}
    for func, inp, status in api.ROWS:
        case = api.ROW_CASES.get((func, inp))
        if case is not None:
            out["%s: %s" % (func, inp)] = dict(golden_api.outcome(case.run, _returned), table_status=status)
    return out


# ---------------------------------------------------------------------------
# errors_python: what C cannot see (the loops of test_errors_api.py over its API table)
# ---------------------------------------------------------------------------
def _not_reals(api_mod, api, key) -> List[Any]:
    """test_not_a_real_number_is_a_type_error's bad values of ``key``."""
    bads = [b for b in api_mod.NOT_REALS if not (b is None and key in api.optional)]
    if api.is_array(key):
        for bad in (None, "1.0", 1j):
            arr = np.array(api.good[key], dtype=object)
            arr.flat[arr.size - 1] = bad
            bads.append(arr.tolist())
    return bads


def _integers(api, key) -> List[Any]:
    """test_integer_arguments's bad counts of ``key``."""
    return [float(api.good[key]), True, "64"] + ([] if key in api.optional else [None]) + [2 ** 40, -2 ** 40, 2 ** 31]


def section_errors_python() -> Dict[str, Any]:
    m, _, _ = _tests()
    out: Dict[str, Any] = {}
    for name, key in m.REAL_KEYS:
        api = m.API[name]
        for bad in _not_reals(m, api, key):
            out["not_real/%s/%s/%r" % (name, key, bad)] = golden_api.outcome(lambda: api.run({key: bad}), _returned)
    for name, key in m.C_REAL_KEYS:
        api = m.API[name]
        for value, where in m._non_finite_variants(api, key):
            out["non_finite/%s/%s" % (name, where)] = golden_api.outcome(lambda: api.run({key: value}), _returned)
    for name, key in m.INT_KEYS:
        api = m.API[name]
        for bad in _integers(api, key):
            out["integer/%s/%s/%r" % (name, key, bad)] = golden_api.outcome(lambda: api.run({key: bad}), _returned)
    for name, key in m.ARRAY_KEYS:
        api = m.API[name]
        short = np.asarray(api.good[key], dtype=np.float64)[..., :-1]
        out["shape/%s/%s" % (name, key)] = golden_api.outcome(lambda: api.run({key: short}), _returned)
    for name in m.ORBIT_APIS:
        for bad in (None, "orbit"):
            out["orbit_type/%s/%r" % (name, bad)] = golden_api.outcome(lambda: m.API[name].run(orbit=bad), _returned)
    return out


# ---------------------------------------------------------------------------
# errors_cli: the CLI tables of test_cli.py and test_errors_cli.py
# ---------------------------------------------------------------------------
def _scenario_rows(tmp: str, mutations: Sequence[tuple], base: dict) -> Dict[str, Any]:
    """``gc --scenario FILE --json --plots DIR`` on ``base`` mutated by each (id, mutate)."""
    out: Dict[str, Any] = {}
    for i, (row_id, mutate) in enumerate(mutations):
        d = json.loads(json.dumps(base))
        mutate(d)
        path = os.path.join(tmp, "s%02d.json" % i)
        with open(path, "w") as f:
            f.write(json.dumps(d))  # NaN / Infinity as JSON's non-standard literals, as the tests do
        out[row_id] = golden_cli.cli(["gc", "--scenario", path, "--json", "--plots", os.path.join(tmp, "figs")],
                                     tmp)
    return out


def _plan_rows(tc, tec) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for option, value, _ in tc.BAD_ARGUMENTS:
        out["test_cli/plan/%s=%s" % (option, value)] = golden_cli.cli(["plan"] + tc._with(tc.PAPER_ARGS, option, value)
                                                                      + ["--json"])
    for extra, _ in parametrized(tc.test_plan_bad_optional_argument):
        out["test_cli/plan/%s" % " ".join(extra)] = golden_cli.cli(["plan"] + tc.PAPER_ARGS + list(extra))
    for option, value, _ in parametrized(tec.test_plan_c_side_refusals):
        out["c_side/%s=%s" % (option, value)] = golden_cli.cli(tec._with(tec.PLAN, option, value) + ["--json"])
    for (nodes,) in parametrized(tec.test_plan_nodes_beyond_c_int_or_range):
        out["nodes/%s" % nodes] = golden_cli.cli(tec.PLAN + ["--nodes", nodes])
    for (samples,) in parametrized(tec.test_plan_too_many_samples):
        out["samples/%s" % samples] = golden_cli.cli(tec.PLAN + ["--samples", samples])
    return out


def section_errors_cli() -> Dict[str, Any]:
    _, tec, tc = _tests()
    from ffcore import scenario

    with tempfile.TemporaryDirectory(prefix="ffcore-golden-") as tmp:
        out: Dict[str, Any] = {"plan": _plan_rows(tc, tec)}
        out["empty_output_folder"] = {argv[0]: golden_cli.cli(list(argv), tmp, cwd=tmp)
                                      for argv, _ in parametrized(tec.test_empty_output_folder)}
        out["field_errors"] = _scenario_rows(tmp, [(r[0], r[1]) for r in tec.FIELD_ERRORS], tec.cheap_dict())
        out["c_refusals"] = _scenario_rows(tmp, [(r[0], r[1]) for r in tec.C_REFUSALS], tec.cheap_dict())
        out["test_cli_bad_scenario"] = _scenario_rows(
            tmp, [(f, m) for m, f in parametrized(tc.test_gc_bad_scenario)], scenario.gto().to_dict())
        out["campaign_unreadable"] = _campaign_unreadable(tec, tmp)
    return out


def _campaign_unreadable(tec, tmp: str) -> Dict[str, Any]:
    """test_campaign_unreadable_inputs's rows: a folder, a missing file or bad JSON as --scenario
    or --dispersions (refused before any run)."""
    good = os.path.join(tmp, "good.json")
    with open(good, "w") as f:
        f.write(json.dumps(tec.cheap_dict()))
    out: Dict[str, Any] = {}
    for which, what in parametrized(tec.test_campaign_unreadable_inputs):
        bad = os.path.join(tmp, "bad-%s" % what.replace(" ", "-"))
        if what == "folder":
            os.makedirs(bad, exist_ok=True)
        elif what == "not JSON":
            with open(bad, "w") as f:
                f.write("{")
        argv = ["campaign", "--scenario", bad if which == "--scenario" else good, "--runs", "2",
                "--out", os.path.join(tmp, "out"), "--workers", "1", "--no-progress"]
        if which == "--dispersions":
            argv += ["--dispersions", bad]
        out["%s %s" % (which, what)] = golden_cli.cli(argv, tmp)
    return out
