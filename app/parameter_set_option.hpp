// `--params` for the commands that synthesise or fit (`tracks`, `render`, `fit-markers`):
// the parameter set file given, or the bundled baseline when the option is left empty.
// Header-only: included only by commands that already need vl_synthesis.
#pragma once
#include <filesystem>
#include <string>

#include "visemelab/synthesis/parameter_set.hpp"

namespace vl::cli {

inline ParameterSet load_parameter_set_option(const std::string& path) {
  return ParameterSet::load(path.empty() ? ParameterSet::bundled_path("baseline") : std::filesystem::path(path));
}

}  // namespace vl::cli
