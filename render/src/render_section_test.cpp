// Section caps of the cutaway (head_renderer.cpp): on rendered frames of the real head (bundled
// baseline set, default appearance) in the mid-sagittal cutaway at /k/ (tongue back against
// the velum), the pixels inside the parts' sections on the plane x = 0 are their flat section
// colours (section_colour_srgb), not the lit inside of the parts. The sections are found on
// the mesh itself: the triangles of one material crossing x = 0 give the outline of the cut in
// (z, y); points well inside it are projected with the camera and their pixels read back. Both
// lighting paths (per vertex and per fragment) draw the caps; the front view never shows them.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "visemelab/render/appearance.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"

namespace vl::render {
namespace {

using head::Material;

constexpr int kW = 800, kH = 600;

/// The outline of the cut of `material`'s triangles by the plane x = 0, as (z, y) segments.
struct Segment { glm::vec2 a, b; };
std::vector<Segment> section_outline(const head::HeadMesh& m, Material material) {
  std::vector<Segment> out;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t* idx = &m.indices[t];
    if (m.materials[idx[0]] != material || m.materials[idx[1]] != material || m.materials[idx[2]] != material) continue;
    std::vector<glm::vec2> crossing;
    for (int e = 0; e < 3; ++e) {
      const glm::vec3 p = m.positions_mm[idx[e]], q = m.positions_mm[idx[(e + 1) % 3]];
      if ((p.x < 0.0f) == (q.x < 0.0f)) continue;
      const float s = p.x / (p.x - q.x);
      const glm::vec3 c = p + s * (q - p);
      crossing.emplace_back(c.z, c.y);
    }
    if (crossing.size() == 2) out.push_back({crossing[0], crossing[1]});
  }
  return out;
}
bool inside(const glm::vec2& p, const std::vector<Segment>& outline) {
  int crossings = 0;  // along +z
  for (const Segment& s : outline) {
    if ((s.a.y > p.y) == (s.b.y > p.y)) continue;
    const float z = s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y);
    if (z > p.x) ++crossings;
  }
  return crossings % 2 == 1;
}
float distance_to(const glm::vec2& p, const std::vector<Segment>& outline) {
  float best = 1e9f;
  for (const Segment& s : outline) {
    const glm::vec2 d = s.b - s.a;
    const float t = glm::clamp(glm::dot(p - s.a, d) / std::max(glm::dot(d, d), 1e-12f), 0.0f, 1.0f);
    best = std::min(best, glm::distance(p, s.a + t * d));
  }
  return best;
}

struct Samples {
  int inside = 0, capped = 0;  ///< points at least 1 mm inside the section; those showing the cap colour
};
/// Points of a 0.5 mm grid inside the section of `material` (and within the y, z box), their
/// pixels compared with the section colour (within 3 of 255 per channel: MSAA and rounding).
Samples check_section(const Image& img, const Camera& cam, const head::HeadMesh& m, Material material,
                      const glm::vec3& colour_srgb, float y_min = -1e9f, float y_max = 1e9f) {
  const std::vector<Segment> outline = section_outline(m, material);
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (const Segment& s : outline) lo = glm::min(lo, glm::min(s.a, s.b)), hi = glm::max(hi, glm::max(s.a, s.b));
  const glm::mat4 vp = cam.projection * cam.view;
  Samples r;
  for (float z = lo.x; z <= hi.x; z += 0.5f)
    for (float y = std::max(lo.y, y_min); y <= std::min(hi.y, y_max); y += 0.5f) {
      const glm::vec2 p(z, y);
      if (!inside(p, outline) || distance_to(p, outline) < 1.0f) continue;
      const glm::vec4 c = vp * glm::vec4(0.0f, y, z, 1.0f);
      const int px = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * kW), py = static_cast<int>((0.5f - c.y / c.w * 0.5f) * kH);
      if (px < 0 || py < 0 || px >= kW || py >= kH) continue;
      ++r.inside;
      const std::uint8_t* q = img.pixel(px, py);
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(q[k] - colour_srgb[k] * 255.0f) <= 3.0f;
      r.capped += same ? 1 : 0;
    }
  return r;
}

