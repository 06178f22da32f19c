// The liner's screening voxels (seed section 4.3: 32 x 32 x 32 voxels marked ok, not ok or
// borderline, computed once because the palate and teeth do not change shape).
//
// A voxel is classified from two bounds that hold for every point q of it: the range of its
// distances from O (nearest and farthest point of the box) and a cone of directions (the cap
// of angular radius asin(half diagonal / centre distance) around the centre's direction). Each
// liner cell bounds where a hit in it can lie: no nearer O than its nearest candidate triangle,
// no farther than its farthest candidate corner (liner_impl.hpp). So:
//   Inside  (ok):     farthest distance <= the nearest bound of every cell the cone reaches: q
//                     is never beyond the roof;
//   Outside (not ok): every cell the cone reaches has candidates, the cone lies inside the
//                     angular ranges, and the nearest distance > the farthest bound of them
//                     (plus the contact tolerance): wherever q's line to O meets the roof, q is
//                     beyond it (a line that meets none still moves nothing);
//   Borderline:       the rest.
// Bounds are widened (the box by 1/1000 of a voxel, the cone by 1e-6 rad, the radii by 1e-4 mm)
// so float rounding in locating a point or in its distance cannot contradict the class: the
// screen changes no result, it only skips work.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "liner_impl.hpp"

namespace vl::head {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadiusMargin_mm = 1e-4;
constexpr double kConeMargin_rad = 1e-6;

/// Per cell: its nearest and farthest bounds and whether it has candidates; cell (i, j) at
/// j * nlon + i (rows of equal latitude). The same over runs of kRun cells along a row, so wide
/// footprints (voxels near O) read one entry per run.
constexpr int kRun = 16;
struct Bounds {
  std::vector<float> rmin, rmax;
  std::vector<std::uint8_t> full;
  void resize(std::size_t n) {
    rmin.assign(n, std::numeric_limits<float>::infinity());
    rmax.assign(n, 0.0f);
    full.assign(n, 1);
  }
  void merge(std::size_t to, const Bounds& from, std::size_t k) {
    rmin[to] = std::min(rmin[to], from.rmin[k]);
    rmax[to] = std::max(rmax[to], from.rmax[k]);
    full[to] = full[to] && from.full[k];
  }
};
struct CellBounds {
  Bounds cells, runs;
  int runs_per_row = 0;
  float nearest = std::numeric_limits<float>::infinity();  ///< smallest rmin of all cells
};

CellBounds cell_bounds(const LinerGrid& g) {
  CellBounds b;
  const auto nlon = static_cast<std::size_t>(g.nlon);
  b.cells.resize(nlon * static_cast<std::size_t>(g.nlat));
  b.runs_per_row = (g.nlon + kRun - 1) / kRun;
  b.runs.resize(static_cast<std::size_t>(b.runs_per_row) * static_cast<std::size_t>(g.nlat));
  for (int j = 0; j < g.nlat; ++j)
    for (int i = 0; i < g.nlon; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * nlon + static_cast<std::size_t>(i), c = g.cell(i, j);
      b.cells.rmin[k] = g.cells[c].near_mm;
      b.cells.rmax[k] = g.cells[c].far_mm;
      b.cells.full[k] = g.cells[c].end > g.cells[c].first;
      b.runs.merge(static_cast<std::size_t>(j * b.runs_per_row + i / kRun), b.cells, k);
      b.nearest = std::min(b.nearest, b.cells.rmin[k]);
    }
  return b;
}

struct Footprint {
  float rmin = std::numeric_limits<float>::infinity();  // over the cells reached
  float rmax = 0.0f;
  bool all_covered = true;  // every reached direction is in the ranges and in a cell with candidates
};

/// Adds the cells of longitudes [a, b] x latitudes [c, d] (radians) to the footprint.
void add_cells(const LinerGrid& g, const CellBounds& cb, double a, double b, double c, double d, Footprint& f) {
  const double lon1 = g.lon0 + g.nlon * g.step_lon, lat1 = g.lat0 + g.nlat * g.step_lat;
  if (a < g.lon0 || b > lon1 || c < g.lat0 || d > lat1) f.all_covered = false;
  const int i0 = std::max(0, static_cast<int>(std::floor((a - g.lon0) * g.inv_step_lon)));
  const int i1 = std::min(g.nlon - 1, static_cast<int>(std::floor((b - g.lon0) * g.inv_step_lon)));
  const int j0 = std::max(0, static_cast<int>(std::floor((c - g.lat0) * g.inv_step_lat)));
  const int j1 = std::min(g.nlat - 1, static_cast<int>(std::floor((d - g.lat0) * g.inv_step_lat)));
  auto take = [&f](const Bounds& b, std::size_t k) {
    f.rmin = std::min(f.rmin, b.rmin[k]);
    f.rmax = std::max(f.rmax, b.rmax[k]);
    if (!b.full[k]) f.all_covered = false;
  };
  for (int j = j0; j <= j1; ++j) {
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(g.nlon);
    for (int i = i0; i <= i1;) {
      if (i % kRun == 0 && i + kRun - 1 <= i1) {  // a whole run inside the range
        take(cb.runs, static_cast<std::size_t>(j * cb.runs_per_row + i / kRun));
        i += kRun;
      } else {
        take(cb.cells, row + static_cast<std::size_t>(i));
        ++i;
      }
    }
  }
}

Liner::VoxelClass classify(const LinerGrid& g, const CellBounds& cb, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 o = g.origin;
  const glm::dvec3 nearest = glm::clamp(o, lo, hi);
  const glm::dvec3 farthest(o.x - lo.x > hi.x - o.x ? lo.x : hi.x, o.y - lo.y > hi.y - o.y ? lo.y : hi.y,
                            o.z - lo.z > hi.z - o.z ? lo.z : hi.z);
  const double dmin = glm::length(nearest - o), dmax = glm::length(farthest - o);
  // Nearer O than any point of the liner: no need for the footprint (all voxels around O).
  if (dmax + kRadiusMargin_mm <= cb.nearest) return Liner::VoxelClass::Inside;
  const glm::dvec3 v = 0.5 * (lo + hi) - o;
  const double dc = glm::length(v), half_diagonal = 0.5 * glm::length(hi - lo);
  Footprint f;
  if (dc <= half_diagonal * 1.001) {
    add_cells(g, cb, -kPi, kPi, -0.5 * kPi, 0.5 * kPi, f);  // O in or at the voxel: every direction
  } else {
    const double cone = std::asin(half_diagonal / dc) + kConeMargin_rad;
    const double lon = std::atan2(v.x, v.z), lat = std::atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
    const double c = lat - cone, d = lat + cone;
    const double s = std::sin(cone) / std::cos(std::max(std::abs(c), std::abs(d)));
    if (c <= -0.5 * kPi || d >= 0.5 * kPi || s >= 1.0) {  // the cap reaches a pole: all longitudes
      add_cells(g, cb, -kPi, kPi, std::max(c, -0.5 * kPi), std::min(d, 0.5 * kPi), f);
    } else {
      const double w = std::asin(s) + kConeMargin_rad, a = lon - w, b = lon + w;
      if (a < -kPi) {  // across the seam at straight back: two longitude intervals
        add_cells(g, cb, a + 2 * kPi, kPi, c, d, f);
        add_cells(g, cb, -kPi, b, c, d, f);
      } else if (b > kPi) {
        add_cells(g, cb, a, kPi, c, d, f);
        add_cells(g, cb, -kPi, b - 2 * kPi, c, d, f);
      } else {
        add_cells(g, cb, a, b, c, d, f);
      }
    }
  }
  if (dmax + kRadiusMargin_mm <= f.rmin) return Liner::VoxelClass::Inside;
  if (f.all_covered && dmin - kRadiusMargin_mm > f.rmax + kContactTolerance_mm) return Liner::VoxelClass::Outside;
  return Liner::VoxelClass::Borderline;
}

}  // namespace

