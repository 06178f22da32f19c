// Simulated participants: responses without a person, to check the pipeline end to end
// (issue 4 §4). For each trial of the plan the stimulus word's initial-consonant class (through
// the lexicon's primary pronunciation and the observer's viseme map; "vowel" for a vowel onset)
// selects a row of the observer's matrix for the trial's talker; a response class is drawn from
// it and the response is a lexicon word, drawn uniformly, whose pronunciation starts with a
// consonant of that class (a vowel for "vowel"). Rows are marked simulated = 1 and carry the
// lexicon's SHA-256 (trials CSV column lexicon_sha256).
// The draws use std::mt19937_64 seeded per participant from (seed, participant id), so one
// participant simulated alone gives the same rows as in --all.
//
//   auto rows = vl::simulate_trials(plan, {"P01", "P02"}, observer, vl::Lexicon::bundled(), {.seed = 1});
//   vl::write_trials_csv("trials.csv", rows);
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "visemelab/experiment/observer.hpp"
#include "visemelab/experiment/plan.hpp"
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

/// Index into observer.class_names() of a word's initial class; throws InputError if the word
/// is not in the lexicon.
std::size_t initial_class(std::string_view word, const Lexicon& lexicon, const ObserverModel& observer);

/// Simulated trials (practice included) for these participants, in plan order.
std::vector<StoredTrial> simulate_trials(const Plan& plan, const std::vector<std::string>& participants,
                                         const ObserverModel& observer, const Lexicon& lexicon,
                                         const SimulateOptions& options = {});

}  // namespace vl
