// Synthetic electropalatography (seed section 4.5, Figures 11-12): the electrodes of a layout
// placed on the head's hard palate, and per frame which of them the tongue touches.
//
// Placement rule (docs/formats.md §10, "Synthetic EPG"): an electrode's front_back_fraction is
// the palate's `along` coordinate (0 just behind the upper central incisors at the gum line, 1 at
// the hard/soft palate junction, equal steps in z), its across_fraction the `across` coordinate
// with the sides named from the talker (-1 the talker's left = the head's +x side, at the gum
// line), so the Reading palate's rows run from the alveolar ridge to the junction and its
// columns across the arch: synthesis/head's Head::palate_point_mm and palate_normal. Near the
// rim that point can lie under the gums' lingual face, so the electrode is put where the line
// along the normal meets the exposed roof (palate, gums or teeth) first, with that surface's
// normal: where an artificial palate moulded to the talker's would carry it.
//
// Contact: an electrode is in contact when the tongue surface, deformed and corrected by the
// head's collision pass (it never passes through the palate), comes within contact_distance_mm
// of the electrode (default 0.5 mm): the exact distance to the tongue's triangles
// (head/proximity.hpp).
//
//   vl::epg::SyntheticEpg epg(set, layout, {});           // builds the head; contact 0.5 mm
//   vl::epg::EpgRecording rec = epg.record(tracks);        // one frame per tracks frame
//   vl::epg::write_epg_csv("stew.epg.csv", rec);
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/epg/layout.hpp"
#include "visemelab/epg/recording.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/head/proximity.hpp"
#include "visemelab/synthesis/tracks.hpp"

namespace vl::epg {

struct PlacedElectrode {
  ElectrodeId id;
  glm::vec3 position_mm{0.0f};
  glm::vec3 normal{0.0f, -1.0f, 0.0f};  ///< unit, out of the palate into the mouth
};

/// The layout's electrodes on the head's palate, in layout order.
std::vector<PlacedElectrode> place_electrodes(const head::Head& head, const ElectrodeLayout& layout);
/// Their positions only (what the renderer's top view draws).
std::vector<glm::vec3> electrode_positions_mm(const head::Head& head, const ElectrodeLayout& layout);

struct SyntheticEpgOptions {
  /// Tongue-to-electrode distance at which an electrode counts as touched (mm); finite, > 0 and
  /// at most 5 mm (farther is not contact in any sense an EPG palate measures).
  double contact_distance_mm = 0.5;
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

class SyntheticEpg {
 public:
  /// Builds the head for `set` (an InputError if the head does not know one of its parameters)
  /// and places the layout's electrodes on its palate.
  SyntheticEpg(const ParameterSet& set, const ElectrodeLayout& layout, const SyntheticEpgOptions& options);

  const head::Head& head() const { return head_; }
  const SyntheticEpgOptions& options() const { return options_; }
  const std::vector<PlacedElectrode>& electrodes() const { return electrodes_; }
  std::vector<ElectrodeId> ids() const;

  /// Contacts for a mesh the head has deformed (one flag per electrode, layout order).
  std::vector<bool> contacts(const head::HeadMesh& deformed) const;
  /// Nearest tongue distance per electrode (mm), for tests and diagnostics.
  std::vector<double> distances_mm(const head::HeadMesh& deformed) const;
  /// Deforms the head at every frame of `tracks` and records the contacts at the frame times.
  /// Throws std::invalid_argument unless the tracks' columns are the set's parameters, in order
  /// (what the set's coarticulation model writes).
  EpgRecording record(const Tracks& tracks) const;

 private:
  std::vector<std::string> parameter_names_;
  SyntheticEpgOptions options_;
  head::Head head_;
  std::vector<PlacedElectrode> electrodes_;
  head::ProximitySensors sensors_;
};

}  // namespace vl::epg
