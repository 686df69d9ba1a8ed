# Golden replay (tests/golden/README.md): every fuzz corpus and crash input, the long cases of
# golden_cases.c and the validation dump, every status and output printed exactly, compared with
# this build's own baseline tests/golden/baseline/<FF_GOLDEN_BUILD_ID>.txt by the ctest test
# `golden` (golden.py). FF_GOLDEN_UPDATE=1 in the environment of that test writes the baseline
# instead (scripts/golden.sh --update; when that is allowed: the README).

# Build id: the toolchain file's name (toolchains/<id>.cmake), else host-gcc / host-clang from the
# compiler, plus -float for FF_REAL=float.
if(NOT FF_GOLDEN_BUILD_ID)
  if(CMAKE_TOOLCHAIN_FILE)
    get_filename_component(_golden_id "${CMAKE_TOOLCHAIN_FILE}" NAME_WE)
  elseif(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    set(_golden_id host-gcc)
  elseif(CMAKE_C_COMPILER_ID MATCHES "Clang")
    set(_golden_id host-clang)
  else()
    set(_golden_id "${CMAKE_SYSTEM_PROCESSOR}-${CMAKE_C_COMPILER_ID}")
  endif()
  if(FF_REAL_IS_FLOAT)
    string(APPEND _golden_id "-float")
  endif()
  set(FF_GOLDEN_BUILD_ID "${_golden_id}" CACHE STRING
      "Name of this build's golden baseline tests/golden/baseline/<id>.txt (default: from the toolchain)")
endif()

find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(FATAL_ERROR "Python 3 not found: the golden test (tests/golden/golden.py) needs it "
                      "(Debian package python3; scripts/setup.sh installs it)")
endif()

# One stand-alone replay executable per fuzz harness (no libFuzzer): golden_main.c + fuzz_<h>.c.
file(GLOB _golden_harnesses CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_*.c")
set(_golden_args "")
set(_golden_targets golden_cases)
add_executable(golden_cases golden_cases.c)
foreach(_src ${_golden_harnesses})
  get_filename_component(_h ${_src} NAME_WE)
  add_executable(golden_${_h} ${_src} golden_main.c)
  list(APPEND _golden_targets golden_${_h})
  list(APPEND _golden_args "--harness=${_h}=$<TARGET_FILE:golden_${_h}>")
endforeach()
foreach(_t ${_golden_targets})
  target_link_libraries(${_t} PRIVATE ffcore::ffcore)
  target_include_directories(${_t} PRIVATE "${PROJECT_SOURCE_DIR}/tests/fuzz" "${PROJECT_SOURCE_DIR}/tests/c")
  target_compile_definitions(${_t} PRIVATE FZ_GOLDEN=1)
  target_compile_options(${_t} PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
endforeach()

foreach(_e ${CMAKE_CROSSCOMPILING_EMULATOR})
  list(APPEND _golden_args "--emulator-arg=${_e}")
endforeach()
list(APPEND _golden_args
     "--build-id=${FF_GOLDEN_BUILD_ID}"
     "--baseline=${PROJECT_SOURCE_DIR}/tests/golden/baseline/${FF_GOLDEN_BUILD_ID}.txt"
     "--output=${CMAKE_CURRENT_BINARY_DIR}/golden-${FF_GOLDEN_BUILD_ID}.txt"
     "--describe=${CMAKE_C_COMPILER_ID} ${CMAKE_C_COMPILER_VERSION}, ${CMAKE_SYSTEM_NAME} ${CMAKE_SYSTEM_PROCESSOR}, FF_REAL ${FF_REAL}, CMAKE_BUILD_TYPE ${CMAKE_BUILD_TYPE}"
     "--cases=$<TARGET_FILE:golden_cases>"
     "--dump=$<TARGET_FILE:ff_validation_dump>")
add_test(NAME golden
         COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/golden.py" ${_golden_args}
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(golden PROPERTIES TIMEOUT 1800)
if(FF_TEST_ENVIRONMENT)
  set_tests_properties(golden PROPERTIES ENVIRONMENT "${FF_TEST_ENVIRONMENT}")
endif()

# Everything the test runs, for a build of the golden programs alone (scripts/golden.sh).
add_custom_target(golden_programs)
add_dependencies(golden_programs ${_golden_targets} ff_validation_dump)
if(TARGET ff_qemu_preload)
  add_dependencies(golden_programs ff_qemu_preload)
endif()
