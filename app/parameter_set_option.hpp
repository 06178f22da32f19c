// `--params` for the commands that synthesise or fit (`tracks`, `render`, `fit-markers`):
// the parameter set file given, or the bundled baseline when the option is left empty. The
// declaration and the loading live together so the default and its help text cannot drift.
// Header-only: included only by commands that already need vl_synthesis.
//
//   vl::cli::add_parameter_set_option(cmd, o->params_path);
//   ...
//   const vl::ParameterSet set = vl::cli::load_parameter_set_option(o->params_path);
#pragma once
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::cli {

/// Declares `--params FILE`; `what` says what the command uses the set for.
inline CLI::Option* add_parameter_set_option(CLI::App& cmd, std::string& path,
                                             const std::string& what = "Parameter set JSON") {
  return cmd.add_option("--params", path, what + " (default: bundled baseline)");
}

inline ParameterSet load_parameter_set_option(const std::string& path) {
  return ParameterSet::load(path.empty() ? ParameterSet::bundled_path("baseline") : std::filesystem::path(path));
}

}  // namespace vl::cli
