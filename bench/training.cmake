# Training benchmark (bench/README.md): stage-2 fit of a generated 100-utterance corpus and
# stage-1 marker fitting, each against a baseline measured in the same run.
if(TARGET vl_training)
  add_executable(training_bench ${CMAKE_CURRENT_LIST_DIR}/training_bench.cpp)
  target_link_libraries(training_bench PRIVATE vl_training benchmark::benchmark)
endif()
