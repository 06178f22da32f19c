# Time-stretching benchmark: an espeak-ng word stretched by 2, 4 and 8 (the tutor's slowed
# speeds, media/time_stretch.hpp), against decoding and resampling the same word to a device
# format (what the tutor does to the speech at every speed), same run.
add_executable(time_stretch_bench ${CMAKE_CURRENT_LIST_DIR}/time_stretch_bench.cpp)
target_link_libraries(time_stretch_bench PRIVATE vl_time_stretch vl_media vl_speech vl_wordlists benchmark::benchmark)
