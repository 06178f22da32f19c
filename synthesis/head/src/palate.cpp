// Hard palate and velum meshes (seed section 4.1, Figures 3-4), dimensions in palate.hpp.
//
// Hard palate: a closed shell over the inside of the upper arch. Its rings are cross-sections
// at fixed z from the front (behind the central incisors) to the hard/soft palate junction;
// each ring runs along the oral surface from the right rim to the left rim, then back along
// the top surface shell_thickness_mm above. The rim follows the upper gum line a little inside
// the gum band (parts.cpp gum_station), so the upper teeth stand in the palate's rim and the
// alveolar ridge behind the incisors rises continuously into the vault.
//
// Velum: a closed part whose first ring is the palate's last ring (the junction, shared
// positions), then cross-sections along a curved centreline blending from the palate's shape
// into a lens 9 mm thick, narrowing to the uvula. The build shape is the raised velum
// (velum_opening 0); the lowered shape (1) uses the same offsets on another centreline and is
// stored per vertex for the patch morph (fields.cpp). Both centrelines leave the junction
// straight back, and the junction ring's offsets are the palate's own, so the junction never
// moves.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "builder.hpp"
#include "palate.hpp"
#include "shaping.hpp"

namespace vl::head {
namespace {

using glm::dvec3;
using shaping::smoothstep;
constexpr double kPi = std::numbers::pi;

// Grid layout of the palate rings: oral columns at across = -cos(pi c / (n-1)) (dense at the
// steep rims), then the top surface's interior columns back from left to right.
constexpr int kPalateRings = 30, kOralColumns = 21, kTopColumns = 11;
constexpr int kRingColumns = kOralColumns + kTopColumns;
constexpr int kVelumRings = 26;

double oral_across(int c) { return -std::cos(kPi * c / (kOralColumns - 1)); }
double top_across(int k) { return std::cos(kPi * (k + 1.0) / (kTopColumns + 1.0)); }
double ring_along(int r) { return std::pow((r + 1.0) / kPalateRings, 1.4); }  // denser at the front

/// Piecewise smooth interpolation of 5 keys at t = 0, 0.2, 0.5, 0.75, 1.
double keyed(const double (&v)[5], double t) {
  static constexpr double kt[5] = {0.0, 0.2, 0.5, 0.75, 1.0};
  int k = 0;
  while (k < 3 && t > kt[k + 1]) ++k;
  return v[k] + (v[k + 1] - v[k]) * smoothstep(kt[k], kt[k + 1], t);
}

// Velum cross-section at t: half-width and thickness (the ellipse the ring blends into).
double velum_half_width(double t) {
  const double w = kVelum.half_width_mm;
  return w - (w - 0.75 * w) * smoothstep(0.3, 0.65, t) - (0.75 * w - kVelum.uvula_half_width_mm) * smoothstep(0.65, 0.8, t);
}
double velum_thickness(double t) {
  const double th = kVelum.thickness_mm;
  return 5.0 + (th - 5.0) * smoothstep(0.0, 0.3, t) - (th - kVelum.uvula_thickness_mm) * smoothstep(0.7, 0.82, t);
}

struct Frame {
  dvec3 centre, tangent, normal;  // normal: "up" of the cross-section in the sagittal plane
};
/// The centreline at arc-length fraction t for angle keys `deg`, by integrating the tangent.
Frame centreline(const dvec3& junction, const double (&deg)[5], double t) {
  const int steps = 200;
  dvec3 c = junction;
  auto tangent = [&](double u) {
    const double a = keyed(deg, u) * kPi / 180.0;
    return dvec3(0.0, std::sin(a), -std::cos(a));
  };
  for (int i = 0; i < steps; ++i) c += tangent((i + 0.5) / steps * t) * (kVelum.length_mm * t / steps);
  const dvec3 tan = tangent(t);
  return Frame{c, tan, dvec3(0.0, -tan.z, tan.y)};
}

}  // namespace

PalateShape::PalateShape() {
  // The rim: the upper gum band's lingual side, rim_inset_mm inside its surface, at the band's
  // mid-height, sampled along the left half of the arch (x >= 0).
  const double end = gum_band_end_mm(true);
  for (double s = 0.0; s <= end + 1e-9; s += 0.25) {
    const GumStation g = gum_station(true, s);
    const dvec3 p = g.centre - g.outward * (g.half_width_mm - kPalate.rim_inset_mm);
    if (!rim_.empty() && p.z >= rim_.back().z) continue;  // keep z strictly decreasing
    rim_.push_back({p.z, std::max(p.x, 0.0), p.y});
  }
  front_z_ = rim_.front().z;
  const dvec3 molar = upper_tooth_edge_mm(5);
  occlusal_y_ = molar.y;
  first_molar_z_ = molar.z;
}

void PalateShape::rim(double z, double& half_width, double& y) const {
  if (z >= rim_.front().z) {
    half_width = rim_.front().x;
    y = rim_.front().y;
    return;
  }
  if (z <= rim_.back().z) {  // behind the last molar: the maxillary tuberosity, as wide
    half_width = rim_.back().x;
    y = rim_.back().y;
    return;
  }
  std::size_t k = 1;
  while (rim_[k].z > z) ++k;
  const RimSample& a = rim_[k - 1];
  const RimSample& b = rim_[k];
  const double t = (z - a.z) / (b.z - a.z);
  half_width = a.x + t * (b.x - a.x);
  y = a.y + t * (b.y - a.y);
}

glm::dvec3 PalateShape::oral(double along, double across) const {
  along = std::clamp(along, 0.0, 1.0);
  across = std::clamp(across, -1.0, 1.0);
  const double z = front_z_ - along * kPalate.length_mm;
  double half_width, rim_y;
  rim(z, half_width, rim_y);
  // Midline height: the vault (vault_height above the occlusal plane, dropping towards the
  // junction), reached from the gum line through the alveolar ridge.
  const double vault_y = occlusal_y_ + kPalate.vault_height_mm - kPalate.posterior_drop_mm * smoothstep(first_molar_z_, junction_z(), z);
  const double d = front_z_ - z;
  const double ridge = std::pow(std::sin(0.5 * kPi * std::min(d / kPalate.ridge_length_mm, 1.0)), kPalate.ridge_exponent);
  const double mid_y = rim_y + (vault_y - rim_y) * ridge;
  const double profile = std::pow(std::max(0.0, 1.0 - std::pow(std::abs(across), kPalate.vault_p)), kPalate.vault_q);
  return dvec3(across * half_width, rim_y + (mid_y - rim_y) * profile, z);
}

glm::dvec3 PalateShape::oral_normal(double along, double across) const {
  // Central differences inside the parameter square (one-sided at its edges); d/dalong x
  // d/dacross points down (along runs to -z, across to +x).
  const double h = 1e-4;
  const double a = std::clamp(along, 0.01 + h, 1.0 - h), c = std::clamp(across, -1.0 + h, 1.0 - h);
  const dvec3 d_along = oral(a + h, c) - oral(a - h, c);
  const dvec3 d_across = oral(a, c + h) - oral(a, c - h);
  return glm::normalize(glm::cross(d_along, d_across));
}

const PalateShape& palate_shape() {
  static const PalateShape shape;
  return shape;
}

void build_palate(Builder& b, Head::Impl& impl) {
  const PalateShape& shape = palate_shape();
  const dvec3 up(0.0, kPalate.shell_thickness_mm, 0.0);
  auto ring_points = [&](double along) {
    std::vector<dvec3> ring;
    for (int c = 0; c < kOralColumns; ++c) ring.push_back(shape.oral(along, oral_across(c)));
    for (int k = 0; k < kTopColumns; ++k) ring.push_back(shape.oral(along, top_across(k)) + up);
    return ring;
  };
  Builder::Grid palate;
  for (int r = 0; r < kPalateRings; ++r) palate.rings.push_back(ring_points(ring_along(r)));
  const dvec3 front = shape.oral(0.0, 0.0);
  palate.pole0 = front + 0.5 * up + dvec3(0.0, 0.0, 0.8);
  // The junction ring's centre: midway through the shell at the midline.
  const dvec3 junction = shape.oral(1.0, 0.0) + 0.5 * up;
  palate.pole1 = junction + dvec3(0.0, 0.0, -1.0);  // inside the velum's first millimetre
  VertexInfo vi;
  vi.part = Part::Palate;
  auto palate_material = [](int, int) { return Material::Palate; };
  const Range pr = b.add_closed_grid(palate, palate_material, [vi](int, int) { return vi; });
  impl.part_vertices[static_cast<std::size_t>(Part::Palate)] = pr;
  impl.palate_grid = {pr.begin, kPalateRings, kRingColumns, kOralColumns};

  // Velum: ring r at t = r / (rings - 1); ring 0 is the palate's junction ring.
  const std::vector<dvec3>& junction_ring = palate.rings.back();
  auto velum_ring = [&](const double (&deg)[5], double t) {
    const Frame f = centreline(junction, deg, t);
    const double blend = smoothstep(0.0, 0.25, t);
    const double w = velum_half_width(t), th = velum_thickness(t);
    std::vector<dvec3> ring;
    for (int c = 0; c < kRingColumns; ++c) {
      // Lens point of the same column: oral columns on the lower face, top columns on the upper.
      const double a = c < kOralColumns ? oral_across(c) : top_across(c - kOralColumns);
      const double side = c < kOralColumns ? -1.0 : 1.0;
      const double lens_x = w * a, lens_n = side * 0.5 * th * std::sqrt(std::max(0.0, 1.0 - a * a));
      const dvec3 off = junction_ring[static_cast<std::size_t>(c)] - junction;  // in the (x, y) plane
      const double ox = off.x + (lens_x - off.x) * blend, on = off.y + (lens_n - off.y) * blend;
      ring.push_back(f.centre + dvec3(ox, 0.0, 0.0) + f.normal * on);
    }
    return ring;
  };
  auto velum_grid = [&](const double (&deg)[5]) {
    Builder::Grid g;
    for (int r = 0; r < kVelumRings; ++r) g.rings.push_back(velum_ring(deg, static_cast<double>(r) / (kVelumRings - 1)));
    g.pole0 = junction + dvec3(0.0, 0.0, 1.0);  // inside the palate's last millimetre
    const Frame tip = centreline(junction, deg, 1.0);
    g.pole1 = tip.centre + tip.tangent * (0.45 * kVelum.uvula_thickness_mm);  // the uvula's rounded end
    return g;
  };
  const Builder::Grid raised = velum_grid(kVelum.raised_deg);
  const Builder::Grid lowered = velum_grid(kVelum.lowered_deg);
  vi.part = Part::Velum;
  const Range vr = b.add_closed_grid(raised, palate_material, [vi](int, int) { return vi; });
  impl.part_vertices[static_cast<std::size_t>(Part::Velum)] = vr;
  // The lowered shape in the vertex order of add_closed_grid: pole0, rings, pole1.
  impl.velum_lowered_mm.clear();
  impl.velum_lowered_mm.emplace_back(lowered.pole0);
  for (const auto& ring : lowered.rings)
    for (const dvec3& p : ring) impl.velum_lowered_mm.emplace_back(p);
  impl.velum_lowered_mm.emplace_back(lowered.pole1);
}

void Head::Impl::build_roof() {
  // The roof the tongue may touch, for collisions and synthetic EPG: the palate's oral
  // triangles, and the triangles of the upper teeth and gums that face into the mouth (towards
  // a point on the midline 15 mm behind them, or towards the liner's origin, which sees the
  // rounded top of the gums behind the incisors; or down: the teeth's occlusal and incisal
  // faces), not those facing the lips and cheeks or up into the bone. A gum face seen from the
  // origin must be in: the palate's rim lies inside the gums, so without it the tongue would be
  // pushed onto the palate through the gum.
  roof = TriangleSet{};
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  auto add = [&](const std::uint32_t* tri) {
    for (int c = 0; c < 3; ++c) {
      const auto [it, added] = local.try_emplace(tri[c], static_cast<std::uint32_t>(roof.positions_mm.size()));
      if (added) roof.positions_mm.push_back(base.positions_mm[tri[c]]);
      roof.indices.push_back(it->second);
    }
  };
  const PalateGrid& g = palate_grid;
  const glm::vec3 origin = head_liner_options().origin_mm;
  auto oral = [&](std::uint32_t v) {
    if (v == g.first) return true;  // the front pole, where the rims meet
    const std::uint32_t k = v - g.first - 1u;
    return k < static_cast<std::uint32_t>(g.rings * g.columns) && static_cast<int>(k % static_cast<std::uint32_t>(g.columns)) < g.oral_columns;
  };
  const Range pt = part_triangles[static_cast<std::size_t>(Part::Palate)];
  for (std::uint32_t t = pt.begin; t < pt.end; ++t) {
    const std::uint32_t* tri = &base.indices[3 * t];
    if (oral(tri[0]) && oral(tri[1]) && oral(tri[2])) add(tri);
  }
  for (Part part : {Part::UpperTeeth, Part::UpperGums}) {
    const Range tr = part_triangles[static_cast<std::size_t>(part)];
    for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
      const std::uint32_t* tri = &base.indices[3 * t];
      const glm::vec3 a = base.positions_mm[tri[0]], b = base.positions_mm[tri[1]], c = base.positions_mm[tri[2]];
      const glm::vec3 n = face_normal(a, b, c);
      const float len = glm::length(n);
      if (len <= 0.0f) continue;
      const glm::vec3 u = n / len, centre = (a + b + c) / 3.0f;
      const glm::vec3 inward = glm::normalize(glm::vec3(-centre.x, 0.0f, -15.0f));
      const float towards = glm::dot(u, inward);
      // Occlusal and incisal faces of the teeth face down (not their buccal slopes, towards the
      // cheeks); teeth and gums face the midline on their lingual side.
      const bool occlusal = part == Part::UpperTeeth && u.y < -0.5f && towards > -0.1f;
      const bool lingual = (u.y < 0.5f && towards > 0.2f) || glm::dot(u, glm::normalize(origin - centre)) > 0.05f;
      if (occlusal || lingual) add(tri);
    }
  }
}

}  // namespace vl::head
