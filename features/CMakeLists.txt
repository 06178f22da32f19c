# vl_features: what a speechreader can see in each clip of a stimulus set, as files
# (docs/formats.md §13): the features folder written by `visemelab observe` and read by the
# visible observer of `visemelab simulate`. Light: common and JSON only, so the experiment
# stage reads features without the media and render stacks. The extraction (FFmpeg decoding,
# the head's landmarks, the ID render) is its own library in extract/.
add_library(vl_features src/visible_features.cpp)
target_include_directories(vl_features PUBLIC include)
target_link_libraries(vl_features PUBLIC vl_common PRIVATE nlohmann_json::nlohmann_json)
vl_add_test(NAME features_test SOURCES src/visible_features_test.cpp LIBS vl_features vl_test_support)

if(TARGET vl_render AND TARGET vl_media AND TARGET vl_stimuli)
  add_subdirectory(extract)
endif()
