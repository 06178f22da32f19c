// Internal: the line-oriented text formats of this folder (lexicon, word lists) read the same
// way: whole lines with their 1-based numbers, '#' comments and blank lines skipped, CR LF
// tolerated. Not a public header.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vl::wordlists_detail {

struct NumberedLine {
  int line = 0;        ///< 1-based
  std::string text;    ///< without the line ending and without a '#' comment, not trimmed
};

/// Content lines of a file (comments stripped, blank lines dropped); throws InputError naming
/// the file if it cannot be read.
std::vector<NumberedLine> read_content_lines(const std::filesystem::path& path);

/// Word spelled with a-z and apostrophes only.
bool is_plain_word(std::string_view word);

std::string_view trim(std::string_view s);

}  // namespace vl::wordlists_detail
