"""The ``ffcore`` command line (also ``python -m ffcore``).

Subcommands:

* ``plan``: one energy-optimal reconfiguration (Cho, Park & Choi 2008) from the
  command line, as a readable summary or one JSON object (``--json``).
* ``validate``: the validation cases (the paper's worked example and
  independent checks against the numpy/scipy reference, and the closed-loop
  ``gto`` case of Dumitriu, Lima & Udrea 2005), as a table or JSON;
  ``--plots DIR`` writes the paper-like figures.
* ``gc``: the closed-loop guidance of a scenario (built-in ``gto`` or a JSON
  file) against the truth simulation, with a progress bar on stderr; a summary
  or one JSON object (``--json``); ``--plots DIR`` writes the paper's Figs. 2-4
  and the final-error history.
* ``campaign``: Monte Carlo campaigns (:mod:`ffcore.campaign`); here the
  ``--out``/``--plots`` folders are checked and the nominal scenario is given to
  the C guidance object before any run starts.

Exit status: 0 success; 1 a validation check failed (or, for ``campaign``, runs
were lost or a replay differs); 2 a bad argument, with one line on stderr naming
the argument (also for errors the C core reports, such as e >= 1, thetaf <=
theta0 or a scenario the C guidance refuses, with the status name), nothing on
stdout and no output file: figures are drawn into a private staging folder and
copied into ``--plots`` only when the command succeeds, and a ``--plots`` or
``--out`` folder that cannot be created or written is refused before any work.
An unwritable standard output (``--json > /dev/full``, a closed pipe) is also
exit 2 with one line on stderr. docs/errors.md ("Through Python and the CLI")
lists the cases; tests/python/test_errors_cli.py checks them.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from ffcore import _argtypes

MU_EARTH_M3S2 = 3.986004418e14  # same value as FF_MU_EARTH_M3S2 (checked in the tests)
DEFAULT_SAMPLES = 5
MAX_SAMPLES = 100000  # thrust samples of ``plan`` (one C call and one output line each)


class UsageError(Exception):
    """A bad command-line argument: exit status 2 with a one-line message naming it
    (``argument`` None: a problem of no single argument, e.g. standard output)."""

    def __init__(self, argument: Optional[str], message: str) -> None:
        super().__init__(message if argument is None else "argument %s: %s" % (argument, message))
        self.argument = argument


# ---------------------------------------------------------------------------
# Output: nothing half-written
# ---------------------------------------------------------------------------
def check_writable_dir(option: str, path: str) -> None:
    """UsageError unless folder ``path`` exists or can be created, and can be written: checked
    with a probe folder made and removed in it (or in its nearest existing ancestor), so the
    folder's contents are unchanged."""
    if not path:
        raise UsageError(option, "empty path")
    full = os.path.abspath(path)
    if os.path.exists(full) and not os.path.isdir(full):
        raise UsageError(option, "not a directory: %r" % path)
    ancestor = full
    while not os.path.exists(ancestor):
        ancestor = os.path.dirname(ancestor)
    if not os.path.isdir(ancestor):
        raise UsageError(option, "cannot create %r: %r is not a directory" % (path, ancestor))
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".ffcore-probe-", dir=ancestor))
    except OSError as err:
        raise UsageError(option, "cannot write into %r: %s" % (ancestor, err.strerror or err)) from None


