// A head built with a reshaped talker's shape speaks with the canonical mechanisms: the same
// checks as the canonical head's own tests (testing/head_checks.hpp, roof_testing.hpp) on the
// talkers reshaped from the two test targets (gentle and differently proportioned): the lips close for /p b m/ without
// passing through each other, the teeth never poke through the lips at any phoneme target, the
// incisors open for /aa/ as the canonical head's scaled to the talker, and the tongue stays on
// the talker's roof over random articulations. VertexSubset agrees with deform().
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "head_checks.hpp"
#include "reshape_testing.hpp"
#include "roof_testing.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/reshape/reshape.hpp"
#include "visemelab/reshape/talker_file.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::reshape {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const head::Head& canonical() {
  static const head::Head h(baseline());
  return h;
}
struct Talker {
  double size_ratio = 1.0;
  std::unique_ptr<head::Head> head;
};
/// The talkers reshaped to the two test targets (reshape_testing.hpp: 0 the gentle, asymmetric
/// one in a new pose, 1 the differently proportioned one; at the canonical resolution: the
/// mechanisms do not depend on the target's), each through a talker file.
const Talker& talker(int which) {
  static std::unique_ptr<Talker> made[2];
  if (!made[which]) {
    const testing::Target target = testing::deformed_target(
        canonical(), which == 0 ? testing::gentle_deformation() : testing::proportioned_deformation(), 0);
    const ReshapeResult r = reshape(canonical(), target.mesh, target.landmarks, {"target.obj", "target.json"});
    test::TempDir dir("talker-head");
    write_talker(dir / "talker.json", talker_from(r, canonical(), {}, target.mesh.triangle_count()));
    head::HeadOptions options;
    options.shape = load_head_shape(dir / "talker.json");
    made[which] = std::make_unique<Talker>();
    made[which]->size_ratio = r.size_ratio;
    made[which]->head = std::make_unique<head::Head>(baseline(), options);
  }
  return *made[which];
}
std::vector<double> targets(Phoneme p) {
  std::vector<double> v;
  for (std::size_t k = 0; k < baseline().parameter_count(); ++k) v.push_back(baseline().definition(p, k).target);
  return v;
}
head::HeadMesh deformed(const head::Head& h, const std::vector<double>& values) {
  head::HeadMesh m = h.neutral();
  h.deform(values, m);
  return m;
}

TEST(TalkerHead, RestsInItsShapeWithItsLandmarks) {
  for (int which : {0, 1}) {
    SCOPED_TRACE(which ? "proportioned" : "gentle");
    const head::Head& h = *talker(which).head;
    ASSERT_TRUE(h.shape());
    EXPECT_EQ(h.rest().positions_mm, h.shape()->positions_mm);
    // Every parameter at 0 gives the rest shape; the landmark functions are the talker's.
    head::HeadMesh m = h.neutral();
    h.deform(std::vector<double>(baseline().parameter_count(), 0.0), m);
    float worst = 0.0f;
    for (std::size_t i = 0; i < m.positions_mm.size(); ++i) worst = std::max(worst, glm::distance(m.positions_mm[i], h.rest().positions_mm[i]));
    EXPECT_LT(worst, 0.05f) << "only the lip contact may move a vertex at rest";
    const auto& lm = h.landmarks();
    const auto nose = std::find_if(lm.begin(), lm.end(), [](const head::HeadLandmark& l) { return l.name == "nose_tip"; });
    EXPECT_LT(glm::distance(h.nose_tip_mm(), nose->on(h.neutral().positions_mm)), 1e-4f);
    EXPECT_GT(glm::distance(h.nose_tip_mm(), canonical().nose_tip_mm()), which ? 3.0f : 1.0f);
  }
}

TEST(TalkerHead, BilabialsCloseWithoutPassingThrough) {
  for (int which : {0, 1}) {
    SCOPED_TRACE(which ? "proportioned" : "gentle");
    const head::Head& h = *talker(which).head;
    // At rest the lips touch or part by at most 3 mm, as the canonical head's (head_test).
    const float rest_gap = head::testing::max_midline_gap_mm(h, h.neutral());
    std::printf("talker neutral: max midline gap %.3f mm\n", rest_gap);
    EXPECT_LE(rest_gap, 3.0f);
    EXPECT_LE(head::testing::lip_overlap(h, h.neutral()).worst_mm, 0.5f);
    for (Phoneme ph : {Phoneme::P, Phoneme::B, Phoneme::M}) {
      const head::HeadMesh m = deformed(h, targets(ph));
      const float slice = head::testing::worst_closure_slice_mm(h, m);
      const head::testing::LipOverlap o = head::testing::lip_overlap(h, m);
      std::printf("talker /%s/: worst closure slice %.3f mm, overlap %.3f mm\n", std::string(arpabet(ph)).c_str(), slice, o.worst_mm);
      EXPECT_LE(slice, 0.5f) << arpabet(ph);
      EXPECT_LE(o.worst_mm, 0.5f) << arpabet(ph);
    }
  }
}

