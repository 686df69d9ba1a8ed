# Validation dump (firmware/main.c): the papers' cases through the public C API, every
# figure printed with %.17g, compared between host and target by scripts/compare_dump.py.
#  - Bare-metal builds (CMAKE_SYSTEM_NAME Generic, toolchains/cortex-m*.cmake): the
#    firmware image ff_validation_<board>.elf for QEMU's mps2 board, with the start-up
#    file and the board's linker script, printing over semihosting (newlib rdimon).
#  - Every other build (host, Linux cross targets): the program ff_validation_dump, run
#    as the ctest test validation_dump (under the target's emulator when cross-compiling).
# Firmware code is not core code (it uses stdio) but is built with the same warnings.

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  if(NOT FF_FIRMWARE_BOARD)
    message(FATAL_ERROR "FF_FIRMWARE_BOARD is not set: configure with a bare-metal toolchain "
                        "file (toolchains/cortex-m4f.cmake or toolchains/cortex-m7.cmake)")
  endif()
  set(_ld "${CMAKE_CURRENT_SOURCE_DIR}/${FF_FIRMWARE_BOARD}.ld")
  if(NOT EXISTS "${_ld}")
    message(FATAL_ERROR "no linker script for board '${FF_FIRMWARE_BOARD}' (${_ld})")
  endif()
  set(_image ff_validation_${FF_FIRMWARE_BOARD})
  add_executable(${_image} main.c startup_cortexm.c)
  set_target_properties(${_image} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${_ld}")
  target_link_libraries(${_image} PRIVATE ffcore::ffcore)
  target_compile_options(${_image} PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
  # Own start-up code (no crt0), newlib with the semihosting (rdimon) system calls.
  target_link_options(${_image} PRIVATE --specs=rdimon.specs -nostartfiles "-T${_ld}"
                      "LINKER:-Map=${CMAKE_CURRENT_BINARY_DIR}/${_image}.map"
                      "LINKER:--gc-sections")
  target_link_libraries(${_image} PRIVATE m)
  set(FF_FIRMWARE_IMAGE "${CMAKE_CURRENT_BINARY_DIR}/${_image}.elf" PARENT_SCOPE)
else()
  add_executable(ff_validation_dump main.c)
  target_link_libraries(ff_validation_dump PRIVATE ffcore::ffcore)
  target_compile_options(ff_validation_dump PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
  if(FF_BUILD_TESTS)
    # Runs the dump (exit status 0 = every call returned FF_OK); the comparison with
    # another platform's dump is scripts/cross_test.sh's job.
    add_test(NAME validation_dump COMMAND ff_validation_dump)
    if(FF_TEST_ENVIRONMENT)
      set_tests_properties(validation_dump PROPERTIES ENVIRONMENT "${FF_TEST_ENVIRONMENT}")
    endif()
    # The comparison script's own test: identical dumps pass, a figure perturbed by
    # 2e-12 relative, a missing figure and a failed call are each caught.
    find_package(Python3 COMPONENTS Interpreter QUIET)
    if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
      add_test(NAME compare_dump_selftest
               COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/compare_dump.py"
                       --self-test)
    endif()
  endif()
endif()
