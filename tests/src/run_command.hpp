// Runs a shell command and captures its exit code, stdout and stderr (for CLI tests).
#pragma once
#include <string>

namespace vl::test {
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
/// Runs `command` with /bin/sh; stdout and stderr captured separately.
CommandResult run_command(const std::string& command);
/// A fresh empty directory under the system temp dir.
std::string fresh_dir(const std::string& name);
}  // namespace vl::test
