#!/usr/bin/env bash
# Build and test ffcore on cross targets (docs/targets.md):
#   scripts/cross_test.sh TARGET...     (or: scripts/cross_test.sh all)
# Linux targets (aarch64-linux-gnu arm-linux-gnueabihf riscv64-linux-gnu powerpc-linux-gnu):
#   configure build/cross-TARGET with toolchains/TARGET.cmake, build with -Werror, run the
#   whole ctest suite under qemu-user, then compare the target's validation dump with the
#   host's (scripts/compare_dump.py, 1e-12 relative).
# Bare-metal targets (cortex-m4f cortex-m7): build the firmware image, run it under
#   qemu-system-arm on the mps2 board with semihosting (time limit), check its exit status,
#   compare its dump with the host's and, exactly, with the target's own golden baseline
#   tests/golden/baseline/TARGET.txt (tests/golden/README.md; FF_GOLDEN_UPDATE=1 rewrites it).
# On the Linux targets the ctest suite includes the same exact comparison (the test golden).
# The host reference dump is built first in build/cross-host (host gcc). Needs
# scripts/setup.sh and scripts/setup_cross.sh to have run. One closing line per target;
# exit status non-zero if any target failed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

linux_targets=(aarch64-linux-gnu arm-linux-gnueabihf riscv64-linux-gnu powerpc-linux-gnu)
metal_targets=(cortex-m4f cortex-m7)
firmware_timeout_s="${FF_FIRMWARE_TIMEOUT_S:-600}"
jobs="$(nproc 2>/dev/null || echo 2)"
if [ -x .venv/bin/python ]; then py=.venv/bin/python; else py=python3; fi

usage() {
  echo "usage: $0 TARGET... | all" >&2
  echo "targets: ${linux_targets[*]} ${metal_targets[*]}" >&2
  exit 2
}
[ "$#" -ge 1 ] || usage
targets=()
for t in "$@"; do
  if [ "$t" = all ]; then targets+=("${linux_targets[@]}" "${metal_targets[@]}"); continue; fi
  case " ${linux_targets[*]} ${metal_targets[*]} " in
    *" $t "*) targets+=("$t") ;;
    *) echo "cross_test: unknown target '$t'" >&2; usage ;;
  esac
done

# --- host reference dump ------------------------------------------------------------
host_build=build/cross-host
host_dump="$host_build/validation_dump.txt"
echo "== host reference dump ($host_build) =="
if ! { cmake -S . -B "$host_build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-gcc.cmake \
         -DCMAKE_BUILD_TYPE=Release -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF >/dev/null &&
       cmake --build "$host_build" -j "$jobs" --target ff_validation_dump &&
       "$host_build/firmware/ff_validation_dump" >"$host_dump"; }; then
  echo "cross_test: host reference dump: FAIL (cannot build or run ff_validation_dump)"
  exit 1
fi

results=()
failed=0
for t in "${targets[@]}"; do
  build="build/cross-$t"
  dump="$build/validation_dump.txt"
  echo "== $t ($build) =="
  t0=$(date +%s)
  status=OK
  detail=""
  is_metal=0
  case " ${metal_targets[*]} " in *" $t "*) is_metal=1 ;; esac
  if [ "$is_metal" -eq 1 ]; then
    cfg=(-DCMAKE_BUILD_TYPE=Release)
  else
    cfg=(-DCMAKE_BUILD_TYPE=Release -DFF_BUILD_TESTS=ON -DFF_BUILD_BENCH=OFF
         -DFF_TEST_WITH_LAPACKE=OFF)
  fi
  if ! cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="toolchains/$t.cmake" \
       "${cfg[@]}" >"$build.configure.log" 2>&1; then
    cat "$build.configure.log"
    status=FAIL; detail="configure failed"
  elif ! cmake --build "$build" -j "$jobs"; then
    status=FAIL; detail="build failed"
  fi
  t1=$(date +%s)
  if [ "$status" = OK ] && [ "$is_metal" -eq 0 ]; then
    if ! ctest --test-dir "$build" --output-on-failure -j "$jobs"; then
      status=FAIL; detail="ctest failed"
    fi
    # the validation_dump test's output, without ctest's "N: " prefixes
    ctest --test-dir "$build" -V -R '^validation_dump$' 2>&1 |
      sed -n 's/^[0-9][0-9]*: //p' >"$dump"
  elif [ "$status" = OK ]; then
    board="$(sed -n 's/^set(FF_FIRMWARE_BOARD \([^ )]*\).*/\1/p' "toolchains/$t.cmake")"
    cpu="$(sed -n 's/^set(FF_FIRMWARE_QEMU_CPU \([^ )]*\).*/\1/p' "toolchains/$t.cmake")"
    image="$build/firmware/ff_validation_$board.elf"
    timeout "$firmware_timeout_s" qemu-system-arm -M "$board" -cpu "$cpu" -nographic \
      -monitor none -semihosting-config enable=on,target=native -kernel "$image" \
      </dev/null >"$dump" 2>&1
    rc=$?
    if [ "$rc" -eq 124 ]; then
      status=FAIL; detail="firmware timed out after ${firmware_timeout_s} s"
    elif [ "$rc" -ne 0 ]; then
      status=FAIL; detail="firmware exit status $rc"
    fi
    grep '^fail ' "$dump" || true
    # exact: the dump against this target's own golden baseline (FF_GOLDEN_UPDATE=1 writes it)
    if [ "$status" = OK ] &&
       ! "$py" tests/golden/golden.py --build-id="$t" --baseline="tests/golden/baseline/$t.txt" \
           --output="$build/golden-$t.txt" --dump-output="$dump" \
           --describe="$(arm-none-eabi-gcc -dumpversion 2>/dev/null | sed 's/^/arm-none-eabi-gcc /'), $t firmware under qemu-system-arm $board"; then
      status=FAIL; detail="dump differs from its golden baseline"
    fi
  fi
  t2=$(date +%s)
  if [ "$status" = OK ] || [ -s "$dump" ]; then
    if cmp_line="$("$py" scripts/compare_dump.py "$host_dump" "$dump" --label "$t")"; then
      :
    else
      status=FAIL; detail="${detail:+$detail; }dump differs from host"
    fi
    echo "$cmp_line"
    maxdiff="$(printf '%s\n' "$cmp_line" | sed -n 's/.*max relative difference \([^ ,]*\).*/\1/p' | tail -1)"
  else
    maxdiff="n/a"
  fi
  line="cross_test: $t: $status (build $((t1 - t0)) s, run $((t2 - t1)) s, host-vs-target max relative difference ${maxdiff:-n/a})${detail:+: $detail}"
  results+=("$line")
  [ "$status" = OK ] || failed=$((failed + 1))
done

echo "== cross_test summary =="
for line in "${results[@]}"; do echo "$line"; done
echo "cross_test: $(( ${#targets[@]} - failed )) of ${#targets[@]} targets OK"
[ "$failed" -eq 0 ]
