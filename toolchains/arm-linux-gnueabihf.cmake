# Cross build for 32-bit Arm Linux hard-float (armv7, little-endian), tests run under qemu-user.
#   cmake -S . -B build/cross-arm-linux-gnueabihf -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake \
#         -DFF_TEST_WITH_LAPACKE=OFF -DFF_BUILD_BENCH=OFF
# or simply: scripts/cross_test.sh arm-linux-gnueabihf   (docs/targets.md)
# Debian packages: gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user
# (scripts/setup_cross.sh installs them).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(FF_CROSS_TRIPLE arm-linux-gnueabihf)
set(FF_CROSS_SYSROOT "/usr/${FF_CROSS_TRIPLE}")

find_program(FF_CROSS_CC ${FF_CROSS_TRIPLE}-gcc)
if(NOT FF_CROSS_CC)
  message(FATAL_ERROR "${FF_CROSS_TRIPLE}-gcc not found: install the Debian packages "
                      "gcc-arm-linux-gnueabihf and libc6-dev-armhf-cross (scripts/setup_cross.sh does)")
endif()
find_program(FF_CROSS_QEMU qemu-arm)
if(NOT FF_CROSS_QEMU)
  message(FATAL_ERROR "qemu-arm not found: install the Debian package qemu-user "
                      "(scripts/setup_cross.sh does)")
endif()
if(NOT EXISTS "${FF_CROSS_SYSROOT}/lib/libc.so.6")
  message(FATAL_ERROR "${FF_CROSS_SYSROOT}/lib/libc.so.6 not found: install the Debian package "
                      "libc6-dev-armhf-cross (scripts/setup_cross.sh does)")
endif()

set(CMAKE_C_COMPILER "${FF_CROSS_CC}")
# Dynamically linked against Debian's cross libc; qemu finds the loader and libm in -L.
set(CMAKE_CROSSCOMPILING_EMULATOR "${FF_CROSS_QEMU};-L;${FF_CROSS_SYSROOT}")

set(CMAKE_FIND_ROOT_PATH "${FF_CROSS_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
