// Test and benchmark support for the liner (not part of vl_head): a synthetic roof of the mouth,
// a tongue-like point cloud, and the brute-force reference the liner is judged by.
//
// The synthetic roof stands in for the real palate and teeth until the head exposes them; any
// TriangleSet facing the cavity can replace it (the reference reads only the triangles).
//   TriangleSet roof = testing::synthetic_roof();
//   double sd = testing::signed_distance_mm(roof, p);     // < 0: beyond the roof
//   testing::project_onto_nearest(roof, points);          // the seed's slow method (~40 ms)
//   testing::liner_deviation(liner, roof, 6000);          // the liner vs the roof it was cast on
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"
#include "visemelab/head/liner.hpp"

namespace vl::head::testing {

/// A palate vault and a wall of upper teeth in the head's frame (mm; +x to the viewer's right, +y up, +z
/// forward). Vault: a height field over the inside of the dental arch, y = 9 at its rim (the
/// gum line, on z = -14 - 0.09 x^2) rising to y = 20 along the midline behind z = -32, open at
/// the back (the hard palate's junction with the velum, z = -57); about 44 mm wide and 43 mm
/// long. Teeth: the arch's lingual wall hanging from the rim down to the incisal edges (y = 0
/// at the incisors, 2.5 at the molars), one smooth bulge per tooth (7 per side, widths of the
/// head's upper teeth), continuous with the vault. Open below the teeth. Every triangle faces
/// `facing` (counter-clockwise seen from it): pass the liner's origin.
TriangleSet synthetic_roof(const glm::vec3& facing = {0.0f, 5.0f, -35.0f}, int resolution = 1);

/// synthetic_roof() and a Liner over it with default options, voxel screen on or off, each
/// built once per process (tests and the benchmark share them).
const TriangleSet& shared_roof();
const Liner& shared_liner(bool voxel_screen);

/// Signed distance to the nearest triangle: positive on its front (the cavity side), negative
/// beyond it. At an edge or vertex shared by several nearest triangles, the side is taken from
/// the one whose normal is most nearly along p - closest point (the pseudo-normal test).
double signed_distance_mm(const TriangleSet& roof, const glm::vec3& p);

/// First hit of the ray o + t d (t > 0, d unit) on any triangle, by testing them all.
std::optional<double> first_hit_mm(const TriangleSet& roof, const glm::dvec3& o, const glm::dvec3& d);

/// The seed's first strategy, by brute force: every point beyond its nearest triangle moves to
/// the closest point of that triangle (parallel projection). Returns how many moved.
std::size_t project_onto_nearest(const TriangleSet& roof, std::span<glm::vec3> points);

/// How far the liner strays from the roof it was cast on, in `samples` directions drawn
/// uniformly over the band of the options' ranges (those the liner covers), against the
/// brute-force first hit. A covered direction whose ray misses the roof (a triangle reaching
/// over an edge) counts in over_edge.
struct LinerDeviation {
  double beyond_mm = 0.0;  ///< largest (liner radius - roof's): the liner behind the roof
  double nearer_mm = 0.0;  ///< largest (roof's - liner radius): the liner in front of it
  int compared = 0, over_edge = 0;
};
LinerDeviation liner_deviation(const Liner& liner, const TriangleSet& roof, int samples, std::uint64_t seed = 77);

/// A tongue dorsum as a grid of points: the upper half of an ellipsoid (semi-axes 19 x 12 x
/// 27 mm) centred at (0, -3, -35), `along` x `across` points. Move it with transformed().
std::vector<glm::vec3> tongue_cloud(int along = 50, int across = 50);

/// Points rotated by `angles_deg` (about x, then y, then z, about `pivot`) then translated.
std::vector<glm::vec3> transformed(std::span<const glm::vec3> points, const glm::vec3& pivot,
                                   const glm::vec3& angles_deg, const glm::vec3& shift_mm);

/// How deep p lies inside the closed parts of the head that make the roof (the hard palate's
/// shell, the upper gum band, the upper teeth): 0 outside all of them, else the distance to the
/// surface of the part it is in (inside: an odd number of crossings along a fixed ray). A second
/// reference beside signed_distance_mm, which judges against the roof's inward-facing triangles
/// only and so takes open space next to their edges (between two teeth) for "beyond".
double depth_inside_upper_parts_mm(const Head& head, const glm::vec3& p);

/// The head's tongue vertices for `values` (set order) before the collision pass, and that pass
/// (the head's own liner, mirrored halves as in Head::deform) on any points.
std::vector<glm::vec3> tongue_before_collision(const Head& head, std::span<const double> values);
std::size_t correct_like_the_head(const Head& head, std::span<glm::vec3> points);

}  // namespace vl::head::testing
