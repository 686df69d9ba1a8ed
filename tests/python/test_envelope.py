"""The numerical envelope of ff_eo (issue #5, docs/envelope.md): the quick sweep as a CI test.

Expected values and tolerances: every FF_OK plan of the quick grid must be within the
documented bound (ff_eo.h: FF_EO_MISS_REL + FF_EO_MISS_COND_FACTOR * cond * eps, relative to
the trajectory scale) against the extended-precision reference (numpy.longdouble,
ffcore.reference) and against DOP853 integration of eq. (1) flying the C thrust (up to twice
the integrator's own miss flying the reference thrust on the same case); every other case must
be refused with FF_ERR_ILL_CONDITIONED or FF_ERR_ECC_RANGE (the documented refusals).
"""
import json
import math
import pathlib
import re

import pytest

from ffcore import envelope as ev

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _header_double(name):
    """Value of a #define in ff_eo.h, the double-precision branch when there are two."""
    text = (ROOT / "c" / "include" / "ffcore" / "ff_eo.h").read_text()
    vals = re.findall(r"#define %s \(([-+0-9.eE]+)\)" % name, text)
    assert vals, name
    return float(vals[-1])  # "#if FF_REAL_IS_FLOAT ... #else <double> #endif": the last one


@pytest.mark.parametrize("name", ["FF_EO_MISS_REL", "FF_EO_MISS_COND_FACTOR", "FF_EO_COND_MAX",
                                  "FF_EO_MAX_ECC", "FF_EO_MIN_SPAN_RAD"])
def test_constants_match_header(name):
    assert getattr(ev, name) == _header_double(name)


def test_grid_covers_the_issue():
    full = ev.make_cases(quick=False)
    eccs = {c["ecc"] for c in full}
    assert {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95} <= eccs
    spans = sorted({c["span"] for c in full})
    assert spans[0] == pytest.approx(0.05) and spans[-1] == pytest.approx(20 * math.pi)
    assert {0.0, math.pi} <= {c["theta0"] for c in full}
    assert min(c["scale"] for c in full) == 1.0 and max(c["scale"] for c in full) == 5e4
    # fixed seed: the same grid twice
    assert ev.make_cases(quick=True) == ev.make_cases(quick=True)


def test_checker_rejects_a_miss_above_the_bound():
    """The check itself can fail: an FF_OK row above the bound, and an undocumented status."""
    row = dict(ecc=0.5, span=1.0, theta0=0.0, scale=1.0, status="FF_OK", cond=10.0,
               miss_ref=2.0 * ev.miss_bound(10.0), miss_int=None, miss_int_floor=None)
    row["ok"] = ev.within_bound(row)
    assert not row["ok"]
    assert len(ev.check([row])) == 1
    bad = dict(row, status="FF_ERR_SINGULAR")
    assert len(ev.check([bad])) == 1
    good = dict(row, miss_ref=0.5 * ev.miss_bound(10.0))
    good["ok"] = ev.within_bound(good)
    assert good["ok"] and ev.check([good]) == []


def test_quick_sweep(tmp_path):
    rc = ev.main(["--quick", "--out", str(tmp_path), "--no-plot"])
    data = json.loads((tmp_path / "envelope.json").read_text())
    cases = data["cases"]
    assert len(cases) == len(ev.make_cases(quick=True))
    for r in cases:
        if r["status"] == "FF_OK":
            assert r["miss_ref"] <= ev.miss_bound(r["cond"]), r
            assert r["cond"] <= ev.FF_EO_COND_MAX, r
            assert r["ok"], r
        else:
            assert r["status"] in ev.REFUSAL_STATUSES, r
            if r["status"] == "FF_ERR_ECC_RANGE":
                assert r["ecc"] > ev.FF_EO_MAX_ECC
    statuses = {r["status"] for r in cases}
    # the grid reaches both refusals (e = 0.995 > FF_EO_MAX_ECC; e = 0.99 near apogee)
    assert {"FF_OK", "FF_ERR_ECC_RANGE", "FF_ERR_ILL_CONDITIONED"} <= statuses
    assert rc == 0
    assert (tmp_path / "envelope.csv").exists()
