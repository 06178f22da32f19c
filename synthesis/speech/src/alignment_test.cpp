#include "visemelab/speech/alignment.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vl {
namespace {

using enum Phoneme;

// Contiguous timed phonemes from boundaries: phonemes[k] spans bounds[k]..bounds[k+1].
std::vector<TimedPhoneme> timed(const std::vector<Phoneme>& ph, const std::vector<double>& bounds) {
  std::vector<TimedPhoneme> out;
  for (std::size_t k = 0; k < ph.size(); ++k) out.push_back({ph[k], bounds[k], bounds[k + 1]});
  return out;
}

void expect_timing(const std::vector<TimedPhoneme>& got, const std::vector<Phoneme>& ph, const std::vector<double>& bounds) {
  ASSERT_EQ(got.size(), ph.size());
  for (std::size_t k = 0; k < ph.size(); ++k) {
    EXPECT_EQ(got[k].phoneme, ph[k]) << "at " << k;
    EXPECT_NEAR(got[k].start_s, bounds[k], 1e-12) << "start of " << arpabet(ph[k]);
    EXPECT_NEAR(got[k].end_s, bounds[k + 1], 1e-12) << "end of " << arpabet(ph[k]);
  }
}

TEST(SpeechAlignment, IdenticalSequencesKeepTheirTimes) {
  const auto src = timed({S, T, UW}, {0.01, 0.08, 0.12, 0.36});
  expect_timing(align_timing(src, {S, T, UW}), {S, T, UW}, {0.01, 0.08, 0.12, 0.36});
  EXPECT_EQ(alignment_cost({S, T, UW}, {S, T, UW}), 0.0);
}

TEST(SpeechAlignment, SubstitutionTakesThePartnersInterval) {
  // espeak "aI3" -> ay er where the lexicon has ay r ("striar").
  const auto src = timed({S, T, R, AY, ER}, {0.0, 0.1, 0.15, 0.2, 0.4, 0.5});
  expect_timing(align_timing(src, {S, T, R, AY, R}), {S, T, R, AY, R}, {0.0, 0.1, 0.15, 0.2, 0.4, 0.5});
  EXPECT_DOUBLE_EQ(alignment_cost({AY, ER}, {AY, R}), 0.5);
}

TEST(SpeechAlignment, InsertedPhonemeSharesItsNeighboursInterval) {
  // "strengths": espeak s t r E N T s, lexicon s t r eh ng k th s: k shares ng's 0.1 s 1:1.
  const auto src = timed({S, T, R, EH, NG, TH, S}, {0, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6});
  expect_timing(align_timing(src, {S, T, R, EH, NG, K, TH, S}), {S, T, R, EH, NG, K, TH, S},
                {0, 0.1, 0.15, 0.2, 0.3, 0.35, 0.4, 0.5, 0.6});
}

TEST(SpeechAlignment, InsertedVowelGetsTwiceAConsonantsShare) {
  // Target has an extra vowel after t: t's 0.3 s interval is shared t:ah = 1:2.
  const auto src = timed({T, N}, {0.0, 0.3, 0.4});
  expect_timing(align_timing(src, {T, AH, N}), {T, AH, N}, {0.0, 0.1, 0.3, 0.4});
}

TEST(SpeechAlignment, DeletedPhonemeGivesItsTimeToThePrevious) {
  // "oehme": espeak ow hh m, lexicon ow m.
  const auto src = timed({OW, HH, M}, {0.0, 0.2, 0.25, 0.4});
  expect_timing(align_timing(src, {OW, M}), {OW, M}, {0.0, 0.25, 0.4});
}

TEST(SpeechAlignment, LeadingDeletionGoesToTheFirstPhoneme) {
  const auto src = timed({HH, OW, M}, {0.0, 0.05, 0.25, 0.4});
  expect_timing(align_timing(src, {OW, M}), {OW, M}, {0.0, 0.25, 0.4});
}

TEST(SpeechAlignment, VowelMismatchIsASubstitutionNotAGap) {
  // "dog": espeak d aa g, lexicon d ao g.
  const auto src = timed({D, AA, G}, {0.0, 0.05, 0.3, 0.35});
  expect_timing(align_timing(src, {D, AO, G}), {D, AO, G}, {0.0, 0.05, 0.3, 0.35});
}

TEST(SpeechAlignment, ZeroLengthPhonemesGetPositiveTime) {
  const auto src = timed({S, T, UW}, {0.0, 0.1, 0.1, 0.4});
  const auto got = align_timing(src, {S, T, UW});
  ASSERT_EQ(got.size(), 3u);
  for (const auto& p : got) EXPECT_GT(p.duration_s(), 0.0) << arpabet(p.phoneme);
  EXPECT_DOUBLE_EQ(got.front().start_s, 0.0);
  EXPECT_DOUBLE_EQ(got.back().end_s, 0.4);
}

TEST(SpeechAlignment, CompletelyDifferentStringsStillCoverTheSpan) {
  const auto src = timed({B, AY, T}, {0.1, 0.2, 0.5, 0.6});
  const auto got = align_timing(src, {S, K, W, IY, Z});
  ASSERT_EQ(got.size(), 5u);
  EXPECT_DOUBLE_EQ(got.front().start_s, 0.1);
  EXPECT_DOUBLE_EQ(got.back().end_s, 0.6);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_GT(got[k].duration_s(), 0.0);
    if (k > 0) {
      EXPECT_DOUBLE_EQ(got[k].start_s, got[k - 1].end_s);
    }
  }
}

TEST(SpeechAlignment, CostsAreSymmetricAndOrdered) {
  EXPECT_EQ(substitution_cost(AA, AA), 0.0);
  EXPECT_EQ(substitution_cost(ER, R), substitution_cost(R, ER));
  EXPECT_LT(substitution_cost(ER, R), substitution_cost(IY, UW));
  EXPECT_LT(substitution_cost(IY, UW), substitution_cost(IY, W));
  EXPECT_LT(substitution_cost(IY, W), substitution_cost(IY, P));
}

TEST(SpeechAlignment, RejectsBadInput) {
  EXPECT_THROW(align_timing({}, {S}), std::invalid_argument);
  EXPECT_THROW(align_timing(timed({S}, {0, 1}), {}), std::invalid_argument);
  const std::vector<TimedPhoneme> gap{{S, 0.0, 0.1}, {T, 0.2, 0.3}};
  EXPECT_THROW(align_timing(gap, {S, T}), std::invalid_argument);
}

}  // namespace
}  // namespace vl
