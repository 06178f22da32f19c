# vl_wordlists: the lexicon (monosyllabic CMUdict words), the test and practice word lists and
# the viseme maps, as data files in this folder with their loaders. See README.md here.
add_library(vl_wordlists
  src/text_lines.cpp
  src/lexicon.cpp
  src/word_list.cpp
  src/viseme_map.cpp)
target_include_directories(vl_wordlists PUBLIC include)
target_link_libraries(vl_wordlists PUBLIC vl_common PRIVATE nlohmann_json::nlohmann_json)

# The generators of the committed data (README.md: exact commands): lexicon.tsv from Debian's
# festlex-cmu and scowl, test_words.txt and practice_words.txt from the lexicon, scowl and the
# default viseme map. vl_wordlists_tools holds what they share (SCOWL, Festival entries).
add_library(vl_wordlists_tools STATIC tools/scowl_index.cpp tools/festival_entry.cpp)
target_link_libraries(vl_wordlists_tools PUBLIC vl_common)
add_executable(vl_build_lexicon tools/build_lexicon.cpp)
target_link_libraries(vl_build_lexicon PRIVATE vl_wordlists_tools vl_wordlists vl_common CLI11::CLI11)
add_executable(vl_build_word_lists tools/build_word_lists.cpp)
target_link_libraries(vl_build_word_lists PRIVATE vl_wordlists_tools vl_wordlists vl_common CLI11::CLI11)

vl_add_test(NAME wordlists_test
  SOURCES src/lexicon_test.cpp src/word_list_test.cpp src/viseme_map_test.cpp src/bundled_data_test.cpp
  LIBS vl_wordlists
  LABELS wordlists)
if(TARGET wordlists_test)
  target_compile_definitions(wordlists_test PRIVATE VL_BUILD_LEXICON="$<TARGET_FILE:vl_build_lexicon>"
    VL_BUILD_WORD_LISTS="$<TARGET_FILE:vl_build_word_lists>" VL_WORDLISTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(wordlists_test vl_build_lexicon vl_build_word_lists)
endif()
