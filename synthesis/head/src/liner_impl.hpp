// Liner internals shared by liner.cpp (rays, lookup, correction) and voxel_screen.cpp (the
// screening grid's classification).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/liner.hpp"

namespace vl::head {

/// atan2 from the polynomial of Abramowitz & Stegun 4.4.49 (atan t for 0 <= t <= 1, error at
/// most 2e-8 rad, i.e. under 1e-6 mm at the liner's distances) after reducing to the first
/// octant; cheaper than std::atan2, and the one angle function of the lookup.
inline double liner_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double t = std::min(ax, ay) / std::max(std::max(ax, ay), 1e-300), t2 = t * t;  // (0, 0) -> 0
  double r = t * (1.0 + t2 * (-0.3333314528 + t2 * (0.1999355085 + t2 * (-0.1420889944 + t2 * (0.1065626393 +
                 t2 * (-0.0752896400 + t2 * (0.0429096138 + t2 * (-0.0161657367 + t2 * 0.0028662257))))))));
  // Selects, not branches: directions of a point cloud change octant unpredictably.
  r = ay > ax ? 0.5 * std::numbers::pi - r : r;
  r = x < 0.0 ? std::numbers::pi - r : r;
  return std::copysign(r, y);
}

/// A point counts as beyond the liner when farther from O than the liner by more than this: a
/// corrected point, rounded to float, may land a float step (under 4e-6 mm at the mouth's
/// coordinates, below 64 mm) beyond the liner, and must not count as colliding again
/// (correct() is idempotent).
inline constexpr double kContactTolerance_mm = 1e-5;

/// The angular grid of rays about O and the liner's radius along each ray (< 0: missed).
struct LinerGrid {
  glm::dvec3 origin;
  int nlon = 0, nlat = 0;            ///< cells; rays are (nlon + 1) x (nlat + 1)
  double lon0 = 0, lat0 = 0;         ///< radians, first ray
  double step_lon = 0, step_lat = 0; ///< radians
  double inv_step_lon = 0, inv_step_lat = 0;
  std::vector<float> radius_mm;      ///< ray (i, j) at i * (nlat + 1) + j; -1 when it missed
  /// Cell (i, j) at i * nlat + j: bit kLower set when its triangle (i, j), (i+1, j), (i+1, j+1)
  /// is covered (all three rays hit, not a jump), bit kUpper for (i, j), (i+1, j+1), (i, j+1).
  std::vector<std::uint8_t> cover;
  static constexpr std::uint8_t kLower = 1, kUpper = 2;

  std::uint8_t covered(int i, int j) const { return cover[static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat) + static_cast<std::size_t>(j)]; }
  float radius(int i, int j) const { return radius_mm[static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j)]; }
  glm::dvec3 direction(int i, int j) const {
    const double lon = lon0 + i * step_lon, lat = lat0 + j * step_lat;
    return {std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)};
  }

  /// Liner radius in the direction of v (v = p - O, not normalised, not zero): false when the
  /// direction is outside the ranges or its triangle has a ray that missed. The one place the
  /// spherical coordinates are computed: correction with and without the screen both call it.
  bool radius_at(const glm::dvec3& v, double& r) const {
    const double lon = liner_atan2(v.x, v.z);
    const double lat = liner_atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
    const double u = (lon - lon0) * inv_step_lon, w = (lat - lat0) * inv_step_lat;
    if (!(u >= 0.0 && u <= nlon && w >= 0.0 && w <= nlat)) return false;
    const int i = std::min(static_cast<int>(u), nlon - 1), j = std::min(static_cast<int>(w), nlat - 1);
    const double fu = u - i, fw = w - j;
    const std::uint8_t cov = covered(i, j);
    const double r00 = radius(i, j), r11 = radius(i + 1, j + 1);
    // Cell split along the diagonal (i, j)-(i+1, j+1); linear in (u, w) on each triangle.
    if (fu >= fw) {
      if (!(cov & kLower)) return false;
      r = r00 + fu * (radius(i + 1, j) - r00) + fw * (r11 - radius(i + 1, j));
    } else {
      if (!(cov & kUpper)) return false;
      r = r00 + fw * (radius(i, j + 1) - r00) + fu * (r11 - radius(i, j + 1));
    }
    return true;
  }
};

/// The 32^3 screen: each voxel's class, over an axis-aligned box.
struct VoxelScreen {
  int n = 0;
  glm::dvec3 box_min{0.0}, voxel_mm{0.0}, inv_voxel{0.0};
  std::vector<Liner::VoxelClass> classes;  ///< (ix * n + iy) * n + iz

  /// Borderline outside the box (those points are tested against the liner directly).
  Liner::VoxelClass at(const glm::vec3& p) const {
    const double fx = (p.x - box_min.x) * inv_voxel.x, fy = (p.y - box_min.y) * inv_voxel.y,
                 fz = (p.z - box_min.z) * inv_voxel.z;
    if (!(fx >= 0.0 && fx < n && fy >= 0.0 && fy < n && fz >= 0.0 && fz < n)) return Liner::VoxelClass::Borderline;
    const auto ix = static_cast<std::size_t>(fx), iy = static_cast<std::size_t>(fy), iz = static_cast<std::size_t>(fz);
    const auto nn = static_cast<std::size_t>(n);
    return classes[(ix * nn + iy) * nn + iz];
  }
};

/// Classifies every voxel of a grid over the liner's hit points and O (voxel_screen.cpp).
/// `hits`: every ray's hit point (O for a miss), in the order of grid.radius_mm.
VoxelScreen build_voxel_screen(const LinerGrid& grid, const std::vector<glm::dvec3>& hits, int voxels_per_axis,
                               LinerStats& stats);

}  // namespace vl::head
