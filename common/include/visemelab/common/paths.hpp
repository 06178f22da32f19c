// Where the bundled data lives (word lists, parameter sets, the head), so that the CLI's
// defaults work from any working directory. VISEMELAB_DATA overrides the compiled-in source dir.
//   auto lex = vl::data_path("wordlists/lexicon.tsv");
#pragma once
#include <filesystem>

namespace vl {
std::filesystem::path data_root();
std::filesystem::path data_path(const std::filesystem::path& relative);
}  // namespace vl
