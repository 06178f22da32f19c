// Word lists (test and practice lists): one word per line, '#' starts a comment, blank lines
// ignored, words lower-case and unique.
//   std::vector<std::string> words = vl::load_word_list("wordlists/test_words.txt");
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl {
/// Throws InputError naming file and line for a duplicate or a word with characters other than a-z and '.
std::vector<std::string> load_word_list(const std::filesystem::path& path);
}  // namespace vl
