#include "visemelab/alignment/alignment_output.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::align {
namespace {

WordAlignment stew() {
  WordAlignment a;
  a.word = "stew";
  a.recording = "rec/stew.wav";
  const Phoneme s = *phoneme_from_arpabet("s"), t = *phoneme_from_arpabet("t"), uw = *phoneme_from_arpabet("uw");
  a.phonemes = {s, t, uw};
  a.segments = {{Phoneme::SIL, 0, 0.2}, {s, 0.2, 0.31}, {t, 0.31, 0.36}, {uw, 0.36, 0.55}, {Phoneme::SIL, 0.55, 0.75}};
  a.confidence = {0.9, 0.95, 0.5, 1.0, 0.9};
  a.word_confidence = 0.9;
  return a;
}

TEST(AlignmentOutput, CsvHasAConfidenceColumnAndReadsBackAsSegments) {
  const std::string csv = alignment_csv(stew());
  EXPECT_EQ(csv,
            "phoneme,start_s,end_s,confidence\nsil,0,0.2,0.900\ns,0.2,0.31,0.950\nt,0.31,0.36,0.500\n"
            "uw,0.36,0.55,1.000\nsil,0.55,0.75,0.900\n");
  const Segments back = parse_segments_csv(csv, "stew.csv");
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back[2].phoneme, *phoneme_from_arpabet("t"));
  EXPECT_DOUBLE_EQ(back[3].end_s, 0.55);
  EXPECT_THROW(parse_segments_csv("phoneme,start_s,end_s,confidence\nsil,0,0.2,1.5\n", "x.csv"), InputError);
}

TEST(AlignmentOutput, TextGridTiersReadBack) {
  vl::test::TempDir dir("align-out");
  const auto path = dir / "stew.TextGrid";
  write_textgrid(path, to_textgrid(stew()));
  const TextGrid tg = TextGrid::read(path);
  ASSERT_EQ(tg.tiers.size(), 4u);
  const TextGridTier* words = tg.find("words", TierKind::Interval);
  ASSERT_NE(words, nullptr);
  EXPECT_EQ(words->intervals[1].text, "stew");
  EXPECT_DOUBLE_EQ(words->intervals[1].xmin_s, 0.2);
  const TextGridTier* conf = tg.find("confidence", TierKind::Interval);
  ASSERT_NE(conf, nullptr);
  EXPECT_EQ(conf->intervals[2].text, "0.500");
  const TextGridTier* status = tg.find("alignment", TierKind::Point);
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->points[0].mark, "status=ok confidence=0.900");
  const Segments segs = read_segments(path);  // the phones tier
  ASSERT_EQ(segs.size(), 5u);
  EXPECT_EQ(segs[3].phoneme, *phoneme_from_arpabet("uw"));
}

TEST(AlignmentOutput, PraatReadsTheTextGrid) {
  if (std::system("command -v praat >/dev/null 2>&1") != 0) GTEST_SKIP() << "praat not installed";
  vl::test::TempDir dir("align-praat");
  write_textgrid(dir / "stew.TextGrid", to_textgrid(stew()));
  dir.write("read.praat",
            "tg = Read from file: \"" + (dir / "stew.TextGrid").string() + "\"\n"
            "n = Get number of tiers\nk = Get number of intervals: 2\nlab$ = Get label of interval: 2, 4\n"
            "t = Get end time of interval: 2, 4\np$ = Get label of point: 4, 1\n"
            "writeInfoLine: n, \" \", k, \" \", lab$, \" \", t, \" \", p$\n");
  const auto r = vl::test::run_command("praat --run '" + (dir / "read.praat").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "4 5 uw 0.55 status=ok confidence=0.900\n");
}

TEST(AlignmentOutput, SummaryHasOneRowPerWord) {
  vl::test::TempDir dir("align-sum");
  WordAlignment bad = stew();
  bad.word = "moon";
  bad.status = AlignStatus::LowConfidence;
  bad.word_confidence = 0.125;
  bad.problem = "low confidence 0.13";
  write_alignment_summary(dir / "alignment.csv", {stew(), bad}, {"stew.csv", "moon.csv"});
  std::ifstream in(dir / "alignment.csv");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "word,recording,segments,status,confidence,problem\nstew,rec/stew.wav,stew.csv,ok,0.900,\n"
            "moon,rec/stew.wav,moon.csv,low_confidence,0.125,low confidence 0.13\n");
}

}  // namespace
}  // namespace vl::align
