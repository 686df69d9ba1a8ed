#!/usr/bin/env bash
# The whole C test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang) and
# under valgrind memcheck (issue 5). Zero reports required: any sanitizer report aborts the
# test (-fno-sanitize-recover=all), any memcheck error or leak fails it (--error-exitcode=1).
#   build/asan       clang -O1 -g -fsanitize=address,undefined, ctest
#   build/valgrind   gcc -O1 -g, every test executable under valgrind memcheck
# The script tests (check_symbols*, consumer_install) check the plain library and the
# installed package, not memory safety: they are excluded here (scripts/test.sh runs them).
# Usage: scripts/sanitize.sh [asan|valgrind|all]   (default all)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
what="${1:-all}"
jobs="$(nproc 2>/dev/null || echo 2)"
script_tests='^(check_symbols|check_symbols_selftest|consumer_install)$'
start=$(date +%s)

run_asan() {
  local build=build/asan
  local flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  echo "== ASan + UBSan (clang): $build =="
  cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-clang.cmake \
        -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="$flags" \
        -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
        -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build" -j "$jobs"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir "$build" --output-on-failure -j "$jobs" -E "$script_tests"
}

run_valgrind() {
  local build=build/valgrind
  command -v valgrind >/dev/null || { echo "sanitize.sh: valgrind not found (Debian package valgrind)" >&2; exit 1; }
  echo "== valgrind memcheck (gcc -O1 -g): $build =="
  cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-gcc.cmake \
        -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g" \
        -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build" -j "$jobs"
  local failed=0 n=0 exe
  for exe in "$build"/tests/c/test_*; do
    [ -x "$exe" ] || continue
    n=$((n + 1))
    if valgrind --tool=memcheck --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=all \
         --track-origins=yes --quiet "$exe" >"$exe.valgrind.log" 2>&1; then
      echo "valgrind: $(basename "$exe"): 0 errors ($(tail -n 1 "$exe.valgrind.log"))"
    else
      failed=$((failed + 1))
      echo "valgrind: $(basename "$exe"): FAILED (log $exe.valgrind.log)" >&2
      tail -n 40 "$exe.valgrind.log" >&2
    fi
  done
  if [ "$n" -eq 0 ]; then echo "sanitize.sh: no test executables in $build" >&2; exit 1; fi
  if [ "$failed" -ne 0 ]; then echo "sanitize.sh: valgrind: $failed of $n tests failed" >&2; exit 1; fi
  echo "valgrind: $n tests, 0 errors"
}

case "$what" in
  asan) run_asan ;;
  valgrind) run_valgrind ;;
  all) run_asan; run_valgrind ;;
  *) echo "usage: scripts/sanitize.sh [asan|valgrind|all]" >&2; exit 2 ;;
esac
echo "sanitize.sh: $what: zero sanitizer/memcheck reports ($(( $(date +%s) - start )) s)"
