#include "boundary_refinement.hpp"

#include <algorithm>
#include <cmath>

namespace vl::align {

namespace {

bool is_sonorant_consonant(Phoneme p) {
  for (const char* n : {"l", "r", "w", "y", "m", "n"})
    if (p == *phoneme_from_arpabet(n)) return true;
  return false;
}

}  // namespace

Segments sonorants_end_mid_glide(Segments segs, const Features& f) {
  // Frame k's change compares frames k-1 and k+1, whose 25 ms windows reach 22.5 ms either side
  // of it: near the consonant's start it measures the consonant's own onset (from silence or the
  // sound before), which is often the fastest change of all. The search starts 40 ms in (against
  // Festival, alignment_festival_test: 20 ms put the boundaries 14-20 ms early on average,
  // 40 ms within 9 ms; docs/formats.md §3).
  constexpr double kOnsetSkipped_s = 0.04;
  const std::size_t dims = f.dims / 2;  // the static half (c1..c12, energy); the rest are deltas
  auto change = [&](std::size_t k) {
    if (k == 0 || k + 1 >= f.frames()) return 0.0;
    double sum = 0.0;
    for (std::size_t c = 0; c < dims; ++c) sum += std::pow(f.frame(k + 1)[c] - f.frame(k - 1)[c], 2);
    return sum;
  };
  for (std::size_t s = 1; s + 1 < segs.size(); ++s) {
    if (!is_sonorant_consonant(segs[s].phoneme) || !is_vowel(segs[s + 1].phoneme)) continue;
    const double from_s = segs[s].start_s + kOnsetSkipped_s, to_s = segs[s].end_s;
    std::size_t best = 0;
    double best_change = -1.0;
    for (std::size_t k = static_cast<std::size_t>(std::ceil(from_s / f.hop_s));
         static_cast<double>(k) * f.hop_s <= to_s && k < f.frames(); ++k)
      if (change(k) > best_change) best_change = change(k), best = k;
    if (best_change < 0) continue;
    segs[s].end_s = segs[s + 1].start_s = static_cast<double>(best) * f.hop_s;
  }
  return segs;
}

}  // namespace vl::align
