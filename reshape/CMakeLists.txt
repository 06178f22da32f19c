# vl_reshape: reshaping the canonical head to a new talker (seed section 6, Figure 14): landmarks
# files, the landmarks' similarity (Umeyama), Shepard interpolation, the projection of a target
# mesh (OpenMesh) onto the sphere about the head's centre, the reshape, and talker files
# (docs/formats.md "Landmarks files", "Talker files").
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(vl_reshape
  src/landmarks.cpp
  src/similarity.cpp
  src/shepard.cpp
  src/target_mesh.cpp
  src/spherical_projection.cpp
  src/reshape.cpp
  src/talker_file.cpp)
target_include_directories(vl_reshape PUBLIC include)
target_link_libraries(vl_reshape PUBLIC vl_head vl_common glm::glm PRIVATE OpenMeshCore Eigen3::Eigen nlohmann_json::nlohmann_json)

# Targets with known answers (reshape_testing.hpp) for the tests, the benchmark and the docs'
# triptych; not part of vl_reshape.
if(VISEMELAB_BUILD_TESTS OR VISEMELAB_BUILD_BENCH)
  add_library(vl_reshape_testing STATIC src/testing/reshape_testing.cpp)
  target_include_directories(vl_reshape_testing PUBLIC src/testing)
  target_link_libraries(vl_reshape_testing PUBLIC vl_reshape vl_head glm::glm)
endif()
vl_add_test(NAME reshape_test
  SOURCES src/similarity_test.cpp src/spherical_projection_test.cpp src/reshape_test.cpp src/talker_head_test.cpp
  LIBS vl_reshape vl_reshape_testing vl_head_testing vl_test_support TIMEOUT 600)
