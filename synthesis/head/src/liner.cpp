// The liner (seed section 4.3): rays from O at regular longitudes and latitudes, their first
// hits on the roof, and the correction of points beyond it along the line towards O.
#include "visemelab/head/liner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "liner_impl.hpp"
#include "visemelab/common/error.hpp"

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

/// Casts every ray, keeping its nearest hit. Each triangle is tested only against the rays in a
/// conservative angular box around it (its vertices' longitudes and latitudes widened by a
/// bound on how far its edges and interior reach beyond its vertices); triangles near a pole, across the +-180 seam, very large or close to O test all
/// longitudes or all rays.
void cast_rays(const TriangleSet& roof, LinerGrid& g) {
  const int nlon = g.nlon, nlat = g.nlat;
  std::vector<double> t(static_cast<std::size_t>(nlon + 1) * static_cast<std::size_t>(nlat + 1),
                        std::numeric_limits<double>::infinity());
  std::vector<glm::dvec3> dirs(t.size());
  for (int i = 0; i <= nlon; ++i)
    for (int j = 0; j <= nlat; ++j) dirs[static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j)] = g.direction(i, j);
  const double half_pi = 0.5 * std::numbers::pi;
  for (std::size_t k = 0; k + 2 < roof.indices.size(); k += 3) {
    glm::dvec3 p[3], u[3];
    double lon[3], lat[3];
    bool near_origin = false;
    for (int m = 0; m < 3; ++m) {
      p[m] = glm::dvec3(roof.positions_mm[roof.indices[k + static_cast<std::size_t>(m)]]);
      const glm::dvec3 v = p[m] - g.origin;
      const double len = glm::length(v);
      if (len < 1e-6) near_origin = true;
      u[m] = v / std::max(len, 1e-300);
      lon[m] = std::atan2(v.x, v.z);
      lat[m] = std::atan2(v.y, std::sqrt(v.x * v.x + v.z * v.z));
    }
    double size = 0.0;  // largest angle between two vertices as seen from O
    for (int m = 0; m < 3; ++m) size = std::max(size, std::acos(std::clamp(glm::dot(u[m], u[(m + 1) % 3]), -1.0, 1.0)));
    IndexRange ri{0, nlon}, rj{0, nlat};
    if (!near_origin && size < 1.0) {
      // Every point of a small spherical triangle is within its circumradius (at most
      // size / sqrt(3) for a flat one) of a vertex; larger ones take the whole size.
      const double pad = (size < 0.2 ? 0.6 * size : size) + 1e-7;
      const double lat_lo = std::min({lat[0], lat[1], lat[2]}) - pad, lat_hi = std::max({lat[0], lat[1], lat[2]}) + pad;
      rj = rays_within(lat_lo, lat_hi, g.lat0, g.step_lat, nlat);
      const double lon_lo = std::min({lon[0], lon[1], lon[2]}), lon_hi = std::max({lon[0], lon[1], lon[2]});
      const double polar = std::max(std::abs(lat_lo), std::abs(lat_hi));
      if (polar < half_pi && lon_hi - lon_lo < std::numbers::pi) {
        const double s = std::sin(pad) / std::cos(polar);
        if (s < 1.0) ri = rays_within(lon_lo - std::asin(s) - 1e-7, lon_hi + std::asin(s) + 1e-7, g.lon0, g.step_lon, nlon);
      }
    }
    for (int i = ri.lo; i <= ri.hi; ++i)
      for (int j = rj.lo; j <= rj.hi; ++j) {
        const std::size_t at = static_cast<std::size_t>(i) * static_cast<std::size_t>(nlat + 1) + static_cast<std::size_t>(j);
        // ray_triangle_distance widens its barycentric bounds, so a ray through an edge shared by
        // two triangles cannot slip between them (a spurious miss would open a hole in the liner).
        const double hit = ray_triangle_distance(g.origin, dirs[at], p[0], p[1], p[2]);
        if (hit > 0.0 && hit < t[at]) t[at] = hit;
      }
  }
  g.radius_mm.resize(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) g.radius_mm[k] = std::isfinite(t[k]) ? static_cast<float>(t[k]) : -1.0f;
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

