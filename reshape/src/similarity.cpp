// Umeyama's least-squares similarity (similarity.hpp). With mu the means, sigma_from^2 the
// variance of `from`, and Sigma = (1/n) sum (to_i - mu_to)(from_i - mu_from)^T = U D V^T:
//   R = U S V^T, S = diag(1, 1, det(U) det(V)),  s = trace(D S) / sigma_from^2,  t = mu_to - s R mu_from.
#include "visemelab/reshape/similarity.hpp"

#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <glm/matrix.hpp>

namespace vl::reshape {

Similarity Similarity::inverse() const {
  Similarity inv;
  inv.scale = 1.0 / scale;
  inv.rotation = glm::transpose(rotation);
  inv.translation = -inv.scale * (inv.rotation * translation);
  return inv;
}

Similarity Similarity::after(const Similarity& first) const {
  Similarity c;
  c.scale = scale * first.scale;
  c.rotation = rotation * first.rotation;
  c.translation = apply(first.translation);
  return c;
}

Similarity fit_similarity(std::span<const glm::dvec3> from, std::span<const glm::dvec3> to) {
  if (from.size() != to.size()) throw std::invalid_argument("fit_similarity: point counts differ");
  const std::size_t n = from.size();
  if (n < 3) throw std::invalid_argument("fit_similarity: needs at least 3 points");
  glm::dvec3 mf(0.0), mt(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    mf += from[i];
    mt += to[i];
  }
  mf /= static_cast<double>(n);
  mt /= static_cast<double>(n);
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  double var = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 a = from[i] - mf, b = to[i] - mt;
    var += a.x * a.x + a.y * a.y + a.z * a.z;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) sigma(r, c) += b[r] * a[c];
  }
  sigma /= static_cast<double>(n);
  var /= static_cast<double>(n);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d d = svd.singularValues();
  if (var <= 0.0 || d(1) <= 1e-12 * d(0)) throw std::invalid_argument("fit_similarity: the points lie on a line");
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
  Similarity out;
  out.scale = (d(0) * S(0, 0) + d(1) * S(1, 1) + d(2) * S(2, 2)) / var;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.rotation[c][r] = R(r, c);  // glm is column-major
  out.translation = mt - out.scale * (out.rotation * mf);
  return out;
}

}  // namespace vl::reshape
