// The liner (seed section 4.3): rays from O at regular longitudes and latitudes, their first
// hits on the roof, and the correction of points beyond it along the line towards O.
#include "visemelab/head/liner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "liner_impl.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/head/proximity.hpp"

namespace vl::head {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_steps(const char* field, int value) {
  if (value < 1 || value > 4096) throw OptionError(field, "must be 1 to 4096, got " + std::to_string(value));
}
void check_range(const char* min_field, double min, const char* max_field, double max, double limit) {
  for (auto [field, v] : {std::pair{min_field, min}, std::pair{max_field, max}})
    if (!std::isfinite(v) || v < -limit || v > limit)
      throw OptionError(field, "must be within -" + number(limit) + " to " + number(limit) + " degrees, got " + number(v));
  if (!(min < max))
    throw OptionError(max_field, "must be greater than " + std::string(min_field) + " (" + number(min) + "), got " + number(max));
}

struct IndexRange { int lo, hi; };  // inclusive; empty when lo > hi

/// Rays whose angle lies in [a, b] radians, for rays at first + k * step, k = 0..count.
IndexRange rays_within(double a, double b, double first, double step, int count) {
  const int lo = std::max(0, static_cast<int>(std::ceil((a - first) / step)));
  const int hi = std::min(count, static_cast<int>(std::floor((b - first) / step)));
  return {lo, hi};
}
/// Cells (between rays k and k + 1, k = 0..count-1) that meet the angles [a, b] radians.
IndexRange cells_within(double a, double b, double first, double step, int count) {
  const int lo = std::max(0, static_cast<int>(std::floor((a - first) / step)));
  const int hi = std::min(count - 1, static_cast<int>(std::floor((b - first) / step)));
  return {lo, hi};
}

/// The rays and cells a triangle can reach: a conservative angular box around it. The triangle
/// is cut into kSplit x kSplit small triangles; every point of a small spherical triangle lies
/// within its circumradius (at most 0.6 of its largest vertex-to-vertex angle) of one of its
/// vertices, so the box of all the small triangles' vertices, widened by that bound for the
/// largest of them, holds every direction the triangle covers. Triangles near a pole, across the
/// +-180 seam, very large or close to O reach all longitudes or everything.
struct Reach {
  IndexRange ray_i, ray_j, cell_i, cell_j;
  double lon_lo = -1e9, lon_hi = 1e9, lat_lo = -1e9, lat_hi = 1e9;  ///< radians (the box, unbounded when all)
};
constexpr int kSplit = 4;
Reach reach_of(const LinerGrid& g, const glm::dvec3 (&p)[3]) {
  const double half_pi = 0.5 * std::numbers::pi;
  Reach r{{0, g.nlon}, {0, g.nlat}, {0, g.nlon - 1}, {0, g.nlat - 1}};
  // Directions of the sample points (barycentric grid), their longitudes and latitudes.
  glm::dvec3 u[kSplit + 1][kSplit + 1];
  double lon_lo = 1e9, lon_hi = -1e9, lat_lo = 1e9, lat_hi = -1e9;
  for (int a = 0; a <= kSplit; ++a)
    for (int b = 0; a + b <= kSplit; ++b) {
      const glm::dvec3 q = p[0] + (p[1] - p[0]) * (double(a) / kSplit) + (p[2] - p[0]) * (double(b) / kSplit);
      const glm::dvec3 v = q - g.origin;
      const double len = glm::length(v);
      if (len < 1e-6) return r;
      u[a][b] = v / len;
      const double lon = std::atan2(v.x, v.z), lat = std::atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
      lon_lo = std::min(lon_lo, lon), lon_hi = std::max(lon_hi, lon);
      lat_lo = std::min(lat_lo, lat), lat_hi = std::max(lat_hi, lat);
    }
  auto angle = [](const glm::dvec3& x, const glm::dvec3& y) { return std::acos(std::clamp(glm::dot(x, y), -1.0, 1.0)); };
  double size = angle(u[0][0], u[kSplit][0]);  // the whole triangle, for the "very large" test
  size = std::max({size, angle(u[0][0], u[0][kSplit]), angle(u[kSplit][0], u[0][kSplit])});
  if (size >= 1.0) return r;
  double sub = 0.0;  // largest vertex-to-vertex angle of a small triangle (both orientations)
  for (int a = 0; a < kSplit; ++a)
    for (int b = 0; a + b < kSplit; ++b) {
      const glm::dvec3 &x = u[a][b], &y = u[a + 1][b], &z = u[a][b + 1];
      sub = std::max({sub, angle(x, y), angle(y, z), angle(z, x)});
      if (a + b + 2 <= kSplit) {
        const glm::dvec3& w = u[a + 1][b + 1];
        sub = std::max({sub, angle(y, w), angle(w, z)});
      }
    }
  const double pad = (sub < 0.2 ? 0.6 * sub : sub) + 1e-7;
  lat_lo -= pad, lat_hi += pad;
  r.lat_lo = lat_lo, r.lat_hi = lat_hi;
  r.ray_j = rays_within(lat_lo, lat_hi, g.lat0, g.step_lat, g.nlat);
  r.cell_j = cells_within(lat_lo, lat_hi, g.lat0, g.step_lat, g.nlat);
  const double polar = std::max(std::abs(lat_lo), std::abs(lat_hi));
  if (polar < half_pi && lon_hi - lon_lo < std::numbers::pi) {
    const double s = std::sin(pad) / std::cos(polar);
    if (s < 1.0) {
      const double w = std::asin(s) + 1e-7;
      r.ray_i = rays_within(lon_lo - w, lon_hi + w, g.lon0, g.step_lon, g.nlon);
      r.cell_i = cells_within(lon_lo - w, lon_hi + w, g.lon0, g.step_lon, g.nlon);
      r.lon_lo = lon_lo - w, r.lon_hi = lon_hi + w;
    }
  }
  return r;
}

/// The directions of a cell lie within an angle radius of axis: the cell's centre direction and
/// the largest angle from it to a corner or an edge's midpoint, widened by a tenth (a cell is a
/// small spherical quadrilateral; the margin covers its edges of constant latitude bowing out).
/// Kept as its cosine and sine.
struct CellCone {
  glm::dvec3 axis;
  double cos_radius, sin_radius;
  /// cos of (angle between axis and a unit vector whose |cos| with axis is c) -/+ the radius:
  /// the largest and smallest |cos| of that vector with a direction of the cell.
  double widest_cos(double c) const {  // cos(max(0, angle - radius))
    const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
    return c >= cos_radius ? 1.0 : c * cos_radius + sn * sin_radius;
  }
  double narrowest_cos(double c) const {  // cos(angle + radius), may be <= 0
    const double sn = std::sqrt(std::max(0.0, 1.0 - c * c));
    return c * cos_radius - sn * sin_radius;
  }
};
/// Every cell's cone, from sines and cosines tabulated at half steps (no trigonometry per cell).
std::vector<CellCone> cell_cones(const LinerGrid& g) {
  std::vector<double> slon(2 * g.nlon + 1), clon(slon.size()), slat(2 * g.nlat + 1), clat(slat.size());
  for (std::size_t k = 0; k < slon.size(); ++k) {
    const double a = g.lon0 + 0.5 * static_cast<double>(k) * g.step_lon;
    slon[k] = std::sin(a), clon[k] = std::cos(a);
  }
  for (std::size_t k = 0; k < slat.size(); ++k) {
    const double a = g.lat0 + 0.5 * static_cast<double>(k) * g.step_lat;
    slat[k] = std::sin(a), clat[k] = std::cos(a);
  }
  // Direction at half-step indices (2i + a, 2j + b).
  auto dir = [&](int hi, int hj) {
    return glm::dvec3(clat[static_cast<std::size_t>(hj)] * slon[static_cast<std::size_t>(hi)], slat[static_cast<std::size_t>(hj)],
                      clat[static_cast<std::size_t>(hj)] * clon[static_cast<std::size_t>(hi)]);
  };
  std::vector<CellCone> cones(static_cast<std::size_t>(g.nlon) * static_cast<std::size_t>(g.nlat));
  for (int i = 0; i < g.nlon; ++i)
    for (int j = 0; j < g.nlat; ++j) {
      const glm::dvec3 axis = dir(2 * i + 1, 2 * j + 1);
      double min_cos = 1.0;
      for (const auto& [a, b] : {std::pair{0, 0}, {2, 0}, {0, 2}, {2, 2}, {1, 0}, {1, 2}, {0, 1}, {2, 1}})
        min_cos = std::min(min_cos, glm::dot(axis, dir(2 * i + a, 2 * j + b)));
      const double radius = 1.1 * std::acos(std::clamp(min_cos, -1.0, 1.0)) + 1e-7;
      cones[g.cell(i, j)] = {axis, std::cos(radius), std::sin(radius)};
    }
  return cones;
}

/// Cells whose every direction meets one triangle first (most of the palate's, where a cell is
/// a fifth of a millimetre across and a triangle one): the cone of the cell lies inside the
/// triangle's three edge planes, and every other candidate's bound is beyond the triangle's
/// farthest point in the cone. first_hit then needs that triangle's plane only.
void mark_single_triangle_cells(LinerGrid& g, const std::vector<CellCone>& cones) {
  for (std::size_t c = 0; c < cones.size(); ++c) {
    const CellCone& cone = cones[c];
    const double margin = cone.sin_radius;
    LinerGrid::Cell& cell = g.cells[c];
    for (std::uint32_t k = cell.first; k < cell.end; ++k) {
      const LinerGrid::Triangle& t = g.triangles[g.candidates[k].triangle];
      double s[3];
      for (int e = 0; e < 3; ++e) {
        const double len = glm::length(t.edge[e]);
        s[e] = len > 0.0 ? glm::dot(t.edge[e], cone.axis) / len : 0.0;
      }
      const bool inside = (s[0] >= margin && s[1] >= margin && s[2] >= margin) || (s[0] <= -margin && s[1] <= -margin && s[2] <= -margin);
      if (!inside) continue;
      const double n_len = glm::length(t.n);
      const double narrowest = cone.narrowest_cos(std::min(1.0, std::abs(glm::dot(t.n, cone.axis)) / n_len));
      if (narrowest <= 1e-3) break;  // grazing: no useful bound
      const double farthest = std::abs(t.plane_offset) / n_len / narrowest * (1.0 + 1e-9) + 1e-4;
      bool alone = true;
      for (std::uint32_t m = cell.first; m < cell.end && alone; ++m) alone = m == k || g.candidates[m].near_mm >= farthest;
      if (alone) cell.single = g.candidates[k].triangle;
      break;  // the cone lies inside at most one triangle of a surface seen once
    }
  }
}

/// Casts every ray, keeping its nearest hit (each triangle is tested only against the rays it can
/// reach), and keeps the triangles for first_hit with what build_cells needs of them.
struct TriangleReach {
  Reach reach;
  std::array<glm::dvec3, 3> q;  ///< corners relative to O
};
void cast_rays(const TriangleSet& roof, LinerGrid& g, std::vector<TriangleReach>& reaches) {
  const int nlon = g.nlon, nlat = g.nlat;
  std::vector<double> t(static_cast<std::size_t>(nlon + 1) * static_cast<std::size_t>(nlat + 1),
                        std::numeric_limits<double>::infinity());
  std::vector<glm::dvec3> dirs(t.size());
  for (int i = 0; i <= nlon; ++i)
    for (int j = 0; j <= nlat; ++j) dirs[static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j)] = g.direction(i, j);
  g.triangles.clear();
  reaches.clear();
  g.ray_triangle.assign(t.size(), 0);
  for (std::size_t k = 0; k + 2 < roof.indices.size(); k += 3) {
    glm::dvec3 p[3];
    for (int m = 0; m < 3; ++m) p[m] = glm::dvec3(roof.positions_mm[roof.indices[k + static_cast<std::size_t>(m)]]);
    const Reach r = reach_of(g, p);
    for (int i = r.ray_i.lo; i <= r.ray_i.hi; ++i)
      for (int j = r.ray_j.lo; j <= r.ray_j.hi; ++j) {
        const std::size_t at = static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j);
        // ray_triangle_distance widens its barycentric bounds, so a ray through an edge shared by
        // two triangles cannot slip between them (a spurious miss would open a hole in the liner).
        const double hit = ray_triangle_distance(g.origin, dirs[at], p[0], p[1], p[2]);
        if (hit > 0.0 && hit < t[at]) {
          t[at] = hit;
          g.ray_triangle[at] = static_cast<std::uint32_t>(k / 3);
        }
      }
    // The box in cell units, widened by a float step so the float comparison in first_hit
    // cannot pass over a triangle the direction meets.
    auto units = [](double angle, double first, double inv_step, float widen) {
      return std::nextafter(std::nextafter(static_cast<float>(std::clamp((angle - first) * inv_step, -1e6, 1e6)), widen), widen);
    };
    const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    const glm::dvec3 q0 = p[0] - g.origin, q1 = p[1] - g.origin, q2 = p[2] - g.origin;
    g.triangles.push_back({n, glm::dot(n, q0), {glm::cross(q0, q1), glm::cross(q1, q2), glm::cross(q2, q0)}, units(r.lon_lo, g.lon0, g.inv_step_lon, -1e30f),
                           units(r.lon_hi, g.lon0, g.inv_step_lon, 1e30f), units(r.lat_lo, g.lat0, g.inv_step_lat, -1e30f),
                           units(r.lat_hi, g.lat0, g.inv_step_lat, 1e30f)});
    reaches.push_back({r, {q0, q1, q2}});
  }
  g.radius_mm.resize(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) g.radius_mm[k] = std::isfinite(t[k]) ? static_cast<float>(t[k]) : -1.0f;
}

