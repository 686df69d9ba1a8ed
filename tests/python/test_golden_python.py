"""The Python golden harness of issue 11: every section of tests/golden/python_golden.py is
recorded again and compared, key by key and bit for bit, with the committed baseline
tests/golden/baseline/python-host.json (tests/golden/README.md). A failure lists the first
keys that differ with the expected and the new value (and their distance in ulps); a missing
baseline is a failure. After a deliberate change, re-baseline with
``.venv/bin/python tests/golden/python_golden.py --update`` and commit the diff.

No tolerance: the record is the bits. The default run compares every section but the
campaign whole, and a campaign of the first 5 runs against the baseline's rows of those runs;
``--runslow`` adds the whole 20-run campaign (rows, summary) on one worker and on two
(times in tests/golden/README.md).
"""

import os
import sys

import pytest

GOLDEN = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "golden")
sys.path.insert(0, GOLDEN)

import golden_cli  # noqa: E402
import golden_record  # noqa: E402
import python_golden  # noqa: E402


@pytest.fixture(scope="module")
def baseline():
    if not os.path.exists(python_golden.BASELINE):
        pytest.fail("no baseline %s: make it with python tests/golden/python_golden.py --update"
                    % python_golden.BASELINE)
    return golden_record.read_baseline(python_golden.BASELINE)


def assert_same(expected, got, old_header):
    diffs = golden_record.compare(expected, got)
    if diffs:
        pytest.fail(golden_record.report(diffs) + "\n" + python_golden.version_note(old_header), pytrace=False)


@pytest.mark.parametrize("section", python_golden.DEFAULT_SECTIONS)
def test_section_equals_baseline(section, baseline):
    header, record = baseline
    assert_same(python_golden.in_section(record, [section]), python_golden.record_section(section), header)


def test_first_campaign_runs_equal_baseline(baseline):
    """A campaign of the first runs: each row equals the baseline 20-run campaign's row."""
    header, record = baseline
    runs = python_golden.QUICK_CAMPAIGN_RUNS
    assert_same(python_golden.campaign_subset(record, runs), python_golden.record_campaign(runs), header)


def test_baseline_has_no_unknown_section(baseline):
    _, record = baseline
    unknown = sorted({k.split("/")[0] for k in record} - set(python_golden.SECTIONS))
    assert not unknown, "baseline sections the generator no longer makes: %s" % unknown


@pytest.mark.slow
@pytest.mark.parametrize("workers", [1, 2])
def test_campaign_equals_baseline(workers, baseline):
    """The 20-run campaign (the baseline's, one worker; and on two dask workers): the same
    rows, summary and configuration."""
    header, record = baseline
    got = python_golden.record_campaign(golden_cli.CAMPAIGN_RUNS, workers=workers)
    assert_same(python_golden.in_section(record, ["campaign"]), got, header)
