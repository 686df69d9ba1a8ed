"""Tests of the ffcore command line (run as subprocesses, as a user would)."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import ffcore
from ffcore import closedloop

PAPER_ARGS = ["--sma", "7.78e6", "--ecc", "0.1", "--theta0", "0", "--thetaf", repr(2.0 * math.pi),
              "--initial", "250,0,500,0,-0.539385,0", "--final", "500,0,1000,0,-1.07876,0"]


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "ffcore", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def _with(args, name, value):
    """PAPER_ARGS with option `name` replaced (value None: removed)."""
    out = list(args)
    if name not in out:
        return out + ([name, value] if value is not None else [])
    i = out.index(name)
    if value is None:
        del out[i:i + 2]
    else:
        out[i + 1] = value
    return out


def test_help():
    for args in (["--help"], ["plan", "--help"], ["validate", "--help"], ["gc", "--help"], ["campaign", "--help"],
                 ["envelope", "--help"]):
        res = run(*args)
        assert res.returncode == 0, args
        assert "usage:" in res.stdout
        assert res.stderr == ""
    assert "--thetaf" in run("plan", "--help").stdout
    assert "--plots" in run("validate", "--help").stdout
    assert "Exit status 2 on bad input (nothing written)" in " ".join(run("campaign", "--help").stdout.split())


def test_console_script_entry_point():
    from ffcore import cli
    assert callable(cli.main)
    with pytest.raises(SystemExit) as excinfo:
        cli.main(["--help"])
    assert excinfo.value.code == 0


def test_plan_json_matches_api():
    res = run("plan", *PAPER_ARGS, "--json", "--samples", "7")
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    data = json.loads(res.stdout)  # exactly one JSON object
    assert isinstance(data, dict)
    orbit = ffcore.Orbit(7.78e6, 0.1)
    plan = ffcore.plan(orbit, 0.0, 2.0 * math.pi, [250, 0, 500, 0, -0.539385, 0], [500, 0, 1000, 0, -1.07876, 0])
    assert data["cost"] == plan.cost
    assert data["lambda0"] == plan.lambda0.tolist() and len(data["lambda0"]) == 6
    assert data["delta_v"] == plan.delta_v
    assert data["nodes"] == plan.nodes == ffcore.DEFAULT_NODES
    rows = np.array(data["thrust_samples"])
    assert rows.shape == (7, 4)
    np.testing.assert_array_equal(rows[:, 0], np.linspace(0.0, 2.0 * math.pi, 7))
    assert rows[0, 0] == 0.0 and rows[-1, 0] == 2.0 * math.pi
    np.testing.assert_array_equal(rows[:, 1:], plan.thrust(rows[:, 0]))
    assert data["cost"] == pytest.approx(3.61816e-8, rel=1e-5)


def test_plan_defaults_and_options():
    data = json.loads(run("plan", *PAPER_ARGS, "--json").stdout)
    assert len(data["thrust_samples"]) == 5
    data2 = json.loads(run("plan", *PAPER_ARGS, "--json", "--nodes", "128", "--mu", "3.986004418e14").stdout)
    assert data2["nodes"] == 128
    assert data2["cost"] == pytest.approx(data["cost"], rel=1e-12)
    # negative components with the --opt=value form
    res = run("plan", *_with(PAPER_ARGS, "--initial", None), "--initial=-250,0,-500,0,0.539385,0", "--json")
    assert res.returncode == 0, res.stderr


def test_plan_summary():
    res = run("plan", *PAPER_ARGS)
    assert res.returncode == 0, res.stderr
    assert "cost J" in res.stdout and "3.61816" in res.stdout
    assert "RSW" in res.stdout
    with pytest.raises(json.JSONDecodeError):
        json.loads(res.stdout)


BAD_ARGUMENTS = [
    # (option, bad value or None to drop it, text expected in the message)
    ("--sma", "abc", "--sma"),
    ("--sma", "-7e6", "--sma"),
    ("--sma", "nan", "--sma"),
    ("--sma", None, "--sma"),
    ("--ecc", "1.0", "--ecc"),
    ("--ecc", "1.5", "--ecc"),
    ("--ecc", "-0.1", "--ecc"),
    ("--ecc", "inf", "--ecc"),
    ("--ecc", "x", "--ecc"),
    ("--mu", "0", "--mu"),
    ("--mu", "-1", "--mu"),
    ("--mu", "nan", "--mu"),
    ("--theta0", "7", "--thetaf"),  # thetaf <= theta0: the C side reports FF_ERR_ANGLE_ORDER
    ("--theta0", "nan", "--theta0"),
    ("--theta0", "zero", "--theta0"),
    ("--thetaf", "0", "--thetaf"),
    ("--thetaf", "1000", "--thetaf"),  # longer than FF_MAX_SPAN_REV revolutions
    ("--thetaf", "inf", "--thetaf"),
    ("--thetaf", None, "--thetaf"),
    ("--initial", "1,2,3", "--initial"),
    ("--initial", "1,2,3,4,5,6,7", "--initial"),
    ("--initial", "1,2,3,a,5,6", "--initial"),
    ("--initial", "1,2,3,nan,5,6", "--initial"),
    ("--final", "1,2,3", "--final"),
    ("--final", "1,2,3,4,5,inf", "--final"),
    ("--final", None, "--final"),
]


@pytest.mark.parametrize("option, value, expected", BAD_ARGUMENTS,
                         ids=["%s=%s" % (o, v) for o, v, _ in BAD_ARGUMENTS])
def test_plan_bad_argument(option, value, expected):
    res = run("plan", *_with(PAPER_ARGS, option, value), "--json")
    assert res.returncode == 2, res.stderr
    assert res.stdout == ""
    lines = res.stderr.splitlines()
    assert len(lines) == 1, res.stderr
    assert expected in lines[0]
    assert "Traceback" not in res.stderr


@pytest.mark.parametrize("extra, expected", [
    (["--nodes", "7"], "--nodes"),
    (["--nodes", "0"], "--nodes"),
    (["--nodes", "1000000"], "--nodes"),
    (["--nodes", "8.5"], "--nodes"),
    (["--samples", "1"], "--samples"),
    (["--samples", "two"], "--samples"),
    (["--bogus", "1"], "--bogus"),
])
def test_plan_bad_optional_argument(extra, expected):
    res = run("plan", *PAPER_ARGS, *extra)
    assert res.returncode == 2
    assert res.stdout == ""
    assert len(res.stderr.splitlines()) == 1 and expected in res.stderr


def test_c_error_message_is_the_c_message():
    res = run("plan", *_with(PAPER_ARGS, "--ecc", "1.5"))
    code = int(ffcore.core.lib.FF_ERR_ECC_RANGE)
    assert ffcore.status_message(code) in res.stderr
    assert "FF_ERR_ECC_RANGE" in res.stderr


def test_no_command():
    res = run()
    assert res.returncode == 2 and res.stdout == "" and len(res.stderr.splitlines()) == 1


def test_validate_writes_plots(tmp_path):
    plots = tmp_path / "figs"
    res = run("validate", "--plots", str(plots), cwd=str(tmp_path))
    assert res.returncode == 0, res.stdout + res.stderr
    assert "PASS" in res.stdout
    for quantity in ("J [m^2/s^4]", "lambda~1", "lambda~2", "lambda~3", "lambda~4", "lambda~5", "lambda~6"):
        assert quantity in res.stdout
    pngs = sorted(p.name for p in plots.iterdir())
    # 3 figures of Cho et al.; 4 closed-loop figures of the gto case per run (without
    # avoidance; and with it once the C core has avoidance)
    assert len([p for p in pngs if p.startswith("cho2008_")]) == 3, pngs
    n_runs = 2 if closedloop.has_c_avoidance() else 1
    assert len([p for p in pngs if p.startswith("gto_")]) == 4 * n_runs, pngs
    for name in pngs:
        data = (plots / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000


def test_validate_json():
    res = run("validate", "--json")
    assert res.returncode == 0, res.stdout + res.stderr
    data = json.loads(res.stdout)
    assert data["passed"] is True
    (case,) = [c for c in data["cases"] if c["name"] == "cho2008"]
    checks = {c["quantity"]: c for c in case["checks"]}
    assert checks["J [m^2/s^4]"]["expected"] == 3.61816e-8
    assert checks["lambda~3"]["kind"] == "abs"
    assert all(c["passed"] for c in case["checks"])
    assert len(case["checks"]) >= 15


def test_validate_fails_on_a_failed_check(monkeypatch, capsys):
    """A failing check gives exit status 1 (the checks are not decorative)."""
    from ffcore import cli, validation
    bad = dict(validation.CHO2008, cost=validation.CHO2008["cost"] * 1.001)  # paper J off by 1e-3
    monkeypatch.setattr(validation, "CHO2008", bad)
    assert cli.main(["validate"]) == 1
    out = capsys.readouterr().out
    assert "FAIL" in out


def test_validate_case_that_raises_fails(monkeypatch, capsys):
    from ffcore import cli, validation

    def broken(_plots):
        raise ffcore.EccentricityRangeError(4, "boom")
    monkeypatch.setattr(validation, "CASES", [validation.ValidationCase("broken", "raises", broken)])
    assert cli.main(["validate", "--json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["passed"] is False and "boom" in data["cases"][0]["error"]


def test_validate_plots_not_a_directory(tmp_path):
    """Refused before any case runs (it returns at once) and nothing is written; more cases of
    unwritable output folders in test_errors_cli.py."""
    target = tmp_path / "file.txt"
    target.write_text("x")
    res = run("validate", "--plots", str(target))
    assert res.returncode == 2 and res.stdout == ""
    assert len(res.stderr.splitlines()) == 1 and "--plots" in res.stderr
    assert "not a directory" in res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"] and target.read_text() == "x"


# ---------------------------------------------------------------------------
# validate: the gto closed-loop case
# ---------------------------------------------------------------------------
def test_validate_gto_case(capsys):
    """The gto case reports theta1/theta2 vs the paper (1e-3 deg, errata), the final errors vs
    the paper's 0.1 m / 0.05 mm/s, the unprotected violation of rho_min, and the avoidance
    check (>= 0.85 rho_min), all evaluated: nothing is PENDING now that the C core has
    avoidance and the guidance object."""
    from ffcore import cli
    (case,) = [c for c in cli.CASES if c.name == "gto"]
    res = case.run(None)
    assert res.error is None
    checks = {c.quantity: c for c in res.checks}
    assert checks["theta1 [deg]"].expected == 165.5566 and checks["theta1 [deg]"].passed
    assert checks["theta2 [deg]"].expected == 194.4434 and checks["theta2 [deg]"].passed
    for name in ("SC1", "SC2", "SC3"):
        assert checks["%s final position error [m]" % name].passed
        assert checks["%s final velocity error [m/s]" % name].passed
    assert checks["closest approach, no avoidance [m]"].passed
    avoid = checks["closest approach, avoidance [m]"]
    assert avoid.pending is None and avoid.passed  # evaluated: the C core has avoidance
    assert not res.pending and res.passed
    assert "guidance c" in checks["SC1 final position error [m]"].note
    assert "replans converged" in avoid.note


def test_validate_json_has_nothing_pending():
    res = run("validate", "--json")
    assert res.returncode == 0, res.stdout + res.stderr
    data = json.loads(res.stdout)
    assert data["passed"] is True and data["pending"] == []
    (gto,) = [c for c in data["cases"] if c["name"] == "gto"]
    assert gto["passed"] and gto["pending"] == 0
    assert all(c["passed"] and c["pending"] is None for c in gto["checks"])


# ---------------------------------------------------------------------------
# gc
# ---------------------------------------------------------------------------
def test_gc_json_shape_and_plots(tmp_path):
    """ffcore gc --json: one object with issue 3's fields; --plots writes the 4 figures."""
    plots = tmp_path / "figs"
    res = run("gc", "--scenario", "gto", "--json", "--no-progress", "--plots", str(plots))
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    assert [s["name"] for s in data["spacecraft"]] == ["SC1", "SC2", "SC3"]
    for sc in data["spacecraft"]:
        assert set(sc) == {"name", "final_position_error", "final_velocity_error", "delta_v",
                           "clamped_fraction"}
        assert all(isinstance(sc[k], float) for k in sc if k != "name")
        # the paper's figures (sec. 4), every perturbation on and no navigation error
        assert sc["final_position_error"] < 0.1 and sc["final_velocity_error"] < 0.05e-3
        assert 0.0 <= sc["clamped_fraction"] <= 1.0 and sc["delta_v"] > 0.0
    assert isinstance(data["min_distance"], float)
    assert isinstance(data["min_distance_pair"], list) and len(data["min_distance_pair"]) == 2
    assert isinstance(data["min_distance_time"], float)
    assert data["replans"] == 58  # 32 at 400 s, 26 at 70 s in the last 1800 s (the paper's schedule)
    names = sorted(p.name for p in plots.iterdir())
    assert names == ["gc_fig2_trajectories_xy.png", "gc_fig3_distances.png", "gc_fig4_controls_SC2.png",
                     "gc_final_error_history.png"]
    assert sorted(os.path.basename(p) for p in data["plots"]) == names


