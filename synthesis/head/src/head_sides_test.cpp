// Left/right asymmetry of the canonical head (seed section 5, Figure 13): parameters given per
// side, the midline compromise, per-side coarticulation, and the symmetric head unchanged.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "head_impl.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/synthesis/coarticulation.hpp"
#include "visemelab/synthesis/sides.hpp"

namespace vl::head {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}

ParameterSet sided_set(const std::vector<std::string>& names) { return with_sides(baseline(), names); }
std::vector<double> targets(const ParameterSet& set, const char* phoneme) {
  std::vector<double> v;
  for (std::size_t k = 0; k < set.parameter_count(); ++k) v.push_back(set.definition(phoneme_from_arpabet(phoneme).value(), k).target);
  return v;
}
HeadMesh deformed(const Head& head, const std::vector<double>& values) {
  HeadMesh m = head.neutral();
  head.deform(values, m);
  return m;
}

// The symmetric set takes the symmetric code path, bit for bit as before sides existed: the
// SHA-256 of positions and normals at eight targets, recorded from the head before this change
// (RelWithDebInfo; a sanitizer build's floating point may differ in the last bit, so there the
// path itself is checked).
TEST(head_sides, symmetric_set_deforms_exactly_as_before) {
  const Head head(baseline());
  EXPECT_FALSE(head.impl().any_sided);
  EXPECT_TRUE(head.impl().left_share.empty());
  std::string bytes;
  for (const char* p : {"aa", "uw", "f", "th", "iy", "b", "t", "s"}) {
    const HeadMesh m = deformed(head, targets(baseline(), p));
    bytes.append(reinterpret_cast<const char*>(m.positions_mm.data()), m.positions_mm.size() * sizeof(glm::vec3));
    bytes.append(reinterpret_cast<const char*>(m.normals.data()), m.normals.size() * sizeof(glm::vec3));
  }
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
  EXPECT_EQ(sha256_hex(bytes), "f5def0a266b7a8201361ed96ea341a5e42f124b844ab63972f68f55e9cd2242d");
#endif
  // Given per side with both sides alike, the face is the symmetric one to float rounding.
  const ParameterSet sided = sided_set({"upper_lip_raise", "lower_lip_raise", "mouth_width", "lip_rounding"});
  const Head two(sided);
  EXPECT_TRUE(two.impl().any_sided);
  const HeadMesh a = deformed(head, targets(baseline(), "uw")), b = deformed(two, targets(sided, "uw"));
  float worst = 0.0f;
  for (std::size_t i = 0; i < a.positions_mm.size(); ++i) worst = std::max(worst, glm::distance(a.positions_mm[i], b.positions_mm[i]));
  EXPECT_LT(worst, 1e-4f);
}

/// The largest change of displacement (deformed minus neutral) along a skin edge that crosses
/// the midline, and along any other skin edge; edges between the upper and the lower half of
/// the face round the mouth (the two lips, which part) and to the poles are left out.
struct Jumps {
  double across_midline_mm = 0.0, elsewhere_mm = 0.0;
};
Jumps displacement_jumps(const Head& head, const HeadMesh& m) {
  const Head::Impl& im = head.impl();
  const HeadMesh& n = head.neutral();
  const Range skin = im.part_vertices[static_cast<std::size_t>(Part::Skin)];
  Jumps j;
  for (std::size_t t = 0; t + 2 < n.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = n.indices[t + static_cast<std::size_t>(e)], b = n.indices[t + static_cast<std::size_t>((e + 1) % 3)];
      if (a < skin.begin || a >= skin.end || b < skin.begin || b >= skin.end) continue;
      if (im.info[a].column < 0 || im.info[b].column < 0) continue;
      const auto upper = [&](std::uint32_t v) { return im.info[v].phi > 0.0f && im.info[v].phi < 3.14159265f; };
      if (upper(a) != upper(b)) continue;
      const double jump = glm::distance(m.positions_mm[a] - n.positions_mm[a], m.positions_mm[b] - n.positions_mm[b]);
      const bool crosses = (n.positions_mm[a].x < 0.0f) != (n.positions_mm[b].x < 0.0f);
      double& slot = crosses ? j.across_midline_mm : j.elsewhere_mm;
      slot = std::max(slot, jump);
    }
  return j;
}

