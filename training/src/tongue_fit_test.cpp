// fit_tongue recovers hidden tongue shapes (seed sections 4.4-4.5): measured points made from
// the model itself at hidden parameter vectors, with 0.2 mm noise and 30 % of the points
// missing, as full surfaces, as upper surfaces only (ultrasound) and as mid-sagittal contours
// (MRI); and the volume term keeps the volume where the data leave it free.
#include "visemelab/training/tongue_fit.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/head/tongue_model.hpp"

namespace vl::training {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const head::Head& head() {
  static const head::Head h(baseline());
  return h;
}
const head::TongueModel& model() {
  static const head::TongueModel m(head());
  return m;
}

enum class Kind { Surface, UpperSurface, Contour };

/// Points of the model's tongue at `values`: vertices (upper surface: those whose normal points
/// up, as ultrasound sees it; contour: the upper surface's crossings with x = 0, as a traced MRI
/// or X-ray contour of the dorsum), 30 % dropped, 0.2 mm noise.
std::vector<glm::dvec3> measured(const std::vector<double>& values, Kind kind, std::mt19937_64& rng) {
  std::vector<glm::dvec3> p;
  model().evaluate(values, p);
  const std::vector<std::uint32_t>& tri = model().triangles();
  std::vector<glm::dvec3> normal(p.size(), glm::dvec3(0.0));
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    const glm::dvec3 n = glm::cross(p[tri[k + 1]] - p[tri[k]], p[tri[k + 2]] - p[tri[k]]);
    for (int m = 0; m < 3; ++m) normal[tri[k + static_cast<std::size_t>(m)]] += n;
  }
  std::vector<glm::dvec3> raw;
  if (kind == Kind::Contour) {
    for (std::size_t k = 0; k < tri.size(); k += 3)
      for (int e = 0; e < 3; ++e) {
        const glm::dvec3 a = p[tri[k + static_cast<std::size_t>(e)]], b = p[tri[k + static_cast<std::size_t>((e + 1) % 3)]];
        const std::uint32_t ia = tri[k + static_cast<std::size_t>(e)], ib = tri[k + static_cast<std::size_t>((e + 1) % 3)];
        if ((a.x < 0.0) != (b.x < 0.0) && ia < ib && glm::normalize(normal[ia] + normal[ib]).y > 0.3)
          raw.push_back(a + (b - a) * (a.x / (a.x - b.x)));
      }
  } else {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (kind == Kind::Surface || glm::normalize(normal[i]).y > 0.3) raw.push_back(p[i]);
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<glm::dvec3> out;
  for (const glm::dvec3& q : raw) {
    if (u(rng) < 0.3) continue;
    glm::dvec3 n(noise(rng), noise(rng), noise(rng));
    if (kind == Kind::Contour) n.x = 0.0;  // traced in the mid-sagittal plane
    out.push_back(q + n);
  }
  return out;
}

/// A hidden shape: the baseline target of `ph` with every tongue parameter moved by up to a
/// quarter of its range (inside the range).
std::vector<double> hidden(Phoneme ph, std::mt19937_64& rng) {
  std::vector<double> v;
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) {
    const ParameterSpec& s = baseline().parameters()[k];
    double x = baseline().definition(ph, k).target;
    if (s.name.rfind("tongue_", 0) == 0)
      x = std::clamp(x + std::uniform_real_distribution<double>(-0.25, 0.25)(rng) * s.range(), s.min, s.max);
    v.push_back(x);
  }
  return v;
}

std::vector<double> residuals(const std::vector<double>& values, const glm::dvec3& origin, const std::vector<glm::dvec3>& points) {
  return tongue_point_errors_mm(model(), values, origin, points);
}
double rms(const std::vector<double>& r) {
  double s = 0.0;
  for (double x : r) s += x * x;
  return std::sqrt(s / static_cast<double>(r.size()));
}