class StagedDir:
    """Files meant for folder ``path`` (option ``option``), written first into a private
    staging folder (``.dir``) and copied into ``path`` by :meth:`publish` only when the command
    has succeeded; :meth:`discard` drops them. ``path`` is checked at construction
    (:func:`check_writable_dir`), so a bad folder is refused before any work."""

    def __init__(self, option: str, path: str) -> None:
        check_writable_dir(option, path)
        self.option, self.path = option, path
        self.dir = tempfile.mkdtemp(prefix="ffcore-staging-")

    def final_path(self, staged: str) -> str:
        return os.path.join(self.path, os.path.relpath(staged, self.dir))

    def publish(self, staged_files: Sequence[str]) -> List[str]:
        """Copy ``staged_files`` into ``path`` (created if missing); their final paths. Each file
        is copied under a hidden temporary name, then all are renamed: a failure removes every
        temporary copy and every folder created here (``path`` as it was) and is a UsageError."""
        to_make, d = [], os.path.abspath(self.path)
        while not os.path.exists(d):
            to_make.append(d)
            d = os.path.dirname(d)
        made: List[str] = []
        parts: List[tuple] = []
        try:
            for d in reversed(to_make):
                os.mkdir(d)
                made.append(d)
            for src in staged_files:
                dst = self.final_path(src)
                tmp = os.path.join(os.path.dirname(dst), ".%s.ffcore-part" % os.path.basename(dst))
                parts.append((tmp, dst))
                shutil.copyfile(src, tmp)
            for tmp, dst in parts:
                os.replace(tmp, dst)
        except OSError as err:
            for tmp, _ in parts:
                if os.path.exists(tmp):
                    os.unlink(tmp)
            for d in reversed(made):
                shutil.rmtree(d, ignore_errors=True)
            raise UsageError(self.option, "cannot write %r: %s" % (err.filename or self.path,
                                                                   err.strerror or err)) from None
        finally:
            self.discard()
        return [dst for _, dst in parts]

    def discard(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def _silence_stdout() -> None:
    """Point file descriptor 1 at /dev/null so that the interpreter's final flush of a broken
    standard output does not print a second error (Python docs, "Note on SIGPIPE")."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # no real file descriptor (captured output)
        pass


def emit(text: str) -> None:
    """Print ``text`` and a newline on standard output and flush it; an unwritable standard
    output (full disk, closed pipe) is a UsageError (exit status 2, one line on stderr)."""
    try:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
    except OSError as err:
        _silence_stdout()
        raise UsageError(None, "cannot write standard output: %s" % (err.strerror or err)) from None


class _Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line on stderr (no usage block) and exit 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        one_line = " ".join(str(message).split())
        self.exit(2, "%s: error: %s\n" % (self.prog, one_line))


# ---------------------------------------------------------------------------
# Argument types
# ---------------------------------------------------------------------------
def _state_vector(text: str) -> List[float]:
    parts = text.split(",")
    if len(parts) != 6:
        raise argparse.ArgumentTypeError(
            "expected 6 comma-separated numbers x,y,z,vx,vy,vz [m, m/s], got %d in %r" % (len(parts), text))
    values = []
    for part in parts:
        try:
            values.append(float(part))
        except ValueError:
            raise argparse.ArgumentTypeError("not a number: %r in %r" % (part.strip(), text)) from None
    return values


def _samples(text: str) -> int:
    value = _integer(text)
    if value < 2:
        raise argparse.ArgumentTypeError("must be at least 2 (theta0 and thetaf), got %d" % value)
    if value > MAX_SAMPLES:
        raise argparse.ArgumentTypeError("must be at most %d, got %d" % (MAX_SAMPLES, value))
    return value


_real = _argtypes.real
_positive_real = _argtypes.positive_real
_integer = _argtypes.integer


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of the ``ffcore`` command."""
    parser = _Parser(prog="ffcore", description="ffcore: spacecraft formation-flying guidance "
                     "(energy-optimal reconfiguration in elliptic orbits, RSW frame, SI units).")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p_plan = sub.add_parser(
        "plan", help="plan one energy-optimal reconfiguration",
        description="Closed-form energy-optimal reconfiguration (Cho, Park & Choi 2008) of one deputy "
                    "from --initial at --theta0 to --final at --thetaf. States are RSW "
                    "(x radial, y along-track, z normal) in m and m/s (d/dt); angles are true "
                    "anomalies in radians. Write negative vectors as --initial=-1,0,...")
    p_plan.add_argument("--sma", type=_real, required=True, metavar="M",
                        help="semi-major axis of the reference orbit [m]")
    p_plan.add_argument("--ecc", type=_real, required=True, metavar="E",
                        help="eccentricity of the reference orbit, 0 <= e < 1")
    p_plan.add_argument("--mu", type=_real, default=MU_EARTH_M3S2, metavar="MU",
                        help="gravitational parameter [m^3/s^2] (default %(default)s, Earth)")
    p_plan.add_argument("--theta0", type=_real, required=True, metavar="RAD",
                        help="initial true anomaly [rad]")
    p_plan.add_argument("--thetaf", type=_real, required=True, metavar="RAD",
                        help="final true anomaly [rad], > theta0")
    p_plan.add_argument("--initial", type=_state_vector, required=True, metavar="x,y,z,vx,vy,vz",
                        help="initial RSW state [m, m/s]")
    p_plan.add_argument("--final", type=_state_vector, required=True, metavar="x,y,z,vx,vy,vz",
                        help="final RSW state [m, m/s]")
    try:  # the compiled values, so --help states the numbers the C core enforces
        import ffcore.core as core
        gl_order, default_nodes, max_nodes = core.GL_ORDER, core.DEFAULT_NODES, core.MAX_NODES
    except ImportError:  # extension not built: name the constants instead
        gl_order, default_nodes, max_nodes = "FF_GL_ORDER", "FF_DEFAULT_NODES", "FF_MAX_NODES"
    p_plan.add_argument("--nodes", type=_integer, default=None, metavar="N",
                        help=f"quadrature nodes of S~ per revolution of eccentric anomaly: a multiple "
                             f"of {gl_order} up to {max_nodes} (default {default_nodes})")
    p_plan.add_argument("--samples", type=_samples, default=DEFAULT_SAMPLES, metavar="K",
                        help="thrust samples at K equally spaced theta from theta0 to thetaf "
                             "inclusive (2 <= K <= %d, default %%(default)s)" % MAX_SAMPLES)
    p_plan.add_argument("--json", action="store_true", help="print one JSON object instead of a summary")
    p_plan.set_defaults(handler=_cmd_plan)

    p_val = sub.add_parser(
        "validate", help="run the validation cases (paper values, independent checks)",
        description="Run the validation cases: the worked example of Cho, Park & Choi (2008) against the "
                    "paper's values, plus independent checks (numerical integration of the planned "
                    "thrust, numpy reference, numerical BVP). Exit status 1 if a check fails.")
    p_val.add_argument("--plots", metavar="DIR", default=None,
                       help="write the paper-like figures (PNG) into DIR (created if missing)")
    p_val.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p_val.set_defaults(handler=_cmd_validate)

    p_gc = sub.add_parser(
        "gc", help="run the closed-loop guidance of a scenario against the truth simulation",
        description="Closed-loop guidance and control (Dumitriu, Lima & Udrea 2005): the C planner "
                    "replans from the navigation states on the scenario's schedule and its clamped "
                    "commands drive the nonlinear truth simulation (brahe, every perturbation the "
                    "scenario enables). Prints the final errors, delta-v, clamped fraction, closest "
                    "approach and replan count. Progress on stderr.")
    p_gc.add_argument("--scenario", required=True, metavar="gto|FILE",
                      help="built-in scenario name (gto) or a JSON scenario file (docs/scenario.md)")
    p_gc.add_argument("--json", action="store_true", help="print one JSON object instead of a summary")
    p_gc.add_argument("--plots", metavar="DIR", default=None,
                      help="write the figures (PNG) into DIR (created if missing)")
    p_gc.add_argument("--no-avoidance", action="store_true",
                      help="plan without collision avoidance even if the scenario asks for it")
    p_gc.add_argument("--dt", type=_positive_real, default=None, metavar="S",
                      help="largest truth step [s] (default 10; commands are held over each step)")
    p_gc.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    p_gc.set_defaults(handler=_cmd_gc)

    from ffcore.campaign import add_campaign_parser  # Monte Carlo campaigns on Dask (issue 6)
    add_campaign_parser(sub).set_defaults(handler=_cmd_campaign)

    from ffcore import envelope  # numerical envelope of ff_eo_plan (issue 5, docs/envelope.md)
    p_env = sub.add_parser("envelope", help="numerical envelope of the energy-optimal planner "
                           "(docs/envelope.md)", description=envelope.DESCRIPTION)
    envelope.add_arguments(p_env).set_defaults(handler=_cmd_envelope)
    return parser


def _cmd_envelope(args: argparse.Namespace) -> int:
    from ffcore import envelope

    if args.jobs < 1:
        raise UsageError("--jobs", "must be >= 1, got %d" % args.jobs)
    check_writable_dir("--out", args.out)  # refused before the sweep, not after it
    return envelope.run(args)


# ---------------------------------------------------------------------------
# plan
# ---------------------------------------------------------------------------
def _first_non_finite(named: Sequence) -> Optional[str]:
    for name, value in named:
        if not np.all(np.isfinite(np.asarray(value, dtype=float))):
            return name
    return None


def _usage_from_core(err, stage_args: Sequence, mapping: Dict[type, str]) -> UsageError:
    """Turn an FfcoreError of one stage into a UsageError naming the argument."""
    import ffcore.core as core

    name = None
    for cls, arg in mapping.items():
        if isinstance(err, cls):
            name = arg
            break
    note = ""
    if isinstance(err, core.NotFiniteError):
        name = _first_non_finite(stage_args) or name
        if _first_non_finite(stage_args) is None:
            note = "; every input is finite: the result overflows"
    if name is None:
        name = "/".join(arg for arg, _ in stage_args)
    values = dict(stage_args)
    value = values.get(name)
    shown = "" if value is None else ", got %s" % (",".join(repr(v) for v in value)
                                                  if isinstance(value, list) else repr(value))
    if isinstance(err, core.AngleOrderError) and "--theta0" in values:
        shown = ", got --thetaf %r <= --theta0 %r" % (values.get("--thetaf"), values["--theta0"])
    return UsageError(name, "%s%s [%s]%s" % (err.message, note, err.status_name or "code %d" % err.code, shown))


def make_plan(args: argparse.Namespace):
    """Orbit and Plan from parsed ``plan`` arguments; C errors become UsageError."""
    import ffcore.core as core

    orbit_args = [("--sma", args.sma), ("--ecc", args.ecc), ("--mu", args.mu)]
    try:
        orbit = core.Orbit(args.sma, args.ecc, args.mu)
    except core.FfcoreError as err:
        raise _usage_from_core(err, orbit_args, {
            core.SemiMajorAxisRangeError: "--sma", core.EccentricityRangeError: "--ecc",
            core.GravParameterRangeError: "--mu"}) from None
    plan_args = [("--theta0", args.theta0), ("--thetaf", args.thetaf), ("--initial", args.initial),
                 ("--final", args.final), ("--nodes", args.nodes)]
    out_of_range = "--theta0" if abs(args.theta0) > abs(args.thetaf) else "--thetaf"
    try:
        plan = core.plan(orbit, args.theta0, args.thetaf, args.initial, args.final, nodes=args.nodes)
    except core.FfcoreError as err:
        raise _usage_from_core(err, plan_args[:4] + ([plan_args[4]] if args.nodes is not None else []), {
            core.AngleOrderError: "--thetaf", core.SpanRangeError: "--thetaf",
            core.NodesRangeError: "--nodes", core.OutOfRangeError: out_of_range,
            core.SingularMatrixError: "--theta0/--thetaf",
            core.IllConditionedError: "--theta0/--thetaf"}) from None
    return orbit, plan


def plan_result(orbit, plan, samples: int) -> dict:
    """JSON-ready dictionary of a plan (what ``ffcore plan --json`` prints)."""
    thetas = np.linspace(plan.theta0, plan.thetaf, samples)
    thrust = plan.thrust(thetas)
    return {
        "frame": "RSW",
        "units": {"state": "m, m/s", "angle": "rad", "thrust": "m/s^2", "cost": "m^2/s^4",
                  "delta_v": "m/s"},
        "orbit": {"sma_m": orbit.sma_m, "ecc": orbit.ecc, "mu_m3s2": orbit.mu_m3s2,
                  "n_rad_s": orbit.n, "period_s": orbit.period},
        "theta0": plan.theta0,
        "thetaf": plan.thetaf,
        "initial": plan.initial.tolist(),
        "final": plan.final.tolist(),
        "nodes": plan.nodes,
        "cost": plan.cost,
        "lambda0": plan.lambda0.tolist(),
        "cond_estimate": plan.cond_estimate,
        "delta_v": plan.delta_v,
        "delta_v_nodes": plan.delta_v_nodes,
        "thrust_samples": [[float(t)] + row.tolist() for t, row in zip(thetas, thrust)],
    }


def _format_plan(result: dict) -> str:
    orb = result["orbit"]
    span = result["thetaf"] - result["theta0"]
    lines = [
        "ffcore energy-optimal plan (Cho, Park & Choi 2008), RSW frame, SI units",
        "orbit        a = %.6g m, e = %.6g, mu = %.10g m^3/s^2, period = %.6g s"
        % (orb["sma_m"], orb["ecc"], orb["mu_m3s2"], orb["period_s"]),
        "span         theta0 = %.9g rad, thetaf = %.9g rad (%.6g rev)"
        % (result["theta0"], result["thetaf"], span / (2.0 * math.pi)),
        "initial      [%s] m, m/s" % ", ".join("%.9g" % v for v in result["initial"]),
        "final        [%s] m, m/s" % ", ".join("%.9g" % v for v in result["final"]),
        "nodes        %d (delta-v with %d)" % (result["nodes"], result["delta_v_nodes"]),
        "cost J       %.9e m^2/s^4" % result["cost"],
        "lambda0      [%s]" % ", ".join("%.6e" % v for v in result["lambda0"]),
        "delta-v      %.9e m/s" % result["delta_v"],
        "cond(S~f)    %.3e" % result["cond_estimate"],
        "thrust samples:",
        "  %16s %16s %16s %16s" % ("theta [rad]", "Tx [m/s^2]", "Ty [m/s^2]", "Tz [m/s^2]"),
    ]
    for row in result["thrust_samples"]:
        lines.append("  %16.9g %16.8e %16.8e %16.8e" % tuple(row))
    return "\n".join(lines)


def _cmd_plan(args: argparse.Namespace) -> int:
    orbit, plan = make_plan(args)
    result = plan_result(orbit, plan, args.samples)
    emit(json.dumps(result, allow_nan=False) if args.json else _format_plan(result))
    return 0


# ---------------------------------------------------------------------------
# validate: a list of cases, each a list of checks
# ---------------------------------------------------------------------------
@dataclass
class Check:
    """One validated quantity.

    ``kind`` is "rel" (|computed - expected| / |expected|) or "abs"
    (|computed - expected|, for quantities that are zero or whose scale is given
    by ``scale``: |computed - expected| / scale when scale is set), or a bound:
    "min" passes when computed >= expected, "max" when computed < expected
    (difference = computed - expected; tolerance unused, 0).

    ``pending`` (a reason) marks a check that cannot be evaluated yet (for
    example, a capability the C core does not have): it never counts as passed,
    is shown as PENDING in the table and JSON, and is counted separately.
    """

    quantity: str
    source: str
    expected: float
    computed: float
    tolerance: float
    kind: str = "rel"
    scale: Optional[float] = None
    note: str = ""
    pending: Optional[str] = None

    @property
    def difference(self) -> float:
        if self.kind in ("min", "max"):
            return self.computed - self.expected
        diff = abs(self.computed - self.expected)
        if self.kind == "rel":
            return diff / abs(self.expected) if self.expected != 0.0 else math.inf
        if self.scale is not None:
            return diff / self.scale
        return diff

    @property
    def passed(self) -> bool:
        if self.pending is not None:
            return False
        if self.kind == "min":
            return bool(np.isfinite(self.computed) and self.computed >= self.expected)
        if self.kind == "max":
            return bool(np.isfinite(self.computed) and self.computed < self.expected)
        return bool(np.isfinite(self.difference) and self.difference <= self.tolerance)

    def as_dict(self) -> dict:
        """JSON-ready form; non-finite numbers become null (strict JSON)."""
        def num(x: float) -> Optional[float]:
            return float(x) if math.isfinite(x) else None

        return {"quantity": self.quantity, "source": self.source, "expected": num(self.expected),
                "computed": num(self.computed), "difference": num(self.difference), "kind": self.kind,
                "scale": self.scale, "tolerance": self.tolerance, "passed": self.passed,
                "pending": self.pending, "note": self.note}


@dataclass
class CaseResult:
    name: str
    title: str
    checks: List[Check] = field(default_factory=list)
    plots: List[str] = field(default_factory=list)
    error: Optional[str] = None

    @property
    def passed(self) -> bool:
        """No error and every check passed, pending checks apart (they are reported, see Check)."""
        return self.error is None and bool(self.checks) and all(
            c.passed for c in self.checks if c.pending is None)

    @property
    def pending(self) -> List[Check]:
        return [c for c in self.checks if c.pending is not None]


@dataclass
class ValidationCase:
    """A validation case: ``run(plots_dir) -> CaseResult`` (plots_dir None: no figures)."""

    name: str
    title: str
    run: Callable[[Optional[str]], CaseResult]


def _propagate_uncontrolled(core, orbit, theta0: float, state0, thetas) -> np.ndarray:
    """RSW states along the uncontrolled relative orbit through state0 at theta0 (ffcore STM)."""
    pseudo0 = core.physical_to_pseudo(orbit, theta0, state0)
    return np.array([core.pseudo_to_physical(orbit, th, core.stm(orbit, th, theta0) @ pseudo0)
                     for th in thetas])


def _max_rel(a: np.ndarray, b: np.ndarray) -> float:
    """max |a - b| / max |b| (0/0 -> 0)."""
    scale = float(np.max(np.abs(b)))
    diff = float(np.max(np.abs(np.asarray(a) - np.asarray(b))))
    return diff / scale if scale > 0.0 else diff


# Cho, Park & Choi (2008), section 3: worked example (eq. 34) and printed results.
CHO2008 = {
    "mu": 3.986004418e14, "sma": 7.78e6, "ecc": 0.1, "theta0": 0.0, "thetaf": 2.0 * math.pi,
    "xi0": [250.0, 0.0, 500.0, 0.0, -0.539385, 0.0],
    "xif": [500.0, 0.0, 1000.0, 0.0, -1.07876, 0.0],
    "cost": 3.61816e-8,
    "lambda0": [1.13538e-10, -5.72925e-14, 0.0, -3.84234e-10, -2.19623e-14, 4.13561e-9],
}


def _run_cho2008(plots_dir: Optional[str]) -> CaseResult:
    import ffcore.core as core
    from ffcore import reference

    case = CHO2008
    res = CaseResult("cho2008", "Cho, Park & Choi (2008) worked example: a = 7780 km, e = 0.1, one revolution")
    orbit = core.Orbit(case["sma"], case["ecc"], case["mu"])
    th0, thf = case["theta0"], case["thetaf"]
    xi0, xif = np.array(case["xi0"]), np.array(case["xif"])
    plan = core.plan(orbit, th0, thf, xi0, xif)
    paper = "paper"

    # 1. The paper's printed values. Printed to 6 digits: 1e-5 relative. lambda2
    #    and lambda5 are small differences sensitive to the rounding of ydot0 in
    #    eq. (34a) (papers/README.md): 1e-3. lambda3 is 0 (z decouples): checked
    #    in absolute terms against 1e-12 max|lambda0|, i.e. zero to rounding.
    res.checks.append(Check("J [m^2/s^4]", paper, case["cost"], plan.cost, 1e-5))
    lam_scale = max(abs(v) for v in case["lambda0"])
    lam_tol = [1e-5, 1e-3, 1e-12, 1e-5, 1e-3, 1e-5]
    for i in range(6):
        if case["lambda0"][i] == 0.0:
            res.checks.append(Check("lambda~%d" % (i + 1), paper, 0.0, float(plan.lambda0[i]), lam_tol[i],
                                    kind="abs", scale=lam_scale, note="|value| / max|lambda~0|"))
        else:
            res.checks.append(Check("lambda~%d" % (i + 1), paper, case["lambda0"][i],
                                    float(plan.lambda0[i]), lam_tol[i]))

    # 2. The paper's states are periodic relative orbits (README: ydot0 =
    #    -x0 n (2+e)/sqrt((1+e)(1-e)^3) at perigee), printed to 6 digits. The
    #    formula gives -0.5393848 and -1.0787696: the paper's -1.07876 is one
    #    unit off in its last digit, hence 2 units of the 6th digit, 2e-5 relative.
    ydot_factor = -orbit.n * (2.0 + orbit.ecc) / math.sqrt((1.0 + orbit.ecc) * (1.0 - orbit.ecc) ** 3)
    res.checks.append(Check("periodic ydot0 [m/s]", "x0 n(2+e)/sqrt((1+e)(1-e)^3)", ydot_factor * xi0[0],
                            xi0[4], 2e-5))
    res.checks.append(Check("periodic ydotf [m/s]", "x0 n(2+e)/sqrt((1+e)(1-e)^3)", ydot_factor * xif[0],
                            xif[4], 2e-5))
    # The exactly periodic state returns to itself after one revolution under
    # the ffcore STM: a closed form, so rounding level; 1e-10 relative to |x0|.
    xi0_exact = xi0.copy()
    xi0_exact[4] = ydot_factor * xi0[0]
    back = _propagate_uncontrolled(core, orbit, th0, xi0_exact, [th0 + 2.0 * math.pi])[0]
    res.checks.append(Check("STM one-rev return [m]", "periodic state", 0.0,
                            float(np.max(np.abs(back[:3] - xi0_exact[:3]))), 1e-10, kind="abs",
                            scale=float(np.linalg.norm(xi0_exact[:3])), note="/ |r0|"))

    # 3. Boundary conditions met by the planned state (eq. 32): quadrature and
    #    solve accuracy; 1e-9 relative to the state size.
    for label, th, target in (("state(theta0)", th0, xi0), ("state(thetaf)", thf, xif)):
        got = plan.state(th)
        res.checks.append(Check(label + " position [m]", "boundary condition", 0.0,
                                float(np.max(np.abs(got[:3] - target[:3]))), 1e-9, kind="abs",
                                scale=float(np.max(np.abs(target[:3]))), note="/ max|r|"))
        res.checks.append(Check(label + " velocity [m/s]", "boundary condition", 0.0,
                                float(np.max(np.abs(got[3:] - target[3:]))), 1e-9, kind="abs",
                                scale=float(np.max(np.abs(target[3:]))), note="/ max|v|"))

    # 4. Independent: integrate the Tschauner-Hempel equations numerically
    #    (reference.integrate_th, scipy ODE solver) with the C thrust from xi0
    #    and compare with xif. Tolerance 1e-9 relative to the state size: the
    #    integrator runs at rtol 1e-12 (DOP853), and over one revolution its
    #    global error stays within a few hundred times that.
    final = np.asarray(reference.integrate_th(case["sma"], case["ecc"], case["mu"], th0, thf, xi0,
                                              plan.thrust), dtype=float)
    res.checks.append(Check("integrated miss position [m]", "reference.integrate_th", 0.0,
                            float(np.max(np.abs(final[:3] - xif[:3]))), 1e-9, kind="abs",
                            scale=float(np.max(np.abs(xif[:3]))), note="/ max|r_f|"))
    res.checks.append(Check("integrated miss velocity [m/s]", "reference.integrate_th", 0.0,
                            float(np.max(np.abs(final[3:] - xif[3:]))), 1e-9, kind="abs",
                            scale=float(np.max(np.abs(xif[3:]))), note="/ max|v_f|"))

    # 5. Independent numpy/scipy implementation of the same closed form:
    #    double rounding only, 1e-10 relative.
    ref = reference.plan(case["sma"], case["ecc"], case["mu"], th0, thf, xi0, xif)
    res.checks.append(Check("J vs reference", "reference.plan", float(ref.cost), plan.cost, 1e-10))
    ref_lam = np.asarray(ref.lambda0, dtype=float)
    res.checks.append(Check("lambda~0 vs reference", "reference.plan", 0.0,
                            float(np.max(np.abs(plan.lambda0 - ref_lam))), 1e-10, kind="abs",
                            scale=float(np.max(np.abs(ref_lam))), note="max diff / max|lambda~0|"))
    thetas = np.linspace(th0, thf, 401)
    thrust_c = plan.thrust(thetas)
    thrust_ref = np.asarray(ref.thrust(thetas), dtype=float)
    res.checks.append(Check("thrust vs reference", "reference.plan", 0.0,
                            float(np.max(np.abs(thrust_c - thrust_ref))), 1e-10, kind="abs",
                            scale=float(np.max(np.abs(thrust_ref))), note="max diff / max|T|"))
    res.checks.append(Check("delta-v vs reference [m/s]", "reference.plan", float(ref.delta_v()),
                            plan.delta_v, 1e-7, note="|T| has kinks: quadrature-limited"))

    # 6. Independent numerical solution of the optimal-control BVP (scipy
    #    solve_bvp on state + costate, residual tolerance 1e-9): collocation-
    #    limited, 1e-7 of max|T| leaves two orders of magnitude for the error of
    #    the interpolant between residual and solution.
    bvp = reference.solve_ocp_bvp(case["sma"], case["ecc"], case["mu"], th0, thf, xi0, xif)
    thrust_bvp = np.asarray(bvp.thrust(thetas), dtype=float)
    res.checks.append(Check("thrust vs BVP", "reference.solve_ocp_bvp", 0.0,
                            float(np.max(np.abs(thrust_c - thrust_bvp))), 1e-7, kind="abs",
                            scale=float(np.max(np.abs(thrust_c))), note="max diff / max|T|"))

    if plots_dir is not None:
        from ffcore import plots

        theta_traj = np.linspace(th0, thf, 721)
        rev = np.linspace(0.0, 2.0 * math.pi, 361)
        reconf = plan.state(theta_traj)
        ini = _propagate_uncontrolled(core, orbit, th0, xi0, th0 + rev)
        fin = _propagate_uncontrolled(core, orbit, thf, xif, thf + rev)
        res.plots.append(plots.plot_trajectory_3d(
            os.path.join(plots_dir, "cho2008_fig1_trajectory.png"), reconf, ini, fin,
            "Fig. 1: optimal reconfiguration, e = 0.1 (RSW)"))
        res.plots.append(plots.plot_thrust(
            os.path.join(plots_dir, "cho2008_fig2_thrust.png"), thetas, thrust_c,
            "Fig. 2: thrust profiles (closed form)"))
        res.plots.append(plots.plot_thrust_difference(
            os.path.join(plots_dir, "cho2008_fig3_thrust_vs_bvp.png"), thetas, thrust_c - thrust_bvp,
            "Fig. 3 (replacement): closed form minus numerical BVP"))
    return res


# Dumitriu, Lima & Udrea (2005), section 4: printed anomalies and closed-loop accuracy.
DUMITRIU2005 = {"theta1_deg": 165.5566, "theta2_deg": 194.4434,
                "final_position_error_m": 0.1, "final_velocity_error_mps": 0.05e-3,
                "min_distance_fraction": 0.85}


def write_gc_plots(plots_dir: str, sc, result, prefix: str = "gc") -> List[str]:
    """The closed-loop figures (paper's Figs. 2-4 and the final-error history) into plots_dir."""
    from ffcore import core, frames, plots

    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    thetas = orbit.time_to_true(result.time)
    inc, raan, argp = (math.radians(sc.orbit.inc_deg), math.radians(sc.orbit.raan_deg),
                       math.radians(sc.orbit.argp_deg))
    rot = np.array([frames.lvlh_rotation_eci(raan, inc, argp, th) for th in thetas])  # (K, 3, 3)
    pos_ipq = np.einsum("kab,knb->kna", rot, result.states[:, :, :3])
    tgt_ipq = result.targets[:, :3] @ rot[-1].T
    out = [plots.plot_gc_trajectories_xy(os.path.join(plots_dir, prefix + "_fig2_trajectories_xy.png"),
                                         pos_ipq, result.names, tgt_ipq)]
    labels = ["%s-%s" % (result.names[i], result.names[j]) for i, j in result.pairs]
    rho_min = sc.avoidance.rho_min if sc.avoidance is not None else None
    if result.pairs:
        out.append(plots.plot_gc_distances(
            os.path.join(plots_dir, prefix + "_fig3_distances.png"), result.time, result.distances, labels,
            rho_min, "Inter-spacecraft distances (avoidance %s)" % ("on" if result.avoidance else "off")))
    k = 1 if len(result.names) > 1 else 0  # SC2, as in the paper's Fig. 4
    u_ipq = np.einsum("kab,kb->ka", rot[:-1], result.commands[:, k, :])
    out.append(plots.plot_gc_controls(
        os.path.join(plots_dir, prefix + "_fig4_controls_%s.png" % result.names[k]), result.time, u_ipq,
        ("u_x IPQ [m/s^2]", "u_y IPQ [m/s^2]", "u_z IPQ [m/s^2]"),
        "%s applied control accelerations (IPQ axes)" % result.names[k]))
    err = result.states - result.target_history
    out.append(plots.plot_gc_error_history(
        os.path.join(plots_dir, prefix + "_final_error_history.png"), result.time,
        np.linalg.norm(err[:, :, :3], axis=2), np.linalg.norm(err[:, :, 3:], axis=2), result.names))
    return out


def _run_gto(plots_dir: Optional[str]) -> CaseResult:
    """Closed loop on the built-in gto scenario: every perturbation on, no navigation error."""
    from ffcore import closedloop, core, scenario

    res = CaseResult("gto", "Dumitriu, Lima & Udrea (2005) GTO formation acquisition, closed loop")
    sc = scenario.gto()
    paper = DUMITRIU2005
    # theta1/theta2 from t1/t2 through the C Kepler solver (eq. 1); the paper's half period
    # differs from ours by 0.03 s, hence 1e-3 deg (papers/README.md errata).
    orbit = core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu)
    for label, t, key in (("theta1 [deg]", sc.window.t1, "theta1_deg"), ("theta2 [deg]", sc.window.t2, "theta2_deg")):
        res.checks.append(Check(label, "paper sec. 4", paper[key], math.degrees(orbit.time_to_true(t)),
                                1e-3, kind="abs", note="errata: half period"))
    if not (closedloop.has_c_avoidance() and closedloop.has_c_guidance()):
        raise NotImplementedError("the C core lacks ff_pmp_plan_avoid or ff_guidance.h: the gto case "
                                  "needs both (rebuild the extension)")
    # both runs: the on-board guidance object decides (closedloop's default back end)
    runs = {"off": closedloop.run(sc, avoidance=False), "on": closedloop.run(sc, avoidance=True)}
    main = runs["on"]
    for i, name in enumerate(main.names):
        res.checks.append(Check("%s final position error [m]" % name, "paper sec. 4: 0.1 m",
                                paper["final_position_error_m"], float(main.final_position_error[i]), 0.0,
                                kind="max", note="avoidance on, guidance %s" % main.guidance))
        res.checks.append(Check("%s final velocity error [m/s]" % name, "paper sec. 4: 0.05 mm/s",
                                paper["final_velocity_error_mps"], float(main.final_velocity_error[i]), 0.0,
                                kind="max", note="delta-v %.4f m/s" % main.delta_v[i]))
    rho_min = sc.avoidance.rho_min
    off = runs["off"]
    res.checks.append(Check("closest approach, no avoidance [m]", "scenario: violates rho_min", rho_min,
                            off.min_distance, 0.0, kind="max",
                            note="%s-%s at t = %.0f s" % (off.min_distance_pair + (off.min_distance_time,))))
    on = runs["on"]
    res.checks.append(Check("closest approach, avoidance [m]", "issue 3: >= 0.85 rho_min",
                            paper["min_distance_fraction"] * rho_min, on.min_distance, 0.0, kind="min",
                            note="%s-%s at t = %.0f s; %d of %d replans converged"
                            % (on.min_distance_pair + (on.min_distance_time,
                                                       on.replans - on.unconverged_avoidance_replans,
                                                       on.replans))))
    if plots_dir is not None:
        for key, r in runs.items():
            res.plots.extend(write_gc_plots(plots_dir, sc, r, prefix="gto_avoid_%s" % key))
    return res


