#!/usr/bin/env bash
# Numerical envelope of the energy-optimal planner ff_eo (issue 5, docs/envelope.md): plans
# every case of the grid e x span x start anomaly x state scale with the C planner and compares
# it with the extended-precision reference and with DOP853 integration of the planned thrust.
# Writes envelope.json, envelope.csv and envelope.png to OUT (default build/envelope) and exits 1
# if an FF_OK plan misses by more than the documented bound (ff_eo.h) or a case ends with an
# undocumented status.
# Usage: scripts/envelope.sh [--quick] [--out DIR] [--jobs N] [--seed S] [--no-plot]
#   (default: the full grid, 2016 cases, 2 jobs: 466 s on this 2-core machine under load;
#   --quick: 96 cases, the grid of the CI test tests/python/test_envelope.py, about 20 s)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
py="${PYTHON:-$here/.venv/bin/python}"
out=(--out build/envelope)
jobs=(--jobs 2)
for a in "$@"; do
  case "$a" in
    --out|--out=*) out=() ;;
    --jobs|--jobs=*) jobs=() ;;
  esac
done
exec nice -n 10 "$py" -m ffcore.envelope "${out[@]}" "${jobs[@]}" "$@"
