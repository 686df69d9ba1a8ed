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
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

find_program(FF_CROSS_CC arm-none-eabi-gcc)
if(NOT FF_CROSS_CC)
  message(FATAL_ERROR "arm-none-eabi-gcc not found: install the Debian packages gcc-arm-none-eabi "
                      "and libnewlib-arm-none-eabi (scripts/setup_cross.sh does)")
endif()
if(NOT EXISTS "/usr/lib/arm-none-eabi/lib/rdimon.specs")
  message(FATAL_ERROR "newlib's rdimon.specs not found: install the Debian package "
                      "libnewlib-arm-none-eabi (scripts/setup_cross.sh does)")
endif()
find_program(FF_CROSS_QEMU_SYSTEM qemu-system-arm)
if(NOT FF_CROSS_QEMU_SYSTEM)
  message(FATAL_ERROR "qemu-system-arm not found: install the Debian package qemu-system-arm "
                      "(scripts/setup_cross.sh does)")
endif()

set(CMAKE_C_COMPILER "${FF_CROSS_CC}")
set(FF_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${FF_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${FF_CPU_FLAGS}")

set(FF_FIRMWARE_BOARD mps2-an386)                 # firmware/mps2-an386.ld
set(FF_FIRMWARE_QEMU_CPU cortex-m4)
set(FF_BUILD_TESTS OFF CACHE BOOL "Build the C unit tests (ctest)")      # no OS to run them
set(FF_BUILD_BENCH OFF CACHE BOOL "Build the C benchmark executables")   # likewise

set(CMAKE_FIND_ROOT_PATH "/usr/lib/arm-none-eabi")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
