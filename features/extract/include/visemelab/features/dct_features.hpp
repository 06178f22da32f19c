// Appearance features of the mouth region: low-order 2-D DCT coefficients of the grey mouth
// region, the classic DCT "eigenlips"-style features of audiovisual speech recognition
// (Potamianos, Neti, Gravier, Garg & Senior 2003, Proc. IEEE 91(9): a mouth region of interest,
// a 2-D DCT, the lowest-order coefficients kept). The same computation for every talker.
//
// Per frame: the region's pixels are turned to grey (BT.601 luma, 0..1), averaged into a
// 32 x 24 grid by area (each grid cell the mean of the pixels it covers, fractional pixels
// weighted), and transformed by the orthonormal 2-D DCT-II; the coefficients (u, v) with
// u + v <= 10 are kept (66; u horizontal, v vertical; DC first, then by u + v, then by v), each
// divided by sqrt(32 * 24). By Parseval the Euclidean distance between two frames' vectors is
// then the RMS grey difference of their low-pass filtered mouth regions (0..1 units). Order 10
// resolves about a tenth of the region (4 mm of a 40 mm-high region): enough for the gap between
// the lips and the teeth's edge; order 6 gave the same class ranking on the baseline head.
//
//   vl::features::DctFeatures dct;
//   std::vector<double> f = dct.of(frame_view, roi);   // dct.names() are the CSV columns
#pragma once
#include <string>
#include <vector>

#include "visemelab/features/visible_features.hpp"
#include "visemelab/media/rgb_frame.hpp"

namespace vl::features {

class DctFeatures {
 public:
  static constexpr int kGridColumns = 32, kGridRows = 24, kMaxOrder = 10;
  DctFeatures();
  /// "dct_0_0", "dct_0_1", "dct_1_0", ... in vector order.
  const std::vector<std::string>& names() const { return names_; }
  /// One line for features.json saying what the vector is.
  static std::string method();
  /// The grey grid of the region (rows top first, kGridRows x kGridColumns), for pictures and tests.
  std::vector<double> grid(media::RgbFrameView frame, const MouthRoi& roi) const;
  /// The coefficients of the region of `frame`; the region must lie inside the frame.
  std::vector<double> of(media::RgbFrameView frame, const MouthRoi& roi) const;
  /// The coefficients of an already averaged grid.
  std::vector<double> of_grid(const std::vector<double>& grid) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::pair<int, int>> uv_;
  std::vector<double> basis_x_, basis_y_;  // [u][x], [v][y]
};

}  // namespace vl::features
