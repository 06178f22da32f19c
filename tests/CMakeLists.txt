# Tests that run the built `visemelab` CLI as a user would: exit codes, messages naming the
# flag, files that match what the libraries produce. These are the only test targets that
# depend on the executable; each library's own tests live beside its code and link the library
# and vl_test_support (tests/support/) only.
set(VL_CLI_TESTS cli_test)
vl_add_test(NAME cli_test SOURCES src/cli_test.cpp src/front_test.cpp src/batch_test.cpp LIBS vl_common vl_synthesis vl_test_support)
if(TARGET vl_analysis)
  vl_add_test(NAME analysis_cli_test SOURCES src/analysis_cli_test.cpp
    LIBS vl_analysis vl_test_support nlohmann_json::nlohmann_json)
  if(TARGET analysis_cli_test)
    target_include_directories(analysis_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)  # test_support.hpp
  endif()
  list(APPEND VL_CLI_TESTS analysis_cli_test)
endif()
if(TARGET vl_epg)
  vl_add_test(NAME epg_cli_test SOURCES src/epg_cli_test.cpp LIBS vl_epg vl_test_support)
  list(APPEND VL_CLI_TESTS epg_cli_test)
  vl_add_test(NAME synthetic_epg_cli_test SOURCES src/synthetic_epg_cli_test.cpp LIBS vl_epg vl_test_support)
  list(APPEND VL_CLI_TESTS synthetic_epg_cli_test)
endif()
if(TARGET vl_experiment)
  vl_add_test(NAME experiment_cli_test SOURCES src/experiment_cli_test.cpp LIBS vl_experiment vl_test_support)
  list(APPEND VL_CLI_TESTS experiment_cli_test)
