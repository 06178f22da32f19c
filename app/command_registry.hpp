// Subcommand registry for the `visemelab` CLI.
//
// A subcommand lives in one file, cmd_<name>.cpp, and registers itself at static-init time:
//
//   namespace {
//   vl::cli::Action setup(CLI::App& cmd) {
//     auto opts = std::make_shared<Options>();
//     cmd.add_option("-o,--output", opts->output, "...")->required();
//     cmd.footer("Example:\n  visemelab tracks --text stew -o stew.csv");
//     return [opts] { ...; return 0; };        // exit code
//   }
//   const vl::cli::Registration reg{"tracks", "Coarticulated parameter tracks", setup};
//   }
//
// The action runs after parsing. vl::InputError thrown from it is printed as
// "visemelab <cmd>: <file:line: problem>" with exit code 2; any other exception exits 1.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace vl::cli {

using Action = std::function<int()>;
using Setup = std::function<Action(CLI::App&)>;

struct Command {
  std::string name;
  std::string description;
  Setup setup;
};

std::vector<Command>& commands();

struct Registration {
  Registration(std::string name, std::string description, Setup setup);
};

/// "a,b,,c" -> {"a", "b", "c"}: the comma-separated option values of several commands.
std::vector<std::string> split_list(const std::string& text);

/// Frame size "WIDTHxHEIGHT" for H.264 4:2:0: even sides between 16 and 4096. Throws
/// InputError(option, ...) naming what is wrong.
struct FrameSize {
  int width_px = 0;
  int height_px = 0;
};
FrameSize parse_frame_size(const std::string& text, const std::string& option = "--size");

}  // namespace vl::cli
