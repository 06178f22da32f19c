// What a lipreader sees in the front view, checked on rendered frames of the real head with the
// bundled baseline set (coarticulated, at the phoneme's Cohen–Massaro peak in a word):
//   - /uw/ ("stew"): rounded lips hide the incisors: at most a small part of the upper incisors
//     and next to nothing of the lower ones is visible, against what an open /aa/ shows;
//   - /f/ ("fin") and /v/ ("vat"): the lower lip visibly meets the upper incisors: below the
//     upper incisors' visible edge comes lip, not the dark mouth or the lower teeth.
// The frames are drawn by the one drawing path (HeadRenderer, EGL offscreen) in false colours
// (one flat hue per material, no specular), so that each pixel can be told apart by hue
// under any shading; the lower teeth and gums get their own hue (found as the teeth vertices
// that follow the jaw).
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "visemelab/render/appearance.hpp"
#include "visemelab/render/clip_renderer.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace vl::render {
namespace {

using head::Material;

constexpr int kW = 1280, kH = 960;  // the front view at twice the clips' size: ~4 px per mm

enum class Seen { UpperTeeth, LowerTeeth, Lips, Dark, Other };

// False colours: upper teeth green, lower teeth and gums (re-labelled Gums) cyan, lips red,
// cavity and tongue blue; everything else (skin, eyes) yellow-grey.
Appearance false_colours() {
  Appearance a = default_appearance();
  for (auto& m : a.materials) {
    m.colour_srgb = {0.8f, 0.8f, 0.4f};
    m.specular = 0.0f;
  }
  a.material(Material::Teeth).colour_srgb = {0.0f, 1.0f, 0.0f};
  a.material(Material::Gums).colour_srgb = {0.0f, 1.0f, 1.0f};
  a.material(Material::Lips).colour_srgb = {1.0f, 0.0f, 0.0f};
  a.material(Material::Cavity).colour_srgb = {0.0f, 0.0f, 1.0f};
  a.material(Material::Tongue).colour_srgb = {0.0f, 0.0f, 1.0f};
  return a;
}

Seen classify(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  if (std::max({r, g, b}) < 12) return Seen::Dark;  // the deepest mouth, whatever its hue
  if (g > 2 * r + 8 && g > 2 * b + 8) return Seen::UpperTeeth;
  if (g > 2 * r + 8 && b > 2 * r + 8) return Seen::LowerTeeth;
  if (r > 2 * g + 8 && r > 2 * b + 8) return Seen::Lips;
  if (b > 2 * r + 8 && b > 2 * g + 8) return Seen::Dark;
  return Seen::Other;
}

class RenderArticulation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");
    context_ = new OffscreenContext();
    set_ = new ParameterSet(ParameterSet::load(ParameterSet::bundled_path("baseline")));
    head_ = new head::Head(*set_);
    // Lower teeth: the teeth vertices that move with the jaw (the upper ones never move).
    head::HeadMesh labelled = head_->neutral();
    head::HeadMesh open = head_->neutral();
    std::vector<double> values = neutral_values();
    values[*set_->index_of("jaw_rotation")] = 20.0;
    head_->deform(values, open);
    for (std::size_t v = 0; v < labelled.positions_mm.size(); ++v)
      if (labelled.materials[v] == Material::Teeth && glm::distance(labelled.positions_mm[v], open.positions_mm[v]) > 0.5f)
        labelled.materials[v] = Material::Gums;
    renderer_ = new HeadRenderer(labelled, false_colours());
    renderer_->set_mouth_centre(head_->mouth_centre_mm());
    if (std::getenv("VL_RENDER_TEST_OUTPUT")) {  // the same frames as a viewer sees them, to look at
      natural_ = new HeadRenderer(head_->neutral());
      natural_->set_mouth_centre(head_->mouth_centre_mm());
    }
    mesh_ = new head::HeadMesh(labelled);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete natural_;
    delete mesh_;
    delete head_;
    delete set_;
    delete context_;
  }
  static std::vector<double> neutral_values() {
    std::vector<double> v;
    for (const auto& p : set_->parameters()) v.push_back(p.neutral);
    return v;
  }
  // The front view at the Cohen–Massaro peak of segment `index` (what `render --still` shows).
  static Image draw_peak(const Segments& segs, std::size_t index, const std::string& name) {
    const double t = peak_time_s(*set_, segs, index);
    const Tracks tr = make_coarticulation_model("cohen-massaro")->evaluate(*set_, segs, std::vector<double>{t});
    head_->deform(tr.values, *mesh_);
    const FaceLandmarks marks{head_->mouth_centre_mm(), head_->eye_centre_mm(false), head_->eye_centre_mm(true)};
    const Camera camera = make_camera(View::Front, marks, double(kW) / kH);
    FrameTarget target(kW, kH);
    auto draw_with = [&](HeadRenderer& r) {
      r.update(*mesh_);
      target.bind();
      r.draw(camera, kW, kH);
      return target.read();
    };
    Image img = draw_with(*renderer_);
    if (const char* dir = std::getenv("VL_RENDER_TEST_OUTPUT")) {
      write_png(std::filesystem::path(dir) / (name + "-false-colours.png"), img, 6);
      write_png(std::filesystem::path(dir) / (name + ".png"), draw_with(*natural_), 6);
    }
    return img;
  }
  // The mouth centre in pixels, and the pixels per millimetre there.
  static glm::vec2 mouth_px() {
    const FaceLandmarks marks{head_->mouth_centre_mm(), head_->eye_centre_mm(false), head_->eye_centre_mm(true)};
    const Camera cam = make_camera(View::Front, marks, double(kW) / kH);
    const glm::vec4 c = cam.projection * cam.view * glm::vec4(marks.mouth_centre_mm, 1.0f);
    return {(c.x / c.w * 0.5f + 0.5f) * kW, (0.5f - c.y / c.w * 0.5f) * kH};
  }
  static float px_per_mm() {
    const FaceLandmarks marks{head_->mouth_centre_mm(), head_->eye_centre_mm(false), head_->eye_centre_mm(true)};
    const Camera cam = make_camera(View::Front, marks, double(kW) / kH);
    auto to_px = [&](glm::vec3 p) {
      const glm::vec4 c = cam.projection * cam.view * glm::vec4(p, 1.0f);
      return (0.5f - c.y / c.w * 0.5f) * kH;
    };
    return to_px(marks.mouth_centre_mm) - to_px(marks.mouth_centre_mm + glm::vec3(0, 1, 0));
  }
  struct Counts {
    int upper = 0, lower = 0, dark = 0;
  };
  // What is visible in a box round the mouth centre (2 half_width_mm wide, 40 mm high).
  static Counts count_mouth(const Image& img, float half_width_mm = 30.0f) {
    const glm::vec2 m = mouth_px();
    const int hw = int(half_width_mm * px_per_mm()), hh = int(20 * px_per_mm());
    Counts c;
    for (int y = int(m.y) - hh; y <= int(m.y) + hh; ++y)
      for (int x = int(m.x) - hw; x <= int(m.x) + hw; ++x) {
        const Seen s = classify(img.pixel(x, y));
        c.upper += s == Seen::UpperTeeth;
        c.lower += s == Seen::LowerTeeth;
        c.dark += s == Seen::Dark;
      }
    return c;
  }
  // Per column within ±half_mm of the midline: does the first non-upper-incisor pixel below the
  // lowest visible upper-incisor pixel belong to the lips (within 1 px)? Returns the share of
  // columns where the incisors are visible and the lower lip meets them, and how many columns
  // show the incisors at all.
  static std::pair<double, int> lip_meets_upper_incisors(const Image& img, float half_mm) {
    const glm::vec2 m = mouth_px();
    const int hw = int(half_mm * px_per_mm()), hh = int(15 * px_per_mm());
    int columns = 0, meeting = 0;
    for (int x = int(m.x) - hw; x <= int(m.x) + hw; ++x) {
      int lowest = -1;
      for (int y = int(m.y) - hh; y <= int(m.y) + hh; ++y)
        if (classify(img.pixel(x, y)) == Seen::UpperTeeth) lowest = y;
      if (lowest < 0) continue;
      ++columns;
      // Anti-aliasing blends the boundary pixel: look at the next two.
      const Seen a = classify(img.pixel(x, lowest + 1)), b = classify(img.pixel(x, lowest + 2));
      meeting += (a == Seen::Lips || (a == Seen::Other && b == Seen::Lips));
    }
    return {columns ? double(meeting) / columns : 0.0, columns};
  }

  static OffscreenContext* context_;
  static ParameterSet* set_;
  static head::Head* head_;
  static HeadRenderer* renderer_;
  static HeadRenderer* natural_;
  static head::HeadMesh* mesh_;
};
OffscreenContext* RenderArticulation::context_ = nullptr;
ParameterSet* RenderArticulation::set_ = nullptr;
head::Head* RenderArticulation::head_ = nullptr;
HeadRenderer* RenderArticulation::renderer_ = nullptr;
HeadRenderer* RenderArticulation::natural_ = nullptr;
head::HeadMesh* RenderArticulation::mesh_ = nullptr;

