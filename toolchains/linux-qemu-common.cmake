# Shared part of the Linux-userland cross toolchains (included by TRIPLE.cmake after it sets
# FF_CROSS_TRIPLE, FF_CROSS_LIBC_PACKAGE, FF_CROSS_QEMU_NAME and, optionally,
# FF_CROSS_QEMU_ARGS). Finds the cross compiler, the qemu-user emulator and Debian's cross
# libc, stops with the Debian package to install when one is missing, and sets
# CMAKE_CROSSCOMPILING_EMULATOR so that ctest runs the tests on the target ISA.
set(CMAKE_SYSTEM_NAME Linux)
set(FF_CROSS_SYSROOT "/usr/${FF_CROSS_TRIPLE}")

find_program(FF_CROSS_CC ${FF_CROSS_TRIPLE}-gcc)
if(NOT FF_CROSS_CC)
  message(FATAL_ERROR "${FF_CROSS_TRIPLE}-gcc not found: install the Debian packages "
                      "gcc-${FF_CROSS_TRIPLE} and ${FF_CROSS_LIBC_PACKAGE} (scripts/setup_cross.sh does)")
endif()
find_program(FF_CROSS_QEMU ${FF_CROSS_QEMU_NAME})
if(NOT FF_CROSS_QEMU)
  message(FATAL_ERROR "${FF_CROSS_QEMU_NAME} not found: install the Debian package qemu-user "
                      "(scripts/setup_cross.sh does)")
endif()
if(NOT EXISTS "${FF_CROSS_SYSROOT}/lib/libc.so.6")
  message(FATAL_ERROR "${FF_CROSS_SYSROOT}/lib/libc.so.6 not found: install the Debian package "
                      "${FF_CROSS_LIBC_PACKAGE} (scripts/setup_cross.sh does)")
endif()

set(CMAKE_C_COMPILER "${FF_CROSS_CC}")
# Dynamically linked against Debian's cross libc; qemu finds the loader and libm in -L.
set(CMAKE_CROSSCOMPILING_EMULATOR "${FF_CROSS_QEMU};${FF_CROSS_QEMU_ARGS};-L;${FF_CROSS_SYSROOT}")
list(REMOVE_ITEM CMAKE_CROSSCOMPILING_EMULATOR "")

set(CMAKE_FIND_ROOT_PATH "${FF_CROSS_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
