"""The error contract through the command line (issue 5): every bad input of ``ffcore plan``,
``validate``, ``gc`` and ``campaign`` gives ONE line on stderr naming the problem, exit status 2,
no traceback, nothing on stdout and no output file (the output folder is compared before and
after). Also for errors the C core raises during a command (a scenario the C guidance refuses,
an ill-conditioned replan), with the status name in the message.

test_cli.py covers the plan arguments one by one, a --plots that is a file and five scenario
field errors; this file adds every other kind of scenario field error, the C-side refusals,
unwritable output folders and standard output, and failures in the middle of writing. Most
cases run ``cli.main`` in this process (a traceback would fail the test as an uncaught
exception); a few run the installed command as a subprocess, as a user would.

No numerical tolerance is involved: the expected statuses are those of docs/errors.md
(FF_PMP_MIN_MASS_KG = 1e-6 kg, FF_MAX_SPACECRAFT = 8, FF_GUIDANCE_MIN_STEPS = 16,
FF_MAX_SPAN_REV = 20 revolutions).
"""

import errno
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import pytest

from ffcore import cli, closedloop, core, scenario, validation
from ffcore._ffcore_cffi import lib

PLAN = ["plan", "--sma", "7.78e6", "--ecc", "0.1", "--theta0", "0", "--thetaf", repr(2.0 * math.pi),
        "--initial", "250,0,500,0,-0.539385,0", "--final", "500,0,1000,0,-1.07876,0"]
needs_guidance = pytest.mark.skipif(not closedloop.has_c_guidance(), reason="needs the C guidance object")


def snapshot(root):
    """{relative path: (size, mtime_ns)} of every file, (None, None) of every folder under root
    (None if root is absent). Folder mtimes are left out: the writability probe of an output
    folder creates and removes a folder in it, which changes no content."""
    if not os.path.exists(root):
        return None
    out = {}
    for base, dirs, files in os.walk(root):
        for name in dirs + files:
            p = os.path.join(base, name)
            st = os.stat(p)
            out[os.path.relpath(p, root)] = (st.st_size, st.st_mtime_ns) if name in files else (None, None)
    return out


def run_main(capsys, argv):
    """cli.main in this process: (exit status, stdout, stderr)."""
    try:
        rc = cli.main(argv)
    except SystemExit as exc:  # argparse errors
        rc = exc.code
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def assert_refused(rc, out, err, *expected):
    """Exit 2, nothing on stdout, one stderr line (no traceback) containing every ``expected``."""
    assert rc == 2, (rc, out, err)
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    for text in expected:
        assert text in lines[0], (text, lines[0])
    return lines[0]


def cheap_dict():
    """gto with 300 plan steps and point-mass truth (~0.4 s at 600 s steps)."""
    d = scenario.gto().to_dict()
    d["guidance"]["steps"] = 300
    d["truth"].update(gravity_degree=0, third_body=False, srp=False, drag=False, micrometeoroids=False)
    return d


@pytest.fixture
def staging(tmp_path, monkeypatch):
    """Private temp folder for the staging folders, to check that none is left behind."""
    d = tmp_path / "tmp"
    d.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(d))
    return d


# ---------------------------------------------------------------------------
# plan
# ---------------------------------------------------------------------------
def _with(args, option, value):
    out = list(args)
    if option not in out:
        return out + [option, value]
    out[out.index(option) + 1] = value
    return out


@pytest.mark.parametrize("option, value, expected", [
    ("--sma", "1e300", ["--sma", "FF_ERR_SMA_RANGE"]),  # n underflows (docs/errors.md row)
    ("--sma", "1e-300", ["--sma", "FF_ERR_SMA_RANGE"]),  # n overflows
    ("--mu", "inf", ["--mu", "FF_ERR_NOT_FINITE"]),
    ("--thetaf", "1e-7", ["--thetaf", "FF_ERR_SPAN_RANGE"]),  # span < FF_EO_MIN_SPAN_RAD
    ("--theta0", "7e6", ["--theta0", "FF_ERR_OUT_OF_RANGE"]),  # |theta| > FF_MAX_ABS_ANGLE_RAD: checked first
    ("--initial", "1e300,0,0,0,0,0", ["FF_ERR_NOT_FINITE", "overflows"]),  # finite input, result overflows
])
def test_plan_c_side_refusals(capsys, option, value, expected):
    rc, out, err = run_main(capsys, _with(PLAN, option, value) + ["--json"])
    assert_refused(rc, out, err, *expected)


