// A view comparison experiment end to end (docs/formats.md §14, "The views inside the mouth"):
// the speech tutor's views are stimuli like any other talker's. `visemelab stimuli` renders the
// same parameter set twice, in the front view ("front") and in the mid-sagittal side cut
// ("sidecut"); `plan` counterbalances the two as talkers; the real runner, in a window under
// Xvfb with xdotool typing as a participant would, plays them (its preflight checks every clip's
// SHA-256 against the manifests); `export` and `analyze` score them per talker. Screenshots
// mid-clip show the face for "front" and no skin for "sidecut".
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/experiment/plan.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/test/desktop.hpp"
#include "visemelab/test/process.hpp"

namespace vl::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCli = VISEMELAB_CLI;
const fs::path kSource = VISEMELAB_SOURCE_DIR;

void write_words(const fs::path& p, const std::vector<std::string>& words) {
  std::ofstream out(p);
  for (const auto& w : words) out << w << "\n";
}

void run_ok(const std::string& command) {
  const CommandResult r = run_command(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
}

/// Share of pixels of skin colour (the default appearance's, lit: red well above green above
/// blue, bright) in the middle third of a screenshot, where the runner shows the clip.
double skin_share(const fs::path& png) {
  const render::Image img = render::read_png(png);
  int n = 0, skin = 0;
  for (int y = img.height_px / 3; y < 2 * img.height_px / 3; ++y)
    for (int x = img.width_px / 3; x < 2 * img.width_px / 3; ++x, ++n) {
      const std::uint8_t* p = img.pixel(x, y);
      skin += p[0] > 150 && p[0] > p[1] + 25 && p[1] > p[2] + 5 && p[2] > 60;
    }
  return n ? double(skin) / n : 0.0;
}

TEST(ViewComparison, TwoViewsRunAsTwoTalkersThroughPlanRunnerAndAnalysis) {
  const fs::path dir = fresh_dir("view_comparison");
  const std::vector<std::string> test_words = {"bin", "fan", "sue", "tie"}, practice = {"pea", "go"};
  write_words(dir / "test.txt", test_words);
  write_words(dir / "practice.txt", practice);
  const std::string params = (kSource / "data/parameter_sets/baseline.json").string();
  const std::string lists = " --words " + (dir / "test.txt").string() + " --words " + (dir / "practice.txt").string();
  run_ok(kCli + " stimuli" + lists + " --talker front=synthetic:" + params + " --size 320x240 --fps 15 -o " +
         (dir / "stim_front").string() + " 2>/dev/null");
  run_ok(kCli + " stimuli" + lists + " --talker sidecut=synthetic:" + params +
         " --view side-cut --size 320x240 --fps 15 -o " + (dir / "stim_sidecut").string() + " 2>/dev/null");
  const json cut = json::parse(read_file(dir / "stim_sidecut/bin/clip.json"));
  EXPECT_EQ(cut["view"], "side-cut");
  EXPECT_EQ(cut["lips"], true);
  run_ok(kCli + " plan --words " + (dir / "test.txt").string() + " --practice " + (dir / "practice.txt").string() +
         " --talkers front,sidecut --participants 2 --sessions 2 --practice-per-session 1 --seed 7 -o " +
         (dir / "PLAN").string() + " 2>/dev/null");
  const Plan plan = Plan::load(dir / "PLAN");
  const std::vector<PlanTrial> trials = plan.session_trials("P01", 1);
  ASSERT_EQ(trials.size(), 5u);

  VirtualDisplay display;
  JackDummy jack(dir);
  Env env = jack.env();
  env["DISPLAY"] = display.name();
  const fs::path store = dir / "P01.sqlite";
  Process runner({kCli, "run", "--plan", (dir / "PLAN").string(), "--participant", "P01", "--session", "1", "--stimuli",
                  (dir / "stim_front").string() + "," + (dir / "stim_sidecut").string(), "--store", store.string(),
                  "--window", "1280x720", "--events", "-", "--ready-cue-s", "0.3", "--inter-trial-s", "0.2",
                  "--closing-timeout-s", "20", "--audio-device", "jack"},
                 env, /*capture_stdout=*/true, dir / "runner.stderr");
  EventFollower ev(runner);
  ev.wait_for("runner_start", 60);
  Typist kb(display.name(), "visemelab run P01 session 1");
  ev.wait_for("instructions_shown");
  kb.key("space");
  std::map<std::string, fs::path> shot;  // talker -> a screenshot mid-clip
  for (const PlanTrial& t : trials) {
    ev.wait_for("presentation_start", 30, [&](const json& j) { return j["trial_index"] == t.trial_index; });
    if (!shot.count(t.talker)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      shot[t.talker] = dir / ("during-" + t.talker + ".png");
      screenshot(display.name(), kb.window_id(), shot[t.talker]);
    }
    ev.wait_for("response_prompt", 30, [&](const json& j) { return j["trial_index"] == t.trial_index; });
    kb.type(t.word);  // every answer right
    kb.key("Return");
    ev.wait_for("response_accepted", 30, [&](const json& j) { return j["trial_index"] == t.trial_index; });
  }
  ev.wait_for("session_end", 60);
  ev.wait_for("closing_shown");
  kb.key("Return");
  ASSERT_EQ(runner.wait(30), 0);

  ASSERT_TRUE(shot.count("front") && shot.count("sidecut")) << "both talkers were shown in session 1";
  const double front = skin_share(shot["front"]), side_cut = skin_share(shot["sidecut"]);
  std::printf("skin-coloured share of the clip area mid-clip: front %.3f, side cut %.3f\n", front, side_cut);
  EXPECT_GT(front, 0.2) << "the front view shows the face";
  EXPECT_LT(side_cut, 0.02) << "the side cut has no skin";

  run_ok(kCli + " export --store " + store.string() + " -o " + (dir / "trials.csv").string() + " 2>/dev/null");
  run_ok(kCli + " analyze " + (dir / "trials.csv").string() + " --reference front --bootstrap 0 -o " +
         (dir / "REPORT").string() + " 2>/dev/null");
  const json summary = json::parse(read_file(dir / "REPORT/summary.json"));
  EXPECT_EQ(summary["reference"], "front");
  EXPECT_EQ(summary["candidate"], "sidecut");
  int scored = 0;
  for (const char* talker : {"front", "sidecut"}) {
    const json& t = summary["talkers"][talker];
    EXPECT_EQ(t["p_word_correct"], 1.0) << talker;  // every answer typed right
    scored += t["n_trials"].get<int>();
  }
  EXPECT_EQ(scored, 4) << "session 1's four test trials, two per view";
}

}  // namespace
}  // namespace vl::test
