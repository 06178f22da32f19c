// The TextGrid reader against files Praat itself writes during the test (Debian `praat`,
// `praat --run script.praat`, headless): long, short and chronological text forms, with ASCII
// labels (Praat writes plain UTF-8/ASCII) and non-ASCII labels (Praat switches to UTF-16 with a
// byte-order mark; Praat 6.3 writes big-endian), a point tier between two interval tiers, and
// labels with double quotes (which Praat doubles). The UTF-16 files are then converted with
// iconv to the other byte order and to UTF-8 with and without a byte-order mark.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/synthesis/textgrid.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

struct Interval {
  double xmin_s, xmax_s;
  std::string text;
};
struct Point {
  double time_s;
  std::string mark;
};

// What the Praat script builds: tiers "words" (intervals), "marks" (points), "phones" (intervals).
std::vector<Interval> words(const std::string& word) { return {{0.0, 0.15, ""}, {0.15, 0.496, word}, {0.496, 0.646, ""}}; }
const std::vector<Point> kMarks = {{0.219, "burst \"t\""}, {0.4, "peak"}};
const std::vector<Interval> kPhones = {
    {0.0, 0.15, ""}, {0.15, 0.219, "S"}, {0.219, 0.259, "T"}, {0.259, 0.496, "UW1"}, {0.496, 0.646, "sil"}};
const std::string kAsciiWord = "say \"stew\"";
const std::string kUnicodeWord = "st\xC3\xA9w \xE6\x97\xA5\xE6\x9C\xAC \xF0\x9F\x98\x80 \"q\"";  // stéw 日本 😀 "q"

// A Praat string literal: quotes doubled.
std::string praat_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string interval_commands(int tier, const std::vector<Interval>& intervals) {
  std::string s;
  for (std::size_t i = 1; i < intervals.size(); ++i)
    s += "Insert boundary: " + std::to_string(tier) + ", " + std::to_string(intervals[i].xmin_s) + "\n";
  for (std::size_t i = 0; i < intervals.size(); ++i)
    if (!intervals[i].text.empty())
      s += "Set interval text: " + std::to_string(tier) + ", " + std::to_string(i + 1) + ", " +
           praat_string(intervals[i].text) + "\n";
  return s;
}

// Praat script writing <dir>/<form>_<name>.TextGrid in the three text forms.
std::string praat_script(const fs::path& dir, const std::string& name, const std::string& word) {
  std::string s = "Create TextGrid: 0, 0.646, \"words marks phones\", \"marks\"\n";
  s += interval_commands(1, words(word));
  for (const Point& p : kMarks) s += "Insert point: 2, " + std::to_string(p.time_s) + ", " + praat_string(p.mark) + "\n";
  s += interval_commands(3, kPhones);
  for (const auto& [command, form] : {std::pair{"Save as text file", "long"}, std::pair{"Save as short text file", "short"},
                                      std::pair{"Save as chronological text file", "chronological"}})
    s += std::string(command) + ": \"" + (dir / (std::string(form) + "_" + name + ".TextGrid")).string() + "\"\n";
  return s + "Remove\n";
}

int run(const std::string& command) { return std::system(command.c_str()); }

void expect_intervals(const TextGridTier& tier, const std::vector<Interval>& expected, const std::string& file) {
  ASSERT_EQ(tier.kind, TierKind::Interval) << file << " " << tier.name;
  ASSERT_EQ(tier.intervals.size(), expected.size()) << file << " " << tier.name;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_DOUBLE_EQ(tier.intervals[i].xmin_s, expected[i].xmin_s) << file << " " << tier.name << " " << i;
    EXPECT_DOUBLE_EQ(tier.intervals[i].xmax_s, expected[i].xmax_s) << file << " " << tier.name << " " << i;
    EXPECT_EQ(tier.intervals[i].text, expected[i].text) << file << " " << tier.name << " " << i;
    EXPECT_GT(tier.intervals[i].line, 0) << file;
  }
}

