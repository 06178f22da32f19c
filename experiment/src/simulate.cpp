#include "visemelab/experiment/simulate.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "visemelab/common/error.hpp"
#include "visemelab/common/random.hpp"
#include "visemelab/common/version.hpp"

namespace vl {

std::size_t initial_class(std::string_view word, const Lexicon& lexicon, const VisemeMap& map) {
  const Pronunciation* p = lexicon.pronunciation(word);
  if (!p || p->empty())
    throw InputError(lexicon.path().string(), "word '" + std::string(word) + "' is not in the lexicon");
  if (auto c = map.class_of(p->front())) return *c;
  return map.classes().size();  // the "vowel" class
}

std::size_t initial_class(std::string_view word, const Lexicon& lexicon, const ObserverModel& observer) {
  return initial_class(word, lexicon, observer.viseme_map());
}

namespace {

// The index drawn by inverse CDF from `p` at u in [0, 1); the last index with p > 0 takes the
// rounding slack.
std::size_t draw_index(const std::vector<double>& p, double u) {
  std::size_t r = 0;
  double cumulative = 0.0;
  for (std::size_t c = 0; c < p.size(); ++c) {
    if (p[c] <= 0.0) continue;
    r = c;
    cumulative += p[c];
    if (u < cumulative) break;
  }
  return r;
}

// The loop every observer shares: per participant its own seeded draws, per trial the
// observer's response, the stimulus hashes when sets are given.
using Responder = std::function<std::string(const PlanTrial&, SeededRandom&)>;
std::vector<StoredTrial> simulate_with(const Plan& plan, const std::vector<std::string>& participants,
                                       const Lexicon& lexicon, const SimulateOptions& options, const Responder& respond) {
  const std::string version = software_version();
  std::vector<StoredTrial> out;
  for (const auto& id : participants) {
    SeededRandom rng(derive_seed(options.seed, id));
    for (const PlanTrial& trial : plan.trials(id)) {
      TrialResponse resp;
      resp.response = respond(trial, rng);
      resp.simulated = true;
      if (!options.stimuli.empty()) {
        auto stim = find_stimulus(options.stimuli, trial.word, trial.talker);
        if (!stim)
          throw OptionError("stimuli", "no clip for word '" + trial.word + "', talker '" + trial.talker + "'");
        resp.stimulus_sha256 = stim->entry->sha256;
        resp.parameter_set_sha256 = stim->entry->parameter_set_sha256;
      }
      out.push_back(StoredTrial{trial, std::move(resp), version, lexicon.sha256()});
    }
  }
  return out;
}

}  // namespace

std::vector<StoredTrial> simulate_trials(const Plan& plan, const std::vector<std::string>& participants,
                                         const ObserverModel& observer, const Lexicon& lexicon,
                                         const SimulateOptions& options) {
  // Response pools: lexicon words by initial class, in lexicon order (deterministic).
  std::vector<std::vector<const std::string*>> pools(observer.class_count());
  for (const auto& w : lexicon.words()) {
    const Pronunciation* p = lexicon.pronunciation(w);
    if (p && !p->empty()) pools[initial_class(w, lexicon, observer)].push_back(&w);
  }
  for (const auto& t : plan.talkers())
    for (std::size_t s = 0; s < observer.class_count(); ++s)
      for (std::size_t r = 0; r < observer.class_count(); ++r)
        if (observer.probability(t, s, r) > 0.0 && pools[r].empty())
          throw InputError(observer.path().string(), "talkers." + t + ": class '" + observer.class_names()[r] +
                                                         "' can be drawn but no lexicon word starts with it");
  return simulate_with(plan, participants, lexicon, options, [&](const PlanTrial& trial, SeededRandom& rng) {
    const std::vector<double>& row = observer.row(trial.talker, initial_class(trial.word, lexicon, observer));
    const std::size_t r = draw_index(row, rng.unit());
    return *pools[r][rng.below(pools[r].size())];
  });
}

std::vector<StoredTrial> simulate_trials(const Plan& plan, const std::vector<std::string>& participants,
                                         const VisibleObserver& observer, const Lexicon& lexicon,
                                         const SimulateOptions& options) {
  return simulate_with(plan, participants, lexicon, options, [&](const PlanTrial& trial, SeededRandom& rng) {
    const auto words = observer.candidates(trial.talker, trial.word);
    return words[draw_index(observer.word_distribution(trial.talker, trial.word), rng.unit())];
  });
}

PlanWords plan_words(const Plan& plan) {
  PlanWords out;
  std::set<std::string> seen;
  std::vector<std::string> practice;
  for (const auto& id : plan.participants())
    for (const PlanTrial& t : plan.trials(id)) {
      if (!seen.insert(t.word).second) continue;
      (t.practice ? practice : out.words).push_back(t.word);
    }
  std::sort(out.words.begin(), out.words.end());
  std::sort(practice.begin(), practice.end());
  out.test_count = out.words.size();
  out.words.insert(out.words.end(), practice.begin(), practice.end());
  return out;
}

std::vector<ClassAccuracy> class_accuracy(const std::vector<StoredTrial>& rows, const Lexicon& lexicon,
                                          const VisemeMap& map) {
  std::map<std::string, ClassAccuracy> by_talker;
  for (const auto& r : rows) {
    if (r.plan.practice || !r.response) continue;
    ClassAccuracy& a = by_talker[r.plan.talker];
    a.talker = r.plan.talker;
    a.correct += initial_class(r.plan.word, lexicon, map) == initial_class(r.response->response, lexicon, map);
    ++a.total;
  }
  std::vector<ClassAccuracy> out;
  for (auto& [talker, a] : by_talker) out.push_back(std::move(a));
  return out;
}

SimulationSummary summarize_simulation(const std::vector<StoredTrial>& rows, const Lexicon& lexicon, const VisemeMap& map) {
  std::set<std::string> who;
  for (const auto& r : rows) who.insert(r.plan.participant);
  return {rows.size(), who.size(), class_accuracy(rows, lexicon, map)};
}

std::string SimulationSummary::text() const {
  std::ostringstream out;
  out << trials << " simulated trials of " << participants << " participant(s); class accuracy";
  for (const auto& a : accuracy) out << " " << a.talker << " " << a.proportion();
  return out.str();
}

}  // namespace vl
