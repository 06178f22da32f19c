// `visemelab train` and `fit-markers` as a user runs them: the trained set and report match what
// vl_training computes, bad input exits 2 and leaves nothing behind, and a refused option is
// named by its flag (the library names the TrainOptions / MarkerFitOptions field).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/training/corpus.hpp"
#include "visemelab/training/markers.hpp"
#include "visemelab/training/synthetic_corpus.hpp"
#include "visemelab/training/synthetic_markers.hpp"

namespace vl::training {
namespace {

namespace fs = std::filesystem;

const std::string kCli = VISEMELAB_CLI;

ParameterSet baseline() { return ParameterSet::load(ParameterSet::bundled_path("baseline")); }

int exit_code(const std::string& args) { return test::run_command(kCli + " " + args).exit_code; }

TEST(TrainingCli, TrainWritesValidSetAndReport) {
  const ParameterSet truth = baseline();
  const test::TempDir dir("train_cli");
  SyntheticCorpusOptions so;
  so.utterances = 15;
  so.parameters = {"jaw_rotation", "lip_rounding"};
  const auto corpus = write_corpus(dir / "corpus", synthetic_utterances(truth, so));
  perturbed_set(truth, 5).save(dir / "init.json");
  const std::string out = (dir / "trained.json").string(), rep = (dir / "fit.json").string();
  ASSERT_EQ(exit_code("train --corpus " + corpus.string() + " --init " + (dir / "init.json").string() + " -o " + out +
                      " --holdout 0.2 --seed 4 --max-iterations 20 --quiet --report " + rep),
            0);
  const ParameterSet trained = ParameterSet::load(out);
  const Corpus c = read_corpus(corpus, truth);
  EXPECT_NE(trained.description().find(c.sha256), std::string::npos) << trained.description();
  EXPECT_NE(trained.description().find("fit target,alpha,theta,peak_offset"), std::string::npos);
  std::ifstream in(rep);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "visemelab.training-report.v1");
  EXPECT_EQ(j["corpus"]["sha256"], c.sha256);
  EXPECT_EQ(j["utterances"]["held_out"].size(), 3u);
  const double before = j["normalised_rms"]["initial"]["held_out"]["overall"],
               after = j["normalised_rms"]["trained"]["held_out"]["overall"];
  EXPECT_LT(after, before);
  EXPECT_TRUE(j["normalised_rms"]["trained"]["training"]["per_parameter"].contains("lip_rounding"));
  EXPECT_GT(j["solver"]["total_iterations"].get<int>(), 0);