void expect_textgrid(const fs::path& file, const std::string& word) {
  SCOPED_TRACE(file.string());
  const TextGrid tg = TextGrid::read(file);
  EXPECT_DOUBLE_EQ(tg.xmin_s, 0.0);
  EXPECT_DOUBLE_EQ(tg.xmax_s, 0.646);
  ASSERT_EQ(tg.tiers.size(), 3u);
  EXPECT_EQ(tg.tiers[0].name, "words");
  EXPECT_EQ(tg.tiers[1].name, "marks");
  EXPECT_EQ(tg.tiers[2].name, "phones");
  expect_intervals(tg.tiers[0], words(word), file.string());
  ASSERT_EQ(tg.tiers[1].kind, TierKind::Point);
  ASSERT_EQ(tg.tiers[1].points.size(), kMarks.size());
  for (std::size_t i = 0; i < kMarks.size(); ++i) {
    EXPECT_DOUBLE_EQ(tg.tiers[1].points[i].time_s, kMarks[i].time_s);
    EXPECT_EQ(tg.tiers[1].points[i].mark, kMarks[i].mark);
  }
  expect_intervals(tg.tiers[2], kPhones, file.string());
  const Segments segs = read_segments(file);
  const std::vector<Phoneme> phonemes = {Phoneme::SIL, Phoneme::S, Phoneme::T, Phoneme::UW, Phoneme::SIL};
  ASSERT_EQ(segs.size(), phonemes.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    EXPECT_EQ(segs[i].phoneme, phonemes[i]) << i;
    EXPECT_DOUBLE_EQ(segs[i].start_s, kPhones[i].xmin_s);
    EXPECT_DOUBLE_EQ(segs[i].end_s, kPhones[i].xmax_s);
  }
}

class PraatTextGrids : public ::testing::Test {
 protected:
  void SetUp() override {
    if (run("command -v praat > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "the praat program is not installed (Debian package 'praat', listed in scripts/debian-packages.txt)";
    dir_ = fs::temp_directory_path() / ("vl_praat_textgrids_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path script = dir_ / "write.praat";
    std::ofstream(script) << praat_script(dir_, "ascii", kAsciiWord) << praat_script(dir_, "unicode", kUnicodeWord);
    ASSERT_EQ(run("praat --run '" + script.string() + "' > '" + (dir_ / "praat.log").string() + "' 2>&1"), 0)
        << read_file(dir_ / "praat.log");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path file(const std::string& form, const std::string& name) const { return dir_ / (form + "_" + name + ".TextGrid"); }

  fs::path dir_;
};

const char* const kForms[] = {"long", "short", "chronological"};

TEST_F(PraatTextGrids, AsciiLabelsInEveryTextForm) {
  for (const char* form : kForms) {
    const std::string bytes = read_file(file(form, "ascii"));
    EXPECT_NE(bytes.substr(0, 2), "\xFE\xFF") << form << ": Praat wrote UTF-16 for ASCII labels";
    const bool labelled = bytes.find("xmin =") != std::string::npos;
    EXPECT_EQ(labelled, std::string(form) == "long") << form << ": only the long form labels its values";
    expect_textgrid(file(form, "ascii"), kAsciiWord);
  }
}

TEST_F(PraatTextGrids, NonAsciiLabelsInUtf16AndConvertedEncodings) {
  for (const char* form : kForms) {
    const fs::path praat_file = file(form, "unicode");
    const std::string bytes = read_file(praat_file);
    ASSERT_TRUE(bytes.substr(0, 2) == "\xFE\xFF" || bytes.substr(0, 2) == "\xFF\xFE")
        << form << ": Praat did not write UTF-16 with a byte-order mark for a non-ASCII label";
    expect_textgrid(praat_file, kUnicodeWord);
    // iconv's "UTF-16" input follows the byte-order mark; its UTF-16BE/LE output has none, so
    // the mark is written first by hand (as Praat and Windows tools write it).
    const std::string in = "'" + praat_file.string() + "'";
    const std::vector<std::tuple<std::string, std::string, std::string>> conversions = {
        {"utf16be", "\\376\\377", "UTF-16BE"}, {"utf16le", "\\377\\376", "UTF-16LE"},
        {"utf8", "", "UTF-8"}, {"utf8bom", "\\357\\273\\277", "UTF-8"}};
    for (const auto& [name, bom, encoding] : conversions) {
      const fs::path out = file(form, name);
      ASSERT_EQ(run("{ printf '" + bom + "'; iconv -f UTF-16 -t " + encoding + " " + in + "; } > '" + out.string() + "'"), 0);
      expect_textgrid(out, kUnicodeWord);
    }
    EXPECT_EQ(read_file(file(form, "utf8bom")).substr(0, 3), "\xEF\xBB\xBF");
    const std::string le = read_file(file(form, "utf16le"));  // an ASCII first character: low byte first
    EXPECT_EQ(le.substr(0, 2), "\xFF\xFE");
    EXPECT_NE(le.at(2), '\0');
    EXPECT_EQ(le.at(3), '\0');
  }
}

}  // namespace
}  // namespace vl
