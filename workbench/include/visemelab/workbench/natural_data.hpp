// Natural tongue data in the workbench (seed sections 4.4-4.5, Figure 5): the measured tongues of
// `visemelab fit-tongue` (traced mid-sagittal contours, 3-D surfaces, EPG with its segments;
// docs/formats.md §9-10), read once, shown over the head at the phoneme being edited, and fitted
// from the panel: the fitted targets come back as the workbench's changes (edit_session.hpp), one
// undoable step, never written behind the user's back.
//
//   vl::head::Head head(session.set());
//   auto data = vl::workbench::NaturalData::contours("mri.csv", head, std::nullopt);
//   const vl::training::TongueObservation* seen = data.observation(vl::Phoneme::T);  // or null
//   vl::workbench::FitOutcome fit = vl::workbench::fit_natural_data(data, session.set(), {});
//   session.apply(fit.changes, "fit to " + data.describe());
#pragma once
#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "visemelab/epg/layout.hpp"
#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/training/tongue_data.hpp"
#include "visemelab/training/tongue_epg_fit.hpp"
#include "visemelab/training/tongue_fit.hpp"
#include "visemelab/workbench/edit_session.hpp"

namespace vl::head {
class Head;
}

namespace vl::workbench {

enum class DataKind { Contours, Surfaces, Epg };

class NaturalData {
 public:
  /// As `fit-tongue --contours` / `--surfaces` (training/tongue_data.hpp: InputError naming the
  /// file and line; landmarks bring pixel or scanner coordinates into the head's frame).
  static NaturalData contours(const std::filesystem::path& csv, const head::Head& head,
                              const std::optional<std::filesystem::path>& landmarks);
  static NaturalData surfaces(const std::filesystem::path& dir, const head::Head& head,
                              const std::optional<std::filesystem::path>& landmarks);
  /// As `fit-tongue --epg --segments`: each segment's middle third of the recording (InputError
  /// naming the file when its electrodes are not the layout's, in layout order).
  static NaturalData epg(const std::filesystem::path& csv, const std::filesystem::path& segments, const epg::ElectrodeLayout& layout);

  DataKind kind() const { return kind_; }
  /// "contours mri.csv" and the like, for the panel and the undo list.
  std::string describe() const;
  /// The phonemes the data have, in the order they first appear.
  std::vector<Phoneme> phonemes() const;
  /// The phoneme's measured points (contours, surfaces) or contact pattern (EPG), or null.
  const training::TongueObservation* observation(Phoneme p) const;
  const training::EpgTarget* epg_target(Phoneme p) const;
  const epg::ElectrodeLayout* layout() const { return layout_.get(); }
  const training::TongueFitInputs& inputs() const { return inputs_; }
  /// Registration doubts (tongue_data.hpp), shown in the panel.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  /// Contours and surfaces, once read (tongue_data.hpp): `name` is the kind in the fit's inputs.
  static NaturalData from_points(DataKind kind, const std::string& name, training::TongueData d);

  DataKind kind_ = DataKind::Contours;
  std::vector<training::TongueObservation> observations_;
  std::vector<training::EpgTarget> epg_targets_;
  std::shared_ptr<const epg::ElectrodeLayout> layout_;
  training::TongueFitInputs inputs_;
  std::vector<std::string> warnings_;
};

struct NaturalFitOptions {
  /// Only these phonemes (empty: every phoneme the data have).
  std::vector<Phoneme> phonemes;
  /// Tongue parameters to fit (empty: every tongue_* parameter), as fit-tongue's --parameters.
  std::vector<std::string> parameters;
  int max_iterations = 50;  ///< per solve, >= 1
  const std::atomic<bool>* stop = nullptr;  ///< set to stop after the current iteration
  /// Throws vl::OptionError naming the field.
  void validate() const;
};

/// One phoneme's fit: the measure before and after (RMS mm for points, Dice for EPG).
struct FitLine {
  Phoneme phoneme = Phoneme::SIL;
  double before = 0.0, after = 0.0;
  int iterations = 0;
};

struct FitOutcome {
  std::string measure;          ///< "RMS mm" or "Dice"
  std::vector<FitLine> lines;
  std::vector<Change> changes;  ///< the fitted targets, for EditSession::apply
  bool interrupted = false;
};

/// Fits `set`'s tongue targets to the data (training's fit_tongue or fit_tongue_to_epg) and
/// returns the fitted targets as changes; `set` itself is not touched. Throws OptionError for a
/// phoneme the data do not have.
FitOutcome fit_natural_data(const NaturalData& data, const ParameterSet& set, const NaturalFitOptions& options);

}  // namespace vl::workbench
