# vl_synthesis: parameter sets, segments, coarticulation models and tracks (docs/formats.md §2).
add_library(vl_synthesis
  src/parameter_set.cpp
  src/segments.cpp
  src/text_decoding.cpp
  src/praat_tokens.cpp
  src/textgrid.cpp
  src/textgrid_writer.cpp
  src/tracks.cpp
  src/coarticulation.cpp
  src/sides.cpp)
target_include_directories(vl_synthesis PUBLIC include)
target_link_libraries(vl_synthesis PUBLIC vl_common nlohmann_json::nlohmann_json)

vl_add_test(NAME synthesis_test
  SOURCES src/parameter_set_test.cpp src/segments_test.cpp src/textgrid_test.cpp src/tracks_test.cpp
          src/coarticulation_test.cpp src/sides_test.cpp
  LIBS vl_synthesis vl_test_support)
# Runs Praat (Debian package praat) to write the TextGrids it reads; skips if praat is absent.
vl_add_test(NAME textgrid_praat_test
  SOURCES src/textgrid_praat_test.cpp
  LIBS vl_synthesis)
if(TARGET synthesis_test)
  target_include_directories(synthesis_test PRIVATE src)  # the decoder and tokenizer's own tests
endif()
