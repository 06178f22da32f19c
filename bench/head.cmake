# Head deformation benchmark: Head construction and one deform() per frame (positions +
# normals), against copying the same vertex arrays (the memory-traffic floor), same run.
if(TARGET vl_head)
  add_executable(head_bench ${CMAKE_CURRENT_LIST_DIR}/head_bench.cpp)
  target_link_libraries(head_bench PRIVATE vl_head benchmark::benchmark)
  target_compile_definitions(head_bench PRIVATE VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
