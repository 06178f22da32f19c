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
