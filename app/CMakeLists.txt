# The `visemelab` CLI: git-style subcommands, one file each (cmd_<name>.cpp), registering
# themselves with the registry in command_registry.hpp. Each is thin glue over a stage library.
#
# A command file names the stage libraries it needs in a line
#   // visemelab-requires: vl_synthesis vl_speech
# and is left out of a partial build (VISEMELAB_PARTS) that lacks one of them.
set(VL_STAGE_LIBS vl_wordlists vl_synthesis vl_speech vl_head vl_render vl_stimuli vl_stimuli_generator vl_experiment
    vl_runner vl_analysis vl_training)
file(GLOB VL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
set(VL_ENABLED_COMMANDS "")
foreach(src ${VL_COMMAND_SOURCES})
  file(STRINGS ${src} req_line REGEX "^// visemelab-requires:")
  string(REGEX REPLACE "^// visemelab-requires:" "" reqs "${req_line}")
  separate_arguments(reqs)
  set(ok TRUE)
  foreach(r ${reqs})
    if(NOT TARGET ${r})
      set(ok FALSE)
    endif()
  endforeach()
  if(ok)
    list(APPEND VL_ENABLED_COMMANDS ${src})
  else()
    get_filename_component(n ${src} NAME)
    message(STATUS "visemelab: leaving out ${n} (needs ${reqs})")
  endif()
endforeach()
add_executable(visemelab main.cpp command_registry.cpp ${VL_ENABLED_COMMANDS})
target_link_libraries(visemelab PRIVATE CLI11::CLI11 vl_common)
foreach(lib ${VL_STAGE_LIBS})
  if(TARGET ${lib})
    target_link_libraries(visemelab PRIVATE ${lib})
  endif()
endforeach()