/// Gives every cell its candidates: the triangles whose angular box reaches the cell and whose
/// spherical triangle (the cone of directions from O through it) is not wholly outside the
/// cell's cone, each with a lower bound on where a ray of the cell can meet it, nearest first;
/// then the cells' bounds and their single triangles.
void build_cells(LinerGrid& g, const std::vector<TriangleReach>& reaches) {
  const int nlon = g.nlon, nlat = g.nlat;
  const std::size_t cells = static_cast<std::size_t>(nlon) * static_cast<std::size_t>(nlat);
  const std::vector<CellCone> cones = cell_cones(g);
  // Whether a ray in cone can meet triangle t: not when the cone lies wholly outside one of the
  // planes through O and its edges (the triangle's orientation seen from O decides the side).
  auto can_meet = [](const LinerGrid::Triangle& t, double orientation, const CellCone& cone) {
    if (orientation == 0.0) return true;  // degenerate seen from O: keep it
    const double margin = cone.sin_radius;
    for (const glm::dvec3& e : t.edge) {
      const double len = glm::length(e);
      if (len > 0.0 && orientation * glm::dot(e, cone.axis) < -margin * len) return false;
    }
    return true;
  };
  std::vector<double> orientation(g.triangles.size());
  for (std::size_t tri = 0; tri < g.triangles.size(); ++tri) {
    const auto& q = reaches[tri].q;
    const double v = glm::dot(glm::cross(q[0], q[1]), q[2]);
    orientation[tri] = v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0;
  }
  auto for_each_reached = [&](auto visit) {
    for (std::uint32_t tri = 0; tri < g.triangles.size(); ++tri) {
      const Reach& r = reaches[tri].reach;
      for (int i = r.cell_i.lo; i <= r.cell_i.hi; ++i)
        for (int j = r.cell_j.lo; j <= r.cell_j.hi; ++j)
          if (can_meet(g.triangles[tri], orientation[tri], cones[g.cell(i, j)])) visit(tri, g.cell(i, j));
    }
  };
  std::vector<std::uint32_t> count(cells, 0);
  for_each_reached([&](std::uint32_t, std::size_t c) { ++count[c]; });
  // Candidate lists (compressed rows), each sorted nearest first, and the cells' bounds.
  g.cells.assign(cells, LinerGrid::Cell{});
  std::vector<std::uint32_t> fill(cells);
  for (std::size_t c = 0, at = 0; c < cells; at += count[c], ++c) {
    g.cells[c].first = fill[c] = static_cast<std::uint32_t>(at);
    g.cells[c].end = static_cast<std::uint32_t>(at + count[c]);
  }
  g.candidates.resize(cells == 0 ? 0 : g.cells.back().end);
  // Per triangle: the nearest point to O, the unit normal, O's distance to the plane, the
  // farthest corner.
  struct Near {
    double near_mm, plane_mm, far_mm;
    glm::dvec3 unit_n;
  };
  std::vector<Near> near(g.triangles.size());
  for (std::size_t tri = 0; tri < g.triangles.size(); ++tri) {
    const LinerGrid::Triangle& tr = g.triangles[tri];
    const auto& q = reaches[tri].q;
    const double n_len = glm::length(tr.n);
    near[tri] = {point_triangle_distance_mm(glm::dvec3(0.0), q[0], q[1], q[2]), n_len > 0.0 ? std::abs(tr.plane_offset) / n_len : 0.0,
                 std::max({glm::length(q[0]), glm::length(q[1]), glm::length(q[2])}) + 1e-4,
                 n_len > 0.0 ? tr.n / n_len : glm::dvec3(0.0)};
  }
  for_each_reached([&](std::uint32_t tri, std::size_t c) {
    // A ray in the cell meets the plane at plane_mm / |n . d| >= plane_mm / max over the cell's
    // cone of |n . d|: for the roof seen from inside, the neighbours of the triangle a ray hits
    // are met farther than that hit, so first_hit stops after one ray test.
    const Near& n = near[tri];
    const CellCone& cone = cones[c];
    const double facing = cone.widest_cos(std::min(1.0, std::abs(glm::dot(n.unit_n, cone.axis))));
    const double bound = std::max(n.near_mm, facing > 0.0 ? n.plane_mm / facing : 0.0) * (1.0 - 1e-9) - 1e-4;
    g.candidates[fill[c]++] = {tri, std::max(0.0f, static_cast<float>(bound))};
  });
  for (std::size_t c = 0; c < cells; ++c) {
    LinerGrid::Cell& cell = g.cells[c];
    const auto first = g.candidates.begin() + cell.first, last = g.candidates.begin() + cell.end;
    std::sort(first, last, [](const LinerGrid::Candidate& a, const LinerGrid::Candidate& b) {
      return a.near_mm < b.near_mm || (a.near_mm == b.near_mm && a.triangle < b.triangle);
    });
    for (auto it = first; it != last; ++it) {
      cell.near_mm = std::min(cell.near_mm, it->near_mm);
      cell.far_mm = std::max(cell.far_mm, static_cast<float>(near[it->triangle].far_mm));
    }
  }
  mark_single_triangle_cells(g, cones);
}