#: The validation cases, run in order by ``ffcore validate``.
CASES: List[ValidationCase] = [
    ValidationCase("cho2008", "Cho, Park & Choi (2008) worked example", _run_cho2008),
    ValidationCase("gto", "Dumitriu, Lima & Udrea (2005) GTO formation acquisition, closed loop", _run_gto),
]


def run_cases(plots_dir: Optional[str] = None, cases: Optional[Sequence[ValidationCase]] = None
              ) -> List[CaseResult]:
    """Run validation cases (all of CASES by default); a case that raises is a failed case."""
    results = []
    for case in (CASES if cases is None else cases):
        try:
            results.append(case.run(plots_dir))
        except Exception as err:  # noqa: BLE001 - reported as a failed case, never hidden
            results.append(CaseResult(case.name, case.title, error="%s: %s" % (type(err).__name__, err)))
    return results


def _format_table(results: Sequence[CaseResult]) -> str:
    header = "%-34s %-30s %15s %15s %10s %8s  %s" % (
        "quantity", "paper / expected (source)", "expected", "computed", "rel.diff", "tol", "result")
    lines = []
    for res in results:
        lines.append("== %s: %s" % (res.name, res.title))
        if res.error is not None:
            lines.append("   ERROR %s" % res.error)
            continue
        lines.append(header)
        for chk in res.checks:
            verdict = ("PENDING: %s" % chk.pending) if chk.pending is not None else (
                "pass" if chk.passed else "FAIL")
            lines.append("%-34s %-30s %15.6e %15.6e %10.2e %8.0e  %s%s" % (
                chk.quantity, chk.source, chk.expected, chk.computed, chk.difference, chk.tolerance,
                verdict, ("  (%s)" % chk.note) if chk.note else ""))
        for path in res.plots:
            lines.append("wrote %s" % path)
    passed = all(r.passed for r in results)
    n_pending = sum(len(r.pending) for r in results)
    lines.append("%s: %d case(s), %d check(s) failed%s" % (
        "PASS" if passed else "FAIL", len(results),
        sum(1 for r in results for c in r.checks if not c.passed and c.pending is None)
        + sum(1 for r in results if r.error),
        (", %d PENDING (not passed, not failed)" % n_pending) if n_pending else ""))
    return "\n".join(lines)


