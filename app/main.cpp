// visemelab: one CLI, one subcommand per job. See command_registry.hpp for how a subcommand
// is added; `visemelab --help` lists them.
#include <algorithm>
#include <iostream>
#include <map>

#include "command_registry.hpp"
#include "visemelab/common/error.hpp"
#include "visemelab/common/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"visemelab: animated visible speech and its perceptual evaluation"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", [] {
    return "visemelab " + vl::software_version() + " (commit " + vl::git_commit() + ")";
  });
  app.footer(
      "Examples:\n"
      "  visemelab tracks --text stew -o stew_tracks.csv\n"
      "  visemelab <command> --help");

  auto& cmds = vl::cli::commands();
  std::sort(cmds.begin(), cmds.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::map<CLI::App*, vl::cli::Action> actions;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions[sub] = c.setup(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : vl::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return 0;
  }
  CLI::App* chosen = app.get_subcommands().front();
  try {
    return actions.at(chosen)();
  } catch (const vl::InputError& e) {
    std::cerr << "visemelab " << chosen->get_name() << ": " << e.what() << "\n";
    return vl::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "visemelab " << chosen->get_name() << ": error: " << e.what() << "\n";
    return 1;
  }
}
