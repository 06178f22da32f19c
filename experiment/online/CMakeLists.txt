# vl_online: the online version of the experiment. A JATOS study archive with the jsPsych 8
# experiment (web/, its npm packages pinned in web/package-lock.json and installed by
# scripts/setup.sh with `npm ci`), and the import of JATOS's results archive into the trials
# CSV (docs/formats.md §11). libzip reads and writes the archives.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
add_library(vl_online src/zip_archive.cpp src/jatos_study.cpp src/jatos_results.cpp)
target_include_directories(vl_online PUBLIC include)
target_link_libraries(vl_online PUBLIC vl_experiment PRIVATE PkgConfig::LIBZIP nlohmann_json::nlohmann_json)

file(GLOB VL_ONLINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*_test.cpp)
if(VL_ONLINE_TESTS)
  vl_add_test(NAME online_test SOURCES ${VL_ONLINE_TESTS} LIBS vl_online vl_test_support PkgConfig::LIBZIP)
endif()

# Installed copy: the experiment's sources and the npm packages' browser builds that
# write_jatos_study() packs (its web_files() list), under share/visemelab/ like the source tree.
include(GNUInstallDirs)
set(vl_web_share ${CMAKE_INSTALL_DATADIR}/visemelab/experiment/online/web)
install(FILES web/session.html web/experiment.js web/normalise.js web/style.css DESTINATION ${vl_web_share})
foreach(f jspsych/dist/index.browser.min.js jspsych/css/jspsych.css
          @jspsych/plugin-video-keyboard-response/dist/index.browser.min.js
          @jspsych/plugin-survey-html-form/dist/index.browser.min.js)
  get_filename_component(d ${f} DIRECTORY)
  install(FILES web/node_modules/${f} DESTINATION ${vl_web_share}/node_modules/${d} OPTIONAL)
endforeach()
