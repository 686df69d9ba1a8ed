# Cross build for 32-bit PowerPC Linux (big-endian), tests run under qemu-user.
#   cmake -S . -B build/cross-powerpc-linux-gnu -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/powerpc-linux-gnu.cmake \
#         -DFF_TEST_WITH_LAPACKE=OFF -DFF_BUILD_BENCH=OFF
# or simply: scripts/cross_test.sh powerpc-linux-gnu   (docs/targets.md)
# Debian packages: gcc-powerpc-linux-gnu libc6-dev-powerpc-cross qemu-user
# (scripts/setup_cross.sh installs them).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR powerpc)
set(FF_CROSS_TRIPLE powerpc-linux-gnu)
set(FF_CROSS_SYSROOT "/usr/${FF_CROSS_TRIPLE}")

find_program(FF_CROSS_CC ${FF_CROSS_TRIPLE}-gcc)
if(NOT FF_CROSS_CC)
  message(FATAL_ERROR "${FF_CROSS_TRIPLE}-gcc not found: install the Debian packages "
                      "gcc-powerpc-linux-gnu and libc6-dev-powerpc-cross (scripts/setup_cross.sh does)")
endif()
find_program(FF_CROSS_QEMU qemu-ppc)
if(NOT FF_CROSS_QEMU)
  message(FATAL_ERROR "qemu-ppc not found: install the Debian package qemu-user "
                      "(scripts/setup_cross.sh does)")
endif()
if(NOT EXISTS "${FF_CROSS_SYSROOT}/lib/libc.so.6")
  message(FATAL_ERROR "${FF_CROSS_SYSROOT}/lib/libc.so.6 not found: install the Debian package "
                      "libc6-dev-powerpc-cross (scripts/setup_cross.sh does)")
endif()

set(CMAKE_C_COMPILER "${FF_CROSS_CC}")

set(CMAKE_FIND_ROOT_PATH "${FF_CROSS_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The RAD750 class of flight computer is a PowerPC 750: emulate that core.
# Debian's powerpc glibc 2.36 libm executes the Power ISA 3.0 forms of mffs (mffscrni,
# mffscrn, mffsl) unconditionally in sin, cos, tan, atan2, floor, ceil, round, ... and
# tests AT_HWCAP2 afterwards; pre-3.0 hardware executes them as plain mffs, but QEMU 7.2's
# qemu-ppc raises SIGILL for them on every 32-bit CPU model (750, 7450/G4, e500, e500mc),
# and no 32-bit model has ISA 3.0. Static linking does not help (libm.a has the same code).
# So tests/c preloads toolchains/qemu/ppc_mffs_compat.c, a SIGILL handler that executes
# exactly those encodings as mffs (what the hardware does) and re-raises any other illegal
# instruction. docs/targets.md has the details.
# Dynamically linked against Debian's cross libc; qemu finds the loader and libm in -L.
set(CMAKE_CROSSCOMPILING_EMULATOR "${FF_CROSS_QEMU};-cpu;750;-L;${FF_CROSS_SYSROOT}")
set(FF_QEMU_PRELOAD_SOURCE "${CMAKE_CURRENT_LIST_DIR}/qemu/ppc_mffs_compat.c")
