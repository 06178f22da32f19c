#include "visemelab/common/phoneme.hpp"

#include <gtest/gtest.h>

namespace vl {

TEST(Phoneme, RoundTripsEveryName) {
  for (Phoneme p : all_phonemes()) {
    auto back = phoneme_from_arpabet(arpabet(p));
    ASSERT_TRUE(back.has_value()) << arpabet(p);
    EXPECT_EQ(*back, p);
  }
}

TEST(Phoneme, DropsStressAndCase) {
  EXPECT_EQ(phoneme_from_arpabet("UW1"), Phoneme::UW);
  EXPECT_EQ(phoneme_from_arpabet("Ah0"), Phoneme::AH);
  EXPECT_FALSE(phoneme_from_arpabet("xx").has_value());
  EXPECT_FALSE(phoneme_from_arpabet("").has_value());
  EXPECT_EQ(phoneme_from_arpabet("", true), Phoneme::SIL);
  EXPECT_EQ(phoneme_from_arpabet("sp", true), Phoneme::SIL);
}

TEST(Phoneme, CountsVowelsAndConsonants) {
  int vowels = 0, consonants = 0;
  for (Phoneme p : all_phonemes()) {
    vowels += is_vowel(p);
    consonants += is_consonant(p);
  }
  EXPECT_EQ(vowels, 15);
  EXPECT_EQ(consonants, 24);
  EXPECT_FALSE(is_consonant(Phoneme::SIL));
}

}  // namespace vl
