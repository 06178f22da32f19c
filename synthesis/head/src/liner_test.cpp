// The liner (seed section 4.3) against the brute-force reference on a synthetic roof: corrected
// points within 0.1 mm of the surface, untouched points bit-identical, the voxel screen changing
// nothing, option validation, and results that do not depend on the liner's resolution.
#include "visemelab/head/liner.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "roof_testing.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/random.hpp"
#include "visemelab/test/error_of.hpp"

namespace vl::head {
namespace {

const TriangleSet& roof() { return testing::shared_roof(); }
const Liner& liner(bool screen = true) { return testing::shared_liner(screen); }

bool same_bits(const glm::vec3& a, const glm::vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct PassResult {
  std::size_t moved = 0, checked = 0;
  double worst_beyond_mm = 0.0;  // largest depth beyond the roof of a corrected point
};

/// Corrects `points` with and without the screen and checks (a) every moved point within 0.1 mm
/// beyond the roof, (b) every other point bit-identical, (c) screen on == screen off, bit for bit.
PassResult check_pass(const std::vector<glm::vec3>& points) {
  std::vector<glm::vec3> on = points, off = points;
  PassResult res;
  res.moved = liner(true).correct(on);
  EXPECT_EQ(liner(false).correct(off), res.moved);
  std::vector<glm::vec3> again = on;  // corrected points are on the liner, not beyond it
  EXPECT_EQ(liner(true).correct(again), 0u);
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_TRUE(same_bits(on[k], off[k])) << "point " << k;
    if (same_bits(on[k], points[k])) continue;
    const double sd = testing::signed_distance_mm(roof(), on[k]);
    res.worst_beyond_mm = std::max(res.worst_beyond_mm, -sd);
    EXPECT_GE(sd, -0.1) << "point " << k << " corrected to (" << on[k].x << ", " << on[k].y << ", " << on[k].z << ")";
    ++res.checked;
  }
  return res;
}

TEST(LinerOptions, ValidateNamesTheField) {
  auto refused = [](auto change) {
    LinerOptions o;
    change(o);
    return test::option_error([&] { o.validate(); });
  };
  EXPECT_EQ(refused([](LinerOptions&) {}), "(accepted)");
  EXPECT_EQ(refused([](LinerOptions& o) { o.longitude_steps = 0; }), "longitude_steps: must be 1 to 4096, got 0");
  EXPECT_EQ(refused([](LinerOptions& o) { o.latitude_steps = 5000; }), "latitude_steps: must be 1 to 4096, got 5000");
  EXPECT_EQ(refused([](LinerOptions& o) { o.lon_min_deg = -200; }), "lon_min_deg: must be within -180 to 180 degrees, got -200");
  EXPECT_EQ(refused([](LinerOptions& o) { o.lat_max_deg = 95; }), "lat_max_deg: must be within -90 to 90 degrees, got 95");
  EXPECT_EQ(refused([](LinerOptions& o) { o.lat_min_deg = 90; }), "lat_max_deg: must be greater than lat_min_deg (90), got 90");
  EXPECT_EQ(refused([](LinerOptions& o) { o.lon_max_deg = -160; }), "lon_max_deg: must be greater than lon_min_deg (-150), got -160");
  EXPECT_EQ(refused([](LinerOptions& o) { o.voxels_per_axis = 0; }), "voxels_per_axis: must be 1 to 256, got 0");
  EXPECT_EQ(refused([](LinerOptions& o) { o.origin_mm.y = std::numeric_limits<float>::quiet_NaN(); }), "origin_mm: must be finite");
  // The constructor validates before any ray is cast.
  LinerOptions bad;
  bad.latitude_steps = -1;
  EXPECT_EQ(test::option_error([&] { Liner(roof(), bad); }), "latitude_steps: must be 1 to 4096, got -1");
}

TEST(Liner, BadRoofIsAnInputErrorNamingTheIndex) {
  TriangleSet t;
  t.positions_mm = {{0, 20, -30}, {1, 20, -30}, {0, 20, -31}};
  t.indices = {0, 1, 3};
  EXPECT_EQ(test::error_of([&] { Liner(t, LinerOptions{}); }), "roof: index 2 is 3, but there are only 3 positions");
  t.indices = {0, 1};
  EXPECT_EQ(test::error_of([&] { Liner(t, LinerOptions{}); }), "roof: index count 2 is not a multiple of 3");
}

TEST(Liner, RaysStopAtTheFirstHitOnTheRoof) {
  const LinerOptions& o = liner().options();
  const LinerStats& s = liner().stats();
  EXPECT_EQ(s.rays, static_cast<std::size_t>((o.longitude_steps + 1) * (o.latitude_steps + 1)));
  // The roof is open at the back and below the teeth: some rays miss, most of the front hits.
  EXPECT_GT(s.rays_hit, s.rays / 2);
  EXPECT_LT(s.rays_hit, s.rays);
  // Every cell lists the triangles its rays can meet: at least one per ray that hit.
  EXPECT_GT(s.candidates, s.rays_hit / 2);
  // Every 97th ray against the brute-force cast through all triangles.
  const glm::dvec3 origin(o.origin_mm);
  int compared = 0;
  for (int i = 0; i <= o.longitude_steps; i += 7)
    for (int j = 0; j <= o.latitude_steps; j += 13) {
      const auto ref = testing::first_hit_mm(roof(), origin, liner().ray_direction(i, j));
      const auto hit = liner().ray_hit_mm(i, j);
      ASSERT_EQ(ref.has_value(), hit.has_value()) << "ray " << i << ", " << j;
      if (!ref) continue;
      EXPECT_NEAR(glm::length(glm::dvec3(*hit) - origin), *ref, 1e-4) << "ray " << i << ", " << j;
      ++compared;
    }
  EXPECT_GT(compared, 500);
}

// (e) A point far beyond the vault straight above O moves exactly onto the vault's midline
// (y = 20 there), along the ray; one along a liner ray lands on that ray's hit.
TEST(Liner, PointBeyondTheRoofMovesOntoItAlongTheRay) {
  const glm::vec3 o = liner().options().origin_mm;
  std::vector<glm::vec3> p = {o + glm::vec3(0.0f, 25.0f, 0.0f)};
  ASSERT_EQ(liner().correct(p), 1u);
  EXPECT_NEAR(p[0].x, 0.0, 1e-4);
  EXPECT_NEAR(p[0].y, 20.0, 1e-3);
  EXPECT_NEAR(p[0].z, -35.0, 1e-4);

  const int i = 400, j = 100;  // longitude 50, latitude 10 degrees: the left premolars
  const auto hit = liner().ray_hit_mm(i, j);
  ASSERT_TRUE(hit.has_value());
  const glm::dvec3 d = liner().ray_direction(i, j);
  const auto ref = testing::first_hit_mm(roof(), glm::dvec3(o), d);
  ASSERT_TRUE(ref.has_value());
  const glm::vec3 beyond = glm::vec3(glm::dvec3(o) + d * (*ref + 4.0));
  p = {beyond};
  ASSERT_EQ(liner().correct(p), 1u);
  const glm::dvec3 expected = glm::dvec3(o) + d * *ref;
  EXPECT_NEAR(glm::length(glm::dvec3(p[0]) - expected), 0.0, 2e-5);
  // On the line O -> original point.
  const glm::dvec3 moved = glm::dvec3(p[0]) - glm::dvec3(o), orig = glm::dvec3(beyond) - glm::dvec3(o);
  EXPECT_LT(glm::length(glm::cross(moved, orig)) / (glm::length(moved) * glm::length(orig)), 1e-6);
  EXPECT_NEAR(testing::signed_distance_mm(roof(), p[0]), 0.0, 1e-4);
  // A point just inside along the same ray is not beyond: untouched.
  p = {glm::vec3(glm::dvec3(o) + d * (*ref - 0.01))};
  const glm::vec3 before = p[0];
  EXPECT_EQ(liner().correct(p), 0u);
  EXPECT_TRUE(same_bits(p[0], before));
}

// (a)-(c) over 20,000 random points in and around the mouth.
TEST(Liner, RandomPointsCorrectedOntoTheRoofOthersUntouched) {
  SeededRandom rng(20021);
  std::vector<glm::vec3> points;
  for (int k = 0; k < 20000; ++k)
    points.emplace_back(rng.uniform(-30, 30), rng.uniform(-6, 30), rng.uniform(-64, -2));
  const PassResult r = check_pass(points);
  std::printf("random points: %zu of %zu moved, worst depth beyond the roof after correction %.4f mm\n", r.moved,
              points.size(), r.worst_beyond_mm);
  EXPECT_GT(r.moved, 2000u);
  EXPECT_EQ(r.checked, r.moved);
  // Every point the liner did not move is not beyond the roof in a direction the liner covers.
  std::vector<glm::vec3> after = points;
  liner().correct(after);
  std::size_t beyond_not_moved = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (same_bits(after[k], points[k]) && liner().radius_mm(points[k]) &&
        testing::signed_distance_mm(roof(), points[k]) < -0.1 &&
        glm::length(points[k] - liner().options().origin_mm) < *liner().radius_mm(points[k]))
      ++beyond_not_moved;  // nearer O than the liner yet beyond the roof: a fold the rays do not see
  std::printf("beyond the roof by > 0.1 mm yet nearer O than the liner: %zu\n", beyond_not_moved);
  EXPECT_EQ(beyond_not_moved, 0u);
  // Points the liner moved though they were not beyond the roof: none (the last step is exact),
  // or at most by float rounding.
  std::size_t front_moved = 0;
  double front_move_mm = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!same_bits(after[k], points[k]) && testing::signed_distance_mm(roof(), points[k]) >= 0.0) {
      ++front_moved;
      front_move_mm = std::max(front_move_mm, static_cast<double>(glm::length(after[k] - points[k])));
    }
  std::printf("moved though not beyond the roof: %zu, by at most %.4f mm\n", front_moved, front_move_mm);
  EXPECT_LE(front_move_mm, 0.1);
}

// (a)-(c) over tongue-like clouds moved rigidly at random so that many points collide.
TEST(Liner, RigidlyMovedTongueCloudsCorrectedOntoTheRoof) {
  const std::vector<glm::vec3> tongue = testing::tongue_cloud(30, 30);
  SeededRandom rng(4303);
  std::size_t moved = 0, total = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 16; ++trial) {
    const glm::vec3 angles(rng.uniform(-20, 20), rng.uniform(-15, 15), rng.uniform(-10, 10));
    const glm::vec3 shift(rng.uniform(-5, 5), rng.uniform(4, 14), rng.uniform(-4, 8));
    const PassResult r = check_pass(testing::transformed(tongue, {0.0f, -4.0f, -36.0f}, angles, shift));
    moved += r.moved;
    total += tongue.size();
    worst = std::max(worst, r.worst_beyond_mm);
  }
  std::printf("tongue clouds: %zu of %zu moved, worst depth beyond the roof after correction %.4f mm\n", moved, total, worst);
  EXPECT_GT(moved, total / 10);
}

