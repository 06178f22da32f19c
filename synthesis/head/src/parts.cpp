// Teeth, gums and eyes: separate closed meshes inside the mouth pocket and the eye openings,
// plus the Builder's OpenMesh plumbing (the tongue is in tongue.cpp).
//
// Teeth (typical adult dimensions, docs/architecture.md): 7 per quadrant placed by arc length
// along power-law arches whose upper curve is derived from the intercanine and intermolar
// widths of palate.hpp (DentalArchDimensions) and whose lower curve follows from the occlusion;
// upper central incisors 10 mm tall and 8.5 mm wide, the upper incisal edge 2.5 mm below the
// lower (overbite) and in front of it (overjet). Each tooth is a rounded box (superellipsoid)
// tapered to a thin incisal edge for incisors. Eyes: spheres of radius 12 mm with iris and pupil rings around the gaze axis (+z).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "builder.hpp"
#include "palate.hpp"
#include "shaping.hpp"

namespace vl::head {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

using shaping::smoothstep;
double signed_pow(double v, double e) { return std::copysign(std::pow(std::abs(v), e), v); }

struct ToothSpec {
  double width, height, thickness;  // mesio-distal, crown height, labio-lingual at the cervix (mm)
  double edge_fraction;             // thickness at the edge / cervix (incisors are thin at the edge)
  double tilt;                      // crown leans back by tilt * height (proclined incisors)
  double edge_y;                    // y of the incisal / occlusal end (sculpt frame)
};

// Arch: tooth centres on z = z0 - k |x|^p at the incisal level (a flat incisor segment turning
// at the canines into straight-ish buccal segments: the U of an adult arch as p grows);
// returns the point at arc length s from the midline (x >= 0).
struct Arch {
  double z0, k, p;
  double slope(double x) const { return k * p * std::pow(x, p - 1.0); }
  void at(double s, double& x, double& z, dvec3& tangent, dvec3& outward) const {
    // Integrate arc length numerically (midpoint rule, the last step interpolated so that x is
    // a smooth function of s and of the curve's parameters, which solve_arch needs).
    double len = 0.0, xx = 0.0;
    const double dx = 0.01;
    for (;;) {
      const double m = slope(xx + 0.5 * dx), step = dx * std::sqrt(1.0 + m * m);
      if (len + step >= s) { xx += dx * (s - len) / step; break; }
      len += step;
      xx += dx;
    }
    x = xx;
    z = z0 - k * std::pow(xx, p);
    tangent = glm::normalize(dvec3(1.0, 0.0, -slope(xx)));
    outward = glm::normalize(dvec3(slope(xx), 0.0, 1.0));
  }
  /// x of the curve at z (behind z0).
  double x_at_z(double z) const { return std::pow(std::max(0.0, (z0 - z) / k), 1.0 / p); }
};

// Upper: central, lateral, canine, 2 premolars, 2 molars. Edge heights rise towards the back.
const ToothSpec kUpper[] = {{8.5, 10.0, 7.0, 0.22, 0.25, -0.5}, {6.5, 9.0, 6.0, 0.25, 0.22, 0.1},
                           {7.5, 10.0, 8.0, 0.45, 0.12, -0.3}, {7.0, 8.0, 9.0, 0.8, 0.05, 1.0},
                           {6.5, 7.5, 9.0, 0.8, 0.05, 1.5},    {10.0, 7.0, 10.0, 0.85, 0.0, 2.0},
                           {9.5, 6.5, 10.0, 0.85, 0.0, 2.6}};
const ToothSpec kLower[] = {{5.5, 9.0, 6.0, 0.25, 0.2, 2.0},   {6.0, 9.5, 6.0, 0.25, 0.18, 2.2},
                           {7.0, 11.0, 7.5, 0.45, 0.1, 2.0},  {7.0, 8.0, 8.0, 0.8, 0.05, 0.8},
                           {7.0, 8.0, 8.5, 0.8, 0.05, 1.2},   {11.0, 7.5, 10.0, 0.85, 0.0, 1.7},
                           {10.5, 7.0, 10.0, 0.85, 0.0, 2.3}};
/// Arc length from the midline to the centre of tooth k.
double centre_s(const ToothSpec* specs, int k) {
  double s = 0.0;
  for (int j = 0; j < k; ++j) s += specs[j].width;
  return s + 0.5 * specs[k].width;
}
/// Tooth k's edge centre, tangent (distal) and outward on the arch.
struct ArchPoint { double x, z; dvec3 tangent, outward; };
ArchPoint tooth_on(const Arch& a, const ToothSpec* specs, int k) {
  ArchPoint q{};
  a.at(centre_s(specs, k), q.x, q.z, q.tangent, q.outward);
  return q;
}
/// x of the first molar's mesiobuccal cusp tip or, for the lower arch, its buccal cusp line
/// (kDentalArch: a quarter-width mesial, molar_cusp_buccal_mm buccal of the crown's centre).
double molar_cusp_x(const ArchPoint& m, double mesial_mm) {
  return m.x - mesial_mm * m.tangent.x + kDentalArch.molar_cusp_buccal_mm * m.outward.x;
}

/// The curve through z0 whose canine centre (tooth 2) lies at half-width canine_x and whose
/// first molar (tooth 5) makes molar_residual zero. For each exponent p the canine fixes k
/// (x at a given arc length falls as k grows); the molar residual falls as p grows (the
/// arch turns more sharply at the canines and its sides run straighter back). Nested
/// bisection: deterministic and solved once per head build.
template <class MolarResidual>
Arch solve_arch(const ToothSpec* specs, double z0, double canine_x, MolarResidual molar_residual) {
  auto with_p = [&](double p) {
    double lo = 1e-7, hi = 1.0;  // k: canine too wide at lo, too narrow at hi
    for (int i = 0; i < 60; ++i) {
      const double mid = std::sqrt(lo * hi);
      (tooth_on(Arch{z0, mid, p}, specs, 2).x > canine_x ? lo : hi) = mid;
    }
    return Arch{z0, std::sqrt(lo * hi), p};
  };
  double plo = 1.2, phi = 8.0;
  if (molar_residual(with_p(plo)) < 0.0 || molar_residual(with_p(phi)) > 0.0)
    throw std::logic_error("dental arch: no power curve gives these canine and molar widths (palate.hpp kDentalArch)");
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (plo + phi);
    (molar_residual(with_p(mid)) > 0.0 ? plo : phi) = mid;
  }
  return with_p(0.5 * (plo + phi));
}

