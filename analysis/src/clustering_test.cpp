#include "visemelab/analysis/clustering.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.hpp"

namespace vl {
namespace {

class analysis_Clustering : public ::testing::Test {
 protected:
  const std::vector<Phoneme>& cons = consonants();
  ConfusionMatrix m = [this] {
    std::vector<std::string> labels;
    for (Phoneme p : cons) labels.emplace_back(arpabet(p));
    return ConfusionMatrix(labels, labels);
  }();
  std::size_t at(Phoneme p) const {
    return static_cast<std::size_t>(std::find(cons.begin(), cons.end(), p) - cons.begin());
  }
  void SetUp() override {
    using P = Phoneme;
    // p b m: heavily confused among themselves; f v: confused with each other; the rest
    // identified; a little noise from p to t and some `none` (ignored by the clustering).
    for (P s : {P::P, P::B, P::M})
      for (P r : {P::P, P::B, P::M}) m.add(at(s), at(r), s == r ? 4 : 3);
    m.add(at(P::P), at(P::T), 1);
    m.add(at(P::M), std::nullopt, 6);
    m.add(at(P::F), at(P::F), 5); m.add(at(P::F), at(P::V), 5);
    m.add(at(P::V), at(P::V), 4); m.add(at(P::V), at(P::F), 6);
    for (P s : cons)
      if (s != P::P && s != P::B && s != P::M && s != P::F && s != P::V) m.add(at(s), at(s), 10);
  }
};

TEST_F(analysis_Clustering, FindsTheObviousGroups) {
  const Clustering c = cluster_visemes(m, 0.75);
  ASSERT_EQ(c.classes.size(), 21u);
  std::vector<std::string> names;
  for (const auto& k : c.classes) names.push_back(k.name);
  EXPECT_NE(std::find(names.begin(), names.end(), "b m p"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "f v"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "t"), names.end());
  EXPECT_EQ(c.merges.size(), 3u);
  for (double w : c.within) EXPECT_GE(w, 0.75);
  // The result is a valid viseme map (every consonant in exactly one class).
  const VisemeMap map = VisemeMap::from_classes("test-data", "clustering test", c.classes);
  EXPECT_EQ(*map.class_of(Phoneme::B), *map.class_of(Phoneme::P));
  EXPECT_NE(*map.class_of(Phoneme::B), *map.class_of(Phoneme::F));
}

TEST_F(analysis_Clustering, StricterCriterionMergesMore) {
  // b m p reach 30/31 within; with criterion 1.0 the p -> t noise forces t into the class.
  const Clustering c = cluster_visemes(m, 1.0);
  EXPECT_EQ(c.classes.size(), 20u);
  EXPECT_EQ(c.merges.size(), 4u);
  // At 0.35 every singleton already qualifies (the worst, p, has 4/11 within): nothing merges.
  const Clustering loose = cluster_visemes(m, 0.35);
  EXPECT_EQ(loose.classes.size(), 24u);
  EXPECT_TRUE(loose.merges.empty());
}

}  // namespace
}  // namespace vl
