// vl::workbench::NaturalData and fit_natural_data (natural_data.hpp): the workbench's way into
// training's tongue fits, with the same readers and solvers as `visemelab fit-tongue`.
#include "visemelab/workbench/natural_data.hpp"

#include <algorithm>

#include "visemelab/common/error.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/epg/epg_csv.hpp"
#include "visemelab/epg/synthetic_epg.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/synthesis/segments.hpp"
#include "visemelab/training/tongue_data.hpp"

namespace vl::workbench {

namespace {

training::TongueFitInputs inputs_of(const std::string& kind, const std::vector<std::filesystem::path>& files) {
  training::TongueFitInputs in;
  in.kind = kind;
  for (const auto& f : files) {
    in.files.push_back(f.string());
    in.sha256.push_back(sha256_file(f));
  }
  return in;
}

bool wanted(const NaturalFitOptions& o, Phoneme p) {
  return o.phonemes.empty() || std::find(o.phonemes.begin(), o.phonemes.end(), p) != o.phonemes.end();
}

/// The solver's options (training's TongueFitOptions or EpgFitOptions) with the panel's choices
/// and training's defaults for the rest.
template <typename SolverOptions>
SolverOptions solver_options(const NaturalFitOptions& o) {
  SolverOptions s;
  s.parameters = o.parameters;
  s.max_iterations = o.max_iterations;
  s.stop = o.stop;
  return s;
}

/// The fitted values of each phoneme as target changes (set order of `indices`).
template <typename PhonemeFit>
std::vector<Change> changes_of(const ParameterSet& set, const std::vector<std::size_t>& indices, const std::vector<PhonemeFit>& fits) {
  std::vector<Change> out;
  for (const PhonemeFit& f : fits)
    for (std::size_t m = 0; m < indices.size() && m < f.after.size(); ++m) {
      const double before = set.definition(f.phoneme, indices[m]).target;
      if (f.after[m] != before) out.push_back({f.phoneme, indices[m], Field::Target, before, f.after[m]});
    }
  return out;
}

}  // namespace

NaturalData NaturalData::from_points(DataKind kind, const std::string& name, training::TongueData d) {
  NaturalData out;
  out.kind_ = kind;
  out.inputs_ = inputs_of(name, d.files);
  out.inputs_.registration = d.registration.to_json();
  out.warnings_ = d.registration.warnings;
  out.observations_ = std::move(d.observations);
  return out;
}

NaturalData NaturalData::contours(const std::filesystem::path& csv, const head::Head& head,
                                  const std::optional<std::filesystem::path>& landmarks) {
  return from_points(DataKind::Contours, "contours", training::read_contours(csv, head, landmarks));
}

NaturalData NaturalData::surfaces(const std::filesystem::path& dir, const head::Head& head,
                                  const std::optional<std::filesystem::path>& landmarks) {
  return from_points(DataKind::Surfaces, "surfaces", training::read_surfaces(dir, head, landmarks));
}

NaturalData NaturalData::epg(const std::filesystem::path& csv, const std::filesystem::path& segments, const epg::ElectrodeLayout& layout) {
  const epg::EpgRecording recording = epg::read_epg_csv(csv);
  std::vector<epg::ElectrodeId> ids;
  for (const epg::Electrode& e : layout.electrodes) ids.push_back(e.id);
  if (recording.electrodes != ids)
    throw InputError(csv.string(), "its electrode columns are not those of layout '" + layout.name + "' in layout order");
  NaturalData out;
  out.kind_ = DataKind::Epg;
  out.epg_targets_ = training::epg_targets(recording, read_segments(segments), csv.string());
  out.layout_ = std::make_shared<const epg::ElectrodeLayout>(layout);
  out.inputs_ = inputs_of("epg", {csv, segments});
  return out;
}

std::string NaturalData::describe() const {
  const std::string file = inputs_.files.empty() ? "" : " " + std::filesystem::path(inputs_.files.front()).filename().string();
  return inputs_.kind + file;
}

std::vector<Phoneme> NaturalData::phonemes() const {
  std::vector<Phoneme> out;
  for (const auto& o : observations_) out.push_back(o.phoneme);
  for (const auto& t : epg_targets_) out.push_back(t.phoneme);
  return out;
}

const training::TongueObservation* NaturalData::observation(Phoneme p) const {
  for (const auto& o : observations_)
    if (o.phoneme == p) return &o;
  return nullptr;
}

const training::EpgTarget* NaturalData::epg_target(Phoneme p) const {
  for (const auto& t : epg_targets_)
    if (t.phoneme == p) return &t;
  return nullptr;
}

void NaturalFitOptions::validate() const {
  if (max_iterations < 1) throw OptionError("max_iterations", "must be at least 1, got " + std::to_string(max_iterations));
}

FitOutcome fit_natural_data(const NaturalData& data, const ParameterSet& set, const NaturalFitOptions& options) {
  options.validate();
  for (const Phoneme p : options.phonemes)
    if (!data.observation(p) && !data.epg_target(p))
      throw OptionError("phonemes", "/" + std::string(arpabet(p)) + "/ is not in " + data.describe());
  FitOutcome out;
  if (data.kind() == DataKind::Epg) {
    std::vector<training::EpgTarget> targets;
    for (const Phoneme p : data.phonemes())
      if (wanted(options, p)) targets.push_back(*data.epg_target(p));
    const epg::SyntheticEpg synthetic(set, *data.layout(), {});
    const training::EpgFitResult r =
        training::fit_tongue_to_epg(synthetic, set, targets, solver_options<training::EpgFitOptions>(options));
    out.measure = "Dice";
    for (const auto& f : r.phonemes) out.lines.push_back({f.phoneme, f.dice_before, f.dice_after, f.iterations});
    out.changes = changes_of(set, r.indices, r.phonemes);
    out.interrupted = r.interrupted;
    return out;
  }
  std::vector<training::TongueObservation> observations;
  for (const Phoneme p : data.phonemes())
    if (wanted(options, p)) observations.push_back(*data.observation(p));
  const head::Head head(set);
  const training::TongueFitResult r = training::fit_tongue(head, set, observations, solver_options<training::TongueFitOptions>(options));
  out.measure = "RMS mm";
  for (const auto& f : r.phonemes) out.lines.push_back({f.phoneme, f.rms_before_mm, f.rms_after_mm, f.iterations});
  out.changes = changes_of(set, r.indices, r.phonemes);
  out.interrupted = r.interrupted;
  return out;
}

}  // namespace vl::workbench
