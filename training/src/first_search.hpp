// The "first search" of the tongue fits (seed section 4.4: a first search, then gradient descent
// from its result): where each phoneme's solve starts. A local solver started from one shape
// stops in the nearest minimum; the measured tongue may be nearer another shape the set already
// knows (a natural /s/ nearer the model's /sh/ than its /s/). So the candidates are the set's
// target for the phoneme and, for the fitted parameters only, the targets of every other phoneme
// of the set; each is scored once by the fit's own cost, and the solve runs from the `keep`
// lowest. Internal to vl_training (tongue_fit.cpp, tongue_epg_fit.cpp).
#pragma once
#include <algorithm>
#include <functional>
#include <span>
#include <vector>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/training/tongue_fit.hpp"

namespace vl::training {

struct SearchStart {
  std::vector<double> values;  ///< every parameter, set order
  double cost = 0.0;           ///< the score it got
};

/// The phoneme's own target first (a search never does worse than no search), then the
/// `keep` - 1 best of the others, lowest cost first; `keep` 0 or 1: only the target.
inline std::vector<SearchStart> first_search_starts(const ParameterSet& set, Phoneme phoneme, std::span<const std::size_t> fitted,
                                                    int keep, const std::function<double(const std::vector<double>&)>& cost) {
  const std::vector<double> own = set.targets(phoneme);
  if (keep <= 1) return {{own, cost(own)}};
  std::vector<SearchStart> all = {{own, cost(own)}};
  for (const Phoneme other : all_phonemes()) {
    if (other == phoneme || other == Phoneme::SIL) continue;
    std::vector<double> v = own;
    const std::vector<double> theirs = set.targets(other);
    for (std::size_t k : fitted) v[k] = theirs[k];
    // Phonemes that share a tongue (/s z/, /t d n/) give one candidate.
    if (std::any_of(all.begin(), all.end(), [&](const SearchStart& c) { return c.values == v; })) continue;
    all.push_back({std::move(v), 0.0});
    all.back().cost = cost(all.back().values);
  }
  std::stable_sort(all.begin() + 1, all.end(), [](const SearchStart& a, const SearchStart& b) { return a.cost < b.cost; });
  all.resize(std::min(all.size(), static_cast<std::size_t>(keep)));
  return all;
}

}  // namespace vl::training
