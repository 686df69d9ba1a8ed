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
# Usage: scripts/fuzz.sh [--expect-open] [SECONDS] [HARNESS...]   (default: 60 s, every tests/fuzz/fuzz_*.c)
# --expect-open (the CI step of scripts/test.sh): a failure listed in tests/fuzz/open_findings.txt
# (harness and hash) is reported as EXPECTED and does not fail the run, but only if every failing
# input of that group was flagged by its harness as inside the documented domain of that open
# finding (the harness prints "FUZZ KNOWN OPEN: ..."); any other failure still fails.
# FZ_BUILD_DIR=DIR builds and works in DIR instead of build/fuzz (two runs side by side).
# Needs clang's libFuzzer runtime (Debian: libclang-rt-14-dev); without it the script stops with
# exit status 2 and says so (a probe harness is linked first), it never skips silently.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
expect_open=0
if [ "${1:-}" = "--expect-open" ]; then expect_open=1; shift; fi
seconds="${1:-60}"
shift || true
open_list="$here/tests/fuzz/open_findings.txt"
jobs="$(nproc 2>/dev/null || echo 2)"
build="${FZ_BUILD_DIR:-$here/build/fuzz}"
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
warn="-Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wstrict-prototypes -Wmissing-prototypes
      -Wdouble-promotion -Wundef -Werror"

# No fuzzer runtime, no fuzzing: say so and fail (a CI machine must not skip this silently).
command -v clang >/dev/null 2>&1 || { echo "fuzz.sh: FAILED: clang not found (scripts/setup.sh installs it)" >&2; exit 2; }
mkdir -p "$build"
printf '#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n' \
  > "$build/probe.c"
if ! clang -fsanitize=fuzzer,address,undefined "$build/probe.c" -o "$build/probe" >"$build/probe.log" 2>&1; then
  echo "fuzz.sh: FAILED: clang cannot link -fsanitize=fuzzer,address,undefined (libFuzzer runtime" \
       "missing? Debian: apt-get install libclang-rt-14-dev, which scripts/setup.sh does); see $build/probe.log" >&2
  exit 2
fi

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
  clang -std=c99 -O1 -g -ffp-contract=off -fsanitize=fuzzer $san $warn -Ic/include -I"$build/lib/generated/include" \
        "tests/fuzz/$h.c" "$build/lib/libffcore.a" -lm -o "$build/$h"
done
[ "$seconds" = "0" ] && { echo "fuzz.sh: built ${harnesses[*]} in $build"; exit 0; }

mkdir -p tests/fuzz/crashes
failed=()
expected=()
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"
  arts="$build/crashes/$h"
  rm -rf "$arts"
  mkdir -p "$work" "$arts"
  if [ -d "tests/fuzz/corpus/$h" ]; then cp -n "tests/fuzz/corpus/$h"/* "$work"/ 2>/dev/null || true; fi
  log="$build/$h.log"
  echo "== $h: ${seconds} s =="
  # Regression replay: every saved reproducer of this harness that is not listed as open must
  # pass (fixed findings and fixed harness false alarms stay fixed).
  for rep in tests/fuzz/crashes/"$h"-*; do
    [ -f "$rep" ] || continue
    rid="${rep#tests/fuzz/crashes/$h-}"
    if [ -f "$open_list" ] && awk -v h="$h" -v id="$rid" '$1 == h && $2 == id { found = 1 } END { exit !found }' "$open_list"; then
      continue
    fi
    if ! "$build/$h" "$rep" >"$build/replay.log" 2>&1; then
      echo "  REGRESSION: saved reproducer $rep fails again: $(grep -m1 -E 'FUZZ INVARIANT FAILED|runtime error|ERROR:' "$build/replay.log" || echo 'see the replay log')"
      failed+=("$h(replay $rid)")
    fi
  done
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
  nexpected=0
  if compgen -G "$arts/*" >/dev/null; then
    while IFS='|' read -r key file msg allopen; do
      id="$(printf '%s' "$key" | sha1sum | cut -c1-10)"
      dest="tests/fuzz/crashes/$h-$id"
      known=""
      if [ -e "$dest" ]; then
        known=" (known: kept the reproducer already there)"
      else
        cp "$file" "$dest"
      fi
      listed=""
      if [ -f "$open_list" ]; then
        listed="$(awk -v h="$h" -v id="$id" '$1 == h && $2 == id { $1 = ""; $2 = ""; sub(/^ +/, ""); print; exit }' "$open_list")"
      fi
      if [ "$expect_open" -eq 1 ] && [ -n "$listed" ] && [ "$allopen" = "1" ]; then
        nexpected=$((nexpected + 1))
        echo "  EXPECTED (open finding: $listed): $msg"
      else
        ncrash=$((ncrash + 1))
        if [ -n "$listed" ] && [ "$allopen" != "1" ]; then
          known="$known (listed as open, but some inputs lie outside the finding's documented domain)"
        fi
        echo "  FAILURE$known: $msg"
      fi
      echo "           reproducer: $dest ($(stat -c %s "$dest") bytes): $build/$h $dest"
    done < <(for a in "$arts"/*; do
               r="$("$build/$h" "$a" 2>&1 || true)"
               m="$(printf '%s\n' "$r" | grep -m1 -E 'FUZZ INVARIANT FAILED|runtime error|ERROR: (Address|Leak|Undefined)Sanitizer|ERROR: libFuzzer: (timeout|out-of-memory)' || true)"
               m="${m:-no report on replay}"
               m="${m//|/!}"
               o=0
               if printf '%s\n' "$r" | grep -q '^FUZZ KNOWN OPEN:'; then o=1; fi
               k="$(printf '%s' "$m" | sed -E 's/==[0-9]+==//; s/-(inf|nan)/\1/g; s/0x[0-9a-f]+//g; s/[-+]?[0-9]+(\.[0-9]*)?(e[-+]?[0-9]+)?//g')"
               printf '%s|%08d|%s|%s|%s\n' "$k" "$(stat -c %s "$a")" "$a" "$m" "$o"
             done | sort -t'|' -k1,1 -k2,2n |
               awk -F'|' '!($1 in first) { first[$1] = $3 "|" $4; order[++n] = $1; all[$1] = 1 }
                          $5 != "1" { all[$1] = 0 }
                          END { for (i = 1; i <= n; i++) print order[i] "|" first[order[i]] "|" all[order[i]] }')
  fi
  if [ "$nexpected" -ne 0 ]; then
    expected+=("$h($nexpected)")
  fi
  if [ "$ncrash" -ne 0 ] || { [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; }; then
    failed+=("$h($ncrash)")
  fi
done
note=""
if [ "${#expected[@]}" -ne 0 ]; then
  note="; expected open findings (tests/fuzz/open_findings.txt): ${expected[*]}"
fi
if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzz.sh: FAILED: ${failed[*]} distinct failures (reproducers in tests/fuzz/crashes/, logs in $build)$note" >&2
  exit 1
fi
if [ "${#expected[@]}" -ne 0 ]; then
  echo "fuzz.sh: ${#harnesses[@]} harnesses, ${seconds} s each, no failure other than the open findings$note"
else
  echo "fuzz.sh: ${#harnesses[@]} harnesses, ${seconds} s each, no crash, sanitizer report or invariant failure"
fi
