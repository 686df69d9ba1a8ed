#!/usr/bin/env bash
# libFuzzer harnesses of tests/fuzz (issue 5): build with clang -fsanitize=fuzzer,address,undefined
# (the library too: build/fuzz), then run each harness for SECONDS (default 60) on a copy of its
# seed corpus tests/fuzz/corpus/<harness>/ (new inputs go to build/fuzz/corpus/<harness>/, the repo
# corpus is not modified) and print libFuzzer's final stats (executions, coverage, features).
# A crash, sanitizer report or failed invariant is recorded and fuzzing continues (fork mode);
# at the end each distinct failure is printed with its smallest input, copied to
# tests/fuzz/crashes/<harness>-<hash of the message with its numbers removed> (an existing
# reproducer of the same failure is kept), and the script exits non-zero.
# Stats line per harness (libFuzzer fork mode): #executions: cov: edges ft: features corp: inputs.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]   (default: 60 s, every tests/fuzz/fuzz_*.c)
# FZ_BUILD_DIR=DIR builds and works in DIR instead of build/fuzz (two runs side by side).
# Needs clang's libFuzzer runtime (Debian: clang-14 ships it in libclang-rt-14-dev or clang-14).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds="${1:-60}"
shift || true
jobs="$(nproc 2>/dev/null || echo 2)"
build="${FZ_BUILD_DIR:-$here/build/fuzz}"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
warn="-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wstrict-prototypes -Wmissing-prototypes
      -Wdouble-promotion -Wundef -Werror"

cmake -S . -B "$build/lib" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-clang.cmake \
      -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g -fsanitize=fuzzer-no-link $san" \
      -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF >/dev/null
cmake --build "$build/lib" -j "$jobs" --target ffcore >/dev/null

harnesses=("$@")
if [ "${#harnesses[@]}" -eq 0 ]; then
  for src in tests/fuzz/fuzz_*.c; do harnesses+=("$(basename "$src" .c)"); done
fi
for h in "${harnesses[@]}"; do
  # shellcheck disable=SC2086
  clang -std=c99 -O1 -g -fsanitize=fuzzer $san $warn -Ic/include -I"$build/lib/generated/include" \
        "tests/fuzz/$h.c" "$build/lib/libffcore.a" -lm -o "$build/$h"
done
[ "$seconds" = "0" ] && { echo "fuzz.sh: built ${harnesses[*]} in $build"; exit 0; }

mkdir -p tests/fuzz/crashes
failed=()
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"
  arts="$build/crashes/$h"
  rm -rf "$arts"
  mkdir -p "$work" "$arts"
  if [ -d "tests/fuzz/corpus/$h" ]; then cp -n "tests/fuzz/corpus/$h"/* "$work"/ 2>/dev/null || true; fi
  log="$build/$h.log"
  echo "== $h: ${seconds} s =="
  # Fork mode with -ignore_crashes: a failing input is recorded and fuzzing goes on, so one
  # run reports every distinct failure, not only the first.
  set +e
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" ASAN_OPTIONS="detect_leaks=1" \
    "$build/$h" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
      -max_total_time="$seconds" -max_len=512 -timeout=20 -rss_limit_mb=4096 \
      -artifact_prefix="$arts/" "$work" >"$log" 2>&1
  rc=$?
  set -e
  last="$(grep -E '^#[0-9]+: cov:' "$log" | tail -n 1)"
  echo "$h: ${last:-no stats line (see $log)}"
  # Distinct failures: replay each recorded input, group by its first report line with the
  # numbers taken out, keep the smallest input of each group as tests/fuzz/crashes/<harness>-<n>.
  ncrash=0
  if compgen -G "$arts/*" >/dev/null; then
    while IFS='|' read -r key file msg; do
      ncrash=$((ncrash + 1))
      dest="tests/fuzz/crashes/$h-$(printf '%s' "$key" | sha1sum | cut -c1-10)"
      known=""
      if [ -e "$dest" ]; then
        known=" (known: kept the reproducer already there)"
      else
        cp "$file" "$dest"
      fi
      echo "  FAILURE$known: $msg"
      echo "           reproducer: $dest ($(stat -c %s "$dest") bytes): $build/$h $dest"
    done < <(for a in "$arts"/*; do
               m="$("$build/$h" "$a" 2>&1 | grep -m1 -E 'FUZZ INVARIANT FAILED|runtime error|ERROR: (Address|Leak|Undefined)Sanitizer|ERROR: libFuzzer: (timeout|out-of-memory)' || true)"
               m="${m:-no report on replay}"
               m="${m//|/!}"
               k="$(printf '%s' "$m" | sed -E 's/==[0-9]+==//; s/-(inf|nan)/\1/g; s/0x[0-9a-f]+//g; s/[-+]?[0-9]+(\.[0-9]*)?(e[-+]?[0-9]+)?//g')"
               printf '%s|%08d|%s|%s\n' "$k" "$(stat -c %s "$a")" "$a" "$m"
             done | sort -t'|' -k1,1 -k2,2n | awk -F'|' '!seen[$1]++ { print $1 "|" $3 "|" $4 }')
  fi
  if [ "$ncrash" -ne 0 ] || { [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; }; then
    failed+=("$h($ncrash)")
  fi
done
if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzz.sh: FAILED: ${failed[*]} distinct failures (reproducers in tests/fuzz/crashes/, logs in $build)" >&2
  exit 1
fi
echo "fuzz.sh: ${#harnesses[@]} harnesses, ${seconds} s each, no crash, sanitizer report or invariant failure"
