cmake_minimum_required(VERSION 3.16)
project(ffcore VERSION 0.1.0 LANGUAGES C)

# ---------------------------------------------------------------------------
# Options. Every option says what it does; bad values stop the configure step.
# ---------------------------------------------------------------------------
set(FF_REAL "double" CACHE STRING "Scalar type of the library: double or float")
set_property(CACHE FF_REAL PROPERTY STRINGS double float)
option(FF_BUILD_TESTS "Build the C unit tests (ctest)" ON)
option(FF_BUILD_BENCH "Build the C benchmark executables" ON)
option(FF_WERROR "Treat compiler warnings as errors" ON)
set(FF_MAX_SOLVE_DIM "48" CACHE STRING "Largest dense system solved by ff_linsolve (6 x spacecraft)")
set(FF_MAX_NODES "2048" CACHE STRING "Largest quadrature node count per revolution of eccentric anomaly")
set(FF_DEFAULT_NODES "64" CACHE STRING "Default quadrature nodes per revolution of eccentric anomaly (docs/quadrature.md)")
set(FF_MAX_SPAN_REV "20" CACHE STRING "Longest manoeuvre in revolutions")
set(FF_MAX_SPACECRAFT "8" CACHE STRING "Largest number of spacecraft of one Pontryagin plan")
set(FF_MAX_STEPS "8192" CACHE STRING "Largest number of steps of one Pontryagin plan")

if(FF_REAL STREQUAL "double")
  set(FF_REAL_IS_FLOAT 0)
elseif(FF_REAL STREQUAL "float")
  set(FF_REAL_IS_FLOAT 1)
else()
  message(FATAL_ERROR "FF_REAL must be 'double' or 'float', got '${FF_REAL}'")
endif()

foreach(_opt FF_MAX_SOLVE_DIM FF_MAX_NODES FF_DEFAULT_NODES FF_MAX_SPAN_REV FF_MAX_SPACECRAFT
             FF_MAX_STEPS)
  if(NOT "${${_opt}}" MATCHES "^[1-9][0-9]*$")
    message(FATAL_ERROR "${_opt} must be a positive integer, got '${${_opt}}'")
  endif()
endforeach()
if(FF_DEFAULT_NODES GREATER FF_MAX_NODES)
  message(FATAL_ERROR "FF_DEFAULT_NODES (${FF_DEFAULT_NODES}) exceeds FF_MAX_NODES (${FF_MAX_NODES})")
endif()
if(FF_MAX_STEPS LESS 2)
  message(FATAL_ERROR "FF_MAX_STEPS must be at least 2 (the smallest plan), got ${FF_MAX_STEPS}")
endif()
if(FF_MAX_STEPS GREATER 1000000)
  message(FATAL_ERROR "FF_MAX_STEPS must be at most 1000000 (int buffer sizes), got ${FF_MAX_STEPS}")
endif()
if(FF_MAX_SPACECRAFT GREATER 64)
  message(FATAL_ERROR "FF_MAX_SPACECRAFT must be at most 64, got ${FF_MAX_SPACECRAFT}")
endif()
if(FF_MAX_SOLVE_DIM LESS 6)
  message(FATAL_ERROR "FF_MAX_SOLVE_DIM must be at least 6, got ${FF_MAX_SOLVE_DIM}")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# Generated configuration header (no timestamps, reproducible).
set(FF_GENERATED_INCLUDE "${CMAKE_CURRENT_BINARY_DIR}/generated/include")
configure_file(c/include/ffcore/ff_config.h.in
               "${FF_GENERATED_INCLUDE}/ffcore/ff_config.h" @ONLY)

set(FF_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wstrict-prototypes
                -Wmissing-prototypes -Wdouble-promotion -Wundef)
if(FF_REAL_IS_FLOAT)
  # float builds: double literals are intended to be narrowed by casts in the source
  list(REMOVE_ITEM FF_WARNINGS -Wdouble-promotion)
endif()
if(FF_WERROR)
  list(APPEND FF_WARNINGS -Werror)
endif()
# Floating-point contraction off on every compiler and target: a fused multiply-add rounds
# once where the source rounds twice, so with contraction the same source gives other bits
# on targets with FMA (aarch64, powerpc, Cortex-M7) than on the host. gcc already defaults to
# off in ISO C mode and clang to "on" (within one expression); saying it here makes every
# build of the library, the tests and the firmware compute what the source says.
set(FF_FP_FLAGS -ffp-contract=off)

file(GLOB FF_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/c/src/*.c")
add_library(ffcore STATIC ${FF_SOURCES})
add_library(ffcore::ffcore ALIAS ffcore)
target_include_directories(ffcore
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/c/include>
    $<BUILD_INTERFACE:${FF_GENERATED_INCLUDE}>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/c/src")
target_compile_options(ffcore PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
# libm only: the one library the core may use.
# Linked by name (not by absolute path) so the exported target stays relocatable.
find_library(FF_LIBM m)
if(FF_LIBM)
  target_link_libraries(ffcore PUBLIC m)
  set(FF_PC_LIBS_PRIVATE "-lm")
else()
  set(FF_PC_LIBS_PRIVATE "")
endif()

# ---------------------------------------------------------------------------
# Install: headers, static library, CMake package config, pkg-config file.
# ---------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ffcore EXPORT ffcoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY c/include/ffcore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES "${FF_GENERATED_INCLUDE}/ffcore/ff_config.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffcore)
install(EXPORT ffcoreTargets NAMESPACE ffcore::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ffcore)
configure_package_config_file(cmake/ffcoreConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/ffcoreConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ffcore)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ffcoreConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ffcoreConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/ffcoreConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ffcore)
configure_file(cmake/ffcore.pc.in "${CMAKE_CURRENT_BINARY_DIR}/ffcore.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ffcore.pc"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND (FF_BUILD_TESTS OR FF_BUILD_BENCH))
  message(FATAL_ERROR "FF_BUILD_TESTS and FF_BUILD_BENCH need an operating system: bare-metal "
                      "(Generic) builds take -DFF_BUILD_TESTS=OFF -DFF_BUILD_BENCH=OFF (the "
                      "toolchains/cortex-m*.cmake files default them so); their test is the "
                      "firmware image (firmware/, docs/targets.md)")
endif()
if(FF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/c)
  add_subdirectory(tests/golden) # the golden bit-for-bit replay (tests/golden/README.md)
endif()
if(FF_BUILD_BENCH)
  add_subdirectory(benchmarks/c)
endif()
# Validation dump: firmware image on bare metal, ff_validation_dump elsewhere (firmware/).
add_subdirectory(firmware)
