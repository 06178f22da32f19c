# The articulation workbench (seed section 9, Figure 5): a modeller's sliders over a parameter set.
# vl_workbench: editing with undo and saving the loaded file with only the edited fields changed
# (edit_session.hpp); natural tongue data shown over the head and fitted from the panel
# (natural_data.hpp, training's tongue fits). vl_workbench_window: its GLFW + Dear ImGui window,
# drawing with the tutor's scene, where the tutor's window is built.
if(NOT (TARGET vl_training AND TARGET vl_epg_synthetic AND TARGET vl_head))
  return()
endif()
add_library(vl_workbench src/edit_session.cpp src/natural_data.cpp)
target_include_directories(vl_workbench PUBLIC include)
target_link_libraries(vl_workbench PUBLIC vl_synthesis vl_training vl_epg_synthetic vl_common nlohmann_json::nlohmann_json
  PRIVATE vl_head)

vl_add_test(NAME workbench_test SOURCES src/edit_session_test.cpp src/natural_data_test.cpp LIBS vl_workbench vl_head vl_test_support)

if(TARGET vl_tutor_window)
  add_library(vl_workbench_window src/workbench_window.cpp)
  target_include_directories(vl_workbench_window PUBLIC include)
  target_link_libraries(vl_workbench_window PUBLIC vl_workbench
    PRIVATE vl_tutor vl_tutor_window vl_runner vl_render vl_head vl_media vl_speech vl_wordlists PkgConfig::IMGUI glfw OpenGL::GL)
endif()
