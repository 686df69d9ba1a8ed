"""What every ``ffcore`` subcommand shares (cli.py and campaign.py): the one-line usage error
(exit status 2), output folders that are checked first and written only on success, standard
output that may fail, the scenario checks the C guidance object makes before any run, and the
handler runner that turns every refusal into one line on stderr.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
import tempfile
from typing import Callable, List, Optional, Sequence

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


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line on stderr (no usage block) and exit 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        one_line = " ".join(str(message).split())
        self.exit(2, "%s: error: %s\n" % (self.prog, one_line))


# ---------------------------------------------------------------------------
# Scenarios the C core refuses
# ---------------------------------------------------------------------------
#: FfcoreError class name -> scenario field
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


def scenario_refused(err, option: str = "--scenario") -> UsageError:
    """The UsageError of a scenario the C core refuses: its field, the message, the status."""
    return UsageError(option, "%s: %s [%s]" % (scenario_field(err), err, status_tag(err)))


def preflight(sc, avoidance: bool) -> None:
    """Give scenario ``sc`` to the C guidance object (ff_guidance_init, no planning): an
    FfcoreError here is a scenario the C core refuses, found before any run or output."""
    from . import closedloop, core

    core.Guidance(core.Orbit(sc.orbit.sma, sc.orbit.ecc, sc.mu), closedloop.guidance_config(sc, avoidance))


# ---------------------------------------------------------------------------
# Running a handler
# ---------------------------------------------------------------------------
def status_tag(err) -> str:
    """The C status name of an FfcoreError, for a message (``code N`` when it has none)."""
    return err.status_name or "code %d" % err.code


def run_handler(command: str, handler: Callable[[argparse.Namespace], int], args: argparse.Namespace) -> int:
    """Run a subcommand's handler; a UsageError, an OSError or a C status it lets through is
    one line on stderr (``ffcore COMMAND: error: ...``) and exit status 2."""
    try:
        return int(handler(args))
    except UsageError as err:
        message = str(err)
    except OSError as err:  # a file or folder the command could not read or write
        where = err.filename if err.filename is not None else "(file)"
        message = "cannot access %r: %s" % (where, err.strerror or err)
    except Exception as err:  # noqa: BLE001 - only the C core's statuses are turned into exit 2
        from .core import FfcoreError

        if not isinstance(err, FfcoreError):
            raise
        message = "%s [%s]" % (err, status_tag(err))
    sys.stderr.write("ffcore %s: error: %s\n" % (command, " ".join(message.split())))
    return 2
