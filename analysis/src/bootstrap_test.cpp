#include "visemelab/analysis/bootstrap.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vl {
namespace {

/// Eight participants with different accuracies, both talkers, every word.
std::vector<test::Row> panel_rows() {
  const std::vector<std::string> words{"pat", "bat", "mat", "fat", "vat", "sat", "tat"};
  const std::vector<std::string> wrong{"sat", "fat", "fat", "pat", "sat", "fat", "vat"};
  std::vector<test::Row> rows;
  for (int p = 0; p < 8; ++p)
    for (const std::string talker : {"natural", "synthetic"})
      for (std::size_t w = 0; w < words.size(); ++w) {
        const bool correct = (w + static_cast<std::size_t>(p) + (talker == "natural" ? 0u : 2u)) % 3 != 0;
        rows.push_back({"P" + std::to_string(p), words[w], talker, correct ? words[w] : wrong[w]});
      }
  return rows;
}

class analysis_Bootstrap : public ::testing::Test {
 protected:
  test::Fixture fx;
  TrialLog log = load_trials({fx.dir.write("t.csv", test::trials_csv(panel_rows()))});
  ScoredSet set = score_trials(log, fx.lexicon, fx.map);
};

TEST_F(analysis_Bootstrap, SameSeedSameReplicatesOtherSeedOtherReplicates) {
  auto values = [&](std::uint64_t seed, bool items) {
    std::vector<double> v;
    for (const Estimates& e : bootstrap(set, fx.map, 0, {200, seed, items}).replicates)
      v.push_back(e.talkers[0].p_viseme_correct);
    return v;
  };
  for (bool items : {false, true}) {
    const auto a = values(7, items);
    ASSERT_EQ(a.size(), 200u);
    EXPECT_EQ(a, values(7, items));
    EXPECT_NE(a, values(8, items));
  }
  auto p_nat = [](const Estimates& e) { return e.talkers[0].p_viseme_correct; };
  const Interval a = percentile_interval(bootstrap(set, fx.map, 0, {500, 7, false}), p_nat);
  const Interval b = percentile_interval(bootstrap(set, fx.map, 0, {500, 7, false}), p_nat);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_EQ(a.replicates_used, 500u);
}

TEST_F(analysis_Bootstrap, IntervalsContainTheEstimate) {
  const Estimates point = estimate(tabulate(set, fx.map), 0);
  for (bool items : {false, true}) {
    const BootstrapResult r = bootstrap(set, fx.map, 0, {1000, 1, items});
    const Interval p = percentile_interval(r, [](const Estimates& e) { return e.talkers[1].p_viseme_correct; });
    EXPECT_LE(p.low, point.talkers[1].p_viseme_correct);
    EXPECT_GE(p.high, point.talkers[1].p_viseme_correct);
    EXPECT_LT(p.low, p.high);
    const Interval d = percentile_interval(r, [](const Estimates& e) { return e.versus_reference[1].difference; });
    EXPECT_LE(d.low, point.versus_reference[1].difference);
    EXPECT_GE(d.high, point.versus_reference[1].difference);
    const Interval ratio = percentile_interval(r, [](const Estimates& e) { return e.versus_reference[1].ratio; });
    EXPECT_LE(ratio.low, point.versus_reference[1].ratio);
    EXPECT_GE(ratio.high, point.versus_reference[1].ratio);
  }
}

TEST(analysis_BootstrapDraw, QuantileInterpolatesLinearly) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile({10}, 0.975), 10.0);
}

}  // namespace
}  // namespace vl
