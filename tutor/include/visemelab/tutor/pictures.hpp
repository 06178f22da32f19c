// The tutor's pictures as files (`visemelab tutor --pictures`): for each phoneme, at its targets,
// every view inside the mouth with the lips as its internal viseme says (seed section 9, Table 2),
// one file per view and all four in one 2 x 2 picture; for a viseme shown in phases (/ch/: the
// closure, then the release into /sh/), each phase in the viseme's own views, a row per phase.
//
//   DIR/<ph>-<view>.png        front, side, side-cut, top
//   DIR/<ph>-views.png         the four, 2 x 2, in that order
//   DIR/<ph>-<phase>-<view>.png, DIR/<ph>-phases.png   (visemes with phases)
//
//   vl::render::OffscreenContext gl;
//   vl::tutor::Scene scene(set, {});
//   auto files = vl::tutor::write_pictures(scene, visemes, {vl::Phoneme::S}, "out/pictures");
#pragma once
#include <filesystem>
#include <vector>

#include "visemelab/tutor/scene.hpp"

namespace vl::tutor {

/// Writes the pictures of `phonemes` into `dir` (created); returns the files written, in order.
std::vector<std::filesystem::path> write_pictures(Scene& scene, const InternalVisemes& visemes,
                                                  const std::vector<Phoneme>& phonemes, const std::filesystem::path& dir);

}  // namespace vl::tutor
