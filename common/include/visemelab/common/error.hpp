// Errors that name where the problem is.
//
// Every stage reports bad input (a file, a line, a JSON path, a word, a parameter) by throwing
// vl::InputError with a location and a plain-language problem. The CLI prints
// "<location>: <problem>" and exits with code 2; nothing else catches these.
//
//   throw vl::InputError(vl::SourceLocation{"stew.csv", 4}, "segments overlap (end 0.31 > next start 0.30)");
//   throw vl::InputError("params.json", "segments.uw.lip_protrusion.alpha: must be > 0");
#pragma once
#include <optional>
#include <stdexcept>
#include <string>

namespace vl {

/// Where in an input a problem was found: a file (or other source name), optionally a line.
struct SourceLocation {
  std::string source;
  std::optional<int> line;
  std::string to_string() const;  ///< "file" or "file:line"
};

/// Bad input from outside the program. The message already includes the location.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& problem);
  InputError(const std::string& source, const std::string& problem);
  const SourceLocation& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  SourceLocation where_;
  std::string problem_;
};

/// A bad value in an options struct, found by its validate(). Names the field as the struct
/// spells it ("fps", "workers"), never a command-line flag: the CLI maps fields to the flags
/// that set them (app/option_flags.hpp). Message "<field>: <problem>".
///   if (workers < 1) throw vl::OptionError("workers", "must be 1 to 16, got 0");
class OptionError : public InputError {
 public:
  OptionError(const std::string& field, const std::string& problem) : InputError(field, problem) {}
  const std::string& field() const { return where().source; }
};

/// Exit code the CLI uses for bad input (InputError).
inline constexpr int kExitBadInput = 2;

}  // namespace vl
