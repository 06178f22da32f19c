// Rays from a fixed origin to measured tongue points, met with the model's tongue surface
// (seed section 4.4, Figures 8 and 10: the error of a measured point is its distance to the
// model along the ray from a fixed origin through it). Internal to vl_training (tongue_fit.cpp).
//
// Per evaluation the model's triangles are binned by the directions of their corners as seen
// from the origin (longitude about +y from +z, latitude above the x-z plane, 4 degree bins,
// widened by a bin), so each ray tests the few triangles of its bin. Where a ray meets the
// surface more than once (a curled tip), the crossing nearest the measured point is its match.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace vl::training {

struct RayMatch {
  bool hit = false;
  double model_mm = 0.0;   ///< distance from the origin to the model surface along the ray
  std::uint32_t triangle = 0;
  double b0 = 0.0, b1 = 0.0, b2 = 0.0;  ///< barycentric coordinates of the crossing
  glm::dvec3 direction{0.0};            ///< unit, origin -> measured point
};

class TongueRays {
 public:
  TongueRays(const glm::dvec3& origin, std::span<const glm::dvec3> points);
  /// Matches every point's ray against the surface (positions, 3 indices per triangle).
  void match(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> triangles, std::vector<RayMatch>& out);
  const glm::dvec3& origin() const { return origin_; }
  /// Distance from the origin to each measured point.
  const std::vector<double>& measured_mm() const { return measured_mm_; }

 private:
  glm::dvec3 origin_;
  std::vector<glm::dvec3> direction_;
  std::vector<double> measured_mm_;
  std::vector<int> bin_of_;                 ///< per point
  std::vector<std::uint32_t> bin_start_, bin_triangles_;
};

}  // namespace vl::training
