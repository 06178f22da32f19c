// The mouth region of interest of a clip's frames (docs/formats.md §13).
//
// Synthetic talkers: the region is known from the head. The lips' vertices of the neutral mesh
// give the mouth's extent (corner to corner, top of the upper vermilion to the bottom of the
// lower); the region is that box widened by a tenth of the mouth's width on each side and
// extended down by 35 % of the width (20 mm for the head's 56 mm mouth: the jaw lowers the lower
// lip about that much for /aa/) and up by 8 %, in head millimetres at the lips' front, so it
// holds the lips and what shows between them, not the nose and chin, projected with the clip's own camera (the
// view, frame size and landmarks the renderer framed the clip with, render/camera.hpp).
// Video talkers: the lab gives it once per talker (a fixed camera), checked against the frame.
//
//   vl::head::Head head(set);
//   vl::features::MouthRoi roi = vl::features::synthetic_mouth_roi(head, vl::render::View::Front, 640, 480);
#pragma once
#include <string>

#include "visemelab/features/visible_features.hpp"
#include "visemelab/head/head.hpp"
#include "visemelab/render/camera.hpp"

namespace vl::features {

/// The region of the frame where a synthetic head's mouth moves (see above), clamped to the
/// frame, its sides rounded to even pixels (the ID render's framebuffer needs them).
MouthRoi synthetic_mouth_roi(const head::Head& head, render::View view, int width_px, int height_px);

/// Throws OptionError(field, ...) unless the region lies inside a width x height frame and is
/// at least 8 pixels on each side.
void check_roi_in_frame(const MouthRoi& roi, int width_px, int height_px, const std::string& field);

}  // namespace vl::features