// The upper arch from kDentalArch's widths; the lower from the occlusion. The incisal edge of
// the upper central incisors' curve stays where the lips were sculpted around it.
struct Arches { Arch upper, lower; };
const Arches& arches() {
  static const Arches a = [] {
    const DentalArchDimensions& d = kDentalArch;
    const Arch upper = solve_arch(kUpper, -9.35, 0.5 * d.intercanine_width_mm, [&](const Arch& arch) {
      return molar_cusp_x(tooth_on(arch, kUpper, 5), d.molar_cusp_mesial_fraction * kUpper[5].width) - 0.5 * d.intermolar_width_mm;
    });
    const double lower_canine_x = tooth_on(upper, kUpper, 2).x - d.lower_canine_inset_mm;
    const Arch lower = solve_arch(kLower, upper.z0 - d.lower_incisor_behind_mm, lower_canine_x, [&](const Arch& arch) {
      const ArchPoint m = tooth_on(arch, kLower, 5);  // its buccal cusps under the upper crowns' centre line
      return molar_cusp_x(m, 0.0) - upper.x_at_z(m.z);
    });
    return Arches{upper, lower};
  }();
  return a;
}

void add_tooth(Builder& b, const Arch& arch, double s_centre, const ToothSpec& t, bool upper, bool mirror, Part part) {
  double x, z;
  dvec3 tan, out;
  arch.at(s_centre, x, z, tan, out);
  if (mirror) { x = -x; tan.z = -tan.z; out.x = -out.x; tan = -tan; }
  const dvec3 edge_centre(x, t.edge_y, z);
  const dvec3 up(0, upper ? 1 : -1, 0);
  const int rings = 9, cols = 12;
  Builder::Grid g;
  auto point = [&](double a, double bb) {  // a: 0 at the edge pole .. pi at the cervical pole
    const double sx = signed_pow(std::sin(a) * std::cos(bb), 0.55);
    const double sz = signed_pow(std::sin(a) * std::sin(bb), 0.55);
    const double sy = signed_pow(-std::cos(a), 0.7);
    const double h = 0.5 * (sy + 1.0) * t.height;
    const double thick = t.thickness * (t.edge_fraction + (1.0 - t.edge_fraction) * smoothstep(0.0, 0.75, h / t.height));
    return edge_centre + up * h + tan * (0.5 * t.width * sx) + out * (0.5 * thick * sz - t.tilt * h);
  };
  g.pole0 = point(0.0, 0.0);
  g.pole1 = point(kPi, 0.0);
  for (int r = 0; r < rings; ++r) {
    std::vector<dvec3> ring;
    const double a = kPi * (r + 1.0) / (rings + 1.0);
    for (int c = 0; c < cols; ++c) ring.push_back(point(a, 2.0 * kPi * c / cols));
    g.rings.push_back(std::move(ring));
  }
  VertexInfo vi;
  vi.part = part;
  b.add_closed_grid(g, [](int, int) { return Material::Teeth; }, [vi](int, int) { return vi; });
}

}  // namespace

