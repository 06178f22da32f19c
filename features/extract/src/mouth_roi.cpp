#include "visemelab/features/mouth_roi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/mat4x4.hpp>

#include "visemelab/common/error.hpp"

namespace vl::features {

MouthRoi synthetic_mouth_roi(const head::Head& head, render::View view, int width_px, int height_px) {
  const head::HeadMesh& mesh = head.neutral();
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < mesh.positions_mm.size(); ++i) {
    if (mesh.materials[i] != head::Material::Lips) continue;
    lo = glm::min(lo, mesh.positions_mm[i]);
    hi = glm::max(hi, mesh.positions_mm[i]);
  }
  if (lo.x > hi.x) throw std::logic_error("synthetic_mouth_roi: the head has no lip vertices");
  const float w = hi.x - lo.x;
  const float x0 = lo.x - 0.1f * w, x1 = hi.x + 0.1f * w;
  const float y0 = lo.y - 0.35f * w, y1 = hi.y + 0.08f * w;
  render::FaceLandmarks marks{head.mouth_centre_mm(), head.eye_centre_mm(false), head.eye_centre_mm(true)};
  const render::Camera cam = render::make_camera(view, marks, static_cast<double>(width_px) / height_px);
  const glm::mat4 m = cam.projection * cam.view;
  double px0 = width_px, px1 = 0, py0 = height_px, py1 = 0;
  for (float x : {x0, x1})
    for (float y : {y0, y1}) {
      const glm::vec4 c = m * glm::vec4(x, y, hi.z, 1.0f);
      const double sx = (c.x / c.w * 0.5 + 0.5) * width_px, sy = (0.5 - c.y / c.w * 0.5) * height_px;
      px0 = std::min(px0, sx), px1 = std::max(px1, sx), py0 = std::min(py0, sy), py1 = std::max(py1, sy);
    }
  const int x = std::clamp(static_cast<int>(std::floor(px0)), 0, width_px - 1);
  const int y = std::clamp(static_cast<int>(std::floor(py0)), 0, height_px - 1);
  int xe = std::clamp(static_cast<int>(std::ceil(px1)), x + 2, width_px);
  int ye = std::clamp(static_cast<int>(std::ceil(py1)), y + 2, height_px);
  // Even sides: the ID render's framebuffer (lip_geometry.hpp) takes even sizes only.
  if ((xe - x) % 2) xe += xe < width_px ? 1 : -1;
  if ((ye - y) % 2) ye += ye < height_px ? 1 : -1;
  return {x, y, xe - x, ye - y};
}

void check_roi_in_frame(const MouthRoi& r, int width_px, int height_px, const std::string& field) {
  if (r.width_px < 8 || r.height_px < 8)
    throw OptionError(field, "the mouth region must be at least 8x8 pixels, got " + std::to_string(r.width_px) + "x" +
                                 std::to_string(r.height_px));
  if (r.x_px < 0 || r.y_px < 0 || r.x_px + r.width_px > width_px || r.y_px + r.height_px > height_px)
    throw OptionError(field, "the mouth region " + std::to_string(r.x_px) + "," + std::to_string(r.y_px) + "," +
                                 std::to_string(r.width_px) + "," + std::to_string(r.height_px) + " is not inside the " +
                                 std::to_string(width_px) + "x" + std::to_string(height_px) + " frame");
}

}  // namespace vl::features
