// Tongue data readers (tongue_data.hpp): contours in mm and in pixels with landmarks, point clouds
// as PLY and OBJ (written by OpenMesh itself, and by hand in ASCII), the registration's figures,
// and misregistered input (landmarks swapped, a cloud in centimetres) refused with a message that
// names the implausible transform.
#include "tongue_test_fixtures.hpp"
#include "visemelab/training/tongue_data.hpp"

#include <fstream>
#include <random>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/test/temp_dir.hpp"
#include "visemelab/training/synthetic_tongue.hpp"

namespace vl::training {
namespace {
namespace fs = std::filesystem;

using testing::baseline;
using testing::head;
using testing::model;
Phoneme ph(const char* s) { return phoneme_from_arpabet(s).value(); }

std::vector<glm::dvec3> points_of(const char* phoneme, TongueDataKind kind, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return synthetic_tongue_points(model(), hidden_tongue_values(baseline(), ph(phoneme), 0.2, rng), kind, {}, rng);
}
glm::dvec3 landmark(const std::string& name) {
  for (const NamedLandmark& l : anatomical_landmarks(head()))
    if (l.name == name) return l.head_mm;
  ADD_FAILURE() << name;
  return glm::dvec3(0.0);
}
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}
void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(TongueData, LandmarksAreWhereTheHeadHasThem) {
  const glm::dvec3 incisor = landmark("upper_incisor_edge"), front = landmark("palate_front"), vault = landmark("palate_vault"),
                   junction = landmark("palate_junction"), left = landmark("upper_molar_left"), right = landmark("upper_molar_right");
  EXPECT_EQ(incisor.x, 0.0);
  EXPECT_GT(incisor.z, front.z);                 // the incisal edge is in front of the palate
  EXPECT_LT(incisor.y, front.y);                 // and below it
  EXPECT_NEAR(front.z - junction.z, 46.0, 0.5);  // palatal length (docs/formats.md §4)
  EXPECT_GT(vault.y, front.y);
  EXPECT_GT(vault.y, junction.y);
  EXPECT_NEAR(left.x, -right.x, 1e-9);
  EXPECT_NEAR(left.x - right.x, 52.0, 8.0);      // near the intermolar width (cusp tips, 52 mm)
}

TEST(TongueData, ContoursInMillimetresLieInTheMidSagittalPlane) {
  const test::TempDir dir("tongue_contours_mm");
  const std::vector<glm::dvec3> t = points_of("t", TongueDataKind::Contour, 1), k = points_of("k", TongueDataKind::Contour, 2);
  std::string csv = "phoneme,point,x_mm,y_mm\n";
  for (std::size_t i = 0; i < t.size(); ++i) csv += "t," + std::to_string(i) + "," + std::to_string(t[i].z) + "," + std::to_string(t[i].y) + "\n";
  for (std::size_t i = 0; i < k.size(); ++i) csv += "K," + std::to_string(i) + "," + std::to_string(k[i].z) + "," + std::to_string(k[i].y) + "\n";
  write(dir / "c.csv", csv);
  const TongueData d = read_contours(dir / "c.csv", head(), std::nullopt);
  ASSERT_EQ(d.observations.size(), 2u);
  EXPECT_EQ(d.observations[0].phoneme, ph("t"));
  EXPECT_EQ(d.observations[1].phoneme, ph("k"));
  ASSERT_EQ(d.observations[0].points_mm.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT(glm::length(d.observations[0].points_mm[i] - t[i]), 1e-5);
  EXPECT_FALSE(d.registration.from_landmarks);
}

// An image 4.2 px per mm, rows down, the incisor edge at pixel (610, 250): what a traced MRI
// slice gives. Two landmarks register it exactly.
TEST(TongueData, PixelContoursAreRegisteredByTwoLandmarks) {
  const test::TempDir dir("tongue_contours_px");
  const double px_per_mm = 4.2;
  const glm::dvec3 inc = landmark("upper_incisor_edge");
  const auto to_px = [&](const glm::dvec3& h) { return glm::dvec2(610 + (h.z - inc.z) * px_per_mm, 250 - (h.y - inc.y) * px_per_mm); };
  const std::vector<glm::dvec3> s = points_of("s", TongueDataKind::Contour, 3);
  std::string csv = "phoneme,point,x_px,y_px\n";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const glm::dvec2 q = to_px(s[i]);
    csv += "s," + std::to_string(i) + "," + std::to_string(q.x) + "," + std::to_string(q.y) + "\n";
  }
  write(dir / "c.csv", csv);
  const glm::dvec2 a = to_px(inc), b = to_px(landmark("palate_junction"));
  write(dir / "l.csv", "name,x,y\nupper_incisor_edge," + std::to_string(a.x) + "," + std::to_string(a.y) + "\npalate_junction," +
                           std::to_string(b.x) + "," + std::to_string(b.y) + "\n");
  const TongueData d = read_contours(dir / "c.csv", head(), dir / "l.csv");
  EXPECT_TRUE(d.registration.from_landmarks);
  EXPECT_NEAR(d.registration.scale, 1.0 / px_per_mm, 1e-6);
  EXPECT_NEAR(d.registration.rotation_deg, 0.0, 1e-3);
  EXPECT_TRUE(d.registration.warnings.empty());
  ASSERT_EQ(d.observations.size(), 1u);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_LT(glm::length(d.observations[0].points_mm[i] - s[i]), 1e-3) << i;
  EXPECT_EQ(d.files.size(), 2u);

  // Swapped: the transform turns the image upside down.
  write(dir / "swapped.csv", "name,x,y\npalate_junction," + std::to_string(a.x) + "," + std::to_string(a.y) + "\nupper_incisor_edge," +
                                 std::to_string(b.x) + "," + std::to_string(b.y) + "\n");
  const std::string m = message_of([&] { read_contours(dir / "c.csv", head(), dir / "swapped.csv"); });
  EXPECT_NE(m.find("swapped.csv: the landmark transform rotates the contours by 180 degrees"), std::string::npos) << m;
  EXPECT_NE(m.find("are two landmarks swapped?"), std::string::npos) << m;

  EXPECT_NE(message_of([&] { read_contours(dir / "c.csv", head(), std::nullopt); }).find("give --landmarks"), std::string::npos);
}

TEST(TongueData, ContourErrorsNameTheLine) {
  const test::TempDir dir("tongue_contours_bad");
  write(dir / "a.csv", "phoneme,point,x_mm,y_mm\nt,0,-20,10\nxx,1,-21,10\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "a.csv", head(), std::nullopt); }).find("a.csv:3: column 'phoneme': 'xx' is not an ARPAbet phoneme"),
            std::string::npos);
  write(dir / "b.csv", "phoneme,point,x_mm,y_mm\nt,0,-20,10\nt,0,-21,10\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "b.csv", head(), std::nullopt); }).find("b.csv:3: point 0 of /t/ is given twice"),
            std::string::npos);
  write(dir / "c.csv", "phoneme,point,x_mm\nt,0,-20\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "c.csv", head(), std::nullopt); }).find("y_mm"), std::string::npos);
  write(dir / "d.csv", "phoneme,point,x_mm,y_mm\nt,0,-20,abc\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "d.csv", head(), std::nullopt); }).find("d.csv:2"), std::string::npos);
  write(dir / "l.csv", "name,x,y\nupper_molar_left,1,2\npalate_front,3,4\n");
  write(dir / "e.csv", "phoneme,point,x_px,y_px\nt,0,100,100\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "e.csv", head(), dir / "l.csv"); })
                .find("l.csv:2: landmark 'upper_molar_left' is not on the mid-sagittal plane"),
            std::string::npos);
  write(dir / "l2.csv", "name,x,y\nnasion,1,2\npalate_front,3,4\n");
  EXPECT_NE(message_of([&] { read_contours(dir / "e.csv", head(), dir / "l2.csv"); }).find("unknown landmark 'nasion' (known: upper_incisor_edge"),
            std::string::npos);
}

/// Writes a point cloud (no faces) with OpenMesh's own PLY or OBJ writer.
void write_cloud(const fs::path& path, const std::vector<glm::dvec3>& pts, double scale = 1.0) {
  OpenMesh::TriMesh_ArrayKernelT<> mesh;
  for (const glm::dvec3& p : pts) mesh.add_vertex(OpenMesh::Vec3f(float(p.x * scale), float(p.y * scale), float(p.z * scale)));
  ASSERT_TRUE(OpenMesh::IO::write_mesh(mesh, path.string()));
}

TEST(TongueData, CloudsReadAsPlyAndObj) {
  const test::TempDir dir("tongue_clouds");
  const std::vector<glm::dvec3> iy = points_of("iy", TongueDataKind::UpperSurface, 4), aa = points_of("aa", TongueDataKind::UpperSurface, 5);
  write_cloud(dir / "iy.ply", iy);
  write_cloud(dir / "AA.obj", aa);
  write(dir / "notes.txt", "not a cloud");
  const TongueData d = read_surfaces(dir.path(), head(), std::nullopt);
  ASSERT_EQ(d.observations.size(), 2u);
  EXPECT_EQ(d.observations[0].phoneme, ph("aa"));  // file order: AA.obj, iy.ply
  EXPECT_EQ(d.observations[1].phoneme, ph("iy"));
  ASSERT_EQ(d.observations[1].points_mm.size(), iy.size());
  for (std::size_t i = 0; i < iy.size(); ++i) EXPECT_LT(glm::length(d.observations[1].points_mm[i] - iy[i]), 1e-4);
}

// A cloud in centimetres: without landmarks its extent gives it away; with landmarks measured in
// the same centimetres, the transform's scale of 10 does.
TEST(TongueData, CloudInCentimetresIsRefused) {
  const test::TempDir dir("tongue_clouds_cm");
  fs::create_directories(dir / "cloud");
  write_cloud(dir / "cloud" / "t.ply", points_of("t", TongueDataKind::UpperSurface, 6), 0.1);
  std::string m = message_of([&] { read_surfaces(dir / "cloud", head(), std::nullopt); });
  EXPECT_NE(m.find("are they in centimetres"), std::string::npos) << m;
  std::string l = "name,x,y,z\n";
  for (const char* n : {"upper_incisor_edge", "palate_junction", "upper_molar_left", "upper_molar_right"}) {
    const glm::dvec3 p = landmark(n) * 0.1;
    l += std::string(n) + "," + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z) + "\n";
  }
  write(dir / "cm_landmarks.csv", l);
  m = message_of([&] { read_surfaces(dir / "cloud", head(), dir / "cm_landmarks.csv"); });
  EXPECT_NE(m.find("scales the data by 10.00 (head mm per data unit) but they are said to be in millimetres: are they in centimetres"),
            std::string::npos)
      << m;
}

// A cloud in its own frame (rotated 40 degrees about y and moved), registered by four landmarks
// given in that frame; then the molars swapped.
TEST(TongueData, CloudRegisteredByLandmarksAndSwappedMolarsRefused) {
  const test::TempDir dir("tongue_clouds_reg");
  const double c = std::cos(0.7), s = std::sin(0.7);
  const auto to_probe = [&](const glm::dvec3& h) { return glm::dvec3(c * h.x + s * h.z, h.y, -s * h.x + c * h.z) + glm::dvec3(5, -30, 12); };
  const std::vector<glm::dvec3> k = points_of("k", TongueDataKind::UpperSurface, 7);
  std::vector<glm::dvec3> probe;
  for (const glm::dvec3& p : k) probe.push_back(to_probe(p));
  fs::create_directories(dir / "us");
  write_cloud(dir / "us" / "k.ply", probe);
  const auto landmarks = [&](bool swap) {
    std::string l = "name,x,y,z\n";
    for (const char* n : {"upper_incisor_edge", "palate_junction", "upper_molar_left", "upper_molar_right"}) {
      std::string at = n;
      if (swap && at == "upper_molar_left") at = "upper_molar_right";
      else if (swap && at == "upper_molar_right") at = "upper_molar_left";
      const glm::dvec3 p = to_probe(landmark(at));
      l += std::string(n) + "," + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z) + "\n";
    }
    return l;
  };
  write(dir / "l.csv", landmarks(false));
  const TongueData d = read_surfaces(dir / "us", head(), dir / "l.csv");
  EXPECT_NEAR(d.registration.rotation_deg, 0.7 * 180.0 / 3.14159265358979, 0.01);
  EXPECT_NEAR(d.registration.scale, 1.0, 1e-5);
  EXPECT_LT(d.registration.landmark_rms_mm, 1e-4);
  for (std::size_t i = 0; i < k.size(); ++i) EXPECT_LT(glm::length(d.observations[0].points_mm[i] - k[i]), 1e-3);
  write(dir / "swapped.csv", landmarks(true));
  const std::string m = message_of([&] { read_surfaces(dir / "us", head(), dir / "swapped.csv"); });
  EXPECT_NE(m.find("swapped.csv: the landmarks disagree with the head's by"), std::string::npos) << m;
}

TEST(TongueData, CloudFolderErrorsNameTheFile) {
  const test::TempDir dir("tongue_clouds_bad");
  EXPECT_NE(message_of([&] { read_surfaces(dir.path(), head(), std::nullopt); }).find("holds no point cloud"), std::string::npos);
  write(dir / "tongue.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n");
  EXPECT_NE(message_of([&] { read_surfaces(dir.path(), head(), std::nullopt); }).find("tongue.ply: the file name 'tongue' is not an ARPAbet phoneme"),
            std::string::npos);
  fs::remove(dir / "tongue.ply");
  write(dir / "t.ply", "this is not a ply file\n");
  EXPECT_NE(message_of([&] { read_surfaces(dir.path(), head(), std::nullopt); }).find("t.ply: OpenMesh cannot read it"), std::string::npos);
  fs::remove(dir / "t.ply");
  write_cloud(dir / "t.ply", points_of("t", TongueDataKind::UpperSurface, 8));
  write_cloud(dir / "T.obj", points_of("t", TongueDataKind::UpperSurface, 8));
  EXPECT_NE(message_of([&] { read_surfaces(dir.path(), head(), std::nullopt); }).find("/t/ has a second cloud"), std::string::npos);
}

}  // namespace
}  // namespace vl::training
