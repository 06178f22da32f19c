#include "roof_testing.hpp"

#include "head_impl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "visemelab/common/random.hpp"
#include "visemelab/head/proximity.hpp"

namespace vl::head::testing {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

// Arch of the vault's rim (the lingual gum line): z = kRimFront - kRimK x^2 at y = kRimY.
constexpr double kRimFront = -14.0, kRimK = 0.09, kRimY = 9.0, kBack = -57.0, kVaultRise = 11.0;
// Upper teeth widths front to back (central incisor .. second molar), as in parts.cpp.
constexpr double kToothWidth[7] = {8.5, 6.5, 7.5, 7.0, 6.5, 10.0, 9.5};

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// Arc length along the rim from the midline to x (signed like x).
double rim_arc(double x) {
  const double w = 2.0 * kRimK * std::abs(x);
  return std::copysign((w * std::sqrt(1.0 + w * w) + std::asinh(w)) / (4.0 * kRimK), x);
}

/// 0..1 bulge of the tooth under arc position s (one smooth hump per tooth, zero between).
double tooth_bulge(double s, double half_arc) {
  double total = 0.0;
  for (double w : kToothWidth) total += w;
  double a = 0.0, at = std::abs(s) * total / half_arc;
  for (double w : kToothWidth) {
    if (at <= a + w) {
      const double phase = std::sin(kPi * (at - a) / w);
      return phase * phase;
    }
    a += w;
  }
  return 0.0;
}

/// Closest point of triangle abc to p (the Voronoi-region walk of Ericson, Real-Time Collision
/// Detection, 5.1.5).
dvec3 closest_on_triangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
  const dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Nearest {
  dvec3 point;
  double signed_mm;
};

Nearest nearest(const TriangleSet& roof, const glm::vec3& pf) {
  const dvec3 p(pf);
  auto corner = [&](std::size_t k, int m) { return dvec3(roof.positions_mm[roof.indices[k + static_cast<std::size_t>(m)]]); };
  auto tie_of = [](double d2) { return d2 + 1e-9 * (1.0 + d2); };
  double best = std::numeric_limits<double>::infinity();
  dvec3 best_point(0.0);
  std::vector<std::pair<double, std::size_t>> ties;  // (distance^2, first index) within tie_of(best)
  for (std::size_t k = 0; k + 2 < roof.indices.size(); k += 3) {
    const dvec3 q = closest_on_triangle(p, corner(k, 0), corner(k, 1), corner(k, 2));
    const double d2 = glm::dot(p - q, p - q);
    if (d2 > tie_of(best)) continue;
    if (d2 < best) {
      best = d2;
      best_point = q;
      std::erase_if(ties, [&](const auto& t) { return t.first > tie_of(best); });
    }
    ties.emplace_back(d2, k);
  }
  // Side: among the triangles as near as the nearest (shared edges and vertices), the one whose
  // normal is most nearly parallel to p - q decides.
  double best_cos = -1.0, sign = 1.0;
  const dvec3 off = p - best_point;
  const double off_len = glm::length(off);
  for (const auto& [d2, k] : ties) {
    const dvec3 n = glm::cross(corner(k, 1) - corner(k, 0), corner(k, 2) - corner(k, 0));
    const double nl = glm::length(n);
    if (nl == 0.0) continue;
    const double cosv = off_len > 0.0 ? glm::dot(off, n) / (off_len * nl) : 1.0;
    if (std::abs(cosv) > best_cos) {
      best_cos = std::abs(cosv);
      sign = cosv >= 0.0 ? 1.0 : -1.0;
    }
  }
  return {best_point, sign * std::sqrt(best)};
}

}  // namespace

