// Tongue fit to EPG (tongue_epg_fit.hpp): targets from a recording and its segments, and the
// EPG-only fit of perturbed /t/, /k/, /s/ moving the synthetic pattern (with the collision pass)
// to the target's: Dice coefficient at least 0.9.
#include "visemelab/training/tongue_epg_fit.hpp"

#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/head/tongue_model.hpp"

namespace vl::training {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const epg::SyntheticEpg& synthetic() {
  static const epg::SyntheticEpg e(baseline(), epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path("reading62")), {});
  return e;
}
Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }

std::vector<bool> contacts_at(const std::vector<double>& values) {
  head::HeadMesh mesh = synthetic().head().neutral();
  synthetic().head().deform(values, mesh);
  return synthetic().contacts(mesh);
}
std::string grid(const std::vector<bool>& c) {
  std::string s;
  const std::vector<epg::ElectrodeId> ids = synthetic().ids();
  int row = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (ids[k].row != row) s += "\n    ", row = ids[k].row, s += (row == 1 ? " " : "");
    s += c[k] ? '#' : '.';
  }
  return s;
}

TEST(TongueEpgFit, DiceCoefficient) {
  EXPECT_DOUBLE_EQ(dice_coefficient({true, true, false, false}, {true, false, true, false}), 0.5);
  EXPECT_DOUBLE_EQ(dice_coefficient({false, false}, {false, false}), 1.0);
  EXPECT_DOUBLE_EQ(dice_coefficient({true, false}, {false, true}), 0.0);
}

// The middle third of each segment, majority of its frames; a phoneme met twice pools both.
TEST(TongueEpgFit, TargetsTakeEachSegmentsMiddleThird) {
  epg::EpgRecording rec{{{1, 2}, {1, 3}}, {}};
  // 10 ms frames over 0.0-0.6 s: electrode r1c2 on from 0.1 s to 0.2 s (inside /t/'s middle
  // third 0.1-0.2), r1c3 on only at the edges of /t/ (0.0-0.09 s).
  for (int k = 0; k <= 60; ++k) {
    const double t = k * 0.01;
    rec.frames.push_back({t, {t >= 0.095 && t <= 0.205, t < 0.095}});
  }
  const Segments segs = {{ph("t"), 0.0, 0.3}, {ph("iy"), 0.3, 0.6}};
  const std::vector<EpgTarget> t = epg_targets(rec, segs, "a.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].phoneme, ph("t"));
  EXPECT_EQ(t[0].contact, (std::vector<bool>{true, false}));
  EXPECT_EQ(t[0].frames, 11u);
  EXPECT_EQ(t[1].contact, (std::vector<bool>{false, false}));
  const Segments late = {{ph("t"), 1.0, 1.3}};
  try {
    epg_targets(rec, late, "a.csv");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv: no EPG frame falls in the middle third of the /t/ segment"), std::string::npos) << e.what();
  }
}

// s_e is the signed distance the collision pass would close: where the corrected tongue touches
// (contact), the uncorrected tongue is within the contact distance or past the palate.
TEST(TongueEpgFit, SurrogateAgreesWithTheSyntheticContacts) {
  const head::TongueModel model(synthetic().head());
  std::size_t agree = 0, total = 0;
  for (const char* p : {"t", "k", "s", "iy", "l", "aa"}) {
    const std::vector<double> v = baseline().targets(ph(p));
    const std::vector<double> s = epg_signed_distances_mm(synthetic(), model, v);
    const std::vector<bool> c = contacts_at(v);
    for (std::size_t e = 0; e < s.size(); ++e) agree += (s[e] <= synthetic().options().contact_distance_mm) == c[e], ++total;
  }
  std::printf("surrogate s_e <= d_c agrees with the synthetic contact at %zu of %zu electrode-phonemes\n", agree, total);
  EXPECT_GE(static_cast<double>(agree), 0.95 * static_cast<double>(total));
}

TEST(TongueEpgFit, PerturbedTKSAreFittedBackToTheirPatterns) {
  std::mt19937_64 rng(12);
  ParameterSet start = baseline();
  std::vector<EpgTarget> targets;
  for (const char* p : {"t", "k", "s"}) targets.push_back({ph(p), contacts_at(baseline().targets(ph(p))), 1, std::string("synthetic /") + p + "/"});
  // Every phoneme's tongue is perturbed, not only the three fitted: the first search looks at the
  // set's other shapes, and an untouched /z/ would hand the fit baseline /s/.
  for (const Phoneme q : all_phonemes())
    for (std::size_t k = 0; k < start.parameter_count(); ++k) {
      const ParameterSpec& spec = start.parameters()[k];
      if (spec.name.rfind("tongue_", 0) != 0) continue;
      Definition d = start.definition(q, k);
      d.target = std::clamp(d.target + std::uniform_real_distribution<double>(-0.25, 0.25)(rng) * spec.range(), spec.min, spec.max);
      start.set_definition(q, k, d);
    }
  const EpgFitResult r = fit_tongue_to_epg(synthetic(), start, targets, {});
  ASSERT_EQ(r.phonemes.size(), 3u);
  for (const PhonemeEpgFit& f : r.phonemes) {
    std::printf("/%s/: Dice %.3f -> %.3f in %d iterations\n  target:%s\n  before:%s\n  after: %s\n", arpabet(f.phoneme).data(),
                f.dice_before, f.dice_after, f.iterations, grid(f.target).c_str(), grid(f.contacts_before).c_str(),
                grid(f.contacts_after).c_str());
    EXPECT_LT(f.dice_before, 0.9) << "the perturbation left /" << arpabet(f.phoneme) << "/ matched: the test would prove nothing";
    EXPECT_GE(f.dice_after, 0.9) << arpabet(f.phoneme);
  }
}

// The fit's whole path (first search, the surrogate's solve, the collision pass, the Dice scores) on
// one phoneme and a few iterations: small enough for the sanitizer builds, which leave out the
// three-phoneme case above (scripts/sanitize.sh).
TEST(TongueEpgFit, OneLoweredTongueTipRisesTowardsItsPattern) {
  ParameterSet start = baseline();
  const std::size_t k = start.index_of("tongue_tip_height").value();
  for (const Phoneme q : all_phonemes()) {
    Definition d = start.definition(q, k);
    d.target = std::max(d.target - 0.3 * start.parameters()[k].range(), start.parameters()[k].min);
    start.set_definition(q, k, d);
  }
  EpgFitOptions options;
  options.parameters = {"tongue_tip_height"};
  options.max_iterations = 8;
  options.first_search_starts = 1;
  const EpgFitResult r = fit_tongue_to_epg(synthetic(), start, {{ph("t"), contacts_at(baseline().targets(ph("t"))), 1, "synthetic /t/"}}, options);
  ASSERT_EQ(r.phonemes.size(), 1u);
  const PhonemeEpgFit& f = r.phonemes[0];
  std::printf("/t/ tip lowered: Dice %.3f -> %.3f in %d iterations; tip %.3f -> %.3f (baseline %.3f)\n", f.dice_before, f.dice_after,
              f.iterations, f.before[0], f.after[0], baseline().definition(ph("t"), k).target);
  EXPECT_LT(f.dice_before, 0.9);
  EXPECT_GT(f.dice_after, f.dice_before);
  EXPECT_GT(f.after[0], f.before[0]);
}

}  // namespace
}  // namespace vl::training
