// The views inside the mouth (inside_view.hpp) on rendered frames of the real head (bundled
// baseline set), each phoneme at its targets (the phoneme on its own, as the tutor shows it). The frames
// are drawn in false colours (one flat hue per material, no specular) so that a pixel can be told
// apart by hue through the see-through parts:
//   - top view: yellow contact pixels at /t/ (the tongue pressed to the alveolar ridge and the
//     sides of the palate), none at /aa/; the electrode dots are drawn where they are;
//   - front view at /th/: tongue pixels show inside the mouth, more of them through the
//     see-through teeth than with the teeth opaque;
//   - side cut at /k/: the contact lies on the dorsum, behind the middle of the hard palate; at
//     /t/ in front of it; at /aa/ there is none.
// VL_RENDER_TEST_OUTPUT=DIR writes the frames, in false and in true colours, to look at.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "visemelab/common/error.hpp"
#include "visemelab/render/appearance.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/render/inside_view.hpp"

namespace vl::render {
namespace {

using head::Material;

constexpr int kW = 640, kH = 480;

// Tongue blue, teeth green, gums and palate dark red, lips magenta; the rest grey (hidden anyway).
Appearance false_colours() {
  Appearance a = default_appearance();
  for (auto& m : a.materials) m = {{0.5f, 0.5f, 0.5f}, 0.0f, 10.0f};
  a.material(Material::Tongue).colour_srgb = {0.0f, 0.0f, 1.0f};
  a.material(Material::Teeth).colour_srgb = {0.0f, 1.0f, 0.0f};
  // A dark red, so that the blue tongue under the half-transparent palate stays blue-dominant.
  a.material(Material::Gums).colour_srgb = {0.4f, 0.0f, 0.0f};
  a.material(Material::Palate).colour_srgb = {0.4f, 0.0f, 0.0f};
  a.material(Material::Lips).colour_srgb = {1.0f, 0.0f, 1.0f};
  a.background_srgb = {0.0f, 0.0f, 0.0f};
  return a;
}

bool yellow(const std::uint8_t* p) { return p[0] > 150 && p[1] > 120 && p[2] < 60 && p[1] > p[2] + 80; }
bool tongue(const std::uint8_t* p) { return p[2] > 40 && p[2] > 2 * p[0] + 8; }

class RenderInside : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");
    context_ = new OffscreenContext();
    set_ = new ParameterSet(ParameterSet::load(ParameterSet::bundled_path("baseline")));
    head_ = new head::Head(*set_);
    mesh_ = new head::HeadMesh(head_->neutral());
    false_ = new HeadRenderer(*mesh_, false_colours());
    true_ = new HeadRenderer(*mesh_);
  }
  static void TearDownTestSuite() {
    delete true_;
    delete false_;
    delete mesh_;
    delete head_;
    delete set_;
    delete context_;
  }

  /// The mesh at phoneme p's targets (the phoneme on its own, as the tutor pictures it).
  static void pose(Phoneme p) { head_->deform(set_->targets(p), *mesh_); }

  static Image draw(HeadRenderer& r, const Camera& cam, const DrawStyle& style) {
    FrameTarget target(kW, kH);
    r.update(*mesh_);
    r.set_highlight(tongue_contact(*head_, *mesh_, 0.5));
    target.bind();
    r.draw(cam, kW, kH, style);
    return target.read();
  }

  /// The view at phoneme p in false colours (written beside its true-colour twin when asked).
  static Image view(Phoneme p, InsideViewOptions opts, const std::string& name, const DrawStyle* custom = nullptr) {
    pose(p);
    const Camera cam = make_inside_camera(opts.view, *head_, double(kW) / kH);
    const DrawStyle style = custom ? *custom : inside_style(opts);
    Image img = draw(*false_, cam, style);
    if (const char* dir = std::getenv("VL_RENDER_TEST_OUTPUT")) {
      write_png(std::filesystem::path(dir) / (name + "-false-colours.png"), img, 6);
      write_png(std::filesystem::path(dir) / (name + ".png"), draw(*true_, cam, style), 6);
    }
    return img;
  }

  static int count(const Image& img, bool (*is)(const std::uint8_t*)) {
    int n = 0;
    for (int y = 0; y < img.height_px; ++y)
      for (int x = 0; x < img.width_px; ++x) n += is(img.pixel(x, y));
    return n;
  }

