// Observer models: how a simulated participant confuses viseme classes (docs/formats.md §6.5).
//
// An observer file gives, for each talker, the probability of each RESPONSE class given the
// STIMULUS class, the classes being those of a viseme map (the scoring unit of seed section 2:
// the word-initial consonant) plus "vowel" for words that start with a vowel. Format
// (docs/formats.md):
//   {"format": "visemelab.observer.v1", "viseme_map": "default",
//    "talkers": {"natural": {"default_accuracy": 0.7,
//                            "confusions": {"p b m": {"p b m": 0.95, "f v": 0.05}, ...}}}}
// A stimulus class without a row under "confusions" answers itself with default_accuracy and
// spreads the rest evenly over the other classes; a listed row must sum to 1.
//
//   vl::VisemeMap map = vl::VisemeMap::load(vl::VisemeMap::default_path());
//   vl::ObserverModel obs = vl::ObserverModel::load("data/observers/example.json", map);
//   double p = obs.probability("synthetic", /*stimulus*/ 0, /*response*/ 0);
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

class ObserverModel {
 public:
  static constexpr const char* kFormat = "visemelab.observer.v1";
  /// Name of the extra class of words starting with a vowel.
  static constexpr const char* kVowelClass = "vowel";

  /// Reads and validates (JSON paths in messages: "talkers.natural.confusions.f v.th dh: unknown
  /// class", "...: row sums to 0.9, not 1"). The file's "viseme_map" must equal map.name().
  static ObserverModel load(const std::filesystem::path& path, const VisemeMap& map);

  /// Class names: the map's classes in order, then "vowel".
  const std::vector<std::string>& class_names() const { return class_names_; }
  std::size_t class_count() const { return class_names_.size(); }
  const VisemeMap& viseme_map() const { return map_; }
  std::vector<std::string> talkers() const;
  bool has_talker(std::string_view talker) const;
  /// P(response class | stimulus class) for a talker; throws InputError for an unknown talker.
  double probability(std::string_view talker, std::size_t stimulus, std::size_t response) const;
  /// The row P(. | stimulus) (sums to 1).
  const std::vector<double>& row(std::string_view talker, std::size_t stimulus) const;
  /// Expected proportion correct for stimuli distributed with these class counts.
  double expected_accuracy(std::string_view talker, const std::vector<int>& stimulus_class_counts) const;
  const std::string& sha256() const { return sha256_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  VisemeMap map_;
  std::vector<std::string> class_names_;
  std::map<std::string, std::vector<std::vector<double>>, std::less<>> matrices_;
  std::string sha256_;
  std::filesystem::path path_;
};

/// Index of a word's initial class among the map's classes, then "vowel" (= the number of
/// the map's classes) for a vowel onset: the first phoneme of its primary lexicon
/// pronunciation. Throws InputError if the word is not in the lexicon.
std::size_t initial_class(std::string_view word, const Lexicon& lexicon, const VisemeMap& map);

}  // namespace vl
