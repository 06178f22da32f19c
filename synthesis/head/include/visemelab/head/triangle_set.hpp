// A fixed surface as an indexed triangle set (the roof of the mouth for collision handling and
// synthetic EPG; any roof a test builds): positions in head coordinates (mm), 3 indices per
// triangle, counter-clockwise seen from the side the surface faces (for the roof: into the
// mouth, the side the liner's origin is on).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace vl::head {

struct TriangleSet {
  std::vector<glm::vec3> positions_mm;
  std::vector<std::uint32_t> indices;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace vl::head
