# vl_common: the vocabulary every stage shares (errors that name their source, phonemes,
# hashing, crash-safe file output, CSV, version stamp) and the one copy of each shared utility
# (clock, seeded random draws, worker pool, progress, base64). See docs/architecture.md.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(vl_common
  src/error.cpp
  src/phoneme.cpp
  src/sha256.cpp
  src/atomic_file.cpp
  src/csv.cpp
  src/paths.cpp
  src/clock.cpp
  src/random.cpp
  src/worker_pool.cpp
  src/progress.cpp
  src/base64.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(vl_common PUBLIC include)
target_link_libraries(vl_common PUBLIC nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto Threads::Threads)
target_compile_definitions(vl_common PRIVATE VISEMELAB_DATA_DIR="${VISEMELAB_DATA_DIR}")

vl_add_test(NAME common_test
  SOURCES src/phoneme_test.cpp src/csv_test.cpp src/sha256_test.cpp src/atomic_file_test.cpp
          src/random_test.cpp src/worker_pool_test.cpp src/base64_test.cpp src/clock_test.cpp
  LIBS vl_common)
