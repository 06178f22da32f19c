// The tongue against the roof of the mouth (seed section 4.3): where the head puts its liner.
//
// The roof (palate oral surface, the lingual side of the upper gums, the lingual and occlusal
// faces of the upper teeth; palate.cpp) never moves, so one liner built with the head serves
// every frame. Its origin O sits on the midline 5 mm above the occlusal plane, under the middle
// of the hard palate (60 % of the way from the incisors to the junction): from there every part
// of the roof is seen head-on or nearly, forwards to the incisors' lingual faces, up into the
// vault, sideways to the molars and back to the hard/soft palate junction (longitude over the
// whole circle: the back of the palate lies behind O). Rays towards the open pharynx, the floor
// of the mouth and between the teeth hit nothing: no tongue vertex is moved in those directions.
// The velum moves (velum_opening), so it is not part of the roof; the tongue is not kept off it.
//
// The head is mirror-symmetric about x = 0 and so must the correction be (a symmetric tongue
// gives mirror-symmetric EPG contacts), but a liner is not quite: its cells are split along one
// diagonal, and a ray that grazes a tooth on one side may slip past its mirror image. So the
// liner covers only the head's left half (x >= 0, longitudes 0..180), and a point on the right is
// corrected as its mirror image and mirrored back. Negating x is exact, so points that are not
// moved stay bit-identical.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "head_impl.hpp"
#include "palate.hpp"

namespace vl::head {

LinerOptions head_liner_options() {
  const PalateShape& s = palate_shape();
  LinerOptions o;
  const double z = s.front_z() + 0.6 * (s.junction_z() - s.front_z());
  o.origin_mm = glm::vec3(0.0f, static_cast<float>(s.occlusal_y() + 5.0), static_cast<float>(z));
  o.lon_min_deg = 0.0;
  o.lon_max_deg = 180.0;
  o.longitude_steps = 360;  // 0.5 degree steps, as the liner's defaults
  return o;
}

void Head::Impl::build_liner() { liner.emplace(roof, head_liner_options()); }

std::size_t correct_mirrored(const Liner& liner, std::span<glm::vec3> points) {
  // Mirror the right half over, correct all points in one pass, mirror them back.
  thread_local std::vector<std::uint8_t> right;
  right.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    right[k] = std::signbit(points[k].x);
    if (right[k]) points[k].x = -points[k].x;
  }
  const std::size_t moved = liner.correct(points);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (right[k]) points[k].x = -points[k].x;
  return moved;
}

std::size_t Head::Impl::apply_tongue_collision(std::span<glm::vec3> tongue_positions) const {
  return correct_mirrored(*liner, tongue_positions);
}

std::optional<double> Head::roof_gap_mm(const glm::vec3& point_mm) const {
  // A talker's mouth is the canonical one moved by one similarity (shape.cpp): the point is taken
  // back into the canonical head, where the liner is, and the gap scaled by the similarity's size.
  glm::vec3 q = point_mm;
  double scale = 1.0;
  if (impl_->shape) {
    const std::size_t i = impl_->skull_anchor();
    const glm::mat3& J = impl_->shape->jacobian[i];
    q = impl_->base.positions_mm[i] + glm::inverse(J) * (point_mm - impl_->shape->shape->positions_mm[i]);
    scale = std::cbrt(std::abs(static_cast<double>(glm::determinant(J))));
  }
  // The liner covers the head's left half (x >= 0); the roof is symmetric, so a right-half point
  // asks about its mirror image, as correct_mirrored() does.
  const glm::vec3 p(std::abs(q.x), q.y, q.z);
  const std::optional<double> roof_mm = impl_->liner->radius_mm(p);
  if (!roof_mm) return std::nullopt;
  return scale * (*roof_mm - glm::length(glm::dvec3(p) - glm::dvec3(impl_->liner->options().origin_mm)));
}

}  // namespace vl::head
