// The head's named landmarks (docs/formats.md "Head landmarks") and the vertex regions that
// reshaping onto another talker needs (seed section 6: the face is projected onto the target,
// while "the ears, eyes, and lips are handled separately").
//
// Each landmark is a fixed weighted sum of mesh vertices chosen on the canonical rest mesh, so
// the same landmark is found on any mesh of the same connectivity: a deform() output, or a
// talker reshaped from the canonical head. The points are ones an operator can mark on a scan of
// a face: surface points (the pupils rather than the eyeballs' centres), except mouth_centre,
// midway between the lips' edges, which a scan with closed lips shows as a point of the lip line.
#include <algorithm>
#include <cmath>
#include <limits>

#include "head_impl.hpp"

namespace vl::head {

glm::vec3 HeadLandmark::on(std::span<const glm::vec3> positions_mm) const {
  glm::vec3 p(0.0f);
  for (const auto& [v, w] : anchor) p += w * positions_mm[v];
  return p;
}

namespace {

/// The vertex of `part` (skin zone Skin only, for the skin) with the largest score, among those
/// `keep` accepts.
template <class Score, class Keep>
std::uint32_t extreme_vertex(const Head::Impl& im, Part part, Score score, Keep keep) {
  const Range r = im.part_vertices[static_cast<std::size_t>(part)];
  std::uint32_t best = r.begin;
  float best_score = -std::numeric_limits<float>::max();
  for (std::uint32_t i = r.begin; i < r.end; ++i) {
    if (part == Part::Skin && im.info[i].zone != Zone::Skin) continue;
    const glm::vec3 p = im.base.positions_mm[i];
    if (!keep(p)) continue;
    const float s = score(p);
    if (s > best_score) {
      best_score = s;
      best = i;
    }
  }
  return best;
}

}  // namespace

void build_landmarks(Head::Impl& im) {
  const SkinLayout& L = im.skin;
  auto one = [](std::uint32_t v) { return std::vector<std::pair<std::uint32_t, float>>{{v, 1.0f}}; };
  auto any = [](const glm::vec3&) { return true; };
  // The ears: the most lateral skin point of each ear's flat ellipsoid (sculpt.cpp, centred at
  // |x| 72, y 40, z -100), i.e. about the middle of the helix's outer face.
  auto ear_region = [](const glm::vec3& p) { return p.y > 15.0f && p.y < 65.0f && p.z > -125.0f && p.z < -75.0f; };
  std::vector<HeadLandmark>& out = im.landmarks;
  out.clear();
  out.push_back({"mouth_centre", {{L.ring_vertex(L.contact_ring, L.columns / 4), 0.5f}, {L.ring_vertex(L.contact_ring, 3 * L.columns / 4), 0.5f}}, {}});
  // Column 0 is at +x (the head's left), column N/2 at -x (its right).
  out.push_back({"lip_corner_right", one(L.ring_vertex(L.contact_ring, L.columns / 2)), {}});
  out.push_back({"lip_corner_left", one(L.ring_vertex(L.contact_ring, 0)), {}});
  out.push_back({"upper_lip", one(L.ring_vertex(L.border_ring, L.columns / 4)), {}});      // labrale superius
  out.push_back({"lower_lip", one(L.ring_vertex(L.border_ring, 3 * L.columns / 4)), {}});  // labrale inferius
  out.push_back({"nose_tip", one(im.nose_vertex), {}});   // pronasale: the most forward skin point
  out.push_back({"brow", one(im.brow_vertex), {}});       // glabella
  out.push_back({"chin", one(im.chin_vertex), {}});       // menton
  // Pupils: the front pole of each eyeball (its gaze axis is +z).
  out.push_back({"eye_right", one(extreme_vertex(im, Part::EyeRight, [](const glm::vec3& p) { return p.z; }, any)), {}});
  out.push_back({"eye_left", one(extreme_vertex(im, Part::EyeLeft, [](const glm::vec3& p) { return p.z; }, any)), {}});
  out.push_back({"ear_right", one(extreme_vertex(im, Part::Skin, [](const glm::vec3& p) { return -p.x; }, ear_region)), {}});
  out.push_back({"ear_left", one(extreme_vertex(im, Part::Skin, [](const glm::vec3& p) { return p.x; }, ear_region)), {}});
  out.push_back({"head_top", one(extreme_vertex(im, Part::Skin, [](const glm::vec3& p) { return p.y; }, any)), {}});  // vertex
  // Opisthocranion: the most backward midline point of the skull (above the neck).
  out.push_back({"back_of_head", one(extreme_vertex(im, Part::Skin, [](const glm::vec3& p) { return -p.z; },
                                                    [](const glm::vec3& p) { return p.y > 40.0f && std::abs(p.x) < 2.0f; })), {}});
  for (HeadLandmark& l : out) l.position_mm = l.on(im.rest.positions_mm);
}

const std::vector<HeadLandmark>& Head::landmarks() const { return impl_->landmarks; }

std::vector<Region> Head::vertex_regions() const {
  const Impl& im = *impl_;
  std::vector<Region> out(im.info.size(), Region::Face);
  for (std::size_t i = 0; i < im.info.size(); ++i) {
    const VertexInfo& v = im.info[i];
    switch (v.part) {
      case Part::Skin:
        switch (v.zone) {
          case Zone::CavityPole:
          case Zone::Cavity: out[i] = Region::MouthCavity; break;
          case Zone::InnerLip:
          case Zone::Contact:
          case Zone::OuterLip: out[i] = Region::Lips; break;
          default: out[i] = Region::Face;  // the vermilion border is where the face meets the lips
        }
        break;
      case Part::UpperTeeth:
      case Part::LowerTeeth: out[i] = Region::Teeth; break;
      case Part::UpperGums:
      case Part::LowerGums: out[i] = Region::Gums; break;
      case Part::Tongue: out[i] = Region::Tongue; break;
      case Part::EyeRight: out[i] = Region::EyeRight; break;
      case Part::EyeLeft: out[i] = Region::EyeLeft; break;
      case Part::Palate: out[i] = Region::Palate; break;
      case Part::Velum: out[i] = Region::Velum; break;
      case Part::Pharynx: out[i] = Region::Pharynx; break;
      case Part::Count: break;
    }
  }
  return out;
}

std::vector<float> Head::pocket_depths() const {
  const Impl& im = *impl_;
  const SkinLayout& L = im.skin;
  std::vector<float> out(im.info.size(), 0.0f);
  for (std::size_t i = 0; i < im.info.size(); ++i) {
    const VertexInfo& v = im.info[i];
    if (v.part != Part::Skin || v.zone == Zone::CavityPole || v.ring < 0 || v.ring > L.border_ring) continue;
    // Ring r: (r + 1) / (cavity_rings + 1) up to the vestibule (ring cavity_rings), then one more
    // unit over the rings out to the border.
    out[i] = v.ring <= L.cavity_rings ? static_cast<float>(v.ring + 1) / static_cast<float>(L.cavity_rings + 1)
                                      : 1.0f + static_cast<float>(v.ring - L.cavity_rings) / static_cast<float>(L.border_ring - L.cavity_rings);
  }
  return out;
}

}  // namespace vl::head
