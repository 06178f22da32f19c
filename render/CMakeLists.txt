# vl_render: OpenGL 3.3 core rendering of the canonical head (offscreen through EGL surfaceless
# on Mesa, or in a GLFW window: one drawing path), PNG frames (OpenImageIO), H.264+AAC MP4
# clips (through vl_media) and ClipRenderer, the whole tracks -> deform -> draw -> readback ->
# encode pipeline with the stages overlapped across threads. See docs/formats.md.
set(VL_RENDER_SOURCES
  src/gl_functions.cpp
  src/offscreen_context.cpp
  src/window_context.cpp
  src/camera.cpp
  src/appearance.cpp
  src/head_renderer.cpp
  src/draw_style.cpp
  src/frame_target.cpp
  src/image.cpp)
set(VL_RENDER_LINK
  PUBLIC vl_common vl_synthesis vl_media glm::glm
  PRIVATE OpenGL::EGL glfw OpenImageIO::OpenImageIO Threads::Threads)

# The clip pipeline needs the head (vl_head) and the speech audio (vl_speech); both are built by
# other parts of synthesis/, so it joins the library only when they exist.
if(TARGET vl_head AND TARGET vl_speech)
  list(APPEND VL_RENDER_SOURCES src/clip_renderer.cpp src/clip_metadata.cpp src/inside_view.cpp)
  list(APPEND VL_RENDER_LINK PUBLIC vl_head vl_speech)
endif()

add_library(vl_render ${VL_RENDER_SOURCES})
target_include_directories(vl_render PUBLIC include)
if(NOT TARGET vl_head)
  # The mesh type is a plain struct in head.hpp; the renderer proper needs only the header.
  target_include_directories(vl_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../synthesis/head/include)
endif()
target_link_libraries(vl_render ${VL_RENDER_LINK})

vl_add_test(NAME render_gl_test
  SOURCES src/render_gl_test.cpp src/test_meshes.cpp
  LIBS vl_render)
vl_add_test(NAME render_video_test
  SOURCES src/render_video_test.cpp
  LIBS vl_render)

if(TARGET vl_head AND TARGET vl_speech)
  vl_add_test(NAME render_clip_test
    SOURCES src/render_clip_test.cpp
    LIBS vl_render nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
  vl_add_test(NAME render_articulation_test
    SOURCES src/render_articulation_test.cpp
    LIBS vl_render)
  vl_add_test(NAME render_palate_test
    SOURCES src/render_palate_test.cpp
    LIBS vl_render)
  vl_add_test(NAME render_inside_test
    SOURCES src/render_inside_test.cpp
    LIBS vl_render)
  vl_add_test(NAME render_section_test
    SOURCES src/render_section_test.cpp
    LIBS vl_render)
endif()

# The window half of the drawing path (GLFW); starts its own Xvfb when there is no DISPLAY.
vl_add_test(NAME render_window_test RESOURCE_LOCK x11_and_jack
  SOURCES src/render_window_test.cpp src/test_meshes.cpp
  LIBS vl_render)

# The docs' reshape triptych (scripts/make_docs_stills.sh): canonical, target and reshaped heads.
if(TARGET vl_reshape_testing AND TARGET vl_head)
  add_executable(vl_reshape_triptych tools/reshape_triptych.cpp)
  target_link_libraries(vl_reshape_triptych PRIVATE vl_render vl_reshape vl_reshape_testing)
endif()
