#!/usr/bin/env bash
# Installed-package test: build and install ffcore into a temporary prefix,
# then build tests/consumer against it twice -- with CMake find_package
# (ffcore::ffcore) and with pkg-config -- and run both executables.
#
# Usage: tests/consumer/run.sh [extra ffcore configure args, e.g. -DFF_REAL=float]
#        env: CC = C compiler (default cc); FF_CONSUMER_KEEP=1 keeps the temp dir
# Exit status non-zero on any failure; the last line says which.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${here}/../.." && pwd)"
cc="${CC:-cc}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/ffcore-consumer.XXXXXX")"
step="setup"

finish() {
    rc=$?
    if [ "${FF_CONSUMER_KEEP:-0}" != "1" ]; then
        rm -rf "${tmp}"
    else
        echo "kept ${tmp}"
    fi
    if [ "${rc}" -eq 0 ]; then
        echo "consumer test PASSED (cmake find_package and pkg-config, CC=${cc})"
    else
        echo "consumer test FAILED at step: ${step} (exit ${rc})"
    fi
    exit "${rc}"
}
trap finish EXIT

gen=()
if command -v ninja >/dev/null 2>&1; then
    gen=(-G Ninja)
fi

step="configure ffcore"
cmake -S "${root}" -B "${tmp}/build" "${gen[@]}" -DCMAKE_C_COMPILER="${cc}" \
    -DCMAKE_BUILD_TYPE=Release -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF \
    -DCMAKE_INSTALL_PREFIX="${tmp}/prefix" "$@" >"${tmp}/configure.log" 2>&1 \
    || { cat "${tmp}/configure.log"; exit 1; }
step="build ffcore"
cmake --build "${tmp}/build" >"${tmp}/build.log" 2>&1 || { cat "${tmp}/build.log"; exit 1; }
step="install ffcore"
cmake --install "${tmp}/build" >"${tmp}/install.log" 2>&1 || { cat "${tmp}/install.log"; exit 1; }

step="configure consumer (find_package)"
cmake -S "${here}" -B "${tmp}/consumer" "${gen[@]}" -DCMAKE_C_COMPILER="${cc}" \
    -DCMAKE_PREFIX_PATH="${tmp}/prefix"
step="build consumer (find_package)"
cmake --build "${tmp}/consumer"
step="run consumer (find_package)"
"${tmp}/consumer/ffcore_consumer"

step="locate ffcore.pc"
pc="$(find "${tmp}/prefix" -name ffcore.pc -print -quit)"
[ -n "${pc}" ] || { echo "no ffcore.pc installed under ${tmp}/prefix"; exit 1; }
step="build consumer (pkg-config)"
pkg_flags="$(PKG_CONFIG_PATH="$(dirname "${pc}")" pkg-config --cflags --libs ffcore)"
echo "pkg-config --cflags --libs ffcore: ${pkg_flags}"
# shellcheck disable=SC2086  # the flags must split into words
"${cc}" -std=c99 "${here}/main.c" ${pkg_flags} -o "${tmp}/consumer_pc"
step="run consumer (pkg-config)"
"${tmp}/consumer_pc"
step="done"