def test_plan_ill_conditioned(capsys):
    """e = 0.99, 1 rad from apogee: ff_eo_plan refuses (cond_estimate ~1.5e7 > FF_EO_COND_MAX)."""
    argv = _with(_with(_with(_with(PLAN, "--sma", "4.29e7"), "--ecc", "0.99"), "--theta0", repr(math.pi)),
                 "--thetaf", repr(math.pi + 1.0))
    rc, out, err = run_main(capsys, argv + ["--json"])
    assert_refused(rc, out, err, "--theta0/--thetaf", "FF_ERR_ILL_CONDITIONED")


@pytest.mark.parametrize("nodes", [str(2 ** 40), "-16", "2049"])
def test_plan_nodes_beyond_c_int_or_range(capsys, nodes):
    rc, out, err = run_main(capsys, PLAN + ["--nodes", nodes])
    assert_refused(rc, out, err, "--nodes", "FF_ERR_NODES_RANGE")


@pytest.mark.parametrize("samples", ["1000000000", str(cli.MAX_SAMPLES + 1)])
def test_plan_too_many_samples(capsys, samples):
    """A sample count that would exhaust memory is refused by the parser, not by the OOM killer."""
    rc, out, err = run_main(capsys, PLAN + ["--samples", samples])
    assert_refused(rc, out, err, "--samples", "at most %d" % cli.MAX_SAMPLES)


@pytest.mark.parametrize("argv, option", [
    (["validate", "--plots", ""], "--plots"),
    (["gc", "--scenario", "gto", "--plots", ""], "--plots"),
    (["campaign", "--scenario", "gto", "--runs", "2", "--out", ""], "--out"),
])
def test_empty_output_folder(tmp_path, capsys, monkeypatch, argv, option):
    """An empty folder name is refused (it would mean the current folder)."""
    monkeypatch.chdir(tmp_path)
    rc, out, err = run_main(capsys, argv)
    assert_refused(rc, out, err, option, "empty path")
    assert os.listdir(tmp_path) == []


def test_plan_unwritable_stdout_subprocess():
    """Standard output on a full device (--json > /dev/full): one line, exit 2, no traceback
    and no 'Exception ignored' from the interpreter's final flush."""
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full on this system")
    with open("/dev/full", "w") as full:
        res = subprocess.run([sys.executable, "-m", "ffcore", *PLAN, "--json"], stdout=full,
                             stderr=subprocess.PIPE, text=True, timeout=120)
    assert res.returncode == 2
    assert res.stderr.splitlines() == ["ffcore plan: error: cannot write standard output: No space left on device"]


class FullStdout:
    """A standard output whose writes fail like a full disk."""

    def write(self, text):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    def flush(self):
        pass


def test_plan_unwritable_stdout(capsys, monkeypatch):
    monkeypatch.setattr(sys, "stdout", FullStdout())
    rc = cli.main(PLAN)
    monkeypatch.undo()
    cap = capsys.readouterr()
    assert_refused(rc, cap.out, cap.err, "cannot write standard output", os.strerror(errno.ENOSPC))


def test_unexpected_c_error_and_os_error_are_exit_2(capsys, monkeypatch):
    """A C status or an OSError that no handler turned into a message still ends as one line,
    exit 2: the status name, or the file and the system's reason."""
    def c_error(args):
        raise core.error_for_status(lib.FF_ERR_SINGULAR, "argument thetaf", "thetaf")
    monkeypatch.setattr(cli, "make_plan", c_error)
    assert_refused(*run_main(capsys, PLAN), "FF_ERR_SINGULAR", core.status_message(lib.FF_ERR_SINGULAR))

    def os_error(args):
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), "/nowhere/table.csv")
    monkeypatch.setattr(cli, "make_plan", os_error)
    assert_refused(*run_main(capsys, PLAN), "/nowhere/table.csv", os.strerror(errno.ENOENT))


