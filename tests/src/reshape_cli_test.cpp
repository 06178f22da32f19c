// `visemelab reshape` as a user runs it, on targets with known answers written to mesh files
// (reshape/src/testing): a talker file whose landmarks sit on the marked ones, drawn by `render
// --head` with its SHA-256 in clip.json; and bad input (a landmark missing or unknown, a target
// in centimetres or tenths of a millimetre, a target far from star-shaped), each exit 2 with a
// message naming the file and the landmark, units or region, and no talker file written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "reshape_testing.hpp"
#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/reshape/talker_file.hpp"
#include "visemelab/test/process.hpp"
#include "visemelab/test/temp_dir.hpp"

namespace vl::reshape {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const head::Head& canonical() {
  static const ParameterSet set = ParameterSet::load(std::string(VISEMELAB_SOURCE_DIR) + "/data/parameter_sets/baseline.json");
  static const head::Head h(set);
  return h;
}

class ReshapeCli : public ::testing::Test {
 protected:
  test::TempDir dir{"reshape_cli"};
  /// Writes the target (mesh + landmarks) and runs reshape into dir/talker.json.
  test::CommandResult reshape_target(const testing::Target& t, const std::string& mesh_name = "target.obj") {
    write_target_mesh(dir / mesh_name, t.mesh);
    write_landmarks(dir / "landmarks.json", t.landmarks);
    return test::run_command(std::string(VISEMELAB_CLI) + " reshape --target " + (dir / mesh_name).string() + " --landmarks " +
                             (dir / "landmarks.json").string() + " -o " + (dir / "talker.json").string());
  }
  void expect_refused(const test::CommandResult& r, const std::string& what) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("visemelab reshape: "));
    EXPECT_THAT(r.err, HasSubstr(what));
    EXPECT_FALSE(fs::exists(dir / "talker.json"));
  }
};

TEST_F(ReshapeCli, WritesATalkerThatRenderDraws) {
  const testing::Target t = testing::deformed_target(canonical(), testing::proportioned_deformation(), 0);
  const auto r = reshape_target(t, "target.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (dir / "talker.json").string() + "\n");
  EXPECT_THAT(r.err, HasSubstr("face vertices projected"));
  const TalkerFile talker = read_talker(dir / "talker.json");
  EXPECT_EQ(talker.shape.topology_sha256, canonical().topology_sha256());
  EXPECT_EQ(talker.shape.positions_mm.size(), canonical().rest().positions_mm.size());
  EXPECT_EQ(talker.target_mesh_sha256, sha256_file(dir / "target.ply"));
  const auto j = nlohmann::json::parse(read_file(dir / "talker.json"));
  for (const auto& [name, p] : j["landmarks"].items()) {
    const auto& q = j["target_landmarks"][name];
    EXPECT_LT(glm::distance(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(q[0], q[1], q[2])), 0.5) << name;
  }
  EXPECT_NEAR(j["size_ratio"].get<double>(), 1.12, 0.04);

  // Drawn: clip.json records the talker file's hash; the canonical clip has no such key.
  const std::string render = "env -u DISPLAY " + std::string(VISEMELAB_CLI) + " render --text bin --size 160x120 --no-frames ";
  const auto a = test::run_command(render + "--head " + (dir / "talker.json").string() + " -o " + (dir / "talker-bin").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = test::run_command(render + "-o " + (dir / "canonical-bin").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "talker-bin/clip.json"))["head_sha256"], sha256_file(dir / "talker.json"));
  EXPECT_FALSE(nlohmann::json::parse(read_file(dir / "canonical-bin/clip.json")).contains("head_sha256"));
  EXPECT_NE(sha256_file(dir / "talker-bin/clip.mp4"), sha256_file(dir / "canonical-bin/clip.mp4"));
  // A stimulus set drawn with the talker: clip.json and the manifest's last column name it.
  write_file_atomically(dir / "words.txt", "bin\n");
  const auto s = test::run_command("env -u DISPLAY " + std::string(VISEMELAB_CLI) + " stimuli --words " + (dir / "words.txt").string() +
                                   " --talker ann=synthetic:" + VISEMELAB_SOURCE_DIR + "/data/parameter_sets/baseline.json --size 160x120 --head " +
                                   (dir / "talker.json").string() + " -o " + (dir / "stim").string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string manifest = read_file(dir / "stim/manifest.csv");
  EXPECT_THAT(manifest.substr(0, manifest.find('\n')), ::testing::EndsWith(",software_version,head_sha256"));
  EXPECT_THAT(manifest, HasSubstr("," + sha256_file(dir / "talker.json") + "\n"));
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "stim/bin/clip.json"))["head_sha256"], sha256_file(dir / "talker.json"));
  // observe measures synthetic clips with the canonical head: it refuses this set.
  const auto o = test::run_command("env -u DISPLAY " + std::string(VISEMELAB_CLI) + " observe --stimuli " + (dir / "stim").string() +
                                   " -o " + (dir / "features").string());
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_THAT(o.err, HasSubstr("was drawn with a reshaped talker's head"));
  // The tutor draws the talker too: its views inside the mouth at /t/ show the contact (the
  // contact test carried through the talker's mouth similarity), at /aa/ none.
  const auto tp = test::run_command("env -u DISPLAY " + std::string(VISEMELAB_CLI) + " tutor --pictures " + (dir / "tutor").string() +
                                    " --phoneme t --phoneme aa --size 240x180 --head " + (dir / "talker.json").string());
  ASSERT_EQ(tp.exit_code, 0) << tp.err;
  auto yellow_pixels = [](const fs::path& png) {
    const std::string rgb = test::run_command("convert " + png.string() + " -depth 8 rgb:-").out;
    int n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
      const auto r = static_cast<unsigned char>(rgb[i]), g = static_cast<unsigned char>(rgb[i + 1]), b = static_cast<unsigned char>(rgb[i + 2]);
      n += r > 200 && g > 170 && b < 60;
    }
    return n;
  };
  EXPECT_GT(yellow_pixels(dir / "tutor/t-top.png"), 1000) << "the talker's tongue against its palate at /t/";
  EXPECT_EQ(yellow_pixels(dir / "tutor/aa-top.png"), 0);
  // A talker file for another head: refused, naming it.
  std::string text = read_file(dir / "talker.json");
  text.replace(text.find(canonical().topology_sha256()), 64, std::string(64, '0'));
  write_file_atomically(dir / "old.json", text);
  const auto c = test::run_command(render + "--head " + (dir / "old.json").string() + " -o " + (dir / "old-bin").string());
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("old.json: was made for another canonical head"));
}

