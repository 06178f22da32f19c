// The reshape against targets with known answers (reshape_testing.hpp), written to mesh files
// with OpenMesh and read back as a user's would be:
//  (a) the canonical head's outer surface under a gentle smooth deformation in a new pose;
//  (b) a differently proportioned head at scan-like resolution (the surface subdivided twice,
//      about 550,000 triangles), 12 % larger with larger nose, jaw, cheeks and cranium.
// Each: the reshaped face lies on the target (mean distance <= 1 mm), every landmark within
// 0.5 mm of the marked one, no triangle flipped or degenerate, and the talker file round-trips.
// Bad input: landmarks missing or unknown, units off by 10x either way, a target far from
// star-shaped; each an InputError naming the landmark, the units or the region.
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "reshape_testing.hpp"
#include "visemelab/common/clock.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/reshape/reshape.hpp"
#include "visemelab/reshape/talker_file.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::reshape {
namespace {

using glm::dvec3;

const head::Head& canonical() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  static const head::Head h(set);
  return h;
}

struct Measured {
  double face_mean_mm = 0.0, face_max_mm = 0.0, lips_mean_mm = 0.0, landmark_max_mm = 0.0;
  double slip_mean_mm = 0.0;  ///< from where the known deformation takes each face vertex
  std::size_t flipped = 0, degenerate = 0;
};

/// The result judged against the target (both brought into the result's frame).
Measured measure(const ReshapeResult& r, const testing::Target& target, const testing::Deformation& d) {
  TargetMesh in_frame = target.mesh;
  for (dvec3& p : in_frame.positions) p = r.target_to_head.apply(p);
  const testing::SurfaceDistance distance(in_frame);
  const head::HeadMesh& rest = canonical().rest();
  const std::vector<head::Region> region = canonical().vertex_regions();
  const std::vector<float> depth = canonical().pocket_depths();
  Measured m;
  std::size_t nf = 0, nl = 0;
  for (std::size_t i = 0; i < r.positions_mm.size(); ++i) {
    const dvec3 p(r.positions_mm[i]);
    if (region[i] == head::Region::Face) {
      const double e = distance(p);
      m.face_mean_mm += e;
      m.face_max_mm = std::max(m.face_max_mm, e);
      m.slip_mean_mm += glm::distance(p, r.target_to_head.apply(d(dvec3(rest.positions_mm[i]))));
      ++nf;
    } else if (region[i] == head::Region::Lips && depth[i] >= 1.5f) {
      m.lips_mean_mm += distance(p);
      ++nl;
    }
  }
  m.face_mean_mm /= static_cast<double>(nf);
  m.slip_mean_mm /= static_cast<double>(nf);
  m.lips_mean_mm /= static_cast<double>(nl);
  for (std::size_t k = 0; k < r.landmarks.size(); ++k) {
    EXPECT_EQ(r.landmarks[k].name, r.target_landmarks[k].name);
    const double e = glm::distance(r.landmarks[k].position, r.target_landmarks[k].position);
    EXPECT_LE(e, 0.5) << r.landmarks[k].name;
    m.landmark_max_mm = std::max(m.landmark_max_mm, e);
  }
  // Independently of the result's own count: no triangle turned over or collapsed.
  for (std::size_t t = 0; t + 2 < rest.indices.size(); t += 3) {
    const std::uint32_t a = rest.indices[t], b = rest.indices[t + 1], c = rest.indices[t + 2];
    const dvec3 n0 = glm::cross(dvec3(rest.positions_mm[b] - rest.positions_mm[a]), dvec3(rest.positions_mm[c] - rest.positions_mm[a]));
    const dvec3 n1 = glm::cross(dvec3(r.positions_mm[b] - r.positions_mm[a]), dvec3(r.positions_mm[c] - r.positions_mm[a]));
    if (glm::length(n0) < 2e-6) continue;
    if (glm::length(n1) < 2e-6) ++m.degenerate;
    else if (glm::dot(n0, n1) <= 0.0) ++m.flipped;
  }
  return m;
}

ReshapeResult reshape_through_files(const testing::Target& t, const std::string& mesh_name, test::TempDir& dir) {
  const auto mesh_path = dir.path() / mesh_name, landmarks_path = dir.path() / "landmarks.json";
  write_target_mesh(mesh_path, t.mesh);
  write_landmarks(landmarks_path, t.landmarks);
  const TargetMesh read = read_target_mesh(mesh_path);
  EXPECT_EQ(read.triangle_count(), t.mesh.triangle_count());
  return reshape(canonical(), read, read_landmarks(landmarks_path), {mesh_path.string(), landmarks_path.string()});
}

