# libFuzzer targets, one per parser of outside input (scripts/fuzz.sh builds and runs them; README,
# "Sanitizers and fuzzing"). Configured only with VISEMELAB_FUZZ=ON (clang, preset "fuzz").
# Each fuzz_<name> has its seed corpus in corpus/<name>/.
add_library(vl_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(vl_fuzz_support PUBLIC vl_common)

# The corpus and marker readers are two files of vl_training; building the whole library would
# compile the Ceres cost functions with fuzzing instrumentation for nothing, so the fuzz build
# takes just the reader sources (they need vl_synthesis and Eigen, not Ceres).
set(vl_training_dir ${PROJECT_SOURCE_DIR}/training)
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(vl_fuzz_training_readers STATIC ${vl_training_dir}/src/corpus.cpp ${vl_training_dir}/src/markers.cpp)
target_include_directories(vl_fuzz_training_readers PUBLIC ${vl_training_dir}/include)
target_link_libraries(vl_fuzz_training_readers PUBLIC vl_synthesis vl_common Eigen3::Eigen nlohmann_json::nlohmann_json)

# The WAV header check is one file of vl_alignment, taken alone for the same reason (the
# aligner would bring espeak-ng and FFTW).
add_library(vl_fuzz_wav_reader STATIC ${PROJECT_SOURCE_DIR}/alignment/src/recording.cpp)
target_include_directories(vl_fuzz_wav_reader PUBLIC ${PROJECT_SOURCE_DIR}/alignment/include)
target_link_libraries(vl_fuzz_wav_reader PUBLIC vl_common PRIVATE PkgConfig::SNDFILE)

# The stations protocol's messages are one file of vl_stations (which brings the runner, GLFW
# and ZeroMQ); its header needs only the runner's GroupGate types.
add_library(vl_fuzz_station_messages STATIC ${PROJECT_SOURCE_DIR}/experiment/stations/src/messages.cpp)
target_include_directories(vl_fuzz_station_messages
  PUBLIC ${PROJECT_SOURCE_DIR}/experiment/stations/include ${PROJECT_SOURCE_DIR}/experiment/runner/include)
target_link_libraries(vl_fuzz_station_messages PUBLIC vl_common nlohmann_json::nlohmann_json)

set(VL_FUZZ_TARGETS "")
function(vl_add_fuzzer name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE vl_fuzz_support ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(VL_FUZZ_TARGETS ${VL_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

vl_add_fuzzer(segments_csv vl_synthesis)
vl_add_fuzzer(textgrid vl_synthesis)
vl_add_fuzzer(tracks_csv vl_synthesis)
vl_add_fuzzer(parameter_set vl_synthesis)
vl_add_fuzzer(epg_layout vl_epg)
vl_add_fuzzer(epg_csv vl_epg)
vl_add_fuzzer(viseme_map vl_wordlists)
vl_add_fuzzer(word_list vl_wordlists)
vl_add_fuzzer(lexicon vl_wordlists)
vl_add_fuzzer(manifest vl_stimuli)
vl_add_fuzzer(plan vl_experiment)
vl_add_fuzzer(trials_csv vl_experiment vl_analysis)
vl_add_fuzzer(observer vl_experiment)
vl_add_fuzzer(features vl_features)
vl_add_fuzzer(corpus vl_fuzz_training_readers)
vl_add_fuzzer(markers vl_fuzz_training_readers)
vl_add_fuzzer(marker_points vl_fuzz_training_readers)
vl_add_fuzzer(wav_header vl_fuzz_wav_reader)
vl_add_fuzzer(station_messages vl_fuzz_station_messages)

# `cmake --build build-fuzz --target fuzzers` builds them all and nothing else.
add_custom_target(fuzzers DEPENDS ${VL_FUZZ_TARGETS})
