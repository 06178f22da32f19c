// The articulation workbench's editing of a parameter set (seed section 9, Figure 5: the
// development system whose sliders set each phoneme's targets and dominance). An EditSession holds
// the set as loaded and as edited, every change as one undoable step, and saves the edited set as
// the loaded file with only the edited fields changed: the JSON document read from disk is
// patched (its key order, its missing fields and everything the workbench does not edit stay as
// they were), validated by loading it back, and written atomically.
//
// Values are kept to 0.0001 of their unit (a slider's 16.2 is saved as 16.2, not as the nearest
// float's 16.200000762939453).
//
//   auto s = vl::workbench::EditSession::open("data/parameter_sets/baseline.json");
//   const std::size_t k = s.set().index_of("tongue_tip_height").value();
//   s.set_value(vl::Phoneme::T, k, vl::workbench::Field::Target, 16.0);  // a step
//   s.undo();                                                             // and back
//   s.save("t-higher.json");
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "visemelab/common/phoneme.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::workbench {

/// A field of a phoneme's definition of one parameter (Cohen & Massaro 1993; parameter_set.hpp).
enum class Field { Target, Alpha, ThetaAnticipatory, ThetaCarryover, C, PeakOffset };
inline constexpr Field kAllFields[] = {Field::Target, Field::Alpha, Field::ThetaAnticipatory, Field::ThetaCarryover, Field::C,
                                       Field::PeakOffset};

/// The field's key in the parameter set's JSON ("target", "alpha", ..., "peak_offset_s").
std::string_view field_key(Field f);
double field_value(const Definition& d, Field f);
void set_field_value(Definition& d, Field f, double value);

/// The range a slider offers for a field: the parameter's own range for the target; for the
/// dominance fields a range that holds every bundled set's values with room to explore (alpha
/// 0.05..10, the rates 1..60 per s^c, c 0.3..3, the peak's offset -0.15..0.15 s).
struct FieldRange {
  double min = 0.0, max = 1.0;
};
FieldRange field_range(const ParameterSpec& spec, Field f);

/// One field changed: where, and from what to what.
struct Change {
  Phoneme phoneme = Phoneme::SIL;
  std::size_t parameter = 0;  ///< set index
  Field field = Field::Target;
  double before = 0.0, after = 0.0;
};

class EditSession {
 public:
  /// Reads and validates `path` (ParameterSet::load's InputError naming the file and field).
  static EditSession open(const std::filesystem::path& path);

  const ParameterSet& set() const { return current_; }
  const ParameterSet& loaded() const { return loaded_; }
  const std::filesystem::path& path() const { return path_; }

  /// Sets one field (rounded to 0.0001). With `continuing`, a change of the same field as the
  /// last step joins that step (a slider being dragged is one step); otherwise it is a new step.
  /// Throws vl::OptionError naming the field for a value the set cannot hold (a target outside
  /// the parameter's range, a dominance field not > 0).
  void set_value(Phoneme p, std::size_t parameter, Field f, double value, bool continuing = false);
  /// Several fields as one step (a fit's result); `label` names the step for the undo list.
  void apply(const std::vector<Change>& changes, const std::string& label);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  /// Each returns false when there is nothing to undo or redo.
  bool undo();
  bool redo();
  /// The step undo() would take back ("tongue_tip_height of /t/", "fit to contours").
  std::string undo_label() const;
  std::size_t steps() const { return undo_.size(); }

  /// Every field where the edited set differs from the loaded file, phoneme then parameter order.
  std::vector<Change> changes() const;
  bool modified() const { return !changes().empty(); }

  /// The loaded document with the changes written into it.
  nlohmann::ordered_json document() const;
  /// Writes document() to `path` (dump(2), atomically) after loading it back and checking it is
  /// the edited set (vl::InputError naming the file otherwise; the file is then not written).
  /// The saved file becomes the one the session edits: changes() is empty after it.
  void save(const std::filesystem::path& path);

 private:
  struct Step {
    ParameterSet before;
    std::string label;
    std::optional<std::pair<std::pair<Phoneme, std::size_t>, Field>> field;  ///< for `continuing`
  };
  EditSession(ParameterSet set, nlohmann::ordered_json doc, std::filesystem::path path);
  void begin_step(std::string label, std::optional<std::pair<std::pair<Phoneme, std::size_t>, Field>> field);
  /// Moves the newest step of `from` onto `to` (undo: undo_ to redo_; redo: the reverse).
  bool step_back(std::vector<Step>& from, std::vector<Step>& to);

  ParameterSet loaded_, current_;
  nlohmann::ordered_json doc_;
  std::filesystem::path path_;
  std::vector<Step> undo_, redo_;
};

}  // namespace vl::workbench
