// The software version stamp that every output records ("0.1.0+g1a2b3c4").
#pragma once
#include <string>

namespace vl {
std::string software_version();   ///< "<semver>+g<commit>" (or "+unknown" outside git)
std::string git_commit();         ///< full commit hash at configure time, or "unknown"
}  // namespace vl