// The last step is exact (the roof triangles under the cell), so the roof's distance along any
// direction equals the brute-force first hit and corrections do not depend on the steps: a
// 5 degree liner moves the same points to the same bits as the default 0.5 degree one.
TEST(Liner, ResultsDoNotDependOnTheSteps) {
  LinerOptions o;
  o.longitude_steps = static_cast<int>((o.lon_max_deg - o.lon_min_deg) / 5.0);
  o.latitude_steps = static_cast<int>((o.lat_max_deg - o.lat_min_deg) / 5.0);
  const Liner coarse(roof(), o);
  for (const Liner* l : {&liner(), &coarse}) {
    const testing::LinerDeviation dev = testing::liner_deviation(*l, roof(), 6000);
    std::printf("%d x %d cells: roof distance vs brute force over %d directions: at most %.2g mm beyond, %.2g mm nearer O; %d over an edge\n",
                l->options().longitude_steps, l->options().latitude_steps, dev.compared, dev.beyond_mm, dev.nearer_mm, dev.over_edge);
    EXPECT_GT(dev.compared, 3000);
    // The query point is a float (liner_deviation asks at 10 mm along the direction): its
    // direction differs from the exact one by a float step, ~1e-5 mm at the roof.
    EXPECT_LE(dev.beyond_mm, 1e-4);
    EXPECT_LE(dev.nearer_mm, 1e-4);
    EXPECT_EQ(dev.over_edge, 0);
  }
  SeededRandom rng(55);
  std::vector<glm::vec3> points;
  for (int k = 0; k < 20000; ++k) points.emplace_back(rng.uniform(-30, 30), rng.uniform(-6, 30), rng.uniform(-64, -2));
  std::vector<glm::vec3> fine = points, rough = points;
  const std::size_t moved = liner().correct(fine);
  EXPECT_EQ(coarse.correct(rough), moved);
  EXPECT_GT(moved, 2000u);
  for (std::size_t k = 0; k < points.size(); ++k) ASSERT_TRUE(same_bits(fine[k], rough[k])) << "point " << k;
}

