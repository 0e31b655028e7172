if(NOT TARGET quadsmc_sim)
  message(STATUS "quadsmc: benchmarks need quad_sim's library (QUADSMC_BUILD_APPS=ON): skipped")
  return()
endif()
add_executable(quadsmc_bench bench_quadsmc.cpp)
target_link_libraries(quadsmc_bench PRIVATE quadsmc::quadsmc benchmark::benchmark)
target_link_libraries(quadsmc_bench PRIVATE quadsmc_sim)
# Benchmarks are measured, not tested: ctest only checks that they run (a few ms each).
add_test(NAME bench_smoke COMMAND quadsmc_bench --benchmark_min_time=0.001 --benchmark_filter=Step|Update|Batch/flights:1/)