TEST_F(ReshapeCli, AMissingLandmarkIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), testing::gentle_deformation(), 0);
  t.landmarks.erase(std::remove_if(t.landmarks.begin(), t.landmarks.end(), [](const Landmark& l) { return l.name == "nose_tip"; }),
                    t.landmarks.end());
  expect_refused(reshape_target(t), "landmarks.json: landmark 'nose_tip' is missing");
}

TEST_F(ReshapeCli, AnUnknownLandmarkIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), testing::gentle_deformation(), 0);
  t.landmarks.push_back({"nose_bridge", glm::dvec3(1.0, 2.0, 3.0)});
  expect_refused(reshape_target(t), "landmarks.json: landmark 'nose_bridge' is not one of the head's landmarks");
}

TEST_F(ReshapeCli, ATargetInCentimetresIsNamed) {
  const testing::Target t = testing::deformed_target(canonical(), [](const glm::dvec3& p) { return 0.1 * p; }, 0);
  expect_refused(reshape_target(t), "are its coordinates in centimetres (scale it by 10)?");
}

TEST_F(ReshapeCli, ATargetInTenthsOfAMillimetreIsNamed) {
  const testing::Target t = testing::deformed_target(canonical(), [](const glm::dvec3& p) { return 10.0 * p; }, 0);
  expect_refused(reshape_target(t), "are its coordinates in tenths of a millimetre (scale it by 0.1)?");
}

TEST_F(ReshapeCli, ATargetFarFromStarShapedIsNamed) {
  testing::Target t = testing::deformed_target(canonical(), [](const glm::dvec3& p) { return p; }, 0);
  testing::add_ball(t.mesh, testing::under_the_crown(canonical(), 55.0), 45.0);  // a fold under the crown
  const auto r = reshape_target(t);
  expect_refused(r, "target.obj: is");
  EXPECT_THAT(r.err, HasSubstr("is not star-shaped about the head's centre near 'head_top'"));
}

}  // namespace
}  // namespace vl::reshape
