// Test targets and the surface distance of reshape_testing.hpp.
#include "reshape_testing.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "visemelab/head/proximity.hpp"

namespace vl::reshape::testing {
namespace {

using glm::dvec3;

glm::dmat3 rotation_xyz(double ax_deg, double ay_deg, double az_deg) {
  const double k = std::numbers::pi / 180.0;
  const double cx = std::cos(ax_deg * k), sx = std::sin(ax_deg * k), cy = std::cos(ay_deg * k), sy = std::sin(ay_deg * k),
               cz = std::cos(az_deg * k), sz = std::sin(az_deg * k);
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx), ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy), rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  return rz * ry * rx;
}

/// Weight 1 at the centre of an ellipsoid of semi-axes r falling smoothly to 0 at its surface.
double ellipsoid_weight(const dvec3& p, const dvec3& c, const dvec3& r) {
  const double q = glm::dot((p - c) / r, (p - c) / r);
  if (q >= 1.0) return 0.0;
  return (1.0 - q) * (1.0 - q);
}

/// p scaled by `s` about c, by the ellipsoidal weight.
dvec3 feature(const dvec3& p, const dvec3& c, const dvec3& r, double s) { return ellipsoid_weight(p, c, r) * (s - 1.0) * (p - c); }

}  // namespace

TargetMesh outer_skin(const head::Head& head) {
  const head::HeadMesh& m = head.rest();
  const std::vector<head::Region> region = head.vertex_regions();
  const std::vector<float> depth = head.pocket_depths();
  // The contact ring is where the pocket's outer surface begins (pocket depth 1.5: the inner lip
  // runs from the vestibule, 1, to the lips' edge).
  auto outer = [&](std::uint32_t v) { return region[v] == head::Region::Face || (region[v] == head::Region::Lips && depth[v] >= 1.499f); };
  TargetMesh out;
  std::map<std::uint32_t, std::uint32_t> index;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    if (!outer(a) || !outer(b) || !outer(c)) continue;
    for (std::uint32_t v : {a, b, c}) {
      const auto [it, added] = index.try_emplace(v, static_cast<std::uint32_t>(out.positions.size()));
      if (added) out.positions.push_back(dvec3(m.positions_mm[v]));
      out.indices.push_back(it->second);
    }
  }
  return out;
}

TargetMesh subdivided(const TargetMesh& mesh, int levels) {
  TargetMesh cur = mesh;
  for (int l = 0; l < levels; ++l) {
    TargetMesh next;
    next.positions = cur.positions;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, added] = mid.try_emplace({key.first, key.second}, static_cast<std::uint32_t>(next.positions.size()));
      if (added) next.positions.push_back(0.5 * (cur.positions[a] + cur.positions[b]));
      return it->second;
    };
    for (std::size_t t = 0; t + 2 < cur.indices.size(); t += 3) {
      const std::uint32_t a = cur.indices[t], b = cur.indices[t + 1], c = cur.indices[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      for (std::uint32_t v : {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca}) next.indices.push_back(v);
    }
    cur = std::move(next);
  }
  return cur;
}

Deformation gentle_deformation() {
  const glm::dmat3 turn = rotation_xyz(5.0, 8.0, -3.0);
  return [turn](const dvec3& p) {
    dvec3 q = p * dvec3(1.04, 0.97, 1.02);
    q += feature(p, dvec3(0, 30, 8), dvec3(22, 30, 22), 1.15);      // nose
    q += feature(p, dvec3(0, -38, -12), dvec3(30, 25, 30), 1.08);   // chin
    q.x += 1.5 * std::sin(p.y / 40.0);                             // a slight asymmetry
    return turn * q + dvec3(40.0, -250.0, 600.0);
  };
}