  static glm::vec2 to_px(const Camera& cam, const glm::vec3& p) {
    const glm::vec4 c = cam.projection * cam.view * glm::vec4(p, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * kW, (0.5f - c.y / c.w * 0.5f) * kH};
  }

  static OffscreenContext* context_;
  static ParameterSet* set_;
  static head::Head* head_;
  static head::HeadMesh* mesh_;
  static HeadRenderer *false_, *true_;
};
OffscreenContext* RenderInside::context_ = nullptr;
ParameterSet* RenderInside::set_ = nullptr;
head::Head* RenderInside::head_ = nullptr;
head::HeadMesh* RenderInside::mesh_ = nullptr;
HeadRenderer* RenderInside::false_ = nullptr;
HeadRenderer* RenderInside::true_ = nullptr;

TEST_F(RenderInside, TopViewShowsContactAtTButNoneAtAa) {
  const Image t = view(Phoneme::T, {InsideView::Top, false}, "top-t");
  const Image aa = view(Phoneme::AA, {InsideView::Top, false}, "top-aa");
  const int at_t = count(t, yellow), at_aa = count(aa, yellow);
  std::printf("top view: yellow contact pixels /t/ %d, /aa/ %d; tongue pixels /t/ %d, /aa/ %d\n", at_t, at_aa,
              count(t, tongue), count(aa, tongue));
  EXPECT_GT(count(aa, tongue), 5000) << "the tongue must show through the palate from above";
  EXPECT_GT(at_t, 800) << "/t/ presses the tongue against the alveolar ridge and the sides of the palate";
  EXPECT_EQ(at_aa, 0) << "at /aa/ the tongue touches nothing";
}

TEST_F(RenderInside, TransparentFrontViewShowsTheTongueAtTh) {
  InsideViewOptions opts{InsideView::Front, false};
  const Image seen = view(Phoneme::TH, opts, "front-th");
  DrawStyle opaque = inside_style(opts);
  for (Material m : {Material::Teeth, Material::Gums, Material::Palate}) opaque.set_opacity(m, 1.0f);
  const Image hidden = view(Phoneme::TH, opts, "front-th-opaque", &opaque);
  // The mouth region: 25 mm either side of the mouth centre, 15 mm above and below.
  const Camera cam = make_inside_camera(InsideView::Front, *head_, double(kW) / kH);
  const glm::vec3 m = head_->mouth_centre_mm();
  const glm::vec2 lo = to_px(cam, m + glm::vec3(-25.0f, 15.0f, 0.0f)), hi = to_px(cam, m + glm::vec3(25.0f, -15.0f, 0.0f));
  auto in_mouth = [&](const Image& img) {
    int n = 0;
    for (int y = int(lo.y); y <= int(hi.y); ++y)
      for (int x = int(lo.x); x <= int(hi.x); ++x) n += tongue(img.pixel(x, y));
    return n;
  };
  const int through = in_mouth(seen), opaque_n = in_mouth(hidden);
  std::printf("front view /th/: tongue pixels in the mouth region %d see-through, %d with opaque teeth\n", through, opaque_n);
  EXPECT_GT(through, 3000);
  EXPECT_GT(through, opaque_n + 1000) << "the see-through teeth must show tongue that opaque teeth hide";
}

