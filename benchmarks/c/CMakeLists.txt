# C benchmarks (FF_BUILD_BENCH=ON). They print figures and never fail on speed.
#   bench_eo          - plan / T(theta) / xi(theta) timings on the paper's case (Cho et al. 2008)
#   quad_convergence  - |dJ|/J of the S~ quadrature versus node count (docs/quadrature.md)
foreach(_bench bench_eo quad_convergence)
  add_executable(${_bench} ${_bench}.c)
  target_link_libraries(${_bench} PRIVATE ffcore::ffcore)
  target_compile_options(${_bench} PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
  # clock_gettime / CLOCK_MONOTONIC need POSIX on top of strict C99
  target_compile_definitions(${_bench} PRIVATE _POSIX_C_SOURCE=199309L)
endforeach()

if(FF_BUILD_TESTS)
  # The convergence study doubles as a test: it exits non-zero if the default
  # node count misses |dJ|/J <= 1e-12 on any documented case.
  add_test(NAME quad_convergence COMMAND quad_convergence --check)
endif()

# bench_pontryagin - ff_pmp_plan time against n (250..8000) and N (1..8), and the dense recurrences
add_executable(bench_pontryagin bench_pontryagin.c)
target_link_libraries(bench_pontryagin PRIVATE ffcore::ffcore)
target_include_directories(bench_pontryagin PRIVATE "${PROJECT_SOURCE_DIR}/tests/c") # gto_scenario.h
target_compile_options(bench_pontryagin PRIVATE ${FF_WARNINGS} ${FF_FP_FLAGS})
target_compile_definitions(bench_pontryagin PRIVATE _POSIX_C_SOURCE=199309L)