  // Bad input: exit 2 and no output left behind.
  std::ofstream(dir / "corpus" / "CORPUS.csv", std::ios::app) << "extra,missing.csv,u000.tracks.csv\n";
  const std::string out2 = (dir / "bad.json").string();
  EXPECT_EQ(exit_code("train --corpus " + corpus.string() + " --init " + (dir / "init.json").string() + " -o " + out2), 2);
  EXPECT_FALSE(fs::exists(out2));
}

TEST(TrainingCli, TrainRefusalsNameTheFlag) {
  const ParameterSet truth = baseline();
  const test::TempDir dir("train_cli_flags");
  SyntheticCorpusOptions so;
  so.utterances = 2;
  so.parameters = {"jaw_rotation"};
  const auto corpus = write_corpus(dir / "corpus", synthetic_utterances(truth, so));
  truth.save(dir / "init.json");
  const std::string base = kCli + " train --corpus " + corpus.string() + " --init " + (dir / "init.json").string() +
                           " -o " + (dir / "t.json").string() + " --quiet ";
  auto refused = [&](const std::string& args) { return test::exit_and_stderr(base + args); };
  EXPECT_EQ(refused("--min-count 0"), "exit 2: visemelab train: --min-count: must be at least 1\n");
  EXPECT_EQ(refused("--holdout 1"), "exit 2: visemelab train: --holdout: must be in [0, 1)\n");
  EXPECT_EQ(refused("--robust-scale 0"), "exit 2: visemelab train: --robust-scale: must be a finite number > 0\n");
  EXPECT_EQ(refused("--max-iterations 0"), "exit 2: visemelab train: --max-iterations: must be at least 1\n");
  EXPECT_EQ(refused("--fit target,beta"),
            "exit 2: visemelab train: --fit: unknown field 'beta' (choose from target, alpha, theta, peak_offset, c)\n");
  EXPECT_EQ(refused("--fit ,"), "exit 2: visemelab train: --fit: name at least one field\n");
  EXPECT_EQ(refused("--parameters eyebrow_raise"),
            "exit 2: visemelab train: --parameters: 'eyebrow_raise' is not a parameter of the set '" + truth.name() + "'\n");
  EXPECT_EQ(refused("--parameters mouth_width"),
            "exit 2: visemelab train: --parameters: no training utterance has a track for 'mouth_width'\n");
  EXPECT_FALSE(fs::exists(dir / "t.json"));
}

// The two-sided route (seed section 7): fit-markers --sides writes a track per side, and train
// --sides fits per-side definitions from such tracks, starting from a symmetric set. The corpus
// is spoken by the asymmetric example talker (its right side opens 2 mm more at each lip).
TEST(TrainingCli, TwoSidedTracksAndPerSideTraining) {
  const test::TempDir dir("train_sides_cli");
  const ParameterSet set = baseline();
  const head::Head head(set);
  const SyntheticMarkerTake take = synthetic_marker_take(head, set, 3, 0.0, 17);
  write_markers_csv(dir / "markers.csv", take.recording);
  write_marker_points(dir / "points.json", take.points);
  ASSERT_EQ(exit_code("fit-markers --sides --quiet --markers " + (dir / "markers.csv").string() + " --points " +
                      (dir / "points.json").string() + " -o " + (dir / "t.csv").string()),
            0);
  std::ifstream tracks(dir / "t.csv");
  std::string header;
  std::getline(tracks, header);
  EXPECT_NE(header.find("upper_lip_raise_left,upper_lip_raise_right"), std::string::npos) << header;
  EXPECT_NE(header.find("jaw_rotation,"), std::string::npos) << header;
  EXPECT_EQ(header.find("jaw_rotation_left"), std::string::npos) << header;

  const ParameterSet talker = ParameterSet::load(ParameterSet::bundled_path("asymmetric-example"));
  SyntheticCorpusOptions so;
  so.utterances = 12;
  so.parameters = {"lower_lip_raise_left", "lower_lip_raise_right"};
  const auto corpus = write_corpus(dir / "corpus", synthetic_utterances(talker, so));
  set.save(dir / "init.json");
  const std::string out = (dir / "trained.json").string();
  EXPECT_EQ(exit_code("train --corpus " + corpus.string() + " --init " + (dir / "init.json").string() + " -o " + out +
                      " --fit target --quiet"),
            2);  // the symmetric set has no tracks' columns
  ASSERT_EQ(exit_code("train --sides --corpus " + corpus.string() + " --init " + (dir / "init.json").string() + " -o " + out +
                      " --fit target --max-iterations 30 --quiet"),
            0);
  const ParameterSet trained = ParameterSet::load(out);
  const Phoneme aa = phoneme_from_arpabet("aa").value();
  const double left = trained.definition(aa, trained.index_of("lower_lip_raise_left").value()).target,
               right = trained.definition(aa, trained.index_of("lower_lip_raise_right").value()).target;
  const double want_l = talker.definition(aa, talker.index_of("lower_lip_raise_left").value()).target,
               want_r = talker.definition(aa, talker.index_of("lower_lip_raise_right").value()).target;
  std::printf("/aa/ lower_lip_raise: left %.2f (talker %.2f), right %.2f (talker %.2f), baseline %.2f\n", left, want_l, right, want_r,
              set.definition(aa, set.index_of("lower_lip_raise").value()).target);
  EXPECT_NEAR(left, want_l, 0.3);
  EXPECT_NEAR(right, want_r, 0.3);
}

TEST(TrainingCli, FitMarkersRefusalsNameTheFlag) {
  const ParameterSet set = baseline();
  const head::Head head(set);
  const SyntheticMarkerTake take = synthetic_marker_take(head, set, 3, 0.0, 17);
  const test::TempDir dir("fit_markers_cli");
  write_markers_csv(dir / "markers.csv", take.recording);
  write_marker_points(dir / "points.json", take.points);
  const std::string base = kCli + " fit-markers --markers " + (dir / "markers.csv").string() + " --points " +
                           (dir / "points.json").string() + " -o " + (dir / "t.csv").string() + " --quiet ";
  EXPECT_EQ(test::exit_and_stderr(base + "--reference-markers nope,head_1,head_2"),
            "exit 2: visemelab fit-markers: --reference-markers: marker 'nope' is not in " +
                (dir / "markers.csv").string() + "\n");
  EXPECT_EQ(test::exit_and_stderr(base + "--parameters eyebrow_raise"),
            "exit 2: visemelab fit-markers: --parameters: 'eyebrow_raise' is not a parameter of the set\n");
  EXPECT_EQ(test::exit_and_stderr(base + "--max-iterations 0"),
            "exit 2: visemelab fit-markers: --max-iterations: must be at least 1, got 0\n");
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
}

}  // namespace
}  // namespace vl::training
