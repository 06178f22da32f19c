# vl_stimuli_generator: builds stimulus sets (synthetic: render every word; video: index and
# verify the lab's recordings) into a folder with manifest.csv. Synthetic clips timed to the
# natural talker align its recordings with vl_alignment (light: FFTW, libsndfile).
add_library(vl_stimuli_generator
  src/talker.cpp
  src/video_set.cpp
  src/synthetic_set.cpp
  src/natural_timing.cpp)
target_include_directories(vl_stimuli_generator PUBLIC include)
target_link_libraries(vl_stimuli_generator PUBLIC vl_stimuli vl_common
  PRIVATE vl_render vl_epg_synthetic vl_head vl_media vl_speech vl_synthesis vl_wordlists vl_alignment Threads::Threads)

vl_add_test(NAME stimuli_generator_test SOURCES src/video_set_test.cpp src/synthetic_set_test.cpp
  LIBS vl_stimuli_generator vl_synthesis vl_test_support)
# Synthetic clips timed to Festival "natural" recordings made by ffmpeg (skipped without festival).
vl_add_test(NAME stimuli_timing_test
  SOURCES src/timed_set_test.cpp
  LIBS vl_stimuli_generator vl_alignment vl_alignment_testing vl_render vl_media vl_synthesis vl_test_support)
