// Geometric tests of the canonical head on the mesh itself (not pictures), with the bundled
// baseline parameter set. Definitions used here are documented in docs/formats.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/geometric.hpp>

#include "head_impl.hpp"
#include "builder.hpp"
#include "palate.hpp"
#include "pharynx.hpp"
#include "head_checks.hpp"
#include "visemelab/head/proximity.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace vl::head {
namespace {

using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const Head& head() {
  static const Head h(baseline());
  return h;
}
std::vector<double> targets(Phoneme p) {
  std::vector<double> v;
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) v.push_back(baseline().definition(p, k).target);
  return v;
}
// A diphthong's offglide: its onset targets with the offglide's where the block lists them.
std::vector<double> offglide_targets(const ParameterSet& set, Phoneme p) {
  std::vector<double> v;
  for (std::size_t k = 0; k < set.parameter_count(); ++k) {
    const Definition* g = set.offglide_definition(p, k);
    v.push_back(g ? g->target : set.definition(p, k).target);
  }
  return v;
}
std::vector<double> neutral_with(const std::string& name, double value) {
  std::vector<double> v = head().impl().neutral_values;
  v[baseline().index_of(name).value()] = value;
  return v;
}
HeadMesh deformed(const std::vector<double>& values) {
  HeadMesh m = head().neutral();
  head().deform(values, m);
  return m;
}
const Range& part(Part p) { return head().impl().part_vertices[static_cast<std::size_t>(p)]; }
const Range& part_tris(Part p) { return head().impl().part_triangles[static_cast<std::size_t>(p)]; }

struct ClosedCheck {
  bool all_faces_added = true;
  std::size_t boundary_halfedges = 0, non_manifold_vertices = 0;
  long euler = 0;
  double volume = 0.0;
};
/// Rebuilds one part in OpenMesh and checks it is a closed, consistently oriented 2-manifold.
ClosedCheck check_closed(const HeadMesh& m, Part p) {
  const Range vr = part(p), tr = part_tris(p);
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  for (std::uint32_t i = vr.begin; i < vr.end; ++i)
    vh.push_back(om.add_vertex(OMesh::Point(m.positions_mm[i].x, m.positions_mm[i].y, m.positions_mm[i].z)));
  ClosedCheck c;
  for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
    const std::uint32_t* idx = &m.indices[3 * t];
    // add_face refuses complex edges and inconsistent orientation.
    if (!om.add_face(vh[idx[0] - vr.begin], vh[idx[1] - vr.begin], vh[idx[2] - vr.begin]).is_valid()) c.all_faces_added = false;
    const glm::dvec3 a(m.positions_mm[idx[0]]), b(m.positions_mm[idx[1]]), d(m.positions_mm[idx[2]]);
    c.volume += glm::dot(a, glm::cross(b, d)) / 6.0;
  }
  for (const auto h : om.halfedges()) c.boundary_halfedges += om.is_boundary(h) ? 1 : 0;
  for (const auto v : om.vertices()) c.non_manifold_vertices += om.is_manifold(v) ? 0 : 1;
  c.euler = static_cast<long>(om.n_vertices()) - static_cast<long>(om.n_edges()) + static_cast<long>(om.n_faces());
  return c;
}

TEST(head_mesh, triangle_count_in_range) {
  const std::size_t n = head().neutral().triangle_count();
  EXPECT_GE(n, 10000u);
  EXPECT_LE(n, 70000u);  // with palate, velum and the B-spline tongue: ~62k (real-time drawing budget)
  EXPECT_EQ(head().neutral().positions_mm.size(), head().neutral().normals.size());
  EXPECT_EQ(head().neutral().positions_mm.size(), head().neutral().materials.size());
}

