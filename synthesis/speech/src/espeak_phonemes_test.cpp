#include "visemelab/speech/espeak_phonemes.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace vl {
namespace {

std::string mapped(std::string_view mnemonic) {
  const auto p = espeak::to_arpabet(mnemonic);
  return p ? to_string(*p) : "<none>";
}

TEST(SpeechEspeakPhonemes, KnownRows) {
  EXPECT_EQ(mapped("u:"), "uw");
  EXPECT_EQ(mapped("tS"), "ch");
  EXPECT_EQ(mapped("dZ"), "jh");
  EXPECT_EQ(mapped("N"), "ng");
  EXPECT_EQ(mapped("T"), "th");
  EXPECT_EQ(mapped("D"), "dh");
  EXPECT_EQ(mapped("0"), "aa");
  EXPECT_EQ(mapped("A@"), "aa r");
  EXPECT_EQ(mapped("3:"), "er");
  EXPECT_EQ(mapped("@L"), "ah l");
  EXPECT_EQ(mapped("aI"), "ay");
  EXPECT_EQ(mapped(";"), "");
  EXPECT_EQ(mapped("_:"), "");
  EXPECT_EQ(mapped("not-a-phoneme"), "<none>");
}

TEST(SpeechEspeakPhonemes, TableHasOneRowPerMnemonic) {
  std::set<std::string_view> seen;
  for (auto m : espeak::mapped_mnemonics()) EXPECT_TRUE(seen.insert(m).second) << "duplicate row " << m;
  EXPECT_GE(seen.size(), 60u);
}

TEST(SpeechEspeakPhonemes, EveryArpabetPhonemeIsReachable) {
  std::set<Phoneme> reached;
  for (auto m : espeak::mapped_mnemonics()) {
    const auto row = espeak::to_arpabet(m);
    ASSERT_TRUE(row.has_value()) << m;
    reached.insert(row->begin(), row->end());
  }
  for (Phoneme p : all_phonemes())
    if (p != Phoneme::SIL) {
      EXPECT_TRUE(reached.count(p)) << arpabet(p) << " is produced by no row";
    }
  EXPECT_FALSE(reached.count(Phoneme::SIL));
}

}  // namespace
}  // namespace vl