VoxelScreen build_voxel_screen(const LinerGrid& g, const std::vector<glm::dvec3>& hits, int voxels_per_axis,
                               LinerStats& stats) {
  VoxelScreen s;
  s.n = voxels_per_axis;
  // The box: the liner's hit points and O (a miss's entry), widened by 2% of its size on each side.
  glm::dvec3 lo = g.origin, hi = g.origin;
  for (const glm::dvec3& p : hits) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 pad = 0.02 * (hi - lo) + glm::dvec3(1e-3);
  s.box_min = lo - pad;
  s.voxel_mm = (hi - lo + 2.0 * pad) / static_cast<double>(s.n);
  s.inv_voxel = 1.0 / s.voxel_mm;
  const CellBounds cb = cell_bounds(g);
  const auto n = static_cast<std::size_t>(s.n);
  s.classes.resize(n * n * n);
  const glm::dvec3 slack = 1e-3 * s.voxel_mm;
  for (std::size_t ix = 0; ix < n; ++ix)
    for (std::size_t iy = 0; iy < n; ++iy)
      for (std::size_t iz = 0; iz < n; ++iz) {
        const glm::dvec3 index(static_cast<double>(ix), static_cast<double>(iy), static_cast<double>(iz));
        const glm::dvec3 vlo = s.box_min + index * s.voxel_mm - slack;
        const glm::dvec3 vhi = s.box_min + (index + 1.0) * s.voxel_mm + slack;
        const Liner::VoxelClass c = classify(g, cb, vlo, vhi);
        s.classes[(ix * n + iy) * n + iz] = c;
        if (c == Liner::VoxelClass::Inside) ++stats.voxels_inside;
        else if (c == Liner::VoxelClass::Outside) ++stats.voxels_outside;
        else ++stats.voxels_borderline;
      }
  return s;
}

}  // namespace vl::head
