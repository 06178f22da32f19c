# synthesis/: core (parameter sets, segments, coarticulation, tracks), speech (espeak-ng),
# head (the canonical mesh and its deformation). Each part is its own library.
foreach(part core speech head)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
