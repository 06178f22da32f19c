// Parameter-set loading, validation and canonical output. Messages name the JSON path of the
// offending field, e.g. "segments.uw.lip_protrusion.alpha: must be > 0".
#include "visemelab/synthesis/parameter_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/paths.hpp"
#include "visemelab/common/sha256.hpp"
#include "visemelab/synthesis/head_parameters.hpp"

namespace vl {
namespace {

constexpr const char* kFormat = "visemelab.parameter-set.v1";
// Key of a phoneme's diphthong block inside its "segments" entry; no parameter may take it.
constexpr const char* kOffglide = "offglide";

using json = nlohmann::ordered_json;

class Validator {
 public:
  explicit Validator(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_, path + ": " + problem);
  }
  const json& object(const json& parent, const std::string& key, const std::string& path) const {
    if (!parent.contains(key)) fail(path.empty() ? key : path + "." + key, "missing");
    const json& v = parent.at(key);
    if (!v.is_object()) fail(path.empty() ? key : path + "." + key, "must be an object");
    return v;
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "must be a number");
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "must be finite");
    return d;
  }
  std::string string(const json& parent, const std::string& key, const std::string& path, bool required) const {
    if (!parent.contains(key)) {
      if (required) fail(path, "missing");
      return {};
    }
    if (!parent.at(key).is_string()) fail(path, "must be a string");
    return parent.at(key).get<std::string>();
  }

 private:
  std::string source_;
};

// Reads the dominance fields of one definition object over `base`; `allow_target` is false for
// the "defaults" object. Unknown keys are errors: a misspelt field must not be silently ignored.
Definition read_definition(const Validator& v, const json& obj, const std::string& path, Definition base,
                           bool allow_target) {
  if (!obj.is_object()) v.fail(path, "must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& key = it.key();
    const std::string field = path + "." + key;
    double x = v.number(it.value(), field);
    if (key == "target" && allow_target) base.target = x;
    else if (key == "alpha") base.alpha = x;
    else if (key == "theta_anticipatory") base.theta_anticipatory = x;
    else if (key == "theta_carryover") base.theta_carryover = x;
    else if (key == "c") base.c = x;
    else if (key == "peak_offset_s") base.peak_offset_s = x;
    else v.fail(field, "unknown field");
  }
  if (!(base.alpha > 0)) v.fail(path + ".alpha", "must be > 0");
  if (!(base.theta_anticipatory > 0)) v.fail(path + ".theta_anticipatory", "must be > 0");
  if (!(base.theta_carryover > 0)) v.fail(path + ".theta_carryover", "must be > 0");
  if (!(base.c > 0)) v.fail(path + ".c", "must be > 0");
  return base;
}

json definition_json(const Definition& d) {
  return json{{"target", d.target},
              {"alpha", d.alpha},
              {"theta_anticipatory", d.theta_anticipatory},
              {"theta_carryover", d.theta_carryover},
              {"c", d.c},
              {"peak_offset_s", d.peak_offset_s}};
}

void check_target(const Validator& v, const ParameterSpec& spec, double target, const std::string& path) {
  if (target < spec.min || target > spec.max)
    v.fail(path + ".target", "target " + std::to_string(target) + " outside [" + std::to_string(spec.min) +
                                 ", " + std::to_string(spec.max) + "] of " + spec.name);
}

// The head reads each of its parameters in one unit (head_parameters.hpp); a set declaring
// another (rad where the head reads deg) would be drawn wrong by a constant factor, so it is
// refused. Parameters the head does not know (tracks-only sets) keep `unit` as documentation.
void check_unit(const Validator& v, const json& p, const ParameterSpec& spec, const std::string& path) {
  const HeadParameter* head = match_head_parameter(spec.name).parameter;  // <name>_left/_right too
  if (head == nullptr) return;
  const std::string expected = "\"" + std::string(head->unit) + "\"";
  if (!p.contains("unit")) v.fail(path + ".unit", "missing (the head expects " + expected + ")");
  if (spec.unit != head->unit) v.fail(path + ".unit", "\"" + spec.unit + "\" but the head expects " + expected);
}

