// Runs the built `visemelab align` as a user would: one recording, a list against a recordings
// folder, TextGrid output, the flags on bad recordings, and refusals (exit 2, nothing written).
// The recordings are espeak-ng's own (`visemelab phonemes WORD --wav`), written by the CLI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "visemelab/synthesis/segments.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using vl::test::run_command;

const std::string kCli = VISEMELAB_CLI;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A recording of `word` in espeak-ng's voice at `path`.
void speak(const std::string& word, const fs::path& path) {
  fs::create_directories(path.parent_path());
  const auto r = run_command(kCli + " phonemes " + word + " --wav '" + path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// A 16 kHz mono 16-bit WAV of `seconds` of digital silence.
void silence(const fs::path& path, double seconds) {
  fs::create_directories(path.parent_path());
  const auto r = run_command("sox -n -r 16000 -b 16 -c 1 '" + path.string() + "' trim 0 " + std::to_string(seconds));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST(AlignCli, OneRecordingGivesSegmentsThatTracksReads) {
  vl::test::TempDir dir("align-cli");
  speak("moon", dir / "moon.wav");
  const auto r = run_command(kCli + " align --wav '" + (dir / "moon.wav").string() + "' --text moon -o '" +
                             (dir / "moon.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "aligned 1 recording\n");
  const std::string csv = slurp(dir / "moon.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "phoneme,start_s,end_s,confidence");
  const vl::Segments segs = vl::read_segments(dir / "moon.csv");
  ASSERT_EQ(segs.size(), 5u);
  EXPECT_EQ(vl::arpabet(segs[1].phoneme), "m");
  EXPECT_NEAR(segs[1].start_s, 0.15, 0.011);  // espeak's own voice: its own boundaries
  const auto t = run_command(kCli + " tracks --segments '" + (dir / "moon.csv").string() + "' -o '" +
                             (dir / "tracks.csv").string() + "'");
  EXPECT_EQ(t.exit_code, 0) << t.err;
}

TEST(AlignCli, AListAgainstARecordingsFolder) {
  vl::test::TempDir dir("align-cli");
  speak("moon", dir / "rec" / "moon.wav");
  speak("shoe", dir / "rec" / "shoe.wav");
  const auto list = dir.write("list.txt", "# two lists\nmoon\n");
  const auto list2 = dir.write("list2.txt", "shoe\nmoon\n");  // a word in both is aligned once
  const auto r = run_command(kCli + " align --words '" + list.string() + "' --words '" + list2.string() +
                             "' --recordings '" + (dir / "rec").string() +
                             "' --textgrid -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "aligned 2 recordings\n");
  EXPECT_EQ(vl::read_segments(dir / "out" / "shoe.TextGrid").size(), 4u);  // sil sh uw sil
  const std::string summary = slurp(dir / "out" / "alignment.csv");
  EXPECT_THAT(summary, HasSubstr("word,recording,segments,status,confidence,problem\nmoon,"));
  EXPECT_THAT(summary, HasSubstr("/rec/shoe.wav,shoe.TextGrid,ok,1.000,\n"));
}

TEST(AlignCli, AVideoInTheFolderGivesItsSound) {
  // The natural set's own form: DIR/<word>.mp4 (docs/formats.md §6), its sound taken by ffmpeg.
  vl::test::TempDir dir("align-cli");
  speak("moon", dir / "moon.wav");
  fs::create_directories(dir / "rec");
  const auto make = run_command("ffmpeg -v error -f lavfi -i color=black:s=64x48:r=25 -i '" + (dir / "moon.wav").string() +
                                "' -shortest -c:v libx264 -c:a aac '" + (dir / "rec" / "moon.mp4").string() + "'");
  ASSERT_EQ(make.exit_code, 0) << make.err;
  const auto list = dir.write("list.txt", "moon\n");
  const auto r = run_command(kCli + " align --words '" + list.string() + "' --recordings '" + (dir / "rec").string() +
                             "' -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(slurp(dir / "out" / "alignment.csv"), HasSubstr("/rec/moon.mp4,moon.csv,ok,"));
  const vl::Segments segs = vl::read_segments(dir / "out" / "moon.csv");
  ASSERT_EQ(segs.size(), 5u);
  EXPECT_NEAR(segs[1].start_s, 0.15, 0.04);  // AAC adds its priming delay of some ms
  // A file with a video extension that is not a video: named, exit 2.
  dir.write("rec2/moon.mov", "not a video");
  EXPECT_THAT(vl::test::exit_and_stderr(kCli + " align --words '" + list.string() + "' --recordings '" +
                                        (dir / "rec2").string() + "' -o '" + (dir / "out2").string() + "'"),
              HasSubstr("exit 2: visemelab align: " + (dir / "rec2" / "moon.mov").string() +
                        ": ffmpeg could not extract its sound"));
  EXPECT_FALSE(fs::exists(dir / "out2"));
}

TEST(AlignCli, BadRecordingsAreFlaggedNotSilentlyAligned) {
  vl::test::TempDir dir("align-cli");
  silence(dir / "rec" / "moon.wav", 1.0);  // silence
  speak("fish", dir / "rec" / "shoe.wav");  // the wrong word
  const auto list = dir.write("list.txt", "moon\nshoe\n");
  const auto r = run_command(kCli + " align --words '" + list.string() + "' --recordings '" + (dir / "rec").string() +
                             "' -o '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: " + (dir / "rec" / "moon.wav").string() + ": 'moon' silent: the loudest 10 ms"));
  EXPECT_THAT(r.err, HasSubstr("'shoe' low confidence"));
  EXPECT_THAT(r.err, HasSubstr("aligned 2 recordings, 2 flagged"));
  EXPECT_THAT(slurp(dir / "out" / "moon.csv"), HasSubstr("\nm,"));
  EXPECT_THAT(slurp(dir / "out" / "moon.csv"), HasSubstr(",0.000\n"));
  EXPECT_THAT(slurp(dir / "out" / "alignment.csv"), HasSubstr(",moon.csv,silent,0.000,silent: "));
  EXPECT_THAT(slurp(dir / "out" / "alignment.csv"), HasSubstr(",shoe.csv,low_confidence,"));
}

TEST(AlignCli, ARecordingFarShorterThanTheWordIsFlagged) {
  vl::test::TempDir dir("align-cli");
  speak("moon", dir / "moon.wav");
  // 0.1 s of the recording: the start of /m/ (0.15-0.25 s), with silence around it.
  ASSERT_EQ(run_command("sox '" + (dir / "moon.wav").string() + "' '" + (dir / "short.wav").string() +
                        "' trim 0.15 0.1 pad 0.15 0.15").exit_code, 0);
  const auto r = run_command(kCli + " align --wav '" + (dir / "short.wav").string() + "' --text moon --textgrid -o '" +
                             (dir / "short.TextGrid").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("'moon' too short: 0.12 s of speech"));
  EXPECT_THAT(slurp(dir / "short.TextGrid"), HasSubstr("mark = \"status=too_short confidence=0.000\""));
}

TEST(AlignCli, RefusalsNameTheProblemAndWriteNothing) {
  vl::test::TempDir dir("align-cli");
  speak("moon", dir / "rec" / "moon.wav");
  const std::string out = (dir / "out").string();
  auto align = [&](const std::string& args) { return vl::test::exit_and_stderr(kCli + " align " + args); };

  const auto unknown = dir.write("unknown.txt", "moon\nzorbly\n");
  EXPECT_THAT(align("--words '" + unknown.string() + "' --recordings '" + (dir / "rec").string() + "' -o '" + out + "'"),
              HasSubstr("exit 2: visemelab align: " + unknown.string() + ":2: 'zorbly' is not in the lexicon"));

  const auto missing = dir.write("missing.txt", "moon\nshoe\n");
  EXPECT_EQ(align("--words '" + missing.string() + "' --recordings '" + (dir / "rec").string() + "' -o '" + out + "'"),
            "exit 2: visemelab align: " + missing.string() + ":2: no recording of 'shoe': " +
                (dir / "rec" / "shoe.wav").string() +
                " does not exist, nor a video of it (.mp4, .mov, ...)\n");

  // A WAV whose header says 0 channels.
  std::string bytes = slurp(dir / "rec" / "moon.wav");
  bytes[22] = 0;
  bytes[23] = 0;
  const auto broken = dir.write("rec2/moon.wav", bytes);
  const auto one = dir.write("one.txt", "moon\n");
  EXPECT_EQ(align("--words '" + one.string() + "' --recordings '" + (dir / "rec2").string() + "' -o '" + out + "'"),
            "exit 2: visemelab align: " + broken.string() + ": fmt chunk: channels is 0\n");
  const auto text = dir.write("notwav.wav", "hello");
  EXPECT_EQ(align("--wav '" + text.string() + "' --text moon -o '" + out + ".csv'"),
            "exit 2: visemelab align: " + text.string() + ": RIFF header: the file is 5 bytes, shorter than the "
            "12-byte RIFF header\n");
  EXPECT_EQ(align("--wav '" + (dir / "none.wav").string() + "' --text moon -o '" + out + ".csv'"),
            "exit 2: visemelab align: --wav: " + (dir / "none.wav").string() + " does not exist\n");
  EXPECT_THAT(align("--wav '" + (dir / "rec" / "moon.wav").string() + "' --text zorbly -o '" + out + ".csv'"),
              HasSubstr("exit 2: visemelab align: --text: 'zorbly' is not in the lexicon"));
  EXPECT_THAT(align("--wav '" + (dir / "rec" / "moon.wav").string() + "' --text moon --min-confidence 2 -o '" + out +
                    ".csv'"),
              HasSubstr("exit 2: visemelab align: --min-confidence: must be in [0, 1]"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
}

}  // namespace
