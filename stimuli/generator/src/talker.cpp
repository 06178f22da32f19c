#include "visemelab/stimuli/talker.hpp"

#include "visemelab/common/error.hpp"

namespace vl {

void TalkerSpec::validate() const {
  if (name.empty() || name.find_first_of(",\"\n/ ") != std::string::npos)
    throw OptionError("name", "talker name '" + name + "' must be non-empty, without spaces, commas, quotes or '/'");
  if (source.empty()) throw OptionError("source", "talker '" + name + "' has no parameter-set file or recordings folder");
}

}  // namespace vl
