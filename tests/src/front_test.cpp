// The `visemelab` front (app/main.cpp): what it answers without a stage executable (help,
// version, unknown commands) and that every command it lists reaches its stage.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "visemelab/test/process.hpp"

namespace vl {
namespace {

using test::run_command;
const std::string kCli = VISEMELAB_CLI;

TEST(Front, UnknownCommandIsAnErrorNamingItAndTheClosestWithOrWithoutHelp) {
  for (const std::string args : {"nosuchcommand", "nosuchcommand --help", "--help nosuchcommand"}) {
    auto r = run_command(kCli + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("unknown command 'nosuchcommand'"), std::string::npos) << args << ": " << r.err;
    EXPECT_NE(r.err.find("the closest is '"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
  auto r = run_command(kCli + " trakcs --text stew -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'trakcs'; the closest is 'tracks'"), std::string::npos) << r.err;
  r = run_command(kCli + " phoneme stew");
  EXPECT_NE(r.err.find("the closest is 'phonemes'"), std::string::npos) << r.err;
  r = run_command(kCli + " --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << r.err;
}

TEST(Front, NoArgumentsPrintsTheGeneralHelp) {
  auto bare = run_command(kCli);
  auto help = run_command(kCli + " -h");
  EXPECT_EQ(bare.exit_code, 0);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(bare.out.find("Subcommands:"), std::string::npos) << bare.out;
  EXPECT_EQ(bare.out, help.out);
}

// Each listed command's summary is the one its stage registers (the table is generated from
// the command files): `visemelab <cmd> --help` opens with it. `--help <cmd>` forwards there too.
TEST(Front, ListedSummariesMatchTheStagesAndHelpForwards) {
  auto top = run_command(kCli + " --help");
  ASSERT_EQ(top.exit_code, 0);
  std::istringstream lines(top.out.substr(top.out.find("Subcommands:")));
  std::string line;
  std::getline(lines, line);
  int count = 0;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, std::regex(R"(  ([a-z][a-z-]*) +(.+))"))) break;
    auto sub = run_command(kCli + " " + m[1].str() + " --help");
    EXPECT_EQ(sub.out.substr(0, sub.out.find('\n')), m[2].str()) << m[1];
    EXPECT_EQ(run_command(kCli + " --help " + m[1].str()).out, sub.out) << m[1];
    ++count;
  }
  EXPECT_GE(count, 1);
}

// Exit codes and streams are the stage's own (execv, no wrapper process in between).
TEST(Front, StageExitCodeAndStreamsPassThrough) {
  auto r = run_command(kCli + " tracks --segments /nonexistent/x.csv -o /tmp/never.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("visemelab tracks: /nonexistent/x.csv"), std::string::npos) << r.err;
  r = run_command(kCli + " tracks --bogus -o /tmp/never.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vl
