// A target head's surface as an indexed triangle mesh, read and written with OpenMesh (OBJ, PLY
// or OFF by the file's extension; polygons are split into triangles): a laser scan or a
// modelled head of any size (hundreds of thousands of triangles, seed section 6).
//
//   vl::reshape::TargetMesh t = vl::reshape::read_target_mesh("ann.ply");
//   vl::reshape::write_target_mesh("copy.obj", t);
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

namespace vl::reshape {

struct TargetMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::uint32_t> indices;  ///< 3 per triangle
  std::size_t triangle_count() const { return indices.size() / 3; }
};

/// An unreadable file, an extension other than .obj/.ply/.off, or a file without triangles is an
/// InputError naming the file.
TargetMesh read_target_mesh(const std::filesystem::path& path);
/// Writes the mesh (binary for PLY), atomically; the format follows the extension.
void write_target_mesh(const std::filesystem::path& path, const TargetMesh& mesh);

}  // namespace vl::reshape
