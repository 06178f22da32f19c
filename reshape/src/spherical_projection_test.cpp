// The spherical projection's rays on meshes whose answers are known: a sphere about the centre
// (one crossing everywhere, at its radius), two nested spheres (two), a sphere with a cap cut
// away (none through the hole), and a grid that does not depend on the cells.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "visemelab/reshape/spherical_projection.hpp"

namespace vl::reshape {
namespace {

/// A UV sphere of radius r about c: `rings` x `columns` quads with two poles. `cut_below_deg`
/// leaves out every triangle with a corner below that latitude.
void add_sphere(TargetMesh& m, glm::dvec3 c, double r, int rings, int columns, double cut_below_deg = -1000.0) {
  const std::uint32_t first = static_cast<std::uint32_t>(m.positions.size());
  const double pi = std::numbers::pi;
  m.positions.push_back(c + glm::dvec3(0, r, 0));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < columns; ++j) {
      const double th = pi * i / rings, ph = 2 * pi * j / columns;
      m.positions.push_back(c + r * glm::dvec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)));
    }
  m.positions.push_back(c + glm::dvec3(0, -r, 0));
  auto at = [&](int i, int j) { return i == 0 ? first : i == rings ? first + 1 + static_cast<std::uint32_t>((rings - 1) * columns)
                                                                   : first + 1 + static_cast<std::uint32_t>((i - 1) * columns + (j % columns)); };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
    for (std::uint32_t v : {a, b, d})
      if (std::asin(std::clamp((m.positions[v].y - c.y) / r, -1.0, 1.0)) * 180.0 / pi < cut_below_deg) return;
    m.indices.insert(m.indices.end(), {a, b, d});
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < columns; ++j) {
      if (i > 0) tri(at(i, j), at(i, j + 1), at(i + 1, j));
      if (i + 1 < rings) tri(at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    }
}

std::vector<glm::dvec3> directions(int n) {
  std::vector<glm::dvec3> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double y = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(1.0 - y * y);
    out.push_back({r * std::cos(golden * k), y, r * std::sin(golden * k)});
  }
  return out;
}

TEST(SphericalProjection, ASphereAboutTheCentreIsCrossedOnceAtItsRadius) {
  TargetMesh m;
  const glm::dvec3 c(3.0, -2.0, 50.0);
  add_sphere(m, c, 100.0, 90, 180);
  const SphericalProjection sp(m, c + glm::dvec3(1.0, 2.0, -3.0));  // any point well inside
  int once = 0;
  double worst = 0.0;
  for (const glm::dvec3& d : directions(20000)) {
    const RayCrossings r = sp.cast(d);
    once += r.crossings == 1;
    ASSERT_TRUE(r.outermost.has_value());
    // On the triangle's plane: within the chord error of a 2-degree facet (100 (1 - cos 1.4 deg) mm).
    worst = std::max(worst, std::abs(glm::distance(r.outermost->point, c) - 100.0));
    const glm::dvec3 w = r.outermost->barycentric;
    const std::uint32_t* t = &m.indices[3 * r.outermost->triangle];
    EXPECT_NEAR(glm::distance(w.x * m.positions[t[0]] + w.y * m.positions[t[1]] + w.z * m.positions[t[2]], r.outermost->point), 0.0, 1e-9);
  }
  EXPECT_EQ(once, 20000);
  EXPECT_LT(worst, 0.04);
}

TEST(SphericalProjection, FoldsAndHolesAreCounted) {
  TargetMesh m;
  add_sphere(m, glm::dvec3(0.0), 100.0, 60, 120, -60.0);   // open below 60 degrees south
  add_sphere(m, glm::dvec3(0.0, 70.0, 0.0), 20.0, 20, 40);  // a second surface near the top
  const SphericalProjection sp(m, glm::dvec3(0.0), 16);
  EXPECT_EQ(sp.cast({0.0, 1.0, 0.0}).crossings, 3);   // the small sphere twice, then the big one
  EXPECT_EQ(sp.cast({1.0, 0.0, 0.0}).crossings, 1);
  const RayCrossings down = sp.cast({0.05, -1.0, 0.0});
  EXPECT_EQ(down.crossings, 0);
  EXPECT_FALSE(down.outermost.has_value());
  EXPECT_NEAR(sp.cast({0.0, 1.0, 0.0}).outermost->distance, 100.0, 0.2);
}

TEST(SphericalProjection, TheAnswerDoesNotDependOnTheGrid) {
  TargetMesh m;
  add_sphere(m, glm::dvec3(0.0), 80.0, 40, 80);
  const SphericalProjection coarse(m, glm::dvec3(5.0, 0.0, 0.0), 2), fine(m, glm::dvec3(5.0, 0.0, 0.0), 200);
  for (const glm::dvec3& d : directions(3000)) {
    const RayCrossings a = coarse.cast(d), b = fine.cast(d);
    ASSERT_EQ(a.crossings, b.crossings);
    ASSERT_EQ(a.outermost->triangle, b.outermost->triangle);
  }
}

}  // namespace
}  // namespace vl::reshape
