// A stage executable, `visemelab-<stage>`: the subcommands compiled into it (app/CMakeLists.txt
// chooses which), parsed by CLI11. The `visemelab` front (main.cpp) execv()s it as
// `visemelab-<stage> <command> args...`; run directly it behaves the same for its own commands.
// See command_registry.hpp for how a subcommand is added.
#include <algorithm>
#include <iostream>
#include <map>

#include "command_registry.hpp"
#include "visemelab/common/error.hpp"

int main(int argc, char** argv) {
  // Named "visemelab" so usage lines read "visemelab tracks ..." whichever stage prints them.
  CLI::App app{"visemelab: animated visible speech and its perceptual evaluation", "visemelab"};
  app.require_subcommand(0, 1);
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
