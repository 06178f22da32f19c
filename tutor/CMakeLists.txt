# vl_tutor: the speech tutor (seed section 9): its data, the internal visemes with their views and
# instructions (data/tutor/internal_visemes.json; docs/formats.md §14), and its pictures, the head
# in the views inside the mouth (render/inside_view.hpp), labelled and captioned (cairo), and its
# lessons: a word's segments, frames at a playback speed, instructions, and the lesson clip.
add_library(vl_tutor src/internal_visemes.cpp src/scene.cpp src/caption.cpp src/pictures.cpp src/lesson.cpp src/playback.cpp)
target_include_directories(vl_tutor PUBLIC include)
target_link_libraries(vl_tutor PUBLIC vl_common vl_render vl_synthesis vl_speech
  PRIVATE vl_head vl_epg_synthetic vl_media vl_time_stretch vl_wordlists nlohmann_json::nlohmann_json PkgConfig::CAIRO)

vl_add_test(NAME tutor_test SOURCES src/internal_visemes_test.cpp LIBS vl_tutor vl_test_support)
vl_add_test(NAME tutor_scene_test SOURCES src/scene_test.cpp LIBS vl_tutor vl_head vl_test_support)
vl_add_test(NAME tutor_playback_test SOURCES src/playback_test.cpp LIBS vl_tutor)
vl_add_test(NAME tutor_lesson_test SOURCES src/lesson_test.cpp LIBS vl_tutor vl_media vl_test_support)

# The tutor's window (tutor_window.hpp): GLFW, Dear ImGui and the session runner's PortAudio output
# (slowed speech time-stretched by vl_time_stretch),
# so only where the runner is built (after experiment/ in the parts' order).
if(TARGET vl_runner)
  add_library(vl_tutor_window src/tutor_window.cpp src/imgui_shell.cpp)
  target_include_directories(vl_tutor_window PUBLIC include PRIVATE src)
  target_link_libraries(vl_tutor_window PUBLIC vl_tutor
    PRIVATE vl_runner vl_render vl_media vl_speech vl_wordlists PkgConfig::IMGUI glfw OpenGL::GL)
endif()