TEST(head_mesh, skin_is_closed_genus0_manifold_with_outward_normals) {
  const HeadMesh& m = head().neutral();
  const ClosedCheck c = check_closed(m, Part::Skin);
  EXPECT_TRUE(c.all_faces_added);
  EXPECT_EQ(c.boundary_halfedges, 0u);
  EXPECT_EQ(c.non_manifold_vertices, 0u);
  EXPECT_EQ(c.euler, 2);  // sphere topology: the mouth is a pocket, not a hole
  // Outward orientation: positive enclosed volume, of the order of a head (litres).
  EXPECT_GT(c.volume, 2.0e6);
  EXPECT_LT(c.volume, 8.0e6);
  // Vertex normals agree with the outward orientation: on the cranium they point away from the
  // head's centre.
  const glm::vec3 centre(0, 90, -95);
  std::size_t checked = 0, outward = 0;
  for (std::uint32_t i = part(Part::Skin).begin; i < part(Part::Skin).end; ++i) {
    if (m.positions_mm[i].y < 110.0f) continue;
    ++checked;
    outward += glm::dot(m.normals[i], m.positions_mm[i] - centre) > 0.0f ? 1 : 0;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(outward, checked);
}

TEST(head_mesh, other_parts_are_closed_and_outward) {
  for (Part p : {Part::UpperTeeth, Part::LowerTeeth, Part::UpperGums, Part::LowerGums, Part::Tongue, Part::EyeRight, Part::EyeLeft}) {
    const ClosedCheck c = check_closed(head().neutral(), p);
    EXPECT_TRUE(c.all_faces_added) << static_cast<int>(p);
    EXPECT_EQ(c.boundary_halfedges, 0u) << static_cast<int>(p);
    EXPECT_GT(c.volume, 0.0) << static_cast<int>(p);
  }
}

TEST(head_mesh, materials_distinguish_lips_cavity_and_parts) {
  const HeadMesh& m = head().neutral();
  std::map<Material, std::size_t> count;
  for (Material mat : m.materials) ++count[mat];
  for (Material mat : {Material::Skin, Material::Lips, Material::Teeth, Material::Tongue, Material::Cavity,
                       Material::EyeWhite, Material::Iris, Material::Pupil})
    EXPECT_GT(count[mat], 20u) << static_cast<int>(mat);
  // The vermilion lies round the mouth, the cavity behind the lips.
  for (std::uint32_t i = part(Part::Skin).begin; i < part(Part::Skin).end; ++i) {
    const glm::vec3 p = head().impl().base.positions_mm[i];
    if (m.materials[i] == Material::Lips) {
      EXPECT_LT(std::abs(p.x), 29.0f);
      EXPECT_LT(std::abs(p.y), 16.0f);
    }
    if (m.materials[i] == Material::Cavity) {
      EXPECT_LT(p.z, -5.0f);
    }
  }
}

TEST(head_teeth, incisor_dimensions_and_overbite) {
  const HeadMesh& m = head().impl().base;  // sculpt: jaw closed
  auto bbox_mid = [&](Part p, float& ymin, float& ymax, float& xw) {
    ymin = 1e9f; ymax = -1e9f;
    float xmin = 1e9f, xmax = -1e9f;
    for (std::uint32_t i = part(p).begin; i < part(p).end; ++i) {
      const glm::vec3 q = m.positions_mm[i];
      if (q.x < 0.0f || q.z < -16.0f) continue;  // the right central incisor
      if (p == Part::UpperTeeth && q.x > 9.0f) { continue; }
      if (p == Part::LowerTeeth && q.x > 6.0f) { continue; }
      ymin = std::min(ymin, q.y); ymax = std::max(ymax, q.y);
      xmin = std::min(xmin, q.x); xmax = std::max(xmax, q.x);
    }
    xw = xmax - xmin;
  };
  float uy0, uy1, uw, ly0, ly1, lw;
  bbox_mid(Part::UpperTeeth, uy0, uy1, uw);
  bbox_mid(Part::LowerTeeth, ly0, ly1, lw);
  EXPECT_NEAR(uy1 - uy0, 10.0f, 1.0f);  // upper central incisor about 10 mm tall
  EXPECT_NEAR(uw, 8.5f, 0.6f);          // and 8-9 mm wide
  EXPECT_GE(ly1 - uy0, 2.0f);           // upper overlaps lower by 2-3 mm at closure
  EXPECT_LE(ly1 - uy0, 3.0f);
  float xmin = 1e9f, xmax = -1e9f;
  for (std::uint32_t i = part(Part::UpperTeeth).begin; i < part(Part::UpperTeeth).end; ++i) {
    xmin = std::min(xmin, m.positions_mm[i].x); xmax = std::max(xmax, m.positions_mm[i].x);
  }
  // Outer width across the second molars' buccal faces: ~60 mm on adult casts (the first
  // molars' mesiobuccal cusps 50-54 mm apart, head_teeth.arch_widths_*, the second molars a few
  // mm wider, their buccal faces ~2 mm outside the cusps).
  EXPECT_NEAR(xmax - xmin, 60.0f, 4.0f);
}

// The dental arch (palate.hpp DentalArchDimensions, parts.cpp): measured on the built mesh.
// Each tooth is a closed grid of 110 vertices (the incisal / occlusal pole, 9 rings of 12, the
// cervical pole), 7 per side from the central incisor, the head's left side (x > 0) first. On
// ring r, columns 0 and 6 lie at the crown's distal and mesial extremes, 3 and 9 at its labial
// (buccal) and lingual ones; ring 4 is the widest.
struct ToothFrame {
  glm::vec3 pole, distal, outward;
  float width;
};
ToothFrame tooth_frame(const HeadMesh& m, Part p, int side, int k) {
  const std::uint32_t first = part(p).begin + static_cast<std::uint32_t>((side * 7 + k) * 110);
  auto at = [&](int r, int c) { return m.positions_mm[first + 1u + static_cast<std::uint32_t>(r * 12 + c)]; };
  ToothFrame f;
  f.pole = m.positions_mm[first];
  f.distal = glm::normalize(at(0, 0) - at(0, 6));
  f.outward = glm::normalize(at(0, 3) - at(0, 9));
  f.width = glm::distance(at(4, 0), at(4, 6));
  return f;
}
TEST(head_teeth, arch_widths_are_the_dental_arch_dimensions) {
  const HeadMesh& m = head().impl().base;  // sculpt: jaw closed
  ASSERT_EQ(part(Part::UpperTeeth).size(), 14u * 110u);
  ASSERT_EQ(part(Part::LowerTeeth).size(), 14u * 110u);
  const DentalArchDimensions& d = kDentalArch;
  // Canine cusp tips: the canines' incisal poles.
  const float intercanine = glm::distance(tooth_frame(m, Part::UpperTeeth, 0, 2).pole, tooth_frame(m, Part::UpperTeeth, 1, 2).pole);
  // First molars' mesiobuccal cusp tips: a quarter of the crown's width mesial, molar_cusp_buccal_mm
  // buccal of the occlusal pole.
  auto mesiobuccal = [&](int side) {
    const ToothFrame f = tooth_frame(m, Part::UpperTeeth, side, 5);
    return f.pole - f.distal * (static_cast<float>(d.molar_cusp_mesial_fraction) * f.width) + f.outward * static_cast<float>(d.molar_cusp_buccal_mm);
  };
  const float intermolar = glm::distance(mesiobuccal(0), mesiobuccal(1));
  // The lower arch from the occlusion: lower canines' cusp tips, and the lower first molars'
  // buccal cusp line under the upper crowns' centre line (the upper poles, linear in z).
  const float lower_intercanine = glm::distance(tooth_frame(m, Part::LowerTeeth, 0, 2).pole, tooth_frame(m, Part::LowerTeeth, 1, 2).pole);
  const ToothFrame lm = tooth_frame(m, Part::LowerTeeth, 0, 5);
  const glm::vec3 lower_buccal = lm.pole + lm.outward * static_cast<float>(d.molar_cusp_buccal_mm);
  float upper_centre_x = 0.0f;
  for (int k = 3; k < 6; ++k) {
    const glm::vec3 a = tooth_frame(m, Part::UpperTeeth, 0, k).pole, b = tooth_frame(m, Part::UpperTeeth, 0, k + 1).pole;
    if (lower_buccal.z <= a.z && lower_buccal.z >= b.z) upper_centre_x = a.x + (b.x - a.x) * (lower_buccal.z - a.z) / (b.z - a.z);
  }
  std::printf("dental arch on the mesh: intercanine %.2f mm (input %.1f), intermolar %.2f mm (input %.1f); lower intercanine %.2f mm, "
              "lower first molar's buccal cusp line %.2f mm from the midline, the upper crowns' centre line there %.2f mm\n",
              intercanine, d.intercanine_width_mm, intermolar, d.intermolar_width_mm, lower_intercanine, lower_buccal.x, upper_centre_x);
  EXPECT_NEAR(intercanine, d.intercanine_width_mm, 0.5);
  EXPECT_NEAR(intermolar, d.intermolar_width_mm, 0.5);
  EXPECT_NEAR(lower_intercanine, d.intercanine_width_mm - 2.0 * d.lower_canine_inset_mm, 0.5);
  EXPECT_GT(upper_centre_x, 0.0f);  // the lower molar lies within the upper premolar-molar span
  EXPECT_NEAR(lower_buccal.x, upper_centre_x, 0.5f);
  EXPECT_GE(lower_intercanine, 24.0f);  // adults: ~25-27 mm
  EXPECT_LE(lower_intercanine, 28.0f);
}

// The mouth checks (testing/head_checks.hpp) on the canonical head.
using testing::LipOverlap;
using testing::point_triangle_distance;
std::vector<glm::vec3> lip_points(const HeadMesh& m, bool upper, float half_width, bool front_only) {
  return testing::lip_points(head(), m, upper, half_width, front_only);
}
std::vector<std::array<glm::vec3, 3>> lip_triangles(const HeadMesh& m, bool upper, float half_width) {
  return testing::lip_triangles(head(), m, upper, half_width);
}
LipOverlap lip_overlap(const HeadMesh& m) { return testing::lip_overlap(head(), m); }
float max_midline_gap_mm(const HeadMesh& m) { return testing::max_midline_gap_mm(head(), m); }
float incisor_gap(const HeadMesh& m) { return testing::incisor_gap(head(), m); }
std::size_t teeth_inside_skin(const HeadMesh& m, std::string* where) { return testing::teeth_inside_skin(head(), m, where); }

TEST(head_lips, bilabials_close_without_passing_through) {
  for (Phoneme ph : {Phoneme::P, Phoneme::B, Phoneme::M}) {
    const HeadMesh m = deformed(targets(ph));
    const auto lo = lip_points(m, false, 12.0f, true);
    // Closed: in every 2 mm slice across the midline region (|x| <= 10 mm) some lower-lip
    // vermilion vertex lies within 0.5 mm of the upper lip's surface.
    const auto up_tris = lip_triangles(m, true, 13.0f);
    for (float x0 = -10.0f; x0 < 10.0f; x0 += 2.0f) {
      float best = 1e9f;
      for (const auto& b : lo) {
        if (b.x < x0 || b.x > x0 + 2.0f) continue;
        for (const auto& t : up_tris) best = std::min(best, point_triangle_distance(b, t[0], t[1], t[2]));
      }
      EXPECT_LE(best, 0.5f) << arpabet(ph) << " slice x=" << x0;
    }
    // Not passing through: no lower-lip front vertex lies more than 0.5 mm above the upper
    // lip's underside at the same (x, z) (within 0.75 mm).
    const LipOverlap o = lip_overlap(m);
    EXPECT_LE(o.worst_mm, 0.5f) << arpabet(ph) << " upper (" << o.upper.x << ", " << o.upper.y << ", " << o.upper.z
                                << ") below lower (" << o.lower.x << ", " << o.lower.y << ", " << o.lower.z << ")";
  }
}

// Running speech: coarticulation leaves /b/ of "bin" short of its target, yet the lips must
// close (the lip contact constraint lets the target overshoot into a press).
TEST(head_lips, bin_closes_at_the_b_peak_and_pressing_does_not_pass_through) {
  const Segments segs = {{Phoneme::SIL, 0.0, 0.15}, {Phoneme::B, 0.15, 0.23}, {Phoneme::IH, 0.23, 0.35},
                         {Phoneme::N, 0.35, 0.43}, {Phoneme::SIL, 0.43, 0.58}};
  const double t_b = segs[1].centre_s();
  const Tracks tr = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), segs, std::vector<double>{t_b});
  ASSERT_EQ(tr.columns(), baseline().parameter_count());
  std::vector<double> v;
  for (std::size_t k = 0; k < tr.columns(); ++k) v.push_back(tr.value(0, k));
  const HeadMesh m = deformed(v);
  const float gap = max_midline_gap_mm(m);
  const LipOverlap o = lip_overlap(m);
  EXPECT_LE(gap, 0.3f) << "lower_lip_raise " << v[baseline().index_of("lower_lip_raise").value()];
  EXPECT_LE(o.worst_mm, 0.5f);
  std::printf("bin /b/ peak: lower_lip_raise %.3f mm, max midline gap %.3f mm, overlap %.3f mm\n",
              v[baseline().index_of("lower_lip_raise").value()], gap, o.worst_mm);

  // Pressing overshoot: lower_lip_raise at its maximum with the jaw at the /b/ target.
  std::vector<double> press = targets(Phoneme::B);
  const std::size_t llr = baseline().index_of("lower_lip_raise").value();
  press[llr] = baseline().parameters()[llr].max;
  const HeadMesh mp = deformed(press);
  const LipOverlap op = lip_overlap(mp);
  EXPECT_LE(op.worst_mm, 0.5f) << "upper (" << op.upper.x << ", " << op.upper.y << ", " << op.upper.z
                               << ") below lower (" << op.lower.x << ", " << op.lower.y << ", " << op.lower.z << ")";
  std::printf("press (lower_lip_raise %.1f): overlap %.3f mm\n", press[llr], op.worst_mm);
}

// At rest the lips touch or part by 0-3 mm (DESIGN), reported for the record.
TEST(head_lips, neutral_lips_touch_or_part_by_at_most_3mm) {
  const HeadMesh& m = head().neutral();
  const float gap = max_midline_gap_mm(m);
  EXPECT_LE(gap, 3.0f);
  EXPECT_LE(lip_overlap(m).worst_mm, 0.5f);
  std::printf("neutral: max midline gap %.3f mm\n", gap);
}

TEST(head_jaw, full_rotation_separates_incisors_by_10mm) {
  const double max = baseline().parameters()[baseline().index_of("jaw_rotation").value()].max;
  EXPECT_GE(incisor_gap(deformed(neutral_with("jaw_rotation", max))), 10.0f);
  EXPECT_LT(incisor_gap(head().impl().base), -2.0f);  // closed: the upper overlap the lower
}