TEST(Reshape, TheCanonicalHeadItselfComesBackUnchanged) {
  const testing::Target t = testing::deformed_target(canonical(), [](const dvec3& p) { return p; }, 0);
  const ReshapeResult r = reshape(canonical(), t.mesh, t.landmarks, {"self.obj", "self.json"});
  double worst = 0.0;
  for (std::size_t i = 0; i < r.positions_mm.size(); ++i) worst = std::max(worst, static_cast<double>(glm::distance(r.positions_mm[i], canonical().rest().positions_mm[i])));
  std::printf("canonical onto itself: worst vertex moved %.2e mm, %zu of %zu face vertices projected\n", worst, r.projected, r.face_vertices);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(r.size_ratio, 1.0, 1e-9);
}

TEST(Reshape, AGentlyDeformedHeadInANewPose) {
  test::TempDir dir("reshape-a");
  const testing::Deformation d = testing::gentle_deformation();
  const testing::Target t = testing::deformed_target(canonical(), d, 0);
  const ReshapeResult r = reshape_through_files(t, "target.obj", dir);
  const Measured m = measure(r, t, d);
  std::printf("(a) %zu triangles: face %.3f mm mean (max %.3f), outer lips %.3f mm, slip %.3f mm, landmarks within %.3f mm, "
              "similarity rms %.2f mm, %zu folded + %zu missed of %zu\n",
              t.mesh.triangle_count(), m.face_mean_mm, m.face_max_mm, m.lips_mean_mm, m.slip_mean_mm, m.landmark_max_mm, r.similarity_rms_mm,
              r.folded, r.missed, r.face_vertices);
  EXPECT_LE(m.face_mean_mm, 1.0);
  EXPECT_LE(m.lips_mean_mm, 1.0);
  EXPECT_LE(m.slip_mean_mm, 3.0);
  EXPECT_EQ(m.flipped, 0u);
  EXPECT_EQ(m.degenerate, 0u);
  EXPECT_EQ(r.flipped_triangles, 0u);
  EXPECT_NEAR(r.size_ratio, 1.0, 0.05);

  // The talker file keeps every position to the float and names the canonical topology.
  const auto path = dir.path() / "talker.json";
  write_talker(path, talker_from(r, canonical(), {(dir.path() / "target.obj").string(), (dir.path() / "landmarks.json").string()},
                                 t.mesh.triangle_count()));
  const TalkerFile back = read_talker(path);
  ASSERT_EQ(back.shape.positions_mm.size(), r.positions_mm.size());
  for (std::size_t i = 0; i < r.positions_mm.size(); ++i) ASSERT_EQ(back.shape.positions_mm[i], r.positions_mm[i]) << i;
  EXPECT_EQ(back.shape.topology_sha256, canonical().topology_sha256());
  EXPECT_EQ(back.shape.sha256.size(), 64u);
  EXPECT_EQ(back.landmarks.size(), canonical().landmarks().size());
  EXPECT_EQ(back.target_mesh_sha256.size(), 64u);
}

TEST(Reshape, ADifferentlyProportionedHeadAtScanResolution) {
  test::TempDir dir("reshape-b");
  const testing::Deformation d = testing::proportioned_deformation();
  const testing::Target t = testing::deformed_target(canonical(), d, 2);
  ASSERT_GT(t.mesh.triangle_count(), 400000u);
  Stopwatch sw;
  const ReshapeResult r = reshape_through_files(t, "target.ply", dir);
  const double wall_s = sw.elapsed_s();
  const Measured m = measure(r, t, d);
  std::printf("(b) %zu triangles (files and reshape %.2f s): face %.3f mm mean (max %.3f), outer lips %.3f mm, slip %.3f mm, "
              "landmarks within %.3f mm, size ratio %.3f, %zu folded + %zu missed of %zu\n",
              t.mesh.triangle_count(), wall_s, m.face_mean_mm, m.face_max_mm, m.lips_mean_mm, m.slip_mean_mm, m.landmark_max_mm, r.size_ratio,
              r.folded, r.missed, r.face_vertices);
  EXPECT_LE(m.face_mean_mm, 1.0);
  EXPECT_LE(m.lips_mean_mm, 1.0);
  EXPECT_EQ(m.flipped, 0u);
  EXPECT_EQ(m.degenerate, 0u);
  EXPECT_NEAR(r.size_ratio, 1.12, 0.04);
}

