#include "test_meshes.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace vl::render::testing {

namespace {
const glm::vec3 kCentre{0.0f, 35.0f, -70.0f};
constexpr float kRadius_mm = 80.0f;
}  // namespace

head::HeadMesh sphere_head(int rings, int segments) {
  head::HeadMesh mesh;
  const float pi = 3.14159265f;
  for (int r = 0; r <= rings; ++r) {
    const float polar = pi * static_cast<float>(r) / rings;  // from +y down
    for (int s = 0; s <= segments; ++s) {
      const float azimuth = 2.0f * pi * static_cast<float>(s) / segments;  // from +z
      const glm::vec3 n{std::sin(polar) * std::sin(azimuth), std::cos(polar), std::sin(polar) * std::cos(azimuth)};
      const glm::vec3 p = kCentre + kRadius_mm * n;
      mesh.positions_mm.push_back(p);
      mesh.normals.push_back(n);
      head::Material m = head::Material::Skin;
      if (p.z > 0.0f && std::abs(p.x) < 25.0f && std::abs(p.y) < 8.0f) m = head::Material::Lips;
      if (glm::length(glm::vec2(std::abs(p.x) - 32.0f, p.y - 70.0f)) < 9.0f && p.z > -40.0f) m = head::Material::Iris;
      mesh.materials.push_back(m);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = r * row + s, b = a + row, c = b + 1, d = a + 1;
      // Counter-clockwise seen from outside.
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

FaceLandmarks sphere_head_landmarks() {
  FaceLandmarks marks;
  marks.mouth_centre_mm = {0.0f, 0.0f, 2.0f};
  marks.left_eye_mm = {-32.0f, 70.0f, -10.0f};
  marks.right_eye_mm = {32.0f, 70.0f, -10.0f};
  return marks;
}

}  // namespace vl::render::testing