def _cmd_validate(args: argparse.Namespace) -> int:
    staged = StagedDir("--plots", args.plots) if args.plots is not None else None
    try:
        results = run_cases(None if staged is None else staged.dir)
        if staged is not None:
            if any(r.error for r in results):  # a case raised: its figures may be partial, write none
                for r in results:
                    r.plots = []
                sys.stderr.write("ffcore validate: no figures written to %r: a case raised (see its ERROR)\n"
                                 % args.plots)
            else:
                published = dict(zip([p for r in results for p in r.plots],
                                     staged.publish([p for r in results for p in r.plots])))
                for r in results:
                    r.plots = [published[p] for p in r.plots]
    finally:
        if staged is not None:
            staged.discard()
    passed = all(r.passed for r in results)
    if args.json:
        emit(json.dumps({
            "passed": passed,
            "pending": [{"case": r.name, "quantity": c.quantity, "reason": c.pending}
                        for r in results for c in r.pending],
            "cases": [{"name": r.name, "title": r.title, "passed": r.passed, "error": r.error,
                       "pending": len(r.pending),
                       "checks": [c.as_dict() for c in r.checks], "plots": r.plots} for r in results],
        }, allow_nan=False))
    else:
        emit(_format_table(results))
    return 0 if passed else 1


# ---------------------------------------------------------------------------
# gc: the closed loop of a scenario
# ---------------------------------------------------------------------------
_SCENARIO_FIELD_OF_ERROR = {
    "SpacecraftRangeError": "spacecraft",
    "StepsRangeError": "guidance.steps",
    "MassRangeError": "spacecraft[].mass",
    "ThrustLimitsError": "thrust",
    "SpanRangeError": "window",
    "AngleOrderError": "window",
    "OutOfRangeError": "window",
    "BadModeError": "guidance.discretization",
}
#: GuidanceConfig argument (FfcoreError.argument) -> scenario field
_SCENARIO_FIELD_OF_ARGUMENT = {
    "t1": "window.t1", "t2": "window.t2", "targets_lvlh_dt": "spacecraft", "masses": "spacecraft[].mass",
    "steps": "guidance.steps", "discretization": "guidance.discretization", "u_min": "thrust.u_min",
    "u_max": "thrust.u_max", "replan_every": "guidance.replan_every",
    "final_replan_every": "guidance.final_replan_every", "final_window": "guidance.final_window",
    "min_replan_window": "window", "avoidance.rho_min": "avoidance.rho_min",
    "avoidance.weight": "avoidance.weight", "avoidance.auto_start": "avoidance.weight",
}