// The seed's ears: where rays from the head's centre cross the target more than once (here a
// ball beside the left ear, as a folded helix would), those face vertices are not projected but
// stretched over from around them, and the region is reported; the rest of the face still lies
// on the target.
TEST(Reshape, AFoldedEarIsStretchedOverAndReported) {
  testing::Target t = testing::deformed_target(canonical(), testing::gentle_deformation(), 0);
  const dvec3 ear = std::find_if(t.landmarks.begin(), t.landmarks.end(), [](const Landmark& l) { return l.name == "ear_left"; })->position;
  const dvec3 outward = glm::normalize(ear - std::find_if(t.landmarks.begin(), t.landmarks.end(), [](const Landmark& l) {
                                               return l.name == "ear_right";
                                             })->position);
  testing::add_ball(t.mesh, ear + 14.0 * outward, 9.0);
  const ReshapeResult r = reshape(canonical(), t.mesh, t.landmarks, {"ear.obj", "ear.json"});
  ASSERT_FALSE(r.not_star_shaped.empty());
  EXPECT_EQ(r.not_star_shaped.front().landmark, "ear_left");
  EXPECT_GT(r.not_star_shaped.front().folded, 10u);
  const Measured m = measure(r, t, testing::gentle_deformation());
  std::printf("folded ear: %zu face vertices near ear_left stretched over; face %.3f mm mean from the target (max %.3f), landmarks within %.3f mm\n",
              r.not_star_shaped.front().folded, m.face_mean_mm, m.face_max_mm, m.landmark_max_mm);
  EXPECT_LE(m.face_mean_mm, 1.0);
  EXPECT_EQ(m.flipped, 0u);
}