TEST(head_jaw, aa_opens_the_incisors_about_15_to_20mm) {
  // docs/architecture.md, speech extremes: inter-incisor distance about 15-20 mm for /aa/, measured edge
  // to edge (the lowest point of the upper centrals to the highest of the lower centrals).
  const HeadMesh m = deformed(targets(Phoneme::AA));
  glm::vec3 upper(0, 1e9f, 0), lower(0, -1e9f, 0);
  for (std::uint32_t i = part(Part::UpperTeeth).begin; i < part(Part::UpperTeeth).end; ++i)
    if (std::abs(m.positions_mm[i].x) < 8.0f && m.positions_mm[i].y < upper.y) upper = m.positions_mm[i];
  for (std::uint32_t i = part(Part::LowerTeeth).begin; i < part(Part::LowerTeeth).end; ++i)
    if (std::abs(m.positions_mm[i].x) < 6.0f && m.positions_mm[i].y > lower.y) lower = m.positions_mm[i];
  const float gap = glm::distance(upper, lower);
  EXPECT_GT(gap, 13.0f);
  EXPECT_LT(gap, 22.0f);
}

TEST(head_params, every_parameter_at_max_moves_a_vertex_1mm) {
  const HeadMesh& n = head().neutral();
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) {
    const ParameterSpec& spec = baseline().parameters()[k];
    const HeadMesh m = deformed(neutral_with(spec.name, spec.max));
    float most = 0.0f;
    for (std::size_t i = 0; i < m.positions_mm.size(); ++i) most = std::max(most, glm::distance(m.positions_mm[i], n.positions_mm[i]));
    EXPECT_GE(most, 1.0f) << spec.name;
  }
}

TEST(head_params, no_parameter_moves_the_skull) {
  // Skull: skin with y >= 55 mm (brow and above) or z <= -100 mm (behind the ears), the eyes
  // and the upper teeth. Exactly zero displacement for every parameter at min and max.
  const HeadMesh& n = head().neutral();
  const auto& im = head().impl();
  std::vector<std::uint32_t> skull;
  for (std::uint32_t i = 0; i < n.positions_mm.size(); ++i) {
    const Part p = im.info[i].part;
    const glm::vec3 q = n.positions_mm[i];
    if ((p == Part::Skin && (q.y >= 55.0f || q.z <= -100.0f)) || p == Part::EyeLeft || p == Part::EyeRight || p == Part::UpperTeeth || p == Part::UpperGums)
      skull.push_back(i);
  }
  ASSERT_GT(skull.size(), 8000u);
  for (const ParameterSpec& spec : baseline().parameters())
    for (double value : {spec.min, spec.max}) {
      const HeadMesh m = deformed(neutral_with(spec.name, value));
      std::size_t moved = 0;
      for (std::uint32_t i : skull) moved += m.positions_mm[i] == n.positions_mm[i] ? 0 : 1;
      EXPECT_EQ(moved, 0u) << spec.name << "=" << value;
    }
}

TEST(head_teeth, never_poke_through_the_lips_at_any_target) {
  std::vector<std::vector<double>> cases{head().impl().neutral_values};
  std::vector<std::string> names{"neutral"};
  for (std::size_t k = 0; k < kPhonemeCount; ++k) {
    cases.push_back(targets(static_cast<Phoneme>(k)));
    names.push_back(std::string(arpabet(static_cast<Phoneme>(k))));
    if (baseline().offglide(static_cast<Phoneme>(k))) {
      cases.push_back(offglide_targets(baseline(), static_cast<Phoneme>(k)));
      names.push_back(std::string(arpabet(static_cast<Phoneme>(k))) + " offglide");
    }
  }
  for (std::size_t c = 0; c < cases.size(); ++c) {
    std::string where;
    EXPECT_EQ(teeth_inside_skin(deformed(cases[c]), &where), 0u) << names[c] << " first at " << where;
  }
}

TEST(head_teeth, never_poke_through_the_lips_with_the_revised_set) {
  const ParameterSet revised = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/revised.json");
  const Head h(revised);
  for (std::size_t k = 0; k < kPhonemeCount; ++k) {
    const Phoneme p = static_cast<Phoneme>(k);
    std::vector<double> v;
    for (std::size_t j = 0; j < revised.parameter_count(); ++j) v.push_back(revised.definition(p, j).target);
    std::vector<std::vector<double>> cases{v};
    if (revised.offglide(p)) cases.push_back(offglide_targets(revised, p));
    for (const auto& values : cases) {
      HeadMesh m = h.neutral();
      h.deform(values, m);
      std::string where;
      EXPECT_EQ(teeth_inside_skin(m, &where), 0u) << arpabet(p) << (&values == &cases[0] ? "" : " offglide") << " first at " << where;
    }
  }
}

TEST(head_teeth, inside_skin_check_detects_a_tooth_in_the_lip) {
  // The check above must be able to fail: push the upper teeth 9 mm forward into the upper lip.
  HeadMesh m = head().neutral();
  for (std::uint32_t v = part(Part::UpperTeeth).begin; v < part(Part::UpperTeeth).end; ++v) m.positions_mm[v].z += 9.0f;
  EXPECT_GT(teeth_inside_skin(m, nullptr), 50u);
}

struct FTuck {
  float closest_mm, lip_top_mm, edge_mm;
};
// How the lower lip (within 8 mm of the midline) meets the upper central incisors.
FTuck f_tuck(const HeadMesh& m) {
  const auto lower = lip_points(m, false, 8.0f, false);
  FTuck r{1e9f, -1e9f, 1e9f};
  for (std::uint32_t v = part(Part::UpperTeeth).begin; v < part(Part::UpperTeeth).end; ++v)
    if (std::abs(m.positions_mm[v].x) <= 8.0f) r.edge_mm = std::min(r.edge_mm, m.positions_mm[v].y);
  const Range tr = part_tris(Part::UpperTeeth);
  for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
    const glm::vec3 a = m.positions_mm[m.indices[3 * t]], b = m.positions_mm[m.indices[3 * t + 1]], c = m.positions_mm[m.indices[3 * t + 2]];
    if (std::abs(a.x) > 9.0f) continue;  // the central incisors
    for (const auto& l : lower) r.closest_mm = std::min(r.closest_mm, point_triangle_distance(l, a, b, c));
  }
  for (const auto& l : lower) r.lip_top_mm = std::max(r.lip_top_mm, l.y);
  return r;
}

TEST(head_lips, f_tucks_lower_lip_under_upper_incisors) {
  const FTuck f = f_tuck(deformed(targets(Phoneme::F)));
  EXPECT_LE(f.closest_mm, 1.0f);               // the lower lip touches the upper incisors
  EXPECT_GE(f.lip_top_mm, f.edge_mm - 1.0f);   // and reaches up to (or above) their incisal edge
}

// Running speech: at the /f/ peak of "fin" and the /v/ peak of "vat" (coarticulated, short of
// the targets) the lower lip still reaches the upper incisors and covers their incisal edge, so
// that the front view shows lip directly below the incisors (render_articulation_test checks
// the picture). Within 1.5 mm rather than pressed: the head has no lip-incisor contact
// constraint, so a target that pressed in running speech would push the incisal edges into the
// lip at the full target (head_teeth.never_poke_through_the_lips_*). Measured: /f/ 1.15 mm,
// covering the edge by 1.76 mm; /v/ 1.12 mm, 1.30 mm (they were 1.72 mm and 4.06 mm from the
// incisors, 0.62 and 3.55 mm below the edge, before the /f v/ jaw and lip raise were changed).
TEST(head_lips, f_and_v_in_words_meet_the_upper_incisors) {
  const std::vector<Segments> words{
      {{Phoneme::SIL, 0.0, 0.15}, {Phoneme::F, 0.15, 0.25}, {Phoneme::IH, 0.25, 0.37}, {Phoneme::N, 0.37, 0.47}, {Phoneme::SIL, 0.47, 0.62}},
      {{Phoneme::SIL, 0.0, 0.15}, {Phoneme::V, 0.15, 0.23}, {Phoneme::AE, 0.23, 0.43}, {Phoneme::T, 0.43, 0.51}, {Phoneme::SIL, 0.51, 0.66}}};
  for (const Segments& segs : words) {
    const Tracks tr = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), segs, std::vector<double>{segs[1].centre_s()});
    const FTuck f = f_tuck(deformed(tr.values));
    std::printf("/%s/ peak: lower lip %.2f mm from the upper incisors, lip top %.2f mm, incisal edge %.2f mm\n",
                std::string(arpabet(segs[1].phoneme)).c_str(), f.closest_mm, f.lip_top_mm, f.edge_mm);
    EXPECT_LE(f.closest_mm, 1.5f) << arpabet(segs[1].phoneme);
    EXPECT_GE(f.lip_top_mm, f.edge_mm + 0.4f) << arpabet(segs[1].phoneme) << ": the lip must cover the incisal edge";
  }
}