def scenario_field(err) -> str:
    """The scenario field a C error of the guidance of a scenario points at (e.g. a
    MassRangeError naming ``masses[1]`` -> ``spacecraft[1].mass``)."""
    arg = getattr(err, "argument", None) or ""
    m = re.match(r"^(masses|targets_lvlh_dt)\[(\d+)", arg)
    if m:
        return "spacecraft[%s].%s" % (m.group(2), "mass" if m.group(1) == "masses" else "final")
    return _SCENARIO_FIELD_OF_ARGUMENT.get(arg) or _SCENARIO_FIELD_OF_ERROR.get(type(err).__name__, "(scenario)")


def _scenario_refused(err, option: str = "--scenario") -> UsageError:
    return UsageError(option, "%s: %s [%s]" % (scenario_field(err), err, err.status_name or "code %d" % err.code))


def preflight(sc, avoidance: bool) -> None:
    """Give scenario ``sc`` to the C guidance object (ff_guidance_init, no planning): an
    FfcoreError here is a scenario the C core refuses, found before any run or output."""
    from ffcore import closedloop, core

    if not closedloop.has_c_guidance():
        return
    core.Guidance(core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu), closedloop.guidance_config(sc, avoidance))


def gc_result(result) -> dict:
    """The JSON object of ``ffcore gc --json`` (issue 3's fields, then run information)."""
    return result.summary()


