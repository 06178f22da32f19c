# vl_stimuli: stimulus sets (word list x talker -> clips + manifest.csv). Every src/*.cpp that is
# not a *_test.cpp goes into the library; every *_test.cpp into stimuli_test, so a new part of
# the stage is added by adding files only.
file(GLOB VL_STIMULI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB VL_STIMULI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*_test.cpp)
list(REMOVE_ITEM VL_STIMULI_SOURCES ${VL_STIMULI_TESTS})
add_library(vl_stimuli ${VL_STIMULI_SOURCES})
target_include_directories(vl_stimuli PUBLIC include)
target_link_libraries(vl_stimuli PUBLIC vl_common)
# Optional extra dependencies of later parts (the generator) go in stimuli/deps.cmake.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/deps.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/deps.cmake)
endif()
if(VL_STIMULI_TESTS)
  vl_add_test(NAME stimuli_test SOURCES ${VL_STIMULI_TESTS} LIBS vl_stimuli)
endif()