// espeak-ng-like durations (its default rate), with the 0.15 s silences of `--text`.
Segments word(std::initializer_list<std::pair<Phoneme, double>> phones) {
  Segments s{{Phoneme::SIL, 0.0, 0.15}};
  for (auto [p, d] : phones) s.push_back({p, s.back().end_s, s.back().end_s + d});
  s.push_back({Phoneme::SIL, s.back().end_s, s.back().end_s + 0.15});
  return s;
}

TEST_F(RenderArticulation, UwHidesTheIncisorsThatAaShows) {
  const Image uw = draw_peak(word({{Phoneme::S, 0.11}, {Phoneme::T, 0.06}, {Phoneme::UW, 0.23}}), 3, "stew-uw");
  const Image aa = draw_peak(word({{Phoneme::F, 0.1}, {Phoneme::AA, 0.22}, {Phoneme::DH, 0.06}, {Phoneme::ER, 0.12}}), 2, "father-aa");
  const Counts u = count_mouth(uw), a = count_mouth(aa);
  std::printf("visible teeth pixels: /uw/ upper %d lower %d dark %d; /aa/ upper %d lower %d dark %d\n", u.upper, u.lower,
              u.dark, a.upper, a.lower, a.dark);
  ASSERT_GT(a.upper, 400) << "the open /aa/ must show its upper incisors (the classification works)";
  // Measured: /uw/ 0 and 191 px, /aa/ 729 and 2986 px; with the sets before the /uw/ lips were
  // closed round the protrusion /uw/ showed 138 and 2214 px (a whole row of lower incisors)
  // against 676 and 4255 px at /aa/.
  EXPECT_LT(u.upper, 0.35 * a.upper) << "/uw/ shows too much of the upper incisors";
  EXPECT_LT(u.lower, 0.1 * std::max(a.lower, 200)) << "/uw/ shows the lower incisors";
}