std::uint32_t Builder::add_vertex(const glm::dvec3& p, Material m, const VertexInfo& vi) {
  mesh.add_vertex(OMesh::Point(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)));
  info.push_back(vi);
  material.push_back(m);
  return static_cast<std::uint32_t>(info.size() - 1);
}

void Builder::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const auto fh = mesh.add_face(OMesh::VertexHandle(static_cast<int>(a)), OMesh::VertexHandle(static_cast<int>(b)),
                                OMesh::VertexHandle(static_cast<int>(c)));
  if (!fh.is_valid()) throw std::logic_error("head mesh: OpenMesh refused a non-manifold triangle");
}

HeadMesh Builder::flatten() const {
  HeadMesh out;
  out.positions_mm.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    out.positions_mm.emplace_back(p[0], p[1], p[2]);
  }
  out.materials = material;
  out.indices.reserve(mesh.n_faces() * 3);
  for (const auto fh : mesh.faces()) {
    auto h = mesh.halfedge_handle(fh);
    for (int k = 0; k < 3; ++k) {  // the face's own loop: the order it was added in
      out.indices.push_back(static_cast<std::uint32_t>(mesh.to_vertex_handle(h).idx()));
      h = mesh.next_halfedge_handle(h);
    }
  }
  compute_normals(out);
  return out;
}

double signed_volume(const Builder::Grid& g) {
  const int n = static_cast<int>(g.rings.size()), m = static_cast<int>(g.rings.front().size());
  auto at = [&](int r, int c) { return g.rings[static_cast<std::size_t>(r)][static_cast<std::size_t>(c % m)]; };
  auto vol = [](const dvec3& a, const dvec3& b, const dvec3& c) { return glm::dot(a, glm::cross(b, c)) / 6.0; };
  double v = 0.0;
  for (int c = 0; c < m; ++c) v += vol(g.pole0, at(0, c), at(0, c + 1));
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c < m; ++c) v += vol(at(r, c), at(r + 1, c), at(r + 1, c + 1)) + vol(at(r, c), at(r + 1, c + 1), at(r, c + 1));
  for (int c = 0; c < m; ++c) v += vol(at(n - 1, c), g.pole1, at(n - 1, c + 1));
  return v;
}

void build_teeth(Builder& b, Head::Impl& impl) {
  for (int jaw = 0; jaw < 2; ++jaw) {
    const bool is_upper = jaw == 0;
    const Part part = is_upper ? Part::UpperTeeth : Part::LowerTeeth;
    const std::uint32_t first = static_cast<std::uint32_t>(b.info.size());
    const ToothSpec* specs = is_upper ? kUpper : kLower;
    const Arch& arch = is_upper ? arches().upper : arches().lower;
    for (int side = 0; side < 2; ++side) {
      double s = 0.0;
      for (int k = 0; k < 7; ++k) {
        add_tooth(b, arch, s + 0.5 * specs[k].width, specs[k], is_upper, side == 1, part);
        s += specs[k].width;
      }
    }
    impl.part_vertices[static_cast<std::size_t>(part)] = Range{first, static_cast<std::uint32_t>(b.info.size())};
  }
}

namespace {

// Tooth dimensions at arc length s along an arch: linear between tooth centres.
ToothSpec spec_at(const ToothSpec* specs, double s) {
  double start = 0.0;
  for (int k = 0; k < 7; ++k) {
    const double centre = start + 0.5 * specs[k].width;
    if (s <= centre || k == 6) {
      if (k == 0 || s >= centre) return specs[k];
      const ToothSpec& a = specs[k - 1];
      const double ca = start - 0.5 * a.width, t = (s - ca) / (centre - ca);
      ToothSpec m = a;
      m.height = a.height + t * (specs[k].height - a.height);
      m.thickness = a.thickness + t * (specs[k].thickness - a.thickness);
      m.tilt = a.tilt + t * (specs[k].tilt - a.tilt);
      m.edge_y = a.edge_y + t * (specs[k].edge_y - a.edge_y);
      return m;
    }
    start += specs[k].width;
  }
  return specs[6];
}

}  // namespace

glm::dvec3 upper_tooth_edge_mm(int k) {
  double s = 0.0;
  for (int j = 0; j < k; ++j) s += kUpper[j].width;
  double x, z;
  dvec3 tan, out;
  arches().upper.at(s + 0.5 * kUpper[k].width, x, z, tan, out);
  return dvec3(x, kUpper[k].edge_y, z);
}

