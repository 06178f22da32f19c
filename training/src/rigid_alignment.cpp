// Kabsch / Umeyama alignment (see rigid_alignment.hpp).
#include "visemelab/training/rigid_alignment.hpp"

#include <stdexcept>

#include <Eigen/LU>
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
  const double n = static_cast<double>(from.size());
  Eigen::Vector3d mu_from = Eigen::Vector3d::Zero(), mu_to = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    mu_from += from[i];
    mu_to += to[i];
  }
  mu_from /= n;
  mu_to /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // sum (to - mu_to)(from - mu_from)^T
  double var_from = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    cov += (to[i] - mu_to) * (from[i] - mu_from).transpose();
    var_from += (from[i] - mu_from).squaredNorm();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sv = svd.singularValues();
  if (sv(1) < 1e-9 * std::max(1.0, sv(0))) throw std::invalid_argument("fit_similarity: points are collinear");
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1.0;  // no reflections
  SimilarityTransform T;
  T.rotation = svd.matrixU() * d * svd.matrixV().transpose();
  T.scale = with_scale ? (sv.asDiagonal() * d).trace() / var_from : 1.0;
  T.translation = mu_to - T.scale * (T.rotation * mu_from);
  return T;
}

}  // namespace vl::training
