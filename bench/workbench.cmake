# Workbench benchmark: what one slider step costs before the modeller sees it (the edit, then the
# head posed and drawn in the four views with the palatogram's contacts), against one view drawn
# (the tutor's picture of a sound) in the same run; and saving the edited set against
# ParameterSet::save.
if(TARGET vl_workbench AND TARGET vl_tutor)
  add_executable(workbench_bench ${CMAKE_CURRENT_LIST_DIR}/workbench_bench.cpp)
  target_link_libraries(workbench_bench PRIVATE vl_workbench vl_tutor vl_render benchmark::benchmark)
endif()