TriangleSet synthetic_roof(const glm::vec3& facing, int resolution) {
  const int rows = 64 * resolution, cols = 32 * resolution, wall_rows = 12 * resolution;
  TriangleSet roof;
  auto add = [&](const dvec3& p) {
    roof.positions_mm.emplace_back(p);
    return static_cast<std::uint32_t>(roof.positions_mm.size() - 1);
  };
  // Vault: row r (front tip r = 0 .. back r = rows) is a half ellipse of half-width X (the rim's
  // half-width there) and height H; X is linear in r so the rim is evenly sampled.
  const double x_back = std::sqrt((kRimFront - kBack) / kRimK);
  std::vector<std::vector<std::uint32_t>> vault(static_cast<std::size_t>(rows + 1));
  for (int r = 0; r <= rows; ++r) {
    const double x_half = x_back * r / rows, z = kRimFront - kRimK * x_half * x_half;
    const double t = std::clamp((kRimFront - z) / 18.0, 0.0, 1.0), h = kVaultRise * t * (2.0 - t);
    for (int c = 0; c <= cols; ++c) {
      const double a = kPi * (static_cast<double>(c) / cols - 0.5);  // -pi/2 (left rim) .. pi/2
      vault[static_cast<std::size_t>(r)].push_back(add({x_half * std::sin(a), kRimY + h * std::cos(a), z}));
    }
  }
  auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const dvec3 pa(roof.positions_mm[a]), pb(roof.positions_mm[b]), pc(roof.positions_mm[c]);
    const dvec3 n = glm::cross(pb - pa, pc - pa);
    if (glm::length(n) < 1e-9) return;  // the collapsed front row
    if (glm::dot(n, dvec3(facing) - (pa + pb + pc) / 3.0) < 0.0) std::swap(b, c);
    roof.indices.insert(roof.indices.end(), {a, b, c});
  };
  auto quads = [&](const std::vector<std::vector<std::uint32_t>>& grid) {
    for (std::size_t r = 0; r + 1 < grid.size(); ++r)
      for (std::size_t c = 0; c + 1 < grid[r].size(); ++c) {
        triangle(grid[r][c], grid[r + 1][c], grid[r + 1][c + 1]);
        triangle(grid[r][c], grid[r + 1][c + 1], grid[r][c + 1]);
      }
  };
  quads(vault);
  // Teeth wall: columns along the rim from the left back end through the front to the right back
  // end, sharing the vault's rim vertices; rows down to the incisal edge, bulging inwards.
  const double half_arc = rim_arc(x_back);
  std::vector<std::vector<std::uint32_t>> wall(static_cast<std::size_t>(wall_rows + 1));
  for (int m = -rows; m <= rows; ++m) {
    const std::size_t r = static_cast<std::size_t>(std::abs(m));
    const std::uint32_t rim = vault[r][m < 0 ? 0 : static_cast<std::size_t>(cols)];
    const dvec3 top(roof.positions_mm[rim]);
    const dvec3 outward = glm::normalize(dvec3(2.0 * kRimK * top.x, 0.0, 1.0));
    const double s = rim_arc(top.x), bulge = tooth_bulge(s, half_arc);
    const double edge_y = 2.5 * smoothstep(0.0, half_arc, std::abs(s));
    wall[0].push_back(rim);
    for (int h = 1; h <= wall_rows; ++h) {
      const double eta = static_cast<double>(h) / wall_rows;
      const double in = 0.8 * bulge * std::sin(kPi * eta) - 2.0 * eta * eta;  // proclined crowns
      wall[static_cast<std::size_t>(h)].push_back(add({top.x - outward.x * in, kRimY - (kRimY - edge_y) * eta, top.z - outward.z * in}));
    }
  }
  quads(wall);
  return roof;
}

const TriangleSet& shared_roof() {
  static const TriangleSet roof = synthetic_roof();
  return roof;
}

const Liner& shared_liner(bool voxel_screen) {
  auto build = [](bool screen) {
    LinerOptions o;
    o.voxel_screen = screen;
    return Liner(shared_roof(), o);
  };
  static const Liner on = build(true), off = build(false);
  return voxel_screen ? on : off;
}

double signed_distance_mm(const TriangleSet& roof, const glm::vec3& p) { return nearest(roof, p).signed_mm; }

std::optional<double> first_hit_mm(const TriangleSet& roof, const glm::dvec3& o, const glm::dvec3& d) {
  const std::optional<RayHit> hit = first_hit(roof, o, d);
  if (!hit) return std::nullopt;
  return hit->distance;
}

std::size_t project_onto_nearest(const TriangleSet& roof, std::span<glm::vec3> points) {
  std::size_t moved = 0;
  for (glm::vec3& p : points) {
    const Nearest n = nearest(roof, p);
    if (n.signed_mm < 0.0) {
      p = glm::vec3(n.point);
      ++moved;
    }
  }
  return moved;
}

