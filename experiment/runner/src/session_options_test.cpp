// The runner's presentation settings are checked before anything runs: a bad value names its
// option, and the CLI refuses it with exit code 2 before opening a window or touching the store.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <limits>

#include "visemelab/common/error.hpp"
#include "visemelab/runner/session.hpp"

namespace vl::runner {
namespace {

std::string refusal(const SessionOptions& o) {
  try {
    validate(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(RunnerSessionOptions, OutOfRangeSettingsAreRefusedNamingTheOption) {
  const SessionOptions good;
  EXPECT_EQ(refusal(good), "accepted");
  SessionOptions o = good;
  o.ready_cue_s = -0.5;
  EXPECT_NE(refusal(o).find("--ready-cue-s"), std::string::npos) << refusal(o);
  o = good;
  o.inter_trial_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(o).find("--inter-trial-s"), std::string::npos) << refusal(o);
  o = good;
  o.inter_trial_s = 600;  // milliseconds typed for seconds
  EXPECT_NE(refusal(o).find("--inter-trial-s: 600"), std::string::npos) << refusal(o);
  o = good;
  o.closing_timeout_s = -1;
  EXPECT_NE(refusal(o).find("--closing-timeout-s"), std::string::npos) << refusal(o);
  o = good;
  o.window.width_px = 100;
  EXPECT_NE(refusal(o).find("--window: 100x720 is out of range"), std::string::npos) << refusal(o);
  o.window.fullscreen = true;  // the window size is not used full screen
  EXPECT_EQ(refusal(o), "accepted");
  o = good;
  o.window.monitor = -1;
  EXPECT_NE(refusal(o).find("--monitor"), std::string::npos) << refusal(o);
  o = good;
  o.ready_cue_s = 0;
  o.inter_trial_s = 60;
  EXPECT_EQ(refusal(o), "accepted");
}

TEST(RunnerSessionOptions, CliRefusesBeforeAnythingRuns) {
  const std::filesystem::path store = std::filesystem::temp_directory_path() / "vl-options-test.sqlite";
  std::filesystem::remove(store);
  const std::string cmd = std::string(VISEMELAB_CLI) +
                          " run --plan /nonexistent --participant P01 --session 1 --stimuli /nonexistent --store " +
                          store.string() + " --ready-cue-s -1 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  EXPECT_FALSE(std::filesystem::exists(store));
}

}  // namespace
}  // namespace vl::runner
