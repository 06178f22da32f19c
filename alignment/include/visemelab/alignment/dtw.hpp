// Dynamic time warping (DTW) of two feature sequences (Sakoe & Chiba 1978, symmetric form with
// a slope constraint).
//
// With max_slope = 1 (no constraint) the cumulative distance is
//   D(i, j) = min( D(i-1, j-1) + 2 d(i, j),  D(i-1, j) + d(i, j),  D(i, j-1) + d(i, j) )
// with d the Euclidean distance between frame i of `a` and frame j of `b`, D(0, 0) = 2 d(0, 0).
// With max_slope = k >= 2 the steps are (1, 1) and (1, 2..k), (2..k, 1), each through its
// intermediate cells (diagonal first, weight 2, then along one axis, weight 1): Sakoe & Chiba's
// P = 1 for k = 2 and P = 1/2 for k = 3. The path then stays between slopes 1/k and k, so one
// sequence cannot map a stretch of the other onto a single frame (without it, a fricative onset
// of one talker was mapped into the next vowel of the other). The path runs from (0, 0) to
// (n-1, m-1) and the cost is D(n-1, m-1) / (n + m), the mean distance per step (independent of
// the lengths); infinite, with no path, when the lengths differ by more than k times. Ties
// prefer the diagonal.
//
//   vl::align::DtwResult r = vl::align::dtw(reference, recording);
//   for (auto [i, j] : r.path) ...   // reference frame i matched to recording frame j
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "visemelab/alignment/mfcc.hpp"

namespace vl::align {

struct DtwResult {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> path;  ///< (frame of a, frame of b), in order
  double cost = 0.0;  ///< D(n-1, m-1) / (n + m); infinite (and no path) when no path fits the slopes
  /// For each frame j of `b`: the mean local distance d(i, j) over the path's cells in column j.
  std::vector<float> distance_at_b;
};

/// Throws std::invalid_argument if either sequence is empty or their dimensions differ.
DtwResult dtw(const Features& a, const Features& b, int max_slope = 3);

}  // namespace vl::align
