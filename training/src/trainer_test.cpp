// Stage-2 training: parameter recovery from synthesised noisy tracks, held-out data never used,
// unseen phonemes kept, context pairs only above min_count, interruption, options named by
// field (the CLI: tests/src/training_cli_test.cpp).
#include "visemelab/training/trainer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <unistd.h>

#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/common/random.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/training/fit_report.hpp"
#include "visemelab/training/synthetic_corpus.hpp"

namespace vl::training {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("vl_trainer_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

ParameterSet baseline() { return ParameterSet::load(ParameterSet::bundled_path("baseline")); }

const std::vector<std::string> kParams{"jaw_rotation", "lip_protrusion", "lower_lip_tuck", "tongue_tip_height"};
constexpr double kNoise = 0.01;  // sigma / (max - min)

Corpus synthetic_corpus(const ParameterSet& truth, std::size_t n, std::uint64_t seed, std::vector<Phoneme> phonemes = {},
                        const std::vector<std::string>& parameters = kParams) {
  SyntheticCorpusOptions o;
  o.utterances = n;
  o.parameters = parameters;
  o.noise_fraction = kNoise;
  o.seed = seed;
  o.phonemes = std::move(phonemes);
  Corpus c;
  c.utterances = synthetic_utterances(truth, o);
  c.sha256 = "synthetic";
  return c;
}

// A phoneme's source (its only or onset definition; with `offglide` its diphthong offglide) is
// well covered for a parameter when it occurs often in training AND, under the truth, its own
// dominance carries at least half of the weight at its peak on average (a weak consonant
// between dominant vowels never shows its target; no fit can recover it).
bool well_covered(const ParameterSet& truth, const Corpus& c, const std::vector<std::size_t>& utts, Phoneme p, std::size_t k,
                  bool offglide = false) {
  double share = 0.0;
  int n = 0;
  for (auto u : utts) {
    const auto& segs = c.utterances[u].segments;
    const auto sources = dominance_sources(truth, segs, resolve_definitions(truth, segs), k);
    std::size_t j = 0;  // first source of segment i
    for (std::size_t i = 0; i < segs.size(); j += truth.offglide_definition(segs[i].phoneme, k) ? 2 : 1, ++i) {
      if (segs[i].phoneme != p || (offglide && !truth.offglide_definition(p, k))) continue;
      const std::size_t own = offglide ? j + 1 : j;
      const double t = sources[own].peak_s();
      double own_w = 0.0, all = 0.0;
      for (std::size_t s = 0; s < sources.size(); ++s) {
        const auto& d = sources[s].definition;
        const double peak = sources[s].peak_s();
        const double w = d.alpha * std::exp(-(t < peak ? d.theta_anticipatory : d.theta_carryover) * std::pow(std::abs(peak - t), d.c));
        all += w;
        if (s == own) own_w = w;
      }
      share += own_w / all;
      ++n;
    }
  }
  return n >= 12 && share / n >= 0.5;
}

TEST(TrainingTrainer, RecoversTargetsAndReachesNoiseLevelOnHeldOutData) {
  const ParameterSet truth = baseline();
  const ParameterSet init = perturbed_set(truth, 11);
  const Corpus corpus = synthetic_corpus(truth, 80, 5);
  TrainOptions o;
  o.holdout_fraction = 0.2;
  o.seed = 3;
  const TrainResult r = train(init, corpus, o);
  ASSERT_FALSE(r.interrupted);
  EXPECT_EQ(r.parameters, kParams);
  const FitReport rep = evaluate_fit(init, corpus, r);
  std::cout << report_text(rep, r);
  // The start is clearly wrong, the trained set is at the noise level on unseen utterances.
  EXPECT_GT(rep.initial_held_out.overall, 3.0 * kNoise);
  EXPECT_LT(rep.trained_held_out.overall, 1.2 * kNoise);
  EXPECT_LT(rep.trained_training.overall, 1.2 * kNoise);
  int checked = 0;
  for (const auto& name : kParams) {
    const std::size_t k = *truth.index_of(name);
    const double range = truth.parameters()[k].range();
    for (Phoneme p : all_phonemes()) {
      if (!well_covered(truth, corpus, r.split.training, p, k)) continue;
      ++checked;
      EXPECT_NEAR(r.trained.definition(p, k).target, truth.definition(p, k).target, 0.05 * range)
          << name << " /" << arpabet(p) << "/ initial " << init.definition(p, k).target;
    }
  }
  EXPECT_GT(checked, 4 * 15) << "too few well-covered phoneme/parameter pairs to mean anything";
}

// Diphthongs: each offglide definition is a second slot of its phoneme, fitted like the onset
// and recovered from tracks synthesised with the truth's moving targets.
TEST(TrainingTrainer, RecoversDiphthongOffglideTargets) {
  const ParameterSet truth = baseline();
  ASSERT_TRUE(truth.offglide(Phoneme::AY) && truth.offglide(Phoneme::AW));
  const ParameterSet init = perturbed_set(truth, 18);
  const std::vector<std::string> params{"mouth_width", "lip_rounding", "jaw_rotation", "tongue_body_height"};
  const std::vector<Phoneme> phonemes{Phoneme::AY, Phoneme::AW, Phoneme::OY, Phoneme::EY, Phoneme::OW,
                                      Phoneme::T, Phoneme::M, Phoneme::S, Phoneme::IY, Phoneme::AA};
  const Corpus corpus = synthetic_corpus(truth, 60, 23, phonemes, params);
  TrainOptions o;
  o.holdout_fraction = 0.2;
  o.seed = 5;
  const TrainResult r = train(init, corpus, o);
  ASSERT_FALSE(r.interrupted);
  const FitReport rep = evaluate_fit(init, corpus, r);
  EXPECT_GT(rep.initial_held_out.overall, 3.0 * kNoise);
  EXPECT_LT(rep.trained_held_out.overall, 1.2 * kNoise);
  int checked = 0, moved = 0;
  for (const auto& name : params) {
    const std::size_t k = *truth.index_of(name);
    const double range = truth.parameters()[k].range();
    for (Phoneme p : phonemes) {
      if (!truth.offglide_definition(p, k) || !well_covered(truth, corpus, r.split.training, p, k, true)) continue;
      ++checked;
      const double start = init.offglide_definition(p, k)->target, want = truth.offglide_definition(p, k)->target;
      moved += std::abs(start - want) > 0.05 * range;
      EXPECT_NEAR(r.trained.offglide_definition(p, k)->target, want, 0.05 * range)
          << name << " /" << arpabet(p) << "/ offglide, initial " << start;
      // The timing of the block is the initial set's.
      EXPECT_EQ(r.trained.offglide(p)->peak_fraction, init.offglide(p)->peak_fraction);
    }
  }
  std::printf("offglide targets checked %d, of which %d started clearly off\n", checked, moved);
  EXPECT_GE(checked, 5) << "too few well-covered offglides to mean anything";  // measured 5 (4 started off, seed 18)
  EXPECT_GE(moved, 3) << "the perturbed start must be clearly off for some of them";
  // The trained set keeps its offglide blocks through a save/load round trip.
  const auto dir = fresh_dir("offglide");
  r.trained.save(dir / "t.json");
  const ParameterSet back = ParameterSet::load(dir / "t.json");
  EXPECT_EQ(back.to_json(), r.trained.to_json());
}

TEST(TrainingTrainer, HeldOutUtterancesAreNeverUsed) {
  const ParameterSet truth = baseline();
  const ParameterSet init = perturbed_set(truth, 4);
  Corpus a = synthetic_corpus(truth, 12, 8);
  Corpus b = a;
  TrainOptions o;
  o.holdout_fraction = 0.25;
  o.seed = 9;
  o.max_iterations = 15;
  o.threads = 1;
  const auto split = split_holdout(a.utterances.size(), o.holdout_fraction, o.seed);
  ASSERT_EQ(split.held_out.size(), 3u);
  for (auto u : split.held_out)  // garbage: any use of it would move the fit
    for (auto& v : b.utterances[u].tracks.values) v = 1000.0;
  const TrainResult ra = train(init, a, o), rb = train(init, b, o);
  for (const auto& name : kParams)
    for (Phoneme p : all_phonemes()) {
      const auto k = *truth.index_of(name);
      EXPECT_EQ(ra.trained.definition(p, k).target, rb.trained.definition(p, k).target);
      EXPECT_EQ(ra.trained.definition(p, k).alpha, rb.trained.definition(p, k).alpha);
    }
  EXPECT_GT(evaluate_fit(init, b, rb).trained_held_out.overall, 10.0);  // the garbage is there
}

TEST(TrainingTrainer, UnseenPhonemesAndUnfittedFieldsKeepInitialValues) {
  const ParameterSet truth = baseline();
  const ParameterSet init = perturbed_set(truth, 2);
  const Corpus corpus = synthetic_corpus(truth, 10, 3, {Phoneme::AA, Phoneme::P, Phoneme::UW, Phoneme::S, Phoneme::F});
  TrainOptions o;
  o.fit = FitFields{.target = true, .alpha = true, .theta = false, .peak_offset = false};
  o.parameters = {"lip_protrusion", "jaw_rotation"};
  o.max_iterations = 20;
  const TrainResult r = train(init, corpus, o);
  const auto kp = *init.index_of("lip_protrusion"), kt = *init.index_of("lower_lip_tuck");
  for (Phoneme p : all_phonemes()) {
    const Definition &a = init.definition(p, kp), &b = r.trained.definition(p, kp);
    EXPECT_EQ(a.theta_anticipatory, b.theta_anticipatory);
    EXPECT_EQ(a.theta_carryover, b.theta_carryover);
    EXPECT_EQ(a.peak_offset_s, b.peak_offset_s);
    EXPECT_EQ(a.c, b.c);
    const bool seen = p == Phoneme::AA || p == Phoneme::P || p == Phoneme::UW || p == Phoneme::S || p == Phoneme::F || p == Phoneme::SIL;
    if (!seen) {
      EXPECT_EQ(a.target, b.target) << arpabet(p);
      EXPECT_EQ(a.alpha, b.alpha) << arpabet(p);
    }
    EXPECT_EQ(init.definition(p, kt).target, r.trained.definition(p, kt).target);  // not in --parameters
  }
  EXPECT_NE(init.definition(Phoneme::UW, kp).target, r.trained.definition(Phoneme::UW, kp).target);
}

TEST(TrainingTrainer, ContextPairsOnlyAboveMinCountAndTheyHelp) {
  ParameterSet truth = baseline();
  // Truth with context: /s/ before /uw/ is protruded (anticipatory rounding in the definition).
  const auto kp = *truth.index_of("lip_protrusion");
  Definition s_uw = truth.definition(Phoneme::S, kp);
  s_uw.target = 8.0;
  s_uw.alpha = 2.0;
  truth.set_context_definition(Phoneme::S, Phoneme::UW, kp, s_uw);
  const std::vector<Phoneme> few{Phoneme::S, Phoneme::UW, Phoneme::AA, Phoneme::T, Phoneme::IY, Phoneme::M};
  const Corpus corpus = synthetic_corpus(truth, 60, 21, few);
  TrainOptions o;
  o.parameters = {"lip_protrusion"};
  o.holdout_fraction = 0.2;
  o.max_iterations = 40;
  const ParameterSet init = baseline();
  const TrainResult plain = train(init, corpus, o);
  o.context_following = true;
  o.min_count = 10;
  const TrainResult ctx = train(init, corpus, o);
  std::map<std::pair<Phoneme, Phoneme>, int> counts;
  for (auto u : ctx.split.training) {
    const auto& s = corpus.utterances[u].segments;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) ++counts[{s[i].phoneme, s[i + 1].phoneme}];
  }
  std::size_t above = 0, below = 0;
  for (Phoneme a : all_phonemes())
    for (Phoneme b : all_phonemes()) {
      const int n = counts.count({a, b}) ? counts[{a, b}] : 0;
      const bool written = ctx.trained.context_definition(a, b, kp) != nullptr;
      EXPECT_EQ(written, n >= 10) << arpabet(a) << "+" << arpabet(b) << " seen " << n;
      (n >= 10 ? above : below) += n > 0;
    }
  EXPECT_GT(above, 5u);
  EXPECT_GT(below, 0u);  // the threshold really excluded some seen pairs
  EXPECT_EQ(ctx.context_pairs, above);
  EXPECT_EQ(plain.trained.context_pair_count(), 0u);
  // The context set fits better, and recovers the protruded /s/ before /uw/.
  const auto rp = evaluate_fit(init, corpus, plain), rc = evaluate_fit(init, corpus, ctx);
  EXPECT_LT(rc.trained_training.overall, rp.trained_training.overall);
  EXPECT_LT(rc.trained_held_out.overall, 1.3 * kNoise);
  EXPECT_NEAR(ctx.trained.context_definition(Phoneme::S, Phoneme::UW, kp)->target, 8.0, 0.1 * 12.0);
  // It survives a save/load round trip (the format's context section).
  const auto dir = fresh_dir("context");
  ctx.trained.save(dir / "ctx.json");
  const ParameterSet back = ParameterSet::load(dir / "ctx.json");
  EXPECT_EQ(back.context_pair_count(), ctx.trained.context_pair_count());
}

TEST(TrainingTrainer, StopFlagEndsWithBestSoFar) {
  const ParameterSet truth = baseline();
  const ParameterSet init = perturbed_set(truth, 6);
  const Corpus corpus = synthetic_corpus(truth, 20, 1);
  std::atomic<bool> stop{false};
  TrainOptions o;
  o.stop = &stop;
  o.threads = 1;
  int lines = 0;
  struct StopAtThirdNote final : Progress {
    std::atomic<bool>& stop;
    int& lines;
    StopAtThirdNote(std::atomic<bool>& s, int& n) : stop(s), lines(n) {}
    void step(const std::string&) override {}
    void note(const std::string& line) override {
      EXPECT_NE(line.find("iteration"), std::string::npos);
      if (++lines == 3) stop = true;  // as the SIGINT handler does
    }
    void finish() override {}
  } progress(stop, lines);
  o.progress = &progress;
  const TrainResult r = train(init, corpus, o);
  EXPECT_TRUE(r.interrupted);
  EXPECT_LE(lines, 4);
  EXPECT_TRUE(r.fits[0].solved);
  EXPECT_FALSE(r.fits[1].solved);
  EXPECT_NE(r.trained.description().find("INTERRUPTED"), std::string::npos);
  const auto rep = evaluate_fit(init, corpus, r);
  EXPECT_LT(rep.trained_training.per_parameter[0].normalised_rms, rep.initial_training.per_parameter[0].normalised_rms);
  EXPECT_EQ(rep.trained_training.per_parameter[1].normalised_rms, rep.initial_training.per_parameter[1].normalised_rms);
}

TEST(TrainingTrainer, RobustLossResistsOutliers) {
  const ParameterSet truth = baseline();
  Corpus corpus = synthetic_corpus(truth, 30, 13);
  SeededRandom rng(1);
  for (auto& u : corpus.utterances)  // 3% of frames are wild (marker dropouts)
    for (std::size_t f = 0; f < u.tracks.frames(); ++f)
      if (rng.below(33) == 0) u.tracks.value(f, 0) += 10.0;
  TrainOptions o;
  o.parameters = {"jaw_rotation"};
  o.fit = FitFields{.target = true, .alpha = false, .theta = false, .peak_offset = false};
  const ParameterSet init = perturbed_set(truth, 3, 0.15, 0.0, 0.0);
  const TrainResult plain = train(init, corpus, o);
  o.robust = RobustLoss::Huber;
  o.robust_scale = 0.03;
  const TrainResult robust = train(init, corpus, o);
  const auto k = *truth.index_of("jaw_rotation");
  double e_plain = 0, e_robust = 0;
  for (Phoneme p : all_phonemes()) {
    e_plain += std::abs(plain.trained.definition(p, k).target - truth.definition(p, k).target);
    e_robust += std::abs(robust.trained.definition(p, k).target - truth.definition(p, k).target);
  }
  EXPECT_LT(e_robust, 0.6 * e_plain);
}

TEST(TrainingTrainer, RejectsUnknownParametersAndFields) {
  const ParameterSet set = baseline();
  const Corpus corpus = synthetic_corpus(set, 2, 1);
  TrainOptions o;
  o.parameters = {"eyebrow_raise"};
  EXPECT_EQ(test::option_error([&] { train(set, corpus, o); }),
            "parameters: 'eyebrow_raise' is not a parameter of the set '" + set.name() + "'");
  o.parameters = {"mouth_width"};  // a parameter of the set without tracks
  EXPECT_EQ(test::option_error([&] { train(set, corpus, o); }),
            "parameters: no training utterance has a track for 'mouth_width'");
  EXPECT_EQ((FitFields{.target = true, .alpha = false, .theta = true, .peak_offset = false}).to_string(), "target,theta");
}

TEST(TrainingTrainer, OptionsNameTheFieldThatIsWrong) {
  // Every refusal names the TrainOptions field (the CLI maps it to its flag), before any work.
  const ParameterSet set = baseline();
  const Corpus corpus = synthetic_corpus(set, 2, 1);
  auto refusal = [&](auto change) {
    TrainOptions o;
    change(o);
    return test::option_error([&] { train(set, corpus, o); });
  };
  EXPECT_EQ(refusal([](TrainOptions& o) { o.fit = FitFields{false, false, false, false, false}; }),
            "fit: no field to fit (turn on at least one of target, alpha, theta, peak_offset, c)");
  EXPECT_EQ(refusal([](TrainOptions& o) { o.holdout_fraction = 1.0; }), "holdout_fraction: must be in [0, 1)");
  EXPECT_EQ(refusal([](TrainOptions& o) { o.min_count = 0; }), "min_count: must be at least 1");
  EXPECT_EQ(refusal([](TrainOptions& o) { o.max_iterations = 0; }), "max_iterations: must be at least 1");
  EXPECT_EQ(refusal([](TrainOptions& o) { o.robust_scale = std::nan(""); }),
            "robust_scale: must be a finite number > 0");
  EXPECT_EQ(test::option_error([] { TrainOptions().validate(); }), "(accepted)");
}

}  // namespace
}  // namespace vl::training
