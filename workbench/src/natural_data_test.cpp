// NaturalData and fit_natural_data (natural_data.hpp): traced contours of a hidden /t/ fitted
// from the workbench's set come back as /t/'s tongue targets only, with a lower RMS; a natural
// talker's EPG of "tea" against a lowered tongue tip raises the Dice score; a phoneme the data
// do not have is refused by name.
#include "visemelab/workbench/natural_data.hpp"

#include <random>

#include <gtest/gtest.h>

#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/training/synthetic_tongue.hpp"

namespace vl::workbench {
namespace {

namespace fs = std::filesystem;

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(fs::path(VISEMELAB_SOURCE_DIR) / "data/parameter_sets/baseline.json");
  return set;
}
Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }

TEST(NaturalData, ContoursOfAHiddenTFittedIntoTsTongueTargets) {
  const test::TempDir dir("natural_contours");
  const head::Head head(baseline());
  const head::TongueModel model(head);
  std::mt19937_64 rng(7);
  std::string csv = "phoneme,point,x_mm,y_mm\n";
  for (const char* p : {"t", "k"}) {
    const std::vector<glm::dvec3> pts = training::synthetic_tongue_points(
        model, training::hidden_tongue_values(baseline(), ph(p), 0.25, rng), training::TongueDataKind::Contour, {}, rng);
    for (std::size_t i = 0; i < pts.size(); ++i)
      csv += std::string(p) + "," + std::to_string(i) + "," + std::to_string(pts[i].z) + "," + std::to_string(pts[i].y) + "\n";
  }
  const fs::path file = dir.write("mri.csv", csv);
  const NaturalData data = NaturalData::contours(file, head, std::nullopt);
  EXPECT_EQ(data.kind(), DataKind::Contours);
  EXPECT_EQ(data.describe(), "contours mri.csv");
  ASSERT_EQ(data.phonemes().size(), 2u);
  ASSERT_NE(data.observation(ph("t")), nullptr);
  EXPECT_GT(data.observation(ph("t"))->points_mm.size(), 10u);
  for (const glm::dvec3& p : data.observation(ph("t"))->points_mm) EXPECT_EQ(p.x, 0.0);  // mid-sagittal
  EXPECT_EQ(data.observation(ph("s")), nullptr);

  NaturalFitOptions o;
  o.phonemes = {ph("t")};
  o.max_iterations = 30;
  const FitOutcome fit = fit_natural_data(data, baseline(), o);
  EXPECT_EQ(fit.measure, "RMS mm");
  ASSERT_EQ(fit.lines.size(), 1u);
  std::printf("/t/ contour: RMS %.3f -> %.3f mm in %d iterations, %zu targets changed\n", fit.lines[0].before, fit.lines[0].after,
              fit.lines[0].iterations, fit.changes.size());
  EXPECT_LT(fit.lines[0].after, fit.lines[0].before);
  EXPECT_LT(fit.lines[0].after, 0.4);
  ASSERT_FALSE(fit.changes.empty());
  for (const Change& c : fit.changes) {
    EXPECT_EQ(c.phoneme, ph("t"));
    EXPECT_EQ(c.field, Field::Target);
    EXPECT_EQ(baseline().parameters()[c.parameter].name.rfind("tongue_", 0), 0u) << baseline().parameters()[c.parameter].name;
    EXPECT_EQ(c.before, baseline().definition(ph("t"), c.parameter).target);
  }
  EXPECT_EQ(test::option_error([&] {
              NaturalFitOptions bad;
              bad.phonemes = {ph("s")};
              fit_natural_data(data, baseline(), bad);
            }),
            "phonemes: /s/ is not in contours mri.csv");
  EXPECT_EQ(test::option_error([&] {
              NaturalFitOptions bad;
              bad.max_iterations = 0;
              fit_natural_data(data, baseline(), bad);
            }),
            "max_iterations: must be at least 1, got 0");
}

