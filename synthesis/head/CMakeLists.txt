# vl_head: the canonical talking head (procedural mesh built with OpenMesh, parameter fields,
# per-frame deformation). See docs/formats.md.
add_library(vl_head
  src/sculpt.cpp
  src/skin.cpp
  src/parts.cpp
  src/palate.cpp
  src/pharynx.cpp
  src/tongue.cpp
  src/fields.cpp
  src/head.cpp
  src/vertex_subset.cpp
  src/tongue_collision.cpp
  src/proximity.cpp
  src/triangle_set.cpp
  src/tongue_model.cpp
  src/landmarks.cpp
  src/shape.cpp)
target_include_directories(vl_head PUBLIC include PRIVATE src)
target_link_libraries(vl_head PUBLIC vl_common vl_synthesis glm::glm PRIVATE OpenMeshCore)

# Debug tool: dumps the mesh at a phoneme target as OBJ and a shaded preview PNG.
add_executable(vl_head_dump tools/head_dump.cpp)
target_include_directories(vl_head_dump PRIVATE src)
target_link_libraries(vl_head_dump PRIVATE vl_head)

vl_add_test(NAME head_test
  SOURCES src/head_test.cpp
  LIBS vl_head vl_head_testing OpenMeshCore)
vl_add_test(NAME head_sides_test
  SOURCES src/head_sides_test.cpp
  LIBS vl_head)
vl_add_test(NAME head_proximity_test
  SOURCES src/proximity_test.cpp
  LIBS vl_head)

if(TARGET head_test)
  target_include_directories(head_test PRIVATE src)
  target_include_directories(head_sides_test PRIVATE src)
endif()

# Tongue collision with the palate and upper teeth by a liner (seed section 4.3; liner.hpp).
target_sources(vl_head PRIVATE src/liner.cpp src/voxel_screen.cpp)

# Test and benchmark support for the liner, not part of vl_head: a synthetic roof, a tongue-like
# point cloud and the brute-force reference (src/testing/roof_testing.hpp).
if(VISEMELAB_BUILD_TESTS OR VISEMELAB_BUILD_BENCH)
  add_library(vl_head_testing STATIC src/testing/roof_testing.cpp src/testing/head_checks.cpp)
  target_include_directories(vl_head_testing PUBLIC src/testing PRIVATE src)
  target_link_libraries(vl_head_testing PUBLIC vl_head glm::glm)
endif()
vl_add_test(NAME tongue_collision_test
  SOURCES src/tongue_collision_test.cpp
  LIBS vl_head vl_head_testing)
if(TARGET tongue_collision_test)
  target_include_directories(tongue_collision_test PRIVATE src)
endif()
vl_add_test(NAME tongue_model_test
  SOURCES src/tongue_model_test.cpp
  LIBS vl_head vl_head_testing)
if(TARGET tongue_model_test)
  target_include_directories(tongue_model_test PRIVATE src)
endif()
vl_add_test(NAME liner_test
  SOURCES src/liner_test.cpp
  LIBS vl_head vl_head_testing vl_test_support)