// /th/ at its targets: the tongue tip between the incisal edges, just past the upper incisors.
TEST(head_tongue, th_puts_tip_between_the_incisors) {
  const HeadMesh m = deformed(targets(Phoneme::TH));
  glm::vec3 tip(0, 0, -1e9f);
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v)
    if (m.positions_mm[v].z > tip.z) tip = m.positions_mm[v];
  float upper_edge = 1e9f, upper_front = -1e9f, lower_edge = -1e9f, lower_front = -1e9f;
  for (std::uint32_t v = part(Part::UpperTeeth).begin; v < part(Part::UpperTeeth).end; ++v)
    if (std::abs(m.positions_mm[v].x) < 8.0f) {
      upper_edge = std::min(upper_edge, m.positions_mm[v].y);
      upper_front = std::max(upper_front, m.positions_mm[v].z);
    }
  for (std::uint32_t v = part(Part::LowerTeeth).begin; v < part(Part::LowerTeeth).end; ++v)
    if (std::abs(m.positions_mm[v].x) < 6.0f) {
      lower_edge = std::max(lower_edge, m.positions_mm[v].y);
      lower_front = std::max(lower_front, m.positions_mm[v].z);
    }
  // The tongue's top and bottom at the upper incisors' front face, on the midline.
  float top = -1e9f, bottom = 1e9f;
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) {
    const glm::vec3 q = m.positions_mm[v];
    if (std::abs(q.x) < 3.0f && std::abs(q.z - upper_front) < 1.5f) top = std::max(top, q.y), bottom = std::min(bottom, q.y);
  }
  std::printf("/th/: incisal edges %.2f mm apart (upper %.2f, lower %.2f), tip at y %.2f z %.2f (upper front %.2f); "
              "tongue at the upper front face y %.2f..%.2f\n", upper_edge - lower_edge, upper_edge, lower_edge, tip.y, tip.z,
              upper_front, bottom, top);
  EXPECT_GT(tip.z, lower_front);        // past the lower incisors
  EXPECT_GT(tip.z, upper_front - 2.0f); // out to the upper incisors' front face
  EXPECT_LT(tip.y, upper_edge + 1.0f);  // at the height of the gap between the edges
  EXPECT_GT(tip.y, lower_edge - 1.0f);
  EXPECT_LT(std::abs(tip.x), 1.0f);
  // The jaw holds the incisors apart by about the tip's thickness, and the tongue fills the gap
  // at their front face: its top within 1.5 mm of the upper incisal edge (the fricative's slit),
  // its underside on the lower incisors. Measured: 5.45 mm apart, the tongue from 0.76 mm below
  // the upper edge to 0.04 mm above the lower one.
  EXPECT_GT(upper_edge - lower_edge, 4.0f);
  EXPECT_LT(upper_edge - top, 1.5f);
  EXPECT_GT(upper_edge - top, 0.0f);
  EXPECT_LT(bottom, lower_edge + 1.0f);
}

TEST(head_api, unknown_parameter_is_input_error) {
  nlohmann::ordered_json doc = baseline().to_json();
  doc["parameters"]["ear_wiggle"] = {{"min", 0.0}, {"max", 1.0}, {"neutral", 0.0}, {"unit", "fraction"}};
  const ParameterSet odd = ParameterSet::from_json(doc, "odd.json");
  try {
    Head h(odd);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ear_wiggle"), std::string::npos) << e.what();
  }
}

TEST(head_api, landmarks_frame_the_face) {
  const glm::vec3 mouth = head().mouth_centre_mm();
  const glm::vec3 r = head().eye_centre_mm(true), l = head().eye_centre_mm(false);
  EXPECT_LT(r.x, 0.0f);  // the head's own right eye is on the viewer's left
  EXPECT_GT(l.x, 0.0f);
  EXPECT_NEAR(l.x - r.x, 64.0f, 6.0f);
  EXPECT_GT(r.y - mouth.y, 50.0f);
  EXPECT_LT(std::abs(mouth.y), 3.0f);
  // Typical adult proportions (docs/architecture.md): chin to brow ~120 mm, chin to top ~230 mm.
  const glm::vec3 chin = head().chin_mm(), brow = head().brow_mm(), nose = head().nose_tip_mm();
  EXPECT_NEAR(brow.y - chin.y, 120.0f, 15.0f);
  EXPECT_NEAR(head().bounds_max_mm().y - chin.y, 230.0f, 20.0f);
  EXPECT_NEAR(head().bounds_max_mm().x - head().bounds_min_mm().x, 150.0f, 15.0f);
  EXPECT_GT(nose.z, mouth.z + 10.0f);
  EXPECT_GT(nose.y, mouth.y + 15.0f);
  EXPECT_LT(nose.y, r.y);
}

TEST(head_deform, neutral_equals_deform_of_neutral_values_and_is_repeatable) {
  const HeadMesh a = deformed(head().impl().neutral_values);
  EXPECT_EQ(a.positions_mm, head().neutral().positions_mm);
  HeadMesh b = head().neutral();
  head().deform(targets(Phoneme::AA), b);
  head().deform(head().impl().neutral_values, b);
  EXPECT_EQ(b.positions_mm, head().neutral().positions_mm);
}
}  // namespace
}  // namespace vl::head

namespace vl::head {
namespace {

// Random parameter vectors over each range (and 10% beyond it, as a fit's finite-difference
// step may go), plus the /b/ press (lower_lip_raise at its maximum), which engages the contact.
std::vector<std::vector<double>> subset_test_values() {
  std::mt19937_64 rng(41);
  std::vector<std::vector<double>> out;
  for (int r = 0; r < 12; ++r) {
    std::vector<double> v;
    for (const auto& s : baseline().parameters())
      v.push_back(std::uniform_real_distribution<double>(s.min - 0.1 * s.range(), s.max + 0.1 * s.range())(rng));
    out.push_back(v);
  }
  std::vector<double> press = targets(Phoneme::B);
  const std::size_t llr = baseline().index_of("lower_lip_raise").value();
  press[llr] = baseline().parameters()[llr].max;
  out.push_back(press);
  return out;
}

void expect_subset_matches(const VertexSubset& subset, const std::vector<double>& values) {
  SubsetMesh sub;
  subset.deform(values, sub);
  const HeadMesh full = deformed(values);
  ASSERT_EQ(sub.positions_mm.size(), subset.vertices().size());
  for (std::size_t i = 0; i < subset.vertices().size(); ++i) {
    const std::uint32_t v = subset.vertices()[i];
    // Bit-identical (the same float operations in the same order), so 0, not merely < 1e-9 mm.
    ASSERT_EQ(sub.positions_mm[i], full.positions_mm[v]) << "vertex " << v;
    ASSERT_EQ(sub.normals[i], full.normals[v]) << "vertex " << v;
  }
}

TEST(head_subset, chosen_vertices_equal_full_deform_including_the_lip_contact) {
  const Head::Impl& im = head().impl();
  // Lower-lip vertices the contact clamps at the press, a few with their upper partners, random
  // vertices of every part, and repeats.
  const std::vector<std::vector<double>> cases = subset_test_values();
  const auto press = im.to_params(cases.back());
  const HeadMesh pressed = deformed(cases.back());
  const auto f = im.frame_values(press);
  std::vector<std::uint32_t> chosen;
  for (std::uint32_t v : im.lip_contact_lower)
    if (pressed.positions_mm[v] != im.deformed_vertex(v, f) && chosen.size() < 12) chosen.push_back(v);
  ASSERT_GE(chosen.size(), 12u) << "the press should clamp lower-lip vertices";
  chosen.push_back(im.lip_contact_upper[0]);
  std::mt19937 rng(5);
  for (std::size_t p = 0; p < kPartCount; ++p) {
    const Range r = im.part_vertices[p];
    for (int k = 0; k < 3; ++k) chosen.push_back(r.begin + static_cast<std::uint32_t>(rng() % r.size()));
  }
  chosen.push_back(chosen[0]);
  chosen.push_back(chosen[5]);
  const VertexSubset subset(head(), chosen);
  EXPECT_LT(subset.support_size(), 2000u);  // the point: a few hundred vertices, not 28k
  for (const auto& values : cases) expect_subset_matches(subset, values);
}

TEST(head_subset, every_vertex_at_once_equals_full_deform) {
  std::vector<std::uint32_t> all(head().neutral().positions_mm.size());
  for (std::uint32_t v = 0; v < all.size(); ++v) all[v] = v;
  const VertexSubset subset(head(), all);
  const auto cases = subset_test_values();
  for (std::size_t c = 0; c < cases.size(); c += 4) expect_subset_matches(subset, cases[c]);
  expect_subset_matches(subset, cases.back());
}

TEST(head_subset, unknown_vertex_is_out_of_range) {
  const auto n = static_cast<std::uint32_t>(head().neutral().positions_mm.size());
  EXPECT_THROW(VertexSubset(head(), {0, n}), std::out_of_range);
}

// The B-spline tongue (tongue.cpp): geometry, the direction of each shape parameter, the volume.
struct TongueStats {
  glm::vec3 tip{0, 0, -1e9f};  // most anterior point
  float back_z = 1e9f, max_y = -1e9f, half_width = 0.0f;
};
TongueStats tongue_stats(const HeadMesh& m) {
  TongueStats s;
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) {
    const glm::vec3 p = m.positions_mm[v];
    if (p.z > s.tip.z) s.tip = p;
    s.back_z = std::min(s.back_z, p.z);
    s.max_y = std::max(s.max_y, p.y);
    s.half_width = std::max(s.half_width, std::abs(p.x));
  }
  return s;
}
/// Highest tongue point with |x| in [x0, x1) and z in [z0, z1) (the upper surface there).
float tongue_top(const HeadMesh& m, float x0, float x1, float z0, float z1) {
  float top = -1e9f;
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) {
    const glm::vec3 p = m.positions_mm[v];
    if (std::abs(p.x) >= x0 && std::abs(p.x) < x1 && p.z >= z0 && p.z < z1) top = std::max(top, p.y);
  }
  return top;
}
std::vector<double> neutral_with(std::initializer_list<std::pair<const char*, double>> values) {
  std::vector<double> v = head().impl().neutral_values;
  for (const auto& [name, value] : values) v[baseline().index_of(name).value()] = value;
  return v;
}

