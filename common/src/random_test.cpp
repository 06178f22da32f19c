#include "visemelab/common/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace vl {

TEST(Random, DrawBelowIsUniform) {
  std::mt19937_64 rng(3);
  std::vector<int> hits(5, 0);
  for (int i = 0; i < 50000; ++i) ++hits[draw_below(rng, 5)];
  for (int h : hits) EXPECT_NEAR(h, 10000, 400);
  EXPECT_THROW(draw_below(rng, 0), std::invalid_argument);
}

TEST(Random, DrawBelowRejectsTheIncompleteTopBlock) {
  // n = 2^63 + 1: 2^64 holds one complete block of n values, [0, 2^63], so draws above 2^63
  // (about half of them) must be thrown away and the next one taken.
  const std::uint64_t n = (1ULL << 63) + 1;
  std::mt19937_64 rng(11), raw(11);
  for (int k = 0; k < 200; ++k) {
    std::uint64_t x = raw();
    while (x > (1ULL << 63)) x = raw();
    ASSERT_EQ(draw_below(rng, n), x % n) << "draw " << k;
  }
  // A power of two needs no rejection at all: every draw is used, reduced mod n.
  std::mt19937_64 a(5), b(5);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(draw_below(a, 64), b() % 64);
}

TEST(Random, ShuffleIsAPermutationFixedByTheSeed) {
  std::vector<int> v(264);
  std::iota(v.begin(), v.end(), 0);
  std::vector<int> a = v, b = v, c = v;
  SeededRandom(7).shuffle(a);
  SeededRandom(7).shuffle(b);
  SeededRandom(8).shuffle(c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, v);
  std::sort(a.begin(), a.end());
  EXPECT_EQ(a, v);
}

TEST(Random, UnitIsInTheHalfOpenInterval) {
  SeededRandom rng(1);
  double lo = 1, hi = 0, sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double u = rng.unit();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    sum += u;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);
}

TEST(Random, DerivedSeedsDependOnBaseAndName) {
  EXPECT_EQ(derive_seed(7, "P03"), derive_seed(7, "P03"));
  EXPECT_NE(derive_seed(7, "P03"), derive_seed(7, "P04"));
  EXPECT_NE(derive_seed(7, "P03"), derive_seed(8, "P03"));
}

}  // namespace vl
