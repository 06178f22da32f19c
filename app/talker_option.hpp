// The --talker value of `visemelab stimuli`: NAME=synthetic:PARAMS.json or NAME=video:FOLDER.
//   vl::TalkerSpec t = vl::cli::parse_talker("natural=video:/lab/recordings");
#pragma once
#include <string>

#include "option_flags.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/stimuli/talker.hpp"

namespace vl::cli {

/// Throws InputError(option, ...) naming what is wrong with the text.
inline TalkerSpec parse_talker(const std::string& text, const std::string& option = "--talker") {
  const auto eq = text.find('=');
  const auto colon = eq == std::string::npos ? std::string::npos : text.find(':', eq);
  if (eq == std::string::npos || colon == std::string::npos)
    throw InputError(option, "'" + text + "' is not NAME=synthetic:PARAMS.json or NAME=video:FOLDER");
  TalkerSpec t;
  t.name = text.substr(0, eq);
  const std::string kind = text.substr(eq + 1, colon - eq - 1);
  t.source = text.substr(colon + 1);
  if (kind == "synthetic") t.kind = TalkerKind::Synthetic;
  else if (kind == "video") t.kind = TalkerKind::Video;
  else throw InputError(option, "kind '" + kind + "' in '" + text + "' must be synthetic or video");
  if (t.source.empty()) throw InputError(option, "no file or folder after '" + kind + ":' in '" + text + "'");
  try {
    t.validate();
  } catch (const OptionError& e) {
    throw InputError(option, e.problem());
  }
  return t;
}

}  // namespace vl::cli