TEST(head_tongue, is_a_closed_manifold_grid_of_2000_vertices_with_outward_normals) {
  const HeadMesh& m = head().neutral();
  EXPECT_GE(part(Part::Tongue).size(), 2000u);
  const ClosedCheck c = check_closed(m, Part::Tongue);
  EXPECT_TRUE(c.all_faces_added);
  EXPECT_EQ(c.boundary_halfedges, 0u);
  EXPECT_EQ(c.non_manifold_vertices, 0u);
  EXPECT_EQ(c.euler, 2);
  EXPECT_GT(c.volume, 10000.0);  // outward: positive, of the order of a tongue (10-30 cm^3)
  EXPECT_LT(c.volume, 30000.0);
  EXPECT_NEAR(tongue_volume_mm3(head(), m), c.volume, 1e-6 * c.volume);
  // Vertex normals point away from the tongue's centroid (all of them: star-shaped at rest).
  glm::vec3 centroid(0.0f);
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) centroid += m.positions_mm[v];
  centroid /= static_cast<float>(part(Part::Tongue).size());
  std::size_t outward = 0;
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v)
    outward += glm::dot(m.normals[v], m.positions_mm[v] - centroid) > 0.0f ? 1 : 0;
  EXPECT_EQ(outward, part(Part::Tongue).size());
  // The neutral shape: tip behind the lower incisors at the anatomy's tongue tip, ~55 mm long,
  // ~44 mm wide (filling the lower arch, its margins on the lower molars' lingual faces,
  // head_tongue.rests_inside_the_lower_arch; a real adult tongue is 45-50 mm wide).
  const TongueStats s = tongue_stats(m);
  const glm::vec3 tip = head().impl().anatomy.tongue_tip_mm;
  EXPECT_NEAR(s.tip.z, tip.z, 1.0f);
  EXPECT_NEAR(s.tip.y, tip.y, 2.0f);
  EXPECT_NEAR(s.tip.x, 0.0f, 1e-4f);
  EXPECT_NEAR(s.tip.z - s.back_z, 55.0f, 3.0f);
  std::printf("neutral tongue: %.1f mm long, %.1f mm wide, %.0f mm^3\n", s.tip.z - s.back_z, 2.0f * s.half_width, c.volume);
  EXPECT_GT(2.0f * s.half_width, 38.0f);
  EXPECT_LT(2.0f * s.half_width, 46.0f);
}

// At rest the tongue fills the lower arch: its sides touch the lingual faces of the lower teeth
// but do not pass into them by more than 1 mm (each tooth is a convex closed grid: a point is
// inside when it is behind all its triangles' planes; depth = the least distance behind one).
TEST(head_tongue, rests_inside_the_lower_arch) {
  const HeadMesh& m = head().neutral();
  const Range teeth = part(Part::LowerTeeth), tris = part_tris(Part::LowerTeeth);
  const std::uint32_t per_tooth = teeth.size() / 14;
  float deepest = 0.0f;
  for (std::uint32_t tooth = 0; tooth < 14; ++tooth) {
    std::vector<std::pair<glm::vec3, glm::vec3>> planes;  // point, unit outward normal
    for (std::uint32_t t = tris.begin; t < tris.end; ++t) {
      const std::uint32_t* idx = &m.indices[3 * t];
      if ((idx[0] - teeth.begin) / per_tooth != tooth) continue;
      const glm::vec3 a = m.positions_mm[idx[0]];
      planes.emplace_back(a, glm::normalize(face_normal(a, m.positions_mm[idx[1]], m.positions_mm[idx[2]])));
    }
    for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) {
      float depth = 1e9f;
      for (const auto& [a, n] : planes) depth = std::min(depth, -glm::dot(m.positions_mm[v] - a, n));
      deepest = std::max(deepest, depth);
    }
  }
  std::printf("tongue at rest: at most %.2f mm inside a lower tooth\n", deepest);
  EXPECT_LT(deepest, 1.0f);
}

TEST(head_tongue, parameters_move_it_in_their_documented_directions) {
  const HeadMesh n = head().neutral();
  const TongueStats s0 = tongue_stats(n);
  const float tz = s0.tip.z;
  // The four older ones: tip up / forward, dorsum up / forward.
  EXPECT_GT(tongue_stats(deformed(neutral_with({{"tongue_tip_height", 8.0}}))).tip.y, s0.tip.y + 6.0f);
  EXPECT_GT(tongue_stats(deformed(neutral_with({{"tongue_tip_advance", 6.0}}))).tip.z, tz + 5.0f);
  EXPECT_GT(tongue_top(deformed(neutral_with({{"tongue_body_height", 8.0}})), 0, 3, tz - 40, tz - 25),
            tongue_top(n, 0, 3, tz - 40, tz - 25) + 6.0f);
  EXPECT_GT(tongue_stats(deformed(neutral_with({{"tongue_body_advance", 5.0}}))).back_z, s0.back_z + 2.0f);
  // tongue_groove: the midline of the front half sinks relative to the dorsum beside it.
  // (the dorsum beside it: 35-50 % of the neutral half-width out, where the sides rise)
  const float hw = s0.half_width;
  auto groove = [&](const HeadMesh& m) { return tongue_top(m, 0.35f * hw, 0.5f * hw, tz - 30, tz - 10) - tongue_top(m, 0, 1.5, tz - 30, tz - 10); };
  const float g0 = groove(n), g4 = groove(deformed(neutral_with({{"tongue_groove", 4.0}})));
  std::printf("groove (side - midline, front half): neutral %.2f mm, tongue_groove 4: %.2f mm\n", g0, g4);
  EXPECT_GT(g4, g0 + 2.5f);
  // tongue_sides_height: the lateral margins rise (+) or fall (-) against the neutral.
  auto margin = [&](const HeadMesh& m) {  // mean height of the outermost points (|x| > 90 % of the widest)
    float widest = 0.0f, sum = 0.0f;
    int count = 0;
    for (int pass = 0; pass < 2; ++pass)
      for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) {
        const glm::vec3 p = m.positions_mm[v];
        if (p.z < tz - 40 || p.z >= tz - 15) continue;
        if (pass == 0) widest = std::max(widest, std::abs(p.x));
        else if (std::abs(p.x) > 0.9f * widest) { sum += p.y; ++count; }
      }
    return sum / static_cast<float>(count);
  };
  const float m0 = margin(n);
  std::printf("lateral margin height: neutral %.2f, +5: %.2f, -4: %.2f mm\n", m0, margin(deformed(neutral_with({{"tongue_sides_height", 5.0}}))),
              margin(deformed(neutral_with({{"tongue_sides_height", -4.0}}))));
  EXPECT_GT(margin(deformed(neutral_with({{"tongue_sides_height", 5.0}}))), m0 + 3.0f);
  EXPECT_LT(margin(deformed(neutral_with({{"tongue_sides_height", -4.0}}))), m0 - 2.0f);
  // tongue_tip_width: the tip's x-extent (the front 8 mm) narrows (-) or widens (+).
  auto tip_width = [&](const HeadMesh& m) {
    const float front = tongue_stats(m).tip.z;
    float w = 0.0f;
    for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v)
      if (m.positions_mm[v].z > front - 8.0f) w = std::max(w, 2.0f * std::abs(m.positions_mm[v].x));
    return w;
  };
  const float w0 = tip_width(n);
  const float w_narrow = tip_width(deformed(neutral_with({{"tongue_tip_width", -5.0}})));
  const float w_wide = tip_width(deformed(neutral_with({{"tongue_tip_width", 3.0}})));
  std::printf("tip width (front 8 mm): neutral %.2f, -5: %.2f, +3: %.2f mm\n", w0, w_narrow, w_wide);
  EXPECT_NEAR(w_narrow, w0 - 5.0f, 1.5f);  // about the value in mm
  EXPECT_NEAR(w_wide, w0 + 3.0f, 1.0f);
  // tongue_root_advance: the back of the tongue moves forward (+) or back (-).
  EXPECT_GT(tongue_stats(deformed(neutral_with({{"tongue_root_advance", 5.0}}))).back_z, s0.back_z + 3.0f);
  EXPECT_LT(tongue_stats(deformed(neutral_with({{"tongue_root_advance", -5.0}}))).back_z, s0.back_z - 3.0f);
  // tongue_dorsum_bunch: shorter and higher.
  const TongueStats b = tongue_stats(deformed(neutral_with({{"tongue_dorsum_bunch", 1.0}})));
  EXPECT_LT(b.tip.z - b.back_z, s0.tip.z - s0.back_z - 3.0f);
  EXPECT_GT(b.max_y, s0.max_y + 2.0f);
}

TEST(head_tongue, parameters_move_nothing_but_the_tongue_and_it_follows_the_jaw) {
  const HeadMesh& n = head().neutral();
  const Range t = part(Part::Tongue);
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) {
    const std::string name = baseline().parameters()[k].name;
    if (name.rfind("tongue_", 0) != 0) continue;
    const HeadMesh m = deformed(neutral_with(name, 0.5 * baseline().parameters()[k].max + 0.5));
    std::size_t moved_tongue = 0;
    for (std::uint32_t v = 0; v < n.positions_mm.size(); ++v) {
      const bool tongue = v >= t.begin && v < t.end;
      if (!tongue) ASSERT_EQ(m.positions_mm[v], n.positions_mm[v]) << name << " moved vertex " << v;
      else moved_tongue += glm::distance(m.positions_mm[v], n.positions_mm[v]) > 0.05f ? 1 : 0;
    }
    EXPECT_GT(moved_tongue, 100u) << name;
  }
  // Rigidly with the lower teeth: the tongue-to-incisor distances stay, the tip drops.
  const HeadMesh open = deformed(neutral_with("jaw_rotation", 15.0));
  const std::uint32_t tooth = part(Part::LowerTeeth).begin;
  for (std::uint32_t v = t.begin; v < t.end; v += 97)
    EXPECT_NEAR(glm::distance(open.positions_mm[v], open.positions_mm[tooth]), glm::distance(n.positions_mm[v], n.positions_mm[tooth]), 1e-3f);
  EXPECT_LT(tongue_stats(open).tip.y, tongue_stats(n).tip.y - 10.0f);
}

