# Reshaping benchmark: the canonical head reshaped to a 555,264-triangle target (the canonical
# outer surface subdivided twice and reproportioned), reading the binary PLY and the reshape,
# against one pass over the target's triangles (the floor of any method that looks at each
# once), same run; and a talker's per-frame deform against the canonical head's.
if(TARGET vl_reshape_testing)
  add_executable(reshape_bench ${CMAKE_CURRENT_LIST_DIR}/reshape_bench.cpp)
  target_link_libraries(reshape_bench PRIVATE vl_reshape vl_reshape_testing benchmark::benchmark)
  target_compile_definitions(reshape_bench PRIVATE VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
