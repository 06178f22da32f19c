// The tidy trials CSV that `visemelab run` / the experiment export writes: reading it and
// refusing inputs that must not be pooled.
//
// One row per trial; the analysis needs the columns participant, session, practice, word,
// talker, response, parameter_set_sha256 and simulated (others, such as group, are kept when
// present). Several files are concatenated in the order given.
//
//   vl::TrialLog log = vl::load_trials({"exp1.csv", "exp1_day2.csv"});
//   vl::check_poolable(log, /*allow_mixed=*/false);   // throws OptionError("allow_mixed") on a mix
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vl {

struct Trial {
  std::string source;      ///< file name, for messages and the unscorable list
  int line = 0;            ///< line in that file
  std::string participant, group, session, word, talker, response, parameter_set_sha256;
  bool practice = false;
  bool simulated = false;
};

struct InputFile {
  std::filesystem::path path;
  std::string sha256;
};

struct TrialLog {
  std::vector<Trial> trials;
  std::vector<InputFile> inputs;
};

/// Columns without which a trial cannot be scored (their absence is an InputError naming them).
const std::vector<std::string>& required_trial_columns();

/// Reads and concatenates the files; throws InputError naming file, line and column for a
/// missing column or a practice/simulated value other than 1 or 0.
TrialLog load_trials(const std::vector<std::filesystem::path>& paths);

/// Throws OptionError("allow_mixed", ...) naming the rows, unless every test (non-practice) trial of a talker comes from one
/// parameter set and the rows are all simulated or all real. `allow_mixed` skips both checks.
void check_poolable(const TrialLog& log, bool allow_mixed);

}  // namespace vl