class RenderSection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::unsetenv("DISPLAY");
    context_ = std::make_unique<OffscreenContext>();
    set_ = std::make_unique<ParameterSet>(ParameterSet::load(ParameterSet::bundled_path("baseline")));
    head_ = std::make_unique<head::Head>(*set_);
  }
  static void TearDownTestSuite() {
    head_.reset();
    set_.reset();
    context_.reset();
  }
  static head::HeadMesh at(Phoneme p) {
    std::vector<double> v;
    for (std::size_t k = 0; k < set_->parameter_count(); ++k) v.push_back(set_->definition(p, k).target);
    head::HeadMesh m = head_->neutral();
    head_->deform(v, m);
    return m;
  }
  static Image draw(const head::HeadMesh& m, const Appearance& look, const Camera& cam, const std::string& name) {
    HeadRenderer renderer(m, look);
    renderer.set_mouth_centre(head_->mouth_centre_mm());
    FrameTarget target(kW, kH);
    target.bind();
    renderer.draw(cam, kW, kH);
    Image img = target.read();
    if (const char* dir = std::getenv("VL_RENDER_TEST_OUTPUT")) write_png(std::filesystem::path(dir) / (name + ".png"), img, 6);
    return img;
  }
  static Camera camera(View view) {
    const FaceLandmarks marks{head_->mouth_centre_mm(), head_->eye_centre_mm(false), head_->eye_centre_mm(true)};
    return make_camera(view, marks, double(kW) / kH);
  }
  static std::unique_ptr<OffscreenContext> context_;
  static std::unique_ptr<ParameterSet> set_;
  static std::unique_ptr<head::Head> head_;
};
std::unique_ptr<OffscreenContext> RenderSection::context_;
std::unique_ptr<ParameterSet> RenderSection::set_;
std::unique_ptr<head::Head> RenderSection::head_;

TEST_F(RenderSection, CutawayFillsTheSectionsOfTongueVelumPalateWallAndFlesh) {
  const head::HeadMesh m = at(Phoneme::K);
  const Camera cam = camera(View::Cutaway);
  for (Lighting lighting : {Lighting::PerVertex, Lighting::PerFragment}) {
    Appearance look = default_appearance();
    look.lighting = lighting;
    const std::string path = lighting == Lighting::PerVertex ? "per-vertex" : "per-fragment";
    const Image img = draw(m, look, cam, "section-k-" + path);
    const Samples tongue = check_section(img, cam, m, Material::Tongue, section_colour_srgb(look, Material::Tongue));
    // Palate, velum and pharyngeal wall share the mucosa's material and section colour.
    const Samples mucosa = check_section(img, cam, m, Material::Palate, section_colour_srgb(look, Material::Palate));
    // The flesh: the chin and lower face below the mouth (the skin's own material there).
    const Samples flesh = check_section(img, cam, m, Material::Skin, section_colour_srgb(look, Material::Skin), -60.0f, -25.0f);
    std::printf("%s: section pixels with the cap colour: tongue %d of %d, palate/velum/wall %d of %d, chin %d of %d\n",
                path.c_str(), tongue.capped, tongue.inside, mucosa.capped, mucosa.inside, flesh.capped, flesh.inside);
    EXPECT_GT(tongue.inside, 500);
    EXPECT_GT(tongue.capped, tongue.inside * 9 / 10) << path;  // (the rest: the cavity's wall inside the raised tongue)
    EXPECT_GT(mucosa.inside, 100);
    EXPECT_GT(mucosa.capped, mucosa.inside * 9 / 10) << path;
    EXPECT_GT(flesh.inside, 200);
    EXPECT_GT(flesh.capped, flesh.inside * 9 / 10) << path;
  }
}

TEST_F(RenderSection, OnlyTheCutawayHasCaps) {
  // The section colour changes nothing in the front view (the open mouth of /aa/): the frames
  // with caps black and with the default caps are the same bytes; in the cutaway they differ.
  const head::HeadMesh m = at(Phoneme::AA);
  Appearance black = default_appearance();
  black.section_shade = 0.0f;
  for (View view : {View::Front, View::Cutaway}) {
    const Image a = draw(m, default_appearance(), camera(view), "section-aa-" + view_name(view));
    const Image b = draw(m, black, camera(view), "section-aa-black-" + view_name(view));
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.rgb.size(); ++k) differ += a.rgb[k] != b.rgb[k] ? 1 : 0;
    std::printf("%s /aa/: %zu bytes differ between default and black caps\n", view_name(view).c_str(), differ);
    if (view == View::Front) {
      EXPECT_EQ(differ, 0u);
    } else {
      EXPECT_GT(differ, 30000u);
    }
  }
}

}  // namespace
}  // namespace vl::render
