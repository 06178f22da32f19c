// A fixed surface as an indexed triangle set (the roof of the mouth for collision handling and
// synthetic EPG; any roof a test builds): positions in head coordinates (mm), 3 indices per
// triangle, counter-clockwise seen from the side the surface faces (for the roof: into the
// mouth, the side the liner's origin is on).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace vl::head {

struct TriangleSet {
  std::vector<glm::vec3> positions_mm;
  std::vector<std::uint32_t> indices;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// Distance along the ray o + t d (t > 0; d need not be unit, t is in units of |d|) to triangle
/// (a, b, c) by the Moller-Trumbore test, or a negative value for no hit. Barycentric bounds are
/// widened by 1e-9 so a ray through an edge shared by two triangles cannot slip between them.
double ray_triangle_distance(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                             const glm::dvec3& c);

/// The same test, with where the ray meets the triangle: the distance and the barycentric
/// weights u of b and v of c (a's is 1 - u - v; each may be off [0, 1] by the 1e-9 slack).
struct RayTriangleHit {
  double distance = 0.0, u = 0.0, v = 0.0;
};
std::optional<RayTriangleHit> ray_triangle_hit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                                               const glm::dvec3& c);

struct RayHit {
  double distance = 0.0;        ///< along the ray, in units of |d|
  std::size_t triangle = 0;     ///< index of the triangle hit (indices[3 * triangle ...])
};
/// The nearest hit of the ray o + t d (t > 0) on any triangle of `set`, by testing them all.
std::optional<RayHit> first_hit(const TriangleSet& set, const glm::dvec3& o, const glm::dvec3& d);

}  // namespace vl::head
