// Tongue collision with the palate and upper teeth by a liner (seed section 4.3).
//
// What it is for: after the tongue is deformed, a tongue vertex on the wrong side of the roof of
// the mouth (hard palate + the inner surfaces of the upper teeth) is moved back onto it, so the
// tongue presses against the palate for /t d n l k g/ instead of passing through it.
//
// How (the seed's method): rays from a fixed origin O inside the mouth, at regular longitude
// and latitude steps, stop at their first hit on the roof; the hit points form a regular quad
// mesh, the liner. A point's spherical coordinates about O name its liner cell directly (no
// polygon search). Each cell keeps the roof triangles that a ray through it can meet (nearest
// first), so the last step is exact: the point collides when it is farther from O than the
// roof along its own line to O, and it is corrected along that line onto the roof itself:
//     p := O + r_roof(direction) * direction.
// (Correcting onto the flat quad between four ray hits, as the seed does, leaves points up to
// 0.45 mm beyond the roof where rays graze it behind the incisors; docs/architecture.md.)
// A 32x32x32 voxel grid over the liner's bounding box, classified once, screens the points:
// a voxel nearer O than any roof triangle its directions can meet is skipped without any
// trigonometry, one farther than all of them is corrected without the comparison. The screen
// changes no result.
//
// Frame: the head's (millimetres; +x to the viewer's right facing the head, +y up, +z out of
// the face). Longitude is measured about +y from +z towards +x (-180..180 degrees; 0 straight
// forward, +90 towards +x, +-180 straight back); latitude is the elevation above the x-z plane
// (-90..90, +90 straight up).
//
// Coverage: a point whose line from O meets no roof triangle (the open back or bottom of the
// mouth, a slit between teeth) or whose direction lies outside the angular ranges is never
// moved.
//
//   vl::head::LinerOptions options;
//   options.origin_mm = {0.0f, 5.0f, -35.0f};
//   vl::head::Liner liner(roof, options);            // roof: the palate + teeth triangles
//   std::size_t moved = liner.correct(tongue_points); // points beyond the roof pulled onto it
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/triangle_set.hpp"

namespace vl::head {

struct LinerOptions {
  glm::vec3 origin_mm{0.0f, 5.0f, -35.0f};  ///< O: inside the mouth, below the palate vault
  /// Rays: longitude_steps + 1 by latitude_steps + 1, evenly spaced over the ranges (cells:
  /// longitude_steps by latitude_steps). The defaults give 0.5 degree steps over the front
  /// and top of the mouth (0.25 mm between rays at 30 mm from O). Results do not depend on
  /// the steps (the last step is exact); finer cells have fewer candidate triangles each.
  int longitude_steps = 600;
  int latitude_steps = 260;
  double lon_min_deg = -150.0, lon_max_deg = 150.0;
  double lat_min_deg = -40.0, lat_max_deg = 90.0;
  int voxels_per_axis = 32;  ///< screening grid (seed: 32 x 32 x 32)
  bool voxel_screen = true;  ///< false: every point is tested against the liner (same results)
  /// Throws vl::OptionError naming the field: steps 1..4096, voxels 1..256, longitudes within
  /// -180..180 and latitudes within -90..90 with min < max, a finite origin.
  void validate() const;
};

/// Counts for tests and benchmarks (no effect on results).
struct LinerStats {
  std::size_t rays = 0, rays_hit = 0;
  std::size_t candidates = 0;  ///< entries of the cells' candidate lists (a triangle counts once per cell it reaches)
  std::size_t cells_with_candidates = 0;
  std::size_t single_triangle_cells = 0;  ///< cells whose every direction meets one known triangle first
  std::size_t voxels_inside = 0, voxels_borderline = 0, voxels_outside = 0;
};

class Liner {
 public:
  /// Casts the rays against `roof` and classifies the voxels. Throws vl::OptionError for bad
  /// options, vl::InputError ("roof: ...") for an index out of range or a count not a multiple
  /// of 3.
  Liner(const TriangleSet& roof, const LinerOptions& options);
  ~Liner();
  Liner(Liner&&) noexcept;
  Liner& operator=(Liner&&) noexcept;

  /// Moves every point beyond the roof (by more than 1e-5 mm along its line to O, so a corrected
  /// point rounded to float does not count again: a second pass moves nothing) onto it along
  /// the line towards O; returns how many moved. Points not beyond are not written
  /// (bit-identical).
  std::size_t correct(std::span<glm::vec3> points) const;

  /// The roof's distance from O in the direction of `point` (the first hit of the line from O
  /// through it), if that line meets the roof within the ranges.
  std::optional<double> radius_mm(const glm::vec3& point) const;
  /// Ray (i, j) of the liner: its hit point, if the ray hit the roof. i: 0..longitude_steps,
  /// j: 0..latitude_steps.
  std::optional<glm::vec3> ray_hit_mm(int i, int j) const;
  /// Unit direction of ray (i, j).
  glm::dvec3 ray_direction(int i, int j) const;

  enum class VoxelClass : std::uint8_t { Inside, Borderline, Outside };
  /// Class of the voxel containing `point`; Borderline outside the grid's box.
  VoxelClass voxel_class(const glm::vec3& point) const;

  const LinerOptions& options() const;
  const LinerStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vl::head