double gum_band_end_mm(bool upper) {
  const ToothSpec* specs = upper ? kUpper : kLower;
  double total = 0.0;
  for (int k = 0; k < 7; ++k) total += specs[k].width;
  return total - 1.0;
}

GumStation gum_station(bool upper, double s) {
  const ToothSpec* specs = upper ? kUpper : kLower;
  const Arch& arch = upper ? arches().upper : arches().lower;
  const dvec3 up(0, upper ? 1 : -1, 0);
  GumStation g;
  double x, z;
  arch.at(std::abs(s), x, z, g.tangent, g.outward);
  if (s < 0) { x = -x; g.tangent.z = -g.tangent.z; g.outward.x = -g.outward.x; g.tangent = -g.tangent; }
  const ToothSpec t = spec_at(specs, std::abs(s));
  const double h = t.height + 1.0;  // band centre 1 mm beyond the crown's neck
  g.centre = dvec3(x, t.edge_y, z) + up * h - g.outward * (t.tilt * h);
  g.half_width_mm = 0.5 * t.thickness * 0.9 + 0.6;
  g.half_height_mm = 3.0;
  return g;
}

void build_gums(Builder& b, Head::Impl& impl) {
  // A closed band along each arch over the necks of the teeth: elliptical cross-sections
  // (0.6 mm proud of the crown's labial face, 6 mm high) from the last molar on one side to the
  // last molar on the other, capped at both ends.
  for (int jaw = 0; jaw < 2; ++jaw) {
    const bool is_upper = jaw == 0;
    const int stations = 70, cols = 14;
    const dvec3 up(0, is_upper ? 1 : -1, 0);
    Builder::Grid g;
    const double end = gum_band_end_mm(is_upper);
    for (int r = 0; r < stations; ++r) {
      const double s = -end + 2.0 * end * r / (stations - 1);
      const GumStation st = gum_station(is_upper, s);
      std::vector<dvec3> ring;
      for (int k = 0; k < cols; ++k) {
        const double a = 2.0 * kPi * k / cols;
        ring.push_back(st.centre + st.outward * (st.half_width_mm * std::cos(a)) + up * (st.half_height_mm * std::sin(a)));
      }
      g.rings.push_back(std::move(ring));
    }
    const GumStation first = gum_station(is_upper, -end), last = gum_station(is_upper, end);
    g.pole0 = first.centre + first.tangent * 1.5;  // tangent points away from the midline on both sides
    g.pole1 = last.centre + last.tangent * 1.5;
    VertexInfo vi;
    vi.part = is_upper ? Part::UpperGums : Part::LowerGums;
    impl.part_vertices[static_cast<std::size_t>(vi.part)] =
        b.add_closed_grid(g, [](int, int) { return Material::Gums; }, [vi](int, int) { return vi; });
  }
}

void build_eyes(Builder& b, Head::Impl& impl) {
  // Ring polar angles from the gaze axis (deg); pupil to 11.5, iris to 29.5.
  const double alpha_deg[] = {3, 6, 9, 11.5, 14, 18, 22, 26, 29.5, 33, 40, 50, 62, 75, 90, 110, 130, 150, 168};
  const int cols = 32;
  for (int e = 0; e < 2; ++e) {
    const Part part = e == 0 ? Part::EyeRight : Part::EyeLeft;
    const dvec3 c = dvec3(impl.anatomy.eye_centre_mm[static_cast<std::size_t>(e)]);
    const double r = impl.anatomy.eye_radius_mm;
    Builder::Grid g;
    g.pole0 = c + dvec3(0, 0, r);
    g.pole1 = c - dvec3(0, 0, r);
    for (double ad : alpha_deg) {
      const double a = ad * kPi / 180.0;
      std::vector<dvec3> ring;
      for (int k = 0; k < cols; ++k) {
        const double t = 2.0 * kPi * k / cols;
        ring.push_back(c + r * dvec3(std::sin(a) * std::cos(t), std::sin(a) * std::sin(t), std::cos(a)));
      }
      g.rings.push_back(std::move(ring));
    }
    auto material_of = [&](int ring, int) {
      if (ring < 0) return Material::Pupil;
      const double ad = ring < static_cast<int>(std::size(alpha_deg)) ? alpha_deg[ring] : 180.0;
      return ad <= 11.5 ? Material::Pupil : ad <= 29.5 ? Material::Iris : Material::EyeWhite;
    };
    VertexInfo vi;
    vi.part = part;
    impl.part_vertices[static_cast<std::size_t>(part)] = b.add_closed_grid(g, material_of, [vi](int, int) { return vi; });
  }
}

}  // namespace vl::head
