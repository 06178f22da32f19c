// SyntheticEpg: electrodes on the head's palate and tongue contact per frame (synthetic_epg.hpp).
#include "visemelab/epg/synthetic_epg.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <stdexcept>
#include <string>

#include "visemelab/common/error.hpp"

namespace vl::epg {

namespace {

// The palate's rim runs inside the upper gums (the teeth stand in it), so a point of its oral
// surface near the rim can lie under the gum's lingual face, where no tongue could touch it. An
// artificial palate lies on what the tongue meets: the electrode goes where the line along the
// palate normal, from 5 mm inside the mouth, first meets the roof (palate, gums, teeth), with
// that triangle's normal.
PlacedElectrode on_exposed_roof(const head::Head& head, ElectrodeId id, const glm::vec3& point, const glm::vec3& normal) {
  const head::TriangleSet& roof = head.roof_surface();
  const glm::dvec3 from = glm::dvec3(point) + 5.0 * glm::dvec3(normal);
  const auto hit = head::first_hit(roof, from, -glm::dvec3(normal));
  if (!hit) return {id, point, normal};
  const std::uint32_t* t = &roof.indices[3 * hit->triangle];
  const glm::vec3 a = roof.positions_mm[t[0]], b = roof.positions_mm[t[1]], c = roof.positions_mm[t[2]];
  return {id, glm::vec3(from - hit->distance * glm::dvec3(normal)), glm::normalize(glm::cross(b - a, c - a))};
}

}  // namespace

std::vector<PlacedElectrode> place_electrodes(const head::Head& head, const ElectrodeLayout& layout) {
  std::vector<PlacedElectrode> out;
  out.reserve(layout.electrodes.size());
  for (const Electrode& e : layout.electrodes) {
    // The layout names sides from the talker (-1 = the talker's left); the head's `across`
    // runs from its right (x < 0) to its left (x > 0): the talker's left is +1 there.
    const double along = e.placement.front_back_fraction, across = -e.placement.across_fraction;
    out.push_back(on_exposed_roof(head, e.id, head.palate_point_mm(along, across), head.palate_normal(along, across)));
  }
  return out;
}

void SyntheticEpgOptions::validate() const {
  if (!(std::isfinite(contact_distance_mm) && contact_distance_mm > 0.0 && contact_distance_mm <= 5.0))
    throw OptionError("contact_distance_mm", "must be > 0 and at most 5 mm, got " + std::to_string(contact_distance_mm));
}

namespace {

std::vector<glm::vec3> positions_of(const std::vector<PlacedElectrode>& electrodes) {
  std::vector<glm::vec3> out;
  out.reserve(electrodes.size());
  for (const PlacedElectrode& e : electrodes) out.push_back(e.position_mm);
  return out;
}

}  // namespace

std::vector<glm::vec3> electrode_positions_mm(const head::Head& head, const ElectrodeLayout& layout) {
  return positions_of(place_electrodes(head, layout));
}

namespace {

std::vector<std::string> names_of(const ParameterSet& set) {
  std::vector<std::string> out;
  for (const ParameterSpec& p : set.parameters()) out.push_back(p.name);
  return out;
}

head::ProximityOptions proximity_options(const SyntheticEpgOptions& o) {
  o.validate();
  return {.contact_distance_mm = o.contact_distance_mm};
}

}  // namespace

SyntheticEpg::SyntheticEpg(const ParameterSet& set, const ElectrodeLayout& layout, const SyntheticEpgOptions& options)
    : parameter_names_(names_of(set)),
      options_(options),
      head_(set),
      electrodes_(place_electrodes(head_, layout)),
      sensors_(positions_of(electrodes_), proximity_options(options)) {}

std::vector<ElectrodeId> SyntheticEpg::ids() const {
  std::vector<ElectrodeId> out;
  out.reserve(electrodes_.size());
  for (const PlacedElectrode& e : electrodes_) out.push_back(e.id);
  return out;
}

std::vector<bool> SyntheticEpg::contacts(const head::HeadMesh& deformed) const {
  std::vector<bool> out;
  sensors_.sense(deformed.positions_mm, head_.tongue_triangle_indices(), out);
  return out;
}

std::vector<double> SyntheticEpg::distances_mm(const head::HeadMesh& deformed) const {
  return sensors_.distances_mm(deformed.positions_mm, head_.tongue_triangle_indices());
}

EpgRecording SyntheticEpg::record(const Tracks& tracks) const {
  if (tracks.names != parameter_names_)
    throw std::invalid_argument("SyntheticEpg::record: the tracks' columns are not the parameter set's parameters");
  EpgRecording rec{ids(), {}};
  rec.frames.reserve(tracks.frames());
  head::HeadMesh mesh = head_.neutral();
  for (std::size_t k = 0; k < tracks.frames(); ++k) {
    head_.deform(std::span<const double>(tracks.values).subspan(k * tracks.columns(), tracks.columns()), mesh);
    rec.frames.push_back({tracks.time_s[k], contacts(mesh)});
  }
  return rec;
}

}  // namespace vl::epg