TEST_F(RenderInside, SideCutShowsTheDorsumAgainstThePalateAtK) {
  // The contact the side cut shows in yellow, split at the middle of the hard palate: /k/ closes
  // with the dorsum, behind it; /t/ with the tip and blade, in front; /aa/ touches nothing. (The
  // far half of the mouth shows behind the cut, so adjacency of tongue and palate pixels in the
  // picture would not prove contact; the yellow is the geometric test, drawn.)
  const Camera cam = make_inside_camera(InsideView::SideCut, *head_, double(kW) / kH);
  const float middle_x = to_px(cam, head_->palate_point_mm(0.5, 0.0)).x;
  const float front_x = to_px(cam, head_->upper_incisor_edge_mm()).x;
  struct Split { int front = 0, back = 0; };
  auto split = [&](const Image& img) {
    Split r;
    for (int y = 0; y < img.height_px; ++y)
      for (int x = 0; x < img.width_px; ++x) {
        if (!yellow(img.pixel(x, y))) continue;
        // The picture's front is towards the incisors.
        ((x < middle_x) == (front_x < middle_x) ? r.front : r.back) += 1;
      }
    return r;
  };
  const Split k = split(view(Phoneme::K, {InsideView::SideCut, false}, "side-cut-k"));
  const Split t = split(view(Phoneme::T, {InsideView::SideCut, false}, "side-cut-t"));
  const Split aa = split(view(Phoneme::AA, {InsideView::SideCut, false}, "side-cut-aa"));
  std::printf("side cut, contact pixels in front of / behind the palate's middle: /k/ %d / %d, /t/ %d / %d, /aa/ %d / %d\n",
              k.front, k.back, t.front, t.back, aa.front, aa.back);
  // Measured: /k/ 0 / 265, /t/ 271 / 0 (a band about 1 mm deep along the roof's section).
  EXPECT_GT(k.back, 150) << "/k/ closes the dorsum against the back of the palate";
  EXPECT_LT(k.front, k.back / 10) << "... not with the front of the tongue";
  EXPECT_GT(t.front, t.back) << "/t/ closes at the front";
  EXPECT_EQ(aa.front + aa.back, 0) << "/aa/ leaves a gap under the palate";
}

TEST_F(RenderInside, MarksAreDrawnOverThePictureWhereTheyAre) {
  InsideViewOptions opts{InsideView::Top, false};
  DrawStyle style = inside_style(opts);
  const std::vector<glm::vec3> at{head_->palate_point_mm(0.2, 0.0), head_->palate_point_mm(0.6, 0.5)};
  style.marks = electrode_marks(at, {true, false}, 12.0f);
  const Image img = view(Phoneme::AA, opts, "top-marks", &style);
  const Camera cam = make_inside_camera(InsideView::Top, *head_, double(kW) / kH);
  const glm::vec2 on = to_px(cam, at[0]), off = to_px(cam, at[1]);
  const std::uint8_t* a = img.pixel(int(on.x), int(on.y));
  const std::uint8_t* b = img.pixel(int(off.x), int(off.y));
  EXPECT_LT(std::max({a[0], a[1], a[2]}), 30) << "a touched electrode is a black dot";
  EXPECT_GT(std::min({b[0], b[1], b[2]}), 225) << "an untouched one is white";
  // The talker's left (+x) is on the picture's left, and the front of the mouth at the top.
  EXPECT_LT(to_px(cam, head_->upper_first_molar_mm(true)).x, to_px(cam, head_->upper_first_molar_mm(false)).x);
  EXPECT_LT(to_px(cam, head_->upper_incisor_edge_mm()).y, to_px(cam, head_->palate_point_mm(1.0, 0.0)).y);
}

TEST_F(RenderInside, ThePlainDrawIgnoresTheHighlight) {
  pose(Phoneme::T);
  const Camera cam = make_inside_camera(InsideView::SideCut, *head_, double(kW) / kH);
  FrameTarget target(kW, kH);
  false_->update(*mesh_);
  false_->set_highlight({});
  target.bind();
  false_->draw(cam, kW, kH);
  const Image before = target.read();
  false_->set_highlight(tongue_contact(*head_, *mesh_, 0.5));
  target.bind();
  false_->draw(cam, kW, kH);
  EXPECT_EQ(target.read().rgb, before.rgb);
  EXPECT_GT(count(view(Phoneme::T, {InsideView::SideCut, false}, "side-cut-t2"), yellow), 50) << "the styled draw shows it";
}

TEST(InsideViewOptions, BadValuesNameTheirField) {
  EXPECT_THROW(inside_view_from_name("bottom"), OptionError);
  EXPECT_EQ(inside_view_from_name("side-cut"), InsideView::SideCut);
  for (const std::string& n : inside_view_names()) EXPECT_EQ(inside_view_name(inside_view_from_name(n)), n);
  InsideViewOptions o;
  o.transparency = 1.0f;
  try {
    o.validate();
    ADD_FAILURE() << "transparency 1 must be refused";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("transparency"), std::string::npos) << e.what();
  }
  DrawStyle s;
  s.set_opacity(Material::Teeth, 1.5f);
  EXPECT_THROW(s.validate(), OptionError);
  DrawStyle m;
  m.marks.push_back({{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, 0.0f});
  EXPECT_THROW(m.validate(), OptionError);
}

}  // namespace
}  // namespace vl::render