TEST(NaturalData, AnUltrasoundCloudOfKIsShownAndFitted) {
  const test::TempDir dir("natural_surfaces");
  const head::Head head(baseline());
  const head::TongueModel model(head);
  std::mt19937_64 rng(9);
  const std::vector<glm::dvec3> pts = training::synthetic_tongue_points(
      model, training::hidden_tongue_values(baseline(), ph("k"), 0.25, rng), training::TongueDataKind::UpperSurface, {}, rng);
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(pts.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const glm::dvec3& p : pts) ply += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  dir.write("clouds/k.ply", ply);
  const NaturalData data = NaturalData::surfaces(dir / "clouds", head, std::nullopt);
  EXPECT_EQ(data.kind(), DataKind::Surfaces);
  ASSERT_NE(data.observation(ph("k")), nullptr);
  EXPECT_EQ(data.observation(ph("k"))->points_mm.size(), pts.size());
  NaturalFitOptions o;
  o.max_iterations = 30;
  const FitOutcome fit = fit_natural_data(data, baseline(), o);
  ASSERT_EQ(fit.lines.size(), 1u);
  std::printf("/k/ cloud of %zu points: RMS %.3f -> %.3f mm\n", pts.size(), fit.lines[0].before, fit.lines[0].after);
  EXPECT_LT(fit.lines[0].after, fit.lines[0].before);
  EXPECT_LT(fit.lines[0].after, 0.4);
}

TEST(NaturalData, EpgOfAWordAgainstALoweredTipRaisesDice) {
  const test::TempDir dir("natural_epg");
  const epg::ElectrodeLayout layout = epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path("reading62"));
  const epg::SyntheticEpg synthetic(baseline(), layout, {});
  const Segments segs = {{Phoneme::SIL, 0.0, 0.10}, {ph("t"), 0.10, 0.24}, {ph("iy"), 0.24, 0.46}, {Phoneme::SIL, 0.46, 0.56}};
  const Tracks tracks = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), segs, frame_times(0.56, 100));
  epg::write_epg_csv(dir / "tea.epg.csv", synthetic.record(tracks));
  write_segments_csv(dir / "tea.csv", segs);
  const NaturalData data = NaturalData::epg(dir / "tea.epg.csv", dir / "tea.csv", layout);
  EXPECT_EQ(data.kind(), DataKind::Epg);
  ASSERT_NE(data.epg_target(ph("t")), nullptr);
  EXPECT_EQ(data.epg_target(ph("t"))->contact.size(), layout.electrodes.size());

  ParameterSet start = baseline();
  const std::size_t tip = start.index_of("tongue_tip_height").value();
  for (const Phoneme q : all_phonemes()) {
    Definition d = start.definition(q, tip);
    d.target = std::max(d.target - 0.3 * start.parameters()[tip].range(), start.parameters()[tip].min);
    start.set_definition(q, tip, d);
  }
  NaturalFitOptions o;
  o.phonemes = {ph("t")};
  o.parameters = {"tongue_tip_height"};
  o.max_iterations = 10;
  const FitOutcome fit = fit_natural_data(data, start, o);
  EXPECT_EQ(fit.measure, "Dice");
  ASSERT_EQ(fit.lines.size(), 1u);
  std::printf("/t/ of 'tea': Dice %.3f -> %.3f\n", fit.lines[0].before, fit.lines[0].after);
  EXPECT_GT(fit.lines[0].after, fit.lines[0].before);
  ASSERT_EQ(fit.changes.size(), 1u);
  EXPECT_EQ(fit.changes[0].parameter, tip);
  EXPECT_GT(fit.changes[0].after, fit.changes[0].before);

  // Another layout's recording is refused naming the file.
  const epg::ElectrodeLayout other = epg::ElectrodeLayout::load(epg::ElectrodeLayout::bundled_path("palatometer96"));
  EXPECT_EQ(test::error_of([&] { NaturalData::epg(dir / "tea.epg.csv", dir / "tea.csv", other); }),
            (dir / "tea.epg.csv").string() + ": its electrode columns are not those of layout 'palatometer96' in layout order");
}

}  // namespace
}  // namespace vl::workbench
