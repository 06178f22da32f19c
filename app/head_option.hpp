// `--head TALKER.json` for the commands that draw the head (`render`, `stimuli`): a talker file
// written by `visemelab reshape` (docs/formats.md "Talker files"), or none for the canonical
// head. Header-only: included only by commands that already link vl_reshape.
//
//   vl::cli::add_head_option(cmd, o->head);
//   settings.head.shape = vl::cli::load_head_option(o->head);   // null: the canonical head
#pragma once
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "visemelab/reshape/talker_file.hpp"

namespace vl::cli {

inline CLI::Option* add_head_option(CLI::App& cmd, std::string& path) {
  return cmd.add_option("--head", path,
                        "Talker file from `visemelab reshape`: draw that talker's head (default: the canonical head); "
                        "clip.json records its SHA-256 (head_sha256)");
}

inline std::shared_ptr<const head::HeadShape> load_head_option(const std::string& path) {
  if (path.empty()) return nullptr;
  return reshape::load_head_shape(path);
}

}  // namespace vl::cli
