// Viseme maps: groupings of the ARPAbet consonants into visually confusable classes, as data.
//
// File format (JSON, documented in docs/formats.md):
//   {"format": "visemelab.viseme-map.v1", "name": "walden1977", "source": "<citation>",
//    "classes": [{"name": "p b m", "phonemes": ["p", "b", "m"]}, ...]}
// Every one of the 24 consonants must belong to exactly one class; vowels and sil to none.
//
//   vl::VisemeMap map = vl::VisemeMap::load(vl::data_path("wordlists/visemes/walden1977.json"));
//   std::size_t k = *map.class_of(vl::Phoneme::B);   // index into map.classes()
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/common/phoneme.hpp"

namespace vl {

struct VisemeClass {
  std::string name;                 ///< e.g. "p b m"
  std::vector<Phoneme> phonemes;    ///< members in file order
};

class VisemeMap {
 public:
  /// Loads and validates (JSON path in messages: "classes[3].phonemes[1]: unknown phoneme 'xx'",
  /// "consonant 'zh' is in no class", "consonant 'b' is in classes 0 and 2").
  static VisemeMap load(const std::filesystem::path& path);
  /// The default map (nine classes), wordlists/visemes/default.json under data_root().
  static std::filesystem::path default_path();

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<VisemeClass>& classes() const { return classes_; }
  /// Class index of a consonant; nullopt for vowels and sil.
  std::optional<std::size_t> class_of(Phoneme p) const;
  const std::string& sha256() const { return sha256_; }

  /// Builds a map in memory (validated the same way) and writes it in the file format.
  static VisemeMap from_classes(std::string name, std::string source, std::vector<VisemeClass> classes);
  void save(const std::filesystem::path& path) const;

 private:
  std::string name_, source_, sha256_;
  std::vector<VisemeClass> classes_;
  std::array<int, kPhonemeCount> class_of_{};
};

}  // namespace vl
