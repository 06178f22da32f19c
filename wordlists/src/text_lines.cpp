#include "text_lines.hpp"

#include <algorithm>
#include <sstream>

#include "visemelab/common/atomic_file.hpp"

namespace vl::wordlists_detail {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<NumberedLine> read_content_lines(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));  // throws InputError naming the file
  std::vector<NumberedLine> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (trim(line).empty()) continue;
    out.push_back({number, line});
  }
  return out;
}

bool is_plain_word(std::string_view word) {
  return !word.empty() &&
         std::all_of(word.begin(), word.end(), [](char c) { return (c >= 'a' && c <= 'z') || c == '\''; });
}

}  // namespace vl::wordlists_detail
