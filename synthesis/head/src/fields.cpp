// The parameter fields: for every vertex, the jaw weight and the sparse list of (parameter,
// vector) terms, computed once from the sculpt (every parameter 0). deform() then needs only
//   p = rest + sum_k value[param_k] * vector_k;   p += jaw_weight * (R(jaw) (p - pivot) + pivot - p)
// Mechanisms (seed sections 1-2): translation with smooth falloff (jaw_thrust, mouth_width,
// upper/lower_lip_raise), patch morph = per-vertex coefficient vectors (lip_protrusion,
// lip_rounding, lip_retraction, lower_lip_tuck, lower_lip_roll, cheek_hollow, philtrum_indent),
// rotation about the jaw pivot (jaw_rotation), the tongue's B-spline control-point motions
// (tongue.cpp: each a fixed vector per vertex, sum of basis weight x control-point motion), and
// velum_opening, a patch morph between the velum's raised and lowered shapes (palate.cpp). All
// falloffs have compact support, so the skull (skin with y >= 55 mm or z <= -100 mm), the eyes,
// the upper teeth and gums and the hard palate get no terms at all.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "builder.hpp"
#include "shaping.hpp"

namespace vl::head {
namespace {

using glm::dvec3;

using shaping::smoothstep;
/// Compact falloff: 1 at d = 0, 0 (exactly) from d >= radius, smooth in between.
double falloff(double d, double radius) {
  if (d >= radius) return 0.0;
  const double q = 1.0 - (d / radius) * (d / radius);
  return q * q;
}

/// Rotation of p about the axis parallel to x through (y0, z0) by angle (rad; > 0 tips +y to +z).
dvec3 rotate_x(const dvec3& p, double y0, double z0, double angle) {
  const double y = p.y - y0, z = p.z - z0, c = std::cos(angle), s = std::sin(angle);
  return dvec3(p.x, y0 + y * c - z * s, z0 + y * s + z * c);
}

struct Context {
  const Head::Impl& impl;
  dvec3 pos(std::uint32_t i) const { return dvec3(impl.base.positions_mm[i]); }
  dvec3 border(int column) const { return pos(impl.skin.ring_vertex(impl.skin.border_ring, column)); }
  dvec3 vestibule(int column) const { return pos(impl.skin.ring_vertex(impl.skin.cavity_rings, column)); }
  bool is_lip(Zone z) const { return z == Zone::InnerLip || z == Zone::Contact || z == Zone::OuterLip || z == Zone::Border; }
  /// 1 on the lips, falling off over `r_skin` mm beyond the vermilion border and `r_cavity` mm
  /// behind the vestibule.
  double lip_region(std::uint32_t i, double r_skin, double r_cavity) const {
    const VertexInfo& v = impl.info[i];
    if (v.part != Part::Skin || v.column < 0) return 0.0;
    if (is_lip(v.zone)) return 1.0;
    if (v.zone == Zone::Skin) return falloff(glm::distance(pos(i), border(v.column)), r_skin);
    if (v.zone == Zone::Cavity) return falloff(glm::distance(pos(i), vestibule(v.column)), r_cavity);
    return 0.0;
  }
};

/// Jaw weight of a face point from its position: below a line from the mouth corners to the
/// jaw pivot, fading out towards the back of the neck and down the neck.
double jaw_field(const dvec3& p) {
  const double y_sep = 35.0 * smoothstep(-15.0, -85.0, p.z);
  const double band = 5.0 + 10.0 * smoothstep(-10.0, -80.0, p.z);
  return smoothstep(y_sep + band, y_sep - band, p.y) * smoothstep(-98.0, -78.0, p.z) * smoothstep(-100.0, -58.0, p.y);
}

// Lower-lip rotations (tuck, roll) keep the inner lip in front of the lower incisors.
dvec3 keep_in_front_of_lower_teeth(dvec3 p, const Anatomy& a) {
  const double limit = a.lower_incisal_edge_mm.z + mouth_arch_z(p.x) + 1.0;
  if (p.y < a.lower_incisal_edge_mm.y + 1.0) p.z = std::max(p.z, limit);
  return p;
}

}  // namespace

void build_fields(Head::Impl& impl) {
  const Context ctx{impl};
  const Anatomy& a = impl.anatomy;
  const std::size_t n = impl.base.positions_mm.size();
  impl.row_start.assign(n + 1, 0);
  impl.entries.clear();
  impl.jaw_weight.assign(n, 0.0f);
  const std::vector<std::vector<FieldEntry>> tongue = tongue_fields(impl);
  const std::uint32_t tongue_first = impl.part_vertices[static_cast<std::size_t>(Part::Tongue)].begin;

  for (std::uint32_t i = 0; i < n; ++i) {
    impl.row_start[i] = static_cast<std::uint32_t>(impl.entries.size());
    const VertexInfo& v = impl.info[i];
    const dvec3 p = ctx.pos(i);
    auto add = [&](Param prm, const dvec3& vec) {
      if (glm::dot(vec, vec) > 0.0) impl.entries.push_back({static_cast<std::uint8_t>(prm), glm::vec3(vec)});
    };

    if (v.part == Part::LowerTeeth || v.part == Part::LowerGums || v.part == Part::Tongue) {
      impl.jaw_weight[i] = 1.0f;
      add(Param::JawThrust, dvec3(0, 0, 1));
    }
    if (v.part == Part::Tongue) {
      // B-spline control-point motions (tongue.cpp), one fixed vector per parameter.
      for (const FieldEntry& e : tongue[i - tongue_first]) impl.entries.push_back(e);
      continue;
    }
    if (v.part == Part::Velum) {
      // Patch morph (seed section 4.1, Figure 4): the lowered shape minus the raised one, so
      // velum_opening 0 is the raised velum (port closed) and 1 the lowered (port open). The
      // junction ring is the same in both shapes: no entry, it never moves.
      const std::uint32_t k = i - impl.part_vertices[static_cast<std::size_t>(Part::Velum)].begin;
      add(Param::VelumOpening, dvec3(impl.velum_lowered_mm[k]) - p);
      continue;
    }
    if (v.part != Part::Skin) continue;  // upper teeth and gums, eyes, hard palate: the skull

    const double phi = v.phi;
    const double lo = v.column >= 0 ? lower_side_weight(phi) : 0.5;
    const double up = 1.0 - lo;
    // The lips' share of the jaw opening tapers from the midline to the corners, where both lips
    // meet at 0.5: the lower lip follows the jaw fully at the midline, the corners go half way
    // down, and the opening becomes a lens with pointed corners instead of a slot with vertical
    // ends (a step from 0 to 1 across the corner). taper = (1 - c^2)^0.7, c = cos(phi).
    const double cphi = std::cos(phi);
    const double taper = v.column >= 0 ? std::pow(std::max(0.0, 1.0 - cphi * cphi), 0.7) : 0.0;
    const double lo_jaw = 0.5 + (lo - 0.5) * taper;
    const double u = std::clamp(p.x / 25.0, -1.0, 1.0);  // across the mouth: -1 left corner .. 1 right
    const double lat = 0.35 + 0.65 * (1.0 - u * u);      // lip raising is strongest mid-lip
    const bool lip = ctx.is_lip(v.zone);

    // Jaw: the lower lip and lower half of the cavity by side; the face by position, blended
    // from the side weight at the vermilion border to the position field over 10 mm.
    double jaw = 0.0;
    if (v.zone == Zone::CavityPole) jaw = 0.5;
    else if (lip) jaw = lo_jaw;
    else if (v.zone == Zone::Cavity) jaw = lo;  // the pocket round the teeth opens fully
    else if (v.zone == Zone::Skin) {
      const double t = smoothstep(0.0, 10.0, glm::distance(p, ctx.border(v.column)));
      jaw = lo_jaw + (jaw_field(p) - lo_jaw) * t;
    }
    if (p.z <= -100.0 || p.y >= 55.0) jaw = 0.0;  // the skull never moves (exactly)
    impl.jaw_weight[i] = static_cast<float>(jaw);
    if (jaw > 0.0) add(Param::JawThrust, dvec3(0, 0, jaw));

    // Mouth width: the corners move in x by half the change each; the whole mouth stretches.
    add(Param::MouthWidth, dvec3(0.5 * u * ctx.lip_region(i, 22.0, 14.0), 0, 0));

    // Lip protrusion (mm at the lip edge): forward, the lips flaring slightly apart.
    {
      const double w = ctx.lip_region(i, 14.0, 12.0) * (1.0 - 0.5 * u * u);
      add(Param::LipProtrusion, w * dvec3(0, 0.1 * (up - lo), 1.0));
    }
    // Rounding (patch morph): corners in and forward, the mid-lip parting into an O.
    {
      const double w = ctx.lip_region(i, 16.0, 12.0);
      add(Param::LipRounding, w * dvec3(-0.25 * 25.0 * u, 1.0 * (up - lo) * (1.0 - u * u), 6.0 * u * u));
    }
    // Retraction (patch morph): corners out and back, lips thinned against the teeth.
    {
      const double w = ctx.lip_region(i, 18.0, 10.0);
      add(Param::LipRetraction, w * dvec3(0.14 * 25.0 * u, 0.6 * (up - lo) * (1.0 - u * u), -3.0 * u * u - 1.0));
    }
    // Lip raising: translation in y with smooth falloff, 1 mm per mm mid-lip.
    add(Param::UpperLipRaise, dvec3(0, up * lat * ctx.lip_region(i, 12.0, 10.0), 0));
    // The lower lip rises along the front of the proclined lower incisors: up and a little
    // forward. Its weight follows the jaw's (the side weight), so raising closes what the jaw
    // opened evenly across the mouth.
    add(Param::LowerLipRaise, lo * ctx.lip_region(i, 12.0, 10.0) * glm::normalize(dvec3(0, 0.92, 0.42)));

    // Tuck (patch morph to a target shape): the lower lip rotated up and back about its root so
    // that its edge goes under the upper incisors; the inner lip stays in front of the lower teeth.
    {
      const double w = lo * lat * ctx.lip_region(i, 10.0, 8.0);
      if (w > 0.0) {
        const dvec3 target = keep_in_front_of_lower_teeth(rotate_x(p, -13.0, mouth_arch_z(p.x) - 7.0, -0.47) + dvec3(0, -1.3, 0), a);
        add(Param::LowerLipTuck, w * (target - p));
      }
    }
    // Roll (patch morph): the lower lip's vermilion rolls inwards over the teeth.
    {
      const double w = lo * lat * ctx.lip_region(i, 6.0, 6.0);
      if (w > 0.0) {
        const dvec3 target = keep_in_front_of_lower_teeth(rotate_x(p, -6.0, mouth_arch_z(p.x) - 3.0, -0.44), a);
        add(Param::LowerLipRoll, w * (target - p));
      }
    }
    if (v.zone == Zone::Skin) {
      // Cheek hollow (patch morph): cheeks drawn in towards the teeth.
      const dvec3 c(p.x >= 0 ? 44.0 : -44.0, 6.0, -30.0);
      const double w = falloff(glm::distance(p, c), 26.0);
      add(Param::CheekHollow, w * dvec3(p.x >= 0 ? -5.0 : 5.0, 0, -1.0));
    }
    if ((v.zone == Zone::Skin || v.zone == Zone::Border) && p.z > -20.0) {
      // Philtrum indent (patch morph): the groove between the ridges deepens.
      const double w = falloff(std::abs(p.x), 5.0) * smoothstep(6.5, 10.0, p.y) * (1.0 - smoothstep(14.0, 18.0, p.y));
      add(Param::PhiltrumIndent, w * dvec3(0, 0, -1.8));
    }
  }
  impl.row_start[n] = static_cast<std::uint32_t>(impl.entries.size());
}

}  // namespace vl::head
