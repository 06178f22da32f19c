# vl_experiment: counterbalanced plans, the crash-safe trial store, the tidy trials CSV and
# simulated observers (docs/formats.md §6). The session runner (GLFW) lives in runner/.
add_library(vl_experiment
  src/plan.cpp
  src/trial_store.cpp
  src/trials_csv.cpp
  src/observer.cpp
  src/simulate.cpp
  src/visible_observer.cpp
  src/simulation_record.cpp)
target_include_directories(vl_experiment PUBLIC include)
target_link_libraries(vl_experiment
  PUBLIC vl_common vl_wordlists vl_stimuli vl_features nlohmann_json::nlohmann_json
  PRIVATE SQLite::SQLite3)

file(GLOB VL_EXPERIMENT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*_test.cpp)
if(VL_EXPERIMENT_TESTS)
  vl_add_test(NAME experiment_test SOURCES ${VL_EXPERIMENT_TESTS} LIBS vl_experiment vl_test_support SQLite::SQLite3)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/runner/CMakeLists.txt)
  add_subdirectory(runner)
endif()
if(TARGET vl_runner)
  add_subdirectory(stations)
endif()

add_subdirectory(online)
