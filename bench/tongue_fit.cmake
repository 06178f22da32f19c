# Tongue-fit benchmark (bench/README.md, "Tongue fit"): one cost cycle for ~1,000 points and a
# full 18-phoneme fit, beside the model's own evaluation measured in the same run.
if(TARGET vl_training AND TARGET vl_head)
  add_executable(tongue_fit_bench ${CMAKE_CURRENT_LIST_DIR}/tongue_fit_bench.cpp)
  target_link_libraries(tongue_fit_bench PRIVATE vl_training benchmark::benchmark)
endif()
