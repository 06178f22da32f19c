#include "visemelab/alignment/aligner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/speech/speech.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl::align {
namespace {

using ::testing::HasSubstr;

// espeak-ng's own rendering of a word as a "recording", with `lead_s` more silence before it
// and `gain` applied.
Recording spoken(const std::string& word, double lead_s = 0.0, float gain = 1.0f) {
  const Speech s = synthesize_word(word, &Lexicon::bundled());
  Recording r;
  r.source = word + ".wav";
  r.sample_rate_hz = s.sample_rate_hz;
  r.samples.assign(static_cast<std::size_t>(lead_s * s.sample_rate_hz), 0.0f);
  for (std::int16_t x : s.samples) r.samples.push_back(gain * static_cast<float>(x) / 32768.0f);
  return r;
}

const Aligner& aligner() {
  static const Aligner a(Lexicon::bundled());
  return a;
}

TEST(Aligner, FindsEspeaksOwnBoundariesInItsOwnVoice) {
  // "fish": no stop inside and no sonorant before the vowel, so the reference keeps espeak-ng's
  // own boundaries (aligner.hpp).
  const double lead_s = 0.3;
  const Speech truth = synthesize_word("fish", &Lexicon::bundled());
  const WordAlignment a = aligner().align("fish", spoken("fish", lead_s, 0.5f));
  EXPECT_EQ(a.status, AlignStatus::Ok) << a.problem;
  ASSERT_EQ(a.segments.size(), 5u);  // sil f ih sh sil
  EXPECT_EQ(to_string(a.phonemes), "f ih sh");
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_NEAR(a.segments[p + 1].start_s, truth.phonemes[p].start_s + lead_s, 0.011) << p;
    EXPECT_NEAR(a.segments[p + 1].end_s, truth.phonemes[p].end_s + lead_s, 0.011) << p;
  }
  EXPECT_DOUBLE_EQ(a.segments.front().start_s, 0.0);
  EXPECT_NEAR(a.segments.back().end_s, truth.audio_duration_s() + lead_s, 1e-6);
  EXPECT_DOUBLE_EQ(a.word_confidence, 1.0);
  ASSERT_EQ(a.confidence.size(), 5u);
}

TEST(Aligner, ABatchOnTwoThreadsEqualsOneWordAtATime) {
  std::vector<AlignItem> items;
  for (const char* w : {"fish", "moon", "thick", "stew"}) items.push_back({w, spoken(w, 0.1)});
  const std::vector<WordAlignment> batch = aligner().align(items);  // workers = 2
  ASSERT_EQ(batch.size(), items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    const WordAlignment one = aligner().align(items[i].word, items[i].recording);
    ASSERT_EQ(batch[i].segments.size(), one.segments.size()) << items[i].word;
    for (std::size_t s = 0; s < one.segments.size(); ++s) {
      EXPECT_EQ(batch[i].segments[s].start_s, one.segments[s].start_s) << items[i].word;
      EXPECT_EQ(batch[i].confidence[s], one.confidence[s]) << items[i].word;
    }
    EXPECT_EQ(batch[i].status, AlignStatus::Ok) << items[i].word << ": " << batch[i].problem;
  }
}

TEST(Aligner, SilenceIsFlaggedWithConfidenceZero) {
  Recording r;
  r.source = "quiet.wav";
  r.sample_rate_hz = 16000;
  r.samples.assign(16000, 1e-5f);
  const WordAlignment a = aligner().align("moon", r);
  EXPECT_EQ(a.status, AlignStatus::Silent);
  EXPECT_THAT(a.problem, HasSubstr("silent: the loudest 10 ms is -100.00 dBFS"));
  EXPECT_EQ(a.word_confidence, 0.0);
  for (double c : a.confidence) EXPECT_EQ(c, 0.0);
  EXPECT_EQ(a.segments.size(), 5u);  // still a valid segmentation of the file
}

TEST(Aligner, ARecordingFarShorterThanTheWordIsFlagged) {
  // The first 60 ms of "strengths" (its /s/ alone) with silence around it.
  Recording r = spoken("strengths");
  const std::size_t from = static_cast<std::size_t>(0.15 * r.sample_rate_hz);
  const std::size_t keep = static_cast<std::size_t>(0.06 * r.sample_rate_hz);
  std::vector<float> part(from, 0.0f);
  part.insert(part.end(), r.samples.begin() + static_cast<std::ptrdiff_t>(from),
              r.samples.begin() + static_cast<std::ptrdiff_t>(from + keep));
  part.resize(part.size() + from, 0.0f);
  r.samples = part;
  const WordAlignment a = aligner().align("strengths", r);
  EXPECT_EQ(a.status, AlignStatus::TooShort);
  EXPECT_THAT(a.problem, HasSubstr("too short: 0.07 s of speech for 'strengths', whose phonemes take 0.63 s"));
  EXPECT_EQ(a.word_confidence, 0.0);
}

TEST(Aligner, TheWrongWordIsFlagged) {
  const WordAlignment a = aligner().align("fish", spoken("moon"));  // "fish" is in the cohort: left out
  EXPECT_EQ(a.status, AlignStatus::LowConfidence);
  EXPECT_LT(a.word_confidence, 0.4);
  EXPECT_THAT(a.problem, HasSubstr("another word fits the recording about as well as 'fish' or better"));
}

TEST(Aligner, WordsOutsideTheLexiconAreRefused) {
  EXPECT_THAT(vl::test::error_of([] { aligner().align("zorbly", spoken("moon")); }),
              HasSubstr("zorbly: not in the lexicon"));
}

TEST(Aligner, OptionsNameTheirField) {
  AlignOptions o;
  o.min_confidence = 2;
  EXPECT_EQ(vl::test::option_error([&] { o.validate(); }), "min_confidence: must be in [0, 1]");
}

}  // namespace
}  // namespace vl::align
