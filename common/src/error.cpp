#include "visemelab/common/error.hpp"

namespace vl {

std::string SourceLocation::to_string() const {
  if (line) return source + ":" + std::to_string(*line);
  return source;
}

InputError::InputError(const SourceLocation& where, const std::string& problem)
    : std::runtime_error(where.to_string() + ": " + problem), where_(where), problem_(problem) {}

InputError::InputError(const std::string& source, const std::string& problem)
    : InputError(SourceLocation{source, std::nullopt}, problem) {}

}  // namespace vl
