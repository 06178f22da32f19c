// The docs' reshape triptych (seed section 6, Figure 14): the canonical head, a target head
// and the canonical head reshaped to it, side by side, three-quarter view, each at rest.
// The target is the differently proportioned head of the reshape tests at scan resolution
// (reshape_testing.hpp: 555,264 triangles, drawn as one grey skin), in the talker's frame.
//   build/render/vl_reshape_triptych docs/head-reshape-triptych.png
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>

#include "reshape_testing.hpp"
#include "visemelab/render/camera.hpp"
#include "visemelab/render/frame_target.hpp"
#include "visemelab/render/gl_context.hpp"
#include "visemelab/render/head_renderer.hpp"
#include "visemelab/render/image.hpp"
#include "visemelab/reshape/reshape.hpp"

namespace {

namespace rs = vl::reshape;

vl::render::Image draw(const vl::head::HeadMesh& mesh, const vl::render::FaceLandmarks& marks, int size_px) {
  vl::render::FrameTarget target(size_px, size_px);
  vl::render::HeadRenderer renderer(mesh);
  renderer.set_mouth_centre(marks.mouth_centre_mm);
  target.bind();
  renderer.draw(vl::render::make_camera(vl::render::View::ThreeQuarter, marks, 1.0), size_px, size_px);
  return target.read();
}

vl::render::FaceLandmarks marks_of(const vl::head::Head& h) {
  vl::render::FaceLandmarks m;
  m.mouth_centre_mm = h.mouth_centre_mm();
  m.left_eye_mm = h.eye_centre_mm(false);
  m.right_eye_mm = h.eye_centre_mm(true);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vl_reshape_triptych OUT.png\n");
    return 2;
  }
  const vl::ParameterSet set = vl::ParameterSet::load(vl::ParameterSet::bundled_path("baseline"));
  const vl::head::Head canonical(set);
  const rs::testing::Target target = rs::testing::deformed_target(canonical, rs::testing::proportioned_deformation(), 2);
  const rs::ReshapeResult r = rs::reshape(canonical, target.mesh, target.landmarks, {"target", "landmarks"});
  auto shape = std::make_shared<vl::head::HeadShape>();
  shape->positions_mm = r.positions_mm;
  shape->topology_sha256 = canonical.topology_sha256();
  vl::head::HeadOptions options;
  options.shape = shape;
  const vl::head::Head talker(set, options);

  // The target as a drawable mesh of skin, moved into the talker's frame.
  vl::head::HeadMesh scan;
  for (const glm::dvec3& p : target.mesh.positions) scan.positions_mm.push_back(glm::vec3(r.target_to_head.apply(p)));
  scan.indices = target.mesh.indices;
  scan.materials.assign(scan.positions_mm.size(), vl::head::Material::Skin);
  scan.normals.assign(scan.positions_mm.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < scan.indices.size(); t += 3) {
    const glm::vec3 &a = scan.positions_mm[scan.indices[t]], &b = scan.positions_mm[scan.indices[t + 1]], &c = scan.positions_mm[scan.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) scan.normals[scan.indices[t + static_cast<std::size_t>(k)]] += n;
  }
  for (glm::vec3& n : scan.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);

  vl::render::OffscreenContext gl;
  const int size = 400;
  // One camera for the target and the talker (the talker's landmarks; the target's are the
  // same points), the canonical head framed by its own: each head fills its tile alike.
  const vl::render::Image a = draw(canonical.neutral(), marks_of(canonical), size);
  const vl::render::Image b = draw(scan, marks_of(talker), size);
  const vl::render::Image c = draw(talker.neutral(), marks_of(talker), size);
  vl::render::Image out;
  out.width_px = 3 * size;
  out.height_px = size;
  out.rgb.resize(static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px) * 3);
  const vl::render::Image* tiles[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        for (int ch = 0; ch < 3; ++ch)
          out.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width_px) + static_cast<std::size_t>(k * size + x)) * 3 +
                  static_cast<std::size_t>(ch)] = tiles[k]->rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 3 +
                                                              static_cast<std::size_t>(ch)];
  vl::render::write_png(argv[1], out);
  std::fprintf(stderr, "reshape triptych: target %zu triangles, size ratio %.3f, landmarks within %.3f mm -> %s\n",
               target.mesh.triangle_count(), r.size_ratio, r.landmark_max_error_mm, argv[1]);
  return 0;
}