def test_gc_summary_and_progress():
    res = run("gc", "--scenario", "gto", "--dt", "60", "--no-avoidance")
    assert res.returncode == 0, res.stderr
    assert "closest approach" in res.stdout and "SC2" in res.stdout and "replans 58" in res.stdout
    assert "100%" in res.stderr  # progress bar on stderr, not on stdout
    assert "%" not in res.stdout


@pytest.mark.parametrize("mutate, field", [
    (lambda d: d["spacecraft"][1].update(initial=[1, 2, 3, 4, 5]), "spacecraft[1].initial"),
    (lambda d: d["orbit"].update(ecc=1.5), "orbit.ecc"),
    (lambda d: d["guidance"].update(discretization="rk4"), "guidance.discretization"),
    (lambda d: d.pop("thrust"), "thrust"),
    (lambda d: d["guidance"].update(steps=10 ** 6), "guidance.steps"),  # left to the C planner
])
def test_gc_bad_scenario(tmp_path, mutate, field):
    """A malformed scenario: exit 2, one stderr line naming the field, nothing on stdout, and
    no output files (the plots directory is not even created)."""
    from ffcore import scenario
    d = scenario.gto().to_dict()
    mutate(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    plots = tmp_path / "figs"
    res = run("gc", "--scenario", str(path), "--json", "--plots", str(plots), "--no-progress")
    assert res.returncode == 2, res.stdout + res.stderr
    assert res.stdout == ""
    assert len(res.stderr.splitlines()) == 1, res.stderr
    assert "--scenario" in res.stderr and field in res.stderr
    assert not plots.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.json"]


def test_gc_bad_arguments(tmp_path):
    for args, name in ((["--scenario", str(tmp_path / "missing.json")], "--scenario"),
                       (["--scenario", "gto", "--dt", "0"], "--dt"),
                       (["--scenario", "gto", "--dt", "x"], "--dt"),
                       (["--scenario", "nope"], "--scenario"),
                       ([], "--scenario")):
        res = run("gc", *args)
        assert res.returncode == 2 and res.stdout == "", args
        assert len(res.stderr.splitlines()) == 1 and name in res.stderr, (args, res.stderr)


def test_envelope_command(tmp_path):
    """`ffcore envelope` is the sweep of ffcore.envelope (docs/envelope.md): --quick writes the
    table files and exits 0 when every FF_OK plan is within the documented bound (the same grid
    as tests/python/test_envelope.py); a bad --jobs or an --out that cannot be a folder is one
    line and exit 2, before any work and with nothing written."""
    out = tmp_path / "env"
    res = run("envelope", "--quick", "--no-plot", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in out.iterdir()) == ["envelope.csv", "envelope.json"]
    assert "96 cases" in res.stdout
    bad = run("envelope", "--quick", "--jobs", "0", "--out", str(tmp_path / "never"))
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "--jobs" in bad.stderr
    blocker = tmp_path / "file"
    blocker.write_text("x")
    bad = run("envelope", "--quick", "--out", str(blocker / "sub"))
    assert bad.returncode == 2 and "--out" in bad.stderr and "Traceback" not in bad.stderr
    assert not (tmp_path / "never").exists() and blocker.read_text() == "x"
