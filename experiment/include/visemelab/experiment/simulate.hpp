// Simulated participants: responses without a person, to check the pipeline end to end
// (docs/formats.md §6.5). For each trial of the plan the stimulus word's initial-consonant class (through
// the lexicon's primary pronunciation and the observer's viseme map; "vowel" for a vowel onset)
// selects a row of the observer's matrix for the trial's talker; a response class is drawn from
// it and the response is a lexicon word, drawn uniformly, whose pronunciation starts with a
// consonant of that class (a vowel for "vowel"). With the visible observer (visible_observer.hpp)
// the response is a candidate word drawn from the observer's P(word | stimulus clip) instead.
// Rows are marked simulated = 1 and carry the
// lexicon's SHA-256 (trials CSV column lexicon_sha256).
// The draws use vl::SeededRandom (common/random.hpp) seeded per participant from (seed,
// participant id), so one participant simulated alone gives the same rows as when all are
// simulated together.
//
//   auto rows = vl::simulate_trials(plan, {"P01", "P02"}, observer, vl::Lexicon::bundled(), {.seed = 1});
//   vl::write_trials_csv("trials.csv", rows);
//   std::cerr << vl::summarize_simulation(rows, vl::Lexicon::bundled(), observer).text() << "\n";
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/experiment/observer.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/experiment/visible_observer.hpp"
#include "visemelab/experiment/trial_store.hpp"
#include "visemelab/stimuli/manifest.hpp"
#include "visemelab/wordlists/lexicon.hpp"

namespace vl {

struct SimulateOptions {
  std::uint64_t seed = 1;
  /// When given, stimulus_sha256 / parameter_set_sha256 are filled from these sets (a missing
  /// clip is an error); otherwise they are empty.
  std::span<const StimulusManifest> stimuli = {};
};

/// Test trials of one talker whose response's initial class is the stimulus's.
struct ClassAccuracy {
  std::string talker;
  std::size_t correct = 0, total = 0;
  double proportion() const { return total ? static_cast<double>(correct) / static_cast<double>(total) : 0.0; }
};

/// Index into observer.class_names() of a word's initial class; throws InputError if the word
/// is not in the lexicon.
std::size_t initial_class(std::string_view word, const Lexicon& lexicon, const ObserverModel& observer);

/// Simulated trials (practice included) for these participants, in plan order. A trial without a
/// clip in `options.stimuli` (when given) is OptionError("stimuli", ...).
std::vector<StoredTrial> simulate_trials(const Plan& plan, const std::vector<std::string>& participants,
                                         const ObserverModel& observer, const Lexicon& lexicon,
                                         const SimulateOptions& options = {});

/// The same with the visible observer (visible_observer.hpp): each response is a candidate word
/// drawn from the observer's P(response word | stimulus clip) for the trial's talker.
std::vector<StoredTrial> simulate_trials(const Plan& plan, const std::vector<std::string>& participants,
                                         const VisibleObserver& observer, const Lexicon& lexicon,
                                         const SimulateOptions& options = {});

/// The distinct words of a plan: its test words (sorted), then the practice words (sorted).
struct PlanWords {
  std::vector<std::string> words;
  std::size_t test_count = 0;
};
PlanWords plan_words(const Plan& plan);

/// Initial-class accuracy of the answered test trials per talker (sorted by talker): what a
/// simulation run reports, and what the observer's matrix should give back on average.
std::vector<ClassAccuracy> class_accuracy(const std::vector<StoredTrial>& rows, const Lexicon& lexicon,
                                          const VisemeMap& map);

/// What a simulation produced: its rows, whose they are, and the accuracy the observer gave.
struct SimulationSummary {
  std::size_t trials = 0;                ///< rows, practice included
  std::size_t participants = 0;          ///< distinct participants among the rows
  std::vector<ClassAccuracy> accuracy;   ///< class_accuracy of the rows
  /// "1096 simulated trials of 2 participant(s); class accuracy natural 0.68 synthetic 0.61"
  std::string text() const;
};
SimulationSummary summarize_simulation(const std::vector<StoredTrial>& rows, const Lexicon& lexicon, const VisemeMap& map);

}  // namespace vl