/// Hit point of every ray (for rays that missed: O), in the order of radius_mm.
std::vector<glm::dvec3> hit_points(const LinerGrid& g) {
  std::vector<glm::dvec3> out(g.radius_mm.size(), g.origin);
  for (int i = 0; i <= g.nlon; ++i)
    for (int j = 0; j <= g.nlat; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * static_cast<std::size_t>(g.nlat + 1) + static_cast<std::size_t>(j);
      if (g.radius_mm[k] >= 0.0f) out[k] = g.origin + g.direction(i, j) * static_cast<double>(g.radius_mm[k]);
    }
  return out;
}

}  // namespace

void LinerOptions::validate() const {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(origin_mm[a])) throw OptionError("origin_mm", "must be finite");
  check_steps("longitude_steps", longitude_steps);
  check_steps("latitude_steps", latitude_steps);
  check_range("lon_min_deg", lon_min_deg, "lon_max_deg", lon_max_deg, 180.0);
  check_range("lat_min_deg", lat_min_deg, "lat_max_deg", lat_max_deg, 90.0);
  if (voxels_per_axis < 1 || voxels_per_axis > 256)
    throw OptionError("voxels_per_axis", "must be 1 to 256, got " + std::to_string(voxels_per_axis));
}

struct Liner::Impl {
  LinerOptions options;
  LinerStats stats;
  LinerGrid grid;
  VoxelScreen screen;
};

