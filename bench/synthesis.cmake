# Coarticulation benchmark: tracks for all 264 test words at 100 fps (bench/README.md).
add_executable(synthesis_bench ${CMAKE_CURRENT_LIST_DIR}/synthesis_bench.cpp)
target_link_libraries(synthesis_bench PRIVATE vl_synthesis vl_speech vl_wordlists benchmark::benchmark)
target_compile_definitions(synthesis_bench PRIVATE VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
