#!/usr/bin/env bash
# Install everything ffcore needs on a Debian machine, idempotently:
#  - Debian packages (compilers, CMake, Ninja, pkg-config, LAPACKE for the solver test, the
#    sanitizer/fuzzer runtime and valgrind for the robustness checks, and the
#    cross compilers and emulators of the flight targets: scripts/setup_cross.sh),
#  - a Python virtual environment in .venv with the ffcore package (its C extension is
#    compiled from c/src by the package build) and the test and benchmark dependencies.
# Safe to run again: it installs only what is missing and rebuilds the extension.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

apt_packages=(gcc clang libclang-rt-14-dev valgrind cmake ninja-build make pkg-config liblapacke-dev
              python3 python3-venv python3-dev)
missing=()
for pkg in "${apt_packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >&2
fi

# Cross compilers, qemu-user/qemu-system-arm and newlib for the flight targets
# (docs/targets.md); idempotent like the rest.
bash "$here/scripts/setup_cross.sh"

# The venv is made with the first python3 on PATH (Debian's on a fresh machine).
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv" >&2
  python3 -m venv .venv
fi
py=.venv/bin/python
"$py" -m pip install -q --upgrade pip >&2
# The package and its extras (test: pytest, hypothesis; bench: osqp). Editable, so the
# Python sources are used in place; the C extension is recompiled on every run.
"$py" -m pip install -q -e ".[test,bench]" >&2
echo "setup: ok ($("$py" -c 'import ffcore, sys; print("ffcore", ffcore.__version__, "python", sys.version.split()[0])'))" >&2