TEST(head_tongue, stays_mirror_symmetric_at_every_phoneme_target) {
  const HeadMesh& n = head().neutral();
  const Range t = part(Part::Tongue);
  std::vector<std::uint32_t> mirror(t.size(), 0);
  for (std::uint32_t a = t.begin; a < t.end; ++a) {
    const glm::vec3 pa = n.positions_mm[a] * glm::vec3(-1, 1, 1);
    float best = 1e9f;
    for (std::uint32_t b = t.begin; b < t.end; ++b)
      if (const float d = glm::distance(pa, n.positions_mm[b]); d < best) { best = d; mirror[a - t.begin] = b; }
    ASSERT_LT(best, 1e-4f) << "vertex " << a << " has no mirror image";
  }
  float worst = 0.0f;
  for (std::size_t k = 0; k < kPhonemeCount; ++k) {
    const HeadMesh m = deformed(targets(static_cast<Phoneme>(k)));
    for (std::uint32_t a = t.begin; a < t.end; ++a)
      worst = std::max(worst, glm::distance(m.positions_mm[a] * glm::vec3(-1, 1, 1), m.positions_mm[mirror[a - t.begin]]));
  }
  EXPECT_LT(worst, 1e-3f);
}

TEST(head_tongue, subset_equals_full_deform_on_every_tongue_vertex) {
  std::vector<std::uint32_t> all;
  for (std::uint32_t v = part(Part::Tongue).begin; v < part(Part::Tongue).end; ++v) all.push_back(v);
  const VertexSubset subset(head(), all);
  for (Phoneme p : {Phoneme::T, Phoneme::S, Phoneme::SH, Phoneme::L, Phoneme::K, Phoneme::IY, Phoneme::AA, Phoneme::R})
    expect_subset_matches(subset, targets(p));
}

TEST(head_tongue, volume_stays_within_10_percent_at_every_phoneme_target_of_both_sets) {
  // Each phoneme's full target vector (and offglide), no coarticulation, before any collision;
  // then every tongue parameter alone at either end of its range.
  struct Worst {
    double percent = 0.0;
    std::string where;
    void update(double change, const std::string& label) {
      if (std::abs(change) > std::abs(percent)) { percent = change; where = label; }
    }
  } phonemes, alone;
  for (const char* name : {"baseline", "revised"}) {
    const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/" + name + ".json");
    const Head h(set);
    const double v0 = tongue_volume_mm3(h, h.neutral());
    auto change = [&](const std::vector<double>& values) {
      HeadMesh m = h.neutral();
      h.deform(values, m);
      return 100.0 * (tongue_volume_mm3(h, m) - v0) / v0;
    };
    for (std::size_t k = 0; k < kPhonemeCount; ++k) {
      const Phoneme p = static_cast<Phoneme>(k);
      std::vector<double> v;
      for (std::size_t j = 0; j < set.parameter_count(); ++j) v.push_back(set.definition(p, j).target);
      const std::string label = "/" + std::string(arpabet(p)) + "/";
      phonemes.update(change(v), label + " (" + name + ")");
      if (set.offglide(p)) phonemes.update(change(offglide_targets(set, p)), label + " offglide (" + name + ")");
    }
    for (std::size_t j = 0; j < set.parameter_count(); ++j) {
      const ParameterSpec& spec = set.parameters()[j];
      if (spec.name.rfind("tongue_", 0) != 0) continue;
      for (const double end : {spec.min, spec.max}) {
        std::vector<double> v = h.impl().neutral_values;
        v[j] = end;
        alone.update(change(v), spec.name + " = " + std::to_string(end) + " (" + name + ")");
      }
    }
  }
  std::printf("tongue volume: worst change %+.2f %% at the phoneme target %s; %+.2f %% with %s alone\n", phonemes.percent,
              phonemes.where.c_str(), alone.percent, alone.where.c_str());
  EXPECT_LT(std::abs(phonemes.percent), 10.0) << phonemes.where;
  EXPECT_LT(std::abs(alone.percent), 10.0) << alone.where;
}

TEST(head_tongue, sets_without_the_shape_parameters_keep_working) {
  nlohmann::ordered_json doc = baseline().to_json();
  const char* added[] = {"tongue_tip_width", "tongue_groove", "tongue_sides_height", "tongue_root_advance", "tongue_dorsum_bunch"};
  for (const char* name : added) {
    doc["parameters"].erase(name);
    for (auto& [ph, seg] : doc["segments"].items()) {
      seg.erase(name);
      if (seg.contains("offglide")) seg["offglide"]["definitions"].erase(name);
    }
  }
  const ParameterSet older = ParameterSet::from_json(doc, "older.json");
  const Head h(older);
  std::vector<double> v, full = targets(Phoneme::T);
  for (std::size_t k = 0; k < older.parameter_count(); ++k) v.push_back(older.definition(Phoneme::T, k).target);
  for (const char* name : added) full[baseline().index_of(name).value()] = 0.0;
  HeadMesh m = h.neutral();
  h.deform(v, m);
  const HeadMesh expected = deformed(full);
  for (std::uint32_t i = part(Part::Tongue).begin; i < part(Part::Tongue).end; ++i) ASSERT_EQ(m.positions_mm[i], expected.positions_mm[i]);
}

}  // namespace
}  // namespace vl::head

