// Fitting the model's tongue to electropalatography (seed section 4.5, Figure 12): per phoneme,
// the tongue parameters whose synthetic EPG (the head's tongue, corrected by its collision pass,
// against the layout's electrodes on its palate) shows the natural talker's contact pattern.
//
// Targets: for each phoneme of the segments, the EPG frames in the middle third of each of its
// segments; an electrode's target is "contact" when it is on in at least half of them.
//
// Cost: on/off contact has no gradient, so the fit uses a smooth surrogate of it. For electrode e
// (position P, normal n into the mouth), s_e is the signed distance from P to the tongue along n,
// taken on the tongue before the collision pass: positive below the electrode, negative where the
// tongue reaches past the palate there (P inside the tongue). The collision pass moves every
// point beyond the palate back onto it, so the corrected tongue touches e exactly when
// s_e <= d_c (the contact distance, 0.5 mm): s_e is what the collision does, before it loses the
// depth (on the corrected tongue a pressed area has distance 0 whatever the parameters do, and
// no gradient). Residuals, with softness w (0.25 mm) and softplus(x) = log(1 + e^x):
//   contact wanted: w softplus((s_e - d_c) / w)             (~ how far the tongue is short of it)
//   open wanted:    w softplus((d_c + m - s_e) / w), m 0.5 mm (~ how far it is too close)
// and an electrode with no tongue along its line has s_e = 10 mm. Derivatives: central
// differences (1e-3 of each parameter's range; exact ones through the crossing triangle's plane
// were 13x faster but the /s/ fit stopped at Dice 0.86: the differences see past the triangle
// edges, where the surrogate jumps). Two solves (w alone; and coarse to fine, 4w then
// 2w then w) start from the set's target and from the best other shape of the set by the
// surrogate (the first search); the one whose real synthetic EPG, with the collision pass,
// matches the target best is kept, by the Dice coefficient 2|A and B| / (|A| + |B|).
//
//   vl::epg::SyntheticEpg epg(set, layout, {});
//   auto targets = vl::training::epg_targets(recording, segments, "talker.epg.csv");
//   auto result = vl::training::fit_tongue_to_epg(epg, set, targets, {});
#pragma once
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/epg/recording.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/training/tongue_fit.hpp"

namespace vl::training {

struct EpgTarget {
  Phoneme phoneme = Phoneme::SIL;
  std::vector<bool> contact;  ///< per electrode, the recording's order
  std::size_t frames = 0;     ///< frames it was made from
  std::string source;         ///< "file /t/" for messages and the report
};

/// One target per phoneme of `segments` (silence skipped), in order of first appearance. Throws
/// InputError naming `source`: a segment with no EPG frame in its middle third, or no segments.
std::vector<EpgTarget> epg_targets(const epg::EpgRecording& recording, const Segments& segments, const std::string& source);

struct EpgFitOptions {
  std::vector<std::string> parameters;  ///< empty: every tongue_* parameter
  bool fit_jaw = false;
  int max_iterations = 100;
  double softness_mm = 0.25;   ///< w above; > 0
  double open_margin_mm = 0.5; ///< m above; >= 0
  /// The first search (as TongueFitOptions::first_search_starts, scored by the surrogate): both
  /// solves run from the phoneme's target and from the best of the set's other shapes, this many
  /// starts in all. 0 or 1: from the phoneme's target only.
  int first_search_starts = 2;
  const std::atomic<bool>* stop = nullptr;
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

struct PhonemeEpgFit {
  Phoneme phoneme = Phoneme::SIL;
  std::string source;
  std::vector<double> before, after;  ///< fitted parameters (EpgFitResult::parameters order)
  std::vector<bool> target, contacts_before, contacts_after;
  double dice_before = 0.0, dice_after = 0.0;
  int iterations = 0;
};

struct EpgFitResult {
  std::vector<std::string> parameters;
  std::vector<std::size_t> indices;
  std::vector<epg::ElectrodeId> electrodes;
  std::vector<PhonemeEpgFit> phonemes;
  bool interrupted = false;
};

/// Fits every target from the set's target for its phoneme. The targets' contact vectors must
/// follow `epg`'s electrodes (InputError naming the first target otherwise).
EpgFitResult fit_tongue_to_epg(const epg::SyntheticEpg& epg, const ParameterSet& set, const std::vector<EpgTarget>& targets,
                               const EpgFitOptions& options);

/// The surrogate's signed distances s_e (mm) at `values` (set order), for tests and figures.
std::vector<double> epg_signed_distances_mm(const epg::SyntheticEpg& epg, const head::TongueModel& model, std::span<const double> values);

/// 2 |a and b| / (|a| + |b|); 1 when both are empty.
double dice_coefficient(const std::vector<bool>& a, const std::vector<bool>& b);

/// `set` with the fitted targets (as with_fitted_tongue) and its provenance.
ParameterSet with_epg_fitted_tongue(const ParameterSet& set, const EpgFitResult& result, const TongueFitInputs& inputs);

/// Per phoneme DIR/<phoneme>.png: the natural palatogram (the target) beside the synthetic ones
/// before and after the fit, with their Dice coefficients (seed Figure 12). Creates `dir`.
void write_epg_fit_figures(const std::filesystem::path& dir, const EpgFitResult& result);

/// FIT.json for an EPG fit (docs/formats.md §9, "visemelab.tongue-fit.v1", `"data": "epg"`).
nlohmann::ordered_json epg_fit_json(const EpgFitResult& result, const TongueFitInputs& inputs);

}  // namespace vl::training
