# vl_tutor: the speech tutor (seed section 9): its data, the internal visemes with their views and
# instructions (data/tutor/internal_visemes.json; docs/formats.md §14), and its pictures, the head
# in the views inside the mouth (render/inside_view.hpp), labelled and captioned (cairo), and its
# lessons: a word's segments, frames at a playback speed, instructions, and the lesson clip.
add_library(vl_tutor src/internal_visemes.cpp src/scene.cpp src/caption.cpp src/pictures.cpp src/lesson.cpp)
target_include_directories(vl_tutor PUBLIC include)
target_link_libraries(vl_tutor PUBLIC vl_common vl_render vl_synthesis vl_speech
  PRIVATE vl_head vl_epg_synthetic vl_media vl_wordlists nlohmann_json::nlohmann_json PkgConfig::CAIRO)

vl_add_test(NAME tutor_test SOURCES src/internal_visemes_test.cpp LIBS vl_tutor vl_test_support)
vl_add_test(NAME tutor_scene_test SOURCES src/scene_test.cpp LIBS vl_tutor vl_head vl_test_support)
vl_add_test(NAME tutor_lesson_test SOURCES src/lesson_test.cpp LIBS vl_tutor vl_media vl_test_support)
