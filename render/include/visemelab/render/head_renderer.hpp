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

#include "visemelab/head/head.hpp"
#include "visemelab/render/appearance.hpp"
#include "visemelab/render/camera.hpp"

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

  const Appearance& appearance() const { return appearance_; }
  /// Where the lips are (head coordinates): interior materials darken with depth behind it.
  void set_mouth_centre(const glm::vec3& mouth_mm) { mouth_mm_ = mouth_mm; }

 private:
  Appearance appearance_;
  glm::vec3 mouth_mm_{0.0f};
  std::size_t vertex_count_ = 0;
  std::size_t index_count_ = 0;
  std::uint32_t program_ = 0, section_program_ = 0, vao_ = 0, position_vbo_ = 0, normal_vbo_ = 0, material_vbo_ = 0, ebo_ = 0;
};

}  // namespace vl::render