// segments.<p>.offglide: {"onset_peak_fraction": f0, "peak_fraction": f1, "definitions":
// {"<parameter>": {definition}}}; each definition's missing fields come from p's own.
void read_offglide(const Validator& v, ParameterSet& set, Phoneme p, const json& obj, const std::string& path) {
  if (!obj.is_object()) v.fail(path, "must be an object");
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (it.key() != "onset_peak_fraction" && it.key() != "peak_fraction" && it.key() != "definitions")
      v.fail(path + "." + it.key(), "unknown field (onset_peak_fraction, peak_fraction, definitions)");
  for (const char* key : {"onset_peak_fraction", "peak_fraction", "definitions"})
    if (!obj.contains(key)) v.fail(path + "." + key, "missing");
  const double onset = v.number(obj.at("onset_peak_fraction"), path + ".onset_peak_fraction");
  const double peak = v.number(obj.at("peak_fraction"), path + ".peak_fraction");
  if (onset < 0.0 || onset >= 1.0) v.fail(path + ".onset_peak_fraction", "must be in [0, 1)");
  if (peak <= onset || peak > 1.0) v.fail(path + ".peak_fraction", "must be > onset_peak_fraction and <= 1");
  const json& defs = obj.at("definitions");
  if (!defs.is_object() || defs.empty()) v.fail(path + ".definitions", "must be an object listing at least one parameter");
  set.set_offglide_timing(p, onset, peak);
  for (auto it = defs.begin(); it != defs.end(); ++it) {
    const std::string fpath = path + ".definitions." + it.key();
    auto k = set.index_of(it.key());
    if (!k) v.fail(fpath, "unknown parameter '" + it.key() + "'");
    const Definition d = read_definition(v, it.value(), fpath, set.definition(p, *k), true);
    check_target(v, set.parameters()[*k], d.target, fpath);
    set.set_offglide_definition(p, *k, d);
  }
}

json offglide_json(const Offglide& g, const std::vector<ParameterSpec>& parameters) {
  json defs = json::object();
  for (std::size_t k = 0; k < parameters.size(); ++k)
    if (g.lists(k)) defs[parameters[k].name] = definition_json(*g.definitions[k]);
  return json{{"onset_peak_fraction", g.onset_peak_fraction}, {"peak_fraction", g.peak_fraction}, {"definitions", defs}};
}

}  // namespace

std::filesystem::path ParameterSet::bundled_path(const std::string& name) {
  return data_path("data/parameter_sets/" + name + ".json");
}

ParameterSet ParameterSet::load(const std::filesystem::path& path) {
  std::string text = read_file(path);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors and numbers out of double's range
    throw InputError(path.string(), std::string("malformed JSON: ") + e.what());
  }
  ParameterSet set = from_json(doc, path.string());
  set.source_path_ = path;
  set.file_sha256_ = sha256_hex(text);
  return set;
}