Liner::Liner(const TriangleSet& roof, const LinerOptions& options) : impl_(std::make_unique<Impl>()) {
  options.validate();
  if (roof.indices.size() % 3 != 0)
    throw InputError("roof", "index count " + std::to_string(roof.indices.size()) + " is not a multiple of 3");
  for (std::size_t k = 0; k < roof.indices.size(); ++k)
    if (roof.indices[k] >= roof.positions_mm.size())
      throw InputError("roof", "index " + std::to_string(k) + " is " + std::to_string(roof.indices[k]) + ", but there are only " +
                                   std::to_string(roof.positions_mm.size()) + " positions");
  impl_->options = options;
  LinerGrid& g = impl_->grid;
  g.origin = glm::dvec3(options.origin_mm);
  g.nlon = options.longitude_steps;
  g.nlat = options.latitude_steps;
  g.lon0 = options.lon_min_deg * kDeg;
  g.lat0 = options.lat_min_deg * kDeg;
  g.step_lon = (options.lon_max_deg - options.lon_min_deg) * kDeg / g.nlon;
  g.step_lat = (options.lat_max_deg - options.lat_min_deg) * kDeg / g.nlat;
  g.inv_step_lon = 1.0 / g.step_lon;
  g.inv_step_lat = 1.0 / g.step_lat;
  std::vector<TriangleReach> reaches;
  cast_rays(roof, g, reaches);
  build_cells(g, reaches);
  impl_->stats.rays = g.radius_mm.size();
  impl_->stats.rays_hit = static_cast<std::size_t>(std::count_if(g.radius_mm.begin(), g.radius_mm.end(), [](float r) { return r >= 0.0f; }));
  impl_->stats.candidates = g.candidates.size();
  impl_->stats.single_triangle_cells = static_cast<std::size_t>(
      std::count_if(g.cells.begin(), g.cells.end(), [](const LinerGrid::Cell& c) { return c.single != LinerGrid::kNone; }));
  impl_->stats.cells_with_candidates = static_cast<std::size_t>(
      std::count_if(g.cells.begin(), g.cells.end(), [](const LinerGrid::Cell& c) { return c.end > c.first; }));
  const std::vector<glm::dvec3> hits = hit_points(g);
  if (options.voxel_screen) impl_->screen = build_voxel_screen(g, hits, options.voxels_per_axis, impl_->stats);
}

