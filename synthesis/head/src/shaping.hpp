// Shaping functions shared by the procedural head's builders (skin, parts, palate, fields).
#pragma once
#include <algorithm>

namespace vl::head::shaping {

/// Hermite step: 0 at x <= e0, 1 at x >= e1 (e0 > e1 runs the other way), C1-smooth between.
inline double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace vl::head::shaping
