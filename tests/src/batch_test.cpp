// The batch forms: `tracks --words LIST -o DIR` and `phonemes --words LIST` give, word for word,
// what the one-word forms give, and a bad list is refused with its file and line and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "visemelab/test/process.hpp"
#include "visemelab/common/atomic_file.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;
using test::run_command;
const std::string kCli = VISEMELAB_CLI;

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// Every utterance starts from the same espeak-ng state (espeak_engine.cpp), so a batch writes
// byte for byte what one `tracks --text` per word writes.
TEST(Batch, TracksWordsWritesTheSameFilesAsTracksText) {
  const fs::path dir = test::fresh_dir("batch_tracks");
  write(dir / "list.txt", "# three words\nstew\n\nbat\nthought\n");
  auto r = run_command(kCli + " tracks --words " + (dir / "list.txt").string() + " --rate 1.5 -o " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 3 tracks files"), std::string::npos) << r.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), {}), 3);
  for (const std::string word : {"stew", "bat", "thought"}) {
    const fs::path single = dir / (word + "_single.csv");
    r = run_command(kCli + " tracks --text " + word + " --rate 1.5 -o " + single.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string batch_csv = read_file(dir / "out" / (word + ".csv"));
    EXPECT_EQ(batch_csv.rfind("time_s,jaw_rotation,", 0), 0u) << word;
    EXPECT_EQ(batch_csv, read_file(single)) << word;
  }
}

TEST(Batch, BadListNamesFileAndLineAndWritesNothing) {
  const fs::path dir = test::fresh_dir("batch_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"stew\nbat\nzorbly\n", ":3: 'zorbly' is not in the lexicon"},
      {"stew\nBat\n", ":2: word 'Bat' must be lower-case"},
      {"stew\nbat\nstew\n", ":3: duplicate word 'stew' (first on line 1)"},
      {"# nothing\n", ": no words"},
  };
  for (const auto& [list, expected] : cases) {
    write(dir / "list.txt", list);
    const std::string l = (dir / "list.txt").string();
    auto r = run_command(kCli + " tracks --words " + l + " -o " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << list;
    EXPECT_NE(r.err.find(l + expected), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << list;
    r = run_command(kCli + " phonemes --words " + l);
    EXPECT_EQ(r.exit_code, 2) << list;
    EXPECT_NE(r.err.find(l + expected), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << list;
  }
  auto r = run_command(kCli + " tracks --words " + (dir / "missing.txt").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.txt: cannot open file"), std::string::npos) << r.err;
  write(dir / "list.txt", "stew\n");
  write(dir / "a_file", "");
  r = run_command(kCli + " tracks --words " + (dir / "list.txt").string() + " -o " + (dir / "a_file").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a_file: with --words, -o names a directory"), std::string::npos) << r.err;
  r = run_command(kCli + " tracks --words " + (dir / "list.txt").string() + " --text stew -o " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2) << "--words and --text together";
}

// One line per word: word, phonemes, boundaries (first start, then each end), audio length and
// espeak-ng's transcription, agreeing with the one-word form's times.
TEST(Batch, PhonemesWordsPrintsOneLinePerWord) {
  const fs::path dir = test::fresh_dir("batch_phonemes");
  write(dir / "list.txt", "stew\nbat\n");
  auto r = run_command(kCli + " phonemes --words " + (dir / "list.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string stew, bat, extra;
  std::getline(lines, stew);
  std::getline(lines, bat);
  EXPECT_FALSE(std::getline(lines, extra)) << r.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_match(stew, m, std::regex(R"(stew\ts t uw\t(0\.150) (0\.\d{3}) (0\.\d{3}) (0\.\d{3})\t(0\.\d{3})\ts t u:)")))
      << stew;
  EXPECT_TRUE(std::regex_match(bat, std::regex(R"(bat\tb ae t\t0\.150( 0\.\d{3}){3}\t0\.\d{3}\t.+)"))) << bat;
  // The same times as `phonemes stew`.
  auto single = run_command(kCli + " phonemes stew");
  ASSERT_EQ(single.exit_code, 0);
  EXPECT_NE(single.out.find("  s    " + m[1].str() + " " + m[2].str() + "\n  t    " + m[2].str() + " " + m[3].str() +
                            "\n  uw   " + m[3].str() + " " + m[4].str() + "\n  audio " + m[5].str() + " s"),
            std::string::npos)
      << single.out << "\nvs\n" << stew;
}

}  // namespace
}  // namespace vl