// A roof with a jump: a front plate at y = 15 and, behind the line straight above O, a back
// plate at y = 20 (no riser between them). A flat liner cell across the line would bridge 5 mm
// of air and put corrections there; the exact last step puts every corrected point on a plate,
// and leaves the points under the back plate behind the front plate's edge (open space) alone.
// The step runs straight above O, through the pole where two rays of each top triangle meet.
TEST(Liner, JumpsBetweenSurfacesAreNotBridged) {
  const glm::vec3 o(0.0f, 5.0f, -35.0f);
  TriangleSet step;
  auto plate = [&](float y, float z0, float z1) {
    const auto base = static_cast<std::uint32_t>(step.positions_mm.size());
    step.positions_mm.insert(step.positions_mm.end(), {{-40, y, z0}, {40, y, z0}, {40, y, z1}, {-40, y, z1}});
    step.indices.insert(step.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});  // facing down
  };
  plate(15.0f, -35.0f, 10.0f);
  plate(20.0f, -80.0f, -34.0f);
  SeededRandom rng(35);
  std::vector<glm::vec3> points;
  for (int k = 0; k < 4000; ++k) points.emplace_back(rng.uniform(-5, 5), rng.uniform(12, 22), rng.uniform(-38, -32));
  LinerOptions opt;
  opt.origin_mm = o;
  const Liner l(step, opt);
  std::vector<glm::vec3> q = points;
  const std::size_t moved = l.correct(q);
  double worst = 0.0;
  std::size_t open_space = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (!same_bits(q[k], points[k])) {
      // On one of the plates.
      worst = std::max(worst, static_cast<double>(std::min(std::abs(q[k].y - 15.0f), std::abs(q[k].y - 20.0f))));
    } else if (points[k].y > 15.0f && points[k].y < 20.0f && points[k].z < -35.0f) {
      ++open_space;
    }
  }
  std::printf("step roof: %zu moved, worst distance from a plate %.2g mm; %zu left in the open space under the back plate\n",
              moved, worst, open_space);
  EXPECT_GT(moved, 500u);
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(open_space, 100u);
}

