#include "visemelab/stimuli/talker.hpp"

#include "visemelab/common/error.hpp"

namespace vl {

TalkerSpec parse_talker(const std::string& text) {
  const auto eq = text.find('=');
  const auto colon = eq == std::string::npos ? std::string::npos : text.find(':', eq);
  if (eq == std::string::npos || colon == std::string::npos)
    throw InputError("--talker", "'" + text + "' is not NAME=synthetic:PARAMS.json or NAME=video:FOLDER");
  TalkerSpec t;
  t.name = text.substr(0, eq);
  const std::string kind = text.substr(eq + 1, colon - eq - 1);
  t.source = text.substr(colon + 1);
  if (t.name.empty() || t.name.find_first_of(",\"\n/ ") != std::string::npos)
    throw InputError("--talker", "talker name '" + t.name + "' must be non-empty, without spaces, commas, quotes or '/'");
  if (kind == "synthetic") t.kind = TalkerKind::Synthetic;
  else if (kind == "video") t.kind = TalkerKind::Video;
  else throw InputError("--talker", "kind '" + kind + "' in '" + text + "' must be synthetic or video");
  if (t.source.empty()) throw InputError("--talker", "no file or folder after '" + kind + ":' in '" + text + "'");
  return t;
}

}  // namespace vl
