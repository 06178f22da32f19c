// `visemelab`, the front of the CLI (front.hpp): `visemelab <command> args...` runs
// `visemelab-<stage> <command> args...` in place of this process (execv, so exit codes, signals
// and standard streams are the stage's own). It answers by itself only what needs no stage:
//   visemelab [--help | -h]        general help, exit 0
//   visemelab --help <command>     the command's own --help (same as `visemelab <command> --help`)
//   visemelab --version            version and commit, exit 0
//   visemelab <unknown> [...]      error naming it and the closest command, exit 2 (also with --help)
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "front.hpp"
#include "visemelab/common/version.hpp"

namespace {

constexpr int kExitBadInput = 2;  // vl::kExitBadInput; the front does not link vl_common

int unknown_command(std::string_view name) {
  std::cerr << "visemelab: unknown command '" << name << "'";
  if (const auto* near = vl::front::closest_command(name)) std::cerr << "; the closest is '" << near->name << "'";
  std::cerr << " (visemelab --help lists them all)\n";
  return kExitBadInput;
}

// Replaces this process with the command's stage executable; returns only on failure.
int run_stage(const vl::front::CommandEntry& command, int argc, char** argv, int first_arg) {
  const auto own = vl::front::own_directory();
  if (!own) {
    std::cerr << "visemelab: cannot read /proc/self/exe to find visemelab-" << command.stage << "\n";
    return 1;
  }
  std::vector<char*> args;
  const std::string name(command.name);
  args.push_back(nullptr);  // argv[0]: the stage's path, set below
  args.push_back(const_cast<char*>(name.c_str()));
  for (int i = first_arg; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  std::string tried;
  for (const auto& path : vl::front::stage_candidates(*own, command.stage)) {
    const std::string p = path.string();
    args[0] = const_cast<char*>(p.c_str());
    ::execv(p.c_str(), args.data());
    tried += "\n  " + p + ": " + std::strerror(errno);
  }
  std::cerr << "visemelab " << command.name << ": cannot run the stage executable visemelab-" << command.stage
            << "; tried:" << tried << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view first = argc > 1 ? argv[1] : "--help";
  if (first == "--version") {
    std::cout << "visemelab " << vl::software_version() << " (commit " << vl::git_commit() << ")\n";
    return 0;
  }
  if (first == "--help" || first == "-h") {
    if (argc > 2 && argv[2][0] != '-') {  // `visemelab --help tracks`
      const auto* command = vl::front::find_command(argv[2]);
      if (!command) return unknown_command(argv[2]);
      char help[] = "--help";
      char* forwarded[] = {argv[0], argv[2], help};
      return run_stage(*command, 3, forwarded, 2);
    }
    std::cout << vl::front::general_help();
    return 0;
  }
  if (first.starts_with('-')) {
    std::cerr << "visemelab: unknown option '" << first << "' (visemelab --help lists the options and commands)\n";
    return kExitBadInput;
  }
  const auto* command = vl::front::find_command(first);
  if (!command) return unknown_command(first);
  return run_stage(*command, argc, argv, 2);
}
