#!/usr/bin/env bash
# Run every ffcore test: set-up (idempotent), the C suite under gcc and clang with
# warnings as errors and under gcc with FF_REAL=float (ctest, including the installed-package
# consumer test and the golden replay, which compares every status and output of the fuzz
# corpus, the long planner cases and the validation dump bit for bit with the build's baseline
# in tests/golden/baseline/), the C suite under ASan+UBSan and under valgrind memcheck, a short
# run of every fuzz harness (tests/fuzz/README.md), the C suite on two emulated Linux targets
# (one big-endian) and the Cortex-M firmware comparison (docs/targets.md; golden baselines
# there too), the flight evidence report, then the Python suite (pytest). Extra arguments go to
# pytest (e.g. --runslow).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh

jobs="$(nproc 2>/dev/null || echo 2)"
# FF_REAL=float: the tests written for both precisions, the validation dump and the golden
# replay (tests/c/CMakeLists.txt FF_FLOAT_TESTS); the benchmarks are double-only.
for run in gcc clang gcc-float; do
  compiler="${run%-float}"
  real=double
  bench=ON
  if [ "$compiler" != "$run" ]; then real=float; bench=OFF; fi
  build="build/test-$run"
  echo "== C tests ($compiler, FF_REAL=$real) =="
  cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="toolchains/host-$compiler.cmake" \
        -DCMAKE_BUILD_TYPE=Release -DFF_REAL="$real" -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH="$bench" >/dev/null
  cmake --build "$build" -j "$jobs"
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
done

echo "== C tests under AddressSanitizer + UndefinedBehaviorSanitizer (clang) and valgrind memcheck (gcc) =="
bash scripts/sanitize.sh all

echo "== Fuzzing: a short run of every libFuzzer harness (tests/fuzz, 45 s each) =="
# Fails when the fuzzer runtime is missing (no silent skip) and on any failure except the
# documented open findings of tests/fuzz/open_findings.txt (--expect-open).
bash scripts/fuzz.sh --expect-open 45

echo "== Cross targets: aarch64 and big-endian powerpc under qemu-user, Cortex-M4F/M7 firmware =="
bash scripts/cross_test.sh aarch64-linux-gnu powerpc-linux-gnu cortex-m4f cortex-m7

echo "== Flight evidence: footprint, stack budget, dependencies on 7 targets, MISRA/cppcheck/clang-tidy, float =="
mkdir -p build && bash scripts/flight_report.sh > build/flight-report.log
echo "flight report written: build/flight-report/report.md"

echo "== Python tests =="
set +e
.venv/bin/python -m pytest tests/python -q "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "test.sh: pytest collected no tests: treated as a failure" >&2
  exit 1
fi
exit "$rc"
