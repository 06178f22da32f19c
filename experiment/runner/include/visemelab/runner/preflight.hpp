// Preflight: before the first trial, everything a session needs must be there and sound.
//
// Every (word, talker) clip of the session's trials (answered ones included: a session is
// verified as a whole) must be found in one of the stimulus sets, exist, and hash to its
// manifest's sha256 (vl::verify_stimuli); a synthetic clip timed to the natural talker must
// still have its alignment, and the natural clip of its word, when a set holds it, must be the
// recording it was timed from (docs/formats.md §6.1, "Preflight of timed clips"). Problems are
// collected, not thrown one by one, so the experimenter sees the whole list at once; the runner
// then refuses to start (exit 2).
//   auto problems = vl::runner::preflight_stimuli(sets, trials);
//   for (auto& p : problems) std::cerr << p << "\n";
#pragma once
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "visemelab/experiment/plan.hpp"
#include "visemelab/stimuli/manifest.hpp"

namespace vl::runner {

/// Distinct (word, talker) pairs of the trials, in first-appearance order.
std::vector<std::pair<std::string, std::string>> clips_needed(std::span<const PlanTrial> trials);

/// One human-readable line per problem ("<file>: <problem>"); empty when ready.
std::vector<std::string> preflight_stimuli(std::span<const StimulusManifest> sets, std::span<const PlanTrial> trials);

}  // namespace vl::runner
