// Tongue collision with the palate and upper teeth by a liner (seed section 4.3).
//
// What it is for: after the tongue is deformed, a tongue vertex on the wrong side of the roof of
// the mouth (hard palate + the inner surfaces of the upper teeth) is moved back onto it, so the
// tongue presses against the palate for /t d n l k g/ instead of passing through it.
//
// How (the seed's method): rays from a fixed origin O inside the mouth, at regular longitude
// and latitude steps, stop at their first hit on the roof; the hit points form a regular quad
// mesh, the liner. A point's spherical coordinates about O name its liner cell directly (no
// polygon search); the point collides when it is farther from O than the liner in its own
// direction, and it is corrected along the line towards O onto the liner:
//     p := O + r_liner(direction) * direction.
// A 32x32x32 voxel grid over the liner's bounding box, classified once, screens the points:
// a voxel nearer O than the liner everywhere is skipped without any trigonometry, one beyond
// the liner everywhere is corrected without the comparison. The screen changes no result.
//
// Frame: the head's (millimetres; +x to the viewer's right facing the head, +y up, +z out of
// the face). Longitude is measured about +y from +z towards +x (-180..180 degrees; 0 straight
// forward, +90 towards +x, +-180 straight back); latitude is the elevation above the x-z plane
// (-90..90, +90 straight up).
//
// Liner radius between rays: linear in (longitude, latitude) over each cell's two triangles,
// the cell (i, j) split along its diagonal from corner (i, j) to (i+1, j+1); exact on the rays.
// Coverage: a direction is covered when the three rays of its triangle all hit the roof and the
// triangle is not a jump between two surfaces (seen more than max_grazing_deg from head-on). A
// point in an uncovered direction (a ray of its triangle missed: the open back or bottom of the
// mouth, a slit between teeth; a jump; outside the angular range) is never moved.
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
  /// and top of the mouth: 0.25 mm between rays at 30 mm from O, which keeps the flat cells
  /// within 0.1 mm of a smooth roof (bench/README.md has the measured deviation).
  int longitude_steps = 600;
  int latitude_steps = 260;
  double lon_min_deg = -150.0, lon_max_deg = 150.0;
  double lat_min_deg = -40.0, lat_max_deg = 90.0;
  /// A liner triangle whose hits span a surface seen more than this far from head-on is taken
  /// for a jump between two surfaces (a ray slipping between teeth) and left uncovered. 90:
  /// never (every triangle with three hits is covered).
  double max_grazing_deg = 80.0;
  int voxels_per_axis = 32;  ///< screening grid (seed: 32 x 32 x 32)
  bool voxel_screen = true;  ///< false: every point is tested against the liner (same results)
  /// Throws vl::OptionError naming the field: steps 1..4096, voxels 1..256, longitudes within
  /// -180..180 and latitudes within -90..90 with min < max, max_grazing_deg in (0, 90], a
  /// finite origin.
  void validate() const;
};

/// Counts for tests and benchmarks (no effect on results).
struct LinerStats {
  std::size_t rays = 0, rays_hit = 0;
  std::size_t triangles_at_jumps = 0;  ///< liner triangles with three hits left uncovered (max_grazing_deg)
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

  /// Moves every point beyond the liner (by more than 1e-5 mm, so a corrected point rounded to
  /// float does not count again: a second pass moves nothing) onto it along the line towards
  /// O; returns how many moved. Points not beyond the liner are not written (bit-identical).
  std::size_t correct(std::span<glm::vec3> points) const;

  /// The liner's distance from O in the direction of `point` (not normalised), if covered.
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