namespace vl::head {
namespace {

// Hard palate and velum (seed section 4.1, Figures 3-4; dimensions in palate.hpp).

std::vector<double> with_velum(double value) { return neutral_with("velum_opening", value); }

TEST(head_palate, palate_and_velum_are_closed_and_outward_at_every_opening) {
  for (double v : {0.0, 0.5, 1.0}) {
    const HeadMesh m = deformed(with_velum(v));
    for (Part p : {Part::Palate, Part::Velum}) {
      const ClosedCheck c = check_closed(m, p);
      EXPECT_TRUE(c.all_faces_added) << static_cast<int>(p) << " at " << v;
      EXPECT_EQ(c.boundary_halfedges, 0u) << static_cast<int>(p) << " at " << v;  // every edge in two triangles
      EXPECT_EQ(c.non_manifold_vertices, 0u) << static_cast<int>(p);
      EXPECT_EQ(c.euler, 2);
      EXPECT_GT(c.volume, 0.0) << static_cast<int>(p) << " at " << v;  // outward normals
    }
  }
  for (std::uint32_t i = part(Part::Palate).begin; i < part(Part::Velum).end; ++i)
    EXPECT_EQ(head().neutral().materials[i], Material::Palate);
}

TEST(head_palate, dimensions_are_typical_adult_values) {
  const Head& h = head();
  const PalateShape& s = palate_shape();
  const double length = s.front_z() - s.junction_z();
  const double at_molar = (s.front_z() - s.first_molar_z()) / length;
  const double at_canine = (s.front_z() - upper_tooth_edge_mm(2).z) / length;
  const float depth = h.palate_point_mm(at_molar, 0.0).y - static_cast<float>(s.occlusal_y());
  const float molar_width = h.palate_point_mm(at_molar, 1.0).x - h.palate_point_mm(at_molar, -1.0).x;
  const float canine_width = h.palate_point_mm(at_canine, 1.0).x - h.palate_point_mm(at_canine, -1.0).x;
  std::printf("palate: length %.1f mm, depth at the first molars %.1f mm, width at the gum line: first molars %.1f mm, canines %.1f mm\n",
              length, depth, molar_width, canine_width);
  EXPECT_NEAR(length, 47.5, 2.5);       // 45-50 mm
  EXPECT_GE(depth, 15.0f);              // 15-20 mm
  EXPECT_LE(depth, 20.0f);
  // Between the first molars' lingual gum margins (the arch's 52 mm at the mesiobuccal cusps
  // less twice the crown's buccal half and the gum): ~35-40 mm on adult casts.
  EXPECT_GE(molar_width, 34.0f);
  EXPECT_LE(molar_width, 42.0f);
  EXPECT_LT(canine_width, molar_width);
  // The palate is wider than the velum hangs: the velum measured on the mesh.
  const HeadMesh raised = deformed(with_velum(0.0));
  float thick = 0.0f;
  for (std::uint32_t a = part(Part::Velum).begin; a < part(Part::Velum).end; ++a)
    for (std::uint32_t b = a; b < part(Part::Velum).end; ++b) {
      const glm::vec3 p = raised.positions_mm[a], q = raised.positions_mm[b];
      if (std::abs(p.x) < 0.5f && std::abs(q.x) < 0.5f) thick = std::max(thick, glm::distance(p, q) < 11.0f ? glm::distance(p, q) : 0.0f);
    }
  EXPECT_GE(thick, 8.0f);  // the velum is ~8-10 mm thick somewhere along its midline
}

TEST(head_palate, no_parameter_moves_the_palate_and_only_velum_opening_moves_the_velum) {
  const HeadMesh& n = head().neutral();
  const HeadMesh& base = head().impl().base;
  for (const ParameterSpec& spec : baseline().parameters())
    for (double value : {spec.min, spec.max}) {
      const HeadMesh m = deformed(neutral_with(spec.name, value));
      std::size_t palate_moved = 0, velum_moved = 0;
      for (std::uint32_t i = part(Part::Palate).begin; i < part(Part::Palate).end; ++i) palate_moved += m.positions_mm[i] == base.positions_mm[i] ? 0 : 1;
      for (std::uint32_t i = part(Part::Velum).begin; i < part(Part::Velum).end; ++i) velum_moved += m.positions_mm[i] == n.positions_mm[i] ? 0 : 1;
      EXPECT_EQ(palate_moved, 0u) << spec.name << "=" << value;
      if (spec.name != "velum_opening") {
        EXPECT_EQ(velum_moved, 0u) << spec.name << "=" << value;
      }
    }
  // velum_opening moves the uvula by centimetres: down when lowered.
  const HeadMesh up = deformed(with_velum(0.0)), down = deformed(with_velum(1.0));
  const std::uint32_t tip = part(Part::Velum).end - 1;  // the uvula's pole
  std::printf("uvula tip raised (%.1f %.1f %.1f) lowered (%.1f %.1f %.1f)\n", up.positions_mm[tip].x, up.positions_mm[tip].y,
              up.positions_mm[tip].z, down.positions_mm[tip].x, down.positions_mm[tip].y, down.positions_mm[tip].z);
  EXPECT_GT(glm::distance(up.positions_mm[tip], down.positions_mm[tip]), 8.0f);
  EXPECT_LT(down.positions_mm[tip].y, up.positions_mm[tip].y);
  EXPECT_GT(down.positions_mm[tip].z, up.positions_mm[tip].z);  // raised: pulled back to the pharyngeal wall
}

TEST(head_palate, velum_junction_is_fixed_and_continuous_with_the_palate) {
  const auto& g = head().impl().palate_grid;
  const std::uint32_t palate_last = g.first + 1u + static_cast<std::uint32_t>((g.rings - 1) * g.columns);
  const std::uint32_t velum_first = part(Part::Velum).begin + 1u;
  for (double v : {0.0, 0.3, 0.5, 1.0}) {
    const HeadMesh m = deformed(with_velum(v));
    float worst = 0.0f;
    for (int c = 0; c < g.columns; ++c) {
      const glm::vec3 q = m.positions_mm[velum_first + static_cast<std::uint32_t>(c)];
      EXPECT_EQ(q, head().impl().base.positions_mm[velum_first + static_cast<std::uint32_t>(c)]) << v;
      float best = 1e9f;
      for (int k = 0; k < g.columns; ++k) best = std::min(best, glm::distance(q, m.positions_mm[palate_last + static_cast<std::uint32_t>(k)]));
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 0.5f) << "velum_opening " << v;
  }
}

TEST(head_palate, lies_above_the_neutral_tongue_and_inside_the_head) {
  const HeadMesh& m = head().neutral();
  const PalateShape& s = palate_shape();
  const double length = s.front_z() - s.junction_z();
  std::size_t under = 0;
  float closest = 1e9f;
  for (std::uint32_t i = part(Part::Tongue).begin; i < part(Part::Tongue).end; ++i) {
    const glm::vec3 t = m.positions_mm[i];
    if (t.z > s.front_z() || t.z < s.junction_z()) continue;
    double half_width, rim_y;
    s.rim(t.z, half_width, rim_y);
    if (std::abs(t.x) >= half_width) continue;
    ++under;
    const glm::vec3 roof = head().palate_point_mm((s.front_z() - t.z) / length, t.x / half_width);
    closest = std::min(closest, roof.y - t.y);
  }
  std::printf("neutral tongue: %zu vertices under the palate, closest %.1f mm below it\n", under, closest);
  EXPECT_GT(under, 200u);
  EXPECT_GT(closest, 0.0f);
  // The velum at rest (neutral 0.3) and lowered hangs clear of the neutral tongue's back.
  for (double v : {0.3, 1.0}) {
    const HeadMesh d = deformed(with_velum(v));
    float gap = 1e9f;
    for (std::uint32_t i = part(Part::Tongue).begin; i < part(Part::Tongue).end; ++i)
      for (std::uint32_t j = part(Part::Velum).begin; j < part(Part::Velum).end; ++j) gap = std::min(gap, glm::distance(d.positions_mm[i], d.positions_mm[j]));
    std::printf("velum_opening %.1f: closest velum vertex %.1f mm from a tongue vertex\n", v, gap);
    EXPECT_GT(gap, 1.0f) << v;
  }
  for (double v : {0.0, 1.0}) {
    const HeadMesh d = deformed(with_velum(v));
    for (Part p : {Part::Palate, Part::Velum})
      for (std::uint32_t i = part(p).begin; i < part(p).end; ++i)
        EXPECT_LT(head_sdf(glm::dvec3(d.positions_mm[i])), 0.0) << static_cast<int>(p) << " vertex " << i << " at " << v;
  }
}

TEST(head_palate, rim_sits_in_the_upper_gums) {
  // Along the teeth, the palate's rim lies within 2 mm of an upper gum vertex (inside the band).
  const HeadMesh& m = head().neutral();
  const PalateShape& s = palate_shape();
  const double length = s.front_z() - s.junction_z();
  const double last_molar = (s.front_z() - upper_tooth_edge_mm(6).z) / length;
  float worst = 0.0f;
  for (double along = 0.0; along <= last_molar; along += 0.05)
    for (double across : {-1.0, 1.0}) {
      const glm::vec3 rim = head().palate_point_mm(along, across);
      float best = 1e9f;
      for (std::uint32_t i = part(Part::UpperGums).begin; i < part(Part::UpperGums).end; ++i) best = std::min(best, glm::distance(rim, m.positions_mm[i]));
      EXPECT_LT(best, 2.0f) << "along " << along << " across " << across;
      worst = std::max(worst, best);
    }
  std::printf("palate rim: at most %.2f mm from an upper gum vertex along the teeth\n", worst);
}

TEST(head_palate, roof_surface_faces_into_the_mouth_and_never_moves) {
  const TriangleSet& roof = head().roof_surface();
  ASSERT_GT(roof.triangle_count(), 1000u);
  // Facing the liner's origin (the point inside the mouth the collision sees the roof from) or a
  // point below the teeth (their occlusal faces).
  const glm::vec3 inside = head_liner_options().origin_mm, below(0.0f, -5.0f, -35.0f);
  std::size_t facing = 0;
  for (std::size_t t = 0; t < roof.triangle_count(); ++t) {
    const glm::vec3 a = roof.positions_mm[roof.indices[3 * t]], b = roof.positions_mm[roof.indices[3 * t + 1]], c = roof.positions_mm[roof.indices[3 * t + 2]];
    const glm::vec3 n = face_normal(a, b, c), centre = (a + b + c) / 3.0f;
    const bool f = glm::dot(n, inside - centre) > 0.0f || glm::dot(n, below - centre) > 0.0f;
    facing += f ? 1 : 0;
    if (!f && std::getenv("VL_ROOF_DEBUG")) { const glm::vec3 q = (a + b + c) / 3.0f; std::printf("away %zu (%.1f %.1f %.1f)\n", t, q.x, q.y, q.z); }
  }
  // (The rest are the sides of teeth facing their neighbours.)
  std::printf("roof: %zu triangles, %zu facing into the mouth\n", roof.triangle_count(), facing);
  EXPECT_GT(facing, roof.triangle_count() * 92 / 100);
  // Its points are vertices of the palate and upper teeth and gums, which no parameter moves.
  const HeadMesh moved = deformed(targets(Phoneme::AA));
  std::size_t found = 0;
  for (const glm::vec3& p : roof.positions_mm)
    for (Part part_ : {Part::Palate, Part::UpperTeeth, Part::UpperGums}) {
      bool hit = false;
      for (std::uint32_t i = part(part_).begin; i < part(part_).end && !hit; ++i) hit = moved.positions_mm[i] == p;
      if (hit) { ++found; break; }
    }
  EXPECT_EQ(found, roof.positions_mm.size());
  // The palate accessor: points down at the midline, starts behind the upper incisors.
  EXPECT_LT(head().palate_normal(0.5, 0.0).y, -0.95f);
  EXPECT_LT(head().palate_normal(0.5, 0.9).x, -0.3f);  // near the left rim (x > 0) the wall faces the midline
  const glm::vec3 front = head().palate_point_mm(0.0, 0.0);
  EXPECT_LT(front.z, head().impl().anatomy.upper_incisal_edge_mm.z);
  EXPECT_GT(front.z, head().impl().anatomy.upper_incisal_edge_mm.z - 12.0f);
}

TEST(head_palate, sets_without_velum_opening_load_and_keep_the_velum_raised) {
  nlohmann::ordered_json doc = baseline().to_json();
  doc["parameters"].erase("velum_opening");
  for (auto& [ph, entry] : doc["segments"].items()) {
    entry.erase("velum_opening");
    if (entry.contains("offglide")) entry["offglide"]["definitions"].erase("velum_opening");
  }
  const ParameterSet old = ParameterSet::from_json(doc, "old.json");
  ASSERT_FALSE(old.index_of("velum_opening").has_value());
  const Head h(old);
  for (std::uint32_t i = part(Part::Velum).begin; i < part(Part::Velum).end; ++i)
    ASSERT_EQ(h.neutral().positions_mm[i], h.impl().base.positions_mm[i]);  // velum_opening 0: raised
}

// Anticipatory nasalisation falls out of the dominance functions (Cohen & Massaro): vowels are
// weakly specified for the velum (alpha 0.5), so the velum of "bean" is already lowering during
// /iy/, well before /n/ begins, while the /b/ (strongly oral, alpha 2) keeps it raised.
TEST(head_palate, bean_lowers_the_velum_during_the_vowel_before_n) {
  const Segments segs = {{Phoneme::SIL, 0.0, 0.15}, {Phoneme::B, 0.15, 0.23}, {Phoneme::IY, 0.23, 0.43},
                         {Phoneme::N, 0.43, 0.53}, {Phoneme::SIL, 0.53, 0.70}};
  const std::vector<double> times{segs[1].centre_s(), 0.25, 0.33, 0.41, segs[3].centre_s()};
  const Tracks tr = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), segs, times);
  const std::size_t k = baseline().index_of("velum_opening").value();
  std::printf("bean velum_opening: /b/ %.2f, /iy/ 10%% %.2f, 50%% %.2f, 90%% %.2f, /n/ %.2f\n", tr.value(0, k), tr.value(1, k),
              tr.value(2, k), tr.value(3, k), tr.value(4, k));
  EXPECT_LT(tr.value(0, k), 0.15);                   // raised for /b/
  EXPECT_GT(tr.value(2, k), tr.value(1, k));         // rising through the vowel
  EXPECT_GT(tr.value(3, k), tr.value(2, k));
  EXPECT_GT(tr.value(3, k), 0.4);                    // well open before /n/ starts
  EXPECT_GT(tr.value(4, k), 0.7);                    // lowered for /n/
  // "bead" for contrast: no nasal, the velum stays raised through the vowel.
  Segments bead = segs;
  bead[3].phoneme = Phoneme::D;
  const Tracks td = make_coarticulation_model("cohen-massaro")->evaluate(baseline(), bead, times);
  EXPECT_LT(td.value(3, k), 0.15);
}

}  // namespace
}  // namespace vl::head

