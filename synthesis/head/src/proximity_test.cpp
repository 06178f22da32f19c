// ProximitySensors and the point-triangle distance: exact values on hand-placed cases, a random
// comparison with dense sampling of the triangle, and contact on a tessellated plane.
#include "visemelab/head/proximity.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "visemelab/common/error.hpp"

namespace vl::head {
namespace {

using glm::dvec3;

TEST(HeadProximity, DistanceToTheInteriorIsTheHeightAboveThePlane) {
  EXPECT_DOUBLE_EQ(point_triangle_distance_mm({0.2, 0.2, 3.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 3.0);
  EXPECT_DOUBLE_EQ(point_triangle_distance_mm({0.2, 0.2, -3.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 3.0);
}

TEST(HeadProximity, DistanceBeyondAnEdgeOrACornerIsToThatEdgeOrCorner) {
  // Below the edge y = 0, 2 mm out and 1 mm up: sqrt(4 + 1).
  EXPECT_NEAR(point_triangle_distance_mm({0.5, -2.0, 1.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(5.0), 1e-12);
  // Past the corner (1, 0, 0) along +x.
  EXPECT_NEAR(point_triangle_distance_mm({4.0, -1.0, 0.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(10.0), 1e-12);
  // Beyond the hypotenuse x + y = 1, in the plane.
  EXPECT_NEAR(point_triangle_distance_mm({1.0, 1.0, 0.0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(0.5), 1e-12);
}

TEST(HeadProximity, DegenerateTriangleIsItsLongestEdge) {
  EXPECT_NEAR(point_triangle_distance_mm({1.0, 2.0, 0.0}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}), 2.0, 1e-12);
  EXPECT_NEAR(point_triangle_distance_mm({0.0, 0.0, 5.0}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}), std::sqrt(1 + 1 + 16.0), 1e-12);
}

TEST(HeadProximity, DistanceAgreesWithDenseSamplingOfTheTriangle) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int k = 0; k < 200; ++k) {
    const dvec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng)), p(u(rng), u(rng), u(rng));
    const double exact = point_triangle_distance_mm(p, a, b, c);
    double sampled = 1e300;
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double s = double(i) / n, t = double(j) / n;
        sampled = std::min(sampled, glm::length(p - (a + s * (b - a) + t * (c - a))));
      }
    // Sampling can only overestimate; with 1/200 steps over a <= 17 mm triangle by <= ~0.1 mm.
    EXPECT_LE(exact, sampled + 1e-9) << "case " << k;
    EXPECT_NEAR(exact, sampled, 0.12) << "case " << k;
  }
}

// A 10 x 10 mm plane at y = 0 in 1 mm squares (two triangles each).
struct Plane {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  Plane() {
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j) positions.emplace_back(float(i), 0.0f, float(j));
    auto at = [](int i, int j) { return static_cast<std::uint32_t>(i * 11 + j); };
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  }
};

TEST(HeadProximity, SensorsWithinTheDistanceAreTouched) {
  const Plane plane;
  ProximitySensors sensors({{5.3f, 0.4f, 5.7f},     // above the middle, 0.4 mm: touched
                            {5.3f, 0.6f, 5.7f},     // 0.6 mm: not
                            {5.0f, -0.45f, 5.0f},   // below, on a vertex: touched
                            {10.3f, 0.3f, 5.0f},    // beyond the edge x = 10: sqrt(0.09 + 0.09) = 0.42
                            {10.4f, 0.4f, 5.0f},    // sqrt(0.32) = 0.57: not
                            {30.0f, 0.0f, 0.0f}},   // far away
                           {.contact_distance_mm = 0.5});
  std::vector<bool> contact;
  sensors.sense(plane.positions, plane.indices, contact);
  EXPECT_EQ(contact, (std::vector<bool>{true, false, true, true, false, false}));
  const std::vector<double> d = sensors.distances_mm(plane.positions, plane.indices);
  EXPECT_NEAR(d[0], 0.4, 1e-6);
  EXPECT_NEAR(d[1], 0.6, 1e-6);
  EXPECT_NEAR(d[4], std::sqrt(0.32), 1e-6);
  EXPECT_NEAR(d[5], 20.0, 1e-6);
}

TEST(HeadProximity, SenseAgreesWithTheDistancesOverRandomSensors) {
  const Plane plane;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 11.0f), h(-1.2f, 1.2f);
  std::vector<glm::vec3> pts;
  for (int k = 0; k < 500; ++k) pts.emplace_back(u(rng), h(rng), u(rng));
  const ProximitySensors sensors(pts, {.contact_distance_mm = 0.8});
  std::vector<bool> contact;
  sensors.sense(plane.positions, plane.indices, contact);
  const std::vector<double> d = sensors.distances_mm(plane.positions, plane.indices);
  int touched = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_EQ(contact[k], d[k] <= 0.8) << k;
    touched += contact[k];
  }
  EXPECT_GT(touched, 100);
  EXPECT_LT(touched, 400);
}

TEST(HeadProximity, BadOptionsAndIndicesAreRefused) {
  try {
    ProximitySensors({}, {.contact_distance_mm = -1.0});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "contact_distance_mm");
  }
  EXPECT_THROW(ProximitySensors({}, {.contact_distance_mm = std::nan("")}), OptionError);
  const ProximitySensors sensors({{0, 0, 0}}, {});
  std::vector<bool> contact;
  const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}};
  const std::vector<std::uint32_t> idx{0, 1, 2};
  EXPECT_THROW(sensors.sense(pos, idx, contact), std::out_of_range);
}

}  // namespace
}  // namespace vl::head
