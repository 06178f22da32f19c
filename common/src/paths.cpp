#include "visemelab/common/paths.hpp"

#include <cstdlib>

namespace vl {

std::filesystem::path data_root() {
  if (const char* env = std::getenv("VISEMELAB_DATA"); env && *env) return env;
  return VISEMELAB_DATA_DIR;
}

std::filesystem::path data_path(const std::filesystem::path& relative) { return data_root() / relative; }

}  // namespace vl
