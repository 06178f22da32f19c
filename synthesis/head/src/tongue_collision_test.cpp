// The tongue against the real roof of the mouth (palate, upper gums and teeth), judged by the
// brute-force references (testing/roof_testing.hpp): over 10,000 random parameter vectors (every
// parameter of the baseline set drawn over its range, the jaw included), corrected vertices lie
// on the roof within 0.1 mm, no vertex is left inside the palate, gums or teeth, vertices the
// pass leaves alone are bit-identical to the deformation without it, and the voxel screen
// changes nothing.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "head_impl.hpp"
#include "roof_testing.hpp"

namespace vl::head {
namespace {

const ParameterSet& baseline() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  return set;
}
const Head& head() {
  static const Head h(baseline());
  return h;
}
Range tongue() { return head().impl().part_vertices[static_cast<std::size_t>(Part::Tongue)]; }

std::vector<glm::vec3> uncorrected_tongue(const std::vector<double>& values) {
  return testing::tongue_before_collision(head(), values);
}

std::vector<double> random_values(std::mt19937_64& rng) {
  std::vector<double> v;
  for (const ParameterSpec& p : baseline().parameters()) v.push_back(std::uniform_real_distribution<double>(p.min, p.max)(rng));
  return v;
}

bool same_bits(const glm::vec3& a, const glm::vec3& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(HeadTongueCollision, DeformCorrectsTheTongueAndNothingElse) {
  std::vector<double> v = head().impl().neutral_values;
  v[baseline().index_of("tongue_tip_height").value()] = 18.0;   // the bundled range's ends
  v[baseline().index_of("tongue_body_height").value()] = 16.0;
  HeadMesh m = head().neutral();
  head().deform(v, m);
  const std::vector<glm::vec3> before = uncorrected_tongue(v);
  int moved = 0;
  for (std::uint32_t i = tongue().begin; i < tongue().end; ++i) moved += !same_bits(m.positions_mm[i], before[i - tongue().begin]);
  EXPECT_GT(moved, 50) << "a tongue raised to its limits is pressed against the roof";
  // What deform() returns equals the pass applied to the uncorrected vertices.
  std::vector<glm::vec3> again = before;
  correct_mirrored(*head().impl().liner, again);
  for (std::uint32_t i = tongue().begin; i < tongue().end; ++i) ASSERT_TRUE(same_bits(m.positions_mm[i], again[i - tongue().begin])) << i;
}

TEST(HeadTongueCollision, CorrectedVerticesLieOnTheRoofOverTenThousandRandomShapes) {
  const TriangleSet& roof = head().roof_surface();
  const Liner& liner = *head().impl().liner;
  const glm::dvec3 origin(liner.options().origin_mm);
  std::mt19937_64 rng(2026);
  double worst_beyond_mm = 0.0, worst_unmoved_beyond_mm = 0.0, worst_depth_mm = 0.0;
  std::size_t moved_total = 0, checked = 0, unmoved_checked = 0, vectors_with_contact = 0;
  for (int k = 0; k < 10000; ++k) {
    const std::vector<double> v = random_values(rng);
    const std::vector<glm::vec3> before = uncorrected_tongue(v);
    std::vector<glm::vec3> after = before;
    const std::size_t moved = correct_mirrored(liner, after);
    moved_total += moved;
    vectors_with_contact += moved > 0;
    // The brute force costs ~3,000 triangle tests a point: judge a sample of each vector's moved
    // vertices, and of its unmoved ones that are close to the roof (within 2 mm of it along
    // their line to O).
    std::vector<std::size_t> moved_idx, near_idx;
    for (std::size_t i = 0; i < after.size(); ++i) {
      if (!same_bits(after[i], before[i])) {
        moved_idx.push_back(i);
      } else {
        glm::vec3 mirrored = after[i];
        mirrored.x = std::abs(mirrored.x);
        const auto r = liner.radius_mm(mirrored);
        if (r && glm::distance(glm::dvec3(mirrored), origin) > *r - 2.0) near_idx.push_back(i);
      }
    }
    std::shuffle(moved_idx.begin(), moved_idx.end(), rng);
    std::shuffle(near_idx.begin(), near_idx.end(), rng);
    for (std::size_t n = 0; n < std::min<std::size_t>(moved_idx.size(), 6); ++n, ++checked) {
      const glm::vec3 p = after[moved_idx[n]];
      worst_beyond_mm = std::max(worst_beyond_mm, -testing::signed_distance_mm(roof, p));
      worst_depth_mm = std::max(worst_depth_mm, testing::depth_inside_upper_parts_mm(head(), p));
    }
    for (std::size_t n = 0; n < std::min<std::size_t>(near_idx.size(), 3); ++n, ++unmoved_checked) {
      const glm::vec3 p = after[near_idx[n]];
      const double b = -testing::signed_distance_mm(roof, p);
      worst_unmoved_beyond_mm = std::max(worst_unmoved_beyond_mm, b);
      worst_depth_mm = std::max(worst_depth_mm, testing::depth_inside_upper_parts_mm(head(), p));
    }
  }
  std::printf("10000 random shapes: %zu with contact, %zu vertices moved; brute force on %zu moved: worst %.4f mm "
              "beyond the roof; on %zu unmoved within 2 mm of it: worst %.4f mm beyond; deepest inside the palate, gums "
              "or teeth: %.4f mm\n",
              vectors_with_contact, moved_total, checked, worst_beyond_mm, unmoved_checked, worst_unmoved_beyond_mm,
              worst_depth_mm);
  EXPECT_GT(vectors_with_contact, 1500u) << "the random shapes must test the collision";
  EXPECT_LE(worst_beyond_mm, 0.1);
  EXPECT_LE(worst_unmoved_beyond_mm, 0.1) << "a vertex beyond the roof was left there";
  EXPECT_LE(worst_depth_mm, 0.1) << "a vertex was left inside the palate, gums or teeth";
}

TEST(HeadTongueCollision, TheVoxelScreenChangesNoResult) {
  LinerOptions o = head_liner_options();
  o.voxel_screen = false;
  const Liner unscreened(head().roof_surface(), o);
  const Liner& screened = *head().impl().liner;
  std::mt19937_64 rng(7);
  std::size_t moved = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::vector<double> v = random_values(rng);
    std::vector<glm::vec3> a = uncorrected_tongue(v), b = a;
    moved += correct_mirrored(screened, a);
    correct_mirrored(unscreened, b);
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(same_bits(a[i], b[i])) << "shape " << k << " vertex " << i;
  }
  EXPECT_GT(moved, 1000u);
}

}  // namespace
}  // namespace vl::head