LinerDeviation liner_deviation(const Liner& liner, const TriangleSet& roof, int samples, std::uint64_t seed) {
  SeededRandom rng(seed);
  const LinerOptions& o = liner.options();
  const dvec3 origin(o.origin_mm);
  const double sin_lo = std::sin(o.lat_min_deg * kPi / 180.0), sin_hi = std::sin(o.lat_max_deg * kPi / 180.0);
  LinerDeviation dev;
  for (int k = 0; k < samples; ++k) {
    const double lon = rng.uniform(o.lon_min_deg, o.lon_max_deg) * kPi / 180.0, lat = std::asin(rng.uniform(sin_lo, sin_hi));
    const dvec3 d(std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon));
    const auto r = liner.radius_mm(glm::vec3(origin + 10.0 * d));
    if (!r) continue;
    const auto ref = first_hit_mm(roof, origin, d);
    if (!ref) {
      ++dev.over_edge;
      continue;
    }
    dev.beyond_mm = std::max(dev.beyond_mm, *r - *ref);
    dev.nearer_mm = std::max(dev.nearer_mm, *ref - *r);
    ++dev.compared;
  }
  return dev;
}

std::vector<glm::vec3> tongue_cloud(int along, int across) {
  std::vector<glm::vec3> out;
  for (int a = 0; a < along; ++a) {
    const double theta = kPi * (a + 0.5) / along;  // back (z - 27) to tip (z + 27)
    for (int b = 0; b < across; ++b) {
      const double phi = kPi * (b + 0.5) / across;  // right side over the top to the left side
      out.emplace_back(16.0 * std::cos(phi) * std::sin(theta), -4.0 + 12.0 * std::sin(phi) * std::sin(theta),
                       -36.0 - 26.0 * std::cos(theta));
    }
  }
  return out;
}

std::vector<glm::vec3> transformed(std::span<const glm::vec3> points, const glm::vec3& pivot, const glm::vec3& angles_deg,
                                   const glm::vec3& shift_mm) {
  glm::dmat4 m(1.0);
  m = glm::translate(m, dvec3(pivot) + dvec3(shift_mm));
  m = glm::rotate(m, glm::radians(double(angles_deg.z)), dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(double(angles_deg.y)), dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(double(angles_deg.x)), dvec3(1, 0, 0));
  m = glm::translate(m, -dvec3(pivot));
  std::vector<glm::vec3> out;
  out.reserve(points.size());
  for (const glm::vec3& p : points) out.emplace_back(m * glm::dvec4(dvec3(p), 1.0));
  return out;
}

std::vector<glm::vec3> tongue_before_collision(const Head& head, std::span<const double> values) {
  const Head::Impl& im = head.impl();
  const Head::Impl::FrameValues f = im.frame_values(im.to_params(values));
  const Range t = im.part_vertices[static_cast<std::size_t>(Part::Tongue)];
  std::vector<glm::vec3> out;
  out.reserve(t.size());
  for (std::uint32_t i = t.begin; i < t.end; ++i) out.push_back(im.deformed_vertex(i, f));
  return out;
}

std::size_t correct_like_the_head(const Head& head, std::span<glm::vec3> points) {
  return head.impl().apply_tongue_collision(points);
}

}  // namespace vl::head::testing

namespace vl::head::testing {

double depth_inside_upper_parts_mm(const Head& head, const glm::vec3& pf) {
  const Head::Impl& im = head.impl();
  const dvec3 p(pf);
  // An odd number of crossings along a fixed, arbitrary direction: inside that closed part.
  const dvec3 dir = glm::normalize(dvec3(0.31, 0.87, 0.38));
  double depth = 0.0;
  for (Part part : {Part::Palate, Part::UpperGums, Part::UpperTeeth}) {
    const Range tr = im.part_triangles[static_cast<std::size_t>(part)];
    // The head's own rest mesh: the talker's for a reshaped head (these parts never move).
  auto corner = [&](std::uint32_t t, int m) { return dvec3(im.rest.positions_mm[im.rest.indices[3 * t + static_cast<std::uint32_t>(m)]]); };
    int crossings = 0;
    for (std::uint32_t t = tr.begin; t < tr.end; ++t) crossings += ray_triangle_distance(p, dir, corner(t, 0), corner(t, 1), corner(t, 2)) > 0.0;
    if (crossings % 2 == 0) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::uint32_t t = tr.begin; t < tr.end; ++t) nearest = std::min(nearest, point_triangle_distance_mm(p, corner(t, 0), corner(t, 1), corner(t, 2)));
    depth = std::max(depth, nearest);
  }
  return depth;
}

}  // namespace vl::head::testing
