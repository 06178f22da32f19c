# vl_add_test(NAME name SOURCES a.cpp b.cpp LIBS lib... [TIMEOUT s] [RESOURCE_LOCK name]): one
# GoogleTest executable, its cases registered with CTest individually. Tests live beside the code
# they test. RESOURCE_LOCK keeps tests sharing a resource from running at the same time under
# ctest -j (the X server and JACK tests: in parallel they interfered, ~1 run in 3).
if(VISEMELAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

function(vl_add_test)
  if(NOT VISEMELAB_BUILD_TESTS)
    return()
  endif()
  # SERIAL: the tests measure real time (a window keeping a frame schedule) and run with no
  # other test beside them, as the two cores would otherwise make them a test of the load.
  cmake_parse_arguments(T "SERIAL" "NAME;TIMEOUT;RESOURCE_LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    VISEMELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VISEMELAB_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VISEMELAB_CLI="${PROJECT_BINARY_DIR}/app/visemelab")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # Properties are passed as a flat key/value list, so an empty value would shift every pair
  # after it (an empty LABELS once swallowed RESOURCE_LOCK as a label and the lock never
  # applied): add each optional property only when it has a value.
  set(extra "")
  if(T_LABELS)
    list(APPEND extra LABELS "${T_LABELS}")
  endif()
  if(T_RESOURCE_LOCK)
    list(APPEND extra RESOURCE_LOCK ${T_RESOURCE_LOCK})
  endif()
  if(T_SERIAL)
    list(APPEND extra RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_NAME}."
    PROPERTIES TIMEOUT ${T_TIMEOUT} ${extra})
endfunction()