// Figure 13's talker: the left upper lip raised, the right one lowered, the lower lip the other
// way round (everything else at rest). Without the compromise the face tears at the midline;
// with it the displacement changes across the midline no more than it does elsewhere round the
// mouth.
TEST(head_sides, midline_compromise_mends_the_rip) {
  const ParameterSet sided = sided_set({"upper_lip_raise", "lower_lip_raise"});
  std::vector<double> v;
  for (const ParameterSpec& p : sided.parameters()) v.push_back(p.neutral);
  v[sided.index_of("upper_lip_raise_left").value()] = 5.0;
  v[sided.index_of("upper_lip_raise_right").value()] = -2.0;
  v[sided.index_of("lower_lip_raise_left").value()] = -2.0;
  v[sided.index_of("lower_lip_raise_right").value()] = 4.0;
  HeadOptions torn;
  torn.midline_blend_mm = 0.0;
  const Head blended(sided), rip(sided, torn);
  const Jumps with = displacement_jumps(blended, deformed(blended, v)), without = displacement_jumps(rip, deformed(rip, v));
  std::printf("largest displacement change along an edge: across the midline %.2f mm with the compromise, %.2f mm without; elsewhere %.2f / %.2f mm\n",
              with.across_midline_mm, without.across_midline_mm, with.elsewhere_mm, without.elsewhere_mm);
  // The sides differ by 7 mm (upper lip) and 6 mm (lower lip): without the compromise an edge
  // across the midline carries nearly all of it. With it, the 7 mm are spread over 16 mm (the
  // smoothstep's steepest slope, 1.5 / 16 mm, times 7 mm, times ~1.6 mm between columns: ~1 mm),
  // less than the displacement changes along edges elsewhere round the mouth.
  EXPECT_GE(without.across_midline_mm, 5.0) << "the test needs a rip to mend";
  EXPECT_LE(with.across_midline_mm, 1.5);
  EXPECT_LE(with.across_midline_mm, with.elsewhere_mm);
  // Far from the midline each side moves by its own value: the compromise leaves it alone.
  const HeadMesh a = deformed(blended, v), b = deformed(rip, v);
  const Head::Impl& im = blended.impl();
  const Range skin = im.part_vertices[static_cast<std::size_t>(Part::Skin)];
  for (std::uint32_t i = skin.begin; i < skin.end; ++i)
    if (std::abs(blended.neutral().positions_mm[i].x) >= HeadOptions{}.midline_blend_mm) {
      ASSERT_EQ(a.positions_mm[i], b.positions_mm[i]) << i;
    }
}

TEST(head_sides, one_side_only_or_both_forms_is_refused_naming_the_parameter) {
  nlohmann::ordered_json doc = sided_set({"upper_lip_raise"}).to_json();
  doc["parameters"].erase("upper_lip_raise_right");
  for (auto& [ph, defs] : doc["segments"].items()) defs.erase("upper_lip_raise_right");
  try {
    const Head h(ParameterSet::from_json(doc, "one.json"));
    ADD_FAILURE() << "accepted a left side alone";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.upper_lip_raise_left: its other side, upper_lip_raise_right, is missing"),
              std::string::npos)
        << e.what();
  }
  doc["parameters"]["upper_lip_raise_right"] = doc["parameters"]["upper_lip_raise_left"];
  doc["parameters"]["upper_lip_raise"] = doc["parameters"]["upper_lip_raise_left"];
  try {
    const Head h(ParameterSet::from_json(doc, "both.json"));
    ADD_FAILURE() << "accepted both forms";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.upper_lip_raise: given both for the two sides together and as"), std::string::npos)
        << e.what();
  }
  // A side of a parameter that has none (with_sides refuses it; a hand-written file might try):
  // the philtrum, on the midline, renamed.
  nlohmann::ordered_json jaw = baseline().to_json();
  jaw["parameters"]["philtrum_indent_left"] = jaw["parameters"]["philtrum_indent"];
  jaw["parameters"].erase("philtrum_indent");
  for (auto& [ph, defs] : jaw["segments"].items()) {
    if (defs.contains("philtrum_indent")) defs["philtrum_indent_left"] = defs["philtrum_indent"];
    defs.erase("philtrum_indent");
  }
  try {
    const Head h(ParameterSet::from_json(jaw, "philtrum.json"));
    ADD_FAILURE() << "accepted a philtrum per side";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameters.philtrum_indent_left: the head has no such parameter"), std::string::npos) << e.what();
  }
  HeadOptions bad;
  bad.midline_blend_mm = -1.0;
  try {
    const Head h(baseline(), bad);
    ADD_FAILURE();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "midline_blend_mm");
  }
}

