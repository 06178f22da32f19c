// Which observer produced a report's simulated trials: the record `visemelab simulate` writes
// beside its trials CSV, TRIALS.observer.json for TRIALS.csv (docs/formats.md §6.5, "Simulation
// record"). The report quotes its kind ("table": a fixed confusion table per talker name, which
// never looks at the stimuli; "visible": answers from the clips' visible-speech features) and its
// plain-language summary of what that means.
//
//   for (const auto& n : vl::simulation_notes(log.inputs)) std::cout << n.kind << ": " << n.summary << "\n";
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "visemelab/analysis/trials.hpp"

namespace vl {

struct SimulationNote {
  std::filesystem::path trials;   ///< the trials CSV
  std::filesystem::path record;   ///< its TRIALS.observer.json
  std::string kind;               ///< "table" or "visible"
  std::string summary;
};

/// The records beside those inputs that have one (inputs without one are skipped). Throws
/// InputError naming the record and key when one is not a simulation record.
std::vector<SimulationNote> simulation_notes(const std::vector<InputFile>& inputs);

}  // namespace vl
