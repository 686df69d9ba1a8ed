#!/usr/bin/env bash
# The golden replay (tests/golden/README.md) on named builds, outside the full test suites:
#   scripts/golden.sh [--update] BUILD...     (or: scripts/golden.sh [--update] all)
# BUILD is a baseline name of tests/golden/baseline/: host-gcc, host-clang, host-gcc-float, a
# Linux cross target (aarch64-linux-gnu, powerpc-linux-gnu, arm-linux-gnueabihf,
# riscv64-linux-gnu: under qemu-user) or a Cortex-M firmware (cortex-m4f, cortex-m7: the
# validation dump under qemu-system-arm, through scripts/cross_test.sh).
# Host and Linux builds are configured in build/golden-BUILD, only the golden programs are built,
# and the ctest test `golden` runs (it compares with the baseline and fails on any difference).
# --update writes each build's baseline instead (FF_GOLDEN_UPDATE=1; refused while c/ has
# uncommitted changes): only when the C core's bits are meant to change, or the corpus or a
# harness changed, and the commit says why (tests/golden/README.md). Exit status non-zero if any
# build failed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
all=(host-gcc host-clang host-gcc-float aarch64-linux-gnu powerpc-linux-gnu arm-linux-gnueabihf
     riscv64-linux-gnu cortex-m4f cortex-m7)
jobs="$(nproc 2>/dev/null || echo 2)"
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
[ "$#" -ge 1 ] || { echo "usage: $0 [--update] BUILD... | all (builds: ${all[*]})" >&2; exit 2; }
builds=()
for b in "$@"; do
  if [ "$b" = all ]; then builds+=("${all[@]}"); continue; fi
  case " ${all[*]} " in
    *" $b "*) builds+=("$b") ;;
    *) echo "golden.sh: unknown build '$b' (builds: ${all[*]})" >&2; exit 2 ;;
  esac
done

failed=()
for b in "${builds[@]}"; do
  echo "== golden: $b =="
  case "$b" in
    cortex-m*)
      if ! FF_GOLDEN_UPDATE="$update" bash scripts/cross_test.sh "$b"; then failed+=("$b"); fi
      continue ;;
  esac
  toolchain="${b%-float}"
  real=double
  [ "$toolchain" != "$b" ] && real=float
  dir="build/golden-$b"
  if ! { cmake -S . -B "$dir" -G Ninja -DCMAKE_TOOLCHAIN_FILE="toolchains/$toolchain.cmake" \
           -DCMAKE_BUILD_TYPE=Release -DFF_REAL="$real" -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH=OFF \
           -DFF_TEST_WITH_LAPACKE=OFF >"$dir.configure.log" 2>&1 &&
         cmake --build "$dir" -j "$jobs" --target golden_programs >"$dir.build.log" 2>&1; }; then
    echo "golden.sh: $b: configure or build failed (logs $dir.configure.log, $dir.build.log)" >&2
    failed+=("$b")
    continue
  fi
  if ! FF_GOLDEN_UPDATE="$update" ctest --test-dir "$dir" -R '^golden$' --output-on-failure -V |
         sed -n 's/^[0-9][0-9]*: \(golden\|  *[^ ]\)/\1/p'; then
    failed+=("$b")
  fi
done
if [ "${#failed[@]}" -ne 0 ]; then
  echo "golden.sh: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "golden.sh: ${#builds[@]} build(s) OK$([ "$update" -eq 1 ] && echo ', baselines written')"