endif()
if(TARGET vl_online)
  vl_add_test(NAME online_cli_test SOURCES src/online_cli_test.cpp LIBS vl_common vl_test_support)
  list(APPEND VL_CLI_TESTS online_cli_test)
  # The online study in Debian's chromium (headless, as root: --no-sandbox), driven by
  # puppeteer-core from experiment/online/web (npm ci by scripts/setup.sh). Skipped (77) only
  # when chromium is not installed.
  if(VISEMELAB_BUILD_TESTS AND TARGET visemelab)
    add_test(NAME online_browser_test
      COMMAND bash ${PROJECT_SOURCE_DIR}/experiment/online/web/test/browser_test.sh $<TARGET_FILE:visemelab>
              ${CMAKE_CURRENT_BINARY_DIR}/online_browser_test ${CMAKE_CURRENT_BINARY_DIR}/online_browser_test/screenshots)
    set_tests_properties(online_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()
if(TARGET vl_training AND TARGET vl_head)
  vl_add_test(NAME training_cli_test TIMEOUT 600 SOURCES src/training_cli_test.cpp
    LIBS vl_training vl_test_support nlohmann_json::nlohmann_json)
  list(APPEND VL_CLI_TESTS training_cli_test)
endif()
if(TARGET vl_training AND TARGET vl_epg_synthetic)
  vl_add_test(NAME tongue_fit_cli_test TIMEOUT 600 SOURCES src/tongue_fit_cli_test.cpp
    LIBS vl_training vl_test_support nlohmann_json::nlohmann_json PkgConfig::CAIRO)
  list(APPEND VL_CLI_TESTS tongue_fit_cli_test)
endif()
if(TARGET vl_runner)
  # Refusals before any window opens: no display needed.
  vl_add_test(NAME run_cli_test SOURCES src/run_cli_test.cpp LIBS vl_experiment vl_test_support)
  # `visemelab run` in a real window under Xvfb, typed at by xdotool, audio through JACK.
  vl_add_test(NAME runner_window_test TIMEOUT 600 RESOURCE_LOCK x11_and_jack
    SOURCES src/runner_window_test.cpp
    LIBS vl_runner vl_experiment vl_stimuli vl_test_support)
  list(APPEND VL_CLI_TESTS run_cli_test runner_window_test)
  # A view comparison: two views of one set as two talkers, stimuli -> plan -> runner -> analyze.
  vl_add_test(NAME view_comparison_test TIMEOUT 600 RESOURCE_LOCK x11_and_jack
    SOURCES src/view_comparison_test.cpp
    LIBS vl_render vl_experiment vl_test_support)
  list(APPEND VL_CLI_TESTS view_comparison_test)
endif()
if(TARGET vl_stations)
  # `visemelab run --stations` and four `visemelab station` windows on one Xvfb, audio through JACK.
  vl_add_test(NAME stations_window_test TIMEOUT 600 RESOURCE_LOCK x11_and_jack
    SOURCES src/stations_window_test.cpp
    LIBS vl_experiment vl_stimuli vl_test_support)
  list(APPEND VL_CLI_TESTS stations_window_test)
endif()
if(TARGET vl_speech)
  vl_add_test(NAME phonemes_cli_test SOURCES src/phonemes_cli_test.cpp LIBS vl_speech PkgConfig::SNDFILE)
  list(APPEND VL_CLI_TESTS phonemes_cli_test)
endif()
if(TARGET vl_alignment)
  vl_add_test(NAME align_cli_test SOURCES src/align_cli_test.cpp LIBS vl_synthesis vl_test_support)
  list(APPEND VL_CLI_TESTS align_cli_test)
endif()
if(TARGET vl_stimuli_generator AND TARGET vl_alignment)
  vl_add_test(NAME stimuli_timing_cli_test SOURCES src/stimuli_timing_cli_test.cpp
    LIBS vl_alignment_testing vl_test_support)
  list(APPEND VL_CLI_TESTS stimuli_timing_cli_test)
endif()
if(TARGET vl_render AND TARGET vl_head AND TARGET vl_speech)
  vl_add_test(NAME render_cli_test TIMEOUT 600 SOURCES src/render_cli_test.cpp
    LIBS vl_render nlohmann_json::nlohmann_json)
  list(APPEND VL_CLI_TESTS render_cli_test)
endif()
if(TARGET vl_tutor_window)
  # The tutor's window under Xvfb, keys by xdotool, screenshots judged (tutor_window_test.cpp);
  # serial: its playback cases keep a 30 fps schedule to within a frame.
  vl_add_test(NAME tutor_window_test SERIAL TIMEOUT 600 RESOURCE_LOCK x11_and_jack
    SOURCES src/tutor_window_test.cpp LIBS vl_render vl_test_support)
  list(APPEND VL_CLI_TESTS tutor_window_test)
endif()
if(TARGET vl_workbench_window)
  # The workbench's window under Xvfb: sliders clicked and saves checked, fits from the panel.
  vl_add_test(NAME workbench_window_test TIMEOUT 900 RESOURCE_LOCK x11_and_jack
    SOURCES src/workbench_window_test.cpp LIBS vl_render vl_head vl_training vl_synthesis vl_test_support)
  list(APPEND VL_CLI_TESTS workbench_window_test)
endif()
if(TARGET vl_tutor)
  # `visemelab tutor --pictures`: the views inside the mouth as files (tutor_cli_test.cpp).
  vl_add_test(NAME tutor_cli_test TIMEOUT 600 SOURCES src/tutor_cli_test.cpp LIBS vl_render vl_media vl_test_support)
  list(APPEND VL_CLI_TESTS tutor_cli_test)
endif()
if(TARGET vl_reshape AND TARGET vl_render)
  # `visemelab reshape` on known targets and bad input; its talker drawn by `render --head`.
  vl_add_test(NAME reshape_cli_test TIMEOUT 600 SOURCES src/reshape_cli_test.cpp
    LIBS vl_reshape vl_reshape_testing vl_test_support nlohmann_json::nlohmann_json)
  list(APPEND VL_CLI_TESTS reshape_cli_test)
endif()
if(TARGET vl_features_extract AND TARGET vl_experiment)
  # observe + the visible observer on small sets rendered by the test (observe_cli_test.cpp).
  vl_add_test(NAME observe_cli_test TIMEOUT 600 RESOURCE_LOCK observe_cli_sets SOURCES src/observe_cli_test.cpp
    LIBS vl_common vl_test_support nlohmann_json::nlohmann_json)
  list(APPEND VL_CLI_TESTS observe_cli_test)
endif()
if(TARGET vl_experiment AND TARGET vl_analysis)
  # The example observer through plan, simulate and analyze (data/observers/README.md).
  vl_add_test(NAME example_observer_test SOURCES src/example_observer_test.cpp
    LIBS vl_common vl_test_support nlohmann_json::nlohmann_json)
  list(APPEND VL_CLI_TESTS example_observer_test)
endif()
foreach(t ${VL_CLI_TESTS})
  if(TARGET ${t} AND TARGET visemelab)
    add_dependencies(${t} visemelab)
  endif()
endforeach()

# The light stage executables (and the front) must not load the render, media or window stacks:
# ldd on each, failing on OpenImageIO, FFmpeg, GLFW, EGL/GL or PortAudio (VL_BUILT_LIGHT_STAGES
# comes from app/CMakeLists.txt).
if(VISEMELAB_BUILD_TESTS AND TARGET visemelab)
  set(vl_light_files --front $<TARGET_FILE:visemelab>)
  foreach(stage ${VL_BUILT_LIGHT_STAGES})
    list(APPEND vl_light_files $<TARGET_FILE:${stage}>)
  endforeach()
  add_test(NAME light_executables COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/light_executables.sh ${vl_light_files})
endif()

# `cmake --install` into a temporary prefix, then the installed copy with the source tree hidden
# (README, "Installing"). It installs whatever this build folder built, so it needs every stage.
if(TARGET vl_render AND TARGET vl_experiment AND TARGET vl_analysis AND TARGET visemelab)
  vl_add_test(NAME install_test TIMEOUT 600 SOURCES src/install_test.cpp
    LIBS vl_common vl_test_support nlohmann_json::nlohmann_json)
  add_dependencies(install_test visemelab)
endif()
