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
set(FF_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${FF_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${FF_CPU_FLAGS}")

set(FF_FIRMWARE_BOARD mps2-an500)                 # firmware/mps2-an500.ld
set(FF_FIRMWARE_QEMU_CPU cortex-m7)
set(FF_BUILD_TESTS OFF CACHE BOOL "Build the C unit tests (ctest)")      # no OS to run them
set(FF_BUILD_BENCH OFF CACHE BOOL "Build the C benchmark executables")   # likewise

set(CMAKE_FIND_ROOT_PATH "/usr/lib/arm-none-eabi")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
