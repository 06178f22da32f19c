// The hard palate and velum on rendered frames of the real head (bundled baseline set), in
// false colours (palate and pharyngeal wall magenta, velum cyan, everything else flat grey), drawn by the one
// drawing path (HeadRenderer, EGL offscreen):
//   - front view at neutral: nothing of the palate, velum or pharyngeal wall shows through the lips;
//   - cutaway view (mid-sagittal section, docs/formats.md "Picture"): both show, the near half
//     of the head is clipped away, and lowering the velum (velum_opening 0 -> 1) moves it down.
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "visemelab/render/appearance.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"

namespace vl::render {
namespace {

using head::Material;

constexpr int kW = 800, kH = 600;
// The velum's vertices are re-labelled with the irises' material (the irises become eye white).
constexpr Material kVelumLabel = Material::Iris;

Appearance false_colours() {
  Appearance a = default_appearance();
  for (auto& m : a.materials) {
    m.colour_srgb = {0.5f, 0.5f, 0.5f};
    m.specular = 0.0f;
  }
  a.material(Material::Palate).colour_srgb = {1.0f, 0.0f, 1.0f};
  a.material(kVelumLabel).colour_srgb = {0.0f, 1.0f, 1.0f};
  a.ambient = glm::vec3(0.6f);  // bright enough everywhere that hue decides
  return a;
}

struct Found {
  int palate = 0, velum = 0;
  double velum_row = 0.0;  ///< mean image row of the velum's pixels (down is larger)
};
Found count(const Image& img) {
  Found f;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = 0; x < img.width_px; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      const int r = p[0], g = p[1], b = p[2];
      if (r > 2 * g + 30 && b > 2 * g + 30) ++f.palate;
      if (g > 2 * r + 30 && b > 2 * r + 30) {
        ++f.velum;
        f.velum_row += y;
      }
    }
  if (f.velum > 0) f.velum_row /= f.velum;
  return f;
}

// The GL context and the head are built once for the suite (a context per test is slow on
// llvmpipe); members are destroyed in reverse order of construction by reset().
class RenderPalate : public ::testing::Test {
 protected:
  struct Suite {
    OffscreenContext context;  // before every GL object below
    ParameterSet set = ParameterSet::load(ParameterSet::bundled_path("baseline"));
    head::Head head{set};
    head::HeadMesh mesh = head.neutral();
    std::vector<double> neutral;
    std::size_t velum = *set.index_of("velum_opening");
    std::unique_ptr<HeadRenderer> renderer;

    Suite() {
      for (const auto& p : set.parameters()) neutral.push_back(p.neutral);
      // The velum: the vertices velum_opening moves (the junction ring stays Palate).
      std::vector<double> v = neutral;
      v[velum] = 1.0;
      head::HeadMesh lowered = head.neutral();
      head.deform(v, lowered);
      for (std::size_t i = 0; i < mesh.positions_mm.size(); ++i) {
        if (mesh.materials[i] == kVelumLabel) mesh.materials[i] = Material::EyeWhite;
        if (lowered.positions_mm[i] != mesh.positions_mm[i]) mesh.materials[i] = kVelumLabel;
      }
      renderer = std::make_unique<HeadRenderer>(mesh, false_colours());
      renderer->set_mouth_centre(head.mouth_centre_mm());
    }
  };
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");
    suite_ = std::make_unique<Suite>();
  }
  static void TearDownTestSuite() { suite_.reset(); }

  static std::vector<double> with_velum(double value) {
    std::vector<double> v = suite_->neutral;
    v[suite_->velum] = value;
    return v;
  }
  static Image draw(View view, const std::vector<double>& values, const std::string& name) {
    Suite& s = *suite_;
    s.head.deform(values, s.mesh);
    s.renderer->update(s.mesh);
    const FaceLandmarks marks{s.head.mouth_centre_mm(), s.head.eye_centre_mm(false), s.head.eye_centre_mm(true)};
    FrameTarget target(kW, kH);
    target.bind();
    s.renderer->draw(make_camera(view, marks, double(kW) / kH), kW, kH);
    Image img = target.read();
    if (const char* dir = std::getenv("VL_RENDER_TEST_OUTPUT")) write_png(std::filesystem::path(dir) / (name + ".png"), img, 6);
    return img;
  }
  static std::unique_ptr<Suite> suite_;
};
std::unique_ptr<RenderPalate::Suite> RenderPalate::suite_;

TEST_F(RenderPalate, NothingOfThePalateShowsFromTheFrontAtNeutral) {
  for (double velum : {0.0, 0.3, 1.0}) {
    const Found f = count(draw(View::Front, with_velum(velum), "palate-front-neutral"));
    EXPECT_EQ(f.palate, 0) << "velum_opening " << velum;
    EXPECT_EQ(f.velum, 0) << "velum_opening " << velum;
  }
}

TEST_F(RenderPalate, CutawayShowsThePalateAndTheVelumLowering) {
  const Found raised = count(draw(View::Cutaway, with_velum(0.0), "palate-cutaway-raised"));
  const Found lowered = count(draw(View::Cutaway, with_velum(1.0), "palate-cutaway-lowered"));
  std::printf("cutaway: palate %d px; velum raised %d px at row %.1f, lowered %d px at row %.1f\n", raised.palate,
              raised.velum, raised.velum_row, lowered.velum, lowered.velum_row);
  EXPECT_GT(raised.palate, 3000);
  EXPECT_GT(raised.velum, 1500);
  EXPECT_GT(lowered.velum, 1500);
  EXPECT_GT(lowered.velum_row, raised.velum_row + 30.0);  // lowered: further down the picture
  // The same frame from the side without the cut shows neither (the cheek hides them).
  const Found side = count(draw(View::Side, with_velum(1.0), "palate-side"));
  EXPECT_EQ(side.palate + side.velum, 0);
}

}  // namespace
}  // namespace vl::render
