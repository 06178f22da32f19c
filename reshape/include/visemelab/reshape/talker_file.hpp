// Talker files (docs/formats.md "Talker files", format "visemelab.talker.v1"): a reshaped head
// as the canonical mesh's vertex count and connectivity hash with a new rest position for every
// vertex, the landmarks on it, and how it was made (target, landmarks, fit). Written by
// `visemelab reshape`; read by everything that builds a head for another talker.
//
//   vl::reshape::write_talker("ann.json", vl::reshape::talker_from(result, canonical, sources));
//   vl::head::HeadOptions options;
//   options.shape = vl::reshape::load_head_shape("ann.json");
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "visemelab/head/head.hpp"
#include "visemelab/reshape/reshape.hpp"

namespace vl::reshape {

inline constexpr const char* kTalkerFormat = "visemelab.talker.v1";

struct TalkerFile {
  head::HeadShape shape;            ///< positions and the canonical topology's hash
  std::size_t triangle_count = 0;   ///< of the canonical mesh
  Landmarks landmarks;              ///< the head's landmarks on the talker at rest
  // How it was made (written; read back as given).
  std::string target_mesh, target_mesh_sha256, target_landmarks, target_landmarks_sha256;
  std::size_t target_triangles = 0;
  ReshapeResult fit;                ///< its positions_mm and landmarks are not repeated here
  std::string software_version;
};

/// The talker file of a reshape of `canonical`; hashes the source files named in `sources`.
TalkerFile talker_from(const ReshapeResult& result, const head::Head& canonical, const ReshapeSources& sources,
                       std::size_t target_triangles);
std::string talker_json(const TalkerFile& talker);
void write_talker(const std::filesystem::path& path, const TalkerFile& talker);
/// Reads a talker file: shape.source is the path, shape.sha256 the file's SHA-256. A missing or
/// mistyped field, a position count that is not three per vertex, or a non-finite number is an
/// InputError naming the file and the field.
TalkerFile read_talker(const std::filesystem::path& path);
/// read_talker's shape, ready for HeadOptions::shape.
std::shared_ptr<const head::HeadShape> load_head_shape(const std::filesystem::path& path);

}  // namespace vl::reshape
