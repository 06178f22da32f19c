// How well a parameter set fits measured tracks: normalised RMS (seed section 7: "RMS error
// between these curves (normalized for parameter range)").
//
// For parameter p over a set of utterances: RMS_p = sqrt(mean over every measured frame of
// (F_p(t) - y)^2), F from the synthesis engine's Cohen–Massaro model; normalised RMS_p =
// RMS_p / (max_p - min_p). The overall figure is the mean of normalised RMS_p over the
// parameters (each parameter counts once, whatever its number of frames).
//
// The training report (docs/formats.md, "visemelab.training-report.v1") gives it for the
// initial and the trained set, on training and held-out utterances, overall and per parameter.
//
//   auto rms = vl::training::normalised_rms(set, corpus, split.held_out, {"jaw_rotation"});
//   double overall = rms.overall;
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "visemelab/synthesis/parameter_set.hpp"
#include "visemelab/training/corpus.hpp"
#include "visemelab/training/trainer.hpp"

namespace vl::training {

struct ParameterRms {
  std::string parameter;
  double normalised_rms = 0.0;
  std::size_t frames = 0;
};

struct RmsSummary {
  double overall = 0.0;                 ///< mean over parameters with frames; NaN if none
  std::vector<ParameterRms> per_parameter;
  std::size_t utterances = 0;
};

RmsSummary normalised_rms(const ParameterSet& set, const Corpus& corpus, const std::vector<std::size_t>& utterances,
                          const std::vector<std::string>& parameters);

struct FitReport {
  RmsSummary initial_training, initial_held_out, trained_training, trained_held_out;
};

FitReport evaluate_fit(const ParameterSet& init, const Corpus& corpus, const TrainResult& result);

/// The report document (format "visemelab.training-report.v1").
nlohmann::ordered_json report_json(const FitReport& report, const TrainResult& result, const Corpus& corpus,
                                   const ParameterSet& init, const TrainOptions& options);

/// Human-readable table: overall and per-parameter normalised RMS (percent), before and after.
std::string report_text(const FitReport& report, const TrainResult& result);

}  // namespace vl::training
