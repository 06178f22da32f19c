// Landmarks files (docs/formats.md "Landmarks files"; landmarks.hpp).
#include "visemelab/reshape/landmarks.hpp"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/csv.hpp"
#include "visemelab/common/error.hpp"

namespace vl::reshape {
namespace {

using json = nlohmann::ordered_json;

std::string known_names(const std::vector<head::HeadLandmark>& canonical) {
  std::string s;
  for (const auto& l : canonical) s += (s.empty() ? "" : ", ") + l.name;
  return s;
}

}  // namespace

Landmarks read_landmarks(const std::filesystem::path& path) {
  const std::string src = path.string();
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::parse_error& e) {
    throw InputError(src, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(src, "must be a JSON object");
  const auto fmt = j.find("format");
  if (fmt == j.end() || !fmt->is_string()) throw InputError(src, std::string("format: missing (expected \"") + kLandmarksFormat + "\")");
  if (fmt->get<std::string>() != kLandmarksFormat)
    throw InputError(src, "format: '" + fmt->get<std::string>() + "' is not " + kLandmarksFormat);
  const auto lm = j.find("landmarks");
  if (lm == j.end() || !lm->is_object() || lm->empty()) throw InputError(src, "landmarks: missing or not an object of name: [x, y, z]");
  Landmarks out;
  for (auto it = lm->begin(); it != lm->end(); ++it) {
    const json& v = it.value();
    const std::string at = "landmarks." + it.key();
    if (!v.is_array() || v.size() != 3) throw InputError(src, at + ": must be [x, y, z]");
    Landmark l{it.key(), {}};
    for (int k = 0; k < 3; ++k) {
      if (!v[static_cast<std::size_t>(k)].is_number()) throw InputError(src, at + ": must be [x, y, z] numbers");
      const double c = v[static_cast<std::size_t>(k)].get<double>();
      if (!std::isfinite(c)) throw InputError(src, at + ": coordinate is not a finite number");
      l.position[k] = c;
    }
    out.push_back(std::move(l));
  }
  return out;
}

std::string landmarks_json(const Landmarks& landmarks) {
  std::string s = std::string("{\n  \"format\": \"") + kLandmarksFormat + "\",\n  \"landmarks\": {\n";
  for (std::size_t k = 0; k < landmarks.size(); ++k) {
    const glm::dvec3 p = landmarks[k].position;
    s += "    " + json(landmarks[k].name).dump() + ": [" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) + "]" +
         (k + 1 < landmarks.size() ? ",\n" : "\n");
  }
  return s + "  }\n}\n";
}

void write_landmarks(const std::filesystem::path& path, const Landmarks& landmarks) {
  write_file_atomically(path, landmarks_json(landmarks));
}

Landmarks matched_landmarks(const Landmarks& given, const std::vector<head::HeadLandmark>& canonical, const std::string& source) {
  std::set<std::string> seen;
  for (const Landmark& l : given) {
    bool known = false;
    for (const auto& c : canonical) known = known || c.name == l.name;
    if (!known)
      throw InputError(source, "landmark '" + l.name + "' is not one of the head's landmarks (" + known_names(canonical) + ")");
    if (!seen.insert(l.name).second) throw InputError(source, "landmark '" + l.name + "' is given twice");
  }
  Landmarks out;
  for (const auto& c : canonical) {
    const Landmark* found = nullptr;
    for (const Landmark& l : given)
      if (l.name == c.name) found = &l;
    if (!found)
      throw InputError(source, "landmark '" + c.name + "' is missing (the head needs all of: " + known_names(canonical) + ")");
    out.push_back(*found);
  }
  return out;
}

Landmarks landmarks_of(const head::Head& head) {
  Landmarks out;
  for (const auto& l : head.landmarks()) out.push_back({l.name, glm::dvec3(l.position_mm)});
  return out;
}

}  // namespace vl::reshape
