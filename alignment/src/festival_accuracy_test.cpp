// Accuracy of the aligner against a real, independent talker: Festival (kal_diphone voice)
// speaks list words at its normal rate and slowed and sped up (Duration_Stretch 0.8, 1.0, 1.3),
// saving each wave and its own segment times. The aligner, given only the wave and the word,
// must find Festival's boundaries: median error at most 20 ms, 90th percentile at most 40 ms,
// at every rate. Only words whose Festival phones equal the lexicon pronunciation after the
// phone mapping (alignment/testing: festival.hpp) are compared, boundary for boundary; the others are
// counted and printed. Skipped when festival or its voice is not installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "visemelab/alignment/testing/festival.hpp"
#include "visemelab/alignment/aligner.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/wordlists/word_list.hpp"

namespace vl::align {
namespace {

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(x);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (x - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Every third word of the test list (88 words) and the practice list (9): the whole span of
// initial consonants, at a cost the test suite can pay. VL_ALIGN_ALL_WORDS=1 takes all 291.
std::vector<std::string> test_words() {
  const std::string root = VISEMELAB_SOURCE_DIR;
  const std::vector<std::string> all =
      load_word_lists({root + "/wordlists/test_words.txt", root + "/wordlists/practice_words.txt"});
  if (std::getenv("VL_ALIGN_ALL_WORDS")) return all;
  std::vector<std::string> some;
  for (std::size_t i = 0; i < all.size(); i += 3) some.push_back(all[i]);
  return some;
}

TEST(FestivalAccuracy, BoundariesWithinBoundsAtThreeRates) {
  if (!testing::festival_available()) GTEST_SKIP() << "festival or festvox-kallpc16k not installed";
  const std::vector<std::string> words = test_words();
  vl::test::TempDir dir("festival");
  const Aligner aligner(Lexicon::bundled());
  for (const double stretch : {0.8, 1.0, 1.3}) {
    const auto spoken = testing::speak_with_festival(words, stretch, dir / ("stretch-" + std::to_string(stretch)));
    std::vector<AlignItem> items;
    for (const auto& s : spoken) items.push_back({s.word, read_recording(s.wav)});
    const std::vector<WordAlignment> aligned = aligner.align(items);
    std::vector<double> errors_ms;
    int compared = 0, skipped = 0, flagged = 0;
    std::string skipped_words;
    for (std::size_t i = 0; i < spoken.size(); ++i) {
      const Segments& truth = spoken[i].segments;
      std::vector<Phoneme> festival_phones;
      for (const Segment& s : truth)
        if (s.phoneme != Phoneme::SIL) festival_phones.push_back(s.phoneme);
      if (festival_phones != aligned[i].phonemes) {
        ++skipped;
        skipped_words += " " + words[i];
        continue;
      }
      ++compared;
      if (aligned[i].status != AlignStatus::Ok) ++flagged;
      // Boundaries: each phone's start, then the last phone's end (Festival's segments begin
      // with pau, ours with sil).
      std::vector<double> theirs, ours;
      for (std::size_t s = 1; s + 1 < truth.size(); ++s) theirs.push_back(truth[s].start_s);
      theirs.push_back(truth[truth.size() - 2].end_s);
      const Segments& got = aligned[i].segments;
      for (std::size_t s = 1; s + 1 < got.size(); ++s) ours.push_back(got[s].start_s);
      ours.push_back(got[got.size() - 2].end_s);
      ASSERT_EQ(theirs.size(), ours.size()) << words[i];
      for (std::size_t b = 0; b < ours.size(); ++b) errors_ms.push_back(1000.0 * std::abs(ours[b] - theirs[b]));
      if (std::getenv("VL_ALIGN_DUMP")) {
        std::printf("DUMP %.1f %s %.2f", stretch, words[i].c_str(), aligned[i].word_confidence);
        for (std::size_t b = 0; b < ours.size(); ++b)
          std::printf(" %s:%+.0f", b < festival_phones.size() ? std::string(arpabet(festival_phones[b])).c_str() : "end",
                      1000.0 * (ours[b] - theirs[b]));
        std::printf("\n");
      }
    }
    ASSERT_GE(compared, static_cast<int>(words.size()) * 3 / 4) << "too few words pronounced alike:" << skipped_words;
    const double median = percentile(errors_ms, 0.5), p90 = percentile(errors_ms, 0.9);
    std::printf("stretch %.1f: %d words compared (%zu boundaries), %d skipped (other pronunciation:%s), %d flagged; "
                "boundary error median %.1f ms, 90th percentile %.1f ms, max %.1f ms\n",
                stretch, compared, errors_ms.size(), skipped, skipped_words.c_str(), flagged, median, p90,
                percentile(errors_ms, 1.0));
    EXPECT_LE(median, 20.0) << "stretch " << stretch;
    EXPECT_LE(p90, 40.0) << "stretch " << stretch;
    // Correct recordings are seldom flagged: a cohort word close to a list word ("bat" for
    // "bad") can fit a stretch nearly as well (measured: 7-12 of 96).
    EXPECT_LE(flagged, compared * 15 / 100) << "stretch " << stretch << ": correct recordings flagged";

    // The wrong word: each recording aligned as the list word five places on (alphabetical, so
    // often the same initial consonant: a hard case). Most must be flagged low_confidence
    // (measured: 84-85 of 97).
    std::vector<AlignItem> wrong;
    for (std::size_t i = 0; i < spoken.size(); ++i)
      wrong.push_back({words[(i + 5) % words.size()], read_recording(spoken[i].wav)});
    int caught = 0;
    for (const WordAlignment& a : aligner.align(wrong)) {
      caught += a.status == AlignStatus::LowConfidence;
    }
    std::printf("stretch %.1f: the wrong word flagged for %d of %zu recordings\n", stretch, caught, wrong.size());
    EXPECT_GE(caught, static_cast<int>(wrong.size()) * 8 / 10) << "stretch " << stretch;
  }
}

}  // namespace
}  // namespace vl::align
