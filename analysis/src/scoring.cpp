#include "visemelab/analysis/scoring.hpp"

#include <algorithm>
#include <map>

#include "visemelab/wordlists/lexicon.hpp"
#include "visemelab/wordlists/viseme_map.hpp"

namespace vl {

std::optional<std::size_t> ScoredSet::talker_index(const std::string& name) const {
  auto it = std::find(talkers.begin(), talkers.end(), name);
  if (it == talkers.end()) return std::nullopt;
  return static_cast<std::size_t>(it - talkers.begin());
}

namespace {

/// First phoneme of the word's primary pronunciation, or nullopt if the word is unknown.
std::optional<Phoneme> initial_phoneme(const Lexicon& lexicon, const std::string& word) {
  const Pronunciation* p = lexicon.pronunciation(word);
  if (!p || p->empty()) return std::nullopt;
  return p->front();
}

std::size_t index_in(const std::vector<std::string>& sorted, const std::string& key) {
  return static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), key) - sorted.begin());
}

void sort_unique(std::vector<std::string>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

ScoredSet score_trials(const TrialLog& log, const Lexicon& lexicon, const VisemeMap& map) {
  ScoredSet set;
  for (const Trial& t : log.trials) {
    if (t.practice) continue;
    set.talkers.push_back(t.talker);
    set.participants.push_back(t.participant);
    set.words.push_back(Lexicon::normalise(t.word));
  }
  sort_unique(set.talkers);
  sort_unique(set.participants);
  sort_unique(set.words);

  for (std::size_t i = 0; i < log.trials.size(); ++i) {
    const Trial& t = log.trials[i];
    if (t.practice) {
      ++set.practice_trials;
      continue;
    }
    const std::string word = Lexicon::normalise(t.word);
    const std::string response = Lexicon::normalise(t.response);
    const auto stimulus = initial_phoneme(lexicon, word);
    std::string reason;
    if (response.empty())
      reason = "no response";
    else if (!stimulus)
      reason = "stimulus word '" + word + "' is not in the lexicon";
    else if (!map.class_of(*stimulus))
      reason = "stimulus word '" + word + "' begins with the vowel /" + std::string(arpabet(*stimulus)) + "/";
    if (!reason.empty()) {
      set.unscorable.push_back({i, reason});
      continue;
    }
    ScoredTrial s;
    s.trial = i;
    s.talker = index_in(set.talkers, t.talker);
    s.participant = index_in(set.participants, t.participant);
    s.word = index_in(set.words, word);
    s.stimulus_phoneme = *stimulus;
    s.stimulus_class = *map.class_of(*stimulus);
    if (const auto r = initial_phoneme(lexicon, response); r && map.class_of(*r)) {
      s.response_phoneme = *r;
      s.response_class = map.class_of(*r);
    }
    s.viseme_correct = s.response_class == s.stimulus_class;
    s.phoneme_correct = s.response_phoneme == s.stimulus_phoneme;
    s.word_correct = response == word;
    set.scored.push_back(s);
  }
  return set;
}

}  // namespace vl
