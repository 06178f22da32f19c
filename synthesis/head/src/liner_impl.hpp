// Liner internals shared by liner.cpp (rays, lookup, correction) and voxel_screen.cpp (the
// screening grid's classification).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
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

/// The angular grid of rays about O, the liner's radius along each ray (< 0: missed), and per
/// cell the roof triangles that a ray through the cell can hit.
struct LinerGrid {
  glm::dvec3 origin;
  int nlon = 0, nlat = 0;            ///< cells; rays are (nlon + 1) x (nlat + 1)
  double lon0 = 0, lat0 = 0;         ///< radians, first ray
  double step_lon = 0, step_lat = 0; ///< radians
  double inv_step_lon = 0, inv_step_lat = 0;
  std::vector<float> radius_mm;      ///< ray (i, j) at i * (nlat + 1) + j; -1 when it missed
  std::vector<std::uint32_t> ray_triangle;  ///< the triangle ray (i, j) hit first (same order; any value when it missed)

  /// A roof triangle kept for the ray test: a corner and its two edges, and a lower bound on
  /// the distance from O of any of its points (the exact point-triangle distance, rounded down).
  struct Triangle {
    /// Its plane: normal n (not unit) and n . (a - O), so the line from O meets the plane at
    /// t = plane_offset / (n . d): one division rules out a triangle whose plane is met no
    /// nearer than the best hit so far (for the roof, seen from inside, most neighbours').
    glm::dvec3 n;
    double plane_offset;
    /// The planes through O and each edge (normals cross(v_k - O, v_k+1 - O)): as every ray starts
    /// at O, a ray meets the triangle when it lies on the inner side of all three. Two triangles
    /// sharing an edge get exactly opposite normals for it, so no ray slips between them.
    glm::dvec3 edge[3];
    /// Its conservative angular box (liner.cpp reach_of) in cell units, (lon - lon0) / step_lon
    /// and (lat - lat0) / step_lat: a direction outside it cannot meet the triangle.
    float u_lo, u_hi, w_lo, w_hi;
  };
  struct Candidate {
    std::uint32_t triangle;
    float near_mm;  ///< that triangle's lower bound: candidates of a cell are sorted by it
  };
  std::vector<Triangle> triangles;
  /// Cell (i, j) at i * nlat + j: its candidates candidates[first .. end), every roof triangle
  /// that some ray with a direction inside the cell can meet, nearest bound first; bounds on the
  /// distance from O of any hit in the cell (the smallest candidate bound, +inf with none; the
  /// farthest candidate corner, 0 with none); the one triangle every direction of the cell meets
  /// first, or kNone (liner.cpp). Kept together: one cache line per lookup.
  struct Cell {
    std::uint32_t first = 0, end = 0;
    std::uint32_t single = 0xffffffffu;
    float near_mm = std::numeric_limits<float>::infinity(), far_mm = 0.0f;
  };
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<Cell> cells;
  std::vector<Candidate> candidates;

  std::size_t cell(int i, int j) const { return static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat) + static_cast<std::size_t>(j); }
  float radius(int i, int j) const { return radius_mm[static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j)]; }
  glm::dvec3 direction(int i, int j) const {
    const double lon = lon0 + i * step_lon, lat = lat0 + j * step_lat;
    return {std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)};
  }

  /// Where the direction of v lies (v = p - O, not normalised, not zero): its cell and its
  /// position (u, w) in cell units. False when it lies outside the ranges. The one place the
  /// spherical coordinates are computed: correction with and without the screen both call it.
  struct Lookup {
    std::size_t cell;
    double u, w;
  };
  bool locate(const glm::dvec3& v, Lookup& at) const {
    const double lon = liner_atan2(v.x, v.z);
    const double lat = liner_atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
    at.u = (lon - lon0) * inv_step_lon, at.w = (lat - lat0) * inv_step_lat;
    if (!(at.u >= 0.0 && at.u <= nlon && at.w >= 0.0 && at.w <= nlat)) return false;
    at.cell = cell(std::min(static_cast<int>(at.u), nlon - 1), std::min(static_cast<int>(at.w), nlat - 1));
    return true;
  }

  /// Distance from O along the unit direction d (located at `at`) to the first roof triangle it
  /// hits, or -1: the cell's candidates are tried nearest first, stopping once none can be
  /// nearer; a candidate whose angular box does not hold the direction is passed over.
  double first_hit(const Lookup& at, const glm::dvec3& d) const {
    double best = std::numeric_limits<double>::infinity();
    const Cell& cell_at = cells[at.cell];
    if (const std::uint32_t only = cell_at.single; only != kNone) {
      hit(triangles[only], d, best);  // met by construction
      return best < std::numeric_limits<double>::infinity() ? best : -1.0;
    }
    // First the triangle that the nearest ray of the grid hit: usually the answer, and then
    // the plane test below rules out most other candidates.
    const int ri = static_cast<int>(at.u + 0.5), rj = static_cast<int>(at.w + 0.5);
    const std::size_t ray = static_cast<std::size_t>(ri) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(rj);
    if (radius_mm[ray] >= 0.0f) hit(triangles[ray_triangle[ray]], d, best);
    const auto u = static_cast<float>(at.u), w = static_cast<float>(at.w);
    for (std::uint32_t k = cell_at.first, end = cell_at.end; k < end; ++k) {
      const Candidate& cand = candidates[k];
      if (cand.near_mm >= best) break;
      const Triangle& t = triangles[cand.triangle];
      if (u < t.u_lo || u > t.u_hi || w < t.w_lo || w > t.w_hi) continue;
      hit(t, d, best);
    }
    return best < std::numeric_limits<double>::infinity() ? best : -1.0;
  }
  /// best := the distance along d (unit, from O) to triangle t if it is met nearer than best.
  static void hit(const Triangle& t, const glm::dvec3& d, double& best) {
    const double across = glm::dot(t.n, d);
    if (across == 0.0) return;  // along the plane
    const double at = t.plane_offset / across;
    if (!(at > 0.0 && at < best)) return;
    const double s0 = glm::dot(t.edge[0], d), s1 = glm::dot(t.edge[1], d), s2 = glm::dot(t.edge[2], d);
    if ((s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0) || (s0 <= 0.0 && s1 <= 0.0 && s2 <= 0.0)) best = at;
  }

  /// The roof's distance from O in the direction of v (not normalised, not zero), if a ray in
  /// that direction meets it within the ranges.
  bool radius_at(const glm::dvec3& v, double& r) const {
    Lookup at;
    if (!locate(v, at)) return false;
    r = first_hit(at, v / std::sqrt(glm::dot(v, v)));
    return r > 0.0;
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
