# vl_runner: the session runner (seed section 2; docs/formats.md §7): a GLFW window with OpenGL 3.3 core, text by Dear
# ImGui in DejaVu Sans, clips pre-decoded (vl_media), feedback audio through PortAudio, and
# the flow (instructions, trials, feedback, closing) writing to the vl_experiment trial store.
if(NOT IMGUI_FOUND)
  message(WARNING "imgui (pkg-config) not found: vl_runner and `visemelab run` are not built")
  return()
endif()

add_library(vl_runner
  src/glfw_window.cpp
  src/audio_output.cpp
  src/frame_pacer.cpp
  src/clip_presenter.cpp
  src/response_field.cpp
  src/event_log.cpp
  src/preflight.cpp
  src/screens.cpp
  src/session.cpp)
target_include_directories(vl_runner PUBLIC include)
target_link_libraries(vl_runner
  PUBLIC vl_experiment vl_stimuli vl_wordlists vl_media vl_common nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::IMGUI glfw OpenGL::GL Freetype::Freetype PkgConfig::PORTAUDIO
          Threads::Threads)

# Pure logic: no display, no audio device.
vl_add_test(NAME runner_unit_test
  SOURCES src/response_field_test.cpp src/frame_pacer_test.cpp src/session_options_test.cpp src/preflight_test.cpp
          src/event_log_test.cpp
  LIBS vl_runner vl_test_support)

# Audio through a JACK dummy server (jackd and ffmpeg from tests/support's desktop.hpp). The
# real `visemelab run` in a window under Xvfb is a CLI test: tests/src/runner_window_test.cpp.
vl_add_test(NAME runner_media_test RESOURCE_LOCK x11_and_jack
  SOURCES src/audio_output_test.cpp
  LIBS vl_runner vl_test_support)