TEST_F(RenderArticulation, LowerLipMeetsTheUpperIncisorsAtFAndV) {
  struct Case {
    const char* name;
    Segments segs;
  };
  for (const Case& c : {Case{"fin-f", word({{Phoneme::F, 0.1}, {Phoneme::IH, 0.12}, {Phoneme::N, 0.1}})},
                        Case{"vat-v", word({{Phoneme::V, 0.08}, {Phoneme::AE, 0.2}, {Phoneme::T, 0.08}})}}) {
    const Image img = draw_peak(c.segs, 1, c.name);
    const auto [share, columns] = lip_meets_upper_incisors(img, 6.0f);
    const Counts n = count_mouth(img, 8.0f);  // the incisors' width
    std::printf("%s: upper incisors visible in %d columns, lower lip meets them in %.0f %%; lower teeth %d px, dark %d px\n",
                c.name, columns, 100 * share, n.lower, n.dark);
    EXPECT_GT(columns, int(8 * px_per_mm())) << c.name << ": the upper incisors must be visible from the front";
    // Measured 92 % (fin) and 88 % (vat), lower teeth 9 and 13 px, dark 8 and 31 px; with the
    // sets before the /f v/ lip raise and jaw dominance were changed: 0 % and 0 %, 252 and
    // 310 px, 215 and 951 px.
    EXPECT_GE(share, 0.85) << c.name << ": below the upper incisors comes the lower lip";
    EXPECT_LT(n.lower, 30) << c.name << ": the tucked lower lip hides the lower teeth";
    EXPECT_LT(n.dark, 60) << c.name << ": no dark mouth shows between the incisors and the lip";
  }
}

}  // namespace
}  // namespace vl::render