def _format_gc(sc, result) -> str:
    lines = ["ffcore gc: scenario %r, %d spacecraft, window %.2f .. %.2f s, guidance %s, avoidance %s, dt %g s"
             % (sc.name, sc.n_spacecraft, sc.window.t1, sc.window.t2, result.guidance,
                "on" if result.avoidance else "off", result.dt),
             "%-10s %22s %22s %14s %16s" % ("spacecraft", "final pos. error [m]", "final vel. error [m/s]",
                                            "delta-v [m/s]", "clamped fraction")]
    for i, name in enumerate(result.names):
        lines.append("%-10s %22.6e %22.6e %14.6f %16.6f" % (
            name, result.final_position_error[i], result.final_velocity_error[i], result.delta_v[i],
            result.clamped_fraction[i]))
    lines.append("closest approach %.3f m (%s-%s) at t = %.1f s" % (
        (result.min_distance,) + tuple(result.min_distance_pair) + (result.min_distance_time,)))
    lines.append("replans %d%s, micrometeoroid hits %d, runtime %.2f s" % (
        result.replans,
        (" (avoidance converged in %d)" % (result.replans - result.unconverged_avoidance_replans))
        if result.avoidance else "", result.micrometeoroid_hits, result.runtime_s))
    return "\n".join(lines)


