# Host build with GCC (native; no emulator needed). Cross toolchains for flight
# processors live beside this file and follow the same pattern.
find_program(FF_HOST_GCC gcc)
if(NOT FF_HOST_GCC)
  message(FATAL_ERROR "gcc not found: install the Debian package gcc (scripts/setup.sh does)")
endif()
set(CMAKE_C_COMPILER "${FF_HOST_GCC}")
