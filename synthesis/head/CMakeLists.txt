# vl_head: the canonical talking head (procedural mesh built with OpenMesh, parameter fields,
# per-frame deformation). See docs/formats.md.
add_library(vl_head
  src/sculpt.cpp
  src/skin.cpp
  src/parts.cpp
  src/palate.cpp
  src/fields.cpp
  src/head.cpp
  src/vertex_subset.cpp
  src/proximity.cpp)
target_include_directories(vl_head PUBLIC include PRIVATE src)
target_link_libraries(vl_head PUBLIC vl_common vl_synthesis glm::glm PRIVATE OpenMeshCore)

# Debug tool: dumps the mesh at a phoneme target as OBJ and a shaded preview PNG.
add_executable(vl_head_dump tools/head_dump.cpp)
target_include_directories(vl_head_dump PRIVATE src)
target_link_libraries(vl_head_dump PRIVATE vl_head)

vl_add_test(NAME head_test
  SOURCES src/head_test.cpp
  LIBS vl_head OpenMeshCore)
vl_add_test(NAME head_proximity_test
  SOURCES src/proximity_test.cpp
  LIBS vl_head)

if(TARGET head_test)
  target_include_directories(head_test PRIVATE src)
endif()
