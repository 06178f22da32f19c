#include "visemelab/experiment/simulation_record.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "visemelab/common/version.hpp"

namespace vl {
namespace {

using Json = nlohmann::ordered_json;

Json number_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

}  // namespace

std::filesystem::path simulation_record_path(const std::filesystem::path& trials_csv) {
  std::filesystem::path p = trials_csv;
  p.replace_extension(".observer.json");
  return p;
}

std::string table_observer_record(const ObserverModel& observer) {
  Json j;
  j["format"] = kSimulationRecordFormat;
  j["software_version"] = software_version();
  j["kind"] = "table";
  j["summary"] =
      "Simulated by a table observer (" + observer.path().filename().string() +
      "): each answer was drawn from a fixed table of viseme-class confusions per talker name. It never looked at the "
      "stimuli, so these data check the experiment and analysis pipeline; they say nothing about how well the talkers "
      "can be speechread.";
  j["observer"] = {{"path", observer.path().string()}, {"sha256", observer.sha256()}};
  return j.dump(2) + "\n";
}

std::string visible_observer_record(const VisibleObserver& o, const std::vector<std::pair<std::string, std::string>>& features) {
  Json j;
  j["format"] = kSimulationRecordFormat;
  j["software_version"] = software_version();
  j["kind"] = "visible";
  char tau[64];
  std::snprintf(tau, sizeof tau, "%.4g", o.noise());
  char target[32];
  std::snprintf(target, sizeof target, "%.3f", o.options().target_accuracy);
  j["summary"] =
      "Simulated by the visible observer: each answer is a test word whose mouth-region trajectory (DCT features of "
      "the decoded clip, measured by `visemelab observe`) lies close to the stimulus clip's, drawn with probability "
      "falling exponentially with their time-aligned (DTW) distance. One noise parameter (tau = " + std::string(tau) +
      ") was calibrated on talker '" + o.options().reference_talker + "' to " + target +
      " of initial-consonant visemes correct; every talker is predicted from its own clips with that tau. So "
      "differences between talkers here come from what their clips show, not from a table; the absolute level is "
      "set by the calibration.";
  j["model"] =
      "P(v|w) = exp(-D(w,v)/tau) / sum_u exp(-D(w,u)/tau) over the test words; D = symmetric DTW (diagonal weight 2) "
      "of the per-frame DCT vectors, Euclidean frame cost, normalised by n+m";
  Json f = Json::array();
  for (const auto& [folder, sha] : features) f.push_back({{"folder", folder}, {"features_csv_sha256", sha}});
  j["features"] = f;
  j["reference_talker"] = o.options().reference_talker;
  j["target_accuracy"] = o.options().target_accuracy;
  j["noise_tau"] = o.noise();
  j["chance_accuracy"] = o.chance_accuracy();
  j["test_words"] = o.test_words().size();
  Json talkers = Json::object();
  const auto& names = o.class_names();
  for (const auto& t : o.talkers()) {
    Json tj;
    tj["expected_accuracy"] = o.expected_accuracy(t);
    const auto acc = o.class_accuracy(t);
    Json ca = Json::object();
    for (std::size_t c = 0; c < names.size(); ++c) ca[names[c]] = number_or_null(acc[c]);
    tj["class_accuracy"] = ca;
    const auto m = o.confusions(t);
    Json conf = Json::object();
    for (std::size_t s = 0; s < names.size(); ++s) {
      if (!std::isfinite(m[s][0])) continue;
      Json row = Json::object();
      for (std::size_t r = 0; r < names.size(); ++r) row[names[r]] = m[s][r];
      conf[names[s]] = row;
    }
    tj["confusions"] = conf;
    Json words = Json::object();
    for (const auto& w : o.test_words()) {
      const auto p = o.class_distribution(t, w);
      Json row = Json::object();
      for (std::size_t r = 0; r < names.size(); ++r)
        if (p[r] > 0) row[names[r]] = p[r];
      words[w] = row;
    }
    tj["words"] = words;
    talkers[t] = tj;
  }
  j["talkers"] = talkers;
  return j.dump(2) + "\n";
}

}  // namespace vl