# ---------------------------------------------------------------------------
# validate
# ---------------------------------------------------------------------------
@pytest.fixture
def cho_only(monkeypatch):
    """validate with the cho2008 case only (the gto closed loop is test_cli.py's)."""
    (case,) = [c for c in validation.CASES if c.name == "cho2008"]
    monkeypatch.setattr(validation, "CASES", [case])
    return case


def test_validate_plots_under_a_file(tmp_path, capsys, monkeypatch):
    (tmp_path / "afile").write_text("x")
    before = snapshot(tmp_path)
    ran = []
    monkeypatch.setattr(validation, "run_cases", lambda *a, **k: ran.append(1))  # must not be reached
    rc, out, err = run_main(capsys, ["validate", "--plots", str(tmp_path / "afile" / "figs")])
    assert_refused(rc, out, err, "--plots", "is not a directory")
    assert not ran and snapshot(tmp_path) == before


def test_validate_plots_published_only_on_success(tmp_path, capsys, cho_only, staging):
    """Figures go to a staging folder first: an existing --plots folder gets them (its other
    files kept), the printed paths are the final ones, and no staging folder is left."""
    figs = tmp_path / "figs"
    figs.mkdir()
    (figs / "keep.txt").write_text("mine")
    rc, out, err = run_main(capsys, ["validate", "--plots", str(figs), "--json"])
    assert rc == 0, err
    data = json.loads(out)
    paths = data["cases"][0]["plots"]
    assert sorted(os.path.basename(p) for p in paths) == sorted(p for p in os.listdir(figs) if p != "keep.txt")
    assert len(paths) == 3 and all(os.path.dirname(p) == str(figs) for p in paths)
    assert (figs / "keep.txt").read_text() == "mine"
    assert not any(n.endswith(".ffcore-part") for n in os.listdir(figs))
    assert os.listdir(staging) == []


def test_validate_case_raising_while_drawing_writes_nothing(tmp_path, capsys, cho_only, staging, monkeypatch):
    """The third figure fails (as on a full disk): the case is an ERROR (exit 1, validation not
    passed), and none of its figures reaches --plots: the folder is unchanged."""
    from ffcore import plots

    def broken(*a, **k):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(plots, "plot_thrust_difference", broken)
    figs = tmp_path / "figs"
    figs.mkdir()
    (figs / "keep.txt").write_text("mine")
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["validate", "--plots", str(figs)])
    assert rc == 1 and "ERROR" in out and "FAIL" in out
    assert "no figures written" in err and len(err.splitlines()) == 1
    assert snapshot(tmp_path) == before
    assert os.listdir(staging) == []


# ---------------------------------------------------------------------------
# gc: malformed scenarios (each kind of field error not in test_cli.py)
# ---------------------------------------------------------------------------
def _set(path, value):
    def mutate(d):
        node = d
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return mutate


def _del(*path):
    def mutate(d):
        node = d
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return mutate