ParameterSet ParameterSet::from_json(const json& doc, const std::string& source) {
  Validator v(source);
  if (!doc.is_object()) v.fail("(root)", "must be an object");
  std::string format = v.string(doc, "format", "format", true);
  if (format != kFormat) v.fail("format", "must be \"" + std::string(kFormat) + "\", found \"" + format + "\"");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    static const char* known[] = {"format", "name", "description", "parameters", "defaults", "segments", "context"};
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) v.fail(it.key(), "unknown key");
  }
  ParameterSet set;
  set.name_ = v.string(doc, "name", "name", true);
  if (set.name_.empty()) v.fail("name", "must not be empty");
  set.description_ = v.string(doc, "description", "description", false);

  const json& params = v.object(doc, "parameters", "");
  if (params.empty()) v.fail("parameters", "must list at least one parameter");
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string path = "parameters." + it.key();
    if (!it.value().is_object()) v.fail(path, "must be an object");
    if (it.key() == kOffglide) v.fail(path, "'offglide' is reserved for a phoneme's diphthong block");
    ParameterSpec spec;
    spec.name = it.key();
    const json& p = it.value();
    for (const char* key : {"min", "max", "neutral"})
      if (!p.contains(key)) v.fail(path + "." + key, "missing");
    spec.min = v.number(p.at("min"), path + ".min");
    spec.max = v.number(p.at("max"), path + ".max");
    spec.neutral = v.number(p.at("neutral"), path + ".neutral");
    spec.unit = v.string(p, "unit", path + ".unit", false);
    check_unit(v, p, spec, path);
    for (auto f = p.begin(); f != p.end(); ++f)
      if (f.key() != "min" && f.key() != "max" && f.key() != "neutral" && f.key() != "unit")
        v.fail(path + "." + f.key(), "unknown field");
    if (!(spec.min < spec.max)) v.fail(path, "min must be < max");
    if (spec.neutral < spec.min || spec.neutral > spec.max) v.fail(path + ".neutral", "outside [min, max]");
    set.parameters_.push_back(spec);
  }
  // Parsed as ordered_json so that the parameters keep the file's order:
  // tracks columns and deform() value vectors follow it.

  Definition base;
  if (doc.contains("defaults")) {
    base = read_definition(v, doc.at("defaults"), "defaults", base, false);
    base.target = 0;
  }
  set.defaults_ = {base.alpha, base.theta_anticipatory, base.theta_carryover, base.c, base.peak_offset_s};

  const std::size_t n = set.parameters_.size();
  for (Phoneme ph : all_phonemes()) {
    set.table_[index(ph)].resize(n);
    set.listed_[index(ph)].assign(n, false);
    for (std::size_t k = 0; k < n; ++k) {
      Definition d = base;
      d.target = set.parameters_[k].neutral;
      set.table_[index(ph)][k] = d;
    }
  }

  // Walks "<key>": {"<parameter>": {definition}}; check_key validates the key before its contents.
  // In "segments" (skip_offglide) the "offglide" key is the diphthong block, read afterwards.
  auto read_pairs = [&](const json& section, const std::string& path, auto&& check_key, auto&& store,
                        bool skip_offglide) {
    for (auto it = section.begin(); it != section.end(); ++it) {
      const std::string ppath = path + "." + it.key();
      check_key(it.key(), ppath);
      if (!it.value().is_object()) v.fail(ppath, "must be an object");
      for (auto pit = it.value().begin(); pit != it.value().end(); ++pit) {
        if (skip_offglide && pit.key() == kOffglide) continue;
        const std::string fpath = ppath + "." + pit.key();
        auto k = set.index_of(pit.key());
        if (!k) v.fail(fpath, "unknown parameter '" + pit.key() + "'");
        store(it.key(), ppath, *k, fpath, pit.value());
      }
    }
  };

  if (doc.contains("segments")) {
    const json& segs = v.object(doc, "segments", "");
    auto phoneme_key = [&](const std::string& key, const std::string& ppath) {
      auto ph = phoneme_from_arpabet(key);
      if (!ph || key != arpabet(*ph)) v.fail(ppath, "unknown phoneme '" + key + "' (lower-case ARPAbet without stress, or sil)");
      return *ph;
    };
    read_pairs(segs, "segments", phoneme_key, [&](const std::string& key, const std::string& ppath, std::size_t k,
                                                  const std::string& fpath, const json& value) {
      auto ph = std::optional<Phoneme>(phoneme_key(key, ppath));
      Definition d = set.table_[index(*ph)][k];
      d = read_definition(v, value, fpath, d, true);
      check_target(v, set.parameters_[k], d.target, fpath);
      set.table_[index(*ph)][k] = d;
      set.listed_[index(*ph)][k] = true;
    }, true);
    // Offglides last: their missing fields come from the phoneme's own (complete) definitions.
    for (auto it = segs.begin(); it != segs.end(); ++it)
      if (it.value().contains(kOffglide))
        read_offglide(v, set, phoneme_key(it.key(), "segments." + it.key()), it.value().at(kOffglide),
                      "segments." + it.key() + "." + kOffglide);
  }
  if (doc.contains("context")) {
    const json& ctx = v.object(doc, "context", "");
    auto pair_key = [&](const std::string& key, const std::string& ppath) {
      auto plus = key.find('+');
      if (plus == std::string::npos) v.fail(ppath, "context key must be '<phoneme>+<following phoneme>'");
      auto a = phoneme_from_arpabet(key.substr(0, plus));
      auto b = phoneme_from_arpabet(key.substr(plus + 1));
      if (!a || !b || key.substr(0, plus) != arpabet(*a) || key.substr(plus + 1) != arpabet(*b))
        v.fail(ppath, "unknown phoneme in context key '" + key + "'");
      return std::pair{*a, *b};
    };
    read_pairs(ctx, "context", pair_key, [&](const std::string& key, const std::string& ppath, std::size_t k,
                                             const std::string& fpath, const json& value) {
      auto [a, b] = pair_key(key, ppath);
      Definition d = read_definition(v, value, fpath, set.table_[index(a)][k], true);
      check_target(v, set.parameters_[k], d.target, fpath);
      auto& slot = set.context_[{a, b}];
      slot.resize(n);
      slot[k] = d;
    }, false);
  }
  return set;
}

