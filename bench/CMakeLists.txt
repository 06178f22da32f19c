# Benchmarks (Google Benchmark). Each area adds bench/<area>.cmake; run them all with
# scripts/bench.sh. Every benchmark reports a baseline measured in the same run.
find_package(benchmark REQUIRED)
file(GLOB VL_BENCH_PARTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${VL_BENCH_PARTS})
  include(${part})
endforeach()
