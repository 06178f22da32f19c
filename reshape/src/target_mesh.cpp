// Target meshes through OpenMesh's readers and writers (target_mesh.hpp).
#include "visemelab/reshape/target_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl::reshape {
namespace {

// Double-precision points: a scan in metres keeps its millimetres.
struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

std::string extension_of(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

void check_extension(const std::filesystem::path& path) {
  const std::string e = extension_of(path);
  if (e != ".obj" && e != ".ply" && e != ".off")
    throw InputError(path.string(), "is not a mesh file this reads (.obj, .ply or .off), its extension is '" + e + "'");
}

}  // namespace

TargetMesh read_target_mesh(const std::filesystem::path& path) {
  check_extension(path);
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string(), "no such file");
  Mesh mesh;
  OpenMesh::IO::Options opt;
  if (!OpenMesh::IO::read_mesh(mesh, path.string(), opt)) throw InputError(path.string(), "OpenMesh could not read it as a mesh");
  TargetMesh out;
  out.positions.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  out.indices.reserve(3 * mesh.n_faces());
  for (const auto fh : mesh.faces())
    for (const auto vh : mesh.fv_range(fh)) out.indices.push_back(static_cast<std::uint32_t>(vh.idx()));
  if (out.indices.empty()) throw InputError(path.string(), "has no triangles");
  return out;
}

void write_target_mesh(const std::filesystem::path& path, const TargetMesh& target) {
  check_extension(path);
  Mesh mesh;
  std::vector<Mesh::VertexHandle> vh;
  vh.reserve(target.positions.size());
  for (const glm::dvec3& p : target.positions) vh.push_back(mesh.add_vertex(Mesh::Point(p.x, p.y, p.z)));
  for (std::size_t t = 0; t + 2 < target.indices.size(); t += 3)
    mesh.add_face(vh[target.indices[t]], vh[target.indices[t + 1]], vh[target.indices[t + 2]]);
  // OpenMesh picks the writer by the name's extension: write to a temporary of the same
  // extension beside the target, then rename it into place.
  const std::filesystem::path temp =
      path.parent_path() / (path.stem().string() + ".partial-" + std::to_string(::getpid()) + path.extension().string());
  OpenMesh::IO::Options opt;
  if (extension_of(path) == ".ply") opt += OpenMesh::IO::Options::Binary;
  omlog().disable();  // its writers announce every file on stdout
  if (!OpenMesh::IO::write_mesh(mesh, temp.string(), opt, 17)) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw InputError(path.string(), "OpenMesh could not write it");
  }
  commit_file(temp, path);
}

}  // namespace vl::reshape
