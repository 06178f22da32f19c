// TongueModel against Head::deform (positions before the collision pass, to float precision)
// and against central differences (derivatives), and closed_volume_mm3 against the head's own
// tongue volume.
#include "visemelab/head/tongue_model.hpp"

#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "head_impl.hpp"
#include "roof_testing.hpp"

namespace vl::head {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const Head& head() {
  static const Head h(baseline());
  return h;
}

std::vector<double> random_values(std::mt19937_64& rng) {
  std::vector<double> v;
  for (const ParameterSpec& p : baseline().parameters()) v.push_back(std::uniform_real_distribution<double>(p.min, p.max)(rng));
  return v;
}

TEST(TongueModel, PositionsAreHeadDeformBeforeCollision) {
  const TongueModel model(head());
  EXPECT_GE(model.vertex_count(), 2000u);
  std::mt19937_64 rng(14);
  std::vector<glm::dvec3> p;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> v = random_values(rng);
    model.evaluate(v, p);
    const std::vector<glm::vec3> ref = testing::tongue_before_collision(head(), v);
    ASSERT_EQ(ref.size(), p.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) worst = std::max(worst, glm::distance(p[i], glm::dvec3(ref[i])));
    EXPECT_LT(worst, 2e-4) << "vector " << k;  // Head::deform works in floats
  }
}

TEST(TongueModel, DerivativesMatchCentralDifferences) {
  const TongueModel model(head());
  std::mt19937_64 rng(15);
  std::vector<std::size_t> params;
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) {
    const std::string& name = baseline().parameters()[k].name;
    if (name.rfind("tongue_", 0) == 0 || name == "jaw_rotation" || name == "jaw_thrust") params.push_back(k);
  }
  ASSERT_GE(params.size(), 10u);
  std::vector<glm::dvec3> p, jac, plus, minus, none;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> v = random_values(rng);
    model.evaluate(v, params, p, jac);
    for (std::size_t m = 0; m < params.size(); ++m) {
      const double h = 1e-4 * (baseline().parameters()[params[m]].max - baseline().parameters()[params[m]].min);
      std::vector<double> a = v, b = v;
      a[params[m]] += h;
      b[params[m]] -= h;
      model.evaluate(a, plus);
      model.evaluate(b, minus);
      double worst = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec3 fd = (plus[i] - minus[i]) / (2.0 * h);
        worst = std::max(worst, glm::length(fd - jac[i * params.size() + m]));
        scale = std::max(scale, glm::length(fd));
      }
      EXPECT_LT(worst, 1e-6 * std::max(1.0, scale)) << baseline().parameters()[params[m]].name;
    }
  }
}

TEST(TongueModel, VolumeIsTheHeadsAndItsGradientIsExact) {
  const TongueModel model(head());
  std::vector<glm::dvec3> p, grad;
  model.evaluate(head().impl().neutral_values, p);
  const double v = closed_volume_mm3(p, model.triangles(), &grad);
  EXPECT_NEAR(v, tongue_volume_mm3(head(), head().neutral()), 1e-3 * v);
  // Moving one vertex along its gradient changes the volume by |g|^2 per unit step.
  const std::size_t i = p.size() / 3;
  std::vector<glm::dvec3> q = p;
  q[i] += 1e-3 * grad[i];
  EXPECT_NEAR(closed_volume_mm3(q, model.triangles()) - v, 1e-3 * glm::dot(grad[i], grad[i]), 1e-9 * v);
}

TEST(TongueModel, RefusesValuesOfAnotherSet) {
  const TongueModel model(head());
  std::vector<glm::dvec3> p;
  EXPECT_THROW(model.evaluate(std::vector<double>(3, 0.0), p), std::invalid_argument);
}

}  // namespace
}  // namespace vl::head
