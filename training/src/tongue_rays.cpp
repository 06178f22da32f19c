#include "tongue_rays.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

namespace vl::training {
namespace {

constexpr int kLonBins = 90, kLatBins = 45;  // 4 degrees
constexpr double kPi = std::numbers::pi;

void angles(const glm::dvec3& v, double& lon, double& lat) {
  lon = std::atan2(v.x, v.z);
  lat = std::atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
}
int lon_bin(double lon) { return std::clamp(static_cast<int>((lon + kPi) / (2 * kPi) * kLonBins), 0, kLonBins - 1); }
int lat_bin(double lat) { return std::clamp(static_cast<int>((lat + 0.5 * kPi) / kPi * kLatBins), 0, kLatBins - 1); }

}  // namespace

TongueRays::TongueRays(const glm::dvec3& origin, std::span<const glm::dvec3> points) : origin_(origin) {
  for (const glm::dvec3& q : points) {
    const glm::dvec3 v = q - origin;
    const double len = glm::length(v);
    measured_mm_.push_back(len);
    direction_.push_back(len > 0.0 ? v / len : glm::dvec3(0.0, 1.0, 0.0));
    double lon, lat;
    angles(direction_.back(), lon, lat);
    bin_of_.push_back(lat_bin(lat) * kLonBins + lon_bin(lon));
  }
}

void TongueRays::match(std::span<const glm::dvec3> p, std::span<const std::uint32_t> tri, std::vector<RayMatch>& out) {
  // Bin the triangles by their corners' directions, one bin wider all round; across the seam
  // at straight back, or near a pole, every longitude of their latitudes.
  const std::size_t bins = static_cast<std::size_t>(kLonBins) * kLatBins;
  std::vector<std::uint32_t> count(bins + 1, 0);
  struct Box { int i0, i1, j0, j1; };
  std::vector<Box> boxes(tri.size() / 3);
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    double lo_lon = 1e9, hi_lon = -1e9, lo_lat = 1e9, hi_lat = -1e9;
    for (int m = 0; m < 3; ++m) {
      double lon, lat;
      angles(p[tri[3 * t + static_cast<std::size_t>(m)]] - origin_, lon, lat);
      lo_lon = std::min(lo_lon, lon), hi_lon = std::max(hi_lon, lon);
      lo_lat = std::min(lo_lat, lat), hi_lat = std::max(hi_lat, lat);
    }
    Box b{lon_bin(lo_lon) - 1, lon_bin(hi_lon) + 1, std::max(0, lat_bin(lo_lat) - 1), std::min(kLatBins - 1, lat_bin(hi_lat) + 1)};
    if (hi_lon - lo_lon > kPi || b.j0 == 0 || b.j1 == kLatBins - 1) b.i0 = 0, b.i1 = kLonBins - 1;
    boxes[t] = b;
    for (int j = b.j0; j <= b.j1; ++j)
      for (int i = b.i0; i <= b.i1; ++i) ++count[static_cast<std::size_t>(j * kLonBins + (i + kLonBins) % kLonBins)];
  }
  bin_start_.assign(bins + 1, 0);
  for (std::size_t k = 0; k < bins; ++k) bin_start_[k + 1] = bin_start_[k] + count[k];
  bin_triangles_.resize(bin_start_[bins]);
  std::vector<std::uint32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    const Box& b = boxes[t];
    for (int j = b.j0; j <= b.j1; ++j)
      for (int i = b.i0; i <= b.i1; ++i) bin_triangles_[fill[static_cast<std::size_t>(j * kLonBins + (i + kLonBins) % kLonBins)]++] = static_cast<std::uint32_t>(t);
  }
  out.assign(direction_.size(), RayMatch{});
  for (std::size_t k = 0; k < direction_.size(); ++k) {
    RayMatch& m = out[k];
    m.direction = direction_[k];
    double best_gap = std::numeric_limits<double>::infinity();
    const auto bin = static_cast<std::size_t>(bin_of_[k]);
    for (std::uint32_t e = bin_start_[bin]; e < bin_start_[bin + 1]; ++e) {
      const std::uint32_t t = bin_triangles_[e];
      const glm::dvec3 &a = p[tri[3 * t]], &b = p[tri[3 * t + 1]], &c = p[tri[3 * t + 2]];
      // Moller-Trumbore with slightly widened barycentric bounds (no ray slips between two
      // triangles through their shared edge).
      const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(m.direction, e2);
      const double det = glm::dot(e1, pv);
      if (std::abs(det) < 1e-14) continue;
      const glm::dvec3 tv = origin_ - a;
      const double u = glm::dot(tv, pv) / det;
      if (u < -1e-9 || u > 1.0 + 1e-9) continue;
      const glm::dvec3 qv = glm::cross(tv, e1);
      const double v = glm::dot(m.direction, qv) / det;
      if (v < -1e-9 || u + v > 1.0 + 1e-9) continue;
      const double s = glm::dot(e2, qv) / det;
      if (s <= 0.0) continue;
      const double gap = std::abs(s - measured_mm_[k]);
      if (gap < best_gap) {
        best_gap = gap;
        m = {true, s, t, 1.0 - u - v, u, v, m.direction};
      }
    }
  }
}

}  // namespace vl::training
