// Normalised RMS of a parameter set against measured tracks, and the training report.
#include "visemelab/training/fit_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "visemelab/common/version.hpp"
#include "visemelab/synthesis/coarticulation.hpp"

namespace vl::training {

RmsSummary normalised_rms(const ParameterSet& set, const Corpus& corpus, const std::vector<std::size_t>& utterances,
                          const std::vector<std::string>& parameters) {
  const auto model = make_coarticulation_model("cohen-massaro");
  std::vector<double> sum_sq(parameters.size(), 0.0);
  std::vector<std::size_t> frames(parameters.size(), 0);
  for (std::size_t u : utterances) {
    const Utterance& utt = corpus.utterances[u];
    const Tracks model_tracks = model->evaluate(set, utt.segments, utt.tracks.time_s);
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      const auto measured = utt.tracks.column_of(parameters[j]);
      if (!measured) continue;
      const std::size_t k = *set.index_of(parameters[j]);
      for (std::size_t f = 0; f < utt.tracks.frames(); ++f) {
        const double e = model_tracks.value(f, k) - utt.tracks.value(f, *measured);
        sum_sq[j] += e * e;
      }
      frames[j] += utt.tracks.frames();
    }
  }
  RmsSummary out;
  out.utterances = utterances.size();
  double total = 0.0;
  int counted = 0;
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    ParameterRms r{parameters[j], std::numeric_limits<double>::quiet_NaN(), frames[j]};
    if (frames[j] > 0) {
      r.normalised_rms = std::sqrt(sum_sq[j] / static_cast<double>(frames[j])) / set.parameters()[*set.index_of(parameters[j])].range();
      total += r.normalised_rms;
      ++counted;
    }
    out.per_parameter.push_back(r);
  }
  out.overall = counted > 0 ? total / counted : std::numeric_limits<double>::quiet_NaN();
  return out;
}

FitReport evaluate_fit(const ParameterSet& init, const Corpus& corpus, const TrainResult& r) {
  return FitReport{normalised_rms(init, corpus, r.split.training, r.parameters),
                   normalised_rms(init, corpus, r.split.held_out, r.parameters),
                   normalised_rms(r.trained, corpus, r.split.training, r.parameters),
                   normalised_rms(r.trained, corpus, r.split.held_out, r.parameters)};
}

namespace {

nlohmann::ordered_json number_or_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); }

nlohmann::ordered_json summary_json(const RmsSummary& s) {
  nlohmann::ordered_json j;
  j["utterances"] = s.utterances;
  j["overall"] = number_or_null(s.overall);
  nlohmann::ordered_json per = nlohmann::ordered_json::object();
  for (const auto& p : s.per_parameter) per[p.parameter] = {{"normalised_rms", number_or_null(p.normalised_rms)}, {"frames", p.frames}};
  j["per_parameter"] = per;
  return j;
}

std::string percent(double x) {
  if (!std::isfinite(x)) return "     -";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%5.2f%%", 100.0 * x);
  return buf;
}

}  // namespace

nlohmann::ordered_json report_json(const FitReport& rep, const TrainResult& r, const Corpus& corpus, const ParameterSet& init,
                                   const TrainOptions& o) {
  nlohmann::ordered_json j;
  j["format"] = "visemelab.training-report.v1";
  j["software_version"] = software_version();
  j["corpus"] = {{"path", corpus.path.string()}, {"sha256", corpus.sha256}, {"utterances", corpus.utterances.size()}};
  j["initial_set"] = {{"name", init.name()}, {"path", init.source_path().string()}, {"sha256", init.sha256()}};
  j["trained_set"] = {{"name", r.trained.name()}, {"sha256", r.trained.sha256()}};
  j["settings"] = {{"fit", o.fit.to_string()},
                   {"parameters", r.parameters},
                   {"holdout", o.holdout_fraction},
                   {"seed", o.seed},
                   {"context", o.context_following ? "following" : "none"},
                   {"min_count", o.min_count},
                   {"robust_loss", to_string(o.robust)},
                   {"robust_scale", o.robust_scale},
                   {"max_iterations", o.max_iterations}};
  auto names = [&](const std::vector<std::size_t>& idx) {
    std::vector<std::string> n;
    for (std::size_t u : idx) n.push_back(corpus.utterances[u].name);
    return n;
  };
  j["utterances"] = {{"training", names(r.split.training)}, {"held_out", names(r.split.held_out)}};
  j["interrupted"] = r.interrupted;
  j["context_pairs"] = r.context_pairs;
  j["normalised_rms"] = {
      {"initial", {{"training", summary_json(rep.initial_training)}, {"held_out", summary_json(rep.initial_held_out)}}},
      {"trained", {{"training", summary_json(rep.trained_training)}, {"held_out", summary_json(rep.trained_held_out)}}}};
  nlohmann::ordered_json solver = nlohmann::ordered_json::object();
  for (const auto& f : r.fits)
    solver[f.parameter] = {{"solved", f.solved},       {"iterations", f.iterations}, {"initial_cost", f.initial_cost},
                           {"final_cost", f.final_cost}, {"residuals", f.residuals},   {"slots", f.slots},
                           {"time_s", f.time_s},         {"termination", f.termination}};
  j["solver"] = {{"total_iterations", r.total_iterations()}, {"wall_time_s", r.wall_time_s}, {"per_parameter", solver}};
  return j;
}

std::string report_text(const FitReport& rep, const TrainResult& r) {
  std::ostringstream out;
  out << "normalised RMS (RMS / (max - min)); " << rep.initial_training.utterances << " training, "
      << rep.initial_held_out.utterances << " held-out utterances\n";
  out << "parameter               initial/train  trained/train  initial/held  trained/held\n";
  char line[256];
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    std::snprintf(line, sizeof line, "%-22s  %13s  %13s  %12s  %12s\n", r.parameters[j].c_str(),
                  percent(rep.initial_training.per_parameter[j].normalised_rms).c_str(),
                  percent(rep.trained_training.per_parameter[j].normalised_rms).c_str(),
                  percent(rep.initial_held_out.per_parameter[j].normalised_rms).c_str(),
                  percent(rep.trained_held_out.per_parameter[j].normalised_rms).c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, "%-22s  %13s  %13s  %12s  %12s\n", "overall", percent(rep.initial_training.overall).c_str(),
                percent(rep.trained_training.overall).c_str(), percent(rep.initial_held_out.overall).c_str(),
                percent(rep.trained_held_out.overall).c_str());
  out << line;
  out << "Ceres: " << r.total_iterations() << " iterations in " << r.wall_time_s << " s"
      << (r.context_pairs ? ", " + std::to_string(r.context_pairs) + " context pairs" : std::string())
      << (r.interrupted ? " (INTERRUPTED: best definitions so far)" : "") << "\n";
  return out.str();
}

}  // namespace vl::training