FIELD_ERRORS = [
    # (id, mutation of the scenario dict, field named in the message)
    ("unknown field", _set(("orbit", "eccentricity"), 0.1), "orbit.eccentricity"),
    ("unknown top-level field", _set(("dispersion",), {}), "dispersion"),
    ("missing required", _del("window"), "window"),
    ("missing nested", _del("orbit", "sma"), "orbit.sma"),
    ("not an object", _set(("orbit",), [1, 2]), "orbit"),
    ("string for a number", _set(("thrust", "u_max"), "0.1"), "thrust.u_max"),
    ("bool for a number", _set(("mu",), True), "mu"),
    ("NaN literal", _set(("window", "t1"), float("nan")), "window.t1"),
    ("Infinity literal", _set(("spacecraft", 0, "mass"), float("inf")), "spacecraft[0].mass"),
    ("element not a number", _set(("spacecraft", 2, "final", 4), None), "spacecraft[2].final[4]"),
    ("float for an integer", _set(("guidance", "steps"), 300.5), "guidance.steps"),
    ("integer below its range", _set(("truth", "gravity_degree"), 1), "truth.gravity_degree"),
    ("bool expected", _set(("truth", "srp"), "yes"), "truth.srp"),
    ("negative sigma", _set(("navigation", "position_sigma"), -1.0), "navigation.position_sigma"),
    ("non-positive mass", _set(("spacecraft", 1, "mass"), 0.0), "spacecraft[1].mass"),
    ("empty name", _set(("spacecraft", 0, "name"), " "), "spacecraft[0].name"),
    ("duplicate name", _set(("spacecraft", 1, "name"), "SC1"), "spacecraft[1].name"),
    ("no spacecraft", _set(("spacecraft",), []), "spacecraft"),
    ("u_min > u_max", _set(("thrust", "u_min"), 1.0), "thrust.u_min"),
    ("negative u_min", _set(("thrust", "u_min"), -1.0), "thrust.u_min"),
    ("t2 <= t1", _set(("window", "t2"), 0.0), "window.t2"),
    ("perigee inside the Earth", _set(("orbit", "ecc"), 0.9), "orbit.ecc"),
    ("sma <= 0", _set(("orbit", "sma"), -1.0), "orbit.sma"),
    ("rho_min beyond the targets", _set(("avoidance", "rho_min"), 1e6), "avoidance.rho_min"),
    ("weight <= 0", _set(("avoidance", "weight"), 0.0), "avoidance.weight"),
    ("final window beyond the span", _set(("guidance", "final_window"), 1e7), "guidance.final_window"),
    ("frame not a choice", _set(("frame",), "eci"), "frame"),
]


@pytest.mark.parametrize("mutate, field", [f[1:] for f in FIELD_ERRORS], ids=[f[0] for f in FIELD_ERRORS])
def test_gc_scenario_field_errors(tmp_path, capsys, mutate, field):
    d = cheap_dict()
    mutate(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))  # NaN / Infinity are written as JSON's non-standard literals
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--json", "--plots", str(tmp_path / "figs")])
    line = assert_refused(rc, out, err, "--scenario")
    assert ("--scenario: %s:" % field) in line, line
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("content, expected", [
    (b'{"name": "x",', "not valid JSON"),
    (b"\xff\xfe\x00{", "is not UTF-8 text"),
    (b"[1, 2, 3]", "(top level)"),
    (None, "cannot read"),  # a folder where a file is expected
])
def test_gc_unreadable_or_malformed_file(tmp_path, capsys, content, expected):
    path = tmp_path / "s.json"
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--plots", str(tmp_path / "figs")])
    assert_refused(rc, out, err, "--scenario", expected)
    assert snapshot(tmp_path) == before


# ---------------------------------------------------------------------------
# gc: scenarios the C core refuses, and C errors during the run
# ---------------------------------------------------------------------------
def _nine(d):
    base = d["spacecraft"][0]
    d["spacecraft"] = [dict(base, name="S%d" % i, final=[100.0 * i, 0, 0, 0, 0, 0]) for i in range(9)]


C_REFUSALS = [
    # (id, mutation, scenario field, status): valid for the loader, refused by ff_guidance_init
    ("mass below FF_PMP_MIN_MASS_KG", _set(("spacecraft", 1, "mass"), 1e-9), "spacecraft[1].mass",
     "FF_ERR_MASS_RANGE"),
    ("more than FF_MAX_SPACECRAFT", _nine, "spacecraft", "FF_ERR_SPACECRAFT_RANGE"),
    ("steps below FF_GUIDANCE_MIN_STEPS", _set(("guidance", "steps"), 8), "guidance.steps", "FF_ERR_STEPS_RANGE"),
    ("span beyond FF_MAX_SPAN_REV", _set(("window", "t2"), 2e9), "window.t2", "FF_ERR_SPAN_RANGE"),
]


