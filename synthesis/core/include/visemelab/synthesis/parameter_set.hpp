// Parameter sets: the versioned phoneme definitions that drive the head.
//
// A parameter set (JSON, format "visemelab.parameter-set.v1", pinned in docs/formats.md) names
// the control parameters with their ranges and, for each phoneme and parameter, a target and the
// Cohen & Massaro (1993) dominance shape: alpha, theta_anticipatory, theta_carryover (1/s^c), c,
// peak_offset_s. Pairs that are not listed take target = the parameter's neutral and the dominance
// fields from "defaults"; listed pairs with missing fields take them from "defaults".
// An optional "context" section holds definitions conditional on the following phoneme, keyed
// "s+uw" (definition of /s/ when /uw/ follows; seed section 7).
// A phoneme may carry an optional "offglide" block (diphthongs /ay aw oy ey ow/): a second
// target for some parameters with its own dominance, peaking late in the segment, so that the
// segment moves from its onset to its offglide (see Offglide and coarticulation.hpp).
//
//   vl::ParameterSet set = vl::ParameterSet::load("data/parameter_sets/baseline.json");
//   std::size_t p = set.index_of("lip_protrusion").value();
//   const vl::Definition& d = set.definition(vl::Phoneme::UW, p);   // resolved, never missing
//   std::string h = set.sha256();   // of the file bytes; what clips and reports record
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "visemelab/common/phoneme.hpp"

namespace vl {

/// One control parameter of the head, with its documented range.
struct ParameterSpec {
  std::string name;     ///< e.g. "jaw_rotation"
  double min = 0.0;
  double max = 1.0;
  double neutral = 0.0; ///< rest value; target of pairs that are not listed
  std::string unit;     ///< "deg", "mm", "fraction"
  double range() const { return max - min; }
};

/// The definition of one phoneme for one parameter (Cohen & Massaro 1993).
struct Definition {
  double target = 0.0;
  double alpha = 1.0;               ///< dominance magnitude, > 0
  double theta_anticipatory = 12.0; ///< rate before the peak, 1/s^c, > 0
  double theta_carryover = 12.0;    ///< rate after the peak, 1/s^c, > 0
  double c = 1.0;                   ///< exponent, > 0
  double peak_offset_s = 0.0;       ///< peak relative to the segment centre
};

/// The dominance fields shared by unlisted pairs (target comes from the parameter's neutral).
struct DefinitionDefaults {
  double alpha = 1.0, theta_anticipatory = 12.0, theta_carryover = 12.0, c = 1.0, peak_offset_s = 0.0;
};

/// The moving target of a diphthong: for each parameter it lists, the segment is two dominance
/// sources, the onset (the phoneme's ordinary definition, anchored at onset_peak_fraction of the
/// segment) and the offglide (its own definition, anchored at peak_fraction); each source's
/// peak is its anchor plus its own peak_offset_s. Parameters it does not list keep the single
/// source at the segment centre. JSON: segments.<phoneme>.offglide (docs/formats.md).
struct Offglide {
  double onset_peak_fraction = 0.3;  ///< of the segment's duration from its start, in [0, 1)
  double peak_fraction = 0.8;        ///< > onset_peak_fraction, <= 1
  std::vector<std::optional<Definition>> definitions;  ///< per parameter; empty = not listed
  bool lists(std::size_t k) const { return k < definitions.size() && definitions[k].has_value(); }
};

class ParameterSet {
 public:
  /// Reads and validates a file. Throws InputError("<file>", "<json.path>: <problem>").
  static ParameterSet load(const std::filesystem::path& path);
  /// Validates a JSON document; `source` names it in messages.
  static ParameterSet from_json(const nlohmann::ordered_json& doc, const std::string& source);
  /// The bundled sets: data/parameter_sets/<name>.json under data_root().
  static std::filesystem::path bundled_path(const std::string& name);

  /// Canonical JSON (listed pairs only, every field written). save() writes dump(2) + "\n".
  nlohmann::ordered_json to_json() const;
  void save(const std::filesystem::path& path) const;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  void set_name(std::string n) { name_ = std::move(n); }
  void set_description(std::string d) { description_ = std::move(d); }
  const std::vector<ParameterSpec>& parameters() const { return parameters_; }
  std::size_t parameter_count() const { return parameters_.size(); }
  std::optional<std::size_t> index_of(const std::string& parameter) const;
  const DefinitionDefaults& defaults() const { return defaults_; }

  /// Resolved definition (listed or defaulted) of phoneme p for parameter index k.
  const Definition& definition(Phoneme p, std::size_t k) const;
  /// Every parameter at p's target, in set order (the defaults' where p lists none): the pose of
  /// the phoneme on its own, uncoarticulated (the tutor's pictures, the tongue fits' start).
  std::vector<double> targets(Phoneme p) const;
  /// True if the pair is written in the file's "segments" section.
  bool is_listed(Phoneme p, std::size_t k) const;
  /// Replaces a definition and marks it listed (training writes through this).
  void set_definition(Phoneme p, std::size_t k, const Definition& d);

  /// Context-conditional definition of `p` when `next` follows, if the set has one.
  const Definition* context_definition(Phoneme p, Phoneme next, std::size_t k) const;
  void set_context_definition(Phoneme p, Phoneme next, std::size_t k, const Definition& d);
  bool has_context() const { return !context_.empty(); }
  std::size_t context_pair_count() const;

  /// The phoneme's offglide block, if it has one (its definitions are resolved: fields missing
  /// in the file come from the phoneme's own definition of that parameter).
  const Offglide* offglide(Phoneme p) const;
  /// The offglide definition of phoneme p for parameter k, if the block lists it.
  const Definition* offglide_definition(Phoneme p, std::size_t k) const;
  /// Creates the block with the given timing if needed (throws std::invalid_argument unless
  /// 0 <= onset < peak <= 1) and sets (training writes through this) one definition.
  void set_offglide_timing(Phoneme p, double onset_peak_fraction, double peak_fraction);
  void set_offglide_definition(Phoneme p, std::size_t k, const Definition& d);
  bool has_offglides() const;

  /// SHA-256 of the file it was loaded from; for a set built or changed in memory, of what
  /// save() would write.
  std::string sha256() const;
  /// Path it was loaded from (empty if built in memory).
  const std::filesystem::path& source_path() const { return source_path_; }

 private:
  std::string name_, description_;
  std::vector<ParameterSpec> parameters_;
  DefinitionDefaults defaults_;
  // [phoneme][parameter]
  std::array<std::vector<Definition>, kPhonemeCount> table_;
  std::array<std::vector<bool>, kPhonemeCount> listed_;
  // (phoneme, next) -> per-parameter optional definition
  std::map<std::pair<Phoneme, Phoneme>, std::vector<std::optional<Definition>>> context_;
  std::array<std::optional<Offglide>, kPhonemeCount> offglide_;
  std::filesystem::path source_path_;
  std::string file_sha256_;  // empty once modified in memory
};

}  // namespace vl
