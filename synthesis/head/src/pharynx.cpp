// The posterior pharyngeal wall mesh (dimensions in pharynx.hpp): a closed part of the skull.
//
// Its rings are horizontal cross-sections from the top of the nasopharynx down the oropharynx.
// Each is a U-shaped band open to the front: the lumen's wall (the airway side) runs round a
// half-ellipse from the right lateral wall's front edge, across the posterior wall, to the left
// lateral wall's front edge, then back along the outer side thickness_mm further out. In the
// sagittal plane the posterior wall's anterior surface follows one profile: straight down the
// oropharynx (leaning forward by oropharynx_slope_deg) up to the palatal plane, then curving
// forward into the roof (roof_radius_mm).
//
// Placement: the profile is shifted back and forth (z) until the raised velum (velum_opening
// 0, the shape the palate builder just added) touches it without passing through: velar
// closure against the wall at about the palatal plane, wherever the velum's dimensions put the
// velar knee. No parameter field is attached to these vertices (fields.cpp skips them).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "builder.hpp"
#include "palate.hpp"
#include "pharynx.hpp"
#include "shaping.hpp"

namespace vl::head {
namespace {

using glm::dvec3;
using shaping::smoothstep;
constexpr int kRings = 40, kInnerColumns = 21, kOuterColumns = 15;

/// Forward offset (mm, +z) of the wall's midline anterior surface at height d above the
/// palatal plane, relative to where it crosses the palatal plane.
double profile_offset(double d) {
  if (d <= 0.0) return -d * std::tan(kPharynx.oropharynx_slope_deg * std::numbers::pi / 180.0);
  const double r = kPharynx.roof_radius_mm;
  return r - std::sqrt(std::max(0.0, r * r - d * d));
}

/// How far the lateral walls reach forward at height d: lateral_depth_mm, fading over the last
/// end_taper_mm at both ends (the tube closes into the roof above and narrows below instead of
/// ending like a cut pipe).
double lateral_depth(double d) {
  const double top = kPharynx.nasopharynx_height_mm, bottom = -kPharynx.oropharynx_length_mm, e = kPharynx.end_taper_mm;
  return kPharynx.lateral_depth_mm * (0.15 + 0.85 * smoothstep(top, top - e, d) * smoothstep(bottom, bottom + e, d));
}

/// Forward offset of the lumen's wall at (x, height d) from its midline (the half-ellipse of
/// the lateral walls), or infinity outside the lumen's width.
double lumen_offset(double x, double d) {
  const double u = std::abs(x) / kPharynx.lumen_half_width_mm;
  if (u >= 1.0) return std::numeric_limits<double>::infinity();
  return lateral_depth(d) * (1.0 - std::sqrt(1.0 - u * u));
}

}  // namespace

void build_pharynx(Builder& b, Head::Impl& impl) {
  const PalateShape& shape = palate_shape();
  // The palatal plane at the PNS: midway through the palate's shell at the junction (the same
  // point the velum hangs from).
  const dvec3 pns = shape.oral(1.0, 0.0) + dvec3(0.0, 0.5 * kPalate.shell_thickness_mm, 0.0);
  const double top = kPharynx.nasopharynx_height_mm, bottom = -kPharynx.oropharynx_length_mm;

  // z of the wall's midline at the palatal plane: the largest z at which no raised velum vertex
  // lies behind the lumen's wall (the velum is the builder's latest part).
  const Range velum = impl.part_vertices[static_cast<std::size_t>(Part::Velum)];
  double wall_z = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = velum.begin; i < velum.end; ++i) {
    const OMesh::Point q = b.mesh.point(OMesh::VertexHandle(static_cast<int>(i)));
    const double d = q[1] - pns.y;
    const double lateral = lumen_offset(q[0], d);
    if (d < bottom || d > top || std::isinf(lateral)) continue;  // wider: the junction, in front of the walls
    wall_z = std::min(wall_z, q[2] - profile_offset(d) - lateral);
  }
  if (!std::isfinite(wall_z)) throw std::logic_error("build_pharynx: no raised velum vertex within the wall's height and width (build the velum first)");
  impl.pharynx_wall_mm = glm::vec3(0.0f, static_cast<float>(pns.y), static_cast<float>(wall_z));

  const double hw = kPharynx.lumen_half_width_mm, th = kPharynx.thickness_mm;
  Builder::Grid g;
  for (int r = 0; r < kRings; ++r) {
    const double d = top + (bottom - top) * r / (kRings - 1.0);
    const double y = pns.y + d, z = wall_z + profile_offset(d), depth = lateral_depth(d);
    std::vector<dvec3> ring;
    // The lumen's wall from the right front edge (phi = -pi/2) round to the left one ...
    for (int c = 0; c < kInnerColumns; ++c) {
      const double phi = std::numbers::pi * (c / (kInnerColumns - 1.0) - 0.5);
      ring.emplace_back(hw * std::sin(phi), y, z + depth * (1.0 - std::cos(phi)));
    }
    // ... then the outer side back from left to right, thickness_mm further out (the front
    // edges are faces thickness_mm wide).
    for (int c = 0; c < kOuterColumns; ++c) {
      const double phi = std::numbers::pi * (0.5 - c / (kOuterColumns - 1.0));
      ring.emplace_back((hw + th) * std::sin(phi), y, z - th + (depth + th) * (1.0 - std::cos(phi)));
    }
    g.rings.push_back(std::move(ring));
  }
  auto pole = [&](double d, double beyond) {
    return dvec3(0.0, pns.y + d + beyond, wall_z + profile_offset(d) - 0.5 * th);
  };
  g.pole0 = pole(top, 1.0);
  g.pole1 = pole(bottom, -1.0);
  VertexInfo vi;
  vi.part = Part::Pharynx;
  const Range pr = b.add_closed_grid(g, [](int, int) { return Material::Palate; }, [vi](int, int) { return vi; });
  impl.part_vertices[static_cast<std::size_t>(Part::Pharynx)] = pr;
}

}  // namespace vl::head
