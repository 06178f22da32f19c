// Ray queries on a TriangleSet (triangle_set.hpp).
#include "visemelab/head/triangle_set.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace vl::head {

std::optional<RayTriangleHit> ray_triangle_hit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                                               const glm::dvec3& c) {
  constexpr double kEdgeSlack = 1e-9;
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-14) return std::nullopt;  // ray parallel to the plane (or a degenerate triangle)
  const double inv = 1.0 / det;
  const glm::dvec3 tv = o - a;
  const double u = glm::dot(tv, pv) * inv;
  if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack) return std::nullopt;
  const glm::dvec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(d, qv) * inv;
  if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack) return std::nullopt;
  const double t = glm::dot(e2, qv) * inv;
  if (!(t > 1e-9)) return std::nullopt;
  return RayTriangleHit{t, u, v};
}

double ray_triangle_distance(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c) {
  const std::optional<RayTriangleHit> hit = ray_triangle_hit(o, d, a, b, c);
  return hit ? hit->distance : -1.0;
}

std::optional<RayHit> first_hit(const TriangleSet& set, const glm::dvec3& o, const glm::dvec3& d) {
  std::optional<RayHit> best;
  for (std::size_t k = 0; k + 2 < set.indices.size(); k += 3) {
    const double t = ray_triangle_distance(o, d, glm::dvec3(set.positions_mm[set.indices[k]]),
                                           glm::dvec3(set.positions_mm[set.indices[k + 1]]),
                                           glm::dvec3(set.positions_mm[set.indices[k + 2]]));
    if (t > 0.0 && (!best || t < best->distance)) best = RayHit{t, k / 3};
  }
  return best;
}

}  // namespace vl::head
