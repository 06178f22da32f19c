// The lexicon: ordinary monosyllabic English words, contractions among them ("don't"), with
// their ARPAbet pronunciations (CMUdict-derived; wordlists/README.md says how it is made).
//
// It decides which typed responses the runner accepts and how stimulus and response words are
// transcribed for scoring. File format: wordlists/lexicon.tsv (see the comment block at its top
// and docs/formats.md): '#' comment lines, then "word<TAB>ph ph ph" lines, lower-case word,
// lower-case ARPAbet without stress; a word with several pronunciations has several lines, the
// first one is its primary pronunciation.
//
//   vl::Lexicon lex = vl::Lexicon::load(vl::data_path("wordlists/lexicon.tsv"));
//   if (lex.contains("Stew")) { const auto& p = *lex.pronunciation("stew"); }   // s t uw
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "visemelab/common/phoneme.hpp"

namespace vl {

using Pronunciation = std::vector<Phoneme>;

class Lexicon {
 public:
  /// Loads and validates; throws InputError naming file and line on a malformed entry.
  static Lexicon load(const std::filesystem::path& path);
  /// The bundled lexicon (wordlists/lexicon.tsv under data_root()), loaded once.
  static const Lexicon& bundled();

  /// Case-insensitive; surrounding white space ignored.
  bool contains(std::string_view word) const;
  /// Primary pronunciation, or nullptr if the word is not in the lexicon.
  const Pronunciation* pronunciation(std::string_view word) const;
  /// All pronunciations (empty if absent).
  const std::vector<Pronunciation>& pronunciations(std::string_view word) const;
  /// Words in file order.
  const std::vector<std::string>& words() const { return words_; }
  std::size_t size() const { return words_.size(); }
  /// SHA-256 of the file it was loaded from.
  const std::string& sha256() const { return sha256_; }
  const std::filesystem::path& path() const { return path_; }

  /// The one normalisation of typed and stored words, used by every lookup, by the runner
  /// before it judges a response and by the analysis before it scores one: surrounding white
  /// space trimmed, ASCII letters lower-cased, curly apostrophes (U+2018, U+2019 in UTF-8)
  /// made straight. " Don\u2019t " -> "don't".
  static std::string normalise(std::string_view word);

 private:
  std::vector<std::string> words_;
  std::unordered_map<std::string, std::vector<Pronunciation>> entries_;
  std::string sha256_;
  std::filesystem::path path_;
};

}  // namespace vl
