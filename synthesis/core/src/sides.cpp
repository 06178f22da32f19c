// vl::with_sides (sides.hpp): through the set's canonical JSON, so every place a parameter is
// named (parameters, segments, offglide definitions, contexts) is split the same way.
#include "visemelab/synthesis/sides.hpp"

#include <algorithm>

#include "visemelab/common/error.hpp"
#include "visemelab/synthesis/head_parameters.hpp"

namespace vl {
namespace {

using json = nlohmann::ordered_json;

/// `obj` with each key of `names` replaced, in place, by <key>_left and <key>_right.
json split_keys(const json& obj, const std::vector<std::string>& names) {
  json out = json::object();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(names.begin(), names.end(), it.key()) != names.end()) {
      out[it.key() + "_left"] = it.value();
      out[it.key() + "_right"] = it.value();
    } else {
      out[it.key()] = it.value();
    }
  }
  return out;
}

/// A phoneme's (or context's) definitions, with its offglide block's definitions split too.
json split_definitions(const json& defs, const std::vector<std::string>& names) {
  json out = split_keys(defs, names);
  if (out.contains("offglide") && out["offglide"].contains("definitions"))
    out["offglide"]["definitions"] = split_keys(out["offglide"]["definitions"], names);
  return out;
}

}  // namespace

ParameterSet with_sides(const ParameterSet& set, const std::vector<std::string>& names) {
  std::vector<std::string> split = names;
  if (split.empty()) {
    for (const ParameterSpec& p : set.parameters())
      if (const HeadParameter* h = find_head_parameter(p.name); h && h->sided) split.push_back(p.name);
  }
  for (const std::string& n : split) {
    const HeadParameter* h = find_head_parameter(n);
    if (!set.index_of(n)) throw OptionError("sides", "'" + n + "' is not a parameter of set '" + set.name() + "' (in its symmetric form)");
    if (h == nullptr || !h->sided) throw OptionError("sides", "'" + n + "' cannot be given per side (the head moves it as one)");
  }
  json doc = set.to_json();
  doc["name"] = set.name() + "-sides";
  doc["parameters"] = split_keys(doc["parameters"], split);
  for (const char* section : {"segments", "context"}) {
    if (!doc.contains(section)) continue;
    for (auto& [key, defs] : doc[section].items()) defs = split_definitions(defs, split);
  }
  return ParameterSet::from_json(doc, set.name() + " (per side)");
}

}  // namespace vl
