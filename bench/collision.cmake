# Tongue collision benchmark: the liner (liner.hpp) correcting a strongly colliding tongue-like
# cloud of 2,500 points, against the brute-force nearest-triangle projection in the same run.
if(TARGET vl_head_testing)
  add_executable(collision_bench ${CMAKE_CURRENT_LIST_DIR}/collision_bench.cpp)
  target_link_libraries(collision_bench PRIVATE vl_head vl_head_testing benchmark::benchmark)
endif()
