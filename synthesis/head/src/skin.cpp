// The skin: one closed genus-0 surface in which the mouth is an inward pocket.
//
// It is built as rings of `columns` vertices around the mouth. Column angle phi runs
// counter-clockwise seen from the front (0 = right mouth corner at +x, pi/2 = upper lip
// midline). Going outwards along a column:
//   cavity pole (back of the mouth cavity) -> cavity rings (dark pocket, encloses teeth and
//   tongue) -> inner lip rings (mucosa, from the vestibule in front of the teeth to the lip
//   edge) -> contact ring (the loop where the lips meet; a slit 0.4 mm high at rest) ->
//   outer lip rings (vermilion, bulging forward) -> vermilion border -> skin rings over the
//   face and head -> back pole (occiput).
// Skin rings are placed by casting rays from a point inside the head through a polar chart
// centred on the mouth, onto the sculpted surface (sculpt.cpp). Near the lips the rings keep
// the lip outline's shape; further out they become circles of the chart, ending at the pole
// opposite the mouth.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "builder.hpp"
#include "shaping.hpp"

namespace vl::head {
namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = std::numbers::pi;

using shaping::smoothstep;

// Ray origin inside the head and the chart axes (f points from it to the mouth).
const dvec3 kCentre(0.0, 60.0, -95.0);
struct Chart {
  dvec3 f, e1, e2;
  Chart() {
    f = glm::normalize(dvec3(0.0) - kCentre);
    e1 = dvec3(1, 0, 0);
    const dvec3 up(0, 1, 0);
    e2 = glm::normalize(up - glm::dot(up, f) * f);
  }
  dvec2 to_chart(const dvec3& p) const {
    const dvec3 d = glm::normalize(p - kCentre);
    const double theta = std::acos(std::clamp(glm::dot(d, f), -1.0, 1.0));
    const double psi = std::atan2(glm::dot(d, e2), glm::dot(d, e1));
    return theta * dvec2(std::cos(psi), std::sin(psi));
  }
  dvec3 direction(const dvec2& c) const {
    const double theta = glm::length(c);
    if (theta < 1e-12) return f;
    return std::cos(theta) * f + std::sin(theta) * (c.x / theta * e1 + c.y / theta * e2);
  }
};

}  // namespace

glm::vec3 Head::skin_centre_mm() const { return impl_->carried(impl_->skull_anchor(), glm::vec3(kCentre)); }

double mouth_arch_z(double x_mm) { return -8.0 * std::pow(std::abs(x_mm) / 25.0, 3.0); }

double lower_side_weight(double phi) { return smoothstep(0.15, -0.15, std::sin(phi)); }

