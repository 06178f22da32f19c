// The one drawing path: draws a HeadMesh lit and shaded into whatever framebuffer is bound (a
// FrameTarget offscreen, or a WindowContext's window), OpenGL 3.3 core. With the camera's clip
// plane on (the cutaway) the cut faces of the closed parts are filled flat in their section
// colours (section_colour_srgb, appearance.hpp; the technique in head_renderer.cpp).
//
// Construct with a GL context current; the mesh's topology (indices, materials) is uploaded once
// and update() streams new positions and normals each frame (the head's deform() output).
//
//   vl::render::OffscreenContext gl;
//   vl::render::FrameTarget target(640, 480);
//   vl::render::HeadRenderer renderer(head.neutral());
//   head.deform(values, mesh);
//   renderer.update(mesh);
//   target.bind();
//   renderer.draw(camera, target.width_px(), target.height_px());
//   vl::render::Image frame = target.read();
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "visemelab/head/head.hpp"
#include "visemelab/render/appearance.hpp"
#include "visemelab/render/camera.hpp"
#include "visemelab/render/draw_style.hpp"

namespace vl::render {

class HeadRenderer {
 public:
  explicit HeadRenderer(const head::HeadMesh& mesh, const Appearance& appearance = default_appearance());
  ~HeadRenderer();
  HeadRenderer(const HeadRenderer&) = delete;
  HeadRenderer& operator=(const HeadRenderer&) = delete;

  /// New positions and normals; `mesh` must have the topology given to the constructor.
  void update(const head::HeadMesh& mesh);
  /// Clears to the background and draws the head into the bound framebuffer.
  void draw(const Camera& camera, int width_px, int height_px) const;
  /// The same with some materials hidden or see-through, the highlight and the marks of `style`
  /// (draw_style.hpp): opaque parts first, then the see-through ones blended over them (their
  /// nearer surfaces only, depth not written), then the marks on top.
  void draw(const Camera& camera, int width_px, int height_px, const DrawStyle& style) const;
  /// Per-vertex highlight weights, 0..1 (the style's highlight colour mixed into the surface's);
  /// an empty span clears them. Kept until the next call. Throws std::invalid_argument unless
  /// empty or one per vertex.
  void set_highlight(std::span<const float> weights);

  const Appearance& appearance() const { return appearance_; }
  /// Where the lips are (head coordinates): interior materials darken with depth behind it.
  void set_mouth_centre(const glm::vec3& mouth_mm) { mouth_mm_ = mouth_mm; }

 private:
  Appearance appearance_;
  glm::vec3 mouth_mm_{0.0f};
  std::size_t vertex_count_ = 0;
  std::size_t index_count_ = 0;
  std::uint32_t program_ = 0, section_program_ = 0, vao_ = 0, position_vbo_ = 0, normal_vbo_ = 0, material_vbo_ = 0, ebo_ = 0;
  std::uint32_t highlight_vbo_ = 0;
  /// The triangles again, grouped by material (a triangle's first corner's), for styled draws:
  /// group m is material_first_[m] .. material_first_[m + 1] within material_ebo_.
  std::uint32_t material_ebo_ = 0;
  std::vector<std::size_t> material_first_;
  std::uint32_t mark_program_ = 0, mark_vao_ = 0, mark_vbo_ = 0;
  bool highlighted_ = false;

  void begin_draw(const Camera& camera, int width_px, int height_px, std::uint32_t program) const;
  void draw_marks(const Camera& camera, const std::vector<PointMark>& marks) const;
};

}  // namespace vl::render
