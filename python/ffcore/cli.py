"""The ``ffcore`` command line (also ``python -m ffcore``).

Subcommands:

* ``plan``: one energy-optimal reconfiguration (Cho, Park & Choi 2008) from the
  command line, as a readable summary or one JSON object (``--json``).
* ``validate``: the validation cases of :mod:`ffcore.validation` (the paper's
  worked example and independent checks against the numpy/scipy reference, and
  the closed-loop ``gto`` case of Dumitriu, Lima & Udrea 2005), as a table or
  JSON; ``--plots DIR`` writes the paper-like figures.
* ``gc``: the closed-loop guidance of a scenario (built-in ``gto`` or a JSON
  file) against the truth simulation, with a progress bar on stderr; a summary
  or one JSON object (``--json``); ``--plots DIR`` writes the paper's Figs. 2-4
  and the final-error history.
* ``campaign``: Monte Carlo campaigns (:mod:`ffcore.campaign`, which adds the
  subcommand and its one handler).
* ``envelope``: the numerical envelope of the energy-optimal planner
  (:mod:`ffcore.envelope`).

This module parses the command line and dispatches to the library; what every
subcommand shares (usage errors, output folders, standard output, the scenario
checks) is in :mod:`ffcore._cmdline`, and no module of the package imports this
one.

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
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import _argtypes, validation
# The pieces every subcommand shares and the validation cases live in their own modules (no
# module of the package imports this one); their names stay importable from here.
from ._cmdline import (Parser as _Parser, StagedDir, UsageError, check_writable_dir, emit, preflight,  # noqa: F401
                       run_handler, scenario_field, scenario_refused as _scenario_refused, status_tag)
from .validation import (CASES, CHO2008, DUMITRIU2005, CaseResult, Check, ValidationCase,  # noqa: F401
                         run_cases)
# Helpers cli.py defined before the split, under their old names (not API: kept importable).
from ._cmdline import (_SCENARIO_FIELD_OF_ARGUMENT, _SCENARIO_FIELD_OF_ERROR, _silence_stdout)  # noqa: F401
from .campaign import campaign_command as _cmd_campaign  # noqa: F401
from .validation import (_propagate_uncontrolled, _run_cho2008, _run_gto,  # noqa: F401
                         format_table as _format_table)

MU_EARTH_M3S2 = 3.986004418e14  # same value as FF_MU_EARTH_M3S2 (checked in the tests)
DEFAULT_SAMPLES = 5
MAX_SAMPLES = 100000  # thrust samples of ``plan`` (one C call and one output line each)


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

    _add_plan_parser(sub)
    _add_validate_parser(sub)
    _add_gc_parser(sub)
    from ffcore.campaign import add_campaign_parser  # Monte Carlo campaigns on Dask (issue 6)
    add_campaign_parser(sub)
    _add_envelope_parser(sub)
    return parser


def _add_plan_parser(sub) -> None:
    """``ffcore plan``: one closed-form reconfiguration."""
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


def _add_validate_parser(sub) -> None:
    """``ffcore validate``: the validation cases."""
    p_val = sub.add_parser(
        "validate", help="run the validation cases (paper values, independent checks)",
        description="Run the validation cases: the worked example of Cho, Park & Choi (2008) against the "
                    "paper's values, plus independent checks (numerical integration of the planned "
                    "thrust, numpy reference, numerical BVP). Exit status 1 if a check fails.")
    p_val.add_argument("--plots", metavar="DIR", default=None,
                       help="write the paper-like figures (PNG) into DIR (created if missing)")
    p_val.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p_val.set_defaults(handler=_cmd_validate)


def _add_gc_parser(sub) -> None:
    """``ffcore gc``: the closed loop of a scenario."""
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


def _add_envelope_parser(sub) -> None:
    """``ffcore envelope``: the numerical envelope of the energy-optimal planner."""
    from ffcore import envelope  # numerical envelope of ff_eo_plan (issue 5, docs/envelope.md)
    p_env = sub.add_parser("envelope", help="numerical envelope of the energy-optimal planner "
                           "(docs/envelope.md)", description=envelope.DESCRIPTION)
    envelope.add_arguments(p_env).set_defaults(handler=_cmd_envelope)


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
    return UsageError(name, "%s%s [%s]%s" % (err.message, note, status_tag(err), shown))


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
def _cmd_validate(args: argparse.Namespace) -> int:
    staged = StagedDir("--plots", args.plots) if args.plots is not None else None
    try:
        results = validation.run_cases(None if staged is None else staged.dir)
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
        emit(json.dumps(validation.results_json(results), allow_nan=False))
    else:
        emit(validation.format_table(results))
    return 0 if passed else 1


# ---------------------------------------------------------------------------
# gc: the closed loop of a scenario
# ---------------------------------------------------------------------------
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
            raise UsageError("--scenario", "during the closed loop: %s [%s]" % (err, status_tag(err))) from None
        if staged is not None:
            plots_written = staged.publish(closedloop.write_gc_plots(staged.dir, sc, result))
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
def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the ``ffcore`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    return run_handler(args.command, args.handler, args)


def __getattr__(name: str):
    """``ffcore.cli.write_gc_plots`` (now :func:`ffcore.closedloop.write_gc_plots`), imported on
    use so that ``import ffcore.cli`` does not load the C extension."""
    if name == "write_gc_plots":
        from .closedloop import write_gc_plots
        return write_gc_plots
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


if __name__ == "__main__":
    sys.exit(main())
