// End-to-end checks of the CLI contract: version, help with examples, tracks output and the
// bad-input rule (message naming file and line, exit 2, no partial output).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/synthesis/head_parameters.hpp"
#include "visemelab/synthesis/tracks.hpp"

namespace vl {
namespace {

using test::run_command;
const std::string kCli = VISEMELAB_CLI;

TEST(Cli, VersionNamesTheCommit) {
  auto r = run_command(kCli + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(visemelab \d+\.\d+\.\d+\+\S+ \(commit [0-9a-f]{40}|unknown\))")))
      << r.out;
}

TEST(Cli, EverySubcommandHasHelpWithAnExample) {
  auto top = run_command(kCli + " --help");
  ASSERT_EQ(top.exit_code, 0);
  // Subcommand names are listed under "Subcommands:" as indented first words.
  auto pos = top.out.find("Subcommands:");
  ASSERT_NE(pos, std::string::npos) << top.out;
  std::istringstream lines(top.out.substr(pos));
  std::string line;
  std::getline(lines, line);
  int count = 0;
  while (std::getline(lines, line) && !line.empty()) {  // the list ends at the blank line before "Examples:"
    std::smatch m;
    if (!std::regex_search(line, m, std::regex(R"(^\s+([a-z][a-z-]*)\s)"))) continue;
    auto sub = run_command(kCli + " " + m[1].str() + " --help");
    EXPECT_EQ(sub.exit_code, 0) << m[1];
    EXPECT_NE(sub.out.find("Example"), std::string::npos) << m[1] << " --help has no example";
    ++count;
  }
  EXPECT_GE(count, 1);
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Cli, TracksFromSegmentsFile) {
  auto dir = test::fresh_dir("tracks");
  write(dir + "/stew.csv", "phoneme,start_s,end_s\nsil,0,0.15\ns,0.15,0.26\nt,0.26,0.32\nuw,0.32,0.55\nsil,0.55,0.7\n");
  auto r = run_command(kCli + " tracks --segments " + dir + "/stew.csv -o " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Tracks t = read_tracks_csv(dir + "/t.csv");
  EXPECT_EQ(t.frames(), 71u);  // 0 .. 0.70 s at 100 fps inclusive
  EXPECT_EQ(t.names.front(), "jaw_rotation");
  EXPECT_EQ(t.columns(), kHeadParameters.size());  // the bundled baseline lists every head parameter
  // At least 9 significant digits in printed values.
  std::ifstream in(dir + "/t.csv");
  std::string header, row;
  std::getline(in, header);
  for (int i = 0; i < 30; ++i) std::getline(in, row);
  auto first_value = row.substr(row.find(',') + 1, row.find(',', row.find(',') + 1) - row.find(',') - 1);
  int digits = 0;
  for (char c : first_value) digits += std::isdigit(static_cast<unsigned char>(c)) != 0;
  EXPECT_GE(digits, 9) << first_value;
  // --rate 2 halves the duration.
  r = run_command(kCli + " tracks --segments " + dir + "/stew.csv --rate 2 --fps 100 -o " + dir + "/fast.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_tracks_csv(dir + "/fast.csv").frames(), 36u);
  // The library names its field (rate, fps); the command maps it back to the flag typed.
  for (const auto& [flag, value] : {std::pair{"--rate", "0"}, std::pair{"--fps", "-5"}}) {
    r = run_command(kCli + " tracks --segments " + dir + "/stew.csv " + flag + " " + value + " -o " + dir + "/bad.csv");
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + ": must be a finite number > 0"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad.csv"));
  }
}

TEST(Cli, BadSegmentsGiveFileLineExit2AndNoOutput) {
  auto dir = test::fresh_dir("tracks_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"phoneme,start_s,end_s\nsil,0,0.15\nqq,0.15,0.26\n", ":3: unknown phoneme 'qq'"},
      {"phoneme,start_s,end_s\nsil,0,0.15\ns,0.1,0.26\n", ":3: segment overlaps"},
      {"phoneme,start_s,end_s\nsil,0,0.15\ns,0.15,0.15\n", ":3: segment 's' has zero or negative length"},
      {"phoneme,start_s,end_s\nsil,0.2,0.15\n", ":2: segment 'sil' has zero"},
      {"phoneme,start_s\nsil,0\n", ":1: header must be"},
  };
  for (const auto& [csv, expected] : cases) {
    write(dir + "/bad.csv", csv);
    auto r = run_command(kCli + " tracks --segments " + dir + "/bad.csv -o " + dir + "/out.csv");
    EXPECT_EQ(r.exit_code, 2) << csv;
    EXPECT_NE(r.err.find(dir + "/bad.csv" + expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.csv"));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "partial file left behind";
  }
  write(dir + "/bad.json", "{\"format\": \"visemelab.parameter-set.v1\", \"name\": \"x\", \"parameters\": {}}");
  write(dir + "/ok.csv", "phoneme,start_s,end_s\nsil,0,0.15\n");
  auto r = run_command(kCli + " tracks --segments " + dir + "/ok.csv --params " + dir + "/bad.json -o " + dir + "/out.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: parameters: must list at least one parameter"), std::string::npos) << r.err;

  // A bundled set by name equals the set by path; an unknown bare name is a missing file.
  const std::string set_dir = std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets";
  r = run_command("cd " + dir + " && " + kCli + " tracks --text stew --params revised -o by_name.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("set revised"), std::string::npos) << r.err;
  r = run_command(kCli + " tracks --text stew --params " + set_dir + "/revised.json -o " + dir + "/by_path.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir + "/by_name.csv"), read_file(dir + "/by_path.csv"));
  r = run_command("cd " + dir + " && " + kCli + " tracks --text stew --params revisd -o x.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("revisd: cannot open file"), std::string::npos) << r.err;
}

// Praat's short text form (what "Save as short text file" writes), read by `tracks`; broken
// copies are refused naming the file and line, exit 2, nothing written.
TEST(Cli, TextGridsAreReadAndBadOnesNamed) {
  auto dir = test::fresh_dir("tracks_textgrid");
  const std::string good =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n0.7\n<exists>\n1\n\"IntervalTier\"\n\"phones\"\n"
      "0\n0.7\n3\n0\n0.15\n\"\"\n0.15\n0.55\n\"UW1\"\n0.55\n0.7\n\"\"\n";
  write(dir + "/stew.TextGrid", good);
  auto r = run_command(kCli + " tracks --segments " + dir + "/stew.TextGrid -o " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_tracks_csv(dir + "/t.csv").frames(), 71u);
  std::filesystem::remove(dir + "/t.csv");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string(good).replace(good.find("0.55\n\"UW1"), 4, "0.55s"), ":17: xmax of interval 2 of tier 1 'phones': '0.55s' is not a finite number"},
      {std::string(good).replace(good.find("\"UW1\""), 5, "\"QQ\""), ":16: unknown phoneme label 'QQ' in tier 'phones'"},
      {good.substr(0, good.find("0.55\n0.7")), ":18: the file ends where xmin of interval 3 of tier 1 'phones' (a number) was expected"},
      {"phoneme,start_s,end_s\n", ":1: not a Praat TextGrid text file"},
  };
  for (const auto& [text, expected] : cases) {
    write(dir + "/bad.TextGrid", text);
    r = run_command(kCli + " tracks --segments " + dir + "/bad.TextGrid -o " + dir + "/out.csv");
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_NE(r.err.find(dir + "/bad.TextGrid" + expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.csv"));
  }
  // A parameter set in the wrong unit for the head is refused naming the field.
  std::string set = read_file(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  set.replace(set.find("\"deg\""), 5, "\"rad\"");
  write(dir + "/rad.json", set);
  r = run_command(kCli + " tracks --segments " + dir + "/stew.TextGrid --params " + dir + "/rad.json -o " + dir + "/out.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rad.json: parameters.jaw_rotation.unit: \"rad\" but the head expects \"deg\""), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.csv"));
}

}  // namespace
}  // namespace vl
