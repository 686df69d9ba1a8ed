# Bare-metal build for the Arm Cortex-M4F (single-precision FPU fpv4-sp-d16: double is emulated in software by libgcc),
# hard-float ABI, newlib. Builds the library and the validation firmware image for QEMU's
# mps2-an386 board (firmware/); there is no OS, so no ctest: the image is the test.
#   cmake -S . -B build/cross-cortex-m4f -G Ninja -DCMAKE_TOOLCHAIN_FILE=toolchains/cortex-m4f.cmake
#   cmake --build build/cross-cortex-m4f
#   qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -semihosting-config enable=on,target=native \
#                   -kernel build/cross-cortex-m4f/firmware/ff_validation_mps2-an386.elf
# or simply: scripts/cross_test.sh cortex-m4f   (docs/targets.md)
# Debian packages: gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
# (scripts/setup_cross.sh installs them).
set(FF_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(FF_FIRMWARE_BOARD mps2-an386)                 # firmware/mps2-an386.ld
set(FF_FIRMWARE_QEMU_CPU cortex-m4)
include("${CMAKE_CURRENT_LIST_DIR}/cortex-m-common.cmake")
