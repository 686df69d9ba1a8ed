#!/usr/bin/env python3
"""Golden replay: run the golden executables of one build, compare their output with that
build's baseline exactly (tests/golden/README.md).

Run from the source directory (input names in the output are relative to it), as the ctest
test `golden` does:

    golden.py --build-id=ID --baseline=FILE --output=FILE [--emulator-arg=ARG ...]
              [--harness=NAME=EXE ...] [--cases=EXE] [--dump=EXE | --dump-output=FILE]
              [--describe=TEXT]

Sections, in this order: the long cases (--cases), every harness in name order replaying
tests/fuzz/corpus/<NAME>/* then tests/fuzz/crashes/<NAME>-* (each list sorted by name), and the
validation dump (--dump runs it; --dump-output reads the dump a firmware run left, for the
Cortex-M images). A program that fails (a harness invariant aborts, the dump reports a failed
call) fails the test. The output is written to --output, then compared with --baseline line by
line, after the baseline's header lines ("# ..."): on a difference the first ones are printed
(section, case, expected, got) with the count, and the exit status is 1. A missing baseline
fails too, saying how to make one.

FF_GOLDEN_UPDATE=1 in the environment: write the output as the new baseline instead (with a
header naming the commit and the c/ tree it was made from); refused while c/ has uncommitted
changes, since a baseline must describe a committed C core.
"""
import argparse
import glob
import os
import platform
import subprocess
import sys
import time

MAX_SHOWN = 12
TIMEOUT_S = 1500


def run_section(name, cmd, out_lines):
    """Run cmd, append '@@ name' and its stdout lines to out_lines; return an error string or None."""
    t0 = time.monotonic()
    try:
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        return f"{name}: timed out after {TIMEOUT_S} s"
    except OSError as exc:
        return f"{name}: cannot run {cmd[0]}: {exc}"
    text = proc.stdout.decode("utf-8", errors="replace").replace("\r\n", "\n")
    lines = text.splitlines()
    out_lines.append(f"@@ {name}")
    out_lines.extend(lines)
    sys.stdout.write(f"golden: {name}: {len(lines)} lines, {time.monotonic() - t0:.1f} s\n")
    if proc.returncode != 0:
        err = proc.stderr.decode("utf-8", errors="replace").strip().splitlines()
        last = next((l for l in reversed(lines) if l.startswith("== ")), "(before the first input)")
        return (f"{name}: exit status {proc.returncode} after {last}:\n    "
                + "\n    ".join(err[-8:] if err else ["(no message on stderr)"]))
    return None


def harness_inputs(name):
    corpus = sorted(p for p in glob.glob(f"tests/fuzz/corpus/{name}/*") if os.path.isfile(p))
    crashes = sorted(p for p in glob.glob(f"tests/fuzz/crashes/{name}-*") if os.path.isfile(p))
    return corpus + crashes


def collect(args):
    """Every section's output lines, the number of cases, and the list of failures."""
    emu = list(args.emulator_arg)
    lines, errors = [], []
    if args.cases:
        err = run_section("golden_cases", emu + [args.cases], lines)
        errors += [err] if err else []
    for spec in sorted(args.harness):
        name, exe = spec.split("=", 1)
        inputs = harness_inputs(name)
        if not inputs:
            errors.append(f"{name}: no corpus or crash input found (run from the source directory)")
            continue
        err = run_section(name, emu + [exe] + inputs, lines)
        errors += [err] if err else []
    if args.dump:
        err = run_section("validation_dump", emu + [args.dump], lines)
        errors += [err] if err else []
    elif args.dump_output:
        with open(args.dump_output, encoding="utf-8", errors="replace") as f:
            lines.append("@@ validation_dump")
            lines.extend(f.read().replace("\r\n", "\n").splitlines())
    return lines, errors


def blocks(lines):
    """Ordered (section, case) -> lines; a case starts at '== <name>', a section at '@@ <name>'."""
    out, key, section = {}, None, ""
    for line in lines:
        if line.startswith("@@ "):
            section, key = line[3:], (line[3:], "")
            out[key] = []
        elif line.startswith("== "):
            key = (section, line[3:])
            out[key] = []
        elif key is not None:
            out[key].append(line)
    return out


def first_value(exp_line, got_line):
    """', value k' of the first differing value after the line's label (1-based), if any."""
    ev, gv = exp_line.split(": ", 1)[-1].split(), got_line.split(": ", 1)[-1].split()
    k = next((k for k in range(min(len(ev), len(gv))) if ev[k] != gv[k]), None)
    return f", value {k + 1}" if k is not None else ""


