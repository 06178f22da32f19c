// What of the head is drawn and how see-through it is, for views that look inside the mouth (the
// speech tutor's views, seed section 9, Table 2): per material an opacity (0 hidden, 1 opaque,
// between: blended over what lies behind), a highlight colour that the per-vertex highlight
// weights (HeadRenderer::set_highlight) mix into the surface colour (the tongue's contact with the
// palate in yellow), and marks drawn as round dots over the picture (EPG electrodes).
//
// The default style is the ordinary picture: every material opaque, no marks.
//
//   vl::render::DrawStyle style;
//   style.set_opacity(vl::head::Material::Skin, 0.0f);    // skin removed
//   style.set_opacity(vl::head::Material::Teeth, 0.5f);   // teeth half transparent
//   renderer.set_highlight(contact);                      // 1 at the tongue vertices that touch
//   renderer.draw(camera, 640, 480, style);
#pragma once
#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/render/appearance.hpp"

namespace vl::render {

/// A round dot drawn over the picture at a point of the head (not hidden by the head).
struct PointMark {
  glm::vec3 position_mm{0.0f};
  glm::vec3 fill_srgb{0.0f};     ///< inside of the dot
  glm::vec3 outline_srgb{0.0f};  ///< its rim, a fifth of the diameter
  float diameter_px = 8.0f;
};

struct DrawStyle {
  std::array<float, kMaterialCount> opacity{};  ///< per material, 0..1
  glm::vec3 highlight_srgb{1.0f, 0.85f, 0.0f};  ///< yellow
  std::vector<PointMark> marks;

  DrawStyle() { opacity.fill(1.0f); }
  float opacity_of(head::Material m) const { return opacity[static_cast<std::size_t>(m)]; }
  void set_opacity(head::Material m, float value) { opacity[static_cast<std::size_t>(m)] = value; }
  /// Throws vl::OptionError("opacity" / "highlight_srgb" / "marks") for a value outside 0..1, or
  /// a mark's diameter not in 1..64 px.
  void validate() const;
};

}  // namespace vl::render
