// Least-squares rigid and similarity alignment of corresponding 3-D point sets (stage 1:
// removing head motion with the reference markers, then aligning the recording to the model).
//
// fit_similarity(from, to, with_scale) returns T minimising sum_i |T(from_i) - to_i|^2 with
// T(x) = scale * R x + t, R a proper rotation (Kabsch 1976; Umeyama 1991 with the scale):
// Eigen::umeyama (the SVD of the cross-covariance with the reflection fix), after checking the
// answer is unique (the points not collinear).
//
//   auto T = vl::training::fit_similarity(frame_refs, first_frame_refs, /*with_scale=*/false);
//   Eigen::Vector3d p = T.apply(marker);
#pragma once
#include <vector>

#include <Eigen/Core>

namespace vl::training {

struct SimilarityTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return scale * (rotation * x) + translation; }
  /// this ∘ other: x -> this(other(x))
  SimilarityTransform then_after(const SimilarityTransform& other) const;
};

/// Needs at least 3 non-collinear pairs; throws std::invalid_argument otherwise.
SimilarityTransform fit_similarity(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                                   bool with_scale);

}  // namespace vl::training
