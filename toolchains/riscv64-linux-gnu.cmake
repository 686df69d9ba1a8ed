# Cross build for 64-bit RISC-V Linux (rv64gc, little-endian), tests run under qemu-user.
#   cmake -S . -B build/cross-riscv64-linux-gnu -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=toolchains/riscv64-linux-gnu.cmake \
#         -DFF_TEST_WITH_LAPACKE=OFF -DFF_BUILD_BENCH=OFF
# or simply: scripts/cross_test.sh riscv64-linux-gnu   (docs/targets.md)
# Debian packages: gcc-riscv64-linux-gnu libc6-dev-riscv64-cross qemu-user
# (scripts/setup_cross.sh installs them).
set(CMAKE_SYSTEM_PROCESSOR riscv64)
set(FF_CROSS_TRIPLE riscv64-linux-gnu)
set(FF_CROSS_LIBC_PACKAGE libc6-dev-riscv64-cross)
set(FF_CROSS_QEMU_NAME qemu-riscv64)
include("${CMAKE_CURRENT_LIST_DIR}/linux-qemu-common.cmake")
