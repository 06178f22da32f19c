# The `visemelab` CLI: git-style subcommands, one file each (cmd_<name>.cpp), registering
# themselves with the registry in command_registry.hpp. Each is thin glue over a stage library.
file(GLOB VL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(visemelab main.cpp command_registry.cpp ${VL_COMMAND_SOURCES})
target_link_libraries(visemelab PRIVATE CLI11::CLI11 vl_common)
# Stage libraries link here as they appear; a stage that is not built is simply absent.
foreach(lib vl_wordlists vl_synthesis vl_speech vl_head vl_render vl_stimuli vl_experiment vl_runner vl_analysis vl_training)
  if(TARGET ${lib})
    target_link_libraries(visemelab PRIVATE ${lib})
  endif()
endforeach()
