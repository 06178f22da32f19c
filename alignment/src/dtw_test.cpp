#include "visemelab/alignment/dtw.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vl::align {
namespace {

// One-dimensional features from values.
Features seq(const std::vector<float>& v) {
  Features f;
  f.dims = 1;
  f.values = v;
  f.energy_db.assign(v.size(), 0.0f);
  f.hop_s = 0.01;
  return f;
}

TEST(Dtw, IdenticalSequencesGoDiagonally) {
  const Features a = seq({0, 1, 2, 3, 2, 1});
  const DtwResult r = dtw(a, a);
  ASSERT_EQ(r.path.size(), 6u);
  for (std::uint32_t k = 0; k < 6; ++k) EXPECT_EQ(r.path[k], std::make_pair(k, k));
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
  for (float d : r.distance_at_b) EXPECT_EQ(d, 0.0f);
}

TEST(Dtw, FollowsATwiceSlowerCopy) {
  const Features a = seq({0, 5, 1, 7, 3});
  const Features b = seq({0, 5, 5, 1, 1, 7, 7, 3, 3});  // all but the first frame doubled
  const DtwResult r = dtw(a, b, 2);
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
  for (const auto& [i, j] : r.path) EXPECT_EQ(a.values[i], b.values[j]) << i << "," << j;
  EXPECT_EQ(r.path.front(), std::make_pair(0u, 0u));
  EXPECT_EQ(r.path.back(), std::make_pair(4u, 8u));
}

TEST(Dtw, SlopeConstraintRefusesTooDifferentLengths) {
  const Features a = seq({0, 1, 2});
  const Features b = seq({0, 0, 0, 1, 1, 1, 2, 2, 2, 2});
  EXPECT_TRUE(dtw(a, b, 2).path.empty());
  EXPECT_TRUE(std::isinf(dtw(a, b, 2).cost));
  const DtwResult free = dtw(a, b, 1);
  EXPECT_FALSE(free.path.empty());
  EXPECT_DOUBLE_EQ(free.cost, 0.0);
}

TEST(Dtw, CostIsTheMeanDistancePerStep) {
  // Every b frame is 1 away from its a frame: the symmetric diagonal path costs 2 per cell over
  // n + m = 2n steps.
  const Features a = seq({0, 0, 0, 0});
  const Features b = seq({1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(dtw(a, b).cost, 1.0);
}

}  // namespace
}  // namespace vl::align
