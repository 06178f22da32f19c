#include "scowl_index.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl::wordlists_tools {

namespace fs = std::filesystem;

namespace {

enum class Category { Words, Names, Abbreviations, Contractions };

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_lower_az(std::string_view w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}
std::string lowered(std::string_view w) {
  std::string out(w);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The key a line contributes to its category, or "" when it says nothing about it.
std::string key_of(std::string_view line, Category c) {
  switch (c) {
    case Category::Words:  // only lower-case words: "Bill" in a words list is a name use
      return is_lower_az(line) ? std::string(line) : std::string();
    case Category::Names:  // "Fred", "AIDS"; a lower-case line of a names list ("de") says nothing
      if (line.empty() || !std::isupper(static_cast<unsigned char>(line[0])) ||
          !std::all_of(line.begin(), line.end(), is_letter))
        return {};
      return lowered(line);
    case Category::Abbreviations:
      return std::all_of(line.begin(), line.end(), is_letter) ? lowered(line) : std::string();
    case Category::Contractions:
      return std::all_of(line.begin(), line.end(), [](char c) { return is_letter(c) || c == '\''; }) &&
                     line.find('\'') != std::string_view::npos
                 ? lowered(line)
                 : std::string();
  }
  return {};
}

}  // namespace

ScowlIndex ScowlIndex::read(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "SCOWL directory not found (apt-get install scowl)");
  struct File {
    fs::path path;
    Category category;
    int size;
  };
  std::vector<File> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const auto dash = name.find('-'), dot = name.rfind('.');
    if (dash == std::string::npos || dot == std::string::npos || dot < dash) continue;
    const std::string variety = name.substr(0, dash), category = name.substr(dash + 1, dot - dash - 1);
    if (variety != "english" && variety != "american" && variety != "british") continue;
    Category c;
    if (category == "words") c = Category::Words;
    else if (category == "proper-names" || category == "upper") c = Category::Names;
    else if (category == "abbreviations") c = Category::Abbreviations;
    else if (category == "contractions") c = Category::Contractions;
    else continue;
    const std::string size_text = name.substr(dot + 1);
    if (size_text.empty() || !std::all_of(size_text.begin(), size_text.end(), ::isdigit)) continue;
    files.push_back({entry.path(), c, std::stoi(size_text)});
  }
  std::sort(files.begin(), files.end(), [](const File& a, const File& b) { return a.path < b.path; });
  if (files.empty()) throw InputError(dir.string(), "no english-/american-/british- SCOWL lists in this folder");

  ScowlIndex index;
  std::string digest_input;
  for (const File& f : files) {
    Sizes& target = f.category == Category::Words           ? index.words_
                    : f.category == Category::Names         ? index.names_
                    : f.category == Category::Abbreviations ? index.abbreviations_
                                                            : index.contractions_;
    std::ifstream in(f.path, std::ios::binary);
    if (!in) throw InputError(f.path.string(), "cannot read word list");
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::string key = key_of(line, f.category);
      if (key.empty()) continue;
      auto [it, fresh] = target.try_emplace(key, f.size);
      if (!fresh) it->second = std::min(it->second, f.size);
    }
    digest_input += f.path.filename().string() + " " + sha256_file(f.path) + "\n";
  }
  index.file_count_ = files.size();
  index.digest_ = sha256_hex(digest_input);
  return index;
}

std::vector<std::string> ScowlIndex::contractions_up_to(int size) const {
  std::vector<std::string> out;
  for (const auto& [word, s] : contractions_)
    if (s <= size) out.push_back(word);
  return out;
}

}  // namespace vl::wordlists_tools
