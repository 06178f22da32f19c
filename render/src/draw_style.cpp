#include "visemelab/render/draw_style.hpp"

#include <cmath>
#include <string>

#include "visemelab/common/error.hpp"

namespace vl::render {
namespace {
bool unit(float v) { return std::isfinite(v) && v >= 0.0f && v <= 1.0f; }
bool unit(const glm::vec3& c) { return unit(c.r) && unit(c.g) && unit(c.b); }
}  // namespace

void DrawStyle::validate() const {
  for (std::size_t m = 0; m < opacity.size(); ++m) {
    if (!unit(opacity[m])) {
      throw OptionError("opacity", "material " + std::to_string(m) + ": must be 0..1, got " + std::to_string(opacity[m]));
    }
  }
  if (!unit(highlight_srgb)) throw OptionError("highlight_srgb", "each channel must be 0..1");
  for (std::size_t k = 0; k < marks.size(); ++k) {
    const PointMark& mark = marks[k];
    if (!unit(mark.fill_srgb) || !unit(mark.outline_srgb)) {
      throw OptionError("marks", "mark " + std::to_string(k) + ": colours must be 0..1 per channel");
    }
    if (!(mark.diameter_px >= 1.0f && mark.diameter_px <= 64.0f)) {
      throw OptionError("marks", "mark " + std::to_string(k) + ": diameter must be 1..64 px, got " + std::to_string(mark.diameter_px));
    }
  }
}

}  // namespace vl::render
