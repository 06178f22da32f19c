// `visemelab analyze` and `visemelab compare` as a user runs them: exit codes, the flags named
// in messages, the help text. What the reports contain is tested in analysis/ (run_analysis).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"  // analysis/src: the hand-computed trials
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/test/process.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

class AnalysisCli : public ::testing::Test {
 protected:
  test::TempDir dir{"analysis_cli"};
  fs::path lexicon = dir.write("lexicon.tsv", test::lexicon_text());
  fs::path map = dir.write("map.json", test::viseme_map_text());
  fs::path trials = dir.write("trials.csv", test::trials_csv(test::hand_case_rows()));
  std::string common = " --lexicon " + lexicon.string() + " --visemes " + map.string() + " --bootstrap 50 --seed 5 ";

  test::CommandResult analyze(const std::string& args) const {
    return test::run_command(std::string(VISEMELAB_CLI) + " analyze " + args);
  }
};

TEST_F(AnalysisCli, WritesTheReportAndPrintsItsPath) {
  const fs::path out = dir / "REPORT";
  const auto r = analyze(trials.string() + common + "-o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (out / "report.html").string() + "\n");
  EXPECT_NE(r.err.find("13 trials scored, 3 unscorable; reference natural, candidate synthetic"), std::string::npos)
      << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(out / "summary.json"))["reference"], "natural");
}

TEST_F(AnalysisCli, RefusedMixExitsTwoNamingTheFlag) {
  auto rows = test::hand_case_rows();
  rows.push_back({"P2", "pat", "synthetic", "pat", false, "bbbb"});
  const fs::path mixed = dir.write("mixed.csv", test::trials_csv(rows));
  const fs::path out = dir / "MIXED";
  auto r = analyze(mixed.string() + common + "-o " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--allow-mixed: is off and talker 'synthetic'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  r = analyze(mixed.string() + common + "--allow-mixed -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(AnalysisCli, BadInputExitsTwo) {
  const fs::path bad = dir.write("bad.csv", "participant,session,practice,word,response,parameter_set_sha256,simulated\n"
                                            "P1,1,0,pat,pat,,0\n");
  auto r = analyze(bad.string() + common + "-o " + (dir / "B").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing column(s): talker"), std::string::npos) << r.err;
  r = analyze(trials.string() + common + "--reference nobody -o " + (dir / "C").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--reference: talker 'nobody' has no test trials"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "C"));
}

TEST_F(AnalysisCli, HelpListsTheOptions) {
  const auto r = analyze("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--visemes", "--reference", "--bootstrap", "--seed", "--bootstrap-items", "--allow-mixed", "Example"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST_F(AnalysisCli, CompareTwoReports) {
  for (const char* name : {"a", "b"})
    ASSERT_EQ(analyze(trials.string() + common + "-o " + (dir / name / "REPORT").string()).exit_code, 0);
  const fs::path out = dir / "COMPARISON";
  const auto r = test::run_command(std::string(VISEMELAB_CLI) + " compare " + (dir / "a" / "REPORT").string() + " " +
                                   (dir / "b" / "REPORT").string() + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "comparison.html"));
  const auto missing = test::run_command(std::string(VISEMELAB_CLI) + " compare " + (dir / "nothing").string() +
                                         " -o " + (dir / "C2").string());
  EXPECT_EQ(missing.exit_code, 2);
}

}  // namespace
}  // namespace vl
