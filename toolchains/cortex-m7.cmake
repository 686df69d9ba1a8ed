# Bare-metal build for the Arm Cortex-M7 (double-precision FPU fpv5-d16),
# hard-float ABI, newlib. Builds the library and the validation firmware image for QEMU's
# mps2-an500 board (firmware/); there is no OS, so no ctest: the image is the test.
#   cmake -S . -B build/cross-cortex-m7 -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m7.cmake
#   cmake --build build/cross-cortex-m7
#   qemu-system-arm -M mps2-an500 -cpu cortex-m7 -nographic -semihosting-config enable=on,target=native \
#                   -kernel build/cross-cortex-m7/firmware/ff_validation_mps2-an500.elf
# or simply: scripts/cross_test.sh cortex-m7   (docs/targets.md)
# Debian packages: gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
# (scripts/setup_cross.sh installs them).
set(FF_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(FF_FIRMWARE_BOARD mps2-an500)                 # firmware/mps2-an500.ld
set(FF_FIRMWARE_QEMU_CPU cortex-m7)
include("${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake")
