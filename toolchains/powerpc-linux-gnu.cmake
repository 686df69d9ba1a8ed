# Cross build for 32-bit PowerPC Linux (big-endian), tests run under qemu-user.
#   cmake -S . -B build/cross-powerpc-linux-gnu -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/powerpc-linux-gnu.cmake \
#         -DFF_TEST_WITH_LAPACKE=OFF -DFF_BUILD_BENCH=OFF
# or simply: scripts/cross_test.sh powerpc-linux-gnu   (docs/targets.md)
# Debian packages: gcc-powerpc-linux-gnu libc6-dev-powerpc-cross qemu-user
# (scripts/setup_cross.sh installs them).
# The RAD750 class of flight computer is a PowerPC 750: emulate that core.
# Debian's powerpc glibc 2.36 libm executes the Power ISA 3.0 forms of mffs (mffscrni,
# mffscrn, mffsl) unconditionally in sin, cos, tan, atan2, floor, ceil, round, ... and
# tests AT_HWCAP2 afterwards; pre-3.0 hardware executes them as plain mffs, but QEMU 7.2's
# qemu-ppc raises SIGILL for them on every 32-bit CPU model (750, 7450/G4, e500, e500mc),
# and no 32-bit model has ISA 3.0. Static linking does not help (libm.a has the same code).
# So tests/c preloads toolchains/qemu/ppc_mffs_compat.c, a SIGILL handler that executes
# exactly those encodings as mffs (what the hardware does) and re-raises any other illegal
# instruction. docs/targets.md has the details.
set(CMAKE_SYSTEM_PROCESSOR powerpc)
set(FF_CROSS_TRIPLE powerpc-linux-gnu)
set(FF_CROSS_LIBC_PACKAGE libc6-dev-powerpc-cross)
set(FF_CROSS_QEMU_NAME qemu-ppc)
set(FF_CROSS_QEMU_ARGS "-cpu;750")
include("${CMAKE_CURRENT_LIST_DIR}/linux-qemu-common.cmake")
set(FF_QEMU_PRELOAD_SOURCE "${CMAKE_CURRENT_LIST_DIR}/qemu/ppc_mffs_compat.c")