def _cmd_gc(args: argparse.Namespace) -> int:
    from ffcore import closedloop, core, scenario

    try:
        sc = scenario.load(args.scenario)
    except scenario.ScenarioError as err:
        raise UsageError("--scenario", str(err)) from None
    staged = StagedDir("--plots", args.plots) if args.plots is not None else None
    avoidance = False if args.no_avoidance else None
    plots_written: List[str] = []
    try:
        try:
            # problems the scenario loader leaves to the C core (FF_MAX_SPACECRAFT, FF_MAX_STEPS, a
            # mass below FF_PMP_MIN_MASS_KG, ...): refused before the progress bar starts
            preflight(sc, sc.avoidance is not None and avoidance is not False)
        except core.FfcoreError as err:
            raise _scenario_refused(err) from None
        try:
            result = closedloop.run(sc, dt=closedloop.DEFAULT_DT if args.dt is None else args.dt,
                                    avoidance=avoidance, progress=not args.no_progress)
        except core.FfcoreError as err:  # a C status in the middle of the closed loop (a replan)
            raise UsageError("--scenario", "during the closed loop: %s [%s]"
                             % (err, err.status_name or "code %d" % err.code)) from None
        if staged is not None:
            plots_written = staged.publish(write_gc_plots(staged.dir, sc, result))
    finally:
        if staged is not None:
            staged.discard()
    if args.json:
        out = gc_result(result)
        out["plots"] = plots_written
        emit(json.dumps(out, allow_nan=False))
    else:
        emit("\n".join([_format_gc(sc, result)] + ["wrote %s" % path for path in plots_written]))
    return 0


