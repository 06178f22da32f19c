// The drawing path offscreen with no display: EGL surfaceless context, MSAA target, shading,
// framing and readback, on a stand-in sphere head.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "test_meshes.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/render/image.hpp"

namespace vl::render {
namespace {

class RenderGl : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");  // the offscreen path must not need one
    ::unsetenv("WAYLAND_DISPLAY");
    context_ = new OffscreenContext();
  }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static Image draw(View view, int width = 320, int height = 240) {
    const head::HeadMesh mesh = testing::sphere_head();
    HeadRenderer renderer(mesh);
    FrameTarget target(width, height);
    target.bind();
    renderer.draw(make_camera(view, testing::sphere_head_landmarks(), double(width) / height), width, height);
    return target.read();
  }
  static OffscreenContext* context_;
};
OffscreenContext* RenderGl::context_ = nullptr;

int diff(const std::uint8_t* p, const glm::vec3& srgb) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(std::lround(srgb[c] * 255.0f))));
  return d;
}

TEST_F(RenderGl, OffscreenContextIsCoreProfileWithoutDisplay) {
  EXPECT_EQ(std::getenv("DISPLAY"), nullptr);
  const std::string description = context_->description();
  EXPECT_NE(description.find("Core Profile"), std::string::npos) << description;
}

TEST_F(RenderGl, FrontViewIsBackgroundAtCornersAndShadedSkinInTheMiddle) {
  const Image img = draw(View::Front);
  ASSERT_EQ(img.width_px, 320);
  ASSERT_EQ(img.rgb.size(), 320u * 240u * 3u);
  const glm::vec3 bg = default_appearance().background_srgb;
  for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}}) {
    EXPECT_LE(diff(img.pixel(x, y), bg), 1) << x << "," << y;
  }
  // The face fills the middle: warm (red > green > blue) and neither black nor background.
  int skin = 0, total = 0;
  for (int y = 60; y < 180; y += 4) {
    for (int x = 110; x < 210; x += 4) {
      const std::uint8_t* p = img.pixel(x, y);
      ++total;
      if (p[0] > p[1] && p[1] > p[2] && p[0] > 90 && diff(p, bg) > 30) ++skin;
    }
  }
  EXPECT_GT(skin, total * 9 / 10) << skin << " of " << total;
  // The key light is at the upper left: the left cheek is brighter than the right.
  EXPECT_GT(int(img.pixel(130, 110)[0]), int(img.pixel(190, 110)[0]));
}

TEST_F(RenderGl, MouthIsInTheLowerMiddleOfTheFrontView) {
  const Image img = draw(View::Front);
  // Find the lip patch: redder than skin (r - g large).
  double sum_x = 0, sum_y = 0;
  int n = 0;
  for (int y = 0; y < img.height_px; ++y) {
    for (int x = 0; x < img.width_px; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      if (int(p[0]) - int(p[1]) > 70) {
        sum_x += x;
        sum_y += y;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 50);
  EXPECT_NEAR(sum_x / n / img.width_px, 0.5, 0.03);
  EXPECT_GT(sum_y / n / img.height_px, 0.55);
  EXPECT_LT(sum_y / n / img.height_px, 0.8);
}

TEST_F(RenderGl, EdgesAreAntiAliased) {
  const Image img = draw(View::Front);
  // Along a row through the silhouette, MSAA leaves pixels between background and skin.
  const glm::vec3 bg = default_appearance().background_srgb;
  int intermediate = 0;
  for (int y = 40; y < 200; ++y) {
    for (int x = 1; x < 160; ++x) {
      const std::uint8_t* left = img.pixel(x - 1, y);
      const std::uint8_t* here = img.pixel(x, y);
      if (diff(left, bg) <= 1 && diff(here, bg) > 1) {
        // first non-background pixel from the left: a blend, not yet full skin
        const std::uint8_t* inner = img.pixel(std::min(x + 3, 319), y);
        if (diff(here, bg) < diff(inner, bg)) ++intermediate;
        break;
      }
    }
  }
  EXPECT_GT(intermediate, 40);
}

TEST_F(RenderGl, TurnedViewsDiffer) {
  const Image front = draw(View::Front);
  const Image three = draw(View::ThreeQuarter);
  const Image side = draw(View::Side);
  if (const char* dir = std::getenv("VL_RENDER_TEST_OUTPUT")) {
    write_png(std::filesystem::path(dir) / "sphere-front.png", front);
    write_png(std::filesystem::path(dir) / "sphere-three-quarter.png", three);
    write_png(std::filesystem::path(dir) / "sphere-side.png", side);
  }
  EXPECT_GT(mean_abs_difference(front, three), 2.0);
  EXPECT_GT(mean_abs_difference(front, side), 2.0);
  // The camera turns towards the head's left (+x), so the face turns to the picture's left.
  double sum_x = 0;
  int n = 0;
  for (int y = 0; y < three.height_px; ++y) {
    for (int x = 0; x < three.width_px; ++x) {
      if (int(three.pixel(x, y)[0]) - int(three.pixel(x, y)[1]) > 70) {
        sum_x += x;
        ++n;
      }
    }
  }
  ASSERT_GT(n, 20);
  EXPECT_LT(sum_x / n, 0.45 * three.width_px);
}

TEST_F(RenderGl, PngRoundTripIsExact) {
  const Image img = draw(View::Front, 64, 48);
  const auto dir = std::filesystem::temp_directory_path() / "vl_render_png_test";
  std::filesystem::create_directories(dir);
  write_png(dir / "f.png", img);
  const Image back = read_png(dir / "f.png");
  EXPECT_EQ(back.rgb, img.rgb);
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "f.png");
  std::filesystem::remove_all(dir);
}

TEST(RenderViews, NamesRoundTripAndUnknownIsInputError) {
  for (const auto& name : view_names()) EXPECT_EQ(view_name(view_from_name(name)), name);
  EXPECT_THROW(view_from_name("bottom"), InputError);
}

}  // namespace
}  // namespace vl::render
