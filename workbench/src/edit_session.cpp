// vl::workbench::EditSession (edit_session.hpp).
#include "visemelab/workbench/edit_session.hpp"

#include <cmath>
#include <utility>

#include "visemelab/common/atomic_file.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/csv.hpp"

namespace vl::workbench {

namespace {

/// 0.0001 of the unit: finer than any slider, and a value typed as 16.2 is saved as 16.2.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

/// One field of one definition set, the rest of the definition kept (and the pair marked listed).
void write_field(ParameterSet& set, Phoneme p, std::size_t k, Field f, double value) {
  Definition d = set.definition(p, k);
  set_field_value(d, f, value);
  set.set_definition(p, k, d);
}

std::string field_label(const ParameterSet& set, Phoneme p, std::size_t k, Field f) {
  std::string s = set.parameters()[k].name;
  if (f != Field::Target) s += " " + std::string(field_key(f));
  return s + " of /" + std::string(arpabet(p)) + "/";
}

}  // namespace

std::string_view field_key(Field f) {
  switch (f) {
    case Field::Target: return "target";
    case Field::Alpha: return "alpha";
    case Field::ThetaAnticipatory: return "theta_anticipatory";
    case Field::ThetaCarryover: return "theta_carryover";
    case Field::C: return "c";
    case Field::PeakOffset: return "peak_offset_s";
  }
  return "target";
}

double field_value(const Definition& d, Field f) {
  switch (f) {
    case Field::Target: return d.target;
    case Field::Alpha: return d.alpha;
    case Field::ThetaAnticipatory: return d.theta_anticipatory;
    case Field::ThetaCarryover: return d.theta_carryover;
    case Field::C: return d.c;
    case Field::PeakOffset: return d.peak_offset_s;
  }
  return d.target;
}

void set_field_value(Definition& d, Field f, double value) {
  switch (f) {
    case Field::Target: d.target = value; break;
    case Field::Alpha: d.alpha = value; break;
    case Field::ThetaAnticipatory: d.theta_anticipatory = value; break;
    case Field::ThetaCarryover: d.theta_carryover = value; break;
    case Field::C: d.c = value; break;
    case Field::PeakOffset: d.peak_offset_s = value; break;
  }
}

FieldRange field_range(const ParameterSpec& spec, Field f) {
  switch (f) {
    case Field::Target: return {spec.min, spec.max};
    case Field::Alpha: return {0.05, 10.0};
    case Field::ThetaAnticipatory:
    case Field::ThetaCarryover: return {1.0, 60.0};
    case Field::C: return {0.3, 3.0};
    case Field::PeakOffset: return {-0.15, 0.15};
  }
  return {spec.min, spec.max};
}

EditSession::EditSession(ParameterSet set, nlohmann::ordered_json doc, std::filesystem::path path)
    : loaded_(set), current_(std::move(set)), doc_(std::move(doc)), path_(std::move(path)) {}

EditSession EditSession::open(const std::filesystem::path& path) {
  ParameterSet set = ParameterSet::load(path);  // validates, naming the file and field
  // load() has parsed the same bytes successfully, so this parse cannot fail.
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(read_file(path));
  return EditSession(std::move(set), std::move(doc), path);
}

void EditSession::begin_step(std::string label, std::optional<std::pair<std::pair<Phoneme, std::size_t>, Field>> field) {
  undo_.push_back({current_, std::move(label), field});
  redo_.clear();
}

void EditSession::set_value(Phoneme p, std::size_t k, Field f, double value, bool continuing) {
  if (k >= current_.parameter_count())
    throw OptionError("parameter", "index " + std::to_string(k) + " is past the set's " + std::to_string(current_.parameter_count()));
  const ParameterSpec& spec = current_.parameters()[k];
  const std::string where = "segments." + std::string(arpabet(p)) + "." + spec.name + "." + std::string(field_key(f));
  value = rounded(value);
  if (!std::isfinite(value)) throw OptionError(where, "must be finite");
  if (f == Field::Target && (value < spec.min || value > spec.max))
    throw OptionError(where, format_fixed(value, 4) + " is outside [" + format_fixed(spec.min, 4) + ", " + format_fixed(spec.max, 4) + "]");
  if (f != Field::Target && f != Field::PeakOffset && !(value > 0)) throw OptionError(where, "must be > 0, got " + format_fixed(value, 4));
  if (field_value(current_.definition(p, k), f) == value && current_.is_listed(p, k)) return;
  const auto key = std::make_pair(std::make_pair(p, k), f);
  if (!(continuing && !undo_.empty() && undo_.back().field == key && redo_.empty())) begin_step(field_label(current_, p, k, f), key);
  write_field(current_, p, k, f, value);
}

void EditSession::apply(const std::vector<Change>& changes, const std::string& label) {
  if (changes.empty()) return;
  ParameterSet next = current_;
  for (const Change& c : changes) write_field(next, c.phoneme, c.parameter, c.field, rounded(c.after));
  begin_step(label, std::nullopt);
  current_ = std::move(next);
}

bool EditSession::step_back(std::vector<Step>& from, std::vector<Step>& to) {
  if (from.empty()) return false;
  Step s = std::move(from.back());
  from.pop_back();
  to.push_back({current_, s.label, std::nullopt});
  current_ = std::move(s.before);
  return true;
}

bool EditSession::undo() { return step_back(undo_, redo_); }
bool EditSession::redo() { return step_back(redo_, undo_); }

std::string EditSession::undo_label() const { return undo_.empty() ? "" : undo_.back().label; }

std::vector<Change> EditSession::changes() const {
  std::vector<Change> out;
  for (const Phoneme p : all_phonemes())
    for (std::size_t k = 0; k < current_.parameter_count(); ++k) {
      const Definition& a = loaded_.definition(p, k);
      const Definition& b = current_.definition(p, k);
      for (const Field f : kAllFields)
        if (field_value(a, f) != field_value(b, f)) out.push_back({p, k, f, field_value(a, f), field_value(b, f)});
    }
  return out;
}

nlohmann::ordered_json EditSession::document() const {
  nlohmann::ordered_json doc = doc_;
  for (const Change& c : changes()) {
    // Only the changed field is written: a pair the file does not list, or lists without this
    // field, keeps taking its other fields from "defaults" (parameter_set.hpp).
    nlohmann::ordered_json& pair = doc["segments"][std::string(arpabet(c.phoneme))][current_.parameters()[c.parameter].name];
    pair[std::string(field_key(c.field))] = c.after;
  }
  return doc;
}

void EditSession::save(const std::filesystem::path& path) {
  const nlohmann::ordered_json doc = document();
  const ParameterSet back = ParameterSet::from_json(doc, path.string());
  for (const Phoneme p : all_phonemes())
    for (std::size_t k = 0; k < current_.parameter_count(); ++k)
      for (const Field f : kAllFields)
        if (field_value(back.definition(p, k), f) != field_value(current_.definition(p, k), f))
          throw InputError(path.string(), "segments." + std::string(arpabet(p)) + "." + current_.parameters()[k].name + "." +
                                              std::string(field_key(f)) + ": the patched file does not read back as edited; not written");
  write_file_atomically(path, doc.dump(2) + "\n");
  loaded_ = ParameterSet::load(path);
  current_ = loaded_;
  doc_ = doc;
  path_ = path;
}

}  // namespace vl::workbench
