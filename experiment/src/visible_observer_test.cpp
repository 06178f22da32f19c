// The visible observer: DTW's properties, calibration to the stated accuracy, predictions that
// depend on the clips' features only (identical features -> identical predictions, still
// mouths -> chance), and the refusals.
#include "visemelab/experiment/visible_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl {
namespace {

using Trajectory = std::vector<std::vector<double>>;

// Three classes of four words. A word's clip: 12 frames of 3 dimensions, rest - gesture - rest,
// the gesture in its class's dimension, its size varying a little by word.
const std::vector<std::string> kWords = {"bad", "big", "mad", "map", "face", "fact", "fed", "five",
                                         "thank", "theft", "then", "thin", "back"};  // "back": practice
constexpr std::size_t kTestWords = 12;

Trajectory gesture(std::size_t dim, double size, std::size_t frames = 12) {
  Trajectory t(frames, std::vector<double>(3, 0.0));
  for (std::size_t k = 3; k < frames - 3; ++k) t[k][dim] = size;
  return t;
}

features::VisibleFeatures features_of(const std::vector<std::string>& talkers, bool still_for_last) {
  features::VisibleFeatures f;
  f.appearance_names = {"a", "b", "c"};
  for (std::size_t t = 0; t < talkers.size(); ++t) {
    f.talkers.push_back({talkers[t], "synthetic", 64, 48, {0, 0, 8, 8}, "test"});
    for (std::size_t w = 0; w < kWords.size(); ++w) {
      features::ClipFeatures c;
      c.talker = talkers[t];
      c.word = kWords[w];
      c.fps = 30;
      const std::size_t cls = std::min<std::size_t>(w / 4, 2);
      c.appearance = still_for_last && t + 1 == talkers.size() ? gesture(0, 0.0) : gesture(cls, 1.0 + 0.1 * (w % 4));
      f.clips.push_back(std::move(c));
    }
  }
  return f;
}

struct VisibleObserverTest : ::testing::Test {
  const Lexicon& lexicon = Lexicon::bundled();
  VisemeMap map = VisemeMap::load(VisemeMap::default_path());
};

TEST(Dtw, IsZeroForACopySymmetricAndForgivesATimeStretch) {
  const Trajectory a = gesture(0, 1.0), b = gesture(1, 1.0);
  EXPECT_EQ(dtw_distance(a, a), 0.0);
  EXPECT_EQ(dtw_distance(a, b), dtw_distance(b, a));
  // The same gesture held twice as long: the warp absorbs the timing (only the transitions cost).
  const Trajectory slow = gesture(0, 1.0, 18);
  EXPECT_LT(dtw_distance(a, slow), 0.2 * dtw_distance(a, b));
  // One frame against one frame: |x - y| * 2 / 2.
  EXPECT_DOUBLE_EQ(dtw_distance({{0.0, 3.0}}, {{4.0, 0.0}}), 5.0);
}

TEST_F(VisibleObserverTest, CalibratesToTheTargetAndPredictsFromTheFeaturesAlone) {
  // "twin" has the reference's features under another name; "still" never moves its mouth.
  const auto f = features_of({"ref", "twin", "still"}, true);
  const VisibleObserver o = VisibleObserver::calibrate(f, {"ref", "twin", "still"}, kWords, kTestWords, lexicon, map,
                                                       {.reference_talker = "ref", .target_accuracy = 0.8});
  EXPECT_NEAR(o.expected_accuracy("ref"), 0.8, 1e-9);
  EXPECT_GT(o.noise(), 0.0);
  for (const auto& w : kWords) EXPECT_EQ(o.word_distribution("ref", w), o.word_distribution("twin", w)) << w;
  EXPECT_NEAR(o.chance_accuracy(), 1.0 / 3, 1e-12);
  EXPECT_NEAR(o.expected_accuracy("still"), o.chance_accuracy(), 1e-12);
  // Rows are distributions; the practice word is its own candidate.
  const auto practice = o.word_distribution("ref", "back");
  ASSERT_EQ(practice.size(), kTestWords + 1);
  EXPECT_EQ(o.candidates("ref", "back").back(), "back");
  double sum = 0;
  for (double p : practice) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // The class distribution puts the target's mass on the stimulus class.
  const auto cls = o.class_distribution("ref", "face");
  EXPECT_GT(cls[*map.class_of(Phoneme::F)], 0.5);
}

TEST_F(VisibleObserverTest, ALargerGestureIsMoreVisible) {
  // The same three classes, but "f v" words' gestures at a third of the size for talker "weak".
  auto f = features_of({"ref", "weak"}, false);
  for (auto& c : f.clips)
    if (c.talker == "weak" && (c.word[0] == 'f'))
      for (auto& frame : c.appearance) frame[1] /= 3;
  const VisibleObserver o = VisibleObserver::calibrate(f, {"ref", "weak"}, kWords, kTestWords, lexicon, map,
                                                       {.reference_talker = "ref", .target_accuracy = 0.7});
  const std::size_t fv = *map.class_of(Phoneme::F);
  EXPECT_LT(o.class_accuracy("weak")[fv], o.class_accuracy("ref")[fv] - 0.05);
}

TEST_F(VisibleObserverTest, RefusalsNameTheFieldOrTheMissingClip) {
  const auto f = features_of({"ref", "still"}, true);
  EXPECT_EQ(test::option_error([&] {
              VisibleObserver::calibrate(f, {"ref", "still"}, kWords, kTestWords, lexicon, map, {.reference_talker = "nobody"});
            }),
            "reference_talker: 'nobody' is not a talker of the plan");
  EXPECT_NE(test::option_error([&] {
              VisibleObserver::calibrate(f, {"ref", "still"}, kWords, kTestWords, lexicon, map,
                                         {.reference_talker = "still", .target_accuracy = 0.6});
            }).find("target_accuracy: the reference talker 'still' gives"),
            std::string::npos);
  EXPECT_EQ(test::option_error([&] {
              VisibleObserver::calibrate(f, {"ref", "still"}, kWords, kTestWords, lexicon, map,
                                         {.reference_talker = "ref", .target_accuracy = 1.5});
            }),
            "target_accuracy: must be a proportion in (0, 1), got 1.500000");
  EXPECT_EQ(test::error_of([&] {
              VisibleObserver::calibrate(f, {"ref", "other"}, kWords, kTestWords, lexicon, map, {.reference_talker = "ref"});
            }),
            "features: no features for talker 'other', word 'bad': observe the stimulus set that holds its clip");
}

}  // namespace
}  // namespace vl
