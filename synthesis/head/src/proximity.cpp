// ProximitySensors: sensor points touched by a triangle surface (proximity.hpp).
//
// Per call, each triangle's bounding box is compared with the sensors' box first (the tongue
// has thousands of triangles, most far from the palate's electrodes), then with each sensor
// still untouched; only a triangle whose box comes within the distance of a sensor pays for the
// exact point-triangle distance.
#include "visemelab/head/proximity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "visemelab/common/error.hpp"

namespace vl::head {

void ProximityOptions::validate() const {
  if (!(std::isfinite(contact_distance_mm) && contact_distance_mm > 0.0))
    throw OptionError("contact_distance_mm", "must be a finite distance > 0 mm, got " + std::to_string(contact_distance_mm));
}

namespace {

double point_segment_distance_mm(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

}  // namespace

double point_triangle_distance_mm(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  // The nearest point is the projection onto the triangle's plane when that projection falls
  // inside the triangle (all three edge tests agree in sign with the normal); otherwise it lies
  // on one of the edges, and the nearest of the three edge distances is the answer.
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    const bool inside = glm::dot(glm::cross(b - a, p - a), n) >= 0.0 && glm::dot(glm::cross(c - b, p - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, p - c), n) >= 0.0;
    if (inside) return std::abs(glm::dot(p - a, n)) / std::sqrt(n2);
  }
  return std::min({point_segment_distance_mm(p, a, b), point_segment_distance_mm(p, b, c), point_segment_distance_mm(p, c, a)});
}

ProximitySensors::ProximitySensors(std::vector<glm::vec3> sensors_mm, const ProximityOptions& options)
    : sensors_(std::move(sensors_mm)), distance_mm_(options.contact_distance_mm) {
  options.validate();
  if (sensors_.empty()) return;
  box_min_ = box_max_ = sensors_.front();
  for (const glm::vec3& s : sensors_) {
    box_min_ = glm::min(box_min_, s);
    box_max_ = glm::max(box_max_, s);
  }
  const glm::vec3 grow(static_cast<float>(distance_mm_) + 1e-3f);  // float boxes, double distances
  box_min_ -= grow;
  box_max_ += grow;
}

namespace {

// Calls visit(sensor, a, b, c) for every sensor within `reach` of the bounding box of triangle
// (a, b, c), for the triangles whose boxes meet the sensors' box.
template <class Visit>
void for_near_pairs(const std::vector<glm::vec3>& sensors, glm::vec3 box_min, glm::vec3 box_max, float reach,
                    std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices, Visit visit) {
  if (indices.size() % 3 != 0) throw std::invalid_argument("ProximitySensors: index count is not a multiple of 3");
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    const glm::vec3& a = positions[indices[t]];
    const glm::vec3& b = positions[indices[t + 1]];
    const glm::vec3& c = positions[indices[t + 2]];
    const glm::vec3 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    if (glm::any(glm::lessThan(hi, box_min)) || glm::any(glm::greaterThan(lo, box_max))) continue;
    for (std::size_t s = 0; s < sensors.size(); ++s) {
      const glm::vec3& p = sensors[s];
      if (glm::any(glm::lessThan(p, lo - reach)) || glm::any(glm::greaterThan(p, hi + reach))) continue;
      visit(s, glm::dvec3(a), glm::dvec3(b), glm::dvec3(c));
    }
  }
}

void check_indices(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
  for (const std::uint32_t i : indices)
    if (i >= positions.size())
      throw std::out_of_range("ProximitySensors: vertex index " + std::to_string(i) + " past " +
                              std::to_string(positions.size()) + " positions");
}

}  // namespace

void ProximitySensors::sense(std::span<const glm::vec3> positions_mm, std::span<const std::uint32_t> indices,
                             std::vector<bool>& contact) const {
  check_indices(positions_mm, indices);
  contact.assign(sensors_.size(), false);
  const float reach = static_cast<float>(distance_mm_) + 1e-3f;
  for_near_pairs(sensors_, box_min_, box_max_, reach, positions_mm, indices,
                 [&](std::size_t s, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
                   if (!contact[s] && point_triangle_distance_mm(glm::dvec3(sensors_[s]), a, b, c) <= distance_mm_)
                     contact[s] = true;
                 });
}

std::vector<double> ProximitySensors::distances_mm(std::span<const glm::vec3> positions_mm,
                                                   std::span<const std::uint32_t> indices) const {
  check_indices(positions_mm, indices);
  std::vector<double> out(sensors_.size(), std::numeric_limits<double>::infinity());
  // Every pair: no box can be ruled out when looking for the nearest distance.
  const glm::vec3 all(std::numeric_limits<float>::max());
  for_near_pairs(sensors_, -all, all, std::numeric_limits<float>::max() / 4, positions_mm, indices,
                 [&](std::size_t s, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
                   out[s] = std::min(out[s], point_triangle_distance_mm(glm::dvec3(sensors_[s]), a, b, c));
                 });
  return out;
}

}  // namespace vl::head
