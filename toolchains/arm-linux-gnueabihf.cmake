# Cross build for 32-bit Arm Linux hard-float (armv7, little-endian), tests run under qemu-user.
#   cmake -S . -B build/cross-arm-linux-gnueabihf -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/arm-linux-gnueabihf.cmake \
#         -DFF_TEST_WITH_LAPACKE=OFF -DFF_BUILD_BENCH=OFF
# or simply: scripts/cross_test.sh arm-linux-gnueabihf   (docs/targets.md)
# Debian packages: gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user
# (scripts/setup_cross.sh installs them).
set(CMAKE_SYSTEM_PROCESSOR arm)
set(FF_CROSS_TRIPLE arm-linux-gnueabihf)
set(FF_CROSS_LIBC_PACKAGE libc6-dev-armhf-cross)
set(FF_CROSS_QEMU_NAME qemu-arm)
include("${CMAKE_CURRENT_LIST_DIR}/linux-qemu-common.cmake")