/// Vertical lip opening (mm) at the contact loop column nearest x = `x_mm`.
double opening_at(const Head& head, const HeadMesh& m, float x_mm) {
  const Head::Impl& im = head.impl();
  const HeadMesh& n = head.neutral();
  double best_up = 1e9, best_lo = 1e9, up_y = 0.0, lo_y = 0.0;
  for (int c = 0; c < im.skin.columns; ++c) {
    const std::uint32_t v = im.skin.ring_vertex(im.skin.contact_ring, c);
    const double d = std::abs(n.positions_mm[v].x - x_mm);
    const bool upper = im.info[v].phi > 0.0f && im.info[v].phi < 3.14159265f;
    if (upper && d < best_up) best_up = d, up_y = m.positions_mm[v].y;
    if (!upper && d < best_lo) best_lo = d, lo_y = m.positions_mm[v].y;
  }
  return up_y - lo_y;
}

// Per-side coarticulation: the right side's /aa/ opens wider (its lower lip lowered more) and is
// more dominant (the seed's larger dominance for the more dominant side), so in "bob" it reaches
// its opening earlier than the left and holds it against the /b/s longer.
TEST(head_sides, more_dominant_side_opens_earlier_and_wider) {
  nlohmann::ordered_json doc = sided_set({"lower_lip_raise", "upper_lip_raise"}).to_json();
  for (const char* side : {"lower_lip_raise_right", "upper_lip_raise_right"}) {
    nlohmann::ordered_json& d = doc["segments"]["aa"][side];
    d["alpha"] = 6.0 * d["alpha"].get<double>();
  }
  nlohmann::ordered_json& lo = doc["segments"]["aa"]["lower_lip_raise_right"];
  lo["target"] = lo["target"].get<double>() - 2.0;
  const ParameterSet set = ParameterSet::from_json(doc, "asymmetric /aa/");
  const Head head(set);
  const Segments segs = {{Phoneme::SIL, 0.0, 0.2}, {phoneme_from_arpabet("b").value(), 0.2, 0.28},
                         {phoneme_from_arpabet("aa").value(), 0.28, 0.52}, {phoneme_from_arpabet("b").value(), 0.52, 0.6},
                         {Phoneme::SIL, 0.6, 0.8}};
  const std::vector<double> times = frame_times(0.8, 200);
  const Tracks tracks = make_coarticulation_model("cohen-massaro")->evaluate(set, segs, times);
  std::vector<double> left, right;
  HeadMesh m = head.neutral();
  std::vector<double> frame(tracks.columns());
  for (std::size_t f = 0; f < times.size(); ++f) {
    for (std::size_t c = 0; c < frame.size(); ++c) frame[c] = tracks.value(f, c);
    head.deform(frame, m);
    left.push_back(opening_at(head, m, 12.0f));    // the head's left: x > 0
    right.push_back(opening_at(head, m, -12.0f));
  }
  const double max_l = *std::max_element(left.begin(), left.end()), max_r = *std::max_element(right.begin(), right.end());
  // When each side first reaches 80 % of the left side's widest opening.
  const auto reach = [&](const std::vector<double>& o) {
    for (std::size_t f = 0; f < o.size(); ++f)
      if (o[f] >= 0.8 * max_l) return times[f];
    return 1e9;
  };
  std::printf("widest opening: left %.2f mm, right %.2f mm; 80 %% of the left's reached at %.3f s (left), %.3f s (right)\n", max_l, max_r,
              reach(left), reach(right));
  EXPECT_GT(max_r, max_l + 1.0);
  EXPECT_LT(reach(right), reach(left) - 0.005);
}

}  // namespace
}  // namespace vl::head
