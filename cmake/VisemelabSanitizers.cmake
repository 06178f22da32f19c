# Sanitizer and fuzzing builds (scripts/sanitize.sh, scripts/fuzz.sh; CMakePresets.json).
#
# VISEMELAB_SANITIZE="address,undefined" or "thread" instruments every target of the tree, each
# in its own build folder (build-asan, build-tsan): the instrumented code cannot be mixed with the
# normal build's objects. UBSan findings stop the program (-fno-sanitize-recover) so that a test
# fails on one instead of printing a line nobody reads.
#
# VISEMELAB_FUZZ=ON (clang only) compiles everything with libFuzzer's coverage instrumentation plus
# ASan and UBSan, and adds fuzz/: one libFuzzer executable per parser of outside input.
set(VISEMELAB_SANITIZE "" CACHE STRING "Sanitizers for the whole tree: '', 'address,undefined' or 'thread'")
option(VISEMELAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)

if(VISEMELAB_SANITIZE AND VISEMELAB_FUZZ)
  message(FATAL_ERROR "VISEMELAB_FUZZ brings its own sanitizers (address,undefined); leave VISEMELAB_SANITIZE empty")
endif()

if(VISEMELAB_SANITIZE)
  if(NOT VISEMELAB_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "VISEMELAB_SANITIZE='${VISEMELAB_SANITIZE}': use 'address,undefined' or 'thread'")
  endif()
  add_compile_options(-fsanitize=${VISEMELAB_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VISEMELAB_SANITIZE})
  if(VISEMELAB_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(VISEMELAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VISEMELAB_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # fuzzer-no-link: coverage instrumentation for the libraries; only the fuzz executables link
  # libFuzzer's main (-fsanitize=fuzzer, fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
