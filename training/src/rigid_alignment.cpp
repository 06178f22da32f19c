// Rigid and similarity alignment through Eigen::umeyama (see rigid_alignment.hpp).
#include "visemelab/training/rigid_alignment.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace vl::training {

SimilarityTransform SimilarityTransform::then_after(const SimilarityTransform& other) const {
  SimilarityTransform c;
  c.rotation = rotation * other.rotation;
  c.scale = scale * other.scale;
  c.translation = scale * (rotation * other.translation) + translation;
  return c;
}

SimilarityTransform fit_similarity(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                                   bool with_scale) {
  if (from.size() != to.size() || from.size() < 3) throw std::invalid_argument("fit_similarity: need >= 3 point pairs");
  const Eigen::Index n = static_cast<Eigen::Index>(from.size());
  Eigen::Matrix3Xd src(3, n), dst(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    src.col(i) = from[static_cast<std::size_t>(i)];
    dst.col(i) = to[static_cast<std::size_t>(i)];
  }
  // The rotation is unique only if the cross-covariance (Umeyama 1991, eq. 38) has rank >= 2;
  // below that (collinear or coincident points) umeyama would return an arbitrary one.
  const Eigen::Matrix3d cov = (dst.colwise() - dst.rowwise().mean()) * (src.colwise() - src.rowwise().mean()).transpose();
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(cov).singularValues();
  if (sv(1) < 1e-9 * std::max(1.0, sv(0))) throw std::invalid_argument("fit_similarity: points are collinear");
  const Eigen::Matrix4d T = Eigen::umeyama(src, dst, with_scale);  // [c R, t; 0, 1]
  SimilarityTransform S;
  S.scale = with_scale ? T.block<3, 1>(0, 0).norm() : 1.0;
  S.rotation = T.topLeftCorner<3, 3>() / S.scale;
  S.translation = T.topRightCorner<3, 1>();
  return S;
}

}  // namespace vl::training
