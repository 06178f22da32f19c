# Integration tests that run the built `visemelab` CLI as a user would (end to end, across
# stages). Unit tests live beside the code of each stage.
vl_add_test(NAME cli_test SOURCES src/cli_test.cpp src/front_test.cpp src/batch_test.cpp src/run_command.cpp
  LIBS vl_common vl_synthesis)
add_dependencies(cli_test visemelab)

# The light stage executables (and the front) must not load the render, media or window stacks:
# ldd on each, failing on OpenImageIO, FFmpeg, GLFW, EGL/GL or PortAudio (VL_BUILT_LIGHT_STAGES
# comes from app/CMakeLists.txt).
if(VISEMELAB_BUILD_TESTS AND TARGET visemelab)
  set(vl_light_files --front $<TARGET_FILE:visemelab>)
  foreach(stage ${VL_BUILT_LIGHT_STAGES})
    list(APPEND vl_light_files $<TARGET_FILE:${stage}>)
  endforeach()
  add_test(NAME light_executables COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/light_executables.sh ${vl_light_files})
endif()
