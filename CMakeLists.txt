# visemelab: animated visible-speech synthesis and its perceptual evaluation.
# One library per pipeline stage (see docs/architecture.md); the `visemelab` CLI in app/ is thin glue.
cmake_minimum_required(VERSION 3.25)
project(visemelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(VISEMELAB_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(VISEMELAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VISEMELAB_BUILD_BENCH "Build the benchmarks in bench/" ON)

add_compile_options(-Wall -Wextra)
if(VISEMELAB_WERROR)
  add_compile_options(-Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VisemelabSanitizers)
include(VisemelabDependencies)
include(VisemelabTesting)

# Where bundled data lives; compiled in so the CLI finds its defaults from any working directory.
set(VISEMELAB_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})

execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE VISEMELAB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR NOT VISEMELAB_GIT_COMMIT)
  set(VISEMELAB_GIT_COMMIT unknown)
endif()

# VISEMELAB_PARTS limits the build to some folders (e.g. "common;wordlists;synthesis") while
# others are being written; the default builds everything. media (FFmpeg decode and encode)
# comes with any part that reads or writes clips.
set(VISEMELAB_ALL_PARTS common wordlists synthesis reshape media render stimuli features alignment experiment tutor analysis training workbench app tests)
set(VISEMELAB_PARTS "${VISEMELAB_ALL_PARTS}" CACHE STRING "Folders to build")
set(vl_parts ${VISEMELAB_PARTS})
foreach(part render stimuli experiment)
  if(part IN_LIST vl_parts AND NOT "media" IN_LIST vl_parts)
    list(APPEND vl_parts media)
  endif()
endforeach()
# The experiment's visible observer reads features files (features/); a build folder configured
# before that part existed has it missing from its cached VISEMELAB_PARTS.
if("experiment" IN_LIST vl_parts AND NOT "features" IN_LIST vl_parts)
  list(APPEND vl_parts features)
endif()
# The tutor's data (tutor/) came after render; a build folder configured before it existed has it
# missing from its cached VISEMELAB_PARTS.
if("render" IN_LIST vl_parts AND NOT "tutor" IN_LIST vl_parts)
  list(APPEND vl_parts tutor)
endif()
# Reshaping to other talkers (reshape/) came after render; the render stage's --head and the
# reshape command need it, and a build folder configured before it existed has it missing from
# its cached VISEMELAB_PARTS.
if(("render" IN_LIST vl_parts OR "app" IN_LIST vl_parts) AND "synthesis" IN_LIST vl_parts AND NOT "reshape" IN_LIST vl_parts)
  list(APPEND vl_parts reshape)
endif()
# The articulation workbench (workbench/) came after training; a build folder configured before it
# existed has it missing from its cached VISEMELAB_PARTS.
if("tutor" IN_LIST vl_parts AND "training" IN_LIST vl_parts AND NOT "workbench" IN_LIST vl_parts)
  list(APPEND vl_parts workbench)
endif()
# Test support (temporary folders, running programs, test clips) for every part's tests.
if(VISEMELAB_BUILD_TESTS)
  add_subdirectory(tests/support)
endif()
foreach(part ${VISEMELAB_ALL_PARTS})
  if(part IN_LIST vl_parts)
    add_subdirectory(${part})
  endif()
endforeach()
if(VISEMELAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VISEMELAB_FUZZ)
  add_subdirectory(fuzz)
endif()
include(VisemelabInstall)
