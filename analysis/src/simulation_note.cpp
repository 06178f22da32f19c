#include "visemelab/analysis/simulation_note.hpp"

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"

namespace vl {

std::vector<SimulationNote> simulation_notes(const std::vector<InputFile>& inputs) {
  std::vector<SimulationNote> out;
  for (const auto& in : inputs) {
    // The naming rule of docs/formats.md §6.5: the CSV's extension replaced by .observer.json.
    std::filesystem::path record = in.path;
    record.replace_extension(".observer.json");
    if (!std::filesystem::exists(record)) continue;
    const std::string src = record.string();
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file(record));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(src, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("format") || j["format"] != "visemelab.simulated-observer.v1")
      throw InputError(src, "format: expected 'visemelab.simulated-observer.v1'");
    for (const char* key : {"kind", "summary"})
      if (!j.contains(key) || !j[key].is_string()) throw InputError(src, std::string(key) + ": missing or not a string");
    out.push_back({in.path, record, j["kind"].get<std::string>(), j["summary"].get<std::string>()});
  }
  return out;
}

}  // namespace vl
