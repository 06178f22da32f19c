#include "visemelab/runner/preflight.hpp"

#include <set>

namespace vl::runner {

std::vector<std::pair<std::string, std::string>> clips_needed(std::span<const PlanTrial> trials) {
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::pair<std::string, std::string>> seen;
  for (const PlanTrial& t : trials) {
    auto key = std::make_pair(t.word, t.talker);
    if (seen.insert(key).second) out.push_back(std::move(key));
  }
  return out;
}

std::vector<std::string> preflight_stimuli(std::span<const StimulusManifest> sets, std::span<const PlanTrial> trials) {
  const auto needed = clips_needed(trials);
  std::vector<std::string> out;
  for (const ManifestProblem& p : verify_stimuli(sets, needed)) out.push_back(p.to_string());
  return out;
}

}  // namespace vl::runner
