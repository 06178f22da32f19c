// Shepard interpolation (shepard.hpp).
#include "visemelab/reshape/shepard.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace vl::reshape {

ShepardField::ShepardField(std::vector<glm::dvec3> points, std::vector<glm::dvec3> displacements, double power)
    : points_(std::move(points)), displacements_(std::move(displacements)), power_(power) {
  if (points_.empty() || points_.size() != displacements_.size()) throw std::invalid_argument("ShepardField: needs as many displacements as points, at least one");
  if (!(power_ > 0.0)) throw std::invalid_argument("ShepardField: power must be > 0");
}

glm::dvec3 ShepardField::at(const glm::dvec3& x) const {
  glm::dvec3 sum(0.0);
  double wsum = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const glm::dvec3 d = x - points_[i];
    const double r2 = glm::dot(d, d);
    if (r2 < 1e-24) return displacements_[i];  // at a data point: its own value
    const double w = power_ == 2.0 ? 1.0 / r2 : std::pow(r2, -0.5 * power_);
    sum += w * displacements_[i];
    wsum += w;
  }
  return sum / wsum;
}

}  // namespace vl::reshape
