// Target heads with known answers for the reshape's tests, its benchmark and the docs' triptych
// (not part of vl_reshape): the canonical head's outer surface moved by a known smooth
// deformation, optionally subdivided to scan-like resolution, with its landmarks moved alike.
//   vl::reshape::testing::Target t = testing::deformed_target(head, testing::gentle_deformation(), 0);
//   vl::reshape::write_target_mesh("ann.obj", t.mesh);  vl::reshape::write_landmarks("ann.json", t.landmarks);
#pragma once
#include <functional>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/reshape/landmarks.hpp"
#include "visemelab/reshape/target_mesh.hpp"

namespace vl::reshape::testing {

using Deformation = std::function<glm::dvec3(const glm::dvec3&)>;

/// The canonical rest skin without its mouth pocket (the cavity and the inner lip): the face,
/// head and neck and the lips' outer surface, open along the slit between the lips, as a scan of
/// a face with closed lips sees it.
TargetMesh outer_skin(const head::Head& head);
/// Each triangle split into four at its edges' midpoints, `levels` times (x4 triangles each).
TargetMesh subdivided(const TargetMesh& mesh, int levels);

/// A gentle smooth change of shape (a few mm: a longer nose, a fuller chin, a slightly wider,
/// shorter head) in a new pose (turned 8 degrees, tilted 5, moved far from the origin): the
/// known answer of the reshape test (a).
Deformation gentle_deformation();
/// A differently proportioned head: 12 % larger overall, with a nose 25 % larger, a jaw and chin
/// 15 % larger, cheeks 10 % fuller and a cranium 8 % larger about their own centres (each a
/// smooth ellipsoidal falloff), turned and moved: the test (b).
Deformation proportioned_deformation();

struct Target {
  TargetMesh mesh;
  Landmarks landmarks;  ///< the head's landmarks moved by the same deformation
};
/// outer_skin(head) subdivided `levels` times and moved by `d`, with its landmarks.
Target deformed_target(const head::Head& head, const Deformation& d, int levels);

/// Adds a closed ball (a subdivided octahedron on the sphere) of `radius_mm` about `centre`: a
/// second surface inside a target makes it not star-shaped where the rays cross it.
void add_ball(TargetMesh& mesh, const glm::dvec3& centre, double radius_mm);
/// The head_top landmark less `below_mm` in y, where add_ball puts a fold under the crown.
glm::dvec3 under_the_crown(const head::Head& head, double below_mm);

/// Distances from points to a triangle mesh (nearest point on any triangle), through a uniform
/// grid of the triangles: exact up to `max_mm`, and max_mm beyond it.
class SurfaceDistance {
 public:
  SurfaceDistance(const TargetMesh& mesh, double max_mm = 8.0);
  double operator()(const glm::dvec3& p) const;

 private:
  const TargetMesh& mesh_;
  double cell_mm_, max_mm_;
  glm::dvec3 origin_{0.0};
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> start_, tris_;
};

}  // namespace vl::reshape::testing
