// End to end: the bundled example observer, run through `visemelab plan`, `simulate` and
// `analyze` on the bundled word lists as the demo runs them, gives the seed's section 2
// figures (natural .689, synthetic .652, r = .927, ratio .946) and its one stated confusion
// (synthetic /r/ answered as /f v/), within the sampling scatter of 12 simulated participants.
//
// Tolerances: 12 x 264 = 3,168 test trials per talker. Repeating the simulation with other
// seeds (data/observers/README.md) gave a standard deviation of 0.007-0.008 for each
// proportion correct and 0.005 for r (mean r 0.924: sampling noise lowers r slightly). The
// bounds are about 3 standard deviations: +-0.025 for proportions, +-0.02 for r, +-0.04 for the
// ratio.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "visemelab/test/process.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {
namespace {

namespace fs = std::filesystem;
using test::run_command;
const std::string kCli = VISEMELAB_CLI;
const fs::path kSource = VISEMELAB_SOURCE_DIR;

/// "stimulus/response" -> proportion, from an analysis confusion_<talker>.csv.
std::map<std::string, double> confusions(const fs::path& csv) {
  const CsvTable t = read_csv(csv);
  std::map<std::string, double> out;
  for (const auto& row : t.rows) out[t.text(row, "stimulus") + "/" + t.text(row, "response")] = t.number(row, "proportion");
  return out;
}

TEST(ExampleObserver, SimulateAndAnalyzeReproduceTheSeedFigures) {
  const fs::path dir = test::fresh_dir("example_observer");
  const std::string words = (kSource / "wordlists/test_words.txt").string();
  const std::string practice = (kSource / "wordlists/practice_words.txt").string();
  const std::string log = " 2>>" + (dir / "log").string();
  ASSERT_EQ(run_command(kCli + " plan --words " + words + " --practice " + practice +
                        " --talkers natural,synthetic --participants 12 --seed 7 -o " + (dir / "plan").string() + log)
                .exit_code,
            0)
      << read_file(dir / "log");
  ASSERT_EQ(run_command(kCli + " simulate --plan " + (dir / "plan").string() + " --all --observer " +
                        (kSource / "data/observers/example.json").string() + " --seed 1 -o " +
                        (dir / "trials.csv").string() + log)
                .exit_code,
            0)
      << read_file(dir / "log");
  ASSERT_EQ(run_command(kCli + " analyze " + (dir / "trials.csv").string() + " --reference natural --bootstrap 0 -o " +
                        (dir / "report").string() + log)
                .exit_code,
            0)
      << read_file(dir / "log");

  const nlohmann::json s = nlohmann::json::parse(read_file(dir / "report/summary.json"));
  const double natural = s["talkers"]["natural"]["p_viseme_correct"], synthetic = s["talkers"]["synthetic"]["p_viseme_correct"];
  EXPECT_NEAR(natural, 0.689, 0.025);
  EXPECT_NEAR(synthetic, 0.652, 0.025);
  EXPECT_LT(synthetic, natural);
  EXPECT_NEAR(s["r"].get<double>(), 0.927, 0.02);
  EXPECT_NEAR(s["ratio"].get<double>(), 0.946, 0.04);
  EXPECT_EQ(s["n_unscorable"], 0);

  // The stated confusion: synthetic /r/ "often identified as /f/ or /v/"; the natural talker's
  // /r/ rarely is. It is the largest error of the synthetic /r/ row.
  const auto syn = confusions(dir / "report/confusion_synthetic.csv");
  const auto nat = confusions(dir / "report/confusion_natural.csv");
  EXPECT_GT(syn.at("r/f v"), 0.35);
  EXPECT_LT(nat.at("r/f v"), 0.03);
  for (const char* other : {"p b m", "th dh", "sh zh ch jh", "w", "l", "s z", "t d n k g ng hh y"})
    EXPECT_GT(syn.at("r/f v"), syn.at(std::string("r/") + other)) << other;

  // The trials record which lexicon drew the responses.
  const CsvTable trials = read_csv(dir / "trials.csv");
  ASSERT_FALSE(trials.rows.empty());
  EXPECT_EQ(trials.text(trials.rows.front(), "lexicon_sha256"), sha256_file(kSource / "wordlists/lexicon.tsv"));
}

}  // namespace
}  // namespace vl