json ParameterSet::to_json() const {
  json doc;
  doc["format"] = kFormat;
  doc["name"] = name_;
  doc["description"] = description_;
  json params = json::object();
  for (const auto& p : parameters_)
    params[p.name] = json{{"min", p.min}, {"max", p.max}, {"neutral", p.neutral}, {"unit", p.unit}};
  doc["parameters"] = params;
  doc["defaults"] = json{{"alpha", defaults_.alpha},
                         {"theta_anticipatory", defaults_.theta_anticipatory},
                         {"theta_carryover", defaults_.theta_carryover},
                         {"c", defaults_.c},
                         {"peak_offset_s", defaults_.peak_offset_s}};
  json segs = json::object();
  for (Phoneme ph : all_phonemes()) {
    for (std::size_t k = 0; k < parameters_.size(); ++k)
      if (listed_[index(ph)][k]) segs[std::string(arpabet(ph))][parameters_[k].name] = definition_json(table_[index(ph)][k]);
    // A set without offglides writes exactly what it wrote before the block existed (same hash).
    if (const Offglide* g = offglide(ph)) segs[std::string(arpabet(ph))][kOffglide] = offglide_json(*g, parameters_);
  }
  doc["segments"] = segs;
  if (!context_.empty()) {
    json ctx = json::object();
    for (const auto& [key, defs] : context_)
      for (std::size_t k = 0; k < defs.size(); ++k)
        if (defs[k])
          ctx[std::string(arpabet(key.first)) + "+" + std::string(arpabet(key.second))][parameters_[k].name] =
              definition_json(*defs[k]);
    doc["context"] = ctx;
  }
  return doc;
}

void ParameterSet::save(const std::filesystem::path& path) const {
  write_file_atomically(path, to_json().dump(2) + "\n");
}

std::optional<std::size_t> ParameterSet::index_of(const std::string& parameter) const {
  for (std::size_t k = 0; k < parameters_.size(); ++k)
    if (parameters_[k].name == parameter) return k;
  return std::nullopt;
}

const Definition& ParameterSet::definition(Phoneme p, std::size_t k) const { return table_[index(p)][k]; }
bool ParameterSet::is_listed(Phoneme p, std::size_t k) const { return listed_[index(p)][k]; }

std::vector<double> ParameterSet::targets(Phoneme p) const {
  std::vector<double> v;
  v.reserve(parameters_.size());
  for (std::size_t k = 0; k < parameters_.size(); ++k) v.push_back(definition(p, k).target);
  return v;
}

void ParameterSet::set_definition(Phoneme p, std::size_t k, const Definition& d) {
  table_[index(p)][k] = d;
  listed_[index(p)][k] = true;
  file_sha256_.clear();
}

const Definition* ParameterSet::context_definition(Phoneme p, Phoneme next, std::size_t k) const {
  auto it = context_.find({p, next});
  if (it == context_.end() || k >= it->second.size() || !it->second[k]) return nullptr;
  return &*it->second[k];
}

void ParameterSet::set_context_definition(Phoneme p, Phoneme next, std::size_t k, const Definition& d) {
  auto& slot = context_[{p, next}];
  slot.resize(parameters_.size());
  slot[k] = d;
  file_sha256_.clear();
}

const Offglide* ParameterSet::offglide(Phoneme p) const {
  const auto& g = offglide_[index(p)];
  return g ? &*g : nullptr;
}

const Definition* ParameterSet::offglide_definition(Phoneme p, std::size_t k) const {
  const Offglide* g = offglide(p);
  return g && g->lists(k) ? &*g->definitions[k] : nullptr;
}

void ParameterSet::set_offglide_timing(Phoneme p, double onset_peak_fraction, double peak_fraction) {
  if (!(onset_peak_fraction >= 0.0 && onset_peak_fraction < peak_fraction && peak_fraction <= 1.0))
    throw std::invalid_argument("offglide fractions must satisfy 0 <= onset < peak <= 1");
  auto& g = offglide_[index(p)];
  if (!g) g.emplace();
  g->onset_peak_fraction = onset_peak_fraction;
  g->peak_fraction = peak_fraction;
  g->definitions.resize(parameters_.size());
  file_sha256_.clear();
}

void ParameterSet::set_offglide_definition(Phoneme p, std::size_t k, const Definition& d) {
  auto& g = offglide_[index(p)];
  if (!g) throw std::logic_error("set_offglide_timing must come before set_offglide_definition");
  g->definitions.at(k) = d;
  file_sha256_.clear();
}

bool ParameterSet::has_offglides() const {
  return std::any_of(offglide_.begin(), offglide_.end(), [](const auto& g) { return g.has_value(); });
}

std::size_t ParameterSet::context_pair_count() const { return context_.size(); }

std::string ParameterSet::sha256() const {
  if (!file_sha256_.empty()) return file_sha256_;
  return sha256_hex(to_json().dump(2) + "\n");
}

}  // namespace vl
