// Proximity sensing: which of a fixed set of sensor points a moving triangle surface comes
// within a distance of. Synthetic electropalatography uses it with the electrodes on the palate
// as sensors and the (collision-corrected) tongue as the surface: an electrode is in contact
// when the tongue is within `contact_distance_mm` of it (docs/formats.md §10).
//
// Distance is the exact Euclidean distance from a point to a triangle (the nearest point may
// lie inside the triangle, on an edge or at a corner), so the answer does not depend on how
// finely the surface is tessellated near the sensor, only on the surface itself.
//
//   vl::head::ProximitySensors sensors(electrode_positions_mm, {.contact_distance_mm = 0.5});
//   std::vector<bool> contact;
//   sensors.sense(mesh.positions_mm, tongue_indices, contact);   // one flag per sensor
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace vl::head {

struct ProximityOptions {
  /// A sensor is touched when some triangle comes at most this close (mm). Must be finite and
  /// > 0. The default 0.5 mm matches the synthetic EPG default (docs/formats.md §10).
  double contact_distance_mm = 0.5;
  /// Throws vl::OptionError naming the field when a value is out of range.
  void validate() const;
};

/// Exact distance (mm) from point p to the triangle (a, b, c); a degenerate triangle is treated
/// as its longest edge (or its point).
double point_triangle_distance_mm(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

class ProximitySensors {
 public:
  /// `sensors_mm` are fixed (e.g. electrodes on a palate that no parameter moves).
  ProximitySensors(std::vector<glm::vec3> sensors_mm, const ProximityOptions& options);

  std::size_t size() const { return sensors_.size(); }
  const std::vector<glm::vec3>& sensors_mm() const { return sensors_; }
  double contact_distance_mm() const { return distance_mm_; }

  /// contact[i] = some triangle of (positions_mm, indices: 3 per triangle) lies within the
  /// contact distance of sensor i. `contact` is resized to size(). An index past positions_mm
  /// throws std::out_of_range.
  void sense(std::span<const glm::vec3> positions_mm, std::span<const std::uint32_t> indices,
             std::vector<bool>& contact) const;

  /// The nearest distance (mm) from each sensor to the surface (for tests and diagnostics;
  /// sense() stops looking at a sensor once it is touched).
  std::vector<double> distances_mm(std::span<const glm::vec3> positions_mm, std::span<const std::uint32_t> indices) const;

 private:
  std::vector<glm::vec3> sensors_;
  double distance_mm_;
  glm::vec3 box_min_{0.0f}, box_max_{0.0f};  ///< the sensors' bounds grown by the distance
};

}  // namespace vl::head
