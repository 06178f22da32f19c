#include "front.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <climits>
#include <numeric>

namespace vl::front {
namespace {

#include "command_table.inc"

constexpr auto kTable = [] {
  auto table = kGeneratedTable;
  std::sort(table.begin(), table.end(), [](const CommandEntry& a, const CommandEntry& b) { return a.name < b.name; });
  return table;
}();

}  // namespace

std::span<const CommandEntry> command_table() { return kTable; }

const CommandEntry* find_command(std::string_view name) {
  for (const auto& c : kTable)
    if (c.name == name) return &c;
  return nullptr;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // One row of the dynamic-programming table at a time.
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const CommandEntry* closest_command(std::string_view name) {
  const CommandEntry* best = nullptr;
  std::size_t best_distance = SIZE_MAX;
  for (const auto& c : kTable) {  // sorted, so the first of equals wins
    const std::size_t d = edit_distance(name, c.name);
    if (d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  return best;
}

std::string general_help() {
  std::string out =
      "visemelab: animated visible speech and its perceptual evaluation\n"
      "Usage: visemelab [OPTIONS] [SUBCOMMAND]\n"
      "\n"
      "Options:\n"
      "  -h,--help                   Print this help message and exit\n"
      "  --version                   Display program version information and exit\n"
      "\n"
      "Subcommands:\n";
  for (const auto& c : kTable) {
    std::string line = "  " + std::string(c.name);
    line.resize(std::max<std::size_t>(line.size() + 1, 30), ' ');
    out += line + std::string(c.summary) + "\n";
  }
  out +=
      "\n"
      "Examples:\n"
      "  visemelab tracks --text stew -o stew_tracks.csv\n"
      "  visemelab <command> --help\n";
  return out;
}

std::vector<std::filesystem::path> stage_candidates(const std::filesystem::path& front_dir, std::string_view stage) {
  const std::string file = "visemelab-" + std::string(stage);
  return {front_dir / file, front_dir.parent_path() / "libexec" / "visemelab" / file};
}

std::optional<std::filesystem::path> own_directory() {
  std::array<char, PATH_MAX> buffer{};
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return std::nullopt;
  return std::filesystem::path(std::string(buffer.data(), static_cast<std::size_t>(n))).parent_path();
}

}  // namespace vl::front