// A scan without its crown (hair) and open at the neck: the rays through the holes are
// stretched over from around them and reported, not refused; a target covering too little of
// the face is.
TEST(Reshape, HolesAreStretchedOverAndReported) {
  testing::Target t = testing::deformed_target(canonical(), [](const dvec3& p) { return p; }, 0);
  const double crown_y = testing::under_the_crown(canonical(), 35.0).y;
  TargetMesh cut;
  cut.positions = t.mesh.positions;
  for (std::size_t k = 0; k + 2 < t.mesh.indices.size(); k += 3) {
    bool keep = true;
    for (int c = 0; c < 3; ++c) keep = keep && t.mesh.positions[t.mesh.indices[k + static_cast<std::size_t>(c)]].y < crown_y;
    if (keep) cut.indices.insert(cut.indices.end(), t.mesh.indices.begin() + static_cast<long>(k), t.mesh.indices.begin() + static_cast<long>(k + 3));
  }
  const ReshapeResult r = reshape(canonical(), cut, t.landmarks, {"cut.obj", "cut.json"});
  std::printf("crown cut off: %zu of %zu face rays through the hole, most near '%s'\n", r.missed, r.face_vertices,
              r.not_star_shaped.front().landmark.c_str());
  EXPECT_GT(r.missed, 300u);
  EXPECT_EQ(r.not_star_shaped.front().landmark, "head_top");
  // The hole is filled from its rim: here the canonical crown, whose offsets are all 0.
  double worst = 0.0;
  for (std::size_t i = 0; i < r.positions_mm.size(); ++i)
    worst = std::max(worst, static_cast<double>(glm::distance(r.positions_mm[i], canonical().rest().positions_mm[i])));
  EXPECT_LT(worst, 0.01);
  // Only the face's lower half left: refused.
  TargetMesh half;
  half.positions = t.mesh.positions;
  for (std::size_t k = 0; k + 2 < t.mesh.indices.size(); k += 3)
    if (t.mesh.positions[t.mesh.indices[k]].y < 20.0 && t.mesh.positions[t.mesh.indices[k]].z > -60.0)
      half.indices.insert(half.indices.end(), t.mesh.indices.begin() + static_cast<long>(k), t.mesh.indices.begin() + static_cast<long>(k + 3));
  try {
    reshape(canonical(), half, t.landmarks, {"half.obj", "half.json"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    std::printf("refused: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("half.obj: covers only"), std::string::npos) << e.what();
  }
}

/// The InputError's message when reshaping `t` (its landmarks as given), or "" if none.
std::string refusal(const TargetMesh& mesh, const Landmarks& landmarks) {
  try {
    reshape(canonical(), mesh, landmarks, {"target.obj", "landmarks.json"});
  } catch (const InputError& e) {
    std::printf("refused: %s\n", e.what());
    return e.what();
  }
  return "";
}

TEST(ReshapeInput, AMissingOrUnknownLandmarkIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), testing::gentle_deformation(), 0);
  Landmarks missing = t.landmarks;
  missing.erase(std::remove_if(missing.begin(), missing.end(), [](const Landmark& l) { return l.name == "chin"; }), missing.end());
  const std::string a = refusal(t.mesh, missing);
  EXPECT_NE(a.find("landmarks.json"), std::string::npos);
  EXPECT_NE(a.find("'chin' is missing"), std::string::npos);
  Landmarks unknown = t.landmarks;
  unknown.push_back({"left_pinky", dvec3(0.0)});
  EXPECT_NE(refusal(t.mesh, unknown).find("'left_pinky' is not one of the head's landmarks"), std::string::npos);
}

TEST(ReshapeInput, BadLandmarksAndTalkerFilesAreNamed) {
  test::TempDir dir("reshape-files");
  auto landmarks_error = [&](const std::string& text) {
    try {
      read_landmarks(dir.write("l.json", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(landmarks_error("{\"format\": \"visemelab.landmarks.v2\", \"landmarks\": {}}").find("is not visemelab.landmarks.v1"), std::string::npos);
  EXPECT_NE(landmarks_error("{\"format\": \"visemelab.landmarks.v1\", \"landmarks\": {\"chin\": [1, 2]}}").find("landmarks.chin: must be [x, y, z]"),
            std::string::npos);
  EXPECT_NE(landmarks_error("{\"format\": \"visemelab.landmarks.v1\", \"landmarks\": {\"chin\": [1, \"a\", 3]}}").find("landmarks.chin"),
            std::string::npos);
  EXPECT_NE(landmarks_error("not json").find("not valid JSON"), std::string::npos);
  auto talker_error = [&](const std::string& text) {
    try {
      read_talker(dir.write("t.json", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = "{\"format\": \"visemelab.talker.v1\", \"canonical\": {\"vertices\": 2, \"topology_sha256\": \"x\"}, ";
  EXPECT_NE(talker_error(head + "\"landmarks\": {}, \"positions_mm\": [1, 2, 3]}").find("positions_mm: must hold 3 numbers per vertex (6"),
            std::string::npos);
  EXPECT_NE(talker_error(head + "\"landmarks\": {}, \"positions_mm\": [1, 2, 3, 4, \"x\", 6]}").find("positions_mm[4] (vertex 1)"),
            std::string::npos);
  EXPECT_NE(talker_error(head + "\"positions_mm\": [1, 2, 3, 4, 5, 6]}").find("landmarks: missing"), std::string::npos);
  EXPECT_NE(talker_error(head + "\"landmarks\": {}, \"positions_mm\": [1, 2, 3, 4, 5, 6], \"target\": {\"mesh\": 7}}").find("mistyped"),
            std::string::npos);
  EXPECT_NE(talker_error("{\"format\": \"visemelab.clip.v1\"}").find("format: expected \"visemelab.talker.v1\""), std::string::npos);
  // A mesh file of an unknown kind, or none.
  try {
    read_target_mesh(dir / "head.stl");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(.obj, .ply or .off)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_target_mesh(dir / "absent.obj"), InputError);
}

TEST(ReshapeInput, UnitsOffByTenAreNamed) {
  for (const double scale : {0.1, 10.0}) {
    testing::Target t = testing::deformed_target(canonical(), [scale](const dvec3& p) { return scale * p; }, 0);
    const std::string e = refusal(t.mesh, t.landmarks);
    EXPECT_NE(e.find(scale < 1.0 ? "centimetres" : "tenths of a millimetre"), std::string::npos) << e;
    EXPECT_NE(e.find(scale < 1.0 ? "0.10 times" : "10.00 times"), std::string::npos) << e;
  }
}

TEST(ReshapeInput, AMisplacedLandmarkIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), [](const dvec3& p) { return p; }, 0);
  for (Landmark& l : t.landmarks)
    if (l.name == "ear_left") l.position.x = -l.position.x;  // marked on the other ear
  const std::string e = refusal(t.mesh, t.landmarks);
  EXPECT_NE(e.find("'ear_left'"), std::string::npos) << e;
}

TEST(ReshapeInput, ALandmarkOffTheTargetIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), [](const dvec3& p) { return p; }, 0);
  // The target's chin and lips pushed back 20 mm, the landmarks left where they were.
  for (dvec3& p : t.mesh.positions)
    if (p.y < -15.0 && p.z > -40.0) p.z -= 20.0;
  const std::string e = refusal(t.mesh, t.landmarks);
  EXPECT_NE(e.find("landmark 'chin' lies"), std::string::npos) << e;
  EXPECT_NE(e.find("from the target's surface"), std::string::npos) << e;
}

TEST(ReshapeInput, ATargetFarFromStarShapedIsRefusedNamingTheRegion) {
  testing::Target t = testing::deformed_target(canonical(), [](const dvec3& p) { return p; }, 0);
  // A second, closed surface inside the forehead and crown: every ray from the head's centre
  // through it crosses the target three times.
  testing::add_ball(t.mesh, testing::under_the_crown(canonical(), 55.0), 45.0);
  const std::string e = refusal(t.mesh, t.landmarks);
  EXPECT_NE(e.find("target.obj"), std::string::npos) << e;
  EXPECT_NE(e.find("not star-shaped"), std::string::npos) << e;
  EXPECT_NE(e.find("near 'head_top'"), std::string::npos) << e;
}

}  // namespace
}  // namespace vl::reshape