@needs_guidance
@pytest.mark.parametrize("mutate, field, status", [c[1:] for c in C_REFUSALS], ids=[c[0] for c in C_REFUSALS])
def test_gc_scenario_refused_by_the_c_core(tmp_path, capsys, mutate, field, status):
    """Refused before the run starts: with the progress bar on, stderr is still one line."""
    d = cheap_dict()
    mutate(d)
    path = tmp_path / "c.json"
    path.write_text(json.dumps(d))
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--json", "--plots", str(tmp_path / "figs")])
    assert_refused(rc, out, err, "--scenario: %s:" % field, status)
    assert snapshot(tmp_path) == before


@needs_guidance
def test_gc_c_error_during_the_run(tmp_path, capsys, monkeypatch, staging):
    """A C status raised in the middle of the closed loop (here an ill-conditioned replan after
    some progress) is exit 2 with the status name; --plots is not created."""
    def failing_run(sc, dt, avoidance, progress):
        sys.stderr.write("\r")  # what a progress bar leaves; the error line must still be one line
        raise core.error_for_status(lib.FF_ERR_ILL_CONDITIONED, "guidance replan at t=20000.0 s")
    monkeypatch.setattr(closedloop, "run", failing_run)
    path = tmp_path / "s.json"
    path.write_text(json.dumps(cheap_dict()))
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--plots", str(tmp_path / "figs")])
    assert_refused(rc, out, err.strip("\r"), "--scenario: during the closed loop:", "FF_ERR_ILL_CONDITIONED",
                   core.status_message(lib.FF_ERR_ILL_CONDITIONED))
    assert snapshot(tmp_path) == before
    assert os.listdir(staging) == []


@needs_guidance
def test_gc_c_error_in_a_real_run(tmp_path, capsys, staging):
    """Not simulated: a navigation error of 1e200 m makes the first replan overflow in the C
    planner (every input finite): FF_ERR_NOT_FINITE raised from the closed loop, with the
    progress bar on, ends as one line, exit 2, nothing written."""
    d = cheap_dict()
    d["navigation"]["position_sigma"] = 1e200
    path = tmp_path / "nav.json"
    path.write_text(json.dumps(d))
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--dt", "600", "--json",
                                     "--plots", str(tmp_path / "figs")])
    assert_refused(rc, out, err, "--scenario: during the closed loop:", "FF_ERR_NOT_FINITE", "the result overflows",
                   "guidance step at t=")
    assert snapshot(tmp_path) == before
    assert os.listdir(staging) == []


@needs_guidance
def test_gc_plots_under_a_file_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    (tmp_path / "afile").write_text("x")
    monkeypatch.setattr(closedloop, "run", lambda *a, **k: pytest.fail("the run must not start"))
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", "gto", "--plots", str(tmp_path / "afile" / "figs")])
    assert_refused(rc, out, err, "--plots", "is not a directory")
    assert snapshot(tmp_path) == before


@needs_guidance
def test_gc_failure_while_copying_figures_leaves_the_folder_unchanged(tmp_path, capsys, monkeypatch, staging):
    """The third figure cannot be copied into --plots (full disk): exit 2 naming --plots, the
    copies already made are removed and the folder holds what it held before."""
    figs = tmp_path / "figs"
    figs.mkdir()
    (figs / "keep.txt").write_text("mine")
    path = tmp_path / "s.json"
    path.write_text(json.dumps(cheap_dict()))
    real_copy, calls = shutil.copyfile, []

    def copyfile(src, dst, **kw):
        calls.append(dst)
        if len(calls) == 3:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), dst)
        return real_copy(src, dst, **kw)
    monkeypatch.setattr(shutil, "copyfile", copyfile)
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--dt", "600", "--no-progress", "--json",
                                     "--plots", str(figs)])
    assert_refused(rc, out, err, "--plots", os.strerror(errno.ENOSPC))
    assert len(calls) == 3
    assert snapshot(tmp_path) == before
    assert os.listdir(staging) == []


@needs_guidance
def test_gc_new_plots_folder_removed_when_copying_fails(tmp_path, capsys, monkeypatch):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(cheap_dict()))

    def copyfile(src, dst, **kw):
        raise OSError(errno.EIO, os.strerror(errno.EIO), dst)
    monkeypatch.setattr(shutil, "copyfile", copyfile)
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["gc", "--scenario", str(path), "--dt", "600", "--no-progress",
                                     "--plots", str(tmp_path / "new" / "figs")])
    assert_refused(rc, out, err, "--plots", os.strerror(errno.EIO))
    assert snapshot(tmp_path) == before  # neither new/ nor new/figs is left


