// `--layout NAME|FILE` for the commands that place EPG electrodes (`epg`, `fit-tongue --epg`):
// a bundled layout by name (reading62, palatometer96), or a layout file. Header-only: included
// only by commands that already link vl_epg.
//
//   const vl::epg::ElectrodeLayout layout = vl::cli::load_layout_option(o->layout);
#pragma once
#include <filesystem>
#include <string>

#include "visemelab/common/error.hpp"
#include "visemelab/epg/layout.hpp"

namespace vl::cli {

inline vl::epg::ElectrodeLayout load_layout_option(const std::string& value) {
  const std::filesystem::path given(value);
  const bool bare_name = !given.has_parent_path() && !given.has_extension();
  if (bare_name && !std::filesystem::exists(given)) {
    const auto bundled = vl::epg::ElectrodeLayout::bundled_path(value);
    if (!std::filesystem::exists(bundled))
      throw vl::InputError("--layout", "'" + value + "' is neither a layout file nor a bundled layout (reading62, palatometer96)");
    return vl::epg::ElectrodeLayout::load(bundled);
  }
  return vl::epg::ElectrodeLayout::load(given);
}

}  // namespace vl::cli
