#include "visemelab/analysis/information_transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vl {
namespace {

TEST(analysis_InformationTransfer, PerfectTwoByTwoTransmitsOneBit) {
  ConfusionMatrix m({"a", "b"}, {"a", "b"});
  m.add(0, 0, 4);
  m.add(1, 1, 4);
  const auto it = information_transfer(m);
  EXPECT_NEAR(it.transmitted_bits, 1.0, 1e-12);
  EXPECT_NEAR(it.stimulus_entropy_bits, 1.0, 1e-12);
  EXPECT_NEAR(it.relative, 1.0, 1e-12);
}

TEST(analysis_InformationTransfer, HandComputedTwoByTwo) {
  // p = [[3/8 1/8] [1/8 3/8]]: T = 2(3/8)log2(1.5) + 2(1/8)log2(0.5)
  ConfusionMatrix m({"a", "b"}, {"a", "b"});
  m.add(0, 0, 3); m.add(0, 1, 1); m.add(1, 0, 1); m.add(1, 1, 3);
  EXPECT_NEAR(information_transfer(m).transmitted_bits, 0.75 * std::log2(1.5) - 0.25, 1e-12);
}

TEST(analysis_InformationTransfer, HandComputedThreeByThreeWithNone) {
  // counts [[2 0 0 | 0] [0 1 1 | 0] [0 0 1 | 1]]; p_i = 1/3; p_j = [2 1 2 1]/6
  // T = (1/3)log2 3 + (1/6)log2 3 + 2(1/6)log2 1.5 + (1/6)log2 3
  ConfusionMatrix m({"a", "b", "c"}, {"a", "b", "c"});
  m.add(0, 0, 2); m.add(1, 1); m.add(1, 2); m.add(2, 2); m.add(2, std::nullopt);
  const auto it = information_transfer(m);
  const double t = (2.0 / 3.0) * std::log2(3.0) + (1.0 / 3.0) * std::log2(1.5);
  EXPECT_NEAR(it.transmitted_bits, t, 1e-12);
  EXPECT_NEAR(it.transmitted_bits, 1.2516291673878226, 1e-12);
  EXPECT_NEAR(it.stimulus_entropy_bits, std::log2(3.0), 1e-12);
  EXPECT_NEAR(it.relative, 0.7896900821428474, 1e-12);
}

TEST(analysis_InformationTransfer, FeaturesPoolConsonants) {
  EXPECT_EQ(feature_value(Feature::Place, Phoneme::F), "labiodental");
  EXPECT_EQ(feature_value(Feature::Voicing, Phoneme::B), "voiced");
  EXPECT_EQ(feature_value(Feature::Nasality, Phoneme::NG), "nasal");
  // p -> b, b -> b, f -> v: every response is voiced (voicing lost), place fully transmitted.
  const auto& cons = consonants();
  std::vector<std::string> labels;
  for (Phoneme p : cons) labels.emplace_back(arpabet(p));
  ConfusionMatrix m(labels, labels);
  auto at = [&](Phoneme p) { return static_cast<std::size_t>(std::find(cons.begin(), cons.end(), p) - cons.begin()); };
  m.add(at(Phoneme::P), at(Phoneme::B), 5);
  m.add(at(Phoneme::B), at(Phoneme::B), 5);
  m.add(at(Phoneme::F), at(Phoneme::V), 10);
  const auto voicing = information_transfer(feature_confusion(m, Feature::Voicing));
  EXPECT_NEAR(voicing.stimulus_entropy_bits, -(0.75 * std::log2(0.75) + 0.25 * std::log2(0.25)), 1e-12);  // 15 voiceless, 5 voiced
  EXPECT_NEAR(voicing.transmitted_bits, 0.0, 1e-12);  // every response is voiced
  const auto place = information_transfer(feature_confusion(m, Feature::Place));
  EXPECT_NEAR(place.relative, 1.0, 1e-12);
}

}  // namespace
}  // namespace vl
