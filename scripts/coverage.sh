#!/usr/bin/env bash
# Branch coverage of c/src by the C test suite (issue 5): gcc --coverage build in
# build/coverage, ctest, then gcovr (installed in .venv: pip install gcovr). Prints the
# branch and line figures and writes
#   build/coverage/index.html            HTML report, per-line branch detail
#   build/coverage/branches.txt          gcovr text report (branch metric, missing branches per file)
#   build/coverage/uncovered_branches.txt every uncovered branch: file:line, function, branch, source
#   build/coverage/coverage.json         gcovr JSON (input of the list above)
# FF_COVERAGE_BUILD_DIR=DIR builds in DIR instead of build/coverage (reports go there too).
# Exit status 0 whatever the figure; FF_COVERAGE_FAIL_UNDER=95 makes it fail below 95 %.
# The script tests (check_symbols*, consumer_install) do not exercise the instrumented
# library and are excluded.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
gcovr="$here/.venv/bin/gcovr"
[ -x "$gcovr" ] || { echo "coverage.sh: gcovr not found in .venv (.venv/bin/pip install gcovr)" >&2; exit 1; }
jobs="$(nproc 2>/dev/null || echo 2)"
build="${FF_COVERAGE_BUILD_DIR:-build/coverage}"
out="$build"
find "$build" -name '*.gcda' -delete 2>/dev/null || true
cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-gcc.cmake \
      -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O0 -g --coverage" \
      -DCMAKE_EXE_LINKER_FLAGS="--coverage" -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" \
      -E '^(check_symbols|check_symbols_selftest|consumer_install)$'

common=(--root "$here" --filter "$here/c/src/" --object-directory "$build"
        --exclude-unreachable-branches --gcov-executable gcov)
# Search path = this build directory only: by default gcovr reads every .gcda under --root,
# so another coverage build in build/ (same sources) would be merged in.
"$gcovr" "${common[@]}" --json-pretty -o "$out/coverage.json" \
  --txt "$out/branches.txt" --txt-metric branch \
  --html-details "$out/index.html" "$build" >/dev/null

"$here/.venv/bin/python" - "$out/coverage.json" "$out/uncovered_branches.txt" "$here" <<'PY'
import json, sys, collections, os
data = json.load(open(sys.argv[1]))
root = sys.argv[3]
tot = cov = ltot = lcov = 0
rows = collections.OrderedDict()
for f in sorted(data["files"], key=lambda f: f["file"]):
    src = open(os.path.join(root, f["file"])).read().splitlines()
    for ln in f["lines"]:
        if ln.get("gcovr/noncode"):
            continue
        ltot += 1
        lcov += ln["count"] > 0
        for i, br in enumerate(ln.get("branches", [])):
            tot += 1
            if br["count"] > 0:
                cov += 1
            else:
                key = (f["file"], ln.get("function_name", "?"))
                rows.setdefault(key, []).append((ln["line_number"], i, src[ln["line_number"] - 1].strip()))
with open(sys.argv[2], "w") as o:
    o.write("Uncovered branches of c/src (gcovr, gcc --coverage, C test suite)\n")
    o.write("branch coverage %d/%d = %.2f %%\n\n" % (cov, tot, 100.0 * cov / max(tot, 1)))
    for (fn, func), items in rows.items():
        o.write("%s: %s (%d)\n" % (fn, func, len(items)))
        for line, i, text in items:
            o.write("  %s:%d branch %d: %s\n" % (fn, line, i, text))
print("coverage.sh: c/src lines %d/%d = %.2f %%" % (lcov, ltot, 100.0 * lcov / max(ltot, 1)))
print("coverage.sh: c/src branches %d/%d = %.2f %% (uncovered: %s)" % (cov, tot, 100.0 * cov / max(tot, 1), sys.argv[2]))
with open(os.path.join(os.path.dirname(sys.argv[1]), "branch_percent"), "w") as o:
    o.write("%.2f\n" % (100.0 * cov / max(tot, 1)))
PY
echo "coverage.sh: reports in $out (index.html, branches.txt, uncovered_branches.txt)"
if [ -n "${FF_COVERAGE_FAIL_UNDER:-}" ]; then
  pct="$(cat "$out/branch_percent")"
  if awk -v p="$pct" -v m="$FF_COVERAGE_FAIL_UNDER" 'BEGIN { exit !(p < m) }'; then
    echo "coverage.sh: branch coverage $pct % is below $FF_COVERAGE_FAIL_UNDER %" >&2
    exit 1
  fi
fi
