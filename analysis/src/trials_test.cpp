#include "visemelab/analysis/trials.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "visemelab/common/error.hpp"

namespace vl {
namespace {

using test::Row;

TEST(analysis_Trials, ReadsTheTidyExport) {
  test::TempDir dir;
  auto path = dir.write("t.csv", test::trials_csv(test::hand_case_rows()));
  TrialLog log = load_trials({path});
  ASSERT_EQ(log.trials.size(), 17u);
  EXPECT_TRUE(log.trials[0].practice);
  EXPECT_EQ(log.trials[1].response, "bat");
  EXPECT_EQ(log.trials[1].line, 3);
  EXPECT_EQ(log.trials[11].parameter_set_sha256, "aaaa");
  ASSERT_EQ(log.inputs.size(), 1u);
  EXPECT_EQ(log.inputs[0].sha256.size(), 64u);
}

TEST(analysis_Trials, MissingColumnIsNamed) {
  test::TempDir dir;
  auto path = dir.write("t.csv", "participant,session,practice,word,response,simulated\nP1,1,0,pat,pat,0\n");
  try {
    load_trials({path});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("talker"), std::string::npos) << msg;
    EXPECT_NE(msg.find("parameter_set_sha256"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("participant"), std::string::npos) << msg;
  }
}

TEST(analysis_Trials, BadFlagNamesLineAndColumn) {
  test::TempDir dir;
  std::string csv = test::trials_csv({Row{"P1", "pat", "natural", "pat"}});
  csv.replace(csv.rfind(",0\n"), 3, ",yes\n");
  auto path = dir.write("t.csv", csv);
  try {
    load_trials({path});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:2: column 'simulated'"), std::string::npos) << e.what();
  }
}

TEST(analysis_Trials, RefusesTwoParameterSetsForOneTalker) {
  test::TempDir dir;
  auto a = dir.write("a.csv", test::trials_csv({Row{"P1", "pat", "synthetic", "pat", false, "1111"}}));
  auto b = dir.write("b.csv", test::trials_csv({Row{"P2", "pat", "synthetic", "pat", false, "2222"}}));
  TrialLog log = load_trials({a, b});
  try {
    check_poolable(log, false);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("talker 'synthetic'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1111"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2222"), std::string::npos) << msg;
    EXPECT_NE(msg.find("a.csv:2"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("--"), std::string::npos) << msg;  // the library names no command-line flag
    EXPECT_EQ(dynamic_cast<const OptionError&>(e).field(), "allow_mixed");
  }
  EXPECT_NO_THROW(check_poolable(log, true));
}

TEST(analysis_Trials, RefusesSimulatedMixedWithReal) {
  test::TempDir dir;
  Row sim{"P1", "pat", "natural", "pat"};
  sim.simulated = true;
  auto path = dir.write("t.csv", test::trials_csv({Row{"P2", "pat", "natural", "pat"}, sim}));
  TrialLog log = load_trials({path});
  EXPECT_THROW(check_poolable(log, false), InputError);
  EXPECT_NO_THROW(check_poolable(log, true));
}

}  // namespace
}  // namespace vl
