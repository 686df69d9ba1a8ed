# Shared part of the bare-metal Cortex-M toolchains (included by cortex-m4f.cmake and
# cortex-m7.cmake after they set FF_CPU_FLAGS, FF_FIRMWARE_BOARD and FF_FIRMWARE_QEMU_CPU).
# Finds arm-none-eabi-gcc, newlib's rdimon specs (semihosting) and qemu-system-arm, and stops
# with the Debian package to install when one is missing.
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
set(CMAKE_C_FLAGS_INIT "${FF_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${FF_CPU_FLAGS}")

set(FF_BUILD_TESTS OFF CACHE BOOL "Build the C unit tests (ctest)")      # no OS to run them
set(FF_BUILD_BENCH OFF CACHE BOOL "Build the C benchmark executables")   # likewise

set(CMAKE_FIND_ROOT_PATH "/usr/lib/arm-none-eabi")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