/// Which triangles of each cell are covered: all three rays hit, and the triangle their hits
/// span does not meet the rays at more than `max_grazing` from head-on. A flat triangle that
/// steep is a jump from one surface to another behind it (a ray slipping between two teeth),
/// not a surface: bridging it would put the liner in mid-air, beyond the nearer surface.
std::size_t mark_cover(LinerGrid& g, const std::vector<glm::dvec3>& hits, double max_grazing_rad) {
  const bool never = max_grazing_rad >= 0.5 * std::numbers::pi;  // 90 degrees: every surface is seen
  const double min_cos = std::cos(max_grazing_rad);
  std::size_t jumps = 0;
  g.cover.assign(static_cast<std::size_t>(g.nlon) * static_cast<std::size_t>(g.nlat), 0);
  auto hit = [&](int i, int j) { return hits[static_cast<std::size_t>(i) * static_cast<std::size_t>(g.nlat + 1) + static_cast<std::size_t>(j)]; };
  auto surface = [&](int i0, int j0, int i1, int j1, int i2, int j2) {
    if (g.radius(i0, j0) < 0.0f || g.radius(i1, j1) < 0.0f || g.radius(i2, j2) < 0.0f) return false;
    if (never) return true;
    const glm::dvec3 a = hit(i0, j0), b = hit(i1, j1), c = hit(i2, j2);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double n_len = glm::length(n);
    const glm::dvec3 ray = glm::normalize((a + b + c) / 3.0 - g.origin);
    bool seen = std::abs(glm::dot(n, ray)) >= min_cos * n_len;
    if (n_len <= 1e-9 * (glm::dot(b - a, b - a) + glm::dot(c - a, c - a))) {
      // Two rays meeting at the pole: the hits span a segment, not a triangle. It is a jump when
      // no plane through it faces the ray within max_grazing, i.e. it runs nearly along the ray.
      glm::dvec3 e = b - a;
      if (glm::dot(c - a, c - a) > glm::dot(e, e)) e = c - a;
      if (glm::dot(c - b, c - b) > glm::dot(e, e)) e = c - b;
      const double e_len = glm::length(e);
      seen = e_len == 0.0 || std::abs(glm::dot(e, ray)) <= std::sin(max_grazing_rad) * e_len;
    }
    if (!seen) ++jumps;
    return seen;
  };
  for (int i = 0; i < g.nlon; ++i)
    for (int j = 0; j < g.nlat; ++j) {
      std::uint8_t& cov = g.cover[static_cast<std::size_t>(i) * static_cast<std::size_t>(g.nlat) + static_cast<std::size_t>(j)];
      if (surface(i, j, i + 1, j, i + 1, j + 1)) cov |= LinerGrid::kLower;
      if (surface(i, j, i + 1, j + 1, i, j + 1)) cov |= LinerGrid::kUpper;
    }
  return jumps;
}

}  // namespace

void LinerOptions::validate() const {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(origin_mm[a])) throw OptionError("origin_mm", "must be finite");
  check_steps("longitude_steps", longitude_steps);
  check_steps("latitude_steps", latitude_steps);
  check_range("lon_min_deg", lon_min_deg, "lon_max_deg", lon_max_deg, 180.0);
  check_range("lat_min_deg", lat_min_deg, "lat_max_deg", lat_max_deg, 90.0);
  if (!(max_grazing_deg > 0.0 && max_grazing_deg <= 90.0))
    throw OptionError("max_grazing_deg", "must be more than 0 and at most 90 degrees, got " + number(max_grazing_deg));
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
  cast_rays(roof, g);
  impl_->stats.rays = g.radius_mm.size();
  impl_->stats.rays_hit = static_cast<std::size_t>(std::count_if(g.radius_mm.begin(), g.radius_mm.end(), [](float r) { return r >= 0.0f; }));
  const std::vector<glm::dvec3> hits = hit_points(g);
  impl_->stats.triangles_at_jumps = mark_cover(g, hits, options.max_grazing_deg * kDeg);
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
    if (cls == VoxelClass::Inside) continue;  // nearer O than the liner: no trigonometry
    const glm::dvec3 v = glm::dvec3(p) - g.origin;
    const double d2 = glm::dot(v, v);
    if (d2 == 0.0) continue;
    double r;
    if (!g.radius_at(v, r)) continue;
    const double dist = std::sqrt(d2);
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
