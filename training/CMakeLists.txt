# vl_training: fitting phoneme definitions to measured tracks (stage 2) and control parameters
# to marker positions (stage 1) with Ceres Solver; seed section 7, issue "training".
add_library(vl_training
  src/corpus.cpp
  src/frame_cost.cpp
  src/trainer.cpp
  src/fit_report.cpp
  src/synthetic_corpus.cpp
  src/rigid_alignment.cpp
  src/markers.cpp)
target_include_directories(vl_training PUBLIC include)
target_link_libraries(vl_training PUBLIC vl_synthesis vl_common Ceres::ceres nlohmann_json::nlohmann_json Threads::Threads)

# Stage 1 (marker positions -> control parameters) needs the canonical head.
if(TARGET vl_head)
  target_sources(vl_training PRIVATE src/marker_fit.cpp src/synthetic_markers.cpp src/tongue_fit.cpp src/tongue_rays.cpp src/tongue_data.cpp src/tongue_fit_figures.cpp src/tongue_surface_figure.cpp src/synthetic_tongue.cpp)
  if(TARGET vl_epg_synthetic)
    target_sources(vl_training PRIVATE src/tongue_epg_fit.cpp src/tongue_epg_figures.cpp)
    target_link_libraries(vl_training PUBLIC vl_epg_synthetic)
  endif()
  target_link_libraries(vl_training PUBLIC vl_head PRIVATE OpenMeshCore PkgConfig::CAIRO)
  target_compile_definitions(vl_training PUBLIC VISEMELAB_TRAINING_HAS_HEAD=1)
endif()

set(VL_TRAINING_TESTS src/corpus_test.cpp src/frame_cost_test.cpp src/trainer_test.cpp src/rigid_alignment_test.cpp)
list(APPEND VL_TRAINING_TESTS src/markers_test.cpp)
if(TARGET vl_head)
  list(APPEND VL_TRAINING_TESTS src/marker_fit_test.cpp src/tongue_fit_test.cpp src/tongue_data_test.cpp)
  if(TARGET vl_epg_synthetic)
    list(APPEND VL_TRAINING_TESTS src/tongue_epg_fit_test.cpp)
  endif()
endif()
vl_add_test(NAME training_test SOURCES ${VL_TRAINING_TESTS} LIBS vl_training vl_test_support TIMEOUT 600)
# `visemelab train` itself is tested in tests/ (training_cli_test).
