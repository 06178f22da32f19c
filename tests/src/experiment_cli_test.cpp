// `visemelab plan`, `simulate` and `export` as a user runs them, on the bundled word lists and
// observer: the files match what the libraries produce, bad input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/experiment/simulate.hpp"
#include "visemelab/experiment/trials_csv.hpp"
#include "visemelab/wordlists/word_list.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;

const std::string kCli = VISEMELAB_CLI;

TEST(ExperimentCli, SimulateWritesTheLibrarysRowsAndReportsAccuracy) {
  const test::TempDir dir("experiment_cli");
  const std::string observer = data_path("data/observers/example.json").string();
  auto r = test::run_command(kCli + " plan --words " + data_path("wordlists/test_words.txt").string() + " --practice " +
                             data_path("wordlists/practice_words.txt").string() +
                             " --talkers natural,synthetic --participants 2 --seed 7 -o " + (dir / "plan").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_command(kCli + " simulate --plan " + (dir / "plan").string() + " --participant P02 --observer " +
                        observer + " --seed 5 -o " + (dir / "sim.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const Plan plan = Plan::load(dir / "plan");
  const VisemeMap map = VisemeMap::load(VisemeMap::default_path());
  const ObserverModel model = ObserverModel::load(observer, map);
  const auto rows = simulate_trials(plan, {"P02"}, model, Lexicon::bundled(), {.seed = 5});
  EXPECT_EQ(read_file(dir / "sim.csv"), trials_csv_text(rows));
  const std::string csv = read_file(dir / "sim.csv");
  // simulated = 1, no runner presentation settings, then the SHA-256 of the lexicon it drew from
  const std::string tail = "simulated,ready_cue_s,inter_trial_s,fullscreen,monitor,window_width_px,"
                           "window_height_px,lexicon_sha256";
  EXPECT_EQ(csv.substr(csv.find('\n') - tail.size(), tail.size()), tail);
  const std::string row_tail = ",1,,,,,,," + Lexicon::bundled().sha256();
  EXPECT_EQ(csv.substr(csv.find('\n', csv.find('\n') + 1) - row_tail.size(), row_tail.size()), row_tail);
  // The summary line is the library's.
  EXPECT_EQ(r.err, "wrote " + (dir / "sim.csv").string() + ": " +
                       summarize_simulation(rows, Lexicon::bundled(), model.viseme_map()).text() + "\n");

  r = test::run_command(kCli + " simulate --plan " + (dir / "plan").string() + " --participant P09 --observer " +
                        observer + " -o " + (dir / "bad.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "visemelab simulate: --participant: 'P09' is not in the plan (participants P01..P02)\n");

  r = test::run_command(kCli + " simulate --plan " + (dir / "plan").string() + " --participant P02 --observer " +
                        observer + " --stimuli " + (dir / "nowhere").string() + " -o " + (dir / "bad.csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.csv"));
}

TEST(ExperimentCli, PlanNamesTheFlagsAndKeepsOrRefusesAPlanAlreadyThere) {
  // vl_experiment names PlanOptions fields; `visemelab plan` says which flag to change.
  const test::TempDir dir("plan_cli");
  const std::string base = kCli + " plan --words " + data_path("wordlists/test_words.txt").string() + " --practice " +
                           data_path("wordlists/practice_words.txt").string() + " -o " +
                           (dir / "plan").string() + " ";
  auto refused = [&](const std::string& args) { return test::exit_and_stderr(base + args); };
  EXPECT_EQ(refused("--participants 0"), "exit 2: visemelab plan: --participants: must be at least 1\n");
  EXPECT_EQ(refused("--talkers natural"), "exit 2: visemelab plan: --talkers: need at least 2 talkers, got 1\n");
  EXPECT_EQ(refused("--talkers a,b,a"), "exit 2: visemelab plan: --talkers: talker 'a' is given twice\n");
  EXPECT_EQ(refused("--practice-per-session -1"), "exit 2: visemelab plan: --practice-per-session: must be >= 0\n");
  EXPECT_EQ(refused("--sessions 1 --order balanced --talkers a,b,c"),
            "exit 2: visemelab plan: --order: balanced needs at least as many sessions as talkers (3 talkers, 1 sessions): "
            "with fewer, a word is shown twice in one session\n");
  EXPECT_FALSE(fs::exists(dir / "plan"));

  // A plan already in the folder: the same one is kept, another refused unless --force.
  ASSERT_EQ(test::run_command(base + "--seed 7").exit_code, 0);
  const std::string first = read_file(dir / "plan" / "plan.json");
  const auto kept = test::run_command(base + "--seed 7");
  EXPECT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(kept.err, "kept " + (dir / "plan").string() + ": the plan there has the same inputs, seed and trials\n");
  EXPECT_EQ(refused("--seed 8"), "exit 2: visemelab plan: " + (dir / "plan" / "plan.json").string() +
                                     ": a different plan is already here (sessions may have run from it); choose "
                                     "another folder or pass --force\n");
  EXPECT_EQ(read_file(dir / "plan" / "plan.json"), first);
  EXPECT_EQ(test::run_command(base + "--seed 8 --force").exit_code, 0);
  EXPECT_EQ(Plan::load(dir / "plan").seed(), 8u);
}

TEST(ExperimentCli, PlanWritesTheLibrarysPlanWarnsOfUnequalGroupsAndRefusesABadList) {
  const test::TempDir dir("plan_cli_files");
  const PlanOptions o{.words = data_path("wordlists/test_words.txt"),
                      .practice = data_path("wordlists/practice_words.txt"),
                      .talkers = {"natural", "synthetic"},
                      .participants = 5,
                      .seed = 7,
                      .order = PlanOrder::balanced};
  const auto r = test::run_command(kCli + " plan --words " + o.words.string() + " --practice " + o.practice.string() +
                                   " --participants 5 --seed 7 --order balanced -o " + (dir / "cli").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("warning: " + unequal_groups_warning(make_plan(o)) + "\n", 0), 0u) << r.err;
  make_plan(o).write(dir / "lib");
  for (const char* f : {"P01.csv", "P05.csv"}) EXPECT_EQ(read_file(dir / "cli" / f), read_file(dir / "lib" / f)) << f;
  auto without_version = [](const fs::path& plan_json) {
    auto j = nlohmann::json::parse(read_file(plan_json));
    j.erase("software_version");  // the CLI and this test may be built at different commits
    return j;
  };
  EXPECT_EQ(without_version(dir / "cli" / "plan.json"), without_version(dir / "lib" / "plan.json"));
  EXPECT_EQ(Plan::load(dir / "cli").order(), PlanOrder::balanced);

  EXPECT_EQ(test::exit_and_stderr(kCli + " plan --words " + o.words.string() + " --practice " + o.practice.string() +
                                  " --order shuffled -o " + (dir / "bad").string()),
            "exit 2: visemelab plan: --order: order 'shuffled' is not one of: rotation, balanced\n");
  std::string short_list;
  for (const auto& w : load_word_list(o.words)) short_list += w + "\n";
  short_list.erase(short_list.rfind('\n', short_list.size() - 2) + 1);  // 263 words
  const fs::path shorter = dir.write("short.txt", short_list);
  const auto refused = test::run_command(kCli + " plan --words " + shorter.string() + " --practice " +
                                         o.practice.string() + " -o " + (dir / "bad").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err.rfind("visemelab plan: " + shorter.string() + ": 263 test words cannot be divided", 0), 0u)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

TEST(ExperimentCli, ExportOfAMissingStoreExitsTwoAndWritesNothing) {
  const test::TempDir dir("export_cli");
  const auto r = test::run_command(kCli + " export --store " + (dir / "missing.sqlite").string() + " -o " +
                                   (dir / "t.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.sqlite"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
}

}  // namespace
}  // namespace vl
