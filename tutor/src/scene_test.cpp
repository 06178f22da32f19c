// The tutor's pictures (scene.hpp) of the real head (bundled baseline set) at phoneme targets:
// contact in yellow in the top view at /t/ and none at /aa/; several views side by side in one
// picture, each the same as drawn alone; labels; the views each viseme asks for.
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/tutor/scene.hpp"

namespace vl::tutor {
namespace {

bool yellow(const std::uint8_t* p) { return p[0] > 200 && p[1] > 170 && p[2] < 60; }
int count_yellow(const render::Image& img) {
  int n = 0;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = 0; x < img.width_px; ++x) n += yellow(img.pixel(x, y));
  return n;
}

class TutorScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");
    context_ = new render::OffscreenContext();
    scene_ = new Scene(ParameterSet::load(ParameterSet::bundled_path("baseline")), SceneOptions{});
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete context_;
  }
  static std::vector<double> at(Phoneme p) { return scene_->parameter_set().targets(p); }
  static render::OffscreenContext* context_;
  static Scene* scene_;
};
render::OffscreenContext* TutorScene::context_ = nullptr;
Scene* TutorScene::scene_ = nullptr;

TEST_F(TutorScene, TopViewShowsContactAtTAndNoneAtAa) {
  const render::Image t = scene_->draw(at(Phoneme::T), {TutorView::Top, false});
  const render::Image aa = scene_->draw(at(Phoneme::AA), {TutorView::Top, false});
  if (const char* dir = std::getenv("VL_TUTOR_TEST_OUTPUT")) {
    render::write_png(std::filesystem::path(dir) / "scene-top-t.png", t);
    render::write_png(std::filesystem::path(dir) / "scene-top-aa.png", aa);
  }
  EXPECT_EQ(t.width_px, 480);
  EXPECT_EQ(t.height_px, 360);
  const int at_t = count_yellow(t), at_aa = count_yellow(aa);
  std::printf("top view 480x360: yellow pixels /t/ %d, /aa/ %d\n", at_t, at_aa);
  EXPECT_GT(at_t, 4000);
  EXPECT_EQ(at_aa, 0);
}

TEST_F(TutorScene, SideBySideIsTheViewsDrawnAloneWithAGap) {
  const std::vector<double> s = at(Phoneme::S);
  const render::Image cut = scene_->draw(s, {TutorView::SideCut, false});
  const render::Image top = scene_->draw(s, {TutorView::Top, false});
  const render::Image both = scene_->draw_side_by_side(s, {{TutorView::SideCut, false}, {TutorView::Top, false}});
  ASSERT_EQ(both.width_px, 2 * 480 + 8);
  ASSERT_EQ(both.height_px, 360);
  int differ = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 480; ++x) {
      differ += std::memcmp(both.pixel(x, y), cut.pixel(x, y), 3) != 0;
      differ += std::memcmp(both.pixel(488 + x, y), top.pixel(x, y), 3) != 0;
    }
  EXPECT_EQ(differ, 0);
  // The label: white text on a dark box in the top-left corner.
  int white = 0;
  for (int y = 6; y < 30; ++y)
    for (int x = 6; x < 100; ++x) white += cut.pixel(x, y)[0] > 230 && cut.pixel(x, y)[1] > 230 && cut.pixel(x, y)[2] > 230;
  EXPECT_GT(white, 40) << "the view's name in the corner";
}

TEST_F(TutorScene, EachVisemeGetsItsViewsAndLips) {
  const InternalVisemes v = InternalVisemes::load(InternalVisemes::bundled_path());
  const std::vector<ViewChoice> s = views_for(v.of(Phoneme::S));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].view, TutorView::SideCut);  // the preferred first
  EXPECT_EQ(s[1].view, TutorView::Top);
  EXPECT_FALSE(s[0].lips);
  EXPECT_TRUE(views_for(v.of(Phoneme::SH))[0].lips);  // /sh/ rounds the lips
  EXPECT_EQ(views_for(nullptr).size(), 2u);         // a vowel: side cut and front, with lips
}

TEST(TutorSceneOptions, BadValuesNameTheirField) {
  SceneOptions o;
  o.view_width_px = 63;
  try {
    o.validate();
    ADD_FAILURE() << "63 px must be refused";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.field(), "view_width_px");
  }
}

}  // namespace
}  // namespace vl::tutor
