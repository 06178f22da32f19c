// The cube-map binning and ray casting of spherical_projection.hpp.
//
// A direction d belongs to the cube face of its largest |d_k| and has face coordinates
// (d_a, d_b) / |d_k|, a, b the other two axes. A triangle whose corners, seen from the centre,
// are all within 30 degrees of one another has every direction it covers within 30 degrees of
// each corner; a direction is within 54.8 degrees of its face's axis, so the corners are then all
// in front of every face the triangle reaches (less than 90 degrees from its axis), where their
// gnomonic images bound it. Wider triangles (none on a fine scan) are tested by every ray.
#include "visemelab/reshape/spherical_projection.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "visemelab/head/triangle_set.hpp"

namespace vl::reshape {
namespace {

constexpr double kCos30 = 0.8660254037844387;

}  // namespace

std::size_t SphericalProjection::cell_of(const glm::dvec3& d) const {
  const glm::dvec3 ad = glm::abs(d);
  const int k = ad.x >= ad.y && ad.x >= ad.z ? 0 : ad.y >= ad.z ? 1 : 2;
  const int face = 2 * k + (d[k] < 0.0 ? 1 : 0);
  const double u = d[(k + 1) % 3] / ad[k], v = d[(k + 2) % 3] / ad[k];
  const int i = std::clamp(static_cast<int>((u + 1.0) * 0.5 * cells_), 0, cells_ - 1);
  const int j = std::clamp(static_cast<int>((v + 1.0) * 0.5 * cells_), 0, cells_ - 1);
  return static_cast<std::size_t>((face * cells_ + j) * cells_ + i);
}

SphericalProjection::SphericalProjection(const TargetMesh& mesh, const glm::dvec3& centre, int cells_per_face)
    : mesh_(mesh), centre_(centre) {
  const std::size_t nt = mesh.triangle_count();
  cells_ = cells_per_face > 0 ? cells_per_face : std::clamp(static_cast<int>(std::sqrt(static_cast<double>(nt) / 12.0)), 8, 512);
  const std::size_t ncells = 6u * static_cast<std::size_t>(cells_) * static_cast<std::size_t>(cells_);
  struct Box { std::uint32_t triangle; int face, i0, i1, j0, j1; };
  std::vector<Box> boxes;
  boxes.reserve(nt + nt / 4);
  std::vector<glm::dvec3> dir(mesh.positions.size());
  for (std::size_t v = 0; v < dir.size(); ++v) {
    const glm::dvec3 r = mesh.positions[v] - centre;
    const double len = glm::length(r);
    dir[v] = len > 0.0 ? r / len : glm::dvec3(0.0, 0.0, 1.0);
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const glm::dvec3 n[3] = {dir[mesh.indices[3 * t]], dir[mesh.indices[3 * t + 1]], dir[mesh.indices[3 * t + 2]]};
    if (glm::dot(n[0], n[1]) < kCos30 || glm::dot(n[1], n[2]) < kCos30 || glm::dot(n[0], n[2]) < kCos30) {
      wide_.push_back(static_cast<std::uint32_t>(t));
      continue;
    }
    for (int face = 0; face < 6; ++face) {
      const int k = face / 2;
      const double sign = face % 2 ? -1.0 : 1.0;
      if (sign * n[0][k] <= 0.0 || sign * n[1][k] <= 0.0 || sign * n[2][k] <= 0.0) continue;
      double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
      for (const glm::dvec3& d : n) {
        const double u = d[(k + 1) % 3] / (sign * d[k]), v = d[(k + 2) % 3] / (sign * d[k]);
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
        v0 = std::min(v0, v);
        v1 = std::max(v1, v);
      }
      if (u1 < -1.0 || u0 > 1.0 || v1 < -1.0 || v0 > 1.0) continue;
      // The cells are widened by one step so that rounding at a cell edge loses nothing.
      auto index = [&](double x) { return static_cast<int>(std::floor((x + 1.0) * 0.5 * cells_)); };
      boxes.push_back({static_cast<std::uint32_t>(t), face, std::max(0, index(u0) - 1), std::min(cells_ - 1, index(u1) + 1),
                       std::max(0, index(v0) - 1), std::min(cells_ - 1, index(v1) + 1)});
    }
  }
  cell_start_.assign(ncells + 1, 0);
  for (const Box& b : boxes)
    for (int j = b.j0; j <= b.j1; ++j)
      for (int i = b.i0; i <= b.i1; ++i) ++cell_start_[static_cast<std::size_t>((b.face * cells_ + j) * cells_ + i) + 1];
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_triangles_.resize(cell_start_[ncells]);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const Box& b : boxes)
    for (int j = b.j0; j <= b.j1; ++j)
      for (int i = b.i0; i <= b.i1; ++i) cell_triangles_[fill[static_cast<std::size_t>((b.face * cells_ + j) * cells_ + i)]++] = b.triangle;
}

RayCrossings SphericalProjection::cast(const glm::dvec3& direction) const {
  const glm::dvec3 d = glm::normalize(direction);
  const std::size_t cell = cell_of(d);
  thread_local std::vector<double> ts;
  ts.clear();
  RayCrossings out;
  auto test = [&](std::uint32_t t) {
    const glm::dvec3& a = mesh_.positions[mesh_.indices[3 * t]];
    const glm::dvec3& b = mesh_.positions[mesh_.indices[3 * t + 1]];
    const glm::dvec3& c = mesh_.positions[mesh_.indices[3 * t + 2]];
    // Moller-Trumbore with the barycentric bounds widened by 1e-9, so a ray through an edge
    // shared by two triangles cannot slip between them (vl::head::ray_triangle_hit).
    const std::optional<head::RayTriangleHit> hit = head::ray_triangle_hit(centre_, d, a, b, c);
    if (!hit) return;
    const double dist = hit->distance, u = hit->u, v = hit->v;
    ts.push_back(dist);
    if (!out.outermost || dist > out.outermost->distance) {
      const double cu = std::clamp(u, 0.0, 1.0), cv = std::clamp(v, 0.0, 1.0 - std::clamp(u, 0.0, 1.0));
      out.outermost = SurfaceHit{t, glm::dvec3(1.0 - cu - cv, cu, cv), centre_ + dist * d, dist};
    }
  };
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) test(cell_triangles_[k]);
  for (std::uint32_t t : wide_) test(t);
  // Hits closer together than a micrometre are one surface point (a ray through a shared edge
  // or vertex meets every triangle there).
  std::sort(ts.begin(), ts.end());
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (k == 0 || ts[k] - ts[k - 1] > 1e-3) ++out.crossings;
  return out;
}

}  // namespace vl::reshape
