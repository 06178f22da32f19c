// A triangle mesh seen from a centre: the projection of a surface onto the unit sphere about a
// point inside it (seed section 6, after Kent, Parent & Carlson 1992). A direction names the
// triangle the ray from the centre meets and where on it (barycentric coordinates), and how many
// times the ray crosses the surface: once everywhere for a surface star-shaped about the centre
// (the seed's "vertex-visibility test"), more where it folds back (an ear), none through a hole.
//
// The triangles are binned once on a cube map of directions (six faces of a grid; the gnomonic
// projection onto a face keeps a triangle's edges straight, so a triangle's bounding box in face
// coordinates holds every direction it covers), so a ray tests a handful of triangles whatever
// the mesh's size: a 500,000-triangle scan is binned in well under a second.
//
//   vl::reshape::SphericalProjection sp(target, centre);
//   vl::reshape::RayCrossings r = sp.cast(direction);
//   if (r.crossings == 1) glm::dvec3 p = r.outermost->point;
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/reshape/target_mesh.hpp"

namespace vl::reshape {

struct SurfaceHit {
  std::uint32_t triangle = 0;
  glm::dvec3 barycentric{0.0};  ///< weights of the triangle's three corners (summing to 1)
  glm::dvec3 point{0.0};
  double distance = 0.0;        ///< from the centre
};

struct RayCrossings {
  int crossings = 0;                    ///< distinct surface points on the ray (a shared edge counts once)
  std::optional<SurfaceHit> outermost;  ///< the farthest from the centre, when crossings > 0
};

class SphericalProjection {
 public:
  /// Keeps a reference to `mesh`: it must outlive the projection. `cells_per_face` 0 chooses
  /// about one cell per two triangles.
  SphericalProjection(const TargetMesh& mesh, const glm::dvec3& centre, int cells_per_face = 0);
  /// The ray from the centre along `direction` (any length > 0).
  RayCrossings cast(const glm::dvec3& direction) const;
  const glm::dvec3& centre() const { return centre_; }
  int cells_per_face() const { return cells_; }

 private:
  std::size_t cell_of(const glm::dvec3& d) const;
  const TargetMesh& mesh_;
  glm::dvec3 centre_;
  int cells_ = 0;
  std::vector<std::uint32_t> cell_start_, cell_triangles_;
  std::vector<std::uint32_t> wide_;  ///< triangles spanning over 30 degrees: tested by every ray
};

}  // namespace vl::reshape