Liner::~Liner() = default;
Liner::Liner(Liner&&) noexcept = default;
Liner& Liner::operator=(Liner&&) noexcept = default;

std::size_t Liner::correct(std::span<glm::vec3> points) const {
  const LinerGrid& g = impl_->grid;
  const bool screen = impl_->options.voxel_screen;
  std::size_t moved = 0;
  for (glm::vec3& p : points) {
    const VoxelClass cls = screen ? impl_->screen.at(p) : VoxelClass::Borderline;
    if (cls == VoxelClass::Inside) continue;  // nearer O than the roof: no trigonometry
    const glm::dvec3 v = glm::dvec3(p) - g.origin;
    const double d2 = glm::dot(v, v);
    if (d2 == 0.0) continue;
    LinerGrid::Lookup at;
    if (!g.locate(v, at)) continue;
    const double dist = std::sqrt(d2);
    // Nearer O than every triangle the cell's rays can meet: not beyond, no ray test.
    if (cls != VoxelClass::Outside && !(dist > g.cells[at.cell].near_mm + kContactTolerance_mm)) continue;
    const double r = g.first_hit(at, v / dist);
    if (r <= 0.0) continue;  // the line from O meets no roof: nothing to be beyond
    if (cls != VoxelClass::Outside && !(dist > r + kContactTolerance_mm)) continue;  // Outside: beyond by construction
    p = glm::vec3(g.origin + v * (r / dist));
    ++moved;
  }
  return moved;
}

std::optional<double> Liner::radius_mm(const glm::vec3& point) const {
  const glm::dvec3 v = glm::dvec3(point) - impl_->grid.origin;
  double r;
  if (glm::dot(v, v) == 0.0 || !impl_->grid.radius_at(v, r)) return std::nullopt;
  return r;
}

std::optional<glm::vec3> Liner::ray_hit_mm(int i, int j) const {
  const LinerGrid& g = impl_->grid;
  if (i < 0 || i > g.nlon || j < 0 || j > g.nlat || g.radius(i, j) < 0.0f) return std::nullopt;
  return glm::vec3(g.origin + g.direction(i, j) * static_cast<double>(g.radius(i, j)));
}

glm::dvec3 Liner::ray_direction(int i, int j) const { return impl_->grid.direction(i, j); }

Liner::VoxelClass Liner::voxel_class(const glm::vec3& point) const {
  return impl_->options.voxel_screen ? impl_->screen.at(point) : VoxelClass::Borderline;
}

const LinerOptions& Liner::options() const { return impl_->options; }
const LinerStats& Liner::stats() const { return impl_->stats; }

}  // namespace vl::head
