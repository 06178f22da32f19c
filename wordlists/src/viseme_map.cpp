#include "visemelab/wordlists/viseme_map.hpp"

#include <nlohmann/json.hpp>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/common/sha256.hpp"

namespace vl {

namespace {

constexpr const char* kFormat = "visemelab.viseme-map.v1";

using nlohmann::json;

/// Validation errors name the file and the JSON path: "default.json: classes[3].phonemes[1]: ...".
[[noreturn]] void fail(const std::string& source, const std::string& json_path, const std::string& problem) {
  throw InputError(source, json_path.empty() ? problem : json_path + ": " + problem);
}

const json& member(const json& obj, const std::string& key, json::value_t type, const std::string& source,
                   const std::string& path) {
  const std::string at = path.empty() ? key : path + "." + key;
  const auto it = obj.find(key);
  if (it == obj.end()) fail(source, at, "missing");
  const bool ok = it->type() == type;
  if (!ok) fail(source, at, std::string("must be ") + (type == json::value_t::string ? "a string" : "an array"));
  return *it;
}

void reject_unknown_keys(const json& obj, std::initializer_list<const char*> known, const std::string& source,
                         const std::string& path) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) fail(source, path.empty() ? key : path + "." + key, "unknown key");
  }
}

/// Shared by load() and from_classes(): checks the document and fills the map's fields.
void parse_document(const json& doc, const std::string& source, std::string& name, std::string& src,
                    std::vector<VisemeClass>& classes, std::array<int, kPhonemeCount>& class_of) {
  if (!doc.is_object()) fail(source, "", "a viseme map must be a JSON object");
  reject_unknown_keys(doc, {"format", "name", "source", "notes", "classes"}, source, "");
  if (member(doc, "format", json::value_t::string, source, "").get<std::string>() != kFormat)
    fail(source, "format", std::string("must be \"") + kFormat + "\"");
  name = member(doc, "name", json::value_t::string, source, "").get<std::string>();
  if (name.empty()) fail(source, "name", "must not be empty");
  src = member(doc, "source", json::value_t::string, source, "").get<std::string>();
  if (src.empty()) fail(source, "source", "must cite where the grouping comes from");
  if (const auto notes = doc.find("notes"); notes != doc.end() && !notes->is_string() && !notes->is_array())
    fail(source, "notes", "must be a string or an array of strings");

  const json& jclasses = member(doc, "classes", json::value_t::array, source, "");
  if (jclasses.empty()) fail(source, "classes", "must not be empty");
  class_of.fill(-1);
  classes.clear();
  for (std::size_t k = 0; k < jclasses.size(); ++k) {
    const std::string at = "classes[" + std::to_string(k) + "]";
    const json& jc = jclasses[k];
    if (!jc.is_object()) fail(source, at, "must be an object {\"name\": ..., \"phonemes\": [...]}");
    reject_unknown_keys(jc, {"name", "phonemes", "notes"}, source, at);
    VisemeClass vc;
    vc.name = member(jc, "name", json::value_t::string, source, at).get<std::string>();
    if (vc.name.empty()) fail(source, at + ".name", "must not be empty");
    const json& jp = member(jc, "phonemes", json::value_t::array, source, at);
    if (jp.empty()) fail(source, at + ".phonemes", "a class needs at least one phoneme");
    for (std::size_t j = 0; j < jp.size(); ++j) {
      const std::string pat = at + ".phonemes[" + std::to_string(j) + "]";
      if (!jp[j].is_string()) fail(source, pat, "must be a string");
      const std::string text = jp[j].get<std::string>();
      const auto p = phoneme_from_arpabet(text);
      if (!p || arpabet(*p) != text)
        fail(source, pat, "unknown phoneme '" + text + "' (lower-case ARPAbet without stress)");
      if (!is_consonant(*p)) fail(source, pat, "'" + text + "' is not a consonant; only consonants have classes");
      int& slot = class_of[index(*p)];
      if (slot >= 0)
        fail(source, pat, "consonant '" + text + "' is in classes " + std::to_string(slot) + " and " + std::to_string(k));
      slot = static_cast<int>(k);
      vc.phonemes.push_back(*p);
    }
    classes.push_back(std::move(vc));
  }
  for (Phoneme p : all_phonemes())
    if (is_consonant(p) && class_of[index(p)] < 0)
      fail(source, "classes", "consonant '" + std::string(arpabet(p)) + "' is in no class");
}

json to_json(const std::string& name, const std::string& source, const std::vector<VisemeClass>& classes) {
  json doc = {{"format", kFormat}, {"name", name}, {"source", source}, {"classes", json::array()}};
  for (const VisemeClass& c : classes) {
    json ph = json::array();
    for (Phoneme p : c.phonemes) ph.push_back(std::string(arpabet(p)));
    doc["classes"].push_back({{"name", c.name}, {"phonemes", ph}});
  }
  return doc;
}
}  // namespace

VisemeMap VisemeMap::load(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string text = read_file(path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers beyond double
    throw InputError(source, std::string("malformed JSON: ") + e.what());
  }
  VisemeMap map;
  parse_document(doc, source, map.name_, map.source_, map.classes_, map.class_of_);
  map.sha256_ = sha256_hex(text);
  return map;
}

std::filesystem::path VisemeMap::default_path() { return data_path("wordlists/visemes/default.json"); }

std::optional<std::size_t> VisemeMap::class_of(Phoneme p) const {
  const int k = class_of_[index(p)];
  if (k < 0) return std::nullopt;
  return static_cast<std::size_t>(k);
}

VisemeMap VisemeMap::from_classes(std::string name, std::string source, std::vector<VisemeClass> classes) {
  const json doc = to_json(name, source, classes);
  VisemeMap map;
  parse_document(doc, "<viseme map '" + name + "'>", map.name_, map.source_, map.classes_, map.class_of_);
  map.sha256_ = sha256_hex(doc.dump(2) + "\n");
  return map;
}

void VisemeMap::save(const std::filesystem::path& path) const {
  write_file_atomically(path, to_json(name_, source_, classes_).dump(2) + "\n");
}

}  // namespace vl