@needs_guidance
def test_gc_unwritable_stdout(tmp_path, capsys, monkeypatch):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(cheap_dict()))
    monkeypatch.setattr(sys, "stdout", FullStdout())
    rc = cli.main(["gc", "--scenario", str(path), "--dt", "600", "--no-progress", "--json"])
    monkeypatch.undo()
    cap = capsys.readouterr()
    assert_refused(rc, cap.out, cap.err, "cannot write standard output")


# ---------------------------------------------------------------------------
# campaign (the campaign's own checks are in test_campaign.py)
# ---------------------------------------------------------------------------
@needs_guidance
def test_campaign_scenario_refused_by_the_c_core_before_any_run(tmp_path, capsys, monkeypatch):
    from ffcore import campaign

    d = cheap_dict()
    d["spacecraft"][1]["mass"] = 1e-9
    path = tmp_path / "c.json"
    path.write_text(json.dumps(d))
    monkeypatch.setattr(campaign, "run_campaign", lambda *a, **k: pytest.fail("no campaign may start"))
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, ["campaign", "--scenario", str(path), "--runs", "2", "--workers", "1",
                                     "--out", str(tmp_path / "out"), "--no-progress"])
    assert_refused(rc, out, err, "--scenario: spacecraft[1].mass:", "FF_ERR_MASS_RANGE")
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize("extra, option", [
    (["--runs", "2", "--out", "{f}/out"], "--out"),
    (["--replay", "0", "--plots", "{f}/figs"], "--plots"),
])
def test_campaign_output_under_a_file(tmp_path, capsys, monkeypatch, extra, option):
    from ffcore import campaign

    (tmp_path / "afile").write_text("x")
    monkeypatch.setattr(campaign, "run_campaign_cli", lambda args: pytest.fail("must be refused first"))
    before = snapshot(tmp_path)
    argv = ["campaign", "--scenario", "gto", "--workers", "1"] + [a.format(f=tmp_path / "afile") for a in extra]
    rc, out, err = run_main(capsys, argv)
    assert_refused(rc, out, err, option, "is not a directory")
    assert snapshot(tmp_path) == before


def test_campaign_bad_out_subprocess(tmp_path):
    """The installed command, as a user runs it: one line, exit 2, nothing created."""
    (tmp_path / "afile").write_text("x")
    res = subprocess.run([sys.executable, "-m", "ffcore", "campaign", "--scenario", "gto", "--runs", "2",
                          "--out", str(tmp_path / "afile" / "out")], capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and res.stdout == ""
    assert len(res.stderr.splitlines()) == 1 and "--out" in res.stderr and "Traceback" not in res.stderr
    assert sorted(os.listdir(tmp_path)) == ["afile"]


@pytest.mark.parametrize("which, what", [("--scenario", "folder"), ("--dispersions", "folder"),
                                         ("--dispersions", "missing"), ("--scenario", "not JSON")])
def test_campaign_unreadable_inputs(tmp_path, capsys, which, what):
    """Unreadable scenario or dispersions files: one line naming the option, exit 2, no --out."""
    good = tmp_path / "s.json"
    good.write_text(json.dumps(cheap_dict()))
    bad = tmp_path / "bad"
    if what == "folder":
        bad.mkdir()
    elif what == "not JSON":
        bad.write_text("{")
    argv = ["campaign", "--scenario", str(bad if which == "--scenario" else good), "--runs", "2",
            "--out", str(tmp_path / "out"), "--workers", "1", "--no-progress"]
    if which == "--dispersions":
        argv += ["--dispersions", str(bad)]
    before = snapshot(tmp_path)
    rc, out, err = run_main(capsys, argv)
    assert_refused(rc, out, err, which, "not valid JSON" if what == "not JSON" else "cannot read")
    assert snapshot(tmp_path) == before
