#include <cmath>

#include <gtest/gtest.h>

#include "visemelab/common/paths.hpp"
#include "visemelab/features/dct_features.hpp"
#include "visemelab/features/lip_geometry.hpp"
#include "visemelab/features/mouth_roi.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::features {
namespace {

std::vector<std::uint8_t> frame_of(int w, int h, auto grey_at) {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) px[(static_cast<std::size_t>(y) * w + x) * 3 + c] = grey_at(x, y);
  return px;
}

TEST(DctFeatures, AUniformRegionIsItsGreyInTheDcTermAlone) {
  const DctFeatures dct;
  ASSERT_EQ(dct.names().size(), 66u);
  EXPECT_EQ(dct.names()[0], "dct_0_0");
  EXPECT_EQ(dct.names()[1], "dct_1_0");
  EXPECT_EQ(dct.names()[2], "dct_0_1");
  const auto px = frame_of(100, 80, [](int, int) { return 51; });  // 0.2 grey
  const auto f = dct.of({px.data(), 100, 80}, {10, 10, 70, 53});
  EXPECT_NEAR(f[0], 0.2, 1e-12);
  for (std::size_t k = 1; k < f.size(); ++k) EXPECT_NEAR(f[k], 0.0, 1e-12) << dct.names()[k];
}

TEST(DctFeatures, DistanceIsTheRmsGreyDifferenceOfSmoothRegions) {
  // A horizontal ramp's grid is low-order: its distance from uniform grey equals the RMS
  // difference of the grids (Parseval), the grid being what the coefficients describe.
  const DctFeatures dct;
  const auto ramp = frame_of(64, 48, [](int x, int) { return 60 + 2 * x; });
  const auto flat = frame_of(64, 48, [](int, int) { return 60; });
  const MouthRoi roi{0, 0, 64, 48};
  const auto a = dct.of({ramp.data(), 64, 48}, roi), b = dct.of({flat.data(), 64, 48}, roi);
  const auto ga = dct.grid({ramp.data(), 64, 48}, roi), gb = dct.grid({flat.data(), 64, 48}, roi);
  double d = 0, rms = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]) * (a[k] - b[k]);
  for (std::size_t k = 0; k < ga.size(); ++k) rms += (ga[k] - gb[k]) * (ga[k] - gb[k]);
  rms = std::sqrt(rms / ga.size());
  EXPECT_NEAR(std::sqrt(d), rms, 0.01 * rms);  // the ramp's higher odd terms hold under 1 %
  EXPECT_GT(rms, 0.2);
}

TEST(MouthRoi, TheBaselineHeadsRegionHoldsTheMouthInTheFrontView) {
  const ParameterSet set = ParameterSet::load(data_path("data/parameter_sets/baseline.json"));
  const head::Head head(set);
  const MouthRoi r = synthetic_mouth_roi(head, render::View::Front, 640, 480);
  check_roi_in_frame(r, 640, 480, "roi");
  // 640x480 front view: ~1.9 px/mm; the region is ~67 mm wide, ~60 mm high (measured 114 px:
  // the lips mesh reaches into the mouth, so its extent is taller than the vermilion).
  EXPECT_GT(r.width_px, 100);
  EXPECT_LT(r.width_px, 170);
  EXPECT_GT(r.height_px, 55);
  EXPECT_LT(r.height_px, 130);
  // Centred across the frame (the head is symmetric, the camera on its midline), in its lower half.
  EXPECT_NEAR(r.x_px + r.width_px / 2.0, 320.0, 2.0);
  EXPECT_GT(r.y_px, 240);
}

TEST(LipGeometry, AnOpenJawShowsTeethAndAnApertureTheClosedMouthDoesNot) {
  const ParameterSet set = ParameterSet::load(data_path("data/parameter_sets/baseline.json"));
  const head::Head head(set);
  const MouthRoi r = synthetic_mouth_roi(head, render::View::Front, 640, 480);
  LipGeometry g(head, render::View::Front, 640, 480, r);
  std::vector<double> values(set.parameter_count());
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = set.parameters()[k].neutral;
  const auto closed = g.measure(values);
  values[*set.index_of("jaw_rotation")] = 12.0;
  const auto open = g.measure(values);
  // Columns: aperture, width, protrusion, area, teeth, tongue. At rest the lips part about
  // 2 mm over the incisors' edges (measured 1.9 mm, 70 mm2, all of it teeth; the ID picture
  // shows a thin white line between the lips), and no tongue shows.
  EXPECT_LT(closed[0], 3.0);
  EXPECT_LT(closed[3], 100.0);
  EXPECT_EQ(closed[5], 0.0);
  EXPECT_GT(closed[1], 40.0);
  EXPECT_LT(closed[1], 60.0);
  EXPECT_NEAR(closed[2], 0.0, 1e-6);
  EXPECT_GT(open[0], 8.0);  // measured 16.8 mm, 608 mm2 with 272 of teeth and 333 of tongue
  EXPECT_GT(open[5], 100.0);
  EXPECT_GT(open[3], 150.0);
  EXPECT_GT(open[4], 10.0);
  EXPECT_GT(open[3], open[4] + open[5]);
}

}  // namespace
}  // namespace vl::features
