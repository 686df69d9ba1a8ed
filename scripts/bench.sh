#!/usr/bin/env bash
# Benchmarks (print figures, never pass/fail on speed): builds the C benchmarks in
# Release with gcc and runs benchmarks/bench_plan.py, which times C, the binding, the
# numpy reference and an OSQP transcription in one run and prints medians and ratios
# (the energy-optimal plan, issue 2), then bench_pontryagin (the N-spacecraft planner,
# its dense-formulation ratio and the gto avoidance replans, issue 3; docs/pontryagin.md).
# The Monte Carlo throughput is benchmarks/bench_campaign.py (docs/campaign.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
build=build/bench
cmake -S . -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/host-gcc.cmake \
      -DCMAKE_BUILD_TYPE=Release -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=ON >/dev/null
cmake --build "$build" >/dev/null
.venv/bin/python benchmarks/bench_plan.py --c-bench "$build/benchmarks/c/bench_eo" "$@"
"$build/benchmarks/c/bench_pontryagin"
