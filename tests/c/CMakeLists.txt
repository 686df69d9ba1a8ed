# C unit tests: every tests/c/test_*.c is one executable and one ctest test.
# Each test prints "N passed, N failed" and exits non-zero on any failure.
option(FF_TEST_WITH_LAPACKE "Compare ff_linsolve with LAPACKE dgesv (host test only)" ON)

if(FF_TEST_WITH_LAPACKE)
  find_path(FF_LAPACKE_INCLUDE lapacke.h PATH_SUFFIXES lapacke)
  find_library(FF_LAPACKE_LIB lapacke)
  find_library(FF_LAPACK_LIB lapack)
  find_library(FF_BLAS_LIB blas)
  if(NOT FF_LAPACKE_INCLUDE OR NOT FF_LAPACKE_LIB OR NOT FF_LAPACK_LIB)
    message(FATAL_ERROR "LAPACKE not found: install Debian package liblapacke-dev "
                        "(scripts/setup.sh does), or configure with -DFF_TEST_WITH_LAPACKE=OFF")
  endif()
endif()

# Cross-build plumbing: a toolchain file may name a source file to be built as a shared
# library and preloaded into every test program under its qemu-user emulator
# (toolchains/powerpc-linux-gnu.cmake does, for QEMU 7.2's mffs* gap: docs/targets.md).
set(FF_TEST_ENVIRONMENT "")
if(FF_QEMU_PRELOAD_SOURCE)
  add_library(ff_qemu_preload SHARED "${FF_QEMU_PRELOAD_SOURCE}")
  set_target_properties(ff_qemu_preload PROPERTIES C_EXTENSIONS ON)
  target_compile_options(ff_qemu_preload PRIVATE ${FF_WARNINGS})
  set(FF_TEST_ENVIRONMENT "QEMU_SET_ENV=LD_PRELOAD=$<TARGET_FILE:ff_qemu_preload>")
endif()
set(FF_TEST_ENVIRONMENT "${FF_TEST_ENVIRONMENT}" PARENT_SCOPE) # firmware/ validation_dump

file(GLOB FF_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.c")
# FF_REAL=float builds the tests written for both precisions (their tolerances follow
# FF_REAL_IS_FLOAT) plus validation_dump (firmware/); the others check double-precision
# truth values to double-precision tolerances and are named, not silently dropped.
# Accuracy of the float build: docs/flight-evidence.md (scripts/flight_report.sh).
set(FF_FLOAT_TESTS test_clamp test_linsolve test_status test_real_type)
if(FF_REAL_IS_FLOAT)
  set(_kept "")
  set(_skipped "")
  foreach(_src ${FF_TEST_SOURCES})
    get_filename_component(_name ${_src} NAME_WE)
    if(_name IN_LIST FF_FLOAT_TESTS)
      list(APPEND _kept ${_src})
    else()
      list(APPEND _skipped ${_name})
    endif()
  endforeach()
  set(FF_TEST_SOURCES ${_kept})
  string(REPLACE ";" " " _skipped "${_skipped}")
  message(STATUS "FF_REAL=float: not built (double-precision truth and tolerances): ${_skipped}")
endif()
foreach(_src ${FF_TEST_SOURCES})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE ffcore::ffcore)
  target_include_directories(${_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                                              "${PROJECT_SOURCE_DIR}/c/src")
  target_compile_options(${_name} PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
  add_test(NAME ${_name} COMMAND ${_name})
  if(FF_TEST_ENVIRONMENT)
    set_tests_properties(${_name} PROPERTIES ENVIRONMENT "${FF_TEST_ENVIRONMENT}")
  endif()
endforeach()

# test_real_type: sizeof(ff_real) against the option string itself (4 = float, 8 = double).
if(TARGET test_real_type)
  if(FF_REAL STREQUAL "float")
    target_compile_definitions(test_real_type PRIVATE FF_TEST_REAL_BYTES=4)
  else()
    target_compile_definitions(test_real_type PRIVATE FF_TEST_REAL_BYTES=8)
  endif()
endif()

if(FF_TEST_WITH_LAPACKE AND TARGET test_linsolve)
  target_compile_definitions(test_linsolve PRIVATE FF_TEST_HAVE_LAPACKE=1)
  target_include_directories(test_linsolve PRIVATE ${FF_LAPACKE_INCLUDE})
  target_link_libraries(test_linsolve PRIVATE ${FF_LAPACKE_LIB} ${FF_LAPACK_LIB} ${FF_BLAS_LIB})
endif()

# Host-only script tests: symbol check of the built library (libm and compiler
# builtins only, no writable data), the checker's own self-test, and the
# installed-package consumer (find_package + pkg-config). They need bash and
# the host binutils, so they are not registered when cross-compiling.
if(NOT CMAKE_CROSSCOMPILING)
  find_program(FF_BASH bash)
  if(FF_BASH)
    add_test(NAME check_symbols
             COMMAND ${FF_BASH} "${PROJECT_SOURCE_DIR}/scripts/check_symbols.sh"
                     $<TARGET_FILE:ffcore>)
    add_test(NAME check_symbols_selftest
             COMMAND ${CMAKE_COMMAND} -E env "CC=${CMAKE_C_COMPILER}"
                     ${FF_BASH} "${PROJECT_SOURCE_DIR}/scripts/check_symbols.sh" --self-test)
    add_test(NAME consumer_install
             COMMAND ${CMAKE_COMMAND} -E env "CC=${CMAKE_C_COMPILER}"
                     ${FF_BASH} "${PROJECT_SOURCE_DIR}/tests/consumer/run.sh"
                     "-DFF_REAL=${FF_REAL}" "-DFF_MAX_SOLVE_DIM=${FF_MAX_SOLVE_DIM}")
    set_tests_properties(consumer_install PROPERTIES TIMEOUT 600)
  else()
    message(STATUS "bash not found: check_symbols and consumer_install tests not registered")
  endif()
endif()
