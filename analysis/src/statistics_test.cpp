#include "visemelab/analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

TEST(analysis_Statistics, HandComputedRRatioDifference) {
  test::Fixture fx;
  TrialLog log = load_trials({fx.dir.write("t.csv", test::trials_csv(test::hand_case_rows()))});
  ScoredSet set = score_trials(log, fx.lexicon, fx.map);
  Estimates e = estimate(tabulate(set, fx.map), 0);
  EXPECT_DOUBLE_EQ(e.talkers[0].p_viseme_correct, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(e.talkers[1].p_viseme_correct, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(e.talkers[0].p_phoneme_correct, 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(e.talkers[1].p_word_correct, 0.5);
  // natural rows (none left out): [2/3 0 0] [0 .5 .5] [0 0 .5]; synthetic [.5 .5 0] [.5 .5 0] [0 0 1]
  EXPECT_NEAR(e.versus_reference[1].r, 0.4402355499610877, 1e-12);
  EXPECT_NEAR(e.versus_reference[1].ratio, 7.0 / 6.0, 1e-12);
  EXPECT_NEAR(e.versus_reference[1].difference, 4.0 / 7.0 - 4.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.talkers[0].p_class_correct[0], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(e.talkers[1].p_class_correct[2], 1.0);
}

TEST(analysis_Statistics, RLeavesOutTheNoneColumn) {
  ConfusionMatrix a({"x", "y"}, {"x", "y"}), b({"x", "y"}, {"x", "y"});
  // Identical over the 2 x 2 class cells, very different in `none`.
  a.add(0, 0, 3); a.add(0, 1, 1); a.add(1, 1, 4);
  b.add(0, 0, 3); b.add(0, 1, 1); b.add(1, 1, 4); b.add(1, std::nullopt, 0);
  EXPECT_NEAR(pearson_r(a, b), 1.0, 1e-12);
  ConfusionMatrix c({"x", "y"}, {"x", "y"});
  c.add(0, 0, 3); c.add(0, 1, 1); c.add(1, 1, 2); c.add(1, std::nullopt, 2);  // row y: [.5 .. .5 none]
  // a: [.75 .25 0 1], c: [.75 .25 0 .5] -> hand-computed r
  const double x[4] = {.75, .25, 0, 1}, y[4] = {.75, .25, 0, .5};
  double mx = 0.5, my = 0.375, sxy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < 4; ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my);
  EXPECT_NEAR(pearson_r(a, c), sxy / std::sqrt(sxx * syy), 1e-12);
  EXPECT_NEAR(pearson_r(a, c), 0.848528137423857, 1e-12);
}

TEST(analysis_Statistics, ReferenceChoiceRule) {
  const std::vector<std::string> talkers{"baldi", "natural", "zeta"};
  EXPECT_EQ(choose_reference(talkers, std::nullopt), 1u);       // "natural"
  EXPECT_EQ(choose_reference(talkers, std::string("zeta")), 2u);  // --reference wins
  EXPECT_EQ(choose_reference({"beta", "alpha"}, std::nullopt), 1u);  // alphabetical first
  EXPECT_THROW(choose_reference(talkers, std::string("nobody")), InputError);
  EXPECT_EQ(choose_candidate(talkers, 1), 0u);
  EXPECT_EQ(choose_candidate(talkers, 0), 1u);
  EXPECT_FALSE(choose_candidate({"natural"}, 0).has_value());
}

}  // namespace
}  // namespace vl
