// Scoring word-initial consonants (seed section 2): stimulus and response are transcribed
// through the lexicon, their first phonemes mapped to viseme classes.
//
// Rules (seed section 2; docs/formats.md §8): practice trials are left out. A response that is not in the lexicon or
// begins with a vowel is scored `none` (an error at every level). A test trial that cannot be
// scored at all (no response typed, stimulus not in the lexicon, stimulus beginning with a
// vowel) is kept in `unscorable` with the reason, never dropped silently.
//
//   vl::ScoredSet s = vl::score_trials(log, vl::Lexicon::bundled(), map);
//   for (const auto& t : s.scored) if (t.viseme_correct) ...
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "visemelab/analysis/trials.hpp"
#include "visemelab/common/phoneme.hpp"

namespace vl {

class Lexicon;
class VisemeMap;

struct ScoredTrial {
  std::size_t trial = 0;        ///< index into TrialLog::trials
  std::size_t talker = 0;       ///< index into ScoredSet::talkers
  std::size_t participant = 0;  ///< index into ScoredSet::participants
  std::size_t word = 0;         ///< index into ScoredSet::words
  Phoneme stimulus_phoneme = Phoneme::SIL;
  std::size_t stimulus_class = 0;
  std::optional<Phoneme> response_phoneme;  ///< nullopt: scored `none`
  std::optional<std::size_t> response_class;
  bool viseme_correct = false, phoneme_correct = false, word_correct = false;
};

struct UnscorableTrial {
  std::size_t trial = 0;  ///< index into TrialLog::trials
  std::string reason;
};

struct ScoredSet {
  std::vector<std::string> talkers;       ///< sorted; every talker with a test trial
  std::vector<std::string> participants;  ///< sorted
  std::vector<std::string> words;         ///< sorted stimulus words (normalised)
  std::vector<ScoredTrial> scored;
  std::vector<UnscorableTrial> unscorable;
  std::size_t practice_trials = 0;        ///< left out
  std::optional<std::size_t> talker_index(const std::string& name) const;
};

ScoredSet score_trials(const TrialLog& log, const Lexicon& lexicon, const VisemeMap& map);

}  // namespace vl