Deformation proportioned_deformation() {
  const glm::dmat3 turn = rotation_xyz(-6.0, -12.0, 4.0);
  return [turn](const dvec3& p) {
    dvec3 q = p;
    q += feature(p, dvec3(0, 28, 6), dvec3(24, 34, 26), 1.25);        // nose
    q += feature(p, dvec3(0, -30, -30), dvec3(55, 40, 50), 1.15);     // jaw and chin
    for (double side : {-1.0, 1.0}) q += feature(p, dvec3(side * 40, 20, -35), dvec3(26, 24, 26), 1.10);  // cheeks
    q += feature(p, dvec3(0, 100, -100), dvec3(95, 80, 100), 1.08);   // cranium
    return turn * (1.12 * q) + dvec3(-120.0, 1500.0, -80.0);
  };
}

Target deformed_target(const head::Head& head, const Deformation& d, int levels) {
  Target t;
  t.mesh = subdivided(outer_skin(head), levels);
  for (dvec3& p : t.mesh.positions) p = d(p);
  for (const auto& l : head.landmarks()) t.landmarks.push_back({l.name, d(dvec3(l.position_mm))});
  return t;
}

void add_ball(TargetMesh& mesh, const dvec3& centre, double radius_mm) {
  TargetMesh ball = subdivided(TargetMesh{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                                          {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5}},
                               4);
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const dvec3& p : ball.positions) mesh.positions.push_back(centre + radius_mm * glm::normalize(p));
  for (std::uint32_t v : ball.indices) mesh.indices.push_back(first + v);
}

dvec3 under_the_crown(const head::Head& head, double below_mm) {
  for (const auto& l : head.landmarks())
    if (l.name == "head_top") return dvec3(l.position_mm) - dvec3(0.0, below_mm, 0.0);
  return dvec3(0.0);
}

SurfaceDistance::SurfaceDistance(const TargetMesh& mesh, double max_mm) : mesh_(mesh), cell_mm_(max_mm), max_mm_(max_mm) {
  dvec3 lo(1e300), hi(-1e300);
  for (const dvec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = lo - dvec3(max_mm);
  const dvec3 size = hi - lo + dvec3(2.0 * max_mm);
  nx_ = static_cast<int>(size.x / cell_mm_) + 1;
  ny_ = static_cast<int>(size.y / cell_mm_) + 1;
  nz_ = static_cast<int>(size.z / cell_mm_) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_);
  std::vector<std::vector<std::uint32_t>> bins(cells);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    dvec3 a(1e300), b(-1e300);
    for (int c = 0; c < 3; ++c) {
      a = glm::min(a, mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(c)]]);
      b = glm::max(b, mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(c)]]);
    }
    const glm::ivec3 i0((a - origin_) / cell_mm_), i1((b - origin_) / cell_mm_);
    for (int z = i0.z; z <= i1.z; ++z)
      for (int y = i0.y; y <= i1.y; ++y)
        for (int x = i0.x; x <= i1.x; ++x)
          bins[(static_cast<std::size_t>(z) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(nx_) +
               static_cast<std::size_t>(x)]
              .push_back(static_cast<std::uint32_t>(t));
  }
  start_.push_back(0);
  for (const auto& b : bins) {
    tris_.insert(tris_.end(), b.begin(), b.end());
    start_.push_back(static_cast<std::uint32_t>(tris_.size()));
  }
}

double SurfaceDistance::operator()(const dvec3& p) const {
  // Every triangle within max_mm of p has a bounding box reaching a cell within one of p's.
  const glm::ivec3 c((p - origin_) / cell_mm_);
  double best = max_mm_;
  for (int z = c.z - 1; z <= c.z + 1; ++z)
    for (int y = c.y - 1; y <= c.y + 1; ++y)
      for (int x = c.x - 1; x <= c.x + 1; ++x) {
        if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || z >= nz_) continue;
        const std::size_t cell = (static_cast<std::size_t>(z) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(nx_) +
                                 static_cast<std::size_t>(x);
        for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
          const std::uint32_t t = tris_[k];
          best = std::min(best, head::point_triangle_distance_mm(p, mesh_.positions[mesh_.indices[3 * t]], mesh_.positions[mesh_.indices[3 * t + 1]],
                                               mesh_.positions[mesh_.indices[3 * t + 2]]));
        }
      }
  return best;
}

}  // namespace vl::reshape::testing
