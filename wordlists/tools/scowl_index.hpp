// Internal to the word-list tools (vl_build_lexicon, vl_build_word_lists): what SCOWL, Debian's
// Spell-Checker Oriented Word Lists (package scowl, /usr/share/dict/scowl), says about a word.
//
// SCOWL files are named <variety>-<category>.<size>; size 10 holds the most common words, 95
// the rarest (SCOWL's README: 50 is the size of an ordinary spell-checker dictionary and of
// wamerican/wbritish, 70 the largest size "suitable for spell checking", 80 and 95 add rare,
// archaic and obscure words). The varieties read are english (common to all spellings),
// american and british. Each word is recorded with the smallest size that lists it, per
// category: lower-case entries of the words lists; capitalised or all-capital entries of the
// proper-names and upper lists (names, lower-cased); entries of the abbreviations lists in any
// capitalisation (lower-cased); entries of the contractions lists (lower-cased: "I'm" -> "i'm").
//
//   const auto scowl = vl::wordlists_tools::ScowlIndex::read("/usr/share/dict/scowl");
//   if (scowl.word_size("fire") <= 70) ...        // 10
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vl::wordlists_tools {

class ScowlIndex {
 public:
  /// Smallest size (10..95) listing the key, or kNotListed.
  static constexpr int kNotListed = 100;

  /// Reads every english-, american- and british- list of the folder; throws InputError naming
  /// the folder if it is missing.
  static ScowlIndex read(const std::filesystem::path& dir);

  int word_size(std::string_view lower) const { return lookup(words_, lower); }
  int name_size(std::string_view lower) const { return lookup(names_, lower); }
  int abbreviation_size(std::string_view lower) const { return lookup(abbreviations_, lower); }
  /// Contractions listed at this size or below, keys lower-case, sorted.
  std::vector<std::string> contractions_up_to(int size) const;
  int contraction_size(std::string_view lower) const { return lookup(contractions_, lower); }

  std::size_t file_count() const { return file_count_; }
  /// SHA-256 of the lines "<file name> <sha256 of the file>\n" over the files read, sorted by
  /// name: one digest that changes when any list does.
  const std::string& digest() const { return digest_; }

 private:
  using Sizes = std::map<std::string, int, std::less<>>;
  static int lookup(const Sizes& m, std::string_view key) {
    const auto it = m.find(key);
    return it == m.end() ? kNotListed : it->second;
  }
  Sizes words_, names_, abbreviations_, contractions_;
  std::size_t file_count_ = 0;
  std::string digest_;
};

}  // namespace vl::wordlists_tools
