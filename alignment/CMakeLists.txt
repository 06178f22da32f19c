# vl_alignment: phoneme boundaries of natural recordings of known words, by DTW of MFCCs
# against espeak-ng's rendering of the lexicon pronunciation (docs/formats.md §3, "Aligned
# recordings"). FFTW for the spectra, libsndfile for WAV; no render, media or window stack.
# The recordings folder's lookup (find_recording) is vl_stimuli's; a partial build without
# stimuli leaves alignment out.
if(NOT TARGET vl_stimuli)
  message(STATUS "alignment: left out (needs stimuli: vl_stimuli)")
  return()
endif()
add_library(vl_alignment
  src/recording.cpp
  src/natural_recordings.cpp
  src/mfcc.cpp
  src/dtw.cpp
  src/boundary_refinement.cpp
  src/aligner.cpp
  src/alignment_output.cpp)
target_include_directories(vl_alignment PUBLIC include)
target_link_libraries(vl_alignment
  PUBLIC vl_common vl_wordlists vl_synthesis vl_speech vl_stimuli
  PRIVATE PkgConfig::FFTW3 PkgConfig::SNDFILE)

vl_add_test(NAME alignment_test
  SOURCES src/recording_test.cpp src/mfcc_test.cpp src/dtw_test.cpp src/aligner_test.cpp src/alignment_output_test.cpp
  LIBS vl_alignment vl_test_support PkgConfig::SNDFILE)
# Test support: Festival (Debian festival + festvox-kallpc16k) as a talker whose segment times
# are exact, for the tests here and the stimulus generator's timing test.
add_library(vl_alignment_testing STATIC testing/src/festival.cpp)
target_include_directories(vl_alignment_testing PUBLIC testing/include)
target_link_libraries(vl_alignment_testing PUBLIC vl_common vl_synthesis)
# Festival speaks list words at three rates with its own segment times; the aligner must find
# those boundaries (median and 90th-percentile bounds).
vl_add_test(NAME alignment_festival_test TIMEOUT 600
  SOURCES src/festival_accuracy_test.cpp
  LIBS vl_alignment vl_alignment_testing vl_test_support)
