#include "visemelab/analysis/scoring.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "visemelab/analysis/confusion_matrix.hpp"

namespace vl {
namespace {

class analysis_Scoring : public ::testing::Test {
 protected:
  test::Fixture fx;
  TrialLog log = load_trials({fx.dir.write("t.csv", test::trials_csv(test::hand_case_rows()))});
  ScoredSet set = score_trials(log, fx.lexicon, fx.map);
};

TEST_F(analysis_Scoring, UnscorableRowsAreListedWithReasons) {
  EXPECT_EQ(set.practice_trials, 1u);
  EXPECT_EQ(set.scored.size(), 13u);
  ASSERT_EQ(set.unscorable.size(), 3u);
  EXPECT_EQ(log.trials[set.unscorable[0].trial].line, 10);
  EXPECT_EQ(set.unscorable[0].reason, "no response");
  EXPECT_NE(set.unscorable[1].reason.find("vowel"), std::string::npos);
  EXPECT_NE(set.unscorable[2].reason.find("not in the lexicon"), std::string::npos);
}

TEST_F(analysis_Scoring, HandComputedCorrectness) {
  ASSERT_EQ(set.talkers, (std::vector<std::string>{"natural", "synthetic"}));
  auto tables = tabulate(set, fx.map);
  EXPECT_DOUBLE_EQ(tables[0].n_trials, 7);
  EXPECT_DOUBLE_EQ(tables[0].viseme_correct, 4);   // pat-bat pat-pat fat-vat sat-tat
  EXPECT_DOUBLE_EQ(tables[0].phoneme_correct, 1);  // pat-pat
  EXPECT_DOUBLE_EQ(tables[0].word_correct, 1);
  EXPECT_DOUBLE_EQ(tables[1].n_trials, 6);
  EXPECT_DOUBLE_EQ(tables[1].viseme_correct, 4);   // bat-bat fat-fat sat-sat tat-sat
  EXPECT_DOUBLE_EQ(tables[1].phoneme_correct, 3);
  EXPECT_DOUBLE_EQ(tables[1].word_correct, 3);
}

TEST_F(analysis_Scoring, HandComputedConfusionCountsAndProportions) {
  ConfusionMatrix m = viseme_confusion(set, 0, fx.map);
  ASSERT_EQ(m.rows(), 3u);
  ASSERT_EQ(m.columns(), 4u);
  EXPECT_EQ(m.column_labels().back(), "none");
  const double expected[3][4] = {{2, 0, 0, 1}, {0, 1, 1, 0}, {0, 0, 1, 1}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(m.count(i, j), expected[i][j]) << i << "," << j;
  EXPECT_DOUBLE_EQ(m.row_total(0), 3);
  EXPECT_DOUBLE_EQ(m.proportion(0, 0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.proportion(0, 3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.proportion(1, 2), 0.5);
}

TEST_F(analysis_Scoring, PhonemeMatrixUsesConsonants) {
  ConfusionMatrix m = phoneme_confusion(set, 1);
  EXPECT_EQ(m.rows(), 24u);
  EXPECT_EQ(m.columns(), 25u);
  EXPECT_DOUBLE_EQ(m.total(), 6);
}

}  // namespace
}  // namespace vl
