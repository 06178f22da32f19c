// A generated marker take with a known answer (stage-1 tests and benchmark): 17 face markers on
// front-facing skin/lip vertices of the canonical head (a layout like the seed's Figure 16,
// 3 mm off the skin, 4 mm at the chin), one eyebrow marker marked "fit": false, and 4 reference
// markers off the top of the head. Frame 0 is at rest (neutral); later frames follow a smooth
// random walk of the face parameters (all but the tongue's and the velum's: 12 for the baseline
// set; a set given per side walks each side on its own) inside their ranges. Every frame is moved by a random
// rigid head motion (up to ~5 degrees, 10 mm), then the whole take by one similarity (scale
// 1.07) into "recording" coordinates, plus Gaussian noise per coordinate.
//
//   auto take = vl::training::synthetic_marker_take(head, set, 30, /*noise_mm=*/0.02, /*seed=*/17);
#pragma once
#include <cstdint>
#include <vector>

#include "visemelab/head/head.hpp"
#include "visemelab/training/markers.hpp"

namespace vl::training {

struct SyntheticMarkerTake {
  MarkerRecording recording;
  MarkerPoints points;
  std::vector<std::vector<double>> truth;  ///< [frame][set parameter]
  double recording_scale = 1.07;           ///< model -> recording scale
};

/// Standard: the 17 face markers above. BothSides: 12 more on the lips and lower face (at 6 and
/// 19 mm from the midline on each lip, and a lower cheek and a chin marker per side), 29 in all:
/// a fit of each side on its own (`fit-markers --sides`) needs each lip's two halves seen
/// apart; with the 17 markers the lower lip's roll and tuck per side are not determined.
enum class MarkerLayout { Standard, BothSides };

SyntheticMarkerTake synthetic_marker_take(const head::Head& head, const ParameterSet& set, std::size_t frames, double noise_mm,
                                          std::uint64_t seed, MarkerLayout layout = MarkerLayout::Standard);

}  // namespace vl::training