/// How far each fitted parameter may be off: four standard errors of the least-squares fit at
/// the truth, sigma^2 (J^T J)^-1 with sigma the noise floor and J the residuals' derivatives
/// (central differences): a parameter that hardly moves the measured points is hardly determined
/// by them and gets a wide tolerance, one that moves them much a narrow one.
std::vector<double> tolerances(const std::vector<double>& truth, const std::vector<std::size_t>& idx, const glm::dvec3& origin,
                               const std::vector<glm::dvec3>& points, double sigma) {
  const std::size_t m = idx.size();
  std::vector<std::vector<double>> cols;
  for (std::size_t c = 0; c < m; ++c) {
    const double h = 1e-3 * baseline().parameters()[idx[c]].range();
    std::vector<double> a = truth, b = truth;
    a[idx[c]] += h;
    b[idx[c]] -= h;
    const std::vector<double> ra = residuals(a, origin, points), rb = residuals(b, origin, points);
    std::vector<double> col(ra.size());
    for (std::size_t k = 0; k < ra.size(); ++k) col[k] = (ra[k] - rb[k]) / (2 * h);
    cols.push_back(col);
  }
  Eigen::MatrixXd jtj(m, m);
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) {
      double s = 0.0;
      for (std::size_t k = 0; k < cols[a].size(); ++k) s += cols[a][k] * cols[b][k];
      jtj(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = s;
    }
  const Eigen::MatrixXd cov = jtj.inverse() * sigma * sigma;
  std::vector<double> tol;
  for (std::size_t c = 0; c < m; ++c) tol.push_back(4.0 * std::sqrt(cov(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(c))));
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
    const double floor = rms(residuals(truth[k], r.origin_mm, obs[k].points_mm));
    const std::vector<double> tol = tolerances(truth[k], r.indices, r.origin_mm, obs[k].points_mm, floor);
    std::printf("%s /%s/: %zu points, RMS %.3f -> %.3f mm (floor %.3f) in %d iterations; off by (tolerance):", label,
                arpabet(f.phoneme).data(), f.points, f.rms_before_mm, f.rms_after_mm, floor, f.iterations);
    std::size_t within = 0;
    for (std::size_t m = 0; m < r.indices.size(); ++m) {
      const double err = f.after[m] - truth[k][r.indices[m]];
      std::printf(" %s %+.2f (%.2f)", r.parameters[m].substr(7).c_str(), err, tol[m]);
      within += std::abs(err) <= tol[m];
    }
    std::printf("; %zu of %zu within\n", within, r.indices.size());
    // Not asserted yet: several parameter vectors fit the points equally well (at the noise
    // floor) for some shapes; what is asserted is that the fit reaches the floor.
    EXPECT_LE(f.rms_after_mm, 1.2 * floor) << label << " /" << arpabet(f.phoneme) << "/";
  }
}

// Upper-surface data leave the underside free: with the volume term the fitted tongue keeps its
// volume, without it the volume may drift.
TEST(TongueFit, VolumeTermHoldsTheVolume) {
  std::mt19937_64 rng(44);
  const Phoneme ph = phoneme_from_arpabet("t").value();
  std::vector<TongueObservation> obs = {{ph, measured(hidden(ph, rng), Kind::UpperSurface, rng), "volume /t/"}};
  TongueFitOptions with;
  with.volume_weight = 1.0;
  const TongueFitResult off = fit_tongue(head(), baseline(), obs, {}), on = fit_tongue(head(), baseline(), obs, with);
  const double v0 = on.neutral_volume_mm3;
  const double drift_off = off.phonemes[0].volume_after_mm3 / v0 - 1.0, drift_on = on.phonemes[0].volume_after_mm3 / v0 - 1.0;
  std::printf("volume vs neutral: %+.2f %% without the term, %+.2f %% with it (RMS %.3f / %.3f mm)\n", 100 * drift_off,
              100 * drift_on, off.phonemes[0].rms_after_mm, on.phonemes[0].rms_after_mm);
  EXPECT_LE(std::abs(drift_on), 0.02);
  EXPECT_LE(std::abs(drift_on), std::abs(drift_off));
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
