// The mouth checks of head_checks.hpp, moved here from head_test so that the reshaped talkers'
// tests judge their heads by the same code.
#include "head_checks.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "head_impl.hpp"

namespace vl::head::testing {
namespace {

const Range& part_of(const Head& head, Part p) { return head.impl().part_vertices[static_cast<std::size_t>(p)]; }
const Range& part_tris_of(const Head& head, Part p) { return head.impl().part_triangles[static_cast<std::size_t>(p)]; }

}  // namespace

bool is_lip_vertex(const Head& head, const HeadMesh& m, std::uint32_t i, bool upper, float half_width, bool front_only) {
  const VertexInfo& v = head.impl().info[i];
  if (v.part != Part::Skin) return false;
  const bool front = v.zone == Zone::Contact || v.zone == Zone::OuterLip;
  const bool lip = front || v.zone == Zone::InnerLip || v.zone == Zone::Border;
  if (!(front_only ? front : lip)) return false;
  const float s = std::sin(v.phi);
  if (upper ? s < 0.3f : s > -0.3f) return false;
  return std::abs(m.positions_mm[i].x) <= half_width;
}
std::vector<glm::vec3> lip_points(const Head& head, const HeadMesh& m, bool upper, float half_width, bool front_only) {
  std::vector<glm::vec3> out;
  for (std::uint32_t i = part_of(head, Part::Skin).begin; i < part_of(head, Part::Skin).end; ++i)
    if (is_lip_vertex(head, m, i, upper, half_width, front_only)) out.push_back(m.positions_mm[i]);
  return out;
}
std::vector<std::array<glm::vec3, 3>> lip_triangles(const Head& head, const HeadMesh& m, bool upper, float half_width) {
  std::vector<std::array<glm::vec3, 3>> out;
  const Range tr = part_tris_of(head, Part::Skin);
  for (std::uint32_t t = tr.begin; t < tr.end; ++t) {
    const std::uint32_t* idx = &m.indices[3 * t];
    if (is_lip_vertex(head, m, idx[0], upper, half_width, false) && is_lip_vertex(head, m, idx[1], upper, half_width, false) &&
        is_lip_vertex(head, m, idx[2], upper, half_width, false))
      out.push_back({m.positions_mm[idx[0]], m.positions_mm[idx[1]], m.positions_mm[idx[2]]});
  }
  return out;
}
float point_triangle_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::distance(p, a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::distance(p, b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::distance(p, a + ab * (d1 / (d1 - d3)));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::distance(p, c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::distance(p, a + ac * (d2 / (d2 - d6)));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return glm::distance(p, b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const float denom = 1.0f / (va + vb + vc);
  return glm::distance(p, a + ab * (vb * denom) + ac * (vc * denom));
}

LipOverlap lip_overlap(const Head& head, const HeadMesh& m) {
  const auto up = lip_points(head, m, true, 12.0f, true), lo = lip_points(head, m, false, 12.0f, true);
  LipOverlap r;
  for (const auto& b : lo)
    for (const auto& a : up)
      if (std::abs(a.x - b.x) < 0.75f && std::abs(a.z - b.z) < 0.75f && b.y - a.y > r.worst_mm) {
        r.worst_mm = b.y - a.y;
        r.upper = a;
        r.lower = b;
      }
  return r;
}
float max_midline_gap_mm(const Head& head, const HeadMesh& m) {
  const SkinLayout& L = head.impl().skin;
  const auto up_tris = lip_triangles(head, m, true, 13.0f);
  float worst = 0.0f;
  for (int j = L.columns / 2 + 1; j < L.columns; ++j) {
    if (std::abs(m.positions_mm[L.ring_vertex(L.contact_ring, j)].x) > 10.0f) continue;
    float best = 1e9f;
    for (int r = L.contact_ring; r < L.border_ring; ++r) {
      const glm::vec3 b = m.positions_mm[L.ring_vertex(r, j)];
      for (const auto& t : up_tris) best = std::min(best, point_triangle_distance(b, t[0], t[1], t[2]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

float incisor_gap(const Head& head, const HeadMesh& m) {
  float upper_edge = 1e9f, lower_edge = -1e9f;
  for (std::uint32_t i = part_of(head, Part::UpperTeeth).begin; i < part_of(head, Part::UpperTeeth).end; ++i)
    if (std::abs(m.positions_mm[i].x) < 8.0f) upper_edge = std::min(upper_edge, m.positions_mm[i].y);
  for (std::uint32_t i = part_of(head, Part::LowerTeeth).begin; i < part_of(head, Part::LowerTeeth).end; ++i)
    if (std::abs(m.positions_mm[i].x) < 6.0f) lower_edge = std::max(lower_edge, m.positions_mm[i].y);
  return upper_edge - lower_edge;
}

std::size_t teeth_inside_skin(const Head& head, const HeadMesh& m, std::string* where) {
  const Range st = part_tris_of(head, Part::Skin);
  constexpr float cell = 2.0f, x0 = -100.0f, y0 = -130.0f;
  constexpr int nx = 100, ny = 170;
  std::vector<std::vector<std::uint32_t>> grid(nx * ny);
  for (std::uint32_t t = st.begin; t < st.end; ++t) {
    const glm::vec3 a = m.positions_mm[m.indices[3 * t]], b = m.positions_mm[m.indices[3 * t + 1]], c = m.positions_mm[m.indices[3 * t + 2]];
    if (std::max({a.z, b.z, c.z}) < -80.0f) continue;
    const int i0 = std::clamp(static_cast<int>((std::min({a.x, b.x, c.x}) - x0) / cell), 0, nx - 1);
    const int i1 = std::clamp(static_cast<int>((std::max({a.x, b.x, c.x}) - x0) / cell), 0, nx - 1);
    const int j0 = std::clamp(static_cast<int>((std::min({a.y, b.y, c.y}) - y0) / cell), 0, ny - 1);
    const int j1 = std::clamp(static_cast<int>((std::max({a.y, b.y, c.y}) - y0) / cell), 0, ny - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) grid[static_cast<std::size_t>(j * nx + i)].push_back(t);
  }
  std::size_t inside = 0;
  for (Part p : {Part::UpperTeeth, Part::LowerTeeth, Part::UpperGums, Part::LowerGums})
    for (std::uint32_t v = part_of(head, p).begin; v < part_of(head, p).end; ++v) {
      // Gums count only in front (z > -25 mm: behind the lips); further back their roots may
      // run into the cavity wall, which no camera sees.
      const bool gum = p == Part::UpperGums || p == Part::LowerGums;
      if (gum && head.impl().base.positions_mm[v].z < -25.0f) continue;
      // A tiny irrational offset keeps the ray off mesh edges and vertices.
      const glm::vec3 o = m.positions_mm[v] + glm::vec3(1.3e-4f, 1.7e-4f, 0.0f);
      const int i = static_cast<int>((o.x - x0) / cell), j = static_cast<int>((o.y - y0) / cell);
      if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
      int crossings = 0;
      for (std::uint32_t t : grid[static_cast<std::size_t>(j * nx + i)]) {
        const glm::vec3 a = m.positions_mm[m.indices[3 * t]], b = m.positions_mm[m.indices[3 * t + 1]], c = m.positions_mm[m.indices[3 * t + 2]];
        const float d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        if (d == 0.0f) continue;
        const float wb = ((o.x - a.x) * (c.y - a.y) - (o.y - a.y) * (c.x - a.x)) / d;
        const float wc = ((b.x - a.x) * (o.y - a.y) - (b.y - a.y) * (o.x - a.x)) / d;
        if (wb < 0.0f || wc < 0.0f || wb + wc > 1.0f) continue;
        if (a.z + wb * (b.z - a.z) + wc * (c.z - a.z) > o.z) ++crossings;
      }
      if (crossings % 2 == 1) {
        if (where && inside == 0) {
          const glm::vec3 q = m.positions_mm[v];
          *where = "(" + std::to_string(q.x) + ", " + std::to_string(q.y) + ", " + std::to_string(q.z) + ")";
        }
        ++inside;
      }
    }
  return inside;
}


float worst_closure_slice_mm(const Head& head, const HeadMesh& m) {
  const auto lo = lip_points(head, m, false, 12.0f, true);
  const auto up_tris = lip_triangles(head, m, true, 13.0f);
  float worst = 0.0f;
  for (float x0 = -10.0f; x0 < 10.0f; x0 += 2.0f) {
    float best = 1e9f;
    for (const auto& b : lo) {
      if (b.x < x0 || b.x > x0 + 2.0f) continue;
      for (const auto& t : up_tris) best = std::min(best, point_triangle_distance(b, t[0], t[1], t[2]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace vl::head::testing
