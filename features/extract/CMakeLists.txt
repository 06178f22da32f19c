# vl_features_extract: measuring the features of stimulus sets (`visemelab observe`): FFmpeg
# decoding (vl_media), the head's landmarks (vl_head) and the ID render through EGL (vl_render).
add_library(vl_features_extract
  src/mouth_roi.cpp
  src/dct_features.cpp
  src/lip_geometry.cpp
  src/observe_sets.cpp)
target_include_directories(vl_features_extract PUBLIC include)
target_link_libraries(vl_features_extract PUBLIC vl_features vl_render vl_head vl_media vl_stimuli vl_synthesis vl_common)
vl_add_test(NAME features_extract_test SOURCES src/features_extract_test.cpp
  LIBS vl_features_extract vl_test_support)
