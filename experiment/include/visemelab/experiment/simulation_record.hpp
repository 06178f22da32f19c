// What produced a simulated trials file: TRIALS.observer.json beside TRIALS.csv, written by
// `visemelab simulate` (docs/formats.md §6.5, "Simulation record"), read by `analyze` so that
// a report says which observer made its data and what that means.
//
//   std::string json = vl::visible_observer_record(observer, {{"features/baseline", sha}});
//   vl::write_file_atomically(vl::simulation_record_path("trials.csv"), json);
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "visemelab/experiment/observer.hpp"
#include "visemelab/experiment/visible_observer.hpp"

namespace vl {

inline constexpr const char* kSimulationRecordFormat = "visemelab.simulated-observer.v1";

/// trials.csv -> trials.observer.json (the extension replaced; none: appended).
std::filesystem::path simulation_record_path(const std::filesystem::path& trials_csv);

/// The record of a table observer (observer.hpp): its file and hash, and that it never looks at
/// the stimuli.
std::string table_observer_record(const ObserverModel& observer);

/// The record of the visible observer: the features folders (folder, SHA-256 of its
/// features.csv), the model and its calibration, and per talker the predicted accuracy, class
/// accuracies, confusion matrix and each word's predicted class distribution.
std::string visible_observer_record(const VisibleObserver& observer,
                                    const std::vector<std::pair<std::string, std::string>>& features);

}  // namespace vl
