// fit_tongue recovers hidden tongue shapes (seed sections 4.4-4.5): measured points made from
// the model itself at hidden parameter vectors, with 0.2 mm noise and 30 % of the points
// missing, as full surfaces, as upper surfaces only (ultrasound) and as mid-sagittal contours
// (MRI); and the volume term keeps the volume where the data leave it free.
#include "tongue_test_fixtures.hpp"
#include "visemelab/training/tongue_fit.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/head/tongue_model.hpp"
#include "visemelab/training/synthetic_tongue.hpp"

namespace vl::training {
namespace {

using testing::baseline;
using testing::head;
using testing::model;

using Kind = TongueDataKind;

std::vector<glm::dvec3> measured(const std::vector<double>& values, Kind kind, std::mt19937_64& rng) {
  return synthetic_tongue_points(model(), values, kind, {}, rng);
}
std::vector<double> hidden(Phoneme ph, std::mt19937_64& rng) { return hidden_tongue_values(baseline(), ph, 0.25, rng); }

std::vector<double> residuals(const std::vector<double>& values, const glm::dvec3& origin, const std::vector<glm::dvec3>& points) {
  return tongue_point_errors_mm(model(), values, origin, points);
}
double rms(const std::vector<double>& r) {
  double s = 0.0;
  for (double x : r) s += x * x;
  return std::sqrt(s / static_cast<double>(r.size()));
}

/// How far each fitted parameter may be off, from its influence on the measured surface: the
/// error that moves the surface the data sample by the noise sigma (0.2 mm) in RMS, along its
/// normal, even with the other parameters compensating as well as they can. With J the
/// normal movement of every exact sample of that kind of data per unit of each parameter (at
/// the truth; the model's exact derivatives), the part of column m that the other columns cannot
/// reproduce has squared norm 1 / [(J^T J)^-1]_mm, so
///   tol_m = sigma sqrt(n [(J^T J)^-1]_mm).
/// A parameter the data hardly see (a contour's sides) gets a tolerance wider than its range:
/// undetermined, reported and not checked.
std::vector<double> tolerances(const std::vector<double>& truth, const std::vector<std::size_t>& idx, Kind kind) {
  const std::vector<TongueSample> samples = tongue_surface_samples(model(), truth, kind);
  std::vector<glm::dvec3> p, d;
  model().evaluate(truth, idx, p, d);
  const auto m = static_cast<Eigen::Index>(idx.size()), n = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd j(n, m);
  for (Eigen::Index k = 0; k < n; ++k) {
    const TongueSample& s = samples[static_cast<std::size_t>(k)];
    for (Eigen::Index c = 0; c < m; ++c) {
      const auto col = static_cast<std::size_t>(c), mc = idx.size();
      const glm::dvec3 move = (1.0 - s.t) * d[s.a * mc + col] + s.t * d[s.b * mc + col];
      j(k, c) = glm::dot(s.normal, move);
    }
  }
  const Eigen::MatrixXd cov = (j.transpose() * j).completeOrthogonalDecomposition().pseudoInverse();
  const double sigma = SyntheticTongueOptions{}.noise_mm;
  std::vector<double> tol;
  for (Eigen::Index c = 0; c < m; ++c)
    tol.push_back(j.col(c).norm() < 1e-9 ? std::numeric_limits<double>::infinity() : sigma * std::sqrt(static_cast<double>(n) * cov(c, c)));
  return tol;
}

void recovery(Kind kind, const char* label, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<TongueObservation> obs;
  std::vector<std::vector<double>> truth;
  for (const char* name : {"t", "k", "s", "iy", "aa", "l"}) {
    const Phoneme ph = phoneme_from_arpabet(name).value();
    truth.push_back(hidden(ph, rng));
    obs.push_back({ph, measured(truth.back(), kind, rng), std::string(label) + " " + name});
  }
  const TongueFitOptions options;
  const TongueFitResult r = fit_tongue(head(), baseline(), obs, options);
  ASSERT_EQ(r.phonemes.size(), obs.size());
  for (std::size_t k = 0; k < obs.size(); ++k) {
    const PhonemeTongueFit& f = r.phonemes[k];
    // The noise floor: the fit's RMS (over the points whose ray meets the tongue) at the truth.
    std::size_t missed_at_truth = 0;
    const std::vector<double> at_truth = tongue_point_errors_mm(model(), truth[k], r.origin_mm, obs[k].points_mm, &missed_at_truth);
    const double floor = rms(at_truth) * std::sqrt(static_cast<double>(at_truth.size()) / static_cast<double>(at_truth.size() - missed_at_truth));
    const std::vector<double> tol = tolerances(truth[k], r.indices, kind);
    std::printf("%s /%s/: %zu points, RMS %.3f -> %.3f mm (floor %.3f), rays missing %zu (at the truth %zu), in %d iterations; off by (tolerance):",
                label, arpabet(f.phoneme).data(), f.points, f.rms_before_mm, f.rms_after_mm, floor, f.points_unmatched, missed_at_truth,
                f.iterations);
    std::size_t within = 0, undetermined = 0;
    for (std::size_t m = 0; m < r.indices.size(); ++m) {
      const double err = f.after[m] - truth[k][r.indices[m]];
      const bool seen = tol[m] < baseline().parameters()[r.indices[m]].range();
      std::printf(" %s %+.2f (%.2f%s)", r.parameters[m].substr(7).c_str(), err, tol[m], seen ? "" : ", undetermined");
      within += std::abs(err) <= tol[m];
      undetermined += !seen;
      if (seen) {
        EXPECT_LE(std::abs(err), tol[m]) << label << " /" << arpabet(f.phoneme) << "/ " << r.parameters[m];
      }
    }
    std::printf("; %zu of %zu within, %zu undetermined\n", within, r.indices.size(), undetermined);
    // At the noise floor within 1.2x, and explaining nearly as many points as the truth does (a
    // shape that ends before the data lowers its RMS by leaving points out; rays near the
    // silhouette, as seen from the origin, miss or meet by 0.2 mm of noise: 5 % of the points).
    EXPECT_LE(f.rms_after_mm, 1.2 * floor) << label << " /" << arpabet(f.phoneme) << "/";
    EXPECT_LE(static_cast<double>(f.points_unmatched), static_cast<double>(missed_at_truth) + 0.05 * static_cast<double>(f.points))
        << label << " /" << arpabet(f.phoneme) << "/";
  }
}

// The solver's Jacobian against central differences: of the distance along each ray (r / cos a),
// times the cosine at the point of evaluation, which the solver holds fixed within a step.
TEST(TongueFit, CycleJacobianMatchesDifferences) {
  std::mt19937_64 rng(40);
  const Phoneme k = phoneme_from_arpabet("k").value();
  const std::vector<double> truth = hidden(k, rng);
  const std::vector<glm::dvec3> pts = measured(truth, Kind::UpperSurface, rng);
  std::vector<std::size_t> idx;
  for (std::size_t c = 0; c < baseline().parameter_count(); ++c)
    if (baseline().parameters()[c].name.rfind("tongue_", 0) == 0) idx.push_back(c);
  const glm::dvec3 origin = default_tongue_fit_origin_mm(model(), baseline());
  std::vector<double> r, jac;
  tongue_fit_cycle(model(), truth, idx, origin, pts, r, jac);
  ASSERT_EQ(jac.size(), pts.size() * idx.size());
  const std::vector<double> plain = residuals(truth, origin, pts);
  ASSERT_EQ(r.size(), plain.size());
  for (std::size_t q = 0; q < r.size(); ++q) EXPECT_NEAR(r[q], plain[q], 1e-9);
  std::vector<double> facing;
  tongue_point_errors_mm(model(), truth, origin, pts, nullptr, &facing);
  for (std::size_t m = 0; m < idx.size(); ++m) {
    const double h = 1e-4 * baseline().parameters()[idx[m]].range();
    std::vector<double> a = truth, b = truth;
    a[idx[m]] += h;
    b[idx[m]] -= h;
    std::vector<double> fa, fb;
    const std::vector<double> ra = tongue_point_errors_mm(model(), a, origin, pts, nullptr, &fa),
                              rb = tongue_point_errors_mm(model(), b, origin, pts, nullptr, &fb);
    double diff = 0.0, norm = 0.0;
    for (std::size_t q = 0; q < pts.size(); ++q) {
      if (facing[q] == 0.0 || fa[q] == 0.0 || fb[q] == 0.0) continue;
      const double numeric = facing[q] * (ra[q] / fa[q] - rb[q] / fb[q]) / (2 * h);
      diff += (jac[q * idx.size() + m] - numeric) * (jac[q * idx.size() + m] - numeric);
      norm += numeric * numeric;
    }
    EXPECT_LT(std::sqrt(diff / norm), 0.05) << baseline().parameters()[idx[m]].name;
  }
}

double volume_at(const std::vector<double>& values) {
  std::vector<glm::dvec3> p;
  model().evaluate(values, p);
  return head::closed_volume_mm3(p, model().triangles());
}

// Where the data define the volume (a whole surface), the fit with the volume term keeps the data's
// volume within 2 %. Where they do not (a mid-sagittal contour says nothing of the tongue's
// width, tip thinning, groove or sides), the volume is free to drift without the term, and the
// term holds it at the neutral tongue's (the tongue is muscle: its volume is conserved).
TEST(TongueFit, VolumeTermHoldsTheVolume) {
  std::mt19937_64 rng(44);
  const Phoneme ph = phoneme_from_arpabet("t").value();
  const std::vector<double> truth = hidden(ph, rng);
  TongueFitOptions with;
  with.volume_weight = 1.0;
  const std::vector<TongueObservation> surface = {{ph, measured(truth, Kind::Surface, rng), "volume surface /t/"}};
  const TongueFitResult s_on = fit_tongue(head(), baseline(), surface, with);
  const double v_truth = volume_at(truth), v0 = s_on.neutral_volume_mm3;
  const double surface_off_truth = s_on.phonemes[0].volume_after_mm3 / v_truth - 1.0;
  std::printf("whole surface, term on: volume %+.2f %% from the data's (data %+.2f %% from neutral)\n", 100 * surface_off_truth,
              100 * (v_truth / v0 - 1.0));
  EXPECT_LE(std::abs(surface_off_truth), 0.02);

  // The front half of a contour (the tip and blade, as a traced X-ray often shows only) with the
  // root and the dorsum far from the truth: nothing in the data pulls them back.
  std::vector<TongueObservation> contour = {{ph, {}, "volume contour /t/"}};
  for (const glm::dvec3& q : measured(truth, Kind::Contour, rng))
    if (q.z > -40.0) contour[0].points_mm.push_back(q);
  ParameterSet start = baseline();
  for (const char* name : {"tongue_root_advance", "tongue_dorsum_bunch"}) {
    const std::size_t k = start.index_of(name).value();
    Definition d = start.definition(ph, k);
    d.target = start.parameters()[k].max;
    start.set_definition(ph, k, d);
  }
  const TongueFitResult off = fit_tongue(head(), start, contour, {}), on = fit_tongue(head(), start, contour, with);
  const double drift_off = off.phonemes[0].volume_after_mm3 / v0 - 1.0, drift_on = on.phonemes[0].volume_after_mm3 / v0 - 1.0;
  std::printf("front half of a contour, root and dorsum started at their maxima: volume %+.2f %% from neutral without the term, %+.2f %% with it (RMS %.3f / %.3f mm)\n",
              100 * drift_off, 100 * drift_on, off.phonemes[0].rms_after_mm, on.phonemes[0].rms_after_mm);
  EXPECT_GE(std::abs(drift_off), 0.03) << "the contour pinned the volume: the test shows nothing";
  EXPECT_LE(std::abs(drift_on), 0.02);
  // The term holds the volume without spoiling the fit: the parameters the contour does not
  // define take it up.
  EXPECT_LE(on.phonemes[0].rms_after_mm, 1.2 * off.phonemes[0].rms_after_mm);
}

TEST(TongueFit, RefusesBadObservationsNamingTheSource) {
  std::mt19937_64 rng(45);
  const Phoneme t = phoneme_from_arpabet("t").value();
  std::vector<TongueObservation> obs = {{t, measured(hidden(t, rng), Kind::Contour, rng), "a.csv"}, {t, {{0, 0, 0}}, "b.csv"}};
  try {
    fit_tongue(head(), baseline(), obs, {});
    ADD_FAILURE() << "accepted a phoneme twice";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/t/ is given twice"), std::string::npos) << e.what();
  }
  obs.pop_back();
  obs[0].points_mm.resize(3);
  try {
    fit_tongue(head(), baseline(), obs, {});
    ADD_FAILURE() << "accepted 3 points";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 points, fewer than the 9 parameters fitted"), std::string::npos) << e.what();
  }
  TongueFitOptions bad;
  bad.parameters = {"tongue_curl"};
  try {
    fit_tongue(head(), baseline(), obs, bad);
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "parameters");
  }
}

TEST(TongueFit, RecoversHiddenShapesFromSurfaces) { recovery(Kind::Surface, "surface", 41); }
TEST(TongueFit, RecoversHiddenShapesFromUpperSurfaces) { recovery(Kind::UpperSurface, "upper surface", 42); }
TEST(TongueFit, RecoversHiddenShapesFromMidSagittalContours) { recovery(Kind::Contour, "contour", 43); }

}  // namespace
}  // namespace vl::training
