# Stimulus rendering benchmark (bench/README.md): render + deform + encode words at 640x480, 30 fps,
# against (a) drawing and reading back the neutral head and (b) encoding a constant picture,
# measured in the same run. VL_BENCH_WORDS=all for the 264-word test list (default: 12 words).
if(TARGET vl_render AND TARGET vl_head AND TARGET vl_speech AND TARGET vl_wordlists)
  add_executable(render_bench ${CMAKE_CURRENT_LIST_DIR}/render_bench.cpp)
  target_link_libraries(render_bench PRIVATE vl_render vl_head vl_speech vl_wordlists benchmark::benchmark)
  target_compile_definitions(render_bench PRIVATE VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
