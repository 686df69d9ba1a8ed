# Host build with Clang (native; no emulator needed).
find_program(FF_HOST_CLANG clang)
if(NOT FF_HOST_CLANG)
  message(FATAL_ERROR "clang not found: install the Debian package clang (scripts/setup.sh does)")
endif()
set(CMAKE_C_COMPILER "${FF_HOST_CLANG}")