void build_skin(Builder& b, Head::Impl& impl) {
  SkinLayout& L = impl.skin;
  L.columns = 144;
  L.cavity_rings = 14;
  L.inner_rings = 10;   // includes the vestibule ring
  L.outer_rings = 9;
  L.skin_rings = 110;
  L.contact_ring = L.cavity_rings + L.inner_rings;
  L.border_ring = L.contact_ring + L.outer_rings + 1;
  const int N = L.columns;
  const int total_rings = L.border_ring + 1 + L.skin_rings;
  const Chart chart;

  Builder::Grid g;
  g.pole0 = dvec3(0.0, 0.0, -69.0);
  g.rings.assign(static_cast<std::size_t>(total_rings), std::vector<dvec3>(static_cast<std::size_t>(N)));
  auto ring = [&](int r) -> std::vector<dvec3>& { return g.rings[static_cast<std::size_t>(r)]; };

  // Cavity keyframes: t, half-width, half-height up/down, z at the midline, z recession at the sides.
  struct Key { double t, ax, ay_up, ay_lo, z, dz; };
  const Key keys[] = {{0.0, 0, 0, 0, -69, 0},      {0.15, 24, 14, 15, -64, 0}, {0.40, 36, 20, 22, -50, 2},
                      {0.65, 35, 21, 23, -30, 3}, {0.85, 33, 19, 20, -14, 3}};
  auto cavity_point = [&](double t, double phi) {
    int k = 0;
    while (k + 2 < static_cast<int>(std::size(keys)) && keys[k + 1].t < t) ++k;
    const Key& a = keys[k];
    const Key& c = keys[k + 1];
    const double s = std::clamp((t - a.t) / (c.t - a.t), 0.0, 1.0);
    auto mix = [s](double u, double v) { return u + (v - u) * s; };
    const double sn = std::sin(phi), cs = std::cos(phi);
    const double ay = sn > 0 ? mix(a.ay_up, c.ay_up) : mix(a.ay_lo, c.ay_lo);
    return dvec3(mix(a.ax, c.ax) * cs, ay * sn, mix(a.z, c.z) - mix(a.dz, c.dz) * cs * cs);
  };

  for (int j = 0; j < N; ++j) {
    const double phi = 2.0 * kPi * j / N;
    const double s = std::sin(phi), u = std::cos(phi);
    const double lo = lower_side_weight(phi);  // 1 on the lower lip, 0.5 at the corners
    auto side = [lo](double up, double down) { return up + (down - up) * lo; };

    // Lip contact loop and vestibule (top of the inner lip, in front of the teeth).
    const double xc = 25.0 * u;
    const dvec3 contact(xc, 0.2 * s, mouth_arch_z(xc));
    const double xv = 28.0 * u;
    const dvec3 vest(xv, (s > 0 ? 14.0 : 13.0) * s, mouth_arch_z(xv) + side(-6.5, -8.5));
    const double xq = 25.5 * u;
    const dvec3 ctrl(xq, (s > 0 ? 1.5 : 2.0) * s, mouth_arch_z(xq) + side(-5.5, -7.0));

    // Vermilion border with the Cupid's bow (peaks at |x| ~ 5 mm, dip at the midline).
    const double xb = 26.5 * u;
    double yb;
    if (s >= 0) {
      const double au = std::abs(u);
      const double bow = 0.14 * std::exp(-std::pow((au - 0.19) / 0.11, 2)) - 0.07 * std::exp(-std::pow(u / 0.07, 2));
      yb = 8.0 * std::pow(s, 1.3) * (1.0 + bow);
    } else {
      yb = -10.0 * std::pow(-s, 1.5);
    }
    const dvec3 guess(xb, yb, mouth_arch_z(xb) + 3.0);
    const dvec3 border = project_to_surface(kCentre, glm::normalize(guess - kCentre));

    // Cavity rings.
    const dvec3 key_front = cavity_point(0.85, phi);
    for (int r = 0; r < L.cavity_rings; ++r) {
      const double t = (r + 1.0) / (L.cavity_rings + 1.0);
      ring(r)[j] = t <= 0.85 ? cavity_point(t, phi) : glm::mix(key_front, vest, (t - 0.85) / 0.15);
    }
    // Inner lip: quadratic Bezier vestibule -> control -> contact (contact excluded).
    for (int r = 0; r < L.inner_rings; ++r) {
      const double t = static_cast<double>(r) / L.inner_rings;
      ring(L.cavity_rings + r)[j] = (1 - t) * (1 - t) * vest + 2 * t * (1 - t) * ctrl + t * t * contact;
    }
    ring(L.contact_ring)[j] = contact;
    // Outer vermilion: from the contact loop to the border, bulging forward.
    {
      const dvec2 c0(contact.y, contact.z), b0(border.y, border.z);
      const dvec2 along = b0 - c0;
      // The bulge leaves the contact loop forwards and towards the lip's own side, so that the
      // two lips part in a forward-opening crease instead of crossing.
      const dvec2 n = glm::normalize(dvec2(s >= 0 ? 0.3 : -0.3, 1.0));
      const double fullness = side(3.2, 4.2) * (1.0 - 0.75 * u * u);
      for (int r = 1; r <= L.outer_rings; ++r) {
        const double t = static_cast<double>(r) / (L.outer_rings + 1);
        const double bulge = 2.6 * fullness * std::sqrt(t) * (1 - t);  // max ~fullness at t = 1/3
        const dvec2 yz = c0 + along * std::pow(t, 1.4) + n * bulge;
        ring(L.contact_ring + r)[j] = dvec3(contact.x + (border.x - contact.x) * t, yz.x, yz.y);
      }
    }
    ring(L.border_ring)[j] = border;
  }

  // Skin rings: chart interpolation from the border outline to circles, ending at the back pole.
  std::vector<dvec2> cb(static_cast<std::size_t>(N));
  double r0 = 0.0;
  for (int j = 0; j < N; ++j) {
    cb[static_cast<std::size_t>(j)] = chart.to_chart(ring(L.border_ring)[j]);
    r0 += glm::length(cb[static_cast<std::size_t>(j)]) / N;
  }
  for (int k = 1; k <= L.skin_rings; ++k) {
    const double u = static_cast<double>(k) / (L.skin_rings + 1);
    const double R = r0 + (kPi - r0) * std::pow(u, 1.3);
    // Grow the outline by a uniform offset (which rounds it), then hand over to circles whose
    // columns are evenly spaced in angle, so nose, chin and forehead get as many columns as
    // the cheeks (the lip outline alone crowds them towards the mouth corners).
    const double blend = smoothstep(0.0, 0.35, u);
    for (int j = 0; j < N; ++j) {
      const dvec2 c = cb[static_cast<std::size_t>(j)];
      const double psi = 2.0 * kPi * j / N;
      const dvec2 grown = c + (R - r0) * glm::normalize(c);
      const dvec2 pt = glm::mix(grown, R * dvec2(std::cos(psi), std::sin(psi)), blend);
      ring(L.border_ring + k)[j] = project_to_surface(kCentre, chart.direction(pt));
    }
  }
  g.pole1 = project_to_surface(kCentre, -chart.f);

  auto zone_of = [&](int r) {
    if (r < 0) return Zone::CavityPole;
    if (r >= total_rings) return Zone::BackPole;
    if (r < L.cavity_rings) return Zone::Cavity;
    if (r < L.contact_ring) return Zone::InnerLip;
    if (r == L.contact_ring) return Zone::Contact;
    if (r < L.border_ring) return Zone::OuterLip;
    if (r == L.border_ring) return Zone::Border;
    return Zone::Skin;
  };
  auto material_of = [&](int r, int) {
    switch (zone_of(r)) {
      case Zone::CavityPole:
      case Zone::Cavity: return Material::Cavity;
      case Zone::InnerLip:
      case Zone::Contact:
      case Zone::OuterLip:
      case Zone::Border: return Material::Lips;
      default: return Material::Skin;
    }
  };
  auto info_of = [&](int r, int c) {
    VertexInfo vi;
    vi.part = Part::Skin;
    vi.zone = zone_of(r);
    const bool pole = r < 0 || r >= total_rings;
    vi.ring = pole ? -1 : r;
    vi.column = pole ? -1 : c;
    vi.phi = pole ? 0.0f : static_cast<float>(2.0 * kPi * c / N);
    return vi;
  };
  const Range range = b.add_closed_grid(g, material_of, info_of);
  impl.part_vertices[static_cast<std::size_t>(Part::Skin)] = range;
}

}  // namespace vl::head