def compare(expected, got):
    """Print the first differences; return the number of differing lines (0: identical)."""
    exp_b, got_b = blocks(expected), blocks(got)
    shown, ndiff, ncases = 0, 0, 0

    def show(text):
        nonlocal shown
        if shown < MAX_SHOWN:
            print(text)
        shown += 1

    for key in exp_b:
        case = f"{key[0]} / {key[1] or '(section)'}"
        if key not in got_b:
            ndiff += len(exp_b[key]) + 1
            ncases += 1
            show(f"MISSING case {case} ({len(exp_b[key])} lines in the baseline)")
            continue
        e, g = exp_b[key], got_b[key]
        bad = [i for i in range(max(len(e), len(g))) if i >= len(e) or i >= len(g) or e[i] != g[i]]
        if bad:
            ncases += 1
            ndiff += len(bad)
            i = bad[0]
            show(f"DIFF {case}: {len(bad)} line(s), first at line {i + 1} of the case"
                 f"{first_value(e[i], g[i]) if (i < len(e) and i < len(g)) else ''}\n"
                 f"  expected: {e[i] if i < len(e) else '(no line)'}\n"
                 f"  got:      {g[i] if i < len(g) else '(no line)'}")
    for key in got_b:
        if key not in exp_b:
            ndiff += len(got_b[key]) + 1
            ncases += 1
            show(f"EXTRA case {key[0]} / {key[1] or '(section)'} ({len(got_b[key])} lines, not in the baseline)")
    if ndiff:
        more = f" (first {MAX_SHOWN} shown)" if shown > MAX_SHOWN else ""
        print(f"golden: {ndiff} differing line(s) in {ncases} case(s){more}")
    return ndiff


def git(*cmd):
    try:
        return subprocess.run(["git", *cmd], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              check=True).stdout.decode().rstrip()
    except (OSError, subprocess.CalledProcessError):
        return None


def host_note(args):
    """Where the programs ran: libm's results depend on the C library and, on x86-64, on whether
    the CPU has FMA (glibc picks FMA variants of sin, cos, ... at run time)."""
    if args.emulator_arg:
        return "emulated: " + " ".join(args.emulator_arg)
    if args.dump_output:
        return "a firmware run's output, read from a file (see build:)"
    libc = " ".join(platform.libc_ver())
    flags = ""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            cpu = next((l for l in f if l.startswith("flags")), "").split()
        flags = ", CPU FMA " + ("yes" if "fma" in cpu else "no") if cpu else ""
    except OSError:
        pass
    return f"{platform.machine()}, {libc}{flags}"


def update(args, lines):
    dirty = git("status", "--porcelain", "--", "c")
    if dirty:
        print("golden: FAILED: not updating the baseline: c/ has uncommitted changes (a baseline "
              "describes a committed C core):\n" + dirty)
        return 1
    head = git("rev-parse", "HEAD") or "unknown (not a git checkout)"
    tree = git("rev-parse", "HEAD:c") or "unknown"
    last_c = git("log", "-1", "--format=%H", "--", "c") or "unknown"
    others = git("status", "--porcelain", "--", ".", ":!tests/golden/baseline")
    paths = [l[3:] for l in others.splitlines()] if others else []
    note = (f", plus uncommitted changes outside c/ in {', '.join(paths[:5])}"
            f"{f' and {len(paths) - 5} more paths' if len(paths) > 5 else ''}") if paths else ""
    header = [f"# ffcore golden baseline of build {args.build_id} (tests/golden/README.md)",
              f"# generated at commit {head}{note}",
              f"# C core: c/ tree {tree}, last changed by commit {last_c}",
              f"# build: {args.describe}",
              f"# host: {host_note(args)}",
              "# regenerate: scripts/golden.sh --update " + args.build_id]
    os.makedirs(os.path.dirname(os.path.abspath(args.baseline)), exist_ok=True)
    with open(args.baseline, "w", encoding="utf-8") as f:
        f.write("\n".join(header + lines) + "\n")
    print(f"golden: baseline written: {args.baseline} ({len(lines)} lines, "
          f"{os.path.getsize(args.baseline)} bytes)")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build-id", required=True)
    ap.add_argument("--baseline", required=True)
    ap.add_argument("--output", required=True)
    ap.add_argument("--emulator-arg", action="append", default=[])
    ap.add_argument("--harness", action="append", default=[], help="NAME=EXE")
    ap.add_argument("--cases")
    ap.add_argument("--dump")
    ap.add_argument("--dump-output")
    ap.add_argument("--describe", default="")
    args = ap.parse_args()

    t0 = time.monotonic()
    lines, errors = collect(args)
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    with open(args.output, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    ncases = sum(1 for l in lines if l.startswith("== "))
    nsections = sum(1 for l in lines if l.startswith("@@ "))
    print(f"golden: {args.build_id}: {nsections} sections, {ncases} cases, {len(lines)} lines in {args.output} "
          f"({time.monotonic() - t0:.1f} s)")
    if errors:
        print("golden: FAILED: " + "\n  ".join(errors))
        return 1
    if os.environ.get("FF_GOLDEN_UPDATE") == "1":
        return update(args, lines)
    if not os.path.isfile(args.baseline):
        print(f"golden: FAILED: no baseline for build {args.build_id}: {args.baseline} is missing. "
              f"Generate it at a commit whose C core is the reference: "
              f"scripts/golden.sh --update {args.build_id} (tests/golden/README.md)")
        return 1
    with open(args.baseline, encoding="utf-8") as f:
        expected = f.read().splitlines()
    header = []
    while expected and expected[0].startswith("# "):
        header.append(expected.pop(0))
    if compare(expected, lines):
        print(f"golden: FAILED: build {args.build_id} differs from {args.baseline}; full output in "
              f"{args.output}")
        print("golden: baseline " + next((h[2:] for h in header if h.startswith("# host:")), "host: (not recorded)")
              + f"; this run: host: {host_note(args)}")
        return 1
    print(f"golden: {args.build_id}: identical to {args.baseline} ({len(expected)} lines)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