namespace vl::head {
namespace {

// The posterior pharyngeal wall (pharynx.hpp): the static part the raised velum closes against.

struct Tri { glm::dvec3 a, b, c; };
std::vector<Tri> triangles_of(const HeadMesh& m, Part p) {
  std::vector<Tri> out;
  for (std::uint32_t t = part_tris(p).begin; t < part_tris(p).end; ++t)
    out.push_back({glm::dvec3(m.positions_mm[m.indices[3 * t]]), glm::dvec3(m.positions_mm[m.indices[3 * t + 1]]),
                   glm::dvec3(m.positions_mm[m.indices[3 * t + 2]])});
  return out;
}
double distance_to(const glm::dvec3& p, const std::vector<Tri>& tris) {
  double best = 1e9;
  for (const Tri& t : tris) best = std::min(best, point_triangle_distance_mm(p, t.a, t.b, t.c));
  return best;
}
/// Inside a closed mesh: an odd number of crossings along a ray (Moller-Trumbore), in a
/// direction no grid line of the head is parallel to.
bool inside(const glm::dvec3& p, const std::vector<Tri>& tris) {
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.31, 0.17, 0.93));
  int crossings = 0;
  for (const Tri& t : tris) {
    const glm::dvec3 e1 = t.b - t.a, e2 = t.c - t.a, h = glm::cross(dir, e2);
    const double det = glm::dot(e1, h);
    if (std::abs(det) < 1e-12) continue;
    const glm::dvec3 s = p - t.a;
    const double u = glm::dot(s, h) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(dir, q) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    if (glm::dot(e2, q) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}
/// How far the vertices of part `p` reach into the wall (0 when none is inside it).
double penetration(const HeadMesh& m, Part p, const std::vector<Tri>& wall) {
  double worst = 0.0;
  for (std::uint32_t i = part(p).begin; i < part(p).end; ++i) {
    const glm::dvec3 q(m.positions_mm[i]);
    if (inside(q, wall)) worst = std::max(worst, distance_to(q, wall));
  }
  return worst;
}

struct Port {
  double distance_mm = 1e9;      ///< smallest velum-wall distance (velum vertices to wall triangles and back)
  glm::dvec3 at{0.0};            ///< the velum vertex nearest the wall
  double closure_width_mm = 0.0; ///< x extent of the velum vertices within 0.5 mm of the wall
};
Port port(const HeadMesh& m) {
  const std::vector<Tri> wall = triangles_of(m, Part::Pharynx), velum = triangles_of(m, Part::Velum);
  Port r;
  double x_min = 1e9, x_max = -1e9;
  for (std::uint32_t i = part(Part::Velum).begin; i < part(Part::Velum).end; ++i) {
    const glm::dvec3 q(m.positions_mm[i]);
    const double d = distance_to(q, wall);
    if (d < r.distance_mm) r = {d, q, 0.0};
    if (d <= 0.5) {
      x_min = std::min(x_min, q.x);
      x_max = std::max(x_max, q.x);
    }
  }
  for (std::uint32_t i = part(Part::Pharynx).begin; i < part(Part::Pharynx).end; ++i)
    r.distance_mm = std::min(r.distance_mm, distance_to(glm::dvec3(m.positions_mm[i]), velum));
  r.closure_width_mm = x_max > x_min ? x_max - x_min : 0.0;
  return r;
}

TEST(head_pharynx, wall_is_closed_outward_mucosa_inside_the_head_and_never_moves) {
  const HeadMesh& base = head().impl().base;
  const ClosedCheck c = check_closed(base, Part::Pharynx);
  EXPECT_TRUE(c.all_faces_added);
  EXPECT_EQ(c.boundary_halfedges, 0u);  // every edge in two triangles
  EXPECT_EQ(c.non_manifold_vertices, 0u);
  EXPECT_EQ(c.euler, 2);
  EXPECT_GT(c.volume, 0.0);  // outward normals
  ASSERT_GT(part(Part::Pharynx).size(), 500u);
  for (std::uint32_t i = part(Part::Pharynx).begin; i < part(Part::Pharynx).end; ++i) {
    EXPECT_EQ(base.materials[i], Material::Palate);  // mucosa, like the palate
    EXPECT_LT(head_sdf(glm::dvec3(base.positions_mm[i])), 0.0) << "vertex " << i;
  }
  for (const ParameterSpec& spec : baseline().parameters())
    for (double value : {spec.min, spec.max}) {
      const HeadMesh m = deformed(neutral_with(spec.name, value));
      std::size_t moved = 0;
      for (std::uint32_t i = part(Part::Pharynx).begin; i < part(Part::Pharynx).end; ++i) moved += m.positions_mm[i] == base.positions_mm[i] ? 0 : 1;
      EXPECT_EQ(moved, 0u) << spec.name << "=" << value;
    }
}

TEST(head_pharynx, nasopharyngeal_depth_is_an_adult_value_and_closure_is_at_the_palatal_plane) {
  const PalateShape& s = palate_shape();
  const glm::vec3 ppw = head().impl().pharynx_wall_mm;
  const double depth = s.junction_z() - ppw.z;
  const Port closed = port(deformed(with_velum(0.0)));
  std::printf("pharynx: PNS-PPW depth %.1f mm; raised velum nearest the wall at (%.1f %.1f %.1f), %.2f mm from the palatal plane\n",
              depth, closed.at.x, closed.at.y, closed.at.z, closed.at.y - ppw.y);
  EXPECT_GE(depth, kPharynx.expected_depth_min_mm);
  EXPECT_LE(depth, kPharynx.expected_depth_max_mm);
  EXPECT_LT(std::abs(closed.at.y - ppw.y), 5.0);  // the velar knee meets the wall at about the palatal plane
}

TEST(head_pharynx, raised_velum_closes_the_port_and_lowering_opens_it) {
  double previous = -1.0;
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const HeadMesh m = deformed(with_velum(v));
    const Port p = port(m);
    std::printf("velum_opening %.1f: port %.2f mm (velum vertex nearest the wall at %.1f %.1f %.1f), closure width %.1f mm\n", v, p.distance_mm, p.at.x, p.at.y, p.at.z, p.closure_width_mm);
    EXPECT_GE(p.distance_mm, previous - 1e-3) << v;  // opens monotonically
    previous = p.distance_mm;
    if (k == 0) {
      EXPECT_LE(p.distance_mm, 0.5);         // closed: the velum touches the wall
      EXPECT_GE(p.closure_width_mm, 6.0);    // over several mm across the midline
      const double through = penetration(m, Part::Velum, triangles_of(m, Part::Pharynx));
      std::printf("raised velum: at most %.2f mm inside the wall\n", through);
      EXPECT_LE(through, 0.5);
    }
    if (k == 10) {
      EXPECT_GE(p.distance_mm, 5.0);  // lowered: the port is open
    }
  }
}

TEST(head_pharynx, wall_is_clear_of_the_tongue_root) {
  const std::vector<Tri> wall = triangles_of(head().impl().base, Part::Pharynx);
  const HeadMesh& n = head().neutral();
  double gap = 1e9;
  for (std::uint32_t i = part(Part::Tongue).begin; i < part(Part::Tongue).end; ++i) gap = std::min(gap, distance_to(glm::dvec3(n.positions_mm[i]), wall));
  std::printf("neutral tongue: %.1f mm from the pharyngeal wall\n", gap);
  EXPECT_GT(gap, 3.0);
  EXPECT_EQ(penetration(n, Part::Tongue, wall), 0.0);
  // At every phoneme target the tongue stays out of the wall.
  for (Phoneme ph : all_phonemes()) {
    const HeadMesh m = deformed(targets(ph));
    EXPECT_EQ(penetration(m, Part::Tongue, wall), 0.0) << arpabet(ph);
  }
}

}  // namespace
}  // namespace vl::head
