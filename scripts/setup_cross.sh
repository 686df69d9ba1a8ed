#!/usr/bin/env bash
# Install the cross toolchains and emulators of docs/targets.md on a Debian machine,
# idempotently (only missing packages are installed; a second run does nothing):
#  - Linux userland cross compilers with their libc for aarch64, armhf, riscv64 and
#    powerpc (big-endian), and qemu-user to run their executables (ctest);
#  - the bare-metal arm-none-eabi compiler with newlib (rdimon semihosting specs) and
#    qemu-system-arm for the Cortex-M4F / Cortex-M7 firmware images;
#  - cppcheck (2.10, with its misra addon) and clang-tidy for scripts/flight_report.sh.
# The host set-up (scripts/setup.sh) is separate; cross_test.sh needs both.
set -euo pipefail

apt_packages=(
  gcc-aarch64-linux-gnu libc6-dev-arm64-cross
  gcc-arm-linux-gnueabihf libc6-dev-armhf-cross
  gcc-riscv64-linux-gnu libc6-dev-riscv64-cross
  gcc-powerpc-linux-gnu libc6-dev-powerpc-cross
  qemu-user
  gcc-arm-none-eabi libnewlib-arm-none-eabi binutils-arm-none-eabi
  qemu-system-arm
  cppcheck clang-tidy   # scripts/flight_report.sh: MISRA addon, warnings, clang-tidy
)
missing=()
for pkg in "${apt_packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup_cross: installing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq \
    --no-install-recommends "${missing[@]}" >&2
fi
echo "setup_cross: ok (${#apt_packages[@]} packages present)" >&2