# ---------------------------------------------------------------------------
# campaign: checks before ffcore.campaign runs anything
# ---------------------------------------------------------------------------
def _cmd_campaign(args: argparse.Namespace) -> int:
    """``ffcore campaign``: the output folders are checked and the nominal scenario is given to
    the C guidance object first (exit 2, nothing written, no cluster started), then
    :func:`ffcore.campaign.run_campaign_cli` runs (its own exit statuses)."""
    from ffcore import campaign, core, scenario

    if args.replay is None:
        check_writable_dir("--out", args.out)
    if args.plots is not None:
        check_writable_dir("--plots", args.plots)
    try:
        sc, _ = campaign.load_campaign(args.scenario, args.dispersions)
    except scenario.ScenarioError:
        sc = None  # reported by the campaign handler, with the field
    if sc is not None:
        try:
            preflight(sc, sc.avoidance is not None and not args.no_avoidance)
        except core.FfcoreError as err:
            raise _scenario_refused(err) from None
    return int(campaign.run_campaign_cli(args))


# ---------------------------------------------------------------------------
def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``ffcore`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.handler(args))
    except UsageError as err:
        message = str(err)
    except OSError as err:  # a file or folder the command could not read or write
        where = err.filename if err.filename is not None else "(file)"
        message = "cannot access %r: %s" % (where, err.strerror or err)
    except Exception as err:  # noqa: BLE001 - only the C core's statuses are turned into exit 2
        from ffcore.core import FfcoreError

        if not isinstance(err, FfcoreError):
            raise
        message = "%s [%s]" % (err, err.status_name or "code %d" % err.code)
    sys.stderr.write("ffcore %s: error: %s\n" % (args.command, " ".join(message.split())))
    return 2


if __name__ == "__main__":
    sys.exit(main())
