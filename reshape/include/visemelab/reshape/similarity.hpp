// The similarity transform (scale, rotation, translation) that best maps one set of points onto
// another in the least-squares sense (Umeyama 1991, "Least-squares estimation of transformation
// parameters between two point patterns", IEEE PAMI 13:376-380): how a target head's landmarks
// are brought into the canonical head's frame before reshaping (seed section 6: "the target
// model [must] be transformed to ensure that it lies in the same coordinate space as the source").
//
//   vl::reshape::Similarity a = vl::reshape::fit_similarity(target_points, canonical_points);
//   glm::dvec3 q = a.apply(target_points[0]);     // near canonical_points[0]
#pragma once
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace vl::reshape {

struct Similarity {
  double scale = 1.0;
  glm::dmat3 rotation{1.0};   ///< proper rotation (determinant +1)
  glm::dvec3 translation{0.0};
  glm::dvec3 apply(const glm::dvec3& p) const { return scale * (rotation * p) + translation; }
  Similarity inverse() const;
  /// this after `first`: p -> this.apply(first.apply(p)).
  Similarity after(const Similarity& first) const;
};

/// The similarity minimising sum_i |s R from_i + t - to_i|^2 over s > 0, proper rotations R and
/// t (Umeyama's closed form: the SVD of the cross-covariance, a reflection refused by flipping
/// the smallest singular direction). Needs at least three points not on one line (else
/// std::invalid_argument) and the same count in both.
Similarity fit_similarity(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to);

}  // namespace vl::reshape
