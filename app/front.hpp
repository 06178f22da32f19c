// The `visemelab` front: the command table and the little it does without a stage.
//
// The front links only the C++ runtime, so `visemelab --version`, `--help` and a mistyped
// command answer in about a millisecond. For a known command it execv()s the stage executable
// that implements it (`visemelab-<stage> <command> args...`), which links only the libraries that
// command needs. The table is generated at configure time from the cmd_*.cpp files of the build
// (app/CMakeLists.txt), so it lists exactly the commands the stages contain.
//
//   const vl::front::CommandEntry* c = vl::front::find_command("tracks");   // stage "synthesis"
//   vl::front::closest_command("trakcs")->name;                             // "tracks"
#pragma once
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vl::front {

struct CommandEntry {
  std::string_view name;     ///< "tracks"
  std::string_view summary;  ///< one line, as the command registers itself
  std::string_view stage;    ///< "synthesis": implemented by visemelab-synthesis
};

/// Every command of this build, sorted by name.
std::span<const CommandEntry> command_table();

/// The entry of a command, or nullptr.
const CommandEntry* find_command(std::string_view name);

/// The known command nearest to `name` by edit distance (ties: alphabetical first); nullptr
/// only when the table is empty.
const CommandEntry* closest_command(std::string_view name);

/// Levenshtein distance (insertions, deletions and substitutions cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// `visemelab --help`: usage, options, the "Subcommands:" list and examples.
std::string general_help();

/// Where a stage executable may be, in the order tried: beside the front itself (the build
/// tree, or an install that puts everything in one directory), then
/// `<front's directory>/../libexec/visemelab/` (the install rule's layout).
std::vector<std::filesystem::path> stage_candidates(const std::filesystem::path& front_dir, std::string_view stage);

/// The directory of the running executable (/proc/self/exe), or nullopt if unreadable.
std::optional<std::filesystem::path> own_directory();

}  // namespace vl::front
