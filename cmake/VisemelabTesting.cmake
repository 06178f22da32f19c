# vl_add_test(NAME name SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest executable, its cases
# registered with CTest individually. Tests live beside the code they test.
if(VISEMELAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

function(vl_add_test)
  if(NOT VISEMELAB_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VISEMELAB_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VISEMELAB_CLI="${PROJECT_BINARY_DIR}/app/visemelab")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_NAME}."
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()