TEST(TalkerHead, TeethStayInsideTheLipsAndTheIncisorsOpenAsTheCanonicalScaled) {
  for (int which : {0, 1}) {
    SCOPED_TRACE(which ? "proportioned" : "gentle");
    const head::Head& h = *talker(which).head;
    for (std::size_t k = 0; k < kPhonemeCount; ++k) {
      std::string where;
      EXPECT_EQ(head::testing::teeth_inside_skin(h, deformed(h, targets(static_cast<Phoneme>(k))), &where), 0u)
          << arpabet(static_cast<Phoneme>(k)) << " first at " << where;
    }
    const float talker_gap = head::testing::incisor_gap(h, deformed(h, targets(Phoneme::AA)));
    const float canonical_gap = head::testing::incisor_gap(canonical(), deformed(canonical(), targets(Phoneme::AA)));
    std::printf("/aa/ incisor gap: talker %.3f mm, canonical %.3f mm x size ratio %.4f = %.3f mm\n", talker_gap, canonical_gap,
                talker(which).size_ratio, canonical_gap * talker(which).size_ratio);
    EXPECT_NEAR(talker_gap, canonical_gap * talker(which).size_ratio, 0.01);
  }
}

// The canonical tongue collision (seed section 4.3) moves a vertex onto the roof; on the talker
// that vertex must lie on the talker's roof, and no tongue vertex inside its palate, gums or teeth.
TEST(TalkerHead, TheTongueStaysOnTheTalkersRoof) {
  for (int which : {0, 1}) {
    SCOPED_TRACE(which ? "proportioned" : "gentle");
    const head::Head& h = *talker(which).head;
    const head::TriangleSet& roof = h.roof_surface();
    std::vector<std::uint32_t> tongue;
    const std::vector<head::Region> region = h.vertex_regions();
    for (std::uint32_t i = 0; i < region.size(); ++i)
      if (region[i] == head::Region::Tongue) tongue.push_back(i);
    std::mt19937_64 rng(2026);
    double worst_off_roof = 0.0, worst_depth = 0.0;
    std::size_t corrected = 0, judged = 0;
    for (int k = 0; k < 150; ++k) {
      std::vector<double> v;
      for (const ParameterSpec& p : baseline().parameters()) v.push_back(std::uniform_real_distribution<double>(p.min, p.max)(rng));
      const std::vector<glm::vec3> before = head::testing::tongue_before_collision(canonical(), v);
      const head::HeadMesh c = deformed(canonical(), v), m = deformed(h, v);
      std::size_t taken = 0;
      for (std::size_t n = 0; n < tongue.size(); ++n) {
        const glm::vec3 p = m.positions_mm[tongue[n]];
        if (n % 11 == 0) {
          worst_depth = std::max(worst_depth, head::testing::depth_inside_upper_parts_mm(h, p));
          ++judged;
        }
        if (c.positions_mm[tongue[n]] == before[n] || taken >= 6) continue;
        ++taken;
        ++corrected;
        worst_off_roof = std::max(worst_off_roof, std::abs(head::testing::signed_distance_mm(roof, p)));
      }
    }
    std::printf("talker tongue over 150 random shapes: %zu corrected vertices judged, worst %.4f mm off the talker's roof; %zu vertices "
                "judged, deepest %.4f mm inside its palate, gums or teeth\n",
                corrected, worst_off_roof, judged, worst_depth);
    EXPECT_GT(corrected, 200u);
    EXPECT_LE(worst_off_roof, 0.1);
    EXPECT_LE(worst_depth, 0.1);
  }
}

TEST(TalkerHead, SubsetEqualsFullDeform) {
  const head::Head& h = *talker(1).head;
  std::vector<std::uint32_t> chosen;
  for (std::uint32_t i = 0; i < h.rest().positions_mm.size(); i += 97) chosen.push_back(i);
  const head::VertexSubset subset(h, chosen);
  for (Phoneme ph : {Phoneme::B, Phoneme::AA, Phoneme::UW, Phoneme::T}) {
    const head::HeadMesh m = deformed(h, targets(ph));
    head::SubsetMesh s;
    subset.deform(targets(ph), s);
    for (std::size_t k = 0; k < chosen.size(); ++k) ASSERT_EQ(s.positions_mm[k], m.positions_mm[chosen[k]]) << arpabet(ph) << " " << chosen[k];
  }
}

TEST(TalkerHead, AShapeForAnotherHeadIsRefused) {
  auto shape = std::make_shared<head::HeadShape>(*talker(1).head->shape());
  shape->source = "old.json";
  shape->topology_sha256 = std::string(64, '0');
  head::HeadOptions options;
  options.shape = shape;
  try {
    const head::Head h(baseline(), options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("another canonical head"), std::string::npos) << e.what();
  }
  shape->positions_mm.pop_back();
  try {
    const head::Head h(baseline(), options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex positions"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vl::reshape
