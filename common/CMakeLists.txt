# vl_common: the vocabulary every stage shares (errors that name their source, phonemes,
# hashing, crash-safe file output, CSV, version stamp).
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(vl_common
  src/error.cpp
  src/phoneme.cpp
  src/sha256.cpp
  src/atomic_file.cpp
  src/csv.cpp
  src/paths.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(vl_common PUBLIC include)
target_link_libraries(vl_common PUBLIC nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
target_compile_definitions(vl_common PRIVATE VISEMELAB_DATA_DIR="${VISEMELAB_DATA_DIR}")

vl_add_test(NAME common_test
  SOURCES src/phoneme_test.cpp src/csv_test.cpp src/sha256_test.cpp src/atomic_file_test.cpp
  LIBS vl_common)
