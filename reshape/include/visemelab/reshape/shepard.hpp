// Shepard's (1968) scattered-data interpolation of displacements: the field that moves the
// canonical head's features onto the target's after the similarity (seed section 6: "Shepard
// interpolation ... is used to help align the two models with respect to one another"), and the
// one that carries the face's fit at the vermilion border onto the lips.
//
//   vl::reshape::ShepardField u(points, displacements);   // u.at(points[k]) == displacements[k]
//   glm::dvec3 moved = x + u.at(x);
#pragma once
#include <vector>

#include <glm/vec3.hpp>

namespace vl::reshape {

/// u(x) = sum_i w_i(x) d_i / sum_i w_i(x), w_i(x) = |x - p_i|^-power (Shepard's inverse distance
/// weighting): exactly d_i at p_i, flat there for power > 1 (a feature moves as a piece), the
/// data's mean far from every point.
class ShepardField {
 public:
  /// points and displacements of the same size, at least one; power > 0.
  ShepardField(std::vector<glm::dvec3> points, std::vector<glm::dvec3> displacements, double power = 2.0);
  glm::dvec3 at(const glm::dvec3& x) const;
  std::size_t size() const { return points_.size(); }

 private:
  std::vector<glm::dvec3> points_, displacements_;
  double power_;
};

}  // namespace vl::reshape
