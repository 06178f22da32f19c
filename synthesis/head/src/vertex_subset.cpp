// VertexSubset: Head::deform at a few vertices (see head.hpp). The dependencies are worked out
// once here; deform() then runs the per-vertex code of Head::Impl over the support only, in the
// same order of operations as the full deform (terms and jaw blend, then the lip contact clamp,
// then normals summed over each vertex's triangles in mesh order), so the floats are the same.
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "head_impl.hpp"

namespace vl::head {

VertexSubset::VertexSubset(const Head& head, std::vector<std::uint32_t> vertices)
    : impl_(&head.impl()), vertices_(std::move(vertices)) {
  const Head::Impl& im = *impl_;
  const HeadMesh& mesh = im.base;
  const std::size_t n = mesh.positions_mm.size();
  std::unordered_map<std::uint32_t, std::uint32_t> local;  // mesh vertex -> support_ index
  auto support_index = [&](std::uint32_t v) {
    const auto [it, added] = local.try_emplace(v, static_cast<std::uint32_t>(support_.size()));
    if (added) support_.push_back(v);
    return it->second;
  };
  for (std::uint32_t v : vertices_) {
    if (v >= n) throw std::out_of_range("VertexSubset: vertex " + std::to_string(v) + " is not a vertex of the head (it has " + std::to_string(n) + ")");
    slot_.push_back(support_index(v));
  }
  // Normals of the distinct chosen vertices (support_ 0..chosen-1): compute_normals adds a
  // triangle's face normal to each of its corners, triangles in mesh order.
  const std::size_t chosen = support_.size();
  std::vector<std::vector<std::uint32_t>> triangles_of(chosen);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (std::size_t c = 0; c < 3; ++c)
      if (const auto it = local.find(mesh.indices[3 * t + c]); it != local.end() && it->second < chosen)
        triangles_of[it->second].push_back(static_cast<std::uint32_t>(t));
  normal_start_.push_back(0);
  for (const auto& tris : triangles_of) {
    for (std::uint32_t t : tris)
      for (std::size_t c = 0; c < 3; ++c) normal_corners_.push_back(support_index(mesh.indices[3 * t + c]));
    normal_start_.push_back(static_cast<std::uint32_t>(normal_corners_.size()));
  }
  // The lip contact clamp of every lower-lip vertex in the support reads its column's upper-lip
  // vertices (never clamped themselves, so they need nothing further).
  const std::size_t stride = im.lip_contact_stride;
  std::unordered_map<std::uint32_t, std::size_t> contact_slot;  // column -> contact_ index
  const std::size_t supported = support_.size();
  for (std::size_t s = 0; s < supported; ++s)
    for (std::size_t k = 0; k < im.lip_contact_lower.size(); ++k) {
      if (im.lip_contact_lower[k] != support_[s]) continue;
      const std::uint32_t column = static_cast<std::uint32_t>(k / stride);
      const auto [it, added] = contact_slot.try_emplace(column, contact_.size());
      if (added) contact_.push_back({column, {}, {}});
      contact_[it->second].lower.push_back(static_cast<std::uint32_t>(s));
    }
  for (ContactColumn& col : contact_)
    for (std::size_t k = 0; k < stride; ++k) col.upper.push_back(support_index(im.lip_contact_upper[col.column * stride + k]));
  // Tongue collision is per vertex (a point and the fixed liner), so the support's tongue
  // vertices need nothing else.
  const Range tongue = im.part_vertices[static_cast<std::size_t>(Part::Tongue)];
  for (std::size_t s = 0; s < support_.size(); ++s)
    if (support_[s] >= tongue.begin && support_[s] < tongue.end) tongue_.push_back(static_cast<std::uint32_t>(s));
}

void VertexSubset::deform(std::span<const double> values, SubsetMesh& out) const {
  const Head::Impl& im = *impl_;
  const Head::Impl::FrameValues f = im.frame_values(im.to_params(values));
  auto& pos = out.support_mm;
  pos.resize(support_.size());
  if (im.any_sided) {
    for (std::size_t s = 0; s < support_.size(); ++s) pos[s] = im.deformed_vertex_as<true>(support_[s], f);
  } else {
    for (std::size_t s = 0; s < support_.size(); ++s) pos[s] = im.deformed_vertex_as<false>(support_[s], f);
  }
  std::vector<glm::vec3>& upper = out.normals;  // scratch until the normals are written
  auto contact = [&] {
    for (const ContactColumn& col : contact_) {
      upper.resize(col.upper.size());
      for (std::size_t k = 0; k < col.upper.size(); ++k) upper[k] = pos[col.upper[k]];
      for (std::uint32_t s : col.lower) pos[s] = im.lip_contact_clamped(pos[s], upper.data(), col.column);
    }
  };
  contact();
  for (const std::uint32_t s : tongue_) im.apply_tongue_collision(std::span<glm::vec3>(&pos[s], 1));
  if (im.shape) {
    // Another talker's shape: carried over, then the lip contact on its lips (as Head::deform).
    for (std::size_t s = 0; s < support_.size(); ++s) pos[s] = im.carried(support_[s], pos[s]);
    contact();
  }
  out.positions_mm.resize(vertices_.size());
  out.normals.resize(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const std::uint32_t s = slot_[i];
    glm::vec3 sum(0.0f);
    for (std::uint32_t c = normal_start_[s]; c < normal_start_[s + 1]; c += 3)
      sum += face_normal(pos[normal_corners_[c]], pos[normal_corners_[c + 1]], pos[normal_corners_[c + 2]]);
    out.positions_mm[i] = pos[s];
    out.normals[i] = unit_normal(sum);
  }
}

}  // namespace vl::head
