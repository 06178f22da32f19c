// The sculpted outer surface of the head as a signed distance function (negative inside).
//
// The shape is a smooth union of ellipsoids and tapered capsules placed at typical adult
// dimensions (docs/architecture.md, "Typical adult dimensions"): chin to brow ~120 mm, chin to
// top of head ~230 mm, breadth ~150 mm, mouth ~50 mm wide with corners below the pupils. The
// eye openings are carved out so that the eyeballs (parts.cpp) show through; the lips are not
// part of this function: skin.cpp builds them explicitly and joins this surface at the
// vermilion border. Vertices are placed by casting rays from a point inside the head
// (project_to_surface), so the union is kept star-shaped from that point.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "head_impl.hpp"

namespace vl::head {
namespace {

using glm::dvec3;

double ellipsoid(const dvec3& p, const dvec3& r) {  // bound by Quilez; exact on the surface
  const double k0 = glm::length(p / r);
  const double k1 = glm::length(p / (r * r));
  return k1 > 0.0 ? k0 * (k0 - 1.0) / k1 : -std::min({r.x, r.y, r.z});
}

double capsule(const dvec3& p, const dvec3& a, const dvec3& b, double ra, double rb) {
  const dvec3 pa = p - a, ba = b - a;
  const double h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0, 1.0);
  return glm::length(pa - ba * h) - (ra + (rb - ra) * h);
}

double smin(double a, double b, double k) {  // polynomial smooth minimum (blend radius k)
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

dvec3 mirror_x(dvec3 p) { p.x = std::abs(p.x); return p; }

}  // namespace

double head_sdf(const dvec3& p) {
  const dvec3 q = mirror_x(p);  // the sculpt is symmetric; features are placed at +x
  // Cranium and face masses.
  double d = ellipsoid(p - dvec3(0, 92, -98), dvec3(74, 88, 92));
  d = smin(d, ellipsoid(p - dvec3(0, 30, -58), dvec3(60, 60, 56)), 14);
  d = smin(d, ellipsoid(p - dvec3(0, -12, -52), dvec3(43, 37, 51)), 12);     // lower face, jaw
  d = smin(d, ellipsoid(p - dvec3(0, -1, -29), dvec3(33, 24, 31)), 9);       // muzzle round the mouth
  d = smin(d, ellipsoid(p - dvec3(0, -34, -13), dvec3(16, 13, 15)), 10);     // chin
  d = smin(d, ellipsoid(q - dvec3(38, 24, -36), dvec3(18, 17, 20)), 12);     // cheeks
  d = smin(d, ellipsoid(q - dvec3(44, 44, -38), dvec3(15, 9, 17)), 12);     // cheekbones
  d = smin(d, ellipsoid(p - dvec3(0, 77, -33), dvec3(54, 12, 25)), 10);      // brow ridge
  d = smin(d, ellipsoid(q - dvec3(31, 62, -25), dvec3(16, 11, 11)), 6);      // eyelids over the eyeball
  // Nose: bridge, tip, alae, columella.
  double nose = capsule(p, dvec3(0, 66, -11), dvec3(0, 35, 12), 7.0, 7.5);
  nose = smin(nose, ellipsoid(p - dvec3(0, 29.5, 14), dvec3(8.5, 8, 8)), 5);
  nose = smin(nose, ellipsoid(q - dvec3(11, 21, 1), dvec3(7, 6, 7)), 7);
  nose = smin(nose, capsule(p, dvec3(0, 24, 12), dvec3(0, 18, 6), 4.5, 4.0), 6);
  nose = smin(nose, ellipsoid(p - dvec3(0, 20, 1), dvec3(14, 5, 8)), 6);  // nose base (no nostril undercuts)
  d = smin(d, nose, 8);
  // Philtrum ridges above the Cupid's bow peaks (broad: the mesh is ~1 mm here).
  d = smin(d, capsule(q, dvec3(4.5, 10, 1.0), dvec3(3.5, 16, 3.5), 2.2, 2.2), 5);
  // Ears (kept flat so rays from the head centre still see every point).
  d = smin(d, ellipsoid(q - dvec3(72, 40, -100), dvec3(7, 26, 15)), 9);
  // Neck stub with a flat bottom.
  double neck = capsule(p, dvec3(0, -160, -84), dvec3(0, 10, -88), 47, 47);
  neck = smax(neck, -(p.y + 112.0), 12);  // rounded bottom edge
  d = smin(d, neck, 18);
  // Eye openings (palpebral fissures): almond-shaped carve through the lids.
  d = smax(d, -ellipsoid(q - dvec3(32, 62, -14), dvec3(13, 5.5, 13)), 3);
  return d;
}

dvec3 project_to_surface(const dvec3& origin, const dvec3& dir) {
  // March inward from outside the head until inside, then bisect: the outermost crossing.
  double r_out = 260.0;
  double r = r_out;
  while (r > 0.0) {
    const double d = head_sdf(origin + dir * r);
    if (d < 0.0) break;
    r_out = r;
    r -= std::clamp(0.6 * d, 0.25, 8.0);
  }
  double lo = std::max(r, 0.0), hi = r_out;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (head_sdf(origin + dir * mid) < 0.0 ? lo : hi) = mid;
  }
  return origin + dir * (0.5 * (lo + hi));
}

}  // namespace vl::head
