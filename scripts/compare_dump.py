#!/usr/bin/env python3
"""Compare two ffcore validation dumps (firmware/main.c output) figure by figure.

    compare_dump.py HOST_DUMP TARGET_DUMP [--rel 1e-12] [--label NAME]
    compare_dump.py --self-test

A dump has lines ``fig <name> <value>``, optional ``scale <group> <value>``, ``fail <what>
<status>`` for a call that did not return FF_OK, and a closing ``end <figures> <failures>``.
Other lines (banners, semihosting noise) are ignored.

Tolerance. Every figure must agree to ``rel`` (default 1e-12) relative to its reference
magnitude ``max(|host value|, group scale)``:
  * a scalar figure (name not ending in ``[k]``) is measured against itself: plain relative
    error;
  * a component of a vector ``group[k]`` is measured against the largest host component of
    that vector (normwise relative error). Components that are zero in exact arithmetic
    (the out-of-plane thrust of an in-plane manoeuvre, the zero entries of the target state)
    come out as rounding noise of the vector's size, 1e-16 of it or so, whose relative
    value means nothing; the vector as a whole is what the algorithms are accurate for;
  * a ``scale`` line replaces that magnitude for its group, for figures that are themselves
    ~0 (final errors of a plan, measured against the size of the target state).
Both dumps must hold the same figures in the same order, end with ``end`` and report no
failed call. Exit status 0 when they agree, 1 otherwise; the last line says which.
"""
import argparse
import math
import re
import sys

_INDEX = re.compile(r"^(.*)\[\d+\]$")


def parse(text, where):
    figs, scales, fails, end = [], {}, [], None
    for lineno, line in enumerate(text.splitlines(), 1):
        parts = line.split()
        if not parts:
            continue
        kind = parts[0]
        try:
            if kind == "fig" and len(parts) == 3:
                figs.append((parts[1], float(parts[2])))
            elif kind == "scale" and len(parts) == 3:
                scales[parts[1]] = float(parts[2])
            elif kind == "fail" and len(parts) == 3:
                fails.append(f"{parts[1]} (status {parts[2]})")
            elif kind == "end" and len(parts) == 3:
                end = (int(parts[1]), int(parts[2]))
        except ValueError:
            raise SystemExit(f"{where}:{lineno}: cannot parse {line!r}")
    return figs, scales, fails, end


def group_of(name):
    m = _INDEX.match(name)
    return m.group(1) if m else name


def compare(host_text, target_text, rel=1e-12, label="target", out=sys.stdout):
    """Return (ok, max_rel_diff, worst_name, nfigures)."""
    h_figs, h_scales, h_fails, h_end = parse(host_text, "host")
    t_figs, _t_scales, t_fails, t_end = parse(target_text, label)
    problems = []
    for who, fails, end, figs in (("host", h_fails, h_end, h_figs),
                                  (label, t_fails, t_end, t_figs)):
        if end is None:
            problems.append(f"{who} dump has no 'end' line (truncated or crashed)")
        elif end != (len(figs), len(fails)):
            problems.append(f"{who} dump 'end {end[0]} {end[1]}' does not match its "
                            f"{len(figs)} figures and {len(fails)} failures")
        for f in fails:
            problems.append(f"{who}: call failed: {f}")
    if not h_figs:
        problems.append("host dump has no figures")
    h_names = [n for n, _ in h_figs]
    t_names = [n for n, _ in t_figs]
    if h_names != t_names:
        missing = [n for n in h_names if n not in set(t_names)]
        extra = [n for n in t_names if n not in set(h_names)]
        problems.append(f"figure names differ: missing on {label} {missing[:5]}, "
                        f"extra {extra[:5]}" + ("" if missing or extra else " (order)"))
    # reference magnitude per group: declared scale, else the largest host |value|
    group_ref = {}
    for name, v in h_figs:
        g = group_of(name)
        group_ref[g] = max(group_ref.get(g, 0.0), abs(v))
    group_ref.update(h_scales)
    worst, worst_name = 0.0, ""
    t_map = dict(t_figs)
    for name, hv in h_figs:
        if name not in t_map:
            continue
        tv = t_map[name]
        if not (math.isfinite(hv) and math.isfinite(tv)):
            problems.append(f"{name}: non-finite value host {hv!r} {label} {tv!r}")
            continue
        ref = max(abs(hv), group_ref[group_of(name)])
        d = abs(tv - hv)
        r = 0.0 if d == 0.0 else (d / ref if ref > 0.0 else math.inf)
        if r > worst:
            worst, worst_name = r, name
        if r > rel:
            problems.append(f"{name}: host {hv:.17g} {label} {tv:.17g} "
                            f"diff {d:.3g} = {r:.3g} of {ref:.3g} > {rel:g}")
    for p in problems:
        print(f"compare_dump: {p}", file=out)
    ok = not problems
    print(f"compare_dump: {label}: {len(h_figs)} figures, max relative difference "
          f"{worst:.3g}" + (f" ({worst_name})" if worst_name else "") +
          f", tolerance {rel:g}: {'OK' if ok else 'FAIL'}", file=out)
    return ok, worst, worst_name, len(h_figs)


def self_test():
    import io
    base = ("banner\nfig a.J 1.0\nfig a.v[0] 2.0\nfig a.v[1] 1e-20\nfig a.err[0] 1e-10\n"
            "scale a.err 1000\nend 4 0\n")
    cases = [
        ("identical", base, True),
        ("scalar +2e-12", base.replace("fig a.J 1.0", "fig a.J 1.000000000002"), False),
        ("scalar +5e-13", base.replace("fig a.J 1.0", "fig a.J 1.0000000000005"), True),
        ("~0 component within the vector's floor",
         base.replace("a.v[1] 1e-20", "a.v[1] 1e-12"), True),
        ("~0 component above the vector's floor",
         base.replace("a.v[1] 1e-20", "a.v[1] 1e-11"), False),
        ("scaled error within 1e-12 of 1000", base.replace("a.err[0] 1e-10", "a.err[0] 5e-10"),
         True),
        ("scaled error above", base.replace("a.err[0] 1e-10", "a.err[0] 2e-9"), False),
        ("missing figure", base.replace("fig a.v[1] 1e-20\n", "").replace("end 4", "end 3"),
         False),
        ("failed call", base.replace("end 4 0", "fail a.plan 11\nend 4 1"), False),
        ("truncated", base.replace("end 4 0\n", ""), False),
        ("nan", base.replace("fig a.J 1.0", "fig a.J nan"), False),
    ]
    bad = 0
    for what, target, want in cases:
        ok, *_ = compare(base, target, label="selftest", out=io.StringIO())
        if ok != want:
            bad += 1
            print(f"FAIL {what}: got {ok}, expected {want}")
    print(f"{len(cases) - bad} passed, {bad} failed")
    return 0 if bad == 0 else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("host", nargs="?")
    ap.add_argument("target", nargs="?")
    ap.add_argument("--rel", type=float, default=1e-12)
    ap.add_argument("--label", default="target")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.host or not a.target:
        ap.error("HOST_DUMP and TARGET_DUMP are required")
    with open(a.host, encoding="utf-8", errors="replace") as f:
        host = f.read()
    with open(a.target, encoding="utf-8", errors="replace") as f:
        target = f.read()
    ok, *_ = compare(host, target, rel=a.rel, label=a.label)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
