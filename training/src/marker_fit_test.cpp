// Stage 1: markers generated from the canonical head at known parameters, moved by a random
// rigid head motion, a global similarity and noise, give back the parameters.
#include "visemelab/training/marker_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <set>
#include <unistd.h>

#include <Eigen/Geometry>

#include "visemelab/common/error.hpp"
#include "visemelab/test/error_of.hpp"
#include "visemelab/synthesis/head_parameters.hpp"
#include "visemelab/synthesis/sides.hpp"
#include "visemelab/training/synthetic_markers.hpp"

namespace vl::training {
namespace {

ParameterSet baseline() { return ParameterSet::load(ParameterSet::bundled_path("baseline")); }

struct Scenario {
  ParameterSet set = baseline();
  head::Head head{set};
  SyntheticMarkerTake take;
  MarkerPoints& points;
  MarkerRecording& rec;
  std::vector<std::vector<double>>& truth;
  Scenario(std::size_t frames, double noise_mm)
      : take(synthetic_marker_take(head, set, frames, noise_mm, 17)), points(take.points), rec(take.recording), truth(take.truth) {}
};

constexpr double kNoiseMm = 0.02;  // per coordinate (Optotrak-class accuracy is ~0.1 mm)

/// Every fitted track against the truth. Tolerance: RMS over frames of the error within 1.5 %
/// of the parameter's range for the parameters that move the markers a lot, 6 % for the rest
/// (lip rounding/retraction/roll, tuck, cheek hollow, philtrum indent: sub-millimetre marker
/// effects; the error is noise amplified by the conditioning: parameters whose marker effects
/// nearly coincide, e.g. cheek hollow and lip retraction on a 17-marker layout, spread the noise
/// most). A side (<name>_left, <name>_right) is held to its parameter's tolerance. Returns the
/// worst RMS.
double expect_tracks_recovered(const MarkerFitResult& r, const ParameterSet& set, const std::vector<std::vector<double>>& truth) {
  double worst = 0.0;
  for (std::size_t c = 0; c < r.tracks.columns(); ++c) {
    const std::size_t k = *set.index_of(r.tracks.names[c]);
    const double range = set.parameters()[k].range();
    double sq = 0.0, most = 0.0;
    for (std::size_t f = 0; f < r.tracks.frames(); ++f) {
      const double e = std::abs(r.tracks.value(f, c) - truth[f][k]) / range;
      sq += e * e;
      most = std::max(most, e);
    }
    const double rms = std::sqrt(sq / static_cast<double>(r.tracks.frames()));
    std::cout << r.tracks.names[c] << " error RMS " << 100 * rms << "%, max " << 100 * most << "% of range\n";
    worst = std::max(worst, rms);
    const std::string base = match_head_parameter(r.tracks.names[c]).parameter ? std::string(match_head_parameter(r.tracks.names[c]).parameter->name)
                                                                                 : r.tracks.names[c];
    const bool strong = std::set<std::string>{"jaw_rotation", "jaw_thrust", "mouth_width", "lip_protrusion", "upper_lip_raise",
                                              "lower_lip_raise"}.count(base) > 0;
    EXPECT_LT(rms, strong ? 0.015 : 0.06) << r.tracks.names[c];
  }
  return worst;
}

TEST(TrainingMarkerFit, RecoversParametersThroughHeadMotionAndAlignment) {
  Scenario sc(30, kNoiseMm);
  MarkerFitResult r = fit_markers(sc.head, sc.set, sc.rec, sc.points, {});
  ASSERT_EQ(r.tracks.frames(), 30u);
  EXPECT_FALSE(r.tracks.column_of("tongue_tip_height").has_value());  // moves no skin marker
  EXPECT_NEAR(r.alignment.scale, 1.0 / 1.07, 1e-3);
  const double worst = expect_tracks_recovered(r, sc.set, sc.truth);
  EXPECT_GE(r.tracks.columns(), 10u);
  // The residual floor is above the marker noise alone (~0.035 mm): reference-marker noise
  // enters through every frame's rigid fit and the first frame's through the alignment. Bound:
  // 15x the per-coordinate noise (measured: up to 0.21 mm); a wrong fit is millimetres off.
  for (double res : r.residual_rms_mm) EXPECT_LT(res, 15.0 * kNoiseMm);
  std::cout << "worst " << 100 * worst << "%, iterations " << r.iterations << "\n";
}

// The two-sided stage-1 fit (seed section 7; fit-markers --sides): one jaw, the lips and cheeks
// per side. A generated asymmetric talker (each side's parameters walk on their own), seen by
// the 29-marker layout (each lip's halves apart; with the 17 markers the lower lip's roll per
// side was 26 % of its range off), is recovered within the tolerances of the symmetric fit.
TEST(TrainingMarkerFit, RecoversAnAsymmetricTalkerSideBySide) {
  const ParameterSet set = with_sides(baseline());
  const head::Head head(set);
  const SyntheticMarkerTake take = synthetic_marker_take(head, set, 30, kNoiseMm, 23, MarkerLayout::BothSides);
  // The talker is asymmetric: its upper lip's two sides differ by millimetres.
  const std::size_t l = set.index_of("upper_lip_raise_left").value(), rt = set.index_of("upper_lip_raise_right").value();
  double apart = 0.0;
  for (const auto& frame : take.truth) apart = std::max(apart, std::abs(frame[l] - frame[rt]));
  EXPECT_GT(apart, 1.0);
  const MarkerFitResult r = fit_markers(head, set, take.recording, take.points, {});
  ASSERT_EQ(r.tracks.frames(), 30u);
  EXPECT_EQ(r.tracks.columns(), 21u);  // the seed's 10 + 10 + 1: jaw rotation and thrust, philtrum, 9 x 2 sides
  EXPECT_TRUE(r.tracks.column_of("upper_lip_raise_right").has_value());
  EXPECT_FALSE(r.tracks.column_of("jaw_rotation_left").has_value());
  const double worst = expect_tracks_recovered(r, set, take.truth);
  for (double res : r.residual_rms_mm) EXPECT_LT(res, 15.0 * kNoiseMm);
  std::cout << "two-sided: worst " << 100 * worst << "%, iterations " << r.iterations << "\n";
}

TEST(TrainingMarkerFit, ExactWithoutNoise) {
  Scenario sc(8, 0.0);
  MarkerFitResult r = fit_markers(sc.head, sc.set, sc.rec, sc.points, {});
  for (std::size_t c = 0; c < r.tracks.columns(); ++c) {
    const std::size_t k = *sc.set.index_of(r.tracks.names[c]);
    for (std::size_t f = 0; f < r.tracks.frames(); ++f)
      EXPECT_NEAR(r.tracks.value(f, c), sc.truth[f][k], 2e-3 * sc.set.parameters()[k].range()) << r.tracks.names[c] << " frame " << f;
  }
  for (double res : r.residual_rms_mm) EXPECT_LT(res, 1e-3);
}

// The fit's evaluation path (head::VertexSubset) against the whole-mesh one (Head::deform per
// evaluation): the same floats, so the same Ceres run and the same tracks, with vertex markers
// and with triangle-point markers (their three corners and interpolated normal).
TEST(TrainingMarkerFit, MarkerVerticesOnlyGiveTheWholeMeshTracks) {
  Scenario sc(8, kNoiseMm);
  MarkerPoints with_triangles = sc.points;
  const head::HeadMesh& mesh = sc.head.neutral();
  int converted = 0;
  for (auto& p : with_triangles.points) {
    if (!p.vertex || !p.fit || (p.marker != "lip_lower" && p.marker != "corner_r" && p.marker != "chin")) continue;
    for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
      if (mesh.indices[3 * t] == *p.vertex) {  // a triangle at the vertex, the point near it
        p.vertex.reset();
        p.triangle = t;
        p.barycentric = {0.6, 0.25, 0.15};
        ++converted;
        break;
      }
  }
  ASSERT_EQ(converted, 3);
  for (const MarkerPoints* points : {&sc.points, &with_triangles}) {
    MarkerFitOptions whole;
    whole.deform_whole_mesh = true;
    const MarkerFitResult a = fit_markers(sc.head, sc.set, sc.rec, *points, {});
    const MarkerFitResult b = fit_markers(sc.head, sc.set, sc.rec, *points, whole);
    ASSERT_EQ(a.tracks.names, b.tracks.names);
    ASSERT_EQ(a.tracks.values.size(), b.tracks.values.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.tracks.values.size(); ++i) worst = std::max(worst, std::abs(a.tracks.values[i] - b.tracks.values[i]));
    EXPECT_LE(worst, 1e-9);
    for (std::size_t f = 0; f < a.residual_rms_mm.size(); ++f) EXPECT_NEAR(a.residual_rms_mm[f], b.residual_rms_mm[f], 1e-9);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_GT(a.iterations, 0);
  }
  // marker_positions on the deformed mesh is what both paths compute per evaluation.
  std::vector<double> values;
  for (const auto& p : sc.set.parameters()) values.push_back(p.neutral);
  values[*sc.set.index_of("lower_lip_raise")] = sc.set.parameters()[*sc.set.index_of("lower_lip_raise")].max;
  head::HeadMesh deformed = mesh;
  sc.head.deform(values, deformed);
  const auto moved = marker_positions(deformed, with_triangles.points);
  const auto rest = marker_positions(mesh, with_triangles.points);
  EXPECT_GT((moved[1] - rest[1]).norm(), 1.0);  // lip_lower (a triangle point) rises
}

TEST(TrainingMarkerFit, RoundTripsFilesAndReportsBadInput) {
  Scenario sc(3, 0.0);
  const auto dir = std::filesystem::temp_directory_path() / ("vl_markers_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_markers_csv(dir / "m.csv", sc.rec);
  write_marker_points(dir / "p.json", sc.points);
  const auto rec = read_markers_csv(dir / "m.csv");
  const auto pts = read_marker_points(dir / "p.json");
  ASSERT_EQ(rec.markers, sc.rec.markers);
  EXPECT_NEAR((*rec.positions_mm[2][3] - *sc.rec.positions_mm[2][3]).norm(), 0.0, 1e-12);
  EXPECT_EQ(pts.points.size(), sc.points.points.size());
  EXPECT_TRUE(pts.find("head_2")->reference);
  EXPECT_FALSE(pts.find("brow")->fit);

  MarkerPoints bad = sc.points;
  bad.points[0].vertex = 99999999;
  EXPECT_THROW(fit_markers(sc.head, sc.set, sc.rec, bad, {}), InputError);
  MarkerRecording missing = sc.rec;
  missing.positions_mm[1][missing.markers.size() - 1].reset();  // a reference marker drops out
  try {
    fit_markers(sc.head, sc.set, missing, sc.points, {});
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("head_3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_marker_points(R"({"format":"visemelab.marker-points.v1","markers":{"a":{"triangle":3,"barycentric":[0.5,0.6,0]}}})", "p.json"), InputError);
  EXPECT_THROW(parse_markers_csv("time_s,marker,x_mm,y_mm,z_mm\n0,a,1,2,3\n0,a,1,2,3\n", "m.csv"), InputError);
  // A "format" that is not a string is an input error, not a JSON type_error (a fuzz finding).
  EXPECT_THROW(parse_marker_points(R"({"format": {"cix": {"triangle": -6}}})", "p.json"), InputError);
  MarkerFitOptions o;
  o.reference_markers = {"nope"};
  EXPECT_EQ(test::option_error([&] { fit_markers(sc.head, sc.set, sc.rec, sc.points, o); }),
            "reference_markers: marker 'nope' is not in " + sc.rec.source);
  o.reference_markers = {};
  o.parameters = {"eyebrow_raise"};
  EXPECT_EQ(test::option_error([&] { fit_markers(sc.head, sc.set, sc.rec, sc.points, o); }),
            "parameters: 'eyebrow_raise' is not a parameter of the set");
  o.parameters = {};
  o.max_iterations = 0;
  EXPECT_EQ(test::option_error([&] { fit_markers(sc.head, sc.set, sc.rec, sc.points, o); }),
            "max_iterations: must be at least 1, got 0");
  o.max_iterations = 50;
  o.min_effect_mm = std::nan("");
  EXPECT_EQ(test::option_error([&] { o.validate(); }), "min_effect_mm: must be a finite number >= 0");
  EXPECT_EQ(test::option_error([] { MarkerFitOptions().validate(); }), "(accepted)");
}

}  // namespace
}  // namespace vl::training