// The screen's classes hold for points anywhere in their voxels, tested without the screen.
TEST(Liner, VoxelClassesAgreeWithTheLiner) {
  const LinerStats& s = liner().stats();
  EXPECT_EQ(s.voxels_inside + s.voxels_borderline + s.voxels_outside, 32u * 32u * 32u);
  EXPECT_GT(s.voxels_inside, 1000u);
  EXPECT_GT(s.voxels_outside, 1000u);
  EXPECT_GT(s.voxels_borderline, 100u);
  std::printf("voxels: %zu inside, %zu borderline, %zu outside\n", s.voxels_inside, s.voxels_borderline, s.voxels_outside);
  SeededRandom rng(5);
  int inside = 0, outside = 0;
  for (int k = 0; k < 40000; ++k) {
    const glm::vec3 p(rng.uniform(-32, 32), rng.uniform(-8, 32), rng.uniform(-66, 0));
    const Liner::VoxelClass c = liner().voxel_class(p);
    if (c == Liner::VoxelClass::Borderline) continue;
    std::vector<glm::vec3> q = {p};
    const std::size_t moved = liner(false).correct(q);
    // Outside: beyond the roof wherever its line to O meets it (a line that meets none, through
    // a gap, moves nothing).
    const glm::dvec3 origin(liner().options().origin_mm);
    const bool meets = testing::first_hit_mm(roof(), origin, glm::normalize(glm::dvec3(p) - origin)).has_value();
    EXPECT_EQ(moved, c == Liner::VoxelClass::Outside && meets ? 1u : 0u) << p.x << ", " << p.y << ", " << p.z;
    (c == Liner::VoxelClass::Inside ? inside : outside)++;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

}  // namespace
}  // namespace vl::head
