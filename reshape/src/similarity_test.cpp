// The landmarks' similarity (Umeyama) and Shepard interpolation on cases with known answers.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "visemelab/reshape/shepard.hpp"
#include "visemelab/reshape/similarity.hpp"

namespace vl::reshape {
namespace {

glm::dmat3 rotation(double angle_rad, glm::dvec3 axis) {
  axis = glm::normalize(axis);
  const double c = std::cos(angle_rad), s = std::sin(angle_rad), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return glm::dmat3(t * x * x + c, t * x * y + s * z, t * x * z - s * y, t * x * y - s * z, t * y * y + c, t * y * z + s * x,
                    t * x * z + s * y, t * y * z - s * x, t * z * z + c);
}

const std::vector<glm::dvec3> kPoints = {{0, 0, 0}, {25, 0, -8}, {-25, 0, -8}, {0, 30, 15}, {32, 62, -20}, {-32, 62, -20}, {0, -40, -10}, {72, 40, -100}};

TEST(Similarity, RecoversAKnownSimilarityExactly) {
  Similarity truth;
  truth.scale = 0.1;  // a head in centimetres
  truth.rotation = rotation(0.7, {0.3, 1.0, -0.2});
  truth.translation = {12.0, -3.5, 40.0};
  std::vector<glm::dvec3> to;
  for (const auto& p : kPoints) to.push_back(truth.apply(p));
  const Similarity fit = fit_similarity(kPoints, to);
  EXPECT_NEAR(fit.scale, 0.1, 1e-12);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(fit.rotation[c][r], truth.rotation[c][r], 1e-12);
  EXPECT_NEAR(glm::distance(fit.translation, truth.translation), 0.0, 1e-10);
  // The inverse maps back; composition is application in turn.
  const Similarity back = fit.inverse();
  for (const auto& p : kPoints) EXPECT_NEAR(glm::distance(back.apply(fit.apply(p)), p), 0.0, 1e-10);
  EXPECT_NEAR(glm::distance(back.after(fit).apply(kPoints[4]), kPoints[4]), 0.0, 1e-10);
}

TEST(Similarity, MirrorImagesGetTheBestRotationNotAReflection) {
  std::vector<glm::dvec3> mirrored;
  for (auto p : kPoints) mirrored.push_back({-p.x, p.y, p.z});
  const Similarity fit = fit_similarity(kPoints, mirrored);
  EXPECT_NEAR(glm::determinant(fit.rotation), 1.0, 1e-12);
}

TEST(Similarity, CollinearPointsAreRefused) {
  const std::vector<glm::dvec3> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}};
  EXPECT_THROW(fit_similarity(line, line), std::invalid_argument);
}

TEST(Shepard, InterpolatesExactlyAtTheDataAndIsFlatThere) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  const std::vector<glm::dvec3> d = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  const ShepardField f(p, d);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(f.at(p[k]), d[k]);
  // Flat at a data point (power 2): 0.01 mm away it has moved by well under 1e-3 of the range.
  EXPECT_NEAR(glm::distance(f.at({0.01, 0.0, 0.0}), d[0]), 0.0, 1e-5);
  // Far away: the mean.
  EXPECT_NEAR(glm::distance(f.at({1e6, 1e6, 0}), (d[0] + d[1] + d[2]) / 3.0), 0.0, 1e-4);
  // Between two points at equal distance from both and far from the third: their average, nearly.
  const glm::dvec3 mid = f.at({5, -200, 0});
  EXPECT_GT(mid.x, 0.3);
  EXPECT_GT(mid.y, 0.6);
}

}  // namespace
}  // namespace vl::reshape
