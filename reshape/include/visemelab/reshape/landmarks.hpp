// Named landmarks an operator marked on a target head (seed section 6: "the facial landmarks on
// the target head are marked by an operator"), read from a landmarks file (docs/formats.md
// "Landmarks files") and matched by name to the canonical head's own (vl::head::Head::landmarks).
//
//   vl::reshape::Landmarks marked = vl::reshape::read_landmarks("ann-landmarks.json");
//   vl::reshape::Landmarks ordered = vl::reshape::matched_landmarks(marked, head.landmarks(), "ann-landmarks.json");
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "visemelab/head/head.hpp"

namespace vl::reshape {

inline constexpr const char* kLandmarksFormat = "visemelab.landmarks.v1";

struct Landmark {
  std::string name;
  glm::dvec3 position{0.0};  ///< in the target mesh's own coordinates
};
using Landmarks = std::vector<Landmark>;

/// Reads a landmarks file. A missing or mistyped field, a non-finite coordinate or a name given
/// twice is an InputError naming the file and the landmark.
Landmarks read_landmarks(const std::filesystem::path& path);
/// The file's text (format kLandmarksFormat), names in the order given.
std::string landmarks_json(const Landmarks& landmarks);
void write_landmarks(const std::filesystem::path& path, const Landmarks& landmarks);

/// `given` in the order of `canonical`, every canonical name exactly once. A name the head does
/// not know, or one of the head's that `given` lacks, is an InputError naming `source` and the
/// landmark (and the names it knows).
Landmarks matched_landmarks(const Landmarks& given, const std::vector<head::HeadLandmark>& canonical, const std::string& source);

/// The canonical landmarks as a Landmarks list (their rest positions).
Landmarks landmarks_of(const head::Head& head);

}  // namespace vl::reshape
